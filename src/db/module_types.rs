//! Queries on module types.

use serde::Serialize;
use sqlx::{Row, Sqlite, SqlitePool, Transaction};

use super::Writer;
use super::{Error, Result, conflict_on, interface_sizes};
use crate::catalog::{FieldError, ModuleTypeSpec, validate_module_type};

/// A stored module type: the client's document plus bookkeeping.
#[derive(Debug, Clone, Serialize)]
pub struct ModuleTypeRecord {
    #[serde(flatten)]
    pub spec: ModuleTypeSpec,
    pub version: i64,
    pub created_at: String,
    pub updated_at: String,
}

macro_rules! select {
    ($tail:literal) => {
        concat!(
            "SELECT geometry, version, created_at, updated_at FROM module_types",
            $tail
        )
    };
}

fn from_row(row: &sqlx::sqlite::SqliteRow) -> Result<ModuleTypeRecord> {
    let geometry: String = row.try_get("geometry")?;
    let spec =
        serde_json::from_str(&geometry).map_err(|e| Error::Sqlx(sqlx::Error::Decode(e.into())))?;
    Ok(ModuleTypeRecord {
        spec,
        version: row.try_get("version")?,
        created_at: row.try_get("created_at")?,
        updated_at: row.try_get("updated_at")?,
    })
}

pub async fn list(pool: &SqlitePool) -> Result<Vec<ModuleTypeRecord>> {
    let rows = sqlx::query(select!(" ORDER BY code"))
        .fetch_all(pool)
        .await?;
    rows.iter().map(from_row).collect()
}

pub async fn get(pool: &SqlitePool, code: &str) -> Result<ModuleTypeRecord> {
    let row = sqlx::query(select!(" WHERE code = ?"))
        .bind(code)
        .fetch_optional(pool)
        .await?
        .ok_or_else(|| Error::NotFound(format!("module type `{code}`")))?;
    from_row(&row)
}

async fn validate(tx: &mut Transaction<'_, Sqlite>, spec: &ModuleTypeSpec) -> Result<()> {
    let sizes = interface_sizes(tx).await?;
    validate_module_type(spec, &sizes).map_err(Error::Invalid)
}

fn geometry_json(spec: &ModuleTypeSpec) -> Result<String> {
    serde_json::to_string(spec).map_err(|e| Error::Sqlx(sqlx::Error::Encode(e.into())))
}

/// Inserts a new module type inside the caller's transaction.
pub async fn insert(tx: &mut Transaction<'_, Sqlite>, spec: &ModuleTypeSpec) -> Result<()> {
    validate(tx, spec).await?;
    sqlx::query("INSERT INTO module_types (code, name, kind, geometry) VALUES (?, ?, ?, ?)")
        .bind(&spec.code)
        .bind(&spec.name)
        .bind(spec.kind.as_str())
        .bind(geometry_json(spec)?)
        .execute(&mut **tx)
        .await
        .map_err(|e| {
            conflict_on(e, |_| {
                Some((
                    "code".into(),
                    format!("module type `{}` already exists", spec.code),
                ))
            })
        })?;
    upsert_slots(tx, spec).await
}

pub async fn create(writer: &Writer, spec: &ModuleTypeSpec) -> Result<ModuleTypeRecord> {
    let pool = writer.pool();
    let mut tx = writer.begin().await?;
    insert(&mut tx, spec).await?;
    tx.commit().await?;
    get(pool, &spec.code).await
}

/// Writes the type's tag slots and removes the ones it no longer has; a slot that still has
/// tags assigned cannot be removed.
async fn upsert_slots(tx: &mut Transaction<'_, Sqlite>, spec: &ModuleTypeSpec) -> Result<()> {
    for slot in &spec.tag_slots {
        sqlx::query(
            "INSERT INTO tag_slots (type_code, name, link, size_m) VALUES (?, ?, ?, ?)
             ON CONFLICT (type_code, name) DO UPDATE SET link = excluded.link, size_m = excluded.size_m",
        )
        .bind(&spec.code)
        .bind(&slot.name)
        .bind(&slot.link)
        .bind(slot.size)
        .execute(&mut **tx)
        .await?;
    }
    let stored: Vec<String> = sqlx::query_scalar("SELECT name FROM tag_slots WHERE type_code = ?")
        .bind(&spec.code)
        .fetch_all(&mut **tx)
        .await?;
    for name in stored.iter().filter(|n| spec.tag_slot(n).is_none()) {
        sqlx::query("DELETE FROM tag_slots WHERE type_code = ? AND name = ?")
            .bind(&spec.code)
            .bind(name)
            .execute(&mut **tx)
            .await
            .map_err(|e| {
                conflict_on(e, |_| {
                    Some((
                        "tag_slots".into(),
                        format!("tag slot `{name}` still has tags assigned; it cannot be removed"),
                    ))
                })
            })?;
    }
    Ok(())
}

/// Replaces a module type's document if the stored version is `expected_version`.
pub async fn replace(
    writer: &Writer,
    code: &str,
    spec: &ModuleTypeSpec,
    expected_version: i64,
) -> Result<ModuleTypeRecord> {
    let pool = writer.pool();
    if spec.code != code {
        return Err(Error::Invalid(vec![FieldError::new(
            "/code",
            format!(
                "the body's code `{}` differs from `{code}` in the URL",
                spec.code
            ),
        )]));
    }
    let mut tx = writer.begin().await?;
    let current: i64 = sqlx::query_scalar("SELECT version FROM module_types WHERE code = ?")
        .bind(code)
        .fetch_optional(&mut *tx)
        .await?
        .ok_or_else(|| Error::NotFound(format!("module type `{code}`")))?;
    if current != expected_version {
        return Err(Error::VersionMismatch {
            expected: expected_version,
            current,
        });
    }
    validate(&mut tx, spec).await?;
    sqlx::query(
        "UPDATE module_types SET name = ?, kind = ?, geometry = ?, version = version + 1,
         updated_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') WHERE code = ?",
    )
    .bind(&spec.name)
    .bind(spec.kind.as_str())
    .bind(geometry_json(spec)?)
    .bind(code)
    .execute(&mut *tx)
    .await?;
    upsert_slots(&mut tx, spec).await?;
    tx.commit().await?;
    get(pool, code).await
}

/// Deletes a module type that no serial uses.
pub async fn delete(writer: &Writer, code: &str, expected_version: Option<i64>) -> Result<()> {
    let mut tx = writer.begin().await?;
    let current: i64 = sqlx::query_scalar("SELECT version FROM module_types WHERE code = ?")
        .bind(code)
        .fetch_optional(&mut *tx)
        .await?
        .ok_or_else(|| Error::NotFound(format!("module type `{code}`")))?;
    if let Some(expected) = expected_version.filter(|v| *v != current) {
        return Err(Error::VersionMismatch { expected, current });
    }
    let users: i64 = sqlx::query_scalar("SELECT count(*) FROM modules WHERE type_code = ?")
        .bind(code)
        .fetch_one(&mut *tx)
        .await?;
    if users > 0 {
        return Err(Error::Conflict {
            field: "code".into(),
            detail: format!(
                "module type `{code}` is used by {users} module(s); delete or move them first"
            ),
        });
    }
    sqlx::query("DELETE FROM module_types WHERE code = ?")
        .bind(code)
        .execute(&mut *tx)
        .await?;
    tx.commit().await?;
    Ok(())
}
