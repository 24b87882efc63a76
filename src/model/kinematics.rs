//! Forward kinematics: every link, tag slot and interface frame in the robot's base frame.

use std::collections::HashMap;

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

use super::robot::Robot;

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
        let mut links: Vec<HashMap<String, Isometry3<f64>>> =
            Vec::with_capacity(self.modules.len());
        for (index, module) in self.modules.iter().enumerate() {
            let attach = module
                .attach()
                .expect("a valid robot's modules all have an attach frame");
            let base_of_attach_link = match &module.mount {
                None => self.mount_transform(index),
                Some(mount) => {
                    let port = self.modules[mount.parent]
                        .port(&mount.port)
                        .expect("a resolved port exists");
                    links[mount.parent][&port.link] * self.mount_transform(index)
                }
            };
            let mut poses = HashMap::new();
            poses.insert(attach.link.clone(), base_of_attach_link);
            let theta = angles.get(index).copied().unwrap_or(0.0);
            if let Some((near, far, motion)) = module.joint_motion(theta) {
                debug_assert_eq!(near, attach.link);
                poses.insert(far, base_of_attach_link * motion);
            }
            links.push(poses);
        }
        Kinematics { links }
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
