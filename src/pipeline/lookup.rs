//! Look up: every detected tag resolved through the inventory to serial, type, link and slot,
//! or rejected with the reason.

use std::collections::HashMap;

use serde::{Deserialize, Serialize};

use crate::catalog::TagSlot;
use crate::pipeline::detect::Detection;

/// Where a fabricated module stands in its life.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ModuleStatus {
    Active,
    Damaged,
    Retired,
}

impl ModuleStatus {
    pub fn as_str(self) -> &'static str {
        match self {
            ModuleStatus::Active => "active",
            ModuleStatus::Damaged => "damaged",
            ModuleStatus::Retired => "retired",
        }
    }

    pub fn parse(text: &str) -> Option<Self> {
        match text {
            "active" => Some(ModuleStatus::Active),
            "damaged" => Some(ModuleStatus::Damaged),
            "retired" => Some(ModuleStatus::Retired),
            _ => None,
        }
    }
}

/// What the inventory knows of one tag ID: the module it is on and where.
#[derive(Debug, Clone)]
pub struct Resolved {
    pub serial: String,
    pub type_code: String,
    pub status: ModuleStatus,
    pub bus_id: Option<i64>,
    pub slot: TagSlot,
}

/// The inventory as the lookup sees it: tag IDs of one family to where they are. The service
/// answers from its copy of the database ([`InventorySnapshot`]), the benchmarks from a map.
pub trait TagInventory {
    /// Every ID of `ids` the inventory has; absent IDs are unknown.
    fn resolve(&self, family: &str, ids: &[u32]) -> Result<HashMap<u32, Resolved>, String>;

    /// Every tag of `family` on the modules `serials` names, by ID.
    fn tags_of(&self, family: &str, serials: &[&str]) -> Result<HashMap<u32, Resolved>, String>;
}

impl TagInventory for HashMap<u32, Resolved> {
    fn resolve(&self, _family: &str, ids: &[u32]) -> Result<HashMap<u32, Resolved>, String> {
        Ok(ids
            .iter()
            .filter_map(|id| self.get(id).map(|r| (*id, r.clone())))
            .collect())
    }

    fn tags_of(&self, _family: &str, serials: &[&str]) -> Result<HashMap<u32, Resolved>, String> {
        Ok(self
            .iter()
            .filter(|(_, r)| serials.contains(&r.serial.as_str()))
            .map(|(id, r)| (*id, r.clone()))
            .collect())
    }
}

/// The whole inventory in memory: every tag by family and ID. The service keeps one between
/// changes to its database, so a worker's lookups wait on nothing.
#[derive(Debug, Clone, Default)]
pub struct InventorySnapshot {
    families: HashMap<String, HashMap<u32, Resolved>>,
}

impl InventorySnapshot {
    pub fn insert(&mut self, family: &str, id: u32, resolved: Resolved) {
        self.families
            .entry(family.to_string())
            .or_default()
            .insert(id, resolved);
    }

    /// Tags held, every family together.
    pub fn len(&self) -> usize {
        self.families.values().map(HashMap::len).sum()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl TagInventory for InventorySnapshot {
    fn resolve(&self, family: &str, ids: &[u32]) -> Result<HashMap<u32, Resolved>, String> {
        match self.families.get(family) {
            Some(tags) => tags.resolve(family, ids),
            None => Ok(HashMap::new()),
        }
    }

    fn tags_of(&self, family: &str, serials: &[&str]) -> Result<HashMap<u32, Resolved>, String> {
        match self.families.get(family) {
            Some(tags) => tags.tags_of(family, serials),
            None => Ok(HashMap::new()),
        }
    }
}

/// A detection the inventory knows.
#[derive(Debug, Clone, Serialize)]
pub struct LocatedTag {
    #[serde(flatten)]
    pub detection: Detection,
    pub serial: String,
    #[serde(rename = "type")]
    pub type_code: String,
    pub link: String,
    pub slot: String,
    pub module_status: ModuleStatus,
    pub bus_id: Option<i64>,
    #[serde(skip)]
    pub slot_geometry: TagSlot,
}

#[derive(Debug, Clone, Serialize)]
pub struct RejectedTag {
    pub family: String,
    pub id: u32,
    pub corners: [[f64; 2]; 4],
    pub reason: String,
}

impl RejectedTag {
    pub fn new(d: &Detection, reason: impl Into<String>) -> Self {
        RejectedTag {
            family: d.family.clone(),
            id: d.id,
            corners: d.corners,
            reason: reason.into(),
        }
    }
}

/// Splits detections into those the inventory places and those it does not: unknown IDs, and
/// IDs seen more than once (a tag exists once, so at most one of them is real).
pub fn lookup(
    detections: &[Detection],
    resolved: &HashMap<u32, Resolved>,
) -> (Vec<LocatedTag>, Vec<RejectedTag>) {
    let mut count: HashMap<(&str, u32), usize> = HashMap::new();
    for d in detections {
        *count.entry((d.family.as_str(), d.id)).or_default() += 1;
    }
    let mut located = Vec::new();
    let mut rejected = Vec::new();
    for d in detections {
        if count[&(d.family.as_str(), d.id)] > 1 {
            rejected.push(RejectedTag::new(
                d,
                "the same ID was detected more than once",
            ));
            continue;
        }
        match resolved.get(&d.id) {
            None => rejected.push(RejectedTag::new(d, "not in the inventory")),
            Some(r) => located.push(LocatedTag {
                detection: d.clone(),
                serial: r.serial.clone(),
                type_code: r.type_code.clone(),
                link: r.slot.link.clone(),
                slot: r.slot.name.clone(),
                module_status: r.status,
                bus_id: r.bus_id,
                slot_geometry: r.slot.clone(),
            }),
        }
    }
    (located, rejected)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::catalog::DefaultCatalog;

    fn detection(id: u32) -> Detection {
        Detection {
            family: "tag36h11".into(),
            id,
            hamming: 0,
            decision_margin: 50.0,
            corners: [[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]],
            center: [5.0, 5.0],
        }
    }

    #[test]
    fn known_tags_are_placed_and_unknown_or_repeated_ones_rejected_with_the_reason() {
        let catalog = DefaultCatalog::load().unwrap();
        let t = catalog.module_types.iter().find(|t| t.code == "T").unwrap();
        let slot = t.tag_slots[1].clone();
        let inventory: HashMap<u32, Resolved> = [(
            5,
            Resolved {
                serial: "T-001".into(),
                type_code: "T".into(),
                status: ModuleStatus::Damaged,
                bus_id: Some(3),
                slot: slot.clone(),
            },
        )]
        .into();
        let detections: Vec<Detection> = [5, 7, 9, 9].into_iter().map(detection).collect();
        let ids: Vec<u32> = detections.iter().map(|d| d.id).collect();
        let resolved = inventory.resolve("tag36h11", &ids).unwrap();
        assert_eq!(resolved.len(), 1);
        let (located, rejected) = lookup(&detections, &resolved);

        assert_eq!(located.len(), 1);
        let tag = &located[0];
        assert_eq!(
            (tag.serial.as_str(), tag.type_code.as_str()),
            ("T-001", "T")
        );
        assert_eq!(
            (tag.link.as_str(), tag.slot.as_str()),
            (slot.link.as_str(), slot.name.as_str())
        );
        assert_eq!(tag.module_status, ModuleStatus::Damaged);
        assert_eq!(tag.bus_id, Some(3));

        let reasons: Vec<(u32, &str)> =
            rejected.iter().map(|r| (r.id, r.reason.as_str())).collect();
        assert_eq!(
            reasons,
            vec![
                (7, "not in the inventory"),
                (9, "the same ID was detected more than once"),
                (9, "the same ID was detected more than once"),
            ]
        );
    }

    #[test]
    fn a_snapshot_answers_each_family_from_its_own_tags() {
        let catalog = DefaultCatalog::load().unwrap();
        let t = catalog.module_types.iter().find(|t| t.code == "T").unwrap();
        let on = |serial: &str| Resolved {
            serial: serial.into(),
            type_code: "T".into(),
            status: ModuleStatus::Active,
            bus_id: None,
            slot: t.tag_slots[0].clone(),
        };
        let mut snapshot = InventorySnapshot::default();
        snapshot.insert("tag36h11", 5, on("T-001"));
        snapshot.insert("tag36h11", 6, on("T-002"));
        snapshot.insert("tag25h9", 5, on("T-003"));
        assert_eq!(snapshot.len(), 3);

        let serial = |found: HashMap<u32, Resolved>, id: u32| found[&id].serial.clone();
        assert_eq!(
            serial(snapshot.resolve("tag36h11", &[5, 7]).unwrap(), 5),
            "T-001"
        );
        assert_eq!(
            serial(snapshot.resolve("tag25h9", &[5]).unwrap(), 5),
            "T-003"
        );
        assert!(snapshot.resolve("tag16h5", &[5]).unwrap().is_empty());
        let of = snapshot.tags_of("tag36h11", &["T-002", "T-003"]).unwrap();
        assert_eq!(of.keys().copied().collect::<Vec<_>>(), [6]);
    }

    #[test]
    fn module_status_names_round_trip() {
        for status in [
            ModuleStatus::Active,
            ModuleStatus::Damaged,
            ModuleStatus::Retired,
        ] {
            assert_eq!(ModuleStatus::parse(status.as_str()), Some(status));
        }
        assert_eq!(ModuleStatus::parse("lost"), None);
    }
}
