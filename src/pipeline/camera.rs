//! Camera choice: which intrinsics a photo is measured with. The request's own intrinsics
//! first, then a stored camera profile scaled to the photo, then an estimate from the EXIF
//! 35 mm focal length; without any of them there are tags but no poses.

use serde::Serialize;

use super::PipelineError;
use super::intake::Intake;
use crate::camera::Camera;

/// Intrinsics as a request gives them, for the image as stored (sensor orientation); any may
/// be missing.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Intrinsics {
    pub fx: Option<f64>,
    pub fy: Option<f64>,
    pub cx: Option<f64>,
    pub cy: Option<f64>,
    /// k1, k2, p1, p2, k3.
    pub distortion: [Option<f64>; 5],
}

impl Intrinsics {
    /// The camera of a `width` × `height` image (as stored), when at least `fx` is given; the
    /// principal point defaults to the centre, `fy` to `fx`, distortion to none.
    pub fn camera(&self, width: u32, height: u32) -> Result<Option<Camera>, String> {
        let Some(fx) = self.fx else {
            if self.fy.is_some() || self.cx.is_some() || self.cy.is_some() {
                return Err("camera intrinsics need at least fx".into());
            }
            return Ok(None);
        };
        let camera = Camera {
            width,
            height,
            fx,
            fy: self.fy.unwrap_or(fx),
            cx: self.cx.unwrap_or(f64::from(width) / 2.0),
            cy: self.cy.unwrap_or(f64::from(height) / 2.0),
            distortion: self.distortion.map(|d| d.unwrap_or(0.0)),
        };
        if let Some((field, why)) = camera.implausible().into_iter().next() {
            return Err(format!("camera intrinsic {field} {why}"));
        }
        Ok(Some(camera))
    }
}

/// A stored camera profile, by name, as it was fetched for the request.
#[derive(Debug, Clone)]
pub struct NamedCamera {
    pub name: String,
    pub camera: Camera,
}

/// The camera a photo was measured with.
#[derive(Debug, Clone, Serialize)]
pub struct CameraUsed {
    /// `request`, `profile` or `exif` (an estimate from the 35 mm focal length, no distortion).
    pub source: &'static str,
    pub estimate: bool,
    /// The camera of the upright image.
    #[serde(flatten)]
    pub camera: Camera,
}

/// Why a photo has no camera, when it has none.
pub const NO_CAMERA: &str = "no camera information: give fx (and fy, cx, cy, distortion) or send a photo whose EXIF has its 35 mm focal length";

/// The diagonal of 35 mm film, millimetres: what a 35 mm equivalent focal length relates the
/// image diagonal to.
const FILM_DIAGONAL_MM: f64 = 43.27;

/// The camera of the upright photo, or `None` when nothing tells.
pub fn choose(
    intake: &Intake,
    given: &Intrinsics,
    profile: Option<&NamedCamera>,
) -> Result<Option<CameraUsed>, PipelineError> {
    let (sw, sh) = intake.stored_size;
    let upright = |stored: &Camera| intake.orientation.camera(stored);
    if let Some(stored) = given.camera(sw, sh).map_err(PipelineError::Options)? {
        return Ok(Some(CameraUsed {
            source: "request",
            estimate: false,
            camera: upright(&stored),
        }));
    }
    if let Some(profile) = profile {
        return Ok(Some(CameraUsed {
            source: "profile",
            estimate: false,
            camera: upright(&scale_profile(profile, sw, sh)?),
        }));
    }
    Ok(intake.exif.focal_35mm.map(|f35| {
        let (w, h) = (intake.gray.width(), intake.gray.height());
        let f = f35 / FILM_DIAGONAL_MM * f64::from(w).hypot(f64::from(h));
        CameraUsed {
            source: "exif",
            estimate: true,
            camera: Camera {
                width: w,
                height: h,
                fx: f,
                fy: f,
                cx: f64::from(w) / 2.0,
                cy: f64::from(h) / 2.0,
                distortion: [0.0; 5],
            },
        }
    }))
}

/// A stored profile's camera scaled to an image of `width` × `height` (as stored); a profile
/// of another shape (not just another resolution) does not apply.
fn scale_profile(profile: &NamedCamera, width: u32, height: u32) -> Result<Camera, PipelineError> {
    let c = &profile.camera;
    let scale = f64::from(width) / f64::from(c.width);
    let other = f64::from(height) / f64::from(c.height);
    if (scale - other).abs() > 0.005 * scale {
        return Err(PipelineError::ProfileShape {
            name: profile.name.clone(),
            pw: c.width,
            ph: c.height,
            w: width,
            h: height,
        });
    }
    Ok(Camera {
        width,
        height,
        fx: c.fx * scale,
        fy: c.fy * scale,
        cx: c.cx * scale,
        cy: c.cy * scale,
        distortion: c.distortion,
    })
}
