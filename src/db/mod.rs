//! SQLite storage of the inventory: connection, migrations, seeding and queries.

pub mod audit;
pub mod cameras;
pub mod identifications;
pub mod inventory;
pub mod keys;
pub mod module_types;
pub mod modules;
pub mod scans;
pub mod tags;

use std::path::Path;
use std::str::FromStr;
use std::time::Duration;

use sqlx::migrate::{Migration, MigrationType, Migrator};
use sqlx::sqlite::{SqliteConnectOptions, SqliteJournalMode, SqlitePoolOptions, SqliteSynchronous};
use sqlx::{SqlSafeStr, Sqlite, SqlitePool, Transaction};

use crate::catalog::{DefaultCatalog, DemoInventory, FieldError};

/// What a storage operation can fail with, in terms a caller can act on.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error("{0} not found")]
    NotFound(String),
    /// A uniqueness or reference conflict; `field` names the request field at fault.
    #[error("{detail}")]
    Conflict { field: String, detail: String },
    /// The client's version is stale.
    #[error("version {expected} was expected, the stored version is {current}")]
    VersionMismatch { expected: i64, current: i64 },
    #[error("invalid input")]
    Invalid(Vec<FieldError>),
    #[error(transparent)]
    Sqlx(#[from] sqlx::Error),
}

pub type Result<T> = std::result::Result<T, Error>;

/// Begins a write transaction. `BEGIN IMMEDIATE` takes the write lock at once, waiting up to
/// the busy timeout: a deferred transaction that reads first cannot upgrade to a writer while
/// another writer holds the lock (SQLite answers SQLITE_BUSY at once, whatever the timeout).
pub async fn begin_write(pool: &SqlitePool) -> sqlx::Result<Transaction<'static, Sqlite>> {
    pool.begin_with("BEGIN IMMEDIATE").await
}

/// Files of `migrations/` (version, file name without `.sql`) as migrations, with the
/// description `migrate!` gives them: the name after the version, `_` read as a space.
macro_rules! migrations {
    ($($version:literal $name:literal),* $(,)?) => {
        vec![$(Migration::new(
            $version,
            $name.split_once('_').map_or($name, |(_, d)| d).replace('_', " ").into(),
            MigrationType::Simple,
            include_str!(concat!("../../migrations/", $name, ".sql")).into_sql_str(),
            false,
        )),*]
    };
}

/// The schema's migrations. Listed here rather than found by `sqlx::migrate!`: that macro
/// needs sqlx's `macros` feature, which builds a second SQLite and sqlx for the compiler
/// (minutes of every clean build). Versions and descriptions are what `migrate!` reads from
/// the file names, so a database migrated before keeps its checksums; a test checks the
/// list against the folder.
pub fn migrator() -> Migrator {
    Migrator::with_migrations(migrations![
        1 "0001_inventory",
        2 "0002_pin_holes",
        3 "0003_cameras",
        4 "0004_identifications",
        5 "0005_several_photos",
        6 "0006_scans",
        7 "0007_api_keys",
        8 "0008_inventory_version",
    ])
}

/// Opens (creating if missing) and migrates the database at `path`.
pub async fn connect(path: &Path) -> anyhow::Result<SqlitePool> {
    let options = SqliteConnectOptions::from_str("sqlite://")?
        .filename(path)
        .create_if_missing(true)
        .journal_mode(SqliteJournalMode::Wal)
        .synchronous(SqliteSynchronous::Normal)
        .foreign_keys(true)
        .busy_timeout(Duration::from_secs(5));
    let pool = SqlitePoolOptions::new()
        .max_connections(8)
        .connect_with(options)
        .await?;
    migrator().run(&pool).await?;
    Ok(pool)
}

const SEEDED_KEY: &str = "default_catalog_seeded_at";

/// Seeds the default catalog (and, if asked, the demo inventory) once, on a new database.
/// A database that was seeded before is left alone, whatever the user has done to it since.
pub async fn seed_once(pool: &SqlitePool, with_demo: bool) -> anyhow::Result<bool> {
    let mut tx = begin_write(pool).await?;
    let seeded: Option<String> = sqlx::query_scalar("SELECT value FROM meta WHERE key = ?")
        .bind(SEEDED_KEY)
        .fetch_optional(&mut *tx)
        .await?;
    if seeded.is_some() {
        return Ok(false);
    }
    let catalog = DefaultCatalog::load()?;
    for size in &catalog.interface_sizes {
        sqlx::query(
            "INSERT OR IGNORE INTO interface_sizes (name, diameter_m, pin_holes) VALUES (?, ?, ?)",
        )
        .bind(&size.name)
        .bind(size.diameter)
        .bind(size.pin_holes)
        .execute(&mut *tx)
        .await?;
    }
    for family in &catalog.tag_families {
        sqlx::query("INSERT OR IGNORE INTO tag_families (name, id_count) VALUES (?, ?)")
            .bind(&family.name)
            .bind(family.ids)
            .execute(&mut *tx)
            .await?;
    }
    for spec in &catalog.module_types {
        module_types::insert(&mut tx, spec)
            .await
            .map_err(|e| anyhow::anyhow!("default module type {}: {e:?}", spec.code))?;
    }
    if with_demo {
        let demo = DemoInventory::load()?;
        for module in &demo.modules {
            let new = modules::NewModule {
                serial: module.serial.clone(),
                type_code: module.type_code.clone(),
                bus_id: Some(module.bus_id),
                status: modules::Status::Active,
                notes: "demo inventory".into(),
                family: Some(demo.family.clone()),
                tags: Vec::new(),
            };
            modules::insert(&mut tx, &new)
                .await
                .map_err(|e| anyhow::anyhow!("demo module {}: {e:?}", module.serial))?;
        }
    }
    sqlx::query("INSERT INTO meta (key, value) VALUES (?, strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))")
        .bind(SEEDED_KEY)
        .execute(&mut *tx)
        .await?;
    tx.commit().await?;
    Ok(true)
}

/// The interface size classes known to the catalog.
pub async fn interface_sizes(tx: &mut Transaction<'_, Sqlite>) -> Result<Vec<String>> {
    Ok(
        sqlx::query_scalar("SELECT name FROM interface_sizes ORDER BY name")
            .fetch_all(&mut **tx)
            .await?,
    )
}

/// Names that stand in URL paths and on labels (serials, camera profiles, API keys): 1–64
/// letters, digits, `.`, `_` or `-`, starting with a letter or digit (so never `.` or `..`).
pub(crate) fn is_plain_name(name: &str) -> bool {
    name.len() <= 64
        && name.starts_with(|c: char| c.is_ascii_alphanumeric())
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'))
}

/// What a plain name is, for the errors that refuse one.
pub(crate) const PLAIN_NAME: &str =
    "1–64 letters, digits, `.`, `_` or `-`, starting with a letter or digit";

/// A page of a list query that fetched `limit + 1` rows: the first `limit`, and the key of
/// the last of them when more follow (where the next page starts).
pub(crate) fn split_page<T>(
    mut rows: Vec<T>,
    limit: u32,
    key: impl Fn(&T) -> i64,
) -> (Vec<T>, Option<i64>) {
    if rows.len() > limit as usize {
        rows.truncate(limit as usize);
        let next = rows.last().map(key);
        (rows, next)
    } else {
        (rows, None)
    }
}

/// Whether SQLite gave up waiting for a lock (SQLITE_BUSY or SQLITE_LOCKED, any extended code).
pub fn is_busy(err: &sqlx::Error) -> bool {
    err.as_database_error()
        .and_then(|db| db.code())
        .and_then(|code| code.parse::<i32>().ok())
        .is_some_and(|code| matches!(code & 0xff, 5 | 6))
}

/// Maps a constraint violation to a conflict naming `field`; other errors pass through.
pub(crate) fn conflict_on(
    err: sqlx::Error,
    field: impl FnOnce(&str) -> Option<(String, String)>,
) -> Error {
    if let Some(db) = err.as_database_error()
        && (db.is_unique_violation() || db.is_foreign_key_violation())
        && let Some((field, detail)) = field(db.message())
    {
        return Error::Conflict { field, detail };
    }
    Error::Sqlx(err)
}

/// The catalog as the robot model needs it: every module type and interface size.
pub async fn load_catalog(pool: &SqlitePool) -> Result<crate::model::Catalog> {
    let types = module_types::list(pool).await?.into_iter().map(|r| r.spec);
    let rows = sqlx::query_as::<_, (String, f64, u32)>(
        "SELECT name, diameter_m, pin_holes FROM interface_sizes",
    )
    .fetch_all(pool)
    .await?;
    let sizes = rows.into_iter().map(
        |(name, diameter, pin_holes)| crate::catalog::InterfaceSize {
            name,
            diameter,
            pin_holes,
        },
    );
    Ok(crate::model::Catalog::new(types, sizes))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The migrations listed in [`migrator`] are the folder's, as sqlx itself reads them from
    /// there (what `migrate!` embeds): same versions, descriptions and checksums, so a new file
    /// cannot be forgotten and a database migrated before still validates.
    #[tokio::test]
    async fn the_listed_migrations_are_the_folders() {
        let folder = Path::new(env!("CARGO_MANIFEST_DIR")).join("migrations");
        let read = Migrator::new(folder.as_path()).await.unwrap();
        let listed = migrator();
        let key = |m: &Migration| {
            (
                m.version,
                m.description.to_string(),
                m.migration_type,
                m.checksum.to_vec(),
                m.no_tx,
            )
        };
        let read: Vec<_> = read.iter().map(key).collect();
        let listed: Vec<_> = listed.iter().map(key).collect();
        assert!(!read.is_empty());
        assert_eq!(listed, read);
    }
}
