//! The messages greenwave sends and what SUMO answers: TraCI's command and
//! variable ids, the [`Request`] builder, and decoding an answer message
//! against what each command of the request expects.

use std::fmt;

use super::{encode_command, encode_message, put_f64, put_i32, put_string};
use super::{rtype, CodecError, RawCommand, Reader, Result, Status, SubscriptionResult, Value};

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
    /// Lane-area detectors (E2).
    pub const CMD_GET_LANEAREA_VARIABLE: u8 = 0xad;
    pub const CMD_GET_SIM_VARIABLE: u8 = 0xab;
    pub const CMD_SUBSCRIBE_SIM_VARIABLE: u8 = 0xdb;
    pub const RESPONSE_SUBSCRIBE_SIM_VARIABLE: u8 = 0xeb;

    pub const ID_LIST: u8 = 0x00;
    pub const ID_COUNT: u8 = 0x01;
    pub const LAST_STEP_VEHICLE_NUMBER: u8 = 0x10;
    pub const LAST_STEP_MEAN_SPEED: u8 = 0x11;
    pub const LAST_STEP_OCCUPANCY: u8 = 0x13;
    pub const LAST_STEP_VEHICLE_HALTING_NUMBER: u8 = 0x14;
    pub const LAST_STEP_VEHICLE_DATA: u8 = 0x17;
    pub const JAM_LENGTH_VEHICLE: u8 = 0x18;
    pub const JAM_LENGTH_METERS: u8 = 0x19;
    /// E1 aggregates of the last completed detector interval (`period`).
    pub const VAR_LAST_INTERVAL_OCCUPANCY: u8 = 0x27;
    pub const VAR_LAST_INTERVAL_SPEED: u8 = 0x28;
    pub const VAR_LAST_INTERVAL_NUMBER: u8 = 0x29;

    /// Set: the phase to show now, for its program duration.
    pub const TL_PHASE_INDEX: u8 = 0x22;
    /// Set: the remaining duration of the phase shown now.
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
    /// Nothing: a command in front of a `simulationStep` that runs more
    /// than one step, whose status SUMO discards (it resets its output
    /// after every step but the last; the command itself runs).
    Unanswered,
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

    /// A set command put in front of a `simulationStep` that runs more than
    /// one step: SUMO runs it but discards its status ([`Expect::Unanswered`]).
    pub fn set_var_unanswered(
        &mut self,
        cmd: u8,
        var: u8,
        object: &str,
        value: &Value,
    ) -> &mut Self {
        let mut c = vec![var];
        put_string(&mut c, object);
        value.encode(&mut c);
        self.push(cmd, &c, Expect::Unanswered)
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
        if expect == Expect::Unanswered {
            out.push(Answer::Done);
            continue;
        }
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
            Expect::Status | Expect::Unanswered => Answer::Done,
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
