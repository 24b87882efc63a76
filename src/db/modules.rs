//! Queries on fabricated modules (serials) and the tags assigned to them.

use std::collections::{BTreeSet, HashMap};

use serde::{Deserialize, Serialize};
use sqlx::{Row, Sqlite, SqlitePool, Transaction};

use super::Writer;
use super::{Error, Result, conflict_on};
use crate::catalog::{FieldError, ModuleTypeSpec};

pub use crate::pipeline::lookup::ModuleStatus as Status;

fn parse_status(text: &str) -> Result<Status> {
    Status::parse(text)
        .ok_or_else(|| Error::Sqlx(sqlx::Error::Decode(format!("bad status {text}").into())))
}

/// A tag stuck on a module: which family and ID, on which of the type's slots.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct ModuleTag {
    pub family: String,
    pub tag_id: i64,
    pub slot: String,
}

#[derive(Debug, Clone, Serialize)]
pub struct Module {
    #[serde(skip)]
    pub id: i64,
    pub serial: String,
    #[serde(rename = "type")]
    pub type_code: String,
    pub bus_id: Option<i64>,
    pub status: Status,
    pub notes: String,
    pub version: i64,
    pub created_at: String,
    pub updated_at: String,
    pub tags: Vec<ModuleTag>,
}

/// A tag ID asked for explicitly when creating a module.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TagRequest {
    pub slot: String,
    pub tag_id: i64,
}

#[derive(Debug, Clone)]
pub struct NewModule {
    pub serial: String,
    pub type_code: String,
    pub bus_id: Option<i64>,
    pub status: Status,
    pub notes: String,
    /// Family to assign tag IDs from; the inventory's default when `None`.
    pub family: Option<String>,
    /// Slots given here get the ID asked for; every other slot gets the lowest free ID.
    pub tags: Vec<TagRequest>,
}

/// Fields a client may change after creation; `None` leaves a field as it is.
#[derive(Debug, Clone, Default)]
pub struct ModulePatch {
    pub bus_id: Option<Option<i64>>,
    pub status: Option<Status>,
    pub notes: Option<String>,
}

pub const DEFAULT_FAMILY: &str = "tag36h11";

/// Longest `notes` of a module, in characters.
pub const MAX_NOTES_CHARS: usize = 2000;

fn check_notes(notes: &str, invalid: &mut Vec<FieldError>) {
    let chars = notes.chars().count();
    if chars > MAX_NOTES_CHARS {
        invalid.push(FieldError::new(
            "/notes",
            format!("notes are at most {MAX_NOTES_CHARS} characters, got {chars}"),
        ));
    }
}

fn module_conflict(err: sqlx::Error, new: &NewModule) -> Error {
    conflict_on(err, |message| {
        if message.contains("modules.serial") {
            Some((
                "serial".into(),
                format!("serial `{}` already exists", new.serial),
            ))
        } else if message.contains("modules.bus_id") {
            Some((
                "bus_id".into(),
                format!(
                    "bus ID {} is already used by another module",
                    new.bus_id.unwrap_or_default()
                ),
            ))
        } else {
            None
        }
    })
}

/// Inserts a module and its tags inside the caller's transaction.
pub async fn insert(tx: &mut Transaction<'_, Sqlite>, new: &NewModule) -> Result<i64> {
    let mut invalid = Vec::new();
    // Serials appear in URLs and on labels.
    if !super::is_plain_name(&new.serial) {
        invalid.push(FieldError::new(
            "/serial",
            format!("a serial is {}", super::PLAIN_NAME),
        ));
    }
    check_notes(&new.notes, &mut invalid);
    if let Some(bus) = new.bus_id.filter(|b| *b < 0) {
        invalid.push(FieldError::new(
            "/bus_id",
            format!("must be non-negative, got {bus}"),
        ));
    }
    let geometry: Option<String> =
        sqlx::query_scalar("SELECT geometry FROM module_types WHERE code = ?")
            .bind(&new.type_code)
            .fetch_optional(&mut **tx)
            .await?;
    let spec: Option<ModuleTypeSpec> = match geometry {
        Some(g) => {
            Some(serde_json::from_str(&g).map_err(|e| Error::Sqlx(sqlx::Error::Decode(e.into())))?)
        }
        None => {
            invalid.push(FieldError::new(
                "/type",
                format!("unknown module type `{}`", new.type_code),
            ));
            None
        }
    };
    let family = new.family.as_deref().unwrap_or(DEFAULT_FAMILY);
    let id_count: Option<i64> =
        sqlx::query_scalar("SELECT id_count FROM tag_families WHERE name = ?")
            .bind(family)
            .fetch_optional(&mut **tx)
            .await?;
    if id_count.is_none() {
        invalid.push(FieldError::new(
            "/family",
            format!("unknown tag family `{family}`"),
        ));
    }
    let mut asked: HashMap<&str, i64> = HashMap::new();
    for (n, tag) in new.tags.iter().enumerate() {
        if let Some(spec) = &spec
            && spec.tag_slot(&tag.slot).is_none()
        {
            invalid.push(FieldError::new(
                format!("/tags/{n}/slot"),
                format!("type `{}` has no tag slot `{}`", spec.code, tag.slot),
            ));
        }
        if let Some(count) = id_count
            && !(0..count).contains(&tag.tag_id)
        {
            invalid.push(FieldError::new(
                format!("/tags/{n}/tag_id"),
                format!("{family} has IDs 0 to {}, got {}", count - 1, tag.tag_id),
            ));
        }
        if asked.insert(&tag.slot, tag.tag_id).is_some() {
            invalid.push(FieldError::new(
                format!("/tags/{n}/slot"),
                "slot given twice",
            ));
        }
    }
    let mut seen_ids = BTreeSet::new();
    for (n, tag) in new.tags.iter().enumerate() {
        if !seen_ids.insert(tag.tag_id) {
            invalid.push(FieldError::new(
                format!("/tags/{n}/tag_id"),
                "tag ID given twice",
            ));
        }
    }
    let (Some(spec), Some(id_count), true) = (spec, id_count, invalid.is_empty()) else {
        return Err(Error::Invalid(invalid));
    };

    let id: i64 = sqlx::query_scalar(
        "INSERT INTO modules (serial, type_code, bus_id, status, notes) VALUES (?, ?, ?, ?, ?) RETURNING id",
    )
    .bind(&new.serial)
    .bind(&new.type_code)
    .bind(new.bus_id)
    .bind(new.status.as_str())
    .bind(&new.notes)
    .fetch_one(&mut **tx)
    .await
    .map_err(|e| module_conflict(e, new))?;

    let mut taken: BTreeSet<i64> = sqlx::query_scalar("SELECT tag_id FROM tags WHERE family = ?")
        .bind(family)
        .fetch_all(&mut **tx)
        .await?
        .into_iter()
        .collect();
    taken.extend(asked.values().copied());
    let mut next_free = 0_i64;
    for slot in &spec.tag_slots {
        let tag_id = match asked.get(slot.name.as_str()) {
            Some(id) => *id,
            None => {
                while taken.contains(&next_free) {
                    next_free += 1;
                }
                if next_free >= id_count {
                    return Err(Error::Conflict {
                        field: "family".into(),
                        detail: format!("no free tag IDs left in {family}"),
                    });
                }
                taken.insert(next_free);
                next_free
            }
        };
        sqlx::query(
            "INSERT INTO tags (family, tag_id, module_id, type_code, slot) VALUES (?, ?, ?, ?, ?)",
        )
        .bind(family)
        .bind(tag_id)
        .bind(id)
        .bind(&spec.code)
        .bind(&slot.name)
        .execute(&mut **tx)
        .await
        .map_err(|e| {
            conflict_on(e, |_| {
                Some((
                    "tags".into(),
                    format!("tag {family} {tag_id} is already assigned to another module"),
                ))
            })
        })?;
    }
    Ok(id)
}

pub async fn create(writer: &Writer, new: &NewModule) -> Result<Module> {
    let pool = writer.pool();
    let mut tx = writer.begin().await?;
    insert(&mut tx, new).await?;
    tx.commit().await?;
    get(pool, &new.serial).await
}

const COLUMNS: &str =
    "id, serial, type_code, bus_id, status, notes, version, created_at, updated_at";

fn from_row(row: &sqlx::sqlite::SqliteRow) -> Result<Module> {
    Ok(Module {
        id: row.try_get("id")?,
        serial: row.try_get("serial")?,
        type_code: row.try_get("type_code")?,
        bus_id: row.try_get("bus_id")?,
        status: parse_status(row.try_get("status")?)?,
        notes: row.try_get("notes")?,
        version: row.try_get("version")?,
        created_at: row.try_get("created_at")?,
        updated_at: row.try_get("updated_at")?,
        tags: Vec::new(),
    })
}

/// Fills in the tags of `modules` with one query.
async fn attach_tags<'e, E>(executor: E, modules: &mut [Module]) -> Result<()>
where
    E: sqlx::Executor<'e, Database = Sqlite>,
{
    let ids = serde_json::to_string(&modules.iter().map(|m| m.id).collect::<Vec<_>>())
        .expect("a list of integers serialises");
    let rows = sqlx::query(
        "SELECT module_id, family, tag_id, slot FROM tags
         WHERE module_id IN (SELECT value FROM json_each(?)) ORDER BY module_id, family, tag_id",
    )
    .bind(ids)
    .fetch_all(executor)
    .await?;
    let mut by_module: HashMap<i64, Vec<ModuleTag>> = HashMap::new();
    for row in rows {
        by_module
            .entry(row.try_get("module_id")?)
            .or_default()
            .push(ModuleTag {
                family: row.try_get("family")?,
                tag_id: row.try_get("tag_id")?,
                slot: row.try_get("slot")?,
            });
    }
    for module in modules {
        module.tags = by_module.remove(&module.id).unwrap_or_default();
    }
    Ok(())
}

pub async fn get(pool: &SqlitePool, serial: &str) -> Result<Module> {
    let row = sqlx::query(sqlx::AssertSqlSafe(format!(
        "SELECT {COLUMNS} FROM modules WHERE serial = ?"
    )))
    .bind(serial)
    .fetch_optional(pool)
    .await?
    .ok_or_else(|| Error::NotFound(format!("module `{serial}`")))?;
    let mut modules = [from_row(&row)?];
    attach_tags(pool, &mut modules).await?;
    let [module] = modules;
    Ok(module)
}

#[derive(Debug, Clone, Default)]
pub struct ListFilter {
    pub type_code: Option<String>,
    pub status: Option<Status>,
}

/// One page of modules in creation order, after the module with row ID `after`.
/// Returns the page and, when more follow, the row ID to continue after.
pub async fn list(
    pool: &SqlitePool,
    filter: &ListFilter,
    after: i64,
    limit: u32,
) -> Result<(Vec<Module>, Option<i64>)> {
    let rows = sqlx::query(sqlx::AssertSqlSafe(format!(
        "SELECT {COLUMNS} FROM modules
         WHERE (?1 IS NULL OR type_code = ?1) AND (?2 IS NULL OR status = ?2) AND id > ?3
         ORDER BY id LIMIT ?4"
    )))
    .bind(filter.type_code.as_deref())
    .bind(filter.status.map(Status::as_str))
    .bind(after)
    .bind(i64::from(limit) + 1)
    .fetch_all(pool)
    .await?;
    let modules = rows.iter().map(from_row).collect::<Result<Vec<_>>>()?;
    let (mut modules, next) = super::split_page(modules, limit, |m| m.id);
    attach_tags(pool, &mut modules).await?;
    Ok((modules, next))
}

/// Tells a missing module from a stale version after a conditional write touched no row.
async fn explain_no_row(pool: &SqlitePool, serial: &str, expected: i64) -> Error {
    match sqlx::query_scalar::<_, i64>("SELECT version FROM modules WHERE serial = ?")
        .bind(serial)
        .fetch_optional(pool)
        .await
    {
        Ok(Some(current)) => Error::VersionMismatch { expected, current },
        Ok(None) => Error::NotFound(format!("module `{serial}`")),
        Err(e) => Error::Sqlx(e),
    }
}

/// Applies `patch` if the stored version is `expected_version`.
pub async fn update(
    writer: &Writer,
    serial: &str,
    patch: &ModulePatch,
    expected_version: i64,
) -> Result<Module> {
    let pool = writer.pool();
    let mut invalid = Vec::new();
    if let Some(Some(bus)) = patch.bus_id.filter(|b| b.is_some_and(|b| b < 0)) {
        invalid.push(FieldError::new(
            "/bus_id",
            format!("must be non-negative, got {bus}"),
        ));
    }
    if let Some(notes) = &patch.notes {
        check_notes(notes, &mut invalid);
    }
    if !invalid.is_empty() {
        return Err(Error::Invalid(invalid));
    }
    let result = sqlx::query(
        "UPDATE modules SET
            bus_id = CASE WHEN ?1 THEN ?2 ELSE bus_id END,
            status = COALESCE(?3, status),
            notes = COALESCE(?4, notes),
            version = version + 1,
            updated_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now')
         WHERE serial = ?5 AND version = ?6",
    )
    .bind(patch.bus_id.is_some())
    .bind(patch.bus_id.flatten())
    .bind(patch.status.map(Status::as_str))
    .bind(patch.notes.as_deref())
    .bind(serial)
    .bind(expected_version)
    .execute(pool)
    .await
    .map_err(|e| {
        conflict_on(e, |m| {
            m.contains("modules.bus_id").then(|| {
                (
                    "bus_id".to_string(),
                    format!(
                        "bus ID {} is already used by another module",
                        patch.bus_id.flatten().unwrap_or_default()
                    ),
                )
            })
        })
    })?;
    if result.rows_affected() == 0 {
        return Err(explain_no_row(pool, serial, expected_version).await);
    }
    get(pool, serial).await
}

/// Marks a module retired; its tags stay assigned so old photos still resolve.
pub async fn retire(
    writer: &Writer,
    serial: &str,
    expected_version: Option<i64>,
) -> Result<Module> {
    let pool = writer.pool();
    let current = get(pool, serial).await?;
    let patch = ModulePatch {
        status: Some(Status::Retired),
        ..Default::default()
    };
    update(
        writer,
        serial,
        &patch,
        expected_version.unwrap_or(current.version),
    )
    .await
}

/// Deletes a module and its tags, freeing the tag IDs.
pub async fn delete(writer: &Writer, serial: &str, expected_version: Option<i64>) -> Result<()> {
    let pool = writer.pool();
    let result =
        sqlx::query("DELETE FROM modules WHERE serial = ?1 AND (?2 IS NULL OR version = ?2)")
            .bind(serial)
            .bind(expected_version)
            .execute(pool)
            .await?;
    if result.rows_affected() == 0 {
        return Err(explain_no_row(pool, serial, expected_version.unwrap_or(i64::MIN)).await);
    }
    Ok(())
}
