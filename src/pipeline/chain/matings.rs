//! Candidate connections between pairs of detected modules, each with its Eq. 3 cost.
//!
//! A connection joins flange `fa` of module `a` to flange `fb` of module `b` at a connection
//! angle `c`. Read with `a` as the parent, `a`'s flange is its port (`P`) and `b`'s is its
//! attach frame (`A`), and `T_P_A = Rz(c)` (docs/kinematics.md). The cost compares the two
//! sides in the camera frame, `X = T_cam_P · Rz(c)` against `Y = T_cam_A`:
//!
//!   F = w_o² ‖R_X − R_Y‖² + w_t² ‖t_X − t_Y‖²      (Eq. 3, W with w_o on R, w_t on t)
//!
//! with `w_o = 1/(√2·σ_r)` and `w_t = 1/σ_t`, so F ≈ (rotation error/σ_r)² + (offset/σ_t)².
//! Read the other way round (`b` as the parent) the angle and the cost come out the same, so a
//! connection has no direction until the tree is oriented.
//!
//! When a flange sits on a link the image does not show (the far link of a joint module whose
//! tags are all on the other link), the module's joint angle is free: it is solved for within
//! the joint limits, which is how a T module's angle comes from its neighbours (Eq. 4).

use std::collections::HashMap;

use nalgebra::{Isometry3, Matrix3, Translation3, Unit, UnitQuaternion, Vector3};
use serde::Serialize;

use super::{ChainParams, ObservedLink, ObservedModule};
use crate::catalog::{InterfaceSize, ModuleTypeSpec};
use crate::model::kinematics::connection_rotation;

/// A mounting flange of a module type: its input (index 0) or one of its outputs.
#[derive(Debug, Clone)]
pub struct Flange {
    pub name: String,
    pub is_input: bool,
    pub link: String,
    /// The flange frame in its link's frame, as the catalog writes it.
    pub pose: Isometry3<f64>,
    pub size: String,
}

pub fn flanges(spec: &ModuleTypeSpec) -> Vec<Flange> {
    let mut out = vec![Flange {
        name: "input".into(),
        is_input: true,
        link: spec.input.link.clone(),
        pose: spec.input.origin.isometry(),
        size: spec.input.size.clone(),
    }];
    out.extend(spec.outputs.iter().map(|o| Flange {
        name: o.name.clone(),
        is_input: false,
        link: o.link.clone(),
        pose: o.origin.isometry(),
        size: o.size.clone(),
    }));
    out
}

/// The farthest any flange is from the module's link origin, metres. Joint rotations keep it
/// (the link frames share their origin on the axis), so it bounds Eq. 1 for every angle.
pub fn reach(spec: &ModuleTypeSpec) -> f64 {
    flanges(spec)
        .iter()
        .map(|f| f.pose.translation.vector.norm())
        .fold(0.0, f64::max)
}

/// A candidate connection. `a < b`; the angle is in degrees, canonical.
#[derive(Debug, Clone, Serialize)]
pub struct Mating {
    pub a: usize,
    pub flange_a: usize,
    pub b: usize,
    pub flange_b: usize,
    pub angle: i32,
    pub cost: f64,
    /// The joint angle of `a` (or `b`) this connection implies, where the image leaves it free.
    pub theta_a: Option<f64>,
    pub theta_b: Option<f64>,
}

impl Mating {
    /// The flange this connection uses on `module`, if it involves it.
    pub fn flange_of(&self, module: usize) -> Option<usize> {
        if module == self.a {
            Some(self.flange_a)
        } else if module == self.b {
            Some(self.flange_b)
        } else {
            None
        }
    }

    pub fn other(&self, module: usize) -> usize {
        if module == self.a { self.b } else { self.a }
    }

    pub fn theta_of(&self, module: usize) -> Option<f64> {
        if module == self.a {
            self.theta_a
        } else {
            self.theta_b
        }
    }
}

/// Half a turn about x (docs/kinematics.md: how a flange faces the other way along the chain).
fn flip() -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::identity(),
        UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI),
    )
}

/// A flange frame in the camera frame, possibly through the module's (free) joint.
struct FlangeView {
    /// T_camera_observedlink.
    near: Isometry3<f64>,
    /// The joint between the observed link and the flange's link: axis in the observed
    /// link's frame (sign folded in) and limits.
    joint: Option<(Unit<Vector3<f64>>, f64, f64)>,
    /// The flange frame (port or attach) on its link.
    far: Isometry3<f64>,
    /// The photo whose own view of the link this is; `None` for all photos fused. Two flanges
    /// are compared in one photo's view (whatever error placed that photo cancels out, Eq. 3
    /// being unchanged when both frames move together), or both fused.
    photo: Option<usize>,
}

impl FlangeView {
    fn at(&self, theta: f64) -> Isometry3<f64> {
        match &self.joint {
            None => self.near * self.far,
            Some((axis, _, _)) => {
                let turn = Isometry3::from_parts(
                    Translation3::identity(),
                    UnitQuaternion::from_axis_angle(axis, theta),
                );
                self.near * turn * self.far
            }
        }
    }

    fn bounds(&self) -> Option<(f64, f64)> {
        self.joint.as_ref().map(|(_, lo, hi)| (*lo, *hi))
    }
}

/// How `flange` of `module` looks from the camera; `as_port` picks the frame the connection
/// uses (the port frame of a parent, the attach frame of a child). One view per pose of the
/// observed link (two when its tag's mirror pose fits about as well), as all photos put it
/// (`photo: None`) and, with several photos, as each photo alone put it.
fn views(module: &ObservedModule, flange: &Flange, as_port: bool) -> Vec<FlangeView> {
    let mut all = Vec::new();
    let mut photos: Vec<Option<usize>> = vec![None];
    photos.extend(
        module
            .links
            .values()
            .flat_map(|l| l.seen.iter().map(|s| Some(s.view))),
    );
    photos.sort_unstable();
    photos.dedup();
    for photo in photos {
        for alternative in [false, true] {
            all.extend(view(module, flange, as_port, photo, alternative));
        }
    }
    all
}

fn view(
    module: &ObservedModule,
    flange: &Flange,
    as_port: bool,
    photo: Option<usize>,
    alternative: bool,
) -> Option<FlangeView> {
    let pose_of = |link: &ObservedLink| {
        let (pose, mirror) = match photo {
            None => (link.pose, link.alternative),
            Some(v) => {
                let seen = link.seen.iter().find(|s| s.view == v)?;
                (seen.pose, seen.alternative)
            }
        };
        if alternative { mirror } else { Some(pose) }
    };
    // A port at the input, or an attach frame at an output, faces the other way.
    let frame = if as_port == flange.is_input {
        flange.pose * flip()
    } else {
        flange.pose
    };
    if let Some(link) = module.links.get(&flange.link) {
        return Some(FlangeView {
            near: pose_of(link)?,
            joint: None,
            far: frame,
            photo,
        });
    }
    let joint = module.spec.joint.as_ref()?;
    // T_parent_child(θ) = Rot(axis, θ): from the child link, the parent is Rot(−axis, θ).
    let (observed, axis) = if flange.link == joint.child {
        (&joint.parent, joint.axis_vector())
    } else {
        (&joint.child, -joint.axis_vector())
    };
    let near = pose_of(module.links.get(observed)?)?;
    Some(FlangeView {
        near,
        joint: Some((Unit::new_normalize(axis), joint.lower, joint.upper)),
        far: frame,
        photo,
    })
}

/// Eq. 3 between two frames, with rotation and position tolerances.
pub fn mismatch(x: &Isometry3<f64>, y: &Isometry3<f64>, sigma_r: f64, sigma_t: f64) -> f64 {
    Frame::of(x).mismatch(&Frame::of(y), sigma_r, sigma_t)
}

/// A frame as Eq. 3 reads it: rotation matrix and translation.
struct Frame {
    rotation: Matrix3<f64>,
    translation: Vector3<f64>,
}

impl Frame {
    fn of(pose: &Isometry3<f64>) -> Self {
        Frame {
            rotation: pose.rotation.to_rotation_matrix().into_inner(),
            translation: pose.translation.vector,
        }
    }

    fn mismatch(&self, other: &Frame, sigma_r: f64, sigma_t: f64) -> f64 {
        let rotation = (self.rotation - other.rotation).norm_squared();
        let offset = (self.translation - other.translation).norm_squared();
        rotation / (2.0 * sigma_r * sigma_r) + offset / (sigma_t * sigma_t)
    }
}

/// The grid spacing for one free angle, or for two.
fn grid_step(dimensions: usize) -> f64 {
    if dimensions == 1 {
        1f64.to_radians()
    } else {
        4f64.to_radians()
    }
}

/// Evenly spaced angles over `(lo, hi)`, ends included, at most `step` apart.
fn axis_points((lo, hi): (f64, f64), step: f64) -> Vec<f64> {
    let n = ((hi - lo) / step).ceil().max(1.0) as usize;
    (0..=n)
        .map(|k| lo + (hi - lo) * k as f64 / n as f64)
        .collect()
}

/// The cheapest reading of a connection of `va` to `vb` at `rz` over the free joint angles
/// (`bounds`: `va`'s, then `vb`'s): a grid, then a pattern search from the best grid point.
/// Hand-written because it is a few lines and the cost is a smooth, cheap, low-dimensional
/// trigonometric function with several minima, where a grid start matters more than the
/// local method. The grid separates: each of its frames depends on one side's angle alone, so
/// each is computed once per grid value and the grid compares them.
fn cheapest_reading(
    va: &FlangeView,
    vb: &FlangeView,
    rz: &Isometry3<f64>,
    bounds: &[(f64, f64)],
    sigma_r: f64,
    sigma_t: f64,
) -> (Vec<f64>, f64) {
    let split = |t: &[f64]| {
        let mut it = t.iter().copied();
        let ta = va.joint.as_ref().map(|_| it.next().unwrap_or(0.0));
        let tb = vb.joint.as_ref().map(|_| it.next().unwrap_or(0.0));
        (ta.unwrap_or(0.0), tb.unwrap_or(0.0))
    };
    let cost_at = |t: &[f64]| {
        let (ta, tb) = split(t);
        mismatch(&(va.at(ta) * rz), &vb.at(tb), sigma_r, sigma_t)
    };
    if bounds.is_empty() {
        return (Vec::new(), cost_at(&[]));
    }
    let step = grid_step(bounds.len());
    let grid = |view: &FlangeView| {
        view.bounds()
            .map_or_else(|| vec![0.0], |b| axis_points(b, step))
    };
    let (grid_a, grid_b) = (grid(va), grid(vb));
    let frames_a: Vec<Frame> = grid_a
        .iter()
        .map(|&t| Frame::of(&(va.at(t) * rz)))
        .collect();
    let frames_b: Vec<Frame> = grid_b.iter().map(|&t| Frame::of(&vb.at(t))).collect();
    let mut best = (vec![0.0; bounds.len()], f64::INFINITY);
    for (x, frame_a) in grid_a.iter().zip(&frames_a) {
        for (y, frame_b) in grid_b.iter().zip(&frames_b) {
            let v = frame_a.mismatch(frame_b, sigma_r, sigma_t);
            if v < best.1 {
                let point = [va.joint.as_ref().map(|_| *x), vb.joint.as_ref().map(|_| *y)];
                best = (point.into_iter().flatten().collect(), v);
            }
        }
    }
    let (mut x, mut value) = best;
    let mut h = step;
    while h > 1e-7 {
        let mut improved = false;
        for d in 0..x.len() {
            for sign in [-1.0, 1.0] {
                let mut trial = x.clone();
                trial[d] = (trial[d] + sign * h).clamp(bounds[d].0, bounds[d].1);
                let v = cost_at(&trial);
                if v < value {
                    x = trial;
                    value = v;
                    improved = true;
                }
            }
        }
        if !improved {
            h /= 2.0;
        }
    }
    (x, value)
}

/// The closest any reading of a pair came to fitting, for explaining why a module stayed
/// unattached.
#[derive(Debug, Clone, Copy)]
pub struct Nearest {
    pub other: usize,
    pub cost: f64,
}

/// Every connection between nearby modules whose cost is within `max_edge_cost`, cheapest
/// first; and per module, the cheapest reading of any pair at all.
pub fn candidates(
    modules: &[ObservedModule],
    sizes: &HashMap<String, InterfaceSize>,
    params: &ChainParams,
) -> (Vec<Mating>, Vec<Option<Nearest>>) {
    let mut out = Vec::new();
    let mut nearest: Vec<Option<Nearest>> = vec![None; modules.len()];
    let all_flanges: Vec<Vec<Flange>> = modules.iter().map(|m| flanges(&m.spec)).collect();
    for a in 0..modules.len() {
        for b in a + 1..modules.len() {
            let (ma, mb) = (&modules[a], &modules[b]);
            let distance = (ma.origin() - mb.origin()).norm();
            // Eq. 1, per pair: the two reaches bound how far apart connected modules can be.
            if distance > reach(&ma.spec) + reach(&mb.spec) + params.neighbour_slack {
                continue;
            }
            let depth = (ma.depth() + mb.depth()) / 2.0;
            let sigma_t =
                (params.translation_tolerance * depth.abs()).max(params.min_translation_tolerance);
            for (fa, flange_a) in all_flanges[a].iter().enumerate() {
                for (fb, flange_b) in all_flanges[b].iter().enumerate() {
                    if flange_a.size != flange_b.size {
                        continue;
                    }
                    let Some(size) = sizes.get(&flange_a.size) else {
                        continue;
                    };
                    let (views_a, views_b) =
                        (views(ma, flange_a, true), views(mb, flange_b, false));
                    let (Some(va), Some(vb)) = (views_a.first(), views_b.first()) else {
                        continue;
                    };
                    let bounds: Vec<(f64, f64)> =
                        va.bounds().into_iter().chain(vb.bounds()).collect();
                    let split = |t: &[f64]| {
                        let mut it = t.iter().copied();
                        let ta = va.joint.as_ref().map(|_| it.next().unwrap_or(0.0));
                        let tb = vb.joint.as_ref().map(|_| it.next().unwrap_or(0.0));
                        (ta, tb)
                    };
                    for angle in size.allowed_angles() {
                        let rz = connection_rotation(angle);
                        // The best over the poses each observed link may have.
                        let (theta, cost) = views_a
                            .iter()
                            .flat_map(|va| {
                                views_b
                                    .iter()
                                    .filter(move |vb| vb.photo == va.photo)
                                    .map(move |vb| (va, vb))
                            })
                            .map(|(va, vb)| {
                                cheapest_reading(
                                    va,
                                    vb,
                                    &rz,
                                    &bounds,
                                    params.rotation_tolerance,
                                    sigma_t,
                                )
                            })
                            .min_by(|x, y| x.1.total_cmp(&y.1))
                            .expect("one view each at least");
                        for (me, other) in [(a, b), (b, a)] {
                            if nearest[me].is_none_or(|n| cost < n.cost) {
                                nearest[me] = Some(Nearest { other, cost });
                            }
                        }
                        if cost <= params.max_edge_cost {
                            let (theta_a, theta_b) = split(&theta);
                            out.push(Mating {
                                a,
                                flange_a: fa,
                                b,
                                flange_b: fb,
                                angle,
                                cost,
                                theta_a,
                                theta_b,
                            });
                        }
                    }
                }
            }
        }
    }
    out.sort_by(|x, y| x.cost.total_cmp(&y.cost));
    (out, nearest)
}
