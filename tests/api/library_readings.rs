// The readings the C library's bundled source (as apriltag-sys 0.3.0 ships it, before
// chainsight's changes in third_party/apriltag) gives on the real photos, and the code that
// takes them. Included by `detection.rs`.

/// Each case: the photo's name (×3: enlarged three times, each pixel a 3 × 3 block, so that
/// the texture is read at the decimations of a larger photo), the decimation and the contrast
/// floor; then one line per tag, in `sort_detections` order: ID, bits corrected, and the four
/// corners.
fn library_readings(dir: &std::path::Path) -> String {
    use chainsight::pipeline::detect::Region;
    let mut out = String::new();
    let mut names: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "jpg"))
        .collect();
    names.sort();
    let limits = chainsight::pipeline::intake::Limits {
        max_bytes: 1 << 26,
        max_pixels: 1 << 26,
    };
    for path in names {
        let bytes = std::fs::read(&path).unwrap();
        let gray = chainsight::pipeline::intake::intake(&bytes, limits)
            .unwrap()
            .gray;
        let enlarged = image::GrayImage::from_fn(gray.width() * 3, gray.height() * 3, |x, y| {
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
