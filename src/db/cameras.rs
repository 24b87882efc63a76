//! Queries on stored camera profiles.

use serde::{Deserialize, Serialize};
use sqlx::{Row, SqlitePool};

use super::Writer;
use super::{Error, Result, conflict_on};
use crate::camera::Camera;
use crate::catalog::FieldError;

/// A camera profile as clients write it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CameraProfile {
    pub name: String,
    #[serde(flatten)]
    pub camera: Camera,
}

#[derive(Debug, Clone, Serialize)]
pub struct CameraRecord {
    #[serde(flatten)]
    pub profile: CameraProfile,
    pub version: i64,
    pub created_at: String,
    pub updated_at: String,
}

fn validate(p: &CameraProfile) -> Result<()> {
    let mut errors = Vec::new();
    let c = &p.camera;
    if !super::is_plain_name(&p.name) {
        errors.push(FieldError::new(
            "/name",
            format!("a camera name is {}", super::PLAIN_NAME),
        ));
    }
    for (field, why) in c.implausible() {
        errors.push(FieldError::new(format!("/{field}"), why));
    }
    if errors.is_empty() {
        Ok(())
    } else {
        Err(Error::Invalid(errors))
    }
}

fn from_row(row: &sqlx::sqlite::SqliteRow) -> Result<CameraRecord> {
    let distortion: String = row.try_get("distortion")?;
    let distortion: [f64; 5] = serde_json::from_str(&distortion)
        .map_err(|e| Error::Sqlx(sqlx::Error::Decode(e.into())))?;
    Ok(CameraRecord {
        profile: CameraProfile {
            name: row.try_get("name")?,
            camera: Camera {
                width: row.try_get("width")?,
                height: row.try_get("height")?,
                fx: row.try_get("fx")?,
                fy: row.try_get("fy")?,
                cx: row.try_get("cx")?,
                cy: row.try_get("cy")?,
                distortion,
            },
        },
        version: row.try_get("version")?,
        created_at: row.try_get("created_at")?,
        updated_at: row.try_get("updated_at")?,
    })
}

const COLUMNS: &str =
    "name, width, height, fx, fy, cx, cy, distortion, version, created_at, updated_at";

pub async fn list(pool: &SqlitePool) -> Result<Vec<CameraRecord>> {
    let rows = sqlx::query(sqlx::AssertSqlSafe(format!(
        "SELECT {COLUMNS} FROM cameras ORDER BY name"
    )))
    .fetch_all(pool)
    .await?;
    rows.iter().map(from_row).collect()
}

pub async fn get(pool: &SqlitePool, name: &str) -> Result<CameraRecord> {
    let row = sqlx::query(sqlx::AssertSqlSafe(format!(
        "SELECT {COLUMNS} FROM cameras WHERE name = ?"
    )))
    .bind(name)
    .fetch_optional(pool)
    .await?
    .ok_or_else(|| Error::NotFound(format!("camera `{name}`")))?;
    from_row(&row)
}

/// A stored profile as the pipeline takes it.
pub async fn named(pool: &SqlitePool, name: &str) -> Result<crate::pipeline::camera::NamedCamera> {
    Ok(crate::pipeline::camera::NamedCamera {
        name: name.to_string(),
        camera: get(pool, name).await?.profile.camera,
    })
}

type Query<'q> = sqlx::query::Query<'q, sqlx::Sqlite, sqlx::sqlite::SqliteArguments>;

/// Binds width, height, fx, fy, cx, cy and distortion, in that order.
fn bind_intrinsics<'q>(query: Query<'q>, c: &Camera) -> Query<'q> {
    query
        .bind(c.width)
        .bind(c.height)
        .bind(c.fx)
        .bind(c.fy)
        .bind(c.cx)
        .bind(c.cy)
        .bind(serde_json::to_string(&c.distortion).expect("numbers serialise"))
}

pub async fn create(writer: &Writer, p: &CameraProfile) -> Result<CameraRecord> {
    let pool = writer.pool();
    validate(p)?;
    let c = &p.camera;
    let insert = sqlx::query(
        "INSERT INTO cameras (width, height, fx, fy, cx, cy, distortion, name) VALUES (?, ?, ?, ?, ?, ?, ?, ?)",
    );
    bind_intrinsics(insert, c)
        .bind(&p.name)
        .execute(pool)
        .await
        .map_err(|e| {
            conflict_on(e, |_| {
                Some(("name".into(), format!("camera `{}` already exists", p.name)))
            })
        })?;
    get(pool, &p.name).await
}

pub async fn replace(
    writer: &Writer,
    name: &str,
    p: &CameraProfile,
    expected: i64,
) -> Result<CameraRecord> {
    let pool = writer.pool();
    if p.name != name {
        return Err(Error::Invalid(vec![FieldError::new(
            "/name",
            format!(
                "the body's name `{}` differs from `{name}` in the URL",
                p.name
            ),
        )]));
    }
    validate(p)?;
    let c = &p.camera;
    let update = sqlx::query(
        "UPDATE cameras SET width = ?, height = ?, fx = ?, fy = ?, cx = ?, cy = ?, distortion = ?,
         version = version + 1, updated_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') WHERE name = ? AND version = ?",
    );
    let done = bind_intrinsics(update, c)
        .bind(name)
        .bind(expected)
        .execute(pool)
        .await?;
    if done.rows_affected() == 0 {
        let current = get(pool, name).await?.version;
        return Err(Error::VersionMismatch { expected, current });
    }
    get(pool, name).await
}

pub async fn delete(writer: &Writer, name: &str, expected: Option<i64>) -> Result<()> {
    let pool = writer.pool();
    let done = sqlx::query("DELETE FROM cameras WHERE name = ?1 AND (?2 IS NULL OR version = ?2)")
        .bind(name)
        .bind(expected)
        .execute(pool)
        .await?;
    if done.rows_affected() == 0 {
        let current = get(pool, name).await?.version;
        return Err(Error::VersionMismatch {
            expected: expected.unwrap_or(current),
            current,
        });
    }
    Ok(())
}
