use std::collections::BTreeSet;

use reqwest::Method;
use serde_json::{Value, json};

use crate::helpers::{TestApp, spawn_app, spawn_app_with};

fn tag_ids(module: &Value) -> Vec<i64> {
    module["tags"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| t["tag_id"].as_i64().unwrap())
        .collect()
}

#[tokio::test]
async fn a_new_serial_gets_free_tag_ids_that_resolve_back_to_it() {
    let app = spawn_app().await;
    let used: BTreeSet<i64> = app.get("/v1/modules?limit=500").await.body["items"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(tag_ids)
        .collect();

    let reply = app
        .post(
            "/v1/modules",
            json!({"serial": "I-900", "type": "I", "bus_id": 900}),
        )
        .await;
    assert_eq!(reply.status, 201, "{}", reply.body);
    assert_eq!(reply.header("location"), Some("/v1/modules/I-900"));
    assert_eq!(reply.header("etag"), Some("\"1\""));
    assert_eq!(reply.body["status"], "active");
    let ids = tag_ids(&reply.body);
    assert_eq!(ids.len(), 8, "an I module has two bundles of four");
    let expected: Vec<i64> = (0..).filter(|id| !used.contains(id)).take(8).collect();
    assert_eq!(ids, expected, "the lowest free IDs");

    for tag in reply.body["tags"].as_array().unwrap() {
        let lookup = app
            .get(&format!("/v1/tags/tag36h11/{}", tag["tag_id"]))
            .await;
        assert_eq!(lookup.status, 200);
        assert_eq!(lookup.body["module"]["serial"], "I-900");
        assert_eq!(lookup.body["type"]["code"], "I");
        assert_eq!(lookup.body["slot"]["name"], tag["slot"]);
        assert!(lookup.body["slot"]["size"].as_f64().unwrap() > 0.0);
    }
    assert_eq!(app.get("/v1/tags/tag36h11/586").await.status, 404);
}

#[tokio::test]
async fn explicit_tag_ids_are_kept_and_a_taken_one_stores_nothing() {
    let app = spawn_app_with(|s| s.seed_demo = false).await;
    let reply = app
        .post(
            "/v1/modules",
            json!({"serial": "L-1", "type": "L", "tags": [{"slot": "body_pz", "tag_id": 300}]}),
        )
        .await;
    assert_eq!(reply.status, 201, "{}", reply.body);
    let pz = reply.body["tags"]
        .as_array()
        .unwrap()
        .iter()
        .find(|t| t["slot"] == "body_pz")
        .unwrap()
        .clone();
    assert_eq!(pz["tag_id"], 300);
    assert_eq!(
        tag_ids(&reply.body).iter().filter(|id| **id < 300).count(),
        3
    );

    let before = app.row_counts().await;
    let reply = app
        .post(
            "/v1/modules",
            json!({"serial": "L-2", "type": "L", "tags": [{"slot": "body_nz", "tag_id": 300}]}),
        )
        .await;
    assert_eq!(reply.status, 409);
    assert_eq!(reply.body["field"], "tags");
    assert_eq!(app.row_counts().await, before, "nothing half-written");
    assert_eq!(app.get("/v1/modules/L-2").await.status, 404);
}

#[tokio::test]
async fn bad_module_fields_are_named() {
    let app = spawn_app().await;
    let before = app.row_counts().await;
    let cases = [
        (json!({"serial": "X 1", "type": "T"}), "/serial"),
        (json!({"serial": "X-1", "type": "Q"}), "/type"),
        (
            json!({"serial": "X-1", "type": "T", "family": "tag99h1"}),
            "/family",
        ),
        (
            json!({"serial": "X-1", "type": "T", "tags": [{"slot": "nope", "tag_id": 500}]}),
            "/tags/0/slot",
        ),
        (
            json!({"serial": "X-1", "type": "T", "tags": [{"slot": "input_px", "tag_id": 587}]}),
            "/tags/0/tag_id",
        ),
        (
            json!({"serial": "X-1", "type": "T", "status": "lost"}),
            "/status",
        ),
        (
            json!({"serial": "X-1", "type": "T", "bus_id": -4}),
            "/bus_id",
        ),
    ];
    for (body, pointer) in cases {
        let reply = app.post("/v1/modules", body.clone()).await;
        assert_eq!(reply.status, 422, "{body}");
        assert_eq!(reply.pointers(), [pointer], "{body}: {}", reply.body);
    }
    assert_eq!(app.row_counts().await, before);
}

#[tokio::test]
async fn serial_and_bus_id_conflicts_name_the_field() {
    let app = spawn_app().await;
    let reply = app
        .post("/v1/modules", json!({"serial": "T-001", "type": "T"}))
        .await;
    assert_eq!(reply.status, 409);
    assert_eq!(reply.body["field"], "serial");
    let reply = app
        .post(
            "/v1/modules",
            json!({"serial": "T-100", "type": "T", "bus_id": 1}),
        )
        .await;
    assert_eq!(reply.status, 409);
    assert_eq!(reply.body["field"], "bus_id");

    let t2 = app.get("/v1/modules/T-002").await;
    let reply = app
        .send(
            Method::PATCH,
            "/v1/modules/T-002",
            Some(json!({"bus_id": 1})),
            &[("if-match", t2.header("etag").unwrap())],
        )
        .await;
    assert_eq!(reply.status, 409);
    assert_eq!(reply.body["field"], "bus_id");
    assert_eq!(
        app.get("/v1/modules/T-002").await.body,
        t2.body,
        "unchanged"
    );
}

async fn walk(app: &TestApp, query: &str, limit: u32) -> Vec<Value> {
    let mut out = Vec::new();
    let mut cursor: Option<String> = None;
    loop {
        let mut path = format!("/v1/modules?limit={limit}{query}");
        if let Some(c) = &cursor {
            path.push_str(&format!("&cursor={c}"));
        }
        let page = app.get(&path).await;
        assert_eq!(page.status, 200, "{}", page.body);
        let items = page.body["items"].as_array().unwrap();
        assert!(items.len() <= limit as usize);
        out.extend(items.iter().cloned());
        match page.body["next_cursor"].as_str() {
            Some(c) => cursor = Some(c.to_string()),
            None => return out,
        }
    }
}

#[tokio::test]
async fn listing_filters_and_pages_through_everything_once() {
    let app = spawn_app().await;
    let all = walk(&app, "", 500).await;
    let paged = walk(&app, "", 4).await;
    assert_eq!(all, paged);
    let serials: BTreeSet<&str> = paged
        .iter()
        .map(|m| m["serial"].as_str().unwrap())
        .collect();
    assert_eq!(serials.len(), all.len(), "no module twice");

    let t_only = walk(&app, "&type=T", 2).await;
    assert_eq!(
        t_only.len(),
        all.iter().filter(|m| m["type"] == "T").count()
    );
    assert!(t_only.iter().all(|m| m["type"] == "T"));

    assert_eq!(
        app.send(Method::POST, "/v1/modules/t-001/retire", None, &[])
            .await
            .status,
        200
    );
    let retired = walk(&app, "&status=retired", 10).await;
    assert_eq!(retired.len(), 1);
    assert_eq!(retired[0]["serial"], "t-001");
    let active_t = walk(&app, "&type=t&status=active", 10).await;
    assert!(active_t.iter().all(|m| m["serial"] != "t-001"));

    for bad in [
        "?limit=0",
        "?limit=501",
        "?status=lost",
        "?cursor=bm9wZQ",
        "?limit=ten",
    ] {
        let reply = app.get(&format!("/v1/modules{bad}")).await;
        assert_eq!(reply.status, 400, "{bad}");
        assert_eq!(reply.problem_type(), "/problems/bad-query");
    }
}

#[tokio::test]
async fn updates_need_the_current_version_and_a_stale_writer_loses() {
    let app = spawn_app().await;
    let path = "/v1/modules/G-002";
    let original = app.get(path).await;
    assert_eq!(original.header("etag"), Some("\"1\""));

    let reply = app
        .send(
            Method::PATCH,
            path,
            Some(json!({"notes": "no precondition"})),
            &[],
        )
        .await;
    assert_eq!(reply.status, 428);
    assert_eq!(reply.problem_type(), "/problems/precondition-required");

    // Two writers read version 1 and write at once: exactly one wins.
    let first = app.send(
        Method::PATCH,
        path,
        Some(json!({"notes": "writer A", "status": "damaged"})),
        &[("if-match", "\"1\"")],
    );
    let second = app.send(
        Method::PATCH,
        path,
        Some(json!({"notes": "writer B"})),
        &[("if-match", "\"1\"")],
    );
    let (a, b) = tokio::join!(first, second);
    let mut statuses = [a.status.as_u16(), b.status.as_u16()];
    statuses.sort();
    assert_eq!(statuses, [200, 412]);
    let (winner, loser) = if a.status == 200 { (a, b) } else { (b, a) };
    assert_eq!(loser.body["current_version"], 2);
    assert_eq!(loser.problem_type(), "/problems/stale-version");
    let stored = app.get(path).await;
    assert_eq!(stored.body["notes"], winner.body["notes"]);
    assert_eq!(stored.body["version"], 2);
    assert_eq!(stored.header("etag"), Some("\"2\""));

    let reply = app
        .send(
            Method::PATCH,
            path,
            Some(json!({"bus_id": null, "version": 2})),
            &[],
        )
        .await;
    assert_eq!(reply.status, 200, "version in the body works too");
    assert_eq!(reply.body["bus_id"], Value::Null);
    assert_eq!(
        reply.body["notes"], stored.body["notes"],
        "absent fields stay"
    );

    let reply = app
        .send(
            Method::PATCH,
            path,
            Some(json!({"notes": "x", "version": 3})),
            &[("if-match", "\"2\"")],
        )
        .await;
    assert_eq!(reply.status, 400, "If-Match and version disagree");
    let reply = app
        .send(
            Method::PATCH,
            path,
            Some(json!({"notes": "x"})),
            &[("if-match", "three")],
        )
        .await;
    assert_eq!(reply.status, 400);
    assert_eq!(reply.problem_type(), "/problems/bad-header");
    let reply = app
        .send(
            Method::PATCH,
            "/v1/modules/nope",
            Some(json!({"notes": "x", "version": 1})),
            &[],
        )
        .await;
    assert_eq!(reply.status, 404);
}

#[tokio::test]
async fn retired_modules_keep_their_tags_and_deleted_ones_free_them() {
    let app = spawn_app().await;
    let module = app.get("/v1/modules/S-003").await.body;
    let ids = tag_ids(&module);

    let retired = app
        .send(
            Method::POST,
            "/v1/modules/S-003/retire",
            None,
            &[("if-match", "\"1\"")],
        )
        .await;
    assert_eq!(retired.status, 200);
    assert_eq!(retired.body["status"], "retired");
    let lookup = app.get(&format!("/v1/tags/tag36h11/{}", ids[0])).await;
    assert_eq!(
        lookup.body["module"]["status"], "retired",
        "old photos still resolve"
    );
    let stale = app
        .send(
            Method::POST,
            "/v1/modules/S-003/retire",
            None,
            &[("if-match", "\"1\"")],
        )
        .await;
    assert_eq!(stale.status, 412);

    let stale = app
        .send(
            Method::DELETE,
            "/v1/modules/S-003",
            None,
            &[("if-match", "\"1\"")],
        )
        .await;
    assert_eq!(stale.status, 412);
    assert_eq!(
        app.send(
            Method::DELETE,
            "/v1/modules/S-003",
            None,
            &[("if-match", "\"2\"")]
        )
        .await
        .status,
        204
    );
    assert_eq!(app.get("/v1/modules/S-003").await.status, 404);
    assert_eq!(
        app.send(Method::DELETE, "/v1/modules/S-003", None, &[])
            .await
            .status,
        404
    );
    assert_eq!(
        app.get(&format!("/v1/tags/tag36h11/{}", ids[0]))
            .await
            .status,
        404
    );

    let reborn = app
        .post("/v1/modules", json!({"serial": "S-004", "type": "S"}))
        .await;
    assert_eq!(
        tag_ids(&reborn.body),
        ids,
        "the freed IDs are the lowest free ones again"
    );
}

#[tokio::test]
async fn finished_writes_survive_a_restart() {
    let app = spawn_app().await;
    let created = app
        .post(
            "/v1/modules",
            json!({"serial": "W-010", "type": "W", "notes": "kept"}),
        )
        .await;
    assert_eq!(created.status, 201);
    let app = app.restart().await;
    let stored = app.get("/v1/modules/W-010").await;
    assert_eq!(stored.body, created.body);
}
