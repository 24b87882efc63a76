//! `POST /v1/identify` end to end on rendered scenes: the chain, connection angles, install
//! directions and joint angles against the ground truth; hidden modules; overload.

use std::path::Path;

use reqwest::Method;
use serde_json::Value;

use serde_json::json;

use crate::helpers::{
    Reply, TestApp, add_hub, hide_modules, intrinsics, intrinsics_and_base, render, render_args,
    serials_of, spawn_app,
};

/// The four robots of the paper's Fig. 8 experiments.
const PAPER_ROBOTS: [&str; 4] = [
    "I-T'0-T'0-A0-t0-i0-g0",
    "I-T'0-T0-A0-i0-t0-g0",
    "I-T0-T0-A-i0-t180-g90",
    "G'-I0-T'0-L0-T'0-T0-I'0-G0",
];

/// `POST /v1/identify` with a PNG or JPEG photo as the body.
async fn identify(app: &TestApp, query: &str, photo: Vec<u8>) -> Reply {
    let content_type = if photo.starts_with(&[0xFF, 0xD8]) {
        "image/jpeg"
    } else {
        "image/png"
    };
    app.send_raw(
        Method::POST,
        &format!("/v1/identify?{query}"),
        content_type,
        photo,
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
        // Each stands on its first module, as the request says (without `base` the module the
        // chain starts from could stand on one the photo does not show).
        let query = intrinsics_and_base(&truth);
        let reply = identify(&app, &query, png).await;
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

#[tokio::test]
async fn random_robots_with_trees_and_distractors_come_back_exactly() {
    let app = spawn_app().await;
    add_hub(&app).await;
    for k in 1..=2 {
        let reply = app
            .post(
                "/v1/modules",
                json!({"serial": format!("Hub-00{k}"), "type": "Hub"}),
            )
            .await;
        assert_eq!(reply.status, 201, "{}", reply.body);
    }
    let dir = tempfile::tempdir().unwrap();
    let (mut scenes, mut skipped, mut with_hidden, mut ambiguous, mut partial) = (0, 0, 0, 0, 0);
    let (mut trees, mut inverted) = (0, 0);
    let mut angles = std::collections::BTreeSet::new();
    let mut errors = Vec::new();
    let mut seed = 100;
    while scenes < 32 {
        seed += 1;
        let (png, truth) = render_scene(&app, dir.path(), None, seed, CAMERA_4MP).await;
        let n = truth["serials"].as_array().unwrap().len();
        // A lone module has no neighbour to show which way up it stands.
        if n < 2 {
            skipped += 1;
            continue;
        }
        let chain = truth["chain"].as_str().unwrap().to_string();
        let base = truth["serials"][0].as_str().unwrap();
        // The robot's serials, as the MES that built it knows them: where it ends is known.
        let serials = serials_of(&truth);
        let query = format!(
            "{}&base={base}&expect={}",
            intrinsics(&truth),
            serials.join(",")
        );
        let reply = identify(&app, &query, png).await;
        assert_eq!(reply.status, 200, "{}", reply.body);
        // A module none of whose tags was detected is hidden from the service: the answer
        // must say something is missing, never give a chain as complete.
        let detected: std::collections::BTreeSet<&str> = reply.body["tags"]
            .as_array()
            .unwrap()
            .iter()
            .filter_map(|t| t["serial"].as_str())
            .collect();
        let hidden = truth["serials"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|s| !detected.contains(s.as_str().unwrap()))
            .count();
        if hidden > 0 {
            assert_ne!(reply.body["status"], "complete", "seed {seed}");
            let missing = &reply.body["expectation"]["missing"];
            for serial in &serials {
                if !detected.contains(serial) {
                    assert!(
                        missing.as_array().unwrap().iter().any(|m| m == serial),
                        "seed {seed}: {serial} is not named missing: {missing}"
                    );
                }
            }
            if reply.body["base"]["serial"].as_str() == Some(base) {
                every_connection_is_true(
                    &app,
                    &reply.body,
                    &truth,
                    &format!("seed {seed} {chain}"),
                )
                .await;
            } else {
                assert_ne!(
                    reply.body["status"],
                    "complete",
                    "seed {seed}: {}",
                    summary(&reply.body)
                );
            }
            with_hidden += 1;
            assert!(with_hidden < 40, "too many scenes with undetected modules");
            continue;
        }
        // A joint whose far link shows no tag trades its angle against the next connection
        // angle about the same axis: the image cannot tell, and the answer must say so.
        if reply.body["status"] == "ambiguous" {
            assert!(reply.body["alternative"].is_object());
            // A joint the two readings disagree on is never reported as determined.
            let differs = reply.body["alternative"]["differs_in"].as_array().unwrap();
            assert!(!differs.is_empty(), "{}", reply.body["alternative"]);
            for m in reply.body["modules"].as_array().unwrap() {
                if differs.contains(&m["serial"]) && m["joint_angle"].is_object() {
                    assert_eq!(m["joint_angle"]["determined"], false, "seed {seed}");
                }
            }
            ambiguous += 1;
            continue;
        }
        // A connection over the cost limit (a link seen through one poor tag, both of whose
        // poses fit badly) leaves the answer partial. It must still be honest: every
        // connection it does report is real.
        if reply.body["status"] == "partial" {
            every_connection_is_true(&app, &reply.body, &truth, &format!("seed {seed} {chain}"))
                .await;
            eprintln!("seed {seed} {chain}: partial: {}", summary(&reply.body));
            partial += 1;
            continue;
        }
        errors.extend(check_against_truth(
            &reply.body,
            &truth,
            &format!("seed {seed} {chain}"),
        ));
        assert_eq!(
            reply.body["status"],
            "complete",
            "seed {seed} {chain}: {}",
            summary(&reply.body)
        );
        let modules = reply.body["modules"].as_array().unwrap();
        for m in modules {
            if let Some(a) = m["connection_angle"].as_i64() {
                angles.insert(a);
            }
            inverted += usize::from(m["inverted"] == true);
        }
        trees += usize::from(chain.contains('['));
        scenes += 1;
    }
    errors.sort_by(f64::total_cmp);
    let median = errors[errors.len() / 2].to_degrees();
    let worst = errors.last().unwrap().to_degrees();
    eprintln!(
        "{scenes} scenes ({skipped} single modules, {with_hidden} with undetected modules, {ambiguous} ambiguous, {partial} partial), {} joints: median {median:.3}°, worst {worst:.3}°",
        errors.len()
    );
    assert!(
        median < 1.0 && worst < 3.0,
        "median {median}°, worst {worst}°"
    );
    assert_eq!(
        angles.into_iter().collect::<Vec<_>>(),
        vec![-90, 0, 90, 180]
    );
    assert!(trees >= 2, "{trees} trees");
    assert!(ambiguous * 4 <= scenes, "{ambiguous} ambiguous answers");
    assert!(partial * 8 <= scenes, "{partial} partial answers");
    assert!(inverted >= 10, "{inverted} inverted modules");
}

/// Every connection the answer reports is one the robot really has: the same parent, port,
/// connection angle and install direction (checked against the truth chain's description).
async fn every_connection_is_true(app: &TestApp, reply: &Value, truth: &Value, what: &str) {
    let described = app
        .post("/v1/robots/describe", json!({"chain": truth["chain"]}))
        .await;
    assert_eq!(described.status, 200, "{}", described.body);
    let serials = serials_of(truth);
    let truth_modules = described.body["modules"].as_array().unwrap();
    let reported = reply["modules"].as_array().unwrap();
    for m in reported {
        let at = serials
            .iter()
            .position(|s| *s == m["serial"])
            .expect("a module of the scene");
        let t = &truth_modules[at];
        assert_eq!(m["inverted"], t["inverted"], "{what}: {}", m["serial"]);
        if let Some(parent) = m["parent"].as_u64() {
            let parent_serial = &reported[parent as usize]["serial"];
            let truth_parent = t["parent"].as_u64().map(|p| serials[p as usize]);
            assert_eq!(
                parent_serial.as_str(),
                truth_parent,
                "{what}: parent of {}",
                m["serial"]
            );
            assert_eq!(m["port"], t["port"], "{what}: port of {}", m["serial"]);
            assert_eq!(
                m["connection_angle"], t["connection_angle"],
                "{what}: angle of {}",
                m["serial"]
            );
        }
    }
}

#[tokio::test]
async fn a_hidden_module_in_the_middle_is_reported_missing_not_bridged() {
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    let chain = "I-T'0-T'0-A0-t0-i0-g0";
    let (png, truth) = render_scene(&app, dir.path(), Some(chain), 1, CAMERA_4MP).await;
    // The adapter A-001 (module 3) between the large and the small modules; the base is
    // named, as the far end of what is left could stand for it as well.
    let hidden = hide_modules(&png, &truth, &[3]);
    let query = format!("{}&base=I-001", intrinsics(&truth));
    let reply = identify(&app, &query, hidden).await;
    assert_eq!(reply.status, 200, "{}", reply.body);
    let body = &reply.body;
    assert_eq!(body["status"], "partial", "{}", summary(body));
    assert!(
        body["tags"]
            .as_array()
            .unwrap()
            .iter()
            .all(|t| t["serial"] != "A-001"),
        "the adapter's tags are covered"
    );
    assert_eq!(body["chain"], "I-T'0-T'0", "{}", summary(body));
    let unattached: Vec<&str> = body["unattached"]
        .as_array()
        .unwrap()
        .iter()
        .map(|u| u["serial"].as_str().unwrap())
        .collect();
    // The painted boxes also cover the small joint t-001 next to the adapter.
    assert_eq!(unattached, ["g-001", "i-001"], "{}", summary(body));
    let gap = &body["gaps"][0];
    assert_eq!(
        gap["between"],
        json!(["T-002", "i-001"]),
        "{}",
        body["gaps"]
    );
    every_connection_is_true(&app, body, &truth, chain).await;
}

#[tokio::test]
async fn overload_gets_503_with_retry_after_and_every_accepted_photo_is_right() {
    let app = crate::helpers::spawn_app_with(|s| {
        s.workers = Some(1);
        s.queue_depth = 1;
    })
    .await;
    let dir = tempfile::tempdir().unwrap();
    let chain = "I-T'0-T0-A0-i0-t0-g0";
    let (png, truth) = render_scene(&app, dir.path(), Some(chain), 2, CAMERA_4MP).await;
    let query = intrinsics_and_base(&truth);
    let app = std::sync::Arc::new(app);
    let requests: Vec<_> = (0..8)
        .map(|_| {
            let (app, png, query) = (app.clone(), png.clone(), query.clone());
            tokio::spawn(async move { identify(&app, &query, png).await })
        })
        .collect();
    let (mut accepted, mut refused) = (0, 0);
    for r in requests {
        let reply = r.await.unwrap();
        match reply.status.as_u16() {
            200 => {
                assert_eq!(reply.body["chain"], chain);
                assert_eq!(reply.body["status"], "complete");
                accepted += 1;
            }
            503 => {
                assert_eq!(reply.problem_type(), "/problems/busy");
                let after: u64 = reply.header("retry-after").unwrap().parse().unwrap();
                assert!(after >= 1);
                refused += 1;
            }
            other => panic!("unexpected {other}: {}", reply.body),
        }
    }
    assert_eq!(accepted + refused, 8, "every request answered");
    assert!(
        accepted >= 2 && refused >= 1,
        "{accepted} accepted, {refused} refused"
    );
    assert_eq!(app.get("/healthz").await.status, 200);
    // Every accepted photo is an identification on record; a refused one left nothing.
    let stored = app.get("/v1/identifications?state=done").await;
    assert_eq!(stored.body["items"].as_array().unwrap().len(), accepted);
    let again = identify(&app, &query, png).await;
    assert_eq!(again.status, 200, "healthy afterwards: {}", again.body);
}

/// `chainsight identify` runs the pipeline's entry on a file, against a database of its own:
/// its answer is the one the service gives for the same photo and options.
#[tokio::test]
async fn the_identify_command_answers_as_the_service_does() {
    let (photo, jpeg, truth) = example("fig8a-manipulator");
    let c = &truth["camera"];
    let dir = tempfile::tempdir().unwrap();
    let answer = chainsight::identify_command::run(chainsight::identify_command::IdentifyArgs {
        database: dir.path().join("offline.db"),
        options: json!({"fx": c["fx"], "fy": c["fy"], "cx": c["cx"], "cy": c["cy"], "base": truth["serials"][0]}).to_string(),
        photos: vec![photo],
    })
    .await
    .unwrap();
    let answer = serde_json::to_value(&answer).unwrap();
    assert_eq!(answer["status"], "complete", "{}", summary(&answer));
    assert_eq!(answer["chain"], truth["chain"]);

    let app = spawn_app().await;
    let reply = identify(&app, &intrinsics_and_base(&truth), jpeg).await;
    assert_eq!(reply.status, 200, "{}", reply.body);
    for key in [
        "status",
        "chain",
        "serials",
        "joint_states",
        "unattached",
        "urdf",
    ] {
        assert_eq!(reply.body[key], answer[key], "{key}");
    }
}

/// A robot that does not end in a tool: nothing in the photo says no module sits on its last
/// port, so it is `partial` with an open end until `expect` says where it ends.
#[tokio::test]
async fn a_chain_end_that_is_not_a_tool_is_open_until_expect_settles_it() {
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    let chain = "I-T0-T90";
    let (png, truth) = render_scene(&app, dir.path(), Some(chain), 3, CAMERA_4MP).await;
    let serials = serials_of(&truth);

    // Read from the default rule's base, the chain is open at both ends: its first module may
    // stand on one the photo does not show.
    let unsaid = identify(&app, &intrinsics(&truth), png.clone()).await;
    assert_eq!(
        unsaid.body["status"],
        "partial",
        "{}",
        summary(&unsaid.body)
    );
    let ends = unsaid.body["open_ends"].as_array().unwrap();
    assert_eq!(ends.len(), 2, "{ends:?}");
    assert_eq!(ends[0]["serial"], serials[0]);
    assert_eq!(ends[0]["port"], "input");

    let query = intrinsics_and_base(&truth);
    let open = identify(&app, &query, png.clone()).await;
    assert_eq!(open.status, 200, "{}", open.body);
    assert_eq!(open.body["chain"], chain, "{}", summary(&open.body));
    assert_eq!(open.body["status"], "partial", "{}", summary(&open.body));
    let ends = open.body["open_ends"].as_array().unwrap();
    assert_eq!(ends.len(), 1, "{ends:?}");
    assert_eq!(ends[0]["serial"], serials[2]);
    assert_eq!(ends[0]["port"], "output");
    assert!(open.body["expectation"].is_null());

    let all = serials.join(",");
    for settled in [format!("expect={all}"), "expect_modules=3".to_string()] {
        let reply = identify(&app, &format!("{query}&{settled}"), png.clone()).await;
        assert_eq!(
            reply.body["status"],
            "complete",
            "{settled}: {}",
            summary(&reply.body)
        );
        assert_eq!(reply.body["expectation"]["met"], true);
        assert_eq!(reply.body["chain"], chain);
    }

    // One module more than the photo shows: named missing, never complete.
    let reply = identify(&app, &format!("{query}&expect={all},g-001"), png.clone()).await;
    assert_eq!(reply.body["status"], "partial", "{}", summary(&reply.body));
    assert_eq!(reply.body["expectation"]["missing"], json!(["g-001"]));
    assert_eq!(reply.body["expectation"]["placed"], 3);
    // One fewer: the placed one not expected is extra.
    let fewer = serials[..2].join(",");
    let reply = identify(&app, &format!("{query}&expect={fewer}"), png.clone()).await;
    assert_eq!(reply.body["status"], "partial");
    assert_eq!(reply.body["expectation"]["extra"], json!([serials[2]]));
    let reply = identify(&app, &format!("{query}&expect_modules=4"), png.clone()).await;
    assert_eq!(reply.body["status"], "partial");
    assert_eq!(reply.body["expectation"]["met"], false);

    // Malformed expectations are refused before any work, and store nothing.
    for bad in [
        "expect=I-001,,T-001",
        "expect=I-001&expect_modules=2",
        "expect_modules=0",
        "expect=T-001,T-001",
    ] {
        let reply = identify(&app, &format!("{query}&{bad}"), png.clone()).await;
        assert_eq!(reply.status, 400, "{bad}: {}", reply.body);
        assert_eq!(reply.problem_type(), "/problems/bad-query");
    }
    let detections = app
        .send_raw(
            Method::POST,
            &format!("/v1/detections?{query}&expect_modules=3"),
            "image/png",
            png,
        )
        .await;
    assert_eq!(detections.status, 400, "{}", detections.body);
}

/// A requested base the photo does not show: the answer says which module it starts from and
/// stays partial, whatever else fits.
#[tokio::test]
async fn a_requested_base_that_is_not_seen_keeps_the_answer_partial() {
    let (_, jpeg, truth) = example("fig8a-manipulator");
    let app = spawn_app().await;
    let query = format!("{}&base=I-002", intrinsics(&truth));
    let reply = identify(&app, &query, jpeg).await;
    assert_eq!(reply.status, 200, "{}", reply.body);
    assert_eq!(reply.body["status"], "partial", "{}", summary(&reply.body));
    assert_eq!(reply.body["base"]["rule"], "default");
    assert_eq!(reply.body["base"]["serial"], reply.body["serials"][0]);
    let first = reply.body["serials"][0].as_str().unwrap();
    let warned = reply.body["warnings"].as_array().unwrap().iter().any(|w| {
        let w = w.as_str().unwrap();
        w.contains("I-002") && w.contains(&format!("starts from {first}"))
    });
    assert!(warned, "{}", reply.body["warnings"]);
}

/// A rendered scene shipped in `examples/`: its path, its bytes and its ground truth.
fn example(name: &str) -> (std::path::PathBuf, Vec<u8>, Value) {
    let examples = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples");
    let photo = examples.join(format!("{name}.jpg"));
    let truth =
        serde_json::from_slice(&std::fs::read(examples.join(format!("{name}.json"))).unwrap())
            .unwrap();
    (photo.clone(), std::fs::read(photo).unwrap(), truth)
}

/// One leg of the paper's biped, the other hidden: what is left is a chain that ends in a tool
/// and starts from a module that could stand on the world. Without `base` nothing tells it from
/// a whole robot, so it is not `complete`: its start is an open end.
#[tokio::test]
async fn half_a_biped_is_not_taken_for_a_whole_robot() {
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    let chain = PAPER_ROBOTS[3];
    let (png, truth) = render_scene(&app, dir.path(), Some(chain), 4, CAMERA_4MP).await;
    let serials = serials_of(&truth);
    // G', I and T' of the first leg.
    let hidden = hide_modules(&png, &truth, &[0, 1, 2]);
    let reply = identify(&app, &intrinsics(&truth), hidden).await;
    assert_eq!(reply.status, 200, "{}", reply.body);
    let body = &reply.body;
    assert_ne!(body["status"], "complete", "{}", summary(body));
    let placed = serials_of(body);
    assert!(
        placed.iter().all(|s| serials[3..].contains(s)),
        "{placed:?}"
    );
    if body["status"] == "partial" {
        let ends = body["open_ends"].as_array().unwrap();
        assert!(
            ends.iter().any(|e| e["serial"] == body["serials"][0]),
            "the start is open: {ends:?}"
        );
    }
}

/// The warnings that name a module out of service.
fn status_warnings(reply: &Value) -> Vec<String> {
    reply["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|w| w.as_str())
        .filter(|w| w.contains(", which is "))
        .map(str::to_string)
        .collect()
}

#[tokio::test]
async fn a_change_to_the_inventory_counts_from_the_next_photo_whoever_makes_it() {
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    let chain = "I-T'0-T'0-A0-t0-i0-g0";
    let (png, truth) = render_scene(&app, dir.path(), Some(chain), 2, CAMERA_4MP).await;
    let query = intrinsics_and_base(&truth);
    let first = identify(&app, &query, png.clone()).await;
    assert_eq!(first.status, 200, "{}", first.body);
    let seen: Vec<&str> = first.body["tags"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|t| t["serial"].as_str())
        .collect();
    assert!(
        seen.contains(&"A-001") && seen.contains(&"t-001"),
        "{seen:?}"
    );
    assert_eq!(status_warnings(&first.body), Vec::<String>::new());

    // Through the service: the adapter is retired.
    let retired = app
        .send(Method::POST, "/v1/modules/A-001/retire", None, &[])
        .await;
    assert_eq!(retired.status, 200, "{}", retired.body);
    let second = identify(&app, &query, png.clone()).await;
    let warnings = status_warnings(&second.body);
    assert!(!warnings.is_empty(), "{}", summary(&second.body));
    assert!(
        warnings
            .iter()
            .all(|w| w.ends_with("A-001, which is retired")),
        "{warnings:?}"
    );

    // Behind the service's back, as another process on the same file would: a small joint
    // is marked damaged.
    let other = sqlx::SqlitePool::connect(&format!("sqlite://{}", app.db_path.display()))
        .await
        .unwrap();
    sqlx::query("UPDATE modules SET status = 'damaged' WHERE serial = 't-001'")
        .execute(&other)
        .await
        .unwrap();
    other.close().await;
    let third = identify(&app, &query, png).await;
    let warnings = status_warnings(&third.body);
    assert!(
        warnings
            .iter()
            .any(|w| w.ends_with("t-001, which is damaged")),
        "{warnings:?}"
    );
    assert!(
        warnings
            .iter()
            .any(|w| w.ends_with("A-001, which is retired")),
        "{warnings:?}"
    );
}
