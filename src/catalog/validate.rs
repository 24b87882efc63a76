//! Checks a module type's geometry before it is stored, naming every bad field.

use std::collections::HashSet;

use nalgebra::{Matrix3, SymmetricEigen};
use serde::Serialize;

use super::module_type::{Inertial, ModuleKind, ModuleTypeSpec, Pose, Shape};

/// One problem with a request body, located by a JSON Pointer (RFC 6901).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FieldError {
    pub pointer: String,
    pub detail: String,
}

impl FieldError {
    pub fn new(pointer: impl Into<String>, detail: impl Into<String>) -> Self {
        Self {
            pointer: pointer.into(),
            detail: detail.into(),
        }
    }
}

/// How far a joint axis may be from unit length.
const UNIT_TOLERANCE: f64 = 1e-6;

/// Type codes are letters (and `_`) only: the chain notation reads a module as the letters,
/// an optional quote, then the connection angle's digits.
pub fn is_valid_code(code: &str) -> bool {
    let mut chars = code.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_alphabetic())
        && chars.all(|c| c.is_ascii_alphabetic() || c == '_')
        && code.len() <= 16
}

/// Longest `description` of a module type, in characters.
pub const MAX_DESCRIPTION_CHARS: usize = 2000;

/// Names of links, outputs and tag slots: short identifiers safe in URDF names and URLs.
fn is_valid_name(name: &str) -> bool {
    !name.is_empty()
        && name.len() <= 32
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
}

struct Checker {
    errors: Vec<FieldError>,
}

impl Checker {
    fn fail(&mut self, pointer: impl Into<String>, detail: impl Into<String>) {
        self.errors.push(FieldError::new(pointer, detail));
    }

    fn positive(&mut self, pointer: String, value: f64) {
        if !(value.is_finite() && value > 0.0) {
            self.fail(pointer, format!("must be a positive number, got {value}"));
        }
    }

    fn pose(&mut self, pointer: String, pose: &Pose) {
        if !pose.is_finite() {
            self.fail(pointer, "every number of a pose must be finite");
        }
    }

    fn name(&mut self, pointer: String, name: &str, seen: &mut HashSet<String>) {
        if !is_valid_name(name) {
            self.fail(
                pointer,
                format!("`{name}` is not a valid name (1–32 letters, digits, `_` or `-`)"),
            );
        } else if !seen.insert(name.to_string()) {
            self.fail(pointer, format!("`{name}` is used twice"));
        }
    }

    fn link_ref(&mut self, pointer: String, link: &str, links: &HashSet<String>) {
        if !links.contains(link) {
            self.fail(
                pointer,
                format!("no link named `{link}` in this module type"),
            );
        }
    }

    fn size_class(&mut self, pointer: String, size: &str, sizes: &[String]) {
        if !sizes.iter().any(|s| s == size) {
            self.fail(
                pointer,
                format!(
                    "unknown interface size class `{size}` (known: {})",
                    sizes.join(", ")
                ),
            );
        }
    }

    fn inertial(&mut self, at: &str, inertial: &Inertial) {
        self.positive(format!("{at}/mass"), inertial.mass);
        self.pose(format!("{at}/origin"), &inertial.origin);
        let i = &inertial.inertia;
        let tensor = Matrix3::new(
            i.ixx, i.ixy, i.ixz, //
            i.ixy, i.iyy, i.iyz, //
            i.ixz, i.iyz, i.izz,
        );
        let finite = tensor.iter().all(|v| v.is_finite());
        // A physical inertia tensor is symmetric positive definite and its principal moments
        // obey the triangle inequality; simulators reject anything else.
        let ok = finite && {
            let mut moments: Vec<f64> = SymmetricEigen::new(tensor)
                .eigenvalues
                .iter()
                .copied()
                .collect();
            moments.sort_by(f64::total_cmp);
            moments[0] > 0.0 && moments[0] + moments[1] >= moments[2] * (1.0 - 1e-9)
        };
        if !ok {
            self.fail(
                format!("{at}/inertia"),
                "must be positive definite with principal moments that satisfy the triangle inequality",
            );
        }
    }
}

/// Validates a module type against itself and the catalog's interface size classes.
pub fn validate_module_type(
    spec: &ModuleTypeSpec,
    sizes: &[String],
) -> Result<(), Vec<FieldError>> {
    let mut c = Checker { errors: Vec::new() };

    if !is_valid_code(&spec.code) {
        c.fail(
            "/code",
            format!(
                "`{}` is not a valid type code: 1–16 letters or `_`, starting with a letter",
                spec.code
            ),
        );
    }
    if spec.name.trim().is_empty() || spec.name.chars().count() > 200 {
        c.fail("/name", "must be 1–200 characters");
    }
    if let Some(description) = &spec.description
        && description.chars().count() > MAX_DESCRIPTION_CHARS
    {
        c.fail(
            "/description",
            format!("must be at most {MAX_DESCRIPTION_CHARS} characters"),
        );
    }

    let mut link_names = HashSet::new();
    for (n, link) in spec.links.iter().enumerate() {
        let at = format!("/links/{n}");
        c.name(format!("{at}/name"), &link.name, &mut link_names);
        c.inertial(&format!("{at}/inertial"), &link.inertial);
        for (v, visual) in link.visuals.iter().enumerate() {
            let at = format!("{at}/visuals/{v}");
            c.pose(format!("{at}/origin"), &visual.origin);
            match &visual.shape {
                Shape::Box { size } => {
                    for (k, s) in size.iter().enumerate() {
                        c.positive(format!("{at}/shape/box/size/{k}"), *s);
                    }
                }
                Shape::Cylinder { radius, length } => {
                    c.positive(format!("{at}/shape/cylinder/radius"), *radius);
                    c.positive(format!("{at}/shape/cylinder/length"), *length);
                }
                Shape::Sphere { radius } => {
                    c.positive(format!("{at}/shape/sphere/radius"), *radius)
                }
            }
            if visual.color.iter().any(|v| !(0.0..=1.0).contains(v)) {
                c.fail(format!("{at}/color"), "RGBA components must lie in [0, 1]");
            }
        }
    }

    let expected_links = if spec.kind == ModuleKind::Joint { 2 } else { 1 };
    if spec.links.len() != expected_links {
        c.fail(
            "/links",
            format!(
                "a {} module has exactly {expected_links} link(s), got {}",
                spec.kind.as_str(),
                spec.links.len()
            ),
        );
    }

    c.link_ref("/input/link".into(), &spec.input.link, &link_names);
    c.pose("/input/origin".into(), &spec.input.origin);
    c.size_class("/input/size".into(), &spec.input.size, sizes);

    let mut output_names = HashSet::new();
    for (n, out) in spec.outputs.iter().enumerate() {
        let at = format!("/outputs/{n}");
        c.name(format!("{at}/name"), &out.name, &mut output_names);
        c.link_ref(format!("{at}/link"), &out.link, &link_names);
        c.pose(format!("{at}/origin"), &out.origin);
        c.size_class(format!("{at}/size"), &out.size, sizes);
    }
    match spec.kind {
        ModuleKind::Tool if !spec.outputs.is_empty() => {
            c.fail("/outputs", "a tool module has no output interface")
        }
        ModuleKind::Joint | ModuleKind::Link | ModuleKind::Adapter if spec.outputs.is_empty() => c
            .fail(
                "/outputs",
                format!("a {} module needs at least one output", spec.kind.as_str()),
            ),
        _ => {}
    }

    match (&spec.joint, spec.kind) {
        (None, ModuleKind::Joint) => c.fail("/joint", "a joint module needs a joint"),
        (Some(_), kind) if kind != ModuleKind::Joint => {
            c.fail("/joint", format!("a {} module has no joint", kind.as_str()))
        }
        (Some(joint), _) => {
            c.link_ref("/joint/parent".into(), &joint.parent, &link_names);
            c.link_ref("/joint/child".into(), &joint.child, &link_names);
            if joint.parent == joint.child {
                c.fail(
                    "/joint/child",
                    "the joint's child link must differ from its parent",
                );
            }
            if joint.parent != spec.input.link {
                c.fail(
                    "/joint/parent",
                    "the joint's parent link must be the link that carries the input interface",
                );
            }
            let norm = joint.axis_vector().norm();
            if !norm.is_finite() || (norm - 1.0).abs() > UNIT_TOLERANCE {
                c.fail(
                    "/joint/axis",
                    format!("must be a unit vector, its length is {norm}"),
                );
            }
            if !joint.zero.is_finite() {
                c.fail("/joint/zero", "must be finite");
            }
            if !(joint.lower.is_finite() && joint.upper.is_finite() && joint.lower < joint.upper) {
                c.fail("/joint/upper", "limits must be finite with lower < upper");
            }
            c.positive("/joint/velocity".into(), joint.velocity);
            c.positive("/joint/effort".into(), joint.effort);
        }
        (None, _) => {}
    }

    if let Some(tool) = &spec.tool_frame {
        if spec.kind != ModuleKind::Tool {
            c.fail("/tool_frame", "only tool modules have a tool frame");
        }
        c.link_ref("/tool_frame/link".into(), &tool.link, &link_names);
        c.pose("/tool_frame/origin".into(), &tool.origin);
    }

    if spec.tag_slots.is_empty() {
        c.fail(
            "/tag_slots",
            "a module type needs at least one tag slot to be identified",
        );
    }
    let mut slot_names = HashSet::new();
    for (n, slot) in spec.tag_slots.iter().enumerate() {
        let at = format!("/tag_slots/{n}");
        c.name(format!("{at}/name"), &slot.name, &mut slot_names);
        c.link_ref(format!("{at}/link"), &slot.link, &link_names);
        c.pose(format!("{at}/origin"), &slot.origin);
        c.positive(format!("{at}/size"), slot.size);
    }

    if c.errors.is_empty() {
        Ok(())
    } else {
        Err(c.errors)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::catalog::DefaultCatalog;

    fn sizes() -> Vec<String> {
        vec!["large".into(), "small".into()]
    }

    #[test]
    fn default_catalog_is_valid() {
        let catalog = DefaultCatalog::load().unwrap();
        assert_eq!(catalog.module_types.len(), 11);
        for t in &catalog.module_types {
            validate_module_type(t, &sizes()).unwrap_or_else(|e| panic!("{}: {e:?}", t.code));
        }
    }

    #[test]
    fn bad_fields_are_named() {
        let catalog = DefaultCatalog::load().unwrap();
        let mut t = catalog
            .module_types
            .iter()
            .find(|t| t.code == "T")
            .unwrap()
            .clone();
        t.joint.as_mut().unwrap().axis = [0.0, 0.0, 2.0];
        t.links[1].visuals[0].shape = Shape::Box {
            size: [0.1, -1.0, 0.1],
        };
        t.tag_slots[2].link = "nowhere".into();
        t.outputs[0].size = "huge".into();
        t.links[0].inertial.inertia.izz = 1.0;
        let errors = validate_module_type(&t, &sizes()).unwrap_err();
        let pointers: Vec<&str> = errors.iter().map(|e| e.pointer.as_str()).collect();
        assert_eq!(
            pointers,
            [
                "/links/0/inertial/inertia",
                "/links/1/visuals/0/shape/box/size/1",
                "/outputs/0/size",
                "/joint/axis",
                "/tag_slots/2/link"
            ]
        );
    }

    #[test]
    fn codes_are_letters_only() {
        assert!(is_valid_code("T"));
        assert!(is_valid_code("Hub_x"));
        assert!(!is_valid_code("T2"));
        assert!(!is_valid_code("T'"));
        assert!(!is_valid_code(""));
        assert!(!is_valid_code("_T"));
    }
}
