//! The data form of a module type: its rigid links, interfaces, joint and tag slots.
//!
//! Frame conventions are written out in `docs/kinematics.md`. All lengths are metres, angles
//! radians, masses kilograms. Nothing here holds a dimension: every number comes from data.

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

/// What a module does in a chain; decides which parts of the geometry it must have.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ModuleKind {
    /// Two links and one revolute joint between them.
    Joint,
    /// An end effector: one link and no output interface.
    Tool,
    /// A rigid spacer: one link, an input and at least one output.
    Link,
    /// A rigid piece that joins interfaces of different size classes.
    Adapter,
}

impl ModuleKind {
    pub fn as_str(self) -> &'static str {
        match self {
            ModuleKind::Joint => "joint",
            ModuleKind::Tool => "tool",
            ModuleKind::Link => "link",
            ModuleKind::Adapter => "adapter",
        }
    }
}

/// A rigid transform written as URDF writes one: translation, then fixed-axis roll, pitch, yaw
/// (R = Rz(yaw) · Ry(pitch) · Rx(roll)).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct Pose {
    pub xyz: [f64; 3],
    pub rpy: [f64; 3],
}

impl Pose {
    pub fn isometry(&self) -> Isometry3<f64> {
        let [x, y, z] = self.xyz;
        let [r, p, yaw] = self.rpy;
        Isometry3::from_parts(
            Translation3::new(x, y, z),
            UnitQuaternion::from_euler_angles(r, p, yaw),
        )
    }

    /// The pose of an isometry, with `-0` written as `0`.
    pub fn from_isometry(iso: &Isometry3<f64>) -> Self {
        let t = iso.translation.vector;
        let [r, p, y] = rpy_of(&iso.rotation);
        let clean = |v: f64| v + 0.0;
        Pose {
            xyz: [clean(t.x), clean(t.y), clean(t.z)],
            rpy: [clean(r), clean(p), clean(y)],
        }
    }

    pub fn is_finite(&self) -> bool {
        self.xyz
            .iter()
            .chain(self.rpy.iter())
            .all(|v| v.is_finite())
    }
}

/// Roll, pitch, yaw of a rotation (R = Rz(yaw) · Ry(pitch) · Rx(roll)).
///
/// Written out because chains of quarter turns often land exactly on pitch = ±90°, where
/// roll and yaw are not separable: there the formulas that split them read round-off noise as
/// an angle. At that singularity yaw is set to 0 and the roll carries the whole turn.
pub fn rpy_of(rotation: &UnitQuaternion<f64>) -> [f64; 3] {
    let m = rotation.to_rotation_matrix();
    let m = m.matrix();
    let cos_pitch = m[(2, 1)].hypot(m[(2, 2)]);
    let pitch = (-m[(2, 0)]).atan2(cos_pitch);
    if cos_pitch < 1e-9 {
        [(-m[(1, 2)]).atan2(m[(1, 1)]), pitch, 0.0]
    } else {
        [
            m[(2, 1)].atan2(m[(2, 2)]),
            pitch,
            m[(1, 0)].atan2(m[(0, 0)]),
        ]
    }
}

/// The inertia tensor about the centre of mass, in the inertial frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Inertia {
    pub ixx: f64,
    pub iyy: f64,
    pub izz: f64,
    #[serde(default)]
    pub ixy: f64,
    #[serde(default)]
    pub ixz: f64,
    #[serde(default)]
    pub iyz: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Inertial {
    pub mass: f64,
    /// Centre of mass and principal frame, in the link frame.
    #[serde(default)]
    pub origin: Pose,
    pub inertia: Inertia,
}

/// A visual and collision primitive, as URDF has them (a cylinder's axis is its local z).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Shape {
    Box { size: [f64; 3] },
    Cylinder { radius: f64, length: f64 },
    Sphere { radius: f64 },
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Visual {
    #[serde(default)]
    pub origin: Pose,
    pub shape: Shape,
    /// RGBA, each in [0, 1].
    #[serde(default = "default_color")]
    pub color: [f64; 4],
}

fn default_color() -> [f64; 4] {
    [0.7, 0.7, 0.7, 1.0]
}

/// One rigid body of a module. Its frame is the one every pose on it is written in.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Link {
    pub name: String,
    pub inertial: Inertial,
    #[serde(default)]
    pub visuals: Vec<Visual>,
}

/// A mounting flange: where the module bolts to a neighbour.
///
/// Its z axis points from base to tip when the module is installed upright (into the module at
/// the input, out of it at an output); its x axis points at pin hole 0.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Interface {
    pub link: String,
    pub origin: Pose,
    /// Size class, one of the catalog's interface sizes (`large`, `small` by default).
    pub size: String,
}

/// An output interface; named so that a tree can say which port a child uses.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Output {
    pub name: String,
    pub link: String,
    pub origin: Pose,
    pub size: String,
}

/// The revolute joint of a joint module.
///
/// Both link frames have their origin on the axis and coincide at angle 0, so the child link's
/// pose in the parent link's frame is a pure rotation about `axis` by the joint angle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Joint {
    pub parent: String,
    pub child: String,
    /// Unit vector in the parent link's frame.
    pub axis: [f64; 3],
    /// The joint angle at which the module's encoder reads zero.
    #[serde(default)]
    pub zero: f64,
    pub lower: f64,
    pub upper: f64,
    /// Rad/s.
    pub velocity: f64,
    /// N·m.
    pub effort: f64,
}

impl Joint {
    pub fn axis_vector(&self) -> Vector3<f64> {
        Vector3::from(self.axis)
    }
}

/// The working point of a tool (TCP): z is the approach direction.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ToolFrame {
    pub link: String,
    pub origin: Pose,
}

/// Where a printed tag sits on a link.
///
/// The slot frame has its origin at the tag centre, x to the right and y up as the tag is read
/// upright, and z out of the face toward a viewer. `size` is the edge of the black square.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TagSlot {
    pub name: String,
    pub link: String,
    pub origin: Pose,
    pub size: f64,
}

/// A module type as clients write it: everything but the bookkeeping fields.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModuleTypeSpec {
    pub code: String,
    pub name: String,
    pub kind: ModuleKind,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    pub links: Vec<Link>,
    pub input: Interface,
    #[serde(default)]
    pub outputs: Vec<Output>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub joint: Option<Joint>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tool_frame: Option<ToolFrame>,
    pub tag_slots: Vec<TagSlot>,
}

impl ModuleTypeSpec {
    pub fn link(&self, name: &str) -> Option<&Link> {
        self.links.iter().find(|l| l.name == name)
    }

    pub fn tag_slot(&self, name: &str) -> Option<&TagSlot> {
        self.tag_slots.iter().find(|s| s.name == name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn rpy_round_trips_including_gimbal_lock() {
        let cases = [
            [0.3, -0.2, 1.1],
            [0.0, FRAC_PI_2, 0.0],
            [0.7, FRAC_PI_2, -0.4],
            [-2.0, -FRAC_PI_2, 0.9],
            [3.0, FRAC_PI_2 - 1e-4, -3.0],
        ];
        for [r, p, y] in cases {
            let q = UnitQuaternion::from_euler_angles(r, p, y);
            // Noise as composing quarter turns leaves it.
            let noisy = q * UnitQuaternion::from_euler_angles(1e-17, -1e-17, 1e-17);
            let [r2, p2, y2] = rpy_of(&noisy);
            let back = UnitQuaternion::from_euler_angles(r2, p2, y2);
            assert!(back.angle_to(&q) < 1e-9, "{r} {p} {y} -> {r2} {p2} {y2}");
        }
    }
}
