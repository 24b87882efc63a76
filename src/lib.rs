//! chainsight: from a photo of a modular robot to its kinematic model.
//!
//! The pure core (`catalog`, `model`, `describe`, `render` and the stages of `pipeline`) knows
//! nothing of HTTP or SQL; `db` stores the inventory and the identifications, `workers` runs
//! the pipeline on threads, and `http` serves it all.

pub mod camera;
pub mod catalog;
pub mod db;
pub mod describe;
pub mod http;
pub mod identify_command;
pub mod keys_command;
pub mod labels;
pub mod least_squares;
pub mod model;
pub mod overlay;
pub mod pipeline;
pub mod render;
pub mod scenes;
pub mod settings;
pub mod tagfamily;
pub mod workers;

#[cfg(test)]
mod fuzz;

use std::future::Future;
use std::sync::Arc;

use tokio::net::TcpListener;

pub use settings::Settings;

/// Opens, migrates and (once) seeds the database, giving the state the handlers share.
pub async fn prepare(settings: Settings) -> anyhow::Result<http::AppState> {
    settings.check()?;
    let db::Database { pool, writer } = db::connect(&settings.database).await?;
    if db::seed_once(&writer, settings.seed_demo).await? {
        tracing::info!(database = %settings.database.display(), "seeded the default catalog");
    }
    let interrupted = http::error::ApiError::Unavailable(
        "the service stopped before this identification finished; send the photo again".into(),
    )
    .problem()
    .1;
    let failed = db::identifications::fail_unfinished(&writer, &interrupted).await?;
    if failed > 0 {
        tracing::warn!(
            failed,
            "identifications left unfinished by the last run marked failed"
        );
    }
    db::identifications::purge_expired_photos(&writer).await?;
    db::scans::close_idle(&writer, settings.scan_idle_s).await?;
    let workers = Arc::new(workers::WorkerPool::new(
        settings.worker_count(),
        settings.queue_depth,
        &settings.tag_families,
    ));
    let keys_made = db::keys::any(&pool).await?;
    let loopback = settings.listen.ip().is_loopback();
    let first_key = format!(
        "chainsight keys create --database {} --name admin --role admin",
        settings.database.display()
    );
    if !keys_made && loopback {
        tracing::warn!(
            "no API key made yet: the service runs open on loopback (every request acts as \
             admin) until the first key is made: {first_key}"
        );
    } else if !keys_made {
        tracing::warn!(
            "no API key made yet and listening on {}: every request is refused until one is \
             made: {first_key}",
            settings.listen
        );
    }
    let hint = if keys_made {
        String::new()
    } else {
        format!("; this service has no key yet, make the first with `{first_key}`")
    };
    let gate = http::auth::Gate::new(
        !keys_made && loopback,
        hint,
        settings.rate_limit_per_s,
        settings.rate_limit_burst,
    );
    http::metrics::handle();
    let metrics_listener = match settings.metrics_listen {
        Some(addr) => Some(TcpListener::bind(addr).await?),
        None => None,
    };
    let metrics_addr = metrics_listener
        .as_ref()
        .map(TcpListener::local_addr)
        .transpose()?;
    let state = http::AppState {
        pool,
        writer,
        inventory: Arc::default(),
        workers,
        settings: Arc::new(settings),
        tasks: tokio_util::task::TaskTracker::new(),
        gate: Arc::new(gate),
        metrics_addr,
        stopped: tokio_util::sync::CancellationToken::new(),
    };
    if let Some(listener) = metrics_listener {
        tracing::info!(address = ?metrics_addr, "metrics at /metrics");
        let stopped = state.stopped.clone();
        let router = http::metrics::router(state.clone());
        tokio::spawn(async move {
            let served = axum::serve(listener, router)
                .with_graceful_shutdown(stopped.cancelled_owned())
                .await;
            if let Err(e) = served {
                tracing::error!(error = %e, "the metrics listener failed");
            }
        });
    }
    Ok(state)
}

/// Serves the API on `listener` until `shutdown` completes, then finishes in-flight requests
/// (and the photos queued for them) before closing the worker pool and the database.
///
/// The accept loop is hyper's own rather than `axum::serve`, which offers neither a
/// header-read timeout nor a bound on how long shutdown waits for open connections.
pub async fn serve(
    listener: TcpListener,
    state: http::AppState,
    shutdown: impl Future<Output = ()> + Send + 'static,
) -> anyhow::Result<()> {
    use hyper_util::rt::{TokioIo, TokioTimer};
    use hyper_util::service::TowerToHyperService;

    let database = db::Database {
        pool: state.pool.clone(),
        writer: state.writer.clone(),
    };
    let workers = state.workers.clone();
    let tasks = state.tasks.clone();
    let stopped = state.stopped.clone();
    let header_timeout = std::time::Duration::from_secs(state.settings.header_read_timeout_s);
    let grace = std::time::Duration::from_secs(state.settings.shutdown_grace_s);
    let app = http::router(state);
    let connections = hyper_util::server::graceful::GracefulShutdown::new();
    let mut open = tokio::task::JoinSet::new();
    let mut shutdown = std::pin::pin!(shutdown);
    loop {
        while open.try_join_next().is_some() {}
        let (stream, _peer) = tokio::select! {
            accepted = listener.accept() => match accepted {
                Ok(accepted) => accepted,
                // Out of file descriptors and the like: pause rather than spin.
                Err(e) => {
                    tracing::warn!(error = %e, "accepting a connection failed");
                    tokio::time::sleep(std::time::Duration::from_millis(50)).await;
                    continue;
                }
            },
            () = &mut shutdown => break,
        };
        let connection = hyper::server::conn::http1::Builder::new()
            .timer(TokioTimer::new())
            .header_read_timeout(header_timeout)
            .serve_connection(TokioIo::new(stream), TowerToHyperService::new(app.clone()));
        let connection = connections.watch(connection);
        open.spawn(async move {
            if let Err(e) = connection.await {
                tracing::debug!(error = %e, "connection ended with an error");
            }
        });
    }
    drop(listener);
    tokio::select! {
        () = connections.shutdown() => {}
        () = tokio::time::sleep(grace) => {
            tracing::warn!(grace_s = grace.as_secs(), "connections still open after the shutdown grace; closing them");
        }
    }
    open.shutdown().await;
    // Asynchronous identifications still queued or running are finished and stored.
    tasks.close();
    tasks.wait().await;
    tokio::task::spawn_blocking(move || workers.shutdown()).await?;
    stopped.cancel();
    database.close().await;
    Ok(())
}
