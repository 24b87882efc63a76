//! `POST /v1/detections`: tags found in a photo, looked up in the inventory, and the pose of
//! every link they are on (the pipeline's first five stages, on a worker).

use axum::Json;
use axum::extract::State;

use super::AppState;
use super::error::ApiResult;
use super::photo_job::{PhotoJob, Purpose, deadline};
use super::photo_request::PhotoRequest;
use crate::pipeline::DetectionAnswer;

pub async fn detect(
    State(state): State<AppState>,
    request: PhotoRequest,
) -> ApiResult<Json<DetectionAnswer>> {
    let (image, options) = request.single("/v1/detections")?;
    let job = PhotoJob::prepare(&state, vec![image], options, Purpose::Detections).await?;
    let answer = state
        .workers
        .run(deadline(&state), move |worker, cancel| {
            job.detections(worker, cancel)
        })
        .await??;
    Ok(Json(answer))
}
