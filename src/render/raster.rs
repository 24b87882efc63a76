//! A small z-buffered triangle rasterizer over nalgebra, in the ideal (undistorted) pinhole
//! image, supersampled. Flat-shaded solids; tags as perspective-correct textured quads.
//!
//! Written here rather than taken from a crate: what it must do (exact pinhole projection in
//! the library's pixel convention, tags drawn over their own face, deterministic output) is a
//! few hundred lines, and a general renderer would hide the geometry the ground truth relies on.

use nalgebra::{Point3, Vector3};

use crate::tagfamily::TagBitmap;

/// What a triangle is painted with.
#[derive(Debug, Clone)]
pub enum Material {
    /// Linear RGB albedo in [0, 1].
    Solid([f32; 3]),
    /// Texture coordinates (u right, v down across the whole drawing, in [0, 1]) of the three
    /// vertices, and the tag's bitmap.
    Tag { bitmap: usize, uv: [[f32; 2]; 3] },
}

#[derive(Debug, Clone)]
pub struct Triangle {
    /// Vertices in the camera frame (x right, y down, z forward).
    pub v: [Point3<f64>; 3],
    pub material: Material,
}

/// The supersampled ideal image: colour and depth per sample.
pub struct Framebuffer {
    pub width: usize,
    pub height: usize,
    /// Samples per output pixel along each axis.
    pub ss: u32,
    /// Ideal pixel coordinates of the buffer's top-left corner.
    pub origin: (f64, f64),
    pub color: Vec<[f32; 3]>,
    pub depth: Vec<f32>,
}

/// Camera intrinsics as the rasterizer needs them.
#[derive(Debug, Clone, Copy)]
pub struct Pinhole {
    pub fx: f64,
    pub fy: f64,
    pub cx: f64,
    pub cy: f64,
}

const NEAR: f64 = 0.01;
/// A tag is drawn over a surface that is at most this much (relative depth) nearer the
/// camera: its own face, which it shares a plane with.
const TAG_DEPTH_BIAS: f32 = 2e-4;
const AMBIENT: f32 = 0.38;
const DIFFUSE: f32 = 0.62;
const WHITE: f32 = 0.92;
const BLACK: f32 = 0.05;

impl Framebuffer {
    pub fn new(width: usize, height: usize, ss: u32, origin: (f64, f64)) -> Self {
        Framebuffer {
            width,
            height,
            ss,
            origin,
            color: vec![[0.0; 3]; width * height],
            depth: vec![f32::INFINITY; width * height],
        }
    }

    /// The ideal pixel coordinates of sample (i, j)'s centre.
    pub fn sample_position(&self, i: usize, j: usize) -> (f64, f64) {
        let s = f64::from(self.ss);
        (
            self.origin.0 + (i as f64 + 0.5) / s,
            self.origin.1 + (j as f64 + 0.5) / s,
        )
    }

    /// Draws solids first, then tags over them (with a small depth allowance for their face).
    pub fn draw(
        &mut self,
        triangles: &[Triangle],
        bitmaps: &[TagBitmap],
        camera: Pinhole,
        light: Vector3<f64>,
    ) {
        for t in triangles
            .iter()
            .filter(|t| matches!(t.material, Material::Solid(_)))
        {
            self.triangle(t, bitmaps, camera, light);
        }
        for t in triangles
            .iter()
            .filter(|t| matches!(t.material, Material::Tag { .. }))
        {
            self.triangle(t, bitmaps, camera, light);
        }
    }

    fn triangle(
        &mut self,
        t: &Triangle,
        bitmaps: &[TagBitmap],
        camera: Pinhole,
        light: Vector3<f64>,
    ) {
        let normal = (t.v[1] - t.v[0]).cross(&(t.v[2] - t.v[0]));
        if normal.norm() < 1e-18 {
            return;
        }
        let mut n = normal.normalize();
        let toward_camera = -t.v[0].coords;
        let is_tag = matches!(t.material, Material::Tag { .. });
        if n.dot(&toward_camera) < 0.0 {
            if is_tag {
                return; // a tag seen from behind is hidden by the body it is stuck on
            }
            n = -n;
        }
        let shade = AMBIENT + DIFFUSE * (n.dot(&light).max(0.0) as f32);
        let uv = match &t.material {
            Material::Tag { uv, .. } => *uv,
            Material::Solid(_) => [[0.0; 2]; 3],
        };
        for (verts, uvs) in clip_near(&t.v, &uv) {
            self.fill(&verts, &uvs, &t.material, bitmaps, camera, shade);
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn fill(
        &mut self,
        v: &[Point3<f64>; 3],
        uv: &[[f32; 2]; 3],
        material: &Material,
        bitmaps: &[TagBitmap],
        camera: Pinhole,
        shade: f32,
    ) {
        let s = f64::from(self.ss);
        // Vertices in buffer sample coordinates.
        let p: Vec<(f64, f64)> = v
            .iter()
            .map(|q| {
                let u = camera.fx * q.x / q.z + camera.cx;
                let w = camera.fy * q.y / q.z + camera.cy;
                ((u - self.origin.0) * s, (w - self.origin.1) * s)
            })
            .collect();
        let area = edge(p[0], p[1], p[2]);
        if area.abs() < 1e-12 {
            return;
        }
        let min_x = p
            .iter()
            .map(|q| q.0)
            .fold(f64::MAX, f64::min)
            .floor()
            .max(0.0) as usize;
        let min_y = p
            .iter()
            .map(|q| q.1)
            .fold(f64::MAX, f64::min)
            .floor()
            .max(0.0) as usize;
        let max_x = (p
            .iter()
            .map(|q| q.0)
            .fold(f64::MIN, f64::max)
            .ceil()
            .max(0.0) as usize)
            .min(self.width);
        let max_y = (p
            .iter()
            .map(|q| q.1)
            .fold(f64::MIN, f64::max)
            .ceil()
            .max(0.0) as usize)
            .min(self.height);
        let inv_z = [1.0 / v[0].z, 1.0 / v[1].z, 1.0 / v[2].z];
        for j in min_y..max_y {
            let y = j as f64 + 0.5;
            for i in min_x..max_x {
                let x = i as f64 + 0.5;
                let b0 = edge(p[1], p[2], (x, y)) / area;
                let b1 = edge(p[2], p[0], (x, y)) / area;
                let b2 = 1.0 - b0 - b1;
                if b0 < 0.0 || b1 < 0.0 || b2 < 0.0 {
                    continue;
                }
                let w = b0 * inv_z[0] + b1 * inv_z[1] + b2 * inv_z[2];
                let z = (1.0 / w) as f32;
                let k = j * self.width + i;
                let color = match material {
                    Material::Solid(albedo) => {
                        if z >= self.depth[k] {
                            continue;
                        }
                        [albedo[0] * shade, albedo[1] * shade, albedo[2] * shade]
                    }
                    Material::Tag { bitmap, .. } => {
                        if z >= self.depth[k] * (1.0 + TAG_DEPTH_BIAS) {
                            continue;
                        }
                        let weight = |c: usize| {
                            (match c {
                                0 => b0 * inv_z[0],
                                1 => b1 * inv_z[1],
                                _ => b2 * inv_z[2],
                            } / w) as f32
                        };
                        let (w0, w1, w2) = (weight(0), weight(1), weight(2));
                        let tu = w0 * uv[0][0] + w1 * uv[1][0] + w2 * uv[2][0];
                        let tv = w0 * uv[0][1] + w1 * uv[1][1] + w2 * uv[2][1];
                        let b = &bitmaps[*bitmap];
                        let n = b.width as f32;
                        let cx = ((tu * n).floor().max(0.0) as u32).min(b.width - 1);
                        let cy = ((tv * n).floor().max(0.0) as u32).min(b.width - 1);
                        let a = if b.is_white(cx, cy) { WHITE } else { BLACK } * shade;
                        [a, a, a]
                    }
                };
                self.depth[k] = z;
                self.color[k] = color;
            }
        }
    }
}

fn edge(a: (f64, f64), b: (f64, f64), c: (f64, f64)) -> f64 {
    (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0)
}

/// A triangle's vertices with their texture coordinates.
type Textured = ([Point3<f64>; 3], [[f32; 2]; 3]);

/// Clips a triangle to z ≥ NEAR, giving zero, one or two triangles.
fn clip_near(v: &[Point3<f64>; 3], uv: &[[f32; 2]; 3]) -> Vec<Textured> {
    if v.iter().all(|p| p.z >= NEAR) {
        return vec![(*v, *uv)];
    }
    let mut poly: Vec<(Point3<f64>, [f32; 2])> = Vec::with_capacity(4);
    for k in 0..3 {
        let (a, ua) = (v[k], uv[k]);
        let (b, ub) = (v[(k + 1) % 3], uv[(k + 1) % 3]);
        if a.z >= NEAR {
            poly.push((a, ua));
        }
        if (a.z >= NEAR) != (b.z >= NEAR) {
            let t = (NEAR - a.z) / (b.z - a.z);
            let tf = t as f32;
            poly.push((
                a + (b - a) * t,
                [ua[0] + (ub[0] - ua[0]) * tf, ua[1] + (ub[1] - ua[1]) * tf],
            ));
        }
    }
    (1..poly.len().saturating_sub(1))
        .map(|k| {
            (
                [poly[0].0, poly[k].0, poly[k + 1].0],
                [poly[0].1, poly[k].1, poly[k + 1].1],
            )
        })
        .collect()
}

/// The robot's bodies as triangles, in bunches with a sphere about each, so that a line of
/// sight far from a bunch skips its triangles. Used for what the camera sees of a tag (the
/// renderer's truth, the pixels that tell readings apart) and for which views the robot hides
/// (the guide).
pub struct Bodies {
    bunches: Vec<Bunch>,
}

struct Bunch {
    triangles: Vec<[Point3<f64>; 3]>,
    centre: Point3<f64>,
    radius: f64,
}

/// Triangles per bunch, as they come (a box's twelve come together).
const BUNCH: usize = 12;

impl Bodies {
    pub fn new(triangles: &[[Point3<f64>; 3]]) -> Self {
        let bunches = triangles
            .chunks(BUNCH)
            .map(|bunch| {
                let points = bunch.iter().flatten();
                let count = (bunch.len() * 3) as f64;
                let centre =
                    Point3::from(points.clone().map(|p| p.coords).sum::<Vector3<f64>>() / count);
                let radius = points.map(|p| (p - centre).norm()).fold(0.0, f64::max);
                Bunch {
                    triangles: bunch.to_vec(),
                    centre,
                    radius,
                }
            })
            .collect();
        Bodies { bunches }
    }

    /// Whether a triangle stands between `eye` and `p`, short of `p` itself (the face `p`
    /// lies on does not hide it).
    pub fn hide(&self, eye: &Point3<f64>, p: &Point3<f64>) -> bool {
        let d = p - eye;
        self.bunches.iter().any(|b| {
            // The nearest point to the centre on the segment from the eye to p.
            let t = ((b.centre - eye).dot(&d) / d.norm_squared()).clamp(0.0, 1.0);
            (b.centre - (eye + d * t)).norm() <= b.radius
                && b.triangles
                    .iter()
                    .any(|t| ray_hit(eye, p, t).is_some_and(|hit| hit < 1.0 - 1e-4))
        })
    }
}

/// Where a ray from `eye` through `target` first meets the triangle, as a fraction of the way
/// to `target` (Möller–Trumbore).
fn ray_hit(eye: &Point3<f64>, target: &Point3<f64>, t: &[Point3<f64>; 3]) -> Option<f64> {
    let dir = target - eye;
    let e1 = t[1] - t[0];
    let e2 = t[2] - t[0];
    let p = dir.cross(&e2);
    let det = e1.dot(&p);
    if det.abs() < 1e-15 {
        return None;
    }
    let inv = 1.0 / det;
    let s = eye - t[0];
    let u = s.dot(&p) * inv;
    if !(0.0..=1.0).contains(&u) {
        return None;
    }
    let q = s.cross(&e1);
    let v = dir.dot(&q) * inv;
    if v < 0.0 || u + v > 1.0 {
        return None;
    }
    let hit = e2.dot(&q) * inv;
    (hit > 0.0).then_some(hit)
}
