// Each bench uses a different part of this module.
#![allow(dead_code)]

//! Scenes for the benchmarks, made without a database: the default catalog, tag IDs given in
//! slot order.

use chainsight::camera::Camera;
use chainsight::catalog::DefaultCatalog;
use std::collections::HashMap;

use chainsight::model::{Catalog, Robot, parse};
use chainsight::pipeline::lookup::{ModuleStatus, Resolved};
use chainsight::render::{self, Nuisances, Scene, SceneTag, View};

pub struct BenchScene {
    pub jpeg: Vec<u8>,
    pub truth: render::GroundTruth,
    pub robot: Robot,
    pub camera: Camera,
}

pub fn scene(chain: &str, width: u32, height: u32, distance: Option<f64>, seed: u64) -> BenchScene {
    let catalog: Catalog = DefaultCatalog::load().unwrap().into();
    scene_in(&catalog, chain, width, height, distance, seed)
}

/// A scene of `chain` built from `catalog`.
pub fn scene_in(
    catalog: &Catalog,
    chain: &str,
    width: u32,
    height: u32,
    distance: Option<f64>,
    seed: u64,
) -> BenchScene {
    scene_with(
        catalog,
        chain,
        (width, height),
        distance,
        seed,
        Nuisances::default(),
    )
}

/// A scene of `chain` built from `catalog`, with `nuisances`.
pub fn scene_with(
    catalog: &Catalog,
    chain: &str,
    (width, height): (u32, u32),
    distance: Option<f64>,
    seed: u64,
    nuisances: Nuisances,
) -> BenchScene {
    let robot = Robot::from_assembly(&parse(chain).unwrap().assembly, catalog).unwrap();
    let tags = numbered_tags(&robot);
    let angles: Vec<f64> = (0..robot.modules.len())
        .map(|i| 0.35 * ((i as f64 + seed as f64) * 1.3).sin())
        .collect();
    let camera = Camera::with_fov(width, height, 1.0);
    let view = View {
        azimuth: 0.7 + seed as f64,
        elevation: 0.45,
        distance,
    };
    let camera_pose = render::place_camera(&robot, &angles, &camera, view);
    let s = Scene {
        robot: &robot,
        angles,
        tags,
        camera,
        camera_pose,
        nuisances,
        distractor_ids: Vec::new(),
        supersample: 2,
        seed,
    };
    let rendered = render::render(&s, "bench.jpg").unwrap();
    let jpeg = render::encode_jpeg(&rendered.image, 92).unwrap();
    BenchScene {
        jpeg,
        truth: rendered.truth,
        robot,
        camera,
    }
}

/// One tag36h11 tag on every slot of every module, IDs counted from 0 in slot order.
pub fn numbered_tags(robot: &Robot) -> Vec<SceneTag> {
    let mut tags = Vec::new();
    for (index, m) in robot.modules.iter().enumerate() {
        for slot in &m.spec.tag_slots {
            tags.push(SceneTag {
                module: index,
                slot: slot.name.clone(),
                family: "tag36h11".into(),
                id: tags.len() as u32,
            });
        }
    }
    tags
}

/// The inventory of those tags, as the lookup stage sees it: each module under its serial (or
/// `<code>-<index>` where the robot names none), active, its index as bus ID.
pub fn inventory(robot: &Robot, tags: &[SceneTag]) -> HashMap<u32, Resolved> {
    tags.iter()
        .filter_map(|t| {
            let m = &robot.modules[t.module];
            let slot = m.spec.tag_slots.iter().find(|s| s.name == t.slot)?;
            let resolved = Resolved {
                serial: m
                    .serial
                    .clone()
                    .unwrap_or_else(|| format!("{}-{}", m.code(), t.module)),
                type_code: m.code().to_string(),
                status: ModuleStatus::Active,
                bus_id: Some(t.module as i64),
                slot: slot.clone(),
            };
            Some((t.id, resolved))
        })
        .collect()
}
