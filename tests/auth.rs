//! Bearer tokens: a learner started with a token refuses calls without it
//! (UNAUTHENTICATED, counted, nothing stored), answers health checks
//! without it, and refuses to listen beyond loopback without one.

mod common;

use std::process::Command;
use std::time::Duration;

use common::*;
use proto::learner_client::LearnerClient;
use proto::{JoinRequest, StatusRequest, Transition, TransitionBatch};

#[test]
fn wrong_or_missing_tokens_are_refused_and_nothing_is_stored() {
    let dir = tempfile::tempdir().unwrap();
    let token_file = dir.path().join("token");
    std::fs::write(&token_file, "s3cret-token\n").unwrap();
    let tf = token_file.to_str().unwrap();
    let learner = start_learner(
        &dir.path().join("state"),
        "127.0.0.1:0",
        &["--token-file", tf],
    );
    let url = learner.url();

    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let ch = tonic::transport::Endpoint::from_shared(url.clone())
            .unwrap()
            .connect()
            .await
            .unwrap();
        // Health checks need no token (Kubernetes probes carry none).
        let mut health = tonic_health::pb::health_client::HealthClient::new(ch.clone());
        let h = health
            .check(tonic_health::pb::HealthCheckRequest {
                service: "greenwave.v1.Learner".into(),
            })
            .await
            .expect("health without a token")
            .into_inner();
        assert_eq!(
            h.status,
            tonic_health::pb::health_check_response::ServingStatus::Serving as i32
        );

        let mut bare = LearnerClient::new(ch.clone());
        let e = bare
            .join(JoinRequest {
                name: "intruder".into(),
                previous_id: 0,
                ..Default::default()
            })
            .await
            .unwrap_err();
        assert_eq!(e.code(), tonic::Code::Unauthenticated, "{e:?}");
        assert!(
            e.message().contains("missing bearer token"),
            "{}",
            e.message()
        );
        let t = Transition {
            state: vec![1.0; 8],
            action: vec![1.0; 2],
            reward: vec![0.0; 8],
            next_state: vec![1.0; 8],
            ..Default::default()
        };
        let batch = TransitionBatch {
            worker_id: 1,
            batch_seq: 1,
            transitions: vec![t],
            ..Default::default()
        };
        let e = bare
            .push_transitions(tokio_stream::iter(vec![batch.clone()]))
            .await
            .unwrap_err();
        assert_eq!(e.code(), tonic::Code::Unauthenticated);

        let mut wrong = LearnerClient::with_interceptor(
            ch.clone(),
            proto::auth::SendToken::new(Some("s3cret-tokex")),
        );
        let e = wrong
            .get_status(StatusRequest::default())
            .await
            .unwrap_err();
        assert_eq!(e.code(), tonic::Code::Unauthenticated);
        assert!(e.message().contains("wrong bearer token"));

        let mut right =
            LearnerClient::with_interceptor(ch, proto::auth::SendToken::new(Some("s3cret-token")));
        let s = right
            .get_status(StatusRequest::default())
            .await
            .expect("status with the token")
            .into_inner();
        assert_eq!(
            s.transitions_received, 0,
            "nothing stored from unauthenticated calls"
        );
        assert!(s.workers.is_empty(), "no worker joined without a token");
        assert!(s.unauthenticated >= 3, "refusals counted: {s:?}");
    });

    // The CLI: status without the token fails, with it succeeds.
    let out = Command::new(exe())
        .args(["status", "--learner", &url])
        .env_remove("GREENWAVE_TOKEN")
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("token"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = Command::new(exe())
        .args(["status", "--learner", &url, "--json", "--token-file", tf])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );

    // A worker with the token trains.
    let _w = start_worker_with(
        &url,
        "trusted",
        dir.path().join("w.log"),
        &["--token-file", tf],
    );
    wait_for_with(
        &url,
        &["--token-file", tf],
        Duration::from_secs(120),
        "the trusted worker to complete an episode",
        |v| worker_named(v, "trusted").is_some_and(|w| w["episodes"].as_u64() >= Some(1)),
    );
}

#[test]
fn a_learner_refuses_to_listen_beyond_loopback_without_a_token() {
    let dir = tempfile::tempdir().unwrap();
    let out = Command::new(exe())
        .args([
            "learner",
            "--scenario",
            "network-a",
            "--listen",
            "0.0.0.0:0",
            "--state-dir",
        ])
        .arg(dir.path().join("s"))
        .env_remove("GREENWAVE_TOKEN")
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("needs a token") && err.contains("--insecure"),
        "{err}"
    );
}
