//! Backgrounds and the image-space nuisances: lens distortion remap, supersample averaging,
//! light gradient, defocus and motion blur, sensor noise. All deterministic for a seed.

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};
use serde::{Deserialize, Serialize};

use super::raster::Framebuffer;
use crate::camera::Camera;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Background {
    /// A flat light grey.
    Plain,
    /// Smooth random shading, like a wall under uneven light.
    #[default]
    Texture,
    /// Texture plus random shapes: a workshop behind the robot.
    Clutter,
}

/// An RGB image in linear [0, 1] floats.
pub struct Planar {
    pub width: usize,
    pub height: usize,
    pub data: Vec<[f32; 3]>,
}

/// Paints the background into every sample of the buffer.
pub fn paint_background(
    fb: &mut Framebuffer,
    kind: Background,
    camera: &Camera,
    rng: &mut ChaCha8Rng,
) {
    let (w, h) = (f64::from(camera.width), f64::from(camera.height));
    let base: [f32; 3] = [
        rng.random_range(0.45..0.75),
        rng.random_range(0.45..0.75),
        rng.random_range(0.45..0.75),
    ];
    const LATTICE: usize = 9;
    let lattice: Vec<f32> = (0..LATTICE * LATTICE)
        .map(|_| rng.random_range(0.7..1.15))
        .collect();
    let shapes: Vec<([f64; 4], [f32; 3], bool)> = if kind == Background::Clutter {
        (0..40)
            .map(|_| {
                let (x, y) = (
                    rng.random_range(-0.1..1.1) * w,
                    rng.random_range(-0.1..1.1) * h,
                );
                let (a, b) = (
                    rng.random_range(0.02..0.2) * w,
                    rng.random_range(0.02..0.2) * h,
                );
                let color = [
                    rng.random_range(0.05..0.95),
                    rng.random_range(0.05..0.95),
                    rng.random_range(0.05..0.95),
                ];
                ([x, y, a, b], color, rng.random_bool(0.5))
            })
            .collect()
    } else {
        Vec::new()
    };
    for j in 0..fb.height {
        for i in 0..fb.width {
            let (x, y) = fb.sample_position(i, j);
            let mut color = base;
            if kind != Background::Plain {
                let gx = (x / w).clamp(0.0, 1.0) * (LATTICE - 1) as f64;
                let gy = (y / h).clamp(0.0, 1.0) * (LATTICE - 1) as f64;
                let (x0, y0) = (
                    (gx as usize).min(LATTICE - 2),
                    (gy as usize).min(LATTICE - 2),
                );
                let (fx, fy) = ((gx - x0 as f64) as f32, (gy - y0 as f64) as f32);
                let at = |a: usize, b: usize| lattice[b * LATTICE + a];
                let f = at(x0, y0) * (1.0 - fx) * (1.0 - fy)
                    + at(x0 + 1, y0) * fx * (1.0 - fy)
                    + at(x0, y0 + 1) * (1.0 - fx) * fy
                    + at(x0 + 1, y0 + 1) * fx * fy;
                color = [color[0] * f, color[1] * f, color[2] * f];
            }
            for ([sx, sy, a, b], c, ellipse) in &shapes {
                let (dx, dy) = ((x - sx) / a, (y - sy) / b);
                let inside = if *ellipse {
                    dx * dx + dy * dy <= 1.0
                } else {
                    dx.abs() <= 1.0 && dy.abs() <= 1.0
                };
                if inside {
                    color = *c;
                }
            }
            fb.color[j * fb.width + i] = color;
        }
    }
}

fn bilinear(fb: &Framebuffer, x: f64, y: f64) -> [f32; 3] {
    let fx = (x - 0.5).clamp(0.0, (fb.width - 1) as f64);
    let fy = (y - 0.5).clamp(0.0, (fb.height - 1) as f64);
    let (x0, y0) = (fx.floor() as usize, fy.floor() as usize);
    let (x1, y1) = ((x0 + 1).min(fb.width - 1), (y0 + 1).min(fb.height - 1));
    let (tx, ty) = ((fx - x0 as f64) as f32, (fy - y0 as f64) as f32);
    let c = |i: usize, j: usize| fb.color[j * fb.width + i];
    let mut out = [0.0; 3];
    for (k, o) in out.iter_mut().enumerate() {
        *o = c(x0, y0)[k] * (1.0 - tx) * (1.0 - ty)
            + c(x1, y0)[k] * tx * (1.0 - ty)
            + c(x0, y1)[k] * (1.0 - tx) * ty
            + c(x1, y1)[k] * tx * ty;
    }
    out
}

/// The output image: each pixel the mean of its ss × ss samples. Without distortion the
/// samples are the buffer's own; with it, each sample looks up where the lens bent its ray
/// from (undistortion interpolated over a grid a few pixels apart: the map is smooth).
pub fn resolve(fb: &Framebuffer, camera: &Camera) -> Planar {
    let (w, h) = (camera.width as usize, camera.height as usize);
    let ss = fb.ss as usize;
    let norm = 1.0 / (ss * ss) as f32;
    let mut data = vec![[0.0f32; 3]; w * h];
    if !camera.has_distortion() {
        for y in 0..h {
            for x in 0..w {
                let mut acc = [0.0f32; 3];
                for sy in 0..ss {
                    let row = (y * ss + sy) * fb.width + x * ss;
                    for c in &fb.color[row..row + ss] {
                        acc[0] += c[0];
                        acc[1] += c[1];
                        acc[2] += c[2];
                    }
                }
                data[y * w + x] = [acc[0] * norm, acc[1] * norm, acc[2] * norm];
            }
        }
        return Planar {
            width: w,
            height: h,
            data,
        };
    }
    const STEP: usize = 4;
    let (gw, gh) = (w / STEP + 2, h / STEP + 2);
    let grid: Vec<(f64, f64)> = (0..gh)
        .flat_map(|gy| (0..gw).map(move |gx| (gx, gy)))
        .map(|(gx, gy)| {
            let n = camera.pixel_to_normalized(nalgebra::Point2::new(
                (gx * STEP) as f64,
                (gy * STEP) as f64,
            ));
            let p = camera.ideal_pixel(n);
            (p.x, p.y)
        })
        .collect();
    let s = fb.ss as f64;
    for y in 0..h {
        for x in 0..w {
            let mut acc = [0.0f32; 3];
            for sy in 0..ss {
                for sx in 0..ss {
                    let u = x as f64 + (sx as f64 + 0.5) / s;
                    let v = y as f64 + (sy as f64 + 0.5) / s;
                    let (gx, gy) = (u / STEP as f64, v / STEP as f64);
                    let (x0, y0) = ((gx as usize).min(gw - 2), (gy as usize).min(gh - 2));
                    let (tx, ty) = (gx - x0 as f64, gy - y0 as f64);
                    let g = |a: usize, b: usize| grid[b * gw + a];
                    let mix = |f: fn((f64, f64)) -> f64| {
                        f(g(x0, y0)) * (1.0 - tx) * (1.0 - ty)
                            + f(g(x0 + 1, y0)) * tx * (1.0 - ty)
                            + f(g(x0, y0 + 1)) * (1.0 - tx) * ty
                            + f(g(x0 + 1, y0 + 1)) * tx * ty
                    };
                    let (ix, iy) = (mix(|p| p.0), mix(|p| p.1));
                    let c = bilinear(fb, (ix - fb.origin.0) * s, (iy - fb.origin.1) * s);
                    acc[0] += c[0];
                    acc[1] += c[1];
                    acc[2] += c[2];
                }
            }
            data[y * w + x] = [acc[0] * norm, acc[1] * norm, acc[2] * norm];
        }
    }
    Planar {
        width: w,
        height: h,
        data,
    }
}

/// Brighter on one side, darker on the other, by up to `strength`.
pub fn light_gradient(img: &mut Planar, strength: f64, rng: &mut ChaCha8Rng) {
    if strength <= 0.0 {
        return;
    }
    let angle = rng.random_range(0.0..std::f64::consts::TAU);
    let (dx, dy) = (angle.cos(), angle.sin());
    let (cx, cy) = (img.width as f64 / 2.0, img.height as f64 / 2.0);
    let half_diagonal = (cx * cx + cy * cy).sqrt();
    for y in 0..img.height {
        for x in 0..img.width {
            let t = ((x as f64 - cx) * dx + (y as f64 - cy) * dy) / half_diagonal;
            let f = (1.0 + strength * t) as f32;
            let p = &mut img.data[y * img.width + x];
            *p = [p[0] * f, p[1] * f, p[2] * f];
        }
    }
}

fn convolve_1d(img: &mut Planar, kernel: &[f32], horizontal: bool) {
    let r = (kernel.len() / 2) as isize;
    let (w, h) = (img.width as isize, img.height as isize);
    let src = img.data.clone();
    for y in 0..h {
        for x in 0..w {
            let mut acc = [0.0f32; 3];
            for (k, weight) in kernel.iter().enumerate() {
                let o = k as isize - r;
                let (sx, sy) = if horizontal {
                    ((x + o).clamp(0, w - 1), y)
                } else {
                    (x, (y + o).clamp(0, h - 1))
                };
                let c = src[(sy * w + sx) as usize];
                acc[0] += c[0] * weight;
                acc[1] += c[1] * weight;
                acc[2] += c[2] * weight;
            }
            img.data[(y * w + x) as usize] = acc;
        }
    }
}

/// Defocus as a Gaussian blur of `sigma` pixels.
pub fn defocus(img: &mut Planar, sigma: f64) {
    if sigma <= 0.0 {
        return;
    }
    let r = (3.0 * sigma).ceil() as i32;
    let mut kernel: Vec<f32> = (-r..=r)
        .map(|i| (-(f64::from(i * i)) / (2.0 * sigma * sigma)).exp() as f32)
        .collect();
    let sum: f32 = kernel.iter().sum();
    kernel.iter_mut().for_each(|k| *k /= sum);
    convolve_1d(img, &kernel, true);
    convolve_1d(img, &kernel, false);
}

/// Motion blur: each pixel the mean along a segment of `length` pixels in a seeded direction.
pub fn motion_blur(img: &mut Planar, length: f64, rng: &mut ChaCha8Rng) {
    if length <= 0.5 {
        return;
    }
    let angle = rng.random_range(0.0..std::f64::consts::PI);
    let (dx, dy) = (angle.cos(), angle.sin());
    let n = length.ceil() as usize + 1;
    let src = img.data.clone();
    let (w, h) = (img.width, img.height);
    for y in 0..h {
        for x in 0..w {
            let mut acc = [0.0f32; 3];
            for k in 0..n {
                let t = (k as f64 / (n - 1) as f64 - 0.5) * length;
                let sx = ((x as f64 + t * dx).round() as isize).clamp(0, w as isize - 1) as usize;
                let sy = ((y as f64 + t * dy).round() as isize).clamp(0, h as isize - 1) as usize;
                let c = src[sy * w + sx];
                acc[0] += c[0];
                acc[1] += c[1];
                acc[2] += c[2];
            }
            let f = 1.0 / n as f32;
            img.data[y * w + x] = [acc[0] * f, acc[1] * f, acc[2] * f];
        }
    }
}

/// Quantises to 8 bits with Gaussian sensor noise of `sigma` grey levels.
pub fn to_rgb8(img: &Planar, noise_sigma: f64, rng: &mut ChaCha8Rng) -> image::RgbImage {
    let normal = Normal::new(0.0f32, noise_sigma.max(0.0) as f32).expect("a non-negative sigma");
    let mut out = image::RgbImage::new(img.width as u32, img.height as u32);
    for (pixel, c) in out.pixels_mut().zip(&img.data) {
        let mut rgb = [0u8; 3];
        for k in 0..3 {
            let noise = if noise_sigma > 0.0 {
                normal.sample(rng)
            } else {
                0.0
            };
            rgb[k] = (c[k] * 255.0 + noise).round().clamp(0.0, 255.0) as u8;
        }
        *pixel = image::Rgb(rgb);
    }
    out
}
