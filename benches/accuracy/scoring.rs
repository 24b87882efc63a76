//! Scoring: each photo through the service's pipeline entry, its answer held against the
//! truth, and the summaries per level.

use std::collections::{BTreeMap, HashMap};
use std::time::Instant;

use chainsight::describe;
use chainsight::model::Catalog;
use chainsight::pipeline::chain::ChainStatus;
use chainsight::pipeline::detect::Detectors;
use chainsight::pipeline::intake::Limits;
use chainsight::pipeline::{self, Cancel, Context, PhotoOptions, View};
use serde::Serialize;

use crate::scenes::{Axis, SceneSpec, photograph};
use crate::{Args, Capture, ExpectArg};

#[derive(Debug, Clone, Serialize)]
pub struct SceneResult {
    pub index: usize,
    pub axis: Axis,
    pub level: usize,
    pub value: f64,
    pub seed: u64,
    pub truth: String,
    pub chain: Option<String>,
    pub status: Option<ChainStatus>,
    /// Status `complete` and the chain exactly the truth.
    pub exact: bool,
    /// Status `complete` with a chain that is not the truth.
    pub wrong_complete: bool,
    /// Every module of the robot had a tag detected: a wrong `complete` then is a failure the
    /// evidence could have prevented (otherwise a module hidden at the end of the chain is
    /// simply not there for the service).
    pub all_modules_seen: bool,
    /// Connections placed (parent and connection angle) that match the truth, of those placed.
    pub connections_right: usize,
    pub connections_placed: usize,
    /// Joint-angle errors of determined joints in exact chains, degrees.
    pub joint_errors_deg: Vec<f64>,
    /// The standard deviation each of those joints was reported with, degrees.
    pub joint_sigmas_deg: Vec<f64>,
    /// Photos identified together for the final answer.
    pub photos_used: usize,
    pub visible_tags: usize,
    pub detected_tags: usize,
    /// Modules the answer left out, with the reason it gave.
    pub unattached: Vec<chainsight::pipeline::chain::Unattached>,
    /// RMS of every corner under the refined chain, and the worst module's, pixels.
    pub fit_rms_px: Option<f64>,
    pub worst_module_rms_px: Option<f64>,
    pub timings_ms: BTreeMap<String, f64>,
    pub error: Option<String>,
}

impl SceneResult {
    pub fn empty(spec: &SceneSpec) -> Self {
        SceneResult {
            index: spec.index,
            axis: spec.axis,
            level: spec.level,
            value: spec.axis.values()[spec.level],
            seed: spec.seed,
            truth: String::new(),
            chain: None,
            status: None,
            exact: false,
            wrong_complete: false,
            all_modules_seen: false,
            connections_right: 0,
            connections_placed: 0,
            joint_errors_deg: Vec::new(),
            joint_sigmas_deg: Vec::new(),
            photos_used: 0,
            visible_tags: 0,
            detected_tags: 0,
            unattached: Vec::new(),
            fit_rms_px: None,
            worst_module_rms_px: None,
            timings_ms: BTreeMap::new(),
            error: None,
        }
    }
}

/// Renders one scene, identifies it and scores the answer.
pub fn run_scene(
    spec: SceneSpec,
    args: &Args,
    catalog: &Catalog,
    detectors: &mut Detectors,
) -> Result<SceneResult, String> {
    let seeded = match args.capture {
        Capture::Guided => 1,
        Capture::All | Capture::Incremental => args.views,
    };
    let mut photographed = photograph(spec, args, catalog, seeded)?;
    let (camera, mut render_ms) = (photographed.camera, photographed.render_ms);
    let truth = photographed.shots[0].truth.clone();
    let truth = &truth;
    let base = truth.serials[0].clone().unwrap_or_default();

    let options = PhotoOptions {
        fx: Some(camera.fx),
        fy: Some(camera.fy),
        cx: Some(camera.cx),
        cy: Some(camera.cy),
        base: Some(base.clone()),
        expect: (args.expect == ExpectArg::Serials).then(|| {
            let serials: Vec<String> = truth.serials.iter().flatten().cloned().collect();
            serials.join(",")
        }),
        ..PhotoOptions::default()
    };
    let limits = Limits {
        max_bytes: usize::MAX,
        max_pixels: u64::MAX,
    };
    let cancel = Cancel::default();
    let inventory = photographed.built.inventory.clone();
    let mut context = Context {
        catalog,
        inventory: &inventory,
        limits,
        detectors,
        cancel: &cancel,
    };
    // `all`: every photo at once. `incremental` and `guided`: one photo more at a time until
    // the answer is complete or `--views` are taken; the next photo is the next seeded one,
    // or taken where the last answer's first `next_photo` says (walking on round the robot
    // when it says nothing).
    let start = Instant::now();
    let mut used = match args.capture {
        Capture::All => photographed.shots.len(),
        Capture::Incremental | Capture::Guided => 1,
    };
    let identification = loop {
        let views: Vec<View> = photographed.shots[..used]
            .iter()
            .map(|shot| View::new(&shot.jpeg, &options, None))
            .collect();
        let identification =
            pipeline::identify(&views, &options, &mut context).map_err(|e| e.to_string())?;
        let complete = identification
            .chain
            .as_ref()
            .is_some_and(|c| c.status == ChainStatus::Complete);
        if complete || used >= args.views {
            break identification;
        }
        if args.capture == Capture::Guided {
            // The person follows the words: walk round the robot, raise the camera and come
            // nearer by what the suggestion says, from where the photo it names was taken (the
            // last one placed; its base frame is the answer's, which need not be the truth's:
            // another base module, or one read upside down). An answer with nothing to suggest
            // (mostly no module found, so no frame to give a direction in) leaves the person to
            // walk on round the robot, as the seeded photos are spread: the next of `--views`
            // even steps from the first photo.
            let next = identification.answer.next_photo.first();
            // From where the photo the walk is measured from was taken: the last one placed.
            let from = next.and_then(|n| n.from_photo).unwrap_or(used - 1);
            let (first, last) = (&photographed.shots[0], &photographed.shots[from]);
            if args.only.is_some() {
                eprintln!(
                    "after {used} photos: {} {}; next: {}",
                    identification.answer.status.as_str(),
                    identification.answer.chain.as_deref().unwrap_or("–"),
                    next.map_or("nothing suggested", |n| n.say.as_str())
                );
            }
            let (azimuth, elevation, distance) =
                match next.and_then(|n| n.walk_deg.zip(n.raise_deg)) {
                    Some((walk, raise)) => (
                        last.azimuth + walk.to_radians(),
                        last.elevation + raise.to_radians(),
                        last.distance * next.and_then(|n| n.distance_ratio).unwrap_or(1.0),
                    ),
                    None => (
                        first.azimuth + std::f64::consts::TAU * used as f64 / args.views as f64,
                        first.elevation,
                        first.distance,
                    ),
                };
            let rendering = Instant::now();
            let at = (azimuth, elevation, distance);
            let shot = crate::scenes::shoot_at(spec, args, &photographed, at, used)?;
            render_ms += rendering.elapsed().as_secs_f64() * 1000.0;
            photographed.shots.push(shot);
        }
        used += 1;
    };
    let built = &photographed.built;
    let photo = &identification.photos[0];
    if args.only.is_some() {
        let answer = args.out.join(format!("scene-{}-answer.json", spec.index));
        std::fs::write(
            &answer,
            serde_json::to_vec_pretty(&identification.answer).unwrap_or_default(),
        )
        .map_err(|e| e.to_string())?;
        eprintln!("answer: {}", answer.display());
        for r in &identification.registrations {
            eprintln!("photo {}: {:?} {:?}", r.photo, r.registration, r.reason);
        }
        for e in identification.photos.iter().flat_map(|p| &p.estimates) {
            eprintln!(
                "{} {}: {} tags, rms {:.2} px, ambiguous {} (other {:?})",
                e.serial,
                e.link,
                e.used.len(),
                e.pose.rms,
                e.pose.ambiguous,
                e.pose.alternative_rms
            );
        }
    }
    let mut timings: BTreeMap<String, f64> = identification
        .answer
        .timings_ms
        .iter()
        .map(|(k, v)| (k.to_string(), *v))
        .collect();
    timings.insert(
        "total".into(),
        start.elapsed().as_secs_f64() * 1000.0 - (render_ms - photographed.render_ms),
    );
    timings.insert("render".into(), render_ms);

    // The truth by serial: parent serial, connection angle, joint angle.
    let truth_description = describe::describe(&built.robot, "truth", &built.angles, &[]);
    let mut truth_by_serial = HashMap::new();
    for m in &truth_description.modules {
        let parent = m
            .parent
            .and_then(|p| truth_description.modules[p].serial.clone());
        truth_by_serial.insert(
            m.serial.clone().unwrap_or_default(),
            (parent, m.connection_angle, built.angles[m.index]),
        );
    }

    let mut result = SceneResult {
        truth: truth.chain.clone(),
        all_modules_seen: {
            let seen: std::collections::HashSet<&str> = identification
                .photos
                .iter()
                .flat_map(|p| &p.located)
                .map(|t| t.serial.as_str())
                .collect();
            built
                .robot
                .modules
                .iter()
                .all(|m| m.serial.as_deref().is_some_and(|s| seen.contains(s)))
        },
        photos_used: used,
        visible_tags: photographed.shots[..used]
            .iter()
            .flat_map(|shot| &shot.truth.tags)
            .filter(|t| t.visible && !t.distractor)
            .count(),
        detected_tags: identification.photos.iter().map(|p| p.located.len()).sum(),
        timings_ms: timings,
        ..SceneResult::empty(&spec)
    };
    let Some(chain) = &identification.chain else {
        result.error = photo.poses_unavailable.clone();
        return Ok(result);
    };
    result.status = Some(chain.status);
    result.unattached = chain.unattached.clone();
    let (Some(tree), Some(refined)) = (&chain.tree, &chain.refined) else {
        return Ok(result);
    };
    result.fit_rms_px = Some(refined.rms);
    let mut per_module: HashMap<usize, (f64, usize)> = HashMap::new();
    for fit in &refined.tag_rms {
        let entry = per_module.entry(fit.module).or_default();
        entry.0 += fit.rms * fit.rms;
        entry.1 += 1;
    }
    result.worst_module_rms_px = per_module
        .values()
        .map(|(sum, n)| (sum / *n as f64).sqrt())
        .max_by(f64::total_cmp);
    let found = tree.chain();
    let complete = chain.status == ChainStatus::Complete;
    result.exact = complete && found == truth.chain;
    result.wrong_complete = complete && found != truth.chain;
    result.chain = Some(found);
    let angles: Vec<f64> = refined
        .joints
        .iter()
        .map(|j| j.as_ref().map_or(0.0, |j| j.angle))
        .collect();
    let description = describe::describe(&tree.robot, "found", &angles, &[]);
    for m in &description.modules {
        let Some(parent) = m.parent else { continue };
        let serial = m.serial.clone().unwrap_or_default();
        let parent_serial = description.modules[parent].serial.clone();
        result.connections_placed += 1;
        if let Some((truth_parent, truth_angle, _)) = truth_by_serial.get(&serial)
            && *truth_parent == parent_serial
            && *truth_angle == m.connection_angle
        {
            result.connections_right += 1;
        }
    }
    if result.exact {
        for (i, joint) in refined.joints.iter().enumerate() {
            let Some(joint) = joint.as_ref().filter(|j| j.determined) else {
                continue;
            };
            let serial = tree.robot.modules[i].serial.clone().unwrap_or_default();
            if let Some((_, _, angle)) = truth_by_serial.get(&serial) {
                if args.only.is_some() {
                    eprintln!(
                        "{serial}: found {:.2}° σ {:?} from {:?}, truth {:.2}°",
                        joint.angle.to_degrees(),
                        joint.sigma.map(f64::to_degrees),
                        joint.source,
                        angle.to_degrees()
                    );
                }
                result
                    .joint_errors_deg
                    .push((joint.angle - angle).abs().to_degrees());
                result
                    .joint_sigmas_deg
                    .push(joint.sigma.unwrap_or(f64::NAN).to_degrees());
            }
        }
    }
    Ok(result)
}

pub fn quantile(sorted: &[f64], q: f64) -> Option<f64> {
    if sorted.is_empty() {
        return None;
    }
    let rank = q * (sorted.len() - 1) as f64;
    let (lo, hi) = (rank.floor() as usize, rank.ceil() as usize);
    Some(sorted[lo] + (sorted[hi] - sorted[lo]) * (rank - lo as f64))
}

#[derive(Debug, Clone, Serialize)]
pub struct LevelSummary {
    /// `None` for the summary over every scene.
    pub axis: Option<Axis>,
    pub level: Option<usize>,
    pub value: Option<f64>,
    pub unit: &'static str,
    pub scenes: usize,
    pub exact_chain_rate: f64,
    /// The exact-chain rate of the scenes where every module had a tag detected: the chain
    /// search's share, apart from what detection missed.
    pub exact_rate_all_seen: Option<f64>,
    pub scenes_all_seen: usize,
    pub wrong_complete: usize,
    /// Of those, every module had a tag detected.
    pub wrong_complete_all_seen: usize,
    pub connection_angle_accuracy: Option<f64>,
    pub joint_error_median_deg: Option<f64>,
    pub joint_error_p95_deg: Option<f64>,
    pub joints_measured: usize,
    pub tag_recall: f64,
    /// Photos identified together for the final answers, on average; and, of the answers
    /// that ended `complete`, how many photos that took on average.
    pub photos_used_mean: f64,
    pub photos_to_complete_mean: Option<f64>,
    /// Median stage times, milliseconds.
    pub stage_ms: BTreeMap<String, f64>,
}

pub fn summarise(
    axis: Option<Axis>,
    level: Option<usize>,
    results: &[&SceneResult],
) -> LevelSummary {
    let n = results.len().max(1) as f64;
    let mut errors: Vec<f64> = results
        .iter()
        .flat_map(|r| r.joint_errors_deg.iter().copied())
        .collect();
    errors.sort_by(f64::total_cmp);
    let placed: usize = results.iter().map(|r| r.connections_placed).sum();
    let right: usize = results.iter().map(|r| r.connections_right).sum();
    let visible: usize = results.iter().map(|r| r.visible_tags).sum();
    let detected: usize = results.iter().map(|r| r.detected_tags).sum();
    let photos_used_mean = results.iter().map(|r| r.photos_used as f64).sum::<f64>() / n;
    let completed: Vec<f64> = results
        .iter()
        .filter(|r| r.status == Some(ChainStatus::Complete))
        .map(|r| r.photos_used as f64)
        .collect();
    let photos_to_complete_mean =
        (!completed.is_empty()).then(|| completed.iter().sum::<f64>() / completed.len() as f64);
    let mut stages: BTreeMap<String, Vec<f64>> = BTreeMap::new();
    for r in results {
        for (k, v) in &r.timings_ms {
            stages.entry(k.clone()).or_default().push(*v);
        }
    }
    let stage_ms = stages
        .into_iter()
        .filter_map(|(k, mut v)| {
            v.sort_by(f64::total_cmp);
            quantile(&v, 0.5).map(|m| (k, m))
        })
        .collect();
    LevelSummary {
        axis,
        level,
        value: axis.zip(level).map(|(a, l)| a.values()[l]),
        unit: axis.map_or("", Axis::unit),
        scenes: results.len(),
        exact_chain_rate: results.iter().filter(|r| r.exact).count() as f64 / n,
        exact_rate_all_seen: {
            let seen: Vec<_> = results.iter().filter(|r| r.all_modules_seen).collect();
            (!seen.is_empty())
                .then(|| seen.iter().filter(|r| r.exact).count() as f64 / seen.len() as f64)
        },
        scenes_all_seen: results.iter().filter(|r| r.all_modules_seen).count(),
        wrong_complete: results.iter().filter(|r| r.wrong_complete).count(),
        wrong_complete_all_seen: results
            .iter()
            .filter(|r| r.wrong_complete && r.all_modules_seen)
            .count(),
        connection_angle_accuracy: (placed > 0).then(|| right as f64 / placed as f64),
        joint_error_median_deg: quantile(&errors, 0.5),
        joint_error_p95_deg: quantile(&errors, 0.95),
        joints_measured: errors.len(),
        tag_recall: if visible > 0 {
            (detected as f64 / visible as f64).min(1.0)
        } else {
            0.0
        },
        photos_used_mean,
        photos_to_complete_mean,
        stage_ms,
    }
}
