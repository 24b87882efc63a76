//! `/v1/module-types`: the catalog of module types with their full geometry.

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
use crate::catalog::ModuleTypeSpec;
use crate::db::module_types::{self, ModuleTypeRecord};

fn with_etag(status: StatusCode, record: ModuleTypeRecord) -> Response {
    let location = format!("/v1/module-types/{}", record.spec.code);
    versioned(status, record.version, &location, record)
}

#[derive(Serialize)]
struct ModuleTypeList {
    items: Vec<ModuleTypeRecord>,
}

pub async fn list(State(state): State<AppState>) -> ApiResult<Response> {
    let items = module_types::list(&state.pool).await?;
    Ok(Json(ModuleTypeList { items }).into_response())
}

pub async fn get(
    State(state): State<AppState>,
    ApiPath(code): ApiPath<String>,
) -> ApiResult<Response> {
    let record = module_types::get(&state.pool, &code).await?;
    Ok(with_etag(StatusCode::OK, record))
}

pub async fn create(
    State(state): State<AppState>,
    caller: Caller,
    ApiJson(spec): ApiJson<ModuleTypeSpec>,
) -> ApiResult<Response> {
    let record = module_types::create(&state.writer, &spec).await?;
    let resource = format!("/v1/module-types/{}", spec.code);
    let detail = json!({"version": record.version, "type": spec});
    written(&state, &caller, "module_type.create", &resource, detail).await;
    Ok(with_etag(StatusCode::CREATED, record))
}

pub async fn replace(
    State(state): State<AppState>,
    caller: Caller,
    ApiPath(code): ApiPath<String>,
    headers: HeaderMap,
    ApiJson(spec): ApiJson<ModuleTypeSpec>,
) -> ApiResult<Response> {
    let expected = if_match(&headers)?.ok_or(ApiError::PreconditionRequired)?;
    let record = module_types::replace(&state.writer, &code, &spec, expected).await?;
    let detail = json!({"from_version": expected, "version": record.version, "type": spec});
    let resource = format!("/v1/module-types/{code}");
    written(&state, &caller, "module_type.replace", &resource, detail).await;
    Ok(with_etag(StatusCode::OK, record))
}

pub async fn delete(
    State(state): State<AppState>,
    caller: Caller,
    ApiPath(code): ApiPath<String>,
    headers: HeaderMap,
) -> ApiResult<StatusCode> {
    let expected = if_match(&headers)?;
    module_types::delete(&state.writer, &code, expected).await?;
    let resource = format!("/v1/module-types/{code}");
    written(
        &state,
        &caller,
        "module_type.delete",
        &resource,
        json!({"version": expected}),
    )
    .await;
    Ok(StatusCode::NO_CONTENT)
}
