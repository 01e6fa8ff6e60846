//! Readers (and one writer) for SUMO's file formats: `*.net.xml`, route files,
//! additional files with induction loops, `*.sumocfg`, and the tripinfo and
//! meandata (edgeData, laneData)
//! output of a run.
//!
//! Every reader is strict where the input changes the traffic: an element or
//! attribute greenwave does not understand is an error that names the file,
//! the element and its line, never a silent skip. Elements that only affect
//! drawing or output (`location`, `poly`, `param`, ...) are ignored.

pub mod additional;
pub mod meandata;
pub mod net;
pub mod routes;
pub mod sumocfg;
pub mod tripinfo;
pub(crate) mod vtype;

use std::path::Path;
use std::str::FromStr;

use roxmltree::{Document, Node};

use crate::error::ScenarioError;

/// Reads a file into a string, naming the file when that fails. A
/// gzip-compressed file (`*.net.xml.gz` and the like, which SUMO reads as
/// they are) is recognised by its first bytes, whatever its name.
pub(crate) fn read_text(path: &Path) -> Result<String, ScenarioError> {
    let bytes = std::fs::read(path)
        .map_err(|e| ScenarioError::file(path, format!("cannot read the file: {e}")))?;
    let bytes = if bytes.starts_with(&[0x1f, 0x8b]) {
        let mut out = Vec::with_capacity(bytes.len() * 8);
        std::io::Read::read_to_end(&mut flate2::read::MultiGzDecoder::new(&bytes[..]), &mut out)
            .map_err(|e| {
                ScenarioError::file(path, format!("cannot decompress the gzip file: {e}"))
            })?;
        out
    } else {
        bytes
    };
    String::from_utf8(bytes).map_err(|e| {
        ScenarioError::file(
            path,
            format!(
                "cannot read the file: it is not UTF-8 text (invalid byte at offset {})",
                e.utf8_error().valid_up_to()
            ),
        )
    })
}

/// The elements of a route or additional file as SUMO sees them: the
/// root's children, with the children of containers it ignores (a
/// `<routes>` inside an `<additionals>`, and the like) in their place.
/// A root that is not a container is an element itself (a file holding
/// one `<tlLogic>` and nothing else, as SUMO's games ship them).
pub(crate) fn top_elements<'a, 'input>(root: Node<'a, 'input>) -> Vec<Node<'a, 'input>> {
    if !CONTAINERS.contains(&root.tag_name().name()) {
        return vec![root];
    }
    children_of_containers(root)
}

/// Elements that only group others; SUMO reads what they hold.
const CONTAINERS: &[&str] = &["routes", "additional", "additionals", "add", "tlLogics"];

fn children_of_containers<'a, 'input>(root: Node<'a, 'input>) -> Vec<Node<'a, 'input>> {
    let mut out = Vec::new();
    for node in root.children().filter(Node::is_element) {
        if CONTAINERS.contains(&node.tag_name().name()) {
            out.extend(children_of_containers(node));
        } else {
            out.push(node);
        }
    }
    out
}

/// Parses XML text, turning a syntax error into a `ScenarioError` with its line.
pub(crate) fn parse_xml<'a>(path: &Path, text: &'a str) -> Result<Document<'a>, ScenarioError> {
    Document::parse(text)
        .map_err(|e| ScenarioError::new(path, Some(e.pos().row), "", format!("malformed XML: {e}")))
}

/// The attributes that identify an element in a message, in the order they are shown.
const IDENTIFYING: &[&str] = &["id", "from", "to", "fromLane", "toLane", "index", "lane"];

/// One XML file being read: turns nodes into error locations.
#[derive(Clone, Copy)]
pub(crate) struct XmlFile<'a, 'input> {
    pub path: &'a Path,
    pub doc: &'a Document<'input>,
}

impl<'a, 'input> XmlFile<'a, 'input> {
    pub fn line(&self, node: Node) -> u32 {
        self.doc.text_pos_at(node.range().start).row
    }

    /// `<connection from="E1" to="E2">`, or `<phase> in <tlLogic id="A">` for
    /// elements without identifying attributes.
    pub fn describe(&self, node: Node) -> String {
        let own = describe_own(node);
        if IDENTIFYING.iter().any(|a| node.has_attribute(*a)) {
            return own;
        }
        match node.parent_element() {
            Some(parent) if parent.parent_element().is_some() => {
                format!("{own} in {}", self.describe(parent))
            }
            _ => own,
        }
    }

    pub fn error(&self, node: Node, message: impl Into<String>) -> ScenarioError {
        ScenarioError::new(
            self.path,
            Some(self.line(node)),
            self.describe(node),
            message,
        )
    }

    pub fn req<'n>(&self, node: Node<'n, 'input>, attr: &str) -> Result<&'n str, ScenarioError> {
        node.attribute(attr)
            .ok_or_else(|| self.error(node, format!("missing required attribute `{attr}`")))
    }

    /// An optional number; present but not a finite number is an error.
    pub fn opt_num<T: FromStr + Finite>(
        &self,
        node: Node,
        attr: &str,
    ) -> Result<Option<T>, ScenarioError> {
        match node.attribute(attr) {
            None => Ok(None),
            Some(raw) => match raw.trim().parse::<T>() {
                Ok(v) if v.is_finite_value() => Ok(Some(v)),
                _ => Err(self.error(
                    node,
                    format!("attribute `{attr}`=\"{raw}\" is not {}", T::EXPECTED),
                )),
            },
        }
    }

    pub fn req_num<T: FromStr + Finite>(&self, node: Node, attr: &str) -> Result<T, ScenarioError> {
        self.req(node, attr)?;
        Ok(self.opt_num(node, attr)?.expect("attribute checked above"))
    }

    /// A number that must satisfy `ok`, with `expected` saying what it must be.
    pub fn checked(
        &self,
        node: Node,
        attr: &str,
        value: f64,
        ok: bool,
        expected: &str,
    ) -> Result<f64, ScenarioError> {
        if ok {
            Ok(value)
        } else {
            Err(self.error(
                node,
                format!("attribute `{attr}`=\"{value}\" must be {expected}"),
            ))
        }
    }

    /// A construct SUMO runs and the built-in engine does not model: the
    /// error is marked [`ScenarioError::unmodelled`], so that the scenario
    /// still loads for the SUMO backend.
    pub fn unsupported(&self, node: Node, why: &str) -> ScenarioError {
        self.error(
            node,
            format!(
                "element <{}> is not modelled by greenwave's built-in engine: {why}",
                node.tag_name().name()
            ),
        )
        .unmodelled()
    }

    /// An attribute value SUMO runs and the built-in engine does not model.
    pub fn unmodelled_value(&self, node: Node, attr: &str, raw: &str, why: &str) -> ScenarioError {
        self.error(
            node,
            format!("attribute `{attr}`=\"{raw}\" is not modelled by greenwave's built-in engine: {why}"),
        )
        .unmodelled()
    }
}

fn describe_own(node: Node) -> String {
    let mut s = format!("<{}", node.tag_name().name());
    for attr in IDENTIFYING {
        if let Some(v) = node.attribute(*attr) {
            s.push_str(&format!(" {attr}=\"{v}\""));
        }
    }
    s.push('>');
    s
}

/// Numbers read from attributes: which values are acceptable and how to say so.
pub(crate) trait Finite {
    const EXPECTED: &'static str;
    fn is_finite_value(&self) -> bool;
}

impl Finite for f64 {
    const EXPECTED: &'static str = "a finite number";
    fn is_finite_value(&self) -> bool {
        self.is_finite()
    }
}

macro_rules! integer_finite {
    ($($t:ty => $what:expr),*) => {$(
        impl Finite for $t {
            const EXPECTED: &'static str = $what;
            fn is_finite_value(&self) -> bool {
                true
            }
        }
    )*};
}
integer_finite!(u32 => "a non-negative integer", i32 => "an integer", u64 => "a non-negative integer");

/// Splits SUMO's list attributes (`edges`, `incLanes`, file lists), which use
/// spaces and, in configuration files, commas.
pub(crate) fn split_list(raw: &str) -> impl Iterator<Item = &str> {
    raw.split(|c: char| c == ',' || c.is_whitespace())
        .filter(|s| !s.is_empty())
}

/// Parses SUMO's time values: plain seconds, or `h:m:s` / `d:h:m:s`.
pub(crate) fn parse_time(raw: &str) -> Option<f64> {
    let raw = raw.trim();
    if let Ok(v) = raw.parse::<f64>() {
        return v.is_finite().then_some(v);
    }
    let parts: Vec<&str> = raw.split(':').collect();
    if !(3..=4).contains(&parts.len()) {
        return None;
    }
    let weights: &[f64] = if parts.len() == 3 {
        &[3600.0, 60.0, 1.0]
    } else {
        &[86400.0, 3600.0, 60.0, 1.0]
    };
    let mut total = 0.0;
    for (p, w) in parts.iter().zip(weights) {
        let v: f64 = p.parse().ok()?;
        if !v.is_finite() || v < 0.0 {
            return None;
        }
        total += v * w;
    }
    Some(total)
}

/// Escapes text for an XML attribute value.
pub(crate) fn xml_escape(raw: &str) -> String {
    let mut out = String::with_capacity(raw.len());
    for c in raw.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

/// A boolean as SUMO reads one (`StringUtils::toBool`, case-insensitive):
/// `true`, `1`, `yes`, `on`, `x` or `false`, `0`, `no`, `off`, `-`.
pub fn parse_bool(raw: &str) -> Option<bool> {
    match raw.to_ascii_lowercase().as_str() {
        "true" | "1" | "yes" | "on" | "x" => Some(true),
        "false" | "0" | "no" | "off" | "-" => Some(false),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn times_in_seconds_and_clock_format() {
        assert_eq!(parse_time("25200.00"), Some(25200.0));
        assert_eq!(parse_time("7:00:00"), Some(25200.0));
        assert_eq!(parse_time("1:0:0:10"), Some(86410.0));
        assert_eq!(parse_time("soon"), None);
        assert_eq!(parse_time("inf"), None);
    }

    #[test]
    fn lists_split_on_commas_and_spaces() {
        let v: Vec<_> = split_list("a.rou.xml, b.rou.xml  c.rou.xml").collect();
        assert_eq!(v, ["a.rou.xml", "b.rou.xml", "c.rou.xml"]);
    }
}
