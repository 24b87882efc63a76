//! The pipeline from photo bytes to a kinematic model, stage by stage, as a worker thread runs
//! it: intake → detect → lookup → pose → chain (with refinement). No HTTP here; the inventory
//! lookup comes in as a function so this module needs no database either.

use std::collections::{BTreeMap, HashMap};
use std::time::Instant;

use serde::{Deserialize, Serialize};

use crate::camera::Camera;
use crate::chain::{self, ChainParams, ChainResult, ObservedLink, ObservedModule};
use crate::db::tags::Resolved;
use crate::detect::{Detection, DetectorConfig, DetectorError, TagDetector};
use crate::intake::{self, Intake, IntakeError, Limits};
use crate::lookup::{self, LocatedTag, RejectedTag};
use crate::model::Catalog;
use crate::pose::{self, LinkEstimate, TagObservation};
use crate::workers::{Cancel, Cancelled, Worker};

/// Looks tag IDs of a family up in the inventory (a function, so this module needs no
/// database).
pub type Resolver = dyn FnOnce(&str, &[u32]) -> Result<HashMap<u32, Resolved>, String> + Send;

/// Request options; the same names work as query parameters and in a JSON `options` part.
#[derive(Debug, Clone, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct PhotoOptions {
    pub fx: Option<f64>,
    pub fy: Option<f64>,
    pub cx: Option<f64>,
    pub cy: Option<f64>,
    pub k1: Option<f64>,
    pub k2: Option<f64>,
    pub p1: Option<f64>,
    pub p2: Option<f64>,
    pub k3: Option<f64>,
    /// A stored camera profile (`/v1/cameras`), used when the request gives no intrinsics.
    pub camera: Option<String>,
    pub family: Option<String>,
    pub decimate: Option<f32>,
    pub sigma: Option<f32>,
    pub refine_edges: Option<bool>,
    pub sharpening: Option<f64>,
    pub max_hamming: Option<u32>,
    /// Identify only: the serial of the base module.
    pub base: Option<String>,
    /// Identify only: include the URDF (default true) and the Xacro (default false).
    pub urdf: Option<bool>,
    pub xacro: Option<bool>,
    /// Identify only: chain search tolerances (see `ChainParams`).
    pub max_edge_cost: Option<f64>,
    pub ambiguity_margin: Option<f64>,
    /// Identify only: answer 202 at once and run in the background (as `Prefer:
    /// respond-async`).
    #[serde(rename = "async", skip_serializing_if = "Option::is_none")]
    pub respond_async: Option<bool>,
}

impl PhotoOptions {
    pub fn detector(&self) -> DetectorConfig {
        let d = DetectorConfig::default();
        DetectorConfig {
            family: self.family.clone().unwrap_or(d.family),
            decimate: self.decimate.unwrap_or(d.decimate),
            sigma: self.sigma.unwrap_or(d.sigma),
            refine_edges: self.refine_edges.unwrap_or(d.refine_edges),
            sharpening: self.sharpening.unwrap_or(d.sharpening),
            max_hamming: self.max_hamming.unwrap_or(d.max_hamming),
        }
    }

    pub fn chain_params(&self) -> ChainParams {
        let d = ChainParams::default();
        ChainParams {
            max_edge_cost: self.max_edge_cost.unwrap_or(d.max_edge_cost),
            ambiguity_margin: self.ambiguity_margin.unwrap_or(d.ambiguity_margin),
            ..d
        }
    }

    /// The identify-only options that are set, for endpoints that do not take them.
    pub fn identify_only(&self) -> Vec<&'static str> {
        let set = [
            ("base", self.base.is_some()),
            ("urdf", self.urdf.is_some()),
            ("xacro", self.xacro.is_some()),
            ("max_edge_cost", self.max_edge_cost.is_some()),
            ("ambiguity_margin", self.ambiguity_margin.is_some()),
            ("async", self.respond_async.is_some()),
        ];
        set.iter().filter(|(_, s)| *s).map(|(n, _)| *n).collect()
    }

    /// The camera of the image as stored, from the request's intrinsics.
    pub fn stored_camera(&self, width: u32, height: u32) -> Result<Option<Camera>, String> {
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
            distortion: [
                self.k1.unwrap_or(0.0),
                self.k2.unwrap_or(0.0),
                self.p1.unwrap_or(0.0),
                self.p2.unwrap_or(0.0),
                self.k3.unwrap_or(0.0),
            ],
        };
        let values = [camera.fx, camera.fy, camera.cx, camera.cy];
        if values
            .iter()
            .chain(camera.distortion.iter())
            .any(|v| !v.is_finite())
            || camera.fx <= 0.0
            || camera.fy <= 0.0
        {
            return Err("fx and fy must be positive and every intrinsic finite".into());
        }
        Ok(Some(camera))
    }
}

#[derive(Debug, thiserror::Error)]
pub enum PipelineError {
    #[error(transparent)]
    Intake(#[from] IntakeError),
    #[error("{0}")]
    Options(String),
    #[error(transparent)]
    Detector(#[from] DetectorError),
    #[error(
        "camera profile `{name}` is for {pw} × {ph} images; this image is {w} × {h}, another shape"
    )]
    ProfileShape {
        name: String,
        pw: u32,
        ph: u32,
        w: u32,
        h: u32,
    },
    #[error("inventory lookup failed: {0}")]
    Lookup(String),
    #[error(transparent)]
    Cancelled(#[from] Cancelled),
}

#[derive(Debug, Clone, Serialize)]
pub struct CameraUsed {
    /// `request`, `profile` or `exif` (an estimate from the 35 mm focal length, no distortion).
    pub source: &'static str,
    pub estimate: bool,
    /// The camera of the upright image.
    #[serde(flatten)]
    pub camera: Camera,
}

/// What the front of the pipeline makes of a photo: tags, where they are in the inventory,
/// and every link's pose.
pub struct Photo {
    pub intake: Intake,
    pub camera: Option<CameraUsed>,
    pub poses_unavailable: Option<String>,
    pub located: Vec<LocatedTag>,
    pub rejected: Vec<RejectedTag>,
    pub estimates: Vec<LinkEstimate>,
    pub warnings: Vec<String>,
    pub timings: BTreeMap<&'static str, f64>,
}

pub fn ms(since: Instant) -> f64 {
    (since.elapsed().as_secs_f64() * 1e6).round() / 1e3
}

/// A stored profile's camera scaled to an image of `width` × `height` (as stored).
fn scale_profile(name: &str, c: &Camera, width: u32, height: u32) -> Result<Camera, PipelineError> {
    let scale = f64::from(width) / f64::from(c.width);
    let other = f64::from(height) / f64::from(c.height);
    if (scale - other).abs() > 0.005 * scale {
        return Err(PipelineError::ProfileShape {
            name: name.to_string(),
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

/// Intake, detection, lookup and link poses. `profile` is the stored camera profile the
/// request names (already fetched); `resolve` looks tag IDs of a family up in the inventory.
pub fn examine(
    worker: &mut Worker,
    cancel: &Cancel,
    image: &[u8],
    limits: Limits,
    options: &PhotoOptions,
    profile: Option<(&str, Camera)>,
    resolve: impl FnOnce(&str, &[u32]) -> Result<HashMap<u32, Resolved>, String>,
) -> Result<Photo, PipelineError> {
    let config = options.detector();
    let mut timings = BTreeMap::new();
    let start = Instant::now();
    let intake = intake::intake(image, limits)?;
    timings.insert("decode", ms(start));
    cancel.check()?;

    let start = Instant::now();
    let detections: Vec<Detection> = worker.detector(&config)?.detect(&intake.gray);
    timings.insert("detect", ms(start));
    cancel.check()?;

    let start = Instant::now();
    let ids: Vec<u32> = detections.iter().map(|d| d.id).collect();
    let resolved = resolve(&config.family, &ids).map_err(PipelineError::Lookup)?;
    let (located, mut rejected) = lookup::lookup(&detections, &resolved);
    timings.insert("lookup", ms(start));

    let mut warnings = Vec::new();
    for tag in &located {
        if tag.module_status != crate::db::modules::Status::Active {
            warnings.push(format!(
                "tag {} is on {}, which is {}",
                tag.detection.id,
                tag.serial,
                tag.module_status.as_str()
            ));
        }
    }

    let (sw, sh) = intake.stored_size;
    let upright = |stored: &Camera| intake.orientation.camera(stored);
    let given = options
        .stored_camera(sw, sh)
        .map_err(PipelineError::Options)?;
    let (camera, poses_unavailable) = match (given, profile) {
        (Some(stored), _) => (
            Some(CameraUsed {
                source: "request",
                estimate: false,
                camera: upright(&stored),
            }),
            None,
        ),
        (None, Some((name, c))) => (
            Some(CameraUsed {
                source: "profile",
                estimate: false,
                camera: upright(&scale_profile(name, &c, sw, sh)?),
            }),
            None,
        ),
        (None, None) => match intake.exif.focal_35mm {
            Some(f35) => {
                let (w, h) = (intake.gray.width(), intake.gray.height());
                // The 35 mm equivalent relates the image diagonal to the 43.27 mm film diagonal.
                let f = f35 / 43.27 * f64::from(w).hypot(f64::from(h));
                let camera = Camera {
                    width: w,
                    height: h,
                    fx: f,
                    fy: f,
                    cx: f64::from(w) / 2.0,
                    cy: f64::from(h) / 2.0,
                    distortion: [0.0; 5],
                };
                (
                    Some(CameraUsed {
                        source: "exif",
                        estimate: true,
                        camera,
                    }),
                    None,
                )
            }
            None => (
                None,
                Some("no camera information: give fx (and fy, cx, cy, distortion) or send a photo whose EXIF has its 35 mm focal length".to_string()),
            ),
        },
    };

    let mut estimates = Vec::new();
    if let Some(used) = &camera {
        let start = Instant::now();
        estimates = pose::estimate_links(&used.camera, &located);
        timings.insert("pose", ms(start));
        for e in &estimates {
            for (i, off) in &e.disagreeing {
                let t = &located[*i];
                rejected.push(RejectedTag {
                    family: t.detection.family.clone(),
                    id: t.detection.id,
                    corners: t.detection.corners,
                    reason: format!(
                        "its pose disagrees with the rest of link {} of {} ({off:.1} px off)",
                        e.link, e.serial
                    ),
                });
            }
        }
    }
    cancel.check()?;
    Ok(Photo {
        intake,
        camera,
        poses_unavailable,
        located,
        rejected,
        estimates,
        warnings,
        timings,
    })
}

/// The detected modules with their observed links, for the chain search.
pub fn observed_modules(
    estimates: &[LinkEstimate],
    located: &[LocatedTag],
    catalog: &Catalog,
) -> (Vec<ObservedModule>, Vec<String>) {
    let mut by_serial: BTreeMap<String, ObservedModule> = BTreeMap::new();
    let mut warnings = Vec::new();
    for e in estimates {
        let Some(spec) = catalog.types.get(&e.type_code) else {
            warnings.push(format!(
                "{} is of type {}, which the catalog no longer has",
                e.serial, e.type_code
            ));
            continue;
        };
        let bus_id = e.used.first().and_then(|i| located[*i].bus_id);
        let module = by_serial
            .entry(e.serial.clone())
            .or_insert_with(|| ObservedModule {
                serial: e.serial.clone(),
                spec: spec.clone(),
                bus_id,
                links: BTreeMap::new(),
            });
        let tags = e
            .used
            .iter()
            .map(|i| {
                let t = &located[*i];
                (
                    t.detection.id,
                    TagObservation {
                        corners: t.detection.corners,
                        size: t.slot_geometry.size,
                        slot: t.slot_geometry.origin.isometry(),
                    },
                )
            })
            .collect();
        module.links.insert(
            e.link.clone(),
            ObservedLink {
                pose: e.pose.pose,
                alternative: e.pose.alternative,
                tags,
            },
        );
    }
    (by_serial.into_values().collect(), warnings)
}

/// The chain stage on an examined photo.
pub fn chain_of(
    photo: &Photo,
    catalog: &Catalog,
    params: &ChainParams,
    base: Option<&str>,
) -> Option<(Vec<ObservedModule>, ChainResult, Vec<String>)> {
    let camera = photo.camera.as_ref()?;
    let (observed, warnings) = observed_modules(&photo.estimates, &photo.located, catalog);
    let result = chain::identify(&camera.camera, &observed, catalog, params, base);
    Some((observed, result, warnings))
}
