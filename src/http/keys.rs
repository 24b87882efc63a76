//! `/v1/keys`: API keys, for admins. A key's secret is in the answer that makes it, and never
//! again.

use axum::Json;
use axum::extract::State;
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use serde::Deserialize;
use serde_json::{Value, json};

use super::AppState;
use super::auth::Caller;
use super::error::ApiResult;
use super::extract::{ApiJson, ApiPath};
use crate::db::{self, keys::Role};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NewKey {
    name: String,
    role: Role,
}

pub async fn list(State(state): State<AppState>) -> ApiResult<Json<Value>> {
    Ok(Json(json!({ "items": db::keys::list(&state.pool).await? })))
}

pub async fn create(
    State(state): State<AppState>,
    caller: Caller,
    ApiJson(body): ApiJson<NewKey>,
) -> ApiResult<Response> {
    let (record, secret) = db::keys::create(&state.writer, &body.name, body.role).await?;
    state.gate.close();
    let resource = format!("/v1/keys/{}", record.name);
    super::audit::written(
        &state,
        &caller,
        "key.create",
        &resource,
        json!({ "role": record.role }),
    )
    .await;
    let mut answer = serde_json::to_value(&record).unwrap_or_default();
    answer["key"] = json!(secret);
    Ok((StatusCode::CREATED, Json(answer)).into_response())
}

pub async fn revoke(
    State(state): State<AppState>,
    caller: Caller,
    ApiPath(name): ApiPath<String>,
) -> ApiResult<StatusCode> {
    db::keys::revoke(&state.writer, &name).await?;
    super::audit::written(
        &state,
        &caller,
        "key.revoke",
        &format!("/v1/keys/{name}"),
        json!({}),
    )
    .await;
    Ok(StatusCode::NO_CONTENT)
}
