//! Joint angles, then the whole chain at once: the base pose and every joint angle by
//! Levenberg–Marquardt over the reprojection error of every observed tag corner through the
//! kinematic model, with a standard deviation per joint from the solution's covariance.

use nalgebra::{DMatrix, DVector, Isometry3, UnitQuaternion, Vector3};

use super::ObservedModule;
use crate::camera::Camera;
use crate::model::Robot;
use crate::pipeline::pose::{TagObservation, perturb, residuals, rms, weighted_residuals};

/// Pixels: the floor on the corner noise used for the joint angles' σ.
const MIN_CORNER_SIGMA: f64 = 0.1;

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
}

#[derive(Debug, Clone)]
pub struct Refined {
    /// T_camera_base.
    pub base_pose: Isometry3<f64>,
    /// Per module of the robot; `None` for modules without a joint.
    pub joints: Vec<Option<JointEstimate>>,
    /// Per observed tag: (tag ID, module index in the robot, RMS of its corners, px).
    pub tag_rms: Vec<(u32, usize, f64)>,
    pub rms: f64,
    pub iterations: usize,
}

/// The twist of `rotation` about `axis`: the joint angle two observed link frames imply.
fn twist(rotation: &UnitQuaternion<f64>, axis: &Vector3<f64>) -> f64 {
    let axis = axis.normalize();
    let q = rotation.quaternion();
    2.0 * q.imag().dot(&axis).atan2(q.w)
}

fn wrap(angle: f64) -> f64 {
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
const RIVAL_CHI2: f64 = 9.0;

/// One tag corner set placed on a robot link.
struct Placed<'a> {
    module: usize,
    link: String,
    id: u32,
    tag: &'a TagObservation,
}

/// Refines `robot` (whose module `i` is `observed[of[i]]`) from first joint angles `start`.
pub fn refine(
    camera: &Camera,
    robot: &Robot,
    observed: &[ObservedModule],
    of: &[usize],
    start: &[(f64, AngleSource)],
    max_joint_sigma: f64,
) -> Refined {
    let n = robot.modules.len();
    let placed: Vec<Placed> = (0..n)
        .flat_map(|i| {
            observed[of[i]].links.iter().flat_map(move |(link, obs)| {
                obs.tags.iter().map(move |(id, tag)| Placed {
                    module: i,
                    link: link.clone(),
                    id: *id,
                    tag,
                })
            })
        })
        .collect();
    let angles: Vec<f64> = start.iter().map(|(a, _)| *a).collect();

    // The base pose from the best-observed link: T_cam_base = T_cam_link · T_base_link⁻¹.
    let kinematics = robot.forward(&angles);
    let anchor = (0..n)
        .flat_map(|i| {
            observed[of[i]]
                .links
                .iter()
                .map(move |(name, link)| (i, name, link))
        })
        .max_by_key(|(_, _, link)| link.tags.len());
    let base_pose = match anchor {
        Some((i, name, link)) => {
            link.pose
                * kinematics
                    .link(i, name)
                    .unwrap_or_else(Isometry3::identity)
                    .inverse()
        }
        None => Isometry3::identity(),
    };

    // Joints whose angle moves some observed tag; the others stay out of the solve.
    let joint_modules = robot.joint_modules();
    let mut free: Vec<usize> = Vec::new();
    for j in &joint_modules {
        let moves = {
            let mut moved = angles.clone();
            moved[*j] += 0.1;
            let a = robot.forward(&angles);
            let b = robot.forward(&moved);
            placed.iter().any(|p| {
                let (x, y) = (a.link(p.module, &p.link), b.link(p.module, &p.link));
                matches!((x, y), (Some(x), Some(y)) if (x.inverse() * y).rotation.angle() > 1e-6
                    || (x.translation.vector - y.translation.vector).norm() > 1e-9)
            })
        };
        if moves {
            free.push(*j);
        }
    }

    let model = |base: &Isometry3<f64>, angles: &[f64], weighted: bool| -> Vec<f64> {
        let k = robot.forward(angles);
        let mut out = Vec::with_capacity(placed.len() * 8);
        for p in &placed {
            let link = base
                * k.link(p.module, &p.link)
                    .unwrap_or_else(Isometry3::identity);
            if weighted {
                out.extend(weighted_residuals(camera, &link, &[p.tag]));
            } else {
                out.extend(residuals(camera, &link, &[p.tag]));
            }
        }
        out
    };
    let apply = |x: &DVector<f64>, base: &Isometry3<f64>, angles: &[f64]| {
        let b = perturb(base, &x.as_slice()[..6]);
        let mut a = angles.to_vec();
        for (k, j) in free.iter().enumerate() {
            a[*j] += x[6 + k];
        }
        (b, a)
    };
    let dim = 6 + free.len();
    let fill_jacobian =
        |base: &Isometry3<f64>, angles: &[f64], r: &DVector<f64>, j: &mut DMatrix<f64>| {
            for c in 0..dim {
                let h = if c < 3 {
                    1e-7
                } else if c < 6 {
                    1e-7 * base.translation.vector.norm().max(0.1)
                } else {
                    1e-7
                };
                let mut d = DVector::zeros(dim);
                d[c] = h;
                let (b, a) = apply(&d, base, angles);
                let rc = DVector::from_vec(model(&b, &a, true));
                j.set_column(c, &((rc - r) / h));
            }
        };
    // Levenberg–Marquardt from (base, angles): the solution, its residuals and cost.
    let solve = |mut base_pose: Isometry3<f64>, mut angles: Vec<f64>, iterations: &mut usize| {
        let mut r = DVector::from_vec(model(&base_pose, &angles, true));
        let mut cost = r.norm_squared();
        if r.is_empty() {
            return (base_pose, angles, r, cost);
        }
        let mut jacobian = DMatrix::<f64>::zeros(r.len(), dim);
        let mut lambda = 1e-3;
        for _ in 0..50 {
            *iterations += 1;
            fill_jacobian(&base_pose, &angles, &r, &mut jacobian);
            let jt_j = jacobian.transpose() * &jacobian;
            let jt_r = jacobian.transpose() * &r;
            let mut improved = false;
            for _ in 0..10 {
                let mut damped = jt_j.clone();
                for k in 0..dim {
                    damped[(k, k)] += lambda * jt_j[(k, k)].max(1e-9);
                }
                let Some(step) = damped.lu().solve(&(-&jt_r)) else {
                    break;
                };
                let (b, a) = apply(&step, &base_pose, &angles);
                let rc = DVector::from_vec(model(&b, &a, true));
                let c = rc.norm_squared();
                if c < cost {
                    let converged = cost - c < 1e-10 * cost.max(1e-12) || step.norm() < 1e-12;
                    base_pose = b;
                    angles = a;
                    r = rc;
                    cost = c;
                    lambda = (lambda / 3.0).max(1e-9);
                    improved = !converged;
                    break;
                }
                lambda *= 8.0;
            }
            if !improved {
                break;
            }
        }
        (base_pose, angles, r, cost)
    };
    let mut iterations = 0;
    let (mut base_pose, mut angles, mut r, mut cost) = solve(base_pose, angles, &mut iterations);

    // A first angle from a tag seen at a grazing angle can start in the wrong valley (the
    // tag's mirror pose). Scan each free joint over its range with everything else held; solve
    // again from every other valley the scan finds, keep the lowest solution, and remember how
    // close the runner-up came: a joint with two valleys of about the same cost is ambiguous.
    // Passes until none moves to another valley (a joint fixed late can let earlier ones find
    // theirs); the runner-ups of the last pass are those of the final solution.
    let mut rival: Vec<Option<f64>> = vec![None; n];
    for _ in 0..SCAN_PASSES {
        rival.iter_mut().for_each(|r| *r = None);
        let mut moved = false;
        for &j in &free {
            let Some(joint) = robot.modules[j].spec.joint.as_ref() else {
                continue;
            };
            // Each sample holds either the base or the anchor link where they are now, whichever
            // fits better (turning a joint before the anchor moves the base with it).
            let current = robot.forward(&angles);
            let samples: Vec<(f64, f64, Isometry3<f64>)> = (0..SCAN_SAMPLES)
                .map(|k| {
                    joint.lower + (joint.upper - joint.lower) * k as f64 / (SCAN_SAMPLES - 1) as f64
                })
                .map(|theta| {
                    let mut trial = angles.clone();
                    trial[j] = theta;
                    let mut bases = vec![base_pose];
                    if let Some((i, name, _)) = anchor
                        && let (Some(now), Some(then)) =
                            (current.link(i, name), robot.forward(&trial).link(i, name))
                    {
                        bases.push(base_pose * now * then.inverse());
                    }
                    bases
                        .into_iter()
                        .map(|b| {
                            let c: f64 = model(&b, &trial, true).iter().map(|v| v * v).sum();
                            (theta, c, b)
                        })
                        .min_by(|x, y| x.1.total_cmp(&y.1))
                        .expect("at least the held base")
                })
                .collect();
            let mut valleys: Vec<(f64, f64, Isometry3<f64>)> = (0..samples.len())
                .filter(|&k| {
                    let c = samples[k].1;
                    (k == 0 || samples[k - 1].1 >= c) && samples.get(k + 1).is_none_or(|s| s.1 >= c)
                })
                .map(|k| samples[k])
                .filter(|(theta, c, _)| {
                    wrap(theta - angles[j]).abs() > VALLEY_SEPARATION && *c < 2.0 * cost + 1.0
                })
                .collect();
            valleys.sort_by(|a, b| a.1.total_cmp(&b.1));
            for (theta, _, base) in valleys.into_iter().take(2) {
                let mut trial = angles.clone();
                trial[j] = theta;
                let (b, a, rr, cc) = solve(base, trial, &mut iterations);
                if wrap(a[j] - angles[j]).abs() <= VALLEY_SEPARATION {
                    continue;
                }
                let runner_up = if cc < cost {
                    let old = cost;
                    (base_pose, angles, r, cost) = (b, a, rr, cc);
                    moved = true;
                    old
                } else {
                    cc
                };
                rival[j] = Some(rival[j].map_or(runner_up, |v: f64| v.min(runner_up)));
            }
        }
        if !moved {
            break;
        }
    }

    // Covariance at the solution: s² (JᵀJ)⁻¹, with a tiny ridge so a direction the image does
    // not fix shows up as a huge σ instead of a failed inverse.
    let mut sigma: Vec<Option<f64>> = vec![None; n];
    let mut ambiguous = vec![false; n];
    if !r.is_empty() && r.len() > dim {
        let mut jacobian = DMatrix::<f64>::zeros(r.len(), dim);
        fill_jacobian(&base_pose, &angles, &r, &mut jacobian);
        let mut jt_j = jacobian.transpose() * &jacobian;
        let scale = (0..dim)
            .map(|k| jt_j[(k, k)])
            .fold(0.0, f64::max)
            .max(1e-12);
        for k in 0..dim {
            jt_j[(k, k)] += 1e-12 * scale;
        }
        // Corner noise is never below a tenth of a pixel, even on a perfect fit.
        let s2 = (cost / (r.len() - dim) as f64).max(MIN_CORNER_SIGMA * MIN_CORNER_SIGMA);
        // A second valley whose cost is within RIVAL_CHI2 of the best (in units of the
        // residual variance) explains the image about as well: the angle is not determined.
        for j in &free {
            if rival[*j].is_some_and(|c| (c - cost) / s2 < RIVAL_CHI2) {
                ambiguous[*j] = true;
            }
        }
        if let Some(inverse) = jt_j.clone().try_inverse() {
            for (k, j) in free.iter().enumerate() {
                let c = 6 + k;
                // Variance inflation: how much the other parameters can stand in for this one.
                // A joint that turns with the base (nothing seen before it) is not determined
                // however small the residuals.
                let inflation = inverse[(c, c)] * jt_j[(c, c)];
                let v = inverse[(c, c)] * s2;
                if inflation < 1e6 {
                    sigma[*j] = Some(v.max(0.0).sqrt());
                } else {
                    sigma[*j] = Some(f64::INFINITY);
                }
            }
        }
    }

    let plain = model(&base_pose, &angles, false);
    let tag_rms = placed
        .iter()
        .enumerate()
        .map(|(k, p)| (p.id, p.module, rms(&plain[k * 8..k * 8 + 8])))
        .collect();
    let joints = (0..n)
        .map(|i| {
            robot.modules[i].spec.joint.as_ref()?;
            let s = sigma[i];
            let determined =
                free.contains(&i) && !ambiguous[i] && s.is_some_and(|s| s <= max_joint_sigma);
            Some(JointEstimate {
                angle: wrap(angles[i]),
                sigma: s,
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
        base_pose,
        joints,
        tag_rms,
        rms: rms(&plain),
        iterations,
    }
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
