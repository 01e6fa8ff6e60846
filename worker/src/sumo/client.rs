//! A TraCI connection to one SUMO: connecting while SUMO starts, the
//! handshake, one request/answer round trip at a time, time-outs. Starting
//! the SUMO process is [`super::process`]'s.

use std::io::{self, Read, Write};
use std::net::{Ipv4Addr, SocketAddr, TcpListener, TcpStream};
use std::thread;
use std::time::{Duration, Instant};

use super::codec::{self, Answer, AnswerError, Request};

/// TraCI API versions this client speaks. 21 and 22 frame every command
/// greenwave uses the same way (SUMO 1.16 to 1.28 at least); older versions
/// sent simulation time as integer milliseconds.
pub const SUPPORTED_API: std::ops::RangeInclusive<i32> = 20..=22;

/// Why talking to SUMO failed.
#[derive(Debug)]
pub enum TraciError {
    /// SUMO could not be started or reached.
    Start(String),
    /// SUMO went away: the socket closed, or the process exited.
    Exited(String),
    /// No answer within the socket time-out: SUMO hangs or is overloaded.
    Timeout { waited: Duration, during: String },
    /// Reading or writing the socket failed otherwise.
    Io { during: String, source: io::Error },
    /// SUMO's answer does not follow the protocol.
    Framing { during: String, message: String },
    /// SUMO refused a command.
    Refused { during: String, message: String },
    /// SUMO speaks an API version this client does not.
    Version { api: i32, name: String },
}

impl std::fmt::Display for TraciError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            TraciError::Start(m) => write!(f, "could not start SUMO: {m}"),
            TraciError::Exited(m) => write!(f, "SUMO went away: {m}"),
            TraciError::Timeout { waited, during } => write!(
                f,
                "no answer from SUMO within {:.1} s while {during}; SUMO hangs or is overloaded",
                waited.as_secs_f64()
            ),
            TraciError::Io { during, source } => write!(f, "socket error while {during}: {source}"),
            TraciError::Framing { during, message } => {
                write!(f, "TraCI framing error while {during}: {message}")
            }
            TraciError::Refused { during, message } => write!(f, "while {during}: {message}"),
            TraciError::Version { api, name } => write!(
                f,
                "{name} speaks TraCI API version {api}; greenwave supports versions {} to {}",
                SUPPORTED_API.start(),
                SUPPORTED_API.end()
            ),
        }
    }
}

impl std::error::Error for TraciError {}

/// One TCP connection speaking TraCI.
#[derive(Debug)]
pub struct Connection {
    stream: TcpStream,
    /// The per-call socket time-out, kept for error messages.
    timeout: Duration,
    /// Messages exchanged, so tests and benchmarks can check the one
    /// round trip per simulation step.
    round_trips: u64,
    /// Reused receive buffer: a step answer arrives every simulation step.
    buf: Vec<u8>,
}

impl Connection {
    /// Connects to `addr`, retrying until `start_timeout` while SUMO starts
    /// up; `alive` is asked between attempts so a SUMO that died early is
    /// reported at once instead of after the whole time-out.
    pub fn connect(
        addr: SocketAddr,
        start_timeout: Duration,
        io_timeout: Duration,
        mut alive: impl FnMut() -> Result<(), TraciError>,
    ) -> Result<Connection, TraciError> {
        let deadline = Instant::now() + start_timeout;
        let mut wait = Duration::from_millis(10);
        loop {
            alive()?;
            match TcpStream::connect_timeout(&addr, Duration::from_secs(1)) {
                Ok(stream) => {
                    let io = |e| TraciError::Io {
                        during: format!("configuring the socket to {addr}"),
                        source: e,
                    };
                    stream.set_nodelay(true).map_err(io)?;
                    stream.set_read_timeout(Some(io_timeout)).map_err(io)?;
                    stream.set_write_timeout(Some(io_timeout)).map_err(io)?;
                    return Ok(Connection {
                        stream,
                        timeout: io_timeout,
                        round_trips: 0,
                        buf: Vec::with_capacity(4096),
                    });
                }
                Err(e) if Instant::now() >= deadline => {
                    return Err(TraciError::Start(format!(
                        "nothing accepted a TraCI connection on {addr} within {:.0} s (last error: {e})",
                        start_timeout.as_secs_f64()
                    )));
                }
                Err(_) => {
                    thread::sleep(wait);
                    wait = (wait * 2).min(Duration::from_millis(200));
                }
            }
        }
    }

    pub fn round_trips(&self) -> u64 {
        self.round_trips
    }

    /// Sends `request` as one message and decodes the one answer message.
    pub fn exchange(&mut self, request: &Request, during: &str) -> Result<Vec<Answer>, TraciError> {
        let msg = request.to_message();
        self.stream
            .write_all(&msg)
            .map_err(|e| self.io_error(e, during))?;
        self.round_trips += 1;
        let mut header = [0u8; 4];
        self.stream
            .read_exact(&mut header)
            .map_err(|e| self.io_error(e, during))?;
        let len = codec::message_len(header).map_err(|e| TraciError::Framing {
            during: during.into(),
            message: e.to_string(),
        })?;
        self.buf.resize(len - 4, 0);
        let mut buf = std::mem::take(&mut self.buf);
        let read = self.stream.read_exact(&mut buf);
        let result = match read {
            Err(e) => Err(self.io_error(e, during)),
            Ok(()) => codec::decode_answers(&buf, request.expects()).map_err(|e| match e {
                AnswerError::Framing(c) => TraciError::Framing {
                    during: during.into(),
                    message: c.to_string(),
                },
                refused @ AnswerError::Refused(_) => TraciError::Refused {
                    during: during.into(),
                    message: refused.to_string(),
                },
            }),
        };
        self.buf = buf;
        result
    }

    fn io_error(&self, e: io::Error, during: &str) -> TraciError {
        match e.kind() {
            io::ErrorKind::WouldBlock | io::ErrorKind::TimedOut => TraciError::Timeout {
                waited: self.timeout,
                during: during.into(),
            },
            io::ErrorKind::UnexpectedEof
            | io::ErrorKind::ConnectionReset
            | io::ErrorKind::ConnectionAborted
            | io::ErrorKind::BrokenPipe => {
                TraciError::Exited(format!("the TraCI connection closed while {during} ({e})"))
            }
            _ => TraciError::Io {
                during: during.into(),
                source: e,
            },
        }
    }

    /// `getVersion`, rejecting API versions this client does not speak.
    pub fn handshake(&mut self) -> Result<(i32, String), TraciError> {
        let mut req = Request::new();
        req.get_version();
        match self
            .exchange(&req, "asking SUMO for its TraCI version")?
            .pop()
        {
            Some(Answer::Version { api, name }) => {
                if SUPPORTED_API.contains(&api) {
                    Ok((api, name))
                } else {
                    Err(TraciError::Version { api, name })
                }
            }
            other => Err(TraciError::Framing {
                during: "asking SUMO for its TraCI version".into(),
                message: format!("expected a version answer, got {other:?}"),
            }),
        }
    }
}

/// A loopback port nobody listens on right now. Another process may take it
/// before SUMO binds it; the caller retries with a new port when SUMO exits
/// early.
pub fn free_port() -> Result<u16, TraciError> {
    TcpListener::bind((Ipv4Addr::LOCALHOST, 0))
        .and_then(|l| l.local_addr())
        .map(|a| a.port())
        .map_err(|e| TraciError::Start(format!("no free loopback port: {e}")))
}
