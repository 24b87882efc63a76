//! Blur undone: the blur of a photo measured on a tag found in it, and a reading of the robot's
//! part of the image deconvolved by that blur (see `auto`'s text for when).
//!
//! The blur is modelled as a Gaussian of standard deviation σ pixels (defocus and motion are
//! not Gaussian, but over a few pixels a Gaussian of the right width is what matters to the
//! bits). σ is measured on a tag the detector found: its ID, corners and family give what it
//! looks like sharp (each pixel's share of black cells, white cells and the surface around
//! the tag), and σ is the width whose blur of that picture, with the best three grey levels,
//! fits the pixels of the tag and half a cell around best. Knowing σ, a Wiener filter restores
//! what the blur left above the noise ([`NOISE_TO_SIGNAL`]): on the accuracy benchmark's most
//! blurred photos it lets the detector read several times the tags an unsharp mask does.
//!
//! The filter works in the frequency domain (`realfft` and `rustfft`): the region, mirrored
//! at its edges by [`MARGIN_SIGMAS`] σ so that its borders do not ring, is transformed, each
//! frequency multiplied by `G / (G² + k)` (`G` the Gaussian's transfer, `k` the noise-to-signal
//! ratio) and transformed back. No crate does a Wiener deconvolution of a grey image; the
//! transforms are the crates'.

use image::{GrayImage, Luma};
use imageproc::definitions::Image;
use realfft::RealFftPlanner;
use realfft::num_complex::Complex;
use rustfft::FftPlanner;

use super::{AprilTagDetector, Detection, Region};
use crate::tagfamily::TagFamilyCodes;

/// The noise power the Wiener filter allows for, as a share of the signal's (8-bit levels and
/// a JPEG's rounding on a tag's contrast): frequencies the blur leaves weaker than its square
/// root are not amplified but let fade. A gain of at most `1 / (2 √k)`, 50.
pub const NOISE_TO_SIGNAL: f32 = 1e-4;

/// How far the region is mirrored beyond its edges, in σ.
const MARGIN_SIGMAS: f64 = 4.0;

/// The widest blur measured, pixels; a tag blurred more than this does not decode to be
/// measured on.
const MAX_SIGMA: f64 = 8.0;

/// How far beyond the tag's bitmap (its quiet zone included) the fit is judged, in cells.
const FITTED_CELLS: f64 = 0.5;

/// The largest window a blur is measured on, pixels (a tag of about 200 px with its margins):
/// each step of the search blurs it three times (5 ms for a tag of the 1 MP scene, 27 ms near
/// this bound, in `cargo bench --bench pipeline -- blur`).
const MAX_FIT_PIXELS: u64 = 256 * 256;

/// The most pixels (padded region) deconvolved: over a larger region the frequency domain's
/// buffers (12 bytes a pixel) and time (18 ms for 1 MP, 350 ms for 12 MP in
/// `cargo bench --bench pipeline -- deconvolve`) call for the unsharp mask instead.
pub const MAX_PIXELS: u64 = 4 << 20;

/// The blur σ of a found tag, pixels (see the module's text); `None` where its family is
/// unknown, its picture leaves the image, its window is larger than [`MAX_FIT_PIXELS`] or the
/// fit finds no blur of at most [`MAX_SIGMA`] that explains it.
pub fn blur_sigma(tag: &Detection, gray: &GrayImage) -> Option<f64> {
    let sharp = SharpTag::of(tag, gray)?;
    // Golden-section search for the width of least misfit: the misfit of a blur narrower
    // or wider than the true one grows either way.
    let (mut lo, mut hi) = (0.3f64, MAX_SIGMA);
    let ratio = (5f64.sqrt() - 1.0) / 2.0;
    let mut a = hi - ratio * (hi - lo);
    let mut b = lo + ratio * (hi - lo);
    let (mut fa, mut fb) = (sharp.misfit(a), sharp.misfit(b));
    while hi - lo > 0.02 {
        if fa < fb {
            hi = b;
            (b, fb) = (a, fa);
            a = hi - ratio * (hi - lo);
            fa = sharp.misfit(a);
        } else {
            lo = a;
            (a, fa) = (b, fb);
            b = lo + ratio * (hi - lo);
            fb = sharp.misfit(b);
        }
    }
    // A search that ends at its wider bound found no least misfit within it, only misfits
    // falling towards the bound (a surface around the tag of no one grey, say): no blur was
    // measured.
    let sigma = (lo + hi) / 2.0;
    (sigma < MAX_SIGMA - 0.1).then_some(sigma)
}

/// A found tag's picture, sharp: for each pixel of a window around it, its shares of black
/// cells, white cells and the surface outside the tag, beside the window's grey levels.
struct SharpTag {
    width: u32,
    shares: [Image<Luma<f32>>; 3],
    observed: Vec<f64>,
    /// The pixels the fit is judged on: those of the tag and its quiet zone, and half a cell
    /// around (the rest of the window is there for the blur's reach). The surface farther
    /// out is seldom one grey (a module's face ends a cell or two from its tag), and a fit
    /// over it reads its edges as blur.
    fitted: Vec<usize>,
}

impl SharpTag {
    fn of(tag: &Detection, gray: &GrayImage) -> Option<Self> {
        let codes = TagFamilyCodes::get(&tag.family)?;
        let bitmap = codes.bitmap(tag.id)?;
        let (start, cells, total) = (
            f64::from(bitmap.border_start),
            f64::from(bitmap.width_at_border),
            f64::from(bitmap.width),
        );
        // From the tag's cells (x right, y down, the whole bitmap 0 to `total`) to pixels:
        // corners bottom-left, bottom-right, top-right, top-left of the detected square.
        let [bl, br, tr, tl] = tag.corners;
        let square = [
            (start, start + cells),
            (start + cells, start + cells),
            (start + cells, start),
            (start, start),
        ];
        let pixels = [bl, br, tr, tl].map(|p| (p[0], p[1]));
        let to_pixels = crate::pipeline::pose::homography(&square, &pixels)?;
        let to_cells = to_pixels.try_inverse()?;
        // The window: the whole bitmap's picture, grown by a cell and the widest blur.
        let cell_px = super::auto::shorter_side(tag) / cells;
        let margin = cell_px + 3.0 * MAX_SIGMA;
        let outline: Vec<[f64; 2]> = [(0.0, 0.0), (total, 0.0), (total, total), (0.0, total)]
            .iter()
            .map(|&(x, y)| {
                let p = to_pixels * nalgebra::Vector3::new(x, y, 1.0);
                [p.x / p.z, p.y / p.z]
            })
            .collect();
        let lo = |k: usize| outline.iter().map(|p| p[k]).fold(f64::MAX, f64::min) - margin;
        let hi = |k: usize| outline.iter().map(|p| p[k]).fold(f64::MIN, f64::max) + margin;
        let (x0, y0, x1, y1) = (lo(0).floor(), lo(1).floor(), hi(0).ceil(), hi(1).ceil());
        if x0 < 0.0 || y0 < 0.0 || x1 > f64::from(gray.width()) || y1 > f64::from(gray.height()) {
            return None;
        }
        let (x0, y0) = (x0 as u32, y0 as u32);
        let (width, height) = (x1 as u32 - x0, y1 as u32 - y0);
        if u64::from(width) * u64::from(height) > MAX_FIT_PIXELS {
            return None;
        }
        let mut shares = [0, 1, 2].map(|_| Image::<Luma<f32>>::new(width, height));
        let mut observed = Vec::with_capacity((width * height) as usize);
        let mut fitted = Vec::new();
        const SUB: u32 = 4;
        for y in 0..height {
            for x in 0..width {
                let mut count = [0u32; 3];
                for k in 0..SUB * SUB {
                    let px = f64::from(x0 + x) + (f64::from(k % SUB) + 0.5) / f64::from(SUB);
                    let py = f64::from(y0 + y) + (f64::from(k / SUB) + 0.5) / f64::from(SUB);
                    let c = to_cells * nalgebra::Vector3::new(px, py, 1.0);
                    let (u, v) = (c.x / c.z, c.y / c.z);
                    let inside = (0.0..total).contains(&u) && (0.0..total).contains(&v);
                    let which = match inside {
                        true if bitmap.is_white(u as u32, v as u32) => 1,
                        true => 0,
                        false => 2,
                    };
                    count[which] += 1;
                }
                for (share, n) in shares.iter_mut().zip(count) {
                    share.put_pixel(x, y, Luma([n as f32 / (SUB * SUB) as f32]));
                }
                let centre = [f64::from(x0 + x) + 0.5, f64::from(y0 + y) + 0.5];
                let c = to_cells * nalgebra::Vector3::new(centre[0], centre[1], 1.0);
                let near = -FITTED_CELLS..total + FITTED_CELLS;
                if near.contains(&(c.x / c.z)) && near.contains(&(c.y / c.z)) {
                    fitted.push(observed.len());
                }
                observed.push(f64::from(gray.get_pixel(x0 + x, y0 + y)[0]));
            }
        }
        Some(SharpTag {
            width,
            shares,
            observed,
            fitted,
        })
    }

    /// The mean square difference between the fitted pixels and the sharp picture blurred by
    /// `sigma`, with the black, white and surface levels that fit them best (least squares).
    fn misfit(&self, sigma: f64) -> f64 {
        let blurred = self
            .shares
            .each_ref()
            .map(|s| imageproc::filter::gaussian_blur_f32(s, sigma as f32));
        let basis: Vec<(nalgebra::Vector3<f64>, f64)> = self
            .fitted
            .iter()
            .map(|&i| {
                let (x, y) = (i as u32 % self.width, i as u32 / self.width);
                let share = |k: usize| f64::from(blurred[k].get_pixel(x, y)[0]);
                (
                    nalgebra::Vector3::new(share(0), share(1), share(2)),
                    self.observed[i],
                )
            })
            .collect();
        // Normal equations of the three levels.
        let mut normal = nalgebra::Matrix3::<f64>::zeros();
        let mut right = nalgebra::Vector3::<f64>::zeros();
        for (a, g) in &basis {
            normal += a * a.transpose();
            right += a * *g;
        }
        let Some(levels) = normal.lu().solve(&right) else {
            return f64::MAX;
        };
        let n = basis.len().max(1) as f64;
        basis
            .iter()
            .map(|(a, g)| (g - a.dot(&levels)).powi(2))
            .sum::<f64>()
            / n
    }
}

/// Whether `region` is small enough ([`MAX_PIXELS`]) to deconvolve for any blur measured (the
/// margins of [`MAX_SIGMA`]): decided before the blur is measured, which costs more than this.
pub(super) fn affordable(region: Region, gray: &GrayImage) -> bool {
    let [x0, y0, x1, y1] = region.clamped(gray.width(), gray.height()).0;
    let margin = 2 * (MARGIN_SIGMAS * MAX_SIGMA).ceil() as u64;
    (u64::from(x1 - x0) + margin) * (u64::from(y1 - y0) + margin) <= MAX_PIXELS
}

/// Tags found in `region` of `gray` deconvolved by a Gaussian blur of `sigma` pixels, at the
/// detector's settings, with their corners as found on the deconvolved copy.
pub(super) fn read(
    detector: &mut AprilTagDetector,
    gray: &GrayImage,
    region: Region,
    sigma: f64,
) -> Vec<Detection> {
    let [x0, y0, x1, y1] = region.clamped(gray.width(), gray.height()).0;
    let Some(copy) = deconvolved(gray, [x0, y0, x1, y1], sigma) else {
        return Vec::new();
    };
    let shift = |p: [f64; 2]| [p[0] + f64::from(x0), p[1] + f64::from(y0)];
    detector.detect_copy(&copy, shift)
}

/// The `[x0, y0, x1, y1]` part of `gray` through the Wiener filter of a Gaussian blur of
/// `sigma` pixels (see the module's text). `None` for an empty part.
pub fn deconvolved(gray: &GrayImage, [x0, y0, x1, y1]: [u32; 4], sigma: f64) -> Option<GrayImage> {
    let (w, h) = ((x1 - x0) as usize, (y1 - y0) as usize);
    if w == 0 || h == 0 {
        return None;
    }
    let margin = (MARGIN_SIGMAS * sigma).ceil() as usize;
    let (pw, ph) = (fast_length(w + 2 * margin), fast_length(h + 2 * margin));
    // Mirrored beyond the region's edges (and the image's): index -1 reads 0, -2 reads 1.
    let mirror = |i: isize, n: usize| -> usize {
        let n = n as isize;
        let period = 2 * n;
        let i = i.rem_euclid(period);
        (if i < n { i } else { period - 1 - i }) as usize
    };
    let (iw, ih) = (gray.width() as usize, gray.height() as usize);
    let raw = gray.as_raw();
    let mut real = vec![0f32; pw * ph];
    for y in 0..ph {
        let gy = mirror(y0 as isize + y as isize - margin as isize, ih);
        for x in 0..pw {
            let gx = mirror(x0 as isize + x as isize - margin as isize, iw);
            real[y * pw + x] = f32::from(raw[gy * iw + gx]);
        }
    }
    // Rows to frequencies, then columns.
    let cw = pw / 2 + 1;
    let mut spectrum = vec![Complex::new(0f32, 0.0); cw * ph];
    let mut planner = RealFftPlanner::<f32>::new();
    let forward = planner.plan_fft_forward(pw);
    let inverse = planner.plan_fft_inverse(pw);
    for (row, out) in real.chunks_exact_mut(pw).zip(spectrum.chunks_exact_mut(cw)) {
        forward.process(row, out).ok()?;
    }
    let mut columns = FftPlanner::<f32>::new();
    let down = columns.plan_fft_forward(ph);
    let up = columns.plan_fft_inverse(ph);
    let mut column = vec![Complex::new(0f32, 0.0); ph];
    let variance = (sigma * sigma) as f32;
    let two_pi_sq = 2.0 * std::f32::consts::PI * std::f32::consts::PI;
    for kx in 0..cw {
        for (y, c) in column.iter_mut().enumerate() {
            *c = spectrum[y * cw + kx];
        }
        down.process(&mut column);
        let fx = kx as f32 / pw as f32;
        for (ky, c) in column.iter_mut().enumerate() {
            let fy = if ky <= ph / 2 { ky } else { ph - ky } as f32 / ph as f32;
            let g = (-two_pi_sq * variance * (fx * fx + fy * fy)).exp();
            *c *= g / (g * g + NOISE_TO_SIGNAL);
        }
        up.process(&mut column);
        for (y, c) in column.iter().enumerate() {
            spectrum[y * cw + kx] = *c;
        }
    }
    let scale = 1.0 / (pw * ph) as f32;
    let mut out = GrayImage::new(w as u32, h as u32);
    let mut row = vec![0f32; pw];
    for y in 0..h {
        let line = &mut spectrum[(y + margin) * cw..(y + margin + 1) * cw];
        // The inverse real transform wants the zero and Nyquist frequencies real.
        line[0].im = 0.0;
        if pw % 2 == 0 {
            line[cw - 1].im = 0.0;
        }
        inverse.process(line, &mut row).ok()?;
        for x in 0..w {
            let v = (row[x + margin] * scale).round().clamp(0.0, 255.0);
            out.put_pixel(x as u32, y as u32, Luma([v as u8]));
        }
    }
    Some(out)
}

/// The smallest length of at least `n` whose only prime factors are 2, 3 and 5: the
/// transforms are several times faster on those than on a length with a large prime factor.
fn fast_length(n: usize) -> usize {
    (n.max(1)..)
        .find(|&m| {
            let mut r = m;
            for p in [2, 3, 5] {
                while r % p == 0 {
                    r /= p;
                }
            }
            r == 1
        })
        .unwrap_or(n)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pipeline::detect::TagDetector;
    use crate::pipeline::detect::auto::tests::{
        corner_error, drawn_corners, drawn_tag, full_resolution,
    };

    #[test]
    fn transforms_are_padded_to_lengths_of_small_prime_factors() {
        let lengths: Vec<usize> = [1, 7, 11, 955, 1024, 1025].map(fast_length).to_vec();
        assert_eq!(lengths, vec![1, 8, 12, 960, 1024, 1080]);
    }

    #[test]
    fn the_blur_measured_on_a_tag_is_the_blur_it_was_given() {
        let mut detector = full_resolution();
        for (id, side, angle, sigma) in [
            (5, 48.0, 0.2, 1.0f32),
            (7, 48.0, 0.5, 1.8),
            (9, 64.0, -0.3, 2.5),
        ] {
            let image =
                imageproc::filter::gaussian_blur_f32(&drawn_tag(id, side, angle, 1.0), sigma);
            let found = detector.detect(&image);
            let tag = found.iter().find(|d| d.id == id).expect("the tag decodes");
            let measured = blur_sigma(tag, &image).unwrap();
            assert!(
                (measured - f64::from(sigma)).abs() < 0.15 * f64::from(sigma) + 0.2,
                "tag {id}: blurred {sigma} px, measured {measured:.2}"
            );
        }
    }

    #[test]
    fn a_tag_on_a_face_little_larger_than_it_measures_its_own_blur() {
        // A tag on a face a cell and a half wider than its quiet zone each way, the face on a
        // dark ground: within the first fit's window the surface around the tag is two greys.
        let mut detector = full_resolution();
        let (side, angle) = (48.0, 0.2);
        let mut drawn = drawn_tag(9, side, angle, 1.0);
        let (sin, cos) = f64::sin_cos(angle);
        let centre = f64::from(drawn.width()) / 2.0;
        let face = side / 8.0 * 6.5;
        for (x, y, p) in drawn.enumerate_pixels_mut() {
            let (dx, dy) = (f64::from(x) + 0.5 - centre, f64::from(y) + 0.5 - centre);
            let (u, v) = (cos * dx + sin * dy, -sin * dx + cos * dy);
            if u.abs() > face || v.abs() > face {
                *p = Luma([60]);
            }
        }
        let sigma = 2.5f32;
        let image = imageproc::filter::gaussian_blur_f32(&drawn, sigma);
        let tag = detector.detect(&image).remove(0);
        let measured = blur_sigma(&tag, &image).unwrap();
        assert!(
            (measured - f64::from(sigma)).abs() < 0.1 * f64::from(sigma),
            "blurred {sigma} px, measured {measured:.2}"
        );
    }

    #[test]
    fn a_blur_wider_than_the_search_is_not_measured() {
        // The tag found sharp, its picture then blurred past the widest σ searched: the fit
        // runs to that bound, which is no measure.
        let mut detector = full_resolution();
        let drawn = drawn_tag(5, 64.0, 0.2, 1.0);
        let tag = detector.detect(&drawn).remove(0);
        let measured = blur_sigma(&tag, &drawn).unwrap();
        assert!(measured < 1.0, "sharp: {measured}");
        let image = imageproc::filter::gaussian_blur_f32(&drawn, 12.0);
        assert_eq!(blur_sigma(&tag, &image), None);
    }

    #[test]
    fn a_tag_blurred_past_decoding_decodes_deconvolved() {
        let mut detector = full_resolution();
        for (id, side, angle, sigma) in [(13, 32.0, 0.3, 3.2f32), (14, 32.0, -0.4, 2.8)] {
            let drawn = drawn_tag(id, side, angle, 1.0);
            let image = imageproc::filter::gaussian_blur_f32(&drawn, sigma);
            assert!(
                detector.detect(&image).is_empty(),
                "tag {id} decodes blurred"
            );
            let found = read(
                &mut detector,
                &image,
                Region::whole(&image),
                f64::from(sigma),
            );
            assert_eq!(found.iter().map(|d| d.id).collect::<Vec<_>>(), vec![id]);
            let error = corner_error(
                &found[0].corners,
                &drawn_corners(side, angle, image.width()),
            );
            assert!(error < 0.3, "tag {id}: corners {error:.3} px off");
        }
    }
}
