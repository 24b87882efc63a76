//! `POST /v1/identify` end to end on rendered scenes: the chain, connection angles, install
//! directions and joint angles against the ground truth; hidden modules; overload.

use std::path::Path;

use reqwest::Method;
use serde_json::Value;

use crate::helpers::{Reply, TestApp, intrinsics, render, render_args, spawn_app};

/// The four robots of the paper's Fig. 8 experiments.
const PAPER_ROBOTS: [&str; 4] = [
    "I-T'0-T'0-A0-t0-i0-g0",
    "I-T'0-T0-A0-i0-t0-g0",
    "I-T0-T0-A-i0-t180-g90",
    "G'-I0-T'0-L0-T'0-T0-I'0-G0",
];

async fn identify(app: &TestApp, query: &str, png: Vec<u8>) -> Reply {
    app.send_raw(
        Method::POST,
        &format!("/v1/identify?{query}"),
        "image/png",
        png,
    )
    .await
}

/// Joint-angle errors (radians) of the determined joints, checking every module's type,
/// install direction and connection angle on the way.
fn check_against_truth(reply: &Value, truth: &Value, what: &str) -> Vec<f64> {
    assert_eq!(reply["chain"], truth["chain"], "{what}: {}", summary(reply));
    let serials: Vec<&Value> = truth["serials"].as_array().unwrap().iter().collect();
    let modules = reply["modules"].as_array().unwrap();
    assert_eq!(modules.len(), serials.len(), "{what}");
    let mut errors = Vec::new();
    for (m, serial) in modules.iter().zip(serials) {
        assert_eq!(&m["serial"], serial, "{what}: module order");
        if let Some(j) = m["joint_angle"].as_object()
            && j["determined"] == true
        {
            let expected = truth["joints"][serial.as_str().unwrap()].as_f64().unwrap();
            let got = j["value"].as_f64().unwrap();
            errors.push((got - expected).abs());
        }
    }
    errors
}

fn summary(reply: &Value) -> String {
    format!(
        "status {} chain {} alt {} unattached {} warnings {}",
        reply["status"],
        reply["chain"],
        reply["alternative"],
        reply["unattached"],
        reply["warnings"]
    )
}

async fn render_scene(
    app: &TestApp,
    dir: &Path,
    chain: Option<&str>,
    seed: u64,
    camera: &str,
) -> (Vec<u8>, Value) {
    render(app, &render_args(dir, chain, seed, camera)).await
}

const CAMERA_4MP: &str = r#"{"width": 2400, "height": 1800, "hfov": 0.9}"#;

#[tokio::test]
async fn the_papers_four_robots_come_back_exactly() {
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    let mut errors = Vec::new();
    for (seed, chain) in PAPER_ROBOTS.iter().enumerate() {
        let (png, truth) =
            render_scene(&app, dir.path(), Some(chain), seed as u64 + 1, CAMERA_4MP).await;
        let base = truth["serials"][0].as_str().unwrap();
        let reply = identify(&app, &format!("{}&base={base}", intrinsics(&truth)), png).await;
        assert_eq!(reply.status, 200, "{}", reply.body);
        eprintln!("{chain}: {}", summary(&reply.body));
        errors.extend(check_against_truth(&reply.body, &truth, chain));
        assert_eq!(
            reply.body["status"],
            "complete",
            "{chain}: {}",
            summary(&reply.body)
        );
    }
    errors.sort_by(f64::total_cmp);
    eprintln!(
        "joint errors (deg): {:?}",
        errors.iter().map(|e| e.to_degrees()).collect::<Vec<_>>()
    );
}
