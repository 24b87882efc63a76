//! `GET /v1/audit`: who wrote what to the inventory and the keys, newest first.

use axum::Json;
use axum::extract::State;
use serde::{Deserialize, Serialize};

use super::AppState;
use super::error::ApiResult;
use super::extract::ApiQuery;
use super::identifications::time_bound;
use super::paging::{decode_cursor, encode_cursor, page_size};
use crate::db::audit::{self, Entry, Filter};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AuditQuery {
    /// Writes by this key.
    key: Option<String>,
    /// Writes to this resource or below it, e.g. `/v1/modules/T-001`.
    resource: Option<String>,
    /// e.g. `module.update`.
    action: Option<String>,
    since: Option<String>,
    until: Option<String>,
    limit: Option<u32>,
    cursor: Option<String>,
}

#[derive(Serialize)]
pub struct AuditPage {
    items: Vec<Entry>,
    next_cursor: Option<String>,
}

pub async fn list(
    State(state): State<AppState>,
    ApiQuery(query): ApiQuery<AuditQuery>,
) -> ApiResult<Json<AuditPage>> {
    let limit = page_size(query.limit, state.settings.default_page_size)?;
    let before = query
        .cursor
        .as_deref()
        .map(|cursor| decode_cursor("audit", cursor))
        .transpose()?;
    let filter = Filter {
        key: query.key,
        resource: query.resource,
        action: query.action,
        since: time_bound(&state, "since", query.since).await?,
        until: time_bound(&state, "until", query.until).await?,
    };
    let (items, next) = audit::list(&state.pool, &filter, before, limit).await?;
    Ok(Json(AuditPage {
        items,
        next_cursor: next.map(|row| encode_cursor("audit", row)),
    }))
}

/// Records a write that has just been committed. A failure to record is logged, not
/// answered: the write itself stands, and the client must not be told it failed.
pub async fn written(
    state: &AppState,
    caller: &super::auth::Caller,
    action: &str,
    resource: &str,
    detail: serde_json::Value,
) {
    if let Err(e) = audit::record(
        &state.writer,
        caller.key.as_deref(),
        action,
        resource,
        &detail,
    )
    .await
    {
        tracing::error!(error = %e, action, resource, "could not record a write in the audit trail");
    }
}
