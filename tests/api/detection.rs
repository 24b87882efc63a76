//! Detection on real photos, against the C library's expected output.

use chainsight::pipeline::detect::{AprilTagDetector, DetectorConfig, Region, TagDetector};
use image::GrayImage;
use std::path::{Path, PathBuf};

/// The real photos, in name order, each with its gray image as the service decodes it.
fn real_photos() -> Vec<(PathBuf, GrayImage)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/apriltag-photos");
    let mut paths: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "jpg"))
        .collect();
    paths.sort();
    let limits = chainsight::pipeline::intake::Limits {
        max_bytes: 1 << 26,
        max_pixels: 1 << 26,
    };
    paths
        .into_iter()
        .map(|path| {
            let bytes = std::fs::read(&path).unwrap();
            let gray = chainsight::pipeline::intake::intake(&bytes, limits)
                .unwrap()
                .gray;
            (path, gray)
        })
        .collect()
}

fn expected(path: &Path) -> Vec<(u32, [[f64; 2]; 4])> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|line| {
            let cleaned: String = line
                .chars()
                .map(|c| if "(),".contains(c) { ' ' } else { c })
                .collect();
            let v: Vec<f64> = cleaned
                .split_whitespace()
                .map(|t| t.parse().unwrap())
                .collect();
            (
                v[0] as u32,
                [[v[1], v[2]], [v[3], v[4]], [v[5], v[6]], [v[7], v[8]]],
            )
        })
        .collect()
}

#[test]
fn every_expected_tag_of_the_real_photos_is_found_within_a_fifth_of_a_pixel() {
    // The library's own test settings; it corrects up to two bits, as by default.
    let config = DetectorConfig {
        decimate: 1.0,
        refine_edges: false,
        max_hamming: 2,
        ..DetectorConfig::default()
    };
    let mut detector = AprilTagDetector::new(config).unwrap();
    let mut photos = 0;
    let mut tags = 0;
    for (path, gray) in real_photos() {
        let found = detector.detect(&gray);
        for (id, corners) in expected(&path.with_extension("txt")) {
            let best = found
                .iter()
                .filter(|d| d.id == id)
                .map(|d| {
                    (0..4)
                        .map(|k| {
                            ((d.corners[k][0] - corners[k][0]).powi(2)
                                + (d.corners[k][1] - corners[k][1]).powi(2))
                            .sqrt()
                        })
                        .fold(0.0, f64::max)
                })
                .fold(f64::MAX, f64::min);
            assert!(
                best < 0.2,
                "{}: tag {id} at {corners:?}: nearest detection {best} px off",
                path.display()
            );
            tags += 1;
        }
        photos += 1;
    }
    assert_eq!(photos, 3);
    assert_eq!(tags, 47);
}

/// The readings of the real photos that `library-readings.txt` holds, as the C library built
/// here gives them; the file is what this gave built on the source apriltag-sys 0.3.0 bundles,
/// before chainsight's changes in third_party/apriltag (commit 43bb653).
///
/// Each case: the photo's name (×3: enlarged three times, each pixel a 3 × 3 block, so that
/// the texture is read at the decimations of a larger photo), the decimation and the contrast
/// floor; then one line per tag, in `sort_detections` order: ID, bits corrected, and the four
/// corners.
fn library_readings() -> String {
    let mut out = String::new();
    for (path, gray) in real_photos() {
        let enlarged = GrayImage::from_fn(gray.width() * 3, gray.height() * 3, |x, y| {
            *gray.get_pixel(x / 3, y / 3)
        });
        let name = path.file_stem().unwrap().to_string_lossy()[..8].to_string();
        for (label, image, decimations) in [
            (format!("{name} ×1"), &gray, [1.0, 1.5, 2.0]),
            (format!("{name} ×3"), &enlarged, [1.0, 2.0, 3.0]),
        ] {
            for decimate in decimations {
                for contrast in [5, 20] {
                    let mut detector = AprilTagDetector::new(DetectorConfig {
                        decimate,
                        ..DetectorConfig::default()
                    })
                    .unwrap();
                    detector.set_min_contrast(contrast);
                    let found = detector.detect_region(image, Region::whole(image));
                    out += &format!("{label} decimate {decimate} contrast {contrast}\n");
                    for d in found {
                        out += &format!("{} {}", d.id, d.hamming);
                        for [x, y] in d.corners {
                            out += &format!(" {x:.9} {y:.9}");
                        }
                        out += "\n";
                    }
                }
            }
        }
    }
    out
}

#[test]
fn the_c_library_built_here_reads_the_photos_as_its_bundled_source_did() {
    // third_party/apriltag changes how the quad search finds its components and outlines,
    // not what it finds: every reading must give the same tags with the same corners as the
    // source apriltag-sys bundles (the file was written by `library_readings` built on it,
    // at commit 43bb653; see third_party/apriltag/CHAINSIGHT.md).
    let now = library_readings();
    let file = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/apriltag-photos/library-readings.txt");
    let then = std::fs::read_to_string(file).unwrap();
    let (now, then): (Vec<&str>, Vec<&str>) = (now.lines().collect(), then.lines().collect());
    let cases = then.iter().filter(|l| l.contains("decimate")).count();
    assert_eq!(
        (cases, then.len() - cases),
        (36, 532),
        "the file's readings"
    );
    assert_eq!(now.len(), then.len(), "as many readings and tags");
    let mut case = "";
    for (a, b) in now.iter().zip(&then) {
        if b.contains("decimate") {
            assert_eq!(a, b);
            case = b;
            continue;
        }
        let numbers =
            |l: &str| -> Vec<f64> { l.split_whitespace().map(|t| t.parse().unwrap()).collect() };
        let (a, b) = (numbers(a), numbers(b));
        assert_eq!(a[..2], b[..2], "{case}: the same ID and bits corrected");
        for (x, y) in a[2..].iter().zip(&b[2..]) {
            assert!(
                (x - y).abs() < 1e-6,
                "{case}: a corner at {x} where it was {y}"
            );
        }
    }
}
