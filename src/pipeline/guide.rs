//! Guide: where to take the next photo from. For every item the photos leave open (a free
//! port at an end, unless `expect` is met; a joint nothing seen depends on: its far link, or
//! its near one where only the far one was seen; two readings within the margin, a module not
//! attached, a probable gap) it names the module and the side that would settle it, and a
//! camera direction computed from the model: 45° off the outward axis of the port or square
//! on to the sides of a module bolted there, or the normal of the tag slot on the needed side,
//! whichever of those the photos so far have seen least. A module `expect` names that no photo
//! shows stands on a free port (the robot is one piece): it is looked for at those, or, with
//! none, from the way round the robot the photos have covered least. The direction is given in
//! the robot's base frame (z up from the base flange) and as a walk from the camera of the last
//! photo placed among the others, in words a person can follow. Nothing open, nothing
//! suggested.
//! A view the robot's own bodies hide (a ray from the slot or port to a camera at the last
//! photo's distance meets a body at the refined joint angles) is taken only when no other is
//! left, and of those unhidden, one that also shows a tag of a link the photos have read, as
//! large in view as the smallest they read (so that the new photo can be placed among the
//! others), first. A view that serves several items (within
//! 30° of theirs) comes first, and one a photo was already taken from after those none was.
//! With `expect`, where the last photo shows the robot small, the next is asked for nearer, as
//! near as the whole robot (what was read, and room for each expected module not yet read)
//! still fits the frame (see [`nearer`] and [`whole_radius`]).

use std::collections::BTreeMap;

use nalgebra::{Isometry3, Point3, Vector3};
use serde::Serialize;

use super::chain::refine::Refined;
use super::chain::{ChainResult, ChainStatus, ExpectationCheck, ObservedModule, OpenEnd};
use crate::camera::Camera;
use crate::catalog::TagSlot;
use crate::model::{Kinematics, Robot};
use crate::render::raster::Bodies;

/// The steepest view a person holding a phone is asked for, above and below the base's
/// horizon, radians.
const HIGHEST: f64 = 70.0 * std::f64::consts::PI / 180.0;
const LOWEST: f64 = -15.0 * std::f64::consts::PI / 180.0;
/// Turns and height changes smaller than this are "stay", degrees.
const SMALL_DEG: f64 = 15.0;

/// A point of the robot and the direction to see it from, base frame.
type View = (Vector3<f64>, Vector3<f64>);

/// One suggested photo.
#[derive(Debug, Clone, Serialize)]
pub struct Suggestion {
    /// What it settles: `open_end`, `undetermined_joint`, `ambiguous`, `unattached`, `gap`,
    /// `poor_fit` or `missing` (a module `expect` names that no photo shows).
    pub item: &'static str,
    pub serial: String,
    /// The side of it the photo must show.
    pub side: String,
    /// From the robot toward where the camera should stand, unit vector in the base frame.
    pub direction: [f64; 3],
    /// That direction as an azimuth about the base's z axis and an elevation above its x-y
    /// plane, degrees.
    pub azimuth_deg: f64,
    pub elevation_deg: f64,
    /// From the camera of the photo `from_photo` names: how far to walk around the robot
    /// (positive to your right, as you face it) and how much higher to look from, degrees,
    /// about the vertical two level photos at least 30° apart show (else the base's z, the
    /// right way up for the last photo).
    pub walk_deg: Option<f64>,
    pub raise_deg: Option<f64>,
    /// The photo (its index as given) whose camera the walk is from: the last one placed among
    /// the others (later ones that show too little of the robot to place are passed over).
    pub from_photo: Option<usize>,
    /// With `expect`, where the photo `from_photo` names shows the robot small in its frame:
    /// the distance from the robot to take this one from, as a share of that photo's (as near
    /// as the whole robot still fills at most 80 % of the frame's narrower field of view; see
    /// `whole_radius`). None: the same distance.
    pub distance_ratio: Option<f64>,
    pub say: String,
}

fn degrees(v: f64) -> f64 {
    (v.to_degrees() * 10.0).round() / 10.0
}

fn wrap_deg(v: f64) -> f64 {
    let a = (v + 180.0).rem_euclid(360.0) - 180.0;
    if a == -180.0 { 180.0 } else { a }
}

/// How near a photo so far came to looking from `direction`: the largest cosine between it and
/// `seen_from` (unit vectors from the robot to each photo's camera).
fn cover(seen_from: &[Vector3<f64>], direction: &Vector3<f64>) -> f64 {
    seen_from
        .iter()
        .map(|s| s.dot(direction))
        .fold(f64::NEG_INFINITY, f64::max)
}

/// A direction within 90° of the world's up for a photo taken upright (T_base_view), whether
/// the camera looks level, down at the robot, or straight down: up the image and back towards
/// the camera (the camera's −y and −z, halfway). The world's up is −y · cos p − z · sin p in the
/// frame of a level camera pitched down by p, within 90° of this for any p from 45° up to 90°
/// down.
fn image_up(camera: &Isometry3<f64>) -> Vector3<f64> {
    camera.rotation * -(Vector3::y() + Vector3::z())
}

/// Which way is up for the person taking the photos, and two level axes to measure turns
/// about it with. A phone photo is taken level (no roll), so each camera's x axis is
/// horizontal, and two cameras whose x axes are far from parallel fix the vertical as their
/// cross product, whatever the answer's base frame is (a lone module read upside down, a chain
/// based on another module, a robot on a wall). Photos that do not fix it leave the robot's
/// base z, turned over when it points down in the last photo (see [`image_up`]): the one
/// thing a single upright photo tells of the vertical is which side of level is up.
struct Vertical {
    up: Vector3<f64>,
    ahead: Vector3<f64>,
    left: Vector3<f64>,
}

/// Two cameras' x axes at least this far from parallel fix the vertical, degrees.
const LEVEL_AXES_APART_DEG: f64 = 30.0;

impl Vertical {
    fn base() -> Self {
        Vertical {
            up: Vector3::z(),
            ahead: Vector3::x(),
            left: Vector3::y(),
        }
    }

    /// From the cameras (T_base_view), up the way the last photo's image up points.
    fn of(cameras: &[Isometry3<f64>]) -> Self {
        let level: Vec<Vector3<f64>> = cameras.iter().map(|c| c.rotation * Vector3::x()).collect();
        let widest = level
            .iter()
            .enumerate()
            .flat_map(|(i, a)| level[i + 1..].iter().map(move |b| a.cross(b)))
            .max_by(|a, b| a.norm().total_cmp(&b.norm()));
        let Some(last) = cameras.last() else {
            return Self::base();
        };
        let mut up = widest
            .filter(|n| n.norm() >= LEVEL_AXES_APART_DEG.to_radians().sin())
            .map_or_else(Vector3::z, |normal| normal.normalize());
        if up.dot(&image_up(last)) < 0.0 {
            up = -up;
        }
        // Azimuths are measured from the base's x made level, or its y where that is nearer
        // level (x when up is the base's z either way).
        let level = |a: Vector3<f64>| a - up * up.dot(&a);
        let (x, y) = (level(Vector3::x()), level(Vector3::y()));
        let ahead = if y.norm() > x.norm() { y } else { x }.normalize();
        Vertical {
            up,
            ahead,
            left: up.cross(&ahead),
        }
    }

    /// Azimuth about `up` and elevation above level of a direction, radians.
    fn angles(&self, d: &Vector3<f64>) -> (f64, f64) {
        let (x, y, z) = (d.dot(&self.ahead), d.dot(&self.left), d.dot(&self.up));
        (y.atan2(x), z.atan2(x.hypot(y)))
    }

    fn direction(&self, azimuth: f64, elevation: f64) -> Vector3<f64> {
        (self.ahead * azimuth.cos() + self.left * azimuth.sin()) * elevation.cos()
            + self.up * elevation.sin()
    }
}

/// A photo the answer placed.
pub struct PlacedCamera {
    /// Its index among the photos given.
    pub photo: usize,
    /// Its index among the chain's views (`LinkTag::view`).
    pub view: usize,
    /// T_base_view.
    pub pose: Isometry3<f64>,
    /// Its intrinsics and size.
    pub camera: Camera,
}

/// What the guide needs of the answer: the tree, its refined state and the cameras.
pub struct Scene<'a> {
    pub result: &'a ChainResult,
    pub observed: &'a [ObservedModule],
    /// Each photo placed among the others, in the order they were given: the last is where
    /// walks are measured from.
    pub cameras: Vec<PlacedCamera>,
    /// How many photos were given.
    pub photos: usize,
    /// The fit (RMS, pixels) past which the answer is never complete (`max_fit_rms`).
    pub max_fit_rms: f64,
    /// A tag this far (RMS, pixels) from where the chain puts it is named (`tag_warning_rms`);
    /// in two photos, the answer is not complete.
    pub tag_warning_rms: f64,
    /// How far beyond what the photos read the modules not yet read can reach.
    pub extents: Extents,
}

/// Bounds on the size of modules not yet read, metres (see `detect::auto::module_type_extent`).
#[derive(Debug, Clone, Default)]
pub struct Extents {
    /// Of each serial `expect` names that is not in the tree, where the inventory tells its
    /// type.
    pub of_missing: BTreeMap<String, f64>,
    /// Of any module of the catalog (`TagScale::module_extent`), if it gives one: for modules
    /// expected whose type is not known (by count, or a serial the inventory cannot place).
    pub largest: Option<f64>,
}

/// The suggestions for everything `scene` leaves open; none when the answer is complete.
pub fn suggest(scene: &Scene) -> Vec<Suggestion> {
    let result = scene.result;
    let (Some(tree), Some(refined)) = (&result.tree, &result.refined) else {
        return Vec::new();
    };
    if result.status == ChainStatus::Complete {
        return Vec::new();
    }
    let views = Views::new(scene, &tree.robot, refined);
    let mut asked = Asked {
        out: Vec::new(),
        views: &views,
    };
    // Where `expect` is met the robot is known to end at its free ports: nothing to look for
    // there.
    if !result.expectation.as_ref().is_some_and(|check| check.met) {
        ask_open_ends(result, &mut asked);
    }
    ask_undetermined_joints(refined, &mut asked);
    for alternative in &result.alternatives {
        for i in super::chain::differing_modules(tree, alternative) {
            asked.ask(
                "ambiguous",
                views.serial_of(i),
                "its connection to its parent".into(),
                views.least_seen(views.slot_normals(i, None)),
            );
        }
    }
    ask_unplaced(result, refined, &mut asked);
    // A fit too poor to be complete, or a tag far off: some tag or pose is misread, and the
    // module whose tags fit worst, seen from a side the photos have not, tells which.
    if let Some(worst) = refined
        .tag_rms
        .iter()
        .max_by(|a, b| a.rms.total_cmp(&b.rms))
        .filter(|w| refined.rms > scene.max_fit_rms || w.rms > scene.tag_warning_rms)
    {
        let i = worst.module;
        asked.ask(
            "poor_fit",
            views.serial_of(i),
            "its tags, from a side the photos have not shown".into(),
            views.least_seen(views.slot_normals(i, None)),
        );
    }
    ask_missing(result, &mut asked);
    let mut out = asked.out;
    in_order(&mut out, &views.seen_from);
    // Each photo after the last one placed was, most likely, taken where the first suggestion
    // then said, and it could not be placed: the same view again would fail the same way, so
    // the next suggestion goes first.
    if let Some(l) = views.last
        && !out.is_empty()
    {
        let failed = scene.photos.saturating_sub(l.photo + 1);
        let turn = failed % out.len();
        out.rotate_left(turn);
    }
    out
}

/// The robot at its refined joint angles as the photos placed so far saw it: what a view is
/// weighed by (how near a photo came to it, whether a body hides it, whether it shows a tag
/// that lets the new photo be placed among the others).
struct Views<'a> {
    scene: &'a Scene<'a>,
    robot: &'a Robot,
    kinematics: Kinematics,
    /// Per module of the tree: what the photos observed of it.
    observed: Vec<Option<&'a ObservedModule>>,
    /// The mean of the modules' origins, base frame: directions are from here. (Framing is
    /// judged from the bodies' bounding sphere; directions from the sphere's centre too were
    /// tried on 2026-12-22: 590 exact guided scenes in 1.453 photos against 593 in 1.430.)
    centre: Vector3<f64>,
    /// Unit vectors from the centre to each placed photo's camera.
    seen_from: Vec<Vector3<f64>>,
    last: Option<Last>,
    vertical: Vertical,
    bodies: Bodies,
    /// The last photo's distance from the centre: where the next one is taken from.
    distance: f64,
    /// The tags of every link the photos show (centre and normal, edge in metres): a photo that
    /// shows none of them shares nothing with the others and cannot be placed among them.
    anchors: Vec<(View, f64)>,
    /// [`smallest_read`] of the photos.
    read_scale: f64,
}

impl<'a> Views<'a> {
    fn new(scene: &'a Scene<'a>, robot: &'a Robot, refined: &Refined) -> Self {
        let angles: Vec<f64> = refined
            .joints
            .iter()
            .map(|j| j.as_ref().map_or(0.0, |j| j.angle))
            .collect();
        let kinematics = robot.forward(&angles);
        let observed: Vec<Option<&ObservedModule>> = robot
            .modules
            .iter()
            .map(|m| {
                let serial = m.serial.as_deref()?;
                scene.observed.iter().find(|o| o.serial == serial)
            })
            .collect();
        let origins: Vec<Vector3<f64>> = (0..robot.modules.len())
            .filter_map(|i| robot.attach_pose(&kinematics, i))
            .map(|p| p.translation.vector)
            .collect();
        let centre = origins.iter().sum::<Vector3<f64>>() / origins.len().max(1) as f64;
        let cameras: Vec<Isometry3<f64>> = scene.cameras.iter().map(|c| c.pose).collect();
        let seen_from: Vec<Vector3<f64>> = cameras
            .iter()
            .map(|c| (c.translation.vector - centre).normalize())
            .collect();
        let triangles = crate::render::body_triangles(robot, &kinematics);
        // What a photo must frame: the bodies' bounding sphere.
        let (sphere, radius) = crate::render::sphere_around(&triangles);
        // The next photo from where the last one placed was taken, or nearer where the whole
        // robot would still fit its frame from there (see `nearer`).
        let whole = whole_radius(radius, scene.result.expectation.as_ref(), &scene.extents);
        let (last, distance) = match (seen_from.last(), scene.cameras.last()) {
            (Some(&seen_from), Some(camera)) => {
                let distance = (camera.pose.translation.vector - centre).norm().max(0.2);
                let framed_from = (camera.pose.translation.vector - sphere.coords).norm();
                let closer = whole.and_then(|r| nearer(r, framed_from, &camera.camera));
                let last = Last {
                    seen_from,
                    photo: camera.photo,
                    latest: camera.photo + 1 == scene.photos,
                    closer,
                };
                (Some(last), distance * closer.unwrap_or(1.0))
            }
            _ => (None, 1.0),
        };
        let anchors = (0..robot.modules.len())
            .flat_map(|i| {
                let seen = observed[i];
                slot_poses(robot, &kinematics, i)
                    .filter(move |(slot, _)| seen.is_some_and(|m| m.links.contains_key(&slot.link)))
                    .map(|(slot, view)| (view, slot.size))
                    .collect::<Vec<_>>()
            })
            .collect();
        let read_scale = smallest_read(&kinematics, scene, &observed);
        Views {
            scene,
            robot,
            bodies: Bodies::new(&triangles),
            kinematics,
            observed,
            centre,
            seen_from,
            last,
            vertical: Vertical::of(&cameras),
            distance,
            anchors,
            read_scale,
        }
    }

    fn serial_of(&self, i: usize) -> String {
        self.robot.modules[i].serial.clone().unwrap_or_default()
    }

    fn index_of(&self, serial: &str) -> Option<usize> {
        self.robot
            .modules
            .iter()
            .position(|m| m.serial.as_deref() == Some(serial))
    }

    /// Whether the photos showed module `i`, or its `link` when given.
    fn seen(&self, i: usize, link: Option<&str>) -> bool {
        self.observed[i].is_some_and(|m| link.is_none_or(|l| m.links.contains_key(l)))
    }

    /// Centres and normals of module `i`'s tag slots, those on `link` only when given.
    fn slot_normals(&self, i: usize, link: Option<&str>) -> Vec<View> {
        slot_normals(self.robot, &self.kinematics, i, link)
    }

    /// Whether `point` is seen from `direction` at the last photo's distance: no body of the
    /// robot in between.
    fn unhidden(&self, point: &Vector3<f64>, direction: &Vector3<f64>) -> bool {
        let eye = point + direction.normalize() * self.distance;
        !self.bodies.hide(&Point3::from(eye), &Point3::from(*point))
    }

    /// Whether a photo from `direction` shows an anchor: a tag the photos have read, unhidden,
    /// within ANCHOR_DEG of its normal, and at least as large in view (at the last photo's
    /// distance) as the smallest the photos have read.
    fn anchored(&self, direction: &Vector3<f64>) -> bool {
        let d = direction.normalize();
        self.anchors.iter().any(|((at, n), size)| {
            let facing = n.dot(&d);
            facing >= ANCHOR_DEG.to_radians().cos()
                && size * facing / self.distance >= self.read_scale
                && self.unhidden(at, &d)
        })
    }

    /// How near a photo so far came to looking from `direction` (the largest cosine).
    fn cover(&self, direction: &Vector3<f64>) -> f64 {
        cover(&self.seen_from, direction)
    }

    /// Of several views (a point and the direction to see it from), the one the photos so far
    /// have seen least, among the first of these kinds that has any: views a person can take
    /// (not from under the floor) that no body hides and that also show an anchor; the same
    /// without the anchor; those a person can take; any.
    fn least_seen_of(&self, views: &[View]) -> Option<usize> {
        let takeable = |(_, n): &View| (LOWEST..=HIGHEST).contains(&self.vertical.angles(n).1);
        let clear = |v: &View| takeable(v) && self.unhidden(&v.0, &v.1);
        let tiers: [&dyn Fn(&View) -> bool; 4] = [
            &|v| clear(v) && self.anchored(&v.1),
            &clear,
            &takeable,
            &|_| true,
        ];
        tiers.iter().find_map(|keep| {
            (0..views.len())
                .filter(|&k| keep(&views[k]))
                .max_by(|&a, &b| self.cover(&views[b].1).total_cmp(&self.cover(&views[a].1)))
        })
    }

    /// The direction of [`Views::least_seen_of`] `views`.
    fn least_seen(&self, views: Vec<View>) -> Option<Vector3<f64>> {
        self.least_seen_of(&views).map(|k| views[k].1)
    }

    /// The views of module `i`'s free `port`: a module bolted there would show its tags on its
    /// sides, so the port is seen at 45° to its axis, or square on to those sides, from each
    /// side round it. A free port is an output, whose z points out, or the first module's own
    /// flange (where a parent would meet it), whose attach frame's z points into the module.
    fn port_views(&self, i: usize, port: &str) -> Option<Vec<View>> {
        let (p, axis) = match self.robot.port_pose(&self.kinematics, i, port) {
            Some(p) => (p, p.rotation * Vector3::z()),
            None => {
                let p = self.robot.attach_pose(&self.kinematics, i)?;
                (p, -(p.rotation * Vector3::z()))
            }
        };
        let at = p.translation.vector;
        let sides = [Vector3::x(), -Vector3::x(), Vector3::y(), -Vector3::y()]
            .map(|side| p.rotation * side);
        Some(
            sides
                .iter()
                .flat_map(|side| [(at, axis + side), (at, *side)])
                .collect(),
        )
    }
}

/// The suggestions made so far, each item asked for once per module.
struct Asked<'a> {
    out: Vec<Suggestion>,
    views: &'a Views<'a>,
}

impl Asked<'_> {
    /// A photo from `direction` (none where no view was found) so that `side` of `serial` faces
    /// the camera, unless `item` was asked of it already.
    fn ask(&mut self, item: &'static str, serial: String, side: String, d: Option<Vector3<f64>>) {
        let repeated = self
            .out
            .iter()
            .any(|s| s.item == item && s.serial == serial);
        if let Some(d) = d.filter(|d| d.norm() > 1e-9 && !repeated) {
            let goal = format!("so that {side} of {serial} faces the camera");
            self.push(item, serial, side, d, &goal);
        }
    }

    /// A photo from `d` (of any length: a port seen at 45° is the sum of two unit vectors), for
    /// `goal`.
    fn push(
        &mut self,
        item: &'static str,
        serial: String,
        side: String,
        d: Vector3<f64>,
        goal: &str,
    ) {
        let (last, vertical) = (self.views.last, &self.views.vertical);
        let d = d.normalize();
        self.out
            .push(suggestion(item, serial, side, d, last, vertical, goal));
    }
}

/// A free port at an end: the least seen of its views.
fn ask_open_ends(result: &ChainResult, asked: &mut Asked) {
    let views = asked.views;
    for end in &result.open_ends {
        let Some(i) = views.index_of(&end.serial) else {
            continue;
        };
        asked.ask(
            "open_end",
            end.serial.clone(),
            format!("port `{}`", end.port),
            views
                .port_views(i, &end.port)
                .and_then(|v| views.least_seen(v)),
        );
    }
}

/// A joint nothing seen depends on. A joint is read from the turn between its links. Mostly
/// the far side (its far link and what is bolted beyond it) is what no photo showed; but where
/// that was seen and the near link was not, the near link's pose comes only through the
/// connection to the parent, which on a module whose joint turns about the flange's axis (an
/// `I`) turns the same way: the near link is what is needed.
fn ask_undetermined_joints(refined: &Refined, asked: &mut Asked) {
    let views = asked.views;
    let robot = views.robot;
    for (i, joint) in refined.joints.iter().enumerate() {
        if joint.as_ref().is_none_or(|j| j.determined) {
            continue;
        }
        let Some((near, far, _)) = robot.modules[i].joint_motion(0.0) else {
            continue;
        };
        let mut beyond = robot.modules[i].children.clone();
        let mut far_side_seen = views.seen(i, Some(&far));
        while let Some(next) = beyond.pop() {
            far_side_seen |= views.seen(next, None);
            beyond.extend(&robot.modules[next].children);
        }
        let near_slots = views.slot_normals(i, Some(&near));
        let (side, normals) =
            if far_side_seen && !views.seen(i, Some(&near)) && !near_slots.is_empty() {
                (
                    format!("link `{near}`, where it meets its parent"),
                    near_slots,
                )
            } else {
                (
                    format!("link `{far}` and what is bolted beyond it"),
                    slots_beyond(robot, &views.kinematics, i, &far),
                )
            };
        asked.ask(
            "undetermined_joint",
            views.serial_of(i),
            side,
            views.least_seen(normals),
        );
    }
}

/// Modules outside the tree, and gaps between modules: seen from across the line between them
/// and the robot, or between the two modules; a module only a photo left out showed (no
/// placed photo tells where it is) from the way round the photos have covered least.
fn ask_unplaced(result: &ChainResult, refined: &Refined, asked: &mut Asked) {
    let views = asked.views;
    let base_from_reference = refined.base_pose.inverse();
    let in_base = |serial: &str| {
        views
            .scene
            .observed
            .iter()
            .find(|m| m.serial == serial)
            .map(|m| base_from_reference * Point3::from(m.origin()))
            .map(|p| p.coords)
    };
    let across = |from: Vector3<f64>, to: Vector3<f64>| {
        let side = views.vertical.up.cross(&(to - from));
        match views.last {
            Some(l) if side.dot(&l.seen_from) < 0.0 => -side,
            _ => side,
        }
    };
    let expected = |serial: &str| {
        result
            .expectation
            .as_ref()
            .is_some_and(|check| check.missing.iter().any(|m| m == serial))
    };
    for u in &result.unattached {
        match (in_base(&u.serial), u.left_out_photo) {
            (Some(p), _) => asked.ask(
                "unattached",
                u.serial.clone(),
                "where it meets the robot".into(),
                Some(across(views.centre, p)),
            ),
            // Only a photo left out showed it, so where it is cannot be told: from the way
            // round the photos have covered least, where a module hidden behind the robot
            // would show. (One `expect` names is looked for at the free ports: `missing`.)
            (None, Some(photo)) if !expected(&u.serial) => {
                if let Some(d) = least_covered_around(views) {
                    let goal = shown_again(&u.serial, photo, "");
                    let side = "where it meets the robot".into();
                    asked.push("unattached", u.serial.clone(), side, d, &goal);
                }
            }
            _ => {}
        }
    }
    for gap in &result.gaps {
        let (Some(a), Some(b)) = (in_base(&gap.between[0]), in_base(&gap.between[1])) else {
            continue;
        };
        asked.ask(
            "gap",
            gap.between[1].clone(),
            format!("the space between it and {}", gap.between[0]),
            Some(across(a, b)),
        );
    }
}

/// Modules `expect` names that no placed photo has shown (a photo left out may have: then the
/// goal names it, since that module is to be shown again with the rest). The robot is one
/// piece, so each stands on a port the photos show free (an open end) or beyond one: the view
/// asked for is the one of those ports the photos have seen least. With no free port (only a
/// gap or another module's side could hold it) it is the way round the robot the photos have
/// covered least, at the last photo's height (a module hidden behind the robot shows from the
/// far side).
fn ask_missing(result: &ChainResult, asked: &mut Asked) {
    let Some(check) = &result.expectation else {
        return;
    };
    let views = asked.views;
    let free_ports: Vec<(&OpenEnd, View)> = result
        .open_ends
        .iter()
        .filter_map(|end| {
            let at_port = views.port_views(views.index_of(&end.serial)?, &end.port)?;
            Some(at_port.into_iter().map(move |v| (end, v)))
        })
        .flatten()
        .collect();
    let at_ports: Vec<View> = free_ports.iter().map(|(_, v)| *v).collect();
    let (direction, place) = match views.least_seen_of(&at_ports) {
        Some(k) => {
            let (end, (_, d)) = free_ports[k];
            (
                Some(d),
                format!(
                    ", and it can only be on a port the photos show free, such as port `{}` of {}",
                    end.port, end.serial
                ),
            )
        }
        None => (least_covered_around(views), String::new()),
    };
    let Some(direction) = direction else {
        return;
    };
    // Expected serials that were seen but not placed are `unattached`.
    let unseen = check
        .missing
        .iter()
        .filter(|serial| !views.scene.observed.iter().any(|m| &m.serial == *serial));
    for serial in unseen {
        let left_out = result.unattached.iter().find(|u| &u.serial == serial);
        let goal = match left_out.and_then(|u| u.left_out_photo) {
            Some(photo) => shown_again(serial, photo, &place),
            None => format!("to look for {serial}: no photo has shown it{place}"),
        };
        asked.push(
            "missing",
            serial.clone(),
            "any side".into(),
            direction,
            &goal,
        );
    }
}

/// The way round the robot the photos have covered least, at the last photo's height (a
/// person's default where the model cannot say where to look).
fn least_covered_around(views: &Views) -> Option<Vector3<f64>> {
    let height = views.last.map_or(DEFAULT_ELEVATION, |l| {
        views.vertical.angles(&l.seen_from).1.clamp(LOWEST, HIGHEST)
    });
    (0..36)
        .map(|k| {
            views
                .vertical
                .direction(f64::from(k) * 10f64.to_radians(), height)
        })
        .min_by(|a, b| views.cover(a).total_cmp(&views.cover(b)))
}

/// The goal for module `serial`, which only photo `photo` (left out) showed.
fn shown_again(serial: &str, photo: usize, place: &str) -> String {
    format!(
        "to show {serial} with the rest of the robot: photo {} showed it but could not be placed \
         among the others (its `reason` says why){place}",
        photo + 1
    )
}

/// Orders the suggestions (stable otherwise): first those whose view serves the most items
/// (other suggestions within `SHARED_VIEW_DEG`, its own included), so that one photo settles
/// as much as it can; and those whose direction some photo was already taken from (within
/// `SMALL_DEG`; `seen_from`: unit vectors from the robot to each photo's camera) after all the
/// others: that photo left the item open, and the same photo again would settle nothing.
fn in_order(suggestions: &mut Vec<Suggestion>, seen_from: &[Vector3<f64>]) {
    let near = SMALL_DEG.to_radians().cos();
    let shared = SHARED_VIEW_DEG.to_radians().cos();
    let directions: Vec<Vector3<f64>> = suggestions
        .iter()
        .map(|s| Vector3::from(s.direction))
        .collect();
    let keys = directions.iter().map(|d| {
        let tried = cover(seen_from, d) >= near;
        let serves = directions.iter().filter(|o| o.dot(d) >= shared).count();
        (tried, std::cmp::Reverse(serves))
    });
    let mut keyed: Vec<_> = keys.zip(std::mem::take(suggestions)).collect();
    keyed.sort_by_key(|(key, _)| *key);
    *suggestions = keyed.into_iter().map(|(_, s)| s).collect();
}

/// Two suggested views this close serve each other's items, degrees: a tag seen within 30°
/// of its normal is seen nearly square on.
const SHARED_VIEW_DEG: f64 = 30.0;

/// A tag seen within this of its normal is read by the detector (most photos of the robot show
/// tags up to about this oblique), degrees.
const ANCHOR_DEG: f64 = 60.0;

/// The height a first suggestion for a module no photo has shown is asked from, radians above
/// the base's horizon (the usual standing view of a robot on a bench).
const DEFAULT_ELEVATION: f64 = 20.0 * std::f64::consts::PI / 180.0;

/// How small in view a tag the detector has read in these photos: the least of its edge × the
/// cosine of its angle to the camera ÷ its distance, over every tag read (placed by the refined
/// chain at `kinematics`). Pixels per cell are this × the focal length ÷ the cells across.
fn smallest_read(
    kinematics: &Kinematics,
    scene: &Scene,
    observed: &[Option<&ObservedModule>],
) -> f64 {
    let mut smallest = f64::INFINITY;
    for (i, m) in observed.iter().enumerate() {
        let Some(m) = m else {
            continue;
        };
        for (link, observed) in &m.links {
            for t in &observed.tags {
                let camera = scene.cameras.iter().find(|c| c.view == t.view);
                let (Some(camera), Some(link)) = (camera, kinematics.link(i, link)) else {
                    continue;
                };
                let tag = link * t.observation.slot;
                let to_camera = camera.pose.translation.vector - tag.translation.vector;
                let facing = (tag.rotation * Vector3::z()).dot(&to_camera.normalize());
                smallest = smallest.min(t.observation.size * facing / to_camera.norm());
            }
        }
    }
    smallest
}

/// Module `i`'s tag slots, each with its centre and normal (base frame).
fn slot_poses<'a>(
    robot: &'a Robot,
    kinematics: &'a Kinematics,
    i: usize,
) -> impl Iterator<Item = (&'a TagSlot, View)> + 'a {
    robot.modules[i].spec.tag_slots.iter().filter_map(move |s| {
        let p = robot.tag_pose(kinematics, i, &s.name)?;
        Some((s, (p.translation.vector, p.rotation * Vector3::z())))
    })
}

/// Centres and normals (base frame) of module `i`'s tag slots, those on `link` only when given.
fn slot_normals(robot: &Robot, kinematics: &Kinematics, i: usize, link: Option<&str>) -> Vec<View> {
    slot_poses(robot, kinematics, i)
        .filter(|(slot, _)| link.is_none_or(|link| slot.link == link))
        .map(|(_, view)| view)
        .collect()
}

/// The slots that turn with module `i`'s joint: on its far link, else on the first modules
/// beyond it that carry any.
fn slots_beyond(robot: &Robot, kinematics: &Kinematics, i: usize, far: &str) -> Vec<View> {
    let own = slot_normals(robot, kinematics, i, Some(far));
    if !own.is_empty() {
        return own;
    }
    let mut next = robot.modules[i].children.clone();
    while !next.is_empty() {
        let normals: Vec<View> = next
            .iter()
            .flat_map(|c| slot_normals(robot, kinematics, *c, None))
            .collect();
        if !normals.is_empty() {
            return normals;
        }
        next = next
            .iter()
            .flat_map(|c| robot.modules[*c].children.clone())
            .collect();
    }
    Vec::new()
}

/// The photo walks are measured from: the last one placed among the others.
#[derive(Clone, Copy)]
struct Last {
    /// Unit vector from the robot to its camera, base frame.
    seen_from: Vector3<f64>,
    /// Its index among the photos given.
    photo: usize,
    /// Whether it is the last photo given (else the later ones could not be placed).
    latest: bool,
    /// The next photo's distance from the robot as a share of this one's, where it should be
    /// taken nearer (see [`nearer`]).
    closer: Option<f64>,
}

/// The share of its frame's narrower field of view that the robot read so far is asked to
/// fill at most: room for a module not yet seen beyond it, and for a hand's aim.
const FRAME_FILL: f64 = 0.8;

/// A photo is asked to come nearer only by more than this share of its distance (less is not
/// worth the steps).
const NEARER_BY: f64 = 0.2;

/// The radius about the read robot's bounding-sphere centre that holds the whole robot, the
/// read part's being `read`: each module `expect` names that is not in the tree adds its
/// extent (each stands on a free port of the read part, or beyond another such): its type's
/// where the inventory tells it, the catalog's largest otherwise. None without `expect` (the
/// photos cannot tell what is left to read) or without an extent for a module left.
fn whole_radius(
    read: f64,
    expectation: Option<&ExpectationCheck>,
    extents: &Extents,
) -> Option<f64> {
    let check = expectation?;
    let unread = check
        .modules
        .saturating_sub(check.placed)
        .max(check.missing.len());
    let named: Vec<f64> = check
        .missing
        .iter()
        .filter_map(|serial| extents.of_missing.get(serial).copied())
        .collect();
    let unnamed = unread - named.len();
    let rest = match (unnamed, extents.largest) {
        (0, _) => 0.0,
        (n, Some(largest)) => n as f64 * largest,
        (_, None) => return None,
    };
    Some(read + named.iter().sum::<f64>() + rest)
}

/// How much nearer than a photo taken `distance` from the centre of the robot's bounding
/// sphere the next should be, as a share of that distance: as near as the sphere (`radius`)
/// still fills at most [`FRAME_FILL`] of `camera`'s narrower field of view, where that is more
/// than [`NEARER_BY`] nearer. Tags read larger decode where they did not, and their corners
/// place the photo more firmly.
fn nearer(radius: f64, distance: f64, camera: &Camera) -> Option<f64> {
    let fits_at = radius / (FRAME_FILL * camera.narrower_half_fov()).sin();
    let share = fits_at / distance;
    (share.is_finite() && share > 0.0 && share < 1.0 - NEARER_BY).then_some(share)
}

/// The suggestion for looking from `direction`, in words relative to the last photo placed
/// (turns and heights about `vertical`), ending with what the photo is for (`goal`).
fn suggestion(
    item: &'static str,
    serial: String,
    side: String,
    direction: Vector3<f64>,
    last: Option<Last>,
    vertical: &Vertical,
    goal: &str,
) -> Suggestion {
    // In the base frame for `azimuth_deg`/`elevation_deg`; about `vertical` for the walk.
    let (azimuth, elevation) = Vertical::base().angles(&direction);
    let (az, el) = (degrees(azimuth), degrees(elevation.clamp(LOWEST, HIGHEST)));
    let (turn, rise) = vertical.angles(&direction);
    let rise = rise.clamp(LOWEST, HIGHEST);
    let (walk, raise) = match last {
        Some(l) => {
            let (a, e) = vertical.angles(&l.seen_from);
            (
                Some(wrap_deg(degrees(turn) - degrees(a))),
                Some(degrees(rise - e.clamp(LOWEST, HIGHEST))),
            )
        }
        None => (None, None),
    };
    let el_words = degrees(rise);
    // A person stands where the last photo was taken; where that photo could not be placed
    // among the others, the walk is from where the last one that could was taken.
    let (back, there) = match last {
        Some(l) if !l.latest => (
            format!(
                "go back to where photo {} was taken (the photos after it show too little of the robot to place them), then ",
                l.photo + 1
            ),
            format!("where photo {} was taken", l.photo + 1),
        ),
        _ => (String::new(), "where the last photo was taken".to_string()),
    };
    let walking = match walk {
        Some(w) if w.abs() < SMALL_DEG => format!("{back}stay about {there}"),
        Some(w) => format!(
            "{back}walk about {:.0}° to your {} around the robot",
            w.abs(),
            if w > 0.0 { "right" } else { "left" }
        ),
        None => format!("stand at {az:.0}° around the robot's base"),
    };
    let height = match raise {
        Some(r) if r.abs() < SMALL_DEG => "keep the camera at the same height".to_string(),
        _ if el_words >= 45.0 => {
            format!("hold the camera high, looking down at about {el_words:.0}°")
        }
        _ if el_words <= 5.0 => "hold the camera low, level with the base".to_string(),
        Some(r) if r > 0.0 => format!("hold the camera higher, about {el_words:.0}° above level"),
        _ => format!("hold the camera lower, about {el_words:.0}° above level"),
    };
    let closer = last.and_then(|l| l.closer);
    let nearer = closer.map_or(String::new(), |c| {
        format!(
            ", coming nearer, to about {:.0} % of that photo's distance from the robot",
            100.0 * c
        )
    });
    Suggestion {
        say: format!("{walking} and {height}{nearer}, {goal}"),
        item,
        serial,
        side,
        direction: [direction.x, direction.y, direction.z],
        azimuth_deg: az,
        elevation_deg: el,
        walk_deg: walk,
        raise_deg: raise,
        from_photo: last.map(|l| l.photo),
        distance_ratio: closer.map(|c| (c * 100.0).round() / 100.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_whole_robot_is_the_part_read_and_each_expected_module_not_read_its_extent() {
        let check = |modules: usize, placed: usize, missing: &[&str]| ExpectationCheck {
            modules,
            placed,
            missing: missing.iter().map(|s| s.to_string()).collect(),
            extra: Vec::new(),
            met: modules == placed && missing.is_empty(),
        };
        let none = Extents::default();
        let largest = Extents {
            largest: Some(0.15),
            ..Extents::default()
        };
        assert_eq!(whole_radius(0.3, Some(&check(4, 4, &[])), &none), Some(0.3));
        let two_unread = Some(&check(4, 2, &["G-001", "T-002"]));
        let whole = whole_radius(0.3, two_unread, &largest).unwrap();
        assert!((whole - 0.6).abs() < 1e-12, "{whole}");
        // A type the inventory tells counts its own extent; the other the catalog's largest.
        let one_known = Extents {
            of_missing: [("T-002".to_string(), 0.05)].into(),
            largest: Some(0.15),
        };
        let whole = whole_radius(0.3, two_unread, &one_known).unwrap();
        assert!((whole - 0.5).abs() < 1e-12, "{whole}");
        // Expected by count only: the count tells how many are left.
        let by_count = whole_radius(0.3, Some(&check(5, 4, &[])), &largest).unwrap();
        assert!((by_count - 0.45).abs() < 1e-12, "{by_count}");
        // Something unread of no known extent, or nothing expected: unknown.
        assert_eq!(whole_radius(0.3, two_unread, &none), None);
        assert_eq!(whole_radius(0.3, None, &largest), None);
    }

    #[test]
    fn a_photo_is_asked_nearer_only_as_far_as_the_robot_still_fits_its_frame() {
        // A 1600 × 1200 photo, fx 1656: its narrower half field of view is atan(600 / 1656);
        // a sphere of 0.1 m fills 80 % of that from 0.1 / sin(0.8 · it) ≈ 0.365 m.
        let camera = Camera::with_fov(1600, 1200, 2.0 * (800.0f64 / 1656.0).atan());
        let fits_at = 0.1 / (0.8 * (600.0f64 / 1656.0).atan()).sin();
        let from_a_metre = nearer(0.1, 1.0, &camera).unwrap();
        assert!((from_a_metre - fits_at).abs() < 1e-9, "{from_a_metre}");
        // Less than a fifth nearer is not asked, nor is stepping back.
        assert_eq!(nearer(0.1, fits_at / 0.85, &camera), None);
        assert!(nearer(0.1, fits_at / 0.75, &camera).is_some());
        assert_eq!(nearer(0.1, 0.3, &camera), None);
    }

    #[test]
    fn views_that_serve_more_items_come_first_and_those_a_photo_was_taken_from_last() {
        let at = |azimuth_deg: f64| {
            let a = azimuth_deg.to_radians();
            Vector3::new(a.cos(), a.sin(), 0.0)
        };
        let suggestion = |serial: &str, azimuth_deg: f64| {
            suggestion(
                "open_end",
                serial.into(),
                "port".into(),
                at(azimuth_deg),
                None,
                &Vertical::base(),
                "",
            )
        };
        let order = |s: &[Suggestion]| s.iter().map(|s| s.serial.clone()).collect::<Vec<_>>();
        let mut out = vec![
            suggestion("a", 90.0),
            suggestion("b", 180.0),
            suggestion("c", 10.0),
            suggestion("d", 30.0),
        ];
        // Photos from 0° and 95°: a (5° off the second) and c (10° off the first) were tried;
        // a and b serve one item each, c and d two each (20° apart).
        in_order(&mut out, &[at(0.0), at(95.0)]);
        assert_eq!(order(&out), ["d", "b", "c", "a"]);
        // No photo near any: the two views 20° apart first, in their order, then the rest.
        let mut out = vec![
            suggestion("a", 90.0),
            suggestion("b", 180.0),
            suggestion("c", 200.0),
            suggestion("d", 300.0),
        ];
        in_order(&mut out, &[at(-20.0)]);
        assert_eq!(order(&out), ["b", "c", "a", "d"]);
    }

    /// Two level photos of a robot whose answer's base frame is upside down: the vertical comes
    /// from the cameras, so "walk to your right" is to the right in the world; photos from one
    /// azimuth (x axes parallel) leave the base's z, turned over where the photos show it
    /// upside down.
    #[test]
    fn walks_are_about_the_vertical_the_photos_show_not_the_base_frame() {
        let from = |azimuth_deg: f64, elevation_deg: f64| {
            let (a, e) = (azimuth_deg.to_radians(), elevation_deg.to_radians());
            Vector3::new(a.cos() * e.cos(), a.sin() * e.cos(), e.sin())
        };
        let camera = |azimuth_deg: f64, elevation_deg: f64| {
            let eye = Point3::from(from(azimuth_deg, elevation_deg) * 2.0);
            crate::render::look_at(eye, Point3::origin())
        };
        // T_base_world of a base read upside down (half a turn about x).
        let flipped = Isometry3::rotation(Vector3::x() * std::f64::consts::PI);
        let cameras = [flipped * camera(0.0, 30.0), flipped * camera(70.0, 20.0)];
        let vertical = Vertical::of(&cameras);
        assert!(
            (vertical.up - flipped * Vector3::z()).norm() < 1e-9,
            "{}",
            vertical.up
        );
        // Next: 60° further round (counter-clockwise seen from above, to the right as one
        // faces the robot), 10° higher.
        let last = (flipped * from(70.0, 20.0)).normalize();
        let target = flipped * from(130.0, 30.0);
        let walk = |vertical: &Vertical| {
            suggestion(
                "gap",
                "x".into(),
                "side".into(),
                target,
                Some(Last {
                    seen_from: last,
                    photo: 1,
                    latest: true,
                    closer: None,
                }),
                vertical,
                "",
            )
        };
        let next = walk(&vertical);
        assert!((next.walk_deg.unwrap() - 60.0).abs() < 0.2, "{next:?}");
        assert!((next.raise_deg.unwrap() - 10.0).abs() < 0.2, "{next:?}");
        assert!(
            next.say.starts_with("walk about 60° to your right"),
            "{}",
            next.say
        );
        assert_eq!(next.from_photo, Some(1));
        // About the flipped base's z the same walk reads as to the left.
        let naive = walk(&Vertical::base());
        assert!((naive.walk_deg.unwrap() + 60.0).abs() < 0.2, "{naive:?}");
        // Photos from one azimuth at two heights do not fix the vertical: the base's z, the
        // right way up as the photos show it, and turned over when it points down the photos.
        let stacked = Vertical::of(&[camera(0.0, 10.0), camera(0.0, 60.0)]);
        assert_eq!(stacked.up, Vector3::z());
        for cameras in [
            vec![flipped * camera(0.0, 30.0)],
            vec![flipped * camera(0.0, 10.0), flipped * camera(0.0, 60.0)],
            // Straight down at an upside-down base.
            vec![flipped * camera(0.0, 89.0)],
        ] {
            let vertical = Vertical::of(&cameras);
            assert_eq!(vertical.up, -Vector3::z());
            assert!((vertical.up.cross(&vertical.ahead) - vertical.left).norm() < 1e-12);
            // So the walk of the first part reads to the right from a single photo too.
            let next = walk(&vertical);
            assert!((next.walk_deg.unwrap() - 60.0).abs() < 0.2, "{next:?}");
        }
    }

    /// Where the last photo given could not be placed among the others, the person is sent
    /// back to the last one that could, and the walk is from there.
    #[test]
    fn a_walk_after_a_photo_that_could_not_be_placed_starts_where_the_last_placed_one_was() {
        let at = |azimuth_deg: f64| {
            let a = azimuth_deg.to_radians();
            Vector3::new(a.cos(), a.sin(), 0.0)
        };
        let from = |photo: usize, latest: bool| {
            suggestion(
                "open_end",
                "x".into(),
                "port".into(),
                at(90.0),
                Some(Last {
                    seen_from: at(0.0),
                    photo,
                    latest,
                    closer: None,
                }),
                &Vertical::base(),
                "",
            )
        };
        let next = from(1, false);
        assert_eq!(next.from_photo, Some(1));
        assert!((next.walk_deg.unwrap() - 90.0).abs() < 0.2, "{next:?}");
        assert!(
            next.say
                .starts_with("go back to where photo 2 was taken (the photos after it show too little of the robot to place them), then walk about 90° to your right"),
            "{}",
            next.say
        );
        assert!(from(1, true).say.starts_with("walk about 90°"));
    }
}
