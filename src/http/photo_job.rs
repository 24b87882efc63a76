//! A photo job: everything a worker needs to run the pipeline on a request's photo, fetched on
//! the runtime before the job is queued (options checked, the named camera profile, the
//! catalog and the inventory's tags as of now), so the worker thread only computes.

use std::sync::Arc;
use std::time::Duration;

use axum::body::Bytes;

use super::AppState;
use super::error::{ApiError, ApiResult};
use crate::catalog::FieldError;
use crate::db;
use crate::db::inventory::Inventory;
use crate::model::Catalog;
use crate::pipeline::camera::{Intrinsics, NamedCamera};
use crate::pipeline::detect::DetectorError;
use crate::pipeline::intake::Limits;
use crate::pipeline::{
    self, Cancel, Context, DetectionAnswer, Identification, PhotoOptions, PipelineError, View,
};
use crate::workers::Worker;

/// One photo of a job with its camera: the request's, or (in a scan) the photo's own.
struct JobPhoto {
    bytes: Bytes,
    intrinsics: Intrinsics,
    profile: Option<NamedCamera>,
}

pub struct PhotoJob {
    photos: Vec<JobPhoto>,
    options: PhotoOptions,
    inventory: Arc<Inventory>,
    /// Detections read no catalog: theirs is empty.
    purpose: Purpose,
    limits: Limits,
}

/// Which pipeline entry the job is for; detections need no catalog.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Purpose {
    Detections,
    Identify,
}

/// A family or Hamming distance the service was not configured for: a 422 that lists the
/// configured ones, before anything is stored or queued.
pub fn check_families(state: &AppState, options: &PhotoOptions) -> ApiResult<()> {
    match state.settings.tag_families.check(&options.detector()) {
        Ok(_) => Ok(()),
        Err(DetectorError::NotAllowed { field, message }) => {
            Err(ApiError::Validation(vec![FieldError::new(
                format!("/options/{field}"),
                message,
            )]))
        }
        Err(e) => Err(ApiError::BadQuery(e.to_string())),
    }
}

impl PhotoJob {
    /// Checks the options and fetches what the job needs; a refusal here stores nothing.
    pub async fn prepare(
        state: &AppState,
        images: Vec<Bytes>,
        options: PhotoOptions,
        purpose: Purpose,
    ) -> ApiResult<Self> {
        if purpose == Purpose::Detections
            && let Some(name) = options.identify_only().first()
        {
            return Err(ApiError::BadQuery(format!(
                "`{name}` is an option of /v1/identify, not of /v1/detections"
            )));
        }
        options.validate().map_err(ApiError::BadQuery)?;
        check_families(state, &options)?;
        let max = state.settings.max_photos;
        if images.len() > max {
            return Err(ApiError::PayloadTooLarge(format!(
                "{} photos in one request, over the limit of {max}",
                images.len()
            )));
        }
        let limits = Limits {
            max_bytes: state.settings.max_image_bytes,
            max_pixels: state.settings.max_image_pixels,
        };
        // What needs no decoding is refused here, before anything is stored or queued.
        for bytes in &images {
            crate::pipeline::intake::check(bytes, limits)
                .map_err(|e| ApiError::from(PipelineError::Intake(e)))?;
        }
        let profile = requested_profile(state, &options).await?;
        let photos = images
            .into_iter()
            .map(|bytes| JobPhoto {
                bytes,
                intrinsics: options.intrinsics(),
                profile: profile.clone(),
            })
            .collect();
        Ok(PhotoJob {
            photos,
            options,
            inventory: state.inventory.current(&state.pool).await?,
            purpose,
            limits,
        })
    }

    /// On a worker thread: the pipeline's `detections` or `identify` entry.
    fn with_context<T>(
        &self,
        worker: &mut Worker,
        cancel: &Cancel,
        run: impl FnOnce(&[View], &PhotoOptions, &mut Context) -> Result<T, PipelineError>,
    ) -> Result<T, PipelineError> {
        let views: Vec<View> = self
            .photos
            .iter()
            .map(|p| View {
                image: &p.bytes,
                intrinsics: p.intrinsics,
                profile: p.profile.as_ref(),
            })
            .collect();
        let no_catalog = Catalog::new([], []);
        let catalog = match self.purpose {
            Purpose::Identify => &self.inventory.catalog,
            Purpose::Detections => &no_catalog,
        };
        let mut context = Context {
            catalog,
            inventory: &self.inventory.tags,
            limits: self.limits,
            detectors: &mut worker.detectors,
            cancel,
        };
        run(&views, &self.options, &mut context)
    }

    /// A scan's job: its photos, each with its own camera options where it gave any (`fx` or
    /// a `camera` profile) and the scan's otherwise, identified together with the scan's
    /// options.
    pub async fn prepare_scan(
        state: &AppState,
        photos: Vec<(Bytes, PhotoOptions)>,
        options: PhotoOptions,
    ) -> ApiResult<Self> {
        let mut job = PhotoJob::prepare(state, Vec::new(), options, Purpose::Identify).await?;
        let scan_profile = requested_profile(state, &job.options).await?;
        for (bytes, own) in photos {
            let has_own = own.fx.is_some() || own.camera.is_some();
            let (intrinsics, profile) = if has_own {
                (own.intrinsics(), requested_profile(state, &own).await?)
            } else {
                (job.options.intrinsics(), scan_profile.clone())
            };
            job.photos.push(JobPhoto {
                bytes,
                intrinsics,
                profile,
            });
        }
        Ok(job)
    }

    pub fn identify(
        &self,
        worker: &mut Worker,
        cancel: &Cancel,
    ) -> Result<Identification, PipelineError> {
        self.with_context(worker, cancel, pipeline::identify)
    }

    pub fn detections(
        &self,
        worker: &mut Worker,
        cancel: &Cancel,
    ) -> Result<DetectionAnswer, PipelineError> {
        self.with_context(worker, cancel, |views, options, context| {
            pipeline::detections(&views[0], options, context)
        })
    }
}

/// The stored camera profile a request names (used only when it gives no `fx`).
async fn requested_profile(
    state: &AppState,
    options: &PhotoOptions,
) -> ApiResult<Option<NamedCamera>> {
    let Some(name) = options.profile_name() else {
        return Ok(None);
    };
    db::cameras::named(&state.pool, name)
        .await
        .map(Some)
        .map_err(|e| match e {
            db::Error::NotFound(_) => ApiError::BadQuery(format!("no camera profile `{name}`")),
            other => other.into(),
        })
}

/// How long a photo may take, queue included.
pub fn deadline(state: &AppState) -> Duration {
    Duration::from_millis(state.settings.job_deadline_ms)
}
