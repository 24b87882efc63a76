//! Readings that the detected tags fit equally, told apart by the photos' pixels.
//!
//! When a link shows no tag the detector read, readings of the chain can differ only in how
//! that link turns: an `I` module's joint angle traded against its connection angle fits the
//! same detected corners to 1e-12. Such readings put the link's tags in different places, or,
//! an `I` turned a quarter round, different tags in the same places (its four faces swap). A
//! tag the detector could not decode (partly covered, blurred, seen steeply) still shows in
//! the pixels. So, in every photo, wherever two or more readings put one of the link's tags
//! that the photo's detection did not read, each reading's picture of what stands there (its
//! tag's bitmap, drawn where that reading puts it, blurred as much as fits best) is fit to the
//! same pixels by a grey level and a contrast. A reading is refuted when another's pictures
//! fit those pixels better by more than [`REFUTE_CHI2`] times the noise the better fit leaves,
//! summed over every such place, each cell counted once rather than each pixel (the pixels of
//! one cell share their error: blur, a corner a little off).
//!
//! A place says nothing where the best picture is no tag: a contrast not dark on light, or
//! one explaining under [`MIN_EXPLAINED`] of the pixels' variance (the tag covered by
//! something the model does not know of, such as a hand). Pixels that another part of the
//! robot hides in any reading, as the catalog's bodies place it, are left out, and so are
//! places where the readings put tags in different places (each picture would be compared
//! with pixels that show something else for the other).

use std::collections::{HashMap, HashSet};
use std::sync::Arc;

use image::GrayImage;
use nalgebra::{Isometry3, Point2, Point3, Vector3};

use super::chain::refine::Refined;
use super::chain::{Discern, Tree, ViewCamera, differing_modules};
use super::lookup::Resolved;
use crate::camera::Camera;
use crate::render::{body_triangles, raster::Bodies};
use crate::tagfamily::{TagBitmap, TagFamilyCodes};

/// How much better (in cell-counted squared residuals over the noise) one reading's pictures
/// must fit than another's for the other to be refuted: a 5 σ difference.
pub const REFUTE_CHI2: f64 = 25.0;

/// The share of a place's pixel variance the best picture must explain for the place to say
/// anything: under it, no reading's tag is what the pixels show.
pub const MIN_EXPLAINED: f64 = 0.5;

/// The steepest view of a tag that is compared, degrees from facing the camera: steeper, its
/// cells are too narrow across for a picture to be placed on them.
const STEEPEST_VIEW_DEG: f64 = 70.0;

/// Pixels a cell must span (along the tag's shorter side) to be compared: under one, each
/// pixel is a mix of cells that the blur sweep cannot tell from a blur.
const MIN_CELL_PX: f64 = 1.0;

/// The widest blur tried for each picture, σ in cells: wider, a tag's bits have all run
/// together. The blurs tried are every one the box blurs make up to it (see
/// [`box_half_width`]): σ = √(h (h + 1)) / [`SAMPLES_PER_CELL`] cells for h = 0, 1, …
const MAX_BLUR_CELLS: f64 = 1.5;

/// Supersampling of a picture's cells (its blurred bitmap is drawn this many samples a cell).
const SAMPLES_PER_CELL: usize = 4;

/// At most this many pixels a cell are read (a large tag is read every few pixels): bounds
/// the time of one place whatever the photo's size.
const MAX_PIXELS_PER_CELL_SIDE: f64 = 4.0;

/// What the photos show besides the tags detected: their pixels, and every tag on the modules
/// seen (from the inventory), so that a tag the detector did not read can be looked for.
pub struct Evidence<'a> {
    family: Arc<TagFamilyCodes>,
    /// Per photo, in the order given: its image and the IDs its detection read.
    photos: Vec<(&'a GrayImage, HashSet<u32>)>,
    /// Serial → its tags: ID and where on the module.
    tags: HashMap<String, Vec<(u32, crate::catalog::TagSlot)>>,
}

impl<'a> Evidence<'a> {
    /// `photos`: per photo, its gray image and the tag IDs detected in it; `tags`: the
    /// inventory's tags of the modules seen, by ID. `None` for a family the library lacks.
    pub fn new(
        family: &str,
        photos: Vec<(&'a GrayImage, HashSet<u32>)>,
        tags: &HashMap<u32, Resolved>,
    ) -> Option<Self> {
        let family = TagFamilyCodes::get(family)?;
        let mut by_serial: HashMap<String, Vec<(u32, crate::catalog::TagSlot)>> = HashMap::new();
        for (id, r) in tags {
            by_serial
                .entry(r.serial.clone())
                .or_default()
                .push((*id, r.slot.clone()));
        }
        for list in by_serial.values_mut() {
            list.sort_by_key(|(id, _)| *id);
        }
        Some(Evidence {
            family,
            photos,
            tags: by_serial,
        })
    }

    /// The evidence as a chain over these views sees it (`photo_of_view[v]`: the photo view
    /// `v` is).
    pub fn in_views<'e>(&'e self, photo_of_view: &'e [usize]) -> InViews<'e, 'a> {
        InViews {
            evidence: self,
            photo_of_view,
        }
    }
}

/// [`Evidence`] with the chain's views mapped to its photos.
pub struct InViews<'e, 'a> {
    evidence: &'e Evidence<'a>,
    photo_of_view: &'e [usize],
}

/// One reading's tag where it falls in one photo.
struct Placed {
    reading: usize,
    id: u32,
    /// T_camera_tag.
    pose: Isometry3<f64>,
    /// Edge of the black square, metres.
    size: f64,
    bitmap: TagBitmap,
    /// The black square's corners in pixels.
    corners: [Point2<f64>; 4],
    /// Pixels a cell spans along the shorter side.
    cell_px: f64,
    /// The robot's bodies as this reading places them, camera frame.
    bodies: Arc<Bodies>,
}

impl Discern for InViews<'_, '_> {
    fn refuted(&self, views: &[ViewCamera], readings: &[(&Tree, &Refined)]) -> Vec<bool> {
        let n = readings.len();
        // evidence[m][k]: how much better reading m's pictures fit than reading k's.
        let mut evidence = vec![vec![0.0; n]; n];
        let mut pictures = Pictures::default();
        let disagree = links_that_differ(readings);
        for (v, view) in views.iter().enumerate() {
            let Some(&photo) = self.photo_of_view.get(v) else {
                continue;
            };
            let Some((gray, detected)) = self.evidence.photos.get(photo) else {
                continue;
            };
            let placed = self.placed_in_view(v, &view.camera, detected, readings, &disagree);
            for group in same_places(&placed) {
                let members: Vec<&Placed> = group.iter().map(|&k| &placed[k]).collect();
                if let Some(rss) = fits(&members, &view.camera, gray, &mut pictures) {
                    for (a, &(ra, fa)) in rss.iter().enumerate() {
                        for &(rb, fb) in &rss[a + 1..] {
                            evidence[ra][rb] += fb - fa;
                            evidence[rb][ra] += fa - fb;
                        }
                    }
                }
            }
        }
        verdicts(readings, &evidence)
    }
}

/// Which readings the pixel evidence refutes (`evidence[m][k]`: how much better reading `m`'s
/// pictures fit than `k`'s). Evidence between two readings speaks of one choice only where they
/// differ in one module (its mount or install direction): readings that differ from the best
/// in one module, the same for all, may each refute any other, the best included; where they
/// differ in several modules, a reading that differs from the best in one is refuted only by
/// the best or by another that differs in that module alone, and only when none of those beats
/// the best (the other modules' readings are not there to be combined with a new choice of
/// that one).
fn verdicts(readings: &[(&Tree, &Refined)], evidence: &[Vec<f64>]) -> Vec<bool> {
    let best = readings[0].0;
    // Per reading after the best: the one module it differs from the best in, if one.
    let alone: Vec<Option<&str>> = readings[1..]
        .iter()
        .map(|(tree, _)| match differing_modules(best, tree).as_slice() {
            [i] => best.robot.modules[*i].serial.as_deref(),
            _ => None,
        })
        .collect();
    let family = |k: usize| if k == 0 { None } else { alone[k - 1] };
    let n = readings.len();
    let beats = |m: usize, k: usize| m != k && evidence[m][k] > REFUTE_CHI2;
    let one_family = alone.iter().all(|a| a.is_some() && *a == alone[0]);
    if one_family {
        return (0..n).map(|k| (0..n).any(|m| beats(m, k))).collect();
    }
    (0..n)
        .map(|k| {
            let Some(module) = family(k) else {
                return false;
            };
            let members: Vec<usize> = (1..n).filter(|&j| family(j) == Some(module)).collect();
            let best_beaten = members.iter().any(|&j| beats(j, 0));
            !best_beaten && std::iter::once(0).chain(members).any(|m| beats(m, k))
        })
        .collect()
}

impl InViews<'_, '_> {
    /// Every reading's tags that fall in view `v` facing its camera and that its detection did
    /// not read, on the links where the readings disagree.
    fn placed_in_view(
        &self,
        v: usize,
        camera: &Camera,
        detected: &HashSet<u32>,
        readings: &[(&Tree, &Refined)],
        disagree: &HashSet<(&str, &str)>,
    ) -> Vec<Placed> {
        let family = &self.evidence.family;
        let mut out = Vec::new();
        for (r, (tree, refined)) in readings.iter().enumerate() {
            let Some(view_pose) = refined.view_poses.get(v) else {
                continue;
            };
            let camera_from_base = view_pose * refined.base_pose;
            let angles = angles(refined);
            let kinematics = tree.robot.forward(&angles);
            let in_camera: Vec<_> = body_triangles(&tree.robot, &kinematics)
                .into_iter()
                .map(|t| t.map(|p| camera_from_base * p))
                .collect();
            let bodies = Arc::new(Bodies::new(&in_camera));
            for (i, module) in tree.robot.modules.iter().enumerate() {
                let Some(serial) = module.serial.as_deref() else {
                    continue;
                };
                for (id, slot) in self.evidence.tags.get(serial).into_iter().flatten() {
                    if detected.contains(id) || !disagree.contains(&(serial, slot.link.as_str())) {
                        continue;
                    }
                    let Some(link) = kinematics.link(i, &slot.link) else {
                        continue;
                    };
                    let pose = camera_from_base * link * slot.origin.isometry();
                    let Some(bitmap) = family.bitmap(*id) else {
                        continue;
                    };
                    if let Some(p) = place((r, *id), pose, slot.size, bitmap, camera, &bodies) {
                        out.push(p);
                    }
                }
            }
        }
        out
    }
}

/// Each robot module's joint angle as refined (0 where it has none).
fn angles(refined: &Refined) -> Vec<f64> {
    refined
        .joints
        .iter()
        .map(|j| j.as_ref().map_or(0.0, |j| j.angle))
        .collect()
}

/// (serial, link) of the links whose pose in the base frame some two readings put apart (by a
/// millimetre or a degree): only those links' tags can tell the readings apart.
fn links_that_differ<'t>(readings: &[(&'t Tree, &Refined)]) -> HashSet<(&'t str, &'t str)> {
    let poses: Vec<HashMap<(&str, &str), Isometry3<f64>>> = readings
        .iter()
        .map(|(tree, refined)| {
            let kinematics = tree.robot.forward(&angles(refined));
            let mut out = HashMap::new();
            for (i, module) in tree.robot.modules.iter().enumerate() {
                let Some(serial) = module.serial.as_deref() else {
                    continue;
                };
                for link in &module.spec.links {
                    if let Some(pose) = kinematics.link(i, &link.name) {
                        out.insert((serial, link.name.as_str()), pose);
                    }
                }
            }
            out
        })
        .collect();
    let mut differ = HashSet::new();
    let Some(first) = poses.first() else {
        return differ;
    };
    for (key, pose) in first {
        let apart = poses[1..].iter().any(|other| {
            other.get(key).is_none_or(|o| {
                let d = pose.inverse() * o;
                d.translation.vector.norm() > 1e-3 || d.rotation.angle() > 1f64.to_radians()
            })
        });
        if apart {
            differ.insert(*key);
        }
    }
    // A link some reading does not place at all differs too.
    for other in &poses[1..] {
        for key in other.keys() {
            if !first.contains_key(key) {
                differ.insert(*key);
            }
        }
    }
    differ
}

/// The tag at `pose` (T_camera_tag) as it falls in the photo: facing the camera within
/// [`STEEPEST_VIEW_DEG`], wholly in front of it, some of it in the image, its cells wide
/// enough.
fn place(
    (reading, id): (usize, u32),
    pose: Isometry3<f64>,
    size: f64,
    bitmap: TagBitmap,
    camera: &Camera,
    bodies: &Arc<Bodies>,
) -> Option<Placed> {
    let normal = pose.rotation * Vector3::z();
    let toward = -pose.translation.vector.normalize();
    if normal.dot(&toward) < STEEPEST_VIEW_DEG.to_radians().cos() {
        return None;
    }
    let h = size / 2.0;
    let square = [(-h, -h), (h, -h), (h, h), (-h, h)];
    let mut corners = [Point2::origin(); 4];
    for (k, (x, y)) in square.iter().enumerate() {
        corners[k] = camera.project(&(pose * Point3::new(*x, *y, 0.0)))?;
    }
    if !corners.iter().any(|c| camera.contains(c)) {
        return None;
    }
    let side = |a: usize, b: usize| (corners[a] - corners[b]).norm();
    let shorter = (0..4)
        .map(|k| side(k, (k + 1) % 4))
        .fold(f64::INFINITY, f64::min);
    let cell_px = shorter / f64::from(bitmap.width_at_border);
    (cell_px >= MIN_CELL_PX).then(|| Placed {
        reading,
        id,
        pose,
        size,
        bitmap,
        corners,
        cell_px,
        bodies: bodies.clone(),
    })
}

/// Groups of placed tags of different readings at one place: the same square, corner for
/// corner up to a quarter turn, within half a cell. Only groups of two or more readings.
fn same_places(placed: &[Placed]) -> Vec<Vec<usize>> {
    let mut taken = vec![false; placed.len()];
    let mut groups = Vec::new();
    for a in 0..placed.len() {
        if taken[a] {
            continue;
        }
        let mut group = vec![a];
        for b in a + 1..placed.len() {
            let (pa, pb) = (&placed[a], &placed[b]);
            if taken[b] || group.iter().any(|&g| placed[g].reading == pb.reading) {
                continue;
            }
            let tolerance = 0.5 * pa.cell_px.min(pb.cell_px);
            let coincide = (0..4).any(|shift| {
                (0..4).all(|k| (pa.corners[k] - pb.corners[(k + shift) % 4]).norm() <= tolerance)
            });
            if coincide {
                group.push(b);
            }
        }
        if group.len() >= 2 {
            for &g in &group {
                taken[g] = true;
            }
            groups.push(group);
        }
    }
    groups
}

/// Each member's picture fit to the pixels of their place: per member, (its reading, its
/// squared residuals at its best blur over the noise the best member leaves, counted per cell);
/// `None` where the place says nothing (no picture is a tag, or too few pixels are in view).
fn fits(
    members: &[&Placed],
    camera: &Camera,
    gray: &GrayImage,
    pictures: &mut Pictures,
) -> Option<Vec<(usize, f64)>> {
    let first = members[0];
    let cells = f64::from(first.bitmap.width);
    // The whole drawing, quiet border included, of the first member bounds the pixels read.
    let scale = cells / f64::from(first.bitmap.width_at_border);
    let h = first.size * scale / 2.0;
    let drawing: Vec<Point2<f64>> = [(-h, -h), (h, -h), (h, h), (-h, h)]
        .iter()
        .map(|(x, y)| camera.project(&(first.pose * Point3::new(*x, *y, 0.0))))
        .collect::<Option<_>>()?;
    // The drawing's bounding box, within the image.
    let (x0, y0, x1, y1) = drawing.iter().fold(
        (
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        ),
        |(x0, y0, x1, y1), p| (x0.min(p.x), y0.min(p.y), x1.max(p.x), y1.max(p.y)),
    );
    let (x0, y0) = (x0.max(0.0), y0.max(0.0));
    let (x1, y1) = (
        x1.min(f64::from(gray.width())),
        y1.min(f64::from(gray.height())),
    );
    let cell_px = members
        .iter()
        .map(|m| m.cell_px)
        .fold(f64::INFINITY, f64::min);
    let stride = (cell_px / MAX_PIXELS_PER_CELL_SIDE).floor().max(1.0) as usize;

    // Per member: which of its cells another body hides (ray from the camera to the cell's
    // centre blocked short of it).
    let hidden: Vec<Vec<bool>> = members.iter().map(|m| hidden_cells(m)).collect();
    // Per pixel read: its grey level and, per member, where it falls on that member's drawing.
    let mut levels: Vec<f64> = Vec::new();
    let mut at: Vec<Vec<(f64, f64)>> = vec![Vec::new(); members.len()];
    let mut y = y0.floor() as usize;
    while (y as f64) < y1 {
        let mut x = x0.floor() as usize;
        while (x as f64) < x1 {
            let pixel = Point2::new(x as f64 + 0.5, y as f64 + 0.5);
            let ray = camera.pixel_to_normalized(pixel);
            let ray = Vector3::new(ray.x, ray.y, 1.0);
            let spots: Option<Vec<(f64, f64)>> = members
                .iter()
                .zip(&hidden)
                .map(|(m, hidden)| {
                    let (u, v) = on_drawing(m, &ray)?;
                    let n = m.bitmap.width as usize;
                    let (cu, cv) = (u.floor() as usize, v.floor() as usize);
                    (u >= 0.0 && v >= 0.0 && cu < n && cv < n && !hidden[cv * n + cu])
                        .then_some((u, v))
                })
                .collect();
            if let Some(spots) = spots {
                levels.push(f64::from(gray.get_pixel(x as u32, y as u32).0[0]));
                for (k, s) in spots.into_iter().enumerate() {
                    at[k].push(s);
                }
            }
            x += stride;
        }
        y += stride;
    }
    // At least a quarter of the drawing's cells in view, to say anything.
    let pixels_per_cell = (cell_px / stride as f64).powi(2);
    if (levels.len() as f64) < 0.25 * cells * cells * pixels_per_cell || levels.len() < 16 {
        return None;
    }
    let mean = levels.iter().sum::<f64>() / levels.len() as f64;
    let total: f64 = levels.iter().map(|l| (l - mean).powi(2)).sum();
    if total <= 0.0 {
        return None;
    }
    let rss: Vec<f64> = members
        .iter()
        .zip(&at)
        .map(|(m, spots)| best_fit(m, spots, &levels, pictures))
        .collect();
    let best = rss.iter().copied().fold(f64::INFINITY, f64::min);
    if !best.is_finite() || 1.0 - best / total < MIN_EXPLAINED {
        return None;
    }
    let noise = (best / (levels.len() as f64 - 3.0)).max(1e-9);
    Some(
        members
            .iter()
            .zip(rss)
            .map(|(m, r)| (m.reading, r / noise / pixels_per_cell))
            .collect(),
    )
}

/// Where `ray` (camera frame, through a pixel) meets the member's tag plane, in cells of its
/// whole drawing from the top-left (x right, y down the upright tag).
fn on_drawing(m: &Placed, ray: &Vector3<f64>) -> Option<(f64, f64)> {
    let normal = m.pose.rotation * Vector3::z();
    let origin = m.pose.translation.vector;
    let along = normal.dot(ray);
    if along.abs() < 1e-12 {
        return None;
    }
    let s = normal.dot(&origin) / along;
    let local = m.pose.inverse() * Point3::from(ray * s);
    let cells = f64::from(m.bitmap.width);
    let edge = m.size * cells / f64::from(m.bitmap.width_at_border);
    Some((
        (local.x / edge + 0.5) * cells,
        (0.5 - local.y / edge) * cells,
    ))
}

/// Per cell of the member's drawing (row-major): whether a body of its reading's robot stands
/// between the camera and the cell's centre.
fn hidden_cells(m: &Placed) -> Vec<bool> {
    let n = m.bitmap.width as usize;
    let cells = n as f64;
    let edge = m.size * cells / f64::from(m.bitmap.width_at_border);
    let mut out = Vec::with_capacity(n * n);
    for cy in 0..n {
        for cx in 0..n {
            let x = ((cx as f64 + 0.5) / cells - 0.5) * edge;
            let y = (0.5 - (cy as f64 + 0.5) / cells) * edge;
            let p = m.pose * Point3::new(x, y, 0.0);
            out.push(m.bodies.hide(&Point3::origin(), &p));
        }
    }
    out
}

/// The least squared residual of `levels` against the member's picture at `spots`, over the
/// blurs tried, a grey level and a contrast fit (the contrast dark on light; infinite where no
/// blur gives one).
fn best_fit(m: &Placed, spots: &[(f64, f64)], levels: &[f64], pictures: &mut Pictures) -> f64 {
    let mut best = f64::INFINITY;
    for half in 0..=box_half_width(MAX_BLUR_CELLS) {
        let picture = pictures.get(m, half);
        let values: Vec<f64> = spots.iter().map(|&(u, v)| picture.at(u, v)).collect();
        if let Some(rss) = fit_grey_and_contrast(&values, levels) {
            best = best.min(rss);
        }
    }
    best
}

/// Pictures made so far, by tag ID and box half-width.
#[derive(Default)]
struct Pictures(HashMap<(u32, usize), Picture>);

impl Pictures {
    fn get(&mut self, m: &Placed, half: usize) -> &Picture {
        self.0
            .entry((m.id, half))
            .or_insert_with(|| blurred(&m.bitmap, half))
    }
}

/// The half-width, in samples, of each of three box blurs in a row that make a Gaussian of
/// `sigma_cells` cells: `3 (w² − 1) / 12 = σ²` for the width `w = 2 half + 1` (to within a few
/// per cent, at a cost that does not grow with the blur).
fn box_half_width(sigma_cells: f64) -> usize {
    let sigma = sigma_cells * SAMPLES_PER_CELL as f64;
    (((4.0 * sigma * sigma + 1.0).sqrt() - 1.0) / 2.0).round() as usize
}

/// Least squares of `levels ≈ a + c·values` with `c > 0` (white reads lighter): the squared
/// residuals, or `None` when the fit is not dark on light.
fn fit_grey_and_contrast(values: &[f64], levels: &[f64]) -> Option<f64> {
    let n = values.len() as f64;
    let (mv, ml) = (
        values.iter().sum::<f64>() / n,
        levels.iter().sum::<f64>() / n,
    );
    let (mut svv, mut svl, mut sll) = (0.0, 0.0, 0.0);
    for (v, l) in values.iter().zip(levels) {
        let (dv, dl) = (v - mv, l - ml);
        svv += dv * dv;
        svl += dv * dl;
        sll += dl * dl;
    }
    if svv <= 1e-12 || svl <= 0.0 {
        return None;
    }
    Some((sll - svl * svl / svv).max(0.0))
}

/// A drawing's cells (white 1, black 0) blurred by a Gaussian of `sigma` cells, sampled
/// [`SAMPLES_PER_CELL`] times a cell, with the quiet border's white beyond the drawing.
struct Picture {
    samples: Vec<f64>,
    side: usize,
    pad: usize,
}

impl Picture {
    /// The value at (`u`, `v`) cells from the drawing's top-left, bilinear between samples.
    fn at(&self, u: f64, v: f64) -> f64 {
        let s = SAMPLES_PER_CELL as f64;
        let (x, y) = (u * s - 0.5 + self.pad as f64, v * s - 0.5 + self.pad as f64);
        let max = (self.side - 1) as f64;
        let (x, y) = (x.clamp(0.0, max), y.clamp(0.0, max));
        let (x0, y0) = (x.floor() as usize, y.floor() as usize);
        let (x1, y1) = ((x0 + 1).min(self.side - 1), (y0 + 1).min(self.side - 1));
        let (fx, fy) = (x - x0 as f64, y - y0 as f64);
        let get = |x: usize, y: usize| self.samples[y * self.side + x];
        (get(x0, y0) * (1.0 - fx) + get(x1, y0) * fx) * (1.0 - fy)
            + (get(x0, y1) * (1.0 - fx) + get(x1, y1) * fx) * fy
    }
}

/// The drawing's picture blurred by three box blurs in a row, `half` samples either side
/// (see [`box_half_width`]).
fn blurred(bitmap: &TagBitmap, half: usize) -> Picture {
    let s = SAMPLES_PER_CELL;
    let pad = 3 * half + 1;
    let n = bitmap.width as usize * s;
    let side = n + 2 * pad;
    let mut samples = vec![1.0; side * side];
    for y in 0..n {
        for x in 0..n {
            if !bitmap.is_white((x / s) as u32, (y / s) as u32) {
                samples[(y + pad) * side + x + pad] = 0.0;
            }
        }
    }
    if half > 0 {
        let mut line = vec![0.0; side];
        for _ in 0..3 {
            for (step, across) in [(1, side), (side, 1)] {
                for a in 0..side {
                    for (b, l) in line.iter_mut().enumerate() {
                        *l = samples[a * across + b * step];
                    }
                    box_mean(&line, half, |b, v| samples[a * across + b * step] = v);
                }
            }
        }
    }
    Picture { samples, side, pad }
}

/// Each sample's mean over `half` samples either side, the ends repeated beyond the line.
fn box_mean(line: &[f64], half: usize, mut put: impl FnMut(usize, f64)) {
    let last = line.len() - 1;
    let width = (2 * half + 1) as f64;
    let mut sum: f64 = (0..=2 * half)
        .map(|k| line[k.saturating_sub(half).min(last)])
        .sum();
    for b in 0..line.len() {
        put(b, sum / width);
        let leaving = line[b.saturating_sub(half)];
        let entering = line[(b + half + 1).min(last)];
        sum += entering - leaving;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Three box blurs `half` samples either side spread a step edge over a profile of
    /// variance h (h + 1) samples², the σ² that `box_half_width` promises, and keep the
    /// picture's black.
    #[test]
    fn the_box_blurs_spread_an_edge_by_the_sigma_promised() {
        // Black on the left half, its two edges (from the white padding, and to the white
        // half) farther apart than the widest blur's reach.
        let width = 20u32;
        let cells = (0..width * width).map(|k| k % width >= width / 2).collect();
        let bitmap = TagBitmap {
            width,
            cells,
            border_start: 1,
            width_at_border: 8,
        };
        for sigma_cells in [0.4, 0.8, 1.5] {
            let half = box_half_width(sigma_cells);
            let sharp = blurred(&bitmap, 0);
            let picture = blurred(&bitmap, half);
            let row = picture.side / 2;
            let line: Vec<f64> = (0..picture.side)
                .map(|x| picture.samples[row * picture.side + x])
                .collect();
            // The profile's rise is the blur's kernel across the edge to white.
            let slope: Vec<f64> = line.windows(2).map(|w| (w[1] - w[0]).max(0.0)).collect();
            let total: f64 = slope.iter().sum();
            let mean = slope
                .iter()
                .enumerate()
                .map(|(k, s)| k as f64 * s)
                .sum::<f64>()
                / total;
            let variance = slope
                .iter()
                .enumerate()
                .map(|(k, s)| (k as f64 - mean).powi(2) * s)
                .sum::<f64>()
                / total;
            let promised = (half * (half + 1)) as f64;
            assert!(
                (variance - promised).abs() < 1e-6 * promised.max(1.0),
                "{variance} against {promised}"
            );
            let sigma = promised.sqrt() / SAMPLES_PER_CELL as f64;
            assert!(
                (sigma - sigma_cells).abs() < 0.15,
                "{sigma} cells against {sigma_cells}"
            );
            // The black in it, however spread (the padding is white and wider than the blur).
            let black = |p: &Picture| p.samples.iter().map(|v| 1.0 - v).sum::<f64>();
            assert!((black(&picture) - black(&sharp)).abs() < 1e-6 * black(&sharp));
        }
    }

    /// The grey level and contrast fit reads white lighter than black or not at all.
    #[test]
    fn a_picture_fits_only_dark_on_light() {
        let values = [0.0, 1.0, 0.0, 1.0, 1.0];
        let levels = [20.0, 200.0, 22.0, 198.0, 201.0];
        let rss = fit_grey_and_contrast(&values, &levels).unwrap();
        assert!(rss < 10.0, "{rss}");
        let inverted: Vec<f64> = levels.iter().map(|l| 255.0 - l).collect();
        assert!(fit_grey_and_contrast(&values, &inverted).is_none());
    }
}
