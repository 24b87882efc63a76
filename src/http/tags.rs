//! `/v1/tags/{family}/{tag_id}`: which module, type and slot a tag belongs to.

use axum::Json;
use axum::extract::State;

use super::AppState;
use super::error::ApiResult;
use super::extract::ApiPath;
use crate::db::tags::{self, TagLookup};

pub async fn lookup(
    State(state): State<AppState>,
    ApiPath((family, tag_id)): ApiPath<(String, u32)>,
) -> ApiResult<Json<TagLookup>> {
    Ok(Json(
        tags::lookup(&state.pool, &family, i64::from(tag_id)).await?,
    ))
}
