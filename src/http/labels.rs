//! Printable tag labels as SVG: one module's, or a sheet for several.

use axum::extract::State;
use axum::http::header;
use axum::response::{IntoResponse, Response};
use serde::Deserialize;

use super::AppState;
use super::error::{ApiError, ApiResult};
use super::extract::{ApiPath, ApiQuery};
use crate::db::{module_types, modules};
use crate::labels::{self, LabelModule, LabelTag};

const MAX_SERIALS: usize = 200;

async fn label_module(state: &AppState, serial: &str) -> ApiResult<LabelModule> {
    let module = modules::get(&state.pool, serial).await?;
    let module_type = module_types::get(&state.pool, &module.type_code).await?;
    let tags = module
        .tags
        .iter()
        .map(|t| {
            let slot = module_type.spec.tag_slot(&t.slot).ok_or_else(|| {
                ApiError::Internal(anyhow::anyhow!(
                    "slot {} of {serial} is not on its type",
                    t.slot
                ))
            })?;
            Ok(LabelTag {
                slot: t.slot.clone(),
                family: t.family.clone(),
                tag_id: u32::try_from(t.tag_id).map_err(|e| ApiError::Internal(e.into()))?,
                size: slot.size,
            })
        })
        .collect::<ApiResult<Vec<_>>>()?;
    Ok(LabelModule {
        serial: module.serial,
        type_code: module.type_code,
        tags,
    })
}

fn svg(modules: &[LabelModule]) -> ApiResult<Response> {
    let text = labels::sheet(modules).map_err(|e| ApiError::Conflict {
        field: "family".into(),
        detail: e.to_string(),
    })?;
    Ok(([(header::CONTENT_TYPE, "image/svg+xml")], text).into_response())
}

pub async fn module_labels(
    State(state): State<AppState>,
    ApiPath(serial): ApiPath<String>,
) -> ApiResult<Response> {
    svg(&[label_module(&state, &serial).await?])
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SheetQuery {
    /// Comma-separated serials.
    serials: String,
}

pub async fn sheet(
    State(state): State<AppState>,
    ApiQuery(query): ApiQuery<SheetQuery>,
) -> ApiResult<Response> {
    let serials: Vec<&str> = query
        .serials
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .collect();
    if serials.is_empty() || serials.len() > MAX_SERIALS {
        return Err(ApiError::BadQuery(format!(
            "serials lists 1 to {MAX_SERIALS} serials, comma-separated"
        )));
    }
    let mut modules = Vec::with_capacity(serials.len());
    for serial in serials {
        modules.push(label_module(&state, serial).await?);
    }
    svg(&modules)
}
