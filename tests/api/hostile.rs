//! Hostile and careless clients: concurrent writes, oversized input, option abuse. Every
//! answer here is a specific 4xx (or the success), never a 500, and the process stays up.

use futures_util::future::join_all;
use serde_json::{Value, json};

use crate::helpers::{Reply, TestApp, broken_png, spawn_app, spawn_app_with, type_spec};

async fn all_at_once(app: &TestApp, path: &str, bodies: Vec<Value>) -> Vec<Reply> {
    join_all(bodies.into_iter().map(|body| app.post(path, body))).await
}

#[tokio::test]
async fn concurrent_inventory_writes_never_fail_with_a_500() {
    let app = spawn_app_with(|s| s.seed_demo = false).await;

    let distinct = (0..40)
        .map(|i| json!({"serial": format!("T-{i}"), "type": "T", "bus_id": 100 + i}))
        .collect();
    let replies = all_at_once(&app, "/v1/modules", distinct).await;
    for reply in &replies {
        assert_eq!(reply.status, 201, "{}", reply.body);
    }

    let same = (0..12)
        .map(|i| json!({"serial": "T-same", "type": "T", "bus_id": 200 + i}))
        .collect();
    let replies = all_at_once(&app, "/v1/modules", same).await;
    let created = replies.iter().filter(|r| r.status == 201).count();
    assert_eq!(created, 1, "one create of one serial wins");
    for reply in replies.iter().filter(|r| r.status != 201) {
        assert_eq!(reply.status, 409, "{}", reply.body);
        assert_eq!(reply.body["field"], "serial");
    }

    let spec = type_spec(&app, "T").await;
    let types = (0..20)
        .map(|i| {
            let mut t = spec.clone();
            t["code"] = json!(format!("Elbow_{}", char::from(b'a' + i)));
            t
        })
        .collect();
    let replies = all_at_once(&app, "/v1/module-types", types).await;
    for reply in &replies {
        assert_eq!(reply.status, 201, "{}", reply.body);
    }
    let listed = app.get("/v1/modules?limit=500").await.body["items"]
        .as_array()
        .unwrap()
        .len();
    assert_eq!(listed, 41);
}

#[tokio::test]
async fn a_chain_too_long_or_too_deep_is_a_422_not_a_stack_overflow() {
    let app = spawn_app_with(|s| s.max_modules = 40).await;
    let deep = format!("I{}", "[T0".repeat(7000));
    let reply = app
        .post("/v1/robots/describe", json!({ "chain": deep }))
        .await;
    assert_eq!(reply.status, 422, "{}", reply.body);
    assert_eq!(reply.pointers(), ["/chain"]);
    assert!(
        reply.body["detail"]
            .as_str()
            .unwrap()
            .contains("40 modules"),
        "{}",
        reply.body
    );

    let mut modules = vec![json!({"type": "I"})];
    modules.extend((0..14_000).map(|i| json!({"type": "T", "mount": {"parent": i}})));
    let reply = app
        .post("/v1/robots/describe", json!({ "modules": modules }))
        .await;
    assert_eq!(reply.status, 422, "{}", reply.body);
    assert_eq!(reply.pointers(), ["/modules"]);

    // At the limit the chain is described as usual.
    let longest = format!("I{}", "-T0".repeat(39));
    let reply = app
        .post("/v1/robots/describe", json!({ "chain": longest }))
        .await;
    assert_eq!(reply.status, 200, "{}", reply.body);
    assert_eq!(app.get("/healthz").await.status, 200);
}

#[tokio::test]
async fn names_a_url_cannot_reach_and_unbounded_text_are_refused() {
    let app = spawn_app_with(|s| s.seed_demo = false).await;
    let before = app.row_counts().await;
    for serial in [".", "..", ".hidden", "-x"] {
        let reply = app
            .post("/v1/modules", json!({"serial": serial, "type": "T"}))
            .await;
        assert_eq!(reply.status, 422, "{serial}: {}", reply.body);
        assert_eq!(reply.pointers(), ["/serial"], "{serial}");
    }
    let long_notes = "n".repeat(2001);
    let reply = app
        .post(
            "/v1/modules",
            json!({"serial": "T-1", "type": "T", "notes": long_notes}),
        )
        .await;
    assert_eq!(reply.status, 422, "{}", reply.body);
    assert_eq!(reply.pointers(), ["/notes"]);
    assert_eq!(app.row_counts().await, before, "nothing stored");

    let created = app
        .post(
            "/v1/modules",
            json!({"serial": "T-1", "type": "T", "notes": "n".repeat(2000)}),
        )
        .await;
    assert_eq!(created.status, 201, "{}", created.body);
    let patched = app
        .send(
            reqwest::Method::PATCH,
            "/v1/modules/T-1",
            Some(json!({"notes": "é".repeat(2001)})),
            &[("if-match", "\"1\"")],
        )
        .await;
    assert_eq!(patched.status, 422, "{}", patched.body);
    assert_eq!(patched.pointers(), ["/notes"]);
    assert_eq!(app.get("/v1/modules/T-1").await.body["version"], 1);

    let mut spec = type_spec(&app, "T").await;
    spec["code"] = json!("Wordy");
    spec["description"] = json!("d".repeat(2001));
    let reply = app.post("/v1/module-types", spec).await;
    assert_eq!(reply.status, 422, "{}", reply.body);
    assert_eq!(reply.pointers(), ["/description"]);

    let camera = json!({"name": "..", "width": 640, "height": 480,
        "fx": 500.0, "fy": 500.0, "cx": 320.0, "cy": 240.0, "distortion": [0.0, 0.0, 0.0, 0.0, 0.0]});
    let reply = app.post("/v1/cameras", camera).await;
    assert_eq!(reply.status, 422, "{}", reply.body);
    assert_eq!(reply.pointers(), ["/name"]);
}

#[tokio::test]
async fn intrinsics_no_lens_could_have_are_refused() {
    let app = spawn_app().await;
    for (field, value) in [("fx", 1e308), ("fy", 1e-3), ("cx", 1e9), ("cy", -5.0)] {
        let mut camera = json!({"name": "wild", "width": 640, "height": 480,
            "fx": 500.0, "fy": 500.0, "cx": 320.0, "cy": 240.0, "distortion": [0.0, 0.0, 0.0, 0.0, 0.0]});
        camera[field] = json!(value);
        let reply = app.post("/v1/cameras", camera).await;
        assert_eq!(reply.status, 422, "{field}={value}: {}", reply.body);
        assert_eq!(reply.pointers(), [format!("/{field}")]);
    }
    let photo = std::fs::read("examples/fig8a-manipulator.jpg").unwrap();
    for query in ["fx=1e308", "fx=3000&cx=1e9", "fx=3000&k1=1e6"] {
        let reply = app
            .send_raw(
                reqwest::Method::POST,
                &format!("/v1/identify?{query}"),
                "image/jpeg",
                photo.clone(),
            )
            .await;
        assert_eq!(reply.status, 400, "{query}: {}", reply.body);
        assert!(
            reply.body["detail"].as_str().unwrap().contains("intrinsic"),
            "{query}: {}",
            reply.body
        );
    }
}

#[tokio::test]
async fn module_type_names_with_comment_dashes_give_well_formed_urdf_and_xacro() {
    let app = spawn_app().await;
    let mut spec = type_spec(&app, "T").await;
    spec["code"] = json!("Dash");
    spec["name"] = json!("Elbow --> <!-- --- -");
    let created = app.post("/v1/module-types", spec).await;
    assert_eq!(created.status, 201, "{}", created.body);
    for format in ["urdf", "xacro"] {
        let reply = app
            .client()
            .post(format!("{}/v1/robots/describe?format={format}", app.base))
            .json(&json!({"chain": "I-Dash0-Dash0-T0"}))
            .send()
            .await
            .unwrap();
        assert_eq!(reply.status(), 200);
        let text = reply.text().await.unwrap();
        let doc = roxmltree::Document::parse(&text)
            .unwrap_or_else(|e| panic!("{format} is not XML: {e}\n{text}"));
        let comments: Vec<&str> = doc
            .descendants()
            .filter(|n| n.is_comment())
            .filter_map(|n| n.text())
            .collect();
        assert!(
            comments.iter().any(|c| c.contains("Elbow")),
            "{format}: the name is in a comment"
        );
        if format == "urdf" {
            urdf_rs::read_from_string(&text).expect("urdf-rs reads it");
        }
    }
}

#[tokio::test]
async fn request_options_never_decide_how_much_memory_a_detector_takes() {
    let app = spawn_app().await;
    let photo = std::fs::read("examples/fig8a-manipulator.jpg").unwrap();
    let cases = [
        ("family=tagStandard52h13&max_hamming=3", "/options/family"),
        ("family=tagStandard41h12", "/options/family"),
        ("max_hamming=3", "/options/max_hamming"),
    ];
    for (path, (query, pointer)) in ["/v1/identify", "/v1/detections"]
        .iter()
        .flat_map(|p| cases.iter().map(move |c| (p, c)))
    {
        let reply = app
            .send_raw(
                reqwest::Method::POST,
                &format!("{path}?{query}"),
                "image/jpeg",
                photo.clone(),
            )
            .await;
        assert_eq!(reply.status, 422, "{path}?{query}: {}", reply.body);
        assert_eq!(reply.pointers(), [*pointer], "{query}");
        let detail = reply.body["detail"].as_str().unwrap();
        assert!(
            detail.contains("tag36h11 (max_hamming up to 2)"),
            "the allowed values are named: {detail}"
        );
    }
    let reply = app
        .post("/v1/scans", json!({"family": "tagStandard52h13"}))
        .await;
    assert_eq!(reply.status, 422, "{}", reply.body);
    let allowed = app
        .send_raw(
            reqwest::Method::POST,
            "/v1/detections?max_hamming=1",
            "image/jpeg",
            photo,
        )
        .await;
    assert_eq!(allowed.status, 200, "{}", allowed.body);
    assert_eq!(app.get("/healthz").await.status, 200);
}

#[tokio::test]
async fn a_configuration_whose_decode_tables_exceed_the_budget_does_not_start() {
    let dir = tempfile::tempdir().unwrap();
    let mut settings = chainsight::Settings::for_database(dir.path().join("c.db"));
    settings.tag_families = "tag36h11:3".parse().unwrap();
    settings.workers = Some(2);
    let err = chainsight::prepare(settings).await.err().expect("refused");
    assert!(err.to_string().contains("--detector-memory-mib"), "{err}");
    assert!(
        "tagStandard52h13:2"
            .parse::<chainsight::pipeline::detect::FamilyLimits>()
            .is_err()
    );
}

#[tokio::test]
async fn refused_uploads_store_nothing_and_failed_ones_keep_no_photo() {
    let app = spawn_app().await;
    let jpeg = std::fs::read("examples/fig8a-manipulator.jpg").unwrap();
    let mut huge_png = vec![0x89, b'P', b'N', b'G', 0x0D, 0x0A, 0x1A, 0x0A, 0, 0, 0, 13];
    huge_png.extend_from_slice(b"IHDR");
    huge_png.extend_from_slice(&60_000u32.to_be_bytes());
    huge_png.extend_from_slice(&60_000u32.to_be_bytes());
    huge_png.extend_from_slice(&[8, 0, 0, 0, 0, 0, 0, 0, 0]);
    huge_png.extend(vec![0u8; 1 << 20]);
    let refused: [(&str, Vec<u8>, u16); 4] = [
        ("image/jpeg", b"not an image at all".to_vec(), 415),
        ("image/jpeg", Vec::new(), 422),
        ("image/jpeg", jpeg[..jpeg.len() / 2].to_vec(), 422),
        ("image/png", huge_png, 422),
    ];
    for (content_type, body, status) in refused {
        for is_async in [false, true] {
            let path = if is_async {
                "/v1/identify?async=true"
            } else {
                "/v1/identify"
            };
            let reply = app
                .send_raw(reqwest::Method::POST, path, content_type, body.clone())
                .await;
            assert_eq!(reply.status, status, "{path}: {}", reply.body);
        }
    }
    assert_eq!(app.rows("identifications").await, 0, "nothing stored");
    assert_eq!(app.rows("identification_photos").await, 0);

    // A PNG whose header is fine and whose pixel data is not fails on the worker: the
    // record stays (its problem is the answer) and the photo goes.
    let png = broken_png();
    let reply = app
        .send_raw(reqwest::Method::POST, "/v1/identify", "image/png", png)
        .await;
    assert_eq!(reply.status, 422, "{}", reply.body);
    assert_eq!(app.rows("identifications").await, 1);
    assert_eq!(app.rows("identification_photos").await, 0);
    let listed = app.get("/v1/identifications").await;
    assert_eq!(
        listed.body["items"][0]["state"], "failed",
        "{}",
        listed.body
    );
}

#[tokio::test]
async fn a_retry_after_a_transient_failure_runs_again_under_the_same_key() {
    let mut app = spawn_app_with(|s| s.job_deadline_ms = 1).await;
    let jpeg = std::fs::read("examples/fig8a-manipulator.jpg").unwrap();
    async fn send(app: &TestApp, jpeg: &[u8]) -> Reply {
        app.send_raw_with(
            reqwest::Method::POST,
            "/v1/identify?fx=3000",
            "image/jpeg",
            jpeg.to_vec(),
            &[("idempotency-key", "retry-me")],
        )
        .await
    }
    let first = send(&app, &jpeg).await;
    assert_eq!(first.status, 503, "{}", first.body);
    assert_eq!(first.problem_type(), "/problems/deadline-exceeded");
    let first_id = first.header("location").map(str::to_string);

    app = app.restart().await;
    let retried = send(&app, &jpeg).await;
    assert_eq!(retried.status, 200, "{}", retried.body);
    let retried_id = retried.header("location").map(str::to_string);
    assert_ne!(retried_id, first_id, "a new identification");
    let again = send(&app, &jpeg).await;
    assert_eq!(again.status, 200);
    assert_eq!(
        again.header("location").map(str::to_string),
        retried_id,
        "now replayed"
    );
    if let Some(first_id) = first_id {
        assert_eq!(
            app.get(&first_id).await.body["state"],
            "failed",
            "the failure is kept"
        );
    }
}

#[tokio::test]
async fn a_client_that_trickles_headers_is_cut_off_and_cannot_hold_up_shutdown() {
    use std::time::{Duration, Instant};
    use tokio::io::{AsyncReadExt, AsyncWriteExt};

    let mut app = spawn_app_with(|s| {
        s.header_read_timeout_s = 1;
        s.shutdown_grace_s = 2;
    })
    .await;
    let addr = app.base.trim_start_matches("http://").to_string();

    // Headers never finished: the server closes the connection after the timeout.
    let mut slow = tokio::net::TcpStream::connect(&addr).await.unwrap();
    slow.write_all(b"GET /healthz HTTP/1.1\r\nHost: x\r\n")
        .await
        .unwrap();
    let start = Instant::now();
    let mut buffer = Vec::new();
    let read = tokio::time::timeout(Duration::from_secs(10), slow.read_to_end(&mut buffer)).await;
    assert!(read.is_ok(), "the connection is closed, not held");
    assert!(start.elapsed() < Duration::from_secs(5));

    // A request in flight on a connection that stays open does not keep the service up past
    // the grace: a body announced and never sent.
    let mut holding = tokio::net::TcpStream::connect(&addr).await.unwrap();
    holding
        .write_all(
            b"POST /v1/modules HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: 100\r\n\r\n{",
        )
        .await
        .unwrap();
    tokio::time::sleep(Duration::from_millis(200)).await;
    let start = Instant::now();
    tokio::time::timeout(Duration::from_secs(15), app.stop())
        .await
        .expect("shutdown ends within its grace");
    assert!(
        start.elapsed() < Duration::from_secs(6),
        "{:?}",
        start.elapsed()
    );
    drop(holding);
}

#[tokio::test]
async fn browsers_get_safe_headers_cors_only_where_configured_and_no_rebinding() {
    let app = spawn_app().await;
    let sheet = app
        .client()
        .get(format!("{}/v1/labels.svg?serials=T-001", app.base))
        .send()
        .await
        .unwrap();
    let headers = sheet.headers();
    assert_eq!(headers["x-content-type-options"], "nosniff");
    assert!(
        headers["content-security-policy"]
            .to_str()
            .unwrap()
            .contains("default-src 'none'")
    );
    assert!(
        headers["cache-control"]
            .to_str()
            .unwrap()
            .contains("no-store")
    );

    let preflight = |app: &TestApp, origin: &'static str| {
        app.client()
            .request(reqwest::Method::OPTIONS, format!("{}/v1/modules", app.base))
            .header("origin", origin)
            .header("access-control-request-method", "POST")
            .send()
    };
    let closed = preflight(&app, "https://lab.example").await.unwrap();
    assert!(
        closed
            .headers()
            .get("access-control-allow-origin")
            .is_none(),
        "CORS is off by default"
    );

    // A page under another name that resolves to 127.0.0.1 (DNS rebinding) is refused.
    let rebound = app
        .send(
            reqwest::Method::GET,
            "/v1/modules",
            None,
            &[("host", "evil.example")],
        )
        .await;
    assert_eq!(rebound.status, 400, "{}", rebound.body);

    let open = spawn_app_with(|s| s.cors_origins = vec!["https://lab.example".into()]).await;
    let allowed = preflight(&open, "https://lab.example").await.unwrap();
    assert_eq!(
        allowed.headers()["access-control-allow-origin"],
        "https://lab.example"
    );
    let other = preflight(&open, "https://elsewhere.example").await.unwrap();
    assert!(other.headers().get("access-control-allow-origin").is_none());
}

#[tokio::test]
async fn metrics_count_requests_by_route_and_time_each_stage() {
    let app = spawn_app_with(|s| s.metrics_listen = Some("127.0.0.1:0".parse().unwrap())).await;
    let listed = app.get("/v1/modules").await;
    assert!(
        listed.header("x-request-id").is_some(),
        "every answer names its request"
    );
    let photo = std::fs::read("examples/fig8a-manipulator.jpg").unwrap();
    let identified = app
        .send_raw(
            reqwest::Method::POST,
            "/v1/identify?fx=3000",
            "image/jpeg",
            photo,
        )
        .await;
    assert_eq!(identified.status, 200);
    let text = app
        .client()
        .get(format!("{}/metrics", app.metrics.as_ref().unwrap()))
        .send()
        .await
        .unwrap()
        .text()
        .await
        .unwrap();
    for expected in [
        r#"chainsight_http_requests_total{route="/v1/modules",method="GET",status="200"}"#,
        r#"chainsight_http_request_duration_seconds_bucket{route="/v1/identify",method="POST",status="200""#,
        r#"chainsight_stage_seconds_bucket{stage="detect""#,
        r#"chainsight_identifications_total{state="done""#,
        "chainsight_jobs_in_flight",
        "chainsight_jobs_queued",
    ] {
        assert!(text.contains(expected), "{expected} in\n{text}");
    }
    assert!(!text.contains("T-001"), "no raw paths as labels");
}

/// Peak resident memory of this process so far, bytes (Linux).
fn peak_rss() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    status
        .lines()
        .find(|l| l.starts_with("VmHWM:"))
        .and_then(|l| l.split_whitespace().nth(1)?.parse::<u64>().ok())
        .map_or(0, |kib| kib * 1024)
}

#[tokio::test]
async fn eight_of_every_hostile_request_at_once_leave_the_service_up_and_its_data_intact() {
    let app = spawn_app().await;
    let jpeg = std::fs::read("examples/fig8a-manipulator.jpg").unwrap();
    let deep = json!({"chain": format!("I{}", "[T0".repeat(7000))});
    let mut tasks = Vec::new();
    for i in 0..8 {
        let photo = jpeg.clone();
        let deep = deep.clone();
        let app = &app;
        tasks.push(async move {
            let mut statuses = Vec::new();
            let identify = |query: String, bytes: Vec<u8>| async move {
                app.send_raw(reqwest::Method::POST, &query, "image/jpeg", bytes)
                    .await
                    .status
            };
            statuses.push(
                identify(
                    "/v1/identify?family=tagStandard52h13&max_hamming=3".into(),
                    photo.clone(),
                )
                .await,
            );
            statuses.push(identify("/v1/identify?max_hamming=3".into(), photo.clone()).await);
            statuses.push(identify("/v1/identify?fx=1e308".into(), photo.clone()).await);
            statuses.push(identify("/v1/identify".into(), photo[..photo.len() / 3].to_vec()).await);
            statuses.push(identify("/v1/identify".into(), b"<svg/>".to_vec()).await);
            statuses.push(app.post("/v1/robots/describe", deep).await.status);
            for body in [
                json!({"serial": "..", "type": "T"}),
                json!({"serial": format!("H-{i}"), "type": "T", "notes": "n".repeat(100_000)}),
                json!({"serial": format!("H-{i}"), "type": "T", "bus_id": 500 + i}),
                json!({"serial": "H-same", "type": "T"}),
            ] {
                statuses.push(app.post("/v1/modules", body).await.status);
            }
            statuses
        });
    }
    let statuses: Vec<_> = join_all(tasks).await.into_iter().flatten().collect();
    assert!(
        statuses
            .iter()
            .all(|s| s.as_u16() < 500 || s.as_u16() == 503),
        "no 5xx but a busy 503: {statuses:?}"
    );
    assert!(!statuses.iter().any(|s| s.as_u16() == 500));
    assert_eq!(app.get("/healthz").await.status, 200);
    let modules = app.get("/v1/modules?limit=500").await.body["items"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|m| m["serial"].as_str().unwrap().starts_with("H-"))
        .count();
    assert_eq!(
        modules, 9,
        "eight distinct serials and one of the shared one"
    );

    let pool = app.database().await;
    let integrity: String = sqlx::query_scalar("PRAGMA integrity_check")
        .fetch_one(&pool)
        .await
        .unwrap();
    assert_eq!(integrity, "ok");
    pool.close().await;
    // The documented budget is about 0.5 GiB per busy worker at the worst admitted image; the
    // whole test process (every test at once) stays far below what one max_hamming=3 request
    // used to take per worker.
    assert!(peak_rss() < 4 << 30, "peak RSS {} MiB", peak_rss() >> 20);
}
