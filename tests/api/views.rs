//! `POST /v1/identify` with several photos of one robot: cameras registered through shared
//! links, one chain from all of them, a moved robot left out, and bad requests refused.

use serde_json::{Value, json};

use crate::helpers::{
    TestApp, cover_corner_of_tags, hide_modules, hide_tags, render, render_args, serials_of,
    spawn_app,
};

const BIPED: &str = "G'-I0-T'0-L0-T'0-T0-I'0-G0";

/// The camera of a view around the robot, azimuth and elevation in radians, far enough to
/// see it whole.
fn camera(azimuth: f64, elevation: f64) -> String {
    json!({
        "width": 1600, "height": 1200, "hfov": 0.9,
        "azimuth": azimuth, "elevation": elevation,
    })
    .to_string()
}

/// Render settings for the robot of `truth` as it stood: its serials and joint angles.
fn same_robot_as(args: &mut chainsight::scenes::RenderArgs, truth: &Value) {
    args.serials = Some(serials_of(truth).join(","));
    args.joints = Some(truth["joints"].to_string());
}

/// Photos of `chain` in one configuration (the first view's, drawn from `seed`, unless
/// `joints` gives it) from each of `cameras`: the image bytes and each view's truth.
async fn views(
    app: &TestApp,
    dir: &std::path::Path,
    chain: &str,
    seed: u64,
    cameras: &[String],
    joints: Option<&Value>,
) -> (Vec<Vec<u8>>, Vec<Value>) {
    let mut photos = Vec::new();
    let mut truths: Vec<Value> = Vec::new();
    for (k, camera) in cameras.iter().enumerate() {
        let mut args = render_args(dir, Some(chain), seed, camera);
        args.out = dir.join(format!("view{seed}-{k}.png"));
        if let Some(first) = truths.first() {
            same_robot_as(&mut args, first);
        } else if let Some(joints) = joints {
            args.joints = Some(joints.to_string());
        }
        let (png, truth) = render(app, &args).await;
        photos.push(png);
        truths.push(truth);
    }
    (photos, truths)
}

fn summary(reply: &Value) -> String {
    let how: Vec<&Value> = reply["photos"]
        .as_array()
        .map(|p| p.iter().map(|p| &p["registration"]).collect())
        .unwrap_or_default();
    format!(
        "status {} chain {} photos {how:?} unattached {} open {} warnings {}",
        reply["status"], reply["chain"], reply["unattached"], reply["open_ends"], reply["warnings"]
    )
}

fn options(truth: &Value) -> Value {
    let c = &truth["camera"];
    json!({
        "fx": c["fx"], "fy": c["fy"], "cx": c["cx"], "cy": c["cy"],
        "base": truth["serials"][0],
    })
}

/// The biped from three sides, each photo with some modules painted over: photo 0 shows
/// modules 0–4, photo 1 modules 3–7, photo 2 all but 3 and 4.
async fn biped_in_parts(app: &TestApp, dir: &std::path::Path) -> (Vec<Vec<u8>>, Vec<Value>) {
    let cameras: Vec<String> = [0.3, 2.4, 4.5].iter().map(|a| camera(*a, 0.5)).collect();
    let (photos, truths) = views(app, dir, BIPED, 4, &cameras, None).await;
    let hidden: [&[usize]; 3] = [&[5, 6, 7], &[0, 1, 2], &[3, 4]];
    let photos = photos
        .iter()
        .zip(&truths)
        .zip(hidden)
        .map(|((png, truth), hide)| hide_modules(png, truth, hide))
        .collect();
    (photos, truths)
}

/// The biped in three photos from around it, each with some modules hidden (painted over),
/// so none shows it all: each alone is not the complete robot; together they are, exactly,
/// with every joint within half a degree.
#[tokio::test]
async fn three_photos_of_the_biped_give_it_complete_where_each_alone_does_not() {
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    let (photos, truths) = biped_in_parts(&app, dir.path()).await;
    let truth = &truths[0];
    let options = options(truth);
    for (k, photo) in photos.iter().enumerate() {
        let alone = app
            .send_photos(
                "/v1/identify",
                std::slice::from_ref(photo),
                Some(options.clone()),
            )
            .await;
        assert_eq!(alone.status, 200, "{}", alone.body);
        eprintln!("photo {k} alone: {}", summary(&alone.body));
        assert!(
            alone.body["status"] != "complete" || alone.body["chain"] != BIPED,
            "photo {k} alone already gives the whole robot: {}",
            summary(&alone.body)
        );
    }
    let together = app
        .send_photos("/v1/identify", &photos, Some(options))
        .await;
    assert_eq!(together.status, 200, "{}", together.body);
    let body = &together.body;
    eprintln!("together: {}", summary(body));
    assert_eq!(body["chain"], BIPED, "{}", summary(body));
    assert_eq!(body["serials"], truth["serials"]);
    assert_eq!(body["status"], "complete", "{}", summary(body));
    let photos_answer = body["photos"].as_array().unwrap();
    assert_eq!(photos_answer.len(), 3);
    for p in photos_answer {
        assert!(
            ["reference", "registered"].contains(&p["registration"].as_str().unwrap()),
            "{p}"
        );
        assert!(p["rms_px"].as_f64().unwrap() < 1.5, "{}", p["rms_px"]);
    }
    for m in body["modules"].as_array().unwrap() {
        let Some(joint) = m["joint_angle"].as_object() else {
            continue;
        };
        assert_eq!(joint["determined"], true, "{m}");
        let serial = m["serial"].as_str().unwrap();
        let expected = truth["joints"][serial].as_f64().unwrap();
        let error = (joint["value"].as_f64().unwrap() - expected)
            .abs()
            .to_degrees();
        assert!(error < 0.5, "{serial}: {error}°");
    }
    // The record keeps every photo: an overlay for each, none past the last.
    let id = body["id"].as_str().unwrap();
    let record = app.get(&format!("/v1/identifications/{id}")).await;
    assert_eq!(record.body["photo"]["count"], 3);
    for k in 0..3 {
        let (status, kind, png) = app
            .get_bytes(&format!("/v1/identifications/{id}/overlay.png?photo={k}"))
            .await;
        assert_eq!(status, 200);
        assert_eq!(kind, "image/png");
        assert!(png.starts_with(b"\x89PNG"));
    }
    let (status, ..) = app
        .get_bytes(&format!("/v1/identifications/{id}/overlay.png?photo=3"))
        .await;
    assert_eq!(status, 404);
}

const ARM: &str = "I-T'0-T'0-A0-t0-i0-g0";

/// Three photos of the arm, the last taken after a joint near the base turned: it is reported
/// `moved` and left out, and the answer is the robot as the other two show it.
#[tokio::test]
async fn a_photo_taken_after_the_robot_moved_is_reported_and_left_out() {
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    let cameras: Vec<String> = [0.4, 1.6].iter().map(|a| camera(*a, 0.5)).collect();
    let (mut photos, truths) = views(&app, dir.path(), ARM, 2, &cameras, None).await;
    let truth = &truths[0];
    let mut turned = truth["joints"].clone();
    let second = truth["serials"][1].as_str().unwrap();
    turned[second] = json!(turned[second].as_f64().unwrap() + 0.6);
    let (moved, _) = views(&app, dir.path(), ARM, 3, &[camera(2.8, 0.5)], Some(&turned)).await;
    photos.extend(moved);

    let options = options(truth);
    let reply = app
        .send_photos("/v1/identify", &photos, Some(options))
        .await;
    assert_eq!(reply.status, 200, "{}", reply.body);
    let body = &reply.body;
    let how: Vec<&str> = body["photos"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["registration"].as_str().unwrap())
        .collect();
    assert_eq!(how[2], "moved", "{}", summary(body));
    assert!(
        how[..2]
            .iter()
            .all(|h| ["reference", "registered"].contains(h)),
        "{how:?}"
    );
    assert!(
        body["photos"][2]["reason"]
            .as_str()
            .unwrap()
            .contains("moved")
    );
    assert!(body["photos"][2]["camera_in_base"].is_null());
    assert_eq!(body["chain"], ARM, "{}", summary(body));
    assert_eq!(body["status"], "complete", "{}", summary(body));
    for m in body["modules"].as_array().unwrap() {
        let Some(joint) = m["joint_angle"]
            .as_object()
            .filter(|j| j["determined"] == true)
        else {
            continue;
        };
        let serial = m["serial"].as_str().unwrap();
        let expected = truth["joints"][serial].as_f64().unwrap();
        let error = (joint["value"].as_f64().unwrap() - expected)
            .abs()
            .to_degrees();
        assert!(
            error < 0.5,
            "{serial}: {error}° (the moved photo was averaged in?)"
        );
    }
}

/// No photo, more photos than configured, photos of different sizes: each a clear problem,
/// and the refused ones store nothing.
#[tokio::test]
async fn photo_sets_that_cannot_be_identified_together_are_refused() {
    let app = crate::helpers::spawn_app_with(|s| s.max_photos = 2).await;
    let dir = tempfile::tempdir().unwrap();
    let (photos, truths) = views(&app, dir.path(), ARM, 2, &[camera(0.4, 0.5)], None).await;
    let options = options(&truths[0]);

    let none = app
        .send_photos("/v1/identify", &[], Some(options.clone()))
        .await;
    assert_eq!(none.status, 400, "{}", none.body);
    assert!(
        none.body["detail"]
            .as_str()
            .unwrap()
            .contains("no `image` part")
    );

    let three = vec![photos[0].clone(); 3];
    let many = app
        .send_photos("/v1/identify", &three, Some(options.clone()))
        .await;
    assert_eq!(many.status, 413, "{}", many.body);
    assert!(many.body["detail"].as_str().unwrap().contains("limit of 2"));
    let stored = app.get("/v1/identifications").await;
    assert!(stored.body["items"].as_array().unwrap().is_empty());

    let smaller = json!({"width": 1280, "height": 960, "hfov": 0.9, "azimuth": 1.0}).to_string();
    let (other, _) = views(&app, dir.path(), ARM, 5, &[smaller], None).await;
    let mixed = vec![photos[0].clone(), other[0].clone()];
    let reply = app.send_photos("/v1/identify", &mixed, Some(options)).await;
    assert_eq!(reply.status, 422, "{}", reply.body);
    assert!(
        reply.body["detail"].as_str().unwrap().contains("one size"),
        "{}",
        reply.body
    );
}

/// A photo of the arm of `truth` (seed 2) from where `suggestion`, a `next_photo` entry, says.
async fn arm_photo_from(
    app: &TestApp,
    dir: &std::path::Path,
    truth: &Value,
    suggestion: &Value,
) -> Vec<u8> {
    let there = json!({
        "width": 1600, "height": 1200, "hfov": 0.9,
        "azimuth": suggestion["azimuth_deg"].as_f64().unwrap().to_radians(),
        "elevation": suggestion["elevation_deg"].as_f64().unwrap().to_radians(),
    })
    .to_string();
    let mut args = render_args(dir, Some(ARM), 2, &there);
    args.out = dir.join(format!("{}.png", suggestion["item"].as_str().unwrap()));
    same_robot_as(&mut args, truth);
    render(app, &args).await.0
}

/// `first` and a photo of the arm from where `suggestion` says, sent together: the whole arm,
/// `complete`. The answer.
async fn arm_settled_from(
    app: &TestApp,
    dir: &std::path::Path,
    truth: &Value,
    first: Vec<u8>,
    suggestion: &Value,
    options: Value,
) -> Value {
    let second = arm_photo_from(app, dir, truth, suggestion).await;
    let both = app
        .send_photos("/v1/identify", &[first, second], Some(options))
        .await;
    assert_eq!(both.status, 200, "{}", both.body);
    assert_eq!(both.body["chain"], ARM, "{}", summary(&both.body));
    assert_eq!(both.body["status"], "complete", "{}", summary(&both.body));
    both.body
}

/// The arm with its gripper's tags hidden: the answer is `partial` with an open end, and the
/// next photo it suggests names the module before the gripper and the port it lacks. A photo
/// from the suggested direction, sent with the first, gives the whole arm; then nothing more
/// is suggested.
#[tokio::test]
async fn the_suggested_next_photo_names_the_hidden_side_and_settles_it() {
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    let (photos, truths) = views(&app, dir.path(), ARM, 2, &[camera(0.4, 0.5)], None).await;
    let truth = &truths[0];
    let gripper = truth["serials"].as_array().unwrap().len() - 1;
    let first = hide_modules(&photos[0], truth, &[gripper]);
    let options = options(truth);

    let alone = app
        .send_photos(
            "/v1/identify",
            std::slice::from_ref(&first),
            Some(options.clone()),
        )
        .await;
    assert_eq!(alone.status, 200, "{}", alone.body);
    assert_eq!(alone.body["status"], "partial", "{}", summary(&alone.body));
    let before_gripper = truth["serials"][gripper - 1].as_str().unwrap();
    let suggestions = alone.body["next_photo"].as_array().unwrap();
    let open = suggestions
        .iter()
        .find(|s| s["item"] == "open_end" && s["serial"] == before_gripper)
        .unwrap_or_else(|| panic!("no open end of {before_gripper}: {suggestions:?}"));
    assert!(open["side"].as_str().unwrap().contains("port"), "{open}");
    assert!(
        open["say"].as_str().unwrap().contains(before_gripper),
        "{open}"
    );
    assert!(open["walk_deg"].is_number());

    let both = arm_settled_from(&app, dir.path(), truth, first, open, options).await;
    assert_eq!(both["next_photo"], json!([]));
}

/// The arm (seed 2) from one side, `hide` painting over some of its tags, sent alone with
/// `expect` naming every serial: its truth, that photo, the options sent and the answer.
async fn arm_sent_alone(
    app: &TestApp,
    dir: &std::path::Path,
    hide: impl FnOnce(&[u8], &Value) -> Vec<u8>,
) -> (Value, Vec<u8>, Value, Value) {
    let (photos, mut truths) = views(app, dir, ARM, 2, &[camera(0.4, 0.5)], None).await;
    let truth = truths.remove(0);
    let first = hide(&photos[0], &truth);
    let mut options = options(&truth);
    options["expect"] = json!(serials_of(&truth).join(","));
    let alone = app
        .send_photos(
            "/v1/identify",
            std::slice::from_ref(&first),
            Some(options.clone()),
        )
        .await;
    assert_eq!(alone.status, 200, "{}", alone.body);
    (truth, first, options, alone.body)
}

/// The arm with the tags of its small `i` module's input link hidden: that link's pose comes
/// only through its connection to the `t` before it, which turns about the same axis as the
/// `i`'s own joint, so the photo cannot tell the connection angle from the joint angle. The
/// next photo asked for names the `i` and its input link (the side not seen; its output link
/// was), and a photo from there, sent with the first, settles both.
#[tokio::test]
async fn an_i_modules_unseen_input_link_is_the_side_asked_for() {
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    let (truth, first, options, alone) = arm_sent_alone(&app, dir.path(), |png, truth| {
        let i = serials_of(truth).len() - 2;
        hide_tags(png, truth, |tag| {
            tag["module"] == json!(i) && tag["slot"].as_str().unwrap().starts_with("input")
        })
    })
    .await;
    let serials = serials_of(&truth);
    let i = serials.len() - 2;
    assert_eq!(alone["status"], "ambiguous", "{}", summary(&alone));
    assert_eq!(
        alone["modules"][i]["joint_angle"]["determined"], false,
        "{}",
        alone["modules"][i]
    );
    let suggestions = alone["next_photo"].as_array().unwrap();
    let joint = suggestions
        .iter()
        .find(|s| s["item"] == "undetermined_joint" && s["serial"] == serials[i])
        .unwrap_or_else(|| panic!("nothing asks for {}'s joint: {suggestions:?}", serials[i]));
    assert!(
        joint["side"].as_str().unwrap().contains("link `input`"),
        "{joint}"
    );

    let both = arm_settled_from(&app, dir.path(), &truth, first, joint, options).await;
    assert_eq!(both["next_photo"], json!([]));
}

/// The same arm with a corner of each of the `i`'s input-link tags covered, so that the
/// detector reads none of them: the readings the detected tags fit equally (its connection
/// angle against its joint) put different tags where those stand, and the pixels that still
/// show tell which. The answer is the exact arm, `complete`, the joint determined and right.
#[tokio::test]
async fn tags_too_covered_to_decode_still_tell_an_i_modules_readings_apart() {
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    let input_of_i = |truth: &Value, tag: &Value| {
        let i = serials_of(truth).len() - 2;
        tag["module"] == json!(i) && tag["slot"].as_str().unwrap().starts_with("input")
    };
    let (truth, _, _, alone) = arm_sent_alone(&app, dir.path(), |png, truth| {
        cover_corner_of_tags(png, truth, 0.4, |tag| input_of_i(truth, tag))
    })
    .await;
    let covered: Vec<&Value> = truth["tags"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|t| input_of_i(&truth, t) && t["visible"] == true)
        .map(|t| &t["id"])
        .collect();
    assert!(!covered.is_empty(), "no input-link tag of the i in view");
    let detected: Vec<&Value> = alone["tags"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| &t["id"])
        .collect();
    assert!(
        covered.iter().all(|id| !detected.contains(id)),
        "a covered tag was still detected: {covered:?} in {detected:?}"
    );
    assert_eq!(alone["status"], "complete", "{}", summary(&alone));
    assert_eq!(alone["chain"], truth["chain"]);
    assert_eq!(serials_of(&alone), serials_of(&truth));
    let i = serials_of(&truth).len() - 2;
    let joint = &alone["modules"][i]["joint_angle"];
    assert_eq!(joint["determined"], true, "{joint}");
    let serial = serials_of(&truth)[i];
    let truth_angle = truth["joints"][serial].as_f64().unwrap();
    let angle = joint["value"].as_f64().unwrap();
    let off = (angle - truth_angle + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
        - std::f64::consts::PI;
    assert!(
        off.abs() < 2f64.to_radians(),
        "{angle} against {truth_angle}"
    );
    assert!(
        alone["warnings"].as_array().unwrap().iter().any(|w| w
            .as_str()
            .unwrap()
            .contains("readings that the detected tags fit equally")),
        "{}",
        alone["warnings"]
    );
}

/// The arm with its gripper's tags hidden and `expect` naming every serial: the gripper is
/// `missing`, and the next photo asked for it looks at the one port the photo shows free (the
/// output of the module before the gripper), from a side the photo has not seen. A photo from
/// there, sent with the first, gives the whole arm.
#[tokio::test]
async fn a_module_expected_but_never_seen_is_looked_for_at_the_free_port_it_must_stand_on() {
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    let (truth, first, options, alone) = arm_sent_alone(&app, dir.path(), |png, truth| {
        hide_modules(png, truth, &[serials_of(truth).len() - 1])
    })
    .await;
    let serials = serials_of(&truth);
    let gripper = serials.len() - 1;
    assert_eq!(alone["status"], "partial", "{}", summary(&alone));
    assert_eq!(alone["expectation"]["missing"], json!([serials[gripper]]));
    let suggestions = alone["next_photo"].as_array().unwrap();
    let missing = suggestions
        .iter()
        .find(|s| s["item"] == "missing" && s["serial"] == serials[gripper])
        .unwrap_or_else(|| panic!("nothing asks for {}: {suggestions:?}", serials[gripper]));
    assert!(
        missing["say"].as_str().unwrap().contains(serials[gripper]),
        "{missing}"
    );
    // A unit vector, as every suggestion's direction (a port seen at 45° is the sum of two).
    for s in suggestions {
        let length = s["direction"].as_array().unwrap().iter();
        let length = length
            .map(|v| v.as_f64().unwrap().powi(2))
            .sum::<f64>()
            .sqrt();
        assert!((length - 1.0).abs() < 1e-9, "{s}");
    }
    let open_end = &alone["open_ends"][0];
    assert_eq!(
        open_end["serial"],
        serials[gripper - 1],
        "{}",
        alone["open_ends"]
    );
    let port = format!(
        "port `{}` of {}",
        open_end["port"].as_str().unwrap(),
        serials[gripper - 1]
    );
    assert!(
        missing["say"].as_str().unwrap().contains(&port),
        "{missing}"
    );
    // Not from where the photo was taken: that photo showed no gripper there.
    assert!(
        missing["walk_deg"].as_f64().unwrap().abs() >= 15.0,
        "{missing}"
    );

    let both = arm_settled_from(&app, dir.path(), &truth, first, missing, options).await;
    assert_eq!(both["expectation"]["met"], true);
}

/// The arm with its gripper hidden, and a photo from the same place that shows the gripper
/// alone (every other module painted over): that photo shares no link with the first and is
/// left out, so the gripper is still `missing`; the suggestion says which photo showed it,
/// not that none has.
#[tokio::test]
async fn a_module_only_a_photo_left_out_shows_is_asked_for_with_the_rest_of_the_robot() {
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    let mut gripper_alone = None;
    let (truth, first, options, _) = arm_sent_alone(&app, dir.path(), |png, truth| {
        let gripper = serials_of(truth).len() - 1;
        let others: Vec<usize> = (0..gripper).collect();
        gripper_alone = Some(hide_modules(png, truth, &others));
        hide_modules(png, truth, &[gripper])
    })
    .await;
    let serials = serials_of(&truth);
    let gripper = &serials[serials.len() - 1];
    let both = app
        .send_photos(
            "/v1/identify",
            &[first, gripper_alone.unwrap()],
            Some(options),
        )
        .await;
    assert_eq!(both.status, 200, "{}", both.body);
    assert_eq!(
        both.body["photos"][1]["registration"],
        "unconnected",
        "{}",
        summary(&both.body)
    );
    assert_eq!(both.body["expectation"]["missing"], json!([gripper]));
    let suggestions = both.body["next_photo"].as_array().unwrap();
    let missing = suggestions
        .iter()
        .find(|s| s["item"] == "missing" && s["serial"] == *gripper)
        .unwrap_or_else(|| panic!("nothing asks for {gripper}: {suggestions:?}"));
    let say = missing["say"].as_str().unwrap();
    assert!(say.contains("photo 2 showed it"), "{say}");
    assert!(!say.contains("no photo has shown it"), "{say}");
    // A detection the tree cannot place: `unattached`, with the photo that showed it.
    assert_eq!(
        both.body["unattached"],
        json!([seen_only_in_photo_1(gripper, "g")]),
        "{}",
        summary(&both.body)
    );
}

/// What `unattached` says of a module only photo 1 showed, when that photo was left out.
fn seen_only_in_photo_1(serial: impl serde::Serialize, code: &str) -> Value {
    json!({
        "serial": serial, "type": code,
        "reason": "seen only in photo 1, which could not be placed among the others",
    })
}

/// The whole arm, `complete` from one photo, and a second photo of a spare module standing
/// alone (a big gripper no photo shows on the arm): it shares no link with the arm, so it
/// cannot be placed, and the answer is no longer `complete`: that module is `unattached`, and
/// the next photo is asked to show it with the robot.
#[tokio::test]
async fn a_module_only_a_photo_left_out_shows_keeps_the_answer_from_complete() {
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    let (arm, truths) = views(&app, dir.path(), ARM, 2, &[camera(0.4, 0.5)], None).await;
    let (spare, spare_truth) = views(&app, dir.path(), "G", 5, &[camera(0.4, 0.5)], None).await;
    let options = options(&truths[0]);
    let alone = app
        .send_photos("/v1/identify", &arm, Some(options.clone()))
        .await;
    assert_eq!(alone.status, 200, "{}", alone.body);
    assert_eq!(alone.body["status"], "complete", "{}", summary(&alone.body));
    let both = app
        .send_photos(
            "/v1/identify",
            &[arm[0].clone(), spare[0].clone()],
            Some(options),
        )
        .await;
    assert_eq!(both.status, 200, "{}", both.body);
    assert_eq!(both.body["chain"], ARM, "{}", summary(&both.body));
    assert_eq!(both.body["photos"][1]["registration"], "unconnected");
    assert_eq!(both.body["status"], "partial", "{}", summary(&both.body));
    let spare = &spare_truth[0]["serials"][0];
    assert_eq!(
        both.body["unattached"],
        json!([seen_only_in_photo_1(spare, "G")]),
        "{}",
        summary(&both.body)
    );
    // No placed photo shows where it is: it is asked for with the rest of the robot, from the
    // way round the photos have not covered.
    let suggestions = both.body["next_photo"].as_array().unwrap();
    let asked = suggestions
        .iter()
        .find(|s| s["item"] == "unattached" && s["serial"] == *spare)
        .unwrap_or_else(|| panic!("nothing asks for {spare}: {suggestions:?}"));
    let say = asked["say"].as_str().unwrap();
    assert!(say.contains("photo 2 showed it"), "{say}");
    assert!(asked["walk_deg"].as_f64().unwrap().abs() >= 90.0, "{asked}");
}

/// The arm with its gripper hidden, then a photo that shows none of it (every module painted
/// over): that photo cannot be placed, so the walk is from the first photo (`from_photo` 0),
/// the person is told to go back there, and the suggestion that went first before (whose view
/// the failed photo was most likely taken from) no longer does.
#[tokio::test]
async fn after_a_photo_that_cannot_be_placed_the_walk_starts_where_the_last_placed_one_was() {
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    let (truth, first, options, alone) = arm_sent_alone(&app, dir.path(), |png, truth| {
        hide_modules(png, truth, &[serials_of(truth).len() - 1])
    })
    .await;
    let before = alone["next_photo"].as_array().unwrap().clone();
    assert!(before.len() >= 2, "{before:?}");
    assert_eq!(before[0]["from_photo"], 0, "{}", before[0]);
    assert!(
        before[0]["say"].as_str().unwrap().starts_with("walk"),
        "{}",
        before[0]
    );
    let all: Vec<usize> = (0..serials_of(&truth).len()).collect();
    let blank = hide_modules(&first, &truth, &all);
    let both = app
        .send_photos("/v1/identify", &[first, blank], Some(options))
        .await;
    assert_eq!(both.status, 200, "{}", both.body);
    assert_eq!(
        both.body["chain"],
        alone["chain"],
        "{}",
        summary(&both.body)
    );
    let after = both.body["next_photo"].as_array().unwrap();
    assert_eq!(after.len(), before.len(), "{after:?}");
    assert_eq!(after[0]["from_photo"], 0, "{}", after[0]);
    assert!(
        after[0]["say"]
            .as_str()
            .unwrap()
            .starts_with("go back to where photo 1 was taken"),
        "{}",
        after[0]
    );
    assert_eq!(after[0]["direction"], before[1]["direction"], "{after:?}");
    assert_eq!(after.last().unwrap()["direction"], before[0]["direction"]);
}

/// The arm with its base's tags hidden: the requested base is not seen, so the answer starts
/// from another module by the default rule, and nothing is seen on that module's own flange.
/// The base `expect` names is looked for there (the flange faces the floor: from the side, at
/// a height a person can hold the camera), and a photo from there, sent with the first, gives
/// the whole arm.
#[tokio::test]
async fn a_base_never_seen_is_looked_for_under_the_module_the_answer_starts_from() {
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    let (truth, first, options, alone) = arm_sent_alone(&app, dir.path(), |png, truth| {
        hide_modules(png, truth, &[0])
    })
    .await;
    let serials = serials_of(&truth);
    assert_eq!(alone["status"], "partial", "{}", summary(&alone));
    assert_eq!(alone["expectation"]["missing"], json!([serials[0]]));
    assert_eq!(alone["base"]["rule"], "default", "{}", alone["base"]);
    let root = alone["base"]["serial"].as_str().unwrap();
    let flange = alone["open_ends"]
        .as_array()
        .unwrap()
        .iter()
        .find(|end| end["serial"] == root)
        .unwrap_or_else(|| panic!("no open end at {root}: {}", alone["open_ends"]));
    let suggestions = alone["next_photo"].as_array().unwrap();
    let missing = suggestions
        .iter()
        .find(|s| s["item"] == "missing" && s["serial"] == serials[0])
        .unwrap_or_else(|| panic!("nothing asks for {}: {suggestions:?}", serials[0]));
    let port = format!("port `{}` of {root}", flange["port"].as_str().unwrap());
    assert!(
        missing["say"].as_str().unwrap().contains(&port),
        "{missing}"
    );
    let elevation = missing["elevation_deg"].as_f64().unwrap();
    assert!((-15.0..=70.0).contains(&elevation), "{missing}");
    assert!(
        suggestions
            .iter()
            .any(|s| s["item"] == "open_end" && s["serial"] == root),
        "{suggestions:?}"
    );

    let both = arm_settled_from(&app, dir.path(), &truth, first, missing, options).await;
    assert_eq!(both["expectation"]["met"], true);
}

/// A scan of the biped, photo by photo: each answer from all photos so far, guidance until it
/// is complete, idempotent uploads, a photo of another robot refused, the photo limit, and the
/// closed scan an identification like any other.
#[tokio::test]
async fn a_scan_answers_after_every_photo_and_closes_into_an_identification() {
    let app = crate::helpers::spawn_app_with(|s| s.max_photos = 4).await;
    let dir = tempfile::tempdir().unwrap();
    let (photos, truths) = biped_in_parts(&app, dir.path()).await;
    let options = options(&truths[0]);

    let empty = app.post("/v1/scans", options.clone()).await;
    assert_eq!(empty.status, 201, "{}", empty.body);
    let close_empty = app
        .post(
            &format!("/v1/scans/{}/close", empty.body["id"].as_str().unwrap()),
            json!({}),
        )
        .await;
    assert_eq!(close_empty.status, 409);
    assert_eq!(close_empty.problem_type(), "/problems/not-ready");

    let created = app.post("/v1/scans", options).await;
    assert_eq!(created.status, 201, "{}", created.body);
    assert_eq!(created.body["state"], "open");
    assert!(created.body["result"].is_null());
    let id = created.body["id"].as_str().unwrap().to_string();
    let upload = |photo: Vec<u8>, key: &'static str| {
        let app = &app;
        let path = format!("/v1/scans/{id}/photos");
        async move {
            app.send_raw_with(
                reqwest::Method::POST,
                &path,
                "image/png",
                photo,
                &[("idempotency-key", key)],
            )
            .await
        }
    };
    for (k, photo) in photos.iter().enumerate() {
        let key = ["photo-0", "photo-1", "photo-2"][k];
        let reply = upload(photo.clone(), key).await;
        assert_eq!(reply.status, 200, "{}", reply.body);
        let result = &reply.body["result"];
        eprintln!("after photo {k}: {}", summary(result));
        assert_eq!(reply.body["photo_count"], k + 1);
        // Photos 0 and 1 together show every module.
        if k == 0 {
            assert_ne!(result["status"], "complete", "{}", summary(result));
            assert!(!result["next_photo"].as_array().unwrap().is_empty());
        } else {
            assert_eq!(result["chain"], BIPED, "{}", summary(result));
            assert_eq!(result["status"], "complete", "{}", summary(result));
            assert_eq!(result["next_photo"], json!([]));
        }
    }
    // The last upload retried: nothing added. The key with another photo: refused.
    let again = upload(photos[2].clone(), "photo-2").await;
    assert_eq!(again.status, 200);
    assert_eq!(again.body["photo_count"], 3);
    let reused = upload(photos[0].clone(), "photo-2").await;
    assert_eq!(reused.status, 422);
    assert_eq!(reused.problem_type(), "/problems/idempotency-key-reused");

    // A photo of another robot (it shares serials with the biped, at other places): refused,
    // the scan as it was.
    let (arm, _) = views(&app, dir.path(), ARM, 2, &[camera(0.4, 0.5)], None).await;
    let other = upload(arm[0].clone(), "arm").await;
    assert_eq!(other.status, 422, "{}", other.body);
    assert_eq!(other.problem_type(), "/problems/photo-does-not-fit");
    let scan = app.get(&format!("/v1/scans/{id}")).await;
    assert_eq!(scan.body["photo_count"], 3);
    assert_eq!(scan.body["result"]["status"], "complete");

    // Up to the limit, then 413.
    assert_eq!(upload(photos[0].clone(), "photo-3").await.status, 200);
    let over = upload(photos[1].clone(), "photo-4").await;
    assert_eq!(over.status, 413, "{}", over.body);

    // An open scan's photos with its current answer drawn on them.
    let (status, kind, png) = app
        .get_bytes(&format!("/v1/scans/{id}/overlay.png?photo=3"))
        .await;
    assert_eq!((status.as_u16(), kind.as_str()), (200, "image/png"));
    let overlay = image::load_from_memory(&png).unwrap();
    let photo = image::load_from_memory(&photos[0]).unwrap();
    assert_eq!(
        (overlay.width(), overlay.height()),
        (photo.width(), photo.height())
    );
    let (status, _, small) = app
        .get_bytes(&format!("/v1/scans/{id}/overlay.png?photo=3&max_side=200"))
        .await;
    assert_eq!(status, 200);
    let small = image::load_from_memory(&small).unwrap();
    assert_eq!(
        small.width().max(small.height()),
        200,
        "scaled to the longer side"
    );
    let bad = app
        .get(&format!("/v1/scans/{id}/overlay.png?max_side=0"))
        .await;
    assert_eq!(bad.status, 400, "{}", bad.body);
    let missing = app
        .get(&format!("/v1/scans/{id}/overlay.png?photo=4"))
        .await;
    assert_eq!(missing.status, 404, "{}", missing.body);

    let closed = app.post(&format!("/v1/scans/{id}/close"), json!({})).await;
    assert_eq!(closed.status, 200, "{}", closed.body);
    let gone = app.get(&format!("/v1/scans/{id}/overlay.png")).await;
    assert_eq!(gone.status, 410, "{}", gone.body);
    assert!(
        gone.body["detail"]
            .as_str()
            .unwrap()
            .contains("/v1/identifications/"),
        "{}",
        gone.body
    );
    assert_eq!(closed.body["state"], "closed");
    let record_url = closed.body["links"]["identification"]
        .as_str()
        .unwrap()
        .to_string();
    let record = app.get(&record_url).await;
    assert_eq!(record.body["state"], "done");
    assert_eq!(record.body["result"]["chain"], BIPED);
    assert_eq!(record.body["photo"]["count"], 4);
    let (status, ..) = app
        .get_bytes(&format!("{record_url}/overlay.png?photo=3"))
        .await;
    assert_eq!(status, 200);
    let (status, kind, urdf) = app.get_bytes(&format!("{record_url}/urdf")).await;
    assert_eq!(status, 200, "{kind}");
    assert!(String::from_utf8(urdf).unwrap().contains("<robot"));
    let listed = app.get("/v1/identifications").await;
    assert_eq!(listed.body["items"].as_array().unwrap().len(), 1);

    assert_eq!(
        app.post(&format!("/v1/scans/{id}/close"), json!({}))
            .await
            .status,
        409
    );
    assert_eq!(upload(photos[2].clone(), "late").await.status, 409);
}

#[tokio::test]
async fn a_scan_left_idle_is_closed_and_its_photos_deleted() {
    let app = crate::helpers::spawn_app_with(|s| s.scan_idle_s = 1).await;
    let photo = std::fs::read("examples/fig8a-manipulator.jpg").unwrap();
    let options = json!({ "fx": 1171.5121418959693, "base": "I-001" });
    let idle = app.post("/v1/scans", options.clone()).await;
    let id = idle.body["id"].as_str().unwrap().to_string();
    let added = app
        .send_raw(
            reqwest::Method::POST,
            &format!("/v1/scans/{id}/photos"),
            "image/jpeg",
            photo.clone(),
        )
        .await;
    assert_eq!(added.status, 200, "{}", added.body);
    assert_eq!(app.rows("scan_photos").await, 1);

    tokio::time::sleep(std::time::Duration::from_millis(2100)).await;
    // The next scan started closes the idle one.
    let next = app.post("/v1/scans", options).await;
    assert_eq!(next.status, 201);
    let closed = app.get(&format!("/v1/scans/{id}")).await;
    assert_eq!(closed.body["state"], "closed", "{}", closed.body);
    assert!(closed.body["closed_at"].is_string());
    assert!(closed.body["identification_id"].is_null());
    assert_eq!(
        closed.body["result"]["status"], "complete",
        "its last answer stays"
    );
    assert_eq!(app.rows("scan_photos").await, 0, "its photos are gone");
    let overlay = app.get(&format!("/v1/scans/{id}/overlay.png")).await;
    assert_eq!(overlay.status, 410, "{}", overlay.body);
    let late = app
        .send_raw(
            reqwest::Method::POST,
            &format!("/v1/scans/{id}/photos"),
            "image/jpeg",
            photo,
        )
        .await;
    assert_eq!(late.status, 409, "{}", late.body);
}

/// One module alone, with `expect` naming it: the photo cannot tell which way up it is
/// installed (`ambiguous`), but the robot is known to end at its free port, so the guidance
/// asks for what settles the install direction and not for what might sit on that port;
/// without `expect` it asks for the port too.
#[tokio::test]
async fn with_the_expectation_met_no_photo_is_asked_of_the_free_ports() {
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    let (photos, truths) = views(&app, dir.path(), "I", 3, &[camera(0.4, 0.5)], None).await;
    let truth = &truths[0];
    let mut options = options(truth);
    let items = |reply: &Value| -> Vec<String> {
        reply["next_photo"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s["item"].as_str().unwrap().to_string())
            .collect()
    };

    let plain = app
        .send_photos("/v1/identify", &photos, Some(options.clone()))
        .await;
    assert_eq!(plain.status, 200, "{}", plain.body);
    assert!(
        items(&plain.body).contains(&"open_end".to_string()),
        "{}",
        plain.body["next_photo"]
    );

    options["expect"] = json!(serials_of(truth).join(","));
    let expected = app
        .send_photos("/v1/identify", &photos, Some(options))
        .await;
    assert_eq!(expected.status, 200, "{}", expected.body);
    assert_eq!(expected.body["expectation"]["met"], true);
    assert_eq!(
        expected.body["status"],
        "ambiguous",
        "{}",
        summary(&expected.body)
    );
    let asked = items(&expected.body);
    assert!(!asked.is_empty(), "{}", expected.body);
    assert!(
        !asked.contains(&"open_end".to_string()),
        "{}",
        expected.body["next_photo"]
    );
}

/// One module alone, with `expect` naming it, so the answer knows the whole robot: seen from
/// three times as far as it takes to fill the photo, every suggestion asks for the next photo
/// nearer (`distance_ratio`, and in words), near enough to fill about the frame again; seen
/// from where it fills the frame, none does.
#[tokio::test]
async fn a_whole_robot_small_in_the_frame_is_asked_for_nearer() {
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    let (photos, truths) = views(&app, dir.path(), "I", 3, &[camera(0.4, 0.5)], None).await;
    let truth = &truths[0];
    let base = truth["camera"]["base_pose"]["xyz"].as_array().unwrap();
    let framed = base
        .iter()
        .map(|v| v.as_f64().unwrap().powi(2))
        .sum::<f64>()
        .sqrt();
    let far = json!({
        "width": 1600, "height": 1200, "hfov": 0.9,
        "azimuth": 0.4, "elevation": 0.5, "distance": 3.0 * framed,
    })
    .to_string();
    let (far_photos, _) = views(&app, dir.path(), "I", 3, &[far], Some(&truth["joints"])).await;
    let mut options = options(truth);
    options["expect"] = json!(serials_of(truth).join(","));
    let ask = |photo: Vec<u8>| {
        let (app, options) = (&app, options.clone());
        async move {
            let reply = app
                .send_photos("/v1/identify", &[photo], Some(options))
                .await;
            assert_eq!(reply.status, 200, "{}", reply.body);
            assert_eq!(reply.body["expectation"]["met"], true, "{}", reply.body);
            let next = reply.body["next_photo"].as_array().unwrap().clone();
            assert!(!next.is_empty(), "{}", summary(&reply.body));
            next
        }
    };
    for s in ask(far_photos[0].clone()).await {
        let ratio = s["distance_ratio"]
            .as_f64()
            .unwrap_or_else(|| panic!("{s}"));
        // A third of the way, give or take the frame's spare room (80 % of it filled).
        assert!((0.25..0.5).contains(&ratio), "{s}");
        assert!(s["say"].as_str().unwrap().contains("nearer"), "{s}");
    }
    for s in ask(photos[0].clone()).await {
        assert!(s["distance_ratio"].is_null(), "{s}");
        assert!(!s["say"].as_str().unwrap().contains("nearer"), "{s}");
    }
}

/// Two photos of the arm defocused alike (3 px), from 1.6 m and from 2.8 m: on the farther no
/// tag decodes. Sent with the nearer, whose tags measure the blur, it is read again
/// deconvolved by that blur; sent alone, with no photo to measure a blur on, its blur is
/// searched for (the whole photo deconvolved by one σ after another until a tag decodes) and
/// measured on the tag found. Either way its tags are found where the robot's are.
#[tokio::test]
async fn a_photo_too_blurred_to_read_is_read_deconvolved_by_the_blur_measured_on_it_or_the_others()
{
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    let mut photos = Vec::new();
    let mut truths: Vec<Value> = Vec::new();
    // Near and far defocused, then near again sharp (for the search beside a sharp photo).
    for (k, (distance, defocus)) in [(1.6, 3.0), (2.8, 3.0), (1.6, 0.0)].into_iter().enumerate() {
        let camera = json!({
            "width": 1600, "height": 1200, "hfov": 0.9,
            "azimuth": 0.6, "elevation": 0.4, "distance": distance,
        });
        let mut args = render_args(dir.path(), Some(ARM), 4, &camera.to_string());
        args.out = dir.path().join(format!("photo-{k}.png"));
        args.defocus = defocus;
        if let Some(first) = truths.first() {
            same_robot_as(&mut args, first);
        }
        let (png, truth) = render(&app, &args).await;
        photos.push(png);
        truths.push(truth);
    }
    let request = options(&truths[0]);
    let deblurred = |passes: &Value| -> Vec<f64> {
        passes
            .as_array()
            .unwrap()
            .iter()
            .filter_map(|p| p["deblurred"].as_f64())
            .collect()
    };
    // Each tag of the far photo where the renderer put it, to within a pixel; three at least.
    let where_rendered = |photo: &Value| {
        let tags = photo["tags"].as_array().unwrap();
        assert!(tags.len() >= 3, "{}", photo["detection_passes"]);
        for tag in tags {
            let truth = truths[1]["tags"]
                .as_array()
                .unwrap()
                .iter()
                .find(|t| t["id"] == tag["id"])
                .unwrap_or_else(|| panic!("tag {} is not in the scene", tag["id"]));
            let d = |k: usize| {
                tag["center"][k].as_f64().unwrap() - truth["center"][k].as_f64().unwrap()
            };
            let off = d(0).hypot(d(1));
            assert!(off < 1.0, "tag {}: {off} px off", tag["id"]);
        }
    };

    let both = app
        .send_photos("/v1/identify", &photos[..2], Some(request.clone()))
        .await;
    assert_eq!(both.status, 200, "{}", both.body);
    let answer = both.body["photos"].as_array().unwrap();
    let near = &answer[0]["detection_passes"];
    let measured = deblurred(near);
    assert_eq!(measured.len(), 1, "{near}");
    assert!(
        (measured[0] - 3.0).abs() < 0.3,
        "blurred 3 px, measured {}",
        measured[0]
    );
    // The far photo's first passes find nothing; it is read by the near photo's blur alone.
    let far = &answer[1]["detection_passes"];
    let first: Vec<&Value> = far
        .as_array()
        .unwrap()
        .iter()
        .filter(|p| p["deblurred"].is_null())
        .collect();
    assert!(first.iter().all(|p| p["tags"] == 0), "{far}");
    let again = deblurred(far);
    assert!(
        !again.is_empty() && again.iter().all(|&s| s == measured[0]),
        "{far}"
    );
    eprintln!(
        "far photo with the near: {} tags, σ {:.2}: {}",
        answer[1]["tags"].as_array().unwrap().len(),
        measured[0],
        summary(&both.body)
    );
    where_rendered(&answer[1]);

    let alone = app
        .send_photos("/v1/identify", &photos[1..2], Some(request.clone()))
        .await;
    assert_eq!(alone.status, 200, "{}", alone.body);
    let photo = &alone.body["photos"][0];
    let passes = &photo["detection_passes"];
    let sigmas = deblurred(passes);
    // The σ tried until a tag decoded, then the blur measured on it, which reads the photo.
    let tried = sigmas
        .iter()
        .position(|s| !chainsight::pipeline::detect::auto::SEARCHED_SIGMAS.contains(s))
        .unwrap_or_else(|| panic!("no blur measured: {passes}"));
    assert!(tried >= 1, "{passes}");
    let searched = sigmas[tried];
    assert!(
        (searched - 3.0).abs() < 0.3,
        "blurred 3 px, measured {searched}: {passes}"
    );
    assert!(sigmas[tried..].iter().all(|&s| s == searched), "{passes}");
    eprintln!(
        "far photo alone: {} tags, σ {searched:.2} after {tried} tried: {}",
        photo["tags"].as_array().unwrap().len(),
        summary(&alone.body)
    );
    where_rendered(photo);
    // Beside a sharp photo of the robot, which measures no blur, the far photo is searched
    // alike: a scan whose blurred first photo was read so reads it the same after a sharp one.
    let beside = app
        .send_photos(
            "/v1/identify",
            &[photos[2].clone(), photos[1].clone()],
            Some(request),
        )
        .await;
    assert_eq!(beside.status, 200, "{}", beside.body);
    let answer = beside.body["photos"].as_array().unwrap();
    let sharp_passes = &answer[0]["detection_passes"];
    assert!(deblurred(sharp_passes).is_empty(), "{sharp_passes}");
    assert!(!answer[0]["tags"].as_array().unwrap().is_empty());
    assert_eq!(deblurred(&answer[1]["detection_passes"]), sigmas);
    where_rendered(&answer[1]);

    // `/v1/detections` searches for the blur as identify does (the same σ tried, the same blur
    // measured), though with no catalog to scale from it reads the copy by its own rule.
    let camera = &truths[1]["camera"];
    let intrinsics =
        json!({"fx": camera["fx"], "fy": camera["fy"], "cx": camera["cx"], "cy": camera["cy"]});
    let detections = app
        .send_photos("/v1/detections", &photos[1..2], Some(intrinsics))
        .await;
    assert_eq!(detections.status, 200, "{}", detections.body);
    let passes = &detections.body["detection_passes"];
    assert_eq!(deblurred(passes)[..=tried], sigmas[..=tried], "{passes}");
    where_rendered(&detections.body);
}
