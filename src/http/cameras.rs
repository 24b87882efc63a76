//! `/v1/cameras`: stored camera profiles, usable as `camera=<name>` on detections.

use axum::Json;
use axum::extract::State;
use axum::http::{HeaderMap, StatusCode};
use axum::response::{IntoResponse, Response};
use serde::Serialize;
use serde_json::json;

use super::AppState;
use super::audit::written;
use super::auth::Caller;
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
    caller: Caller,
    ApiJson(body): ApiJson<CameraProfile>,
) -> ApiResult<Response> {
    let record = cameras::create(&state.writer, &body).await?;
    let resource = format!("/v1/cameras/{}", body.name);
    let detail = json!({"version": record.version, "camera": body});
    written(&state, &caller, "camera.create", &resource, detail).await;
    Ok(respond(StatusCode::CREATED, record))
}

pub async fn replace(
    State(state): State<AppState>,
    caller: Caller,
    ApiPath(name): ApiPath<String>,
    headers: HeaderMap,
    ApiJson(body): ApiJson<CameraProfile>,
) -> ApiResult<Response> {
    let expected = if_match(&headers)?.ok_or(ApiError::PreconditionRequired)?;
    let record = cameras::replace(&state.writer, &name, &body, expected).await?;
    let detail = json!({"from_version": expected, "version": record.version, "camera": body});
    written(
        &state,
        &caller,
        "camera.replace",
        &format!("/v1/cameras/{name}"),
        detail,
    )
    .await;
    Ok(respond(StatusCode::OK, record))
}

pub async fn delete(
    State(state): State<AppState>,
    caller: Caller,
    ApiPath(name): ApiPath<String>,
    headers: HeaderMap,
) -> ApiResult<StatusCode> {
    let expected = if_match(&headers)?;
    cameras::delete(&state.writer, &name, expected).await?;
    let resource = format!("/v1/cameras/{name}");
    written(
        &state,
        &caller,
        "camera.delete",
        &resource,
        json!({"version": expected}),
    )
    .await;
    Ok(StatusCode::NO_CONTENT)
}
