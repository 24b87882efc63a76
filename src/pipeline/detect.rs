//! Detect: AprilTags in a gray image, behind a small trait so another detector can be added.

use image::GrayImage;
use serde::{Deserialize, Serialize};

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
        detector.set_thread_number(1);
        detector.set_decimation(config.decimate);
        detector.set_sigma(config.sigma);
        detector.set_refine_edges(config.refine_edges);
        detector.set_shapening(config.sharpening);
        Ok(AprilTagDetector { detector, config })
    }

    pub fn config(&self) -> &DetectorConfig {
        &self.config
    }
}

impl TagDetector for AprilTagDetector {
    fn detect(&mut self, gray: &GrayImage) -> Vec<Detection> {
        let (w, h) = (gray.width() as usize, gray.height() as usize);
        // No tag fits in fewer pixels, and the C library crashes on tiny images.
        if w < MIN_SIDE || h < MIN_SIDE {
            return Vec::new();
        }
        let Ok(mut image) = apriltag::Image::zeros_with_alignment(w, h, 96) else {
            return Vec::new();
        };
        let stride = image.stride();
        let buffer = image.as_slice_mut();
        for (row, pixels) in gray.as_raw().chunks_exact(w.max(1)).enumerate() {
            buffer[row * stride..row * stride + w].copy_from_slice(pixels);
        }
        self.detector
            .detect(&image)
            .into_iter()
            .filter(|d| d.hamming() as u32 <= self.config.max_hamming)
            .map(|d| Detection {
                family: self.config.family.clone(),
                id: d.id() as u32,
                hamming: d.hamming() as u32,
                decision_margin: d.decision_margin(),
                corners: d.corners(),
                center: d.center(),
            })
            .collect()
    }
}

/// A thread's detector, kept across jobs and made again only when the settings change (the
/// C detector's decode tables take a while to build). Owned by one worker thread.
#[derive(Default)]
pub struct Detectors {
    current: Option<AprilTagDetector>,
}

impl Detectors {
    pub fn get(&mut self, config: &DetectorConfig) -> Result<&mut AprilTagDetector, DetectorError> {
        if self.current.as_ref().is_none_or(|d| d.config() != config) {
            self.current = Some(AprilTagDetector::new(config.clone())?);
        }
        Ok(self.current.as_mut().expect("just set"))
    }
}
