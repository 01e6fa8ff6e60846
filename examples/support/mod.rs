//! What the benchmark programs share: the release binary next to them, and a
//! learner process started on loopback.

#![allow(dead_code)]

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};

/// The `greenwave` binary of the same build (target/release/greenwave).
pub fn greenwave() -> PathBuf {
    let exe = std::env::current_exe().expect("own path");
    let bin = exe
        .parent()
        .and_then(Path::parent)
        .expect("target dir")
        .join("greenwave");
    assert!(
        bin.exists(),
        "{} missing: run `cargo build --release` first",
        bin.display()
    );
    bin
}

/// Starts a learner on network-a and returns it with its gRPC URL once it listens.
pub fn start_learner(state: &Path, listen: &str, extra: &[String]) -> (Child, String) {
    let mut child = Command::new(greenwave())
        .args(["learner", "--scenario", "network-a", "--listen", listen])
        .arg("--state-dir")
        .arg(state)
        .args(extra)
        .env("RUST_LOG", "warn")
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .expect("start learner");
    let mut reader = BufReader::new(child.stdout.take().unwrap());
    let mut line = String::new();
    let addr = loop {
        line.clear();
        assert!(
            reader.read_line(&mut line).unwrap() > 0,
            "learner exited before listening"
        );
        if let Some(a) = line.trim().strip_prefix("greenwave learner listening on ") {
            break a.to_string();
        }
    };
    // Keep draining its stdout so it never blocks on a full pipe.
    std::thread::spawn(move || for _ in reader.lines() {});
    (child, format!("http://{addr}"))
}
