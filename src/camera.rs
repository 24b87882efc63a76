//! The camera model: pinhole with Brown–Conrady distortion (k1, k2, p1, p2, k3).
//!
//! Camera frame: x right, y down, z forward (out of the lens). Pixel coordinates follow the
//! AprilTag C library: the centre of the top-left pixel is (0.5, 0.5), x right, y down; the
//! principal point (cx, cy) is in the same coordinates.

use nalgebra::{Point2, Point3, Vector2};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Camera {
    pub width: u32,
    pub height: u32,
    pub fx: f64,
    pub fy: f64,
    pub cx: f64,
    pub cy: f64,
    /// k1, k2, p1, p2, k3 (OpenCV's order).
    #[serde(default)]
    pub distortion: [f64; 5],
}

impl Camera {
    /// A camera with a horizontal field of view of `hfov` radians, principal point centred,
    /// no distortion.
    pub fn with_fov(width: u32, height: u32, hfov: f64) -> Self {
        let f = f64::from(width) / 2.0 / (hfov / 2.0).tan();
        Camera {
            width,
            height,
            fx: f,
            fy: f,
            cx: f64::from(width) / 2.0,
            cy: f64::from(height) / 2.0,
            distortion: [0.0; 5],
        }
    }

    /// Half the narrower of its two fields of view (across and up the image), radians: what a
    /// sphere seen whole must fit in.
    pub fn narrower_half_fov(&self) -> f64 {
        (f64::from(self.width) / 2.0 / self.fx)
            .atan()
            .min((f64::from(self.height) / 2.0 / self.fy).atan())
    }

    /// What is implausible about these intrinsics, field by field (empty when they are usable).
    /// Focal lengths between 0.05 and 100 image widths cover fields of view from about 0.6°
    /// to 170°; the principal point lies on the image; distortion coefficients are at most
    /// 100 in size. Outside that no lens a photo of a robot is taken with fits, and the
    /// solvers would answer nonsense rather than fail.
    pub fn implausible(&self) -> Vec<(&'static str, String)> {
        let mut wrong = Vec::new();
        if self.width == 0 || self.height == 0 {
            wrong.push(("width", "width and height must be positive".to_string()));
            return wrong;
        }
        let size = f64::from(self.width.max(self.height));
        for (field, f) in [("fx", self.fx), ("fy", self.fy)] {
            if !(f.is_finite() && (0.05 * size..=100.0 * size).contains(&f)) {
                wrong.push((
                    field,
                    format!(
                        "must be between {} and {} pixels for a {}×{} image (0.05 to 100 times its larger side), got {f}",
                        0.05 * size,
                        100.0 * size,
                        self.width,
                        self.height
                    ),
                ));
            }
        }
        for (field, c, side) in [("cx", self.cx, self.width), ("cy", self.cy, self.height)] {
            if !(c.is_finite() && (0.0..=f64::from(side)).contains(&c)) {
                wrong.push((
                    field,
                    format!("must lie on the image, between 0 and {side}, got {c}"),
                ));
            }
        }
        if self
            .distortion
            .iter()
            .any(|d| !(d.is_finite() && d.abs() <= 100.0))
        {
            wrong.push((
                "distortion",
                "every coefficient must be finite and at most 100 in size".to_string(),
            ));
        }
        wrong
    }

    pub fn has_distortion(&self) -> bool {
        self.distortion.iter().any(|d| *d != 0.0)
    }

    /// Applies the distortion to normalized image coordinates.
    pub fn distort(&self, p: Vector2<f64>) -> Vector2<f64> {
        let [k1, k2, p1, p2, k3] = self.distortion;
        let (x, y) = (p.x, p.y);
        let r2 = x * x + y * y;
        let radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
        Vector2::new(
            x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x),
            y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y,
        )
    }

    /// Inverts `distort` by Newton's method (with a numerical Jacobian: the model is smooth
    /// and two-dimensional, and a few iterations converge far below a pixel's width).
    pub fn undistort(&self, d: Vector2<f64>) -> Vector2<f64> {
        if !self.has_distortion() {
            return d;
        }
        let mut p = d;
        for _ in 0..20 {
            let residual = self.distort(p) - d;
            if residual.norm() < 1e-14 {
                break;
            }
            let h = 1e-7;
            let jx = (self.distort(p + Vector2::new(h, 0.0)) - self.distort(p)) / h;
            let jy = (self.distort(p + Vector2::new(0.0, h)) - self.distort(p)) / h;
            let j = nalgebra::Matrix2::from_columns(&[jx, jy]);
            match j.try_inverse() {
                Some(inv) => p -= inv * residual,
                None => break,
            }
        }
        p
    }

    /// Pixel → normalized coordinates, distortion removed.
    pub fn pixel_to_normalized(&self, pixel: Point2<f64>) -> Vector2<f64> {
        self.undistort(Vector2::new(
            (pixel.x - self.cx) / self.fx,
            (pixel.y - self.cy) / self.fy,
        ))
    }

    /// Normalized (undistorted) coordinates → pixel, without distortion.
    pub fn ideal_pixel(&self, n: Vector2<f64>) -> Point2<f64> {
        Point2::new(self.fx * n.x + self.cx, self.fy * n.y + self.cy)
    }

    /// Projects a point in the camera frame; `None` behind the camera.
    pub fn project(&self, p: &Point3<f64>) -> Option<Point2<f64>> {
        if p.z <= 1e-9 {
            return None;
        }
        let d = self.distort(Vector2::new(p.x / p.z, p.y / p.z));
        Some(Point2::new(
            self.fx * d.x + self.cx,
            self.fy * d.y + self.cy,
        ))
    }

    pub fn contains(&self, pixel: &Point2<f64>) -> bool {
        pixel.x >= 0.0
            && pixel.y >= 0.0
            && pixel.x <= f64::from(self.width)
            && pixel.y <= f64::from(self.height)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn undistort_inverts_distort() {
        let mut camera = Camera::with_fov(1600, 1200, 1.0);
        camera.distortion = [-0.21, 0.08, 0.001, -0.0015, -0.01];
        for (x, y) in [(0.0, 0.0), (0.3, -0.2), (-0.45, 0.33), (0.5, 0.37)] {
            let p = Vector2::new(x, y);
            let back = camera.undistort(camera.distort(p));
            assert!((back - p).norm() < 1e-12, "{p} -> {back}");
        }
        let pixel = Point2::new(100.5, 1000.25);
        let n = camera.pixel_to_normalized(pixel);
        let again = camera
            .project(&Point3::new(n.x * 2.0, n.y * 2.0, 2.0))
            .unwrap();
        assert!((again - pixel).norm() < 1e-9);
    }
}
