//! An assembly checked against the catalog: every module's type, install direction, parent
//! port and connection angle resolved.

use std::collections::HashMap;

use nalgebra::{Isometry3, Rotation3, UnitQuaternion, Vector3};
use serde::Serialize;

use super::notation::{Assembly, AssemblyModule, Mount};
use crate::catalog::{InterfaceSize, ModuleKind, ModuleTypeSpec};

/// The module types and interface sizes an assembly is checked against.
#[derive(Debug, Clone, Default)]
pub struct Catalog {
    pub types: HashMap<String, ModuleTypeSpec>,
    pub sizes: HashMap<String, InterfaceSize>,
}

impl Catalog {
    pub fn new(
        types: impl IntoIterator<Item = ModuleTypeSpec>,
        sizes: impl IntoIterator<Item = InterfaceSize>,
    ) -> Self {
        Self {
            types: types.into_iter().map(|t| (t.code.clone(), t)).collect(),
            sizes: sizes.into_iter().map(|s| (s.name.clone(), s)).collect(),
        }
    }
}

/// What is wrong with an assembly, and at which module.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AssemblyError {
    /// Index of the module in the assembly as given.
    pub module: usize,
    pub message: String,
}

/// The port name an inverted module offers its child: its input flange.
pub const INVERTED_PORT: &str = "input";

/// Half a turn about x: turns an interface frame to face the other way along the chain,
/// keeping pin hole 0 where it is.
fn flip() -> Isometry3<f64> {
    Isometry3::from_parts(
        nalgebra::Translation3::identity(),
        UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI),
    )
}

/// A joint's motion in chain order at angle `theta`: the turn about `axis` (the catalog's,
/// parent to child), or its inverse when the module is installed inverted.
pub fn joint_turn(
    axis: &nalgebra::Unit<Vector3<f64>>,
    theta: f64,
    inverted: bool,
) -> Isometry3<f64> {
    let rotation = Rotation3::from_axis_angle(axis, theta);
    let upright = Isometry3::from_parts(nalgebra::Translation3::identity(), rotation.into());
    if inverted { upright.inverse() } else { upright }
}

/// A mounting frame of a module: on which link, where.
#[derive(Debug, Clone)]
pub struct Frame {
    pub link: String,
    pub pose: Isometry3<f64>,
    pub size: String,
}

/// A resolved mount: the parent, the port used on it and the connection angle.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ResolvedMount {
    pub parent: usize,
    pub port: String,
    /// Degrees, canonical in (−180, 180].
    pub angle: i32,
}

#[derive(Debug, Clone)]
pub struct RobotModule {
    pub spec: ModuleTypeSpec,
    pub inverted: bool,
    pub serial: Option<String>,
    pub mount: Option<ResolvedMount>,
    pub children: Vec<usize>,
}

impl RobotModule {
    pub fn code(&self) -> &str {
        &self.spec.code
    }

    pub fn is_joint(&self) -> bool {
        self.spec.joint.is_some()
    }

    /// The frame that meets the parent (or, on the base, the robot's base frame).
    pub fn attach(&self) -> Option<Frame> {
        let spec = &self.spec;
        if !self.inverted {
            return Some(Frame {
                link: spec.input.link.clone(),
                pose: spec.input.origin.isometry(),
                size: spec.input.size.clone(),
            });
        }
        if let Some(out) = spec.outputs.first() {
            return Some(Frame {
                link: out.link.clone(),
                pose: out.origin.isometry() * flip(),
                size: out.size.clone(),
            });
        }
        // An inverted tool stands on its working end.
        let tool = spec.tool_frame.as_ref()?;
        Some(Frame {
            link: tool.link.clone(),
            pose: tool.origin.isometry() * flip(),
            size: String::new(),
        })
    }

    /// The ports children can use, in order.
    pub fn ports(&self) -> Vec<(String, Frame)> {
        let spec = &self.spec;
        if self.inverted {
            let input = &spec.input;
            vec![(
                INVERTED_PORT.to_string(),
                Frame {
                    link: input.link.clone(),
                    pose: input.origin.isometry() * flip(),
                    size: input.size.clone(),
                },
            )]
        } else {
            spec.outputs
                .iter()
                .map(|o| {
                    (
                        o.name.clone(),
                        Frame {
                            link: o.link.clone(),
                            pose: o.origin.isometry(),
                            size: o.size.clone(),
                        },
                    )
                })
                .collect()
        }
    }

    pub fn port(&self, name: &str) -> Option<Frame> {
        self.ports()
            .into_iter()
            .find(|(n, _)| n == name)
            .map(|(_, f)| f)
    }

    /// The joint's motion in chain order: the pose of the far link in the near link's frame at
    /// angle `theta`, with the near link's name and the far link's name.
    pub fn joint_motion(&self, theta: f64) -> Option<(String, String, Isometry3<f64>)> {
        let joint = self.spec.joint.as_ref()?;
        let axis = nalgebra::Unit::new_normalize(joint.axis_vector());
        let motion = joint_turn(&axis, theta, self.inverted);
        Some(if self.inverted {
            (joint.child.clone(), joint.parent.clone(), motion)
        } else {
            (joint.parent.clone(), joint.child.clone(), motion)
        })
    }

    /// The joint axis in chain order, in the near link's frame (reversed when inverted).
    pub fn chain_axis(&self) -> Option<Vector3<f64>> {
        let joint = self.spec.joint.as_ref()?;
        Some(if self.inverted {
            -joint.axis_vector()
        } else {
            joint.axis_vector()
        })
    }
}

/// A valid robot: a tree of resolved modules, base first, in canonical order (depth first,
/// children in the order of the parent's ports).
#[derive(Debug, Clone)]
pub struct Robot {
    pub modules: Vec<RobotModule>,
}

impl Robot {
    /// Checks `assembly` against `catalog`, reporting every problem found.
    pub fn from_assembly(
        assembly: &Assembly,
        catalog: &Catalog,
    ) -> Result<Robot, Vec<AssemblyError>> {
        let mut errors = Vec::new();
        let mut fail =
            |module: usize, message: String| errors.push(AssemblyError { module, message });
        if assembly.modules.is_empty() {
            fail(0, "an assembly needs at least one module".into());
        }
        let mut modules: Vec<Option<RobotModule>> = Vec::new();
        let mut used_ports: HashMap<(usize, String), usize> = HashMap::new();
        for (index, module) in assembly.modules.iter().enumerate() {
            let label = describe(module);
            let Some(spec) = catalog.types.get(&module.code) else {
                fail(
                    index,
                    format!("{label}: unknown module type `{}`", module.code),
                );
                modules.push(None);
                continue;
            };
            let placed = RobotModule {
                spec: spec.clone(),
                inverted: module.inverted,
                serial: module.serial.clone(),
                mount: None,
                children: Vec::new(),
            };
            let attach = placed.attach();
            if module.inverted && spec.kind != ModuleKind::Tool && spec.outputs.len() != 1 {
                fail(
                    index,
                    format!(
                        "{label}: only a module with exactly one output can be installed inverted"
                    ),
                );
            }
            if module.inverted && attach.is_none() {
                fail(
                    index,
                    format!("{label}: a tool without a tool frame cannot be installed inverted"),
                );
            }
            let inverted_tool = module.inverted && spec.kind == ModuleKind::Tool;
            let mount = match (&module.mount, index) {
                (None, 0) => None,
                (Some(_), _) if inverted_tool => {
                    fail(
                        index,
                        format!(
                            "{label}: an inverted tool stands on its working end, so it can only be the base"
                        ),
                    );
                    None
                }
                (None, _) => {
                    fail(
                        index,
                        format!("{label}: only the first module (the base) has no parent"),
                    );
                    None
                }
                (Some(_), 0) => {
                    fail(index, format!("{label}: the base module has no parent"));
                    None
                }
                (Some(mount), _) if mount.parent >= index => {
                    fail(index, format!("{label}: its parent must come before it"));
                    None
                }
                (Some(mount), _) => match &modules[mount.parent] {
                    None => None,
                    Some(parent) => resolve_mount(
                        index,
                        &label,
                        mount,
                        parent,
                        &placed,
                        catalog,
                        &mut used_ports,
                        &mut fail,
                    ),
                },
            };
            modules.push(Some(RobotModule { mount, ..placed }));
        }
        if !errors.is_empty() {
            return Err(errors);
        }
        let modules: Vec<RobotModule> = modules
            .into_iter()
            .map(|m| m.expect("no errors, so every module resolved"))
            .collect();
        Ok(Robot::canonical(modules))
    }

    /// Re-orders modules depth first with children in port order, renumbering parents.
    fn canonical(mut modules: Vec<RobotModule>) -> Robot {
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); modules.len()];
        for (i, m) in modules.iter().enumerate() {
            if let Some(mount) = &m.mount {
                children[mount.parent].push(i);
            }
        }
        for (parent, list) in children.iter_mut().enumerate() {
            let ports: Vec<String> = modules[parent]
                .ports()
                .into_iter()
                .map(|(n, _)| n)
                .collect();
            list.sort_by_key(|c| {
                let port = &modules[*c]
                    .mount
                    .as_ref()
                    .expect("a child has a mount")
                    .port;
                ports.iter().position(|p| p == port).unwrap_or(usize::MAX)
            });
        }
        let mut order = Vec::with_capacity(modules.len());
        let mut stack = vec![0];
        while let Some(i) = stack.pop() {
            order.push(i);
            stack.extend(children[i].iter().rev());
        }
        let mut new_index = vec![0; modules.len()];
        for (new, old) in order.iter().enumerate() {
            new_index[*old] = new;
        }
        let mut slots: Vec<Option<RobotModule>> = modules.drain(..).map(Some).collect();
        let mut out: Vec<RobotModule> = order
            .iter()
            .map(|old| slots[*old].take().expect("each once"))
            .collect();
        for m in &mut out {
            if let Some(mount) = &mut m.mount {
                mount.parent = new_index[mount.parent];
            }
        }
        for i in 0..out.len() {
            if let Some(parent) = out[i].mount.as_ref().map(|m| m.parent) {
                out[parent].children.push(i);
            }
        }
        Robot { modules: out }
    }

    /// The canonical assembly: ports written only where a module has several children or its
    /// only child does not use the first port.
    pub fn assembly(&self) -> Assembly {
        let modules = self
            .modules
            .iter()
            .map(|m| AssemblyModule {
                code: m.spec.code.clone(),
                inverted: m.inverted,
                serial: m.serial.clone(),
                mount: m.mount.as_ref().map(|mount| {
                    let parent = &self.modules[mount.parent];
                    let first_port = parent.ports().first().map(|(n, _)| n.clone());
                    let implicit = parent.children.len() == 1
                        && first_port.as_deref() == Some(mount.port.as_str());
                    Mount {
                        parent: mount.parent,
                        port: (!implicit).then(|| mount.port.clone()),
                        angle: mount.angle,
                    }
                }),
            })
            .collect();
        Assembly { modules }
    }

    /// The canonical chain string.
    pub fn chain(&self) -> String {
        self.assembly().to_notation()
    }

    /// Indices of the joint modules, in order.
    pub fn joint_modules(&self) -> Vec<usize> {
        (0..self.modules.len())
            .filter(|i| self.modules[*i].is_joint())
            .collect()
    }
}

fn describe(module: &AssemblyModule) -> String {
    format!(
        "`{}{}`",
        module.code,
        if module.inverted { "'" } else { "" }
    )
}

#[allow(clippy::too_many_arguments)]
fn resolve_mount(
    index: usize,
    label: &str,
    mount: &Mount,
    parent: &RobotModule,
    child: &RobotModule,
    catalog: &Catalog,
    used_ports: &mut HashMap<(usize, String), usize>,
    fail: &mut impl FnMut(usize, String),
) -> Option<ResolvedMount> {
    let parent_label = format!(
        "`{}{}`",
        parent.code(),
        if parent.inverted { "'" } else { "" }
    );
    let ports = parent.ports();
    if ports.is_empty() {
        fail(
            index,
            format!("{label}: its parent {parent_label} is a tool module and takes no child"),
        );
        return None;
    }
    let port = match &mount.port {
        Some(name) => match ports.iter().find(|(n, _)| n == name) {
            Some(found) => found.clone(),
            None => {
                let names: Vec<&str> = ports.iter().map(|(n, _)| n.as_str()).collect();
                fail(
                    index,
                    format!(
                        "{label}: {parent_label} has no port `{name}` (ports: {})",
                        names.join(", ")
                    ),
                );
                return None;
            }
        },
        None => match ports
            .iter()
            .find(|(n, _)| !used_ports.contains_key(&(mount.parent, n.clone())))
        {
            Some(free) => free.clone(),
            None => {
                fail(
                    index,
                    format!("{label}: every port of its parent {parent_label} is already used"),
                );
                return None;
            }
        },
    };
    if let Some(other) = used_ports.insert((mount.parent, port.0.clone()), index) {
        fail(
            index,
            format!(
                "{label}: port `{}` of {parent_label} is already used by module {other}",
                port.0
            ),
        );
        return None;
    }
    let attach = child.attach()?;
    if attach.size != port.1.size {
        let hint = if attach.size.is_empty() {
            String::new()
        } else {
            format!(" ({} to {} needs an adapter)", port.1.size, attach.size)
        };
        fail(
            index,
            format!(
                "{label}: its {} interface does not fit the {} port of {parent_label}{hint}",
                if attach.size.is_empty() {
                    "working end"
                } else {
                    attach.size.as_str()
                },
                port.1.size
            ),
        );
        return None;
    }
    let angle = crate::catalog::normalize_degrees(mount.angle);
    if let Some(size) = catalog.sizes.get(&port.1.size) {
        let allowed = size.allowed_angles();
        if !allowed.contains(&angle) {
            let list: Vec<String> = allowed.iter().map(|a| a.to_string()).collect();
            fail(
                index,
                format!(
                    "{label}: connection angle {}° is not one the {} interface allows ({}°)",
                    angle,
                    size.name,
                    list.join("°, ")
                ),
            );
            return None;
        }
    }
    Some(ResolvedMount {
        parent: mount.parent,
        port: port.0,
        angle,
    })
}
