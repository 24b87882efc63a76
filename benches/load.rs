//! A bounded load generator against the live service on loopback (a real server over a fresh
//! SQLite file, in this process): photos per second with one worker and with two, then twice
//! the sustainable rate offered open-loop to two workers, with the latency of the admitted
//! photos against the bound (queue depth + 1) × service time and the share refused with 503.
//!
//! `cargo bench --bench load` (`-- --seconds S` per phase, default 15). The photo is
//! `examples/fig8a-manipulator.jpg` (1280 × 960), identified in full and stored each time.

use std::sync::Arc;
use std::time::{Duration, Instant};

use chainsight::Settings;
use tokio::sync::Semaphore;

const FX: &str = "1171.5121418959693";
/// At most this many requests in flight from the generator, whatever the offered rate.
const MAX_IN_FLIGHT: usize = 256;

struct Service {
    base: String,
    stop: tokio::sync::oneshot::Sender<()>,
    server: tokio::task::JoinHandle<anyhow::Result<()>>,
    _dir: tempfile::TempDir,
}

async fn start(workers: usize, queue_depth: usize) -> Service {
    let dir = tempfile::tempdir().unwrap();
    let mut settings = Settings::for_database(dir.path().join("load.db"));
    settings.workers = Some(workers);
    settings.queue_depth = queue_depth;
    settings.rate_limit_per_s = 0;
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let base = format!("http://{}", listener.local_addr().unwrap());
    let state = chainsight::prepare(settings)
        .await
        .expect("the service starts");
    let (stop, stopped) = tokio::sync::oneshot::channel::<()>();
    let server = tokio::spawn(chainsight::serve(listener, state, async {
        let _ = stopped.await;
    }));
    Service {
        base,
        stop,
        server,
        _dir: dir,
    }
}

impl Service {
    async fn shut_down(self) {
        let _ = self.stop.send(());
        self.server.await.unwrap().unwrap();
    }
}

struct Outcome {
    status: u16,
    retry_after: bool,
    latency: Duration,
}

async fn identify(client: &reqwest::Client, base: &str, photo: &[u8]) -> Outcome {
    let start = Instant::now();
    let reply = client
        .post(format!("{base}/v1/identify?fx={FX}&urdf=false"))
        .header("content-type", "image/jpeg")
        .body(photo.to_vec())
        .send()
        .await
        .expect("the service answers");
    let status = reply.status().as_u16();
    let retry_after = reply.headers().contains_key("retry-after");
    let _ = reply.bytes().await;
    Outcome {
        status,
        retry_after,
        latency: start.elapsed(),
    }
}

/// Closed loop: `clients` clients, each sending the next photo when its last is answered, for
/// `seconds`. Photos answered 200 per second.
async fn throughput(workers: usize, seconds: f64, photo: &Arc<Vec<u8>>) -> f64 {
    let service = start(workers, 2 * workers).await;
    let client = reqwest::Client::new();
    // Warm up: every worker builds its detector on first use.
    for _ in 0..2 * workers {
        identify(&client, &service.base, photo).await;
    }
    let clients = 2 * workers;
    let start = Instant::now();
    let until = start + Duration::from_secs_f64(seconds);
    let mut tasks = Vec::new();
    for _ in 0..clients {
        let (client, base, photo) = (client.clone(), service.base.clone(), photo.clone());
        tasks.push(tokio::spawn(async move {
            let mut done = 0usize;
            while Instant::now() < until {
                if identify(&client, &base, &photo).await.status == 200 {
                    done += 1;
                }
            }
            done
        }));
    }
    let mut done = 0;
    for task in tasks {
        done += task.await.unwrap();
    }
    let rate = done as f64 / start.elapsed().as_secs_f64();
    service.shut_down().await;
    rate
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    sorted[((sorted.len() as f64 - 1.0) * p).round() as usize]
}

#[tokio::main]
async fn main() {
    let seconds: f64 = std::env::args()
        .skip_while(|a| a != "--seconds")
        .nth(1)
        .and_then(|n| n.parse().ok())
        .unwrap_or(15.0);
    let photo = Arc::new(
        std::fs::read(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/examples/fig8a-manipulator.jpg"
        ))
        .unwrap(),
    );
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    println!("{cores} cores; {seconds} s per phase; photo 1280 × 960 JPEG, full identify, stored");

    let one = throughput(1, seconds, &photo).await;
    let two = throughput(2, seconds, &photo).await;
    println!(
        "1 worker: {one:.2} photos/s; 2 workers: {two:.2} photos/s = {:.2} × one worker",
        two / one
    );

    // Open loop at twice the two-worker rate: arrivals on a fixed clock, not on answers.
    let workers = 2;
    let queue_depth = 8;
    let service = start(workers, queue_depth).await;
    let client = reqwest::Client::new();
    for _ in 0..2 * workers {
        identify(&client, &service.base, &photo).await;
    }
    let offered = 2.0 * two;
    let interval = Duration::from_secs_f64(1.0 / offered);
    let count = (offered * seconds).round() as usize;
    let limit = Arc::new(Semaphore::new(MAX_IN_FLIGHT));
    let mut tasks = Vec::with_capacity(count);
    let start = tokio::time::Instant::now();
    for k in 0..count {
        tokio::time::sleep_until(start + interval * k as u32).await;
        let permit = limit.clone().acquire_owned().await.unwrap();
        let (client, base, photo) = (client.clone(), service.base.clone(), photo.clone());
        tasks.push(tokio::spawn(async move {
            let outcome = identify(&client, &base, &photo).await;
            drop(permit);
            outcome
        }));
    }
    let mut outcomes = Vec::with_capacity(count);
    for task in tasks {
        outcomes.push(task.await.unwrap());
    }
    service.shut_down().await;

    let mut admitted: Vec<f64> = outcomes
        .iter()
        .filter(|o| o.status == 200)
        .map(|o| o.latency.as_secs_f64() * 1e3)
        .collect();
    admitted.sort_by(f64::total_cmp);
    let busy = outcomes.iter().filter(|o| o.status == 503).count();
    let busy_with_retry = outcomes
        .iter()
        .filter(|o| o.status == 503 && o.retry_after)
        .count();
    let other = outcomes.len() - admitted.len() - busy;
    // Each worker serves one photo in 1 / (one worker's rate); an admitted photo waits behind
    // at most `queue_depth` others shared by `workers` workers, then is served.
    let service_ms = 1e3 / one;
    let bound = (queue_depth as f64 + 1.0) * service_ms;
    println!(
        "offered {offered:.2} photos/s for {seconds} s to {workers} workers, queue depth {queue_depth}: \
         {} sent, {} answered 200, {busy} 503 ({busy_with_retry} with Retry-After), {other} other",
        outcomes.len(),
        admitted.len()
    );
    println!(
        "latency of admitted photos: p50 {:.0} ms, p99 {:.0} ms, max {:.0} ms; bound (queue depth + 1) × service time = {bound:.0} ms",
        percentile(&admitted, 0.5),
        percentile(&admitted, 0.99),
        admitted.last().copied().unwrap_or(f64::NAN)
    );
}
