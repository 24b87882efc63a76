//! `POST /v1/detections`: tags found in a photo, looked up in the inventory, and the pose of
//! every link they are on. A raw image body with options in the query, or multipart with an
//! `image` part and an optional JSON `options` part.

use std::collections::BTreeMap;
use std::time::Duration;

use axum::Json;
use axum::body::Bytes;
use axum::extract::{FromRequest, Multipart, Request, State};
use axum::http::header;
use serde::Serialize;

use super::AppState;
use super::error::{ApiError, ApiResult};
use crate::camera::Camera;
use crate::catalog::Pose;
use crate::db;
use crate::intake::{Format, Limits};
use crate::lookup::{LocatedTag, RejectedTag};
use crate::pipeline::{self, CameraUsed, Photo, PhotoOptions};

/// The image and options of a request in either form.
pub struct PhotoRequest {
    pub image: Bytes,
    pub options: PhotoOptions,
}

impl<S: Send + Sync> FromRequest<S> for PhotoRequest {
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
                let options: PhotoOptions = serde_urlencoded::from_str(&query)
                    .map_err(|e| ApiError::BadQuery(format!("invalid options: {e}")))?;
                let image = Bytes::from_request(req, state).await.map_err(|r| too_large(r.status(), r.body_text()))?;
                Ok(PhotoRequest { image, options })
            }
            "multipart/form-data" => {
                let mut multipart = Multipart::from_request(req, state)
                    .await
                    .map_err(|r| ApiError::MalformedBody(r.body_text()))?;
                let mut image = None;
                let mut options = PhotoOptions::default();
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
                Ok(PhotoRequest { image, options })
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

impl ImageInfo {
    pub fn of(photo: &Photo) -> Self {
        ImageInfo {
            format: photo.intake.format,
            width: photo.intake.gray.width(),
            height: photo.intake.gray.height(),
            orientation: photo.intake.orientation.exif,
        }
    }
}

/// The stored camera profile a request names, fetched before the job goes to a worker.
pub async fn requested_profile(
    state: &AppState,
    options: &PhotoOptions,
) -> ApiResult<Option<(String, Camera)>> {
    match &options.camera {
        Some(name) if options.fx.is_none() => {
            let record = db::cameras::get(&state.pool, name)
                .await
                .map_err(|e| match e {
                    db::Error::NotFound(_) => {
                        ApiError::BadQuery(format!("no camera profile `{name}`"))
                    }
                    other => other.into(),
                })?;
            Ok(Some((name.clone(), record.profile.camera)))
        }
        _ => Ok(None),
    }
}

/// Looks tag IDs up from a worker thread: the query runs on the service's runtime while the
/// worker (not a runtime thread) waits for it.
pub fn resolver(
    state: &AppState,
) -> impl FnOnce(&str, &[u32]) -> Result<std::collections::HashMap<u32, db::tags::Resolved>, String>
+ Send
+ 'static {
    let pool = state.pool.clone();
    let runtime = tokio::runtime::Handle::current();
    move |family: &str, ids: &[u32]| {
        runtime
            .block_on(db::tags::resolve(&pool, family, ids))
            .map_err(|e| e.to_string())
    }
}

pub fn limits(state: &AppState) -> Limits {
    Limits {
        max_bytes: state.settings.max_image_bytes,
        max_pixels: state.settings.max_image_pixels,
    }
}

pub fn deadline(state: &AppState) -> Duration {
    Duration::from_millis(state.settings.job_deadline_ms)
}

/// The tags left after those the pose stage rejected.
pub fn kept_tags(photo: &Photo) -> Vec<LocatedTag> {
    let disagreeing: Vec<u32> = photo.rejected.iter().map(|r| r.id).collect();
    photo
        .located
        .iter()
        .filter(|t| !disagreeing.contains(&t.detection.id))
        .cloned()
        .collect()
}

pub async fn detect(
    State(state): State<AppState>,
    request: PhotoRequest,
) -> ApiResult<Json<DetectionAnswer>> {
    let options = request.options;
    if let Some(name) = options.identify_only().first() {
        return Err(ApiError::BadQuery(format!(
            "`{name}` is an option of /v1/identify, not of /v1/detections"
        )));
    }
    options
        .detector()
        .validate()
        .map_err(|e| ApiError::BadQuery(e.to_string()))?;
    let profile = requested_profile(&state, &options).await?;
    let (limits, resolve, image) = (limits(&state), resolver(&state), request.image);
    let photo = state
        .workers
        .run(deadline(&state), move |worker, cancel| {
            let profile = profile.as_ref().map(|(n, c)| (n.as_str(), *c));
            pipeline::examine(worker, cancel, &image, limits, &options, profile, resolve)
        })
        .await??;
    let links = photo
        .estimates
        .iter()
        .map(|e| LinkAnswer {
            serial: e.serial.clone(),
            type_code: e.type_code.clone(),
            link: e.link.clone(),
            pose: Pose::from_isometry(&e.pose.pose),
            rms_px: e.pose.rms,
            tags: e
                .used
                .iter()
                .map(|i| photo.located[*i].detection.id)
                .collect(),
            ambiguous: e.pose.ambiguous,
            alternative_rms_px: e.pose.alternative_rms,
        })
        .collect();
    Ok(Json(DetectionAnswer {
        image: ImageInfo::of(&photo),
        tags: kept_tags(&photo),
        camera: photo.camera,
        poses_unavailable: photo.poses_unavailable,
        rejected: photo.rejected,
        links,
        warnings: photo.warnings,
        timings_ms: photo.timings,
    }))
}
