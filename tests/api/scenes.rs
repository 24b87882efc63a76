//! The scene renderer: ground truth against an independent projection, tags in the image
//! where the truth says, and determinism.

use std::path::Path;

use chainsight::scenes::{BackgroundArg, RenderArgs, render_to_files};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion};
use serde_json::Value;

fn args(database: &Path, out: &Path) -> RenderArgs {
    RenderArgs {
        database: database.to_path_buf(),
        chain: Some("I-T'0-T'0-A0-t0-i0-g0".into()),
        random: false,
        joints: None,
        serials: None,
        camera: None,
        seed: 7,
        supersample: None,
        background: BackgroundArg::Plain,
        light_gradient: 0.0,
        noise: 0.0,
        defocus: 0.0,
        motion_blur: 0.0,
        jpeg_quality: 95,
        distractors: 0,
        out: out.to_path_buf(),
    }
}

async fn inventory(dir: &Path) -> (sqlx::SqlitePool, std::path::PathBuf) {
    let path = dir.join("chainsight.db");
    let database = chainsight::db::connect(&path).await.unwrap();
    chainsight::db::seed_once(&database.writer, true)
        .await
        .unwrap();
    (database.pool, path)
}

fn iso(pose: &Value) -> Isometry3<f64> {
    let v = |k: &str, i: usize| pose[k][i].as_f64().unwrap();
    Isometry3::from_parts(
        Translation3::new(v("xyz", 0), v("xyz", 1), v("xyz", 2)),
        UnitQuaternion::from_euler_angles(v("rpy", 0), v("rpy", 1), v("rpy", 2)),
    )
}

/// Pinhole + Brown–Conrady, written out here independently of the library's camera.
fn project(camera: &Value, p: &Point3<f64>) -> [f64; 2] {
    let c = |k: &str| camera[k].as_f64().unwrap();
    let d: Vec<f64> = camera["distortion"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    let (x, y) = (p.x / p.z, p.y / p.z);
    let r2 = x * x + y * y;
    let radial = 1.0 + d[0] * r2 + d[1] * r2 * r2 + d[4] * r2 * r2 * r2;
    let xd = x * radial + 2.0 * d[2] * x * y + d[3] * (r2 + 2.0 * x * x);
    let yd = y * radial + d[2] * (r2 + 2.0 * y * y) + 2.0 * d[3] * x * y;
    [c("fx") * xd + c("cx"), c("fy") * yd + c("cy")]
}

#[tokio::test]
async fn ground_truth_corners_are_the_projection_of_the_slot_corners() {
    let dir = tempfile::tempdir().unwrap();
    let (pool, db) = inventory(dir.path()).await;
    let catalog = chainsight::catalog::DefaultCatalog::load().unwrap();
    let out = dir.path().join("scene.jpg");
    let mut a = args(&db, &out);
    a.camera = Some(
        r#"{"width": 1600, "height": 1200, "distortion": [-0.18, 0.05, 0.001, -0.0008, -0.005]}"#
            .into(),
    );
    a.distractors = 3;
    let (_, json) = render_to_files(&pool, &a).await.unwrap();
    let truth: Value = serde_json::from_str(&std::fs::read_to_string(json).unwrap()).unwrap();
    for key in ["chain", "serials", "joints", "camera", "links", "tags"] {
        assert!(truth.get(key).is_some(), "ground truth has `{key}`");
    }
    assert_eq!(truth["chain"], "I-T'0-T'0-A0-t0-i0-g0");
    assert_eq!(truth["serials"].as_array().unwrap().len(), 7);
    assert_eq!(
        truth["joints"].as_object().unwrap().len(),
        5,
        "one angle per joint module"
    );
    let mut checked = 0;
    for tag in truth["tags"].as_array().unwrap() {
        if tag["distractor"].as_bool().unwrap() {
            continue;
        }
        let module = tag["module"].as_u64().unwrap();
        let slot_name = tag["slot"].as_str().unwrap();
        let link_truth = truth["links"]
            .as_array()
            .unwrap()
            .iter()
            .find(|l| {
                let code = l["type"].as_str().unwrap();
                let t = catalog
                    .module_types
                    .iter()
                    .find(|t| t.code == code)
                    .unwrap();
                l["module"] == module
                    && t.tag_slot(slot_name)
                        .is_some_and(|s| s.link == l["link"].as_str().unwrap())
            })
            .expect("the tag's link is in the truth");
        let code = link_truth["type"].as_str().unwrap();
        let slot = catalog
            .module_types
            .iter()
            .find(|t| t.code == code)
            .unwrap()
            .tag_slot(slot_name)
            .unwrap();
        let slot_pose = iso(&link_truth["pose"]) * slot.origin.isometry();
        let h = slot.size / 2.0;
        for (k, (x, y)) in [(-h, -h), (h, -h), (h, h), (-h, h)].into_iter().enumerate() {
            let p = slot_pose * Point3::new(x, y, 0.0);
            if p.z <= 0.0 {
                continue;
            }
            let expected = project(&truth["camera"], &p);
            let got = &tag["corners"][k];
            let err = ((got[0].as_f64().unwrap() - expected[0]).powi(2)
                + (got[1].as_f64().unwrap() - expected[1]).powi(2))
            .sqrt();
            assert!(err < 1e-6, "tag {} corner {k}: {err} px off", tag["id"]);
            checked += 1;
        }
    }
    assert!(checked >= 100, "{checked} corners checked");
    let distractors = truth["tags"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|t| t["distractor"] == true)
        .count();
    assert_eq!(distractors, 3);
}

/// The homography taking the square's corners (−1,−1), (1,−1), (1,1), (−1,1) to `c`.
fn homography(c: &[[f64; 2]]) -> [f64; 8] {
    let square = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];
    let mut a = nalgebra::SMatrix::<f64, 8, 8>::zeros();
    let mut b = nalgebra::SVector::<f64, 8>::zeros();
    for (k, ((u, v), [x, y])) in square.iter().zip(c).enumerate() {
        let r = 2 * k;
        a.set_row(
            r,
            &nalgebra::RowSVector::<f64, 8>::from_row_slice(&[
                *u,
                *v,
                1.0,
                0.0,
                0.0,
                0.0,
                -u * x,
                -v * x,
            ]),
        );
        a.set_row(
            r + 1,
            &nalgebra::RowSVector::<f64, 8>::from_row_slice(&[
                0.0,
                0.0,
                0.0,
                *u,
                *v,
                1.0,
                -u * y,
                -v * y,
            ]),
        );
        b[r] = *x;
        b[r + 1] = *y;
    }
    let h = a.lu().solve(&b).expect("four corners in general position");
    [h[0], h[1], h[2], h[3], h[4], h[5], h[6], h[7]]
}

fn gray(img: &image::RgbImage, x: f64, y: f64) -> f64 {
    let (px, py) = (x.floor() as u32, y.floor() as u32);
    let p = img.get_pixel(px.min(img.width() - 1), py.min(img.height() - 1));
    (f64::from(p[0]) + f64::from(p[1]) + f64::from(p[2])) / 3.0
}

#[tokio::test]
async fn rendered_tags_sit_where_the_ground_truth_says() {
    let dir = tempfile::tempdir().unwrap();
    let (pool, db) = inventory(dir.path()).await;
    for (seed, camera) in [
        (3, None),
        (11, Some(r#"{"distortion": [-0.2, 0.06, 0.0, 0.0, 0.0]}"#)),
    ] {
        let out = dir.path().join(format!("scene{seed}.png"));
        let mut a = args(&db, &out);
        a.seed = seed;
        a.camera = camera.map(String::from);
        let (image_path, json) = render_to_files(&pool, &a).await.unwrap();
        let img = image::open(image_path).unwrap().to_rgb8();
        let truth: Value = serde_json::from_str(&std::fs::read_to_string(json).unwrap()).unwrap();
        let mut checked = 0;
        for tag in truth["tags"].as_array().unwrap() {
            let c = crate::helpers::corners(tag);
            // Tags seen well enough for half a cell to span pixels: big, and not edge-on.
            let area = crate::helpers::quad_area(&c);
            let mean_edge = tag["pixels"].as_f64().unwrap();
            if !tag["visible"].as_bool().unwrap()
                || area.sqrt() < 24.0
                || area < 0.5 * mean_edge * mean_edge
            {
                continue;
            }
            // Square coordinates (−1…1 across the black square) → pixels.
            let h = homography(&c);
            let at = |u: f64, v: f64| {
                let w = h[6] * u + h[7] * v + 1.0;
                (
                    (h[0] * u + h[1] * v + h[2]) / w,
                    (h[3] * u + h[4] * v + h[5]) / w,
                )
            };
            // Half a cell inside the black border, and half a cell out in the white quiet border.
            let (inner, outer) = (1.0 - 0.125, 1.0 + 0.125);
            for k in 0..4 {
                for t in [-0.5, 0.0, 0.5] {
                    let (i, o) = match k {
                        0 => (at(t, -inner), at(t, -outer)),
                        1 => (at(inner, t), at(outer, t)),
                        2 => (at(t, inner), at(t, outer)),
                        _ => (at(-inner, t), at(-outer, t)),
                    };
                    let inside = gray(&img, i.0, i.1);
                    let outside = gray(&img, o.0, o.1);
                    assert!(
                        inside < 0.45 * outside && outside - inside > 40.0,
                        "seed {seed} tag {} edge {k}: black border {inside}, quiet border {outside}",
                        tag["id"]
                    );
                }
            }
            checked += 1;
        }
        assert!(checked >= 5, "seed {seed}: {checked} tags checked");
    }
}

#[tokio::test]
async fn the_same_seed_gives_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let (pool, db) = inventory(dir.path()).await;
    let mut outputs = Vec::new();
    for n in 0..2 {
        let out = dir.path().join(format!("run{n}.jpg"));
        let mut a = args(&db, &out);
        a.random = true;
        a.chain = None;
        a.seed = 42;
        a.background = BackgroundArg::Clutter;
        a.noise = 3.0;
        a.defocus = 0.8;
        a.motion_blur = 2.0;
        a.light_gradient = 0.3;
        a.distractors = 2;
        a.jpeg_quality = 80;
        let (image, json) = render_to_files(&pool, &a).await.unwrap();
        let json_text = std::fs::read_to_string(json)
            .unwrap()
            .replace(&format!("run{n}.jpg"), "run.jpg");
        outputs.push((std::fs::read(image).unwrap(), json_text));
    }
    assert!(outputs[0].0 == outputs[1].0, "identical JPEG bytes");
    assert_eq!(outputs[0].1, outputs[1].1);
    let mut a = args(&db, &dir.path().join("other.jpg"));
    a.seed = 43;
    a.random = true;
    a.chain = None;
    let (image, _) = render_to_files(&pool, &a).await.unwrap();
    assert!(
        std::fs::read(image).unwrap() != outputs[0].0,
        "another seed, another scene"
    );
}

#[tokio::test]
async fn random_robots_are_valid_and_varied() {
    let dir = tempfile::tempdir().unwrap();
    let (pool, db) = inventory(dir.path()).await;
    let mut chains = std::collections::BTreeSet::new();
    let mut inverted = false;
    for seed in 0..12 {
        let out = dir.path().join("r.jpg");
        let mut a = args(&db, &out);
        a.random = true;
        a.chain = None;
        a.seed = seed;
        a.camera = Some(r#"{"width": 320, "height": 240}"#.into());
        let (_, json) = render_to_files(&pool, &a).await.unwrap();
        let truth: Value = serde_json::from_str(&std::fs::read_to_string(json).unwrap()).unwrap();
        let chain = truth["chain"].as_str().unwrap().to_string();
        inverted |= chain.contains('\'');
        let parsed = chainsight::model::parse(&chain).unwrap();
        assert_eq!(
            parsed.assembly.modules.len(),
            truth["serials"].as_array().unwrap().len()
        );
        chains.insert(chain);
    }
    assert!(chains.len() >= 10, "{chains:?}");
    assert!(inverted, "some inverted installs: {chains:?}");
}
