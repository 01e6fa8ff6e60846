//! The learner process: resume from the state directory, start the training
//! thread, serve gRPC (greenwave's service behind the token check, standard
//! health and reflection, optional TLS) and the optional metrics HTTP
//! server. One shutdown signal stops all of them; the training thread's
//! last act is a checkpoint.

use std::net::SocketAddr;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use anyhow::{bail, Context, Result};
use proto::learner_server::LearnerServer;
use tokio::sync::watch;
use tokio::task::JoinHandle;
use tonic::service::interceptor::InterceptedService;
use tonic::transport::Server;

use crate::server::config::LearnerConfig;
use crate::server::resume::resume;
use crate::server::service::LearnerService;
use crate::server::shared::Shared;
use crate::server::{http, trainer};

/// Runs a learner until `shutdown` fires (or the process gets SIGINT/SIGTERM).
pub async fn run(
    cfg: LearnerConfig,
    scenario_dir: &Path,
    state_dir: &Path,
    shutdown: watch::Sender<bool>,
) -> Result<()> {
    let scenario = common::scenario::load(scenario_dir).map_err(|e| anyhow::anyhow!("{e}"))?;
    let (shared, algo) = resume(&cfg, &scenario, state_dir, shutdown)?;
    let trainer = trainer::spawn(shared.clone(), algo, cfg.clone())?;

    let addr = listen_address(&cfg)?;
    let svc = LearnerServer::new(LearnerService {
        shared: shared.clone(),
    })
    .max_decoding_message_size(cfg.max_message_bytes)
    .max_encoding_message_size(cfg.max_message_bytes);
    let auth = token_check(shared.clone(), cfg.token.clone());
    let svc = InterceptedService::new(svc, auth.clone());
    let (health_reporter, health) = tonic_health::server::health_reporter();
    health_reporter
        .set_serving::<LearnerServer<LearnerService>>()
        .await;
    let reflection = tonic_reflection::server::Builder::configure()
        .register_encoded_file_descriptor_set(proto::v1::FILE_DESCRIPTOR_SET)
        .register_encoded_file_descriptor_set(tonic_health::pb::FILE_DESCRIPTOR_SET)
        .build_v1()
        .context("building the reflection service")?;
    // Bound before the gRPC port, so that once a client sees "learner
    // listening" the metrics address has been printed too.
    let metrics = serve_metrics(&cfg, &shared).await?;
    let listener = tokio::net::TcpListener::bind(addr)
        .await
        .with_context(|| format!("listening on {addr}"))?;
    let local = listener.local_addr()?;
    tracing::info!(%local, algo = %cfg.algo, scenario = %shared.run.scenario, "learner listening");
    // Machine-readable for `greenwave train`, which may ask for port 0.
    println!("greenwave learner listening on {local}");

    let signals = shutdown_requested(shared.shutdown.subscribe());
    let shutdown_tx = shared.shutdown.clone();
    let served = tls(Server::builder(), &cfg)?
        .add_service(health)
        .add_service(InterceptedService::new(reflection, auth))
        .add_service(svc)
        .serve_with_incoming_shutdown(
            tokio_stream::wrappers::TcpListenerStream::new(listener),
            async move {
                signals.await;
                let _ = shutdown_tx.send(true);
            },
        )
        .await;
    let _ = shared.shutdown.send(true);
    trainer::join(trainer).await?;
    served.context("gRPC server")?;
    if let Some(h) = metrics {
        h.await.context("metrics HTTP server task")??;
    }
    tracing::info!("learner stopped");
    Ok(())
}

/// The gRPC address, refused when other machines could reach it without a token.
fn listen_address(cfg: &LearnerConfig) -> Result<SocketAddr> {
    let addr: SocketAddr = cfg.listen.parse().with_context(|| {
        format!(
            "--listen {}: expected an address like 127.0.0.1:50051",
            cfg.listen
        )
    })?;
    if !addr.ip().is_loopback() && cfg.token.is_none() && !cfg.insecure {
        bail!(
            "--listen {addr}: a learner reachable from other machines needs a token (--token-file or \
             GREENWAVE_TOKEN); pass --insecure to listen without one"
        );
    }
    Ok(addr)
}

/// The interceptor in front of every service but health: with a token set,
/// a call must carry it; refusals are counted for the status.
fn token_check(
    shared: Arc<Shared>,
    token: Option<String>,
) -> impl Fn(tonic::Request<()>) -> Result<tonic::Request<()>, tonic::Status> + Clone {
    move |req: tonic::Request<()>| -> Result<tonic::Request<()>, tonic::Status> {
        let Some(expected) = &token else {
            return Ok(req);
        };
        proto::auth::check(expected, &req)
            .map(|()| req)
            .inspect_err(|_| {
                shared
                    .unauthenticated
                    .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            })
    }
}

/// The metrics and dashboard HTTP server when `--metrics-listen` is set,
/// bound and running.
async fn serve_metrics(
    cfg: &LearnerConfig,
    shared: &Arc<Shared>,
) -> Result<Option<JoinHandle<Result<()>>>> {
    let Some(a) = &cfg.metrics_listen else {
        return Ok(None);
    };
    let l = http::bind(a).await?;
    let local = l.local_addr()?;
    tracing::info!(%local, "metrics and dashboard listening");
    println!("greenwave metrics listening on {local}");
    Ok(Some(tokio::spawn(http::serve(shared.clone(), l))))
}

/// Resolves on SIGINT, SIGTERM or the shared shutdown signal.
async fn shutdown_requested(mut stop: watch::Receiver<bool>) {
    let mut term = tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()).ok();
    tokio::select! {
        _ = tokio::signal::ctrl_c() => {},
        _ = async { match term.as_mut() { Some(t) => { t.recv().await; } None => std::future::pending().await } } => {},
        _ = stop.wait_for(|s| *s) => {},
    }
}

/// `builder` serving TLS with `--tls-cert`/`--tls-key`, or plain HTTP/2 without.
fn tls(mut builder: Server, cfg: &LearnerConfig) -> Result<Server> {
    match (&cfg.tls_cert, &cfg.tls_key) {
        (Some(cert), Some(key)) => {
            let read = |p: &PathBuf, what: &str| {
                std::fs::read(p).with_context(|| format!("--tls-{what} {}", p.display()))
            };
            let identity =
                tonic::transport::Identity::from_pem(read(cert, "cert")?, read(key, "key")?);
            builder = builder
                .tls_config(tonic::transport::ServerTlsConfig::new().identity(identity))
                .with_context(|| {
                    format!(
                        "--tls-cert {} / --tls-key {}: expected a PEM certificate and its private key",
                        cert.display(),
                        key.display()
                    )
                })?;
        }
        (None, None) => {}
        _ => bail!("--tls-cert and --tls-key go together: give both or neither"),
    }
    Ok(builder)
}
