//! TraCI's wire format, as pure functions over byte slices.
//!
//! A message is a 4-byte big-endian total length (the 4 bytes included)
//! followed by commands. A command is a 1-byte length (length byte, id and
//! content included) or, when that would exceed 255, a zero byte followed by
//! a 4-byte length (all 1 + 4 bytes included); then the 1-byte command id and
//! the content. Every request command is answered by a status command (id
//! of the request, result code, description string), and queries are
//! followed by a response command of their own. Values are typed: a
//! 1-byte type tag, then the value (strings are a 4-byte length and bytes).
//!
//! Nothing here touches a socket. Decoding never panics: truncated, oversized
//! or random input yields a [`CodecError`] naming the offset and what was
//! expected.

use std::fmt;

mod message;
pub use message::{decode_answers, id, Answer, AnswerError, Expect, Request};

/// TraCI's type tags for typed values.
pub mod tag {
    pub const POSITION_LON_LAT: u8 = 0x00;
    pub const POSITION_2D: u8 = 0x01;
    pub const POSITION_LON_LAT_ALT: u8 = 0x02;
    pub const POSITION_3D: u8 = 0x03;
    pub const POSITION_ROADMAP: u8 = 0x04;
    pub const POLYGON: u8 = 0x06;
    pub const UBYTE: u8 = 0x07;
    pub const BYTE: u8 = 0x08;
    pub const INTEGER: u8 = 0x09;
    pub const DOUBLE: u8 = 0x0B;
    pub const STRING: u8 = 0x0C;
    pub const STRING_LIST: u8 = 0x0E;
    pub const COMPOUND: u8 = 0x0F;
    pub const DOUBLE_LIST: u8 = 0x10;
    pub const COLOR: u8 = 0x11;
}

/// Result codes of a status response.
pub mod rtype {
    pub const OK: u8 = 0x00;
    pub const NOT_IMPLEMENTED: u8 = 0x01;
    pub const ERR: u8 = 0xFF;
}

/// How deep compounds may nest. SUMO's deepest answers (complete traffic
/// light definitions) nest three levels; the limit keeps hostile input from
/// exhausting the stack.
pub const MAX_NESTING: usize = 16;

/// Largest message greenwave accepts from SUMO (64 MiB). A real step answer
/// is a few kilobytes; anything near this is a framing error, and the limit
/// keeps a corrupt length from reserving gigabytes.
pub const MAX_MESSAGE_LEN: usize = 64 << 20;

/// A decoding failure: where in the input, and what was expected there.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CodecError {
    /// Byte offset into the slice being decoded.
    pub offset: usize,
    /// What was expected and what was found.
    pub message: String,
}

impl fmt::Display for CodecError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "at byte {}: {}", self.offset, self.message)
    }
}

impl std::error::Error for CodecError {}

pub type Result<T, E = CodecError> = std::result::Result<T, E>;

/// A typed TraCI value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    UByte(u8),
    Byte(i8),
    Int(i32),
    Double(f64),
    String(String),
    StringList(Vec<String>),
    DoubleList(Vec<f64>),
    Compound(Vec<Value>),
    Position2D(f64, f64),
    Position3D(f64, f64, f64),
    LonLat(f64, f64),
    LonLatAlt(f64, f64, f64),
    /// Edge/lane id, position along the lane, lane index.
    Roadmap(String, f64, u8),
    Polygon(Vec<(f64, f64)>),
    /// Red, green, blue, alpha.
    Color([u8; 4]),
}

impl Value {
    /// The type tag this value is written with.
    pub fn tag(&self) -> u8 {
        match self {
            Value::UByte(_) => tag::UBYTE,
            Value::Byte(_) => tag::BYTE,
            Value::Int(_) => tag::INTEGER,
            Value::Double(_) => tag::DOUBLE,
            Value::String(_) => tag::STRING,
            Value::StringList(_) => tag::STRING_LIST,
            Value::DoubleList(_) => tag::DOUBLE_LIST,
            Value::Compound(_) => tag::COMPOUND,
            Value::Position2D(..) => tag::POSITION_2D,
            Value::Position3D(..) => tag::POSITION_3D,
            Value::LonLat(..) => tag::POSITION_LON_LAT,
            Value::LonLatAlt(..) => tag::POSITION_LON_LAT_ALT,
            Value::Roadmap(..) => tag::POSITION_ROADMAP,
            Value::Polygon(_) => tag::POLYGON,
            Value::Color(_) => tag::COLOR,
        }
    }

    /// A short name for error messages.
    pub fn type_name(&self) -> &'static str {
        tag_name(self.tag())
    }

    /// Appends the type tag and the value.
    pub fn encode(&self, out: &mut Vec<u8>) {
        out.push(self.tag());
        match self {
            Value::UByte(v) => out.push(*v),
            Value::Byte(v) => out.push(*v as u8),
            Value::Int(v) => put_i32(out, *v),
            Value::Double(v) => put_f64(out, *v),
            Value::String(s) => put_string(out, s),
            Value::StringList(l) => {
                put_len(out, l.len());
                for s in l {
                    put_string(out, s);
                }
            }
            Value::DoubleList(l) => {
                put_len(out, l.len());
                for v in l {
                    put_f64(out, *v);
                }
            }
            Value::Compound(items) => {
                put_len(out, items.len());
                for item in items {
                    item.encode(out);
                }
            }
            Value::Position2D(x, y) | Value::LonLat(x, y) => {
                put_f64(out, *x);
                put_f64(out, *y);
            }
            Value::Position3D(x, y, z) | Value::LonLatAlt(x, y, z) => {
                put_f64(out, *x);
                put_f64(out, *y);
                put_f64(out, *z);
            }
            Value::Roadmap(id, pos, lane) => {
                put_string(out, id);
                put_f64(out, *pos);
                out.push(*lane);
            }
            Value::Polygon(points) => {
                // Same short/extended length convention as commands.
                if points.len() <= 255 {
                    out.push(points.len() as u8);
                } else {
                    out.push(0);
                    put_len(out, points.len());
                }
                for (x, y) in points {
                    put_f64(out, *x);
                    put_f64(out, *y);
                }
            }
            Value::Color(c) => out.extend_from_slice(c),
        }
    }

    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Value::Double(v) => Some(*v),
            Value::Int(v) => Some(*v as f64),
            _ => None,
        }
    }

    pub fn as_i32(&self) -> Option<i32> {
        match self {
            Value::Int(v) => Some(*v),
            _ => None,
        }
    }

    pub fn as_str(&self) -> Option<&str> {
        match self {
            Value::String(s) => Some(s),
            _ => None,
        }
    }
}

/// A readable name of a type tag.
pub fn tag_name(t: u8) -> &'static str {
    match t {
        tag::POSITION_LON_LAT => "lon/lat position",
        tag::POSITION_2D => "2D position",
        tag::POSITION_LON_LAT_ALT => "lon/lat/alt position",
        tag::POSITION_3D => "3D position",
        tag::POSITION_ROADMAP => "road map position",
        tag::POLYGON => "polygon",
        tag::UBYTE => "ubyte",
        tag::BYTE => "byte",
        tag::INTEGER => "int",
        tag::DOUBLE => "double",
        tag::STRING => "string",
        tag::STRING_LIST => "string list",
        tag::COMPOUND => "compound",
        tag::DOUBLE_LIST => "double list",
        tag::COLOR => "color",
        _ => "unknown type",
    }
}

pub fn put_i32(out: &mut Vec<u8>, v: i32) {
    out.extend_from_slice(&v.to_be_bytes());
}

pub fn put_f64(out: &mut Vec<u8>, v: f64) {
    out.extend_from_slice(&v.to_be_bytes());
}

/// A raw (untyped) string: 4-byte length, then UTF-8 bytes.
pub fn put_string(out: &mut Vec<u8>, s: &str) {
    put_len(out, s.len());
    out.extend_from_slice(s.as_bytes());
}

/// A count or length as TraCI's 4-byte int. Counts beyond `i32::MAX` cannot
/// be expressed on the wire; nothing greenwave sends comes close.
fn put_len(out: &mut Vec<u8>, n: usize) {
    put_i32(out, i32::try_from(n).unwrap_or(i32::MAX));
}

/// Appends one command (length, id, content), choosing the extended length
/// form when the short one cannot hold it.
pub fn encode_command(out: &mut Vec<u8>, id: u8, content: &[u8]) {
    let short = 1 + 1 + content.len();
    if short <= 255 {
        out.push(short as u8);
    } else {
        out.push(0);
        put_len(out, 1 + 4 + 1 + content.len());
    }
    out.push(id);
    out.extend_from_slice(content);
}

/// Wraps encoded commands into a message (4-byte total length first).
pub fn encode_message(commands: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(commands.len() + 4);
    put_len(&mut out, commands.len() + 4);
    out.extend_from_slice(commands);
    out
}

/// The total length announced by a message header, validated.
pub fn message_len(header: [u8; 4]) -> Result<usize> {
    let n = i32::from_be_bytes(header);
    if n < 4 {
        return Err(CodecError {
            offset: 0,
            message: format!("message length {n} is below the 4 header bytes"),
        });
    }
    let n = n as usize;
    if n > MAX_MESSAGE_LEN {
        return Err(CodecError {
            offset: 0,
            message: format!("message length {n} exceeds the limit of {MAX_MESSAGE_LEN} bytes"),
        });
    }
    Ok(n)
}

/// Splits a whole message (header included) into its commands' bodies.
pub fn decode_message(message: &[u8]) -> Result<Vec<RawCommand<'_>>> {
    if message.len() < 4 {
        return Err(CodecError {
            offset: message.len(),
            message: format!(
                "message of {} bytes has no 4-byte length header",
                message.len()
            ),
        });
    }
    let n = message_len([message[0], message[1], message[2], message[3]])?;
    if n != message.len() {
        return Err(CodecError {
            offset: 0,
            message: format!(
                "message announces {n} bytes but {} were received",
                message.len()
            ),
        });
    }
    let mut r = Reader::at(&message[4..], 4);
    let mut out = Vec::new();
    while !r.is_empty() {
        out.push(r.command()?);
    }
    Ok(out)
}

/// One command as framed on the wire.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RawCommand<'a> {
    pub id: u8,
    pub content: &'a [u8],
    /// Offset of the content's first byte in the input it was split from,
    /// so errors inside the content point at the right byte.
    pub content_offset: usize,
}

/// Splits a message body (without the 4-byte header) into commands.
pub fn split_commands(body: &[u8]) -> Result<Vec<RawCommand<'_>>> {
    let mut r = Reader::new(body);
    let mut out = Vec::new();
    while !r.is_empty() {
        out.push(r.command()?);
    }
    Ok(out)
}

/// The status response SUMO sends for every command.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Status {
    /// The id of the command this answers.
    pub command: u8,
    /// [`rtype::OK`], [`rtype::NOT_IMPLEMENTED`] or [`rtype::ERR`].
    pub result: u8,
    pub description: String,
}

impl Status {
    pub fn decode(cmd: &RawCommand<'_>) -> Result<Status> {
        let mut r = Reader::at(cmd.content, cmd.content_offset);
        let result = r.u8()?;
        let description = r.string()?;
        Ok(Status {
            command: cmd.id,
            result,
            description,
        })
    }

    pub fn is_ok(&self) -> bool {
        self.result == rtype::OK
    }
}

/// One object's answer to a variable subscription, as carried in a
/// simulation step's response.
#[derive(Debug, Clone, PartialEq)]
pub struct SubscriptionResult {
    /// Response id (the subscribe command id + 0x10), telling the domain.
    pub response: u8,
    pub object_id: String,
    /// Each subscribed variable: its id and its value, or SUMO's error text.
    pub vars: Vec<(u8, Result<Value, String>)>,
}

impl SubscriptionResult {
    pub fn decode(cmd: &RawCommand<'_>) -> Result<SubscriptionResult> {
        let mut r = Reader::at(cmd.content, cmd.content_offset);
        let object_id = r.string()?;
        let n = r.u8()? as usize;
        let mut vars = Vec::with_capacity(n);
        for _ in 0..n {
            let var = r.u8()?;
            let status = r.u8()?;
            let value = r.value()?;
            if status == rtype::OK {
                vars.push((var, Ok(value)));
            } else {
                let text = match value {
                    Value::String(s) => s,
                    other => format!("{other:?}"),
                };
                vars.push((var, Err(text)));
            }
        }
        r.expect_end("subscription result")?;
        Ok(SubscriptionResult {
            response: cmd.id,
            object_id,
            vars,
        })
    }

    /// The value of one variable, if it is there and was read without error.
    pub fn var(&self, id: u8) -> Option<&Value> {
        self.vars
            .iter()
            .find(|(v, _)| *v == id)
            .and_then(|(_, r)| r.as_ref().ok())
    }
}

/// A bounds-checked big-endian reader.
#[derive(Debug, Clone)]
pub struct Reader<'a> {
    buf: &'a [u8],
    pos: usize,
    /// Offset of `buf[0]` in the whole input, so errors point at the right byte.
    base: usize,
}

impl<'a> Reader<'a> {
    pub fn new(buf: &'a [u8]) -> Self {
        Reader::at(buf, 0)
    }

    /// A reader whose error offsets are shifted by `base`.
    pub fn at(buf: &'a [u8], base: usize) -> Self {
        Reader { buf, pos: 0, base }
    }

    pub fn is_empty(&self) -> bool {
        self.pos >= self.buf.len()
    }

    pub fn remaining(&self) -> usize {
        self.buf.len() - self.pos
    }

    fn err(&self, message: impl Into<String>) -> CodecError {
        CodecError {
            offset: self.base + self.pos,
            message: message.into(),
        }
    }

    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8]> {
        if self.remaining() < n {
            return Err(self.err(format!(
                "expected {n} bytes of {what}, only {} left",
                self.remaining()
            )));
        }
        let s = &self.buf[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }

    pub fn u8(&mut self) -> Result<u8> {
        Ok(self.take(1, "ubyte")?[0])
    }

    pub fn i32(&mut self) -> Result<i32> {
        let b = self.take(4, "int")?;
        Ok(i32::from_be_bytes([b[0], b[1], b[2], b[3]]))
    }

    pub fn f64(&mut self) -> Result<f64> {
        let b = self.take(8, "double")?;
        let mut a = [0u8; 8];
        a.copy_from_slice(b);
        Ok(f64::from_be_bytes(a))
    }

    /// A count of items each at least `min_item` bytes long; rejecting counts
    /// the remaining bytes cannot hold keeps corrupt input from allocating.
    fn count(&mut self, what: &str, min_item: usize) -> Result<usize> {
        let at = self.pos;
        let n = self.i32()?;
        if n < 0 {
            self.pos = at;
            return Err(self.err(format!("negative {what} {n}")));
        }
        let n = n as usize;
        if n.saturating_mul(min_item) > self.remaining() {
            self.pos = at;
            return Err(self.err(format!(
                "{what} {n} needs at least {} bytes, only {} left",
                n.saturating_mul(min_item),
                self.remaining() - 4
            )));
        }
        Ok(n)
    }

    /// A raw (untyped) string.
    pub fn string(&mut self) -> Result<String> {
        let n = self.count("string length", 1)?;
        let at = self.pos;
        let bytes = self.take(n, "string")?;
        String::from_utf8(bytes.to_vec()).map_err(|e| CodecError {
            offset: self.base + at + e.utf8_error().valid_up_to(),
            message: "string is not valid UTF-8".into(),
        })
    }

    /// A raw (untyped) string list.
    pub fn string_list(&mut self) -> Result<Vec<String>> {
        let n = self.count("string list length", 4)?;
        (0..n).map(|_| self.string()).collect()
    }

    /// A typed value (tag, then value).
    pub fn value(&mut self) -> Result<Value> {
        self.value_nested(0)
    }

    fn value_nested(&mut self, depth: usize) -> Result<Value> {
        let at = self.pos;
        let t = self.u8()?;
        Ok(match t {
            tag::UBYTE => Value::UByte(self.u8()?),
            tag::BYTE => Value::Byte(self.u8()? as i8),
            tag::INTEGER => Value::Int(self.i32()?),
            tag::DOUBLE => Value::Double(self.f64()?),
            tag::STRING => Value::String(self.string()?),
            tag::STRING_LIST => Value::StringList(self.string_list()?),
            tag::DOUBLE_LIST => {
                let n = self.count("double list length", 8)?;
                Value::DoubleList((0..n).map(|_| self.f64()).collect::<Result<_>>()?)
            }
            tag::COMPOUND => {
                if depth >= MAX_NESTING {
                    self.pos = at;
                    return Err(
                        self.err(format!("compound nested deeper than {MAX_NESTING} levels"))
                    );
                }
                // Every item is at least a tag and one byte.
                let n = self.count("compound item count", 2)?;
                let mut items = Vec::with_capacity(n);
                for _ in 0..n {
                    items.push(self.value_nested(depth + 1)?);
                }
                Value::Compound(items)
            }
            tag::POSITION_2D => Value::Position2D(self.f64()?, self.f64()?),
            tag::POSITION_LON_LAT => Value::LonLat(self.f64()?, self.f64()?),
            tag::POSITION_3D => Value::Position3D(self.f64()?, self.f64()?, self.f64()?),
            tag::POSITION_LON_LAT_ALT => Value::LonLatAlt(self.f64()?, self.f64()?, self.f64()?),
            tag::POSITION_ROADMAP => Value::Roadmap(self.string()?, self.f64()?, self.u8()?),
            tag::POLYGON => {
                let short = self.u8()? as usize;
                let n = if short > 0 {
                    short
                } else {
                    self.count("polygon point count", 16)?
                };
                if n.saturating_mul(16) > self.remaining() {
                    return Err(self.err(format!("polygon of {n} points is truncated")));
                }
                let mut points = Vec::with_capacity(n);
                for _ in 0..n {
                    points.push((self.f64()?, self.f64()?));
                }
                Value::Polygon(points)
            }
            tag::COLOR => {
                let b = self.take(4, "color")?;
                Value::Color([b[0], b[1], b[2], b[3]])
            }
            other => {
                self.pos = at;
                return Err(self.err(format!("unknown type tag 0x{other:02x}")));
            }
        })
    }

    /// A typed value that must carry the given tag.
    pub fn typed(&mut self, expected: u8) -> Result<Value> {
        let at = self.pos;
        let v = self.value()?;
        if v.tag() != expected {
            self.pos = at;
            return Err(self.err(format!(
                "expected a {}, found a {}",
                tag_name(expected),
                v.type_name()
            )));
        }
        Ok(v)
    }

    /// One framed command (short or extended length form).
    pub fn command(&mut self) -> Result<RawCommand<'a>> {
        let start = self.pos;
        let short = self.u8()? as usize;
        let (len, header) = if short > 0 {
            (short, 1)
        } else {
            let n = self.i32()?;
            if n < 0 {
                self.pos = start;
                return Err(self.err(format!("negative extended command length {n}")));
            }
            (n as usize, 5)
        };
        if len < header + 1 {
            self.pos = start;
            return Err(self.err(format!(
                "command length {len} is too short for its {header}-byte length field and id"
            )));
        }
        if len > self.buf.len() - start {
            self.pos = start;
            return Err(self.err(format!(
                "command announces {len} bytes, only {} left",
                self.buf.len() - start
            )));
        }
        let id = self.u8()?;
        let content_offset = self.base + self.pos;
        let content = &self.buf[self.pos..start + len];
        self.pos = start + len;
        Ok(RawCommand {
            id,
            content,
            content_offset,
        })
    }

    /// Fails unless everything was consumed.
    pub fn expect_end(&self, what: &str) -> Result<()> {
        if self.is_empty() {
            Ok(())
        } else {
            Err(self.err(format!(
                "{} unexpected bytes after the {what}",
                self.remaining()
            )))
        }
    }
}
