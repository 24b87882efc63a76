//! A large photo read at the resolution its sharpness carries: a phone's pixel count can
//! outrun its optics (defocus, a soft lens, a photo scaled up), and a photo whose sharpest
//! edges are blurred over several pixels holds no detail that a copy reduced by about that
//! much loses. The detector's time goes with the pixels it reads, so such a photo is read on a
//! copy reduced by whole factors (each pixel the mean of a square of them), and the tags found
//! there are taken back to the photo's pixels.
//!
//! The measure. Along every [`SAMPLE_EVERY`]th row and column, each edge (a run of pixels
//! rising, or falling, all the way) whose rise is at least [`MIN_RISE`] grey levels gives its
//! width between 10 % and 90 % of that rise: 0.8 px for a sharp edge, 2.56 σ for one
//! blurred by a Gaussian of σ px. The photo is as sharp as its [`SHARPEST_EDGES`]th sharpest
//! edge: so that a small sharp part (a robot in focus before a blurred background) keeps the
//! whole photo at full resolution, and so that a photo blurred in one direction only (motion)
//! keeps it too. A copy reduced by `f` has edges `f` times narrower, and holds what the photo
//! shows while they stay at least [`SHARP_EDGE_PX`] wide.
//!
//! No crate measures an image's sharpness this way (a no-reference edge-width measure, after
//! Marziliano et al.). The reduction is a box mean in integers over whole rows, written here
//! because it is a few lines (2–6 ms for 12 MP).

use image::GrayImage;

use super::Detection;

/// Every how many rows and columns the edges are measured.
const SAMPLE_EVERY: usize = 8;

/// Rows gathered at a time into the sampled columns' lines.
const TILE: usize = 64;

/// The least rise, grey levels, of an edge measured: a tag's border against its quiet zone,
/// or a strong edge of the scene, not the noise or faint texture.
const MIN_RISE: i32 = 48;

/// Edges at least as sharp as the one the photo is judged by: a sharp tag of about 40 px gives
/// this many (it crosses five sampled rows and five columns, each at its border's two edges
/// and a few of its cells').
const SHARPEST_EDGES: usize = 32;

/// The 10–90 % width, pixels, the copy's sharpest edges keep at least: a little over the
/// 0.8 px of a step from one pixel to the next, the width of the sharpest edges of sharp photos
/// (rendered ones, and the real test photos, whose [`SHARPEST_EDGES`]th sharpest edge is 0.8
/// px; the real photos scaled up five times measure 3.0–3.2 px).
pub const SHARP_EDGE_PX: f64 = 1.0;

/// The largest reduction: a quarter of the photo's width and height.
pub const MAX_FACTOR: u32 = 4;

/// The factor a photo is reduced by before it is read (see the module's text): 1 for a sharp
/// one, at most [`MAX_FACTOR`]. A photo with [`SHARPEST_EDGES`] edges sharp enough to forbid
/// any reduction is known sharp as soon as they are found (a sharp photo's rows show them
/// within a few lines).
pub fn factor(gray: &GrayImage) -> u32 {
    let forbidding = 2.0 * SHARP_EDGE_PX;
    let mut widths = Vec::new();
    let mut forbidden = 0;
    let mut count = |widths: &mut Vec<f64>, from: usize| {
        forbidden += widths[from..].iter().filter(|&&w| w < forbidding).count();
        forbidden >= SHARPEST_EDGES
    };
    let (w, h) = (gray.width() as usize, gray.height() as usize);
    let raw = gray.as_raw();
    for y in (SAMPLE_EVERY / 2..h).step_by(SAMPLE_EVERY) {
        let from = widths.len();
        edge_widths(&raw[y * w..][..w], &mut widths);
        if count(&mut widths, from) {
            return 1;
        }
    }
    // The sampled columns gathered into lines, in tiles of rows so that both the image and the
    // lines are read and written in the order they lie in memory.
    let columns: Vec<usize> = (SAMPLE_EVERY / 2..w).step_by(SAMPLE_EVERY).collect();
    let mut transposed = vec![0u8; columns.len() * h];
    for y0 in (0..h).step_by(TILE) {
        let y1 = (y0 + TILE).min(h);
        for (k, &x) in columns.iter().enumerate() {
            for (y, out) in (y0..y1).zip(&mut transposed[k * h + y0..k * h + y1]) {
                *out = raw[y * w + x];
            }
        }
    }
    for column in transposed.chunks_exact(h.max(1)) {
        let from = widths.len();
        edge_widths(column, &mut widths);
        if count(&mut widths, from) {
            return 1;
        }
    }
    if widths.len() < SHARPEST_EDGES {
        return 1;
    }
    let (_, &mut sharpest, _) = widths.select_nth_unstable_by(SHARPEST_EDGES - 1, f64::total_cmp);
    ((sharpest / SHARP_EDGE_PX).floor() as u32).clamp(1, MAX_FACTOR)
}

/// The 10–90 % widths of the edges along `line` that rise (or fall) by at least [`MIN_RISE`],
/// each a run of steps of one sign.
fn edge_widths(line: &[u8], widths: &mut Vec<f64>) {
    // A run is strictly monotonic (a flat step ends it), so its rise is the difference of its
    // ends and only where runs end matters: where a step's direction differs from the one
    // before, on texture every few pixels. Those places are found 16 steps at a time (the
    // `wide` crate's lanes) and visited as the set bits of a mask. The measure of a blurred
    // 12 MP photo, which reads every sampled line: 9.4 ms walking run by run, 7.2 carrying
    // each run along pixel by pixel, 5.3 like this.
    if line.len() < 2 {
        return;
    }
    let direction = |k: usize| (i32::from(line[k + 1]) - i32::from(line[k])).signum();
    let mut run = Run {
        start: 0,
        direction: direction(0),
    };
    let load = |k: usize| wide::u8x16::new(line[k..k + 16].try_into().expect("16 pixels"));
    // Steps k0 to k0 + 15 (step k from pixel k to k + 1), each against the step before.
    let mut k0 = 1;
    while k0 + 16 < line.len() {
        let (before, here, after) = (load(k0 - 1), load(k0), load(k0 + 1));
        let rises = !after.max(here).simd_eq(here);
        let falls = !after.min(here).simd_eq(here);
        let rose = !here.max(before).simd_eq(before);
        let fell = !here.min(before).simd_eq(before);
        let (up, down) = (rises.to_bitmask() as i32, falls.to_bitmask() as i32);
        let mut turns = ((rises ^ rose) | (falls ^ fell)).to_bitmask();
        while turns != 0 {
            let bit = turns.trailing_zeros();
            turns &= turns - 1;
            let to = ((up >> bit) & 1) - ((down >> bit) & 1);
            run.turn(line, k0 + bit as usize, to, widths);
        }
        k0 += 16;
    }
    for k in k0..line.len() - 1 {
        let to = direction(k);
        if to != run.direction {
            run.turn(line, k, to, widths);
        }
    }
    run.turn(line, line.len() - 1, 0, widths);
}

/// The run of steps of one direction (-1, 0 for flat, 1) that [`edge_widths`] is in.
struct Run {
    start: usize,
    direction: i32,
}

impl Run {
    /// The run ends at pixel `k` and one going `direction` starts there: its width noted if it
    /// rose or fell by at least [`MIN_RISE`].
    fn turn(&mut self, line: &[u8], k: usize, direction: i32, widths: &mut Vec<f64>) {
        let rise = (i32::from(line[k]) - i32::from(line[self.start])).abs();
        if self.direction != 0 && rise >= MIN_RISE {
            widths.push(ten_to_ninety(&line[self.start..=k]));
        }
        *self = Run {
            start: k,
            direction,
        };
    }
}

/// Pixels between the points where a monotonic run crosses 10 % and 90 % of its rise
/// (linear between pixels).
fn ten_to_ninety(run: &[u8]) -> f64 {
    let (first, last) = (f64::from(run[0]), f64::from(run[run.len() - 1]));
    let crossing = |share: f64| {
        let level = first + share * (last - first);
        let k = run
            .windows(2)
            .position(|p| (f64::from(p[1]) - level) * (last - first) >= 0.0)
            .unwrap_or(run.len() - 2);
        let (a, b) = (f64::from(run[k]), f64::from(run[k + 1]));
        k as f64 + (level - a) / (b - a)
    };
    crossing(0.9) - crossing(0.1)
}

/// `gray` reduced by `f`: each pixel the rounded mean of an `f` × `f` square (the last
/// partial row and column of squares left out).
pub fn reduced(gray: &GrayImage, f: u32) -> GrayImage {
    // One loop per factor, so that each square's sum and mean are unrolled and divided by a
    // constant (a division by a variable per pixel was most of the time).
    match f.clamp(1, MAX_FACTOR) {
        1 => gray.clone(),
        2 => reduced_by::<2>(gray),
        3 => reduced_by::<3>(gray),
        _ => reduced_by::<4>(gray),
    }
}
const _: () = assert!(
    MAX_FACTOR == 4,
    "`reduced` has a loop for each factor up to 4"
);

fn reduced_by<const F: usize>(gray: &GrayImage) -> GrayImage {
    let (w, h) = (gray.width() as usize / F, gray.height() as usize / F);
    if w == 0 || h == 0 {
        return GrayImage::new(w as u32, h as u32);
    }
    let full = gray.width() as usize;
    // The `F` rows of a band summed first, pixel by pixel (a loop the compiler vectorises),
    // then each `F` columns of the sums.
    let mut rows = vec![0u16; full];
    let mut out = vec![0u8; w * h];
    let (n, half) = ((F * F) as u16, (F * F / 2) as u16);
    for (band, means) in gray
        .as_raw()
        .chunks_exact(full * F)
        .zip(out.chunks_exact_mut(w))
    {
        rows.fill(0);
        for row in band.chunks_exact(full) {
            for (s, &v) in rows.iter_mut().zip(row) {
                *s += u16::from(v);
            }
        }
        for (mean, square) in means.iter_mut().zip(rows.chunks_exact(F)) {
            let sum: u16 = square.iter().sum();
            *mean = ((sum + half) / n) as u8;
        }
    }
    GrayImage::from_raw(w as u32, h as u32, out).expect("w × h pixels")
}

/// A tag found on a copy reduced by `f`, in the photo's pixels (pixel `k` of the copy covers
/// pixels `f k` to `f (k + 1)` of the photo).
pub fn enlarged(tag: Detection, f: u32) -> Detection {
    let f = f64::from(f);
    tag.mapped(|p| [p[0] * f, p[1] * f])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pipeline::detect::auto::tests::{drawn_tag, side_by_side};

    #[test]
    fn an_edges_width_is_read_between_a_tenth_and_nine_tenths_of_its_rise() {
        // A ramp of 200 levels over 10 px crosses 20 at 1 px and 180 at 9 px.
        let ramp: Vec<u8> = (0..=10).map(|k| (20 * k) as u8).collect();
        assert!((ten_to_ninety(&ramp) - 8.0).abs() < 1e-9);
        // A step from one pixel to the next, either way, on a line with flat parts and a rise
        // too small to count.
        let mut widths = Vec::new();
        edge_widths(
            &[10, 10, 10, 200, 200, 200, 185, 170, 170, 20, 20],
            &mut widths,
        );
        assert_eq!(widths.len(), 2, "{widths:?}");
        assert!((widths[0] - 0.8).abs() < 1e-9, "{widths:?}");
        assert!((widths[1] - 0.8).abs() < 1e-9, "{widths:?}");
    }

    /// The runs walked one at a time, as `edge_widths` read them before it scanned for turns.
    fn edge_widths_run_by_run(line: &[u8]) -> Vec<f64> {
        let mut widths = Vec::new();
        let mut start = 0;
        while start + 1 < line.len() {
            let sign = (i32::from(line[start + 1]) - i32::from(line[start])).signum();
            let mut end = start + 1;
            if sign != 0 {
                while end + 1 < line.len()
                    && (i32::from(line[end + 1]) - i32::from(line[end])).signum() == sign
                {
                    end += 1;
                }
                if (i32::from(line[end]) - i32::from(line[start])).abs() >= MIN_RISE {
                    widths.push(ten_to_ninety(&line[start..=end]));
                }
            }
            start = end;
        }
        widths
    }

    #[test]
    fn the_scan_for_turns_finds_the_edges_run_by_run_finds() {
        // Lines of texture, steps and ramps, flat stretches between, and runs at the ends.
        let mut state = 12_345u32;
        let mut next = || {
            state = state.wrapping_mul(1_103_515_245).wrapping_add(12_345);
            state >> 16
        };
        // Lengths about the 16-step blocks too.
        for n in [0, 1, 2, 3, 16, 17, 18, 19, 33, 34, 50, 400] {
            for _ in 0..200 {
                let mut level = (next() % 256) as i32;
                let line: Vec<u8> = (0..n)
                    .map(|_| {
                        level = match next() % 4 {
                            0 => level,
                            1 => level + (next() % 9) as i32 - 4,
                            2 => level + (next() % 121) as i32 - 60,
                            _ => (next() % 256) as i32,
                        }
                        .clamp(0, 255);
                        level as u8
                    })
                    .collect();
                let mut widths = Vec::new();
                edge_widths(&line, &mut widths);
                assert_eq!(widths, edge_widths_run_by_run(&line), "{line:?}");
            }
        }
    }

    fn tags() -> GrayImage {
        let row = |ids: [u32; 3]| side_by_side(&ids.map(|id| drawn_tag(id, 60.0, 0.3, 1.0)));
        let (top, bottom) = (row([1, 2, 3]), row([4, 5, 6]));
        let mut image = GrayImage::from_pixel(top.width(), top.height() * 2, image::Luma([140]));
        image::imageops::replace(&mut image, &top, 0, 0);
        image::imageops::replace(&mut image, &bottom, 0, i64::from(top.height()));
        image
    }

    #[test]
    fn a_sharp_photo_is_not_reduced_and_a_blurred_one_is_by_its_blur() {
        let sharp = tags();
        assert_eq!(factor(&sharp), 1);
        // σ 0.3 px: still about a pixel; σ 1 px (10–90 % ≈ 2.6 px): halved; σ 2.5: by 4.
        let blurred = |sigma| factor(&imageproc::filter::gaussian_blur_f32(&sharp, sigma));
        assert_eq!(blurred(0.3), 1);
        assert_eq!(blurred(1.0), 2);
        assert_eq!(blurred(2.5), MAX_FACTOR);
        // Blurred along the rows only: the columns still show sharp edges.
        let along_rows = imageproc::filter::horizontal_filter(&sharp, &[1.0 / 9.0; 9]);
        assert_eq!(factor(&along_rows), 1);
        // Blurred, but with a sharp tag in a corner: kept whole.
        let mut part_sharp = imageproc::filter::gaussian_blur_f32(&sharp, 2.5);
        image::imageops::replace(&mut part_sharp, &drawn_tag(9, 40.0, 0.2, 1.0), 0, 0);
        assert_eq!(factor(&part_sharp), 1);
    }

    #[test]
    fn a_reduced_copy_is_the_mean_of_each_square() {
        let image = GrayImage::from_fn(5, 3, |x, y| image::Luma([(10 * x + 100 * y) as u8]));
        let copy = reduced(&image, 2);
        // The last column and row, a partial square, are left out.
        assert_eq!(copy.dimensions(), (2, 1));
        assert_eq!(reduced(&GrayImage::new(3, 1), 2).dimensions(), (1, 0));
        // (0 + 10 + 100 + 110) / 4 = 55, (20 + 30 + 120 + 130) / 4 = 75.
        assert_eq!(copy.as_raw(), &vec![55, 75]);
        // Every factor against the mean written out, on levels up to white (no sum overflows).
        let noisy = GrayImage::from_fn(23, 17, |x, y| {
            image::Luma([((x * 7919 + y * 104_729) % 256) as u8])
        });
        for f in 1..=MAX_FACTOR {
            let copy = reduced(&noisy, f);
            assert_eq!(copy.dimensions(), (23 / f, 17 / f));
            for (x, y, p) in copy.enumerate_pixels() {
                let sum: u32 = (0..f * f)
                    .map(|k| u32::from(noisy.get_pixel(f * x + k % f, f * y + k / f)[0]))
                    .sum();
                assert_eq!(u32::from(p[0]), (sum + f * f / 2) / (f * f), "factor {f}");
            }
        }
        let white = GrayImage::from_pixel(8, 8, image::Luma([255]));
        assert!(reduced(&white, MAX_FACTOR).iter().all(|&v| v == 255));
        let found = Detection {
            family: "tag36h11".into(),
            id: 3,
            hamming: 0,
            decision_margin: 50.0,
            corners: [[1.0, 2.0], [3.0, 2.0], [3.0, 0.5], [1.0, 0.5]],
            center: [2.0, 1.25],
        };
        let back = enlarged(found, 3);
        assert_eq!(back.corners[1], [9.0, 6.0]);
        assert_eq!(back.center, [6.0, 3.75]);
    }
}
