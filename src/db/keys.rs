//! API keys: made at random, shown once, stored as their SHA-256 (a key is 256 random bits, so
//! a fast hash is enough: there is nothing to guess that a slow one would protect).

use base64::Engine;
use rand::RngCore;
use serde::Serialize;
use sha2::{Digest, Sha256};
use sqlx::{Row, SqlitePool};

use super::Writer;
use super::{Error, Result, conflict_on};
use crate::catalog::FieldError;

/// What a key may do. `admin` may do everything; `operator` and `inventory` everything a
/// `reader` may, and their own writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Role {
    Reader,
    Operator,
    Inventory,
    Admin,
}

impl Role {
    pub fn as_str(self) -> &'static str {
        match self {
            Role::Reader => "reader",
            Role::Operator => "operator",
            Role::Inventory => "inventory",
            Role::Admin => "admin",
        }
    }

    pub fn parse(text: &str) -> Option<Role> {
        Some(match text {
            "reader" => Role::Reader,
            "operator" => Role::Operator,
            "inventory" => Role::Inventory,
            "admin" => Role::Admin,
            _ => return None,
        })
    }

    /// Whether this role may do what `needed` may.
    pub fn allows(self, needed: Role) -> bool {
        self == Role::Admin || self == needed || needed == Role::Reader
    }
}

#[derive(Debug, Clone, Serialize)]
pub struct KeyRecord {
    pub name: String,
    pub role: Role,
    pub created_at: String,
    pub revoked_at: Option<String>,
}

/// The key's secret: `csk_` and 32 random bytes, base64url.
fn new_secret() -> String {
    let mut bytes = [0u8; 32];
    rand::rng().fill_bytes(&mut bytes);
    format!(
        "csk_{}",
        base64::engine::general_purpose::URL_SAFE_NO_PAD.encode(bytes)
    )
}

fn digest(secret: &str) -> String {
    Sha256::digest(secret.as_bytes())
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

fn from_row(row: &sqlx::sqlite::SqliteRow) -> Result<KeyRecord> {
    let role: String = row.try_get("role")?;
    Ok(KeyRecord {
        name: row.try_get("name")?,
        role: Role::parse(&role).ok_or_else(|| {
            Error::Sqlx(sqlx::Error::Decode(format!("a key role `{role}`").into()))
        })?,
        created_at: row.try_get("created_at")?,
        revoked_at: row.try_get("revoked_at")?,
    })
}

/// Makes a key; the secret is returned here and never again.
pub async fn create(writer: &Writer, name: &str, role: Role) -> Result<(KeyRecord, String)> {
    let pool = writer.pool();
    if !super::is_plain_name(name) {
        return Err(Error::Invalid(vec![FieldError::new(
            "/name",
            format!("a key name is {}", super::PLAIN_NAME),
        )]));
    }
    let secret = new_secret();
    sqlx::query("INSERT INTO api_keys (name, role, sha256) VALUES (?, ?, ?)")
        .bind(name)
        .bind(role.as_str())
        .bind(digest(&secret))
        .execute(pool)
        .await
        .map_err(|e| {
            conflict_on(e, |m| {
                m.contains("api_keys.name")
                    .then(|| ("name".to_string(), format!("a key named `{name}` exists")))
            })
        })?;
    Ok((get(pool, name).await?, secret))
}

pub async fn get(pool: &SqlitePool, name: &str) -> Result<KeyRecord> {
    let row = sqlx::query("SELECT name, role, created_at, revoked_at FROM api_keys WHERE name = ?")
        .bind(name)
        .fetch_optional(pool)
        .await?
        .ok_or_else(|| Error::NotFound(format!("key `{name}`")))?;
    from_row(&row)
}

pub async fn list(pool: &SqlitePool) -> Result<Vec<KeyRecord>> {
    let rows = sqlx::query("SELECT name, role, created_at, revoked_at FROM api_keys ORDER BY name")
        .fetch_all(pool)
        .await?;
    rows.iter().map(from_row).collect()
}

/// Revokes a key (it stays listed, with `revoked_at`). Revoking a revoked key changes nothing.
pub async fn revoke(writer: &Writer, name: &str) -> Result<KeyRecord> {
    let pool = writer.pool();
    sqlx::query(
        "UPDATE api_keys SET revoked_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now')
         WHERE name = ? AND revoked_at IS NULL",
    )
    .bind(name)
    .execute(pool)
    .await?;
    get(pool, name).await
}

/// The live key with this secret, if any.
pub async fn authenticate(pool: &SqlitePool, secret: &str) -> Result<Option<KeyRecord>> {
    let row = sqlx::query(
        "SELECT name, role, created_at, revoked_at FROM api_keys
         WHERE sha256 = ? AND revoked_at IS NULL",
    )
    .bind(digest(secret))
    .fetch_optional(pool)
    .await?;
    row.as_ref().map(from_row).transpose()
}

/// Whether any key was ever made (revoked ones count: once keys are in use, the service never
/// falls back to running open).
pub async fn any(pool: &SqlitePool) -> Result<bool> {
    Ok(sqlx::query_scalar("SELECT EXISTS (SELECT 1 FROM api_keys)")
        .fetch_one(pool)
        .await?)
}
