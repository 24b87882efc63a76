//! Tag lookup: family + ID → module, type and slot.

use serde::Serialize;
use sqlx::{Row, SqlitePool};

use super::{Error, Result, module_types, modules};
use crate::catalog::{ModuleKind, TagSlot};
use crate::pipeline::lookup::{ModuleStatus, Resolved, TagInventory};

/// The columns [`resolved`] reads: each tag with its module and its module's type, in one
/// query: the pipeline's lookup waits on it from a worker thread three times a photo, and a
/// query per type had made 18 of an identification's 28.
macro_rules! resolved_select {
    () => {
        "SELECT t.tag_id, t.slot, m.serial, m.type_code, m.status, m.bus_id, mt.geometry
         FROM tags t JOIN modules m ON m.id = t.module_id
         JOIN module_types mt ON mt.code = m.type_code"
    };
}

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

/// Resolves many tag IDs of one family at once; IDs not in the inventory are absent.
pub async fn resolve(
    pool: &SqlitePool,
    family: &str,
    ids: &[u32],
) -> Result<std::collections::HashMap<u32, Resolved>> {
    let list = serde_json::to_string(ids).expect("a list of integers serialises");
    resolved(
        pool,
        concat!(
            resolved_select!(),
            " WHERE t.family = ? AND t.tag_id IN (SELECT value FROM json_each(?))"
        ),
        family,
        list,
    )
    .await
}

/// Every tag of one family on the modules `serials` names, by ID.
pub async fn tags_of(
    pool: &SqlitePool,
    family: &str,
    serials: &[&str],
) -> Result<std::collections::HashMap<u32, Resolved>> {
    let list = serde_json::to_string(serials).expect("a list of strings serialises");
    resolved(
        pool,
        concat!(
            resolved_select!(),
            " WHERE t.family = ? AND m.serial IN (SELECT value FROM json_each(?))"
        ),
        family,
        list,
    )
    .await
}

/// The tags `query` ([`resolved_select`] and a filter on the family and a JSON `list`) finds,
/// with their slots' geometry.
async fn resolved(
    pool: &SqlitePool,
    query: &'static str,
    family: &str,
    list: String,
) -> Result<std::collections::HashMap<u32, Resolved>> {
    let rows = sqlx::query(query)
        .bind(family)
        .bind(list)
        .fetch_all(pool)
        .await?;
    let mut types = std::collections::HashMap::new();
    let mut out = std::collections::HashMap::new();
    for row in rows {
        let type_code: String = row.try_get("type_code")?;
        if !types.contains_key(&type_code) {
            let geometry: String = row.try_get("geometry")?;
            types.insert(
                type_code.clone(),
                module_types::spec_from_geometry(&geometry)?,
            );
        }
        let slot_name: String = row.try_get("slot")?;
        let Some(slot) = types[&type_code].tag_slot(&slot_name).cloned() else {
            continue;
        };
        let status: String = row.try_get("status")?;
        let status = ModuleStatus::parse(&status).unwrap_or(ModuleStatus::Active);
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

/// The inventory as the pipeline's lookup reads it on a worker thread: the query runs on the
/// service's runtime while the worker (not a runtime thread) waits for it.
pub struct BlockingInventory {
    pool: SqlitePool,
    runtime: tokio::runtime::Handle,
}

impl BlockingInventory {
    /// Must be made on the runtime (it keeps a handle to it).
    pub fn new(pool: &SqlitePool) -> Self {
        BlockingInventory {
            pool: pool.clone(),
            runtime: tokio::runtime::Handle::current(),
        }
    }
}

impl TagInventory for BlockingInventory {
    fn resolve(
        &self,
        family: &str,
        ids: &[u32],
    ) -> std::result::Result<std::collections::HashMap<u32, Resolved>, String> {
        self.runtime
            .block_on(resolve(&self.pool, family, ids))
            .map_err(|e| e.to_string())
    }

    fn tags_of(
        &self,
        family: &str,
        serials: &[&str],
    ) -> std::result::Result<std::collections::HashMap<u32, Resolved>, String> {
        self.runtime
            .block_on(tags_of(&self.pool, family, serials))
            .map_err(|e| e.to_string())
    }
}
