//! `POST /v1/detections` on rendered scenes: poses against the ground truth, EXIF
//! orientations, bad and edge inputs.

use std::io::Cursor;
use std::path::Path;

use reqwest::Method;
use serde_json::Value;

use crate::helpers::{Reply, TestApp, intrinsics, iso, render, render_args, spawn_app};

/// Renders a clean scene into the app's own inventory; gives the PNG bytes and the truth.
async fn scene(
    app: &TestApp,
    dir: &Path,
    chain: &str,
    seed: u64,
    camera: &str,
) -> (Vec<u8>, Value) {
    let args = render_args(dir, Some(chain), seed, camera);
    render(app, &args).await
}

async fn detect(app: &TestApp, query: &str, content_type: &str, body: Vec<u8>) -> Reply {
    app.send_raw(
        Method::POST,
        &format!("/v1/detections?{query}"),
        content_type,
        body,
    )
    .await
}

#[tokio::test]
async fn link_poses_on_clean_renders_at_one_metre_are_within_2_mm_and_half_a_degree() {
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    let mut links_checked = 0;
    for (seed, chain) in [
        (1, "I-T'0-T'0-A0-t0-i0-g0"),
        (2, "G'-I0-T'0-L0-T'0-T0-I'0-G0"),
        (3, "I-T0-T0-A-i0-t180-g90"),
    ] {
        // A phone-like view: 8 MP, 60° across, the robot 1 m away.
        let camera = r#"{"width": 3200, "height": 2400, "distance": 1.0, "hfov": 1.05}"#;
        let (png, truth) = scene(&app, dir.path(), chain, seed, camera).await;
        let reply = detect(
            &app,
            &format!("{}&decimate=1", intrinsics(&truth)),
            "image/png",
            png,
        )
        .await;
        assert_eq!(reply.status, 200, "{}", reply.body);
        assert!(reply.body["poses_unavailable"].is_null());
        let links = reply.body["links"].as_array().unwrap();
        assert!(links.len() >= 4, "seed {seed}: {} links", links.len());
        for link in links {
            let expected = truth["links"]
                .as_array()
                .unwrap()
                .iter()
                .find(|l| l["serial"] == link["serial"] && l["link"] == link["link"])
                .expect("a link of the scene");
            let (a, b) = (iso(&link["pose"]), iso(&expected["pose"]));
            let dt = (a.translation.vector - b.translation.vector).norm();
            let dr = a.rotation.angle_to(&b.rotation).to_degrees();
            assert!(
                dt < 0.002 && dr < 0.5,
                "seed {seed} {} {}: {:.2} mm, {dr:.3}° off ({} tags, rms {})",
                link["serial"],
                link["link"],
                dt * 1000.0,
                link["tags"].as_array().unwrap().len(),
                link["rms_px"]
            );
            links_checked += 1;
        }
        // Nearly every visible tag big enough to decode was found (a visible black square can
        // still have its quiet border hidden); the distractors are rejected.
        let found: Vec<u64> = reply.body["tags"]
            .as_array()
            .unwrap()
            .iter()
            .map(|t| t["id"].as_u64().unwrap())
            .collect();
        let (mut expected_tags, mut found_tags) = (0, 0);
        for tag in truth["tags"].as_array().unwrap() {
            let id = tag["id"].as_u64().unwrap();
            if tag["distractor"] == true {
                if tag["visible"] == true && tag["pixels"].as_f64().unwrap() > 25.0 {
                    let rejected = reply.body["rejected"].as_array().unwrap();
                    let r = rejected
                        .iter()
                        .find(|r| r["id"] == id)
                        .expect("the distractor is rejected");
                    assert_eq!(r["reason"], "not in the inventory");
                }
            } else if tag["visible"] == true && tag["pixels"].as_f64().unwrap() > 40.0 {
                expected_tags += 1;
                found_tags += usize::from(found.contains(&id));
            }
        }
        assert!(
            found_tags * 10 >= expected_tags * 8,
            "seed {seed}: {found_tags} of {expected_tags} visible tags found"
        );
    }
    assert!(links_checked >= 15, "{links_checked} links checked");
}

/// A JPEG with an EXIF APP1 segment that says `orientation` and, if given, the focal length
/// in 35 mm terms (in the Exif sub-IFD, where cameras put it).
fn with_exif(jpeg: &[u8], orientation: u16, focal_35mm: Option<u16>) -> Vec<u8> {
    let entry = |tiff: &mut Vec<u8>, tag: u16, kind: u16, value: u32| {
        tiff.extend_from_slice(&tag.to_le_bytes());
        tiff.extend_from_slice(&kind.to_le_bytes());
        tiff.extend_from_slice(&1u32.to_le_bytes());
        tiff.extend_from_slice(&value.to_le_bytes());
    };
    let mut tiff = b"II*\0".to_vec();
    tiff.extend_from_slice(&8u32.to_le_bytes());
    let entries: u16 = if focal_35mm.is_some() { 2 } else { 1 };
    tiff.extend_from_slice(&entries.to_le_bytes());
    entry(&mut tiff, 0x0112, 3, u32::from(orientation));
    if focal_35mm.is_some() {
        // The Exif IFD follows IFD0: header 8 + count 2 + 2 entries of 12 + next 4.
        entry(&mut tiff, 0x8769, 4, 38);
    }
    tiff.extend_from_slice(&0u32.to_le_bytes());
    if let Some(f) = focal_35mm {
        tiff.extend_from_slice(&1u16.to_le_bytes());
        entry(&mut tiff, 0xA405, 3, u32::from(f));
        tiff.extend_from_slice(&0u32.to_le_bytes());
    }
    let mut app1 = b"Exif\0\0".to_vec();
    app1.extend_from_slice(&tiff);
    let mut out = jpeg[..2].to_vec();
    out.extend_from_slice(&[0xFF, 0xE1]);
    out.extend_from_slice(&((app1.len() + 2) as u16).to_be_bytes());
    out.extend_from_slice(&app1);
    out.extend_from_slice(&jpeg[2..]);
    out
}

#[tokio::test]
async fn every_exif_orientation_gives_the_same_tags_and_poses() {
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    let (png, truth) = scene(
        &app,
        dir.path(),
        "I-T'0-T0-A0-i0-t0-g0",
        5,
        r#"{"width": 1280, "height": 960}"#,
    )
    .await;
    let upright = image::load_from_memory(&png).unwrap().to_rgb8();
    let (w, h) = (f64::from(upright.width()), f64::from(upright.height()));
    let c = &truth["camera"];
    let (fx, fy, cx, cy) = (
        c["fx"].as_f64().unwrap(),
        c["fy"].as_f64().unwrap(),
        c["cx"].as_f64().unwrap(),
        c["cy"].as_f64().unwrap(),
    );
    let mut answers = Vec::new();
    for orientation in 1..=8u16 {
        // The stored image is the upright one undone; so are its intrinsics.
        use image::imageops::{flip_horizontal, flip_vertical, rotate90, rotate180, rotate270};
        let (stored, query) = match orientation {
            1 => (upright.clone(), format!("fx={fx}&fy={fy}&cx={cx}&cy={cy}")),
            2 => (
                flip_horizontal(&upright),
                format!("fx={fx}&fy={fy}&cx={}&cy={cy}", w - cx),
            ),
            3 => (
                rotate180(&upright),
                format!("fx={fx}&fy={fy}&cx={}&cy={}", w - cx, h - cy),
            ),
            4 => (
                flip_vertical(&upright),
                format!("fx={fx}&fy={fy}&cx={cx}&cy={}", h - cy),
            ),
            5 => (
                rotate270(&flip_horizontal(&upright)),
                format!("fx={fy}&fy={fx}&cx={cy}&cy={cx}"),
            ),
            6 => (
                rotate270(&upright),
                format!("fx={fy}&fy={fx}&cx={cy}&cy={}", w - cx),
            ),
            7 => (
                rotate90(&flip_horizontal(&upright)),
                format!("fx={fy}&fy={fx}&cx={}&cy={}", h - cy, w - cx),
            ),
            _ => (
                rotate90(&upright),
                format!("fx={fy}&fy={fx}&cx={}&cy={cx}", h - cy),
            ),
        };
        let mut jpeg = Vec::new();
        image::codecs::jpeg::JpegEncoder::new_with_quality(Cursor::new(&mut jpeg), 98)
            .encode_image(&stored)
            .unwrap();
        let reply = detect(
            &app,
            &format!("{query}&decimate=1"),
            "image/jpeg",
            with_exif(&jpeg, orientation, None),
        )
        .await;
        assert_eq!(reply.status, 200, "{}", reply.body);
        assert_eq!(reply.body["image"]["orientation"], orientation);
        assert_eq!(reply.body["image"]["width"], upright.width());
        answers.push(reply.body);
    }
    let ids = |a: &Value| -> Vec<u64> {
        let mut v: Vec<u64> = a["tags"]
            .as_array()
            .unwrap()
            .iter()
            .map(|t| t["id"].as_u64().unwrap())
            .collect();
        v.sort();
        v
    };
    let reference = &answers[0];
    assert!(ids(reference).len() >= 5);
    for (n, answer) in answers.iter().enumerate() {
        assert_eq!(ids(answer), ids(reference), "orientation {}", n + 1);
        for tag in answer["tags"].as_array().unwrap() {
            let same = reference["tags"]
                .as_array()
                .unwrap()
                .iter()
                .find(|t| t["id"] == tag["id"])
                .unwrap();
            for k in 0..4 {
                for d in 0..2 {
                    let delta = (tag["corners"][k][d].as_f64().unwrap()
                        - same["corners"][k][d].as_f64().unwrap())
                    .abs();
                    assert!(
                        delta < 0.5,
                        "orientation {}: tag {} corner {k} moved {delta} px",
                        n + 1,
                        tag["id"]
                    );
                }
            }
        }
        for link in answer["links"].as_array().unwrap() {
            let same = reference["links"]
                .as_array()
                .unwrap()
                .iter()
                .find(|l| l["serial"] == link["serial"] && l["link"] == link["link"])
                .unwrap();
            let (a, b) = (iso(&link["pose"]), iso(&same["pose"]));
            assert!(
                (a.translation.vector - b.translation.vector).norm() < 0.003,
                "orientation {}",
                n + 1
            );
            assert!(
                a.rotation.angle_to(&b.rotation) < 0.02,
                "orientation {}",
                n + 1
            );
        }
    }
}

#[tokio::test]
async fn bad_images_get_specific_errors_and_the_service_stays_healthy() {
    let app = crate::helpers::spawn_app_with(|s| s.max_image_bytes = 200_000).await;
    let dir = tempfile::tempdir().unwrap();
    let (png, _) = scene(
        &app,
        dir.path(),
        "I-T0",
        9,
        r#"{"width": 320, "height": 240}"#,
    )
    .await;
    let mut jpeg = Vec::new();
    image::load_from_memory(&png)
        .unwrap()
        .to_rgb8()
        .write_to(&mut Cursor::new(&mut jpeg), image::ImageFormat::Jpeg)
        .unwrap();

    let mut huge_png = vec![0x89, b'P', b'N', b'G', 0x0D, 0x0A, 0x1A, 0x0A, 0, 0, 0, 13];
    huge_png.extend_from_slice(b"IHDR");
    huge_png.extend_from_slice(&100_000u32.to_be_bytes());
    huge_png.extend_from_slice(&100_000u32.to_be_bytes());
    huge_png.extend_from_slice(&[8, 0, 0, 0, 0, 0, 0, 0, 0]);
    let cases: Vec<(&str, &str, Vec<u8>, u16, &str)> = vec![
        (
            "zero bytes",
            "image/jpeg",
            Vec::new(),
            422,
            "/problems/unprocessable-image",
        ),
        (
            "a text file",
            "image/jpeg",
            b"this is not an image at all".to_vec(),
            415,
            "/problems/unsupported-media-type",
        ),
        (
            "a truncated JPEG",
            "image/jpeg",
            jpeg[..jpeg.len() / 3].to_vec(),
            422,
            "/problems/unprocessable-image",
        ),
        (
            "100000 x 100000 pixels",
            "image/png",
            huge_png.clone(),
            422,
            "/problems/unprocessable-image",
        ),
        (
            "over the byte limit",
            "image/jpeg",
            vec![0xFF; 300_000],
            413,
            "/problems/payload-too-large",
        ),
        (
            "a JSON body",
            "application/json",
            b"{}".to_vec(),
            415,
            "/problems/unsupported-media-type",
        ),
    ];
    for (what, content_type, body, status, problem) in cases {
        let reply = detect(&app, "", content_type, body).await;
        assert_eq!(reply.status, status, "{what}: {}", reply.body);
        assert_eq!(reply.problem_type(), problem, "{what}");
        assert_eq!(
            app.get("/healthz").await.status,
            200,
            "healthy after {what}"
        );
    }
    let reply = detect(&app, "", "image/png", huge_png).await;
    assert!(
        reply.body["detail"]
            .as_str()
            .unwrap()
            .contains("10000000000 pixels"),
        "{}",
        reply.body
    );
    let reply = detect(&app, "decimate=0", "image/jpeg", jpeg.clone()).await;
    assert_eq!(reply.status, 400);
    let reply = detect(&app, "fx=-3", "image/jpeg", jpeg).await;
    assert_eq!(reply.status, 400);
}

#[tokio::test]
async fn a_one_pixel_image_and_a_photo_without_camera_information_still_answer() {
    let app = spawn_app().await;
    let mut one = Vec::new();
    image::RgbImage::new(1, 1)
        .write_to(&mut Cursor::new(&mut one), image::ImageFormat::Png)
        .unwrap();
    let reply = detect(&app, "", "image/png", one).await;
    assert_eq!(reply.status, 200, "{}", reply.body);
    assert_eq!(reply.body["tags"].as_array().unwrap().len(), 0);

    let dir = tempfile::tempdir().unwrap();
    let (png, _) = scene(
        &app,
        dir.path(),
        "I-T'0-T'0-A0-t0-i0-g0",
        1,
        r#"{"width": 1280, "height": 960}"#,
    )
    .await;
    // Multipart, no intrinsics: tags, no poses, and the reason.
    let form = reqwest::multipart::Form::new()
        .part(
            "image",
            reqwest::multipart::Part::bytes(png)
                .mime_str("image/png")
                .unwrap(),
        )
        .text("options", r#"{"decimate": 1.5}"#);
    let response = reqwest::Client::new()
        .post(format!("{}/v1/detections", app.base))
        .multipart(form)
        .send()
        .await
        .unwrap();
    assert_eq!(response.status(), 200);
    let body: Value = response.json().await.unwrap();
    assert!(body["tags"].as_array().unwrap().len() >= 5);
    assert!(body["tags"][0]["serial"].is_string());
    assert!(body["links"].as_array().unwrap().is_empty());
    assert!(
        body["poses_unavailable"]
            .as_str()
            .unwrap()
            .contains("no camera information")
    );
    for stage in ["decode", "detect", "lookup"] {
        assert!(body["timings_ms"][stage].is_number(), "{stage} timed");
    }
}

#[tokio::test]
async fn a_multipart_photo_request_is_refused_with_options_in_two_places_or_photos_detections_cannot_take()
 {
    let app = spawn_app().await;
    let png = std::fs::read(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/fig8a-manipulator.jpg"),
    )
    .unwrap();
    let image = || {
        reqwest::multipart::Part::bytes(png.clone())
            .mime_str("image/jpeg")
            .unwrap()
    };
    let form = |case: usize| {
        let form = reqwest::multipart::Form::new().part("image", image());
        match case {
            0 => form,
            1 => form.part("image", image()),
            _ => form
                .text("options", "{}")
                .text("options", r#"{"fx": 1000}"#),
        }
    };
    let cases = [
        ("?fx=1000", "not the query"),
        ("", "takes one photo"),
        ("", "several `options` parts"),
    ];
    for (case, (query, says)) in cases.into_iter().enumerate() {
        for path in ["/v1/detections", "/v1/identify"] {
            // Several photos are several views of one robot for identify (tested there).
            if case == 1 && path == "/v1/identify" {
                continue;
            }
            let response = reqwest::Client::new()
                .post(format!("{}{path}{query}", app.base))
                .multipart(form(case))
                .send()
                .await
                .unwrap();
            assert_eq!(response.status(), 400, "{path}{query}: {says}");
            let body: Value = response.json().await.unwrap();
            assert!(body["detail"].as_str().unwrap().contains(says), "{body}");
        }
    }
    // Nothing was stored for any of them.
    let stored = app.get("/v1/identifications").await;
    assert!(stored.body["items"].as_array().unwrap().is_empty());
}

#[tokio::test]
async fn a_stored_camera_profile_gives_the_poses_and_is_versioned() {
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    let (png, truth) = scene(
        &app,
        dir.path(),
        "I-T'0-T'0-A0-t0-i0-g0",
        1,
        r#"{"width": 1280, "height": 960}"#,
    )
    .await;
    let c = &truth["camera"];
    // Calibrated at twice the size: the profile scales to this image.
    let profile = serde_json::json!({
        "name": "bench-cam", "width": 2560, "height": 1920,
        "fx": c["fx"].as_f64().unwrap() * 2.0, "fy": c["fy"].as_f64().unwrap() * 2.0,
        "cx": c["cx"].as_f64().unwrap() * 2.0, "cy": c["cy"].as_f64().unwrap() * 2.0,
        "distortion": [0.0, 0.0, 0.0, 0.0, 0.0]
    });
    let created = app.post("/v1/cameras", profile.clone()).await;
    assert_eq!(created.status, 201, "{}", created.body);
    assert_eq!(app.post("/v1/cameras", profile.clone()).await.status, 409);
    let mut bad = profile.clone();
    bad["fx"] = serde_json::json!(-1.0);
    bad["name"] = serde_json::json!("other");
    let reply = app.post("/v1/cameras", bad).await;
    assert_eq!(reply.pointers(), ["/fx"]);

    let with_profile = detect(
        &app,
        "camera=bench-cam&decimate=1",
        "image/png",
        png.clone(),
    )
    .await;
    assert_eq!(with_profile.status, 200, "{}", with_profile.body);
    assert_eq!(with_profile.body["camera"]["source"], "profile");
    let direct = detect(
        &app,
        &format!("{}&decimate=1", intrinsics(&truth)),
        "image/png",
        png.clone(),
    )
    .await;
    assert_eq!(
        with_profile.body["links"], direct.body["links"],
        "the same poses as the intrinsics themselves"
    );

    let unknown = detect(&app, "camera=nope", "image/png", png.clone()).await;
    assert_eq!(unknown.status, 400);
    let mut narrow = profile.clone();
    narrow["width"] = serde_json::json!(1000);
    narrow["cx"] = serde_json::json!(500.0);
    let stale = app
        .send(
            Method::PUT,
            "/v1/cameras/bench-cam",
            Some(narrow.clone()),
            &[("if-match", "\"7\"")],
        )
        .await;
    assert_eq!(stale.status, 412);
    let replaced = app
        .send(
            Method::PUT,
            "/v1/cameras/bench-cam",
            Some(narrow),
            &[("if-match", "\"1\"")],
        )
        .await;
    assert_eq!(replaced.status, 200);
    let shape = detect(&app, "camera=bench-cam", "image/png", png).await;
    assert_eq!(shape.status, 422, "{}", shape.body);
    assert_eq!(
        app.get("/v1/cameras").await.body["items"]
            .as_array()
            .unwrap()
            .len(),
        1
    );
    assert_eq!(
        app.send(Method::DELETE, "/v1/cameras/bench-cam", None, &[])
            .await
            .status,
        204
    );
    assert_eq!(app.get("/v1/cameras/bench-cam").await.status, 404);
}

/// How square a tag looks: 1 seen face-on, toward 0 edge-on.
fn compactness(tag: &Value) -> f64 {
    let edge = tag["pixels"].as_f64().unwrap();
    crate::helpers::quad_area(&crate::helpers::corners(tag)) / (edge * edge)
}

#[tokio::test]
async fn a_nearly_face_on_tag_does_not_flip_its_link_when_another_tag_shares_it() {
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    // Find a view of a single link module with one tag nearly face-on and a second tag of the
    // same link in sight.
    let mut chosen = None;
    'search: for az in 0..24 {
        for el in [-0.5, -0.3, -0.1, 0.1, 0.3, 0.5] {
            let camera = format!(
                r#"{{"width": 640, "height": 480, "azimuth": {}, "elevation": {el}, "distance": 0.8}}"#,
                f64::from(az) * 0.2618
            );
            let (_, truth) = scene(&app, dir.path(), "L", 0, &camera).await;
            let visible: Vec<&Value> = truth["tags"]
                .as_array()
                .unwrap()
                .iter()
                .filter(|t| t["visible"] == true)
                .collect();
            let face_on = visible.iter().any(|t| compactness(t) > 0.97);
            let other = visible
                .iter()
                .any(|t| compactness(t) > 0.25 && compactness(t) < 0.9);
            if face_on && other {
                chosen = Some(camera.replace(
                    r#""width": 640, "height": 480"#,
                    r#""width": 1600, "height": 1200"#,
                ));
                break 'search;
            }
        }
    }
    let camera = chosen.expect("some view shows a face-on tag beside an oblique one");
    let (png, truth) = scene(&app, dir.path(), "L", 0, &camera).await;
    let reply = detect(
        &app,
        &format!("{}&decimate=1", intrinsics(&truth)),
        "image/png",
        png,
    )
    .await;
    let link = &reply.body["links"][0];
    assert!(
        link["tags"].as_array().unwrap().len() >= 2,
        "{}",
        reply.body
    );
    let (a, b) = (iso(&link["pose"]), iso(&truth["links"][0]["pose"]));
    let angle = a.rotation.angle_to(&b.rotation).to_degrees();
    assert!(angle < 0.5, "the link is {angle}° off");
    assert_eq!(link["ambiguous"], false);
}

#[tokio::test]
async fn without_intrinsics_the_exif_focal_length_gives_an_estimated_camera() {
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    let (png, truth) = scene(
        &app,
        dir.path(),
        "I-T'0-T'0-A0-t0-i0-g0",
        1,
        r#"{"width": 1280, "height": 960}"#,
    )
    .await;
    let fx = truth["camera"]["fx"].as_f64().unwrap();
    let focal_35mm = (fx * 43.27 / 1280f64.hypot(960.0)).round() as u16;
    let mut jpeg = Vec::new();
    image::load_from_memory(&png)
        .unwrap()
        .to_rgb8()
        .write_to(&mut Cursor::new(&mut jpeg), image::ImageFormat::Jpeg)
        .unwrap();
    let reply = detect(
        &app,
        "decimate=1",
        "image/jpeg",
        with_exif(&jpeg, 1, Some(focal_35mm)),
    )
    .await;
    assert_eq!(reply.status, 200, "{}", reply.body);
    assert_eq!(reply.body["camera"]["source"], "exif");
    assert_eq!(reply.body["camera"]["estimate"], true);
    let estimated = reply.body["camera"]["fx"].as_f64().unwrap();
    assert!(
        (estimated / fx - 1.0).abs() < 0.02,
        "fx {estimated} estimated for {fx}"
    );
    assert!(
        !reply.body["links"].as_array().unwrap().is_empty(),
        "poses from the estimate"
    );
}

/// Every tag of an answer, found or rejected: (ID, corners), in one order.
fn all_tags(body: &Value) -> Vec<Tag> {
    let mut tags: Vec<Tag> = ["tags", "rejected"]
        .iter()
        .flat_map(|k| body[*k].as_array().unwrap().iter())
        .map(|t| (t["id"].as_u64().unwrap(), crate::helpers::corners(t)))
        .collect();
    tags.sort_by(|a, b| {
        (a.0, a.1[0][1], a.1[0][0])
            .partial_cmp(&(b.0, b.1[0][1], b.1[0][0]))
            .unwrap()
    });
    tags
}

/// A tag of [`all_tags`]: its ID and corners.
type Tag = (u64, Vec<[f64; 2]>);

/// The same tag in two answers: one ID, first corners within 5 px.
fn same_tag(x: &Tag, y: &Tag) -> bool {
    x.0 == y.0 && (x.1[0][0] - y.1[0][0]).hypot(x.1[0][1] - y.1[0][1]) < 5.0
}

/// A tag's shorter and longer sides, pixels.
fn shorter_and_longer(tag: &Tag) -> (f64, f64) {
    let c = &tag.1;
    (0..4)
        .map(|k| (c[k][0] - c[(k + 1) % 4][0]).hypot(c[k][1] - c[(k + 1) % 4][1]))
        .fold((f64::MAX, 0.0f64), |(lo, hi), s| (lo.min(s), hi.max(s)))
}

/// The largest distance between two readings' corners of one tag, pixels.
fn corner_distance(x: &Tag, y: &Tag) -> f64 {
    (0..4)
        .map(|k| (x.1[k][0] - y.1[k][0]).hypot(x.1[k][1] - y.1[k][1]))
        .fold(0.0, f64::max)
}

/// The real photos (tags of 10–44 px a side on textured ground; none of their tags is the
/// inventory's): the automatic decimation's tags are those of a full-resolution pass at the
/// same corners, and a tag it misses is smaller than every tag it found (the rule looks for
/// tags as small as the smallest found when none is the inventory's) or seen more steeply than
/// it provides for (60° from facing the camera: shorter side under half the longer).
#[tokio::test]
async fn automatic_decimation_reads_the_real_photos_tags_at_full_resolution_corners() {
    let app = spawn_app().await;
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/apriltag-photos");
    let mut photos = 0;
    for name in [
        "33369213973_9d9bb4cc96_c.jpg",
        "34085369442_304b6bafd9_c.jpg",
        "34139872896_defdb2f8d9_c.jpg",
    ] {
        let jpeg = std::fs::read(dir.join(name)).unwrap();
        let auto = detect(&app, "", "image/jpeg", jpeg.clone()).await;
        let full = detect(&app, "decimate=1", "image/jpeg", jpeg).await;
        assert_eq!(auto.status, 200, "{}", auto.body);
        assert_eq!(full.status, 200, "{}", full.body);
        let passes = auto.body["detection_passes"].as_array().unwrap();
        assert!(passes.len() >= 2, "{name}: {passes:?}");
        let (a, f) = (all_tags(&auto.body), all_tags(&full.body));
        // The photos show 10 to 24 tags at full resolution.
        assert!(f.len() >= 10, "{name}: {} tags at full resolution", f.len());
        for x in &a {
            let y = f
                .iter()
                .find(|y| same_tag(x, y))
                .unwrap_or_else(|| panic!("{name}: a tag the full pass did not find: {x:?}"));
            let d = corner_distance(x, y);
            assert!(
                d < 0.1,
                "{name}: a corner is {d:.3} px from full resolution's"
            );
        }
        let smallest_found = a
            .iter()
            .map(|x| shorter_and_longer(x).1)
            .fold(f64::MAX, f64::min);
        for y in f.iter().filter(|y| !a.iter().any(|x| same_tag(x, y))) {
            let (short, long) = shorter_and_longer(y);
            assert!(
                long < smallest_found || short < 0.5 * long,
                "{name}: a tag of {short:.1} × {long:.1} px was missed, the smallest found is \
                 {smallest_found:.1} px"
            );
        }
        // And no fewer than today: all of them on two photos, 8 of 10 on 34139872 (its two
        // smallest).
        assert!(
            a.len() * 5 >= f.len() * 4,
            "{name}: {} of {}",
            a.len(),
            f.len()
        );
        photos += 1;
    }
    assert_eq!(photos, 3);
}

#[tokio::test]
async fn automatic_decimation_reads_the_tags_of_a_full_resolution_pass() {
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    // Near with large tags (the coarse pass is enough; each tag is read again in a window) and
    // a 1 MP view with small ones (a finer pass over the robot's part of the image).
    for (seed, camera, finer_region) in [
        (
            4,
            r#"{"width": 2400, "height": 1800, "distance": 0.7}"#,
            false,
        ),
        (5, r#"{"width": 1152, "height": 864}"#, true),
    ] {
        let (png, truth) = scene(&app, dir.path(), "I-T'0-T'0-A0-t0-i0-g0", seed, camera).await;
        let auto = detect(&app, &intrinsics(&truth), "image/png", png.clone()).await;
        let full = detect(
            &app,
            &format!("{}&decimate=1", intrinsics(&truth)),
            "image/png",
            png,
        )
        .await;
        assert_eq!(auto.status, 200, "{}", auto.body);
        assert_eq!(full.status, 200, "{}", full.body);
        let passes = auto.body["detection_passes"].as_array().unwrap();
        let (width, height) = (
            truth["camera"]["width"].as_u64().unwrap(),
            truth["camera"]["height"].as_u64().unwrap(),
        );
        assert_eq!(passes[0]["decimate"], 2.0, "{passes:?}");
        assert_eq!(
            passes[0]["regions"][0],
            serde_json::json!([0, 0, width, height])
        );
        let last = passes.last().unwrap();
        assert_eq!(last["decimate"], 1.0, "{passes:?}");
        if finer_region {
            let region = &last["regions"][0];
            let area = (region[2].as_u64().unwrap() - region[0].as_u64().unwrap())
                * (region[3].as_u64().unwrap() - region[1].as_u64().unwrap());
            assert!(
                area < width * height,
                "seed {seed}: the finer pass read the whole image: {passes:?}"
            );
        } else {
            assert_eq!(passes.len(), 2, "{passes:?}");
            assert!(
                last["regions"].as_array().unwrap().len() >= 4,
                "a window per tag: {passes:?}"
            );
        }
        let (a, f) = (all_tags(&auto.body), all_tags(&full.body));
        assert_eq!(
            full.body["detection_passes"],
            serde_json::json!([{"decimate": 1.0, "contrast": 5, "regions": [[0, 0, width, height]], "tags": f.len()}])
        );
        assert!(a.len() >= 5, "seed {seed}: {} tags", a.len());
        // The rule provides for tags up to 60° from facing the camera: a tag the full pass
        // found and this one did not must be seen more steeply (shorter side under half the
        // longer).
        let mut compared = 0;
        for y in &f {
            let Some(x) = a.iter().find(|x| same_tag(x, y)) else {
                let (short, long) = shorter_and_longer(y);
                assert!(
                    short < 0.5 * long,
                    "seed {seed}: tag {} ({short:.0} × {long:.0} px) was missed",
                    y.0
                );
                continue;
            };
            compared += 1;
            let d = corner_distance(x, y);
            assert!(
                d < 0.1,
                "seed {seed}: tag {} has a corner {d:.3} px from full resolution's",
                x.0
            );
        }
        assert!(
            compared + 1 >= f.len(),
            "seed {seed}: {compared} of {} tags",
            f.len()
        );
        assert!(
            a.iter().all(|x| f.iter().any(|y| same_tag(x, y))),
            "seed {seed}: a tag the full pass did not find"
        );
    }
}
