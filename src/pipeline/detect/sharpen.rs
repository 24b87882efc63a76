//! Blur: a reading of a sharpened copy of the image when the tags found say that blur limits
//! what the detector reads and the part to read is too large to deconvolve (see `auto`'s text
//! and `deblur`); and the measure of how clearly a tag's bits read, which says so.
//!
//! The corners of a tag found on the copy are the copy's: an unsharp mask is symmetric, so it
//! leaves a blurred edge where it was while steepening it, and on blurred synthetic tags the
//! copy's corners are closer to the truth than the blurred image's own (the test
//! `corners_read_on_the_sharpened_copy_are_no_worse_than_the_blurred_images`).

use image::GrayImage;

use super::auto::shorter_side;
use super::{AprilTagDetector, Detection, Region};
use crate::tagfamily::TagFamilyCodes;

/// The grey level at a point of the image (pixel centres at half pixels), bilinear.
fn grey_at(gray: &GrayImage, p: [f64; 2]) -> Option<f64> {
    let (x, y) = (p[0] - 0.5, p[1] - 0.5);
    let (x0, y0) = (x.floor(), y.floor());
    if x0 < 0.0
        || y0 < 0.0
        || x0 + 1.0 >= f64::from(gray.width())
        || y0 + 1.0 >= f64::from(gray.height())
    {
        return None;
    }
    let (fx, fy) = (x - x0, y - y0);
    let at = |dx: u32, dy: u32| f64::from(gray.get_pixel(x0 as u32 + dx, y0 as u32 + dy)[0]);
    Some(
        (1.0 - fy) * ((1.0 - fx) * at(0, 0) + fx * at(1, 0))
            + fy * ((1.0 - fx) * at(0, 1) + fx * at(1, 1)),
    )
}

/// How far apart a found tag's two outer rings read, grey levels: the detected square's
/// border and the quiet zone around it, each a band of one colour (the median of each ring's
/// cells, sampled at their centres). `None` where the rings fall outside the image or the
/// family has no quiet zone.
pub(super) fn ring_contrast(tag: &Detection, gray: &GrayImage) -> Option<f64> {
    let codes = TagFamilyCodes::get(&tag.family)?;
    let bitmap = codes.bitmap(tag.id)?;
    let (start, cells) = (bitmap.border_start, f64::from(bitmap.width_at_border));
    if start == 0 {
        return None;
    }
    // Corners: bottom-left, bottom-right, top-right, top-left of the detected square; the
    // rings are of one colour all round, so the tag's turn does not matter here.
    let [bl, br, tr, tl] = tag.corners;
    let at = |u: f64, v: f64| {
        [0, 1].map(|k| {
            (1.0 - u) * (1.0 - v) * tl[k]
                + u * (1.0 - v) * tr[k]
                + u * v * br[k]
                + (1.0 - u) * v * bl[k]
        })
    };
    let (mut light, mut dark) = (Vec::new(), Vec::new());
    let width = bitmap.width;
    for y in 0..width {
        for x in 0..width {
            let ring = x.min(y).min(width - 1 - x).min(width - 1 - y);
            if ring + 1 != start && ring != start {
                continue;
            }
            let u = (f64::from(x) + 0.5 - f64::from(start)) / cells;
            let v = (f64::from(y) + 0.5 - f64::from(start)) / cells;
            let value = grey_at(gray, at(u, v))?;
            if bitmap.is_white(x, y) {
                light.push(value)
            } else {
                dark.push(value)
            }
        }
    }
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v.get(v.len() / 2).copied()
    };
    Some((median(&mut light)? - median(&mut dark)?).abs())
}

/// How clearly a found tag's bits read: the detector's decision margin (the mean distance of
/// its bits from the threshold) against half the [`ring_contrast`]. 1 for bits as dark or
/// light as the border, above that for a sharp tag (the decoder's own sharpening lifts
/// isolated bits); blur at the scale of a cell (a defocused photo, a tag a few pixels per
/// cell) mixes neighbouring bits and drives it towards 0. `None` where the rings cannot be
/// read.
pub fn bit_clarity(tag: &Detection, gray: &GrayImage) -> Option<f64> {
    let contrast = ring_contrast(tag, gray)?;
    (contrast > 0.0).then(|| 2.0 * f64::from(tag.decision_margin) / contrast)
}

/// Bits read less clearly than this ([`bit_clarity`]) call for a sharpened reading: with the
/// default decode sharpening a sharp tag reads at 1.6–1.9, and a synthetic tag blurred just
/// short of failing to decode at about 1.2 (a test checks one of each side); under this, a tag
/// a little smaller or more blurred than the one found would not decode.
pub const CLEAR_BITS: f64 = 1.4;

/// The unsharp mask's gain: the sharpened image is the image plus this many times its
/// difference from its blurred copy.
const UNSHARP_AMOUNT: f32 = 2.0;

/// Pixels a cell must span for its faintness to say blur: a tag of fewer pixels per cell reads
/// faintly for want of pixels (each pixel averages parts of neighbouring cells), which no
/// sharpening restores. Measured along the tag's shorter side: a tag seen obliquely has narrow
/// cells across it.
const MIN_CELL_PX: f64 = 3.0;

/// The unsharp mask's width when some tag found, of at least [`MIN_CELL_PX`] a cell, reads less
/// clearly than [`CLEAR_BITS`]: half a cell of the least clear one (the scale at which its bits
/// mix), in pixels; beside that tag.
pub(super) fn unsharp_width<'a>(
    found: &[&'a Detection],
    gray: &GrayImage,
) -> Option<(f64, &'a Detection)> {
    let (clarity, cell, tag) = found
        .iter()
        .filter_map(|&t| {
            let cells = TagFamilyCodes::get(&t.family)?.width_at_border;
            let cell = shorter_side(t) / f64::from(cells);
            (cell >= MIN_CELL_PX).then_some((bit_clarity(t, gray)?, cell, t))
        })
        .min_by(|a, b| a.0.total_cmp(&b.0))?;
    (clarity < CLEAR_BITS).then_some((cell / 2.0, tag))
}

/// `image` sharpened in place by an unsharp mask: plus [`UNSHARP_AMOUNT`] times its difference
/// from its blur `width` pixels wide (the standard deviation of two box blurs in a row).
fn unsharp(image: &mut GrayImage, width: f64) {
    // Two boxes of radius r blur with variance 2·r(r + 1)/3.
    let radius = ((1.5 * width * width + 0.25).sqrt() - 0.5).round().max(1.0) as usize;
    let (w, h) = (image.width() as usize, image.height() as usize);
    let mut blurred = image.as_raw().clone();
    let mut scratch = vec![0u8; w * h];
    for _ in 0..2 {
        box_rows(&blurred, &mut scratch, w, radius);
        box_columns(&scratch, &mut blurred, w, h, radius);
    }
    // In integers, the gain in 1/256ths (a float per pixel cost more than the blurs).
    let gain = (UNSHARP_AMOUNT * 256.0).round() as i32;
    for (p, &b) in image.iter_mut().zip(&blurred) {
        let (v, b) = (i32::from(*p), i32::from(b));
        *p = (v + ((gain * (v - b) + 128) >> 8)).clamp(0, 255) as u8;
    }
}

/// Dividing by a window's pixel count `n` (odd) as a multiplication: shifted right by `SHIFT`,
/// `sum · per_pixel(n) + HALF` is `sum / n` rounded, exactly, for windows under 4096 pixels
/// (wider than half a cell of any tag in an admitted image; a division per pixel was most of
/// the blur's time). The factor fits 32 bits, so the product is one of 32 by 32 bits, which
/// the compiler does for several pixels at once.
fn per_pixel(n: u32) -> u32 {
    (((1u64 << SHIFT) + u64::from(n) / 2) / u64::from(n)) as u32
}
const SHIFT: u32 = 32;
const HALF: u64 = 1 << (SHIFT - 1);

/// A window's sum of `n` pixels divided by `n`, rounded (see [`per_pixel`]).
#[inline(always)]
fn mean(sum: u32, scale: u32) -> u8 {
    ((u64::from(sum) * u64::from(scale) + HALF) >> SHIFT) as u8
}

/// The widest window whose sums and means are taken in 16-bit lanes ([`Narrow`]): the masks of
/// cells up to about 100 px. Twice as many pixels at once as in 32 bits, and the division one
/// multiplication that keeps a product's high half, which 32-bit lanes lack.
const NARROW_WINDOW: u32 = 127;

/// Dividing a window's sum of `n` pixels (odd, at most [`NARROW_WINDOW`]) by `n`, rounded, in
/// 16 bits: `x = sum + n / 2` times `factor`, its high 16 bits shifted right by `shift`. The
/// factor is `2^(16 + shift) / n` rounded up, so the product over `2^(16 + shift)` exceeds
/// `x / n` by less than `x / 2^(16 + shift)`: for the sums of `n` bytes (`x` under `256 n`)
/// less than `1 / n`, too little to reach the next integer, while `256 n² ≤ 2^(16 + shift)`.
/// The largest `shift` that keeps the factor in 16 bits (`2^shift < n`) meets that for `n` up
/// to 128; a test checks every sum.
#[derive(Debug, Clone, Copy)]
struct Narrow {
    half: u16,
    factor: u16,
    shift: u32,
}

impl Narrow {
    fn for_window(n: u32) -> Option<Narrow> {
        if n > NARROW_WINDOW || n.is_multiple_of(2) {
            return None;
        }
        let shift = n.ilog2();
        let factor = (1u32 << (16 + shift)).div_ceil(n);
        Some(Narrow {
            half: (n / 2) as u16,
            factor: factor as u16,
            shift,
        })
    }

    #[inline(always)]
    fn mean(self, sum: u16) -> u8 {
        let high = (u32::from(sum + self.half) * u32::from(self.factor)) >> 16;
        (high >> self.shift) as u8
    }
}

/// The sum of a window's pixels, in 16 or 32 bits (see [`Narrow`]). Sums of a row's prefix wrap
/// around; their differences, the windows' sums, fit.
trait WindowSum: Copy + Default {
    fn of(v: u8) -> Self;
    fn plus(self, other: Self) -> Self;
    fn minus(self, other: Self) -> Self;
}

/// Both widths alike: wrapping sums of bytes.
macro_rules! window_sum {
    ($($lanes:ty),*) => {$(
        impl WindowSum for $lanes {
            fn of(v: u8) -> Self {
                <$lanes>::from(v)
            }
            fn plus(self, other: Self) -> Self {
                self.wrapping_add(other)
            }
            fn minus(self, other: Self) -> Self {
                self.wrapping_sub(other)
            }
        }
    )*};
}
window_sum!(u16, u32);

// The box blurs by hand, as sums of bytes: imageproc's `box_filter` and image's `fast_blur`
// took 140 and 200 ms for one blur of a 10 MP photo here, where the whole unsharp mask (two
// blurs and the difference) took 115 ms with running sums, and less since the rows are summed
// by prefix; imageproc's `sharpen_gaussian` works on f32 copies (8 bytes a pixel) with a kernel
// as wide as the blur. Edges repeat the border pixel.

/// Each row of `src` (`w` wide) averaged over a window of `2 radius + 1` pixels into `dst`.
fn box_rows(src: &[u8], dst: &mut [u8], w: usize, radius: usize) {
    let n = (2 * radius + 1) as u32;
    match Narrow::for_window(n) {
        Some(narrow) => rows_summed::<u16>(src, dst, w, radius, |s| narrow.mean(s)),
        None => {
            let scale = per_pixel(n);
            rows_summed::<u32>(src, dst, w, radius, |s| mean(s, scale))
        }
    }
}

/// [`box_rows`] with sums in `S`, divided by `mean`.
fn rows_summed<S: WindowSum>(
    src: &[u8],
    dst: &mut [u8],
    w: usize,
    radius: usize,
    mean: impl Fn(S) -> u8,
) {
    let n = 2 * radius + 1;
    // The row with its end pixels repeated `radius` times each way, and its prefix sums: the
    // window of pixel x is `sums[x + n] - sums[x]`, a difference the compiler takes for several
    // pixels at once (a running sum carries each pixel's sum into the next, a chain it cannot).
    let mut padded = vec![0u8; w + 2 * radius];
    let mut sums = vec![S::default(); w + n];
    for (row, out) in src.chunks_exact(w).zip(dst.chunks_exact_mut(w)) {
        padded[..radius].fill(row[0]);
        padded[radius..radius + w].copy_from_slice(row);
        padded[radius + w..].fill(row[w - 1]);
        let mut total = S::default();
        for (s, &v) in sums[1..].iter_mut().zip(&padded) {
            total = total.plus(S::of(v));
            *s = total;
        }
        for ((o, &hi), &lo) in out.iter_mut().zip(&sums[n..]).zip(&sums[..w]) {
            *o = mean(hi.minus(lo));
        }
    }
}

/// Each of `sums` divided by a window's pixel count by `mean`, into `out` (a function of its
/// own: inside `columns_summed`' loop the compiler left it one pixel at a time).
#[inline(never)]
fn means<S: WindowSum>(sums: &[S], out: &mut [u8], mean: &impl Fn(S) -> u8) {
    for (o, &s) in out.iter_mut().zip(sums) {
        *o = mean(s);
    }
}

/// Each column of `src` (`w` × `h`) averaged over a window of `2 radius + 1` pixels into `dst`,
/// a row at a time (the sums of all columns kept side by side).
fn box_columns(src: &[u8], dst: &mut [u8], w: usize, h: usize, radius: usize) {
    let n = (2 * radius + 1) as u32;
    match Narrow::for_window(n) {
        Some(narrow) => columns_summed::<u16>(src, dst, (w, h), radius, |s| narrow.mean(s)),
        None => {
            let scale = per_pixel(n);
            columns_summed::<u32>(src, dst, (w, h), radius, |s| mean(s, scale))
        }
    }
}

/// [`box_columns`] with sums in `S`, divided by `mean`.
fn columns_summed<S: WindowSum>(
    src: &[u8],
    dst: &mut [u8],
    (w, h): (usize, usize),
    radius: usize,
    mean: impl Fn(S) -> u8,
) {
    let row = |y: isize| &src[y.clamp(0, h as isize - 1) as usize * w..][..w];
    let r = radius as isize;
    let mut sums = vec![S::default(); w];
    for y in -r..=r {
        for (s, &v) in sums.iter_mut().zip(row(y)) {
            *s = s.plus(S::of(v));
        }
    }
    for y in 0..h as isize {
        means(&sums, &mut dst[y as usize * w..][..w], &mean);
        for ((s, &add), &sub) in sums.iter_mut().zip(row(y + r + 1)).zip(row(y - r)) {
            *s = s.plus(S::of(add)).minus(S::of(sub));
        }
    }
}

/// Tags found in `region` of `gray` sharpened by an unsharp mask `width` pixels wide, at the
/// detector's decimation, with their corners as found on the sharpened copy.
pub(super) fn read(
    detector: &mut AprilTagDetector,
    gray: &GrayImage,
    region: Region,
    width: f64,
) -> Vec<Detection> {
    let [x0, y0, x1, y1] = region.clamped(gray.width(), gray.height()).0;
    // Row by row: image's `crop_imm(..).to_image()` copies pixel by pixel, 7 ms of a 3 MP copy.
    let (x0, x1) = (x0 as usize, x1 as usize);
    let mut pixels = Vec::with_capacity((x1 - x0) * (y1 - y0) as usize);
    for row in gray
        .as_raw()
        .chunks_exact(gray.width() as usize)
        .take(y1 as usize)
        .skip(y0 as usize)
    {
        pixels.extend_from_slice(&row[x0..x1]);
    }
    let mut sharpened =
        GrayImage::from_raw((x1 - x0) as u32, y1 - y0, pixels).expect("the region's pixels");
    unsharp(&mut sharpened, width);
    let shift = |p: [f64; 2]| [p[0] + x0 as f64, p[1] + f64::from(y0)];
    detector.detect_copy(&sharpened, shift)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pipeline::detect::auto::tests::{
        corner_error, drawn_corners, drawn_tag, full_resolution,
    };
    use crate::pipeline::detect::{DetectorConfig, TagDetector};

    #[test]
    fn corners_read_on_the_sharpened_copy_are_no_worse_than_the_blurred_images() {
        let mut detector = full_resolution();
        let mut errors = (Vec::new(), Vec::new());
        for (id, side, angle) in [
            (5, 32.0, 0.2),
            (7, 32.0, 0.5),
            (9, 40.0, -0.3),
            (11, 28.0, 0.1),
        ] {
            let drawn = drawn_tag(id, side, angle, 1.0);
            let truth = drawn_corners(side, angle, drawn.width());
            for sigma in [1.5, 2.0] {
                let image = imageproc::filter::gaussian_blur_f32(&drawn, sigma);
                let as_is = detector.detect(&image);
                // Half a cell wide, as `unsharp_width` chooses it for this tag.
                let copy = read(&mut detector, &image, Region::whole(&image), side / 16.0);
                let error = corner_error(&copy[0].corners, &truth);
                assert!(
                    error < 0.35,
                    "tag {id}, blur {sigma}: {error:.3} px off on the copy"
                );
                errors.0.push(corner_error(&as_is[0].corners, &truth));
                errors.1.push(error);
            }
        }
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        let (as_is, copy) = (mean(&errors.0), mean(&errors.1));
        assert!(
            copy <= as_is,
            "mean corner error {copy:.3} px on the copy, {as_is:.3} as is"
        );
    }

    #[test]
    fn a_windows_mean_by_multiplication_is_the_rounded_quotient() {
        for n in (3..=201u32).step_by(2) {
            let scale = per_pixel(n);
            for sum in 0..=255 * n {
                assert_eq!(
                    u32::from(mean(sum, scale)),
                    (sum + n / 2) / n,
                    "{sum} / {n}"
                );
            }
        }
    }

    #[test]
    fn a_windows_mean_in_16_bits_is_the_rounded_quotient() {
        for n in (3..=NARROW_WINDOW).step_by(2) {
            let narrow = Narrow::for_window(n).unwrap();
            for sum in 0..=255 * n {
                assert_eq!(
                    u32::from(narrow.mean(sum as u16)),
                    (sum + n / 2) / n,
                    "{sum} / {n}"
                );
            }
        }
        assert!(Narrow::for_window(NARROW_WINDOW + 2).is_none());
    }

    #[test]
    fn the_box_blurs_are_each_windows_rounded_mean_with_the_edges_repeated() {
        // Pixels from a small linear congruential sequence: every level, no pattern.
        let (w, h) = (37usize, 23usize);
        let mut state = 12345u32;
        let image: Vec<u8> = (0..w * h)
            .map(|_| {
                state = state.wrapping_mul(1_103_515_245).wrapping_add(12345);
                (state >> 24) as u8
            })
            .collect();
        let at = |x: isize, y: isize| {
            u32::from(
                image
                    [y.clamp(0, h as isize - 1) as usize * w + x.clamp(0, w as isize - 1) as usize],
            )
        };
        // 16-bit sums up to a radius of 63, 32-bit ones beyond.
        for radius in [1usize, 2, 5, 20, 63, 64, 70] {
            let (n, r) = (2 * radius as u32 + 1, radius as isize);
            let (mut rows, mut columns) = (vec![0u8; w * h], vec![0u8; w * h]);
            box_rows(&image, &mut rows, w, radius);
            box_columns(&image, &mut columns, w, h, radius);
            for y in 0..h as isize {
                for x in 0..w as isize {
                    let across: u32 = (-r..=r).map(|d| at(x + d, y)).sum();
                    let down: u32 = (-r..=r).map(|d| at(x, y + d)).sum();
                    let k = y as usize * w + x as usize;
                    assert_eq!(
                        u32::from(rows[k]),
                        (across + n / 2) / n,
                        "row, r {r}, ({x}, {y})"
                    );
                    assert_eq!(
                        u32::from(columns[k]),
                        (down + n / 2) / n,
                        "column, r {r}, ({x}, {y})"
                    );
                }
            }
        }
    }

    #[test]
    fn unsharp_is_a_symmetric_blur_subtracted() {
        // A bright dot on grey: sharpened, it stays where it is, brighter, with a darker ring
        // around it, and the grey far from it is untouched.
        let mut image = GrayImage::from_pixel(41, 31, image::Luma([100]));
        image.put_pixel(20, 15, image::Luma([200]));
        unsharp(&mut image, 2.0);
        let at = |x: u32, y: u32| image.get_pixel(x, y)[0];
        assert!(at(20, 15) > 200);
        assert_eq!(at(0, 0), 100);
        assert_eq!(at(40, 30), 100);
        for d in 1..4 {
            // Symmetric: the same either side, across and along.
            assert_eq!(at(20 - d, 15), at(20 + d, 15), "{d}");
            assert_eq!(at(20, 15 - d), at(20, 15 + d), "{d}");
            assert_eq!(at(20 - d, 15), at(20, 15 - d), "{d}");
            assert!(at(20 + d, 15) <= 100, "{d}");
        }
        assert!(at(22, 15) < 100);
    }

    #[test]
    fn sharp_tags_read_clearly_and_blurred_ones_faintly() {
        let mut detector = AprilTagDetector::new(DetectorConfig::default()).unwrap();
        let drawn = drawn_tag(5, 40.0, 0.2, 1.0);
        let clarity = |image: &GrayImage, detector: &mut AprilTagDetector| {
            bit_clarity(&detector.detect(image)[0], image).unwrap()
        };
        let sharp = clarity(&drawn, &mut detector);
        assert!(sharp > CLEAR_BITS, "sharp: {sharp}");
        let blurred = imageproc::filter::gaussian_blur_f32(&drawn, 3.0);
        let faint = clarity(&blurred, &mut detector);
        assert!(faint < CLEAR_BITS, "blurred: {faint}");
        assert!(
            unsharp_width(&detector.detect(&drawn).iter().collect::<Vec<_>>(), &drawn).is_none()
        );
        let found = detector.detect(&blurred);
        let (width, _) = unsharp_width(&found.iter().collect::<Vec<_>>(), &blurred).unwrap();
        assert!((width - 2.5).abs() < 0.2, "half of a 5 px cell: {width}");
    }
}
