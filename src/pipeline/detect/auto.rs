//! The decimation chosen from the tags found, when a request names none: a coarse pass over
//! the whole image, then a finer pass only where the robot can be and only when the tags
//! found say that a smaller one could have been missed.
//!
//! The rule. The C detector finds a tag whose shorter side spans at least [`LIMIT_PX`]
//! pixels of the decimated image (a property of the detector, checked by the test
//! `the_detector_finds_tags_down_to_its_limit` on clean synthetic tags at several in-plane
//! rotations and foreshortenings). Every tag of the robot has one of the catalog's sizes, so a
//! tag the inventory knows, found with its longer side `s` px (about its size facing the
//! camera), says that a tag of the catalog's smallest size at the same distance spans
//! `s · smallest / its size`, and, seen [`STEEPEST_VIEW_DEG`] from facing the camera, `cos` of
//! that on its shorter side. (Tags the inventory does not know say nothing of sizes: the rule
//! then looks for tags as small as the smallest found.) If that smallest tag, over all the
//! tags found, clears the limit at the coarse decimation, the coarse pass found what there is.
//! If not, a second pass reads the image at the largest decimation (1.5 or 1) at which it
//! does, over the part of the image where the robot's other tags can be: around each of its
//! tags found, two modules' extent at that tag's scale (a module none of whose tags the coarse
//! pass found is attached to one whose tags it did). Then every tag not yet read at full
//! resolution is read again at decimate 1 in a window around it, so that the corners are
//! those of a full-resolution pass (coarse to fine: quads found cheaply, corners as accurate
//! as ever). A coarse pass that finds nothing leaves nothing to scale from: the whole image is
//! read again at decimate 1.5, and at 1 if that finds nothing either; the rule then scales from
//! the tags the finer reading found (a robot far away shows only tags too small for the coarse
//! pass, and its smallest ones may be too small for 1.5 as well).
//!
//! Tags under the limit even at full resolution. When the rule's decimation is under 1 (the
//! smallest tag it looks for spans fewer than [`LIMIT_PX`] pixels of the image itself), the
//! robot's part of the image is read once more on a copy enlarged [`upscale::FACTOR`] times,
//! where the quad search has the pixels it needs for tags a little smaller than the limit and
//! the bits still decode (see `upscale`). Only where the copy is no larger than the image (the
//! robot's part a quarter of it or less: a far robot, whose tags are the small ones), so that
//! it costs no more than a full-resolution pass over the photo.
//!
//! Contrast. The first pass skips the parts of the image whose grey levels differ by less than
//! [`CLEAR_CONTRAST`] within a few pixels (a smooth background, faint texture: most of the
//! detector's work on such a photo), and so finds only tags whose border and quiet zone differ
//! by more. The robot's tags found say how faint its others can be: when the faintest of them
//! is at least [`FAINTER`] times that floor, every later pass keeps it; when it is fainter (dim
//! light, a shaded face), the robot's part of the image is read again at the library's own
//! floor, at the decimation the scale calls for, and so are the windows. The whole-image passes
//! after a first pass that found nothing read at the library's floor too. A window, there for
//! one tag found, is read at [`WINDOW_FLOOR_SHARE`] of that tag's own contrast where that is
//! higher: its edges still read in full, and the background's fainter texture, most of a
//! window's work, is skipped (on the real photo 34139872 scaled up five times, its 16 windows
//! took 27 % fewer instructions, with the same corners). A tag that floor loses (lit from one
//! side, part of its edge fainter) is read again at the pass's floor.
//!
//! Blur. A defocused photo (or a tag only a few pixels per cell) mixes neighbouring cells, and
//! the detector reads a tag's bits fainter than its border: [`sharpen::bit_clarity`] measures
//! this on each tag found. When the least clear one is under [`sharpen::CLEAR_BITS`], a tag a
//! little smaller or more blurred would not decode at all, so the robot's part of the image is
//! read once more with the blur undone: measured on that tag and deconvolved by its Wiener
//! filter (see `deblur`), read at the decimation the part was read at. A part too large for
//! the filter ([`deblur::MAX_PIXELS`]) is sharpened instead by an unsharp mask half a cell of
//! that tag wide, at the decimation it was read at or the coarser one the blur allows (the
//! coarsest of 4, 3, 2 and 1.5 no wider than the mask, and coarser than 2 only where the
//! smallest tag looked for still clears [`LIMIT_PX`] there). Either way the tags only that
//! reading finds are added with the copy's corners (see `deblur` and `sharpen`). A blur that
//! leaves no tag decodable leaves nothing to measure: such a photo gets no such pass here; it
//! is read again deconvolved by the blur other photos of the robot measured
//! ([`detect_deblurred`]), or, where none measured one, by the blur searched for on it
//! ([`search_blur`]).
//!
//! A large blurred photo. A photo too large to deconvolve whole whose sharpest edges are
//! blurred over several pixels holds no detail that a copy reduced by about that much loses
//! (see `reduce`, which measures it): the rule reads that copy instead, its first pass at the
//! photo's coarse decimation (the copy's 1 where it is reduced by 2 or more: the same
//! decimated image), faint bits sharpened, never deconvolved (the copy stands for a photo too
//! large for the filter). Then every tag not found on the sharpened copy is read again at the
//! photo's full resolution in a window around it, so that its corners are a full-resolution
//! reading's wherever one decodes it (on a render defocused 3 px, half the corner error of the
//! copy's own).
//!
//! Tags farther from the camera than the farthest found, or seen more steeply than
//! [`STEEPEST_VIEW_DEG`], may be missed; send `decimate` to read the whole image at one
//! decimation.

use std::collections::HashMap;
use std::time::Instant;

use image::GrayImage;
use serde::Serialize;

use super::{
    AprilTagDetector, Detection, LIBRARY_CONTRAST, LIBRARY_OUTLINE_POINTS, deblur, reduce, sharpen,
    sort_detections, upscale,
};
use crate::catalog::ModuleTypeSpec;
use crate::model::Catalog;
use crate::pipeline::ms;

/// The coarse pass's decimation (the C library decimates by whole factors or by 1.5).
pub const COARSE_DECIMATE: f32 = 2.0;

/// The finer readings after the coarse one, in turn (the C library decimates by whole factors
/// or by 1.5).
const FINER_DECIMATIONS: [f32; 2] = [1.5, 1.0];

/// The decimations a sharpened copy may be read at, coarsest first (see `detect`).
const SHARPENED_DECIMATIONS: [f32; 4] = [4.0, 3.0, 2.0, 1.5];

/// Shorter side, in pixels of the decimated image, at which the detector still finds a tag.
pub const LIMIT_PX: f64 = 12.0;

/// The floor of [`AprilTagDetector::set_min_contrast`] for the first pass, and for every
/// later one when the tags found allow it (grey levels of 255). A floor skips the parts of
/// the image whose levels differ by less within a few pixels: a smooth background or faint
/// texture, where the library's own floor ([`LIBRARY_CONTRAST`]) spends most of its time
/// following the noise (a rendered 1 MP photo: 15–20 ms at 5, 3–5 ms at this).
pub const CLEAR_CONTRAST: u8 = 20;

/// How much fainter than the faintest of the robot's tags found another of its tags is
/// provided for: a face turned from the light, in shadow, or a tag printed paler. Tags found
/// at least this many times [`CLEAR_CONTRAST`] apart (border against quiet zone) let the
/// robot's other tags be read at that floor; fainter ones call for the library's.
pub const FAINTER: f64 = 4.0;

/// The steepest view of a tag the rule provides for, degrees from facing the camera.
pub const STEEPEST_VIEW_DEG: f64 = 60.0;

/// A rectangle of the image, `[x0, y0, x1, y1]` pixels (x1, y1 exclusive).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Region(pub [u32; 4]);

impl Region {
    pub fn whole(gray: &GrayImage) -> Self {
        Region([0, 0, gray.width(), gray.height()])
    }

    /// The part of it inside a `width` × `height` image.
    pub fn clamped(self, width: u32, height: u32) -> Self {
        let [x0, y0, x1, y1] = self.0;
        let (x1, y1) = (x1.min(width), y1.min(height));
        Region([x0.min(x1), y0.min(y1), x1, y1])
    }

    /// The same with its top-left corner moved up and left to a multiple of [`ALIGN`].
    pub fn aligned(self) -> Self {
        let [x0, y0, x1, y1] = self.0;
        Region([x0 - x0 % ALIGN, y0 - y0 % ALIGN, x1, y1])
    }
}

/// One reading of the image by the detector: how it was decimated, where and what it found.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DetectionPass {
    /// 0.5 for a pass over a copy enlarged twice (see `upscale`).
    pub decimate: f32,
    /// The grey levels a tag's border and quiet zone had to differ by to be found
    /// ([`AprilTagDetector::set_min_contrast`]); for windows, the lowest of their floors.
    pub contrast: u8,
    /// The parts of the image read (one, or a window around each tag read again).
    pub regions: Vec<Region>,
    pub tags: usize,
    /// The unsharp mask's width in pixels, for a pass over a sharpened copy of the image.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sharpened: Option<f64>,
    /// The blur's σ in pixels, for a pass over a copy deconvolved by it (see `deblur`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub deblurred: Option<f64>,
    /// The factor the photo was reduced by before this pass, where its edges said it could be
    /// (see `reduce`); the pass's figures are then the photo's (regions and widths in its
    /// pixels, the decimation times this).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reduced: Option<u32>,
    /// Milliseconds the pass took, the copy it reads made included (reduced, sharpened,
    /// deconvolved, enlarged; for the first pass, the measure of the photo's sharpness that
    /// chose whether to reduce it): where the detection stage's time went, for the end-to-end
    /// bench. Not in answers, which stay the same for the same photo (their times are all in
    /// `timings_ms`, per stage).
    #[serde(skip)]
    pub ms: f64,
}

impl DetectionPass {
    /// A pass begun at `start`, timed to now, with no reduced, sharpened or deconvolved copy
    /// (the callers that read one set those fields).
    pub fn timed(
        (decimate, contrast): (f32, u8),
        regions: Vec<Region>,
        tags: usize,
        start: Instant,
    ) -> Self {
        DetectionPass {
            decimate,
            contrast,
            regions,
            tags,
            sharpened: None,
            deblurred: None,
            reduced: None,
            ms: ms(start),
        }
    }

    /// The same pass over a copy reduced by `f`, in the photo's terms.
    fn enlarged(self, f: u32) -> Self {
        let scale = f64::from(f);
        DetectionPass {
            decimate: self.decimate * f as f32,
            regions: self
                .regions
                .into_iter()
                .map(|Region(r)| Region(r.map(|v| v * f)))
                .collect(),
            sharpened: self.sharpened.map(|w| w * scale),
            deblurred: self.deblurred.map(|s| s * scale),
            reduced: Some(f),
            ..self
        }
    }
}

/// What the catalog says of the sizes of tags and modules, the rule's scale.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TagScale {
    /// Sides of the smallest and largest tags on any module type, metres.
    pub smallest_tag: f64,
    pub largest_tag: f64,
    /// A bound on any module's size, metres: the largest distance two of its frames (input,
    /// outputs, tool, tags) can be apart.
    pub module_extent: f64,
}

impl TagScale {
    /// The catalog's scale; `None` when no module type has a tag.
    pub fn of(catalog: &Catalog) -> Option<Self> {
        let sizes = catalog
            .types
            .values()
            .flat_map(|t| t.tag_slots.iter().map(|s| s.size));
        let (smallest_tag, largest_tag) =
            sizes.fold((f64::MAX, 0.0f64), |(lo, hi), s| (lo.min(s), hi.max(s)));
        let module_extent = catalog
            .types
            .values()
            .map(module_type_extent)
            .fold(0.0f64, f64::max);
        (largest_tag > 0.0 && smallest_tag <= largest_tag).then_some(TagScale {
            smallest_tag,
            largest_tag,
            module_extent,
        })
    }
}

/// A bound on the size of a module of type `t`, metres: the largest distance two of its frames
/// (input, outputs, tool, tags) can be apart. Two frames are at most the sum of their distances
/// from its origin apart, whatever its joint angle: the sum of its two farthest frames.
pub fn module_type_extent(t: &ModuleTypeSpec) -> f64 {
    let distance = |xyz: [f64; 3]| xyz.iter().map(|v| v * v).sum::<f64>().sqrt();
    let mut reach: Vec<f64> = std::iter::once(distance(t.input.origin.xyz))
        .chain(t.outputs.iter().map(|o| distance(o.origin.xyz)))
        .chain(t.tool_frame.iter().map(|f| distance(f.origin.xyz)))
        .chain(t.tag_slots.iter().map(|s| distance(s.origin.xyz)))
        .collect();
    reach.sort_by(|a, b| b.total_cmp(a));
    reach.iter().take(2).sum()
}

fn side(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// The four sides of a detected quad, pixels.
fn sides(d: &Detection) -> impl Iterator<Item = f64> + '_ {
    (0..4).map(|k| side(d.corners[k], d.corners[(k + 1) % 4]))
}

/// The longer side of a detected quad, pixels.
fn longer_side(d: &Detection) -> f64 {
    sides(d).fold(0.0, f64::max)
}

/// The shorter side of a detected quad, pixels.
pub(super) fn shorter_side(d: &Detection) -> f64 {
    sides(d).fold(f64::MAX, f64::min)
}

/// A tag found and, when the inventory knows its ID, its side in metres.
struct Scaled<'a> {
    tag: &'a Detection,
    size: Option<f64>,
}

/// The robot's tags among those found: the ones the inventory knows, or all of them when it
/// knows none (an unregistered robot, or `/v1/detections` on any tags).
fn robot_tags<'a>(found: &'a [Detection], sizes: &HashMap<u32, f64>) -> Vec<Scaled<'a>> {
    let known: Vec<Scaled> = found
        .iter()
        .filter_map(|tag| sizes.get(&tag.id).map(|&s| Scaled { tag, size: Some(s) }))
        .collect();
    if known.is_empty() {
        found.iter().map(|tag| Scaled { tag, size: None }).collect()
    } else {
        known
    }
}

/// The decimation at which the smallest tag the robot may show at the distance of the
/// farthest tag found still clears the detector's limit (see the module's text). Tags the
/// inventory does not know say nothing of the catalog's sizes: the rule then looks for tags
/// as small as the smallest found.
fn needed_decimation(robot: &[Scaled], scale: Option<TagScale>) -> f64 {
    let smallest = robot
        .iter()
        .map(|t| match (scale, t.size) {
            (Some(scale), Some(size)) => longer_side(t.tag) / size * scale.smallest_tag,
            _ => longer_side(t.tag),
        })
        .fold(f64::MAX, f64::min);
    smallest * STEEPEST_VIEW_DEG.to_radians().cos() / LIMIT_PX
}

/// The floor the robot's other tags can be read at (see [`FAINTER`]): [`CLEAR_CONTRAST`] when
/// the faintest of its tags found, of those whose rings lie in the image, has border and
/// quiet zone at least [`FAINTER`] times that apart; the library's floor when it is fainter or
/// no tag's rings can be read.
fn needed_contrast(robot: &[Scaled], gray: &GrayImage) -> u8 {
    let faintest = robot
        .iter()
        .filter_map(|t| sharpen::ring_contrast(t.tag, gray))
        .min_by(f64::total_cmp);
    match faintest {
        Some(c) if c >= FAINTER * f64::from(CLEAR_CONTRAST) => CLEAR_CONTRAST,
        _ => LIBRARY_CONTRAST,
    }
}

/// Where the robot's other tags can be: around each of its tags found, two modules' extent at
/// that tag's scale (a module none of whose tags were found is attached to one whose tags
/// were: its tags lie within that module's extent and its own of a tag found); the bounding
/// box of those squares. The whole image when none of the tags found is the inventory's (they
/// need not be a robot's) or the catalog has no tags.
fn robot_region(robot: &[Scaled], scale: Option<TagScale>, gray: &GrayImage) -> Region {
    let Some(scale) = scale else {
        return Region::whole(gray);
    };
    let (mut lo, mut hi) = ([f64::MAX; 2], [f64::MIN; 2]);
    for t in robot {
        let Some(size) = t.size else {
            return Region::whole(gray);
        };
        let margin = 2.0 * scale.module_extent * longer_side(t.tag) / size;
        for p in t.tag.corners {
            for k in 0..2 {
                lo[k] = lo[k].min(p[k] - margin);
                hi[k] = hi[k].max(p[k] + margin);
            }
        }
    }
    let clip = |v: f64, max: u32| v.clamp(0.0, f64::from(max)) as u32;
    let (w, h) = (gray.width(), gray.height());
    Region([
        clip(lo[0].floor(), w),
        clip(lo[1].floor(), h),
        clip(hi[0].ceil(), w),
        clip(hi[1].ceil(), h),
    ])
}

/// The same tag found twice: one ID, centres within a quarter of its side.
fn same_tag(a: &Detection, b: &Detection) -> bool {
    a.id == b.id && a.family == b.family && side(a.center, b.center) < longer_side(a) / 4.0
}

/// The detector's reading at `decimate` and `contrast` over `regions` (each aligned), noted in
/// `passes`; each tag with the decimation it was read at.
fn pass(
    detector: &mut AprilTagDetector,
    gray: &GrayImage,
    (decimate, contrast): (f32, u8),
    regions: Vec<Region>,
    passes: &mut Vec<DetectionPass>,
) -> Vec<(Detection, f32)> {
    let start = Instant::now();
    detector.detector.set_decimation(decimate);
    detector.set_min_contrast(contrast);
    let mut found = Vec::new();
    for &region in &regions {
        found.extend(
            detector
                .detect_region(gray, region)
                .into_iter()
                .map(|d| (d, decimate)),
        );
    }
    passes.push(DetectionPass::timed(
        (decimate, contrast),
        regions,
        found.len(),
        start,
    ));
    found
}

/// Tags of the image at the decimation chosen from the tags found (see the module's text), with
/// the passes that found them. `sizes` gives the side in metres of the IDs the inventory knows
/// among those it is asked. The detector's other settings are the configured ones.
///
/// A photo too large to deconvolve whole whose sharpest edges are blurred over several pixels
/// is read by that rule on a copy reduced to the resolution its sharpness carries (see
/// `reduce` and the module's text), and its tags and passes are taken back to its pixels.
pub fn detect(
    detector: &mut AprilTagDetector,
    gray: &GrayImage,
    scale: Option<TagScale>,
    sizes: &mut dyn FnMut(&[u32]) -> HashMap<u32, f64>,
) -> (Vec<Detection>, Vec<DetectionPass>) {
    let start = Instant::now();
    // A photo small enough to deconvolve is read at its own resolution, its blur undone there.
    let f = if deblurrable(gray) {
        1
    } else {
        reduce::factor(gray)
    };
    if f == 1 {
        let measured = ms(start);
        let (found, mut passes) = read(detector, gray, scale, sizes, COARSE_DECIMATE, Blur::Undo);
        with_time_before(&mut passes, measured);
        return (sorted(found), passes);
    }
    // The first pass at the photo's coarse decimation still (the copy holds what that reading
    // saw), or the copy's full resolution where it is reduced further. Bits read faintly are
    // sharpened, as on a photo too large to deconvolve, which the copy stands for: blur mixes
    // cells however many pixels they span (and on the real photos scaled up five times a
    // Wiener pass over the copy took 100–200 ms for one tag more).
    let copy = reduce::reduced(gray, f);
    let measured = ms(start);
    let first = (COARSE_DECIMATE / f as f32).max(1.0);
    let (found, passes) = read(detector, &copy, scale, sizes, first, Blur::Sharpen);
    let mut passes: Vec<DetectionPass> = passes.into_iter().map(|p| p.enlarged(f)).collect();
    with_time_before(&mut passes, measured);
    // Coarse to fine again: each tag read once more at the photo's full resolution in a window
    // around it, at the lowest floor the copy was read at, so that its corners are those of a
    // full-resolution reading wherever one decodes it (the copy's elsewhere); but not those
    // found on the sharpened copy, whose corners are the nearer (see `sharpen`).
    let mut found: Vec<(Detection, f32)> = found
        .into_iter()
        .map(|(t, read_at)| (reduce::enlarged(t, f), read_at))
        .collect();
    let contrast = passes.iter().map(|p| p.contrast).min();
    let unfiltered: Vec<usize> = (0..found.len())
        .filter(|&k| found[k].1 != FILTERED)
        .collect();
    read_again(
        detector,
        gray,
        &mut found,
        &unfiltered,
        contrast.unwrap_or(LIBRARY_CONTRAST),
        &mut passes,
    );
    detector.restore_configured();
    (sorted(found), passes)
}

/// `ms` spent before the passes (the sharpness measure, and the copy they read where there is
/// one) added to the first of them.
fn with_time_before(passes: &mut [DetectionPass], ms: f64) {
    if let Some(first) = passes.first_mut() {
        first.ms += ms;
    }
}

/// The mark [`read`] gives a tag found on a sharpened or deconvolved copy (its corners are the
/// copy's and are not read again; a decimation is never 0).
const FILTERED: f32 = 0.0;

/// What [`read`] does when the tags found read their bits faintly (see the module's text).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Blur {
    /// Nothing: the image is a deconvolved copy already.
    Leave,
    /// Reads a sharpened copy of the robot's part.
    Sharpen,
    /// Reads a copy deconvolved by the blur measured, where the part is small enough, and a
    /// sharpened one elsewhere.
    Undo,
}

/// [`detect`]'s rule on `gray` as it is, the first pass at decimate `first` (the coarse
/// decimation, or finer on a reduced copy) and the blur check (the last step) only where
/// `blur` says so (a copy already deconvolved is not deconvolved again). Each tag with the
/// decimation it was read at, [`FILTERED`] for those found on a sharpened or deconvolved copy.
fn read(
    detector: &mut AprilTagDetector,
    gray: &GrayImage,
    scale: Option<TagScale>,
    sizes: &mut dyn FnMut(&[u32]) -> HashMap<u32, f64>,
    first: f32,
    blur: Blur,
) -> (Vec<(Detection, f32)>, Vec<DetectionPass>) {
    let whole = Region::whole(gray);
    let mut passes = Vec::new();
    // The decimation and contrast floor of the last whole-image pass, and each tag found with
    // the decimation it was read at.
    let mut read_at = (first, CLEAR_CONTRAST);
    let mut found = pass(detector, gray, read_at, vec![whole], &mut passes);
    // Nothing found leaves nothing to scale from: the whole image is read finer, at the
    // library's floor, in turn until a reading finds a tag, and the rule then scales from what
    // that reading found. (A first pass at decimate 1 is read again there at that floor.)
    let mut retries = FINER_DECIMATIONS.map(|d| d.min(first)).to_vec();
    retries.dedup();
    for finer in retries {
        if !found.is_empty() {
            break;
        }
        read_at = (finer, LIBRARY_CONTRAST);
        found = pass(detector, gray, read_at, vec![whole], &mut passes);
    }
    // The floor the robot's tags are read at after the first readings, and where and how its
    // part of the image was read (for the blur check).
    let mut contrast = LIBRARY_CONTRAST;
    let mut blur_check = None;
    if !found.is_empty() {
        let tags: Vec<Detection> = found.iter().map(|(d, _)| d.clone()).collect();
        let ids: Vec<u32> = tags.iter().map(|d| d.id).collect();
        let robot = robot_tags(&tags, &sizes(&ids));
        let needed = needed_decimation(&robot, scale);
        contrast = needed_contrast(&robot, gray);
        let region = robot_region(&robot, scale, gray).aligned();
        let mut region_read_at = read_at.0;
        let fine = match needed {
            n if n >= f64::from(read_at.0) => read_at.0,
            n if n >= 1.5 => 1.5,
            _ => 1.0,
        };
        // (Not again at the same settings: a first pass at decimate 1 is already the finest.)
        if fine < read_at.0 || contrast < read_at.1 {
            let finer = pass(detector, gray, (fine, contrast), vec![region], &mut passes);
            found.retain(|(c, _)| !finer.iter().any(|(f, _)| same_tag(f, c)));
            found.extend(finer);
            region_read_at = fine;
        }
        // Tags too small for a full-resolution reading: the robot's part of the image read
        // again on an upscaled copy, where that is no larger than the image (see `upscale`).
        if needed < 1.0 && upscale::affordable(region, gray) {
            let start = Instant::now();
            detector.detector.set_decimation(1.0);
            detector.set_min_contrast(contrast);
            let new: Vec<Detection> = upscale::read(detector, gray, region)
                .into_iter()
                .filter(|u| !found.iter().any(|(f, _)| same_tag(f, u)))
                .collect();
            passes.push(DetectionPass::timed(
                (1.0 / upscale::FACTOR as f32, contrast),
                vec![region],
                new.len(),
                start,
            ));
            // Their corners are the copy's: finer than a full-resolution reading of the image.
            found.extend(new.into_iter().map(|d| (d, 1.0)));
        }
        blur_check = (blur != Blur::Leave).then_some((region, region_read_at, needed));
    }
    // Coarse to fine: every tag not read at full resolution is read again there, in a window
    // around it, so that its corners are those of a full-resolution pass.
    let coarse: Vec<usize> = (0..found.len()).filter(|&k| found[k].1 > 1.0).collect();
    read_again(detector, gray, &mut found, &coarse, contrast, &mut passes);
    // Bits blurred at the scale of a cell: a tag a little smaller or more blurred than the
    // least clear one found (read at full resolution) would not decode, so the robot's part of
    // the image is read again with the blur undone (see the module's text).
    if let Some((region, region_read_at, needed)) = blur_check {
        let start = Instant::now();
        let tags: Vec<&Detection> = found.iter().map(|(d, _)| d).collect();
        if let Some((width, least_clear)) = sharpen::unsharp_width(&tags, gray) {
            // An image blurred over `width` pixels has no detail finer than that: quads are
            // found as well with it decimated by up to `width` (the C library decodes from
            // the full image whatever the decimation). Coarser than the coarse pass only where
            // the smallest tag the rule looks for still clears the detector's limit there.
            let coarser = SHARPENED_DECIMATIONS
                .into_iter()
                .find(|&d| {
                    let d = f64::from(d);
                    d <= width && (d <= f64::from(COARSE_DECIMATE) || d <= needed)
                })
                .unwrap_or(1.0f32)
                .max(region_read_at);
            // Sharpening steepens a tag's edges and leaves its border and quiet zone as far
            // apart as they were: the floor the tags found allow still holds.
            detector.set_min_contrast(contrast);
            // The blur measured on the least clear tag is undone by its Wiener filter where
            // the region and the tag are small enough to deconvolve and to measure it on;
            // elsewhere the unsharp mask steepens it.
            let sigma = (blur == Blur::Undo && deblur::affordable(region, gray))
                .then(|| deblur::blur_sigma(least_clear, gray))
                .flatten();
            // Deconvolved, the copy is sharp again: read as finely as the region was.
            let decimate = if sigma.is_some() {
                region_read_at
            } else {
                coarser
            };
            detector.detector.set_decimation(decimate);
            let read = match sigma {
                Some(sigma) => deblur::read(detector, gray, region, sigma),
                None => sharpen::read(detector, gray, region, width),
            };
            let new: Vec<Detection> = read
                .into_iter()
                .filter(|s| !tags.iter().any(|f| same_tag(f, s)))
                .collect();
            passes.push(DetectionPass {
                sharpened: sigma.is_none().then_some(width),
                deblurred: sigma,
                ..DetectionPass::timed((decimate, contrast), vec![region], new.len(), start)
            });
            // With the copy's corners: on a blurred image they are nearer the truth than a
            // reading of the unaltered image's (see `sharpen` and `deblur`), so they are not
            // read again there.
            found.extend(new.into_iter().map(|d| (d, FILTERED)));
        }
    }
    detector.restore_configured();
    (found, passes)
}

/// The tags `read` found, in one order.
fn sorted(found: Vec<(Detection, f32)>) -> Vec<Detection> {
    let mut tags: Vec<Detection> = found.into_iter().map(|(d, _)| d).collect();
    sort_detections(&mut tags);
    tags
}

/// Whether a photo on which no tag decoded can be read again deconvolved by a blur measured
/// elsewhere ([`detect_deblurred`]): the whole image within the filter's bound.
pub fn deblurrable(gray: &GrayImage) -> bool {
    deblur::affordable(Region::whole(gray), gray)
}

/// Tags of a photo on which none decoded, read by the same rule as [`detect`] on a copy of it
/// deconvolved by a blur of `sigma` pixels measured on other photos of the robot (see
/// `pipeline::identify`): a blur that leaves no tag decodable leaves nothing to measure it on
/// in the photo itself. Each pass is marked with that blur, and the corners are the copy's (as
/// those of the deconvolved pass of [`detect`]). Nothing where the image is not
/// [`deblurrable`]. The copy is not checked for blur again.
pub fn detect_deblurred(
    detector: &mut AprilTagDetector,
    gray: &GrayImage,
    sigma: f64,
    scale: Option<TagScale>,
    sizes: &mut dyn FnMut(&[u32]) -> HashMap<u32, f64>,
) -> (Vec<Detection>, Vec<DetectionPass>) {
    let start = Instant::now();
    let copy = deblurrable(gray)
        .then(|| deblur::deconvolved(gray, Region::whole(gray).0, sigma))
        .flatten();
    let Some(copy) = copy else {
        return (Vec::new(), Vec::new());
    };
    let deconvolved = ms(start);
    let (found, mut passes) = read(detector, &copy, scale, sizes, COARSE_DECIMATE, Blur::Leave);
    for pass in &mut passes {
        pass.deblurred = Some(sigma);
    }
    with_time_before(&mut passes, deconvolved);
    (sorted(found), passes)
}

/// The blurs, pixels, a photo on which nothing decodes is deconvolved by in turn when no photo
/// of the robot measured one ([`search_blur`]): each about 1.35 times the last, since a Wiener
/// filter by a σ within about ±15 % of the true one still lets the bits decode, from a blur
/// under which tags that decode at all mostly decode plainly up to the widest measured.
pub const SEARCHED_SIGMAS: [f64; 5] = [2.2, 2.9, 3.9, 5.3, 7.1];

/// The blur of a photo on which no tag decoded, searched for where no photo of the robot
/// measured one (see `pipeline::identify`): the whole image, if [`deblurrable`], deconvolved by
/// each of [`SEARCHED_SIGMAS`] in turn and read at the coarse decimation and contrast, until a
/// reading finds a tag; then the blur measured on such a tag in the photo itself (the σ tried
/// where no fit succeeds). Each reading is added to `passes`, marked with the σ it tried.
pub fn search_blur(
    detector: &mut AprilTagDetector,
    gray: &GrayImage,
    passes: &mut Vec<DetectionPass>,
) -> Option<f64> {
    if !deblurrable(gray) {
        return None;
    }
    let whole = Region::whole(gray);
    let mut measured = None;
    for sigma in SEARCHED_SIGMAS {
        let start = Instant::now();
        let Some(copy) = deblur::deconvolved(gray, whole.0, sigma) else {
            break;
        };
        let deconvolved = ms(start);
        let mut found = pass(
            detector,
            &copy,
            (COARSE_DECIMATE, CLEAR_CONTRAST),
            vec![whole],
            passes,
        );
        if let Some(last) = passes.last_mut() {
            last.deblurred = Some(sigma);
            last.ms += deconvolved;
        }
        if found.is_empty() {
            continue;
        }
        // The clearest tags first: the fit places their bitmaps by their corners.
        found.sort_by(|a, b| b.0.decision_margin.total_cmp(&a.0.decision_margin));
        measured = found
            .iter()
            .find_map(|(tag, _)| deblur::blur_sigma(tag, gray))
            .or(Some(sigma));
        break;
    }
    detector.restore_configured();
    measured
}

/// Tags `which` of `found` read again at decimate 1 in a window around each, at the floor
/// [`window_floor`] gives it, or at `contrast` where that reading loses the tag; a tag the
/// window reading finds takes its corners from there. Noted in `passes` when there are any,
/// with the lowest of the floors read at.
fn read_again(
    detector: &mut AprilTagDetector,
    gray: &GrayImage,
    found: &mut [(Detection, f32)],
    which: &[usize],
    contrast: u8,
    passes: &mut Vec<DetectionPass>,
) {
    if which.is_empty() {
        return;
    }
    let start = Instant::now();
    detector.detector.set_decimation(1.0);
    let windows: Vec<Region> = which.iter().map(|&k| window(&found[k].0, gray)).collect();
    let mut floors: Vec<u8> = which
        .iter()
        .map(|&k| window_floor(&found[k].0, gray, contrast))
        .collect();
    let mut read_again = 0;
    for ((&k, &region), floor) in which.iter().zip(&windows).zip(&mut floors) {
        detector.set_min_contrast(*floor);
        detector.set_min_outline_points(window_outline_points(&found[k].0));
        let mut again = detector.detect_region(gray, region);
        // A tag its own floor loses (lit unevenly, part of its edge fainter than that) is read
        // at the pass's.
        if *floor > contrast && !again.iter().any(|f| same_tag(f, &found[k].0)) {
            *floor = contrast;
            detector.set_min_contrast(contrast);
            again = detector.detect_region(gray, region);
        }
        if let Some(full) = again.into_iter().find(|f| same_tag(f, &found[k].0)) {
            found[k] = (full, 1.0);
            read_again += 1;
        }
    }
    // The outline floor is each window's own: the readings after the windows (the blur
    // check's) look for tags of any size.
    detector.set_min_outline_points(LIBRARY_OUTLINE_POINTS);
    let floor = floors.iter().copied().min().unwrap_or(contrast);
    passes.push(DetectionPass::timed(
        (1.0, floor),
        windows,
        read_again,
        start,
    ));
}

/// The share of a tag's own contrast (border against quiet zone) that its window is read at:
/// the window is there for that one tag, whose outer edge spans its whole contrast within the
/// few pixels the floor is judged over, so the parts of the window fainter than half of it (the
/// background's texture, most of a window's work) are skipped, and the tag's edges, and so its
/// quad and corners, are read as at the lower floor.
const WINDOW_FLOOR_SHARE: f64 = 0.5;

/// The floor a window around `tag` is read at first: [`WINDOW_FLOOR_SHARE`] of the tag's
/// contrast where its rings can be read, never under `floor` (that of the robot's part).
fn window_floor(tag: &Detection, gray: &GrayImage, floor: u8) -> u8 {
    sharpen::ring_contrast(tag, gray).map_or(floor, |c| {
        (WINDOW_FLOOR_SHARE * c).clamp(f64::from(floor), f64::from(u8::MAX)) as u8
    })
}

/// The share of its tag's perimeter, pixels, that an outline in a window must have in edge
/// points to be fitted with a quad. The C library adds about three points per pixel of an
/// outline (a test checks at least two on tags turned and foreshortened); the window is there
/// for one tag, of known size, and outlines with fewer points than this are those of groups of
/// its cells, which cannot be its quad. (Fitting them was 6 % of the windows' instructions on
/// the real photos scaled up five times.)
const WINDOW_OUTLINE_SHARE: f64 = 0.5;

/// The edge points an outline needs in the window around `tag` (see [`WINDOW_OUTLINE_SHARE`]).
fn window_outline_points(tag: &Detection) -> u32 {
    (WINDOW_OUTLINE_SHARE * sides(tag).sum::<f64>()) as u32
}

/// Pixels a region's corner is moved up and left to, so that the detector's tiles (4 pixels
/// of the decimated image, at decimate 1 or 1.5) fall where they do on the whole image and a
/// tag inside reads as it does there.
const ALIGN: u32 = 12;

/// A window around a tag for reading it at full resolution: its bounding box grown by a
/// quarter of its side (and two tiles) each way.
fn window(tag: &Detection, gray: &GrayImage) -> Region {
    let margin = longer_side(tag) / 8.0 + 8.0;
    let xs = tag.corners.map(|p| p[0]);
    let ys = tag.corners.map(|p| p[1]);
    let lo = |v: [f64; 4]| (v.iter().copied().fold(f64::MAX, f64::min) - margin).max(0.0) as u32;
    let hi = |v: [f64; 4]| {
        (v.iter().copied().fold(f64::MIN, f64::max) + margin)
            .max(0.0)
            .ceil() as u32
    };
    Region([lo(xs), lo(ys), hi(xs), hi(ys)])
        .aligned()
        .clamped(gray.width(), gray.height())
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;
    use crate::pipeline::detect::{DetectorConfig, TagDetector};
    use crate::tagfamily::TagFamilyCodes;

    /// A detector at decimate 1, the library's settings otherwise.
    pub(in crate::pipeline::detect) fn full_resolution() -> AprilTagDetector {
        AprilTagDetector::new(DetectorConfig {
            decimate: 1.0,
            ..DetectorConfig::default()
        })
        .unwrap()
    }

    /// A tag drawn on mid-grey, its black square `side` pixels across before foreshortening,
    /// turned by `angle` in the image plane and squeezed to `squash` of its width (a tag seen
    /// at acos(squash) from facing the camera), 4 × 4 supersampled.
    pub(in crate::pipeline::detect) fn drawn_tag(
        id: u32,
        side: f64,
        angle: f64,
        squash: f64,
    ) -> GrayImage {
        drawn_tag_in(id, side, angle, squash, [25.0, 230.0])
    }

    /// The corners of `drawn_tag(_, side, angle, 1.0)`'s black square, in an `n`-pixel image.
    pub(in crate::pipeline::detect) fn drawn_corners(
        side: f64,
        angle: f64,
        n: u32,
    ) -> [[f64; 2]; 4] {
        let (sin, cos) = angle.sin_cos();
        let centre = f64::from(n) / 2.0;
        [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)].map(|(a, b)| {
            let (a, b) = (a * side / 2.0, b * side / 2.0);
            [centre + cos * a - sin * b, centre + sin * a + cos * b]
        })
    }

    /// The largest distance from a true corner to the nearest found one, pixels.
    pub(in crate::pipeline::detect) fn corner_error(
        found: &[[f64; 2]; 4],
        truth: &[[f64; 2]; 4],
    ) -> f64 {
        truth
            .iter()
            .map(|t| {
                found
                    .iter()
                    .map(|f| (f[0] - t[0]).hypot(f[1] - t[1]))
                    .fold(f64::MAX, f64::min)
            })
            .fold(0.0, f64::max)
    }

    /// [`drawn_tag`] with its dark and light cells at the grey levels `[dark, light]`.
    fn drawn_tag_in(
        id: u32,
        side: f64,
        angle: f64,
        squash: f64,
        [dark, light]: [f64; 2],
    ) -> GrayImage {
        let bitmap = TagFamilyCodes::get("tag36h11").unwrap().bitmap(id).unwrap();
        let cells = f64::from(bitmap.width);
        let cell = side / f64::from(bitmap.width_at_border);
        let n = (side * 2.5) as u32 + 40;
        let centre = f64::from(n) / 2.0;
        let (sin, cos) = angle.sin_cos();
        GrayImage::from_fn(n, n, |x, y| {
            let mut sum = 0.0;
            for k in 0..16 {
                let px = f64::from(x) + (f64::from(k % 4) + 0.5) / 4.0 - centre;
                let py = f64::from(y) + (f64::from(k / 4) + 0.5) / 4.0 - centre;
                let u = (cos * px + sin * py) / squash / cell + cells / 2.0;
                let v = (-sin * px + cos * py) / cell + cells / 2.0;
                sum += if (0.0..cells).contains(&u) && (0.0..cells).contains(&v) {
                    if bitmap.is_white(u as u32, v as u32) {
                        light
                    } else {
                        dark
                    }
                } else {
                    140.0
                };
            }
            image::Luma([(sum / 16.0) as u8])
        })
    }

    #[test]
    fn the_detector_finds_tags_down_to_its_limit() {
        let mut detector = AprilTagDetector::new(DetectorConfig::default()).unwrap();
        for decimate in [1.0f32, 1.5, 2.0] {
            detector.detector.set_decimation(decimate);
            for angle in [0.0, 0.35, 0.7] {
                for squash in [1.0, 0.5] {
                    for above in [1.0, 1.2, 1.5] {
                        // The shorter side at the limit (and above it), in full pixels.
                        let shorter = LIMIT_PX * f64::from(decimate) * above;
                        let image = drawn_tag(7, shorter / squash, angle, squash);
                        let found = detector.detect(&image);
                        assert!(
                            found.iter().any(|d| d.id == 7),
                            "decimate {decimate}, turned {angle} rad, squashed to {squash}: \
                             a tag with a {shorter:.1} px shorter side was not found"
                        );
                    }
                }
            }
        }
    }

    /// Tags drawn side by side on one mid-grey image.
    pub(in crate::pipeline::detect) fn side_by_side(tags: &[GrayImage]) -> GrayImage {
        let width = tags.iter().map(GrayImage::width).sum::<u32>();
        let height = tags.iter().map(GrayImage::height).max().unwrap_or(0);
        let mut image = GrayImage::from_pixel(width, height, image::Luma([140]));
        let mut x = 0;
        for tag in tags {
            image::imageops::replace(&mut image, tag, i64::from(x), 0);
            x += tag.width();
        }
        image
    }

    #[test]
    fn a_robot_too_far_for_the_coarse_pass_is_read_as_finely_as_its_smallest_tag_needs() {
        // A far robot: its larger tag too small for decimate 2, its smaller one for 1.5 as well.
        let image = side_by_side(&[drawn_tag(3, 14.0, 0.2, 1.0), drawn_tag(5, 11.0, 0.2, 1.0)]);
        let mut detector = AprilTagDetector::new(DetectorConfig::default()).unwrap();
        let ids_at = |detector: &mut AprilTagDetector, decimate: f32| {
            detector.detector.set_decimation(decimate);
            let mut ids: Vec<u32> = detector.detect(&image).iter().map(|d| d.id).collect();
            ids.sort();
            ids
        };
        // The scene is what it is meant to be: each reading finds less than the next finer one.
        assert_eq!(ids_at(&mut detector, 2.0), Vec::<u32>::new());
        assert_eq!(ids_at(&mut detector, 1.5), vec![3]);
        assert_eq!(ids_at(&mut detector, 1.0), vec![3, 5]);
        detector.detector.set_decimation(1.5);
        let (found, passes) = detect(&mut detector, &image, None, &mut |_| HashMap::new());
        let ids: Vec<u32> = found.iter().map(|d| d.id).collect();
        assert_eq!(ids, vec![3, 5], "passes: {passes:?}");
        let decimations: Vec<f32> = passes.iter().map(|p| p.decimate).collect();
        assert_eq!(decimations[..3], [2.0, 1.5, 1.0]);
    }

    #[test]
    fn tags_under_the_limit_at_full_resolution_are_read_upscaled_where_the_robot_is_small() {
        // Tag 3 is read at 1.5; tag 8, of half its size, not even at full resolution.
        let pair = side_by_side(&[drawn_tag(3, 20.0, 0.2, 1.0), drawn_tag(8, 9.6, 0.4, 1.0)]);
        let scale = TagScale {
            smallest_tag: 0.02,
            largest_tag: 0.04,
            module_extent: 0.1,
        };
        let sizes = HashMap::from([(3, 0.04), (8, 0.02)]);
        let mut detector = full_resolution();
        let ids: Vec<u32> = detector.detect(&pair).iter().map(|d| d.id).collect();
        assert_eq!(ids, vec![3]);
        // On a photo of its own the pair fills it: no copy larger than the photo is read.
        let (found, passes) = detect(&mut detector, &pair, Some(scale), &mut |_| sizes.clone());
        assert_eq!(found.iter().map(|d| d.id).collect::<Vec<_>>(), vec![3]);
        assert!(passes.iter().all(|p| p.decimate >= 1.0), "{passes:?}");
        // In a larger photo the robot's part is small, and its copy finds tag 8 too.
        let mut photo = GrayImage::from_pixel(600, 600, image::Luma([140]));
        image::imageops::replace(&mut photo, &pair, 200, 250);
        let (found, passes) = detect(&mut detector, &photo, Some(scale), &mut |_| sizes.clone());
        assert_eq!(found.iter().map(|d| d.id).collect::<Vec<_>>(), vec![3, 8]);
        let upscaled: Vec<&DetectionPass> = passes.iter().filter(|p| p.decimate < 1.0).collect();
        assert_eq!(upscaled.len(), 1, "{passes:?}");
        assert_eq!((upscaled[0].decimate, upscaled[0].tags), (0.5, 1));
    }

    /// Tags 3 and 5, `larger` and `smaller` px, side by side and defocused by `sigma` px so
    /// that a full-resolution reading finds tag 3 alone; with a detector at decimate 1.
    fn blurred_pair(larger: f64, smaller: f64, sigma: f32) -> (GrayImage, AprilTagDetector) {
        let drawn = side_by_side(&[
            drawn_tag(3, larger, 0.2, 1.0),
            drawn_tag(5, smaller, 0.2, 1.0),
        ]);
        let image = imageproc::filter::gaussian_blur_f32(&drawn, sigma);
        let mut detector = AprilTagDetector::new(DetectorConfig::default()).unwrap();
        detector.detector.set_decimation(1.0);
        let plain: Vec<u32> = detector.detect(&image).iter().map(|d| d.id).collect();
        assert_eq!(plain, vec![3], "the scene is what it is meant to be");
        (image, detector)
    }

    #[test]
    fn tags_blurred_past_reading_are_read_on_a_deconvolved_copy() {
        // Defocus over the whole image: the larger tag still decodes, faintly; the smaller one
        // only once the blur, measured on the larger, is undone.
        let (image, mut detector) = blurred_pair(40.0, 32.0, 2.5);
        let clarity = sharpen::bit_clarity(&detector.detect(&image)[0], &image).unwrap();
        assert!(
            clarity < sharpen::CLEAR_BITS,
            "the found tag reads at {clarity}"
        );
        let (found, passes) = detect(&mut detector, &image, None, &mut |_| HashMap::new());
        let ids: Vec<u32> = found.iter().map(|d| d.id).collect();
        assert_eq!(ids, vec![3, 5], "passes: {passes:?}");
        let deblurred = passes.iter().find(|p| p.deblurred.is_some()).unwrap();
        let sigma = deblurred.deblurred.unwrap();
        assert!(
            (sigma - 2.5).abs() < 0.3,
            "blurred 2.5 px, measured {sigma}"
        );
        // Read as finely as the pass before it read the region (the unsharp mask's copy would
        // have been read at 2, the blur's width allowing it).
        assert_eq!(deblurred.decimate, 1.5, "passes: {passes:?}");
        assert!(passes.iter().all(|p| p.sharpened.is_none()));
        // Where it was drawn: the centre of the second tile (140 px wide, the first 140).
        let centre = found[1].center;
        assert!(
            (centre[0] - 200.0).hypot(centre[1] - 60.0) < 0.5,
            "centre {centre:?}"
        );
        // The same tags unblurred read clearly: no such pass.
        let drawn = side_by_side(&[drawn_tag(3, 40.0, 0.2, 1.0), drawn_tag(5, 32.0, 0.2, 1.0)]);
        let (found, passes) = detect(&mut detector, &drawn, None, &mut |_| HashMap::new());
        assert_eq!(found.len(), 2);
        assert!(
            passes
                .iter()
                .all(|p| p.sharpened.is_none() && p.deblurred.is_none()),
            "passes: {passes:?}"
        );
    }

    #[test]
    fn a_photo_on_which_nothing_decodes_is_read_deconvolved_by_a_blur_measured_elsewhere() {
        let drawn = side_by_side(&[drawn_tag(3, 40.0, 0.2, 1.0), drawn_tag(5, 32.0, 0.2, 1.0)]);
        let image = imageproc::filter::gaussian_blur_f32(&drawn, 3.2);
        let mut detector = AprilTagDetector::new(DetectorConfig::default()).unwrap();
        let (found, passes) = detect(&mut detector, &image, None, &mut |_| HashMap::new());
        assert!(
            found.is_empty(),
            "the scene is what it is meant to be: {passes:?}"
        );
        let (found, passes) =
            detect_deblurred(&mut detector, &image, 3.2, None, &mut |_| HashMap::new());
        let ids: Vec<u32> = found.iter().map(|d| d.id).collect();
        assert_eq!(ids, vec![3, 5], "passes: {passes:?}");
        assert!(
            passes
                .iter()
                .all(|p| p.deblurred == Some(3.2) && p.sharpened.is_none()),
            "passes: {passes:?}"
        );
        // Where they were drawn: the centres of the two tiles (140 and 120 px wide).
        for (tag, centre) in found.iter().zip([[70.0, 70.0], [200.0, 60.0]]) {
            let off = (tag.center[0] - centre[0]).hypot(tag.center[1] - centre[1]);
            assert!(off < 0.5, "tag {}: {off} px off", tag.id);
        }
        // A photo too large for the filter is not read again at all.
        let large = GrayImage::from_pixel(2100, 2100, image::Luma([140]));
        assert!(!deblurrable(&large));
        let (found, passes) =
            detect_deblurred(&mut detector, &large, 3.2, None, &mut |_| HashMap::new());
        assert!(found.is_empty() && passes.is_empty());
    }

    #[test]
    fn the_blur_of_a_photo_on_which_nothing_decodes_is_searched_for_and_measured() {
        let drawn = side_by_side(&[drawn_tag(3, 40.0, 0.2, 1.0), drawn_tag(5, 32.0, 0.2, 1.0)]);
        let mut detector = AprilTagDetector::new(DetectorConfig::default()).unwrap();
        for blur in [3.2, 4.5] {
            let image = imageproc::filter::gaussian_blur_f32(&drawn, blur);
            let (found, _) = detect(&mut detector, &image, None, &mut |_| HashMap::new());
            assert!(
                found.is_empty(),
                "{blur} px: the scene is what it is meant to be"
            );
            let mut passes = Vec::new();
            let sigma = search_blur(&mut detector, &image, &mut passes)
                .unwrap_or_else(|| panic!("{blur} px: {passes:?}"));
            // Measured on the tag the search found, not the σ it tried.
            assert!(
                (sigma - f64::from(blur)).abs() < 0.1 * f64::from(blur),
                "blurred {blur} px, measured {sigma}: {passes:?}"
            );
            // Tried in turn up to the first that found a tag, each pass marked with its σ.
            let tried: Vec<f64> = passes.iter().filter_map(|p| p.deblurred).collect();
            assert_eq!(tried, SEARCHED_SIGMAS[..passes.len()], "{passes:?}");
            assert!(passes[..passes.len() - 1].iter().all(|p| p.tags == 0));
            assert!(passes.last().unwrap().tags > 0, "{passes:?}");
            // The detector is left as configured.
            assert_eq!(detector.config.decimate, DetectorConfig::default().decimate);
        }
        // A photo of nothing: every σ tried, none measured.
        let blank = GrayImage::from_pixel(300, 200, image::Luma([140]));
        let mut passes = Vec::new();
        assert_eq!(search_blur(&mut detector, &blank, &mut passes), None);
        assert_eq!(passes.len(), SEARCHED_SIGMAS.len());
        // One too large for the filter is not searched.
        let large = GrayImage::from_pixel(2100, 2100, image::Luma([140]));
        let mut passes = Vec::new();
        assert_eq!(search_blur(&mut detector, &large, &mut passes), None);
        assert!(passes.is_empty());
    }

    #[test]
    fn a_region_too_large_to_deconvolve_is_sharpened_and_read_coarser() {
        // The scene above two and a half times larger, in a photo too large for the Wiener
        // filter: sharpened instead, half a cell of the larger tag wide. The blur and the tags
        // both allow decimate 4 (the smaller tag's 80 px clear the limit there, seen as
        // steeply as the rule provides for), and the copy read there finds the tag the blur
        // hid.
        // Sharp bars in a corner keep the photo at full resolution (see `reduce`).
        let (pair, mut detector) = blurred_pair(100.0, 80.0, 6.25);
        let mut image = GrayImage::from_pixel(2100, 2100, image::Luma([140]));
        image::imageops::replace(&mut image, &pair, 600, 900);
        for x in (40..240).step_by(10) {
            imageproc::drawing::draw_filled_rect_mut(
                &mut image,
                imageproc::rect::Rect::at(x, 40).of_size(4, 200),
                image::Luma([20]),
            );
        }
        assert_eq!(reduce::factor(&image), 1);
        let (found, passes) = detect(&mut detector, &image, None, &mut |_| HashMap::new());
        let ids: Vec<u32> = found.iter().map(|d| d.id).collect();
        assert_eq!(ids, vec![3, 5], "passes: {passes:?}");
        let sharpened = passes.iter().find(|p| p.sharpened.is_some()).unwrap();
        let width = sharpened.sharpened.unwrap();
        assert!((width - 6.25).abs() < 0.5, "unsharp width {width}");
        assert_eq!(sharpened.decimate, 4.0, "passes: {passes:?}");
        // Where the catalog has tags 0.4 times the size of the one found, such a tag at the
        // same distance would span 40 px, under the limit at 4 seen steeply: the same copy is
        // read at 2, however wide the blur.
        let scale = TagScale {
            smallest_tag: 0.02,
            largest_tag: 0.05,
            module_extent: 0.3,
        };
        let mut sizes = |ids: &[u32]| ids.iter().map(|&id| (id, 0.05)).collect();
        let (found, passes) = detect(&mut detector, &image, Some(scale), &mut sizes);
        let ids: Vec<u32> = found.iter().map(|d| d.id).collect();
        assert_eq!(ids, vec![3, 5], "passes: {passes:?}");
        let sharpened = passes.iter().find(|p| p.sharpened.is_some()).unwrap();
        assert_eq!(sharpened.decimate, 2.0, "passes: {passes:?}");
    }

    #[test]
    fn a_blurred_photo_too_large_to_deconvolve_is_read_reduced_with_full_resolution_corners() {
        // The same blurred pair alone in the large photo: nothing in it is sharper than the
        // blur, so it is read on a copy a quarter its width, where the sharpened pass still
        // finds the tag the blur hid; the tag that decodes at full resolution has the corners
        // of a full-resolution reading.
        let (pair, mut detector) = blurred_pair(100.0, 80.0, 6.25);
        let mut image = GrayImage::from_pixel(2100, 2100, image::Luma([140]));
        image::imageops::replace(&mut image, &pair, 600, 900);
        assert_eq!(reduce::factor(&image), 4);
        let (found, passes) = detect(&mut detector, &image, None, &mut |_| HashMap::new());
        let ids: Vec<u32> = found.iter().map(|d| d.id).collect();
        assert_eq!(ids, vec![3, 5], "passes: {passes:?}");
        let (windows, copy) = passes.split_last().unwrap();
        assert!(copy.iter().all(|p| p.reduced == Some(4)), "{passes:?}");
        assert!(copy.iter().any(|p| p.sharpened.is_some()), "{passes:?}");
        // In the photo's terms: the first pass at the photo's coarse decimation or coarser.
        assert!(copy[0].decimate >= COARSE_DECIMATE, "{passes:?}");
        assert_eq!(copy[0].regions, vec![Region([0, 0, 2100, 2100])]);
        // Only tag 3 was read again, at full resolution (tag 5, found on the sharpened copy,
        // keeps its corners from there).
        assert_eq!((windows.decimate, windows.reduced), (1.0, None));
        assert_eq!((windows.regions.len(), windows.tags), (1, 1), "{passes:?}");
        // Each pass timed, for the end-to-end bench's table of where the time goes.
        assert!(passes.iter().all(|p| p.ms > 0.0), "{passes:?}");
        detector.detector.set_decimation(1.0);
        let full = detector.detect(&image);
        assert_eq!(full.len(), 1);
        let distance = (0..4)
            .map(|k| side(full[0].corners[k], found[0].corners[k]))
            .fold(0.0, f64::max);
        assert!(
            distance < 0.1,
            "tag 3's corners {distance} px from full resolution"
        );
    }

    #[test]
    fn a_robot_in_dim_light_is_read_at_the_librarys_contrast() {
        // Two tags in dim light, large enough for decimate 2: the first's border and quiet
        // zone 60 grey levels apart (clear of the first pass's floor, but fainter than FAINTER
        // times it), the second's 14 (under that floor).
        let faint = side_by_side(&[
            drawn_tag_in(3, 60.0, 0.2, 1.0, [110.0, 170.0]),
            drawn_tag_in(5, 60.0, 0.2, 1.0, [134.0, 148.0]),
        ]);
        let mut detector = AprilTagDetector::new(DetectorConfig::default()).unwrap();
        detector.detector.set_decimation(2.0);
        let ids_at = |detector: &mut AprilTagDetector, contrast: u8| {
            detector.set_min_contrast(contrast);
            let mut ids: Vec<u32> = detector.detect(&faint).iter().map(|d| d.id).collect();
            ids.sort();
            ids
        };
        // The scene is what it is meant to be: the floor hides the fainter tag.
        assert_eq!(ids_at(&mut detector, CLEAR_CONTRAST), vec![3]);
        assert_eq!(ids_at(&mut detector, LIBRARY_CONTRAST), vec![3, 5]);
        let (found, passes) = detect(&mut detector, &faint, None, &mut |_| HashMap::new());
        let ids: Vec<u32> = found.iter().map(|d| d.id).collect();
        assert_eq!(ids, vec![3, 5], "passes: {passes:?}");
        // The windows at half their tag's own contrast: the fainter one's 14 levels give 7.
        let read: Vec<(f32, u8)> = passes.iter().map(|p| (p.decimate, p.contrast)).collect();
        assert_eq!(
            read[..2],
            [(2.0, CLEAR_CONTRAST), (2.0, LIBRARY_CONTRAST)],
            "passes: {passes:?}"
        );
        assert_eq!(read[2].0, 1.0);
        assert!((6..=8).contains(&read[2].1), "passes: {passes:?}");
        // The same tags in good light are read at the floor throughout, and their windows at
        // half their 205 levels.
        let clear = side_by_side(&[drawn_tag(3, 60.0, 0.2, 1.0), drawn_tag(5, 60.0, 0.2, 1.0)]);
        let (found, passes) = detect(&mut detector, &clear, None, &mut |_| HashMap::new());
        assert_eq!(found.len(), 2, "passes: {passes:?}");
        let (windows, others) = passes.split_last().unwrap();
        assert!(
            others.iter().all(|p| p.contrast == CLEAR_CONTRAST),
            "passes: {passes:?}"
        );
        assert_eq!((windows.decimate, windows.tags), (1.0, 2));
        assert!((95..=105).contains(&windows.contrast), "{windows:?}");
    }

    #[test]
    fn a_windows_outline_floor_keeps_its_tags_quad() {
        let mut full = full_resolution();
        for (side, angle, squash) in [
            (24.0, 0.0, 1.0),
            (40.0, 0.4, 0.5),
            (80.0, 0.7, 0.6),
            (120.0, 0.2, 1.0),
        ] {
            let image = drawn_tag(5, side, angle, squash);
            full.set_min_outline_points(LIBRARY_OUTLINE_POINTS);
            let plain = full.detect(&image);
            assert_eq!(plain.len(), 1, "{side} px");
            let floor = window_outline_points(&plain[0]);
            full.set_min_outline_points(floor);
            let floored: Vec<_> = full.detect(&image).iter().map(|d| d.corners).collect();
            assert_eq!(floored, vec![plain[0].corners], "{side} px");
            // The margin: the tag's outline has at least two points per pixel of its perimeter
            // (four times the floor), and fewer than four.
            full.set_min_outline_points(4 * floor);
            assert_eq!(full.detect(&image).len(), 1, "{side} px at 4 × {floor}");
            full.set_min_outline_points(8 * floor);
            assert!(full.detect(&image).is_empty(), "{side} px at 8 × {floor}");
        }
    }

    #[test]
    fn the_windows_leave_the_outline_floor_at_the_librarys() {
        // A large tag's window asks more edge points of an outline than a small tag's has (it
        // has fewer than eight times its own window's floor: the test above); the reading
        // after the windows, the blur check's, must still find small tags.
        let (large, small) = (drawn_tag(7, 400.0, 0.2, 1.0), drawn_tag(5, 24.0, 0.0, 1.0));
        let mut detector = full_resolution();
        let small_tag = detector.detect(&small);
        assert_eq!(small_tag.len(), 1);
        let mut found: Vec<(Detection, f32)> = detector
            .detect(&large)
            .into_iter()
            .map(|d| (d, 2.0))
            .collect();
        assert_eq!(found.len(), 1);
        assert!(window_outline_points(&found[0].0) > 8 * window_outline_points(&small_tag[0]));
        read_again(
            &mut detector,
            &large,
            &mut found,
            &[0],
            CLEAR_CONTRAST,
            &mut Vec::new(),
        );
        assert_eq!(found[0].1, 1.0, "the large tag read in its window");
        assert_eq!(detector.detect(&small).len(), 1);
    }

    #[test]
    fn a_window_skips_texture_fainter_than_its_tag_and_reads_the_same_corners() {
        // A tag large enough for decimate 2 on a background of blotches 40 grey levels apart
        // (3-pixel squares), fainter than the tag's 205 levels from border to quiet zone.
        let tag = drawn_tag(7, 80.0, 0.3, 1.0);
        let mut photo = GrayImage::from_fn(480, 400, |x, y| {
            let blotch = (x / 3).wrapping_mul(7919) ^ (y / 3).wrapping_mul(104_729);
            image::Luma([120 + (blotch % 41) as u8])
        });
        image::imageops::replace(&mut photo, &tag, 150, 90);
        let tag_contrast = {
            let mut full = full_resolution();
            let plain = full.detect(&photo);
            assert_eq!(plain.len(), 1);
            sharpen::ring_contrast(&plain[0], &photo).unwrap()
        };
        assert!(tag_contrast > 180.0, "{tag_contrast}");
        // Read by the rule: found at decimate 2, then read again in a window at half its
        // contrast, with the corners of a full-resolution reading at the first pass's floor.
        let mut detector = AprilTagDetector::new(DetectorConfig::default()).unwrap();
        let (found, passes) = detect(&mut detector, &photo, None, &mut |_| HashMap::new());
        assert_eq!(found.len(), 1, "{passes:?}");
        let windows = passes.last().unwrap();
        assert_eq!((windows.decimate, windows.tags), (1.0, 1), "{passes:?}");
        assert_eq!(windows.contrast, (tag_contrast / 2.0) as u8);
        let mut full = full_resolution();
        full.set_min_contrast(CLEAR_CONTRAST);
        let at_floor = full.detect_region(&photo, windows.regions[0]);
        assert_eq!(at_floor.len(), 1);
        let moved = corner_error(&found[0].corners, &at_floor[0].corners);
        assert!(moved < 0.01, "corners {moved:.4} px from the lower floor's");
    }

    #[test]
    fn a_tag_its_own_floor_loses_in_its_window_is_read_at_the_passs() {
        // Lit from one side: the tag's levels fade to a tenth of themselves across it, so the
        // dim part of its edge is fainter than half its rings' median contrast.
        let lit = drawn_tag(7, 80.0, 0.3, 1.0);
        let left = f64::from(lit.width()) / 2.0 - 40.0;
        let tag = GrayImage::from_fn(lit.width(), lit.height(), |x, y| {
            let light = (0.1 + 0.9 * (f64::from(x) - left) / 80.0).clamp(0.1, 1.0);
            image::Luma([(f64::from(lit.get_pixel(x, y)[0]) * light) as u8])
        });
        let mut full = full_resolution();
        let plain = full.detect(&tag);
        assert_eq!(plain.len(), 1);
        let own = window_floor(&plain[0], &tag, CLEAR_CONTRAST);
        full.set_min_contrast(own);
        let region = window(&plain[0], &tag);
        assert!(
            full.detect_region(&tag, region).is_empty(),
            "the scene is meant to lose the tag at its floor {own}"
        );
        let mut detector = AprilTagDetector::new(DetectorConfig::default()).unwrap();
        let (found, passes) = detect(&mut detector, &tag, None, &mut |_| HashMap::new());
        let windows = passes.last().unwrap();
        assert_eq!(found.len(), 1, "{passes:?}");
        assert_eq!((windows.decimate, windows.tags), (1.0, 1), "{passes:?}");
        // Read at the floor of the robot's part (the library's: the tag is faint), not its own.
        assert_eq!(windows.contrast, LIBRARY_CONTRAST, "{passes:?}");
        assert!(corner_error(&found[0].corners, &plain[0].corners) < 0.1);
    }
}
