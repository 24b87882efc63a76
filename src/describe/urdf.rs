//! URDF and Xacro documents. Both are written by the same functions, so the Xacro expands to
//! the very elements the URDF has: the Xacro's macros take the name prefix as a parameter.

use std::collections::BTreeSet;
use std::fmt::Write;

use super::{BASE_LINK, joint_name, link_name, mount_name, prefix};
use crate::catalog::{Pose, Shape};
use crate::model::{Robot, RobotModule};

const XACRO_NS: &str = "http://www.ros.org/wiki/xacro";

/// XML attribute and text escaping (the five predefined entities).
fn esc(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
        .replace('\'', "&apos;")
}

/// Text that may stand inside an XML comment: escaped, and with a space after every `-` that
/// another `-` follows, or that ends the text (a comment may not hold `--` nor end in `-`).
fn comment_text(text: &str) -> String {
    let text = esc(text);
    let mut out = String::with_capacity(text.len());
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        out.push(c);
        if c == '-' && matches!(chars.peek(), Some('-') | None) {
            out.push(' ');
        }
    }
    out
}

/// Shortest text that parses back to the same f64. Round-off below a picometre or picoradian
/// (from composing rotations by π/2) is written as 0, and never as `-0`.
fn num(v: f64) -> String {
    let v = if v.abs() < 1e-12 { 0.0 } else { v };
    format!("{}", v + 0.0)
}

fn triple(v: [f64; 3]) -> String {
    format!("{} {} {}", num(v[0]), num(v[1]), num(v[2]))
}

fn origin(pose: &Pose) -> String {
    format!(
        r#"<origin xyz="{}" rpy="{}"/>"#,
        triple(pose.xyz),
        triple(pose.rpy)
    )
}

fn geometry(shape: &Shape) -> String {
    match shape {
        Shape::Box { size } => format!(r#"<geometry><box size="{}"/></geometry>"#, triple(*size)),
        Shape::Cylinder { radius, length } => {
            format!(
                r#"<geometry><cylinder radius="{}" length="{}"/></geometry>"#,
                num(*radius),
                num(*length)
            )
        }
        Shape::Sphere { radius } => format!(
            r#"<geometry><sphere radius="{}"/></geometry>"#,
            num(*radius)
        ),
    }
}

/// A module's links and its joint, every name starting with `prefix`.
fn module_body(out: &mut String, module: &RobotModule, prefix: &str, indent: &str) {
    for link in &module.spec.links {
        let name = esc(&format!("{prefix}{}", link.name));
        let _ = writeln!(out, r#"{indent}<link name="{name}">"#);
        let i = &link.inertial;
        let _ = writeln!(
            out,
            r#"{indent}  <inertial>{}<mass value="{}"/><inertia ixx="{}" ixy="{}" ixz="{}" iyy="{}" iyz="{}" izz="{}"/></inertial>"#,
            origin(&i.origin),
            num(i.mass),
            num(i.inertia.ixx),
            num(i.inertia.ixy),
            num(i.inertia.ixz),
            num(i.inertia.iyy),
            num(i.inertia.iyz),
            num(i.inertia.izz)
        );
        for (n, visual) in link.visuals.iter().enumerate() {
            let c = visual.color;
            let _ = writeln!(
                out,
                r#"{indent}  <visual>{}{}<material name="{name}_{n}"><color rgba="{} {} {} {}"/></material></visual>"#,
                origin(&visual.origin),
                geometry(&visual.shape),
                num(c[0]),
                num(c[1]),
                num(c[2]),
                num(c[3])
            );
            let _ = writeln!(
                out,
                r#"{indent}  <collision>{}{}</collision>"#,
                origin(&visual.origin),
                geometry(&visual.shape)
            );
        }
        let _ = writeln!(out, "{indent}</link>");
    }
    if let (Some(joint), Some((near, far, _)), Some(axis)) = (
        &module.spec.joint,
        module.joint_motion(0.0),
        module.chain_axis(),
    ) {
        let _ = writeln!(
            out,
            r#"{indent}<joint name="{}" type="revolute">"#,
            esc(&format!("{prefix}joint"))
        );
        let _ = writeln!(
            out,
            r#"{indent}  <parent link="{}"/>"#,
            esc(&format!("{prefix}{near}"))
        );
        let _ = writeln!(
            out,
            r#"{indent}  <child link="{}"/>"#,
            esc(&format!("{prefix}{far}"))
        );
        let _ = writeln!(out, r#"{indent}  <origin xyz="0 0 0" rpy="0 0 0"/>"#);
        let _ = writeln!(
            out,
            r#"{indent}  <axis xyz="{}"/>"#,
            triple([axis.x, axis.y, axis.z])
        );
        let _ = writeln!(
            out,
            r#"{indent}  <limit lower="{}" upper="{}" effort="{}" velocity="{}"/>"#,
            num(joint.lower),
            num(joint.upper),
            num(joint.effort),
            num(joint.velocity)
        );
        let _ = writeln!(out, "{indent}</joint>");
    }
}

/// The fixed joint that bolts module `index` to its parent (or the base module to `base_link`).
fn mount_joint(out: &mut String, robot: &Robot, index: usize) {
    let module = &robot.modules[index];
    let attach = module
        .attach()
        .expect("a valid robot's modules all have an attach frame");
    let parent = match &module.mount {
        None => BASE_LINK.to_string(),
        Some(mount) => {
            let port = robot.modules[mount.parent]
                .port(&mount.port)
                .expect("a resolved port");
            link_name(robot, mount.parent, &port.link)
        }
    };
    let pose = Pose::from_isometry(&robot.mount_transform(index));
    let _ = writeln!(
        out,
        r#"  <joint name="{}" type="fixed">"#,
        esc(&mount_name(robot, index))
    );
    let _ = writeln!(out, r#"    <parent link="{}"/>"#, esc(&parent));
    let _ = writeln!(
        out,
        r#"    <child link="{}"/>"#,
        esc(&link_name(robot, index, &attach.link))
    );
    let _ = writeln!(out, "    {}", origin(&pose));
    let _ = writeln!(out, "  </joint>");
}

fn comment(robot: &Robot, index: usize, bus_ids: &[Option<i64>]) -> String {
    let m = &robot.modules[index];
    let serial = m.serial.as_deref().unwrap_or("not given");
    let bus = bus_ids
        .get(index)
        .copied()
        .flatten()
        .map_or("not given".to_string(), |b| b.to_string());
    let place = match &m.mount {
        None => "base".to_string(),
        Some(mount) => format!(
            "on module {} port {} at {}°",
            mount.parent, mount.port, mount.angle
        ),
    };
    comment_text(&format!(
        "module {index}: {}{} ({}), {place}, serial {serial}, bus ID {bus}",
        m.code(),
        if m.inverted { "'" } else { "" },
        m.spec.name
    ))
}

/// The ros2_control block: how a controller maps each joint (and each tool) to its bus address.
fn hardware(out: &mut String, robot: &Robot, bus_ids: &[Option<i64>]) {
    let _ = writeln!(
        out,
        r#"  <ros2_control name="chainsight_modules" type="system">"#
    );
    let _ = writeln!(
        out,
        "    <hardware><plugin>chainsight/ModuleBus</plugin></hardware>"
    );
    for (index, m) in robot.modules.iter().enumerate() {
        let (tag, name) = if m.is_joint() {
            ("joint", joint_name(robot, index))
        } else if m.spec.kind == crate::catalog::ModuleKind::Tool {
            ("gpio", format!("{}tool", prefix(robot, index)))
        } else {
            continue;
        };
        let _ = writeln!(out, r#"    <{tag} name="{}">"#, esc(&name));
        let _ = writeln!(
            out,
            r#"      <param name="module_type">{}</param>"#,
            esc(m.code())
        );
        if let Some(serial) = &m.serial {
            let _ = writeln!(out, r#"      <param name="serial">{}</param>"#, esc(serial));
        }
        if let Some(bus) = bus_ids.get(index).copied().flatten() {
            let _ = writeln!(out, r#"      <param name="bus_id">{bus}</param>"#);
        }
        if tag == "joint" {
            let _ = writeln!(out, r#"      <command_interface name="position"/>"#);
            let _ = writeln!(out, r#"      <state_interface name="position"/>"#);
        }
        let _ = writeln!(out, "    </{tag}>");
    }
    let _ = writeln!(out, "  </ros2_control>");
}

fn header(out: &mut String, robot: &Robot, name: &str, xacro: bool) {
    let _ = writeln!(out, r#"<?xml version="1.0"?>"#);
    let _ = writeln!(
        out,
        "<!-- Generated by chainsight {} from {} -->",
        env!("CARGO_PKG_VERSION"),
        comment_text(&robot.chain())
    );
    if xacro {
        let _ = writeln!(
            out,
            r#"<robot name="{}" xmlns:xacro="{XACRO_NS}">"#,
            esc(name)
        );
    } else {
        let _ = writeln!(out, r#"<robot name="{}">"#, esc(name));
    }
    let _ = writeln!(out, r#"  <link name="{BASE_LINK}"/>"#);
}

/// The URDF of `robot`; `bus_ids[i]` is module `i`'s bus address, if known.
pub fn to_urdf(robot: &Robot, name: &str, bus_ids: &[Option<i64>]) -> String {
    let mut out = String::new();
    header(&mut out, robot, name, false);
    for index in 0..robot.modules.len() {
        let _ = writeln!(out, "  <!-- {} -->", comment(robot, index, bus_ids));
        module_body(&mut out, &robot.modules[index], &prefix(robot, index), "  ");
        mount_joint(&mut out, robot, index);
    }
    hardware(&mut out, robot, bus_ids);
    out.push_str("</robot>\n");
    out
}

fn macro_name(module: &RobotModule) -> String {
    format!(
        "chainsight_{}{}",
        module.code(),
        if module.inverted { "_inverted" } else { "" }
    )
}

/// The Xacro of `robot`: one macro per module type and install direction used, and a robot
/// that instantiates them and bolts them together. `xacro` expands it to `to_urdf`'s elements.
pub fn to_xacro(robot: &Robot, name: &str, bus_ids: &[Option<i64>]) -> String {
    let mut out = String::new();
    header(&mut out, robot, name, true);
    let mut written = BTreeSet::new();
    for module in &robot.modules {
        let macro_name = macro_name(module);
        if !written.insert(macro_name.clone()) {
            continue;
        }
        let _ = writeln!(
            out,
            "  <!-- {}{}: {} -->",
            module.code(),
            if module.inverted {
                "' (inverted install)"
            } else {
                ""
            },
            comment_text(&module.spec.name)
        );
        let _ = writeln!(
            out,
            r#"  <xacro:macro name="{}" params="prefix">"#,
            esc(&macro_name)
        );
        module_body(&mut out, module, "${prefix}", "    ");
        let _ = writeln!(out, "  </xacro:macro>");
    }
    for index in 0..robot.modules.len() {
        let _ = writeln!(out, "  <!-- {} -->", comment(robot, index, bus_ids));
        let _ = writeln!(
            out,
            r#"  <xacro:{} prefix="{}"/>"#,
            esc(&macro_name(&robot.modules[index])),
            esc(&prefix(robot, index))
        );
        mount_joint(&mut out, robot, index);
    }
    hardware(&mut out, robot, bus_ids);
    out.push_str("</robot>\n");
    out
}
