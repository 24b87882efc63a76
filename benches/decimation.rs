//! The decimation sweep: tag recall and detection time against `decimate`, on rendered scenes
//! whose tags span about 30 to 600 pixels, and the automatic choice (no `decimate`) beside them.
//! `cargo bench --bench decimation`

mod common;

use std::collections::HashMap;
use std::time::Instant;

use image::GrayImage;

use chainsight::catalog::DefaultCatalog;
use chainsight::model::Catalog;
use chainsight::pipeline::detect::{AprilTagDetector, DetectorConfig, TagDetector, TagScale, auto};
use chainsight::pipeline::intake::{Limits, intake};
use chainsight::pipeline::lookup::Resolved;

fn main() {
    let limits = Limits {
        max_bytes: 1 << 28,
        max_pixels: 1 << 28,
    };
    // Near and far views of two robots on 12 MP and 3 MP images.
    let mut scenes = Vec::new();
    for (seed, (w, h, distance)) in [
        (4000, 3000, 0.45),
        (4000, 3000, 1.2),
        (4000, 3000, 2.5),
        (2000, 1500, 0.8),
        (2000, 1500, 2.0),
    ]
    .into_iter()
    .enumerate()
    {
        for chain in ["I-T'0-T'0-A0-t0-i0-g0", "G'-I0-T'0-L0-T'0-T0-I'0-G0"] {
            let scene = common::scene(chain, w, h, Some(distance), seed as u64);
            let gray = intake(&scene.jpeg, limits).unwrap().gray;
            let visible: Vec<(u32, f64)> = scene
                .truth
                .tags
                .iter()
                .filter(|t| t.visible && t.pixels >= 30.0)
                .map(|t| (t.id, t.pixels))
                .collect();
            let tags = common::numbered_tags(&scene.robot);
            let inventory = common::inventory(&scene.robot, &tags);
            scenes.push((gray, visible, inventory));
        }
    }
    let sizes: Vec<f64> = scenes
        .iter()
        .flat_map(|s| s.1.iter().map(|v| v.1))
        .collect();
    println!(
        "{} scenes, {} visible tags of {:.0} to {:.0} px",
        scenes.len(),
        sizes.len(),
        sizes.iter().copied().fold(f64::MAX, f64::min),
        sizes.iter().copied().fold(0.0, f64::max)
    );
    println!("| decimate | recall | recall, tags < 60 px | mean detect time per scene |");
    println!("| --- | --- | --- | --- |");
    for decimate in [1.0, 1.5, 2.0, 3.0, 4.0] {
        let mut detector = AprilTagDetector::new(DetectorConfig {
            decimate,
            ..DetectorConfig::default()
        })
        .unwrap();
        row(&decimate.to_string(), &scenes, |gray, _| {
            detector.detect(gray).iter().map(|d| d.id).collect()
        });
    }
    // The automatic choice (what a request without `decimate` gets), with the scenes' inventory.
    let catalog: Catalog = DefaultCatalog::load().unwrap().into();
    let scale = TagScale::of(&catalog);
    let mut detector = AprilTagDetector::new(DetectorConfig::default()).unwrap();
    row("automatic", &scenes, |gray, inventory| {
        let mut sizes = |ids: &[u32]| {
            ids.iter()
                .filter_map(|id| inventory.get(id).map(|r| (*id, r.slot.size)))
                .collect()
        };
        let (tags, _) = auto::detect(&mut detector, gray, scale, &mut sizes);
        tags.iter().map(|d| d.id).collect()
    });
}

/// A rendered scene: its gray image, its visible tags (ID, pixels across) and its inventory.
type SweepScene = (GrayImage, Vec<(u32, f64)>, HashMap<u32, Resolved>);

/// One row of the table: recall over all visible tags and over those under 60 px, and the mean
/// time of `detect` (the IDs it finds) per scene.
fn row(
    label: &str,
    scenes: &[SweepScene],
    mut detect: impl FnMut(&GrayImage, &HashMap<u32, Resolved>) -> Vec<u32>,
) {
    let (mut found, mut total, mut small_found, mut small_total) = (0, 0, 0, 0);
    let start = Instant::now();
    for (gray, visible, inventory) in scenes {
        let ids = detect(gray, inventory);
        for (id, px) in visible {
            total += 1;
            let hit = ids.contains(id);
            found += usize::from(hit);
            if *px < 60.0 {
                small_total += 1;
                small_found += usize::from(hit);
            }
        }
    }
    let per_scene = start.elapsed().as_secs_f64() * 1000.0 / scenes.len() as f64;
    println!(
        "| {label} | {:.1} % | {:.1} % | {per_scene:.0} ms |",
        100.0 * found as f64 / total as f64,
        100.0 * small_found as f64 / small_total.max(1) as f64
    );
}
