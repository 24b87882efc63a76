//! Identification records over HTTP: the synchronous answer's record, the asynchronous mode,
//! idempotency, listing, restarts, the overlay image and failed identifications.

use std::time::{Duration, Instant};

use reqwest::Method;
use serde_json::Value;

use crate::helpers::{
    Reply, TestApp, intrinsics, intrinsics_and_base, render, render_args, spawn_app, spawn_app_with,
};

const CHAIN: &str = "I-T'0-T'0-A0-t0-i0-g0";
const CAMERA: &str = r#"{"width": 1600, "height": 1200, "hfov": 0.9}"#;

async fn scene(app: &TestApp, dir: &std::path::Path, seed: u64) -> (Vec<u8>, Value) {
    render(app, &render_args(dir, Some(CHAIN), seed, CAMERA)).await
}

async fn identify(app: &TestApp, query: &str, png: &[u8], headers: &[(&str, &str)]) -> Reply {
    app.send_raw_with(
        Method::POST,
        &format!("/v1/identify?{query}"),
        "image/png",
        png.to_vec(),
        headers,
    )
    .await
}

/// Polls a record until it has finished.
async fn wait_done(app: &TestApp, location: &str) -> Value {
    let start = Instant::now();
    loop {
        let reply = app.get(location).await;
        assert_eq!(reply.status, 200, "{}", reply.body);
        let state = reply.body["state"].as_str().unwrap().to_string();
        assert!(
            ["queued", "running", "done", "failed"].contains(&state.as_str()),
            "{state}"
        );
        if state == "done" || state == "failed" {
            return reply.body;
        }
        assert!(
            start.elapsed() < Duration::from_secs(120),
            "still {state} after two minutes"
        );
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
}

/// An answer without what differs between two runs of the same photo: the ID and timings.
fn comparable(answer: &Value) -> Value {
    let mut answer = answer.clone();
    let map = answer.as_object_mut().unwrap();
    map.remove("id");
    map.remove("timings_ms");
    for photo in map["photos"].as_array_mut().unwrap() {
        photo.as_object_mut().unwrap().remove("timings_ms");
    }
    answer
}

async fn ids(app: &TestApp, query: &str) -> Vec<String> {
    let reply = app.get(&format!("/v1/identifications?{query}")).await;
    assert_eq!(reply.status, 200, "{}", reply.body);
    reply.body["items"]
        .as_array()
        .unwrap()
        .iter()
        .map(|i| i["id"].as_str().unwrap().to_string())
        .collect()
}

#[tokio::test]
async fn async_identification_idempotency_listing_and_restart() {
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    let (png, truth) = scene(&app, dir.path(), 3).await;
    let query = intrinsics_and_base(&truth);

    // Synchronous: the answer carries its ID and where its record is.
    let sync = identify(&app, &query, &png, &[]).await;
    assert_eq!(sync.status, 200, "{}", sync.body);
    assert_eq!(sync.body["chain"], truth["chain"]);
    let sync_id = sync.body["id"].as_str().unwrap().to_string();
    let sync_location = sync.header("location").unwrap().to_string();
    assert_eq!(sync_location, format!("/v1/identifications/{sync_id}"));
    let record = app.get(&sync_location).await;
    assert_eq!(record.status, 200);
    assert_eq!(record.body["state"], "done");
    assert!(
        record.body["started_at"].is_string(),
        "a worker ran it: {}",
        record.body
    );
    assert_eq!(record.body["async"], false);
    assert_eq!(
        record.body["result"], sync.body,
        "the record keeps the answer as given"
    );
    assert_eq!(record.body["service_version"], env!("CARGO_PKG_VERSION"));
    assert_eq!(record.body["photo"]["bytes"], png.len());
    assert!(record.body["timings_ms"]["total"].as_f64().unwrap() > 0.0);

    // Asynchronous: 202 at once, then poll until done; the same answer as the synchronous call.
    let key = [
        ("prefer", "respond-async"),
        ("idempotency-key", "mes-order-17"),
    ];
    let accepted = identify(&app, &query, &png, &key).await;
    assert_eq!(accepted.status, 202, "{}", accepted.body);
    assert_eq!(accepted.header("preference-applied"), Some("respond-async"));
    let location = accepted.header("location").unwrap().to_string();
    let async_id = accepted.body["id"].as_str().unwrap().to_string();
    assert_eq!(location, format!("/v1/identifications/{async_id}"));
    assert_ne!(async_id, sync_id);
    assert!(["queued", "running", "done"].contains(&accepted.body["state"].as_str().unwrap()));
    let done = wait_done(&app, &location).await;
    assert_eq!(done["state"], "done", "{}", done["problem"]);
    assert_eq!(done["async"], true);
    assert_eq!(done["result"]["id"], async_id.as_str());
    assert_eq!(comparable(&done["result"]), comparable(&sync.body));

    // The same key and body again, in either mode: the first identification, not a new one.
    let again = identify(&app, &format!("{query}&async=true"), &png, &key[1..]).await;
    assert_eq!(again.status, 202);
    assert_eq!(again.body["id"], async_id.as_str());
    let waited = identify(&app, &query, &png, &key[1..]).await;
    assert_eq!(waited.status, 200, "{}", waited.body);
    assert_eq!(waited.body["id"], async_id.as_str());
    assert_eq!(waited.header("location"), Some(location.as_str()));
    assert_eq!(ids(&app, "").await.len(), 2, "no identification ran twice");

    // The same key with another body (other options, or another photo) is refused.
    let other_options = identify(&app, &format!("{query}&xacro=true"), &png, &key[1..]).await;
    assert_eq!(other_options.status, 422);
    assert_eq!(
        other_options.problem_type(),
        "/problems/idempotency-key-reused"
    );
    let mut other_photo = png.clone();
    other_photo.extend_from_slice(b"trailing bytes");
    let reused = identify(&app, &query, &other_photo, &key[1..]).await;
    assert_eq!(reused.status, 422);
    assert_eq!(reused.problem_type(), "/problems/idempotency-key-reused");
    let bad_key = identify(&app, &query, &png, &[("idempotency-key", "")]).await;
    assert_eq!(bad_key.problem_type(), "/problems/bad-header");
    assert_eq!(
        ids(&app, "").await.len(),
        2,
        "refused requests store nothing"
    );

    // The URDF and Xacro of a record, whatever the request asked to include.
    for (document, root) in [("urdf", "robot"), ("xacro", "robot")] {
        let reply = app.get(&format!("{location}/{document}")).await;
        assert_eq!(reply.status, 200);
        assert_eq!(reply.header("content-type"), Some("application/xml"));
        let text = reply.body.as_str().unwrap();
        let xml = roxmltree::Document::parse(text).unwrap();
        assert_eq!(xml.root_element().tag_name().name(), root);
    }
    let urdf = app.get(&format!("{location}/urdf")).await;
    let robot = urdf_rs::read_from_string(urdf.body.as_str().unwrap()).unwrap();
    let movable = robot
        .joints
        .iter()
        .filter(|j| !matches!(j.joint_type, urdf_rs::JointType::Fixed))
        .count();
    assert_eq!(
        movable,
        sync.body["joint_states"].as_object().unwrap().len()
    );

    // Listing: newest first, filters, and a cursor that walks every record once.
    assert_eq!(ids(&app, "").await, vec![async_id.clone(), sync_id.clone()]);
    assert_eq!(ids(&app, "status=complete&state=done").await.len(), 2);
    assert!(ids(&app, "status=partial").await.is_empty());
    let serial = truth["serials"][2].as_str().unwrap();
    assert_eq!(ids(&app, &format!("serial={serial}")).await.len(), 2);
    assert!(ids(&app, "serial=NO-SUCH-SERIAL").await.is_empty());
    assert!(ids(&app, "since=2999-01-01T00:00:00Z").await.is_empty());
    assert_eq!(
        ids(&app, "until=2999-01-01T00:00:00%2B02:00").await.len(),
        2
    );
    let created = record.body["created_at"].as_str().unwrap();
    assert_eq!(
        ids(&app, &format!("until={created}")).await,
        Vec::<String>::new()
    );
    assert_eq!(ids(&app, &format!("since={created}")).await.len(), 2);
    let first = app.get("/v1/identifications?limit=1").await;
    assert_eq!(first.body["items"][0]["id"], async_id.as_str());
    let cursor = first.body["next_cursor"].as_str().unwrap();
    let second = app
        .get(&format!("/v1/identifications?limit=1&cursor={cursor}"))
        .await;
    assert_eq!(second.body["items"][0]["id"], sync_id.as_str());
    assert!(second.body["next_cursor"].is_null());
    for bad in [
        "since=yesterday",
        "limit=0",
        "cursor=nonsense",
        "state=lost",
    ] {
        let reply = app.get(&format!("/v1/identifications?{bad}")).await;
        assert_eq!(reply.status, 400, "{bad}");
        assert_eq!(reply.problem_type(), "/problems/bad-query", "{bad}");
    }
    let missing = app.get("/v1/identifications/no-such-id").await;
    assert_eq!(missing.problem_type(), "/problems/not-found");

    // A restart keeps every finished identification, answer and documents included.
    let before = app.get(&location).await.body;
    let app = app.restart().await;
    let after = app.get(&location).await;
    assert_eq!(after.status, 200);
    assert_eq!(after.body, before);
    assert_eq!(app.get(&sync_location).await.body["result"], sync.body);
    assert_eq!(app.get(&format!("{location}/urdf")).await.status, 200);
    let replayed = identify(&app, &query, &png, &key[1..]).await;
    assert_eq!(
        replayed.body["id"],
        async_id.as_str(),
        "keys outlive restarts"
    );
}

#[tokio::test]
async fn a_shutdown_finishes_accepted_identifications_before_it_stops() {
    let app = spawn_app_with(|s| s.workers = Some(1)).await;
    let dir = tempfile::tempdir().unwrap();
    let (png, truth) = scene(&app, dir.path(), 5).await;
    let query = format!("{}&async=true", intrinsics_and_base(&truth));
    let mut locations = Vec::new();
    let mut states = Vec::new();
    for _ in 0..3 {
        let reply = identify(&app, &query, &png, &[]).await;
        assert_eq!(reply.status, 202, "{}", reply.body);
        locations.push(reply.header("location").unwrap().to_string());
        states.push(reply.body["state"].as_str().unwrap().to_string());
    }
    // One worker, three photos sent at once: the last waits behind the others.
    assert_eq!(states[2], "queued", "{states:?}");
    let listed = app.get("/v1/identifications?state=queued").await;
    assert!(!listed.body["items"].as_array().unwrap().is_empty());
    // Queued behind one worker when the service is told to stop: they finish first.
    let app = app.restart().await;
    let mut answers = Vec::new();
    for location in &locations {
        let record = app.get(location).await;
        assert_eq!(record.body["state"], "done", "{}", record.body);
        assert!(record.body["started_at"].is_string(), "{}", record.body);
        assert!(record.body["result"]["chain"].is_string());
        answers.push(comparable(&record.body["result"]));
    }
    assert!(
        answers.windows(2).all(|w| w[0] == w[1]),
        "one photo, one answer"
    );
}

/// Pixels of `a` and `b` that differ, among `points`.
fn differing(a: &image::RgbImage, b: &image::RgbImage, points: &[(u32, u32)]) -> usize {
    points
        .iter()
        .filter(|(x, y)| a.get_pixel(*x, *y) != b.get_pixel(*x, *y))
        .count()
}

/// Points, each with its 3×3 neighbourhood, where some pixel of `a` and `b` differs.
fn differing_near(a: &image::RgbImage, b: &image::RgbImage, points: &[(u32, u32)]) -> usize {
    points
        .iter()
        .filter(|(x, y)| {
            let near: Vec<(u32, u32)> = (x.saturating_sub(1)..=x + 1)
                .flat_map(|i| (y.saturating_sub(1)..=y + 1).map(move |j| (i, j)))
                .filter(|(i, j)| *i < a.width() && *j < a.height())
                .collect();
            differing(a, b, &near) > 0
        })
        .count()
}

#[tokio::test]
async fn the_overlay_is_the_photo_with_the_tags_drawn_on_it() {
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    let (png, truth) = scene(&app, dir.path(), 7).await;
    let reply = identify(&app, &intrinsics(&truth), &png, &[]).await;
    assert_eq!(reply.status, 200, "{}", reply.body);
    let location = reply.header("location").unwrap().to_string();

    let (status, content_type, bytes) = app.get_bytes(&format!("{location}/overlay.png")).await;
    assert_eq!(status, 200);
    assert_eq!(content_type, "image/png");
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    let overlay = image::load_from_memory_with_format(&bytes, image::ImageFormat::Png)
        .unwrap()
        .to_rgb8();
    let photo = image::load_from_memory(&png).unwrap().to_rgb8();
    assert_eq!(overlay.dimensions(), photo.dimensions());

    // Where the tags' outlines are, the overlay differs from the photo.
    let tags = reply.body["tags"].as_array().unwrap();
    assert!(tags.len() >= 5);
    let mut outline = Vec::new();
    for tag in tags {
        let c = crate::helpers::corners(tag);
        for k in 0..4 {
            let (a, b) = (c[k], c[(k + 1) % 4]);
            let t = 0.5;
            outline.push((
                (a[0] + t * (b[0] - a[0])) as u32,
                (a[1] + t * (b[1] - a[1])) as u32,
            ));
        }
    }
    let changed = differing_near(&overlay, &photo, &outline);
    assert_eq!(changed, outline.len(), "every tag edge is drawn over");
    // Most of the photo is untouched.
    let (w, h) = photo.dimensions();
    let grid: Vec<(u32, u32)> = (0..w)
        .step_by(7)
        .flat_map(|x| (0..h).step_by(7).map(move |y| (x, y)))
        .collect();
    let fraction = differing(&overlay, &photo, &grid) as f64 / grid.len() as f64;
    assert!(fraction > 0.0005 && fraction < 0.1, "{fraction}");

    let missing = app.get("/v1/identifications/nope/overlay.png").await;
    assert_eq!(missing.problem_type(), "/problems/not-found");
}

#[tokio::test]
async fn without_photo_retention_the_overlay_is_gone_but_the_record_stays() {
    let app = spawn_app_with(|s| s.photo_retention_s = 0).await;
    let dir = tempfile::tempdir().unwrap();
    let (png, truth) = scene(&app, dir.path(), 9).await;
    let reply = identify(&app, &intrinsics(&truth), &png, &[]).await;
    assert_eq!(reply.status, 200);
    let location = reply.header("location").unwrap().to_string();
    let record = app.get(&location).await;
    assert!(record.body["photo"]["kept_until"].is_null());
    assert_eq!(record.body["photo"]["sha256"].as_str().unwrap().len(), 64);
    let gone = app.get(&format!("{location}/overlay.png")).await;
    assert_eq!(gone.status, 410);
    assert_eq!(gone.problem_type(), "/problems/photo-expired");
}

#[tokio::test]
async fn a_failed_identification_is_stored_with_its_problem() {
    let app = spawn_app().await;
    // A PNG whose header is sound and whose pixel data is not: accepted, unreadable on the
    // worker.
    let broken = crate::helpers::broken_png();
    let reply = identify(&app, "", &broken, &[]).await;
    assert_eq!(reply.status, 422, "{}", reply.body);
    assert_eq!(reply.problem_type(), "/problems/unprocessable-image");
    let location = reply.header("location").unwrap().to_string();
    let record = app.get(&location).await;
    assert_eq!(record.body["state"], "failed");
    assert_eq!(record.body["problem"], reply.body);
    assert!(record.body["result"].is_null());
    for document in ["urdf", "xacro", "overlay.png"] {
        let reply = app.get(&format!("{location}/{document}")).await;
        assert_eq!(reply.status, 409, "{document}");
        assert_eq!(reply.problem_type(), "/problems/not-ready");
    }
    assert_eq!(ids(&app, "state=failed").await.len(), 1);
    assert!(ids(&app, "state=done").await.is_empty());

    // A request refused before it reaches a worker is not an identification.
    let refused = identify(&app, "decimate=0", &broken, &[]).await;
    assert_eq!(refused.status, 400);
    assert!(refused.header("location").is_none());
    assert_eq!(ids(&app, "").await.len(), 1);
}
