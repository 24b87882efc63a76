//! Detect: AprilTags in a gray image, behind a small trait so another detector can be added;
//! `auto` chooses the decimation from the tags found when a request names none.

pub mod auto;
pub mod deblur;
pub mod reduce;
pub mod sharpen;
pub mod upscale;

use image::GrayImage;
use serde::{Deserialize, Serialize};

pub use auto::{DetectionPass, Region, TagScale};

/// A tag the detector found.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Detection {
    pub family: String,
    pub id: u32,
    pub hamming: u32,
    pub decision_margin: f32,
    /// Pixels, centre of the top-left pixel at (0.5, 0.5); bottom-left, bottom-right,
    /// top-right, top-left of the upright tag.
    pub corners: [[f64; 2]; 4],
    pub center: [f64; 2],
}

impl Detection {
    /// The same tag with its corners and centre taken to other pixels by `to`: from a copy of
    /// the image (shifted, enlarged or reduced) back to the image's.
    pub fn mapped(self, to: impl Fn([f64; 2]) -> [f64; 2]) -> Self {
        Detection {
            corners: self.corners.map(&to),
            center: to(self.center),
            ..self
        }
    }
}

/// Detector settings; the defaults are the ones measured best in the README's sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DetectorConfig {
    pub family: String,
    /// Quad detection on an image this many times smaller (1 = full resolution).
    pub decimate: f32,
    /// Gaussian blur before quad detection (0 = none).
    pub sigma: f32,
    /// Snap edges to the full-resolution gradients after decimated detection.
    pub refine_edges: bool,
    /// Sharpening of decoded images.
    pub sharpening: f64,
    /// Bits of error correction allowed.
    pub max_hamming: u32,
}

impl Default for DetectorConfig {
    fn default() -> Self {
        DetectorConfig {
            family: "tag36h11".into(),
            decimate: 1.5,
            sigma: 0.0,
            refine_edges: true,
            sharpening: 0.25,
            max_hamming: 2,
        }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum DetectorError {
    #[error("unknown tag family `{0}`")]
    UnknownFamily(String),
    #[error("invalid detector settings: {0}")]
    Invalid(String),
    /// A family or Hamming distance the service is not configured to decode.
    #[error("{message}")]
    NotAllowed {
        /// `family` or `max_hamming`.
        field: &'static str,
        message: String,
    },
}

impl DetectorConfig {
    pub fn validate(&self) -> Result<(), DetectorError> {
        if !(1.0..=8.0).contains(&self.decimate) {
            return Err(DetectorError::Invalid(format!(
                "decimate must be 1 to 8, got {}",
                self.decimate
            )));
        }
        if !(0.0..=5.0).contains(&self.sigma) {
            return Err(DetectorError::Invalid(format!(
                "sigma must be 0 to 5, got {}",
                self.sigma
            )));
        }
        if !(0.0..=1.0).contains(&self.sharpening) {
            return Err(DetectorError::Invalid(format!(
                "sharpening must be 0 to 1, got {}",
                self.sharpening
            )));
        }
        if self.max_hamming > 3 {
            return Err(DetectorError::Invalid(format!(
                "max_hamming must be 0 to 3, got {}",
                self.max_hamming
            )));
        }
        Ok(())
    }
}

/// A family the detectors decode and the largest Hamming distance they correct in it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FamilyLimit {
    pub family: String,
    pub max_hamming: u32,
}

/// The families a service decodes, each with its largest Hamming distance: configuration
/// (`--tag-families tag36h11:2,tag25h9:1`), so that no request decides how much memory a
/// detector's decode table takes. A request may choose among these families and any
/// distance up to the configured one; its detections are filtered to that distance.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FamilyLimits(Vec<FamilyLimit>);

/// Bytes of one entry of the C library's decode table (`struct quick_decode_entry`: a u64
/// code, a u16 ID and two u8, padded to 16).
const DECODE_ENTRY_BYTES: u64 = 16;

impl FamilyLimit {
    /// Bytes of this family's decode table, computed as the C library's `quick_decode_init`
    /// sizes it: three slots for every code and for every code with 1, 2 or 3 bits flipped,
    /// up to the Hamming distance. Its slot count is a C `int`: past `i32::MAX` the library
    /// overflows and calls `exit()`, so such a family is refused here instead.
    pub fn table_bytes(&self) -> Result<u64, String> {
        let codes = crate::tagfamily::TagFamilyCodes::get(&self.family).ok_or_else(|| {
            format!(
                "unknown tag family `{}`; known: tag36h11, tag25h9, tag16h5, tagStandard41h12, tagCircle21h7",
                self.family
            )
        })?;
        if self.max_hamming > 3 {
            return Err(format!(
                "{}: a Hamming distance of at most 3, got {}",
                self.family, self.max_hamming
            ));
        }
        let (n, bits) = (codes.codes.len() as u64, codes.bit_x.len() as u64);
        let mut capacity = n;
        let mut flips = 1;
        for h in 0..u64::from(self.max_hamming) {
            flips *= bits - h;
            capacity += n * flips;
        }
        let slots = capacity * 3;
        if slots > i32::MAX as u64 {
            return Err(format!(
                "{} at Hamming distance {} needs a decode table larger than the detector can hold",
                self.family, self.max_hamming
            ));
        }
        Ok(slots * DECODE_ENTRY_BYTES)
    }
}

impl FamilyLimits {
    /// Exactly one family at one distance (a local run that decodes what it is asked).
    pub fn only(family: &str, max_hamming: u32) -> Self {
        FamilyLimits(vec![FamilyLimit {
            family: family.to_string(),
            max_hamming,
        }])
    }

    pub fn families(&self) -> &[FamilyLimit] {
        &self.0
    }

    /// Bytes of all the decode tables of one worker's detectors.
    pub fn table_bytes(&self) -> Result<u64, String> {
        self.0.iter().map(FamilyLimit::table_bytes).sum()
    }

    fn allowed(&self) -> String {
        self.0
            .iter()
            .map(|l| format!("{} (max_hamming up to {})", l.family, l.max_hamming))
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// Whether a request's settings are among the configured ones; the error lists them.
    pub fn check(&self, config: &DetectorConfig) -> Result<&FamilyLimit, DetectorError> {
        let Some(limit) = self.0.iter().find(|l| l.family == config.family) else {
            return Err(DetectorError::NotAllowed {
                field: "family",
                message: format!(
                    "this service does not decode tag family `{}`; it decodes {}",
                    config.family,
                    self.allowed()
                ),
            });
        };
        if config.max_hamming > limit.max_hamming {
            return Err(DetectorError::NotAllowed {
                field: "max_hamming",
                message: format!(
                    "max_hamming {} is over this service's limit for {}: it decodes {}",
                    config.max_hamming,
                    config.family,
                    self.allowed()
                ),
            });
        }
        Ok(limit)
    }
}

impl Default for FamilyLimits {
    fn default() -> Self {
        FamilyLimits::only("tag36h11", 2)
    }
}

impl std::str::FromStr for FamilyLimits {
    type Err = String;

    /// `family:max_hamming` pairs separated by commas; each family once; each checked for
    /// size (an unknown family or a table the detector cannot hold is an error).
    fn from_str(text: &str) -> Result<Self, String> {
        let mut limits = Vec::new();
        for item in text.split(',').map(str::trim) {
            let (family, hamming) = item
                .split_once(':')
                .ok_or_else(|| format!("`{item}`: write family:max_hamming, e.g. tag36h11:2"))?;
            let max_hamming = hamming
                .trim()
                .parse()
                .map_err(|_| format!("`{item}`: the Hamming distance is a number 0 to 3"))?;
            let limit = FamilyLimit {
                family: family.trim().to_string(),
                max_hamming,
            };
            limit.table_bytes()?;
            if limits
                .iter()
                .any(|l: &FamilyLimit| l.family == limit.family)
            {
                return Err(format!("`{}` is listed twice", limit.family));
            }
            limits.push(limit);
        }
        Ok(FamilyLimits(limits))
    }
}

/// The C library's own [`AprilTagDetector::set_min_contrast`], which every reading uses
/// unless the automatic decimation chooses a higher one (see `auto`).
pub const LIBRARY_CONTRAST: u8 = 5;

/// The C library's own `min_cluster_pixels`, which `restore_configured` puts back.
pub const LIBRARY_OUTLINE_POINTS: u32 = 5;

/// Images narrower or lower than this have no room for a tag.
pub const MIN_SIDE: usize = 16;

/// Something that finds tags in a gray image.
pub trait TagDetector {
    fn detect(&mut self, image: &GrayImage) -> Vec<Detection>;
}

/// The AprilRobotics C library. Not `Send`: keep one per thread and reuse it.
pub struct AprilTagDetector {
    detector: apriltag::Detector,
    config: DetectorConfig,
}

impl AprilTagDetector {
    /// A detector for `config.family` whose decode table corrects `config.max_hamming` bits.
    /// Build it only for a family and distance that passed `FamilyLimit::table_bytes`: the C
    /// library calls `exit()` when it cannot allocate the table.
    pub fn new(config: DetectorConfig) -> Result<Self, DetectorError> {
        config.validate()?;
        let family: apriltag::Family = config
            .family
            .parse()
            .map_err(|_| DetectorError::UnknownFamily(config.family.clone()))?;
        let mut detector = apriltag::Detector::builder()
            .add_family_bits(family, config.max_hamming as usize)
            .build()
            .map_err(|e| DetectorError::Invalid(e.to_string()))?;
        // One thread, always: the C library's thread pool is not safe to use here. Its
        // threads start on tasks as soon as they see them, and when a pool is made (at the
        // first detection, and again whenever the thread count changes) a new thread can take
        // a task from the list while the caller is still adding tasks, growing (and so moving)
        // the list under it: the thread then calls through a stale pointer. A probe that
        // changed the count between detections of a 64 × 64 image crashed the process with
        // SIGSEGV within 100–200 changes, every time (2026-12-23). With one thread the library
        // makes no threads and runs every task on the caller's.
        detector.set_thread_number(1);
        let mut built = AprilTagDetector {
            detector,
            config: config.clone(),
        };
        built.configure(&config);
        Ok(built)
    }

    /// Applies a request's quad and decode settings (cheap: the decode table stays). Tags
    /// decoded with more bit errors than `config.max_hamming` are left out of the results.
    pub fn configure(&mut self, config: &DetectorConfig) {
        self.detector.set_decimation(config.decimate);
        self.detector.set_sigma(config.sigma);
        self.detector.set_refine_edges(config.refine_edges);
        self.detector.set_shapening(config.sharpening);
        self.set_min_contrast(LIBRARY_CONTRAST);
        self.set_min_outline_points(LIBRARY_OUTLINE_POINTS);
        self.config = config.clone();
    }

    /// Back to the configured decimation and the library's floor, after readings that set
    /// their own (the automatic decimation's passes).
    pub(super) fn restore_configured(&mut self) {
        self.detector.set_decimation(self.config.decimate);
        self.set_min_contrast(LIBRARY_CONTRAST);
        self.set_min_outline_points(LIBRARY_OUTLINE_POINTS);
    }

    /// Grey levels by which the pixels around a point must differ for the quad search to read
    /// it (the C library's `min_white_black_diff`): it skips the parts of the image whose
    /// levels within three of its 4-pixel tiles (of the decimated image) differ by less, so it
    /// finds only tags whose border and quiet zone differ by at least about this much.
    pub fn set_min_contrast(&mut self, levels: u8) {
        self.quad_thresholds().min_white_black_diff = std::os::raw::c_int::from(levels);
    }

    /// Edge points an outline must have for the quad search to fit a quad to it (the C
    /// library's `min_cluster_pixels`; it adds about three points per pixel of an outline, and
    /// fits none of fewer than 24 whatever this says).
    pub fn set_min_outline_points(&mut self, points: u32) {
        self.quad_thresholds().min_cluster_pixels = points.try_into().unwrap_or(i32::MAX);
    }

    /// The quad search's thresholds, each field written on its own: apriltag 0.4 sets them
    /// only all at once through `set_thresholds`, which writes its opposite-angle setting in
    /// radians where the C field holds a cosine (so it would change the corner check).
    fn quad_thresholds(&mut self) -> &mut apriltag_sys::apriltag_quad_thresh_params {
        &mut self.library().qtp
    }

    /// The C detector itself, for the fields apriltag 0.4 does not reach.
    fn library(&mut self) -> &mut apriltag_sys::apriltag_detector {
        // SAFETY: `ptr::read` copies the detector's handle and `into_raw` keeps that copy from
        // being dropped, so the C detector stays owned by `self.detector` alone, which `&mut
        // self` borrows exclusively for as long as the fields are borrowed.
        let raw = unsafe { std::ptr::read(&self.detector) }.into_raw();
        unsafe { &mut *raw.as_ptr() }
    }

    pub fn config(&self) -> &DetectorConfig {
        &self.config
    }

    /// The C library's thread count (`nthreads`).
    #[cfg(test)]
    fn library_threads(&mut self) -> std::os::raw::c_int {
        self.library().nthreads
    }
}

impl AprilTagDetector {
    /// Tags of `copy`, an altered copy of part of an image (sharpened, deconvolved,
    /// enlarged), read whole at the detector's settings, with their corners and centres taken
    /// back to the image's pixels by `to_image`.
    fn detect_copy(
        &mut self,
        copy: &GrayImage,
        to_image: impl Fn([f64; 2]) -> [f64; 2],
    ) -> Vec<Detection> {
        self.detect_region(copy, Region::whole(copy))
            .into_iter()
            .map(|d| d.mapped(&to_image))
            .collect()
    }

    /// Tags inside `region` of the image (`[x0, y0, x1, y1]` pixels), at the configured
    /// decimation, in image coordinates. A tag cut by the region's edge is not found.
    pub fn detect_region(&mut self, gray: &GrayImage, region: Region) -> Vec<Detection> {
        let [x0, y0, x1, y1] = region
            .clamped(gray.width(), gray.height())
            .0
            .map(|v| v as usize);
        let (w, h) = (x1 - x0, y1 - y0);
        // No tag fits in fewer pixels, and the C library crashes on tiny images.
        if w < MIN_SIDE || h < MIN_SIDE {
            return Vec::new();
        }
        let full = gray.width() as usize;
        // Whole rows are read where they are, through a view of the image (its stride the
        // image's width), with no copy and no zeroed buffer to copy into (12 MB each on a 12 MP
        // photo). A narrower region is copied: the library makes its thresholded image with
        // the stride of the one it reads, so a view of a window of a wide photo would cost it a
        // photo-wide buffer. So is any region when a blur is asked (`sigma`): at
        // decimate 1 the library applies it in place, to the image it is given.
        let detected = if w == full && self.config.sigma == 0.0 {
            let rows = &gray.as_raw()[y0 * full..(y0 + h) * full];
            let mut view = apriltag_sys::image_u8_t {
                width: w as i32,
                height: h as i32,
                stride: full as i32,
                // With no `sigma` the library only reads the image it is given (it decimates
                // and thresholds into buffers of its own): the pointer is never written through.
                buf: rows.as_ptr().cast_mut(),
            };
            // SAFETY: `view` describes `rows`, which outlives the detection, and `ManuallyDrop`
            // keeps the wrapper from ever passing memory it does not own to `image_u8_destroy`.
            let image =
                std::mem::ManuallyDrop::new(unsafe { apriltag::Image::from_raw(&mut view) });
            self.detector.detect(&image)
        } else {
            let Ok(mut image) = apriltag::Image::zeros_with_alignment(w, h, 96) else {
                return Vec::new();
            };
            let stride = image.stride();
            let buffer = image.as_slice_mut();
            for (row, pixels) in gray
                .as_raw()
                .chunks_exact(full)
                .skip(y0)
                .take(h)
                .enumerate()
            {
                buffer[row * stride..row * stride + w].copy_from_slice(&pixels[x0..x1]);
            }
            self.detector.detect(&image)
        };
        let shift = |p: [f64; 2]| [p[0] + x0 as f64, p[1] + y0 as f64];
        let mut found: Vec<Detection> = detected
            .into_iter()
            .filter(|d| d.hamming() as u32 <= self.config.max_hamming)
            .map(|d| Detection {
                family: self.config.family.clone(),
                id: d.id() as u32,
                hamming: d.hamming() as u32,
                decision_margin: d.decision_margin(),
                corners: d.corners().map(shift),
                center: shift(d.center()),
            })
            .collect();
        sort_detections(&mut found);
        found
    }
}

/// One order, by ID and then position, whatever order the C library's clusters gave.
fn sort_detections(found: &mut [Detection]) {
    found.sort_by(|a, b| {
        (a.id, a.center[1], a.center[0])
            .partial_cmp(&(b.id, b.center[1], b.center[0]))
            .unwrap_or(std::cmp::Ordering::Equal)
    });
}

impl TagDetector for AprilTagDetector {
    fn detect(&mut self, gray: &GrayImage) -> Vec<Detection> {
        self.detect_region(gray, Region::whole(gray))
    }
}

/// A thread's detectors, one per configured family, each built on first use and kept (the C
/// detector's decode tables take a while to build, and their size is set by the
/// configuration alone). Owned by one worker thread.
pub struct Detectors {
    limits: FamilyLimits,
    built: Vec<Option<AprilTagDetector>>,
}

impl Detectors {
    pub fn new(limits: FamilyLimits) -> Self {
        let built = limits.families().iter().map(|_| None).collect();
        Detectors { limits, built }
    }

    /// The same configuration with nothing built yet (after a panic left a detector suspect).
    pub fn fresh(&self) -> Self {
        Detectors::new(self.limits.clone())
    }

    /// The detector of `config.family`, set to `config`; a family or distance outside the
    /// configuration is an error (and builds nothing).
    pub fn get(&mut self, config: &DetectorConfig) -> Result<&mut AprilTagDetector, DetectorError> {
        config.validate()?;
        let table_hamming = self.limits.check(config)?.max_hamming;
        let index = self
            .limits
            .families()
            .iter()
            .position(|l| l.family == config.family)
            .expect("checked: the family is configured");
        let slot = &mut self.built[index];
        if slot.is_none() {
            *slot = Some(AprilTagDetector::new(DetectorConfig {
                max_hamming: table_hamming,
                ..config.clone()
            })?);
        }
        let detector = slot.as_mut().expect("just built");
        detector.configure(config);
        Ok(detector)
    }
}

impl Default for Detectors {
    fn default() -> Self {
        Detectors::new(FamilyLimits::default())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_c_detector_runs_on_the_callers_thread_alone() {
        // See `AprilTagDetector::new`: a pool with threads is not safe to make.
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/data/apriltag-photos/34139872896_defdb2f8d9_c.jpg");
        let gray = image::open(path).unwrap().to_luma8();
        let mut detectors = Detectors::default();
        for decimate in [1.0, 2.0] {
            let config = DetectorConfig {
                decimate,
                ..DetectorConfig::default()
            };
            let detector = detectors.get(&config).unwrap();
            assert!(!detector.detect(&gray).is_empty());
            assert_eq!(detector.library_threads(), 1);
        }
    }

    #[test]
    fn a_detection_leaves_the_callers_image_as_it_was() {
        // Whole rows are read in place; the C library blurs (`sigma`) the image it
        // is given at decimate 1, so those readings must get a copy.
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/data/apriltag-photos/34139872896_defdb2f8d9_c.jpg");
        let gray = image::open(path).unwrap().to_luma8();
        let before = gray.clone();
        for sigma in [0.0, 0.8, 1.6] {
            let mut detector = AprilTagDetector::new(DetectorConfig {
                decimate: 1.0,
                sigma,
                ..DetectorConfig::default()
            })
            .unwrap();
            let found = detector.detect(&gray);
            assert!(!found.is_empty(), "sigma {sigma}: tags found");
            assert!(gray == before, "sigma {sigma}: the image is unchanged");
        }
    }

    #[test]
    fn decode_tables_are_sized_as_the_c_library_sizes_them() {
        let at = |family: &str, h| {
            FamilyLimit {
                family: family.into(),
                max_hamming: h,
            }
            .table_bytes()
        };
        // 587 codes of 36 bits: (1 + 36 + 36·35) · 587 · 3 slots of 16 bytes.
        assert_eq!(at("tag36h11", 2), Ok((1 + 36 + 36 * 35) * 587 * 3 * 16));
        assert!(
            at("tag36h11", 3).unwrap() > 1_000_000_000,
            "over a gigabyte"
        );
        assert!(
            at("tagStandard52h13", 2).is_err(),
            "not a family it can build"
        );
        assert!(at("tag36h11", 4).is_err());
    }

    #[test]
    fn a_request_chooses_among_the_configured_families_only() {
        let limits: FamilyLimits = "tag36h11:2, tag16h5:0".parse().unwrap();
        let mut detectors = Detectors::new(limits);
        let config = |family: &str, max_hamming| DetectorConfig {
            family: family.into(),
            max_hamming,
            ..DetectorConfig::default()
        };
        assert!(detectors.get(&config("tag36h11", 1)).is_ok());
        assert!(matches!(
            detectors.get(&config("tag36h11", 3)),
            Err(DetectorError::NotAllowed {
                field: "max_hamming",
                ..
            })
        ));
        assert!(matches!(
            detectors.get(&config("tag25h9", 0)),
            Err(DetectorError::NotAllowed {
                field: "family",
                ..
            })
        ));
        assert!("tag36h11:2,tag36h11:1".parse::<FamilyLimits>().is_err());
        assert!("tagStandard52h13:2".parse::<FamilyLimits>().is_err());
        assert!("tag36h11".parse::<FamilyLimits>().is_err());
    }
}
