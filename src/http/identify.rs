//! `POST /v1/identify`: the whole pipeline on a photo, on a worker thread; the answer is the
//! kinematic chain with joint angles, what could not be placed and why, and the URDF.

use std::collections::BTreeMap;
use std::time::Instant;

use axum::extract::State;
use serde::Serialize;

use super::AppState;
use super::detections::{ImageInfo, PhotoRequest, kept_tags, limits, requested_profile, resolver};
use super::error::{ApiError, ApiResult};
use crate::catalog::Pose;
use crate::chain::refine::AngleSource;
use crate::chain::search::BaseRule;
use crate::chain::{ChainResult, ChainStatus, Gap, ObservedModule, Tree, Unattached};
use crate::db;
use crate::describe::{self, ModuleDescription};
use crate::lookup::{LocatedTag, RejectedTag};
use crate::pipeline::{self, CameraUsed, Photo, ms};

#[derive(Debug, Serialize)]
pub struct JointAngle {
    /// Radians; `null` when the image does not determine it.
    pub value: Option<f64>,
    /// Standard deviation, radians.
    pub sigma: Option<f64>,
    pub determined: bool,
    /// `two_bundles`, `neighbour` or `none`: what the first estimate came from.
    pub source: AngleSource,
}

#[derive(Debug, Serialize)]
pub struct IdentifiedModule {
    #[serde(flatten)]
    pub description: ModuleDescription,
    /// `upright` or `inverted`.
    pub install: &'static str,
    /// Eq. 3 cost of the connection to the parent.
    pub connection_cost: Option<f64>,
    pub joint_angle: Option<JointAngle>,
    /// The module's attach frame (where it meets its parent) in the camera frame.
    pub camera_pose: Pose,
}

#[derive(Debug, Serialize)]
pub struct BaseAnswer {
    pub serial: String,
    /// `requested` or `default` (see the API description for the rule).
    pub rule: BaseRule,
}

#[derive(Debug, Serialize)]
pub struct AlternativeAnswer {
    pub chain: String,
    pub serials: Vec<String>,
    pub cost: f64,
    /// The best tree's cost, for comparison.
    pub best_cost: f64,
}

#[derive(Debug, Serialize)]
pub struct TagResidual {
    pub id: u32,
    pub serial: String,
    pub rms_px: f64,
}

#[derive(Debug, Serialize)]
pub struct Residuals {
    pub rms_px: f64,
    pub tags: Vec<TagResidual>,
}

#[derive(Debug, Serialize)]
pub struct IdentifyAnswer {
    /// The identification's ID (`/v1/identifications/{id}`).
    pub id: String,
    pub status: ChainStatus,
    /// The chain in the paper's notation, base first; `null` when nothing could be placed.
    pub chain: Option<String>,
    pub serials: Vec<String>,
    pub base: Option<BaseAnswer>,
    /// Sum of the connections' Eq. 3 costs.
    pub cost: Option<f64>,
    pub modules: Vec<IdentifiedModule>,
    /// The robot's base frame in the camera frame.
    pub base_pose: Option<Pose>,
    pub joint_states: serde_json::Map<String, serde_json::Value>,
    pub alternative: Option<AlternativeAnswer>,
    pub unattached: Vec<Unattached>,
    pub gaps: Vec<Gap>,
    pub rejected: Vec<RejectedTag>,
    pub residuals: Option<Residuals>,
    pub image: ImageInfo,
    pub camera: Option<CameraUsed>,
    pub tags: Vec<LocatedTag>,
    pub warnings: Vec<String>,
    pub timings_ms: BTreeMap<&'static str, f64>,
    pub urdf: Option<String>,
    pub xacro: Option<String>,
}

fn alternative(best: &Tree, other: &Tree) -> AlternativeAnswer {
    AlternativeAnswer {
        chain: other.chain(),
        serials: other.serials(),
        cost: other.cost,
        best_cost: best.cost,
    }
}

/// Builds the answer from the examined photo and the chain stage, with the URDF and Xacro
/// whenever a tree was found (the caller drops what the request did not ask for).
fn answer(
    photo: Photo,
    observed: &[ObservedModule],
    result: ChainResult,
    mut warnings: Vec<String>,
) -> IdentifyAnswer {
    let start = Instant::now();
    let mut modules = Vec::new();
    let mut joint_states = serde_json::Map::new();
    let (mut urdf, mut xacro, mut residuals, mut base_pose) = (None, None, None, None);
    if let (Some(tree), Some(refined)) = (&result.tree, &result.refined) {
        let robot = &tree.robot;
        let angles: Vec<f64> = refined
            .joints
            .iter()
            .map(|j| j.as_ref().map_or(0.0, |j| j.angle))
            .collect();
        let bus_ids: Vec<Option<i64>> = tree.observed.iter().map(|o| observed[*o].bus_id).collect();
        let description = describe::describe(robot, "robot", &angles, &bus_ids);
        joint_states = description.joint_states;
        let kinematics = robot.forward(&angles);
        for (i, d) in description.modules.into_iter().enumerate() {
            let joint_angle = refined.joints[i].as_ref().map(|j| JointAngle {
                value: j.determined.then_some(j.angle),
                sigma: j.sigma.filter(|s| s.is_finite()),
                determined: j.determined,
                source: j.source,
            });
            let attach = robot.attach_pose(&kinematics, i).unwrap_or_default();
            modules.push(IdentifiedModule {
                install: if d.inverted { "inverted" } else { "upright" },
                connection_cost: tree.parent_edge[i].map(|e| result.candidates[e].cost),
                joint_angle,
                camera_pose: Pose::from_isometry(&(refined.base_pose * attach)),
                description: d,
            });
        }
        let serial_of = |m: usize| robot.modules[m].serial.clone().unwrap_or_default();
        residuals = Some(Residuals {
            rms_px: refined.rms,
            tags: refined
                .tag_rms
                .iter()
                .map(|(id, m, rms)| TagResidual {
                    id: *id,
                    serial: serial_of(*m),
                    rms_px: *rms,
                })
                .collect(),
        });
        base_pose = Some(Pose::from_isometry(&refined.base_pose));
        urdf = Some(describe::to_urdf(robot, "robot", &bus_ids));
        xacro = Some(describe::to_xacro(robot, "robot", &bus_ids));
    }
    warnings.extend(result.warnings.iter().cloned());
    let mut timings = photo.timings.clone();
    timings.insert("describe", ms(start));
    let tree = result.tree.as_ref();
    IdentifyAnswer {
        id: String::new(),
        status: result.status,
        chain: tree.map(Tree::chain),
        serials: tree.map(Tree::serials).unwrap_or_default(),
        base: tree.map(|t| BaseAnswer {
            serial: t.serials().first().cloned().unwrap_or_default(),
            rule: t.base_rule,
        }),
        cost: tree.map(|t| t.cost),
        modules,
        base_pose,
        joint_states,
        alternative: match (tree, &result.alternative) {
            (Some(best), Some(other)) => Some(alternative(best, other)),
            _ => None,
        },
        unattached: result.unattached.clone(),
        gaps: result.gaps.clone(),
        tags: kept_tags(&photo),
        rejected: photo.rejected.clone(),
        residuals,
        image: ImageInfo::of(&photo),
        camera: photo.camera.clone(),
        warnings: photo.warnings.iter().cloned().chain(warnings).collect(),
        timings_ms: timings,
        urdf,
        xacro,
    }
}

/// What a worker hands back for one identification.
pub struct Identified {
    pub answer: IdentifyAnswer,
    /// Always made, so `/urdf` and `/xacro` can serve them whatever the request asked for.
    pub urdf: Option<String>,
    pub xacro: Option<String>,
}

/// Runs the whole pipeline on `image` on a worker thread (the closure given to the pool).
pub fn run_identification(
    worker: &mut crate::workers::Worker,
    cancel: &crate::workers::Cancel,
    job: IdentifyJob,
) -> Result<Identified, ApiError> {
    let IdentifyJob {
        image,
        options,
        profile,
        catalog,
        limits,
        resolve,
    } = job;
    let params = options.chain_params();
    let profile = profile.as_ref().map(|(n, c)| (n.as_str(), *c));
    let mut photo = pipeline::examine(worker, cancel, &image, limits, &options, profile, resolve)?;
    let start = Instant::now();
    let chain = pipeline::chain_of(&photo, &catalog, &params, options.base.as_deref());
    photo.timings.insert("chain", ms(start));
    let mut answer = match chain {
        Some((observed, result, warnings)) => answer(photo, &observed, result, warnings),
        None => {
            let reason = photo.poses_unavailable.clone().unwrap_or_default();
            let empty = ChainResult::none(Vec::new(), vec![format!("no chain: {reason}")]);
            answer(photo, &[], empty, Vec::new())
        }
    };
    let (urdf, xacro) = (answer.urdf.clone(), answer.xacro.take());
    if !options.urdf.unwrap_or(true) {
        answer.urdf = None;
    }
    if options.xacro.unwrap_or(false) {
        answer.xacro = xacro.clone();
    }
    Ok(Identified {
        answer,
        urdf,
        xacro,
    })
}

/// Everything a worker needs for one identification, fetched on the runtime beforehand.
pub struct IdentifyJob {
    pub image: axum::body::Bytes,
    pub options: crate::pipeline::PhotoOptions,
    pub profile: Option<(String, crate::camera::Camera)>,
    pub catalog: crate::model::Catalog,
    pub limits: crate::intake::Limits,
    pub resolve: Box<pipeline::Resolver>,
}

/// Checks the options and fetches what the job needs before it is queued.
pub async fn prepare_job(
    state: &AppState,
    image: axum::body::Bytes,
    options: crate::pipeline::PhotoOptions,
) -> ApiResult<IdentifyJob> {
    options
        .detector()
        .validate()
        .map_err(|e| ApiError::BadQuery(e.to_string()))?;
    options
        .chain_params()
        .validate()
        .map_err(ApiError::BadQuery)?;
    let profile = requested_profile(state, &options).await?;
    let catalog = db::load_catalog(&state.pool).await?;
    Ok(IdentifyJob {
        image,
        options,
        profile,
        catalog,
        limits: limits(state),
        resolve: Box::new(resolver(state)),
    })
}

/// `POST /v1/identify`: see `identifications::submit` for the records, the asynchronous mode
/// and idempotency.
pub async fn identify(
    State(state): State<AppState>,
    headers: axum::http::HeaderMap,
    request: PhotoRequest,
) -> ApiResult<axum::response::Response> {
    super::identifications::submit(state, &headers, request).await
}
