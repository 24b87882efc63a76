//! API keys and roles: who may do what, who sees whose identifications, the audit trail and
//! the rate limit.

use reqwest::Method;
use serde_json::{Value, json};

use crate::helpers::{TestApp, spawn_app, spawn_app_with};

async fn make_key(app: &TestApp, admin: Option<&str>, name: &str, role: &str) -> String {
    let headers: Vec<(&str, &str)> = admin.iter().map(|k| ("x-api-key", *k)).collect();
    let reply = app
        .send(
            Method::POST,
            "/v1/keys",
            Some(json!({"name": name, "role": role})),
            &headers,
        )
        .await;
    assert_eq!(reply.status, 201, "{}", reply.body);
    assert_eq!(reply.body["role"], role);
    reply.body["key"].as_str().unwrap().to_string()
}

fn photo() -> Vec<u8> {
    std::fs::read("examples/fig8a-manipulator.jpg").unwrap()
}

async fn identify(app: &TestApp, key: &str) -> crate::helpers::Reply {
    app.send_raw_with(
        Method::POST,
        "/v1/identify?fx=3000",
        "image/jpeg",
        photo(),
        &[("x-api-key", key)],
    )
    .await
}

#[tokio::test]
async fn the_first_key_ends_the_open_demo_and_roles_decide_what_a_key_may_do() {
    let app = spawn_app().await;
    assert_eq!(app.get("/v1/modules").await.status, 200, "open on loopback");
    let open = app.get("/v1/access").await;
    assert_eq!(open.body, json!({"keys_required": false, "key": null}));
    let admin = make_key(&app, None, "admin", "admin").await;

    // `/v1/access` tells a client (the web app) whether a key is needed and whose it holds,
    // never with a 401: an unknown key is simply no key.
    let closed = app.get("/v1/access").await;
    assert_eq!(closed.status, 200);
    assert_eq!(closed.body, json!({"keys_required": true, "key": null}));
    let known = app.get_with_key("/v1/access", &admin).await;
    assert_eq!(known.body["key"], json!({"name": "admin", "role": "admin"}));
    let unknown = app.get_with_key("/v1/access", "csk_not-a-key").await;
    assert_eq!(unknown.status, 200);
    assert_eq!(unknown.body["key"], Value::Null);

    // Without a key now: every request but the probes is a 401.
    let anonymous = app.get("/v1/modules").await;
    assert_eq!(anonymous.status, 401);
    assert_eq!(anonymous.problem_type(), "/problems/unauthorized");
    assert!(anonymous.header("www-authenticate").is_some());
    let writes = [
        (
            Method::POST,
            "/v1/modules",
            json!({"serial": "T-9", "type": "T"}),
        ),
        (
            Method::POST,
            "/v1/keys",
            json!({"name": "x", "role": "admin"}),
        ),
        (Method::POST, "/v1/scans", json!({})),
        (
            Method::POST,
            "/v1/robots/describe",
            json!({"chain": "I-T0"}),
        ),
    ];
    for (method, path, body) in &writes {
        let reply = app
            .send(method.clone(), path, Some(body.clone()), &[])
            .await;
        assert_eq!(reply.status, 401, "{method} {path}");
    }
    let no_key = app
        .send_raw(Method::POST, "/v1/identify", "image/jpeg", photo())
        .await;
    assert_eq!(no_key.status, 401);
    assert_eq!(app.get("/healthz").await.status, 200);
    assert_eq!(app.get("/readyz").await.status, 200);
    let wrong = app.get_with_key("/v1/modules", "csk_nope").await;
    assert_eq!(wrong.status, 401);

    let reader = make_key(&app, Some(&admin), "dashboard", "reader").await;
    let operator = make_key(&app, Some(&admin), "phone", "operator").await;
    let inventory = make_key(&app, Some(&admin), "stores", "inventory").await;
    let bearer = format!("Bearer {reader}");
    let as_reader = app
        .send(
            Method::GET,
            "/v1/modules",
            None,
            &[("authorization", &bearer)],
        )
        .await;
    assert_eq!(as_reader.status, 200, "a Bearer key works too");

    let module = json!({"serial": "T-900", "type": "T"});
    for (key, status) in [(&reader, 403), (&operator, 403), (&inventory, 201)] {
        let reply = app
            .send(
                Method::POST,
                "/v1/modules",
                Some(module.clone()),
                &[("x-api-key", key)],
            )
            .await;
        assert_eq!(reply.status, status, "{}", reply.body);
        if status == 403 {
            assert_eq!(reply.problem_type(), "/problems/forbidden");
        }
    }
    assert_eq!(identify(&app, &reader).await.status, 403);
    assert_eq!(identify(&app, &inventory).await.status, 403);
    let reply = app
        .send(
            Method::POST,
            "/v1/keys",
            Some(json!({"name": "sneaky", "role": "admin"})),
            &[("x-api-key", &operator)],
        )
        .await;
    assert_eq!(reply.status, 403);
    let described = app
        .send(
            Method::POST,
            "/v1/robots/describe",
            Some(json!({"chain": "I-T0"})),
            &[("x-api-key", &reader)],
        )
        .await;
    assert_eq!(described.status, 200, "describing writes nothing");

    // Revoked: no longer a key.
    let revoked = app
        .send(
            Method::DELETE,
            "/v1/keys/stores",
            None,
            &[("x-api-key", &admin)],
        )
        .await;
    assert_eq!(revoked.status, 204);
    let reply = app.get_with_key("/v1/modules", &inventory).await;
    assert_eq!(reply.status, 401);
    let listed = app.get_with_key("/v1/keys", &admin).await;
    let names: Vec<&str> = listed.body["items"]
        .as_array()
        .unwrap()
        .iter()
        .map(|k| k["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["admin", "dashboard", "phone", "stores"]);
    assert!(
        !listed.body.to_string().contains(&admin),
        "no secrets listed"
    );
}

#[tokio::test]
async fn identifications_are_seen_by_their_key_and_by_readers_and_the_audit_names_who_wrote() {
    let app = spawn_app().await;
    let admin = make_key(&app, None, "admin", "admin").await;
    let phone = make_key(&app, Some(&admin), "phone", "operator").await;
    let tablet = make_key(&app, Some(&admin), "tablet", "operator").await;
    let reader = make_key(&app, Some(&admin), "dashboard", "reader").await;
    let stores = make_key(&app, Some(&admin), "stores", "inventory").await;

    let made = identify(&app, &phone).await;
    assert_eq!(made.status, 200, "{}", made.body);
    let location = made.header("location").unwrap().to_string();
    for (key, status) in [(&phone, 200), (&tablet, 404), (&reader, 200), (&admin, 200)] {
        for path in [location.clone(), format!("{location}/urdf")] {
            let reply = app.get_with_key(&path, key).await;
            assert_eq!(reply.status, status, "{path}");
        }
    }
    let count = |body: &Value| body["items"].as_array().unwrap().len();
    for (key, n) in [(&phone, 1), (&tablet, 0), (&reader, 1)] {
        let listed = app.get_with_key("/v1/identifications", key).await;
        assert_eq!(count(&listed.body), n);
    }
    let scan = app
        .send(
            Method::POST,
            "/v1/scans",
            Some(json!({})),
            &[("x-api-key", &phone)],
        )
        .await;
    assert_eq!(scan.status, 201);
    let scan_url = scan.header("location").unwrap().to_string();
    let other = app.get_with_key(&scan_url, &tablet).await;
    assert_eq!(
        other.status, 404,
        "another operator's scan does not exist for it"
    );

    // Inventory writes are audited with the key's name and what changed.
    let created = app
        .send(
            Method::POST,
            "/v1/modules",
            Some(json!({"serial": "T-901", "type": "T", "notes": "spare"})),
            &[("x-api-key", &stores)],
        )
        .await;
    assert_eq!(created.status, 201);
    let patched = app
        .send(
            Method::PATCH,
            "/v1/modules/T-901",
            Some(json!({"notes": "on arm 3"})),
            &[("x-api-key", &stores), ("if-match", "\"1\"")],
        )
        .await;
    assert_eq!(patched.status, 200);
    let trail = app
        .get_with_key("/v1/audit?resource=/v1/modules/T-901", &reader)
        .await;
    assert_eq!(trail.status, 200, "{}", trail.body);
    let items = trail.body["items"].as_array().unwrap();
    assert_eq!(items.len(), 2);
    assert_eq!(items[0]["action"], "module.update");
    assert_eq!(items[0]["key"], "stores");
    assert_eq!(items[0]["detail"]["changes"]["notes"], "on arm 3");
    assert_eq!(items[1]["action"], "module.create");
    let by_admin = app
        .get_with_key("/v1/audit?key=admin&action=key.create", &reader)
        .await;
    assert_eq!(count(&by_admin.body), 4, "the four keys the admin made");
}

#[tokio::test]
async fn a_service_on_another_address_is_never_open_and_keys_have_a_rate() {
    let app = spawn_app_with(|s| s.listen = "0.0.0.0:8080".parse().unwrap()).await;
    let reply = app.get("/v1/modules").await;
    assert_eq!(reply.status, 401);
    assert!(
        reply.body["detail"]
            .as_str()
            .unwrap()
            .contains("chainsight keys create"),
        "says how to make the first key: {}",
        reply.body
    );
    let refused = app
        .send(
            Method::POST,
            "/v1/keys",
            Some(json!({"name": "a", "role": "admin"})),
            &[],
        )
        .await;
    assert_eq!(refused.status, 401);

    // The CLI makes the first key on the same database file.
    let out = chainsight::keys_command::run(chainsight::keys_command::KeysArgs {
        database: app.db_path.clone(),
        action: chainsight::keys_command::KeysAction::Create {
            name: "admin".into(),
            role: "admin".into(),
        },
    })
    .await
    .unwrap();
    let key = out.lines().last().unwrap().to_string();
    assert!(key.starts_with("csk_"));
    let reply = app.get_with_key("/v1/modules", &key).await;
    assert_eq!(reply.status, 200);

    let limited = spawn_app_with(|s| {
        s.rate_limit_per_s = 1;
        s.rate_limit_burst = 3;
    })
    .await;
    let statuses: Vec<u16> =
        futures_util::future::join_all((0..6).map(|_| limited.get("/v1/module-types")))
            .await
            .iter()
            .map(|r| r.status.as_u16())
            .collect();
    assert_eq!(
        statuses.iter().filter(|s| **s == 200).count(),
        3,
        "{statuses:?}"
    );
    let over = limited.get("/v1/module-types").await;
    assert_eq!(over.status, 429);
    assert_eq!(over.problem_type(), "/problems/rate-limited");
    assert!(over.header("retry-after").is_some());
}

/// Every routed write, with its path parameters filled in.
fn writes() -> Vec<(Method, String)> {
    chainsight::http::route_table()
        .into_iter()
        .filter(|(method, _)| *method != Method::GET)
        .map(|(method, template)| {
            let mut path = String::new();
            let mut in_param = false;
            for c in template.chars() {
                match c {
                    '{' => in_param = true,
                    '}' => {
                        in_param = false;
                        path.push('x');
                    }
                    _ if in_param => {}
                    _ => path.push(c),
                }
            }
            (method, path)
        })
        .collect()
}

#[tokio::test]
async fn every_write_needs_a_key_and_a_reader_key_may_make_none() {
    let app = spawn_app().await;
    let admin = make_key(&app, None, "admin", "admin").await;
    let reader = make_key(&app, Some(&admin), "dashboard", "reader").await;
    let routes = writes();
    assert!(routes.len() > 15, "{routes:?}");
    for (method, path) in routes {
        let anonymous = app.send(method.clone(), &path, Some(json!({})), &[]).await;
        assert_eq!(anonymous.status, 401, "{method} {path}");
        let as_reader = app
            .send(
                method.clone(),
                &path,
                Some(json!({})),
                &[("x-api-key", &reader)],
            )
            .await;
        if path == "/v1/robots/describe" {
            assert_ne!(as_reader.status, 403, "describing is reading");
        } else {
            assert_eq!(as_reader.status, 403, "{method} {path}");
        }
    }
}
