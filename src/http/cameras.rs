//! `/v1/cameras`: stored camera profiles, usable as `camera=<name>` on detections.

use axum::Json;
use axum::extract::State;
use axum::http::{HeaderMap, StatusCode};
use axum::response::{IntoResponse, Response};
use serde::Serialize;

use super::AppState;
use super::error::{ApiError, ApiResult};
use super::extract::{ApiJson, ApiPath, if_match, versioned};
use crate::db::cameras::{self, CameraProfile, CameraRecord};

fn respond(status: StatusCode, record: CameraRecord) -> Response {
    let location = format!("/v1/cameras/{}", record.profile.name);
    versioned(status, record.version, &location, record)
}

#[derive(Serialize)]
struct CameraList {
    items: Vec<CameraRecord>,
}

pub async fn list(State(state): State<AppState>) -> ApiResult<Response> {
    Ok(Json(CameraList {
        items: cameras::list(&state.pool).await?,
    })
    .into_response())
}

pub async fn get(
    State(state): State<AppState>,
    ApiPath(name): ApiPath<String>,
) -> ApiResult<Response> {
    Ok(respond(
        StatusCode::OK,
        cameras::get(&state.pool, &name).await?,
    ))
}

pub async fn create(
    State(state): State<AppState>,
    ApiJson(body): ApiJson<CameraProfile>,
) -> ApiResult<Response> {
    Ok(respond(
        StatusCode::CREATED,
        cameras::create(&state.pool, &body).await?,
    ))
}

pub async fn replace(
    State(state): State<AppState>,
    ApiPath(name): ApiPath<String>,
    headers: HeaderMap,
    ApiJson(body): ApiJson<CameraProfile>,
) -> ApiResult<Response> {
    let expected = if_match(&headers)?.ok_or(ApiError::PreconditionRequired)?;
    Ok(respond(
        StatusCode::OK,
        cameras::replace(&state.pool, &name, &body, expected).await?,
    ))
}

pub async fn delete(
    State(state): State<AppState>,
    ApiPath(name): ApiPath<String>,
    headers: HeaderMap,
) -> ApiResult<StatusCode> {
    cameras::delete(&state.pool, &name, if_match(&headers)?).await?;
    Ok(StatusCode::NO_CONTENT)
}
