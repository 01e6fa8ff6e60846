//! Bearer-token authentication, shared by the learner (checking) and its
//! clients (sending). Every call but health checks carries
//! `authorization: Bearer <token>`.

use std::path::Path;

use tonic::metadata::{Ascii, MetadataValue};
use tonic::service::Interceptor;
use tonic::{Request, Status};

/// Reads a token from `--token-file`, else `GREENWAVE_TOKEN`; `None` when neither is set.
pub fn load_token(file: Option<&Path>) -> Result<Option<String>, String> {
    let token = match file {
        Some(p) => Some(
            std::fs::read_to_string(p)
                .map_err(|e| format!("--token-file {}: {e}", p.display()))?
                .trim()
                .to_string(),
        ),
        None => std::env::var("GREENWAVE_TOKEN")
            .ok()
            .map(|t| t.trim().to_string()),
    };
    match token {
        Some(t) if t.is_empty() => {
            Err("the token is empty: expected at least one character".into())
        }
        Some(t) if t.chars().any(|c| !c.is_ascii_graphic()) => {
            Err("the token has spaces or non-ASCII characters: expected printable ASCII".into())
        }
        other => Ok(other),
    }
}

/// Adds the bearer token to every outgoing request (no-op without a token).
#[derive(Clone, Default)]
pub struct SendToken {
    header: Option<MetadataValue<Ascii>>,
}

impl SendToken {
    pub fn new(token: Option<&str>) -> SendToken {
        SendToken {
            header: token.map(|t| {
                format!("Bearer {t}")
                    .parse()
                    .expect("validated printable ASCII")
            }),
        }
    }
}

impl Interceptor for SendToken {
    fn call(&mut self, mut req: Request<()>) -> Result<Request<()>, Status> {
        if let Some(h) = &self.header {
            req.metadata_mut().insert("authorization", h.clone());
        }
        Ok(req)
    }
}

/// Compares in time independent of where the first difference is.
pub fn token_matches(expected: &[u8], got: &[u8]) -> bool {
    if expected.len() != got.len() {
        return false;
    }
    expected
        .iter()
        .zip(got)
        .fold(0u8, |acc, (a, b)| acc | (a ^ b))
        == 0
}

/// Checks an incoming request's bearer token against `expected`.
pub fn check(expected: &str, req: &Request<()>) -> Result<(), Status> {
    let Some(v) = req.metadata().get("authorization") else {
        return Err(Status::unauthenticated(
            "missing bearer token: send 'authorization: Bearer <token>'",
        ));
    };
    let got = v.as_bytes();
    let got = got.strip_prefix(b"Bearer ").unwrap_or(b"");
    if token_matches(expected.as_bytes(), got) {
        Ok(())
    } else {
        Err(Status::unauthenticated("wrong bearer token"))
    }
}
