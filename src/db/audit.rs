//! The audit trail of inventory and key writes.

use serde::Serialize;
use serde_json::Value;
use sqlx::{Row, SqlitePool};

use super::Result;
use super::Writer;

#[derive(Debug, Serialize)]
pub struct Entry {
    pub seq: i64,
    pub at: String,
    /// The key that wrote; `null` while the service ran open.
    pub key: Option<String>,
    pub action: String,
    pub resource: String,
    pub detail: Value,
}

pub async fn record(
    writer: &Writer,
    key: Option<&str>,
    action: &str,
    resource: &str,
    detail: &Value,
) -> Result<()> {
    let pool = writer.pool();
    sqlx::query("INSERT INTO audit (key_name, action, resource, detail) VALUES (?, ?, ?, ?)")
        .bind(key)
        .bind(action)
        .bind(resource)
        .bind(detail.to_string())
        .execute(pool)
        .await?;
    Ok(())
}

#[derive(Debug, Default)]
pub struct Filter {
    pub key: Option<String>,
    /// Resources starting with this path, e.g. `/v1/modules/T-001`.
    pub resource: Option<String>,
    pub action: Option<String>,
    pub since: Option<String>,
    pub until: Option<String>,
}

/// One page, newest first, before sequence number `before`; and where the next page starts.
pub async fn list(
    pool: &SqlitePool,
    filter: &Filter,
    before: Option<i64>,
    limit: u32,
) -> Result<(Vec<Entry>, Option<i64>)> {
    let rows = sqlx::query(
        "SELECT seq, at, key_name, action, resource, detail FROM audit
         WHERE (?1 IS NULL OR key_name = ?1)
           AND (?2 IS NULL OR resource = ?2 OR substr(resource, 1, length(?2) + 1) = ?2 || '/')
           AND (?3 IS NULL OR action = ?3)
           AND (?4 IS NULL OR at >= ?4) AND (?5 IS NULL OR at < ?5)
           AND (?6 IS NULL OR seq < ?6)
         ORDER BY seq DESC LIMIT ?7",
    )
    .bind(filter.key.as_deref())
    .bind(filter.resource.as_deref())
    .bind(filter.action.as_deref())
    .bind(filter.since.as_deref())
    .bind(filter.until.as_deref())
    .bind(before)
    .bind(i64::from(limit) + 1)
    .fetch_all(pool)
    .await?;
    let mut entries = Vec::with_capacity(rows.len());
    for row in &rows {
        let detail: String = row.try_get("detail")?;
        entries.push(Entry {
            seq: row.try_get("seq")?,
            at: row.try_get("at")?,
            key: row.try_get("key_name")?,
            action: row.try_get("action")?,
            resource: row.try_get("resource")?,
            detail: serde_json::from_str(&detail).unwrap_or(Value::Null),
        });
    }
    Ok(super::split_page(entries, limit, |e| e.seq))
}
