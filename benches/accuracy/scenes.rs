//! Scene generation: a random robot from the default catalog, its inventory, and its photo at
//! one level of one nuisance (every other nuisance clean).

use std::collections::HashMap;
use std::time::Instant;

use chainsight::camera::Camera;
use chainsight::model::{Catalog, Robot, random::random_assembly};
use chainsight::pipeline::lookup::Resolved;
use chainsight::render::{self, Nuisances, Scene, SceneTag, View};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use crate::Args;
use crate::common;

/// One nuisance and its five levels, clean first.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Axis {
    Distance,
    Blur,
    Noise,
    Jpeg,
    Occlusion,
    Distractors,
}

pub const AXES: [Axis; 6] = [
    Axis::Distance,
    Axis::Blur,
    Axis::Noise,
    Axis::Jpeg,
    Axis::Occlusion,
    Axis::Distractors,
];
pub const LEVELS: usize = 5;

impl Axis {
    /// The level values, in the unit `unit()` names.
    pub fn values(self) -> [f64; LEVELS] {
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

    pub fn unit(self) -> &'static str {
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
pub struct SceneSpec {
    pub index: usize,
    pub axis: Axis,
    pub level: usize,
    pub seed: u64,
}

/// A random robot from the default catalog, its tags numbered in slot order.
pub struct Built {
    pub robot: Robot,
    pub angles: Vec<f64>,
    pub tags: Vec<SceneTag>,
    pub inventory: HashMap<u32, Resolved>,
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
    let inventory = common::inventory(&robot, &tags);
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

/// One photo of a scene with what it shows.
pub struct Shot {
    pub jpeg: Vec<u8>,
    pub truth: render::GroundTruth,
    /// Where the camera stood: azimuth and elevation about the robot's base, radians, and its
    /// distance from the robot's centre, metres.
    pub azimuth: f64,
    pub elevation: f64,
    pub distance: f64,
}

/// A scene's photos (one per `--views`, the robot standing still) with what they show.
pub struct Photographed {
    pub built: Built,
    pub shots: Vec<Shot>,
    pub camera: Camera,
    pub render_ms: f64,
}

/// Renders the scene `spec` names from `--views` camera positions: the first drawn from the
/// seed, the others spread evenly around the robot from it (each a little off, at its own
/// height); with `--only`, writes the photos beside the report.
pub fn photograph(
    spec: SceneSpec,
    args: &Args,
    catalog: &Catalog,
    views: usize,
) -> Result<Photographed, String> {
    let mut rng = ChaCha8Rng::seed_from_u64(spec.seed);
    let built = build_robot(catalog, &mut rng);
    let camera = Camera::with_fov(args.width, args.height, 1.0);
    let first_azimuth = rng.random_range(0.0..std::f64::consts::TAU);
    let start = Instant::now();
    let mut shots = Vec::new();
    for k in 0..views.max(1) {
        let azimuth = if k == 0 {
            first_azimuth
        } else {
            let spread = std::f64::consts::TAU / views as f64;
            first_azimuth + spread * k as f64 + rng.random_range(-0.2..0.2) * spread
        };
        shots.push(shoot(
            spec, args, &built, camera, azimuth, None, None, k, &mut rng,
        )?);
    }
    let render_ms = start.elapsed().as_secs_f64() * 1000.0;
    Ok(Photographed {
        built,
        shots,
        camera,
        render_ms,
    })
}

/// Photo `k` of the scene from where the guidance says (azimuth and elevation in the base
/// frame, radians, and distance from the robot's centre, metres), with noise of its own drawn
/// from the scene's seed.
pub fn shoot_at(
    spec: SceneSpec,
    args: &Args,
    scene: &Photographed,
    (azimuth, elevation, distance): (f64, f64, f64),
    k: usize,
) -> Result<Shot, String> {
    let mut rng = ChaCha8Rng::seed_from_u64(spec.seed.wrapping_add(1_000 + k as u64));
    shoot(
        spec,
        args,
        &scene.built,
        scene.camera,
        azimuth,
        Some(elevation),
        Some(distance),
        k,
        &mut rng,
    )
}

/// One photo of the scene from `azimuth` (and `elevation`, else one drawn; `distance`, else
/// the scene's), at the scene's level of its nuisance.
#[allow(clippy::too_many_arguments)]
fn shoot(
    spec: SceneSpec,
    args: &Args,
    built: &Built,
    camera: Camera,
    azimuth: f64,
    elevation: Option<f64>,
    distance: Option<f64>,
    k: usize,
    rng: &mut ChaCha8Rng,
) -> Result<Shot, String> {
    let value = spec.axis.values()[spec.level];
    let (_, radius) = render::bounding_sphere(&built.robot, &built.angles);
    let fill = radius / camera.narrower_half_fov().sin() * 1.1;
    let elevation = elevation.unwrap_or_else(|| rng.random_range(0.25..0.8));
    let distance = distance.unwrap_or_else(|| {
        fill * if spec.axis == Axis::Distance {
            value
        } else {
            1.0
        }
    });
    let view = View {
        azimuth,
        elevation,
        distance: Some(distance),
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
    let mut rendered = render::render(&scene, "accuracy.jpg")?;
    occlude(
        &mut rendered.image,
        &rendered.truth,
        level(Axis::Occlusion) as usize,
        rng,
    );
    let jpeg =
        render::encode_jpeg(&rendered.image, nuisances.jpeg_quality).map_err(|e| e.to_string())?;
    if args.only.is_some() {
        std::fs::create_dir_all(&args.out).map_err(|e| e.to_string())?;
        let path = args.out.join(format!("scene-{}-{k}.jpg", spec.index));
        std::fs::write(&path, &jpeg).map_err(|e| e.to_string())?;
        rendered
            .image
            .save(path.with_extension("png"))
            .map_err(|e| e.to_string())?;
        eprintln!("photo: {} (fx {})", path.display(), camera.fx);
    }
    Ok(Shot {
        jpeg,
        truth: rendered.truth,
        azimuth,
        elevation,
        distance,
    })
}
