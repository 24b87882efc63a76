//! Describe: a validated robot as JSON, URDF and Xacro, with serials and bus IDs carried
//! through. Pure: the caller supplies the bus IDs it looked up.

mod urdf;

use std::collections::HashMap;

use serde::{Deserialize, Serialize};

use crate::catalog::{ModuleKind, Pose};
use crate::model::Robot;

pub use urdf::{to_urdf, to_xacro};

/// URDF names of a module's parts: `m{position}_{type}[_inv][_{serial}]_{part}`, so that a
/// name alone tells where the module sits, what it is and which serial it is.
pub fn prefix(robot: &Robot, index: usize) -> String {
    let m = &robot.modules[index];
    let mut out = format!("m{index:02}_{}", m.code());
    if m.inverted {
        out.push_str("_inv");
    }
    if let Some(serial) = &m.serial {
        out.push('_');
        out.push_str(serial);
    }
    out.push('_');
    out
}

pub const BASE_LINK: &str = "base_link";

pub fn link_name(robot: &Robot, index: usize, link: &str) -> String {
    format!("{}{link}", prefix(robot, index))
}

pub fn joint_name(robot: &Robot, index: usize) -> String {
    format!("{}joint", prefix(robot, index))
}

pub fn mount_name(robot: &Robot, index: usize) -> String {
    format!("{}mount", prefix(robot, index))
}

/// Joint angles as a request gives them: a list in chain order of the joint modules, or a map
/// from URDF joint name or serial to angle. Radians.
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub enum JointInput {
    List(Vec<f64>),
    Map(HashMap<String, f64>),
}

/// One problem with the joint angles a request gave.
#[derive(Debug, Clone, PartialEq)]
pub struct JointError {
    /// JSON Pointer below the joint angles (`/2`, `/T-002`).
    pub at: String,
    pub message: String,
}

/// Per-module joint angles (0 for modules without a joint), checked against the limits.
pub fn joint_angles(
    robot: &Robot,
    input: Option<&JointInput>,
) -> Result<Vec<f64>, Vec<JointError>> {
    let joints = robot.joint_modules();
    let mut angles = vec![0.0; robot.modules.len()];
    let mut errors = Vec::new();
    let mut given: Vec<(String, usize, f64)> = Vec::new();
    match input {
        None => {}
        Some(JointInput::List(list)) => {
            if list.len() != joints.len() {
                errors.push(JointError {
                    at: String::new(),
                    message: format!(
                        "the robot has {} joints, {} angles were given",
                        joints.len(),
                        list.len()
                    ),
                });
            }
            for (n, (module, angle)) in joints.iter().zip(list).enumerate() {
                given.push((format!("/{n}"), *module, *angle));
            }
        }
        Some(JointInput::Map(map)) => {
            let mut keys: Vec<&String> = map.keys().collect();
            keys.sort();
            for key in keys {
                let module = joints.iter().copied().find(|m| {
                    joint_name(robot, *m) == *key
                        || robot.modules[*m].serial.as_deref() == Some(key.as_str())
                });
                match module {
                    Some(m) => given.push((format!("/{key}"), m, map[key])),
                    None => errors.push(JointError {
                        at: format!("/{key}"),
                        message: format!(
                            "`{key}` is neither a joint name nor the serial of a joint module"
                        ),
                    }),
                }
            }
        }
    }
    for (at, module, angle) in given {
        let joint = robot.modules[module]
            .spec
            .joint
            .as_ref()
            .expect("a joint module");
        if !(angle.is_finite() && joint.lower <= angle && angle <= joint.upper) {
            errors.push(JointError {
                at,
                message: format!(
                    "{angle} rad is outside the limits of {} ([{}, {}])",
                    joint_name(robot, module),
                    joint.lower,
                    joint.upper
                ),
            });
        } else {
            angles[module] = angle;
        }
    }
    if errors.is_empty() {
        Ok(angles)
    } else {
        Err(errors)
    }
}

#[derive(Debug, Clone, Serialize)]
pub struct LinkDescription {
    /// The URDF link name.
    pub name: String,
    /// The link's name in the module type.
    pub link: String,
    /// Pose in the robot's base frame.
    pub pose: Pose,
}

#[derive(Debug, Clone, Serialize)]
pub struct JointDescription {
    pub name: String,
    /// Radians.
    pub angle: f64,
    pub lower: f64,
    pub upper: f64,
    /// The axis in chain order, in the frame of the link nearer the base.
    pub axis: [f64; 3],
}

#[derive(Debug, Clone, Serialize)]
pub struct ModuleDescription {
    pub index: usize,
    #[serde(rename = "type")]
    pub type_code: String,
    pub kind: ModuleKind,
    pub inverted: bool,
    pub serial: Option<String>,
    pub bus_id: Option<i64>,
    pub parent: Option<usize>,
    pub port: Option<String>,
    /// Degrees, one of the interface's allowed angles.
    pub connection_angle: Option<i32>,
    pub joint: Option<JointDescription>,
    pub links: Vec<LinkDescription>,
    /// A tool's working frame in the base frame.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tool_frame: Option<Pose>,
}

#[derive(Debug, Clone, Serialize)]
pub struct Description {
    pub name: String,
    /// The canonical chain string.
    pub chain: String,
    pub modules: Vec<ModuleDescription>,
    /// URDF joint name → angle (radians), in chain order.
    pub joint_states: serde_json::Map<String, serde_json::Value>,
}

/// The JSON description of `robot` at `angles`; `bus_ids[i]` is module `i`'s bus address.
pub fn describe(robot: &Robot, name: &str, angles: &[f64], bus_ids: &[Option<i64>]) -> Description {
    let kinematics = robot.forward(angles);
    let mut joint_states = serde_json::Map::new();
    let modules = robot
        .modules
        .iter()
        .enumerate()
        .map(|(index, m)| {
            let joint = m.spec.joint.as_ref().map(|j| {
                let name = joint_name(robot, index);
                joint_states.insert(name.clone(), serde_json::json!(angles[index]));
                let axis = m.chain_axis().expect("a joint module");
                JointDescription {
                    name,
                    angle: angles[index],
                    lower: j.lower,
                    upper: j.upper,
                    axis: [axis.x, axis.y, axis.z],
                }
            });
            let links = m
                .spec
                .links
                .iter()
                .map(|l| LinkDescription {
                    name: link_name(robot, index, &l.name),
                    link: l.name.clone(),
                    pose: Pose::from_isometry(
                        &kinematics
                            .link(index, &l.name)
                            .expect("every link is placed"),
                    ),
                })
                .collect();
            let tool_frame = m.spec.tool_frame.as_ref().and_then(|t| {
                Some(Pose::from_isometry(
                    &(kinematics.link(index, &t.link)? * t.origin.isometry()),
                ))
            });
            ModuleDescription {
                index,
                type_code: m.code().to_string(),
                kind: m.spec.kind,
                inverted: m.inverted,
                serial: m.serial.clone(),
                bus_id: bus_ids.get(index).copied().flatten(),
                parent: m.mount.as_ref().map(|x| x.parent),
                port: m.mount.as_ref().map(|x| x.port.clone()),
                connection_angle: m.mount.as_ref().map(|x| x.angle),
                joint,
                links,
                tool_frame,
            }
        })
        .collect();
    Description {
        name: name.to_string(),
        chain: robot.chain(),
        modules,
        joint_states,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::catalog::DefaultCatalog;
    use crate::model::{Catalog, parse};

    fn arm() -> Robot {
        let catalog: Catalog = DefaultCatalog::load().unwrap().into();
        let mut robot =
            Robot::from_assembly(&parse("I-T0-T0-A-i0-t180-g90").unwrap().assembly, &catalog)
                .unwrap();
        for (k, m) in robot.modules.iter_mut().enumerate() {
            m.serial = Some(format!("S-{k}"));
        }
        robot
    }

    #[test]
    fn the_description_gives_parents_connection_angles_and_every_joint_state() {
        let robot = arm();
        let angles: Vec<f64> = (0..robot.modules.len()).map(|k| 0.1 * k as f64).collect();
        let d = describe(&robot, "arm", &angles, &[]);
        let parents: Vec<Option<usize>> = d.modules.iter().map(|m| m.parent).collect();
        assert_eq!(
            parents,
            [None, Some(0), Some(1), Some(2), Some(3), Some(4), Some(5)]
        );
        let connection: Vec<Option<i32>> = d.modules.iter().map(|m| m.connection_angle).collect();
        assert_eq!(
            connection,
            [
                None,
                Some(0),
                Some(0),
                Some(0),
                Some(0),
                Some(180),
                Some(90)
            ]
        );
        let joints = robot.joint_modules();
        assert_eq!(d.joint_states.len(), joints.len());
        for j in joints {
            let joint = d.modules[j].joint.as_ref().expect("a joint module");
            assert_eq!(joint.angle, angles[j]);
            assert_eq!(d.joint_states[&joint.name], serde_json::json!(angles[j]));
        }
        assert_eq!(d.modules[6].serial.as_deref(), Some("S-6"));
    }

    #[test]
    fn the_urdf_is_one_tree_of_its_links_with_a_revolute_joint_per_joint_module() {
        let robot = arm();
        let urdf = to_urdf(&robot, "arm", &[]);
        let doc = roxmltree::Document::parse(&urdf).unwrap();
        let links: Vec<&str> = doc
            .descendants()
            .filter(|n| n.has_tag_name("link"))
            .filter_map(|n| n.attribute("name"))
            .collect();
        let unique: std::collections::HashSet<&&str> = links.iter().collect();
        assert_eq!(unique.len(), links.len(), "link names are unique");
        let joints: Vec<roxmltree::Node> = doc
            .root_element()
            .children()
            .filter(|n| n.has_tag_name("joint"))
            .collect();
        let mut children = std::collections::HashSet::new();
        for joint in &joints {
            let end = |tag: &str| {
                joint
                    .children()
                    .find(|c| c.has_tag_name(tag))
                    .and_then(|c| c.attribute("link"))
                    .unwrap()
            };
            assert!(links.contains(&end("parent")) && links.contains(&end("child")));
            assert!(children.insert(end("child")), "a link has one parent");
        }
        // A tree: every link but the root is some joint's child.
        assert_eq!(children.len(), links.len() - 1);
        let revolute = joints
            .iter()
            .filter(|j| j.attribute("type") == Some("revolute"))
            .count();
        assert_eq!(revolute, robot.joint_modules().len());

        let xacro = to_xacro(&robot, "arm", &[]);
        assert!(
            xacro.contains("xacro:macro name=\"chainsight_T\""),
            "{xacro}"
        );
    }
}
