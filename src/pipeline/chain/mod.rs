//! Chain: which detected module bolts to which, from the modules' observed poses alone.
//!
//! The paper's parent search (Sec. II, Eq. 2–4) in a data-driven form: for every pair of
//! nearby modules, every pair of flanges of one size class, every connection angle the size
//! class allows, and the joint angles that the image leaves free, the mismatch between the two
//! flange frames is scored with the weighted metric of Eq. 3 (`matings`). The whole forest is
//! then chosen at once (`search`), oriented from a base chosen by a documented rule, turned into
//! a [`Robot`], and refined over every tag corner (`refine`).
//!
//! Nothing here knows a module type by name: flanges, joints, sizes and reach all come from the
//! catalog, so a type added to the database is identified like the default ones.

pub mod matings;
pub mod refine;
pub mod search;

use std::collections::BTreeMap;

use nalgebra::Isometry3;
use serde::{Deserialize, Serialize};

use crate::catalog::ModuleTypeSpec;
use crate::pipeline::pose::TagObservation;

/// Tolerances and limits of the chain search. Not properties of the modules (those are in
/// the catalog) but of how well poses are measured; each can be set per request.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ChainParams {
    /// Rotation error of a flange-to-flange match that counts as one unit of cost, radians.
    pub rotation_tolerance: f64,
    /// Position error that counts as one unit of cost, metres per metre of distance from the
    /// camera (depth is what single-view poses get least right).
    pub translation_tolerance: f64,
    /// The position tolerance never drops below this, metres.
    pub min_translation_tolerance: f64,
    /// The detector's corner error, pixels (one standard deviation). With it each link's pose
    /// covariance says how far its corners fix it; where that is looser than the tolerances
    /// above (a small tag far away, one seen edge-on), Eq. 3 takes the looser. Where a
    /// link's corners scatter more about its pose than this (a tag partly hidden or smeared),
    /// their scatter is taken instead, up to `max_fit_rms`.
    pub corner_sigma: f64,
    /// Matches costing more than this (Eq. 3, in tolerance units squared) are not connections.
    pub max_edge_cost: f64,
    /// A second tree whose total cost is within this of the best one makes the answer
    /// ambiguous.
    pub ambiguity_margin: f64,
    /// ε₁ of Eq. 1: slack on the distance between two modules that can be connected, metres
    /// (on top of the position error a connection within `max_edge_cost` may have).
    pub neighbour_slack: f64,
    /// A joint angle whose standard deviation after refinement is above this is reported as
    /// not determined by the image, radians. By default 2°/3: a determined joint is one an MES
    /// may act on, known to 2° at three standard deviations.
    pub max_joint_sigma: f64,
    /// Nodes the tree search may visit before it settles for the best trees found so far.
    pub search_budget: usize,
    /// Forests the search keeps, best first: the best and the runner-ups the ambiguity check
    /// looks through for a different tree (several runner-ups are the same tree read with
    /// another edge left out, so one is not enough).
    pub forests_kept: usize,
    /// A tag whose corners are further than this from where the refined chain puts them gets a
    /// warning, pixels (a good fit is well under one; this flags a misplaced or moved tag).
    pub tag_warning_rms: f64,
    /// A refined chain whose corners are further than this from the detected ones overall
    /// (RMS, pixels) is never `complete`: detected corners sit within a pixel or so, so a fit
    /// this bad means a connection, an install direction or a pose was misread. It also caps
    /// the corner scatter a link's pose spread is judged by (`corner_sigma` is the floor).
    pub max_fit_rms: f64,
    /// Two photos' views of one link agree (the robot has not moved between them) when their
    /// rotations differ by at most this, radians.
    pub registration_rotation_tolerance: f64,
    /// ... and their positions by at most this many metres per metre of depth.
    pub registration_translation_tolerance: f64,
    /// The position tolerance of registration never drops below this, metres.
    pub registration_min_translation: f64,
}

impl Default for ChainParams {
    fn default() -> Self {
        ChainParams {
            rotation_tolerance: 4f64.to_radians(),
            translation_tolerance: 0.008,
            min_translation_tolerance: 0.006,
            corner_sigma: 0.5,
            max_edge_cost: 12.0,
            ambiguity_margin: 3.0,
            neighbour_slack: 0.05,
            max_joint_sigma: (2.0f64 / 3.0).to_radians(),
            search_budget: 200_000,
            forests_kept: 6,
            tag_warning_rms: 4.0,
            max_fit_rms: 3.0,
            registration_rotation_tolerance: 10f64.to_radians(),
            registration_translation_tolerance: 0.05,
            registration_min_translation: 0.02,
        }
    }
}

impl ChainParams {
    pub fn validate(&self) -> Result<(), String> {
        let positive = [
            ("rotation_tolerance", self.rotation_tolerance),
            ("translation_tolerance", self.translation_tolerance),
            ("min_translation_tolerance", self.min_translation_tolerance),
            ("corner_sigma", self.corner_sigma),
            ("max_edge_cost", self.max_edge_cost),
            ("max_joint_sigma", self.max_joint_sigma),
            ("tag_warning_rms", self.tag_warning_rms),
            ("max_fit_rms", self.max_fit_rms),
            (
                "registration_rotation_tolerance",
                self.registration_rotation_tolerance,
            ),
            (
                "registration_translation_tolerance",
                self.registration_translation_tolerance,
            ),
            (
                "registration_min_translation",
                self.registration_min_translation,
            ),
        ];
        for (name, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return Err(format!("{name} must be a positive number, got {value}"));
            }
        }
        for (name, value) in [
            ("ambiguity_margin", self.ambiguity_margin),
            ("neighbour_slack", self.neighbour_slack),
        ] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(format!("{name} must be zero or more, got {value}"));
            }
        }
        if !(1..=100).contains(&self.forests_kept) {
            return Err(format!(
                "forests_kept must be 1 to 100, got {}",
                self.forests_kept
            ));
        }
        if !(1..=10_000_000).contains(&self.search_budget) {
            return Err(format!(
                "search_budget must be 1 to 10000000, got {}",
                self.search_budget
            ));
        }
        Ok(())
    }
}

/// One link of a module as the photos show it.
#[derive(Debug, Clone)]
pub struct ObservedLink {
    /// T_reference_link: in the reference photo's camera frame.
    pub pose: Isometry3<f64>,
    /// The tag's mirror pose, when one small tag cannot tell the two apart; connections
    /// are tried with both.
    pub alternative: Option<Isometry3<f64>>,
    /// Distance along the line of sight from the nearest camera that saw it, metres: single-view
    /// poses are least sure in depth, so the position tolerance grows with it.
    pub depth: f64,
    /// The tags that gave the pose.
    pub tags: Vec<LinkTag>,
    /// With several photos, where each photo that shows the link alone puts it (in the
    /// reference frame, through that photo's camera); empty with one photo.
    pub seen: Vec<SeenIn>,
}

/// A link as one photo of several shows it.
#[derive(Debug, Clone)]
pub struct SeenIn {
    pub view: usize,
    /// T_reference_link through that photo's camera, and its mirror pose when one small tag
    /// cannot tell.
    pub pose: Isometry3<f64>,
    pub alternative: Option<Isometry3<f64>>,
}

/// One tag seen on a link in one photo.
#[derive(Debug, Clone)]
pub struct LinkTag {
    pub id: u32,
    /// Index into the chain's [`ViewCamera`]s: the photo whose pixels `observation` is in.
    pub view: usize,
    pub observation: TagObservation,
}

/// A photo's camera as the chain sees it: its intrinsics, and where it stands relative to the
/// reference photo's camera (T_view_reference; the identity for the reference itself).
#[derive(Debug, Clone)]
pub struct ViewCamera {
    pub camera: Camera,
    pub from_reference: Isometry3<f64>,
}

impl ViewCamera {
    /// The reference photo's own camera.
    pub fn reference(camera: Camera) -> Self {
        ViewCamera {
            camera,
            from_reference: Isometry3::identity(),
        }
    }
}

/// A detected module: its type and the links whose poses the image gives.
#[derive(Debug, Clone)]
pub struct ObservedModule {
    pub serial: String,
    pub spec: ModuleTypeSpec,
    pub bus_id: Option<i64>,
    /// Link name → observation; at least one.
    pub links: BTreeMap<String, ObservedLink>,
}

impl ObservedModule {
    /// Any observed link's origin, in the reference frame. A joint module's link frames share
    /// their origin (on the axis), so which link does not matter.
    pub fn origin(&self) -> nalgebra::Vector3<f64> {
        self.links
            .values()
            .next()
            .map(|l| l.pose.translation.vector)
            .unwrap_or_default()
    }

    /// The nearest camera's distance to any of its links, metres.
    pub fn depth(&self) -> f64 {
        self.links
            .values()
            .map(|l| l.depth)
            .fold(f64::INFINITY, f64::min)
    }
}

use std::collections::HashMap;

use crate::camera::Camera;
use crate::model::notation::{Assembly, AssemblyModule, Mount};
use crate::model::{Catalog, Robot};
use matings::Mating;
use refine::{AngleSource, Refined};
use search::{BaseRule, Forest};

/// What the image says about the robot, overall.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ChainStatus {
    /// Every detected module placed in one tree, every connection within tolerance, no other
    /// tree close.
    Complete,
    /// Something detected is not attached to the chain (a module may be hidden).
    Partial,
    /// Another tree explains the image almost as well; both are returned.
    Ambiguous,
}

impl ChainStatus {
    /// The name it is serialised and stored under.
    pub fn as_str(self) -> &'static str {
        match self {
            ChainStatus::Complete => "complete",
            ChainStatus::Partial => "partial",
            ChainStatus::Ambiguous => "ambiguous",
        }
    }
}

/// The main tree as a robot, with which observation each of its modules is.
#[derive(Debug, Clone)]
pub struct Tree {
    pub robot: Robot,
    /// Per robot module: index into the observed modules.
    pub observed: Vec<usize>,
    /// Per robot module: the connection to its parent (index into the candidates).
    pub parent_edge: Vec<Option<usize>>,
    pub base_rule: BaseRule,
    pub cost: f64,
}

impl Tree {
    pub fn serials(&self) -> Vec<String> {
        self.robot
            .modules
            .iter()
            .map(|m| m.serial.clone().unwrap_or_default())
            .collect()
    }

    /// The chain in the paper's notation, without serials.
    pub fn chain(&self) -> String {
        let mut plain = self.robot.clone();
        for m in &mut plain.modules {
            m.serial = None;
        }
        plain.chain()
    }
}

#[derive(Debug, Clone, Serialize)]
pub struct Unattached {
    pub serial: String,
    #[serde(rename = "type")]
    pub type_code: String,
    pub reason: String,
    /// The photo (its index as given) that alone showed it, where only photos left out did.
    #[serde(skip)]
    pub left_out_photo: Option<usize>,
}

/// Two pieces whose nearest ends are far enough apart for a module to fit between.
#[derive(Debug, Clone, Serialize)]
pub struct Gap {
    pub between: [String; 2],
    /// Free space between the two modules' flange reach, metres.
    pub distance: f64,
    pub reason: String,
}

/// What the client says the robot is made of, so the answer knows where it ends.
#[derive(Debug, Clone, PartialEq)]
pub enum Expectation {
    /// Exactly these serials.
    Serials(Vec<String>),
    /// This many modules.
    Modules(usize),
}

/// The expectation held against the tree found.
#[derive(Debug, Clone, Serialize)]
pub struct ExpectationCheck {
    /// Modules expected.
    pub modules: usize,
    /// Modules placed in the tree.
    pub placed: usize,
    /// Expected serials not placed (with `expect` serials).
    pub missing: Vec<String>,
    /// Placed serials not expected (with `expect` serials).
    pub extra: Vec<String>,
    pub met: bool,
}

/// A free port at the end of the tree: a module the photo does not show could be bolted to it.
#[derive(Debug, Clone, Serialize)]
pub struct OpenEnd {
    pub serial: String,
    #[serde(rename = "type")]
    pub type_code: String,
    pub port: String,
    pub reason: String,
}

impl OpenEnd {
    /// `port` of `module` open, with the reason `say(serial, port)`.
    fn at(
        module: &crate::model::robot::RobotModule,
        port: String,
        say: impl FnOnce(&str, &str) -> String,
    ) -> Self {
        let serial = module.serial.clone().unwrap_or_default();
        OpenEnd {
            reason: say(&serial, &port),
            type_code: module.code().to_string(),
            serial,
            port,
        }
    }
}

#[derive(Debug, Clone)]
pub struct ChainResult {
    pub status: ChainStatus,
    pub tree: Option<Tree>,
    pub refined: Option<Refined>,
    /// Every other reading within the ambiguity margin, best first (a different chain of the
    /// runner-up forests, or a lone module's other install direction).
    pub alternatives: Vec<Tree>,
    pub unattached: Vec<Unattached>,
    pub gaps: Vec<Gap>,
    /// Free ports of the tree: without an expectation that is met, each makes it partial.
    pub open_ends: Vec<OpenEnd>,
    pub expectation: Option<ExpectationCheck>,
    pub candidates: Vec<Mating>,
    pub warnings: Vec<String>,
}

impl ChainResult {
    /// No tree at all: nothing could be placed.
    pub fn none(candidates: Vec<Mating>, warnings: Vec<String>) -> Self {
        ChainResult {
            status: ChainStatus::Partial,
            tree: None,
            refined: None,
            alternatives: Vec::new(),
            unattached: Vec::new(),
            gaps: Vec::new(),
            open_ends: Vec::new(),
            expectation: None,
            candidates,
            warnings,
        }
    }
}

fn build_tree(
    observed: &[ObservedModule],
    matings: &[Mating],
    forest: &Forest,
    component: &[usize],
    base: Option<&str>,
    catalog: &Catalog,
) -> Option<Tree> {
    let (oriented, base_rule) =
        search::choose_root(observed, matings, &forest.edges, component, base)?;
    let mut position = vec![usize::MAX; observed.len()];
    for (k, m) in oriented.order.iter().enumerate() {
        position[*m] = k;
    }
    let modules = oriented
        .order
        .iter()
        .map(|m| {
            let mount = oriented.parent_edge[*m].map(|e| {
                let mating = &matings[e];
                let parent = mating.other(*m);
                let flange = mating.flange_of(parent).expect("touches the parent");
                Mount {
                    parent: position[parent],
                    port: Some(search::port_name(
                        &observed[parent],
                        flange,
                        oriented.inverted[parent],
                    )),
                    angle: mating.angle,
                }
            });
            AssemblyModule {
                code: observed[*m].spec.code.clone(),
                inverted: oriented.inverted[*m],
                serial: Some(observed[*m].serial.clone()),
                mount,
            }
        })
        .collect();
    let robot = Robot::from_assembly(&Assembly { modules }, catalog).ok()?;
    let by_serial: HashMap<&str, usize> = observed
        .iter()
        .enumerate()
        .map(|(i, m)| (m.serial.as_str(), i))
        .collect();
    let of: Vec<usize> = robot
        .modules
        .iter()
        .map(|m| by_serial[m.serial.as_deref().unwrap_or("")])
        .collect();
    let parent_edge = of.iter().map(|o| oriented.parent_edge[*o]).collect();
    let cost = oriented
        .parent_edge
        .iter()
        .flatten()
        .map(|e| matings[*e].cost)
        .sum();
    Some(Tree {
        robot,
        observed: of,
        parent_edge,
        base_rule,
        cost,
    })
}

/// The component that is "the robot": the one with the requested base, else the largest.
fn main_component(
    observed: &[ObservedModule],
    components: &[Vec<usize>],
    base: Option<&str>,
) -> Option<usize> {
    if let Some(serial) = base
        && let Some(k) = components
            .iter()
            .position(|c| c.iter().any(|m| observed[*m].serial == serial))
    {
        return Some(k);
    }
    (0..components.len()).max_by_key(|k| (components[*k].len(), std::cmp::Reverse(*k)))
}

/// Tells apart readings of the chain that the detected tags fit equally, from what else the
/// photos show (their pixels: see `pipeline::discern`).
pub trait Discern {
    /// Per reading (a tree and its refinement, the best first): whether the photos refute it.
    fn refuted(&self, views: &[ViewCamera], readings: &[(&Tree, &Refined)]) -> Vec<bool>;
}

/// [`identify_discerning`] with nothing but the detected tags to go on.
pub fn identify(
    views: &[ViewCamera],
    observed: &[ObservedModule],
    catalog: &Catalog,
    params: &ChainParams,
    base: Option<&str>,
    expect: Option<&Expectation>,
) -> ChainResult {
    identify_discerning(views, observed, catalog, params, base, expect, None)
}

/// The chain from the observed modules:
///
/// 1. candidate connections between every pair of nearby modules (`matings`),
/// 2. the best forests over them (`search`),
/// 3. the main tree, oriented from its base,
/// 4. the modules left out, and gaps where a hidden module would fit,
/// 5. a different tree nearly as good (ambiguity); with `discern`, the readings it refutes
///    dropped (the best of those left is the tree),
/// 6. joint angles and the chain-wide refinement (`refine`),
/// 7. where the tree ends: its open ends, or the client's expectation,
/// 8. the status.
pub fn identify_discerning(
    views: &[ViewCamera],
    observed: &[ObservedModule],
    catalog: &Catalog,
    params: &ChainParams,
    base: Option<&str>,
    expect: Option<&Expectation>,
    discern: Option<&dyn Discern>,
) -> ChainResult {
    let mut warnings = Vec::new();
    let (candidates, nearest) = matings::candidates(views, observed, &catalog.sizes, params);
    let (forests, finished) = search::best_forests(
        observed,
        &candidates,
        params.forests_kept,
        params.search_budget,
    );
    if !finished {
        warnings.push(format!(
            "the tree search stopped after {} nodes; the best tree found is not proven best",
            params.search_budget
        ));
    }
    // A base the request names but the image does not show is a hidden module.
    let base_missing = base.is_some_and(|serial| !observed.iter().any(|m| m.serial == serial));
    let missing_base = |tree: Option<&Tree>| {
        let serial = base.unwrap_or_default();
        match tree.and_then(|t| t.serials().first().cloned()) {
            Some(first) => format!(
                "the requested base {serial} is not among the detected modules; the answer starts from {first} (the default rule), so it is partial: a module the photo does not show may stand between {serial} and it"
            ),
            None => format!("the requested base {serial} is not among the detected modules"),
        }
    };
    let Some(best) = forests.first() else {
        if base_missing {
            warnings.push(missing_base(None));
        }
        return ChainResult::none(candidates, warnings);
    };

    let components = search::components(observed.len(), &candidates, &best.edges);
    let main = main_component(observed, &components, base);
    let tree =
        main.and_then(|k| build_tree(observed, &candidates, best, &components[k], base, catalog));
    if base_missing {
        warnings.push(missing_base(tree.as_ref()));
    }
    if let (Some(serial), Some(t)) = (base, &tree)
        && observed.iter().any(|m| m.serial == serial)
        && t.base_rule != BaseRule::Requested
    {
        warnings.push(format!(
            "{serial} cannot be the base of the chain seen (it is not at an end that can stand on the base); the default rule picked the base"
        ));
    }

    let unattached = unattached(observed, &components, main, &nearest, params);
    let gaps = main.map_or_else(Vec::new, |main| {
        gaps(observed, &components, main, catalog, params)
    });
    let mut refined = tree
        .as_ref()
        .map(|t| refine_tree(views, t, observed, &candidates, best, params));
    // Another tree within the margin is a reading of the photos unless their corners refute
    // it: Eq. 3 judges each connection from its two links' poses alone, the refinement every
    // corner against the whole chain, which tells apart trees whose connection costs are
    // close because a link is poorly seen. Never one that ties the best tree's Eq. 3 cost
    // (to 1e-9): that is a symmetry the photos cannot break (an I joint's angle traded
    // against the next connection angle), and a refinement that fits it worse only stopped
    // short of its best.
    let mut alternatives = Vec::new();
    let mut tree = tree;
    // A reading the pixels prefer to the tree found (which of readings that tie is first is
    // arbitrary): it becomes the tree.
    let mut preferred: Option<(Tree, Refined)> = None;
    if let (Some(t), Some(r)) = (&tree, &refined) {
        // With something to discern by, each reading left keeps its refinement.
        let mut readings: Vec<(Tree, Refined)> = Vec::new();
        for (other, forest) in
            alternative_trees(observed, &candidates, &forests, t, base, catalog, params)
        {
            let ties = search::ties(other.cost, t.cost);
            let own = (!ties && same_tags(t, &other))
                .then(|| refine_tree(views, &other, observed, &candidates, forest, params));
            if own
                .as_ref()
                .is_some_and(|o| r.refutes(o, params.max_fit_rms))
            {
                continue;
            }
            match discern {
                Some(_) => {
                    let own = own.unwrap_or_else(|| {
                        refine_tree(views, &other, observed, &candidates, forest, params)
                    });
                    readings.push((other, own));
                }
                None => alternatives.push(other),
            }
        }
        let refuted = match discern.filter(|_| !readings.is_empty()) {
            Some(discern) => {
                let all: Vec<(&Tree, &Refined)> = std::iter::once((t, r))
                    .chain(readings.iter().map(|(a, b)| (a, b)))
                    .collect();
                discern.refuted(views, &all)
            }
            None => vec![false; readings.len() + 1],
        };
        let kept = refuted.iter().filter(|r| !**r).count();
        // Every reading refuted is no verdict: the pixels contradict themselves.
        let refuted = if kept == 0 {
            vec![false; refuted.len()]
        } else {
            refuted
        };
        if kept > 0 && kept < refuted.len() {
            warnings.push(format!(
                "of {} readings that the detected tags fit equally, {} put tags the detector did not read where the pixels show other tags, or none",
                refuted.len(),
                refuted.len() - kept
            ));
        }
        let mut left = readings
            .into_iter()
            .zip(&refuted[1..])
            .filter(|(_, refuted)| !**refuted)
            .map(|(reading, _)| reading);
        if refuted[0] {
            preferred = left.next();
        }
        alternatives.extend(left.map(|(other, _)| other));
    }
    if let Some((first, own)) = preferred {
        tree = Some(first);
        refined = Some(own);
    }
    if let Some(t) = &tree {
        alternatives.extend(lone_module_flipped(t, catalog));
    }
    // A joint is determined only where every reading within the margin agrees on it.
    if let (Some(t), Some(r)) = (&tree, &mut refined) {
        for other in &alternatives {
            for i in readings_differ(t, other) {
                if let Some(joint) = r.joints[i].as_mut() {
                    joint.determined = false;
                }
            }
        }
    }
    if let Some(r) = &refined {
        warnings.extend(refinement_warnings(r, params));
    }

    let open_ends = tree.as_ref().map_or_else(Vec::new, open_ends);
    let expectation = expect.map(|e| check_expectation(e, tree.as_ref()));
    // Where the robot ends: the client's expectation when given, else no free port may be
    // left (a module the photo does not show could sit on it).
    let ends_known = match &expectation {
        Some(check) => check.met,
        None => open_ends.is_empty(),
    };
    let bad_fit = refined.as_ref().is_some_and(|r| r.rms > params.max_fit_rms);
    let beyond_limits = match (&tree, &refined) {
        (Some(t), Some(r)) => joints_beyond_limits(t, r),
        _ => Vec::new(),
    };
    warnings.extend(beyond_limits.iter().cloned());
    let misfits = match (&tree, &refined) {
        (Some(t), Some(r)) => misfit_in_several_photos(t, r, params),
        _ => Vec::new(),
    };
    warnings.extend(misfits.iter().cloned());
    if let Some(r) = refined.as_ref().filter(|_| bad_fit) {
        warnings.push(format!(
            "the refined chain is {:.1} px RMS from the detected corners (limit {:.1}): some connection, install direction or pose is misread, so the answer is not complete",
            r.rms, params.max_fit_rms
        ));
    }
    let status = if !alternatives.is_empty() || !finished {
        ChainStatus::Ambiguous
    } else if !unattached.is_empty()
        || tree.is_none()
        || base_missing
        || !ends_known
        || bad_fit
        || !beyond_limits.is_empty()
        || !misfits.is_empty()
    {
        ChainStatus::Partial
    } else {
        ChainStatus::Complete
    };
    ChainResult {
        status,
        tree,
        refined,
        alternatives,
        unattached,
        gaps,
        open_ends,
        expectation,
        candidates,
        warnings,
    }
}

/// The modules of `tree` whose mount (parent, port, connection angle) or install direction is
/// another in `other` (or that `other` does not place).
pub fn differing_modules(tree: &Tree, other: &Tree) -> Vec<usize> {
    let mount_of = |t: &Tree, i: usize| {
        let m = &t.robot.modules[i];
        let parent = m.mount.as_ref().map(|mount| {
            (
                t.robot.modules[mount.parent].serial.clone(),
                mount.port.clone(),
                mount.angle,
            )
        });
        (m.inverted, parent)
    };
    (0..tree.robot.modules.len())
        .filter(|&i| {
            let serial = &tree.robot.modules[i].serial;
            let there = other.robot.modules.iter().position(|o| &o.serial == serial);
            there.is_none_or(|k| mount_of(other, k) != mount_of(tree, i))
        })
        .collect()
}

/// The modules of `tree` whose joint another reading within the margin may put elsewhere:
/// those that differ, and their parents (an I joint trades its angle against the next
/// connection angle about the same axis).
fn readings_differ(tree: &Tree, other: &Tree) -> Vec<usize> {
    let mut out = Vec::new();
    for i in differing_modules(tree, other) {
        out.push(i);
        if let Some(mount) = &tree.robot.modules[i].mount {
            out.push(mount.parent);
        }
    }
    out.sort_unstable();
    out.dedup();
    out
}

/// A lone module has no neighbour to show which way up it stands: its other install reading,
/// when the catalog allows one, is the alternative.
fn lone_module_flipped(tree: &Tree, catalog: &Catalog) -> Option<Tree> {
    let [module] = tree.robot.modules.as_slice() else {
        return None;
    };
    let flipped = Assembly {
        modules: vec![AssemblyModule {
            code: module.code().to_string(),
            inverted: !module.inverted,
            serial: module.serial.clone(),
            mount: None,
        }],
    };
    let robot = Robot::from_assembly(&flipped, catalog).ok()?;
    Some(Tree {
        robot,
        ..tree.clone()
    })
}

/// Every port of the tree that no child uses, and, when the default rule chose the base, the
/// flange the base stands on. Tools have no port; any other end of the chain has at least one,
/// and the photo cannot tell whether a module it does not show sits there. The same holds at
/// the chain's start: the module the default rule reads it from may be the robot's base or the
/// child of a module the photo does not show (a biped seen from one leg), unless the request
/// names it or it is a tool standing on its tool face.
fn open_ends(tree: &Tree) -> Vec<OpenEnd> {
    let robot = &tree.robot;
    let mut out = Vec::new();
    if let Some(root) = robot.modules.first()
        && tree.base_rule == BaseRule::Default
    {
        let flange = if !root.inverted {
            Some("input".to_string())
        } else {
            root.spec.outputs.first().map(|o| o.name.clone())
        };
        if let Some(port) = flange {
            out.push(OpenEnd::at(root, port, |serial, port| {
                format!(
                    "the answer starts from {serial} (the default rule chose it as the base) and nothing is seen on its `{port}` flange: the robot's base may be there, or a module the photo does not show; give `base` ({serial} if it is the base) or `expect`"
                )
            }));
        }
    }
    for (i, module) in robot.modules.iter().enumerate() {
        for (port, _) in module.ports() {
            let used = module.children.iter().any(|c| {
                robot.modules[*c]
                    .mount
                    .as_ref()
                    .is_some_and(|m| m.port == port)
            });
            if used {
                continue;
            }
            out.push(OpenEnd::at(module, port, |serial, port| {
                format!(
                    "nothing is seen on port `{port}` of {serial} (module {i}): a module the photo does not show may be there; give `expect` (the serials or the number of modules) or a photo of that side"
                )
            }));
        }
    }
    out
}

/// The client's expectation against the tree found.
fn check_expectation(expect: &Expectation, tree: Option<&Tree>) -> ExpectationCheck {
    let placed: Vec<String> = tree.map(Tree::serials).unwrap_or_default();
    match expect {
        Expectation::Serials(expected) => {
            let missing: Vec<String> = expected
                .iter()
                .filter(|s| !placed.contains(s))
                .cloned()
                .collect();
            let extra: Vec<String> = placed
                .iter()
                .filter(|s| !expected.contains(s))
                .cloned()
                .collect();
            ExpectationCheck {
                modules: expected.len(),
                placed: placed.len(),
                met: missing.is_empty() && extra.is_empty(),
                missing,
                extra,
            }
        }
        Expectation::Modules(n) => ExpectationCheck {
            modules: *n,
            placed: placed.len(),
            missing: Vec::new(),
            extra: Vec::new(),
            met: placed.len() == *n,
        },
    }
}

/// Every module outside the main tree, with why it is not attached.
fn unattached(
    observed: &[ObservedModule],
    components: &[Vec<usize>],
    main: Option<usize>,
    nearest: &[Option<matings::Nearest>],
    params: &ChainParams,
) -> Vec<Unattached> {
    let mut out = Vec::new();
    for (k, component) in components.iter().enumerate() {
        if Some(k) == main {
            continue;
        }
        for m in component {
            let module = &observed[*m];
            let reason = if component.len() > 1 {
                "connected to other detected modules, but not to the main chain".to_string()
            } else {
                match nearest[*m] {
                    Some(n) => format!(
                        "no connection fits within tolerance (closest: {} at cost {:.1}, limit {:.1})",
                        observed[n.other].serial, n.cost, params.max_edge_cost
                    ),
                    None => "no detected module is near enough to be connected to it".into(),
                }
            };
            out.push(Unattached {
                serial: module.serial.clone(),
                type_code: module.spec.code.clone(),
                reason,
                left_out_photo: None,
            });
        }
    }
    out
}

/// For every piece outside the main tree, its closest pair of modules to the main tree, when
/// they are near enough for a module the image does not show to sit between them.
fn gaps(
    observed: &[ObservedModule],
    components: &[Vec<usize>],
    main: usize,
    catalog: &Catalog,
    params: &ChainParams,
) -> Vec<Gap> {
    // The longest module of the catalog, flange to flange.
    let max_span = catalog
        .types
        .values()
        .map(|t| 2.0 * matings::reach(t))
        .fold(0.0, f64::max);
    let mut out = Vec::new();
    for (k, component) in components.iter().enumerate() {
        if k == main {
            continue;
        }
        let closest = component
            .iter()
            .flat_map(|a| components[main].iter().map(move |b| (*a, *b)))
            .map(|(a, b)| {
                let (ma, mb) = (&observed[a], &observed[b]);
                let free = (ma.origin() - mb.origin()).norm()
                    - matings::reach(&ma.spec)
                    - matings::reach(&mb.spec);
                (a, b, free)
            })
            .min_by(|x, y| x.2.total_cmp(&y.2));
        if let Some((a, b, free)) = closest
            && free <= max_span + params.neighbour_slack
        {
            out.push(Gap {
                between: [observed[b].serial.clone(), observed[a].serial.clone()],
                distance: free.max(0.0),
                reason: format!(
                    "{} and {} are close enough for a module the image does not show to sit between them",
                    observed[b].serial, observed[a].serial
                ),
            });
        }
    }
    out
}

/// The runner-up forests with as many connections, within the ambiguity margin of the best,
/// whose main trees are other chains (each chain once), best first.
fn alternative_trees<'f>(
    observed: &[ObservedModule],
    candidates: &[Mating],
    forests: &'f [Forest],
    tree: &Tree,
    base: Option<&str>,
    catalog: &Catalog,
    params: &ChainParams,
) -> Vec<(Tree, &'f Forest)> {
    let best = &forests[0];
    let mut seen = vec![tree.robot.chain()];
    forests[1..]
        .iter()
        .filter(|f| {
            f.edges.len() == best.edges.len() && f.cost - best.cost <= params.ambiguity_margin
        })
        .filter_map(|f| {
            let components = search::components(observed.len(), candidates, &f.edges);
            let k = main_component(observed, &components, base)?;
            build_tree(observed, candidates, f, &components[k], base, catalog).map(|t| (t, f))
        })
        .filter(|(other, _)| {
            let chain = other.robot.chain();
            let new = !seen.contains(&chain);
            seen.push(chain);
            new
        })
        .collect()
}

/// Whether two trees place the same observed modules (so their refined fits are over the
/// same corners).
fn same_tags(tree: &Tree, other: &Tree) -> bool {
    let sorted = |t: &Tree| {
        let mut v = t.observed.clone();
        v.sort_unstable();
        v
    };
    sorted(tree) == sorted(other)
}

/// First joint angles (from two tag bundles, else from the connection that fixed them) and
/// the chain-wide refinement of the tree.
fn refine_tree(
    views: &[ViewCamera],
    tree: &Tree,
    observed: &[ObservedModule],
    candidates: &[Mating],
    forest: &Forest,
    params: &ChainParams,
) -> Refined {
    let from_connections: Vec<Option<f64>> = tree
        .observed
        .iter()
        .map(|&m| {
            forest
                .edges
                .iter()
                .map(|e| &candidates[*e])
                .filter(|c| c.flange_of(m).is_some())
                .filter_map(|c| c.theta_of(m).map(|theta| (c.cost, theta)))
                .min_by(|x, y| x.0.total_cmp(&y.0))
                .map(|(_, theta)| theta)
        })
        .collect();
    let start = refine::first_angles(&tree.robot, observed, &tree.observed, &from_connections);
    refine::refine(
        views,
        &tree.robot,
        observed,
        &tree.observed,
        &start,
        params.max_joint_sigma,
        params.max_fit_rms,
    )
}

/// Tags far from where the refined chain puts them, and joints the image leaves open.
fn refinement_warnings(refined: &Refined, params: &ChainParams) -> Vec<String> {
    let mut warnings: Vec<String> = refined
        .tag_rms
        .iter()
        .filter(|t| t.rms > params.tag_warning_rms)
        .map(|t| {
            format!(
                "tag {} on module {} is {:.1} px from where the refined chain puts it (photo {})",
                t.id, t.module, t.rms, t.view
            )
        })
        .collect();
    if refined_angles_unknown(refined) {
        warnings.push(
            "some joint angles are not determined by the image (see each joint's `determined`)"
                .into(),
        );
    }
    warnings
}

/// A warning for each tag the refined chain puts more than `tag_warning_rms` from its corners
/// in two photos or more. One photo's misfit may be a misread tag; two photos that read it
/// alike and both disagree with the chain say the chain is misread there (or the tag is not
/// where the catalog puts it), so the answer is not complete.
fn misfit_in_several_photos(tree: &Tree, refined: &Refined, params: &ChainParams) -> Vec<String> {
    let mut photos_of: BTreeMap<(usize, u32), Vec<usize>> = BTreeMap::new();
    for t in refined
        .tag_rms
        .iter()
        .filter(|t| t.rms > params.tag_warning_rms)
    {
        photos_of.entry((t.module, t.id)).or_default().push(t.view);
    }
    photos_of
        .into_iter()
        .filter(|(_, views)| views.len() >= 2)
        .map(|((module, id), views)| {
            let m = &tree.robot.modules[module];
            format!(
                "tag {id} on {} is more than {:.1} px from where the refined chain puts it in {} photos (a misread tag would explain one): a connection, install direction or joint of the chain is misread there (or the tag is not where the catalog puts it), so the answer is not complete",
                m.serial.as_deref().unwrap_or(&m.spec.code),
                params.tag_warning_rms,
                views.len()
            )
        })
        .collect()
}

/// A warning for each joint the refinement puts past its limits (see
/// `JointEstimate::beyond_limits`): no robot stands so, so the answer is not complete.
fn joints_beyond_limits(tree: &Tree, refined: &Refined) -> Vec<String> {
    (0..tree.robot.modules.len())
        .filter_map(|i| {
            let estimate = refined.joints[i].as_ref().filter(|j| j.beyond_limits)?;
            let module = &tree.robot.modules[i];
            let joint = module.spec.joint.as_ref()?;
            Some(format!(
                "the joint of {} reads {:.3} rad (σ {:.3}), beyond its limits [{}, {}]: no robot stands so, so a connection or install direction is misread or the catalog's limits are not this module's; the answer is not complete",
                module.serial.as_deref().unwrap_or(&module.spec.code),
                estimate.angle,
                estimate.sigma.filter(|s| s.is_finite()).unwrap_or(f64::NAN),
                joint.lower,
                joint.upper
            ))
        })
        .collect()
}

fn refined_angles_unknown(r: &Refined) -> bool {
    r.joints
        .iter()
        .flatten()
        .any(|j| !j.determined || j.source == AngleSource::None)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::catalog::DefaultCatalog;
    use crate::pipeline::{fuse, pose};
    use crate::render::{View, place_camera, square_corners};
    use nalgebra::{Translation3, UnitQuaternion, Vector3};
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn catalog() -> Catalog {
        let c = DefaultCatalog::load().unwrap();
        Catalog::new(c.module_types, c.interface_sizes)
    }

    /// The views of a single photo taken with `camera`.
    fn one(camera: &Camera) -> Vec<ViewCamera> {
        vec![ViewCamera::reference(*camera)]
    }

    /// Every tagged link of `robot` as a camera at `camera_pose` would see it, corners exact.
    fn observe(
        robot: &Robot,
        angles: &[f64],
        camera: &Camera,
        camera_pose: &Isometry3<f64>,
    ) -> Vec<ObservedModule> {
        let k = robot.forward(angles);
        let cam_base = camera_pose.inverse();
        let mut id = 0;
        robot
            .modules
            .iter()
            .enumerate()
            .map(|(i, m)| {
                let mut links = BTreeMap::new();
                for slot in &m.spec.tag_slots {
                    let pose = cam_base * k.link(i, &slot.link).unwrap();
                    let tag_pose = pose * slot.origin.isometry();
                    let corners = square_corners(slot.size).map(|c| {
                        let p = camera.project(&(tag_pose * c)).unwrap();
                        [p.x, p.y]
                    });
                    id += 1;
                    links
                        .entry(slot.link.clone())
                        .or_insert_with(|| ObservedLink {
                            pose,
                            alternative: None,
                            depth: pose.translation.z,
                            tags: Vec::new(),
                            seen: Vec::new(),
                        })
                        .tags
                        .push(LinkTag {
                            id,
                            view: 0,
                            observation: TagObservation {
                                corners,
                                size: slot.size,
                                slot: slot.origin.isometry(),
                            },
                        });
                }
                ObservedModule {
                    serial: m.serial.clone().unwrap(),
                    spec: m.spec.clone(),
                    bus_id: None,
                    links,
                }
            })
            .collect()
    }

    #[test]
    fn exact_observations_of_random_robots_give_back_their_chain_and_angles() {
        let catalog = catalog();
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let camera = Camera::with_fov(2000, 1500, 1.0);
        let mut checked = 0;
        while checked < 60 {
            let mut assembly =
                crate::model::random::random_assembly(&mut rng, &catalog, 9, &Default::default())
                    .unwrap();
            for (k, m) in assembly.modules.iter_mut().enumerate() {
                m.serial = Some(format!("{}-{k:03}", m.code));
            }
            let robot = Robot::from_assembly(&assembly, &catalog).unwrap();
            // A lone module has no neighbour to tell which way up it is installed.
            if robot.modules.len() < 2 {
                continue;
            }
            let angles: Vec<f64> = robot
                .modules
                .iter()
                .map(|m| {
                    m.spec
                        .joint
                        .as_ref()
                        .map_or(0.0, |j| rng.random_range(j.lower * 0.66..j.upper * 0.66))
                })
                .collect();
            let view = View {
                azimuth: rng.random_range(0.0..std::f64::consts::TAU),
                elevation: 0.5,
                distance: None,
            };
            let camera_pose = place_camera(&robot, &angles, &camera, view);
            let observed = observe(&robot, &angles, &camera, &camera_pose);
            let base = robot.modules[0].serial.clone().unwrap();
            let result = identify(
                &one(&camera),
                &observed,
                &catalog,
                &ChainParams::default(),
                Some(&base),
                Some(&Expectation::Modules(robot.modules.len())),
            );
            let tree = result.tree.as_ref().expect("a tree");
            assert_eq!(
                tree.robot.chain(),
                robot.chain(),
                "{:?} {:?}",
                result.status,
                result.warnings
            );
            assert_eq!(
                result.status,
                ChainStatus::Complete,
                "{}: {:?}",
                robot.chain(),
                result.alternatives.first().map(|a| a.robot.chain())
            );
            let refined = result.refined.as_ref().unwrap();
            for (i, j) in refined.joints.iter().enumerate() {
                let Some(j) = j else { continue };
                if j.determined {
                    assert!(
                        (j.angle - angles[i]).abs() < 1e-4,
                        "{}: joint {i} {} vs {}",
                        robot.chain(),
                        j.angle,
                        angles[i]
                    );
                }
            }
            checked += 1;
        }
    }

    /// `chain` with serials `<code>-<index>`, every joint at `joint_angle`, seen exactly
    /// from `azimuth`.
    fn seen(
        catalog: &Catalog,
        chain: &str,
        joint_angle: f64,
        azimuth: f64,
    ) -> (Robot, Vec<f64>, Camera, Vec<ObservedModule>) {
        let view = View {
            azimuth,
            elevation: 0.5,
            distance: None,
        };
        seen_from(catalog, chain, joint_angle, view)
    }

    /// `chain` as `seen` makes it, from `view`.
    fn seen_from(
        catalog: &Catalog,
        chain: &str,
        joint_angle: f64,
        view: View,
    ) -> (Robot, Vec<f64>, Camera, Vec<ObservedModule>) {
        let assembly = crate::model::parse(chain).unwrap().assembly;
        let mut robot = Robot::from_assembly(&assembly, catalog).unwrap();
        for (k, m) in robot.modules.iter_mut().enumerate() {
            m.serial = Some(format!("{}-{k:03}", m.code()));
        }
        let angles: Vec<f64> = robot
            .modules
            .iter()
            .map(|m| m.spec.joint.as_ref().map_or(0.0, |_| joint_angle))
            .collect();
        let camera = Camera::with_fov(2000, 1500, 1.0);
        let camera_pose = place_camera(&robot, &angles, &camera, view);
        let observed = observe(&robot, &angles, &camera, &camera_pose);
        (robot, angles, camera, observed)
    }

    /// One exact photo of `robot` at `angles` from `azimuth` that shows only the modules
    /// `shown`: its camera, the camera's pose in the base frame, and what it sees.
    fn photo(
        robot: &Robot,
        angles: &[f64],
        azimuth: f64,
        shown: &[usize],
    ) -> (Camera, Isometry3<f64>, Vec<ObservedModule>) {
        let camera = Camera::with_fov(2000, 1500, 1.0);
        let view = View {
            azimuth,
            elevation: 0.5,
            distance: None,
        };
        let camera_pose = place_camera(robot, angles, &camera, view);
        let observed = observe(robot, angles, &camera, &camera_pose)
            .into_iter()
            .enumerate()
            .filter(|(i, _)| shown.contains(i))
            .map(|(_, m)| m)
            .collect();
        (camera, camera_pose, observed)
    }

    /// `identify` on one photo told the base (`robot`'s first module) and how many modules
    /// the robot has, its tree asserted to be `robot`'s chain.
    fn identify_whole(
        robot: &Robot,
        camera: &Camera,
        observed: &[ObservedModule],
        catalog: &Catalog,
        params: &ChainParams,
    ) -> ChainResult {
        let result = identify(
            &one(camera),
            observed,
            catalog,
            params,
            robot.modules[0].serial.as_deref(),
            Some(&Expectation::Modules(robot.modules.len())),
        );
        assert_eq!(
            result.tree.as_ref().expect("a tree").robot.chain(),
            robot.chain()
        );
        result
    }

    /// `result` is `complete` and the chain of `robot`.
    fn assert_complete_and_exact(result: &ChainResult, robot: &Robot) {
        assert_eq!(
            result.status,
            ChainStatus::Complete,
            "{:?}",
            result.warnings
        );
        assert_eq!(result.tree.as_ref().unwrap().robot.chain(), robot.chain());
    }

    /// The photos as fusion takes them: each one's camera and the modules it shows.
    fn seen_by(photos: &[&Photo]) -> Vec<Option<(Camera, Vec<ObservedModule>)>> {
        photos
            .iter()
            .map(|(camera, _, observed)| Some((*camera, observed.clone())))
            .collect()
    }

    /// A test photo: its camera, T_base_camera, the modules it shows.
    type Photo = (Camera, Isometry3<f64>, Vec<ObservedModule>);

    fn fused(photos: &[&Photo]) -> fuse::Fused {
        fuse::fuse(&seen_by(photos), &ChainParams::default())
    }

    #[test]
    fn two_photos_that_each_show_part_of_the_robot_fuse_into_the_whole_chain() {
        let catalog = catalog();
        let (robot, angles, ..) = seen(&catalog, "I-T0-T90-A0-g0", 0.3, 0.9);
        let params = ChainParams::default();
        let base = Some("I-000");
        let near = photo(&robot, &angles, 0.9, &[0, 1, 2]);
        let far = photo(&robot, &angles, 2.4, &[1, 2, 3, 4]);
        // Alone, neither is complete: one ends in an open port, the other lacks the base.
        for single in [&near, &far] {
            let alone = identify(&one(&single.0), &single.2, &catalog, &params, base, None);
            assert_eq!(alone.status, ChainStatus::Partial);
        }

        let fused = fused(&[&near, &far]);
        use fuse::Registration::{Reference, Registered};
        let how: Vec<_> = fused.photos.iter().map(|p| p.registration).collect();
        assert_eq!(
            how,
            [Reference, Registered],
            "as many links: the first is the reference"
        );
        let result = identify(&fused.views, &fused.modules, &catalog, &params, base, None);
        assert_complete_and_exact(&result, &robot);
        let refined = result.refined.as_ref().unwrap();
        for (i, joint) in refined.joints.iter().enumerate() {
            let Some(joint) = joint else { continue };
            assert!(joint.determined, "joint {i}");
            assert!((joint.angle - angles[i]).abs() < 1e-4, "joint {i}");
        }
        // The far photo's camera where it stood: T_far_near = T_far_base · T_base_near.
        let v = fused.photos[1].view.unwrap();
        let truth = far.1.inverse() * near.1;
        let found = refined.view_poses[v];
        assert!(found.rotation.angle_to(&truth.rotation) < 1e-6);
        assert!((found.translation.vector - truth.translation.vector).norm() < 1e-6);
        assert!(refined.rms < 1e-3, "{}", refined.rms);
    }

    /// A photo that shows one module, registered a little off (its tags some 45 px from where
    /// the chain puts them), beside a photo with a little corner noise: the first solve at the
    /// weight's 1 px scale alone gave that photo up (its corners cost as much 45 px off as a
    /// thousand, so its camera went anywhere: a fit of 60 000 px). The graduated solve pulls it
    /// into place.
    #[test]
    fn a_photo_registered_a_little_off_is_pulled_into_place() {
        let catalog = catalog();
        let (robot, angles, ..) = seen(&catalog, "I-T0-T90-A0-g0", 0.3, 0.9);
        let all: Vec<usize> = (0..robot.modules.len()).collect();
        let mut near = photo(&robot, &angles, 0.9, &all);
        let far = photo(&robot, &angles, 2.4, &[4]);
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        for m in &mut near.2 {
            for link in m.links.values_mut() {
                for t in &mut link.tags {
                    for c in &mut t.observation.corners {
                        c[0] += rng.random_range(-0.5..=0.5);
                        c[1] += rng.random_range(-0.5..=0.5);
                    }
                }
            }
        }
        let fused = fused(&[&near, &far]);
        let mut views = fused.views.clone();
        let v = fused.photos[1].view.unwrap();
        // About 45 px: a turn of 0.025 rad of a camera whose focal length is about 1800 px.
        let turn = Isometry3::rotation(Vector3::new(0.0, 0.024, 0.009));
        views[v].from_reference = turn * views[v].from_reference;
        let params = ChainParams::default();
        let result = identify(
            &views,
            &fused.modules,
            &catalog,
            &params,
            Some("I-000"),
            None,
        );
        let refined = result.refined.as_ref().unwrap();
        assert!(refined.rms < 0.5, "fit {} px", refined.rms);
        let far_rms = refined.view_rms[v].unwrap();
        assert!(far_rms < 0.01, "the far photo's tags {far_rms} px off");
        assert_eq!(
            result.status,
            ChainStatus::Complete,
            "{:?}",
            result.warnings
        );
    }

    /// A near photo of the whole robot and a far one that shows one tag on each of two
    /// modules, fused; and the far photo's view with the mirror pose of the first of those
    /// tags as its start (T_view_reference), as a lone tag seen edge-on can place a photo.
    fn far_photo_in_a_mirror_valley(catalog: &Catalog) -> (fuse::Fused, usize, Isometry3<f64>) {
        let (robot, angles, ..) = seen(catalog, "I-T0-T90-A0-g0", 0.3, 0.9);
        let all: Vec<usize> = (0..robot.modules.len()).collect();
        let near = photo(&robot, &angles, 0.9, &all);
        let mut far = photo(&robot, &angles, 2.4, &[2, 4]);
        for m in &mut far.2 {
            let keep = m.links.keys().next().unwrap().clone();
            m.links.retain(|name, _| *name == keep);
            m.links.values_mut().for_each(|l| l.tags.truncate(1));
        }
        let fused = fused(&[&near, &far]);
        let v = fused.photos[1].view.unwrap();
        let view = &fused.views[v];
        let tag = fused
            .modules
            .iter()
            .flat_map(|m| m.links.values())
            .flat_map(|l| &l.tags)
            .find(|t| t.view == v)
            .unwrap();
        let two =
            pose::tag_poses(&view.camera, &tag.observation.corners, tag.observation.size).unwrap();
        let mirror = two.other * two.best.inverse() * view.from_reference;
        (fused, v, mirror)
    }

    /// The fit of the chain identified from `views`, and that of photo `view` alone, pixels.
    fn fits(
        catalog: &Catalog,
        views: &[ViewCamera],
        modules: &[ObservedModule],
        view: usize,
    ) -> (f64, f64) {
        let params = ChainParams::default();
        let result = identify(views, modules, catalog, &params, Some("I-000"), None);
        let refined = result.refined.as_ref().unwrap();
        (refined.rms, refined.view_rms[view].unwrap())
    }

    #[test]
    fn a_photo_stuck_in_a_lone_tags_mirror_valley_is_placed_again_from_its_own_tags() {
        let catalog = catalog();
        let (fused, v, mirror) = far_photo_in_a_mirror_valley(&catalog);
        let mut views = fused.views.clone();
        views[v].from_reference = mirror;
        let (all, far) = fits(&catalog, &views, &fused.modules, v);
        assert!(
            all < 0.01 && far < 0.01,
            "fit {all} px, the far photo's {far} px"
        );
    }

    #[test]
    fn the_photo_that_holds_the_frame_is_placed_again_by_moving_the_robot_and_the_rest() {
        let catalog = catalog();
        let (mut fused, v, mirror) = far_photo_in_a_mirror_valley(&catalog);
        fused.views[v].from_reference = mirror;
        // The far photo first, so that it is the one the refinement holds still.
        fused.views.swap(0, v);
        let swap = |view: &mut usize| {
            *view = if *view == v {
                0
            } else if *view == 0 {
                v
            } else {
                *view
            }
        };
        for m in &mut fused.modules {
            for link in m.links.values_mut() {
                link.tags.iter_mut().for_each(|t| swap(&mut t.view));
                link.seen.iter_mut().for_each(|s| swap(&mut s.view));
            }
        }
        let (all, far) = fits(&catalog, &fused.views, &fused.modules, 0);
        assert!(
            all < 0.01 && far < 0.01,
            "fit {all} px, the far photo's {far} px"
        );
    }

    #[test]
    fn a_module_only_a_poorly_registered_photo_shows_is_attached_once_the_chain_places_that_photo()
    {
        let catalog = catalog();
        let (robot, angles, ..) = seen(&catalog, "I-T0-I0-A0-g0", 0.3, 0.9);
        let mut near = photo(&robot, &angles, 0.9, &[0, 1, 2, 3]);
        // The far photo shares one link with the near one, the second I's link beyond its
        // joint, and shows the gripper, which only it shows.
        let mut far = photo(&robot, &angles, 2.4, &[2, 4]);
        let shared = robot.modules[2].spec.joint.as_ref().unwrap().child.clone();
        far.2[0].links.retain(|name, _| *name == shared);
        assert_eq!(far.2[0].links.len(), 1, "the far photo shows {shared}");
        // That link read askew in the near photo: one edge of its tags 8 px out, which
        // turns its pose, and with it the far camera placed through it. (The connection
        // beyond it is still read, through the I's other link and its joint.)
        let skewed = near.2[2].links.get_mut(&shared).unwrap();
        for tag in &mut skewed.tags {
            let c = &mut tag.observation.corners;
            for k in [0, 1] {
                c[k][1] += 8.0;
            }
        }
        let observations: Vec<TagObservation> =
            skewed.tags.iter().map(|t| t.observation.clone()).collect();
        skewed.pose = pose::link_pose(&near.0, &observations).unwrap().pose;
        let photos = seen_by(&[&near, &far]);
        let fused = fuse::fuse(&photos, &ChainParams::default());
        assert_eq!(fused.photos[1].registration, fuse::Registration::OneLink);
        let params = ChainParams::default();
        let base = Some("I-000");
        let first = identify(&fused.views, &fused.modules, &catalog, &params, base, None);
        assert!(
            first.unattached.iter().any(|u| u.serial == "g-004"),
            "{:?}",
            first.unattached
        );
        let (_, again) = fuse::identify(&photos, fused, &catalog, &params, base, None);
        assert!(again.unattached.is_empty(), "{:?}", again.unattached);
        assert_eq!(again.tree.as_ref().unwrap().robot.chain(), robot.chain());
    }

    #[test]
    fn a_photo_of_the_robot_moved_is_left_out_and_one_misread_link_only_drops_that_sighting() {
        let catalog = catalog();
        let (robot, angles, ..) = seen(&catalog, "I-T0-T90-A0-g0", 0.3, 0.9);
        let all: Vec<usize> = (0..robot.modules.len()).collect();
        let first = photo(&robot, &angles, 0.9, &all);
        let mut turned = angles.clone();
        turned[1] += 0.6;
        let moved = photo(&robot, &turned, 2.0, &all);
        let mut misread = photo(&robot, &angles, 3.0, &all);
        let adapter = misread.2.iter_mut().find(|m| m.spec.code == "A").unwrap();
        let link = adapter.links.values_mut().next().unwrap();
        link.pose.rotation =
            UnitQuaternion::from_axis_angle(&Vector3::x_axis(), 0.5) * link.pose.rotation;
        for tag in &mut link.tags {
            for c in &mut tag.observation.corners {
                c[0] += 15.0;
            }
        }

        let fused = fused(&[&first, &moved, &misread]);
        use fuse::Registration::{Moved, Reference, Registered};
        let how: Vec<_> = fused.photos.iter().map(|p| p.registration).collect();
        assert_eq!(how, [Reference, Moved, Registered]);
        assert_eq!(fused.views.len(), 2, "the moved photo is not used");
        assert!(
            fused
                .warnings
                .iter()
                .any(|w| w.contains("of A-003 in photo 2")),
            "{:?}",
            fused.warnings
        );
        let result = identify(
            &fused.views,
            &fused.modules,
            &catalog,
            &ChainParams::default(),
            Some("I-000"),
            None,
        );
        assert_eq!(
            result.status,
            ChainStatus::Complete,
            "{:?}",
            result.warnings
        );
        let refined = result.refined.as_ref().unwrap();
        for (i, joint) in refined.joints.iter().enumerate() {
            if let Some(joint) = joint {
                assert!((joint.angle - angles[i]).abs() < 1e-4, "joint {i}");
            }
        }
    }

    /// An arm, a photo of all but its gripper and one of the adapter and the gripper: the
    /// second shares only the adapter (one link) with the first.
    fn a_photo_and_one_sharing_only_the_adapter(catalog: &Catalog) -> (Robot, Photo, Photo) {
        let (robot, angles, ..) = seen(catalog, "I-T0-T90-A0-g0", 0.3, 0.9);
        let first = photo(&robot, &angles, 0.9, &[0, 1, 2, 3]);
        let second = photo(&robot, &angles, 2.4, &[3, 4]);
        (robot, first, second)
    }

    /// The adapter of `photo`, seen on its one link, given a second pose that fits its lone
    /// tag (as a small tag seen face-on has).
    fn give_the_adapter_a_mirror_pose(photo: &mut Photo) {
        let adapter = photo.2.iter_mut().find(|m| m.spec.code == "A").unwrap();
        assert_eq!(adapter.links.len(), 1);
        let link = adapter.links.values_mut().next().unwrap();
        link.alternative =
            Some(link.pose * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 0.6));
    }

    #[test]
    fn a_photo_placed_only_through_a_lone_tag_that_fits_its_mirror_is_left_out() {
        let catalog = catalog();
        let (_, first, mut second) = a_photo_and_one_sharing_only_the_adapter(&catalog);
        use fuse::Registration::{OneAmbiguousLink, OneLink, Reference};
        let how = |f: &fuse::Fused| f.photos.iter().map(|p| p.registration).collect::<Vec<_>>();
        let placed = fused(&[&first, &second]);
        assert_eq!(how(&placed), [Reference, OneLink]);
        assert_eq!(placed.views.len(), 2);

        // Its lone tag also fits a mirror pose there: which pose places the camera is a guess.
        give_the_adapter_a_mirror_pose(&mut second);
        let guessed = fused(&[&first, &second]);
        assert_eq!(how(&guessed), [Reference, OneAmbiguousLink]);
        assert_eq!(guessed.views.len(), 1, "the second photo is not used");
        assert!(guessed.modules.iter().all(|m| m.spec.code != "g"));
        assert!(
            guessed.photos[1]
                .reason
                .as_deref()
                .is_some_and(|r| r.contains("mirror")),
            "{:?}",
            guessed.photos[1].reason
        );
    }

    #[test]
    fn a_photo_left_out_for_a_lone_tags_mirror_is_placed_when_the_chain_settles_which_pose() {
        let catalog = catalog();
        let (robot, first, mut second) = a_photo_and_one_sharing_only_the_adapter(&catalog);
        // As in the test above, the adapter's lone tag fits a mirror pose too; and only the
        // second photo shows the gripper.
        give_the_adapter_a_mirror_pose(&mut second);
        let photos = seen_by(&[&first, &second]);
        let params = ChainParams::default();
        let fused = fuse::fuse(&photos, &params);
        let left_out = identify(
            &fused.views,
            &fused.modules,
            &catalog,
            &params,
            Some("I-000"),
            None,
        );
        assert_eq!(
            left_out.status,
            ChainStatus::Partial,
            "the gripper is not seen"
        );

        let (fused, result) =
            fuse::identify(&photos, fused, &catalog, &params, Some("I-000"), None);
        assert_eq!(
            fused.photos[1].registration,
            fuse::Registration::SettledByChain
        );
        assert_complete_and_exact(&result, &robot);
        let refined = result.refined.as_ref().unwrap();
        assert!(refined.rms < 0.01, "fit {} px", refined.rms);
    }

    #[test]
    fn a_photo_the_chain_would_settle_is_left_out_when_its_own_tags_do_not_fit() {
        let catalog = catalog();
        let (_, first, mut second) = a_photo_and_one_sharing_only_the_adapter(&catalog);
        give_the_adapter_a_mirror_pose(&mut second);
        // The gripper's tags in the second photo read 9 px aside (its link pose as it was):
        // the chain joins it as before, and over all corners fits within the limit, but that
        // photo's own tags it cannot place.
        let gripper = second.2.iter_mut().find(|m| m.spec.code == "g").unwrap();
        for tag in gripper.links.values_mut().flat_map(|l| l.tags.iter_mut()) {
            tag.observation.corners.iter_mut().for_each(|c| c[0] += 9.0);
        }
        let photos = seen_by(&[&first, &second]);
        let params = ChainParams::default();
        let fused = fuse::fuse(&photos, &params);
        let (fused, result) =
            fuse::identify(&photos, fused, &catalog, &params, Some("I-000"), None);
        assert_eq!(
            fused.photos[1].registration,
            fuse::Registration::OneAmbiguousLink
        );
        assert_eq!(result.status, ChainStatus::Partial, "{:?}", result.warnings);
        assert!(result.tree.as_ref().unwrap().observed.len() < 5);
    }

    #[test]
    fn a_fit_too_poor_to_be_complete_asks_for_a_photo_of_the_module_that_fits_worst() {
        let catalog = catalog();
        let (robot, _, camera, mut observed) = seen(&catalog, "I-T0-T90-A0-g0", 0.3, 0.9);
        // One of the gripper's tags read 30 px off: the chain is found (its link pose is
        // right), but its corners cannot be fit.
        let gripper = observed.iter_mut().find(|m| m.spec.code == "g").unwrap();
        let tag = &mut gripper.links.values_mut().next().unwrap().tags[0];
        tag.observation
            .corners
            .iter_mut()
            .for_each(|c| c[0] += 30.0);
        let params = ChainParams::default();
        let result = identify_whole(&robot, &camera, &observed, &catalog, &params);
        let refined = result.refined.as_ref().unwrap();
        assert!(refined.rms > params.max_fit_rms, "fit {} px", refined.rms);
        assert_eq!(result.status, ChainStatus::Partial);
        let camera_in_base = (refined.view_poses[0] * refined.base_pose).inverse();
        let suggestions = crate::pipeline::guide::suggest(&crate::pipeline::guide::Scene {
            result: &result,
            observed: &observed,
            cameras: vec![crate::pipeline::guide::PlacedCamera {
                photo: 0,
                view: 0,
                pose: camera_in_base,
                camera,
            }],
            photos: 1,
            max_fit_rms: params.max_fit_rms,
            tag_warning_rms: params.tag_warning_rms,
            extents: Default::default(),
        });
        let poor = suggestions.iter().find(|s| s.item == "poor_fit");
        assert_eq!(
            poor.map(|s| s.serial.as_str()),
            Some("g-004"),
            "{suggestions:?}"
        );
    }

    /// One tag read 10 px aside where the chain puts it: in one photo of two it may be a misread
    /// tag, and the answer stays `complete` with a warning; in both photos alike the chain is
    /// what does not fit there, and the answer is not complete.
    #[test]
    fn a_tag_off_where_the_chain_puts_it_in_two_photos_keeps_the_answer_from_complete() {
        let catalog = catalog();
        let (robot, angles, ..) = seen(&catalog, "I-T0-T90-A0-g0", 0.3, 0.9);
        let params = ChainParams::default();
        let everything = [0, 1, 2, 3, 4];
        let near = photo(&robot, &angles, 0.9, &everything);
        let far = photo(&robot, &angles, 1.6, &everything);
        let ids = |photo: &Photo| -> Vec<u32> {
            let t = photo.2.iter().find(|m| m.serial == "T-002").unwrap();
            t.links
                .values()
                .flat_map(|l| &l.tags)
                .map(|t| t.id)
                .collect()
        };
        let shared = *ids(&near)
            .iter()
            .find(|id| ids(&far).contains(id))
            .expect("a tag of T-002 in both photos");
        let shift = |photo: &Photo| {
            let mut photo = photo.clone();
            let t = photo.2.iter_mut().find(|m| m.serial == "T-002").unwrap();
            for tag in t.links.values_mut().flat_map(|l| l.tags.iter_mut()) {
                if tag.id == shared {
                    tag.observation
                        .corners
                        .iter_mut()
                        .for_each(|c| c[0] += 10.0);
                }
            }
            photo
        };
        let answer = |photos: &[&Photo]| {
            let fused = fused(photos);
            identify(
                &fused.views,
                &fused.modules,
                &catalog,
                &params,
                Some("I-000"),
                None,
            )
        };
        let misfit = |result: &ChainResult| {
            result
                .warnings
                .iter()
                .any(|w| w.contains(&format!("tag {shared} on T-002")) && w.contains("in 2 photos"))
        };

        let clean = answer(&[&near, &far]);
        assert_complete_and_exact(&clean, &robot);
        let once = answer(&[&shift(&near), &far]);
        assert_complete_and_exact(&once, &robot);
        assert!(!misfit(&once), "{:?}", once.warnings);
        let twice = answer(&[&shift(&near), &shift(&far)]);
        let refined = twice.refined.as_ref().unwrap();
        assert!(refined.rms <= params.max_fit_rms, "fit {} px", refined.rms);
        assert_eq!(twice.status, ChainStatus::Partial, "{:?}", twice.warnings);
        assert!(misfit(&twice), "{:?}", twice.warnings);
    }

    /// First angles for the refinement: the true `angles`, each module in `off` turned by its
    /// amount (radians), as if read from two tag bundles.
    fn start_off(angles: &[f64], off: &[(usize, f64)]) -> Vec<(f64, refine::AngleSource)> {
        angles
            .iter()
            .enumerate()
            .map(|(i, a)| {
                let turn: f64 = off.iter().filter(|(m, _)| *m == i).map(|(_, t)| t).sum();
                (a + turn, refine::AngleSource::TwoBundles)
            })
            .collect()
    }

    /// Module `i`'s refined joint, asserted within 1e-4 rad of its true angle.
    fn joint_at_truth<'r>(
        refined: &'r refine::Refined,
        angles: &[f64],
        i: usize,
    ) -> &'r refine::JointEstimate {
        let joint = refined.joints[i].as_ref().unwrap();
        assert!(
            (joint.angle - angles[i]).abs() < 1e-4,
            "joint {i}: {} instead of {}",
            joint.angle,
            angles[i]
        );
        joint
    }

    #[test]
    fn a_joint_the_photo_shows_past_its_limits_is_not_determined_and_the_answer_not_complete() {
        let catalog = catalog();
        let params = ChainParams::default();
        let limit = catalog.types["I"].joint.as_ref().unwrap().upper;
        // Every joint at the angle: just inside the I joints' limit, then 2.5° past it (far
        // more than the exact corners' σ). Both links of an I module carry tags, so the
        // photo shows its angle whatever its limits.
        for (angle, past) in [(limit - 0.04, false), (limit + 0.044, true)] {
            let (robot, angles, camera, observed) = seen(&catalog, "I-I0-A0-g0", angle, 0.6);
            let result = identify_whole(&robot, &camera, &observed, &catalog, &params);
            let refined = result.refined.as_ref().unwrap();
            for i in [0, 1] {
                let joint = joint_at_truth(refined, &angles, i);
                assert_eq!(joint.beyond_limits, past, "joint {i} at {angle}");
                assert_eq!(joint.determined, !past, "joint {i} at {angle}");
            }
            let warned = result
                .warnings
                .iter()
                .filter(|w| w.contains("beyond its limits"))
                .count();
            if past {
                assert_eq!(result.status, ChainStatus::Partial, "{:?}", result.warnings);
                assert_eq!(warned, 2, "{:?}", result.warnings);
                assert!(result.warnings.iter().any(|w| w.contains("I-001 reads")));
            } else {
                assert_complete_and_exact(&result, &robot);
                assert_eq!(warned, 0);
            }
        }
    }

    #[test]
    fn an_angle_within_a_joints_range_a_revolution_round_is_within_its_limits() {
        let mut joint = catalog().types["I"].joint.clone().unwrap();
        (joint.lower, joint.upper) = (0.5, 6.0);
        // The refinement reports angles in (−π, π]: −1.28 is 5.0 a revolution round.
        assert!(!refine::beyond_limits(
            &joint,
            refine::wrap(5.0),
            Some(0.01)
        ));
        assert!(
            refine::beyond_limits(&joint, 0.2, Some(0.05)),
            "6 σ short of 0.5"
        );
        assert!(
            !refine::beyond_limits(&joint, 0.2, Some(0.2)),
            "1.5 σ short"
        );
        assert!(refine::beyond_limits(&joint, 0.45, None), "no σ: no slack");
        assert!(
            !refine::beyond_limits(&joint, 6.0 + 1e-12, None),
            "on the limit"
        );
        // Solved onto its limit with nothing in the image to fix it, a hair past by rounding.
        let unfixed = Some(f64::INFINITY);
        assert!(!refine::beyond_limits(&joint, 6.0 + 1e-12, unfixed));
        assert!(!refine::beyond_limits(&joint, 0.2, unfixed));
    }

    #[test]
    fn refinement_leaves_a_wrong_valley_for_the_angle_the_tags_show() {
        let catalog = catalog();
        let (robot, angles, camera, observed) = seen(&catalog, "I-T0-T0-I0-A0-g0", 0.7, 0.6);
        let of: Vec<usize> = (0..robot.modules.len()).collect();
        // The second I joint starts 2.5 rad off, as from a tag's mirror pose.
        let last = 3;
        assert_eq!(robot.modules[last].code(), "I");
        let start = start_off(&angles, &[(last, -2.5)]);
        let refined = refine::refine(&one(&camera), &robot, &observed, &of, &start, 0.15, 3.0);
        let joint = joint_at_truth(&refined, &angles, last);
        assert!(joint.determined);
        assert!(refined.rms < 1e-3, "{}", refined.rms);
    }

    /// Two I modules in a row turn about one axis line: the link between them can sit a
    /// turn off with both joints compensating, every link beyond where it belongs. No scan of
    /// one joint reaches the true valley from there (each moves everything beyond it); the
    /// scan of the pair, one turned against the other, does.
    #[test]
    fn refinement_leaves_a_wrong_valley_of_two_joints_on_one_axis() {
        let catalog = catalog();
        let (robot, angles, camera, observed) = seen(&catalog, "I-T0-I0-I0-A0-g0", 0.4, 0.6);
        let of: Vec<usize> = (0..robot.modules.len()).collect();
        let (j, k) = (2, 3);
        assert_eq!(
            (robot.modules[j].code(), robot.modules[k].code()),
            ("I", "I")
        );
        let start = start_off(&angles, &[(j, 2.0), (k, -2.0)]);
        let refined = refine::refine(&one(&camera), &robot, &observed, &of, &start, 0.15, 3.0);
        for i in [j, k] {
            joint_at_truth(&refined, &angles, i);
        }
        assert!(refined.rms < 1e-3, "{}", refined.rms);
    }

    /// The pair's true valley can lie past a half turn of the partner joint from where it
    /// starts: turned against the first joint, the partner's angle leaves its range on one
    /// side and is there a whole revolution round, on the other side (scene 174 of the three-
    /// photo benchmark stayed 10 px RMS off before the scan took it there).
    #[test]
    fn refinement_reaches_a_coaxial_valley_a_revolution_round_the_partner_joint() {
        let catalog = catalog();
        let (robot, angles, camera, observed) = seen(&catalog, "I-T0-I0-I0-A0-g0", 2.6, 1.5);
        let of: Vec<usize> = (0..robot.modules.len()).collect();
        let (j, k) = (2, 3);
        // j starts 2 rad short and k 2 rad past: k at 4.6 rad is −1.68 within its range;
        // j turned the 2 rad back takes k to −3.68, out of range unless a revolution round.
        let start: Vec<(f64, refine::AngleSource)> = start_off(&angles, &[(j, -2.0), (k, 2.0)])
            .into_iter()
            .map(|(a, source)| (refine::wrap(a), source))
            .collect();
        let joint = robot.modules[k].spec.joint.as_ref().unwrap();
        assert!(angles[k] + 2.0 > joint.upper && start[k].0 < joint.upper);
        let refined = refine::refine(&one(&camera), &robot, &observed, &of, &start, 0.15, 3.0);
        for i in [j, k] {
            joint_at_truth(&refined, &angles, i);
        }
        assert!(refined.rms < 1e-3, "{}", refined.rms);
    }

    /// A small tag seen from afar fixes its link's depth only to tens of centimetres: a true
    /// connection whose link is that far off in the photo is judged by what its corners can
    /// tell (the link's pose covariance), not refused by the fixed tolerance of 0.8 % of the
    /// depth.
    #[test]
    fn a_link_seen_through_a_small_far_tag_is_judged_by_what_its_corners_fix() {
        let catalog = catalog();
        let view = View {
            azimuth: 0.8,
            elevation: 0.5,
            distance: Some(9.0),
        };
        let (_, _, camera, mut observed) = seen_from(&catalog, "I-T0-A0-g0", 0.4, view);
        let params = ChainParams::default();
        let (a, g) = (2, 3);
        assert_eq!(observed[g].links.len(), 1, "the gripper shows one link");
        // Its one tag spans about 5 px; its link 0.3 m too far along the line of sight: four
        // times the fixed tolerance (a cost of about 18 against the limit of 12 with it, 1
        // with the spread its corners allow).
        let depth = observed[g].depth();
        assert!(depth > 8.0, "{depth}");
        for link in observed[g].links.values_mut() {
            link.pose.translation.vector *= (depth + 0.3) / depth;
        }
        let cost = |params: &ChainParams| {
            let (candidates, nearest) =
                matings::candidates(&one(&camera), &observed, &catalog.sizes, params);
            let accepted = candidates
                .iter()
                .filter(|m| (m.a, m.b) == (a, g))
                .map(|m| m.cost)
                .fold(f64::INFINITY, f64::min);
            (accepted, nearest[g].map(|n| n.cost))
        };
        let (accepted, _) = cost(&params);
        assert!(accepted <= params.max_edge_cost, "cost {accepted}");
        // With corners taken as exact, only the fixed tolerances apply, and they refuse it.
        let exact = ChainParams {
            corner_sigma: 1e-6,
            ..params
        };
        let (accepted, nearest) = cost(&exact);
        assert!(accepted.is_infinite(), "cost {accepted}");
        assert!(
            nearest.is_some_and(|c| c > exact.max_edge_cost),
            "{nearest:?}"
        );
    }

    /// A tag partly hidden behind the next module, or smeared, gives corners that no pose of
    /// a square fits, and the pose they give is degrees off. The link's spread then comes from
    /// how far its corners scatter about that pose, not only from the detector's σ, so the true
    /// connection stays a candidate; the same pose with corners that fit it exactly is refused.
    #[test]
    fn a_link_whose_corners_scatter_about_its_pose_is_judged_by_that_scatter() {
        let catalog = catalog();
        let (_, _, camera, observed) = seen(&catalog, "I-T0-A0-g0", 0.4, 0.8);
        let params = ChainParams::default();
        let (a, g) = (2, 3);
        // The gripper seen through one tag, its pose 15° off about the tag's centre.
        let misread = |corners_fit_the_pose: bool| {
            let mut observed = observed.clone();
            let link = observed[g].links.values_mut().next().unwrap();
            link.tags.truncate(1);
            let tag = &mut link.tags[0].observation;
            let centre = link.pose * tag.slot;
            let tilt = Isometry3::from_parts(
                Translation3::identity(),
                UnitQuaternion::from_axis_angle(&Vector3::x_axis(), 15f64.to_radians()),
            );
            link.pose = centre * tilt * centre.inverse() * link.pose;
            if corners_fit_the_pose {
                let at = link.pose * tag.slot;
                tag.corners = square_corners(tag.size).map(|c| {
                    let p = camera.project(&(at * c)).unwrap();
                    [p.x, p.y]
                });
            }
            let (candidates, _) =
                matings::candidates(&one(&camera), &observed, &catalog.sizes, &params);
            candidates
                .iter()
                .filter(|m| (m.a, m.b) == (a, g))
                .map(|m| m.cost)
                .fold(f64::INFINITY, f64::min)
        };
        let scattered = misread(false);
        assert!(scattered <= params.max_edge_cost, "cost {scattered}");
        let fitting = misread(true);
        assert!(fitting > params.max_edge_cost, "cost {fitting}");
    }

    #[test]
    fn a_true_connection_seen_from_afar_is_tried_though_its_depth_error_exceeds_the_reaches() {
        let catalog = catalog();
        let (_, _, camera, mut observed) = seen(&catalog, "I-T0-A0-g0", 0.4, 0.8);
        let params = ChainParams::default();
        let (a, g) = (2, 3);
        // As if seen from 4 m, where a single tag's pose is centimetres off in depth: the
        // gripper's link sits further out along the line from the adapter.
        let depth = 4.0;
        let sigma_t = params.translation_tolerance * depth;
        let reaches = matings::reach(&observed[a].spec) + matings::reach(&observed[g].spec);
        let apart = observed[g].origin() - observed[a].origin();
        let offset = reaches + params.neighbour_slack - apart.norm() + 0.01;
        assert!(
            offset < 0.8 * params.max_edge_cost.sqrt() * sigma_t,
            "an offset the cost still accepts: {offset}"
        );
        for module in &mut observed {
            for link in module.links.values_mut() {
                link.depth = depth;
            }
        }
        for link in observed[g].links.values_mut() {
            link.pose.translation.vector += apart.normalize() * offset;
        }
        let moved = (observed[g].origin() - observed[a].origin()).norm();
        assert!(
            moved > reaches + params.neighbour_slack,
            "beyond Eq. 1's reaches"
        );

        let (candidates, _) =
            matings::candidates(&one(&camera), &observed, &catalog.sizes, &params);
        let found = candidates.iter().find(|m| (m.a, m.b) == (a, g));
        assert!(
            found.is_some_and(|m| m.cost <= params.max_edge_cost),
            "{:?}",
            candidates
        );
    }

    #[test]
    fn a_link_in_its_mirror_pose_still_connects_through_the_other_pose() {
        let catalog = catalog();
        let (robot, _, camera, mut observed) = seen(&catalog, "I-T0-T0-A0-g0", 0.4, 0.8);
        // The A module's body as a wrongly chosen mirror pose would have it, the true pose
        // only as the alternative.
        let a = observed.iter_mut().find(|m| m.spec.code == "A").unwrap();
        let link = a.links.values_mut().next().unwrap();
        let mirror = Isometry3::from_parts(
            Translation3::identity(),
            UnitQuaternion::from_axis_angle(&Vector3::x_axis(), 0.7),
        );
        let true_pose = link.pose;
        link.pose = true_pose * mirror;
        let base = Some("I-000");
        let params = ChainParams::default();
        let without = identify(&one(&camera), &observed, &catalog, &params, base, None);
        assert_ne!(
            without.status,
            ChainStatus::Complete,
            "the wrong pose alone breaks it"
        );

        let a = observed.iter_mut().find(|m| m.spec.code == "A").unwrap();
        a.links.values_mut().next().unwrap().alternative = Some(true_pose);
        let with = identify(&one(&camera), &observed, &catalog, &params, base, None);
        assert_eq!(with.status, ChainStatus::Complete, "{:?}", with.unattached);
        assert_eq!(with.tree.unwrap().robot.chain(), robot.chain());
    }

    #[test]
    fn matings_read_each_true_connection_cheapest_and_skip_a_module_out_of_reach() {
        let catalog = catalog();
        let (robot, _, camera, mut observed) = seen(&catalog, "I-T90-T180-A0-g0", 0.4, 0.7);
        let params = ChainParams::default();
        let (candidates, _) =
            matings::candidates(&one(&camera), &observed, &catalog.sizes, &params);
        for (k, module) in robot.modules.iter().enumerate() {
            let Some(mount) = &module.mount else { continue };
            let pair = (mount.parent.min(k), mount.parent.max(k));
            let cheapest = candidates
                .iter()
                .filter(|c| (c.a, c.b) == pair)
                .min_by(|x, y| x.cost.total_cmp(&y.cost))
                .unwrap_or_else(|| panic!("no candidate between modules {pair:?}"));
            assert_eq!(cheapest.angle, mount.angle, "modules {pair:?}");
            assert!(cheapest.cost < 1e-3, "exact poses, cost {}", cheapest.cost);
        }
        // Candidates come cheapest first.
        assert!(candidates.windows(2).all(|w| w[0].cost <= w[1].cost));

        // The tool moved 2 m away: nothing can reach it (Eq. 1).
        let far = observed.len() - 1;
        for link in observed[far].links.values_mut() {
            link.pose.translation.vector.x += 2.0;
        }
        let (candidates, nearest) =
            matings::candidates(&one(&camera), &observed, &catalog.sizes, &params);
        assert!(candidates.iter().all(|c| c.a != far && c.b != far));
        assert!(nearest[far].is_none());
    }

    #[test]
    fn the_search_finds_the_cheapest_valid_forest_using_each_flange_once() {
        let catalog = catalog();
        let (_, _, camera, observed) = seen(&catalog, "I-T0-T90-A0", 0.5, 1.1);
        let (mut candidates, _) = matings::candidates(
            &one(&camera),
            &observed,
            &catalog.sizes,
            &ChainParams::default(),
        );
        // A bogus reading cheaper than any: the flange the best connection uses on one module,
        // mated to a third module. Taking both would use that flange twice.
        let first = candidates[0].clone();
        let third = (0..observed.len())
            .find(|m| *m != first.a && *m != first.b)
            .unwrap();
        let (a, flange_a, b, flange_b) = if first.a < third {
            (first.a, first.flange_a, third, 0)
        } else {
            (third, 0, first.a, first.flange_a)
        };
        candidates.insert(
            0,
            Mating {
                a,
                flange_a,
                b,
                flange_b,
                cost: 0.0,
                ..first
            },
        );
        assert!(candidates.len() <= 20, "{} candidates", candidates.len());
        let (forests, finished) = search::best_forests(&observed, &candidates, 6, 200_000);
        assert!(finished);
        let best = &forests[0];

        let mut flanges = std::collections::HashSet::new();
        for e in &best.edges {
            let m = &candidates[*e];
            assert!(flanges.insert((m.a, m.flange_a)), "flange used twice");
            assert!(flanges.insert((m.b, m.flange_b)), "flange used twice");
        }

        // Every subset of candidates, by brute force: the most connections, then the least
        // cost, among acyclic, flange-disjoint, orientable ones.
        let n = observed.len();
        let mut brute: Option<(usize, f64)> = None;
        for mask in 0u32..(1 << candidates.len()) {
            let edges: Vec<usize> = (0..candidates.len())
                .filter(|k| mask & (1 << k) != 0)
                .collect();
            if edges.len() >= n {
                continue;
            }
            let mut used = std::collections::HashSet::new();
            let mut root: Vec<usize> = (0..n).collect();
            let find = |root: &Vec<usize>, mut x: usize| {
                while root[x] != x {
                    x = root[x];
                }
                x
            };
            let mut valid = true;
            for e in &edges {
                let m = &candidates[*e];
                let (ra, rb) = (find(&root, m.a), find(&root, m.b));
                valid &=
                    ra != rb && used.insert((m.a, m.flange_a)) && used.insert((m.b, m.flange_b));
                root[ra] = rb;
            }
            if !valid || !search::orientable(&observed, &candidates, &edges) {
                continue;
            }
            let cost: f64 = edges.iter().map(|e| candidates[*e].cost).sum();
            if brute.is_none_or(|(len, c)| edges.len() > len || (edges.len() == len && cost < c)) {
                brute = Some((edges.len(), cost));
            }
        }
        let (len, cost) = brute.unwrap();
        assert_eq!(best.edges.len(), len);
        assert!((best.cost - cost).abs() < 1e-9, "{} vs {cost}", best.cost);
        // Kept forests come best first.
        assert!(forests.windows(2).all(|w| {
            w[0].edges.len() > w[1].edges.len()
                || (w[0].edges.len() == w[1].edges.len() && w[0].cost <= w[1].cost)
        }));
    }

    #[test]
    fn a_tree_with_a_free_port_is_complete_only_when_the_expectation_says_it_ends_there() {
        let catalog = catalog();
        let (robot, _, camera, observed) = seen(&catalog, "I-T0-T90", 0.3, 0.9);
        let params = ChainParams::default();
        let base = Some("I-000");
        let open = identify(&one(&camera), &observed, &catalog, &params, base, None);
        assert_eq!(open.status, ChainStatus::Partial);
        assert_eq!(open.open_ends.len(), 1);
        assert_eq!(open.open_ends[0].serial, "T-002");
        assert_eq!(open.open_ends[0].port, "output");

        let serials: Vec<String> = robot
            .modules
            .iter()
            .map(|m| m.serial.clone().unwrap())
            .collect();
        for expect in [
            Expectation::Modules(3),
            Expectation::Serials(serials.clone()),
        ] {
            let settled = identify(
                &one(&camera),
                &observed,
                &catalog,
                &params,
                base,
                Some(&expect),
            );
            assert_eq!(settled.status, ChainStatus::Complete, "{expect:?}");
            assert!(settled.expectation.unwrap().met);
        }
        let mut more = serials.clone();
        more.push("g-009".into());
        let short = identify(
            &one(&camera),
            &observed,
            &catalog,
            &params,
            base,
            Some(&Expectation::Serials(more)),
        );
        assert_eq!(short.status, ChainStatus::Partial);
        assert_eq!(short.expectation.unwrap().missing, ["g-009"]);

        // A robot that ends in a tool has no open end.
        let (_, _, camera, observed) = seen(&catalog, "I-T0-T90-A0-g0", 0.3, 0.9);
        let closed = identify(&one(&camera), &observed, &catalog, &params, base, None);
        assert!(closed.open_ends.is_empty());
        assert_eq!(closed.status, ChainStatus::Complete);
    }

    /// A tree within the margin whose refined fit the corners refute is not another reading:
    /// with the limits so wide that wrong connection angles are candidates and their trees
    /// within the margin, the exact photo's answer is still `complete`.
    #[test]
    fn a_tree_within_the_margin_that_the_corners_refute_is_no_alternative() {
        let catalog = catalog();
        let (robot, _, camera, observed) = seen(&catalog, "I-T0-T90-A0-g0", 0.3, 0.9);
        let params = ChainParams {
            max_edge_cost: 5000.0,
            ambiguity_margin: 1e6,
            ..ChainParams::default()
        };
        let result = identify_whole(&robot, &camera, &observed, &catalog, &params);
        let tree = result.tree.as_ref().unwrap();
        // Eq. 3 alone leaves other trees within the margin ...
        let (forests, _) = search::best_forests(
            &observed,
            &result.candidates,
            params.forests_kept,
            params.search_budget,
        );
        let within = alternative_trees(
            &observed,
            &result.candidates,
            &forests,
            tree,
            robot.modules[0].serial.as_deref(),
            &catalog,
            &params,
        );
        assert!(!within.is_empty());
        // ... which the corners refute.
        assert!(
            result.alternatives.is_empty(),
            "{:?}",
            result.alternatives.len()
        );
        assert_eq!(
            result.status,
            ChainStatus::Complete,
            "{:?}",
            result.warnings
        );
    }

    #[test]
    fn a_lone_module_is_ambiguous_between_its_two_install_readings() {
        let catalog = catalog();
        let (_, _, camera, observed) = seen(&catalog, "g", 0.0, 0.9);
        let result = identify(
            &one(&camera),
            &observed,
            &catalog,
            &ChainParams::default(),
            None,
            Some(&Expectation::Modules(1)),
        );
        assert_eq!(result.status, ChainStatus::Ambiguous);
        assert_eq!(result.alternatives.len(), 1, "one other reading, once");
        let (best, other) = (result.tree.unwrap(), result.alternatives[0].clone());
        assert_eq!(
            best.robot.modules[0].inverted,
            !other.robot.modules[0].inverted
        );
    }

    #[test]
    fn a_chain_that_fits_its_corners_badly_is_never_complete() {
        let catalog = catalog();
        let (_, _, camera, mut observed) = seen(&catalog, "I-T0-T90-A0-g0", 0.3, 0.9);
        // Every corner of the adapter 12 px off, its link pose left as it was: the connections
        // still fit, the corners do not.
        let a = observed.iter_mut().find(|m| m.spec.code == "A").unwrap();
        for link in a.links.values_mut() {
            for tag in &mut link.tags {
                for c in &mut tag.observation.corners {
                    c[0] += 12.0;
                }
            }
        }
        let result = identify(
            &one(&camera),
            &observed,
            &catalog,
            &ChainParams {
                max_fit_rms: 1.0,
                ..ChainParams::default()
            },
            Some("I-000"),
            None,
        );
        assert!(result.refined.as_ref().unwrap().rms > 1.0);
        assert_eq!(result.status, ChainStatus::Partial, "{:?}", result.warnings);
        assert!(result.warnings.iter().any(|w| w.contains("px RMS")));
    }

    /// Refutes every reading but the one whose chain it names (`None`: every reading).
    struct Keep(Option<String>);

    impl Discern for Keep {
        fn refuted(&self, _: &[ViewCamera], readings: &[(&Tree, &Refined)]) -> Vec<bool> {
            readings
                .iter()
                .map(|(tree, _)| self.0.as_ref() != Some(&tree.chain()))
                .collect()
        }
    }

    /// An `I` whose output link shows no tag: its joint traded against the next connection
    /// angle fits the corners equally, so the answer is `ambiguous` whatever the order the
    /// readings come in. What discerns them decides: keeping only the truth's reading makes it
    /// the tree (though another reading came first) and the answer `complete` with the joint
    /// determined; refuting them all is no verdict (still `ambiguous`).
    #[test]
    fn readings_the_corners_fit_equally_are_settled_only_by_what_discerns_one() {
        let catalog = catalog();
        let (robot, angles, camera, mut observed) = seen(&catalog, "T-I0-T90-A0-g0", 0.4, 0.9);
        observed[1].links.remove("output");
        let params = ChainParams::default();
        let (base, expect) = (Some("T-000"), Some(&Expectation::Modules(5)));
        let views = one(&camera);
        let plain = identify(&views, &observed, &catalog, &params, base, expect);
        assert_eq!(plain.status, ChainStatus::Ambiguous);
        let mut truth = robot.clone();
        for m in &mut truth.modules {
            m.serial = None;
        }
        let truth = truth.chain();
        let readings: Vec<String> = std::iter::once(plain.tree.as_ref().unwrap())
            .chain(&plain.alternatives)
            .map(Tree::chain)
            .collect();
        assert!(
            readings.len() >= 2 && readings.contains(&truth),
            "{readings:?}"
        );
        let first = readings[0].clone();
        let wanted = readings.iter().find(|r| **r != first).unwrap().clone();

        for keep in [truth.clone(), wanted] {
            let judge = Keep(Some(keep.clone()));
            let settled = identify_discerning(
                &views,
                &observed,
                &catalog,
                &params,
                base,
                expect,
                Some(&judge),
            );
            assert_eq!(settled.tree.as_ref().unwrap().chain(), keep);
            assert!(settled.alternatives.is_empty());
            assert_eq!(
                settled.status,
                ChainStatus::Complete,
                "{:?}",
                settled.warnings
            );
            let joint = settled.refined.as_ref().unwrap().joints[1]
                .as_ref()
                .unwrap();
            assert!(joint.determined);
            if keep == truth {
                assert!((joint.angle - angles[1]).abs() < 1e-3, "{}", joint.angle);
            }
        }
        let none = Keep(None);
        let contradicted = identify_discerning(
            &views,
            &observed,
            &catalog,
            &params,
            base,
            expect,
            Some(&none),
        );
        assert_eq!(contradicted.status, ChainStatus::Ambiguous);
        assert_eq!(contradicted.alternatives.len(), plain.alternatives.len());
    }

    #[test]
    fn joints_where_two_readings_differ_are_those_of_the_differing_mount_and_its_parent() {
        let catalog = catalog();
        let tree = |chain: &str| {
            let (robot, ..) = seen(&catalog, chain, 0.0, 0.5);
            let n = robot.modules.len();
            Tree {
                robot,
                observed: (0..n).collect(),
                parent_edge: vec![None; n],
                base_rule: BaseRule::Requested,
                cost: 0.0,
            }
        };
        let (a, b) = (tree("I-T0-T0-A0-g0"), tree("I-T0-T90-A0-g0"));
        assert_eq!(readings_differ(&a, &b), vec![1, 2]);
        assert_eq!(differing_modules(&a, &b), vec![2]);
        assert!(readings_differ(&a, &a).is_empty());
    }
}
