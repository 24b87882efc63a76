use std::collections::BTreeSet;

use crate::helpers::{spawn_app, spec};

#[test]
fn every_route_is_in_the_spec_and_every_operation_is_routed() {
    let routed: BTreeSet<(String, String)> = chainsight::http::route_table()
        .into_iter()
        .map(|(method, path)| (method.to_string(), path.to_string()))
        .collect();
    let documented: BTreeSet<(String, String)> = spec().operations().into_iter().collect();
    let undocumented: Vec<_> = routed.difference(&documented).collect();
    let unrouted: Vec<_> = documented.difference(&routed).collect();
    assert!(
        undocumented.is_empty(),
        "routed but not in openapi.yaml: {undocumented:?}"
    );
    assert!(
        unrouted.is_empty(),
        "in openapi.yaml but not routed: {unrouted:?}"
    );
    assert!(routed.len() >= 15);
}

#[tokio::test]
async fn the_served_spec_is_the_file() {
    let app = spawn_app().await;
    let reply = app.get("/openapi.yaml").await;
    assert_eq!(reply.status, 200);
    assert_eq!(reply.header("content-type"), Some("application/yaml"));
    let served = reply.body.as_str().expect("YAML text");
    assert_eq!(served, include_str!("../../openapi.yaml"));
}
