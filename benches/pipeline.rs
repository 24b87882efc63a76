//! Decode + detect + pose + chain on a 1 MP and a 12 MP rendered scene, single thread, per stage
//! (and the deconvolution of a blurred photo's extra pass, and the search for a blur on a photo
//! where nothing decodes).
//! `cargo bench --bench pipeline`

mod common;

use chainsight::catalog::DefaultCatalog;
use chainsight::model::Catalog;
use chainsight::pipeline::chain::{self, ChainParams};
use chainsight::pipeline::detect::{AprilTagDetector, DetectorConfig, TagDetector, auto, deblur};
use chainsight::pipeline::intake::{Limits, intake};
use chainsight::pipeline::lookup::LocatedTag;
use chainsight::pipeline::lookup::ModuleStatus;
use chainsight::pipeline::observed_modules;
use chainsight::pipeline::pose::estimate_links;
use criterion::{Criterion, criterion_group, criterion_main};

fn stages(c: &mut Criterion) {
    let catalog = DefaultCatalog::load().unwrap();
    let model_catalog: Catalog = catalog.clone().into();
    let limits = Limits {
        max_bytes: 1 << 28,
        max_pixels: 1 << 28,
    };
    for (label, w, h) in [("1MP", 1152, 864), ("12MP", 4000, 3000)] {
        let scene = common::scene("I-T'0-T'0-A0-t0-i0-g0", w, h, None, 1);
        let gray = intake(&scene.jpeg, limits).unwrap().gray;
        let mut detector = AprilTagDetector::new(DetectorConfig::default()).unwrap();
        let detections = detector.detect(&gray);
        // Located tags straight from the scene's truth (what lookup would give).
        let located: Vec<LocatedTag> = detections
            .iter()
            .filter_map(|d| {
                let t = scene.truth.tags.iter().find(|t| t.id == d.id)?;
                let m = &scene.robot.modules[t.module?];
                let slot = catalog
                    .module_types
                    .iter()
                    .find(|x| x.code == m.code())?
                    .tag_slot(t.slot.as_deref()?)?
                    .clone();
                Some(LocatedTag {
                    detection: d.clone(),
                    serial: format!("m{}", t.module?),
                    type_code: m.code().into(),
                    link: slot.link.clone(),
                    slot: slot.name.clone(),
                    module_status: ModuleStatus::Active,
                    bus_id: None,
                    slot_geometry: slot,
                })
            })
            .collect();
        let mut group = c.benchmark_group(label);
        group.sample_size(10);
        group.bench_function("decode", |b| {
            b.iter(|| intake(&scene.jpeg, limits).unwrap())
        });
        group.bench_function("detect", |b| b.iter(|| detector.detect(&gray)));
        // What a blurred photo's extra pass costs before its reading: the blur measured on one
        // tag, and the whole image through the Wiener filter (`deblur`).
        group.bench_function("blur of one tag", |b| {
            b.iter(|| deblur::blur_sigma(&detections[0], &gray))
        });
        group.bench_function("deconvolve whole image, sigma 2.5 px", |b| {
            b.iter(|| deblur::deconvolved(&gray, [0, 0, w, h], 2.5))
        });
        // Where no photo decodes a tag: the search for a blur at its longest, every σ tried
        // (the scene blurred past reading at any of them); only photos of at most 4 MP.
        if auto::deblurrable(&gray) {
            let nothing = imageproc::filter::gaussian_blur_f32(&gray, 12.0);
            group.bench_function("blur search, nothing found", |b| {
                b.iter(|| auto::search_blur(&mut detector, &nothing, &mut Vec::new()))
            });
        }
        group.bench_function("pose", |b| {
            b.iter(|| estimate_links(&scene.camera, &located))
        });
        let estimates = estimate_links(&scene.camera, &located);
        let (observed, _) = observed_modules(&estimates, &located, &model_catalog);
        let params = ChainParams::default();
        let views = [chain::ViewCamera::reference(scene.camera)];
        group.bench_function("chain", |b| {
            b.iter(|| chain::identify(&views, &observed, &model_catalog, &params, None, None))
        });
        group.finish();
    }
}

criterion_group!(benches, stages);
criterion_main!(benches);
