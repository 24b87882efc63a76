//! Identification records: every photo the service was asked to identify, its options, its
//! state (queued → running → done or failed), the answer or the problem, and the photo itself
//! until its retention runs out.

use serde::Serialize;
use serde_json::Value;
use sqlx::{Row, SqlitePool, sqlite::SqliteRow};

use super::Writer;
use super::{Error, Result, conflict_on};

/// Where an identification stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum State {
    /// Accepted, waiting for a worker.
    Queued,
    /// On a worker.
    Running,
    /// Finished with an answer (whatever its chain status).
    Done,
    /// Finished with a problem (an unreadable image, a deadline, a shutdown).
    Failed,
}

impl State {
    pub fn as_str(self) -> &'static str {
        match self {
            State::Queued => "queued",
            State::Running => "running",
            State::Done => "done",
            State::Failed => "failed",
        }
    }

    fn parse(text: &str) -> Result<State> {
        Ok(match text {
            "queued" => State::Queued,
            "running" => State::Running,
            "done" => State::Done,
            "failed" => State::Failed,
            other => {
                return Err(Error::Sqlx(sqlx::Error::Decode(
                    format!("unknown identification state `{other}`").into(),
                )));
            }
        })
    }

    pub fn finished(self) -> bool {
        matches!(self, State::Done | State::Failed)
    }
}

/// What is known of an identification when it is accepted.
pub struct NewIdentification<'a> {
    pub id: &'a str,
    /// The photos in the order given.
    pub photos: &'a [&'a [u8]],
    /// Of the one photo, or of all of them (see the HTTP layer's `photos_sha256`).
    pub photo_sha256: &'a str,
    pub photo_format: &'a str,
    pub options: &'a Value,
    pub is_async: bool,
    pub service_version: &'a str,
    pub idempotency_key: Option<&'a str>,
    pub request_hash: &'a str,
    /// How long the photo is kept, seconds; 0 keeps none.
    pub photo_retention_s: u64,
    /// The API key that asked for it (`None` while the service runs open).
    pub owner: Option<&'a str>,
}

/// The statement that deletes the expired photos, as a literal for `concat!` (see [`insert`]).
macro_rules! delete_expired_photos {
    () => {
        "DELETE FROM identification_photos
         WHERE expires_at <= strftime('%Y-%m-%dT%H:%M:%fZ', 'now')"
    };
}

/// Stores a new identification in the `queued` state (with its photos, if kept), and deletes
/// the photos whose retention has run out in the same transaction (one write a request, not
/// two). A second identification with the same idempotency key is a conflict on
/// `Idempotency-Key`.
///
/// The delete and the insert go to SQLite's thread as one batch of two statements (sqlx binds
/// the arguments in order across them): each statement sent alone is a round trip to that
/// thread and back, and the service makes few enough writes a photo that one more shows.
pub async fn insert(writer: &Writer, new: &NewIdentification<'_>) -> Result<()> {
    let mut tx = writer.begin().await?;
    sqlx::query(concat!(
        delete_expired_photos!(),
        ";
         INSERT INTO identifications (id, state, photo_sha256, photo_bytes, photo_count,
             photo_format, options, async, service_version, idempotency_key, request_hash,
             key_name)
         VALUES (?, 'queued', ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"
    ))
    .bind(new.id)
    .bind(new.photo_sha256)
    .bind(new.photos.iter().map(|p| p.len() as i64).sum::<i64>())
    .bind(new.photos.len() as i64)
    .bind(new.photo_format)
    .bind(new.options.to_string())
    .bind(new.is_async)
    .bind(new.service_version)
    .bind(new.idempotency_key)
    .bind(new.request_hash)
    .bind(new.owner)
    .execute(&mut *tx)
    .await
    .map_err(|e| {
        conflict_on(e, |m| {
            m.contains("idempotency_key").then(|| {
                (
                    "Idempotency-Key".to_string(),
                    "an identification with this Idempotency-Key exists".to_string(),
                )
            })
        })
    })?;
    for (k, photo) in new.photos.iter().enumerate() {
        if new.photo_retention_s == 0 {
            break;
        }
        sqlx::query(
            "INSERT INTO identification_photos (identification_id, photo, bytes, expires_at)
             VALUES (?, ?, ?, strftime('%Y-%m-%dT%H:%M:%fZ', 'now', ?))",
        )
        .bind(new.id)
        .bind(k as i64)
        .bind(*photo)
        .bind(format!("+{} seconds", new.photo_retention_s))
        .execute(&mut *tx)
        .await?;
    }
    tx.commit().await?;
    Ok(())
}

/// Forgets an identification that never reached a worker (the pool refused it).
pub async fn delete(writer: &Writer, id: &str) -> Result<()> {
    let pool = writer.pool();
    sqlx::query("DELETE FROM identifications WHERE id = ?")
        .bind(id)
        .execute(pool)
        .await?;
    Ok(())
}

/// Frees an idempotency key whose identification failed for a passing reason (a 503: the
/// deadline, a restart, the database busy) with this same request, so that the retry runs
/// again rather than getting that failure forever. The failed record stays, without the key.
/// True if the key was freed.
pub async fn release_transient_key(writer: &Writer, key: &str, request_hash: &str) -> Result<bool> {
    let pool = writer.pool();
    let done = sqlx::query(
        "UPDATE identifications SET idempotency_key = NULL
         WHERE idempotency_key = ? AND request_hash = ? AND state = 'failed'
           AND json_extract(problem, '$.status') = 503",
    )
    .bind(key)
    .bind(request_hash)
    .execute(pool)
    .await?;
    Ok(done.rows_affected() > 0)
}

/// The key that made identification `id` (`None`: made while the service ran open).
pub async fn owner(pool: &SqlitePool, id: &str) -> Result<Option<String>> {
    sqlx::query_scalar("SELECT key_name FROM identifications WHERE id = ?")
        .bind(id)
        .fetch_optional(pool)
        .await?
        .ok_or_else(|| Error::NotFound(format!("identification `{id}`")))
}

/// The identification stored under an idempotency key: its ID and request hash.
pub async fn by_idempotency_key(pool: &SqlitePool, key: &str) -> Result<Option<(String, String)>> {
    Ok(
        sqlx::query_as("SELECT id, request_hash FROM identifications WHERE idempotency_key = ?")
            .bind(key)
            .fetch_optional(pool)
            .await?,
    )
}

pub async fn mark_running(writer: &Writer, id: &str) -> Result<()> {
    let pool = writer.pool();
    sqlx::query(
        "UPDATE identifications SET state = 'running',
             started_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now')
         WHERE id = ? AND state = 'queued'",
    )
    .bind(id)
    .execute(pool)
    .await?;
    Ok(())
}

/// How an identification ended.
pub struct Outcome {
    pub state: State,
    pub status: Option<&'static str>,
    pub chain: Option<String>,
    pub serials: Vec<String>,
    pub result: Option<Value>,
    pub problem: Option<Value>,
    pub timings: Value,
    pub urdf: Option<String>,
    pub xacro: Option<String>,
}

/// Stores how an identification ended. A failed one keeps its record (and problem) but not
/// its photos: a photo that could not be identified is nothing to draw an overlay on, and a
/// stream of bad uploads must not fill the database.
pub async fn finish(writer: &Writer, id: &str, outcome: &Outcome) -> Result<()> {
    let pool = writer.pool();
    let update = sqlx::query(
        "UPDATE identifications SET state = ?, status = ?, chain = ?, serials = ?, result = ?,
             problem = ?, timings = ?, urdf = ?, xacro = ?,
             finished_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now')
         WHERE id = ?",
    )
    .bind(outcome.state.as_str())
    .bind(outcome.status)
    .bind(outcome.chain.as_deref())
    .bind(serde_json::to_string(&outcome.serials).unwrap_or_else(|_| "[]".into()))
    .bind(outcome.result.as_ref().map(Value::to_string))
    .bind(outcome.problem.as_ref().map(Value::to_string))
    .bind(outcome.timings.to_string())
    .bind(outcome.urdf.as_deref())
    .bind(outcome.xacro.as_deref())
    .bind(id);
    if outcome.state != State::Failed {
        // One statement is a transaction of its own; BEGIN and COMMIT would be two more round
        // trips to the connection's thread for every photo.
        update.execute(pool).await?;
        return Ok(());
    }
    let mut tx = writer.begin().await?;
    update.execute(&mut *tx).await?;
    sqlx::query("DELETE FROM identification_photos WHERE identification_id = ?")
        .bind(id)
        .execute(&mut *tx)
        .await?;
    tx.commit().await?;
    Ok(())
}

/// At start: identifications a previous run accepted but never finished (it was killed) are
/// marked failed with `problem`, so no client polls forever.
pub async fn fail_unfinished(writer: &Writer, problem: &Value) -> Result<u64> {
    let pool = writer.pool();
    let done = sqlx::query(
        "UPDATE identifications SET state = 'failed', problem = ?,
             finished_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now')
         WHERE state IN ('queued', 'running')",
    )
    .bind(problem.to_string())
    .execute(pool)
    .await?;
    Ok(done.rows_affected())
}

/// Deletes the photos whose retention has run out (at start; then with every new
/// identification, see [`insert`]). Reads never see an expired photo, deleted or not.
pub async fn purge_expired_photos(writer: &Writer) -> Result<u64> {
    let done = sqlx::query(delete_expired_photos!())
        .execute(writer.pool())
        .await?;
    Ok(done.rows_affected())
}

/// One identification as listed: what it is about, without the answer.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    pub id: String,
    pub state: State,
    pub status: Option<String>,
    pub chain: Option<String>,
    pub serials: Vec<String>,
    pub photo_sha256: String,
    #[serde(rename = "async")]
    pub is_async: bool,
    pub created_at: String,
    pub finished_at: Option<String>,
    #[serde(skip)]
    seq: i64,
}

/// One identification in full.
#[derive(Debug, Clone)]
pub struct Record {
    pub summary: Summary,
    /// All photos together.
    pub photo_bytes: i64,
    pub photo_count: i64,
    /// Of the first photo.
    pub photo_format: String,
    /// When the stored photo is deleted; `None` once it is (or when none was kept).
    pub photo_expires_at: Option<String>,
    pub options: Value,
    pub result: Option<Value>,
    pub problem: Option<Value>,
    pub timings: Value,
    pub service_version: String,
    pub idempotency_key: Option<String>,
    pub started_at: Option<String>,
}

const SUMMARY_COLUMNS: &str =
    "i.seq, i.id, i.state, i.status, i.chain, i.serials, i.photo_sha256, i.async, i.created_at,
     i.finished_at";

fn json_column(row: &SqliteRow, name: &str) -> Result<Option<Value>> {
    let text: Option<String> = row.try_get(name)?;
    text.map(|t| serde_json::from_str(&t).map_err(|e| Error::Sqlx(sqlx::Error::Decode(e.into()))))
        .transpose()
}

fn summary_from_row(row: &SqliteRow) -> Result<Summary> {
    let serials = json_column(row, "serials")?
        .and_then(|v| serde_json::from_value(v).ok())
        .unwrap_or_default();
    Ok(Summary {
        seq: row.try_get("seq")?,
        id: row.try_get("id")?,
        state: State::parse(&row.try_get::<String, _>("state")?)?,
        status: row.try_get("status")?,
        chain: row.try_get("chain")?,
        serials,
        photo_sha256: row.try_get("photo_sha256")?,
        is_async: row.try_get("async")?,
        created_at: row.try_get("created_at")?,
        finished_at: row.try_get("finished_at")?,
    })
}

pub async fn get(pool: &SqlitePool, id: &str) -> Result<Record> {
    let row = sqlx::query(sqlx::AssertSqlSafe(format!(
        "SELECT {SUMMARY_COLUMNS}, i.photo_bytes, i.photo_count, i.photo_format, p.expires_at,
             i.options, i.result, i.problem, i.timings, i.service_version, i.idempotency_key,
             i.started_at
         FROM identifications i
         LEFT JOIN identification_photos p
             ON p.identification_id = i.id AND p.photo = 0
             AND p.expires_at > strftime('%Y-%m-%dT%H:%M:%fZ', 'now')
         WHERE i.id = ?"
    )))
    .bind(id)
    .fetch_optional(pool)
    .await?
    .ok_or_else(|| Error::NotFound(format!("identification `{id}`")))?;
    Ok(Record {
        summary: summary_from_row(&row)?,
        photo_bytes: row.try_get("photo_bytes")?,
        photo_count: row.try_get("photo_count")?,
        photo_format: row.try_get("photo_format")?,
        photo_expires_at: row.try_get("expires_at")?,
        options: json_column(&row, "options")?.unwrap_or(Value::Null),
        result: json_column(&row, "result")?,
        problem: json_column(&row, "problem")?,
        timings: json_column(&row, "timings")?.unwrap_or(Value::Null),
        service_version: row.try_get("service_version")?,
        idempotency_key: row.try_get("idempotency_key")?,
        started_at: row.try_get("started_at")?,
    })
}

/// Which document of a finished identification.
#[derive(Debug, Clone, Copy)]
pub enum Document {
    Urdf,
    Xacro,
}

/// The state of an identification and its URDF or Xacro, if it has one.
pub async fn document(
    pool: &SqlitePool,
    id: &str,
    which: Document,
) -> Result<(State, Option<String>)> {
    let sql = match which {
        Document::Urdf => "SELECT state, urdf FROM identifications WHERE id = ?",
        Document::Xacro => "SELECT state, xacro FROM identifications WHERE id = ?",
    };
    let (state, text): (String, Option<String>) = sqlx::query_as(sql)
        .bind(id)
        .fetch_optional(pool)
        .await?
        .ok_or_else(|| Error::NotFound(format!("identification `{id}`")))?;
    Ok((State::parse(&state)?, text))
}

/// Photo `index` (from 0) of an identification, while its retention lasts.
pub async fn photo(pool: &SqlitePool, id: &str, index: u32) -> Result<Option<Vec<u8>>> {
    Ok(sqlx::query_scalar(
        "SELECT bytes FROM identification_photos
         WHERE identification_id = ? AND photo = ?
             AND expires_at > strftime('%Y-%m-%dT%H:%M:%fZ', 'now')",
    )
    .bind(id)
    .bind(index)
    .fetch_optional(pool)
    .await?)
}

/// A time in any form SQLite's date functions read (ISO 8601 with an optional offset or `Z`),
/// in the stored form; `None` when it is not a time.
pub async fn normalize_time(pool: &SqlitePool, text: &str) -> Result<Option<String>> {
    Ok(
        sqlx::query_scalar("SELECT strftime('%Y-%m-%dT%H:%M:%fZ', ?)")
            .bind(text)
            .fetch_one(pool)
            .await?,
    )
}

#[derive(Debug, Clone, Default)]
pub struct ListFilter {
    /// Created at or after (stored form).
    pub since: Option<String>,
    /// Created before (stored form).
    pub until: Option<String>,
    pub state: Option<State>,
    pub status: Option<String>,
    /// Has this serial among its placed modules.
    pub serial: Option<String>,
    /// Made by this key only.
    pub owner: Option<String>,
}

/// One page of identifications, newest first, before the one with sequence number `before`.
/// Returns the page and, when more follow, the sequence number to continue before.
pub async fn list(
    pool: &SqlitePool,
    filter: &ListFilter,
    before: Option<i64>,
    limit: u32,
) -> Result<(Vec<Summary>, Option<i64>)> {
    let rows = sqlx::query(sqlx::AssertSqlSafe(format!(
        "SELECT {SUMMARY_COLUMNS} FROM identifications i
         WHERE (?1 IS NULL OR i.created_at >= ?1) AND (?2 IS NULL OR i.created_at < ?2)
           AND (?3 IS NULL OR i.state = ?3) AND (?4 IS NULL OR i.status = ?4)
           AND (?5 IS NULL OR EXISTS (SELECT 1 FROM json_each(i.serials) WHERE value = ?5))
           AND (?6 IS NULL OR i.seq < ?6)
           AND (?8 IS NULL OR i.key_name = ?8)
         ORDER BY i.seq DESC LIMIT ?7"
    )))
    .bind(filter.since.as_deref())
    .bind(filter.until.as_deref())
    .bind(filter.state.map(State::as_str))
    .bind(filter.status.as_deref())
    .bind(filter.serial.as_deref())
    .bind(before)
    .bind(i64::from(limit) + 1)
    .bind(filter.owner.as_deref())
    .fetch_all(pool)
    .await?;
    let items = rows
        .iter()
        .map(summary_from_row)
        .collect::<Result<Vec<_>>>()?;
    Ok(super::split_page(items, limit, |s| s.seq))
}

#[cfg(test)]
mod tests {
    use super::*;

    const OPTIONS: &Value = &Value::Null;
    const PHOTOS: &[&[u8]] = &[b"photo bytes"];

    /// An identification of one photo kept for an hour.
    fn new(id: &str) -> NewIdentification<'_> {
        NewIdentification {
            id,
            photos: PHOTOS,
            photo_sha256: "sha",
            photo_format: "image/jpeg",
            options: OPTIONS,
            is_async: false,
            service_version: "test",
            idempotency_key: None,
            request_hash: "hash",
            photo_retention_s: 3600,
            owner: None,
        }
    }

    /// A new database in a directory of its own (kept while the database is used).
    async fn database() -> (tempfile::TempDir, crate::db::Database) {
        let dir = tempfile::tempdir().unwrap();
        let database = crate::db::connect(&dir.path().join("photos.db"))
            .await
            .unwrap();
        (dir, database)
    }

    #[tokio::test]
    async fn a_new_identification_deletes_the_photos_past_their_retention() {
        let (_dir, database) = database().await;
        insert(&database.writer, &new("first")).await.unwrap();
        insert(&database.writer, &new("second")).await.unwrap();
        sqlx::query(
            "UPDATE identification_photos SET expires_at = '2000-01-01T00:00:00.000Z'
             WHERE identification_id = 'first'",
        )
        .execute(database.writer.pool())
        .await
        .unwrap();
        let kept = || async {
            sqlx::query_scalar::<_, String>(
                "SELECT identification_id FROM identification_photos ORDER BY 1",
            )
            .fetch_all(&database.pool)
            .await
            .unwrap()
        };
        assert_eq!(kept().await, ["first", "second"]);
        insert(&database.writer, &new("third")).await.unwrap();
        assert_eq!(kept().await, ["second", "third"]);
    }

    /// The delete and the insert are sent as one batch: when the insert fails, the delete that
    /// ran before it in the batch is undone with it.
    #[tokio::test]
    async fn a_refused_identification_deletes_nothing() {
        let (_dir, database) = database().await;
        let keyed = |id| NewIdentification {
            idempotency_key: Some("key"),
            ..new(id)
        };
        insert(&database.writer, &keyed("first")).await.unwrap();
        sqlx::query("UPDATE identification_photos SET expires_at = '2000-01-01T00:00:00.000Z'")
            .execute(database.writer.pool())
            .await
            .unwrap();
        let refused = insert(&database.writer, &keyed("second")).await;
        match refused {
            Err(crate::db::Error::Conflict { field, .. }) => assert_eq!(field, "Idempotency-Key"),
            other => panic!("expected a conflict on the key, got {other:?}"),
        }
        let photos: i64 = sqlx::query_scalar("SELECT count(*) FROM identification_photos")
            .fetch_one(&database.pool)
            .await
            .unwrap();
        let records: Vec<String> = sqlx::query_scalar("SELECT id FROM identifications")
            .fetch_all(&database.pool)
            .await
            .unwrap();
        assert_eq!((photos, records), (1, vec!["first".to_string()]));
        // The writer is free again: the next identification is stored, and deletes the photo.
        insert(
            &database.writer,
            &NewIdentification {
                idempotency_key: None,
                ..new("third")
            },
        )
        .await
        .unwrap();
        let photos: Vec<String> =
            sqlx::query_scalar("SELECT identification_id FROM identification_photos")
                .fetch_all(&database.pool)
                .await
                .unwrap();
        assert_eq!(photos, ["third"]);
    }
}
