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
//! `--per-level 20` (the default) makes 600 scenes; `--only INDEX` runs one scene and writes
//! its photo, for looking into a failure.
//!
//! Not a test: it asserts nothing, it measures.

mod common;

use std::collections::{BTreeMap, HashMap};
use std::path::PathBuf;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use chainsight::camera::Camera;
use chainsight::catalog::DefaultCatalog;
use chainsight::chain::{ChainParams, ChainStatus};
use chainsight::db::modules::Status;
use chainsight::db::tags::Resolved;
use chainsight::describe;
use chainsight::intake::Limits;
use chainsight::model::{Catalog, Robot, random::random_assembly};
use chainsight::pipeline::{self, PhotoOptions};
use chainsight::render::{self, Nuisances, Scene, SceneTag, View};
use chainsight::workers::{Cancel, Worker};
use clap::Parser;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;
use serde_json::json;

#[derive(Parser, Debug)]
#[command(about = "Exact-chain rate and joint-angle error against graded nuisances")]
struct Args {
    /// Scenes per nuisance level (6 nuisances × 5 levels × this many scenes).
    #[arg(long, default_value_t = 20)]
    per_level: usize,
    /// Threads, each with its own detector; by default one per core.
    #[arg(long)]
    jobs: Option<usize>,
    /// Image size.
    #[arg(long, default_value_t = 1280)]
    width: u32,
    #[arg(long, default_value_t = 960)]
    height: u32,
    /// Seed of the whole scene set.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Where the JSON, the table and the plot go.
    #[arg(long, default_value = "target/accuracy")]
    out: PathBuf,
    /// A TrueType font for the plot's text.
    #[arg(
        long,
        default_value = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
    )]
    font: PathBuf,
    /// Run only the scene with this index, write its photo beside the report and print what
    /// came of it (for looking into one failure).
    #[arg(long)]
    only: Option<usize>,
    /// Passed by `cargo bench`; ignored.
    #[arg(long, hide = true)]
    bench: bool,
}

/// One nuisance and its five levels, clean first.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
enum Axis {
    Distance,
    Blur,
    Noise,
    Jpeg,
    Occlusion,
    Distractors,
}

const AXES: [Axis; 6] = [
    Axis::Distance,
    Axis::Blur,
    Axis::Noise,
    Axis::Jpeg,
    Axis::Occlusion,
    Axis::Distractors,
];
const LEVELS: usize = 5;

impl Axis {
    /// The level values, in the unit `unit()` names.
    fn values(self) -> [f64; LEVELS] {
        match self {
            // Times the distance at which the robot just fills the view.
            Axis::Distance => [1.0, 1.4, 1.8, 2.3, 2.8],
            // Defocus blur sigma, pixels.
            Axis::Blur => [0.0, 0.8, 1.6, 2.4, 3.2],
            // Sensor noise sigma, grey levels.
            Axis::Noise => [0.0, 4.0, 8.0, 14.0, 20.0],
            Axis::Jpeg => [95.0, 70.0, 45.0, 25.0, 12.0],
            // Grey blocks, each about a tag's size, over the robot's tags.
            Axis::Occlusion => [0.0, 1.0, 2.0, 4.0, 6.0],
            // Tags not in the inventory floating about the robot.
            Axis::Distractors => [0.0, 3.0, 6.0, 12.0, 20.0],
        }
    }

    fn unit(self) -> &'static str {
        match self {
            Axis::Distance => "× fill distance",
            Axis::Blur => "σ px",
            Axis::Noise => "σ grey levels",
            Axis::Jpeg => "quality",
            Axis::Occlusion => "blocks",
            Axis::Distractors => "tags",
        }
    }
}

#[derive(Debug, Clone, Copy)]
struct SceneSpec {
    index: usize,
    axis: Axis,
    level: usize,
    seed: u64,
}

#[derive(Debug, Clone, Serialize)]
struct SceneResult {
    index: usize,
    axis: Axis,
    level: usize,
    value: f64,
    seed: u64,
    truth: String,
    chain: Option<String>,
    status: Option<ChainStatus>,
    /// Status `complete` and the chain exactly the truth.
    exact: bool,
    /// Status `complete` with a chain that is not the truth.
    wrong_complete: bool,
    /// Every module of the robot had a tag detected: a wrong `complete` then is a failure the
    /// evidence could have prevented (otherwise a module hidden at the end of the chain is
    /// simply not there for the service).
    all_modules_seen: bool,
    /// Connections placed (parent and connection angle) that match the truth, of those placed.
    connections_right: usize,
    connections_placed: usize,
    /// Joint-angle errors of determined joints in exact chains, degrees.
    joint_errors_deg: Vec<f64>,
    visible_tags: usize,
    detected_tags: usize,
    /// Modules the answer left out, with the reason it gave.
    unattached: Vec<chainsight::chain::Unattached>,
    timings_ms: BTreeMap<String, f64>,
    error: Option<String>,
}

impl SceneResult {
    fn empty(spec: &SceneSpec) -> Self {
        SceneResult {
            index: spec.index,
            axis: spec.axis,
            level: spec.level,
            value: spec.axis.values()[spec.level],
            seed: spec.seed,
            truth: String::new(),
            chain: None,
            status: None,
            exact: false,
            wrong_complete: false,
            all_modules_seen: false,
            connections_right: 0,
            connections_placed: 0,
            joint_errors_deg: Vec::new(),
            visible_tags: 0,
            detected_tags: 0,
            unattached: Vec::new(),
            timings_ms: BTreeMap::new(),
            error: None,
        }
    }
}

/// A random robot from the default catalog, its tags numbered in slot order.
struct Built {
    robot: Robot,
    angles: Vec<f64>,
    tags: Vec<SceneTag>,
    inventory: HashMap<u32, Resolved>,
}

fn build_robot(catalog: &Catalog, rng: &mut ChaCha8Rng) -> Built {
    let available: HashMap<String, usize> = catalog.types.keys().map(|k| (k.clone(), 3)).collect();
    // Two modules at least: a lone module has no neighbour to tell which way up it stands.
    let mut assembly = loop {
        let assembly = random_assembly(rng, catalog, 9, &available)
            .expect("the default catalog builds robots");
        if assembly.modules.len() >= 2 {
            break assembly;
        }
    };
    let mut counts: HashMap<String, usize> = HashMap::new();
    for m in &mut assembly.modules {
        let n = counts.entry(m.code.clone()).or_default();
        *n += 1;
        m.serial = Some(format!("{}-{:03}", m.code, n));
    }
    let robot = Robot::from_assembly(&assembly, catalog).expect("a random assembly is valid");
    let tags = common::numbered_tags(&robot);
    let inventory = tags
        .iter()
        .filter_map(|t| {
            let m = &robot.modules[t.module];
            let slot = m.spec.tag_slots.iter().find(|s| s.name == t.slot)?;
            let resolved = Resolved {
                serial: m.serial.clone().unwrap_or_default(),
                type_code: m.code().to_string(),
                status: Status::Active,
                bus_id: Some(t.module as i64),
                slot: slot.clone(),
            };
            Some((t.id, resolved))
        })
        .collect();
    // Two thirds of each joint's range, as `chainsight render` draws them.
    let mut angles = vec![0.0; robot.modules.len()];
    for index in robot.joint_modules() {
        let joint = robot.modules[index].spec.joint.as_ref().expect("a joint");
        angles[index] = rng.random_range(joint.lower * 0.66..=joint.upper * 0.66);
    }
    Built {
        robot,
        angles,
        tags,
        inventory,
    }
}

/// Paints `blocks` grey squares, each about one tag's size, over randomly chosen visible tags,
/// a little off centre so some tags are hidden and some only cut.
fn occlude(
    image: &mut image::RgbImage,
    truth: &render::GroundTruth,
    blocks: usize,
    rng: &mut ChaCha8Rng,
) {
    let visible: Vec<&render::TagTruth> = truth
        .tags
        .iter()
        .filter(|t| t.visible && !t.distractor)
        .collect();
    for _ in 0..blocks {
        if visible.is_empty() {
            return;
        }
        let tag = visible[rng.random_range(0..visible.len())];
        let size = tag.pixels * rng.random_range(0.8..1.4);
        let cx = tag.center[0] + tag.pixels * rng.random_range(-0.4..0.4);
        let cy = tag.center[1] + tag.pixels * rng.random_range(-0.4..0.4);
        let (w, h) = image.dimensions();
        let x0 = (cx - size / 2.0).max(0.0) as u32;
        let y0 = (cy - size / 2.0).max(0.0) as u32;
        let x1 = ((cx + size / 2.0).max(0.0) as u32).min(w);
        let y1 = ((cy + size / 2.0).max(0.0) as u32).min(h);
        for y in y0..y1 {
            for x in x0..x1 {
                image.put_pixel(x, y, image::Rgb([118, 118, 122]));
            }
        }
    }
}

fn run_scene(
    spec: SceneSpec,
    args: &Args,
    catalog: &Catalog,
    worker: &mut Worker,
) -> Result<SceneResult, String> {
    let mut rng = ChaCha8Rng::seed_from_u64(spec.seed);
    let built = build_robot(catalog, &mut rng);
    let value = spec.axis.values()[spec.level];
    let camera = Camera::with_fov(args.width, args.height, 1.0);
    let (_, radius) = render::bounding_sphere(&built.robot, &built.angles);
    let fov = 2.0 * (f64::from(args.height) / 2.0 / camera.fy).atan();
    let fill = radius / (fov / 2.0).sin() * 1.1;
    let view = View {
        azimuth: rng.random_range(0.0..std::f64::consts::TAU),
        elevation: rng.random_range(0.25..0.8),
        distance: Some(
            fill * if spec.axis == Axis::Distance {
                value
            } else {
                1.0
            },
        ),
    };
    let camera_pose = render::place_camera(&built.robot, &built.angles, &camera, view);
    let level = |axis: Axis| {
        if spec.axis == axis {
            value
        } else {
            axis.values()[0]
        }
    };
    let nuisances = Nuisances {
        noise_sigma: level(Axis::Noise),
        defocus_sigma: level(Axis::Blur),
        jpeg_quality: level(Axis::Jpeg) as u8,
        distractors: level(Axis::Distractors) as u32,
        ..Nuisances::default()
    };
    let used = built.inventory.len() as u32;
    let distractor_ids = (0..nuisances.distractors)
        .map(|k| ("tag36h11".to_string(), used + 100 + k * 7))
        .collect();
    let scene = Scene {
        robot: &built.robot,
        angles: built.angles.clone(),
        tags: built.tags.clone(),
        camera,
        camera_pose,
        nuisances: nuisances.clone(),
        distractor_ids,
        supersample: 2,
        seed: rng.random(),
    };
    let start = Instant::now();
    let mut rendered = render::render(&scene, "accuracy.jpg")?;
    occlude(
        &mut rendered.image,
        &rendered.truth,
        level(Axis::Occlusion) as usize,
        &mut rng,
    );
    let jpeg =
        render::encode_jpeg(&rendered.image, nuisances.jpeg_quality).map_err(|e| e.to_string())?;
    let render_ms = start.elapsed().as_secs_f64() * 1000.0;
    if args.only.is_some() {
        std::fs::create_dir_all(&args.out).map_err(|e| e.to_string())?;
        let path = args.out.join(format!("scene-{}.jpg", spec.index));
        std::fs::write(&path, &jpeg).map_err(|e| e.to_string())?;
        rendered
            .image
            .save(path.with_extension("png"))
            .map_err(|e| e.to_string())?;
        eprintln!("photo: {} (fx {})", path.display(), camera.fx);
    }
    let truth = &rendered.truth;
    let base = truth.serials[0].clone().unwrap_or_default();

    let options = PhotoOptions {
        fx: Some(camera.fx),
        fy: Some(camera.fy),
        cx: Some(camera.cx),
        cy: Some(camera.cy),
        base: Some(base.clone()),
        ..PhotoOptions::default()
    };
    let limits = Limits {
        max_bytes: usize::MAX,
        max_pixels: u64::MAX,
    };
    let inventory = &built.inventory;
    let resolve = |_: &str, ids: &[u32]| {
        Ok(ids
            .iter()
            .filter_map(|id| inventory.get(id).map(|r| (*id, r.clone())))
            .collect())
    };
    let start = Instant::now();
    let mut photo = pipeline::examine(
        worker,
        &Cancel::default(),
        &jpeg,
        limits,
        &options,
        None,
        resolve,
    )
    .map_err(|e| e.to_string())?;
    if args.only.is_some() {
        for e in &photo.estimates {
            eprintln!(
                "{} {}: {} tags, rms {:.2} px, ambiguous {} (other {:?})",
                e.serial,
                e.link,
                e.used.len(),
                e.pose.rms,
                e.pose.ambiguous,
                e.pose.alternative_rms
            );
        }
    }
    let chain_start = Instant::now();
    let outcome = pipeline::chain_of(&photo, catalog, &ChainParams::default(), Some(&base));
    photo.timings.insert("chain", pipeline::ms(chain_start));
    let mut timings: BTreeMap<String, f64> = photo
        .timings
        .iter()
        .map(|(k, v)| (k.to_string(), *v))
        .collect();
    timings.insert("total".into(), start.elapsed().as_secs_f64() * 1000.0);
    timings.insert("render".into(), render_ms);

    // The truth by serial: parent serial, connection angle, joint angle.
    let truth_description = describe::describe(&built.robot, "truth", &built.angles, &[]);
    let mut truth_by_serial = HashMap::new();
    for m in &truth_description.modules {
        let parent = m
            .parent
            .and_then(|p| truth_description.modules[p].serial.clone());
        truth_by_serial.insert(
            m.serial.clone().unwrap_or_default(),
            (parent, m.connection_angle, built.angles[m.index]),
        );
    }

    let mut result = SceneResult {
        truth: truth.chain.clone(),
        all_modules_seen: {
            let seen: std::collections::HashSet<&str> =
                photo.located.iter().map(|t| t.serial.as_str()).collect();
            built
                .robot
                .modules
                .iter()
                .all(|m| m.serial.as_deref().is_some_and(|s| seen.contains(s)))
        },
        visible_tags: truth
            .tags
            .iter()
            .filter(|t| t.visible && !t.distractor)
            .count(),
        detected_tags: photo.located.len(),
        timings_ms: timings,
        ..SceneResult::empty(&spec)
    };
    let Some((_, chain, _)) = outcome else {
        result.error = photo.poses_unavailable.clone();
        return Ok(result);
    };
    result.status = Some(chain.status);
    result.unattached = chain.unattached.clone();
    let (Some(tree), Some(refined)) = (&chain.tree, &chain.refined) else {
        return Ok(result);
    };
    let found = tree.chain();
    let complete = chain.status == ChainStatus::Complete;
    result.exact = complete && found == truth.chain;
    result.wrong_complete = complete && found != truth.chain;
    result.chain = Some(found);
    let angles: Vec<f64> = refined
        .joints
        .iter()
        .map(|j| j.as_ref().map_or(0.0, |j| j.angle))
        .collect();
    let description = describe::describe(&tree.robot, "found", &angles, &[]);
    for m in &description.modules {
        let Some(parent) = m.parent else { continue };
        let serial = m.serial.clone().unwrap_or_default();
        let parent_serial = description.modules[parent].serial.clone();
        result.connections_placed += 1;
        if let Some((truth_parent, truth_angle, _)) = truth_by_serial.get(&serial)
            && *truth_parent == parent_serial
            && *truth_angle == m.connection_angle
        {
            result.connections_right += 1;
        }
    }
    if result.exact {
        for (i, joint) in refined.joints.iter().enumerate() {
            let Some(joint) = joint.as_ref().filter(|j| j.determined) else {
                continue;
            };
            let serial = tree.robot.modules[i].serial.clone().unwrap_or_default();
            if let Some((_, _, angle)) = truth_by_serial.get(&serial) {
                if args.only.is_some() {
                    eprintln!(
                        "{serial}: found {:.2}° σ {:?} from {:?}, truth {:.2}°",
                        joint.angle.to_degrees(),
                        joint.sigma.map(f64::to_degrees),
                        joint.source,
                        angle.to_degrees()
                    );
                }
                result
                    .joint_errors_deg
                    .push((joint.angle - angle).abs().to_degrees());
            }
        }
    }
    Ok(result)
}

fn quantile(sorted: &[f64], q: f64) -> Option<f64> {
    if sorted.is_empty() {
        return None;
    }
    let rank = q * (sorted.len() - 1) as f64;
    let (lo, hi) = (rank.floor() as usize, rank.ceil() as usize);
    Some(sorted[lo] + (sorted[hi] - sorted[lo]) * (rank - lo as f64))
}

#[derive(Debug, Clone, Serialize)]
struct LevelSummary {
    /// `None` for the summary over every scene.
    axis: Option<Axis>,
    level: Option<usize>,
    value: Option<f64>,
    unit: &'static str,
    scenes: usize,
    exact_chain_rate: f64,
    /// The exact-chain rate of the scenes where every module had a tag detected: the chain
    /// search's share, apart from what detection missed.
    exact_rate_all_seen: Option<f64>,
    scenes_all_seen: usize,
    wrong_complete: usize,
    /// Of those, every module had a tag detected.
    wrong_complete_all_seen: usize,
    connection_angle_accuracy: Option<f64>,
    joint_error_median_deg: Option<f64>,
    joint_error_p95_deg: Option<f64>,
    joints_measured: usize,
    tag_recall: f64,
    /// Median stage times, milliseconds.
    stage_ms: BTreeMap<String, f64>,
}

fn summarise(axis: Option<Axis>, level: Option<usize>, results: &[&SceneResult]) -> LevelSummary {
    let n = results.len().max(1) as f64;
    let mut errors: Vec<f64> = results
        .iter()
        .flat_map(|r| r.joint_errors_deg.iter().copied())
        .collect();
    errors.sort_by(f64::total_cmp);
    let placed: usize = results.iter().map(|r| r.connections_placed).sum();
    let right: usize = results.iter().map(|r| r.connections_right).sum();
    let visible: usize = results.iter().map(|r| r.visible_tags).sum();
    let detected: usize = results.iter().map(|r| r.detected_tags).sum();
    let mut stages: BTreeMap<String, Vec<f64>> = BTreeMap::new();
    for r in results {
        for (k, v) in &r.timings_ms {
            stages.entry(k.clone()).or_default().push(*v);
        }
    }
    let stage_ms = stages
        .into_iter()
        .filter_map(|(k, mut v)| {
            v.sort_by(f64::total_cmp);
            quantile(&v, 0.5).map(|m| (k, m))
        })
        .collect();
    LevelSummary {
        axis,
        level,
        value: axis.zip(level).map(|(a, l)| a.values()[l]),
        unit: axis.map_or("", Axis::unit),
        scenes: results.len(),
        exact_chain_rate: results.iter().filter(|r| r.exact).count() as f64 / n,
        exact_rate_all_seen: {
            let seen: Vec<_> = results.iter().filter(|r| r.all_modules_seen).collect();
            (!seen.is_empty())
                .then(|| seen.iter().filter(|r| r.exact).count() as f64 / seen.len() as f64)
        },
        scenes_all_seen: results.iter().filter(|r| r.all_modules_seen).count(),
        wrong_complete: results.iter().filter(|r| r.wrong_complete).count(),
        wrong_complete_all_seen: results
            .iter()
            .filter(|r| r.wrong_complete && r.all_modules_seen)
            .count(),
        connection_angle_accuracy: (placed > 0).then(|| right as f64 / placed as f64),
        joint_error_median_deg: quantile(&errors, 0.5),
        joint_error_p95_deg: quantile(&errors, 0.95),
        joints_measured: errors.len(),
        tag_recall: if visible > 0 {
            (detected as f64 / visible as f64).min(1.0)
        } else {
            0.0
        },
        stage_ms,
    }
}

fn fmt(value: Option<f64>, digits: usize) -> String {
    value.map_or("–".into(), |v| format!("{v:.digits$}"))
}

fn markdown(levels: &[LevelSummary], overall: &LevelSummary, args: &Args, jobs: usize) -> String {
    let mut md = format!(
        "{} scenes ({} per level), {}×{}, random robots of up to 9 modules from the default \
         catalog, `--seed {}`, {jobs} threads.\n\n",
        overall.scenes, args.per_level, args.width, args.height, args.seed
    );
    md += "| nuisance | level | scenes | exact chain | exact, all modules seen | wrong `complete` (all seen) | connection angles | \
           joint error median (°) | p95 (°) | tag recall | decode ms | detect ms | pose ms | \
           chain ms |\n";
    md += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    let stage = |s: &LevelSummary, k: &str| fmt(s.stage_ms.get(k).copied(), 1);
    let row = |name: String, level: String, s: &LevelSummary| {
        format!(
            "| {name} | {level} | {} | {:.0} % | {} | {} ({}) | {} | {} | {} | {:.0} % | {} | {} | {} | {} |\n",
            s.scenes,
            s.exact_chain_rate * 100.0,
            s.exact_rate_all_seen.map_or("–".into(), |r| format!(
                "{:.0} % of {}",
                r * 100.0,
                s.scenes_all_seen
            )),
            s.wrong_complete,
            s.wrong_complete_all_seen,
            s.connection_angle_accuracy
                .map_or("–".into(), |a| format!("{:.1} %", a * 100.0)),
            fmt(s.joint_error_median_deg, 3),
            fmt(s.joint_error_p95_deg, 3),
            s.tag_recall * 100.0,
            stage(s, "decode"),
            stage(s, "detect"),
            stage(s, "pose"),
            stage(s, "chain"),
        )
    };
    for s in levels {
        let (Some(axis), Some(value)) = (s.axis, s.value) else {
            continue;
        };
        md += &row(
            format!("{axis:?}").to_lowercase(),
            format!("{value} {}", s.unit),
            s,
        );
    }
    md += &row("**all**".into(), String::new(), overall);
    md
}

/// Exact-chain rate (top row) and joint error (bottom row) against each nuisance's level.
fn plot(
    levels: &[LevelSummary],
    path: &std::path::Path,
    font: &std::path::Path,
) -> Result<(), String> {
    use plotters::prelude::*;
    let bytes = std::fs::read(font).map_err(|e| format!("font {}: {e}", font.display()))?;
    plotters::style::register_font(
        "sans-serif",
        FontStyle::Normal,
        Box::leak(bytes.into_boxed_slice()),
    )
    .map_err(|_| "not a TrueType font".to_string())?;
    let (width, height) = (1800u32, 700u32);
    // Drawn into a buffer and saved with `image`, so plotters needs no image crate of its own.
    let mut buffer = vec![0u8; (width * height * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut buffer, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let panels = root.split_evenly((2, AXES.len()));
        let max_error = levels
            .iter()
            .filter_map(|l| l.joint_error_p95_deg)
            .fold(0.1_f64, f64::max)
            * 1.15;
        for (column, axis) in AXES.iter().enumerate() {
            let rows: Vec<&LevelSummary> =
                levels.iter().filter(|l| l.axis == Some(*axis)).collect();
            let values = axis.values();
            let label = move |x: &f64| {
                let k = x.round() as usize;
                if (x - x.round()).abs() < 1e-6 && k < LEVELS {
                    format!("{}", values[k])
                } else {
                    String::new()
                }
            };
            let caption = format!("{:?} ({})", axis, axis.unit());
            let mut top = ChartBuilder::on(&panels[column])
                .caption(&caption, ("sans-serif", 18))
                .margin(8)
                .x_label_area_size(28)
                .y_label_area_size(44)
                .build_cartesian_2d(-0.2..(LEVELS as f64 - 0.8), 0.0..1.05)
                .map_err(|e| e.to_string())?;
            top.configure_mesh()
                .x_labels(LEVELS)
                .light_line_style(WHITE)
                .x_label_formatter(&label)
                .y_desc(if column == 0 { "exact chain rate" } else { "" })
                .draw()
                .map_err(|e| e.to_string())?;
            let points: Vec<(f64, f64)> = rows
                .iter()
                .map(|l| (l.level.unwrap_or(0) as f64, l.exact_chain_rate))
                .collect();
            top.draw_series(LineSeries::new(points.clone(), BLUE.stroke_width(2)))
                .map_err(|e| e.to_string())?
                .label("all scenes")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], BLUE));
            top.draw_series(points.iter().map(|p| Circle::new(*p, 4, BLUE.filled())))
                .map_err(|e| e.to_string())?;
            let seen: Vec<(f64, f64)> = rows
                .iter()
                .filter_map(|l| {
                    l.exact_rate_all_seen
                        .map(|r| (l.level.unwrap_or(0) as f64, r))
                })
                .collect();
            top.draw_series(LineSeries::new(seen.clone(), GREEN.stroke_width(2)))
                .map_err(|e| e.to_string())?
                .label("every module seen")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], GREEN));
            top.draw_series(seen.iter().map(|p| Circle::new(*p, 3, GREEN.filled())))
                .map_err(|e| e.to_string())?;
            if column == 0 {
                top.configure_series_labels()
                    .position(SeriesLabelPosition::LowerLeft)
                    .background_style(WHITE.mix(0.8))
                    .border_style(BLACK)
                    .draw()
                    .map_err(|e| e.to_string())?;
            }

            let mut bottom = ChartBuilder::on(&panels[AXES.len() + column])
                .margin(8)
                .x_label_area_size(28)
                .y_label_area_size(44)
                .build_cartesian_2d(-0.2..(LEVELS as f64 - 0.8), 0.0..max_error)
                .map_err(|e| e.to_string())?;
            bottom
                .configure_mesh()
                .x_labels(LEVELS)
                .light_line_style(WHITE)
                .x_label_formatter(&label)
                .y_desc(if column == 0 { "joint error (°)" } else { "" })
                .draw()
                .map_err(|e| e.to_string())?;
            for (pick, colour, name) in [
                (
                    (|l: &LevelSummary| l.joint_error_median_deg)
                        as fn(&LevelSummary) -> Option<f64>,
                    RED,
                    "median",
                ),
                (|l: &LevelSummary| l.joint_error_p95_deg, MAGENTA, "p95"),
            ] {
                let points: Vec<(f64, f64)> = rows
                    .iter()
                    .filter_map(|l| pick(l).map(|v| (l.level.unwrap_or(0) as f64, v)))
                    .collect();
                bottom
                    .draw_series(LineSeries::new(points.clone(), colour.stroke_width(2)))
                    .map_err(|e| e.to_string())?
                    .label(name)
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], colour));
                bottom
                    .draw_series(points.iter().map(|p| Circle::new(*p, 3, colour.filled())))
                    .map_err(|e| e.to_string())?;
            }
            if column == 0 {
                bottom
                    .configure_series_labels()
                    .background_style(WHITE.mix(0.8))
                    .border_style(BLACK)
                    .draw()
                    .map_err(|e| e.to_string())?;
            }
        }
        root.present().map_err(|e| e.to_string())?;
    }
    let file = std::fs::File::create(path).map_err(|e| e.to_string())?;
    let encoder = image::codecs::png::PngEncoder::new_with_quality(
        std::io::BufWriter::new(file),
        image::codecs::png::CompressionType::Best,
        image::codecs::png::FilterType::Adaptive,
    );
    image::ImageEncoder::write_image(
        encoder,
        &buffer,
        width,
        height,
        image::ExtendedColorType::Rgb8,
    )
    .map_err(|e| e.to_string())
}

fn main() -> anyhow::Result<()> {
    let args = Args::parse();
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
                let mut worker = Worker::default();
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let i = args
                        .only
                        .map_or(i, |only| if i == 0 { only } else { usize::MAX });
                    let Some(spec) = specs.get(i) else { break };
                    let result =
                        run_scene(*spec, &args, &catalog, &mut worker).unwrap_or_else(|e| {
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
    let table = markdown(&levels, &overall, &args, jobs);
    let report = json!({
        "command": "cargo bench --bench accuracy -- --jobs N",
        "settings": {
            "scenes": results.len(),
            "per_level": args.per_level,
            "width": args.width,
            "height": args.height,
            "seed": args.seed,
            "jobs": jobs,
            "wall_s": wall_s,
        },
        "overall": overall,
        "levels": levels,
        "scenes": results,
    });
    std::fs::write(
        args.out.join("accuracy.json"),
        serde_json::to_string_pretty(&report)?,
    )?;
    std::fs::write(args.out.join("accuracy.md"), &table)?;
    let plotted = plot(&levels, &args.out.join("accuracy.png"), &args.font);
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
