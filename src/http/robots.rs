//! `POST /v1/robots/describe`: a chain string (or its JSON form) in, the validated model out
//! as JSON, URDF or Xacro.

use std::collections::HashMap;

use axum::Json;
use axum::extract::State;
use axum::http::{HeaderMap, header};
use axum::response::{IntoResponse, Response};
use serde::{Deserialize, Serialize};

use super::AppState;
use super::error::{ApiError, ApiResult};
use super::extract::{ApiJson, ApiQuery};
use crate::catalog::FieldError;
use crate::db::{self, modules::Status};
use crate::describe::{self, Description, JointInput};
use crate::model::{Assembly, AssemblyModule, Robot, parse_at_most};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DescribeRequest {
    /// The chain in the paper's notation (with chainsight's extensions).
    #[serde(default)]
    chain: Option<String>,
    /// The same assembly in JSON form, instead of `chain`.
    #[serde(default)]
    modules: Option<Vec<AssemblyModule>>,
    /// Joint angles in radians: a list in the canonical chain's order of joint modules, or a
    /// map from joint name or serial to angle.
    #[serde(default)]
    joints: Option<JointInput>,
    /// Serials, one per module in the order written (`null` to leave one out).
    #[serde(default)]
    serials: Option<Vec<Option<String>>>,
    /// The URDF robot name.
    #[serde(default)]
    name: Option<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DescribeQuery {
    format: Option<Format>,
}

#[derive(Deserialize, Clone, Copy, PartialEq)]
#[serde(rename_all = "lowercase")]
enum Format {
    Json,
    Urdf,
    Xacro,
}

#[derive(Serialize)]
struct DescribeResponse {
    #[serde(flatten)]
    description: Description,
    /// Things worth knowing that do not make the model wrong (a retired serial, say).
    warnings: Vec<String>,
}

fn invalid(pointer: impl Into<String>, detail: impl Into<String>) -> ApiError {
    ApiError::Validation(vec![FieldError::new(pointer, detail)])
}

const DEFAULT_NAME: &str = "chainsight_robot";

pub async fn describe(
    State(state): State<AppState>,
    ApiQuery(query): ApiQuery<DescribeQuery>,
    headers: HeaderMap,
    ApiJson(body): ApiJson<DescribeRequest>,
) -> ApiResult<Response> {
    let format = query.format.unwrap_or_else(|| {
        let accept = headers
            .get(header::ACCEPT)
            .and_then(|v| v.to_str().ok())
            .unwrap_or("");
        if accept.contains("application/xml") && !accept.contains("application/json") {
            Format::Urdf
        } else {
            Format::Json
        }
    });
    let name = body
        .name
        .clone()
        .unwrap_or_else(|| DEFAULT_NAME.to_string());
    if name.is_empty()
        || name.len() > 64
        || !name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
    {
        return Err(invalid(
            "/name",
            "a robot name is 1–64 letters, digits, `_` or `-`",
        ));
    }

    // The assembly, from the string or the JSON form, and where each module is written.
    let max_modules = usize::from(state.settings.max_modules);
    let (mut assembly, offsets, pointer) = match (&body.chain, &body.modules) {
        (Some(chain), None) => {
            let parsed =
                parse_at_most(chain, max_modules).map_err(|e| invalid("/chain", e.to_string()))?;
            (parsed.assembly, Some(parsed.offsets), "/chain")
        }
        (None, Some(modules)) if modules.len() > max_modules => {
            return Err(invalid(
                "/modules",
                format!(
                    "{} modules; the limit is {max_modules} modules per robot",
                    modules.len()
                ),
            ));
        }
        (None, Some(modules)) => (
            Assembly {
                modules: modules.clone(),
            },
            None,
            "/modules",
        ),
        _ => {
            return Err(invalid(
                "/chain",
                "give exactly one of `chain` and `modules`",
            ));
        }
    };
    if let Some(serials) = &body.serials {
        if serials.len() != assembly.modules.len() {
            return Err(invalid(
                "/serials",
                format!(
                    "{} serials for {} modules",
                    serials.len(),
                    assembly.modules.len()
                ),
            ));
        }
        for (n, (module, serial)) in assembly.modules.iter_mut().zip(serials).enumerate() {
            match (&module.serial, serial) {
                (Some(a), Some(b)) if a != b => {
                    return Err(invalid(
                        format!("/serials/{n}"),
                        format!("the chain names {a} here, `serials` {b}"),
                    ));
                }
                (None, Some(b)) => module.serial = Some(b.clone()),
                _ => {}
            }
        }
    }

    let catalog = db::load_catalog(&state.pool).await?;
    let robot = Robot::from_assembly(&assembly, &catalog).map_err(|errors| {
        ApiError::Validation(
            errors
                .into_iter()
                .map(|e| match &offsets {
                    Some(offsets) => FieldError::new(
                        pointer,
                        format!(
                            "module {} (at character {}): {}",
                            e.module,
                            offsets.get(e.module).copied().unwrap_or(0),
                            e.message
                        ),
                    ),
                    None => FieldError::new(format!("/modules/{}", e.module), e.message),
                })
                .collect(),
        )
    })?;

    let (bus_ids, warnings) = fabricated(&state, &robot).await?;
    let angles = describe::joint_angles(&robot, body.joints.as_ref()).map_err(|errors| {
        ApiError::Validation(
            errors
                .into_iter()
                .map(|e| FieldError::new(format!("/joints{}", e.at), e.message))
                .collect(),
        )
    })?;

    let xml = |text: String| ([(header::CONTENT_TYPE, "application/xml")], text).into_response();
    Ok(match format {
        Format::Urdf => xml(describe::to_urdf(&robot, &name, &bus_ids)),
        Format::Xacro => xml(describe::to_xacro(&robot, &name, &bus_ids)),
        Format::Json => {
            let description = describe::describe(&robot, &name, &angles, &bus_ids);
            Json(DescribeResponse {
                description,
                warnings,
            })
            .into_response()
        }
    })
}

/// Looks up the serials the robot names: each must exist, be used once and be of the type its
/// place in the chain says. Gives the bus IDs and warnings about modules not in service.
async fn fabricated(state: &AppState, robot: &Robot) -> ApiResult<(Vec<Option<i64>>, Vec<String>)> {
    let mut bus_ids = Vec::with_capacity(robot.modules.len());
    let mut warnings = Vec::new();
    let mut errors = Vec::new();
    let mut seen: HashMap<&str, usize> = HashMap::new();
    for (index, module) in robot.modules.iter().enumerate() {
        let Some(serial) = module.serial.as_deref() else {
            bus_ids.push(None);
            continue;
        };
        let at = format!("/serials/{index}");
        if let Some(first) = seen.insert(serial, index) {
            errors.push(FieldError::new(
                at,
                format!("{serial} is already module {first}: one module cannot be in two places"),
            ));
            bus_ids.push(None);
            continue;
        }
        match db::modules::get(&state.pool, serial).await {
            Ok(stored) => {
                if stored.type_code != module.code() {
                    errors.push(FieldError::new(
                        at,
                        format!(
                            "{serial} is a `{}`, the chain has a `{}` in its place",
                            stored.type_code,
                            module.code()
                        ),
                    ));
                }
                if stored.status != Status::Active {
                    warnings.push(format!(
                        "module {index} ({serial}) is {}",
                        stored.status.as_str()
                    ));
                }
                bus_ids.push(stored.bus_id);
            }
            Err(db::Error::NotFound(_)) => {
                errors.push(FieldError::new(
                    at,
                    format!("no module with serial {serial} in the inventory"),
                ));
                bus_ids.push(None);
            }
            Err(e) => return Err(e.into()),
        }
    }
    if errors.is_empty() {
        Ok((bus_ids, warnings))
    } else {
        Err(ApiError::Validation(errors))
    }
}
