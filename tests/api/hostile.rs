//! Hostile and careless clients: concurrent writes, oversized input, option abuse. Every
//! answer here is a specific 4xx (or the success), never a 500, and the process stays up.

use futures_util::future::join_all;
use serde_json::{Value, json};

use crate::helpers::{Reply, TestApp, spawn_app_with};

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

    let mut spec = app.get("/v1/module-types/T").await.body;
    for key in ["version", "created_at", "updated_at"] {
        spec.as_object_mut().unwrap().remove(key);
    }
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
