//! Writes of identifications from many requests at once, as the service makes them for every
//! photo (the record with its photo, `running`, the outcome), through the service's one writing
//! connection and, beside it in the same run, through eight connections that each write when
//! they can, as the service did before: those meet on SQLite's lock and wait in its busy
//! handler, which sleeps 1, 2, 5, 10 … ms between tries.
//!
//! `cargo bench --bench writes` (`-- --tasks T` at once, default 8; `--photos P` each, default
//! 100; `--rate N` identifications a second in all, default 0: as fast as they go; `--rounds
//! R`, default 3, each timing both ways in turn). Each photo is 200 kB.

use std::str::FromStr;
use std::time::{Duration, Instant};

use chainsight::db::identifications::{self as records, NewIdentification, Outcome, State};
use chainsight::db::{self, Writer};
use sqlx::sqlite::{SqliteConnectOptions, SqliteJournalMode, SqlitePoolOptions, SqliteSynchronous};

const PHOTO_BYTES: usize = 200_000;

fn arg(name: &str, default: usize) -> usize {
    std::env::args()
        .skip_while(|a| a != name)
        .nth(1)
        .and_then(|n| n.parse().ok())
        .unwrap_or(default)
}

/// Eight connections to the file that each write when they can (the service's design before
/// its one writer), with the service's settings.
async fn eight_writers(path: &std::path::Path) -> Writer {
    let options = SqliteConnectOptions::from_str("sqlite://")
        .unwrap()
        .filename(path)
        .create_if_missing(true)
        .journal_mode(SqliteJournalMode::Wal)
        .synchronous(SqliteSynchronous::Normal)
        .foreign_keys(true)
        .busy_timeout(Duration::from_secs(5));
    let pool = SqlitePoolOptions::new()
        .max_connections(8)
        .connect_with(options)
        .await
        .unwrap();
    Writer::over(pool)
}

/// `tasks` tasks at once, each storing `photos` identifications the way a request does, all
/// together at `rate` a second (as fast as they can at 0); the identifications stored per
/// second and every write's latency, milliseconds, sorted.
async fn run(
    writer: &Writer,
    (tasks, photos, rate): (usize, usize, usize),
    round: usize,
) -> (f64, Vec<f64>) {
    let start = tokio::time::Instant::now();
    let handles: Vec<_> = (0..tasks)
        .map(|task| {
            let writer = writer.clone();
            tokio::spawn(async move {
                let photo = vec![task as u8; PHOTO_BYTES];
                let options = serde_json::json!({});
                let mut latencies = Vec::with_capacity(3 * photos);
                for k in 0..photos {
                    if rate > 0 {
                        let at = (k * tasks + task) as f64 / rate as f64;
                        tokio::time::sleep_until(start + Duration::from_secs_f64(at)).await;
                    }
                    let id = format!("{round}-{task}-{k}");
                    let new = NewIdentification {
                        id: &id,
                        photos: &[&photo],
                        photo_sha256: "sha256",
                        photo_format: "image/jpeg",
                        options: &options,
                        is_async: false,
                        service_version: "bench",
                        idempotency_key: None,
                        request_hash: "hash",
                        photo_retention_s: 3600,
                        owner: None,
                    };
                    let outcome = Outcome {
                        state: State::Done,
                        status: Some("complete"),
                        chain: Some("I-T0-G0".into()),
                        serials: vec!["I-001".into(), "T-001".into(), "G-001".into()],
                        result: Some(serde_json::json!({"status": "complete"})),
                        problem: None,
                        timings: serde_json::json!({}),
                        urdf: None,
                        xacro: None,
                    };
                    let t = Instant::now();
                    records::insert(&writer, &new).await.unwrap();
                    latencies.push(t.elapsed().as_secs_f64() * 1e3);
                    let t = Instant::now();
                    records::mark_running(&writer, &id).await.unwrap();
                    latencies.push(t.elapsed().as_secs_f64() * 1e3);
                    let t = Instant::now();
                    records::finish(&writer, &id, &outcome).await.unwrap();
                    latencies.push(t.elapsed().as_secs_f64() * 1e3);
                }
                latencies
            })
        })
        .collect();
    let mut latencies = Vec::new();
    for handle in handles {
        latencies.extend(handle.await.unwrap());
    }
    let rate = (tasks * photos) as f64 / start.elapsed().as_secs_f64();
    latencies.sort_by(f64::total_cmp);
    (rate, latencies)
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    sorted[((sorted.len() as f64 - 1.0) * p).round() as usize]
}

fn main() {
    let (tasks, photos, rounds, rate) = (
        arg("--tasks", 8),
        arg("--photos", 100),
        arg("--rounds", 3),
        arg("--rate", 0),
    );
    let runtime = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .unwrap();
    runtime.block_on(async {
        let dir = tempfile::tempdir().unwrap();
        // A file each, so that each log's size is its own design's.
        let (one_path, eight_path) = (dir.path().join("one.db"), dir.path().join("eight.db"));
        let database = db::connect(&one_path).await.unwrap();
        let eight = eight_writers(&eight_path).await;
        db::migrator().run(eight.pool()).await.unwrap();
        let offered = match rate {
            0 => "as fast as they go".to_string(),
            r => format!("{r} a second in all"),
        };
        println!(
            "{tasks} tasks at once, {photos} identifications each (insert with a {} kB photo, running, outcome), {offered}: identifications/s and each write's latency, ms",
            PHOTO_BYTES / 1000
        );
        println!();
        println!(
            "| round | writes through | identifications/s | p50 | p99 | max | largest log so far, MB |"
        );
        println!("| --- | --- | --- | --- | --- | --- | --- |");
        for round in 1..=rounds {
            for (name, writer, path) in [
                ("the one writer", &database.writer, &one_path),
                ("eight connections", &eight, &eight_path),
            ] {
                let tag = round * 2 + usize::from(name.starts_with("eight"));
                let (stored, latencies) = run(writer, (tasks, photos, rate), tag).await;
                // SQLite reuses the log's file from its start, so its size is the largest the log
                // has been.
                let log = std::fs::metadata(path.with_extension("db-wal")).map_or(0, |m| m.len());
                println!(
                    "| {round} | {name} | {stored:.0} | {:.2} | {:.2} | {:.2} | {:.1} |",
                    percentile(&latencies, 0.5),
                    percentile(&latencies, 0.99),
                    latencies.last().copied().unwrap_or(f64::NAN),
                    log as f64 / 1e6
                );
            }
        }
        database.close().await;
    });
}
