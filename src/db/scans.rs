//! Scans: an open set of photos of one robot, the answer for all of them so far, and the
//! identification made of them when the scan is closed.

use serde_json::Value;
use sqlx::{Row, SqlitePool};

use super::Writer;
use super::{Error, Result};

#[derive(Debug, Clone)]
pub struct Scan {
    pub id: String,
    pub closed: bool,
    pub options: Value,
    pub photo_count: i64,
    pub result: Option<Value>,
    pub identification_id: Option<String>,
    pub created_at: String,
    pub updated_at: String,
    pub closed_at: Option<String>,
}

/// A stored photo of a scan.
pub struct ScanPhoto {
    pub bytes: Vec<u8>,
    pub sha256: String,
    pub options: Value,
    pub idempotency_key: Option<String>,
}

fn json(text: Option<String>) -> Result<Option<Value>> {
    text.map(|t| serde_json::from_str(&t))
        .transpose()
        .map_err(|e| Error::Sqlx(sqlx::Error::Decode(e.into())))
}

/// The key that started scan `id` (`None`: started while the service ran open).
pub async fn owner(pool: &SqlitePool, id: &str) -> Result<Option<String>> {
    sqlx::query_scalar("SELECT key_name FROM scans WHERE id = ?")
        .bind(id)
        .fetch_optional(pool)
        .await?
        .ok_or_else(|| Error::NotFound(format!("scan `{id}`")))
}

pub async fn create(writer: &Writer, id: &str, options: &Value, owner: Option<&str>) -> Result<()> {
    let pool = writer.pool();
    sqlx::query("INSERT INTO scans (id, state, options, key_name) VALUES (?, 'open', ?, ?)")
        .bind(id)
        .bind(options.to_string())
        .bind(owner)
        .execute(pool)
        .await?;
    Ok(())
}

pub async fn get(pool: &SqlitePool, id: &str) -> Result<Scan> {
    let row = sqlx::query(
        "SELECT id, state, options, photo_count, result, identification_id, created_at,
             updated_at, closed_at
         FROM scans WHERE id = ?",
    )
    .bind(id)
    .fetch_optional(pool)
    .await?
    .ok_or_else(|| Error::NotFound(format!("scan `{id}`")))?;
    Ok(Scan {
        id: row.try_get("id")?,
        closed: row.try_get::<String, _>("state")? == "closed",
        options: json(row.try_get("options")?)?.unwrap_or(Value::Null),
        photo_count: row.try_get("photo_count")?,
        result: json(row.try_get("result")?)?,
        identification_id: row.try_get("identification_id")?,
        created_at: row.try_get("created_at")?,
        updated_at: row.try_get("updated_at")?,
        closed_at: row.try_get("closed_at")?,
    })
}

/// Every photo of a scan, in order.
pub async fn photos(pool: &SqlitePool, id: &str) -> Result<Vec<ScanPhoto>> {
    let rows = sqlx::query(
        "SELECT bytes, sha256, options, idempotency_key FROM scan_photos
         WHERE scan_id = ? ORDER BY photo",
    )
    .bind(id)
    .fetch_all(pool)
    .await?;
    rows.into_iter()
        .map(|row| {
            Ok(ScanPhoto {
                bytes: row.try_get("bytes")?,
                sha256: row.try_get("sha256")?,
                options: json(row.try_get("options")?)?.unwrap_or(Value::Null),
                idempotency_key: row.try_get("idempotency_key")?,
            })
        })
        .collect()
}

/// The bytes of photo `index` (from 0) of a scan, if it has one.
pub async fn photo(pool: &SqlitePool, id: &str, index: u32) -> Result<Option<Vec<u8>>> {
    Ok(
        sqlx::query_scalar("SELECT bytes FROM scan_photos WHERE scan_id = ? AND photo = ?")
            .bind(id)
            .bind(i64::from(index))
            .fetch_optional(pool)
            .await?,
    )
}

/// What adding a photo stores: the photo and the answer for all photos with it.
pub struct Added<'a> {
    pub photo: &'a ScanPhoto,
    pub result: &'a Value,
    pub urdf: Option<&'a str>,
    pub xacro: Option<&'a str>,
}

/// Adds photo number `index` (the scan had `index` photos when its answer was computed) with
/// the new answer. A write transaction from the start (`BEGIN IMMEDIATE`), so two uploads
/// at once cannot both read the count and then fail to upgrade; the one that finds the count
/// moved on, or the scan closed, is a conflict and stores nothing.
pub async fn add_photo(writer: &Writer, id: &str, index: i64, added: &Added<'_>) -> Result<()> {
    let mut tx = writer.begin().await?;
    add_photo_in(&mut tx, id, index, added).await?;
    tx.commit().await?;
    Ok(())
}

async fn add_photo_in(
    conn: &mut sqlx::SqliteConnection,
    id: &str,
    index: i64,
    added: &Added<'_>,
) -> Result<()> {
    let (state, count): (String, i64) =
        sqlx::query_as("SELECT state, photo_count FROM scans WHERE id = ?")
            .bind(id)
            .fetch_optional(&mut *conn)
            .await?
            .ok_or_else(|| Error::NotFound(format!("scan `{id}`")))?;
    if state == "closed" {
        return Err(Error::Conflict {
            field: "scan".into(),
            detail: format!("scan {id} is closed; start a new scan for more photos"),
        });
    }
    if count != index {
        return Err(Error::Conflict {
            field: "scan".into(),
            detail: format!(
                "another photo was added to scan {id} while this one was identified; send it again"
            ),
        });
    }
    sqlx::query(
        "INSERT INTO scan_photos (scan_id, photo, bytes, sha256, options, idempotency_key)
         VALUES (?, ?, ?, ?, ?, ?)",
    )
    .bind(id)
    .bind(index)
    .bind(&added.photo.bytes)
    .bind(&added.photo.sha256)
    .bind(added.photo.options.to_string())
    .bind(added.photo.idempotency_key.as_deref())
    .execute(&mut *conn)
    .await?;
    sqlx::query(
        "UPDATE scans SET photo_count = photo_count + 1, result = ?, urdf = ?, xacro = ?,
             updated_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now')
         WHERE id = ?",
    )
    .bind(added.result.to_string())
    .bind(added.urdf)
    .bind(added.xacro)
    .bind(id)
    .execute(&mut *conn)
    .await?;
    Ok(())
}

/// The scan's URDF and Xacro of its last answer.
pub async fn documents(pool: &SqlitePool, id: &str) -> Result<(Option<String>, Option<String>)> {
    sqlx::query_as("SELECT urdf, xacro FROM scans WHERE id = ?")
        .bind(id)
        .fetch_optional(pool)
        .await?
        .ok_or_else(|| Error::NotFound(format!("scan `{id}`")))
}

/// Claims the scan for closing: open → closed, or a conflict when it is closed already (so
/// two closes at once make one identification).
pub async fn claim_close(writer: &Writer, id: &str) -> Result<()> {
    let pool = writer.pool();
    let done = sqlx::query(
        "UPDATE scans SET state = 'closed',
             closed_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now'),
             updated_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now')
         WHERE id = ? AND state = 'open'",
    )
    .bind(id)
    .execute(pool)
    .await?;
    if done.rows_affected() == 0 {
        get(pool, id).await?;
        return Err(Error::Conflict {
            field: "scan".into(),
            detail: format!("scan {id} is closed already"),
        });
    }
    Ok(())
}

/// Links a closed scan to the identification made of it and drops its own copy of the photos
/// (the identification keeps them for its retention).
pub async fn link_identification(writer: &Writer, id: &str, identification_id: &str) -> Result<()> {
    let mut tx = writer.begin().await?;
    sqlx::query("UPDATE scans SET identification_id = ? WHERE id = ?")
        .bind(identification_id)
        .bind(id)
        .execute(&mut *tx)
        .await?;
    sqlx::query("DELETE FROM scan_photos WHERE scan_id = ?")
        .bind(id)
        .execute(&mut *tx)
        .await?;
    tx.commit().await?;
    Ok(())
}

/// Closes every open scan not changed for `idle_s` seconds and deletes its photos; the number
/// closed. Such a scan keeps its last answer but makes no identification.
pub async fn close_idle(writer: &Writer, idle_s: u64) -> Result<u64> {
    let mut tx = writer.begin().await?;
    let closed = sqlx::query(
        "UPDATE scans SET state = 'closed',
             closed_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now'),
             updated_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now')
         WHERE state = 'open'
           AND updated_at <= strftime('%Y-%m-%dT%H:%M:%fZ', 'now', ?)",
    )
    .bind(format!("-{idle_s} seconds"))
    .execute(&mut *tx)
    .await?
    .rows_affected();
    sqlx::query(
        "DELETE FROM scan_photos
         WHERE scan_id IN (SELECT id FROM scans WHERE state = 'closed')",
    )
    .execute(&mut *tx)
    .await?;
    tx.commit().await?;
    Ok(closed)
}
