//! Pose: each tag's pose with both solutions of the planar ambiguity, and each rigid link's
//! pose from all its visible tags at once (Levenberg–Marquardt on the reprojection error of
//! every corner through the full camera model, distortion included).

use nalgebra::{
    Isometry3, Matrix2, Matrix3, Matrix6, Point2, Point3, Rotation3, SMatrix, SVector,
    Translation3, UnitQuaternion, Vector2, Vector3,
};

use crate::camera::Camera;
use crate::least_squares;
use crate::render::square_corners;

/// One tag seen on a link: its detected corners and where it sits on the link.
#[derive(Debug, Clone)]
pub struct TagObservation {
    pub corners: [[f64; 2]; 4],
    /// Edge of the black square, metres.
    pub size: f64,
    /// The slot's pose on the link (T_link_tag).
    pub slot: Isometry3<f64>,
}

/// The two poses of a single tag that explain its corners (T_camera_tag), best first.
#[derive(Debug, Clone)]
pub struct TagPoses {
    pub best: Isometry3<f64>,
    pub best_rms: f64,
    pub other: Isometry3<f64>,
    pub other_rms: f64,
}

#[derive(Debug, Clone)]
pub struct LinkPose {
    /// T_camera_link.
    pub pose: Isometry3<f64>,
    /// Reprojection RMS over every corner used, pixels.
    pub rms: f64,
    /// Per observation: RMS of its corners under `pose`, pixels.
    pub tag_rms: Vec<f64>,
    /// Indices of the observations left out because they disagree with the rest.
    pub outliers: Vec<usize>,
    /// A clearly different pose explains the corners nearly as well.
    pub ambiguous: bool,
    /// The RMS of that other pose, when ambiguous.
    pub alternative_rms: Option<f64>,
    /// That other pose (T_camera_link), when ambiguous: the chain search tries it too.
    pub alternative: Option<Isometry3<f64>>,
}

/// A tag whose corners are this far (RMS, pixels) from the link's pose, and several times
/// worse than the link's typical tag, disagrees with its link.
const OUTLIER_RMS: f64 = 3.0;
/// Two solutions whose rotations differ by less than this are the same solution.
const DISTINCT_ANGLE: f64 = 0.09;

/// How much a tag's corners can be trusted: 1 for a square seen face-on, falling toward 0 as
/// it is seen edge-on (the detector's corners degrade with foreshortening).
fn compactness(corners: &[[f64; 2]; 4]) -> f64 {
    let area = (0..4)
        .map(|k| corners[k][0] * corners[(k + 1) % 4][1] - corners[(k + 1) % 4][0] * corners[k][1])
        .sum::<f64>()
        .abs()
        / 2.0;
    let mean_edge = (0..4)
        .map(|k| {
            (corners[k][0] - corners[(k + 1) % 4][0]).hypot(corners[k][1] - corners[(k + 1) % 4][1])
        })
        .sum::<f64>()
        / 4.0;
    if mean_edge <= 0.0 {
        0.0
    } else {
        (area / (mean_edge * mean_edge)).clamp(0.0, 1.0)
    }
}

/// Residuals weighted for the solver: foreshortened tags count less, and a Cauchy weight
/// (scale 1 px) keeps a few bad corners from pulling the pose.
pub fn weighted_residuals(
    camera: &Camera,
    pose: &Isometry3<f64>,
    tags: &[&TagObservation],
) -> Vec<f64> {
    let trusts: Vec<f64> = tags.iter().map(|t| trust(t)).collect();
    residuals_weighted_by(camera, pose, tags, &trusts)
}

/// [`weighted_residuals`] with each tag's [`trust`] given.
fn residuals_weighted_by(
    camera: &Camera,
    pose: &Isometry3<f64>,
    tags: &[&TagObservation],
    trusts: &[f64],
) -> Vec<f64> {
    let mut out = Vec::with_capacity(tags.len() * 8);
    for (tag, &trust) in tags.iter().zip(trusts) {
        let from = out.len();
        push_residuals(&mut out, camera, pose, tag);
        weigh(&mut out[from..], trust);
    }
    out
}

/// How far a tag's corners are trusted (squared compactness: thin, edge-on quads less).
pub fn trust(tag: &TagObservation) -> f64 {
    compactness(&tag.corners).powi(2)
}

/// Scales one tag's eight residuals by sqrt(w), w = trust / (1 + e²) per corner, which makes
/// a residual's square the Cauchy cost's local weight. A corner behind the camera keeps its
/// full residual: weighted down it would cost no more than a corner a few pixels off, and a
/// solver could step a whole photo's camera behind its tags (a flat plateau it never leaves).
pub fn weigh(residuals: &mut [f64], trust: f64) {
    weigh_at_scale(residuals, trust, 1.0);
}

/// [`weigh`] with the weight's scale `scale` pixels instead of 1: w = trust / (1 + e²/scale²),
/// so a corner's cost levels off at trust · scale² once it is a few `scale` off.
pub fn weigh_at_scale(residuals: &mut [f64], trust: f64, scale: f64) {
    let inverse_square = 1.0 / (scale * scale);
    for corner in residuals.chunks_exact_mut(2) {
        if corner[0] == BEHIND_CAMERA && corner[1] == BEHIND_CAMERA {
            continue;
        }
        let e2 = corner[0] * corner[0] + corner[1] * corner[1];
        let w = (trust / (1.0 + e2 * inverse_square)).sqrt();
        corner[0] *= w;
        corner[1] *= w;
    }
}

/// The residual of each coordinate of a corner behind the camera, pixels: far beyond any
/// real one, so no solver step that puts a corner there is taken.
pub const BEHIND_CAMERA: f64 = 1e4;

/// Residuals of every corner of `tags` under `pose` (T_camera_link); far ones for points
/// behind the camera, so the solver backs away from them.
pub fn residuals(camera: &Camera, pose: &Isometry3<f64>, tags: &[&TagObservation]) -> Vec<f64> {
    let mut out = Vec::with_capacity(tags.len() * 8);
    for tag in tags {
        push_residuals(&mut out, camera, pose, tag);
    }
    out
}

/// One tag's eight corner residuals under `pose`, appended to `out`.
pub fn push_residuals(
    out: &mut Vec<f64>,
    camera: &Camera,
    pose: &Isometry3<f64>,
    tag: &TagObservation,
) {
    let slot = pose * tag.slot;
    // Each corner of `square_corners` (in the slot's plane) from two columns of the slot's
    // rotation: the chain's scans project them tens of thousands of times a photo, and a
    // rotation of each corner by the quaternion costs more.
    let rotation = slot.rotation.to_rotation_matrix();
    let (x, y) = (rotation.matrix().column(0), rotation.matrix().column(1));
    let origin = slot.translation.vector;
    for (k, c) in square_corners(tag.size).iter().enumerate() {
        match camera.project(&Point3::from(origin + (x * c.x + y * c.y))) {
            Some(p) => {
                out.push(p.x - tag.corners[k][0]);
                out.push(p.y - tag.corners[k][1]);
            }
            None => {
                out.push(BEHIND_CAMERA);
                out.push(BEHIND_CAMERA);
            }
        }
    }
}

/// RMS over corners of an (x, y) residual list, pixels.
pub fn rms(r: &[f64]) -> f64 {
    if r.is_empty() {
        0.0
    } else {
        (r.iter().map(|v| v * v).sum::<f64>() / (r.len() / 2) as f64).sqrt()
    }
}

/// A pose moved by `d` = (rotation vector applied on the left, translation), the first six
/// entries of `d`.
pub fn perturb(pose: &Isometry3<f64>, d: &[f64]) -> Isometry3<f64> {
    let rotation = UnitQuaternion::from_scaled_axis(Vector3::new(d[0], d[1], d[2])) * pose.rotation;
    Isometry3::from_parts(
        Translation3::from(pose.translation.vector + Vector3::new(d[3], d[4], d[5])),
        rotation,
    )
}

/// One link's pose as a least-squares problem: the 6 pose parameters (left rotation
/// perturbation, translation) against the weighted residuals of its tags' corners.
struct PoseProblem<'a> {
    camera: &'a Camera,
    tags: &'a [&'a TagObservation],
    /// Each tag's [`trust`], computed once rather than at every evaluation.
    trusts: Vec<f64>,
}

impl least_squares::Problem for PoseProblem<'_> {
    type Point = Isometry3<f64>;

    fn dim(&self) -> usize {
        6
    }

    fn residuals(&self, at: &Isometry3<f64>) -> Vec<f64> {
        residuals_weighted_by(self.camera, at, self.tags, &self.trusts)
    }

    fn moved(&self, at: &Isometry3<f64>, step: &[f64]) -> Isometry3<f64> {
        perturb(at, step)
    }

    fn difference_step(&self, at: &Isometry3<f64>, k: usize) -> f64 {
        pose_difference_step(at, k)
    }
}

/// The forward-difference step for parameter `k` of `perturb`: radians for the rotation,
/// metres scaled with the distance for the translation.
pub fn pose_difference_step(pose: &Isometry3<f64>, k: usize) -> f64 {
    if k < 3 {
        1e-7
    } else {
        1e-7 * pose.translation.vector.norm().max(0.1)
    }
}

/// The covariance of a pose's six `perturb` parameters that its corners fix, for independent
/// corner errors of `corner_sigma` px: σ²(JᵀJ)⁻¹, J the forward-difference Jacobian of
/// `residuals` at `at` (weighted as the solve weighs them, so edge-on tags count for less),
/// `r0` being those at `at` (a caller that has them need not evaluate them again). `None`
/// when the corners leave some direction free.
pub fn covariance(
    residuals: impl Fn(&Isometry3<f64>) -> Vec<f64>,
    at: &Isometry3<f64>,
    r0: &[f64],
    corner_sigma: f64,
) -> Option<Matrix6<f64>> {
    let mut jacobian = nalgebra::DMatrix::zeros(r0.len(), 6);
    for k in 0..6 {
        let h = pose_difference_step(at, k);
        let mut step = [0.0; 6];
        step[k] = h;
        let r = residuals(&perturb(at, &step));
        for (row, (a, b)) in r.iter().zip(r0).enumerate() {
            jacobian[(row, k)] = (a - b) / h;
        }
    }
    let information: Matrix6<f64> = (jacobian.transpose() * &jacobian)
        .fixed_view::<6, 6>(0, 0)
        .into_owned();
    information
        .try_inverse()
        .map(|inverse| inverse * (corner_sigma * corner_sigma))
        .filter(|c| c.iter().all(|v| v.is_finite()))
}

/// When the pose solver stops; a single link converges in a handful of iterations.
const POSE_SOLVER: least_squares::Settings = least_squares::Settings {
    max_iterations: 60,
    relative_tolerance: 1e-12,
    absolute_tolerance: 1e-6,
    stall: None,
};

/// The pose (T_camera_link) that best explains `tags`' corners from `start`, and the plain RMS
/// of its corners, pixels (the solver works on the weighted residuals).
pub fn refine(
    camera: &Camera,
    start: Isometry3<f64>,
    tags: &[&TagObservation],
) -> (Isometry3<f64>, f64) {
    let problem = PoseProblem {
        camera,
        tags,
        trusts: tags.iter().map(|t| trust(t)).collect(),
    };
    let pose = least_squares::minimise(&problem, start, POSE_SOLVER).point;
    (pose, rms(&residuals(camera, &pose, tags)))
}

/// The homography (8 unknowns, h33 = 1) from model plane points to normalized image points.
pub(crate) fn homography(model: &[(f64, f64)], image: &[(f64, f64)]) -> Option<Matrix3<f64>> {
    let mut a = SMatrix::<f64, 8, 8>::zeros();
    let mut b = SVector::<f64, 8>::zeros();
    for (k, ((x, y), (u, v))) in model.iter().zip(image).enumerate() {
        let r = 2 * k;
        let row1 = [*x, *y, 1.0, 0.0, 0.0, 0.0, -x * u, -y * u];
        let row2 = [0.0, 0.0, 0.0, *x, *y, 1.0, -x * v, -y * v];
        for c in 0..8 {
            a[(r, c)] = row1[c];
            a[(r + 1, c)] = row2[c];
        }
        b[r] = *u;
        b[r + 1] = *v;
    }
    let h = a.lu().solve(&b)?;
    Some(Matrix3::new(
        h[0], h[1], h[2], h[3], h[4], h[5], h[6], h[7], 1.0,
    ))
}

/// The two poses (T_camera_tag) of a square tag of `size` whose corners are seen at `corners`:
/// the two rotations, and for each the best translation, from the homography of the tag's
/// plane to the undistorted image (Collins and Bartoli's infinitesimal plane-based pose, IPPE,
/// IJCV 2014). The two rotations are exact for the homography's first-order change about the
/// tag's centre, so each starts its refinement next to one of the cost's two valleys (a tag
/// seen small or nearly face-on is ambiguous between them); a decomposition of the homography
/// alone lands between them on a small tag, and its refinement crawls (the test
/// `each_planar_pose_starts_next_to_a_minimum_of_the_cost`).
///
/// Written here: no crate on this project's nalgebra offers a planar pose from a homography
/// (the AprilTag crate's own works on its detector's objects, with no lens distortion).
fn planar_poses(
    camera: &Camera,
    corners: &[[f64; 2]; 4],
    size: f64,
) -> Option<[Isometry3<f64>; 2]> {
    let model = square_corners(size);
    let plane: Vec<(f64, f64)> = model.iter().map(|p| (p.x, p.y)).collect();
    let normalized: Vec<(f64, f64)> = corners
        .iter()
        .map(|c| {
            let n = camera.pixel_to_normalized(Point2::new(c[0], c[1]));
            (n.x, n.y)
        })
        .collect();
    let h = homography(&plane, &normalized)?;
    let h = h / h[(2, 2)];
    // Where the plane's centre is seen, and the homography's Jacobian there.
    let v = Vector2::new(h[(0, 2)], h[(1, 2)]);
    let jacobian = Matrix2::new(
        h[(0, 0)] - h[(2, 0)] * v.x,
        h[(0, 1)] - h[(2, 1)] * v.x,
        h[(1, 0)] - h[(2, 0)] * v.y,
        h[(1, 1)] - h[(2, 1)] * v.y,
    );
    // The rotation that turns the optical axis onto the line of sight to the centre.
    let sight = Vector3::new(v.x, v.y, 1.0);
    let turn = Rotation3::rotation_between(&Vector3::z(), &sight)?;
    let rv = turn.matrix();
    let b = Matrix2::new(
        rv[(0, 0)] - v.x * rv[(2, 0)],
        rv[(0, 1)] - v.x * rv[(2, 1)],
        rv[(1, 0)] - v.y * rv[(2, 0)],
        rv[(1, 1)] - v.y * rv[(2, 1)],
    );
    let a = b.try_inverse()? * jacobian;
    // Its larger singular value, in closed form.
    let aat = a * a.transpose();
    let gamma = (0.5
        * (aat[(0, 0)]
            + aat[(1, 1)]
            + ((aat[(0, 0)] - aat[(1, 1)]).powi(2) + 4.0 * aat[(0, 1)].powi(2)).sqrt()))
    .sqrt();
    if !(gamma > 0.0 && gamma.is_finite()) {
        return None;
    }
    // In the turned frame the rotation's upper-left 2×2 block is A/γ; orthonormal columns fix
    // the rest of its first two columns up to one sign, and the two signs are the two poses.
    let r22 = a / gamma;
    let rest = Matrix2::identity() - r22.transpose() * r22;
    let mut low = Vector2::new(rest[(0, 0)].max(0.0).sqrt(), rest[(1, 1)].max(0.0).sqrt());
    if rest[(0, 1)] < 0.0 {
        low.y = -low.y;
    }
    let column = |k: usize, sign: f64| Vector3::new(r22[(0, k)], r22[(1, k)], sign * low[k]);
    let poses = [1.0, -1.0].map(|sign| {
        let (x, y) = (column(0, sign), column(1, sign));
        let local = Matrix3::from_columns(&[x, y, x.cross(&y)]);
        let rotation = Rotation3::from_matrix_unchecked(rv * local);
        let translation = plane_translation(&rotation, &model, &normalized);
        (rotation, translation)
    });
    let [(r1, t1), (r2, t2)] = poses;
    Some([
        Isometry3::from_parts(t1?.into(), UnitQuaternion::from_rotation_matrix(&r1)),
        Isometry3::from_parts(t2?.into(), UnitQuaternion::from_rotation_matrix(&r2)),
    ])
}

/// The translation that, with `rotation`, best projects `model` onto `normalized`: linear
/// least squares in the translation (each point's x − u·z = 0 and y − v·z = 0).
fn plane_translation(
    rotation: &Rotation3<f64>,
    model: &[Point3<f64>; 4],
    normalized: &[(f64, f64)],
) -> Option<Vector3<f64>> {
    let mut normal = Matrix3::zeros();
    let mut right = Vector3::zeros();
    for (p, &(u, v)) in model.iter().zip(normalized) {
        let q = rotation * p.coords;
        for (row, value) in [
            (Vector3::new(1.0, 0.0, -u), u * q.z - q.x),
            (Vector3::new(0.0, 1.0, -v), v * q.z - q.y),
        ] {
            normal += row * row.transpose();
            right += row * value;
        }
    }
    normal.lu().solve(&right)
}

/// Both solutions of one tag's pose (T_camera_tag).
pub fn tag_poses(camera: &Camera, corners: &[[f64; 2]; 4], size: f64) -> Option<TagPoses> {
    let [first, second] = planar_poses(camera, corners, size)?;

    let observation = TagObservation {
        corners: *corners,
        size,
        slot: Isometry3::identity(),
    };
    let (a, a_rms) = refine(camera, first, &[&observation]);
    let (b, b_rms) = refine(camera, second, &[&observation]);
    Some(if a_rms <= b_rms {
        TagPoses {
            best: a,
            best_rms: a_rms,
            other: b,
            other_rms: b_rms,
        }
    } else {
        TagPoses {
            best: b,
            best_rms: b_rms,
            other: a,
            other_rms: a_rms,
        }
    })
}

/// A link's pose from all its tags: every tag's two solutions as starting points, each refined
/// over all corners, the best kept; tags that disagree with the rest are left out.
pub fn link_pose(camera: &Camera, tags: &[TagObservation]) -> Option<LinkPose> {
    let mut kept: Vec<usize> = (0..tags.len()).collect();
    let mut outliers = Vec::new();
    let singles: Vec<Option<TagPoses>> = tags
        .iter()
        .map(|t| tag_poses(camera, &t.corners, t.size))
        .collect();
    loop {
        let used: Vec<&TagObservation> = kept.iter().map(|i| &tags[*i]).collect();
        let mut solutions: Vec<(Isometry3<f64>, f64)> = Vec::new();
        for i in &kept {
            let Some(single) = &singles[*i] else { continue };
            for start in [single.best, single.other] {
                solutions.push(refine(camera, start * tags[*i].slot.inverse(), &used));
            }
        }
        solutions.sort_by(|a, b| a.1.total_cmp(&b.1));
        let (pose, best_rms) = *solutions.first()?;
        let tag_rms: Vec<f64> = tags
            .iter()
            .map(|t| rms(&residuals(camera, &pose, &[t])))
            .collect();
        if kept.len() > 1 {
            let mut sorted: Vec<f64> = kept.iter().map(|i| tag_rms[*i]).collect();
            sorted.sort_by(f64::total_cmp);
            let median = sorted[sorted.len() / 2];
            let worst = kept
                .iter()
                .copied()
                .max_by(|a, b| tag_rms[*a].total_cmp(&tag_rms[*b]));
            if let Some(worst) = worst
                && tag_rms[worst] > OUTLIER_RMS.max(4.0 * median)
            {
                outliers.push(worst);
                kept.retain(|i| *i != worst);
                continue;
            }
        }
        let alternative = solutions
            .iter()
            .find(|(p, _)| p.rotation.angle_to(&pose.rotation) > DISTINCT_ANGLE)
            .copied();
        let ambiguous =
            alternative.is_some_and(|(_, alt)| alt <= (best_rms * 1.5).max(best_rms + 0.5));
        let alternative = alternative.filter(|_| ambiguous);
        return Some(LinkPose {
            pose,
            rms: best_rms,
            tag_rms,
            outliers,
            ambiguous,
            alternative_rms: alternative.map(|(_, r)| r),
            alternative: alternative.map(|(p, _)| p),
        });
    }
}

/// A link's estimated pose, with which tags gave it.
#[derive(Debug, Clone)]
pub struct LinkEstimate {
    pub serial: String,
    pub type_code: String,
    pub link: String,
    pub pose: LinkPose,
    /// Indices into the located tags: those used, and those left out as disagreeing.
    pub used: Vec<usize>,
    /// With the RMS (pixels) of their corners under the link's pose.
    pub disagreeing: Vec<(usize, f64)>,
}

/// Every link's pose from the located tags on it.
pub fn estimate_links(
    camera: &Camera,
    located: &[crate::pipeline::lookup::LocatedTag],
) -> Vec<LinkEstimate> {
    let mut groups: std::collections::BTreeMap<(String, String), Vec<usize>> = Default::default();
    for (i, tag) in located.iter().enumerate() {
        groups
            .entry((tag.serial.clone(), tag.link.clone()))
            .or_default()
            .push(i);
    }
    let mut out = Vec::new();
    for ((serial, link), members) in groups {
        let observations: Vec<TagObservation> = members
            .iter()
            .map(|i| TagObservation {
                corners: located[*i].detection.corners,
                size: located[*i].slot_geometry.size,
                slot: located[*i].slot_geometry.origin.isometry(),
            })
            .collect();
        let Some(pose) = link_pose(camera, &observations) else {
            continue;
        };
        let disagreeing: Vec<(usize, f64)> = pose
            .outliers
            .iter()
            .map(|k| (members[*k], pose.tag_rms[*k]))
            .collect();
        let used = members
            .iter()
            .copied()
            .filter(|i| !disagreeing.iter().any(|(d, _)| d == i))
            .collect();
        out.push(LinkEstimate {
            serial,
            type_code: located[members[0]].type_code.clone(),
            link,
            pose,
            used,
            disagreeing,
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn camera() -> Camera {
        Camera::with_fov(1280, 960, 1.0)
    }

    /// The exact corners of a tag of `size` at `pose` (T_camera_tag).
    fn corners_of(camera: &Camera, pose: &Isometry3<f64>, size: f64) -> [[f64; 2]; 4] {
        square_corners(size).map(|c| {
            let p = camera.project(&(pose * c)).expect("in front of the camera");
            [p.x, p.y]
        })
    }

    fn at(x: f64, y: f64, z: f64, roll: f64, pitch: f64, yaw: f64) -> Isometry3<f64> {
        Isometry3::from_parts(
            Translation3::new(x, y, z),
            UnitQuaternion::from_euler_angles(roll, pitch, yaw),
        )
    }

    #[test]
    fn a_tilted_tag_gives_its_true_pose_first_and_its_mirror_second() {
        let camera = camera();
        let truth = at(0.05, -0.02, 0.6, 0.5, -0.3, 0.2);
        let corners = corners_of(&camera, &truth, 0.05);
        let poses = tag_poses(&camera, &corners, 0.05).unwrap();
        assert!(poses.best_rms < 1e-6, "{}", poses.best_rms);
        assert!(poses.best.rotation.angle_to(&truth.rotation) < 1e-6);
        assert!((poses.best.translation.vector - truth.translation.vector).norm() < 1e-6);
        // The other solution is the mirror: another rotation, explaining the corners worse.
        assert!(poses.other.rotation.angle_to(&truth.rotation) > 0.1);
        assert!(poses.other_rms > poses.best_rms);
    }

    #[test]
    fn each_planar_pose_starts_next_to_a_minimum_of_the_cost() {
        // A small tag off the image's centre, tilted, its corners a few tenths of a pixel off:
        // the cost has two valleys (the true tilt and its mirror) and each start lies in one,
        // so refining moves it little and the two end apart.
        let camera = camera();
        let size = 0.03;
        let truth = at(0.12, -0.08, 0.9, 0.35, -0.2, 0.4);
        let noise = [[0.3, -0.2], [-0.25, 0.3], [0.2, 0.25], [-0.3, -0.2]];
        let mut corners = corners_of(&camera, &truth, size);
        for (c, n) in corners.iter_mut().zip(noise) {
            c[0] += n[0];
            c[1] += n[1];
        }
        let observation = TagObservation {
            corners,
            size,
            slot: Isometry3::identity(),
        };
        let refined = planar_poses(&camera, &corners, size).unwrap().map(|start| {
            let (end, _) = refine(&camera, start, &[&observation]);
            let moved = start.rotation.angle_to(&end.rotation);
            assert!(moved < 0.02, "refining moved a start {moved} rad");
            end
        });
        assert!(refined[0].rotation.angle_to(&refined[1].rotation) > DISTINCT_ANGLE);
        let nearest = refined
            .iter()
            .map(|p| p.rotation.angle_to(&truth.rotation))
            .fold(f64::MAX, f64::min);
        assert!(nearest < 0.1, "{nearest}");
    }

    #[test]
    fn a_link_pose_fits_all_its_tags_and_leaves_out_one_that_disagrees() {
        let camera = camera();
        let link = at(-0.03, 0.04, 0.8, 0.4, 0.6, -0.3);
        // Two tags on faces a quarter turn apart, and a third on the front.
        let slots = [
            at(0.03, 0.0, 0.0, 0.0, std::f64::consts::FRAC_PI_2, 0.0),
            at(0.0, 0.03, 0.0, -std::f64::consts::FRAC_PI_2, 0.0, 0.0),
            at(0.0, 0.0, 0.03, 0.0, 0.0, 0.0),
        ];
        let mut tags: Vec<TagObservation> = slots
            .iter()
            .map(|slot| TagObservation {
                corners: corners_of(&camera, &(link * slot), 0.04),
                size: 0.04,
                slot: *slot,
            })
            .collect();
        let fitted = link_pose(&camera, &tags).unwrap();
        assert!(fitted.rms < 1e-6, "{}", fitted.rms);
        assert!(fitted.pose.rotation.angle_to(&link.rotation) < 1e-6);
        assert!((fitted.pose.translation.vector - link.translation.vector).norm() < 1e-6);
        assert!(fitted.outliers.is_empty());
        assert!(!fitted.ambiguous, "tags on two faces leave one pose");

        // The third tag's corners 15 px off: it is left out and the pose stays.
        for c in &mut tags[2].corners {
            c[0] += 15.0;
        }
        let fitted = link_pose(&camera, &tags).unwrap();
        assert_eq!(fitted.outliers, vec![2]);
        assert!(fitted.tag_rms[2] > OUTLIER_RMS);
        assert!((fitted.pose.translation.vector - link.translation.vector).norm() < 1e-6);
    }

    /// The solver's cost of a tag behind the camera is above that of any pose in front of
    /// it, however far off: the Cauchy weight bounds a corner's cost, and a camera stepped
    /// behind its tags would otherwise cost no more than a bad fit (and never come back).
    #[test]
    fn a_pose_behind_the_camera_costs_more_than_any_in_front_of_it() {
        let camera = camera();
        let truth = at(0.03, -0.02, 0.6, 0.5, -0.3, 0.2);
        let tag = TagObservation {
            corners: corners_of(&camera, &truth, 0.04),
            size: 0.04,
            slot: Isometry3::identity(),
        };
        let cost = |pose: &Isometry3<f64>| -> f64 {
            weighted_residuals(&camera, pose, &[&tag])
                .iter()
                .map(|r| r * r)
                .sum()
        };
        let mut far_off = truth;
        far_off.translation.vector.x += 0.3;
        let mut behind = truth;
        behind.translation.vector.z = -0.6;
        assert!(cost(&truth) < 1e-12);
        assert!(cost(&far_off) < 4.0, "{}", cost(&far_off));
        assert!(cost(&behind) > 1e6 * cost(&far_off), "{}", cost(&behind));
    }

    /// The covariance says how far noisy corners move the solved pose: over many noisy
    /// draws of one tag's corners, the spread of the solved rotation and position about the
    /// truth matches it (and it grows as the tag is seen from further off).
    #[test]
    fn the_pose_covariance_is_the_spread_of_poses_solved_from_noisy_corners() {
        use rand::SeedableRng;
        use rand_distr::{Distribution, Normal};
        let camera = camera();
        let size = 0.04;
        let sigma = 0.5;
        let mut random = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let noise = Normal::new(0.0, sigma).unwrap();
        let mut spreads = Vec::new();
        for depth in [0.6, 1.5] {
            let truth = at(0.03, -0.02, depth, 0.5, -0.3, 0.2);
            let corners = corners_of(&camera, &truth, size);
            let tag = TagObservation {
                corners,
                size,
                slot: Isometry3::identity(),
            };
            let residuals = |pose: &Isometry3<f64>| residuals(&camera, pose, &[&tag]);
            let predicted = covariance(residuals, &truth, &residuals(&truth), sigma).unwrap();
            // Variance along the predicted worst rotation direction, from the solved poses.
            let eigen = predicted
                .fixed_view::<3, 3>(0, 0)
                .into_owned()
                .symmetric_eigen();
            let k = eigen.eigenvalues.imax();
            let worst = eigen.eigenvectors.column(k).into_owned();
            let (mut along, mut depth_sq, draws) = (0.0, 0.0, 400);
            for _ in 0..draws {
                let noisy = TagObservation {
                    corners: corners.map(|[x, y]| {
                        [x + noise.sample(&mut random), y + noise.sample(&mut random)]
                    }),
                    ..tag.clone()
                };
                let (pose, _) = refine(&camera, truth, &[&noisy]);
                let error = (pose.rotation * truth.rotation.inverse()).scaled_axis();
                along += error.dot(&worst).powi(2);
                depth_sq += (pose.translation.z - truth.translation.z).powi(2);
            }
            let (along, depth_var) = (along / draws as f64, depth_sq / draws as f64);
            let ratio = along / eigen.eigenvalues[k];
            assert!(
                (0.6..1.6).contains(&ratio),
                "at {depth} m: rotation variance {along} against {} predicted",
                eigen.eigenvalues[k]
            );
            let ratio = depth_var / predicted[(5, 5)];
            assert!(
                (0.6..1.6).contains(&ratio),
                "at {depth} m: depth variance {depth_var} against {} predicted",
                predicted[(5, 5)]
            );
            spreads.push(eigen.eigenvalues[k].sqrt());
        }
        assert!(spreads[1] > 2.0 * spreads[0], "{spreads:?}");
    }
}
