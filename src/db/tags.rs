//! Tag lookup: family + ID → module, type and slot.

use serde::Serialize;
use sqlx::{Row, SqlitePool};

use super::{Error, Result, module_types, modules};
use crate::catalog::{ModuleKind, TagSlot};
use crate::model::Catalog;
use crate::pipeline::lookup::{InventorySnapshot, ModuleStatus, Resolved};

#[derive(Debug, Clone, Serialize)]
pub struct TypeSummary {
    pub code: String,
    pub name: String,
    pub kind: ModuleKind,
}

#[derive(Debug, Clone, Serialize)]
pub struct TagLookup {
    pub family: String,
    pub tag_id: i64,
    pub module: modules::Module,
    #[serde(rename = "type")]
    pub module_type: TypeSummary,
    pub slot: TagSlot,
}

pub async fn lookup(pool: &SqlitePool, family: &str, tag_id: i64) -> Result<TagLookup> {
    let not_found = || Error::NotFound(format!("tag {family} {tag_id}"));
    let row = sqlx::query(
        "SELECT m.serial, t.slot FROM tags t JOIN modules m ON m.id = t.module_id
         WHERE t.family = ? AND t.tag_id = ?",
    )
    .bind(family)
    .bind(tag_id)
    .fetch_optional(pool)
    .await?
    .ok_or_else(not_found)?;
    let serial: String = row.try_get("serial")?;
    let slot_name: String = row.try_get("slot")?;
    let module = modules::get(pool, &serial).await?;
    let module_type = module_types::get(pool, &module.type_code).await?;
    let slot = module_type
        .spec
        .tag_slot(&slot_name)
        .cloned()
        .ok_or_else(not_found)?;
    Ok(TagLookup {
        family: family.to_string(),
        tag_id,
        module_type: TypeSummary {
            code: module_type.spec.code.clone(),
            name: module_type.spec.name.clone(),
            kind: module_type.spec.kind,
        },
        module,
        slot,
    })
}

/// Every tag of the inventory with its module, type and slot, as the lookup reads them; the
/// slots' geometry is `catalog`'s (read just before), not parsed again for every row.
pub async fn snapshot(pool: &SqlitePool, catalog: &Catalog) -> Result<InventorySnapshot> {
    let rows = sqlx::query(
        "SELECT t.family, t.tag_id, t.slot, m.serial, m.type_code, m.status, m.bus_id
         FROM tags t JOIN modules m ON m.id = t.module_id",
    )
    .fetch_all(pool)
    .await?;
    let mut out = InventorySnapshot::default();
    for row in rows {
        let type_code: String = row.try_get("type_code")?;
        let slot_name: String = row.try_get("slot")?;
        // A type or slot changed since the catalog was read: the change count has moved too,
        // and the next request makes the copy again.
        let Some(slot) = catalog
            .types
            .get(&type_code)
            .and_then(|t| t.tag_slot(&slot_name))
            .cloned()
        else {
            continue;
        };
        let status: String = row.try_get("status")?;
        let status = ModuleStatus::parse(&status).unwrap_or(ModuleStatus::Active);
        let family: String = row.try_get("family")?;
        let id: i64 = row.try_get("tag_id")?;
        out.insert(
            &family,
            u32::try_from(id).unwrap_or(u32::MAX),
            Resolved {
                serial: row.try_get("serial")?,
                type_code,
                status,
                bus_id: row.try_get("bus_id")?,
                slot,
            },
        );
    }
    Ok(out)
}
