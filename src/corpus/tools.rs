//! SUMO's own generators as the corpus runs them: found beside the `sumo`
//! that greenwave runs, each run with its output kept and its failure
//! reported with the command line.

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{bail, Context, Result};

/// Where SUMO's generators are: the binaries beside the `sumo` that
/// greenwave runs (the eclipse-sumo wheel's `sumo/bin`), its `SUMO_HOME`
/// with `tools/randomTrips.py`, and a Python that has `sumolib`.
#[derive(Debug, Clone)]
pub struct Tools {
    pub netgenerate: PathBuf,
    pub netconvert: PathBuf,
    pub python: PathBuf,
    pub random_trips: PathBuf,
    pub sumo_home: PathBuf,
    /// The first line of `sumo --version`, for the report.
    pub version: String,
}

impl Tools {
    pub fn find() -> Result<Tools> {
        let launcher = worker::sumo::find_sumo()
            .map_err(|e| anyhow::anyhow!("{e}"))
            .context(
                "the corpus needs Eclipse SUMO's tools; install them with scripts/setup-sumo",
            )?;
        let real = worker::sumo::SumoBinary::at(&launcher).path().to_path_buf();
        let bin = real.parent().map(Path::to_path_buf).unwrap_or_default();
        let sumo_home = match std::env::var_os("SUMO_HOME").filter(|h| !h.is_empty()) {
            Some(h) => PathBuf::from(h),
            None => bin.parent().map(Path::to_path_buf).unwrap_or_default(),
        };
        let binary = |name: &str| -> Result<PathBuf> {
            let p = bin.join(name);
            if p.is_file() {
                Ok(p)
            } else {
                bail!(
                    "{} does not exist: SUMO's `{name}` should sit beside {}; install SUMO with scripts/setup-sumo",
                    p.display(),
                    real.display()
                )
            }
        };
        let random_trips = sumo_home.join("tools/randomTrips.py");
        if !random_trips.is_file() {
            bail!(
                "{} does not exist: expected SUMO_HOME ({}) to hold SUMO's tools; set SUMO_HOME or install SUMO with scripts/setup-sumo",
                random_trips.display(),
                sumo_home.display()
            );
        }
        let venv_python = launcher.parent().map(|d| d.join("python"));
        let python = match venv_python {
            Some(p) if p.is_file() => p,
            _ => PathBuf::from("python3"),
        };
        let version = Command::new(&real)
            .arg("--version")
            .env("SUMO_HOME", &sumo_home)
            .output()
            .map(|o| {
                String::from_utf8_lossy(&o.stdout)
                    .lines()
                    .next()
                    .unwrap_or_default()
                    .trim()
                    .to_string()
            })
            .unwrap_or_default();
        Ok(Tools {
            version,
            netgenerate: binary("netgenerate")?,
            netconvert: binary("netconvert")?,
            python,
            random_trips,
            sumo_home,
        })
    }

    /// Runs one tool; on failure the error names the tool, its command line
    /// and the end of what it printed.
    pub(super) fn run(&self, program: &Path, args: &[String], log: &Path) -> Result<()> {
        let out = Command::new(program)
            .args(args)
            .env("SUMO_HOME", &self.sumo_home)
            .output()
            .with_context(|| format!("cannot start {}", program.display()))?;
        let mut text = String::from_utf8_lossy(&out.stdout).into_owned();
        text.push_str(&String::from_utf8_lossy(&out.stderr));
        std::fs::write(log, &text).with_context(|| format!("writing {}", log.display()))?;
        if !out.status.success() {
            let lines: Vec<&str> = text.lines().collect();
            let tail = &lines[lines.len().saturating_sub(6)..];
            bail!(
                "{} failed ({}): {}\n  command: {} {}",
                program.file_name().unwrap_or_default().to_string_lossy(),
                out.status,
                tail.join(" | "),
                program.display(),
                args.join(" ")
            );
        }
        Ok(())
    }
}
