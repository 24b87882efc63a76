//! Joint angles, then the whole chain at once: the base pose, every joint angle and every
//! photo's camera pose but one by Levenberg–Marquardt over the reprojection error of every
//! observed tag corner of every photo through the kinematic model, with a standard deviation
//! per joint from the solution's covariance.

use std::cell::Cell;

use nalgebra::{Isometry3, UnitQuaternion, Vector3};

use super::{LinkTag, ObservedModule, ViewCamera};
use crate::least_squares::{self, Solution};
use crate::model::Robot;
use crate::model::kinematics::KinematicPlan;
use crate::pipeline::pose::{self, TagObservation, perturb, pose_difference_step, rms};

/// Pixels: the floor on the corner noise used for the joint angles' σ.
pub const MIN_CORNER_SIGMA: f64 = 0.1;

/// Where a joint angle's first estimate came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum AngleSource {
    /// Both links carry visible tags (an I type seen on both sides).
    TwoBundles,
    /// Solved with a neighbour's pose (the link beyond the joint shows no tag).
    Neighbour,
    /// Nothing in the image depends on it.
    None,
}

#[derive(Debug, Clone)]
pub struct JointEstimate {
    pub angle: f64,
    pub sigma: Option<f64>,
    pub determined: bool,
    pub source: AngleSource,
    /// The angle lies beyond the joint's limits by more than [`LIMIT_SIGMAS`] σ: the robot
    /// cannot stand so, so the reading is wrong (a connection or install direction misread)
    /// or the catalog's limits are not this module's. Never `determined`.
    pub beyond_limits: bool,
}

/// How many standard deviations past a joint's limit its refined angle may lie and still be
/// a reading of a joint at that limit (the noise of the corners, not the robot).
pub const LIMIT_SIGMAS: f64 = 3.0;

/// Whether `angle` (wrapped to (−π, π]) with standard deviation `sigma` lies past `joint`'s
/// limits by more than [`LIMIT_SIGMAS`] σ. A turn of a whole revolution is no turn: an angle
/// within the range a revolution round is within it. An angle the image does not fix (σ
/// infinite) says nothing of where the joint stands: it is not past them (the matings solve
/// such a joint within its limits, and it may rest on one).
pub fn beyond_limits(joint: &crate::catalog::Joint, angle: f64, sigma: Option<f64>) -> bool {
    if sigma.is_some_and(|s| !s.is_finite()) {
        return false;
    }
    // Rounding, where no σ gives slack: an angle solved onto a limit reads a hair past it.
    let slack = (LIMIT_SIGMAS * sigma.unwrap_or(0.0)).max(1e-9);
    within_turns(angle, joint.lower - slack, joint.upper + slack).is_none()
}

/// `angle` taken a whole revolution or two round, where that lies within `[lower, upper]`
/// (a turn of a whole revolution is no turn; a joint's range need not lie within ±π).
fn within_turns(angle: f64, lower: f64, upper: f64) -> Option<f64> {
    [0.0, -1.0, 1.0, -2.0, 2.0]
        .map(|n| angle + n * std::f64::consts::TAU)
        .into_iter()
        .find(|a| (lower..=upper).contains(a))
}

/// One observed tag's fit after refinement.
#[derive(Debug, Clone)]
pub struct TagFit {
    pub id: u32,
    /// The view (photo) it was seen in.
    pub view: usize,
    /// Module index in the robot.
    pub module: usize,
    /// RMS of its corners, pixels.
    pub rms: f64,
}

#[derive(Debug, Clone)]
pub struct Refined {
    /// T_reference_base.
    pub base_pose: Isometry3<f64>,
    /// Per view: T_view_reference after refinement (the views that see no tag of the robot,
    /// and the one held still, as they came).
    pub view_poses: Vec<Isometry3<f64>>,
    /// Per view: RMS of the robot's tag corners in it, pixels (`None` when it shows none).
    pub view_rms: Vec<Option<f64>>,
    /// Per module of the robot; `None` for modules without a joint.
    pub joints: Vec<Option<JointEstimate>>,
    pub tag_rms: Vec<TagFit>,
    pub rms: f64,
    pub iterations: usize,
    /// The solver's cost at the solution (weighted corner residuals squared and summed) and
    /// the corner variance it implies, px²: what another reading's fit is judged against.
    pub cost: f64,
    pub corner_variance: f64,
}

impl Refined {
    /// Whether the corners refute `other`, a reading of the same tags refined the same way:
    /// it fits them worse than this one by more than `RIVAL_CHI2` corner variances, and badly
    /// in itself (over `max_fit_rms`, where an answer is never `complete`). A reading that
    /// fits within that stays a reading: readings related by a symmetry the photos cannot
    /// break fit equally at their best, and one refinement stuck short of its best must not
    /// make the other look certain.
    pub fn refutes(&self, other: &Refined, max_fit_rms: f64) -> bool {
        (other.cost - self.cost) / self.corner_variance > RIVAL_CHI2 && other.rms > max_fit_rms
    }
}

/// The twist of `rotation` about `axis`: the joint angle two observed link frames imply.
fn twist(rotation: &UnitQuaternion<f64>, axis: &Vector3<f64>) -> f64 {
    let axis = axis.normalize();
    let q = rotation.quaternion();
    2.0 * q.imag().dot(&axis).atan2(q.w)
}

/// `angle` in (−π, π], radians.
pub fn wrap(angle: f64) -> f64 {
    let tau = std::f64::consts::TAU;
    let a = angle.rem_euclid(tau);
    if a > std::f64::consts::PI { a - tau } else { a }
}

/// Samples of the scan over each joint's range for other valleys of the cost.
const SCAN_SAMPLES: usize = 36;
const SCAN_PASSES: usize = 4;
/// Two solutions of a joint closer than this (radians) are one valley.
const VALLEY_SEPARATION: f64 = 0.2;
/// A runner-up valley within this many residual variances of the best makes the joint
/// ambiguous (about three standard deviations).
pub const RIVAL_CHI2: f64 = 9.0;
/// A chain has more parameters than a link and starts further off; it stops a little sooner
/// relative to its cost.
const CHAIN_SOLVER: least_squares::Settings = least_squares::Settings {
    max_iterations: 50,
    relative_tolerance: 1e-10,
    absolute_tolerance: 0.0,
    // A crawl ends sooner; the valley scan that follows looks for the better valley.
    stall: Some(least_squares::Stall {
        relative_gain: 1e-6,
        steps: 3,
    }),
};

/// The weight's scale of the first solve, pixels: wider than the worst start a registration
/// and the connections' first angles leave (a photo's tags a few pixels to a few tens off).
const WIDE_SCALE: f64 = 10.0;

/// One tag corner set placed on a robot link.
struct Placed<'a> {
    module: usize,
    /// Its link's number in the robot's `KinematicPlan`.
    link: usize,
    id: u32,
    view: usize,
    tag: &'a TagObservation,
    /// `pose::trust` of the tag, computed once.
    trust: f64,
}

/// The link with the most tags: its observed pose gives the base pose to start from, and the
/// valley scan can hold it still.
#[derive(Clone, Copy)]
struct Anchor {
    /// The link's number in the robot's `KinematicPlan`.
    link: usize,
    pose: Isometry3<f64>,
}

/// A point of the chain's parameter space: T_reference_base, every view's T_view_reference
/// and every module's joint angle.
#[derive(Debug, Clone)]
struct ChainState {
    base: Isometry3<f64>,
    views: Vec<Isometry3<f64>>,
    angles: Vec<f64>,
}

/// Which tags [`ChainProblem::residuals_reusing`] copies the residuals of.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kept {
    /// Those whose link is where it was (the same base, views and pose to the bit).
    Unmoved,
    /// Those whose link moved: a joint turned with the base moved so that a link beyond it
    /// stays where it was, which brings back every link beyond the joint (one body), to
    /// rounding; the others move with the base and are computed again.
    Moved,
}

/// The whole chain as one least-squares problem: the base pose (6 parameters), the pose of
/// every view but the one held still (6 each) and the free joint angles against every placed
/// tag corner, through the kinematic model.
struct ChainProblem<'a> {
    views: &'a [ViewCamera],
    robot: &'a Robot,
    plan: KinematicPlan,
    placed: Vec<Placed<'a>>,
    /// Views whose pose is solved for: all that see a placed tag but the first such one, which
    /// holds the frame still (the base and the views could otherwise all move together).
    free_views: Vec<usize>,
    /// Modules whose joint angle moves some observed tag; the others stay out of the solve.
    free: Vec<usize>,
    /// The scale of the residuals' weight, pixels (`pose::weigh_at_scale`): 1, but
    /// [`WIDE_SCALE`] for the first solve (`solve_graduated`).
    scale: Cell<f64>,
}

impl ChainProblem<'_> {
    /// Every placed tag's corner residuals at `state`, weighted as the solver sees them or
    /// plain (pixels).
    fn corner_residuals(&self, state: &ChainState, weighted: bool) -> Vec<f64> {
        let links = self.plan.forward(&state.angles);
        let mut out = Vec::with_capacity(self.placed.len() * 8);
        for p in &self.placed {
            self.push_tag(&mut out, state, &links[p.link], p, weighted);
        }
        out
    }

    /// The weighted residuals at `state` (links at `links`), copying from `earlier` the eight
    /// of every tag that `kept` says are where they were: `earlier` are the weighted residuals
    /// at links `then`. With [`Kept::Unmoved`], `earlier` has the same base and views as
    /// `state`, and a link whose pose comes out bit for bit the same has the same residuals,
    /// so this equals `corner_residuals(state, true)` exactly; it only skips recomputing them.
    /// With [`Kept::Moved`], see there.
    fn residuals_reusing(
        &self,
        state: &ChainState,
        links: &[Isometry3<f64>],
        then: &[Isometry3<f64>],
        earlier: &[f64],
        kept: Kept,
    ) -> Vec<f64> {
        let mut out = Vec::with_capacity(self.placed.len() * 8);
        for (t, p) in self.placed.iter().enumerate() {
            if (links[p.link] == then[p.link]) == (kept == Kept::Unmoved) {
                out.extend_from_slice(&earlier[t * 8..t * 8 + 8]);
            } else {
                self.push_tag(&mut out, state, &links[p.link], p, true);
            }
        }
        out
    }

    /// One placed tag's eight residuals at `state`, its link at `link` in the base frame.
    fn push_tag(
        &self,
        out: &mut Vec<f64>,
        state: &ChainState,
        link: &Isometry3<f64>,
        p: &Placed,
        weighted: bool,
    ) {
        let camera = &self.views[p.view].camera;
        let link = state.views[p.view] * state.base * link;
        let from = out.len();
        pose::push_residuals(out, camera, &link, p.tag);
        if weighted {
            pose::weigh_at_scale(&mut out[from..], p.trust, self.scale.get());
        }
    }

    /// Index of the first joint parameter.
    fn joints_from(&self) -> usize {
        6 + 6 * self.free_views.len()
    }

    fn cost(&self, state: &ChainState) -> f64 {
        self.corner_residuals(state, true)
            .iter()
            .map(|v| v * v)
            .sum()
    }

    /// [`solve`](Self::solve) first with the weight's scale at [`WIDE_SCALE`], then at 1 px
    /// from where that ends (graduated robustness). At 1 px a corner a few pixels off already
    /// costs as much as one a thousand off, so from a start where one photo's tags are ten
    /// pixels off (its registration, the first angles), the solver could move that photo's
    /// camera anywhere at no cost and fit the rest without it: a fit of hundreds of pixels in
    /// a chain whose every link fits to a pixel. At the wide scale those tags still pull.
    fn solve_graduated(&self, start: ChainState, iterations: &mut usize) -> Solution<ChainState> {
        self.scale.set(WIDE_SCALE);
        let wide = self.solve(start, iterations);
        self.scale.set(1.0);
        self.solve(wide.point, iterations)
    }

    /// Levenberg–Marquardt from `start`, counting the iterations into `iterations`.
    fn solve(&self, start: ChainState, iterations: &mut usize) -> Solution<ChainState> {
        let solution = least_squares::minimise(self, start, CHAIN_SOLVER);
        *iterations += solution.iterations;
        solution
    }
}

impl least_squares::Problem for ChainProblem<'_> {
    type Point = ChainState;

    fn dim(&self) -> usize {
        self.joints_from() + self.free.len()
    }

    fn residuals(&self, at: &ChainState) -> Vec<f64> {
        self.corner_residuals(at, true)
    }

    fn moved(&self, at: &ChainState, step: &[f64]) -> ChainState {
        let first_joint = self.joints_from();
        let mut angles = at.angles.clone();
        for (k, j) in self.free.iter().enumerate() {
            angles[*j] += step[first_joint + k];
        }
        let mut views = at.views.clone();
        for (k, v) in self.free_views.iter().enumerate() {
            views[*v] = perturb(&views[*v], &step[6 + 6 * k..12 + 6 * k]);
        }
        ChainState {
            base: perturb(&at.base, &step[..6]),
            views,
            angles,
        }
    }

    /// A joint's step moves only the links after it: every other tag's residuals are copied.
    fn residuals_moved_along(
        &self,
        at: &ChainState,
        moved: &ChainState,
        k: usize,
        r: &nalgebra::DVector<f64>,
    ) -> Vec<f64> {
        if k < self.joints_from() || moved.base != at.base || moved.views != at.views {
            return self.residuals(moved);
        }
        let then = self.plan.forward(&at.angles);
        let joint = self.free[k - self.joints_from()];
        let now = self.plan.forward_turning(&moved.angles, &then, &[joint]);
        self.residuals_reusing(moved, &now, &then, r.as_slice(), Kept::Unmoved)
    }

    fn difference_step(&self, at: &ChainState, k: usize) -> f64 {
        if k < 6 {
            pose_difference_step(&at.base, k)
        } else if k < self.joints_from() {
            let v = self.free_views[(k - 6) / 6];
            pose_difference_step(&at.views[v], (k - 6) % 6)
        } else {
            1e-7
        }
    }
}

/// Refines `robot` (whose module `i` is `observed[of[i]]`) from first joint angles `start`,
/// with the views' poses as registration left them.
pub fn refine(
    views: &[ViewCamera],
    robot: &Robot,
    observed: &[ObservedModule],
    of: &[usize],
    start: &[(f64, AngleSource)],
    max_joint_sigma: f64,
    max_view_rms: f64,
) -> Refined {
    let plan = KinematicPlan::new(robot);
    let placed = place_tags(&plan, observed, of);
    let angles: Vec<f64> = start.iter().map(|(a, _)| *a).collect();
    let anchor = anchor_link(&plan, observed, of);
    let base = base_from_anchor(&plan, &angles, anchor);
    let free = free_joints(robot, &plan, &placed, &angles);
    let mut seen: Vec<usize> = placed.iter().map(|p| p.view).collect();
    seen.sort_unstable();
    seen.dedup();
    let problem = ChainProblem {
        views,
        robot,
        plan,
        placed,
        free_views: seen.iter().skip(1).copied().collect(),
        free,
        scale: Cell::new(1.0),
    };
    let first = ChainState {
        base,
        views: views.iter().map(|v| v.from_reference).collect(),
        angles,
    };
    let mut iterations = 0;
    let first = settle_first_angles(&problem, anchor, first);
    let mut best = problem.solve_graduated(first, &mut iterations);
    place_views_again(&problem, &mut best, max_view_rms, &mut iterations);
    let rivals = scan_for_other_valleys(&problem, anchor, &mut best, &mut iterations);
    let (sigma, ambiguous) = joint_uncertainty(&problem, &best, &rivals);

    let plain = problem.corner_residuals(&best.point, false);
    let tag_rms: Vec<TagFit> = problem
        .placed
        .iter()
        .enumerate()
        .map(|(k, p)| TagFit {
            id: p.id,
            view: p.view,
            module: p.module,
            rms: rms(&plain[k * 8..k * 8 + 8]),
        })
        .collect();
    let view_rms = (0..views.len())
        .map(|v| {
            let corners: Vec<f64> = problem
                .placed
                .iter()
                .enumerate()
                .filter(|(_, p)| p.view == v)
                .flat_map(|(k, _)| plain[k * 8..k * 8 + 8].iter().copied())
                .collect();
            (!corners.is_empty()).then(|| rms(&corners))
        })
        .collect();
    let free = &problem.free;
    let joints = (0..robot.modules.len())
        .map(|i| {
            let joint = robot.modules[i].spec.joint.as_ref()?;
            let s = sigma[i];
            let angle = wrap(best.point.angles[i]);
            let beyond = free.contains(&i) && beyond_limits(joint, angle, s);
            let determined = free.contains(&i)
                && !ambiguous[i]
                && !beyond
                && s.is_some_and(|s| s <= max_joint_sigma);
            Some(JointEstimate {
                angle,
                sigma: s,
                beyond_limits: beyond,
                determined,
                source: if free.contains(&i) {
                    start[i].1
                } else {
                    AngleSource::None
                },
            })
        })
        .collect();
    Refined {
        base_pose: best.point.base,
        view_poses: best.point.views.clone(),
        view_rms,
        joints,
        tag_rms,
        rms: rms(&plain),
        iterations,
        cost: best.cost,
        corner_variance: corner_variance(&best, least_squares::Problem::dim(&problem)),
    }
}

/// Every observed tag on the robot module it belongs to.
fn place_tags<'a>(
    plan: &KinematicPlan,
    observed: &'a [ObservedModule],
    of: &[usize],
) -> Vec<Placed<'a>> {
    of.iter()
        .enumerate()
        .flat_map(|(i, o)| {
            observed[*o].links.iter().flat_map(move |(name, obs)| {
                // The observed module is of the robot module's type: its links are the plan's.
                let link = plan
                    .link_index(i, name)
                    .expect("a link of the module's type");
                obs.tags.iter().map(move |t: &LinkTag| Placed {
                    module: i,
                    link,
                    id: t.id,
                    view: t.view,
                    tag: &t.observation,
                    trust: pose::trust(&t.observation),
                })
            })
        })
        .collect()
}

/// The observed link with the most tags (the last of equals).
fn anchor_link(plan: &KinematicPlan, observed: &[ObservedModule], of: &[usize]) -> Option<Anchor> {
    of.iter()
        .enumerate()
        .flat_map(|(i, o)| {
            observed[*o]
                .links
                .iter()
                .map(move |(name, link)| (i, name, link))
        })
        .max_by_key(|(_, _, link)| link.tags.len())
        .map(|(module, name, observation)| Anchor {
            link: plan
                .link_index(module, name)
                .expect("a link of the module's type"),
            pose: observation.pose,
        })
}

/// The base pose the anchor's observed pose implies: T_cam_base = T_cam_link · T_base_link⁻¹.
fn base_from_anchor(
    plan: &KinematicPlan,
    angles: &[f64],
    anchor: Option<Anchor>,
) -> Isometry3<f64> {
    let Some(anchor) = anchor else {
        return Isometry3::identity();
    };
    anchor.pose * plan.forward(angles)[anchor.link].inverse()
}

/// The joints whose angle moves some placed tag.
fn free_joints(
    robot: &Robot,
    plan: &KinematicPlan,
    placed: &[Placed],
    angles: &[f64],
) -> Vec<usize> {
    let now = plan.forward(angles);
    robot
        .joint_modules()
        .into_iter()
        .filter(|j| {
            let mut moved = angles.to_vec();
            moved[*j] += 0.1;
            let then = plan.forward(&moved);
            placed.iter().any(|p| {
                let (x, y) = (now[p.link], then[p.link]);
                (x.inverse() * y).rotation.angle() > 1e-6
                    || (x.translation.vector - y.translation.vector).norm() > 1e-9
            })
        })
        .collect()
}

/// Before the first solve, each free joint in turn moves to the cheapest point of its scan
/// where that fits better than its first angle. A first angle read from a tag's mirror pose
/// starts in another valley of the cost, where the solver crawls for its whole budget (a
/// 15-module tree: 50 iterations to a cost twenty times the truth's); moved first, it solves
/// in a few. The scan after the solve still looks for every other valley.
fn settle_first_angles(
    problem: &ChainProblem,
    anchor: Option<Anchor>,
    mut state: ChainState,
) -> ChainState {
    let mut cost = problem.cost(&state);
    for &j in &problem.free {
        let Some(joint) = problem.robot.modules[j].spec.joint.as_ref() else {
            continue;
        };
        if let Some((valley, c)) = scan_joint(problem, anchor, &state, j, joint, None)
            .into_iter()
            .next()
            && c < cost
        {
            (state, cost) = (valley, c);
        }
    }
    state
}

/// Every photo whose tags the solved chain fits worse than `max_view_rms` (RMS, pixels) gets
/// its camera placed again from its own tags at that chain: from where it is and from each of
/// its tags' two poses (a lone tag's mirror pose can have put the photo in the wrong valley,
/// from which the solve, moving every photo at once, does not climb out). The chain is solved
/// again from there and kept only if it costs less. The photo that holds the frame still is
/// placed again by moving the base and every other camera with it.
fn place_views_again(
    problem: &ChainProblem,
    best: &mut Solution<ChainState>,
    max_view_rms: f64,
    iterations: &mut usize,
) {
    let state = &best.point;
    let plain = problem.corner_residuals(state, false);
    let links = problem.plan.forward(&state.angles);
    let held = problem.placed.iter().map(|p| p.view).min();
    // Camera from base (T_view_base) per photo placed again.
    let mut placed_again: Vec<(usize, Isometry3<f64>)> = Vec::new();
    for view in 0..problem.views.len() {
        let mine: Vec<usize> = (0..problem.placed.len())
            .filter(|&k| problem.placed[k].view == view)
            .collect();
        let corners: Vec<f64> = mine
            .iter()
            .flat_map(|&k| plain[k * 8..k * 8 + 8].iter().copied())
            .collect();
        if corners.is_empty() || rms(&corners) <= max_view_rms {
            continue;
        }
        let camera = &problem.views[view].camera;
        // The photo's tags with their slots in the base frame (T_base_tag).
        let in_base: Vec<TagObservation> = mine
            .iter()
            .map(|&k| {
                let p = &problem.placed[k];
                TagObservation {
                    slot: links[p.link] * p.tag.slot,
                    ..p.tag.clone()
                }
            })
            .collect();
        let tags: Vec<&TagObservation> = in_base.iter().collect();
        let now = state.views[view] * state.base;
        let starts = std::iter::once(now).chain(in_base.iter().flat_map(|t| {
            pose::tag_poses(camera, &t.corners, t.size)
                .map(|two| [two.best, two.other].map(|at| at * t.slot.inverse()))
                .into_iter()
                .flatten()
        }));
        let cost = |at: &Isometry3<f64>| -> f64 {
            pose::weighted_residuals(camera, at, &tags)
                .iter()
                .map(|r| r * r)
                .sum()
        };
        let here = cost(&now);
        let Some((again, c)) = starts
            .map(|start| pose::refine(camera, start, &tags).0)
            .map(|at| (at, cost(&at)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
        else {
            continue;
        };
        if c < here {
            placed_again.push((view, again));
        }
    }
    if placed_again.is_empty() {
        return;
    }
    let mut start = state.clone();
    // The held photo first: base and every other camera move together, so each other photo
    // keeps its camera relative to the robot.
    if let Some(&(view, again)) = placed_again.iter().find(|(v, _)| Some(*v) == held) {
        let shift = start.views[view].inverse() * again * start.base.inverse();
        start.base = shift * start.base;
        for (v, pose) in start.views.iter_mut().enumerate() {
            if v != view {
                *pose *= shift.inverse();
            }
        }
    }
    for &(view, again) in placed_again.iter().filter(|(v, _)| Some(*v) != held) {
        start.views[view] = again * start.base.inverse();
    }
    let other = problem.solve_graduated(start, iterations);
    if other.cost < best.cost {
        *best = other;
    }
}

/// A first angle from a tag seen at a grazing angle can start in the wrong valley (the tag's
/// mirror pose). Scans each free joint over its range with everything else held; solves again
/// from every other valley the scan finds, keeps the lowest solution in `best`, and returns per
/// module the cost of the runner-up valley: a joint with two valleys of about the same cost is
/// ambiguous. Passes until none moves to another valley (a joint fixed late can let earlier
/// ones find theirs); the runner-ups of the last pass are those of the final solution.
fn scan_for_other_valleys(
    problem: &ChainProblem,
    anchor: Option<Anchor>,
    best: &mut Solution<ChainState>,
    iterations: &mut usize,
) -> Vec<Option<f64>> {
    let robot = problem.robot;
    let mut rival: Vec<Option<f64>> = vec![None; robot.modules.len()];
    for _ in 0..SCAN_PASSES {
        rival.iter_mut().for_each(|r| *r = None);
        let mut moved = false;
        let sweeps: Vec<(usize, Option<(usize, f64)>)> = problem
            .free
            .iter()
            .map(|&j| (j, None))
            .chain(
                coaxial_pairs(problem, &best.point.angles)
                    .into_iter()
                    .map(|(j, k, sign)| (j, Some((k, sign)))),
            )
            .collect();
        for (j, partner) in sweeps {
            let Some(joint) = robot.modules[j].spec.joint.as_ref() else {
                continue;
            };
            let here = best.point.clone();
            let mut valleys: Vec<ChainState> =
                scan_joint(problem, anchor, &here, j, joint, partner)
                    .into_iter()
                    .filter(|(state, c)| {
                        wrap(state.angles[j] - here.angles[j]).abs() > VALLEY_SEPARATION
                            && *c < 2.0 * best.cost + 1.0
                    })
                    .map(|(state, _)| state)
                    .collect::<Vec<_>>();
            valleys.truncate(2);
            for valley in valleys {
                // From the best solution so far (a first valley may have replaced it), with
                // this joint and the base where the valley has them.
                let mut angles = best.point.angles.clone();
                angles[j] = valley.angles[j];
                if let Some((k, _)) = partner {
                    angles[k] = valley.angles[k];
                }
                let start = ChainState {
                    base: valley.base,
                    views: valley.views,
                    angles,
                };
                let other = problem.solve(start, iterations);
                let current = best.point.angles[j];
                if wrap(other.point.angles[j] - current).abs() <= VALLEY_SEPARATION {
                    continue;
                }
                let runner_up = if other.cost < best.cost {
                    moved = true;
                    std::mem::replace(best, other).cost
                } else {
                    other.cost
                };
                for m in std::iter::once(j).chain(partner.map(|(k, _)| k)) {
                    rival[m] = Some(rival[m].map_or(runner_up, |v: f64| v.min(runner_up)));
                }
            }
        }
        if !moved {
            break;
        }
    }
    rival
}

/// Pairs of free joints, a module and its child, that turn about one axis line (two I
/// modules in a row): turning the first by δ and the second by ∓δ (the sign returned) moves
/// only the link between them, a valley no scan of one joint alone reaches (each such scan
/// moves everything beyond it too). Found numerically: the child's far link stays put.
fn coaxial_pairs(problem: &ChainProblem, angles: &[f64]) -> Vec<(usize, usize, f64)> {
    let robot = problem.robot;
    let before = problem.plan.forward(angles);
    let mut out = Vec::new();
    for &k in &problem.free {
        let (Some(mount), Some(far)) = (&robot.modules[k].mount, problem.plan.far_link(k)) else {
            continue;
        };
        let j = mount.parent;
        if !problem.free.contains(&j) {
            continue;
        }
        for sign in [1.0, -1.0] {
            let mut turned = angles.to_vec();
            turned[j] += COAXIAL_PROBE;
            turned[k] -= sign * COAXIAL_PROBE;
            let after = problem.plan.forward(&turned)[far];
            let still = (after.translation.vector - before[far].translation.vector).norm() < 1e-9
                && after.rotation.angle_to(&before[far].rotation) < 1e-9;
            if still {
                out.push((j, k, sign));
            }
        }
    }
    out
}

/// The turn (radians) `coaxial_pairs` probes with.
const COAXIAL_PROBE: f64 = 0.5;

/// The local minima of the cost over joint `j`'s range from `here` (everything else held, or
/// with `partner` = (k, sign) joint k turned by −sign times j's turn, within its limits),
/// cheapest first. Each sample holds either the base or the anchor link where they are now,
/// whichever fits better (turning a joint before the anchor moves the base with it).
fn scan_joint(
    problem: &ChainProblem,
    anchor: Option<Anchor>,
    here: &ChainState,
    j: usize,
    joint: &crate::catalog::Joint,
    partner: Option<(usize, f64)>,
) -> Vec<(ChainState, f64)> {
    let current = problem.plan.forward(&here.angles);
    let at_here = problem.corner_residuals(here, true);
    let turned: Vec<usize> = std::iter::once(j).chain(partner.map(|(k, _)| k)).collect();
    let sum_of_squares = |r: Vec<f64>| r.iter().map(|v| v * v).sum::<f64>();
    let samples: Vec<(ChainState, f64)> = (0..SCAN_SAMPLES)
        .map(|k| joint.lower + (joint.upper - joint.lower) * k as f64 / (SCAN_SAMPLES - 1) as f64)
        .map(|theta| {
            let mut angles = here.angles.clone();
            angles[j] = theta;
            if let Some((k, sign)) = partner {
                // A turn of a whole revolution is no turn: the partner's angle is taken
                // where its range holds it, whichever revolution that is.
                let turned = here.angles[k] - sign * (theta - here.angles[j]);
                let limits = problem.robot.modules[k].spec.joint.as_ref();
                let Some(within) = limits.and_then(|l| within_turns(turned, l.lower, l.upper))
                else {
                    return (here.clone(), f64::INFINITY);
                };
                angles[k] = within;
            }
            let links = problem.plan.forward_turning(&angles, &current, &turned);
            // The base held: the links before the joint keep their residuals.
            let held = ChainState {
                base: here.base,
                views: here.views.clone(),
                angles: angles.clone(),
            };
            let cost = sum_of_squares(problem.residuals_reusing(
                &held,
                &links,
                &current,
                &at_here,
                Kept::Unmoved,
            ));
            let mut best = (held, cost);
            // Or the anchor link held, where turning the joint moves it (and the base with it).
            if let Some(anchor) = anchor
                && current[anchor.link] != links[anchor.link]
            {
                let (now, then) = (current[anchor.link], links[anchor.link]);
                let state = ChainState {
                    base: here.base * now * then.inverse(),
                    views: here.views.clone(),
                    angles,
                };
                // One joint turned moves everything beyond it as one body, the anchor with
                // it: held where the anchor was, those links are back where they were (to
                // rounding), and only the ones before the joint move, with the base. A
                // partner turned too moves the links between the two otherwise than the rest.
                let c = match partner {
                    None => sum_of_squares(problem.residuals_reusing(
                        &state,
                        &links,
                        &current,
                        &at_here,
                        Kept::Moved,
                    )),
                    Some(_) => problem.cost(&state),
                };
                // Every test that refines a chain checks that the bodies were one (to rounding).
                debug_assert!(
                    (c - problem.cost(&state)).abs() <= 1e-9 * (1.0 + c),
                    "module {j}'s scan, the anchor held: {c} against {}",
                    problem.cost(&state)
                );
                if c < best.1 {
                    best = (state, c);
                }
            }
            best
        })
        .collect();
    let mut valleys: Vec<(ChainState, f64)> = (0..samples.len())
        .filter(|&k| {
            let c = samples[k].1;
            (k == 0 || samples[k - 1].1 >= c) && samples.get(k + 1).is_none_or(|s| s.1 >= c)
        })
        .map(|k| samples[k].clone())
        .collect();
    valleys.sort_by(|a, b| a.1.total_cmp(&b.1));
    valleys
}

/// The corner variance a solution's residuals imply, px² (never below a tenth of a pixel
/// squared, even on a perfect fit).
fn corner_variance(best: &Solution<ChainState>, dim: usize) -> f64 {
    let dof = best.residuals.len().saturating_sub(dim).max(1);
    (best.cost / dof as f64).max(MIN_CORNER_SIGMA * MIN_CORNER_SIGMA)
}

/// Per module: the joint angle's standard deviation from the covariance at the solution,
/// s² (JᵀJ)⁻¹ (with a tiny ridge, so a direction the image does not fix shows up as a huge σ
/// instead of a failed inverse), and whether a rival valley makes it ambiguous.
fn joint_uncertainty(
    problem: &ChainProblem,
    best: &Solution<ChainState>,
    rival: &[Option<f64>],
) -> (Vec<Option<f64>>, Vec<bool>) {
    let n = problem.robot.modules.len();
    let mut sigma: Vec<Option<f64>> = vec![None; n];
    let mut ambiguous = vec![false; n];
    let dim = least_squares::Problem::dim(problem);
    let r = &best.residuals;
    if r.is_empty() || r.len() <= dim {
        return (sigma, ambiguous);
    }
    let jacobian = least_squares::jacobian(problem, &best.point, r);
    let mut jt_j = jacobian.transpose() * &jacobian;
    let scale = (0..dim)
        .map(|k| jt_j[(k, k)])
        .fold(0.0, f64::max)
        .max(1e-12);
    for k in 0..dim {
        jt_j[(k, k)] += 1e-12 * scale;
    }
    let s2 = corner_variance(best, dim);
    // A second valley whose cost is within RIVAL_CHI2 of the best (in units of the residual
    // variance) explains the image about as well: the angle is not determined.
    for j in &problem.free {
        if rival[*j].is_some_and(|c| (c - best.cost) / s2 < RIVAL_CHI2) {
            ambiguous[*j] = true;
        }
    }
    if let Some(inverse) = jt_j.clone().try_inverse() {
        for (k, j) in problem.free.iter().enumerate() {
            let c = problem.joints_from() + k;
            // Variance inflation: how much the other parameters can stand in for this one. A
            // joint that turns with the base (nothing seen before it) is not determined however
            // small the residuals.
            let inflation = inverse[(c, c)] * jt_j[(c, c)];
            let v = inverse[(c, c)] * s2;
            sigma[*j] = Some(if inflation < 1e6 {
                v.max(0.0).sqrt()
            } else {
                f64::INFINITY
            });
        }
    }
    (sigma, ambiguous)
}

/// First joint angles for each module of `robot`: from its two tag bundles when both links
/// are seen, else from the connection that left it free, else 0 (nothing tells).
pub fn first_angles(
    robot: &Robot,
    observed: &[ObservedModule],
    of: &[usize],
    from_connections: &[Option<f64>],
) -> Vec<(f64, AngleSource)> {
    (0..robot.modules.len())
        .map(|i| {
            let module = &observed[of[i]];
            let Some(joint) = module.spec.joint.as_ref() else {
                return (0.0, AngleSource::None);
            };
            if let (Some(p), Some(c)) = (
                module.links.get(&joint.parent),
                module.links.get(&joint.child),
            ) {
                let relative = p.pose.rotation.inverse() * c.pose.rotation;
                return (
                    twist(&relative, &joint.axis_vector()),
                    AngleSource::TwoBundles,
                );
            }
            match from_connections[i] {
                Some(theta) => (theta, AngleSource::Neighbour),
                None => (0.0, AngleSource::None),
            }
        })
        .collect()
}
