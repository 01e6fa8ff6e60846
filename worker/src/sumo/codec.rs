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

/// TraCI command and variable ids greenwave uses.
pub mod id {
    pub const CMD_GETVERSION: u8 = 0x00;
    pub const CMD_SIMSTEP: u8 = 0x02;
    pub const CMD_SETORDER: u8 = 0x03;
    pub const CMD_CLOSE: u8 = 0x7F;

    pub const CMD_GET_INDUCTIONLOOP_VARIABLE: u8 = 0xa0;
    pub const CMD_SUBSCRIBE_INDUCTIONLOOP_VARIABLE: u8 = 0xd0;
    pub const RESPONSE_SUBSCRIBE_INDUCTIONLOOP_VARIABLE: u8 = 0xe0;
    pub const CMD_GET_TL_VARIABLE: u8 = 0xa2;
    pub const CMD_SET_TL_VARIABLE: u8 = 0xc2;
    pub const CMD_SUBSCRIBE_TL_VARIABLE: u8 = 0xd2;
    pub const RESPONSE_SUBSCRIBE_TL_VARIABLE: u8 = 0xe2;
    pub const CMD_GET_VEHICLE_VARIABLE: u8 = 0xa4;
    pub const CMD_GET_SIM_VARIABLE: u8 = 0xab;
    pub const CMD_SUBSCRIBE_SIM_VARIABLE: u8 = 0xdb;
    pub const RESPONSE_SUBSCRIBE_SIM_VARIABLE: u8 = 0xeb;

    pub const ID_LIST: u8 = 0x00;
    pub const ID_COUNT: u8 = 0x01;
    pub const LAST_STEP_VEHICLE_NUMBER: u8 = 0x10;
    pub const LAST_STEP_MEAN_SPEED: u8 = 0x11;
    pub const LAST_STEP_OCCUPANCY: u8 = 0x13;
    pub const LAST_STEP_VEHICLE_DATA: u8 = 0x17;
    /// E1 aggregates of the last completed detector interval (`period`).
    pub const VAR_LAST_INTERVAL_OCCUPANCY: u8 = 0x27;
    pub const VAR_LAST_INTERVAL_SPEED: u8 = 0x28;
    pub const VAR_LAST_INTERVAL_NUMBER: u8 = 0x29;

    pub const TL_PHASE_DURATION: u8 = 0x24;
    pub const TL_CURRENT_PHASE: u8 = 0x28;
    pub const TL_CURRENT_PROGRAM: u8 = 0x29;
    /// Get: every program of a traffic light (compound of logics).
    pub const TL_COMPLETE_DEFINITION_RYG: u8 = 0x2b;
    /// Set: one program (a logic compound), replacing the one of that id.
    pub const TL_COMPLETE_PROGRAM_RYG: u8 = 0x2c;
    pub const TL_NEXT_SWITCH: u8 = 0x2d;

    pub const VAR_TIME: u8 = 0x66;
    pub const VAR_LOADED_VEHICLES_NUMBER: u8 = 0x71;
    pub const VAR_DEPARTED_VEHICLES_NUMBER: u8 = 0x73;
    pub const VAR_ARRIVED_VEHICLES_NUMBER: u8 = 0x79;
    pub const VAR_DELTA_T: u8 = 0x7b;
    pub const VAR_MIN_EXPECTED_VEHICLES: u8 = 0x7d;
    pub const VAR_PENDING_VEHICLES: u8 = 0x94;
}

/// What answer a request command gets besides its status.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Expect {
    /// Status only (set, close, setOrder).
    Status,
    /// `getVersion`: a response command with the API version and a name.
    Version,
    /// `simulationStep`: a count, then one subscription result per object.
    Step,
    /// A variable query: a response command (id + 0x10) with one value.
    Get,
    /// A subscription: its first result (id + 0x10), when variables were named.
    Subscribe { has_vars: bool },
}

/// The decoded answer to one request command.
#[derive(Debug, Clone, PartialEq)]
pub enum Answer {
    Done,
    Version { api: i32, name: String },
    Step(Vec<SubscriptionResult>),
    Value(Value),
    Subscribed(Option<SubscriptionResult>),
}

/// Why an answer could not be used.
#[derive(Debug, Clone, PartialEq)]
pub enum AnswerError {
    /// The bytes are not what the protocol says.
    Framing(CodecError),
    /// SUMO answered a command with an error or "not implemented" status.
    Refused(Status),
}

impl From<CodecError> for AnswerError {
    fn from(e: CodecError) -> Self {
        AnswerError::Framing(e)
    }
}

impl fmt::Display for AnswerError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AnswerError::Framing(e) => write!(f, "malformed answer {e}"),
            AnswerError::Refused(s) => write!(
                f,
                "command 0x{:02x} refused ({}): {}",
                s.command,
                match s.result {
                    rtype::NOT_IMPLEMENTED => "not implemented",
                    rtype::ERR => "error",
                    _ => "unknown result code",
                },
                s.description
            ),
        }
    }
}

/// A request: encoded commands and what each expects back.
#[derive(Debug, Clone, Default)]
pub struct Request {
    body: Vec<u8>,
    expects: Vec<(u8, Expect)>,
}

impl Request {
    pub fn new() -> Self {
        Request::default()
    }

    pub fn is_empty(&self) -> bool {
        self.expects.is_empty()
    }

    /// The command ids and what they expect, in order.
    pub fn expects(&self) -> &[(u8, Expect)] {
        &self.expects
    }

    fn push(&mut self, id: u8, content: &[u8], expect: Expect) -> &mut Self {
        encode_command(&mut self.body, id, content);
        self.expects.push((id, expect));
        self
    }

    pub fn get_version(&mut self) -> &mut Self {
        self.push(id::CMD_GETVERSION, &[], Expect::Version)
    }

    /// One simulation step when `target` is 0, else up to `target` seconds.
    pub fn simulation_step(&mut self, target: f64) -> &mut Self {
        let mut c = Vec::with_capacity(8);
        put_f64(&mut c, target);
        self.push(id::CMD_SIMSTEP, &c, Expect::Step)
    }

    pub fn set_order(&mut self, order: i32) -> &mut Self {
        let mut c = Vec::with_capacity(4);
        put_i32(&mut c, order);
        self.push(id::CMD_SETORDER, &c, Expect::Status)
    }

    pub fn close(&mut self) -> &mut Self {
        self.push(id::CMD_CLOSE, &[], Expect::Status)
    }

    pub fn get_var(&mut self, cmd: u8, var: u8, object: &str) -> &mut Self {
        let mut c = vec![var];
        put_string(&mut c, object);
        self.push(cmd, &c, Expect::Get)
    }

    pub fn set_var(&mut self, cmd: u8, var: u8, object: &str, value: &Value) -> &mut Self {
        let mut c = vec![var];
        put_string(&mut c, object);
        value.encode(&mut c);
        self.push(cmd, &c, Expect::Status)
    }

    /// Subscribes `object` to `vars` for [begin, end] (SUMO's time range).
    pub fn subscribe(
        &mut self,
        cmd: u8,
        begin: f64,
        end: f64,
        object: &str,
        vars: &[u8],
    ) -> &mut Self {
        let mut c = Vec::with_capacity(21 + object.len() + vars.len());
        put_f64(&mut c, begin);
        put_f64(&mut c, end);
        put_string(&mut c, object);
        c.push(vars.len().min(255) as u8);
        c.extend_from_slice(&vars[..vars.len().min(255)]);
        self.push(
            cmd,
            &c,
            Expect::Subscribe {
                has_vars: !vars.is_empty(),
            },
        )
    }

    /// The whole message, 4-byte length first.
    pub fn to_message(&self) -> Vec<u8> {
        encode_message(&self.body)
    }
}

/// Decodes the body of SUMO's answer message (without the 4-byte header) to
/// the request whose commands expected `expects`, in order.
pub fn decode_answers(body: &[u8], expects: &[(u8, Expect)]) -> Result<Vec<Answer>, AnswerError> {
    // Offsets count from the start of the whole message.
    let mut r = Reader::at(body, 4);
    let mut out = Vec::with_capacity(expects.len());
    for &(cmd, expect) in expects {
        let raw = r.command()?;
        let status = Status::decode(&raw)?;
        if raw.id != cmd {
            return Err(AnswerError::Framing(CodecError {
                offset: raw.content_offset.saturating_sub(1),
                message: format!(
                    "expected the status of command 0x{cmd:02x}, found one for 0x{:02x}",
                    raw.id
                ),
            }));
        }
        if !status.is_ok() {
            return Err(AnswerError::Refused(status));
        }
        out.push(match expect {
            Expect::Status => Answer::Done,
            Expect::Version => {
                let resp = r.command()?;
                expect_id(&resp, id::CMD_GETVERSION)?;
                let mut c = Reader::at(resp.content, resp.content_offset);
                let api = c.i32()?;
                let name = c.string()?;
                Answer::Version { api, name }
            }
            Expect::Step => {
                let n = r.count("subscription result count", 6)?;
                let mut subs = Vec::with_capacity(n);
                for _ in 0..n {
                    subs.push(SubscriptionResult::decode(&r.command()?)?);
                }
                Answer::Step(subs)
            }
            Expect::Get => {
                let resp = r.command()?;
                expect_id(&resp, cmd.wrapping_add(0x10))?;
                let mut c = Reader::at(resp.content, resp.content_offset);
                let _var = c.u8()?;
                let _object = c.string()?;
                let value = c.value()?;
                c.expect_end("variable value")?;
                Answer::Value(value)
            }
            Expect::Subscribe { has_vars } => {
                if has_vars {
                    let resp = r.command()?;
                    expect_id(&resp, cmd.wrapping_add(0x10))?;
                    Answer::Subscribed(Some(SubscriptionResult::decode(&resp)?))
                } else {
                    Answer::Subscribed(None)
                }
            }
        });
    }
    r.expect_end("last answer")?;
    Ok(out)
}

fn expect_id(cmd: &RawCommand<'_>, expected: u8) -> Result<()> {
    if cmd.id == expected {
        Ok(())
    } else {
        Err(CodecError {
            offset: cmd.content_offset.saturating_sub(1),
            message: format!(
                "expected response command 0x{expected:02x}, found 0x{:02x}",
                cmd.id
            ),
        })
    }
}
