use std::collections::BTreeMap;

use reqwest::Method;

use crate::helpers::{spawn_app, spawn_app_with};

async fn all_modules(app: &crate::helpers::TestApp) -> Vec<serde_json::Value> {
    let mut out = Vec::new();
    let mut path = "/v1/modules?limit=7".to_string();
    loop {
        let page = app.get(&path).await;
        assert_eq!(page.status, 200);
        out.extend(page.body["items"].as_array().unwrap().iter().cloned());
        match page.body["next_cursor"].as_str() {
            Some(cursor) => path = format!("/v1/modules?limit=7&cursor={cursor}"),
            None => return out,
        }
    }
}

#[tokio::test]
async fn a_new_database_gets_enough_demo_serials_for_every_robot_of_the_paper_twice() {
    let app = spawn_app().await;
    let modules = all_modules(&app).await;
    let mut per_type: BTreeMap<String, usize> = BTreeMap::new();
    for m in &modules {
        *per_type
            .entry(m["type"].as_str().unwrap().to_string())
            .or_default() += 1;
        assert!(
            !m["tags"].as_array().unwrap().is_empty(),
            "{} has tags",
            m["serial"]
        );
    }
    for code in ["T", "t", "I", "i", "G", "g", "W", "S", "L", "l", "A"] {
        assert!(
            per_type.get(code).copied().unwrap_or(0) >= 3,
            "at least three {code}: {per_type:?}"
        );
    }
    // The biped G'-I0-T'0-L0-T'0-T0-I'0-G0, twice: 6 T, 4 I, 4 G.
    assert!(
        per_type["T"] >= 6 && per_type["I"] >= 4 && per_type["G"] >= 4,
        "{per_type:?}"
    );
}

#[tokio::test]
async fn seeding_happens_once_and_never_over_user_data() {
    let app = spawn_app().await;
    let before = app.row_counts().await;
    let reply = app
        .send(Method::DELETE, "/v1/modules/T-001", None, &[])
        .await;
    assert_eq!(reply.status, 204);
    let app = app.restart().await;
    assert_eq!(
        app.get("/v1/modules/T-001").await.status,
        404,
        "a restart does not bring it back"
    );
    let after = app.row_counts().await;
    assert_eq!(
        after["modules"].as_i64().unwrap(),
        before["modules"].as_i64().unwrap() - 1
    );
}

#[tokio::test]
async fn the_demo_inventory_can_be_left_out() {
    let app = spawn_app_with(|s| s.seed_demo = false).await;
    let page = app.get("/v1/modules").await;
    assert_eq!(page.body["items"].as_array().unwrap().len(), 0);
    assert_eq!(
        app.get("/v1/module-types").await.body["items"]
            .as_array()
            .unwrap()
            .len(),
        11
    );
}
