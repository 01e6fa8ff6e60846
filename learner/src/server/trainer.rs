//! The training thread: samples the replay buffer (or hands fresh
//! transitions to an algorithm that observes them), updates, publishes
//! every K updates, checkpoints every few seconds and once more at shutdown.

use std::sync::Arc;
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use anyhow::{bail, Context, Result};
use rand::SeedableRng;

use crate::algo::Algorithm;
use crate::server::config::LearnerConfig;
use crate::server::shared::{Published, Shared};
use crate::server::store::Checkpoint;

/// Policy versions reserved in the store at a time. A version is on disk
/// before any worker sees it, so a learner killed before its next flush
/// still never reuses one on restart; reserving a block costs one flush per
/// block instead of one per publish.
const POLICY_VERSION_BLOCK: u64 = 64;

/// Sends a new policy version to every worker; `reserved` is the highest
/// version recorded (and flushed) in the store so far.
fn publish(shared: &Shared, algo: &dyn Algorithm, version: u64, reserved: &mut u64) -> Result<()> {
    let bytes = algo.policy_bytes()?;
    if version > *reserved {
        *reserved = version + POLICY_VERSION_BLOCK;
        shared.store.note_policy_version(*reserved)?;
        shared.store.flush()?;
    }
    shared.policy.send_replace(Arc::new(Published {
        version,
        algo: algo.algo(),
        bytes,
    }));
    Ok(())
}

fn checkpoint(shared: &Shared, algo: &dyn Algorithm) -> Result<()> {
    let counters = shared.lock().counters.clone();
    shared.store.save_checkpoint(&Checkpoint {
        counters,
        algo_state: algo.save_state()?,
    })
}

/// Starts the training thread on `algo`; it runs until `shared.shutdown` fires.
pub(super) fn spawn(
    shared: Arc<Shared>,
    algo: Box<dyn Algorithm>,
    cfg: LearnerConfig,
) -> Result<JoinHandle<Result<()>>> {
    std::thread::Builder::new()
        .name("greenwave-train".into())
        .spawn(move || train_loop(&shared, algo, &cfg))
        .context("starting the training thread")
}

/// Waits for the training thread (after the shutdown signal) and passes on its error.
pub(super) async fn join(trainer: JoinHandle<Result<()>>) -> Result<()> {
    let joined = tokio::task::spawn_blocking(move || trainer.join()).await?;
    match joined {
        Ok(r) => r,
        Err(_) => bail!("the training thread panicked"),
    }
}

/// Trains while transitions arrive: sample, update, publish every K updates,
/// checkpoint every few seconds and once more at shutdown.
fn train_loop(shared: &Shared, mut algo: Box<dyn Algorithm>, cfg: &LearnerConfig) -> Result<()> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(cfg.ddpg.seed ^ 0x5eed);
    let shutdown = shared.shutdown.subscribe();
    let mut last_checkpoint = Instant::now();
    let mut dirty = false;
    let mut reserved = 0;
    let idle = Duration::from_millis(5);
    while !*shutdown.borrow() {
        let (episodes, acked, steps) = {
            let st = shared.lock();
            (
                st.episodes_completed,
                st.transitions_acknowledged,
                st.counters.learner_steps,
            )
        };
        let gamma = cfg.gamma_schedule().gamma(episodes);
        shared.lock().gamma = gamma;
        if algo.observes() {
            let fresh =
                std::mem::take(&mut *shared.observed.lock().unwrap_or_else(|e| e.into_inner()));
            if !fresh.is_empty() {
                algo.set_episodes_completed(episodes);
                let stats = algo.observe(&fresh, gamma)?;
                dirty = true;
                let version = {
                    let mut st = shared.lock();
                    st.counters.learner_steps += fresh.len() as u64;
                    st.last_stats = stats;
                    st.counters.policy_version += 1;
                    st.counters.policy_version
                };
                publish(shared, algo.as_ref(), version, &mut reserved)?;
                continue;
            }
        }
        let replay_len = shared
            .replay
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .len();
        let allowed = (acked as f64 * cfg.max_updates_per_transition) as u64;
        if !algo.learns()
            || algo.observes()
            || replay_len < algo.warmup().max(algo.batch_size())
            || steps >= allowed
        {
            if dirty && last_checkpoint.elapsed().as_secs_f64() >= cfg.checkpoint_every_s {
                checkpoint(shared, algo.as_ref())?;
                last_checkpoint = Instant::now();
                dirty = false;
            }
            std::thread::sleep(idle);
            continue;
        }
        let batch = shared
            .replay
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .sample(algo.batch_size(), &mut rng);
        let stats = algo.update(&batch, gamma)?;
        dirty = true;
        let publish = {
            let mut st = shared.lock();
            st.counters.learner_steps += 1;
            st.last_stats = stats;
            if st
                .counters
                .learner_steps
                .is_multiple_of(algo.updates_per_policy().max(1))
            {
                st.counters.policy_version += 1;
                Some(st.counters.policy_version)
            } else {
                None
            }
        };
        if let Some(version) = publish {
            self::publish(shared, algo.as_ref(), version, &mut reserved)?;
        }
        if last_checkpoint.elapsed().as_secs_f64() >= cfg.checkpoint_every_s {
            checkpoint(shared, algo.as_ref())?;
            last_checkpoint = Instant::now();
            dirty = false;
        }
    }
    checkpoint(shared, algo.as_ref())?;
    shared.store.flush()?;
    Ok(())
}
