//! Helpers for end-to-end tests: real learner and worker processes on
//! loopback, killed when the test ends.

#![allow(dead_code)]

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

pub fn exe() -> &'static str {
    env!("CARGO_BIN_EXE_greenwave")
}

/// A child process killed (SIGKILL) on drop.
pub struct Proc {
    pub child: Child,
}

impl Proc {
    pub fn kill9(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }

    pub fn terminate(&mut self) -> std::process::ExitStatus {
        unsafe {
            libc::kill(self.child.id() as i32, libc::SIGTERM);
        }
        let until = Instant::now() + Duration::from_secs(60);
        while Instant::now() < until {
            if let Ok(Some(s)) = self.child.try_wait() {
                return s;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        panic!("process did not stop within 60 s of SIGTERM");
    }

    pub fn running(&mut self) -> bool {
        matches!(self.child.try_wait(), Ok(None))
    }
}

impl Drop for Proc {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

pub struct Learner {
    pub proc: Proc,
    pub addr: String,
}

impl Learner {
    pub fn url(&self) -> String {
        format!("http://{}", self.addr)
    }
}

/// Starts `greenwave learner` and waits until it listens.
pub fn start_learner(state_dir: &Path, listen: &str, extra: &[&str]) -> Learner {
    let log = std::fs::File::create(state_dir.with_extension("learner.log")).unwrap();
    let mut child = Command::new(exe())
        .args([
            "learner",
            "--scenario",
            "network-a",
            "--listen",
            listen,
            "--state-dir",
        ])
        .arg(state_dir)
        .args(extra)
        .env("RUST_LOG", "info")
        .stdout(Stdio::piped())
        .stderr(log)
        .spawn()
        .expect("start learner");
    let stdout = child.stdout.take().unwrap();
    let mut reader = BufReader::new(stdout);
    let mut line = String::new();
    let addr = loop {
        line.clear();
        assert!(
            reader.read_line(&mut line).unwrap() > 0,
            "learner exited before listening; see {}",
            state_dir.with_extension("learner.log").display()
        );
        if let Some(a) = line.trim().strip_prefix("greenwave learner listening on ") {
            break a.to_string();
        }
    };
    std::thread::spawn(move || for _ in reader.lines() {});
    Learner {
        proc: Proc { child },
        addr,
    }
}

pub fn start_worker(url: &str, name: &str, log: PathBuf) -> Proc {
    let log = std::fs::File::create(log).unwrap();
    Proc {
        child: Command::new(exe())
            .args(["worker", "--learner", url, "--name", name])
            .env("RUST_LOG", "info")
            .stdout(Stdio::null())
            .stderr(log)
            .spawn()
            .expect("start worker"),
    }
}

/// `greenwave status --json`, or None while the learner does not answer.
pub fn status(url: &str) -> Option<serde_json::Value> {
    let out = Command::new(exe())
        .args(["status", "--learner", url, "--json"])
        .output()
        .ok()?;
    if !out.status.success() {
        return None;
    }
    serde_json::from_slice(&out.stdout).ok()
}

/// Polls the status until `pred` holds; panics with the last status after `timeout`.
pub fn wait_for(
    url: &str,
    timeout: Duration,
    what: &str,
    pred: impl Fn(&serde_json::Value) -> bool,
) -> serde_json::Value {
    let start = Instant::now();
    let mut last = None;
    while start.elapsed() < timeout {
        if let Some(s) = status(url) {
            if pred(&s) {
                return s;
            }
            last = Some(s);
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    panic!("timed out after {timeout:?} waiting for {what}; last status: {last:#?}");
}

pub fn u(v: &serde_json::Value, key: &str) -> u64 {
    v[key]
        .as_u64()
        .unwrap_or_else(|| panic!("status field {key} missing or not a number: {v}"))
}

pub fn worker_named<'a>(v: &'a serde_json::Value, name: &str) -> Option<&'a serde_json::Value> {
    v["workers"].as_array()?.iter().find(|w| w["name"] == name)
}
