//! The module catalog: module types and their geometry, as plain data (no HTTP, no SQL).

mod module_type;
mod validate;

pub use module_type::*;
pub use validate::{FieldError, is_valid_code, validate_module_type};

use serde::Deserialize;

/// A size class of mounting interfaces; only equal classes bolt together.
#[derive(Debug, Clone, PartialEq, Deserialize, serde::Serialize)]
pub struct InterfaceSize {
    pub name: String,
    /// Flange diameter in metres.
    pub diameter: f64,
    /// Pin holes around the flange: the allowed connection angles are multiples of
    /// 360° / `pin_holes`.
    pub pin_holes: u32,
}

impl InterfaceSize {
    /// The connection angles this interface allows, in degrees, canonical (−180, 180].
    pub fn allowed_angles(&self) -> Vec<i32> {
        let pins = self.pin_holes.max(1);
        let mut angles: Vec<i32> = (0..pins)
            .filter(|k| (360 * k) % pins == 0)
            .map(|k| normalize_degrees((360 * k / pins) as i32))
            .collect();
        angles.sort();
        angles
    }
}

/// An angle in whole degrees brought into (−180, 180].
pub fn normalize_degrees(angle: i32) -> i32 {
    let a = angle.rem_euclid(360);
    if a > 180 { a - 360 } else { a }
}

/// A tag family the inventory can assign IDs from.
#[derive(Debug, Clone, PartialEq, Deserialize, serde::Serialize)]
pub struct TagFamily {
    pub name: String,
    /// How many IDs the family has (0 ..= ids - 1).
    pub ids: u32,
}

/// The catalog a new database is seeded with: the paper's module set
/// (`catalog/default-catalog.json`).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DefaultCatalog {
    pub interface_sizes: Vec<InterfaceSize>,
    pub tag_families: Vec<TagFamily>,
    pub module_types: Vec<ModuleTypeSpec>,
}

impl DefaultCatalog {
    pub fn load() -> Result<Self, serde_json::Error> {
        serde_json::from_str(include_str!("../../catalog/default-catalog.json"))
    }
}

/// Demo serials seeded beside the default catalog (`catalog/demo-inventory.json`).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DemoInventory {
    pub family: String,
    pub modules: Vec<DemoModule>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DemoModule {
    pub serial: String,
    #[serde(rename = "type")]
    pub type_code: String,
    pub bus_id: i64,
}

impl DemoInventory {
    pub fn load() -> Result<Self, serde_json::Error> {
        serde_json::from_str(include_str!("../../catalog/demo-inventory.json"))
    }
}
