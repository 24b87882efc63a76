//! Tag lookup: family + ID → module, type and slot.

use serde::Serialize;
use sqlx::{Row, SqlitePool};

use super::{Error, Result, module_types, modules};
use crate::catalog::{ModuleKind, TagSlot};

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

/// A detected tag's place in the inventory.
#[derive(Debug, Clone)]
pub struct Resolved {
    pub serial: String,
    pub type_code: String,
    pub status: modules::Status,
    pub bus_id: Option<i64>,
    pub slot: TagSlot,
}

/// Resolves many tag IDs of one family at once; IDs not in the inventory are absent.
pub async fn resolve(
    pool: &SqlitePool,
    family: &str,
    ids: &[u32],
) -> Result<std::collections::HashMap<u32, Resolved>> {
    let list = serde_json::to_string(ids).expect("a list of integers serialises");
    let rows = sqlx::query(
        "SELECT t.tag_id, t.slot, m.serial, m.type_code, m.status, m.bus_id FROM tags t
         JOIN modules m ON m.id = t.module_id
         WHERE t.family = ? AND t.tag_id IN (SELECT value FROM json_each(?))",
    )
    .bind(family)
    .bind(list)
    .fetch_all(pool)
    .await?;
    let mut types = std::collections::HashMap::new();
    let mut out = std::collections::HashMap::new();
    for row in rows {
        let type_code: String = row.try_get("type_code")?;
        if !types.contains_key(&type_code) {
            types.insert(
                type_code.clone(),
                module_types::get(pool, &type_code).await?,
            );
        }
        let slot_name: String = row.try_get("slot")?;
        let Some(slot) = types[&type_code].spec.tag_slot(&slot_name).cloned() else {
            continue;
        };
        let status: String = row.try_get("status")?;
        let status = match status.as_str() {
            "damaged" => modules::Status::Damaged,
            "retired" => modules::Status::Retired,
            _ => modules::Status::Active,
        };
        let id: i64 = row.try_get("tag_id")?;
        out.insert(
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
