//! A bounded load generator against the live service on loopback (a real server over a fresh
//! SQLite file, in the same process as its generator): photos per second with N workers on N
//! cores, for N = 1 and 2, then twice the sustainable rate offered open-loop to two workers on
//! two cores, with the latency of the admitted photos against the bound (queue depth + 1) ×
//! service time and the share refused with 503.
//!
//! Each phase runs in a process of its own, pinned to its N cores before any thread starts, so
//! that every thread of it (HTTP, SQLite, the generator, the workers) shares those N cores. One
//! worker's rate is also measured on every core, as the service runs by default, to show how
//! much the work outside the worker takes, and, as the machine's own scaling, decode + detect
//! alone in one thread on one core and in two on two.
//!
//! A round runs each of its four phases (the service with 1 and 2 workers, decode + detect alone
//! with 1 and 2 threads) twice, in the order 1 2 3 4 4 3 2 1, and takes the mean of the two.
//!
//! `cargo bench --bench load` (`-- --seconds S` per phase, default 5; `--rounds R`, default 5;
//! the open loop runs 3 S). The photo is `examples/fig8a-manipulator.jpg` (1280 × 960),
//! identified in full and stored each time.

use std::collections::HashMap;
use std::sync::Arc;
use std::time::{Duration, Instant};

use chainsight::Settings;
use chainsight::model::Catalog;
use chainsight::pipeline::detect::{Detectors, FamilyLimits};
use chainsight::pipeline::intake::Limits;
use chainsight::pipeline::lookup::{Resolved, TagInventory};
use chainsight::pipeline::{self, Cancel, Context, PhotoOptions, View};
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

/// A service started and sent a few photos first: every worker builds its detector on first use.
async fn warmed_up(workers: usize, queue_depth: usize, photo: &[u8]) -> (Service, reqwest::Client) {
    let service = start(workers, queue_depth).await;
    let client = reqwest::Client::new();
    for _ in 0..2 * workers {
        identify(&client, &service.base, photo).await;
    }
    (service, client)
}

/// Closed loop: `clients` clients, each sending the next photo when its last is answered, for
/// `seconds`. Photos answered 200 per second.
async fn throughput(workers: usize, seconds: f64, photo: &Arc<Vec<u8>>) -> f64 {
    let (service, client) = warmed_up(workers, 2 * workers, photo).await;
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

/// The first `cores` CPUs this process may run on become the only ones it, and every thread
/// it starts later, may run on. Linux only; elsewhere the phase runs unpinned and says so.
#[cfg(target_os = "linux")]
fn pin_to_cores(cores: usize) -> Result<String, String> {
    // SAFETY: `set` is a plain bit set that the two calls read and write within its size.
    unsafe {
        let mut set: libc::cpu_set_t = std::mem::zeroed();
        let size = std::mem::size_of::<libc::cpu_set_t>();
        if libc::sched_getaffinity(0, size, &mut set) != 0 {
            return Err(std::io::Error::last_os_error().to_string());
        }
        let allowed: Vec<usize> = (0..libc::CPU_SETSIZE as usize)
            .filter(|&c| libc::CPU_ISSET(c, &set))
            .collect();
        if allowed.len() < cores {
            return Err(format!(
                "{cores} cores asked for, {} allowed",
                allowed.len()
            ));
        }
        let mut pinned: libc::cpu_set_t = std::mem::zeroed();
        for &c in &allowed[..cores] {
            libc::CPU_SET(c, &mut pinned);
        }
        if libc::sched_setaffinity(0, size, &pinned) != 0 {
            return Err(std::io::Error::last_os_error().to_string());
        }
        Ok(format!("{:?}", &allowed[..cores]))
    }
}

#[cfg(not(target_os = "linux"))]
fn pin_to_cores(_cores: usize) -> Result<String, String> {
    Ok("unpinned (not Linux)".into())
}

fn arg<T: std::str::FromStr>(name: &str) -> Option<T> {
    std::env::args()
        .skip_while(|a| a != name)
        .nth(1)
        .and_then(|n| n.parse().ok())
}

fn read_photo() -> Arc<Vec<u8>> {
    Arc::new(
        std::fs::read(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/examples/fig8a-manipulator.jpg"
        ))
        .unwrap(),
    )
}

/// One phase in this process, after pinning: prints `rate R` (closed loop) or the open loop's
/// report lines.
fn phase(kind: &str, cores: Option<usize>) {
    if let Some(cores) = cores {
        match pin_to_cores(cores) {
            Ok(on) => eprintln!("  (phase {kind} pinned to cores {on})"),
            Err(e) => panic!("cannot pin the phase to {cores} cores: {e}"),
        }
    }
    let seconds: f64 = arg("--seconds").unwrap_or(5.0);
    let workers: usize = arg("--workers").unwrap_or(1);
    let photo = read_photo();
    if kind == "compute" {
        println!("rate {}", compute(workers, seconds, &photo));
        return;
    }
    // Built after pinning, so its threads (and every later one) keep to the pinned cores;
    // its worker count follows the cores it may use.
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .unwrap();
    runtime.block_on(async {
        match kind {
            "closed" => println!("rate {}", throughput(workers, seconds, &photo).await),
            "open" => {
                open_loop(
                    workers,
                    seconds,
                    arg("--offered").unwrap(),
                    arg("--service-ms").unwrap(),
                    &photo,
                )
                .await
            }
            other => panic!("no phase `{other}`"),
        }
    });
}

/// The machine's own scaling, for comparison: `threads` threads each decoding and detecting the
/// photo through the pipeline's `detections` entry (no HTTP, no SQLite, no thread hand-offs)
/// for `seconds`. Photos per second.
fn compute(threads: usize, seconds: f64, photo: &Arc<Vec<u8>>) -> f64 {
    let options = PhotoOptions {
        fx: FX.parse().ok(),
        ..PhotoOptions::default()
    };
    // Every thread builds its decode table first, as a worker does once; the clock starts
    // when all have.
    let ready = std::sync::Barrier::new(threads);
    std::thread::scope(|scope| {
        let runs: Vec<_> = (0..threads)
            .map(|_| {
                let (photo, options, ready) = (photo.clone(), options.clone(), &ready);
                scope.spawn(move || {
                    let mut detectors = Detectors::new(FamilyLimits::only("tag36h11", 2));
                    let (catalog, inventory) =
                        (Catalog::new([], []), HashMap::<u32, Resolved>::new());
                    let mut once = || {
                        let mut context = Context {
                            catalog: &catalog,
                            inventory: &inventory as &dyn TagInventory,
                            limits: Limits {
                                max_bytes: 1 << 28,
                                max_pixels: 1 << 28,
                            },
                            detectors: &mut detectors,
                            cancel: &Cancel::default(),
                        };
                        let view = View::new(&photo, &options, None);
                        pipeline::detections(&view, &options, &mut context).expect("detections")
                    };
                    drop(once());
                    ready.wait();
                    let start = Instant::now();
                    let until = start + Duration::from_secs_f64(seconds);
                    let mut done = 0;
                    while Instant::now() < until {
                        drop(once());
                        done += 1;
                    }
                    done as f64 / start.elapsed().as_secs_f64()
                })
            })
            .collect();
        runs.into_iter().map(|r| r.join().unwrap()).sum()
    })
}

/// Runs a phase in a child process of this bench, pinned to `cores` where given, and returns
/// what it printed; `more` are further `--name value` arguments.
fn run_phase(
    kind: &str,
    workers: usize,
    cores: Option<usize>,
    seconds: f64,
    more: &[(&str, f64)],
) -> String {
    let mut args = vec![
        "--phase".to_string(),
        kind.into(),
        "--workers".into(),
        workers.to_string(),
        "--seconds".into(),
        seconds.to_string(),
    ];
    if let Some(c) = cores {
        args.extend(["--cores".into(), c.to_string()]);
    }
    for (name, value) in more {
        args.extend([name.to_string(), value.to_string()]);
    }
    let exe = std::env::current_exe().unwrap();
    let out = std::process::Command::new(exe)
        .args(&args)
        .stderr(std::process::Stdio::inherit())
        .output()
        .expect("the phase's process starts");
    assert!(out.status.success(), "phase {args:?} failed");
    String::from_utf8(out.stdout).unwrap()
}

fn phase_rate(kind: &str, workers: usize, cores: Option<usize>, seconds: f64) -> f64 {
    run_phase(kind, workers, cores, seconds, &[])
        .lines()
        .find_map(|l| l.strip_prefix("rate "))
        .and_then(|r| r.parse().ok())
        .expect("the phase prints its rate")
}

async fn open_loop(
    workers: usize,
    seconds: f64,
    offered: f64,
    service_ms: f64,
    photo: &Arc<Vec<u8>>,
) {
    let queue_depth = 8;
    let (service, client) = warmed_up(workers, queue_depth, photo).await;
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
    // An admitted photo waits behind at most `queue_depth` others shared by `workers`
    // workers, then is served.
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

fn median(mut values: Vec<f64>) -> f64 {
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}

fn main() {
    if let Some(kind) = arg::<String>("--phase") {
        return phase(&kind, arg("--cores"));
    }
    let seconds: f64 = arg("--seconds").unwrap_or(5.0);
    let rounds: usize = arg("--rounds").unwrap_or(5).max(1);
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    println!(
        "{cores} cores; {rounds} rounds of {seconds} s phases, each phase in its own process; \
         photo 1280 × 960 JPEG, full identify, stored"
    );
    // A round runs its four phases and then the same four backwards, and each rate is the mean
    // of its two runs: both runs of every phase sit at the same mean time within the round, so
    // a steady drift in the machine's speed over the round (this host's load moves by tens of
    // per cent from minute to minute) moves every rate alike and leaves the ratios as they are.
    // (Run once each, in order, the second phase of a pair ran later than the first, and a
    // drift counted against it.)
    let (mut service, mut machine) = (Vec::new(), Vec::new());
    let (mut one_on_one, mut two_on_two) = (Vec::new(), Vec::new());
    let phases = [
        ("closed", 1, Some(1)),
        ("closed", 2, Some(2)),
        ("compute", 1, Some(1)),
        ("compute", 2, Some(2)),
    ];
    for round in 1..=rounds {
        let mut rates = [0.0; 4];
        for k in (0..4).chain((0..4).rev()) {
            let (kind, workers, cores) = phases[k];
            rates[k] += phase_rate(kind, workers, cores, seconds) / 2.0;
        }
        let [one, two, compute_one, compute_two] = rates;
        println!(
            "round {round}: service, 1 worker on 1 core {one:.2} photos/s, 2 workers on 2 cores \
             {two:.2} = {:.2} ×; decode + detect alone (no HTTP, no SQLite), 1 thread on 1 core \
             {compute_one:.2}, 2 threads on 2 cores {compute_two:.2} = {:.2} ×",
            two / one,
            compute_two / compute_one
        );
        service.push(two / one);
        machine.push(compute_two / compute_one);
        one_on_one.push(one);
        two_on_two.push(two);
    }
    let (one, two) = (median(one_on_one), median(two_on_two));
    println!(
        "median of {rounds} rounds: 2 workers on 2 cores = {:.2} × one worker on one core \
         ({one:.2} and {two:.2} photos/s); the machine's own scaling {:.2} ×",
        median(service),
        median(machine)
    );
    let one_on_all = phase_rate("closed", 1, None, seconds);
    println!(
        "1 worker on all {cores} cores: {one_on_all:.2} photos/s (the work outside the worker runs on the other cores)"
    );
    // Open loop at twice the two-worker rate, arrivals on a fixed clock, not on answers. The
    // service time is one worker's time per photo with its core to itself.
    let report = run_phase(
        "open",
        2,
        Some(2),
        3.0 * seconds,
        &[("--offered", 2.0 * two), ("--service-ms", 1e3 / one)],
    );
    print!("{report}");
}
