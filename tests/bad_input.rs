//! Bad input from the network is refused with a status that says what was
//! wrong, counted, and never stops training or reaches the buffer.

mod common;

use std::time::Duration;

use common::*;
use proto::learner_client::LearnerClient;
use proto::{JoinRequest, NextEpisodeRequest, StatusRequest, Transition, TransitionBatch};
use tokio_stream::StreamExt;

fn transition(n_det: usize, n_act: usize) -> Transition {
    Transition {
        state: vec![1.0; n_det],
        action: vec![1.0; n_act],
        reward: vec![0.0; n_det],
        next_state: vec![1.0; n_det],
        done: false,
        step: 0,
        baseline_state: vec![1.0; n_det],
        baseline_next_state: vec![1.0; n_det],
    }
}

async fn push_one(
    client: &mut LearnerClient<tonic::transport::Channel>,
    batch: TransitionBatch,
) -> Result<u32, tonic::Status> {
    let mut acks = client
        .push_transitions(tokio_stream::iter(vec![batch]))
        .await?
        .into_inner();
    match acks.next().await {
        Some(Ok(a)) => Ok(a.stored),
        Some(Err(s)) => Err(s),
        None => Err(tonic::Status::unknown("stream closed without an ack")),
    }
}

#[test]
fn malformed_transitions_unknown_workers_and_oversized_messages_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let learner = start_learner(&dir.path().join("state"), "127.0.0.1:0", &[]);
    let url = learner.url();
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let mut c = LearnerClient::connect(url.clone())
            .await
            .unwrap()
            .max_encoding_message_size(64 << 20);
        let join = c
            .join(JoinRequest {
                name: "probe".into(),
                previous_id: 0,
                ..Default::default()
            })
            .await
            .unwrap()
            .into_inner();
        let id = join.worker_id;
        let cfg = join.config.unwrap();
        let (nd, na) = (cfg.n_detectors as usize, cfg.n_actions as usize);
        assert_eq!(
            (nd, na),
            (8, 2),
            "network-a: 8 detectors, 2 controlled phases"
        );

        let good = TransitionBatch {
            worker_id: id,
            batch_seq: 1,
            transitions: vec![transition(nd, na)],
            ..Default::default()
        };
        assert_eq!(push_one(&mut c, good).await.unwrap(), 1);

        let mut short = transition(nd, na);
        short.state.pop();
        let e = push_one(
            &mut c,
            TransitionBatch {
                worker_id: id,
                batch_seq: 2,
                transitions: vec![short],
                ..Default::default()
            },
        )
        .await
        .unwrap_err();
        assert_eq!(e.code(), tonic::Code::InvalidArgument);
        assert!(
            e.message().contains("state") && e.message().contains("expected 8"),
            "{}",
            e.message()
        );

        let mut nan = transition(nd, na);
        nan.reward[3] = f32::NAN;
        let e = push_one(
            &mut c,
            TransitionBatch {
                worker_id: id,
                batch_seq: 3,
                transitions: vec![nan],
                ..Default::default()
            },
        )
        .await
        .unwrap_err();
        assert_eq!(e.code(), tonic::Code::InvalidArgument);
        assert!(
            e.message().contains("reward") && e.message().contains("finite"),
            "{}",
            e.message()
        );

        let mut inf = transition(nd, na);
        inf.action[0] = f32::INFINITY;
        let e = push_one(
            &mut c,
            TransitionBatch {
                worker_id: id,
                batch_seq: 4,
                transitions: vec![inf],
                ..Default::default()
            },
        )
        .await
        .unwrap_err();
        assert_eq!(e.code(), tonic::Code::InvalidArgument);

        let e = push_one(
            &mut c,
            TransitionBatch {
                worker_id: 999,
                batch_seq: 1,
                transitions: vec![transition(nd, na)],
                ..Default::default()
            },
        )
        .await
        .unwrap_err();
        assert_eq!(e.code(), tonic::Code::NotFound);
        assert!(
            e.message().contains("unknown worker id 999"),
            "{}",
            e.message()
        );
        let e = c
            .next_episode(NextEpisodeRequest { worker_id: 12345 })
            .await
            .unwrap_err();
        assert_eq!(e.code(), tonic::Code::NotFound);

        // Larger than the learner's 16 MiB message limit.
        let huge = Transition {
            state: vec![1.0; 5 << 20],
            ..transition(nd, na)
        };
        let e = push_one(
            &mut c,
            TransitionBatch {
                worker_id: id,
                batch_seq: 5,
                transitions: vec![huge],
                ..Default::default()
            },
        )
        .await
        .unwrap_err();
        assert!(
            matches!(
                e.code(),
                tonic::Code::ResourceExhausted | tonic::Code::OutOfRange | tonic::Code::Internal
            ),
            "oversized: {:?} {}",
            e.code(),
            e.message()
        );

        let s = c
            .get_status(StatusRequest::default())
            .await
            .unwrap()
            .into_inner();
        assert_eq!(
            s.transitions_received, 1,
            "only the good transition is stored"
        );
        assert_eq!(s.replay_size, 1);
        assert!(s.transitions_rejected >= 3, "{s:?}");
        assert!(s.requests_rejected >= 5, "{s:?}");
    });

    // Training still works after all that.
    let _w = start_worker(&url, "honest", dir.path().join("w.log"));
    wait_for(
        &url,
        Duration::from_secs(120),
        "an honest worker to train",
        |s| worker_named(s, "honest").is_some_and(|w| w["episodes"].as_u64() >= Some(2)),
    );
}

/// A `phases` learner (dqn) states its own widths when a worker joins and
/// refuses a transition of the paper's shape, naming the field.
#[test]
fn a_phases_learner_names_its_widths_and_refuses_other_shapes() {
    let dir = tempfile::tempdir().unwrap();
    let learner = start_learner(&dir.path().join("state"), "127.0.0.1:0", &["--algo", "dqn"]);
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let mut c = LearnerClient::connect(learner.url()).await.unwrap();
        let join = c
            .join(JoinRequest {
                name: "probe".into(),
                previous_id: 0,
                ..Default::default()
            })
            .await
            .unwrap()
            .into_inner();
        let cfg = join.config.unwrap();
        assert_eq!(cfg.mode, "phases");
        // network-a: one junction with 2 greens, 12 values per green row.
        assert_eq!((cfg.n_detectors, cfg.n_actions), (24, 1));
        let one = Transition {
            state: vec![0.5; 24],
            action: vec![1.0],
            reward: vec![-3.0],
            next_state: vec![0.5; 24],
            ..Default::default()
        };
        let batch = |seq: u64, t: Transition| TransitionBatch {
            worker_id: join.worker_id,
            batch_seq: seq,
            transitions: vec![t],
            ..Default::default()
        };
        assert_eq!(push_one(&mut c, batch(1, one.clone())).await.unwrap(), 1);
        let e = push_one(&mut c, batch(2, transition(24, 1)))
            .await
            .unwrap_err();
        assert_eq!(e.code(), tonic::Code::InvalidArgument);
        assert!(
            e.message().contains("'reward' has 24 values, expected 1"),
            "{}",
            e.message()
        );
        let s = c
            .get_status(StatusRequest::default())
            .await
            .unwrap()
            .into_inner();
        assert_eq!((s.algo.as_str(), s.transitions_received), ("dqn", 1));
    });
}
