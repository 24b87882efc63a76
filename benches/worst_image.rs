//! What the worst image the service admits costs to decode: time and peak memory of intake
//! (bytes → upright gray) for images at the default pixel limit, on one thread.
//! `cargo bench --bench worst_image`

use std::io::Cursor;
use std::time::Instant;

use chainsight::pipeline::detect::{AprilTagDetector, DetectorConfig, TagDetector};
use chainsight::pipeline::intake::{Limits, intake};

/// Peak resident memory since the last reset, bytes (Linux; `None` elsewhere).
fn peak_rss() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib * 1024)
}

/// Resets the peak to the current resident size (Linux ≥ 4.0).
fn reset_peak() {
    let _ = std::fs::write("/proc/self/clear_refs", "5");
}

fn current_rss() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmRSS:"))?;
    let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib * 1024)
}

fn encode(image: image::DynamicImage, format: image::ImageFormat) -> Vec<u8> {
    let mut bytes = Vec::new();
    image
        .write_to(&mut Cursor::new(&mut bytes), format)
        .unwrap();
    bytes
}

fn main() {
    // The service's defaults: 50 MP, 40 MiB.
    let limits = Limits {
        max_bytes: 40 << 20,
        max_pixels: 50_000_000,
    };
    let side = 7000;
    let cases: Vec<(&str, Vec<u8>)> = vec![
        (
            "16-bit RGBA PNG",
            encode(
                image::DynamicImage::ImageRgba16(image::ImageBuffer::from_fn(
                    side,
                    side,
                    |x, y| image::Rgba([(x * 9) as u16, (y * 9) as u16, 30_000, 65_535]),
                )),
                image::ImageFormat::Png,
            ),
        ),
        (
            "8-bit gray PNG",
            encode(
                image::DynamicImage::ImageLuma8(image::GrayImage::from_fn(side, side, |x, y| {
                    image::Luma([((x ^ y) & 0xFF) as u8])
                })),
                image::ImageFormat::Png,
            ),
        ),
        (
            "8-bit RGB JPEG",
            encode(
                image::DynamicImage::ImageRgb8(image::RgbImage::from_fn(side, side, |x, y| {
                    image::Rgb([(x % 256) as u8, (y % 256) as u8, ((x ^ y) & 0xFF) as u8])
                })),
                image::ImageFormat::Jpeg,
            ),
        ),
    ];
    println!(
        "image ({side} × {side} = {} MP) | bytes | decode | peak memory above the bytes",
        side * side / 1_000_000
    );
    for (name, bytes) in &cases {
        assert!(bytes.len() <= limits.max_bytes, "{name} is admitted");
        let mut times = Vec::new();
        let mut peaks = Vec::new();
        for _ in 0..3 {
            reset_peak();
            let before = current_rss().unwrap_or(0);
            let start = Instant::now();
            let decoded = intake(bytes, limits).expect("decodes");
            times.push(start.elapsed().as_secs_f64());
            peaks.push(peak_rss().unwrap_or(0).saturating_sub(before));
            drop(decoded);
        }
        times.sort_by(f64::total_cmp);
        peaks.sort();
        println!(
            "{name} | {:.1} MB | {:.2} s | {} MiB",
            bytes.len() as f64 / 1e6,
            times[1],
            peaks[1] >> 20
        );
    }
    // Detection on the decoded worst image (the gradient has no tags: quads are sought all
    // over it, which is what a detector does with any image).
    let gray = intake(&cases[1].1, limits).unwrap().gray;
    let mut detector = AprilTagDetector::new(DetectorConfig::default()).unwrap();
    reset_peak();
    let before = current_rss().unwrap_or(0);
    let start = Instant::now();
    let found = detector.detect(&gray).len();
    println!(
        "detect (decimate 1.5) on the 8-bit gray PNG's image | {found} tags | {:.2} s | {} MiB",
        start.elapsed().as_secs_f64(),
        peak_rss().unwrap_or(0).saturating_sub(before) >> 20
    );
    drop(gray);
    // The baseline, same run: the `image` crate's decode to full depth, then to gray.
    let (name, bytes) = &cases[0];
    reset_peak();
    let before = current_rss().unwrap_or(0);
    let start = Instant::now();
    let gray = image::load_from_memory(bytes).unwrap().into_luma8();
    println!(
        "{name}, baseline `image::load_from_memory` + `into_luma8` | | {:.2} s | {} MiB",
        start.elapsed().as_secs_f64(),
        peak_rss().unwrap_or(0).saturating_sub(before) >> 20
    );
    drop(gray);
}
