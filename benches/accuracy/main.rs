//! The accuracy benchmark: how often the whole pipeline gets the robot right, and how far off
//! its joint angles are, as the photo gets harder.
//!
//! Random valid robots from the default catalog are rendered at graded levels of six
//! nuisances — camera distance, defocus blur, sensor noise, JPEG quality, occluders and
//! distractor tags — one nuisance at a time, every other at its clean level. Each photo goes
//! through the same stages as `POST /v1/identify` (intake, detect, lookup, pose, chain and
//! refinement), in process, with the base module given so the chain reads from the same end as
//! the truth. It writes `accuracy.json` (every scene and every level), `accuracy.md` (the
//! table) and `accuracy.png` (the plot) under `--out`.
//!
//!     cargo bench --bench accuracy -- --jobs 2
//!
//! `--per-level 20` (the default) makes 600 scenes; `--views N` photographs each robot from N
//! positions around it and identifies them together; `--only INDEX` runs one scene and
//! writes its photos and the answer (`scene-INDEX-answer.json`), for looking into a failure.
//! `--plot-views DIR…` plots the exact-chain rate of earlier runs against their photos.
//!
//! Not a test: it asserts nothing, it measures.

#[path = "../common.rs"]
mod common;
mod plot;
mod report;
mod scenes;
mod scoring;

use std::path::PathBuf;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use chainsight::catalog::DefaultCatalog;
use chainsight::model::Catalog;
use chainsight::pipeline::detect::Detectors;
use clap::Parser;

use scenes::{AXES, LEVELS, SceneSpec};

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ExpectArg {
    None,
    Serials,
}
use scoring::{SceneResult, run_scene, summarise};

/// How the photos of a scene are taken and sent.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Capture {
    /// `--views` seeded photos, identified together.
    All,
    /// The seeded photos one more at a time, until the answer is complete.
    Incremental,
    /// The first photo seeded, each next one where the last answer's `next_photo` says
    /// (when it says nothing, the next of `--views` even steps round the robot), until the
    /// answer is complete.
    Guided,
}

#[derive(Parser, Debug)]
#[command(about = "Exact-chain rate and joint-angle error against graded nuisances")]
pub struct Args {
    /// Scenes per nuisance level (6 nuisances × 5 levels × this many scenes).
    #[arg(long, default_value_t = 20)]
    pub per_level: usize,
    /// Threads, each with its own detector; by default one per core.
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Image size.
    #[arg(long, default_value_t = 1280)]
    pub width: u32,
    #[arg(long, default_value_t = 960)]
    pub height: u32,
    /// Seed of the whole scene set.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Where the JSON, the table and the plot go.
    #[arg(long, default_value = "target/accuracy")]
    pub out: PathBuf,
    /// A TrueType font for the plot's text.
    #[arg(
        long,
        default_value = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
    )]
    pub font: PathBuf,
    /// Run only the scene with this index, write its photos and the answer's JSON beside the
    /// report and print what came of it (for looking into one failure).
    #[arg(long)]
    pub only: Option<usize>,
    /// What each request says the robot is made of: nothing (the photo alone decides where it
    /// ends), or its serials (`expect`, as an MES that built it would).
    #[arg(long, value_enum, default_value = "none")]
    pub expect: ExpectArg,
    /// Photos per scene, the robot standing still: the first from the seeded position, the
    /// others spread evenly around the robot; all go to one identification.
    #[arg(long, default_value_t = 1)]
    pub views: usize,
    /// `all` photos at once, or one at a time until complete: the seeded ones
    /// (`incremental`) or where the guidance says (`guided`); `--views` is then the most.
    #[arg(long, value_enum, default_value = "all")]
    pub capture: Capture,
    /// Instead of running scenes: the exact-chain rate of the runs written to these folders
    /// (each an earlier `--out`) against their number of photos, as `views.png` and
    /// `views.md` under `--out`.
    #[arg(long, num_args = 1..)]
    pub plot_views: Vec<PathBuf>,
    /// Passed by `cargo bench`; ignored.
    #[arg(long, hide = true)]
    pub bench: bool,
}

fn main() -> anyhow::Result<()> {
    let args = Args::parse();
    if !args.plot_views.is_empty() {
        return report::views(&args);
    }
    let jobs = args
        .jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
        .max(1);
    let catalog: Catalog = DefaultCatalog::load()?.into();
    let mut specs = Vec::new();
    for axis in AXES {
        for level in 0..LEVELS {
            for k in 0..args.per_level {
                let index = specs.len();
                // Every scene has its own robot, pose and noise, reproducible from the seed.
                let seed = args
                    .seed
                    .wrapping_mul(1_000_003)
                    .wrapping_add(index as u64 * 7919 + k as u64);
                specs.push(SceneSpec {
                    index,
                    axis,
                    level,
                    seed,
                });
            }
        }
    }
    let progress = indicatif::ProgressBar::new(specs.len() as u64).with_style(
        indicatif::ProgressStyle::with_template(
            "{elapsed_precise} [{bar:40}] {pos}/{len} scenes, {per_sec}, eta {eta} {msg}",
        )?
        .progress_chars("=> "),
    );
    let next = AtomicUsize::new(0);
    let exact = AtomicUsize::new(0);
    let results: Mutex<Vec<SceneResult>> = Mutex::new(Vec::new());
    let started = Instant::now();
    std::thread::scope(|scope| {
        for _ in 0..jobs {
            scope.spawn(|| {
                let mut detectors = Detectors::default();
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let i = args
                        .only
                        .map_or(i, |only| if i == 0 { only } else { usize::MAX });
                    let Some(spec) = specs.get(i) else { break };
                    let result =
                        run_scene(*spec, &args, &catalog, &mut detectors).unwrap_or_else(|e| {
                            SceneResult {
                                error: Some(e),
                                ..SceneResult::empty(spec)
                            }
                        });
                    if result.exact {
                        exact.fetch_add(1, Ordering::Relaxed);
                    }
                    results.lock().unwrap().push(result);
                    progress.inc(1);
                    progress.set_message(format!("{} exact", exact.load(Ordering::Relaxed)));
                }
            });
        }
    });
    progress.finish();
    let wall_s = started.elapsed().as_secs_f64();
    let mut results = results.into_inner().unwrap();
    results.sort_by_key(|r| r.index);

    let mut levels = Vec::new();
    for axis in AXES {
        for level in 0..LEVELS {
            let of: Vec<&SceneResult> = results
                .iter()
                .filter(|r| r.axis == axis && r.level == level)
                .collect();
            levels.push(summarise(Some(axis), Some(level), &of));
        }
    }
    let all: Vec<&SceneResult> = results.iter().collect();
    let overall = summarise(None, None, &all);

    std::fs::create_dir_all(&args.out)?;
    let table = report::markdown(&levels, &overall, &args, jobs);
    let report = report::json(&args, jobs, wall_s, &overall, &levels, &results);
    std::fs::write(
        args.out.join("accuracy.json"),
        serde_json::to_string_pretty(&report)?,
    )?;
    std::fs::write(args.out.join("accuracy.md"), &table)?;
    let plotted = plot::plot(&levels, &args.out.join("accuracy.png"), &args.font);
    println!("{table}");
    println!(
        "{} scenes in {wall_s:.0} s on {jobs} threads; written to {}",
        results.len(),
        args.out.display()
    );
    if let Err(e) = plotted {
        eprintln!("no plot: {e}");
    }
    Ok(())
}
