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
