//! `/v1/modules`: fabricated modules (serials), their status and their tags.

use axum::Json;
use axum::extract::State;
use axum::http::{HeaderMap, StatusCode};
use axum::response::{IntoResponse, Response};
use serde::{Deserialize, Deserializer, Serialize};
use serde_json::json;

use super::AppState;
use super::audit::written;
use super::auth::Caller;
use super::error::{ApiError, ApiResult};
use super::extract::{ApiJson, ApiPath, ApiQuery, if_match, versioned};
use super::paging::{decode_cursor, encode_cursor, page_size};
use crate::db::modules::{self, ListFilter, Module, ModulePatch, NewModule, Status, TagRequest};

fn module_response(status: StatusCode, module: Module) -> Response {
    let location = format!("/v1/modules/{}", module.serial);
    versioned(status, module.version, &location, module)
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CreateModule {
    serial: String,
    #[serde(rename = "type")]
    type_code: String,
    #[serde(default)]
    bus_id: Option<i64>,
    #[serde(default)]
    status: Option<Status>,
    #[serde(default)]
    notes: Option<String>,
    #[serde(default)]
    family: Option<String>,
    #[serde(default)]
    tags: Vec<TagRequest>,
}

pub async fn create(
    State(state): State<AppState>,
    caller: Caller,
    ApiJson(body): ApiJson<CreateModule>,
) -> ApiResult<Response> {
    let new = NewModule {
        serial: body.serial,
        type_code: body.type_code,
        bus_id: body.bus_id,
        status: body.status.unwrap_or(Status::Active),
        notes: body.notes.unwrap_or_default(),
        family: body.family,
        tags: body.tags,
    };
    let module = modules::create(&state.writer, &new).await?;
    let resource = format!("/v1/modules/{}", module.serial);
    let detail = serde_json::to_value(&module).unwrap_or_default();
    written(&state, &caller, "module.create", &resource, detail).await;
    Ok(module_response(StatusCode::CREATED, module))
}

pub async fn get(
    State(state): State<AppState>,
    ApiPath(serial): ApiPath<String>,
) -> ApiResult<Response> {
    Ok(module_response(
        StatusCode::OK,
        modules::get(&state.pool, &serial).await?,
    ))
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ListQuery {
    #[serde(rename = "type")]
    type_code: Option<String>,
    status: Option<Status>,
    limit: Option<u32>,
    cursor: Option<String>,
}

#[derive(Serialize)]
struct ModulePage {
    items: Vec<Module>,
    /// Pass as `cursor` to get the next page; `null` on the last page.
    next_cursor: Option<String>,
}

pub async fn list(
    State(state): State<AppState>,
    ApiQuery(query): ApiQuery<ListQuery>,
) -> ApiResult<Response> {
    let limit = page_size(query.limit, state.settings.default_page_size)?;
    let after = match &query.cursor {
        Some(cursor) => decode_cursor("after", cursor)?,
        None => 0,
    };
    let filter = ListFilter {
        type_code: query.type_code,
        status: query.status,
    };
    let (items, next) = modules::list(&state.pool, &filter, after, limit).await?;
    Ok(Json(ModulePage {
        items,
        next_cursor: next.map(|row| encode_cursor("after", row)),
    })
    .into_response())
}

/// `Some(None)` for an explicit `null`, `None` for an absent field.
fn double_option<'de, D, T>(de: D) -> Result<Option<Option<T>>, D::Error>
where
    D: Deserializer<'de>,
    T: Deserialize<'de>,
{
    Option::<T>::deserialize(de).map(Some)
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UpdateModule {
    #[serde(default, deserialize_with = "double_option")]
    bus_id: Option<Option<i64>>,
    #[serde(default)]
    status: Option<Status>,
    #[serde(default)]
    notes: Option<String>,
    /// The version this edit is based on; an alternative to `If-Match`.
    #[serde(default)]
    version: Option<i64>,
}

pub async fn update(
    State(state): State<AppState>,
    caller: Caller,
    ApiPath(serial): ApiPath<String>,
    headers: HeaderMap,
    ApiJson(body): ApiJson<UpdateModule>,
) -> ApiResult<Response> {
    let expected = match (if_match(&headers)?, body.version) {
        (Some(a), Some(b)) if a != b => {
            return Err(ApiError::BadHeader(format!(
                "If-Match asks for version {a} but the body says version {b}"
            )));
        }
        (Some(v), _) | (None, Some(v)) => v,
        (None, None) => return Err(ApiError::PreconditionRequired),
    };
    let patch = ModulePatch {
        bus_id: body.bus_id,
        status: body.status,
        notes: body.notes,
    };
    let module = modules::update(&state.writer, &serial, &patch, expected).await?;
    let mut changes = serde_json::Map::new();
    if let Some(bus_id) = patch.bus_id {
        changes.insert("bus_id".into(), json!(bus_id));
    }
    if let Some(status) = patch.status {
        changes.insert("status".into(), json!(status.as_str()));
    }
    if let Some(notes) = &patch.notes {
        changes.insert("notes".into(), json!(notes));
    }
    let detail = json!({"from_version": expected, "version": module.version, "changes": changes});
    written(
        &state,
        &caller,
        "module.update",
        &format!("/v1/modules/{serial}"),
        detail,
    )
    .await;
    Ok(module_response(StatusCode::OK, module))
}

pub async fn retire(
    State(state): State<AppState>,
    caller: Caller,
    ApiPath(serial): ApiPath<String>,
    headers: HeaderMap,
) -> ApiResult<Response> {
    let module = modules::retire(&state.writer, &serial, if_match(&headers)?).await?;
    let detail = json!({"version": module.version, "changes": {"status": "retired"}});
    written(
        &state,
        &caller,
        "module.retire",
        &format!("/v1/modules/{serial}"),
        detail,
    )
    .await;
    Ok(module_response(StatusCode::OK, module))
}

pub async fn delete(
    State(state): State<AppState>,
    caller: Caller,
    ApiPath(serial): ApiPath<String>,
    headers: HeaderMap,
) -> ApiResult<StatusCode> {
    let expected = if_match(&headers)?;
    modules::delete(&state.writer, &serial, expected).await?;
    let detail = json!({"version": expected});
    written(
        &state,
        &caller,
        "module.delete",
        &format!("/v1/modules/{serial}"),
        detail,
    )
    .await;
    Ok(StatusCode::NO_CONTENT)
}
