//! TLS round trip: a learner with a certificate signed by a test CA, a
//! worker and `status` that trust that CA; a plain-text client gets nowhere.

mod common;

use std::path::Path;
use std::process::Command;
use std::time::Duration;

use common::*;

fn openssl(dir: &Path, args: &[&str]) {
    let out = Command::new("openssl")
        .args(args)
        .current_dir(dir)
        .output()
        .expect("openssl must be installed for the TLS test (Debian package openssl)");
    assert!(
        out.status.success(),
        "openssl {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

fn make_certs(dir: &Path) {
    openssl(
        dir,
        &[
            "req",
            "-x509",
            "-newkey",
            "rsa:2048",
            "-nodes",
            "-keyout",
            "ca.key",
            "-out",
            "ca.pem",
            "-days",
            "2",
            "-subj",
            "/CN=greenwave test CA",
        ],
    );
    openssl(
        dir,
        &[
            "req",
            "-newkey",
            "rsa:2048",
            "-nodes",
            "-keyout",
            "server.key",
            "-out",
            "server.csr",
            "-subj",
            "/CN=localhost",
        ],
    );
    std::fs::write(
        dir.join("san.ext"),
        "subjectAltName=DNS:localhost,IP:127.0.0.1\n",
    )
    .unwrap();
    openssl(
        dir,
        &[
            "x509",
            "-req",
            "-in",
            "server.csr",
            "-CA",
            "ca.pem",
            "-CAkey",
            "ca.key",
            "-CAcreateserial",
            "-out",
            "server.pem",
            "-days",
            "2",
            "-extfile",
            "san.ext",
        ],
    );
}

#[test]
fn workers_and_status_reach_a_tls_learner() {
    let dir = tempfile::tempdir().unwrap();
    make_certs(dir.path());
    let (cert, key, ca) = (
        dir.path().join("server.pem"),
        dir.path().join("server.key"),
        dir.path().join("ca.pem"),
    );
    let learner = start_learner(
        &dir.path().join("state"),
        "127.0.0.1:0",
        &[
            "--tls-cert",
            cert.to_str().unwrap(),
            "--tls-key",
            key.to_str().unwrap(),
        ],
    );
    let port = learner.addr.rsplit(':').next().unwrap().to_string();
    let url = format!("https://localhost:{port}");
    let ca_arg = ca.to_str().unwrap();

    let s = status_with(&url, &["--tls-ca", ca_arg]).expect("status over TLS");
    assert_eq!(s["scenario"], "network-a");
    // Plain HTTP/2 against a TLS server fails.
    assert!(
        status(&format!("http://127.0.0.1:{port}")).is_none(),
        "plain text must not work against TLS"
    );

    let _w = start_worker_with(
        &url,
        "tls-worker",
        dir.path().join("w.log"),
        &["--tls-ca", ca_arg],
    );
    let s = wait_for_with(
        &url,
        &["--tls-ca", ca_arg],
        Duration::from_secs(120),
        "the TLS worker to complete an episode",
        |s| worker_named(s, "tls-worker").is_some_and(|w| w["episodes"].as_u64() >= Some(1)),
    );
    assert!(u(&s, "transitions_received") >= 30);
}
