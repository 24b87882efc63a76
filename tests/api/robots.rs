//! `POST /v1/robots/describe`: the model as JSON, URDF and Xacro, checked with real parsers
//! and an independent forward-kinematics walk.

use std::collections::HashMap;
use std::process::Command;

use nalgebra::{Isometry3, Translation3, Unit, UnitQuaternion, Vector3};
use reqwest::Method;
use serde_json::{Value, json};

use crate::helpers::{TestApp, add_hub, require, spawn_app};

const PAPER_CHAINS: [&str; 5] = [
    "I-T0-T0-A-i0-t180-g90",
    "G'-I0-T'0-L0-T'90-T180-I'0-G0",
    "G'-I0-T'0-T'180-L'(-90)-T0-I'0-G0",
    "I-T'0-T'0-A0-t0-i0-g0",
    "I-T'0-T0-A0-i0-t0-g0",
];

async fn describe(app: &TestApp, body: Value, format: &str) -> crate::helpers::Reply {
    app.post(&format!("/v1/robots/describe?format={format}"), body)
        .await
}

async fn urdf_of(app: &TestApp, body: Value) -> String {
    let reply = describe(app, body, "urdf").await;
    assert_eq!(reply.status, 200, "{}", reply.body);
    assert_eq!(reply.header("content-type"), Some("application/xml"));
    reply.body.as_str().expect("XML text").to_string()
}

/// Deterministic pseudo-random numbers (xorshift64*), so failures reproduce.
struct Rng(u64);

impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn iso(xyz: [f64; 3], rpy: [f64; 3]) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(xyz[0], xyz[1], xyz[2]),
        UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]),
    )
}

fn triple(v: &Value) -> [f64; 3] {
    let a = v.as_array().unwrap();
    [
        a[0].as_f64().unwrap(),
        a[1].as_f64().unwrap(),
        a[2].as_f64().unwrap(),
    ]
}

/// Link poses by walking the parsed URDF from its root: written here, sharing nothing with
/// the model code.
fn urdf_link_poses(
    robot: &urdf_rs::Robot,
    q: &HashMap<String, f64>,
) -> HashMap<String, Isometry3<f64>> {
    let children: HashMap<&str, &urdf_rs::Joint> = robot
        .joints
        .iter()
        .map(|j| (j.child.link.as_str(), j))
        .collect();
    let root = robot
        .links
        .iter()
        .find(|l| !children.contains_key(l.name.as_str()))
        .expect("a root link");
    let mut poses = HashMap::new();
    poses.insert(root.name.clone(), Isometry3::identity());
    let mut changed = true;
    while changed {
        changed = false;
        for joint in &robot.joints {
            if poses.contains_key(&joint.child.link) {
                continue;
            }
            let Some(parent) = poses.get(&joint.parent.link).copied() else {
                continue;
            };
            let mut pose = parent * iso(*joint.origin.xyz, *joint.origin.rpy);
            if matches!(
                joint.joint_type,
                urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous
            ) {
                let axis = Unit::new_normalize(Vector3::from(*joint.axis.xyz));
                pose *= UnitQuaternion::from_axis_angle(
                    &axis,
                    q.get(&joint.name).copied().unwrap_or(0.0),
                );
            }
            poses.insert(joint.child.link.clone(), pose);
            changed = true;
        }
    }
    poses
}

fn assert_close(a: &Isometry3<f64>, b: &Isometry3<f64>, what: &str) {
    let dt = (a.translation.vector - b.translation.vector).norm();
    let dr = a.rotation.angle_to(&b.rotation);
    assert!(
        dt < 1e-9 && dr < 1e-9,
        "{what}: translation off by {dt:e}, rotation by {dr:e}"
    );
}

#[tokio::test]
async fn urdf_parses_and_an_independent_walk_gives_the_models_link_poses() {
    let app = spawn_app().await;
    add_hub(&app).await;
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let mut chains: Vec<&str> = PAPER_CHAINS.to_vec();
    chains.push("I-Hub0[T0-T'0-G0][side:T90-I(-90)-G180]");
    for chain in chains {
        for _ in 0..3 {
            let json_reply = describe(&app, json!({"chain": chain}), "json").await;
            assert_eq!(json_reply.status, 200, "{chain}: {}", json_reply.body);
            // Random angles within each joint's limits.
            let mut q = HashMap::new();
            for m in json_reply.body["modules"].as_array().unwrap() {
                if let Some(j) = m["joint"].as_object() {
                    let (lo, hi) = (j["lower"].as_f64().unwrap(), j["upper"].as_f64().unwrap());
                    q.insert(
                        j["name"].as_str().unwrap().to_string(),
                        lo + (hi - lo) * rng.unit(),
                    );
                }
            }
            let reply = describe(&app, json!({"chain": chain, "joints": q}), "json").await;
            assert_eq!(reply.status, 200, "{}", reply.body);
            let urdf_text = urdf_of(&app, json!({"chain": chain})).await;
            let urdf = urdf_rs::read_from_string(&urdf_text)
                .unwrap_or_else(|e| panic!("{chain}: {e}\n{urdf_text}"));
            let walked = urdf_link_poses(&urdf, &q);
            let mut compared = 0;
            for m in reply.body["modules"].as_array().unwrap() {
                for link in m["links"].as_array().unwrap() {
                    let name = link["name"].as_str().unwrap();
                    let model = iso(triple(&link["pose"]["xyz"]), triple(&link["pose"]["rpy"]));
                    let from_urdf = walked
                        .get(name)
                        .unwrap_or_else(|| panic!("{chain}: no URDF link {name}"));
                    assert_close(&model, from_urdf, &format!("{chain} {name}"));
                    compared += 1;
                }
            }
            assert_eq!(
                compared + 1,
                urdf.links.len(),
                "{chain}: one URDF link per rigid body, plus base_link"
            );
        }
    }
}

#[tokio::test]
async fn the_describe_answer_carries_the_canonical_chain_and_the_model() {
    let app = spawn_app().await;
    let reply = describe(&app, json!({"chain": "I-T0-T0-A-i0-t180-g90"}), "json").await;
    assert_eq!(reply.status, 200);
    assert_eq!(reply.body["chain"], "I-T0-T0-A0-i0-t180-g90");
    let modules = reply.body["modules"].as_array().unwrap();
    assert_eq!(modules.len(), 7);
    assert_eq!(modules[6]["connection_angle"], 90);
    assert_eq!(modules[5]["connection_angle"], 180);
    assert_eq!(modules[6]["parent"], 5);
    assert!(modules[6]["tool_frame"].is_object());
    let states = reply.body["joint_states"].as_object().unwrap();
    let names: Vec<&String> = states.keys().collect();
    assert_eq!(
        names,
        [
            "m00_I_joint",
            "m01_T_joint",
            "m02_T_joint",
            "m04_i_joint",
            "m05_t_joint"
        ]
    );

    // The JSON form gives the same model; so does asking for XML with Accept.
    let json_form = json!({"modules": [
        {"type": "I"},
        {"type": "T", "mount": {"parent": 0, "angle": 0}},
        {"type": "T", "mount": {"parent": 1}},
        {"type": "A", "mount": {"parent": 2}},
        {"type": "i", "mount": {"parent": 3}},
        {"type": "t", "mount": {"parent": 4, "angle": -180}},
        {"type": "g", "mount": {"parent": 5, "angle": 90, "port": "output"}}
    ]});
    let again = describe(&app, json_form, "json").await;
    assert_eq!(again.body, reply.body);
    let xml = app
        .send(
            Method::POST,
            "/v1/robots/describe",
            Some(json!({"chain": "I-T0"})),
            &[("accept", "application/xml")],
        )
        .await;
    assert_eq!(xml.header("content-type"), Some("application/xml"));
    assert!(
        xml.body
            .as_str()
            .unwrap()
            .contains("<robot name=\"chainsight_robot\">")
    );
}

#[tokio::test]
async fn serials_and_bus_ids_are_carried_into_the_urdf() {
    let app = spawn_app().await;
    let serials = [
        "I-001", "T-001", "T-002", "A-001", "i-001", "t-001", "g-001",
    ];
    let body =
        json!({"chain": "I-T0-T0-A-i0-t180-g90", "serials": serials, "joints": {"T-002": 0.5}});
    let reply = describe(&app, body.clone(), "json").await;
    assert_eq!(reply.status, 200, "{}", reply.body);
    assert_eq!(
        reply.body["chain"],
        "I{I-001}-T0{T-001}-T0{T-002}-A0{A-001}-i0{i-001}-t180{t-001}-g90{g-001}"
    );
    let t2 = &reply.body["modules"][2];
    let stored = app.get("/v1/modules/T-002").await.body;
    assert_eq!(t2["bus_id"], stored["bus_id"]);
    assert_eq!(t2["joint"]["angle"], 0.5);
    assert_eq!(t2["joint"]["name"], "m02_T_T-002_joint");

    let urdf_text = urdf_of(&app, body.clone()).await;
    let urdf = urdf_rs::read_from_string(&urdf_text).unwrap();
    assert!(urdf.links.iter().any(|l| l.name == "m06_g_g-001_body"));
    let block = urdf_text
        .split("<joint name=\"m02_T_T-002_joint\">")
        .nth(1)
        .expect("a ros2_control entry");
    let bus = format!("<param name=\"bus_id\">{}</param>", stored["bus_id"]);
    assert!(
        block.split("</joint>").next().unwrap().contains(&bus),
        "bus ID beside the joint"
    );

    // The canonical string with serials round-trips through the service.
    let again = describe(
        &app,
        json!({"chain": reply.body["chain"], "joints": {"T-002": 0.5}}),
        "json",
    )
    .await;
    assert_eq!(again.body, reply.body);

    let retired = app
        .send(Method::POST, "/v1/modules/g-001/retire", None, &[])
        .await;
    assert_eq!(retired.status, 200);
    let warned = describe(&app, body, "json").await;
    assert_eq!(
        warned.body["warnings"],
        json!(["module 6 (g-001) is retired"])
    );
}

#[tokio::test]
async fn invalid_robots_are_rejected_saying_where() {
    let app = spawn_app().await;
    let cases: [(Value, &str, &str); 13] = [
        (
            json!({"chain": "I-T0-X0"}),
            "/chain",
            "module 2 (at character 5): `X`: unknown module type",
        ),
        (json!({"chain": "I-T45"}), "/chain", "connection angle 45°"),
        (json!({"chain": "I-t0"}), "/chain", "needs an adapter"),
        (
            json!({"chain": "I-G0-T0"}),
            "/chain",
            "tool module and takes no child",
        ),
        (
            json!({"chain": "I-T0[output:T0][output:G0]"}),
            "/chain",
            "already used",
        ),
        (json!({"chain": "I-T(-90"}), "/chain", "at character 7"),
        (
            json!({"chain": "I-T0", "modules": []}),
            "/chain",
            "exactly one of",
        ),
        (
            json!({"chain": "I-T0", "serials": ["I-001"]}),
            "/serials",
            "1 serials for 2 modules",
        ),
        (
            json!({"chain": "I-T0", "serials": ["I-001", "G-001"]}),
            "/serials/1",
            "is a `G`",
        ),
        (
            json!({"chain": "I-T0", "serials": ["I-001", "T-999"]}),
            "/serials/1",
            "no module with serial",
        ),
        (
            json!({"chain": "I{I-001}-I0{I-001}"}),
            "/serials/1",
            "cannot be in two places",
        ),
        (
            json!({"chain": "I-T0", "joints": [0.0, 9.0]}),
            "/joints/1",
            "outside the limits",
        ),
        (
            json!({"chain": "I-T0", "joints": {"m07_x_joint": 0.1}}),
            "/joints/m07_x_joint",
            "neither a joint name",
        ),
    ];
    for (body, pointer, words) in cases {
        let reply = describe(&app, body.clone(), "json").await;
        assert_eq!(reply.status, 422, "{body}: {}", reply.body);
        assert_eq!(reply.pointers()[0], pointer, "{body}: {}", reply.body);
        let detail = reply.body["errors"][0]["detail"].as_str().unwrap();
        assert!(detail.contains(words), "{body}: {detail}");
    }
    let reply = describe(
        &app,
        json!({"modules": [{"type": "I"}, {"type": "T", "mount": {"parent": 0, "angle": 30}}]}),
        "json",
    )
    .await;
    assert_eq!(reply.pointers(), ["/modules/1"]);
    let reply = describe(&app, json!({"chain": "I-T0"}), "pdf").await;
    assert_eq!(reply.status, 400);
}

#[tokio::test]
async fn check_urdf_accepts_the_generated_urdf() {
    let Some(check_urdf) = require("check_urdf") else {
        return;
    };
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    for chain in PAPER_CHAINS {
        let path = dir.path().join("robot.urdf");
        std::fs::write(&path, urdf_of(&app, json!({"chain": chain})).await).unwrap();
        let out = Command::new(&check_urdf).arg(&path).output().unwrap();
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success(),
            "{chain}: {stdout}{}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(
            stdout.contains("Successfully Parsed XML"),
            "{chain}: {stdout}"
        );
    }
}

#[tokio::test]
async fn the_xacro_expands_to_the_same_urdf() {
    let Some(xacro) = require("xacro") else {
        return;
    };
    let app = spawn_app().await;
    let dir = tempfile::tempdir().unwrap();
    for chain in PAPER_CHAINS {
        let body = json!({"chain": chain, "name": "paper_robot"});
        let reply = describe(&app, body.clone(), "xacro").await;
        assert_eq!(reply.status, 200);
        let xacro_text = reply.body.as_str().unwrap();
        assert!(
            xacro_text.contains("<xacro:macro name=\"chainsight_T"),
            "a macro per module type"
        );
        let path = dir.path().join("robot.urdf.xacro");
        std::fs::write(&path, xacro_text).unwrap();
        let out = Command::new(&xacro).arg(&path).output().unwrap();
        assert!(
            out.status.success(),
            "{chain}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let expanded = urdf_rs::read_from_string(&String::from_utf8(out.stdout).unwrap()).unwrap();
        let direct = urdf_rs::read_from_string(&urdf_of(&app, body).await).unwrap();
        assert_eq!(expanded.name, direct.name);
        let by_name = |r: &urdf_rs::Robot| -> HashMap<String, String> {
            r.links
                .iter()
                .map(|l| (l.name.clone(), format!("{l:?}")))
                .collect()
        };
        assert_eq!(by_name(&expanded), by_name(&direct), "{chain}: links");
        let joints = |r: &urdf_rs::Robot| -> HashMap<String, String> {
            r.joints
                .iter()
                .map(|j| (j.name.clone(), format!("{j:?}")))
                .collect()
        };
        assert_eq!(joints(&expanded), joints(&direct), "{chain}: joints");
    }
}
