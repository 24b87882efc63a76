//! `POST /v1/detections`: tags found in a photo, looked up in the inventory, and the pose of
//! every link they are on. A raw image body with options in the query, or multipart with an
//! `image` part and an optional JSON `options` part.

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::time::Instant;

use axum::Json;
use axum::body::Bytes;
use axum::extract::{FromRequest, Multipart, Request, State};
use axum::http::header;
use serde::{Deserialize, Serialize};

use super::AppState;
use super::error::{ApiError, ApiResult};
use crate::camera::Camera;
use crate::catalog::Pose;
use crate::db;
use crate::detect::{AprilTagDetector, Detection, DetectorConfig, TagDetector};
use crate::intake::{self, Format, IntakeError, Limits};
use crate::lookup::{self, LocatedTag, RejectedTag};
use crate::pose;

/// Request options; the same names work as query parameters and in the JSON `options` part.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DetectionOptions {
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
}

impl DetectionOptions {
    fn detector(&self) -> DetectorConfig {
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

    /// The camera of the image as stored, from the request's intrinsics.
    fn stored_camera(&self, width: u32, height: u32) -> ApiResult<Option<Camera>> {
        let Some(fx) = self.fx else {
            if self.fy.is_some() || self.cx.is_some() || self.cy.is_some() {
                return Err(ApiError::BadQuery(
                    "camera intrinsics need at least fx".into(),
                ));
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
            return Err(ApiError::BadQuery(
                "fx and fy must be positive and every intrinsic finite".into(),
            ));
        }
        Ok(Some(camera))
    }
}

/// The image and options of a request in either form.
pub struct DetectionRequest {
    pub image: Bytes,
    pub options: DetectionOptions,
}

impl<S: Send + Sync> FromRequest<S> for DetectionRequest {
    type Rejection = ApiError;

    async fn from_request(req: Request, state: &S) -> Result<Self, Self::Rejection> {
        let content_type = req
            .headers()
            .get(header::CONTENT_TYPE)
            .and_then(|v| v.to_str().ok())
            .unwrap_or("")
            .split(';')
            .next()
            .unwrap_or("")
            .trim()
            .to_ascii_lowercase();
        let too_large = |status: axum::http::StatusCode, text: String| {
            if status == axum::http::StatusCode::PAYLOAD_TOO_LARGE {
                ApiError::PayloadTooLarge(text)
            } else {
                ApiError::MalformedBody(text)
            }
        };
        match content_type.as_str() {
            "image/jpeg" | "image/png" | "application/octet-stream" => {
                let query = req.uri().query().unwrap_or("").to_string();
                let options: DetectionOptions = serde_urlencoded::from_str(&query)
                    .map_err(|e| ApiError::BadQuery(format!("invalid options: {e}")))?;
                let image = Bytes::from_request(req, state).await.map_err(|r| too_large(r.status(), r.body_text()))?;
                Ok(DetectionRequest { image, options })
            }
            "multipart/form-data" => {
                let mut multipart = Multipart::from_request(req, state)
                    .await
                    .map_err(|r| ApiError::MalformedBody(r.body_text()))?;
                let mut image = None;
                let mut options = DetectionOptions::default();
                while let Some(field) = multipart.next_field().await.map_err(|e| too_large(e.status(), e.body_text()))? {
                    match field.name().unwrap_or("") {
                        "image" => image = Some(field.bytes().await.map_err(|e| too_large(e.status(), e.body_text()))?),
                        "options" => {
                            let bytes = field.bytes().await.map_err(|e| too_large(e.status(), e.body_text()))?;
                            options = super::extract::parse_json(&bytes)?;
                        }
                        other => {
                            return Err(ApiError::MalformedBody(format!(
                                "unexpected multipart part `{other}`: send `image` and optionally `options`"
                            )));
                        }
                    }
                }
                let image = image.ok_or_else(|| ApiError::MalformedBody("the multipart body has no `image` part".into()))?;
                Ok(DetectionRequest { image, options })
            }
            _ => Err(ApiError::UnsupportedMediaType(
                "send the image as the body (image/jpeg or image/png) or as the `image` part of multipart/form-data".into(),
            )),
        }
    }
}

#[derive(Debug, Serialize)]
pub struct ImageInfo {
    pub format: Format,
    /// Upright size.
    pub width: u32,
    pub height: u32,
    /// The EXIF orientation applied (1 = as stored).
    pub orientation: u16,
}

#[derive(Debug, Serialize)]
pub struct CameraUsed {
    /// `request` or `exif` (an estimate from the 35 mm focal length, no distortion).
    pub source: &'static str,
    pub estimate: bool,
    /// The camera of the upright image.
    #[serde(flatten)]
    pub camera: Camera,
}

#[derive(Debug, Serialize)]
pub struct LinkAnswer {
    pub serial: String,
    #[serde(rename = "type")]
    pub type_code: String,
    pub link: String,
    /// The link's pose in the camera frame (x right, y down, z forward).
    pub pose: Pose,
    pub rms_px: f64,
    pub tags: Vec<u32>,
    pub ambiguous: bool,
    pub alternative_rms_px: Option<f64>,
}

#[derive(Debug, Serialize)]
pub struct DetectionAnswer {
    pub image: ImageInfo,
    pub camera: Option<CameraUsed>,
    /// Why there are no link poses, when there are none.
    pub poses_unavailable: Option<String>,
    pub tags: Vec<LocatedTag>,
    pub rejected: Vec<RejectedTag>,
    pub links: Vec<LinkAnswer>,
    pub warnings: Vec<String>,
    pub timings_ms: BTreeMap<&'static str, f64>,
}

thread_local! {
    /// One detector per blocking thread, made once per configuration: the C detector is
    /// neither Send nor Sync, and creating one leaks a little.
    static DETECTOR: RefCell<Option<AprilTagDetector>> = const { RefCell::new(None) };
}

fn detect_with(
    config: &DetectorConfig,
    gray: &image::GrayImage,
) -> Result<Vec<Detection>, ApiError> {
    DETECTOR.with(|cell| {
        let mut slot = cell.borrow_mut();
        if slot.as_ref().is_none_or(|d| d.config() != config) {
            let detector = AprilTagDetector::new(config.clone()).map_err(|e| {
                ApiError::Validation(vec![crate::catalog::FieldError::new(
                    "/options",
                    e.to_string(),
                )])
            })?;
            *slot = Some(detector);
        }
        Ok(slot.as_mut().expect("just set").detect(gray))
    })
}

fn ms(since: Instant) -> f64 {
    (since.elapsed().as_secs_f64() * 1e6).round() / 1e3
}

fn intake_error(e: IntakeError) -> ApiError {
    match e {
        IntakeError::UnsupportedFormat => {
            ApiError::UnsupportedMediaType("the image is neither JPEG nor PNG".into())
        }
        IntakeError::TooManyBytes { .. } => ApiError::PayloadTooLarge(e.to_string()),
        IntakeError::Empty | IntakeError::TooManyPixels { .. } | IntakeError::Corrupt(_) => {
            ApiError::Unprocessable(e.to_string())
        }
    }
}

/// A stored profile's camera for an image of `width` × `height` (as stored): the profile's
/// own size, or the same aspect ratio scaled.
async fn profile_camera(
    state: &AppState,
    name: &str,
    width: u32,
    height: u32,
) -> ApiResult<Camera> {
    let record = db::cameras::get(&state.pool, name)
        .await
        .map_err(|e| match e {
            db::Error::NotFound(_) => ApiError::BadQuery(format!("no camera profile `{name}`")),
            other => other.into(),
        })?;
    let c = record.profile.camera;
    let scale = f64::from(width) / f64::from(c.width);
    let other = f64::from(height) / f64::from(c.height);
    if (scale - other).abs() > 0.005 * scale {
        return Err(ApiError::Unprocessable(format!(
            "camera profile `{name}` is for {} × {} images; this image is {width} × {height}, another shape",
            c.width, c.height
        )));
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

pub async fn detect(
    State(state): State<AppState>,
    request: DetectionRequest,
) -> ApiResult<Json<DetectionAnswer>> {
    let limits = Limits {
        max_bytes: state.settings.max_image_bytes,
        max_pixels: state.settings.max_image_pixels,
    };
    let config = request.options.detector();
    config
        .validate()
        .map_err(|e| ApiError::BadQuery(e.to_string()))?;
    let image = request.image;
    let detector_config = config.clone();
    let (intake, detections, mut timings) = tokio::task::spawn_blocking(move || {
        let mut timings = BTreeMap::new();
        let start = Instant::now();
        let intake = intake::intake(&image, limits).map_err(intake_error)?;
        timings.insert("decode", ms(start));
        let start = Instant::now();
        let detections = detect_with(&detector_config, &intake.gray)?;
        timings.insert("detect", ms(start));
        Ok::<_, ApiError>((intake, detections, timings))
    })
    .await
    .map_err(|e| ApiError::Internal(e.into()))??;

    let start = Instant::now();
    let ids: Vec<u32> = detections.iter().map(|d| d.id).collect();
    let resolved = db::tags::resolve(&state.pool, &config.family, &ids).await?;
    let (located, mut rejected) = lookup::lookup(&detections, &resolved);
    timings.insert("lookup", ms(start));

    let mut warnings = Vec::new();
    for tag in &located {
        if tag.module_status != db::modules::Status::Active {
            warnings.push(format!(
                "tag {} is on {}, which is {}",
                tag.detection.id,
                tag.serial,
                tag.module_status.as_str()
            ));
        }
    }
    let (sw, sh) = intake.stored_size;
    let profile = match &request.options.camera {
        Some(name) if request.options.fx.is_none() => {
            Some(profile_camera(&state, name, sw, sh).await?)
        }
        _ => None,
    };
    let (camera, poses_unavailable) = match (request.options.stored_camera(sw, sh)?, profile) {
        (Some(stored), _) => (Some(CameraUsed { source: "request", estimate: false, camera: intake.orientation.camera(&stored) }), None),
        (None, Some(stored)) => (Some(CameraUsed { source: "profile", estimate: false, camera: intake.orientation.camera(&stored) }), None),
        (None, None) => match intake.exif.focal_35mm {
            Some(f35) => {
                let (w, h) = (intake.gray.width(), intake.gray.height());
                // The 35 mm equivalent relates the image diagonal to the 43.27 mm film diagonal.
                let f = f35 / 43.27 * f64::from(w).hypot(f64::from(h));
                let camera = Camera { width: w, height: h, fx: f, fy: f, cx: f64::from(w) / 2.0, cy: f64::from(h) / 2.0, distortion: [0.0; 5] };
                (Some(CameraUsed { source: "exif", estimate: true, camera }), None)
            }
            None => (None, Some("no camera information: give fx (and fy, cx, cy, distortion) or send a photo whose EXIF has its 35 mm focal length".to_string())),
        },
    };

    let mut links = Vec::new();
    if let Some(used) = &camera {
        let start = Instant::now();
        let cam = used.camera;
        let located_for_pose = located.clone();
        let estimates =
            tokio::task::spawn_blocking(move || pose::estimate_links(&cam, &located_for_pose))
                .await
                .map_err(|e| ApiError::Internal(e.into()))?;
        timings.insert("pose", ms(start));
        for e in estimates {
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
            links.push(LinkAnswer {
                serial: e.serial,
                type_code: e.type_code,
                link: e.link,
                pose: Pose::from_isometry(&e.pose.pose),
                rms_px: e.pose.rms,
                tags: e.used.iter().map(|i| located[*i].detection.id).collect(),
                ambiguous: e.pose.ambiguous,
                alternative_rms_px: e.pose.alternative_rms,
            });
        }
    }
    let disagreeing: Vec<u32> = rejected.iter().map(|r| r.id).collect();
    let tags = located
        .into_iter()
        .filter(|t| !disagreeing.contains(&t.detection.id))
        .collect();
    Ok(Json(DetectionAnswer {
        image: ImageInfo {
            format: intake.format,
            width: intake.gray.width(),
            height: intake.gray.height(),
            orientation: intake.orientation.exif,
        },
        camera,
        poses_unavailable,
        tags,
        rejected,
        links,
        warnings,
        timings_ms: timings,
    }))
}
