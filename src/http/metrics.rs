//! Prometheus metrics on their own listener (`--metrics-listen`): requests by route and
//! status with their latency, time per pipeline stage, the worker queue, busy rejections and
//! identifications by outcome.

use std::sync::OnceLock;
use std::time::Instant;

use axum::extract::{MatchedPath, Request, State};
use axum::middleware::Next;
use axum::response::Response;
use metrics_exporter_prometheus::{PrometheusBuilder, PrometheusHandle};

use super::AppState;

/// Seconds, from a millisecond to a minute.
const LATENCY_BUCKETS: [f64; 14] = [
    0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0, 10.0, 60.0,
];

/// The process's recorder (metrics are process-wide; several services in one process, as in
/// the tests, share it).
pub fn handle() -> &'static PrometheusHandle {
    static HANDLE: OnceLock<PrometheusHandle> = OnceLock::new();
    HANDLE.get_or_init(|| {
        let recorder = PrometheusBuilder::new()
            .set_buckets(&LATENCY_BUCKETS)
            .expect("non-empty buckets")
            .build_recorder();
        let handle = recorder.handle();
        if metrics::set_global_recorder(recorder).is_err() {
            tracing::warn!("a metrics recorder was installed before; chainsight's stays empty");
        }
        handle
    })
}

/// Counts and times every request by its route template (never the raw path: serials and IDs
/// would make the label set unbounded).
pub async fn track(matched: Option<MatchedPath>, request: Request, next: Next) -> Response {
    let route = matched.map_or_else(|| "unmatched".to_string(), |m| m.as_str().to_string());
    let method = request.method().to_string();
    let start = Instant::now();
    let response = next.run(request).await;
    let status = response.status().as_u16().to_string();
    let labels = [("route", route), ("method", method), ("status", status)];
    metrics::counter!("chainsight_http_requests_total", &labels).increment(1);
    metrics::histogram!("chainsight_http_request_duration_seconds", &labels)
        .record(start.elapsed().as_secs_f64());
    response
}

/// Records the per-stage times of a finished photo job (`timings_ms` of its answer).
pub fn stages(timings: &serde_json::Value) {
    if let Some(map) = timings.as_object() {
        for (stage, ms) in map {
            if let Some(ms) = ms.as_f64() {
                metrics::histogram!("chainsight_stage_seconds", "stage" => stage.clone())
                    .record(ms / 1000.0);
            }
        }
    }
}

pub fn identification(state: &str, status: Option<&str>) {
    metrics::counter!(
        "chainsight_identifications_total",
        "state" => state.to_string(),
        "status" => status.unwrap_or("none").to_string()
    )
    .increment(1);
}

pub fn busy_rejection() {
    metrics::counter!("chainsight_busy_rejections_total").increment(1);
}

/// `GET /metrics` on the metrics listener.
pub async fn render(State(state): State<AppState>) -> String {
    let (in_flight, running) = (state.workers.in_flight(), state.workers.running());
    metrics::gauge!("chainsight_jobs_in_flight").set(in_flight as f64);
    metrics::gauge!("chainsight_jobs_running").set(running as f64);
    // The queue's depth: admitted jobs no worker has taken yet.
    metrics::gauge!("chainsight_jobs_queued").set(in_flight.saturating_sub(running) as f64);
    metrics::gauge!("chainsight_workers").set(state.workers.workers() as f64);
    let handle = handle();
    handle.run_upkeep();
    handle.render()
}

/// The metrics listener's router.
pub fn router(state: AppState) -> axum::Router {
    axum::Router::new()
        .route("/metrics", axum::routing::get(render))
        .with_state(state)
}
