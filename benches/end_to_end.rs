//! End to end on one thread: the bytes of a JPEG to the answer, per stage, beside a baseline
//! measured in the same run on the same image (the C detector alone at decimate 1 and 2 on
//! the fully decoded image), so every figure is also a ratio that holds on a noisy machine.
//! Beside the times: tag recall and corner error against the renderer's exact corners (or,
//! for the real photos, the C library's own expected detections), and how the chain stage
//! grows with the number of modules.
//!
//! `cargo bench --bench end_to_end` (medians of 7 runs; `-- --runs N` for another count;
//! `-- --chain-only` for the growth table alone; `-- --only TEXT` for the scenes whose label
//! contains it, e.g. to profile one under callgrind, with the growth table still after them).

mod common;

use std::collections::HashMap;
use std::path::Path;
use std::time::Instant;

use chainsight::catalog::{DefaultCatalog, ModuleTypeSpec};
use chainsight::model::Catalog;
use chainsight::pipeline::detect::{
    AprilTagDetector, DetectionPass, DetectorConfig, Detectors, FamilyLimits, TagDetector,
};
use chainsight::pipeline::intake::{Limits, intake};
use chainsight::pipeline::lookup::{Resolved, TagInventory};
use chainsight::pipeline::{self, Cancel, Context, PhotoOptions, View};
use chainsight::render::Nuisances;
use serde_json::{Value, json};

const LIMITS: Limits = Limits {
    max_bytes: 1 << 28,
    max_pixels: 1 << 28,
};

/// Corners a detection is held against: the renderer's exact ones (tags visible and at least
/// 30 px across), or the C library's own detections at decimate 1 for the real photos.
struct Expected {
    corners: Vec<[[f64; 2]; 4]>,
}

struct Case {
    label: String,
    jpeg: Vec<u8>,
    options: PhotoOptions,
    inventory: HashMap<u32, Resolved>,
    expected: Expected,
}

fn median(mut values: Vec<f64>) -> f64 {
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}

fn options_for(camera: &chainsight::camera::Camera) -> PhotoOptions {
    PhotoOptions {
        fx: Some(camera.fx),
        fy: Some(camera.fy),
        cx: Some(camera.cx),
        cy: Some(camera.cy),
        ..PhotoOptions::default()
    }
}

/// The serial of a scene's first module: the base, named as a client that knows where the
/// robot stands sends it.
fn base_of(robot: &chainsight::model::Robot) -> String {
    let first = &robot.modules[0];
    first
        .serial
        .clone()
        .unwrap_or_else(|| format!("{}-0", first.code()))
}

fn rendered(
    label: &str,
    chain: &str,
    size: (u32, u32),
    distance: Option<f64>,
    seed: u64,
    nuisances: Nuisances,
) -> Case {
    let catalog: Catalog = DefaultCatalog::load().unwrap().into();
    let scene = common::scene_with(&catalog, chain, size, distance, seed, nuisances);
    let tags = common::numbered_tags(&scene.robot);
    let corners = scene
        .truth
        .tags
        .iter()
        .filter(|t| t.visible && t.pixels >= 30.0)
        .map(|t| t.corners)
        .collect();
    Case {
        label: label.into(),
        options: PhotoOptions {
            base: Some(base_of(&scene.robot)),
            ..options_for(&scene.camera)
        },
        inventory: common::inventory(&scene.robot, &tags),
        jpeg: scene.jpeg,
        expected: Expected { corners },
    }
}

/// A real photo's row: the first digits of its name and its scale.
fn real_label(path: &Path, scale: f64) -> String {
    let name = path.file_stem().unwrap().to_string_lossy();
    format!("real {} ×{scale}", &name[..8])
}

/// The real photos of the tests, as they are and scaled up to 12 MP (real texture and real
/// tags at a phone's pixel count; no real 12 MP photo of tags is in the repository).
fn real(path: &Path, scale: f64) -> Case {
    let bytes = std::fs::read(path).expect("a test photo");
    let expected: Vec<[[f64; 2]; 4]> = std::fs::read_to_string(path.with_extension("txt"))
        .expect("its detections")
        .lines()
        .map(|line| {
            let numbers: Vec<f64> = line
                .split(|c: char| !(c.is_ascii_digit() || c == '.'))
                .filter(|s| !s.is_empty())
                .skip(1)
                .map(|s| s.parse().unwrap())
                .collect();
            std::array::from_fn(|k| [numbers[2 * k] * scale, numbers[2 * k + 1] * scale])
        })
        .collect();
    let jpeg = if scale == 1.0 {
        bytes
    } else {
        let image = image::load_from_memory(&bytes).unwrap().to_rgb8();
        let (w, h) = (
            (image.width() as f64 * scale).round() as u32,
            (image.height() as f64 * scale).round() as u32,
        );
        let big = image::imageops::resize(&image, w, h, image::imageops::FilterType::CatmullRom);
        // Written as a phone's camera writes its photos: chroma at half resolution each way
        // (4:2:0; the encoder's default at this quality keeps it whole, 4:4:4). The gray image
        // the service reads is the same either way (luma is coded alike); the file has less
        // colour to decode (a fifth less time for these photos).
        let mut out = Vec::new();
        let mut encoder = jpeg_encoder::Encoder::new(&mut out, 92);
        encoder.set_sampling_factor(jpeg_encoder::SamplingFactor::F_2_2);
        encoder
            .encode(&big, w as u16, h as u16, jpeg_encoder::ColorType::Rgb)
            .unwrap();
        out
    };
    Case {
        label: real_label(path, scale),
        jpeg,
        options: PhotoOptions::default(),
        inventory: HashMap::new(),
        expected: Expected { corners: expected },
    }
}

/// Tags found among those expected (nearest centre within a quarter of the tag's side) and the
/// corner error of those found: (recall, mean px, max px).
fn score(found: &[[[f64; 2]; 4]], expected: &Expected) -> (f64, f64, f64) {
    let centre = |c: &[[f64; 2]; 4]| {
        [
            c.iter().map(|p| p[0]).sum::<f64>() / 4.0,
            c.iter().map(|p| p[1]).sum::<f64>() / 4.0,
        ]
    };
    let distance =
        |a: [f64; 2], b: [f64; 2]| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt();
    let mut errors = Vec::new();
    let mut hits = 0;
    for truth in &expected.corners {
        let side = distance(truth[0], truth[2]) / 2f64.sqrt();
        let best = found
            .iter()
            .min_by(|a, b| {
                distance(centre(a), centre(truth)).total_cmp(&distance(centre(b), centre(truth)))
            })
            .filter(|f| distance(centre(f), centre(truth)) < side / 4.0);
        if let Some(f) = best {
            hits += 1;
            errors.extend((0..4).map(|k| distance(f[k], truth[k])));
        }
    }
    let n = expected.corners.len().max(1) as f64;
    let mean = errors.iter().sum::<f64>() / errors.len().max(1) as f64;
    (
        hits as f64 / n,
        mean,
        errors.iter().copied().fold(0.0, f64::max),
    )
}

/// How the answer's tags compare with the C detector's at full resolution on the same image:
/// how many of its tags the answer has, and the largest corner distance between the two.
fn against_full_resolution(found: &[[[f64; 2]; 4]], full: &[[[f64; 2]; 4]]) -> String {
    let centre = |c: &[[f64; 2]; 4]| {
        [
            c.iter().map(|p| p[0]).sum::<f64>() / 4.0,
            c.iter().map(|p| p[1]).sum::<f64>() / 4.0,
        ]
    };
    let (mut shared, mut worst) = (0, 0.0f64);
    for f in full {
        let c = centre(f);
        let near = found.iter().find(|g| {
            let d = centre(g);
            (d[0] - c[0]).hypot(d[1] - c[1]) < 2.0
        });
        if let Some(g) = near {
            shared += 1;
            for k in 0..4 {
                worst = worst.max((g[k][0] - f[k][0]).hypot(g[k][1] - f[k][1]));
            }
        }
    }
    format!("{shared} of {} / {worst:.3}", full.len())
}

/// Milliseconds `f` takes.
fn time(f: impl FnOnce()) -> f64 {
    let start = Instant::now();
    f();
    start.elapsed().as_secs_f64() * 1e3
}

/// The pipeline's entry on the case's photo, as a worker runs it.
fn identify_once(
    case: &Case,
    catalog: &Catalog,
    detectors: &mut Detectors,
) -> pipeline::Identification {
    let inventory: &dyn TagInventory = &case.inventory;
    let mut context = Context {
        catalog,
        inventory,
        limits: LIMITS,
        detectors,
        cancel: &Cancel::default(),
    };
    let view = View::new(&case.jpeg, &case.options, None);
    pipeline::identify(&[view], &case.options, &mut context).expect("identify")
}

/// One pass of the detection stage as the passes table prints it: how it read and what it
/// found (`auto::DetectionPass` without its time).
fn pass_label(pass: &DetectionPass) -> String {
    let mut label = format!("{} @ {}", pass.decimate, pass.contrast);
    if pass.regions.len() > 1 {
        label += &format!(", {} windows", pass.regions.len());
    }
    if let Some(f) = pass.reduced {
        label += &format!(", reduced {f}");
    }
    if let Some(w) = pass.sharpened {
        label += &format!(", sharpened {w:.1} px");
    }
    if let Some(s) = pass.deblurred {
        label += &format!(", deblurred {s:.1} px");
    }
    format!("{label}: {} tags", pass.tags)
}

/// The row of the passes table: each pass of the detection stage with its median time.
fn passes_row(label: &str, passes: &[Vec<DetectionPass>]) -> String {
    let Some(first) = passes.first() else {
        return format!("| {label} | |");
    };
    let cells: Vec<String> = (0..first.len())
        .map(|k| {
            let times: Vec<f64> = passes
                .iter()
                .filter_map(|p| p.get(k))
                .map(|p| p.ms)
                .collect();
            format!("{} — {:.1}", pass_label(&first[k]), median(times))
        })
        .collect();
    format!("| {label} | {} |", cells.join("; "))
}

/// Runs the case and prints its row of the main table; returns its row of the passes table.
/// Each of the `runs` rounds times everything the row compares, one after the other (the C
/// detector at decimate 1 and 2, then the pipeline), so that a machine that grows busier or
/// quieter during the row moves all of its columns alike and the ratios hold.
fn run_case(case: &Case, catalog: &Catalog, runs: usize) -> String {
    let gray = intake(&case.jpeg, LIMITS).unwrap().gray;
    let baseline = |decimate: f32| {
        AprilTagDetector::new(DetectorConfig {
            decimate,
            ..DetectorConfig::default()
        })
        .unwrap()
    };
    let (mut c1, mut c2) = (baseline(1.0), baseline(2.0));
    let found1: Vec<_> = c1.detect(&gray).iter().map(|d| d.corners).collect();
    drop(c2.detect(&gray));

    let mut detectors = Detectors::new(FamilyLimits::only("tag36h11", 2));
    // Not timed: the first use builds the detector's decode table, as a worker does once.
    drop(identify_once(case, catalog, &mut detectors));
    let mut stages: HashMap<String, Vec<f64>> = HashMap::new();
    let (mut totals, mut c1_ms, mut c2_ms) = (Vec::new(), Vec::new(), Vec::new());
    let mut found = Vec::new();
    let mut status = String::new();
    let mut passes = Vec::new();
    for _ in 0..runs {
        c1_ms.push(time(|| drop(c1.detect(&gray))));
        c2_ms.push(time(|| drop(c2.detect(&gray))));
        let start = Instant::now();
        let done = identify_once(case, catalog, &mut detectors);
        totals.push(start.elapsed().as_secs_f64() * 1e3);
        let answer = serde_json::to_value(&done.answer).unwrap();
        for (stage, t) in answer["timings_ms"].as_object().unwrap() {
            stages
                .entry(stage.clone())
                .or_default()
                .push(t.as_f64().unwrap());
        }
        passes.push(done.photos[0].detection_passes.clone());
        found = done.photos[0]
            .located
            .iter()
            .map(|t| t.detection.corners)
            .chain(done.photos[0].rejected.iter().map(|r| r.corners))
            .collect();
        status = format!(
            "{} {}",
            answer["status"].as_str().unwrap_or("-"),
            answer["chain"].as_str().unwrap_or("")
        );
    }
    let (c1, c2) = (median(c1_ms), median(c2_ms));
    let stage = |name: &str| stages.get(name).map_or(0.0, |v| median(v.clone()));
    let total = median(totals);
    let (recall, mean, max) = score(&found, &case.expected);
    let (recall1, ..) = score(&found1, &case.expected);
    let from_full = against_full_resolution(&found, &found1);
    println!(
        "| {} | {:.1} | {:.1} | {:.1} | {:.1} | **{:.1}** | {:.1} | {:.1} | {:.2} | {:.0} % ({:.0} %) | {:.3} / {:.2} | {} | {} |",
        case.label,
        stage("decode"),
        stage("detect"),
        stage("pose"),
        stage("chain"),
        total,
        c1,
        c2,
        total / c2,
        recall * 100.0,
        recall1 * 100.0,
        mean,
        max,
        from_full,
        status.trim()
    );
    passes_row(&case.label, &passes)
}

/// The default catalog with a two-way hub (an L link with a second output on its side), for
/// trees.
fn catalog_with_hub() -> Catalog {
    let mut catalog = DefaultCatalog::load().unwrap();
    let link = catalog.module_types.iter().find(|t| t.code == "L").unwrap();
    let mut hub: Value = serde_json::to_value(link).unwrap();
    hub["code"] = json!("Hub");
    hub["name"] = json!("Two-way hub");
    let mut side = hub["outputs"][0].clone();
    side["name"] = json!("side");
    side["origin"] =
        json!({"xyz": [0.04, 0.0, 0.0], "rpy": [0.0, std::f64::consts::FRAC_PI_2, 0.0]});
    hub["outputs"].as_array_mut().unwrap().push(side);
    let hub: ModuleTypeSpec = serde_json::from_value(hub).unwrap();
    catalog.module_types.push(hub);
    catalog.into()
}

fn main() {
    let runs = std::env::args()
        .skip_while(|a| a != "--runs")
        .nth(1)
        .and_then(|n| n.parse().ok())
        .unwrap_or(7);
    let only = std::env::args().skip_while(|a| a != "--only").nth(1);
    let catalog: Catalog = DefaultCatalog::load().unwrap().into();
    let arm = "I-T'0-T'0-A0-t0-i0-g0";
    let biped = "G'-I0-T'0-L0-T'0-T0-I'0-G0";
    let photos = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/apriltag-photos");
    let mut real_photos: Vec<_> = std::fs::read_dir(&photos)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "jpg"))
        .collect();
    real_photos.sort();

    println!(
        "one thread, medians of {runs} runs, milliseconds; C dec 1 / dec 2: the C detector alone on the decoded image; each run times every column in turn"
    );
    println!(
        "recall: of the expected tags, found by the answer's path (in brackets: by the C detector at decimate 1)"
    );
    println!();
    // `--chain-only`: just the growth table below (for profiling the chain stage).
    if !std::env::args().any(|a| a == "--chain-only") {
        println!(
            "| scene | decode | detect | pose | chain | total | C dec 1 | C dec 2 | total / C dec 2 | recall | corner error mean / max px | tags of C dec 1 found / largest corner distance px | answer |"
        );
        println!("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |");
        // Each scene built only when wanted (`--only`): a render takes a while, far longer under
        // a profiler.
        let wanted = |label: &str| only.as_ref().is_none_or(|o| label.contains(o.as_str()));
        let sharp = Nuisances::default;
        // Defocused: a photo whose optics carry less than its pixel count.
        let defocused = Nuisances {
            defocus_sigma: 3.0,
            ..Nuisances::default()
        };
        let scenes = [
            ("12 MP arm, near", arm, (4000, 3000), Some(0.45), 0, sharp()),
            ("12 MP arm, far", arm, (4000, 3000), Some(2.0), 1, sharp()),
            (
                "12 MP biped, near",
                biped,
                (4000, 3000),
                Some(0.8),
                2,
                sharp(),
            ),
            (
                "12 MP biped, far",
                biped,
                (4000, 3000),
                Some(2.5),
                3,
                sharp(),
            ),
            (
                "12 MP arm, near, defocused 3 px",
                arm,
                (4000, 3000),
                Some(0.45),
                0,
                defocused,
            ),
            ("1 MP arm", arm, (1152, 864), None, 4, sharp()),
            ("1 MP biped", biped, (1152, 864), None, 5, sharp()),
        ];
        let mut cases: Vec<Case> = scenes
            .into_iter()
            .filter(|scene| wanted(scene.0))
            .map(|(label, chain, size, distance, seed, nuisances)| {
                rendered(label, chain, size, distance, seed, nuisances)
            })
            .collect();
        for path in &real_photos {
            for scale in [1.0, 5.0] {
                if wanted(&real_label(path, scale)) {
                    cases.push(real(path, scale));
                }
            }
        }
        let passes: Vec<String> = cases
            .iter()
            .map(|case| run_case(case, &catalog, runs))
            .collect();
        println!();
        println!(
            "where detection's time goes: each pass (decimate @ contrast floor, what it read) and its median ms, the copy it reads made included (the first, the measure of the photo's sharpness)"
        );
        println!();
        println!("| scene | passes |");
        println!("| --- | --- |");
        for row in passes {
            println!("{row}");
        }
    }

    println!();
    println!("chain stage (search + refinement) against robot size, 3 MP renders, decimate 1:");
    println!();
    println!("| robot | modules | modules seen | chain ms | answer |");
    println!("| --- | --- | --- | --- | --- |");
    let with_hub = catalog_with_hub();
    for (chain, modules) in [
        ("I-T0-G0", 3),
        ("I-T0-A0-t0-g0", 5),
        (arm, 7),
        ("I-T0-T0-L0-T0-A0-t0-i0-g0", 9),
        ("I-T0-Hub0[T0-T0-G0][T0-A0-g0]", 9),
        ("I-T0-T0-Hub0[T0-T0-L0-T0-G0][T0-T0-A0-t0-g0]", 14),
        ("I-T0-T0-Hub0[T0-T0-L0-T0-G0][T0-T0-A0-t0-i0-g0]", 15),
    ] {
        let scene = common::scene_in(&with_hub, chain, 2000, 1500, None, 7);
        let tags = common::numbered_tags(&scene.robot);
        let inventory = common::inventory(&scene.robot, &tags);
        let options = PhotoOptions {
            decimate: Some(1.0),
            base: Some(base_of(&scene.robot)),
            ..options_for(&scene.camera)
        };
        let mut detectors = Detectors::new(FamilyLimits::only("tag36h11", 2));
        let cancel = Cancel::default();
        let mut chain_ms = Vec::new();
        let mut seen = 0;
        let mut status = String::new();
        for _ in 0..runs {
            let mut context = Context {
                catalog: &with_hub,
                inventory: &inventory,
                limits: LIMITS,
                detectors: &mut detectors,
                cancel: &cancel,
            };
            let view = View::new(&scene.jpeg, &options, None);
            let done = pipeline::identify(&[view], &options, &mut context).expect("identify");
            let answer = serde_json::to_value(&done.answer).unwrap();
            chain_ms.push(answer["timings_ms"]["chain"].as_f64().unwrap_or(0.0));
            seen = answer["modules"].as_array().map_or(0, Vec::len)
                + answer["unattached"].as_array().map_or(0, Vec::len);
            status = format!(
                "{} {}",
                answer["status"].as_str().unwrap_or("-"),
                answer["chain"].as_str().unwrap_or("")
            );
        }
        println!(
            "| `{chain}` | {modules} | {seen} | {:.1} | {} |",
            median(chain_ms),
            status.trim()
        );
    }
}
