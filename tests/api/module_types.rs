use reqwest::Method;
use serde_json::{Value, json};

use crate::helpers::{spawn_app, type_spec};

#[tokio::test]
async fn lists_the_eleven_default_types_with_full_geometry() {
    let app = spawn_app().await;
    let reply = app.get("/v1/module-types").await;
    assert_eq!(reply.status, 200);
    let items = reply.body["items"].as_array().unwrap();
    let mut codes: Vec<&str> = items.iter().map(|t| t["code"].as_str().unwrap()).collect();
    codes.sort();
    assert_eq!(
        codes,
        ["A", "G", "I", "L", "S", "T", "W", "g", "i", "l", "t"]
    );
    for t in items {
        let code = t["code"].as_str().unwrap();
        let kind = t["kind"].as_str().unwrap();
        assert!(t["input"]["size"].is_string(), "{code} input size");
        assert!(
            !t["links"][0]["visuals"].as_array().unwrap().is_empty(),
            "{code} visuals"
        );
        assert!(
            t["links"][0]["inertial"]["mass"].as_f64().unwrap() > 0.0,
            "{code} mass"
        );
        let slots = t["tag_slots"].as_array().unwrap();
        let input_link = t["input"]["link"].as_str().unwrap();
        let on_input = slots.iter().filter(|s| s["link"] == input_link).count();
        assert!(
            on_input >= 4,
            "{code}: tags on four faces of the input link"
        );
        match kind {
            "joint" => {
                assert!(t["joint"]["axis"].is_array(), "{code} joint axis");
                let on_output = slots.iter().filter(|s| s["link"] == "output").count();
                let i_type = code.eq_ignore_ascii_case("i");
                assert_eq!(
                    on_output > 0,
                    i_type,
                    "{code}: only I types carry an output bundle"
                );
            }
            "tool" => assert!(t["outputs"].as_array().unwrap().is_empty()),
            _ => assert_eq!(t["outputs"].as_array().unwrap().len(), 1),
        }
    }
    let adapter = items.iter().find(|t| t["code"] == "A").unwrap();
    assert_eq!(adapter["input"]["size"], "large");
    assert_eq!(adapter["outputs"][0]["size"], "small");
}

/// A custom joint module: a copy of `T` under another code.
async fn custom_type(app: &crate::helpers::TestApp, code: &str) -> Value {
    let mut t = type_spec(app, "T").await;
    let obj = t.as_object_mut().unwrap();
    obj.insert("code".into(), json!(code));
    obj.insert("name".into(), json!("Custom elbow"));
    t
}

#[tokio::test]
async fn a_custom_type_is_created_read_replaced_and_deleted() {
    let app = spawn_app().await;
    let spec = custom_type(&app, "Elbow").await;
    let created = app.post("/v1/module-types", spec.clone()).await;
    assert_eq!(created.status, 201, "{}", created.body);
    assert_eq!(created.header("location"), Some("/v1/module-types/Elbow"));
    assert_eq!(created.header("etag"), Some("\"1\""));
    assert_eq!(created.body["tag_slots"], spec["tag_slots"]);

    let again = app.post("/v1/module-types", spec.clone()).await;
    assert_eq!(again.status, 409);
    assert_eq!(again.body["field"], "code");

    let mut changed = spec.clone();
    changed["joint"]["upper"] = json!(1.0);
    let path = "/v1/module-types/Elbow";
    let no_precondition = app
        .send(Method::PUT, path, Some(changed.clone()), &[])
        .await;
    assert_eq!(no_precondition.status, 428);
    let stale = app
        .send(
            Method::PUT,
            path,
            Some(changed.clone()),
            &[("if-match", "\"7\"")],
        )
        .await;
    assert_eq!(stale.status, 412);
    assert_eq!(stale.body["current_version"], 1);
    let replaced = app
        .send(
            Method::PUT,
            path,
            Some(changed.clone()),
            &[("if-match", "\"1\"")],
        )
        .await;
    assert_eq!(replaced.status, 200, "{}", replaced.body);
    assert_eq!(replaced.body["version"], 2);
    assert_eq!(app.get(path).await.body["joint"]["upper"], 1.0);

    let mut other = spec.clone();
    other["code"] = json!("Other");
    let wrong_code = app
        .send(Method::PUT, path, Some(other), &[("if-match", "\"2\"")])
        .await;
    assert_eq!(wrong_code.status, 422, "the body's code must be the URL's");
    assert_eq!(wrong_code.pointers(), ["/code"]);

    assert_eq!(app.send(Method::DELETE, path, None, &[]).await.status, 204);
    assert_eq!(app.get(path).await.status, 404);
}

#[tokio::test]
async fn invalid_geometry_is_rejected_naming_each_field_and_nothing_is_stored() {
    let app = spawn_app().await;
    let before = app.row_counts().await;
    let mut spec = custom_type(&app, "Broken").await;
    spec["joint"]["axis"] = json!([0.0, 0.0, 3.0]);
    spec["links"][0]["visuals"][0]["shape"]["box"]["size"][1] = json!(-0.1);
    spec["outputs"][0]["size"] = json!("huge");
    spec["tag_slots"][1]["link"] = json!("nowhere");
    spec["tag_slots"][2]["size"] = json!(0.0);
    let reply = app.post("/v1/module-types", spec).await;
    assert_eq!(reply.status, 422);
    assert_eq!(reply.problem_type(), "/problems/validation");
    assert_eq!(
        reply.pointers(),
        [
            "/links/0/visuals/0/shape/box/size/1",
            "/outputs/0/size",
            "/joint/axis",
            "/tag_slots/1/link",
            "/tag_slots/2/size"
        ]
    );
    assert_eq!(app.row_counts().await, before);
    assert_eq!(app.get("/v1/module-types/Broken").await.status, 404);
}

#[tokio::test]
async fn kinds_constrain_the_geometry() {
    let app = spawn_app().await;
    let mut tool = type_spec(&app, "G").await;
    tool["code"] = json!("Claw");
    tool["outputs"] = json!([{"name": "output", "link": "body", "origin": {"xyz": [0, 0, 0], "rpy": [0, 0, 0]}, "size": "large"}]);
    tool["joint"] = json!({"parent": "body", "child": "body", "axis": [1, 0, 0], "lower": -1, "upper": 1, "velocity": 1, "effort": 1});
    let reply = app.post("/v1/module-types", tool).await;
    assert_eq!(reply.status, 422);
    let pointers = reply.pointers();
    assert!(pointers.contains(&"/outputs".to_string()), "{pointers:?}");
    assert!(pointers.contains(&"/joint".to_string()), "{pointers:?}");

    let bad_code = json!({"code": "T2", "name": "x", "kind": "link", "links": [], "input": {"link": "a", "origin": {"xyz": [0,0,0], "rpy": [0,0,0]}, "size": "large"}, "tag_slots": []});
    let reply = app.post("/v1/module-types", bad_code).await;
    assert_eq!(reply.status, 422);
    assert!(reply.pointers().contains(&"/code".to_string()));
}

#[tokio::test]
async fn a_type_in_use_cannot_be_deleted_nor_lose_a_tagged_slot() {
    let app = spawn_app().await;
    let before = app.row_counts().await;
    let reply = app
        .send(Method::DELETE, "/v1/module-types/T", None, &[])
        .await;
    assert_eq!(reply.status, 409);
    assert_eq!(reply.body["field"], "code");
    assert!(reply.body["detail"].as_str().unwrap().contains("used by"));

    let current = app.get("/v1/module-types/T").await.body;
    let mut fewer_slots = current.clone();
    for key in ["version", "created_at", "updated_at"] {
        fewer_slots.as_object_mut().unwrap().remove(key);
    }
    fewer_slots["tag_slots"].as_array_mut().unwrap().pop();
    let reply = app
        .send(
            Method::PUT,
            "/v1/module-types/T",
            Some(fewer_slots),
            &[("if-match", "\"1\"")],
        )
        .await;
    assert_eq!(reply.status, 409, "{}", reply.body);
    assert_eq!(reply.body["field"], "tag_slots");
    assert_eq!(
        app.get("/v1/module-types/T").await.body,
        current,
        "the type is unchanged"
    );
    assert_eq!(app.row_counts().await, before);
}
