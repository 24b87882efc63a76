//! Synthetic scenes with ground truth: a robot model at some joint angles, seen by a camera
//! with distortion, rendered on the CPU (deterministic for a seed), with optional nuisances.
//! The ground truth says where every link and tag is; `docs/scenes.md` documents it.

pub mod effects;
pub mod raster;

use nalgebra::{Isometry3, Point2, Point3, Rotation3, Translation3, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::camera::Camera;
use crate::catalog::{Pose, Shape};
use crate::describe;
use crate::model::Robot;
use crate::tagfamily::{TagBitmap, TagFamilyCodes};
pub use effects::Background;
use raster::{Framebuffer, Material, Pinhole, Triangle};

/// Image-space and scene nuisances; all off by default except a textured background.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Nuisances {
    pub background: Background,
    /// Relative brightness change across the image, 0 to about 0.6.
    pub light_gradient: f64,
    /// Sensor noise, grey levels (0–255 scale).
    pub noise_sigma: f64,
    /// Defocus blur, pixels.
    pub defocus_sigma: f64,
    /// Motion blur length, pixels.
    pub motion_blur: f64,
    /// JPEG quality, 1–100.
    pub jpeg_quality: u8,
    /// Tags that are not in the inventory, floating about the robot (the paper's false
    /// detections).
    pub distractors: u32,
}

impl TagTruth {
    /// A tag before it is projected: where it belongs, nothing yet about the image.
    fn unplaced(
        family: &str,
        id: u32,
        size: f64,
        on: Option<(usize, Option<String>, String)>,
    ) -> Self {
        let (module, serial, slot) = match on {
            Some((module, serial, slot)) => (Some(module), serial, Some(slot)),
            None => (None, None, None),
        };
        TagTruth {
            family: family.to_string(),
            id,
            distractor: module.is_none(),
            module,
            serial,
            slot,
            size,
            corners: [[0.0; 2]; 4],
            center: [0.0; 2],
            facing: false,
            visible_fraction: 0.0,
            visible: false,
            pixels: 0.0,
        }
    }
}

impl Default for Nuisances {
    fn default() -> Self {
        Nuisances {
            background: Background::Texture,
            light_gradient: 0.0,
            noise_sigma: 0.0,
            defocus_sigma: 0.0,
            motion_blur: 0.0,
            jpeg_quality: 95,
            distractors: 0,
        }
    }
}

/// A tag stuck on a module of the robot.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneTag {
    pub module: usize,
    pub slot: String,
    pub family: String,
    pub id: u32,
}

/// Where the camera looks from, when no explicit pose is given.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct View {
    /// Around the base's z axis, radians.
    pub azimuth: f64,
    /// Above the base's x-y plane, radians.
    pub elevation: f64,
    /// From the robot's centre, metres; by default far enough to see it whole.
    pub distance: Option<f64>,
}

pub struct Scene<'a> {
    pub robot: &'a Robot,
    /// Joint angle per module (0 for modules without a joint).
    pub angles: Vec<f64>,
    pub tags: Vec<SceneTag>,
    pub camera: Camera,
    /// The camera's pose in the robot's base frame (T_base_camera).
    pub camera_pose: Isometry3<f64>,
    pub nuisances: Nuisances,
    /// Family and IDs for distractor tags (IDs the inventory does not use).
    pub distractor_ids: Vec<(String, u32)>,
    /// Samples per pixel along each axis.
    pub supersample: u32,
    pub seed: u64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CameraTruth {
    #[serde(flatten)]
    pub camera: Camera,
    /// The robot's base frame in the camera frame (T_camera_base).
    pub base_pose: Pose,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LinkTruth {
    pub module: usize,
    pub serial: Option<String>,
    #[serde(rename = "type")]
    pub type_code: String,
    pub link: String,
    /// The URDF link name.
    pub name: String,
    /// Pose in the camera frame.
    pub pose: Pose,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TagTruth {
    pub family: String,
    pub id: u32,
    /// The module the tag is on; `None` for a distractor.
    pub module: Option<usize>,
    pub serial: Option<String>,
    pub slot: Option<String>,
    pub distractor: bool,
    /// Edge of the black square, metres.
    pub size: f64,
    /// Pixel coordinates (centre of the top-left pixel at (0.5, 0.5)) in the detector's
    /// order: bottom-left, bottom-right, top-right, top-left of the upright tag.
    pub corners: [[f64; 2]; 4],
    pub center: [f64; 2],
    /// The tag's face turns toward the camera.
    pub facing: bool,
    /// Share of a 5 × 5 grid over the black square that is in the image and not hidden.
    pub visible_fraction: f64,
    /// Facing the camera, wholly in the image and nothing in front of it.
    pub visible: bool,
    /// Mean edge length in pixels.
    pub pixels: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GroundTruth {
    /// The image file the truth describes.
    pub image: String,
    pub seed: u64,
    /// The chain in the paper's notation.
    pub chain: String,
    /// Serials from base to end (in the chain's order).
    pub serials: Vec<Option<String>>,
    /// Joint angles by serial (or URDF joint name where no serial), radians.
    pub joints: serde_json::Map<String, serde_json::Value>,
    pub camera: CameraTruth,
    pub links: Vec<LinkTruth>,
    pub tags: Vec<TagTruth>,
    pub nuisances: Nuisances,
}

pub struct Rendered {
    pub image: image::RgbImage,
    pub truth: GroundTruth,
}

fn pose_isometry(x: f64, y: f64, z: f64, rotation: Rotation3<f64>) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(x, y, z),
        UnitQuaternion::from_rotation_matrix(&rotation),
    )
}

/// Triangles of a primitive in its own frame.
fn primitive(shape: &Shape) -> Vec<[Point3<f64>; 3]> {
    let mut tris = Vec::new();
    match shape {
        Shape::Box { size } => {
            let h = [size[0] / 2.0, size[1] / 2.0, size[2] / 2.0];
            let c = |i: usize| {
                Point3::new(
                    if i & 1 == 0 { -h[0] } else { h[0] },
                    if i & 2 == 0 { -h[1] } else { h[1] },
                    if i & 4 == 0 { -h[2] } else { h[2] },
                )
            };
            for [a, b, cc, d] in [
                [0, 1, 3, 2],
                [4, 6, 7, 5],
                [0, 4, 5, 1],
                [2, 3, 7, 6],
                [0, 2, 6, 4],
                [1, 5, 7, 3],
            ] {
                tris.push([c(a), c(b), c(cc)]);
                tris.push([c(a), c(cc), c(d)]);
            }
        }
        Shape::Cylinder { radius, length } => {
            const N: usize = 32;
            let ring = |k: usize, z: f64| {
                let a = std::f64::consts::TAU * k as f64 / N as f64;
                Point3::new(radius * a.cos(), radius * a.sin(), z)
            };
            let (z0, z1) = (-length / 2.0, length / 2.0);
            for k in 0..N {
                let (a0, a1, b0, b1) = (ring(k, z0), ring(k + 1, z0), ring(k, z1), ring(k + 1, z1));
                tris.push([a0, a1, b1]);
                tris.push([a0, b1, b0]);
                tris.push([Point3::new(0.0, 0.0, z0), a1, a0]);
                tris.push([Point3::new(0.0, 0.0, z1), b0, b1]);
            }
        }
        Shape::Sphere { radius } => {
            const LAT: usize = 12;
            const LON: usize = 24;
            let p = |i: usize, j: usize| {
                let th = std::f64::consts::PI * i as f64 / LAT as f64;
                let ph = std::f64::consts::TAU * j as f64 / LON as f64;
                Point3::new(
                    radius * th.sin() * ph.cos(),
                    radius * th.sin() * ph.sin(),
                    radius * th.cos(),
                )
            };
            for i in 0..LAT {
                for j in 0..LON {
                    tris.push([p(i, j), p(i + 1, j), p(i + 1, j + 1)]);
                    tris.push([p(i, j), p(i + 1, j + 1), p(i, j + 1)]);
                }
            }
        }
    }
    tris
}

/// The corners of a square of edge `size` in its own frame, detector order.
pub fn square_corners(size: f64) -> [Point3<f64>; 4] {
    let h = size / 2.0;
    [
        Point3::new(-h, -h, 0.0),
        Point3::new(h, -h, 0.0),
        Point3::new(h, h, 0.0),
        Point3::new(-h, h, 0.0),
    ]
}

/// A placed tag, in the camera frame.
struct PlacedTag {
    truth_index: usize,
    pose: Isometry3<f64>,
    size: f64,
    bitmap: TagBitmap,
}

/// A plausible camera pose (T_base_camera) that shows the whole robot.
pub fn place_camera(robot: &Robot, angles: &[f64], camera: &Camera, view: View) -> Isometry3<f64> {
    let (center, radius) = bounding_sphere(robot, angles);
    let distance = view
        .distance
        .unwrap_or(radius / camera.narrower_half_fov().sin() * 1.1);
    let dir = Vector3::new(
        view.elevation.cos() * view.azimuth.cos(),
        view.elevation.cos() * view.azimuth.sin(),
        view.elevation.sin(),
    );
    let eye = center + dir * distance;
    look_at(eye, center)
}

/// The camera pose at `eye` looking at `target`, image up along the base's +z.
pub fn look_at(eye: Point3<f64>, target: Point3<f64>) -> Isometry3<f64> {
    let z = (target - eye).normalize();
    let up = if z.z.abs() > 0.99 {
        Vector3::y()
    } else {
        Vector3::z()
    };
    let y = -(up - z * up.dot(&z)).normalize();
    let x = y.cross(&z);
    let rotation = Rotation3::from_matrix_unchecked(nalgebra::Matrix3::from_columns(&[x, y, z]));
    pose_isometry(eye.x, eye.y, eye.z, rotation)
}

/// Centre and radius of a sphere around every visual of the robot.
pub fn bounding_sphere(robot: &Robot, angles: &[f64]) -> (Point3<f64>, f64) {
    sphere_around(&body_triangles(robot, &robot.forward(angles)))
}

/// Centre (of their bounding box) and radius of a sphere around `triangles`; a small one at the
/// origin for none.
pub fn sphere_around(triangles: &[[Point3<f64>; 3]]) -> (Point3<f64>, f64) {
    let mut points = triangles.iter().flatten();
    let Some(first) = points.next() else {
        return (Point3::origin(), 0.1);
    };
    let (mut lo, mut hi) = (first.coords, first.coords);
    for p in points.clone() {
        lo = lo.inf(&p.coords);
        hi = hi.sup(&p.coords);
    }
    let center = Point3::from((lo + hi) / 2.0);
    let radius = triangles
        .iter()
        .flatten()
        .map(|p| (p - center).norm())
        .fold(0.0, f64::max);
    (center, radius.max(0.05))
}

fn srgb(c: f64) -> f32 {
    c.clamp(0.0, 1.0) as f32
}

/// Every body triangle of `robot` at `kinematics`, in the base frame (what hides a tag).
pub fn body_triangles(
    robot: &Robot,
    kinematics: &crate::model::Kinematics,
) -> Vec<[Point3<f64>; 3]> {
    let mut out = Vec::new();
    for (index, m) in robot.modules.iter().enumerate() {
        for link in &m.spec.links {
            let Some(link_pose) = kinematics.link(index, &link.name) else {
                continue;
            };
            for visual in &link.visuals {
                let at = link_pose * visual.origin.isometry();
                out.extend(
                    primitive(&visual.shape)
                        .into_iter()
                        .map(|t| [at * t[0], at * t[1], at * t[2]]),
                );
            }
        }
    }
    out
}

/// Renders the scene and its ground truth.
pub fn render(scene: &Scene, image_name: &str) -> Result<Rendered, String> {
    let mut rng = ChaCha8Rng::seed_from_u64(scene.seed);
    let robot = scene.robot;
    let camera = &scene.camera;
    let kinematics = robot.forward(&scene.angles);
    let camera_from_base = scene.camera_pose.inverse();

    // Bodies.
    let mut triangles = Vec::new();
    let mut solid_triangles: Vec<[Point3<f64>; 3]> = Vec::new();
    for (index, m) in robot.modules.iter().enumerate() {
        for link in &m.spec.links {
            let link_pose = kinematics
                .link(index, &link.name)
                .ok_or("a link without a pose")?;
            for visual in &link.visuals {
                let to_camera = camera_from_base * link_pose * visual.origin.isometry();
                let color = [
                    srgb(visual.color[0]),
                    srgb(visual.color[1]),
                    srgb(visual.color[2]),
                ];
                for tri in primitive(&visual.shape) {
                    let v = [to_camera * tri[0], to_camera * tri[1], to_camera * tri[2]];
                    solid_triangles.push(v);
                    triangles.push(Triangle {
                        v,
                        material: Material::Solid(color),
                    });
                }
            }
        }
    }
    let solids = raster::Bodies::new(&solid_triangles);

    // Tags on modules, then distractors floating about the robot.
    let mut truths: Vec<TagTruth> = Vec::new();
    let mut placed: Vec<PlacedTag> = Vec::new();
    let mut place_tag = |truth: TagTruth, pose: Isometry3<f64>| -> Result<(), String> {
        let family = TagFamilyCodes::get(&truth.family)
            .ok_or(format!("cannot draw tag family {}", truth.family))?;
        let bitmap = family
            .bitmap(truth.id)
            .ok_or(format!("{} has no tag {}", truth.family, truth.id))?;
        placed.push(PlacedTag {
            truth_index: truths.len(),
            pose,
            size: truth.size,
            bitmap,
        });
        truths.push(truth);
        Ok(())
    };
    for tag in &scene.tags {
        let module = robot.modules.get(tag.module).ok_or("a tag on no module")?;
        let slot = module.spec.tag_slot(&tag.slot).ok_or(format!(
            "no slot {} on {}",
            tag.slot,
            module.code()
        ))?;
        let pose = robot
            .tag_pose(&kinematics, tag.module, &tag.slot)
            .ok_or("a slot without a pose")?;
        let truth = TagTruth::unplaced(
            &tag.family,
            tag.id,
            slot.size,
            Some((tag.module, module.serial.clone(), tag.slot.clone())),
        );
        place_tag(truth, camera_from_base * pose)?;
    }
    let (center, radius) = bounding_sphere(robot, &scene.angles);
    for (family, id) in scene
        .distractor_ids
        .iter()
        .take(scene.nuisances.distractors as usize)
    {
        let around = Vector3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-0.6..1.0),
        );
        let spot = center + around.normalize() * radius * rng.random_range(1.05..1.5);
        let eye = Point3::from(scene.camera_pose.translation.vector);
        // Facing the camera, give or take 35°.
        let toward = (eye - spot).normalize();
        let tilt = UnitQuaternion::from_euler_angles(
            rng.random_range(-0.6..0.6),
            rng.random_range(-0.6..0.6),
            rng.random_range(-3.1..3.1),
        );
        let facing = look_at(spot, spot - toward).rotation
            * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI);
        let pose = Isometry3::from_parts(Translation3::from(spot.coords), facing * tilt);
        let size = rng.random_range(0.03..0.06);
        let truth = TagTruth::unplaced(family, *id, size, None);
        place_tag(truth, camera_from_base * pose)?;
    }

    let mut bitmaps = Vec::with_capacity(placed.len());
    for (n, tag) in placed.iter().enumerate() {
        // The whole drawing, quiet border included, as two textured triangles.
        let cells = f64::from(tag.bitmap.width);
        let edge = tag.size * cells / f64::from(tag.bitmap.width_at_border);
        let h = edge / 2.0;
        // Texture v runs down the upright tag: v = 0 at the top (+y).
        let corners = [
            (-h, -h, [0.0f32, 1.0]),
            (h, -h, [1.0, 1.0]),
            (h, h, [1.0, 0.0]),
            (-h, h, [0.0, 0.0]),
        ];
        let v: Vec<Point3<f64>> = corners
            .iter()
            .map(|(x, y, _)| tag.pose * Point3::new(*x, *y, 0.0))
            .collect();
        let uv: Vec<[f32; 2]> = corners.iter().map(|c| c.2).collect();
        triangles.push(Triangle {
            v: [v[0], v[1], v[2]],
            material: Material::Tag {
                bitmap: n,
                uv: [uv[0], uv[1], uv[2]],
            },
        });
        triangles.push(Triangle {
            v: [v[0], v[2], v[3]],
            material: Material::Tag {
                bitmap: n,
                uv: [uv[0], uv[2], uv[3]],
            },
        });
        bitmaps.push(tag.bitmap.clone());
    }

    // The ideal image region the output sees (wider than the image under barrel distortion).
    let ss = scene.supersample.max(1);
    let (mut x0, mut y0, mut x1, mut y1) = (
        0.0f64,
        0.0f64,
        f64::from(camera.width),
        f64::from(camera.height),
    );
    if camera.has_distortion() {
        let (w, h) = (f64::from(camera.width), f64::from(camera.height));
        let (mut lo_x, mut lo_y, mut hi_x, mut hi_y) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
        for k in 0..=64 {
            let t = f64::from(k) / 64.0;
            for (u, v) in [(t * w, 0.0), (t * w, h), (0.0, t * h), (w, t * h)] {
                let p = camera.ideal_pixel(camera.pixel_to_normalized(Point2::new(u, v)));
                lo_x = lo_x.min(p.x);
                lo_y = lo_y.min(p.y);
                hi_x = hi_x.max(p.x);
                hi_y = hi_y.max(p.y);
            }
        }
        // Keep the buffer bounded even for extreme distortion.
        x0 = lo_x.max(-w) - 2.0;
        y0 = lo_y.max(-h) - 2.0;
        x1 = hi_x.min(2.0 * w) + 2.0;
        y1 = hi_y.min(2.0 * h) + 2.0;
    }
    let s = f64::from(ss);
    let mut fb = Framebuffer::new(
        ((x1 - x0) * s).ceil() as usize,
        ((y1 - y0) * s).ceil() as usize,
        ss,
        (x0, y0),
    );
    effects::paint_background(&mut fb, scene.nuisances.background, camera, &mut rng);
    let light = Vector3::new(
        rng.random_range(-0.5..0.5),
        rng.random_range(-0.9..-0.2),
        -1.0,
    )
    .normalize();
    let pinhole = Pinhole {
        fx: camera.fx,
        fy: camera.fy,
        cx: camera.cx,
        cy: camera.cy,
    };
    fb.draw(&triangles, &bitmaps, pinhole, light);

    let mut planar = effects::resolve(&fb, camera);
    effects::light_gradient(&mut planar, scene.nuisances.light_gradient, &mut rng);
    effects::defocus(&mut planar, scene.nuisances.defocus_sigma);
    effects::motion_blur(&mut planar, scene.nuisances.motion_blur, &mut rng);
    let image = effects::to_rgb8(&planar, scene.nuisances.noise_sigma, &mut rng);

    // Ground truth for every tag: projected corners, facing, visibility by ray casting.
    for tag in &placed {
        let truth = &mut truths[tag.truth_index];
        let corners = square_corners(tag.size).map(|c| tag.pose * c);
        let projected: Vec<Option<Point2<f64>>> =
            corners.iter().map(|c| camera.project(c)).collect();
        for (k, p) in projected.iter().enumerate() {
            if let Some(p) = p {
                truth.corners[k] = [p.x, p.y];
            }
        }
        if let Some(c) = camera.project(&(tag.pose * Point3::origin())) {
            truth.center = [c.x, c.y];
        }
        let normal = tag.pose.rotation * Vector3::z();
        truth.facing = normal.dot(&(-tag.pose.translation.vector)) > 0.0;
        let mut seen = 0;
        const GRID: usize = 5;
        for a in 0..GRID {
            for b in 0..GRID {
                let local = Point3::new(
                    (a as f64 / (GRID - 1) as f64 - 0.5) * tag.size,
                    (b as f64 / (GRID - 1) as f64 - 0.5) * tag.size,
                    0.0,
                );
                let p = tag.pose * local;
                let in_image = camera.project(&p).is_some_and(|q| camera.contains(&q));
                let hidden = solids.hide(&Point3::origin(), &p);
                if truth.facing && in_image && !hidden {
                    seen += 1;
                }
            }
        }
        truth.visible_fraction = seen as f64 / (GRID * GRID) as f64;
        truth.visible = seen == GRID * GRID
            && projected
                .iter()
                .all(|p| p.is_some_and(|q| camera.contains(&q)));
        truth.pixels = if projected.iter().all(Option::is_some) {
            (0..4)
                .map(|k| {
                    let (a, b) = (truth.corners[k], truth.corners[(k + 1) % 4]);
                    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
                })
                .sum::<f64>()
                / 4.0
        } else {
            0.0
        };
    }

    let mut plain = robot.clone();
    for m in &mut plain.modules {
        m.serial = None;
    }
    let mut joints = serde_json::Map::new();
    for (index, m) in robot.modules.iter().enumerate() {
        if m.is_joint() {
            let key = m
                .serial
                .clone()
                .unwrap_or_else(|| describe::joint_name(robot, index));
            joints.insert(
                key,
                serde_json::json!(scene.angles.get(index).copied().unwrap_or(0.0)),
            );
        }
    }
    let mut links = Vec::new();
    for (index, m) in robot.modules.iter().enumerate() {
        for link in &m.spec.links {
            let pose = kinematics
                .link(index, &link.name)
                .ok_or("a link without a pose")?;
            links.push(LinkTruth {
                module: index,
                serial: m.serial.clone(),
                type_code: m.code().to_string(),
                link: link.name.clone(),
                name: describe::link_name(robot, index, &link.name),
                pose: Pose::from_isometry(&(camera_from_base * pose)),
            });
        }
    }
    let truth = GroundTruth {
        image: image_name.to_string(),
        seed: scene.seed,
        chain: plain.chain(),
        serials: robot.modules.iter().map(|m| m.serial.clone()).collect(),
        joints,
        camera: CameraTruth {
            camera: *camera,
            base_pose: Pose::from_isometry(&camera_from_base),
        },
        links,
        tags: truths,
        nuisances: scene.nuisances.clone(),
    };
    Ok(Rendered { image, truth })
}

/// The image as JPEG bytes at `quality`.
pub fn encode_jpeg(image: &image::RgbImage, quality: u8) -> Result<Vec<u8>, image::ImageError> {
    let mut out = Vec::new();
    let encoder =
        image::codecs::jpeg::JpegEncoder::new_with_quality(&mut out, quality.clamp(1, 100));
    image.write_with_encoder(encoder)?;
    Ok(out)
}
