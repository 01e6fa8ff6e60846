//! A misbehaving client floods the learner with malformed, oversized and
//! NaN batches while two honest workers train: every bad batch is refused,
//! and the honest workers keep training.

mod common;

use std::time::{Duration, Instant};

use common::*;
use proto::learner_client::LearnerClient;
use proto::{JoinRequest, Transition, TransitionBatch};
use tokio_stream::StreamExt;

#[test]
fn a_flooding_client_is_refused_while_two_honest_workers_train() {
    let dir = tempfile::tempdir().unwrap();
    let learner = start_learner(&dir.path().join("state"), "127.0.0.1:0", &[]);
    let url = learner.url();
    let _w1 = start_worker(&url, "honest-1", dir.path().join("w1.log"));
    let _w2 = start_worker(&url, "honest-2", dir.path().join("w2.log"));
    let before = wait_for(
        &url,
        Duration::from_secs(120),
        "both honest workers to train",
        |s| {
            ["honest-1", "honest-2"]
                .iter()
                .all(|n| worker_named(s, n).is_some_and(|w| w["episodes"].as_u64() >= Some(1)))
        },
    );

    let rt = tokio::runtime::Runtime::new().unwrap();
    let (sent, refused) = rt.block_on(async {
        let mut c = LearnerClient::connect(url.clone())
            .await
            .unwrap()
            .max_encoding_message_size(64 << 20);
        let id = c
            .join(JoinRequest {
                name: "flood".into(),
                previous_id: 0,
                ..Default::default()
            })
            .await
            .unwrap()
            .into_inner()
            .worker_id;
        let good = Transition {
            state: vec![1.0; 8],
            action: vec![1.0; 2],
            reward: vec![0.0; 8],
            next_state: vec![1.0; 8],
            ..Default::default()
        };
        let (mut sent, mut refused) = (0u32, 0u32);
        let start = Instant::now();
        let mut k = 0u64;
        while start.elapsed() < Duration::from_secs(3) {
            k += 1;
            let mut t = good.clone();
            let batch_worker = match k % 4 {
                0 => {
                    t.state.truncate(3);
                    id
                }
                1 => {
                    t.reward[0] = f32::NAN;
                    id
                }
                2 => {
                    t.next_state = vec![1.0; 5 << 20];
                    id
                }
                _ => 4242,
            };
            let batch = TransitionBatch {
                worker_id: batch_worker,
                batch_seq: k,
                transitions: vec![t],
                ..Default::default()
            };
            sent += 1;
            let reply = match c.push_transitions(tokio_stream::iter(vec![batch])).await {
                Ok(r) => r.into_inner().next().await,
                Err(e) => Some(Err(e)),
            };
            match reply {
                Some(Err(_)) => refused += 1,
                Some(Ok(a)) => panic!("a bad batch was acknowledged: {a:?}"),
                None => panic!("the stream closed without an answer"),
            }
        }
        (sent, refused)
    });
    assert_eq!(sent, refused, "every bad batch refused");
    assert!(sent >= 20, "the flood sent {sent} batches");

    let after = wait_for(
        &url,
        Duration::from_secs(120),
        "the honest workers to keep training",
        |s| {
            ["honest-1", "honest-2"].iter().all(|n| {
                let was = worker_named(&before, n).unwrap()["episodes"]
                    .as_u64()
                    .unwrap();
                worker_named(s, n).is_some_and(|w| w["episodes"].as_u64() >= Some(was + 2))
            })
        },
    );
    assert!(
        u(&after, "requests_rejected") >= u64::from(sent) / 2,
        "refusals counted: {after}"
    );
    assert!(u(&after, "transitions_rejected") >= 1);
    // Nothing of the flood was stored.
    assert!(worker_named(&after, "flood").is_some_and(|w| w["transitions"] == 0));
}
