use reqwest::Method;
use serde_json::json;

use crate::helpers::{spawn_app, spawn_app_with};

#[tokio::test]
async fn probes_answer() {
    let app = spawn_app().await;
    assert_eq!(app.get("/healthz").await.body, json!({"status": "ok"}));
    assert_eq!(app.get("/readyz").await.body, json!({"status": "ready"}));
}

#[tokio::test]
async fn unknown_routes_and_methods_are_problems() {
    let app = spawn_app().await;
    let reply = app.get("/v1/robots-that-do-not-exist").await;
    assert_eq!(reply.status, 404);
    assert_eq!(reply.problem_type(), "/problems/no-route");

    let reply = app.send(Method::PUT, "/v1/modules", None, &[]).await;
    assert_eq!(reply.status, 405);
    assert_eq!(reply.problem_type(), "/problems/method-not-allowed");
}

#[tokio::test]
async fn bad_path_parameters_are_problems() {
    let app = spawn_app().await;
    let reply = app.get("/v1/tags/tag36h11/not-a-number").await;
    assert_eq!(reply.status, 400);
    assert_eq!(reply.problem_type(), "/problems/bad-path");
    let reply = app.get("/v1/tags/tag36h11/-1").await;
    assert_eq!(reply.status, 400);
}

#[tokio::test]
async fn bodies_are_checked_for_type_syntax_and_size() {
    let app = spawn_app_with(|s| s.max_json_bytes = 2048).await;
    let reply = app
        .send_raw(Method::POST, "/v1/modules", "text/plain", b"{}".to_vec())
        .await;
    assert_eq!(reply.status, 415);
    assert_eq!(reply.problem_type(), "/problems/unsupported-media-type");

    let reply = app
        .send_raw(
            Method::POST,
            "/v1/modules",
            "application/json",
            b"{\"serial\": ".to_vec(),
        )
        .await;
    assert_eq!(reply.status, 400);
    assert_eq!(reply.problem_type(), "/problems/malformed-body");

    let reply = app
        .send_raw(
            Method::POST,
            "/v1/modules",
            "application/json",
            b"{\"serial\": \"x\", \"type\": \"T\"} trailing".to_vec(),
        )
        .await;
    assert_eq!(reply.status, 400);

    let big = json!({"serial": "x".repeat(4096), "type": "T"})
        .to_string()
        .into_bytes();
    let reply = app
        .send_raw(Method::POST, "/v1/modules", "application/json", big)
        .await;
    assert_eq!(reply.status, 413);
    assert_eq!(reply.problem_type(), "/problems/payload-too-large");

    let reply = app
        .post("/v1/modules", json!({"serial": 7, "type": "T"}))
        .await;
    assert_eq!(reply.status, 422);
    assert_eq!(reply.pointers(), ["/serial"]);

    let reply = app
        .post(
            "/v1/modules",
            json!({"serial": "X-1", "type": "T", "colour": "red"}),
        )
        .await;
    assert_eq!(reply.status, 422);
    assert!(
        reply.body["detail"].as_str().unwrap().contains("colour"),
        "{}",
        reply.body
    );
}
