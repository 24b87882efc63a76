//! `chainsight render`: builds a scene from the inventory (serials, their tags) and writes
//! the image and its ground truth. The thin layer between the database and the renderer.

use std::collections::{BTreeSet, HashMap};
use std::path::{Path, PathBuf};

use anyhow::{Context, anyhow, bail};
use rand::seq::IndexedRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Deserialize;
use sqlx::SqlitePool;

use crate::camera::Camera;
use crate::db::{self, modules::Status};
use crate::describe;
use crate::model::{self, Robot};
use crate::render::{self, Background, Nuisances, Scene, SceneTag, View};

#[derive(Debug, Clone, clap::Args)]
pub struct RenderArgs {
    /// The inventory to take serials and tags from (created and seeded if missing).
    #[arg(long, env = "CHAINSIGHT_DATABASE", default_value = "./chainsight.db")]
    pub database: PathBuf,
    /// The robot in the paper's notation, e.g. "I-T'0-T'0-A0-t0-i0-g0".
    #[arg(long, conflicts_with = "random", required_unless_present = "random")]
    pub chain: Option<String>,
    /// Render a random valid robot drawn from the seed instead.
    #[arg(long)]
    pub random: bool,
    /// Joint angles in radians: comma-separated in chain order of the joint modules, or a
    /// JSON object from serial or joint name to angle. Joints not given are drawn from the
    /// seed within their limits.
    #[arg(long)]
    pub joints: Option<String>,
    /// Comma-separated serials, base to end; by default free serials of the right types.
    #[arg(long)]
    pub serials: Option<String>,
    /// Camera as JSON, every field optional: width, height, fx, fy, cx, cy, distortion
    /// [k1,k2,p1,p2,k3], hfov (radians), azimuth, elevation (radians), distance (m).
    #[arg(long)]
    pub camera: Option<String>,
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Samples per pixel along each axis (anti-aliasing); by default 3 up to 2 MP, else 2.
    #[arg(long)]
    pub supersample: Option<u32>,
    #[arg(long, value_enum, default_value = "texture")]
    pub background: BackgroundArg,
    /// Brightness change across the image (0 to 0.6).
    #[arg(long, default_value_t = 0.0)]
    pub light_gradient: f64,
    /// Sensor noise, grey levels.
    #[arg(long, default_value_t = 0.0)]
    pub noise: f64,
    /// Defocus blur sigma, pixels.
    #[arg(long, default_value_t = 0.0)]
    pub defocus: f64,
    /// Motion blur length, pixels.
    #[arg(long, default_value_t = 0.0)]
    pub motion_blur: f64,
    #[arg(long, default_value_t = 95)]
    pub jpeg_quality: u8,
    /// Tags that are not in the inventory, floating about the robot.
    #[arg(long, default_value_t = 0)]
    pub distractors: u32,
    /// The image to write; the ground truth goes beside it as `.json`.
    #[arg(long)]
    pub out: PathBuf,
}

#[derive(Debug, Clone, Copy, clap::ValueEnum)]
pub enum BackgroundArg {
    Plain,
    Texture,
    Clutter,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct CameraArg {
    width: Option<u32>,
    height: Option<u32>,
    fx: Option<f64>,
    fy: Option<f64>,
    cx: Option<f64>,
    cy: Option<f64>,
    distortion: Option<[f64; 5]>,
    hfov: Option<f64>,
    azimuth: Option<f64>,
    elevation: Option<f64>,
    distance: Option<f64>,
}

/// Renders per the arguments and writes the image and its ground truth.
pub async fn run(args: RenderArgs) -> anyhow::Result<(PathBuf, PathBuf)> {
    let database = db::connect(&args.database).await?;
    db::seed_once(&database.writer, true).await?;
    let result = render_to_files(&database.pool, &args).await;
    database.close().await;
    result
}

struct Inventory {
    /// Active modules by type, oldest first: (serial, tags).
    free: HashMap<String, Vec<(String, Vec<db::modules::ModuleTag>)>>,
    used_ids: BTreeSet<(String, i64)>,
}

async fn inventory(pool: &SqlitePool) -> anyhow::Result<Inventory> {
    let mut free: HashMap<String, Vec<(String, Vec<db::modules::ModuleTag>)>> = HashMap::new();
    let mut used_ids = BTreeSet::new();
    let mut after = 0;
    loop {
        let (page, next) = db::modules::list(pool, &Default::default(), after, 500).await?;
        for m in page {
            used_ids.extend(m.tags.iter().map(|t| (t.family.clone(), t.tag_id)));
            if m.status == Status::Active {
                free.entry(m.type_code.clone())
                    .or_default()
                    .push((m.serial.clone(), m.tags.clone()));
            }
        }
        match next {
            Some(n) => after = n,
            None => return Ok(Inventory { free, used_ids }),
        }
    }
}

pub async fn render_to_files(
    pool: &SqlitePool,
    args: &RenderArgs,
) -> anyhow::Result<(PathBuf, PathBuf)> {
    let mut rng = ChaCha8Rng::seed_from_u64(args.seed);
    let catalog = db::load_catalog(pool).await?;
    let mut stock = inventory(pool).await?;

    let mut assembly = match (&args.chain, args.random) {
        (Some(chain), _) => {
            model::parse(chain)
                .map_err(|e| anyhow!("--chain: {e}"))?
                .assembly
        }
        (None, true) => {
            let available = stock
                .free
                .iter()
                .map(|(k, v)| (k.clone(), v.len()))
                .collect();
            model::random::random_assembly(&mut rng, &catalog, 9, &available)
                .ok_or_else(|| anyhow!("the inventory has no module to build a robot from"))?
        }
        (None, false) => bail!("give --chain or --random"),
    };
    if let Some(serials) = &args.serials {
        let list: Vec<&str> = serials.split(',').map(str::trim).collect();
        if list.len() != assembly.modules.len() {
            bail!(
                "--serials names {} modules, the chain has {}",
                list.len(),
                assembly.modules.len()
            );
        }
        for (m, s) in assembly.modules.iter_mut().zip(list) {
            m.serial = Some(s.to_string());
        }
    }
    // Modules without a serial take the oldest free one of their type.
    let named: BTreeSet<String> = assembly
        .modules
        .iter()
        .filter_map(|m| m.serial.clone())
        .collect();
    for m in &mut assembly.modules {
        if m.serial.is_none() {
            let pool = stock.free.entry(m.code.clone()).or_default();
            pool.retain(|(s, _)| !named.contains(s));
            if pool.is_empty() {
                bail!("the inventory has no free serial of type {}", m.code);
            }
            m.serial = Some(pool.remove(0).0);
        }
    }
    let robot = Robot::from_assembly(&assembly, &catalog).map_err(|errors| {
        anyhow!(
            errors
                .iter()
                .map(|e| format!("module {}: {}", e.module, e.message))
                .collect::<Vec<_>>()
                .join("; ")
        )
    })?;

    // Tags of the serials, straight from the inventory.
    let mut tags = Vec::new();
    for (index, m) in robot.modules.iter().enumerate() {
        let serial = m
            .serial
            .as_deref()
            .expect("every module has a serial by now");
        let stored = db::modules::get(pool, serial)
            .await
            .with_context(|| format!("serial {serial}"))?;
        if stored.type_code != m.code() {
            bail!(
                "{serial} is a {}, the chain has a {} in its place",
                stored.type_code,
                m.code()
            );
        }
        for t in stored.tags {
            tags.push(SceneTag {
                module: index,
                slot: t.slot,
                family: t.family,
                id: u32::try_from(t.tag_id)?,
            });
        }
    }

    // Joint angles: those given, the rest drawn within the limits.
    let given = match &args.joints {
        None => None,
        Some(text) if text.trim_start().starts_with('{') => {
            Some(describe::JointInput::Map(serde_json::from_str(text)?))
        }
        Some(text) => Some(describe::JointInput::List(
            text.split(',')
                .map(|v| v.trim().parse::<f64>())
                .collect::<Result<_, _>>()
                .context("--joints")?,
        )),
    };
    let mut angles = describe::joint_angles(&robot, given.as_ref()).map_err(|errors| {
        anyhow!(
            errors
                .iter()
                .map(|e| format!("--joints{}: {}", e.at, e.message))
                .collect::<Vec<_>>()
                .join("; ")
        )
    })?;
    let explicit: BTreeSet<usize> = match &given {
        None => BTreeSet::new(),
        Some(describe::JointInput::List(_)) => robot.joint_modules().into_iter().collect(),
        Some(describe::JointInput::Map(map)) => robot
            .joint_modules()
            .into_iter()
            .filter(|i| {
                map.contains_key(&describe::joint_name(&robot, *i))
                    || robot.modules[*i]
                        .serial
                        .as_ref()
                        .is_some_and(|s| map.contains_key(s))
            })
            .collect(),
    };
    for index in robot.joint_modules() {
        if !explicit.contains(&index) {
            let joint = robot.modules[index]
                .spec
                .joint
                .as_ref()
                .expect("a joint module");
            // Two thirds of the range: wide poses without folding the arm into itself.
            let (lo, hi) = (joint.lower * 0.66, joint.upper * 0.66);
            angles[index] = rng.random_range(lo..=hi);
        }
    }

    let cam: CameraArg = match &args.camera {
        Some(text) => serde_json::from_str(text).context("--camera")?,
        None => CameraArg::default(),
    };
    let (width, height) = (cam.width.unwrap_or(1280), cam.height.unwrap_or(960));
    let mut camera = Camera::with_fov(width, height, cam.hfov.unwrap_or(1.0));
    camera.fx = cam.fx.unwrap_or(camera.fx);
    camera.fy = cam.fy.unwrap_or(camera.fx);
    camera.cx = cam.cx.unwrap_or(camera.cx);
    camera.cy = cam.cy.unwrap_or(camera.cy);
    camera.distortion = cam.distortion.unwrap_or_default();
    let view = View {
        azimuth: cam
            .azimuth
            .unwrap_or_else(|| rng.random_range(0.0..std::f64::consts::TAU)),
        elevation: cam.elevation.unwrap_or_else(|| rng.random_range(0.25..0.8)),
        distance: cam.distance,
    };
    let camera_pose = render::place_camera(&robot, &angles, &camera, view);

    let family = "tag36h11";
    let count = crate::tagfamily::TagFamilyCodes::get(family).map_or(0, |f| f.codes.len()) as u32;
    let unused: Vec<u32> = (0..count)
        .filter(|id| {
            !stock
                .used_ids
                .contains(&(family.to_string(), i64::from(*id)))
        })
        .collect();
    let distractor_ids: Vec<(String, u32)> = (0..args.distractors)
        .filter_map(|_| unused.choose(&mut rng).map(|id| (family.to_string(), *id)))
        .collect();
    stock.used_ids.clear();

    let pixels = u64::from(width) * u64::from(height);
    let scene = Scene {
        robot: &robot,
        angles,
        tags,
        camera,
        camera_pose,
        nuisances: Nuisances {
            background: match args.background {
                BackgroundArg::Plain => Background::Plain,
                BackgroundArg::Texture => Background::Texture,
                BackgroundArg::Clutter => Background::Clutter,
            },
            light_gradient: args.light_gradient,
            noise_sigma: args.noise,
            defocus_sigma: args.defocus,
            motion_blur: args.motion_blur,
            jpeg_quality: args.jpeg_quality,
            distractors: args.distractors,
        },
        distractor_ids,
        supersample: args
            .supersample
            .unwrap_or(if pixels <= 2_100_000 { 3 } else { 2 }),
        seed: rng.random(),
    };
    let image_name = args
        .out
        .file_name()
        .and_then(|n| n.to_str())
        .unwrap_or("scene.jpg")
        .to_string();
    let rendered = render::render(&scene, &image_name).map_err(|e| anyhow!(e))?;
    write_outputs(&args.out, &rendered, args.jpeg_quality)
}

fn write_outputs(
    out: &Path,
    rendered: &render::Rendered,
    quality: u8,
) -> anyhow::Result<(PathBuf, PathBuf)> {
    let is_png = out
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("png"));
    let bytes = if is_png {
        let mut buf = std::io::Cursor::new(Vec::new());
        rendered.image.write_to(&mut buf, image::ImageFormat::Png)?;
        buf.into_inner()
    } else {
        render::encode_jpeg(&rendered.image, quality)?
    };
    std::fs::write(out, bytes).with_context(|| format!("writing {}", out.display()))?;
    let json_path = out.with_extension("json");
    std::fs::write(
        &json_path,
        serde_json::to_string_pretty(&rendered.truth)? + "\n",
    )?;
    Ok((out.to_path_buf(), json_path))
}
