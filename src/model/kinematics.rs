//! Forward kinematics: every link, tag slot and interface frame in the robot's base frame.

use std::collections::HashMap;

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

use super::robot::{Robot, joint_turn};

/// Rotation about z by a connection angle in degrees.
pub fn connection_rotation(angle_degrees: i32) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::identity(),
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), f64::from(angle_degrees).to_radians()),
    )
}

/// Link poses of one configuration.
#[derive(Debug, Clone)]
pub struct Kinematics {
    /// Per module, link name → pose in the base frame.
    pub links: Vec<HashMap<String, Isometry3<f64>>>,
}

impl Robot {
    /// The pose of the attach link of `index` in its parent's port link frame, or, for the
    /// base, in the base frame: `T_port · Rz(c) · A⁻¹`.
    pub fn mount_transform(&self, index: usize) -> Isometry3<f64> {
        let module = &self.modules[index];
        let attach = module
            .attach()
            .expect("a valid robot's modules all have an attach frame");
        match &module.mount {
            None => attach.pose.inverse(),
            Some(mount) => {
                let port = self.modules[mount.parent]
                    .port(&mount.port)
                    .expect("a resolved port exists");
                port.pose * connection_rotation(mount.angle) * attach.pose.inverse()
            }
        }
    }

    /// Forward kinematics. `angles[i]` is the joint angle θ of module `i` (ignored for modules
    /// without a joint; missing entries are 0).
    pub fn forward(&self, angles: &[f64]) -> Kinematics {
        let plan = KinematicPlan::new(self);
        let poses = plan.forward(angles);
        let mut links: Vec<HashMap<String, Isometry3<f64>>> =
            (0..self.modules.len()).map(|_| HashMap::new()).collect();
        for ((module, name), pose) in plan.links.iter().zip(poses) {
            links[*module].insert(name.clone(), pose);
        }
        Kinematics { links }
    }
}

/// A robot's forward kinematics prepared once: every link numbered and every frame that no
/// joint angle moves (a mount: port, connection angle, attach frame) multiplied out ahead, so
/// that one evaluation is a product per link. The chain refinement evaluates it thousands of
/// times per photo; `Robot::forward` goes through it too, so both give the same numbers to
/// the bit.
#[derive(Debug, Clone)]
pub struct KinematicPlan {
    /// Link number → (module, link name).
    links: Vec<(usize, String)>,
    /// Per module, in the robot's order (a parent before its children).
    steps: Vec<Step>,
}

#[derive(Debug, Clone)]
struct Step {
    /// The link number of the parent's port link (`None` on the base).
    parent_link: Option<usize>,
    /// T_parent-link_attach-link (on the base: T_base_attach-link).
    mount: Isometry3<f64>,
    /// The link number of the attach link.
    near: usize,
    /// The joint: the far link's number, its axis in the near link's frame (upright), and
    /// whether the module is inverted (the motion is then the upright one's inverse).
    joint: Option<(usize, nalgebra::Unit<Vector3<f64>>, bool)>,
}

impl KinematicPlan {
    pub fn new(robot: &Robot) -> Self {
        let mut links: Vec<(usize, String)> = Vec::new();
        let mut steps: Vec<Step> = Vec::with_capacity(robot.modules.len());
        let number = |links: &mut Vec<(usize, String)>, module: usize, name: &str| {
            links.push((module, name.to_string()));
            links.len() - 1
        };
        for (index, module) in robot.modules.iter().enumerate() {
            let attach = module
                .attach()
                .expect("a valid robot's modules all have an attach frame");
            let parent_link = module.mount.as_ref().map(|mount| {
                let port = robot.modules[mount.parent]
                    .port(&mount.port)
                    .expect("a resolved port exists");
                let found = links
                    .iter()
                    .position(|(m, name)| *m == mount.parent && *name == port.link);
                found.expect("a parent comes before its children")
            });
            let near = number(&mut links, index, &attach.link);
            let joint = module.joint_motion(0.0).map(|(near_name, far_name, _)| {
                debug_assert_eq!(near_name, attach.link);
                let joint = module.spec.joint.as_ref().expect("a joint's motion");
                let axis = nalgebra::Unit::new_normalize(joint.axis_vector());
                (number(&mut links, index, &far_name), axis, module.inverted)
            });
            steps.push(Step {
                parent_link,
                mount: robot.mount_transform(index),
                near,
                joint,
            });
        }
        Self { links, steps }
    }

    /// The number of `module`'s link `name`.
    pub fn link_index(&self, module: usize, name: &str) -> Option<usize> {
        self.links
            .iter()
            .position(|(m, n)| *m == module && n == name)
    }

    /// The number of `module`'s far link (the one its joint turns), if it has a joint.
    pub fn far_link(&self, module: usize) -> Option<usize> {
        self.steps.get(module)?.joint.map(|(far, _, _)| far)
    }

    /// Every link's pose in the base frame, by link number.
    pub fn forward(&self, angles: &[f64]) -> Vec<Isometry3<f64>> {
        let mut poses = vec![Isometry3::identity(); self.links.len()];
        for index in 0..self.steps.len() {
            self.place(index, angles, &mut poses);
        }
        poses
    }

    /// [`forward`](Self::forward) at `angles`, given the poses `before` it gives at angles
    /// that differ from these only at the modules `turned`: only the links those joints move
    /// (their modules' far links and everything mounted beyond) are computed again, as
    /// `forward` computes them, and so the result is `forward(angles)` to the bit. The chain
    /// refinement scans one joint at a time over dozens of angles, and a joint moves only the
    /// links after it.
    pub fn forward_turning(
        &self,
        angles: &[f64],
        before: &[Isometry3<f64>],
        turned: &[usize],
    ) -> Vec<Isometry3<f64>> {
        let mut poses = before.to_vec();
        let mut moved = vec![false; self.links.len()];
        for (index, step) in self.steps.iter().enumerate() {
            if step.parent_link.is_some_and(|parent| moved[parent]) {
                moved[step.near] = true;
            } else if !turned.contains(&index) {
                continue;
            }
            if let Some((far, _, _)) = step.joint {
                moved[far] = true;
            }
            self.place(index, angles, &mut poses);
        }
        poses
    }

    /// Module `index`'s links at `angles`, its parent's port link already placed in `poses`.
    fn place(&self, index: usize, angles: &[f64], poses: &mut [Isometry3<f64>]) {
        let step = &self.steps[index];
        let near = match step.parent_link {
            None => step.mount,
            Some(parent) => poses[parent] * step.mount,
        };
        poses[step.near] = near;
        if let Some((far, axis, inverted)) = step.joint {
            let theta = angles.get(index).copied().unwrap_or(0.0);
            poses[far] = near * joint_turn(&axis, theta, inverted);
        }
    }
}

impl Kinematics {
    pub fn link(&self, module: usize, link: &str) -> Option<Isometry3<f64>> {
        self.links.get(module)?.get(link).copied()
    }
}

impl Robot {
    /// A tag slot's pose in the base frame.
    pub fn tag_pose(
        &self,
        kinematics: &Kinematics,
        module: usize,
        slot: &str,
    ) -> Option<Isometry3<f64>> {
        let slot = self.modules.get(module)?.spec.tag_slot(slot)?;
        Some(kinematics.link(module, &slot.link)? * slot.origin.isometry())
    }

    /// The frame of port `port` of `module` in the base frame.
    pub fn port_pose(
        &self,
        kinematics: &Kinematics,
        module: usize,
        port: &str,
    ) -> Option<Isometry3<f64>> {
        let frame = self.modules.get(module)?.port(port)?;
        Some(kinematics.link(module, &frame.link)? * frame.pose)
    }

    /// The frame where `module` meets its parent, in the base frame.
    pub fn attach_pose(&self, kinematics: &Kinematics, module: usize) -> Option<Isometry3<f64>> {
        let frame = self.modules.get(module)?.attach()?;
        Some(kinematics.link(module, &frame.link)? * frame.pose)
    }
}
