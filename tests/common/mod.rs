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
    start_worker_with(url, name, log, &[])
}

/// `start_worker` with extra flags (`--token-file F`, `--tls-ca F`, ...).
pub fn start_worker_with(url: &str, name: &str, log: PathBuf, extra: &[&str]) -> Proc {
    let log = std::fs::File::create(log).unwrap();
    Proc {
        child: Command::new(exe())
            .args(["worker", "--learner", url, "--name", name])
            .args(extra)
            .env("RUST_LOG", "info")
            .stdout(Stdio::null())
            .stderr(log)
            .spawn()
            .expect("start worker"),
    }
}

/// `greenwave status --json`, or None while the learner does not answer.
pub fn status(url: &str) -> Option<serde_json::Value> {
    status_with(url, &[])
}

/// `status` with extra flags (`--token-file F`, `--tls-ca F`, ...).
pub fn status_with(url: &str, extra: &[&str]) -> Option<serde_json::Value> {
    let out = Command::new(exe())
        .args(["status", "--learner", url, "--json"])
        .args(extra)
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
    wait_for_with(url, &[], timeout, what, pred)
}

/// `wait_for` with extra flags for `status`.
pub fn wait_for_with(
    url: &str,
    extra: &[&str],
    timeout: Duration,
    what: &str,
    pred: impl Fn(&serde_json::Value) -> bool,
) -> serde_json::Value {
    let start = Instant::now();
    let mut last = None;
    while start.elapsed() < timeout {
        if let Some(s) = status_with(url, extra) {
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

/// Debian's Chromium (or `$GREENWAVE_CHROMIUM`), for the browser tests.
pub fn chromium() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("GREENWAVE_CHROMIUM") {
        return Some(PathBuf::from(p));
    }
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .flat_map(|d| [d.join("chromium"), d.join("chromium-browser")])
        .find(|p| p.is_file())
}

/// Chromium for a browser check, or `None` (with a note) to skip it where
/// Chromium is missing; under CI a missing Chromium fails the test.
pub fn chromium_or_skip() -> Option<PathBuf> {
    let found = chromium();
    if found.is_none() {
        if in_ci() {
            panic!("chromium is not installed (CI=true); run scripts/setup-chromium");
        }
        eprintln!(
            "skipping the browser check: chromium is not installed (run scripts/setup-chromium)"
        );
    }
    found
}

/// Under CI a missing tool fails the test instead of skipping it.
pub fn in_ci() -> bool {
    std::env::var("CI").is_ok_and(|v| v == "true")
}

/// Loads `url` in headless Chromium and returns the DOM after the load event
/// (and, with `virtual_time_ms`, after the page's scripts ran that long).
pub fn dump_dom(
    chromium: &Path,
    url: &str,
    profile: &Path,
    virtual_time_ms: Option<u32>,
) -> String {
    let mut cmd = Command::new(chromium);
    cmd.args([
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
    ]);
    if let Some(ms) = virtual_time_ms {
        cmd.arg(format!("--virtual-time-budget={ms}"));
    }
    let mut child = cmd
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg("--dump-dom")
        .arg(url)
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("starting chromium");
    // The DOM can hold inlined figures, far more than a pipe buffers: read
    // it while the browser writes, or both wait on each other.
    let mut stdout = child.stdout.take().expect("piped");
    let reader = std::thread::spawn(move || {
        let mut text = String::new();
        std::io::Read::read_to_string(&mut stdout, &mut text).map(|_| text)
    });
    // A browser that hangs must not hang the suite.
    let deadline = Instant::now() + Duration::from_secs(120);
    while child.try_wait().expect("waiting for chromium").is_none() {
        if Instant::now() > deadline {
            let _ = child.kill();
            let _ = child.wait();
            panic!("chromium did not finish loading {url} in 120 s");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    let status = child.wait().expect("waiting for chromium");
    assert!(status.success(), "chromium failed: {status}");
    reader
        .join()
        .expect("reader thread")
        .expect("reading chromium's output")
}
