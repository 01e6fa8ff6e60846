//! Errors in scenario input. Every error names the file, the element (with its
//! line where there is one), the offending value and what was expected, so a
//! person can fix the input without reading greenwave's code.

use std::fmt;
use std::path::{Path, PathBuf};

/// An error in one scenario file.
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioError {
    /// The file that holds the bad input.
    pub file: PathBuf,
    /// 1-based line of the offending element, when it is known.
    pub line: Option<u32>,
    /// The element, as `<tag id="...">` or `<tag>`, or empty for whole-file errors.
    pub element: String,
    /// What was wrong and what was expected instead.
    pub message: String,
    /// The input is valid SUMO that SUMO runs, but the built-in engine does
    /// not model it (persons, stops, rail, actuated programs, ...): the
    /// scenario still loads for the SUMO backend, and the built-in engine
    /// refuses it with this error ([`crate::model::Scenario::unmodelled`]).
    pub unmodelled: bool,
}

impl ScenarioError {
    pub fn new(
        file: &Path,
        line: Option<u32>,
        element: impl Into<String>,
        message: impl Into<String>,
    ) -> Self {
        ScenarioError {
            file: file.to_path_buf(),
            line,
            element: element.into(),
            message: message.into(),
            unmodelled: false,
        }
    }

    /// Marks the error as a construct SUMO runs and the built-in engine does not model.
    pub fn unmodelled(mut self) -> Self {
        self.unmodelled = true;
        self
    }

    /// An error about a whole file (unreadable, missing, not XML).
    pub fn file(file: &Path, message: impl Into<String>) -> Self {
        ScenarioError::new(file, None, "", message)
    }
}

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file.display())?;
        if let Some(line) = self.line {
            write!(f, ":{line}")?;
        }
        if !self.element.is_empty() {
            write!(f, ": {}", self.element)?;
        }
        write!(f, ": {}", self.message)
    }
}

impl std::error::Error for ScenarioError {}

pub type Result<T, E = ScenarioError> = std::result::Result<T, E>;
