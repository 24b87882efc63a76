//! Answer: the JSON a client gets, assembled from what the stages found. For detections the
//! tags and link poses; for an identification the chain with joint angles, what could not be
//! placed and why, the residuals and the URDF and Xacro (made whenever a tree was found).

use std::time::Instant;

use serde::Serialize;

use super::camera::CameraUsed;
use super::chain::refine::AngleSource;
use super::chain::search::BaseRule;
use super::chain::{
    ChainResult, ChainStatus, ExpectationCheck, Gap, ObservedModule, OpenEnd, Tree, Unattached,
};
use super::detect::DetectionPass;
use super::fuse::{Fused, PhotoRegistration};
use super::intake::Format;
use super::lookup::{LocatedTag, RejectedTag};
use super::{Photo, Timings, ms};
use crate::catalog::Pose;
use crate::describe::{self, ModuleDescription};

#[derive(Debug, Serialize)]
pub struct ImageInfo {
    pub format: Format,
    /// Upright size.
    pub width: u32,
    pub height: u32,
    /// The EXIF orientation applied (1 = as stored).
    pub orientation: u16,
}

#[derive(Debug, Serialize)]
pub struct LinkAnswer {
    pub serial: String,
    #[serde(rename = "type")]
    pub type_code: String,
    pub link: String,
    /// The link's pose in the camera frame (x right, y down, z forward).
    pub pose: Pose,
    pub rms_px: f64,
    pub tags: Vec<u32>,
    pub ambiguous: bool,
    pub alternative_rms_px: Option<f64>,
}

#[derive(Debug, Serialize)]
pub struct DetectionAnswer {
    pub image: ImageInfo,
    pub camera: Option<CameraUsed>,
    /// Why there are no link poses, when there are none.
    pub poses_unavailable: Option<String>,
    pub tags: Vec<LocatedTag>,
    pub rejected: Vec<RejectedTag>,
    pub links: Vec<LinkAnswer>,
    pub warnings: Vec<String>,
    /// How the detector read the image: its decimation and region in each pass.
    pub detection_passes: Vec<DetectionPass>,
    pub timings_ms: Timings,
}

impl ImageInfo {
    pub fn of(photo: &Photo) -> Self {
        ImageInfo {
            format: photo.intake.format,
            width: photo.intake.gray.width(),
            height: photo.intake.gray.height(),
            orientation: photo.intake.orientation.exif,
        }
    }
}

/// The tags left after those the pose stage rejected.
pub fn kept_tags(photo: &Photo) -> Vec<LocatedTag> {
    let disagreeing: Vec<u32> = photo.rejected.iter().map(|r| r.id).collect();
    photo
        .located
        .iter()
        .filter(|t| !disagreeing.contains(&t.detection.id))
        .cloned()
        .collect()
}

/// The answer of `/v1/detections`: the examined photo as it is.
pub fn detections(photo: Photo) -> DetectionAnswer {
    let links = photo
        .estimates
        .iter()
        .map(|e| LinkAnswer {
            serial: e.serial.clone(),
            type_code: e.type_code.clone(),
            link: e.link.clone(),
            pose: Pose::from_isometry(&e.pose.pose),
            rms_px: e.pose.rms,
            tags: e
                .used
                .iter()
                .map(|i| photo.located[*i].detection.id)
                .collect(),
            ambiguous: e.pose.ambiguous,
            alternative_rms_px: e.pose.alternative_rms,
        })
        .collect();
    DetectionAnswer {
        image: ImageInfo::of(&photo),
        tags: kept_tags(&photo),
        camera: photo.camera,
        poses_unavailable: photo.poses_unavailable,
        rejected: photo.rejected,
        links,
        warnings: photo.warnings,
        detection_passes: photo.detection_passes,
        timings_ms: photo.timings,
    }
}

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
    /// Serials of the modules whose mount or install direction the two readings disagree on.
    pub differs_in: Vec<String>,
}

#[derive(Debug, Serialize)]
pub struct TagResidual {
    pub id: u32,
    pub serial: String,
    /// The photo it was seen in (index into `photos`).
    pub photo: usize,
    pub rms_px: f64,
}

/// One photo of the identification: what was found in it and how it took part.
#[derive(Debug, Serialize)]
pub struct PhotoAnswer {
    #[serde(flatten)]
    pub registration: PhotoRegistration,
    /// Where the camera stood, in the robot's base frame (x forward, z up from the base
    /// flange), when the photo was used and a robot found.
    pub camera_in_base: Option<Pose>,
    /// RMS of the robot's tag corners in this photo after refinement, pixels.
    pub rms_px: Option<f64>,
    pub image: ImageInfo,
    pub camera: Option<CameraUsed>,
    pub tags: Vec<LocatedTag>,
    pub rejected: Vec<RejectedTag>,
    /// How the detector read the photo: its decimation and region in each pass.
    pub detection_passes: Vec<DetectionPass>,
    pub timings_ms: Timings,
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
    /// The robot's base frame in the camera frame of the reference photo.
    pub base_pose: Option<Pose>,
    /// The photo whose camera frame `base_pose` and the modules' `camera_pose` are in: the one
    /// that shows the most links.
    pub reference_photo: Option<usize>,
    pub joint_states: serde_json::Map<String, serde_json::Value>,
    pub alternative: Option<AlternativeAnswer>,
    /// Every reading within the margin, best first (`alternative` is the first).
    pub alternatives: Vec<AlternativeAnswer>,
    pub unattached: Vec<Unattached>,
    pub gaps: Vec<Gap>,
    /// Free ports at the ends of the tree; without a met `expect`, each makes it partial.
    pub open_ends: Vec<OpenEnd>,
    /// `expect` or `expect_modules` held against the tree; `null` when not given.
    pub expectation: Option<ExpectationCheck>,
    /// The first photo's rejected tags (every photo's: `photos`).
    pub rejected: Vec<RejectedTag>,
    pub residuals: Option<Residuals>,
    /// The first photo's image, camera and tags (every photo's: `photos`).
    pub image: ImageInfo,
    pub camera: Option<CameraUsed>,
    pub tags: Vec<LocatedTag>,
    /// Every photo, in the order given.
    pub photos: Vec<PhotoAnswer>,
    /// Where to take the next photo from, one per item left open; empty when complete.
    pub next_photo: Vec<super::guide::Suggestion>,
    pub warnings: Vec<String>,
    pub timings_ms: Timings,
    pub urdf: Option<String>,
    pub xacro: Option<String>,
}

fn alternative(best: &Tree, other: &Tree) -> AlternativeAnswer {
    AlternativeAnswer {
        chain: other.chain(),
        serials: other.serials(),
        cost: other.cost,
        best_cost: best.cost,
        differs_in: super::chain::differing_modules(best, other)
            .into_iter()
            .map(|i| best.robot.modules[i].serial.clone().unwrap_or_default())
            .collect(),
    }
}

/// Builds the answer from the examined photos, their fusion and the chain stage, with the URDF
/// and Xacro whenever a tree was found (the caller drops what the request did not ask for).
pub fn identification(
    photos: &[Photo],
    fused: &Fused,
    result: &ChainResult,
    mut warnings: Vec<String>,
    mut timings: Timings,
) -> IdentifyAnswer {
    let observed: &[ObservedModule] = &fused.modules;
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
                .map(|t| TagResidual {
                    id: t.id,
                    serial: serial_of(t.module),
                    photo: fused.photo_of_view[t.view],
                    rms_px: t.rms,
                })
                .collect(),
        });
        base_pose = Some(Pose::from_isometry(&refined.base_pose));
        urdf = Some(describe::to_urdf(robot, "robot", &bus_ids));
        xacro = Some(describe::to_xacro(robot, "robot", &bus_ids));
    }
    warnings.extend(result.warnings.iter().cloned());
    timings.insert("describe", ms(start));
    let tree = result.tree.as_ref();
    let photo = &photos[0];
    let photo_answers = photos
        .iter()
        .zip(&fused.photos)
        .map(|(p, registration)| {
            let view = registration.view;
            let refined = result.refined.as_ref();
            PhotoAnswer {
                camera_in_base: view
                    .zip(refined)
                    .map(|(v, r)| Pose::from_isometry(&(r.view_poses[v] * r.base_pose).inverse())),
                rms_px: view.zip(refined).and_then(|(v, r)| r.view_rms[v]),
                registration: registration.clone(),
                image: ImageInfo::of(p),
                camera: p.camera.clone(),
                tags: kept_tags(p),
                rejected: p.rejected.clone(),
                detection_passes: p.detection_passes.clone(),
                timings_ms: p.timings.clone(),
            }
        })
        .collect();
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
        reference_photo: fused.photo_of_view.first().copied(),
        joint_states,
        alternative: match (tree, result.alternatives.first()) {
            (Some(best), Some(other)) => Some(alternative(best, other)),
            _ => None,
        },
        alternatives: tree.map_or_else(Vec::new, |best| {
            result
                .alternatives
                .iter()
                .map(|other| alternative(best, other))
                .collect()
        }),
        unattached: result.unattached.clone(),
        gaps: result.gaps.clone(),
        open_ends: result.open_ends.clone(),
        expectation: result.expectation.clone(),
        tags: kept_tags(photo),
        rejected: photo.rejected.clone(),
        residuals,
        image: ImageInfo::of(photo),
        camera: photo.camera.clone(),
        photos: photo_answers,
        next_photo: Vec::new(),
        warnings: photos
            .iter()
            .enumerate()
            .flat_map(|(k, p)| {
                p.warnings
                    .iter()
                    .map(move |w| super::in_photo(photos.len(), k, w.clone()))
            })
            .chain(warnings)
            .collect(),
        timings_ms: timings,
        urdf,
        xacro,
    }
}
