//! Tags smaller than the detector's limit at full resolution, read on an upscaled copy.
//!
//! The C detector finds a tag only when its shorter side spans [`auto::LIMIT_PX`] pixels of the
//! image it searches for quads: below that, thresholding in tiles of 4 px and fitting lines to
//! the edges have too few pixels to work with, though the bits, a pixel or more per cell, would
//! still decode. On a copy of the region enlarged [`FACTOR`] times by cubic interpolation
//! (Catmull–Rom, by `fast_image_resize`: the `image` crate's resize took three times as long as
//! the detector's reading of the copy) the quad search finds drawn tags down to about three
//! quarters of the limit (the test below), and on the accuracy benchmark's farthest scenes it
//! reads a quarter more tags than without it (377 against 299). The tags come back with
//! their corners mapped to the image (the copy's pixel edges fall on the image's every `FACTOR`
//! pixels, so the mapping is a division). The copy holds `FACTOR²` times the region's pixels:
//! `auto` reads one only where that is no more than the whole image's.
//!
//! [`auto::LIMIT_PX`]: super::auto::LIMIT_PX

use fast_image_resize::images::{Image, ImageRef};
use fast_image_resize::{FilterType, PixelType, ResizeAlg, ResizeOptions, Resizer};
use image::GrayImage;

use super::{AprilTagDetector, Detection, Region};

/// How many times larger than the image the copy is, each way.
pub const FACTOR: u32 = 2;

/// Whether reading `region` upscaled costs no more pixels than a reading of the whole image.
pub(super) fn affordable(region: Region, gray: &GrayImage) -> bool {
    let [x0, y0, x1, y1] = region.clamped(gray.width(), gray.height()).0;
    let area = |w: u32, h: u32| u64::from(w) * u64::from(h);
    area(x1 - x0, y1 - y0) * u64::from(FACTOR * FACTOR) <= area(gray.width(), gray.height())
}

/// Tags found in `region` of `gray` enlarged [`FACTOR`] times, at the detector's settings, with
/// their corners in `gray`'s pixels.
pub(super) fn read(
    detector: &mut AprilTagDetector,
    gray: &GrayImage,
    region: Region,
) -> Vec<Detection> {
    let [x0, y0, x1, y1] = region.clamped(gray.width(), gray.height()).0;
    let (w, h) = (x1 - x0, y1 - y0);
    let Some(enlarged) = enlarged(gray, [x0, y0, w, h]) else {
        return Vec::new();
    };
    let scale = f64::from(FACTOR);
    let back = |p: [f64; 2]| [p[0] / scale + f64::from(x0), p[1] / scale + f64::from(y0)];
    detector.detect_copy(&enlarged, back)
}

/// The `[x, y, width, height]` part of `gray`, [`FACTOR`] times larger. `None` for an empty
/// part (the resizer's only failures are sizes and buffers, all fixed here).
fn enlarged(gray: &GrayImage, [x, y, w, h]: [u32; 4]) -> Option<GrayImage> {
    if w == 0 || h == 0 {
        return None;
    }
    let source = ImageRef::new(gray.width(), gray.height(), gray.as_raw(), PixelType::U8).ok()?;
    let mut target = Image::new(w * FACTOR, h * FACTOR, PixelType::U8);
    let options = ResizeOptions::new()
        .crop(f64::from(x), f64::from(y), f64::from(w), f64::from(h))
        .resize_alg(ResizeAlg::Convolution(FilterType::CatmullRom));
    Resizer::new().resize(&source, &mut target, &options).ok()?;
    GrayImage::from_raw(w * FACTOR, h * FACTOR, target.into_vec())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pipeline::detect::TagDetector;
    use crate::pipeline::detect::auto::LIMIT_PX;
    use crate::pipeline::detect::auto::tests::{
        corner_error, drawn_corners, drawn_tag, full_resolution,
    };

    #[test]
    fn tags_under_the_detectors_limit_are_read_on_an_upscaled_copy() {
        let mut detector = full_resolution();
        for (id, shorter, angle) in [(8, 0.8, 0.4), (10, 0.8, -0.4), (16, 0.75, 0.6)] {
            let side = shorter * LIMIT_PX;
            let image = drawn_tag(id, side, angle, 1.0);
            assert!(
                detector.detect(&image).is_empty(),
                "a tag of {side:.1} px was found at full resolution: not under the limit"
            );
            let found = read(&mut detector, &image, Region::whole(&image));
            assert_eq!(found.len(), 1, "tag {id} of {side:.1} px");
            assert_eq!(found[0].id, id);
            let error = corner_error(
                &found[0].corners,
                &drawn_corners(side, angle, image.width()),
            );
            assert!(
                error < 0.25,
                "tag {id} of {side:.1} px: corners {error:.3} px off"
            );
        }
    }

    #[test]
    fn corners_of_the_upscaled_copy_are_the_images() {
        // A tag large enough for full resolution, in a region off the image's origin: read on
        // the copy, its corners are where they are drawn (no offset from the mapping back), as
        // near as a full-resolution reading puts them.
        let mut detector = full_resolution();
        for (id, side, angle) in [(12, 36.0, 0.3), (14, 24.0, -0.6)] {
            let image = drawn_tag(id, side, angle, 1.0);
            let truth = drawn_corners(side, angle, image.width());
            let region = Region([4, 8, image.width(), image.height()]);
            let enlarged = corner_error(&read(&mut detector, &image, region)[0].corners, &truth);
            let full = corner_error(&detector.detect(&image)[0].corners, &truth);
            assert!(
                enlarged < 0.1 && enlarged <= full + 0.02,
                "tag {id}: {enlarged:.3} px off on the copy, {full:.3} at full resolution"
            );
        }
    }

    #[test]
    fn only_a_region_a_quarter_of_the_image_is_read_upscaled() {
        let gray = GrayImage::new(400, 300);
        assert!(affordable(Region([0, 0, 200, 150]), &gray));
        assert!(affordable(Region([100, 100, 300, 250]), &gray));
        assert!(!affordable(Region([0, 0, 201, 150]), &gray));
        assert!(!affordable(Region::whole(&gray), &gray));
    }
}
