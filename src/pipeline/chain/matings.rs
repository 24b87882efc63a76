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

use nalgebra::{Isometry3, Matrix3, Matrix6, Translation3, Unit, UnitQuaternion, Vector3};
use serde::Serialize;

use super::{ChainParams, ObservedLink, ObservedModule, ViewCamera};
use crate::catalog::{InterfaceSize, ModuleTypeSpec};
use crate::model::kinematics::connection_rotation;
use crate::pipeline::pose;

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
    /// How well the observed link's corners fix this frame.
    spread: Spread,
}

/// How far a flange frame may be off for the corners that placed it: one standard deviation,
/// along its worst direction, of its rotation (radians) and of its origin's position (metres).
/// Zero where the corners leave a direction free (the fixed tolerances alone apply then).
#[derive(Debug, Clone, Copy, Default)]
struct Spread {
    rotation: f64,
    position: f64,
}

impl Spread {
    /// From the covariance of the observed link's pose (T_reference_link, `perturb`'s
    /// parameters) for a flange whose origin sits at `offset` from the link's origin, in the
    /// reference frame: a rotation δ of the link moves that origin by δ × offset.
    fn of(covariance: &Matrix6<f64>, offset: &Vector3<f64>) -> Self {
        let rotation = covariance.fixed_view::<3, 3>(0, 0).into_owned();
        let mut lever = nalgebra::Matrix3x6::zeros();
        lever
            .fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(-offset.cross_matrix()));
        lever
            .fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&Matrix3::identity());
        let position = lever * covariance * lever.transpose();
        let largest = |m: Matrix3<f64>| m.symmetric_eigenvalues().max().max(0.0).sqrt();
        Spread {
            rotation: largest(rotation),
            position: largest(position),
        }
    }
}

/// The covariance of `link`'s pose `at` (T_reference_link) from the corners of its tags in
/// `photo` (all photos when `None`), each through its own photo's camera, for corner errors
/// of the detector's σ or, where wider, of the corners' own scatter about `at`.
fn link_covariance(
    cameras: &[ViewCamera],
    link: &ObservedLink,
    photo: Option<usize>,
    at: &Isometry3<f64>,
    params: &ChainParams,
) -> Option<Matrix6<f64>> {
    let tags: Vec<_> = link
        .tags
        .iter()
        .filter(|t| photo.is_none_or(|v| t.view == v))
        .filter_map(|t| Some((cameras.get(t.view)?, t)))
        .collect();
    if tags.is_empty() {
        return None;
    }
    let residuals = |pose: &Isometry3<f64>| {
        let mut out = Vec::with_capacity(tags.len() * 8);
        for (camera, tag) in &tags {
            let from = out.len();
            pose::push_residuals(
                &mut out,
                &camera.camera,
                &(camera.from_reference * pose),
                &tag.observation,
            );
            let weight = pose::trust(&tag.observation).sqrt();
            out[from..].iter_mut().for_each(|r| *r *= weight);
        }
        out
    };
    // The corners' own scatter about the pose where it is wider than the detector's error: a
    // tag partly hidden behind the next module, or smeared, has corners pixels off, and the
    // pose is only as sure as they are (σ² estimated from the residuals, n − 6 degrees of
    // freedom). With the detector's σ alone such a link's flange counted as fixed to a degree
    // or two, and its true connection was refused. Never wider than `max_fit_rms`: corners
    // that far from their pose mean it is misread (or the tag moved), and no tolerance should
    // let such a link connect anywhere.
    let fitted = residuals(at);
    let freedom = fitted.len().saturating_sub(6);
    let scatter = if freedom == 0 {
        0.0
    } else {
        (fitted.iter().map(|r| r * r).sum::<f64>() / freedom as f64).sqrt()
    };
    let sigma = params.corner_sigma.max(scatter.min(params.max_fit_rms));
    pose::covariance(residuals, at, &fitted, sigma)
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
fn views(
    module: &ObservedModule,
    covariances: &Covariances,
    flange: &Flange,
    as_port: bool,
) -> Vec<FlangeView> {
    let mut all = Vec::new();
    for photo in photos_of(module) {
        for alternative in [false, true] {
            all.extend(view(
                module,
                covariances,
                flange,
                as_port,
                photo,
                alternative,
            ));
        }
    }
    all
}

/// The photos a module's links are seen in, `None` (all fused) first.
fn photos_of(module: &ObservedModule) -> Vec<Option<usize>> {
    let mut photos: Vec<Option<usize>> = vec![None];
    photos.extend(
        module
            .links
            .values()
            .flat_map(|l| l.seen.iter().map(|s| Some(s.view))),
    );
    photos.sort_unstable();
    photos.dedup();
    photos
}

/// A link's pose in one photo (`None`: all fused), or its mirror pose there.
fn pose_in(link: &ObservedLink, photo: Option<usize>, alternative: bool) -> Option<Isometry3<f64>> {
    let (pose, mirror) = match photo {
        None => (link.pose, link.alternative),
        Some(v) => {
            let seen = link.seen.iter().find(|s| s.view == v)?;
            (seen.pose, seen.alternative)
        }
    };
    if alternative { mirror } else { Some(pose) }
}

/// One module's link pose covariances, by (link, photo, mirror pose or not): every flange
/// of the link shares them.
type Covariances<'a> = HashMap<(&'a str, Option<usize>, bool), Matrix6<f64>>;

fn covariances<'a>(
    cameras: &[ViewCamera],
    module: &'a ObservedModule,
    params: &ChainParams,
) -> Covariances<'a> {
    let mut out = HashMap::new();
    for (name, link) in &module.links {
        for photo in photos_of(module) {
            for alternative in [false, true] {
                let covariance = pose_in(link, photo, alternative)
                    .and_then(|at| link_covariance(cameras, link, photo, &at, params));
                if let Some(c) = covariance {
                    out.insert((name.as_str(), photo, alternative), c);
                }
            }
        }
    }
    out
}

fn view(
    module: &ObservedModule,
    covariances: &Covariances,
    flange: &Flange,
    as_port: bool,
    photo: Option<usize>,
    alternative: bool,
) -> Option<FlangeView> {
    // A port at the input, or an attach frame at an output, faces the other way.
    let frame = if as_port == flange.is_input {
        flange.pose * flip()
    } else {
        flange.pose
    };
    // The flange origin's offset from the link origin, in the reference frame (with a free
    // joint, at angle 0: a turn about the axis keeps its length, which is what matters most).
    let spread = |link: &str, near: &Isometry3<f64>| {
        covariances
            .get(&(link, photo, alternative))
            .map(|c| Spread::of(c, &(near.rotation * frame.translation.vector)))
            .unwrap_or_default()
    };
    if let Some(link) = module.links.get(&flange.link) {
        let near = pose_in(link, photo, alternative)?;
        return Some(FlangeView {
            near,
            joint: None,
            far: frame,
            photo,
            spread: spread(&flange.link, &near),
        });
    }
    let joint = module.spec.joint.as_ref()?;
    // T_parent_child(θ) = Rot(axis, θ): from the child link, the parent is Rot(−axis, θ).
    let (observed, axis) = if flange.link == joint.child {
        (&joint.parent, joint.axis_vector())
    } else {
        (&joint.child, -joint.axis_vector())
    };
    let near = pose_in(module.links.get(observed)?, photo, alternative)?;
    Some(FlangeView {
        near,
        joint: Some((Unit::new_normalize(axis), joint.lower, joint.upper)),
        far: frame,
        photo,
        spread: spread(observed, &near),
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

/// The grid spacing over the first free angle when there are two; each grid point's second
/// angle is exact, and the best point is refined.
const GRID_STEP_DEGREES: f64 = 1.0;

/// Evenly spaced angles over `(lo, hi)`, ends included, at most `step` apart.
fn axis_points((lo, hi): (f64, f64), step: f64) -> Vec<f64> {
    let n = ((hi - lo) / step).ceil().max(1.0) as usize;
    (0..=n)
        .map(|k| lo + (hi - lo) * k as f64 / n as f64)
        .collect()
}

/// The angles a sinusoid is read at: f(θ) = c₀ + c₁ cos θ + c₂ sin θ from f(0), f(π/2), f(π).
const QUARTERS: [f64; 3] = [0.0, std::f64::consts::FRAC_PI_2, std::f64::consts::PI];

fn sinusoid([f0, f90, f180]: [f64; 3]) -> [f64; 3] {
    let c0 = (f0 + f180) / 2.0;
    [c0, (f0 - f180) / 2.0, f90 - c0]
}

/// Where c₀ + c₁ cos θ + c₂ sin θ is least over `[lo, hi]`, and its value there: the
/// sinusoid's one minimum per turn, at θ* = atan2(−c₂, −c₁), if a turn of it falls in the
/// range, else the better end.
fn sinusoid_min([c0, c1, c2]: [f64; 3], (lo, hi): (f64, f64)) -> (f64, f64) {
    let value = |t: f64| c0 + c1 * t.cos() + c2 * t.sin();
    let mut best = [lo, hi]
        .map(|t| (t, value(t)))
        .into_iter()
        .min_by(|x, y| x.1.total_cmp(&y.1))
        .expect("two ends");
    let star = lo + ((-c2).atan2(-c1) - lo).rem_euclid(std::f64::consts::TAU);
    if star <= hi && value(star) < best.1 {
        best = (star, value(star));
    }
    best
}

/// The cheapest reading of a connection of `va` to `vb` at `rz` over the free joint angles
/// within their limits (the angles returned: `va`'s, then `vb`'s, for the sides with one).
///
/// The cost has a closed form in the angles. A flange turned by θ about its joint has every
/// frame entry linear in (1, cos θ, sin θ) (Rodrigues), and in Eq. 3's squared distances the
/// squares of one side's entries sum to a constant (a rotation's Frobenius norm is √3; a
/// point turned about an axis through its link's origin keeps its distance from it), so the
/// cost is u(θa)ᵀ M v(θb) with u = (1, cos θa, sin θa), v likewise and M 3×3, read off the
/// cost at three angles a side. One free angle: a sinusoid, least in closed form. Two: for
/// each θa the best θb is closed form, θa by a grid and a pattern search. Hand-written: no
/// crate minimises this, and it is a few lines.
fn cheapest_reading(
    va: &FlangeView,
    vb: &FlangeView,
    rz: &Isometry3<f64>,
    sigma_r: f64,
    sigma_t: f64,
) -> (Vec<f64>, f64) {
    let cost = |ta: f64, tb: f64| mismatch(&(va.at(ta) * rz), &vb.at(tb), sigma_r, sigma_t);
    match (va.bounds(), vb.bounds()) {
        (None, None) => (Vec::new(), cost(0.0, 0.0)),
        (Some(range), None) => {
            let (t, _) = sinusoid_min(sinusoid(QUARTERS.map(|t| cost(t, 0.0))), range);
            (vec![t], cost(t, 0.0))
        }
        (None, Some(range)) => {
            let (t, _) = sinusoid_min(sinusoid(QUARTERS.map(|t| cost(0.0, t))), range);
            (vec![t], cost(0.0, t))
        }
        (Some(range_a), Some(range_b)) => {
            // Row i: the coefficients in θb at θa = QUARTERS[i]; then each coefficient's own
            // sinusoid in θa.
            let rows = QUARTERS.map(|ta| sinusoid(QUARTERS.map(|tb| cost(ta, tb))));
            let m = [0, 1, 2].map(|k| sinusoid(rows.map(|row| row[k])));
            let in_b = |ta: f64| {
                let (c, s) = (ta.cos(), ta.sin());
                m.map(|[c0, c1, c2]| c0 + c1 * c + c2 * s)
            };
            let best_b = |ta: f64| sinusoid_min(in_b(ta), range_b);
            let step = GRID_STEP_DEGREES.to_radians();
            let (mut ta, mut value) = axis_points(range_a, step)
                .into_iter()
                .map(|t| (t, best_b(t).1))
                .min_by(|x, y| x.1.total_cmp(&y.1))
                .expect("a grid point at least");
            let mut h = step;
            while h > 1e-9 {
                let mut improved = false;
                for sign in [-1.0, 1.0] {
                    let trial = (ta + sign * h).clamp(range_a.0, range_a.1);
                    let v = best_b(trial).1;
                    if v < value {
                        (ta, value) = (trial, v);
                        improved = true;
                    }
                }
                if !improved {
                    h /= 2.0;
                }
            }
            let tb = best_b(ta).0;
            (vec![ta, tb], cost(ta, tb))
        }
    }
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
///
/// Eq. 3's tolerances are per pair: the fixed ones (`rotation_tolerance`, and
/// `translation_tolerance` of the depth), or where the two flanges' own spreads (from their
/// links' pose covariances) add up to more, those: a small tag seen from afar fixes its link's
/// rotation to tens of degrees, not to 4°.
pub fn candidates(
    cameras: &[ViewCamera],
    modules: &[ObservedModule],
    sizes: &HashMap<String, InterfaceSize>,
    params: &ChainParams,
) -> (Vec<Mating>, Vec<Option<Nearest>>) {
    let mut out = Vec::new();
    let mut nearest: Vec<Option<Nearest>> = vec![None; modules.len()];
    let all_flanges: Vec<Vec<Flange>> = modules.iter().map(|m| flanges(&m.spec)).collect();
    let all_covariances: Vec<Covariances> = modules
        .iter()
        .map(|m| covariances(cameras, m, params))
        .collect();
    // Per module and flange: its views as a parent's port and as a child's attach frame.
    let flange_views = |as_port: bool| -> Vec<Vec<Vec<FlangeView>>> {
        modules
            .iter()
            .zip(&all_flanges)
            .zip(&all_covariances)
            .map(|((m, fs), covariances)| {
                fs.iter()
                    .map(|f| views(m, covariances, f, as_port))
                    .collect()
            })
            .collect()
    };
    let (ports, attaches) = (flange_views(true), flange_views(false));
    // The widest position spread of any flange view of each module, for Eq. 1's bound.
    let widest: Vec<f64> = (0..modules.len())
        .map(|m| {
            ports[m]
                .iter()
                .chain(&attaches[m])
                .flatten()
                .map(|v| v.spread.position)
                .fold(0.0, f64::max)
        })
        .collect();
    for a in 0..modules.len() {
        for b in a + 1..modules.len() {
            let (ma, mb) = (&modules[a], &modules[b]);
            let depth = (ma.depth() + mb.depth()) / 2.0;
            let fixed_t =
                (params.translation_tolerance * depth.abs()).max(params.min_translation_tolerance);
            let sigma_t = |va: &FlangeView, vb: &FlangeView| {
                fixed_t.max(va.spread.position.hypot(vb.spread.position))
            };
            let sigma_r = |va: &FlangeView, vb: &FlangeView| {
                params
                    .rotation_tolerance
                    .max(va.spread.rotation.hypot(vb.spread.rotation))
            };
            // Eq. 1, per pair: the two reaches bound how far apart connected modules can be,
            // plus the flange offset a connection within `max_edge_cost` may have (its
            // position term alone is offset²/σ_t², σ_t at most the widest the pair's views
            // allow). Without that term a true connection seen from afar, where single-tag
            // poses are centimetres off in depth, was never tried.
            let within = reach(&ma.spec)
                + reach(&mb.spec)
                + params.neighbour_slack
                + params.max_edge_cost.sqrt() * fixed_t.max(widest[a].hypot(widest[b]));
            if (ma.origin() - mb.origin()).norm() > within {
                continue;
            }
            for (fa, flange_a) in all_flanges[a].iter().enumerate() {
                for (fb, flange_b) in all_flanges[b].iter().enumerate() {
                    if flange_a.size != flange_b.size {
                        continue;
                    }
                    let Some(size) = sizes.get(&flange_a.size) else {
                        continue;
                    };
                    let (views_a, views_b) = (&ports[a][fa], &attaches[b][fb]);
                    let (Some(va), Some(vb)) = (views_a.first(), views_b.first()) else {
                        continue;
                    };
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
                                cheapest_reading(va, vb, &rz, sigma_r(va, vb), sigma_t(va, vb))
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

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng as Random;

    fn random_pose(random: &mut Random) -> Isometry3<f64> {
        let mut v = || random.random_range(-1.0..1.0);
        Isometry3::new(
            Vector3::new(v() * 0.1, v() * 0.1, v() * 0.1 + 0.5),
            Vector3::new(v() * 3.0, v() * 3.0, v() * 3.0),
        )
    }

    fn random_view(random: &mut Random, free: bool) -> FlangeView {
        let near = random_pose(random);
        let far = random_pose(random);
        let joint = free.then(|| {
            let axis = Unit::new_normalize(Vector3::new(
                random.random_range(-1.0..1.0),
                random.random_range(-1.0..1.0),
                random.random_range(-1.0..1.0),
            ));
            let lo = random.random_range(-4.0..0.0);
            (axis, lo, lo + random.random_range(0.5..6.0))
        });
        FlangeView {
            near,
            joint,
            far,
            photo: None,
            spread: Spread::default(),
        }
    }

    /// The closed form is never beaten by a dense search over the same ranges, and the
    /// structure it rests on (the cost is u(θa)ᵀ M v(θb)) holds at random angles.
    #[test]
    fn the_cheapest_reading_is_the_least_cost_over_the_free_angles() {
        let mut random = Random::seed_from_u64(11);
        for case in 0..60 {
            let (free_a, free_b) = (case % 3 != 1, case % 3 != 0);
            let (va, vb) = (
                random_view(&mut random, free_a),
                random_view(&mut random, free_b),
            );
            let rz = connection_rotation(90 * (case % 4));
            let (sigma_r, sigma_t) = (0.05, 0.01);
            let bounds: Vec<(f64, f64)> = va.bounds().into_iter().chain(vb.bounds()).collect();
            let (theta, found) = cheapest_reading(&va, &vb, &rz, sigma_r, sigma_t);
            assert_eq!(theta.len(), bounds.len());
            for (t, (lo, hi)) in theta.iter().zip(&bounds) {
                assert!(
                    (lo..=hi).contains(&t),
                    "case {case}: {t} outside [{lo}, {hi}]"
                );
            }
            let cost = |ta: f64, tb: f64| mismatch(&(va.at(ta) * rz), &vb.at(tb), sigma_r, sigma_t);
            let grid = |view: &FlangeView, n: usize| {
                view.bounds().map_or_else(
                    || vec![0.0],
                    |(lo, hi)| {
                        (0..=n)
                            .map(|k| lo + (hi - lo) * k as f64 / n as f64)
                            .collect()
                    },
                )
            };
            let n = if free_a && free_b { 400 } else { 20_000 };
            let mut dense = f64::INFINITY;
            for ta in grid(&va, n) {
                for tb in grid(&vb, n) {
                    dense = dense.min(cost(ta, tb));
                }
            }
            assert!(
                found <= dense + 1e-9 * dense.max(1.0),
                "case {case}: closed form {found} against a dense search {dense}"
            );
        }
    }
}
