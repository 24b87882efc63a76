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
use std::sync::Arc;
use std::time::Duration;

use sqlx::migrate::{Migration, MigrationType, Migrator};
use sqlx::sqlite::{
    SqliteConnectOptions, SqliteConnection, SqliteJournalMode, SqlitePoolOptions, SqliteSynchronous,
};
use sqlx::{ConnectOptions, Connection, SqlSafeStr, Sqlite, SqlitePool, Transaction};
use tokio::sync::Notify;
use tokio_util::sync::CancellationToken;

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

/// The one connection every write of the service goes through (reads have a pool of their
/// own, [`Database::pool`]).
///
/// SQLite lets one connection write at a time. Writers on several connections that meet on the
/// lock wait in SQLite's busy handler, which sleeps 1, 2, 5, 10, 15 … ms between tries however
/// soon the lock is free: with two workers under the load bench (then four writes a photo) that was
/// about 850 sleeps in 5 s, some 4 ms a photo. On one connection writes wait for each other in
/// the pool's queue instead, in turn, each starting as the last ends. (A write from another
/// process on the file, the `keys` command's, still waits in the busy handler.)
///
/// The write-ahead log is copied into the database file (checkpointed) by a connection of its
/// own (see [`checkpointer`]), not by the writer at a commit, where it held up every write
/// queued behind it: the photos make the log grow by 200 kB or more a request. At 80
/// identifications a second (`cargo bench --bench writes -- --tasks 4 --rate 80`) the
/// slowest 1 % of writes took 29–32 ms with the writer checkpointing, 2.0–2.9 ms with the
/// checkpointer (see [`RESTART_PAGES`]), and 18 ms on eight connections that each wrote when
/// they could.
#[derive(Clone, Debug)]
pub struct Writer {
    pool: SqlitePool,
    /// Told of every write, for the checkpointer.
    wrote: Arc<Notify>,
    /// Ends the checkpointer.
    stop: CancellationToken,
}

impl Writer {
    /// Begins a write transaction. `BEGIN IMMEDIATE` takes the write lock at once, waiting up
    /// to the busy timeout for another process's writer: a deferred transaction that reads
    /// first cannot upgrade to a writer while another writer holds the lock (SQLite answers
    /// SQLITE_BUSY at once, whatever the timeout).
    pub async fn begin(&self) -> sqlx::Result<Transaction<'static, Sqlite>> {
        self.wrote.notify_one();
        self.pool.begin_with("BEGIN IMMEDIATE").await
    }

    /// The writing connection, for a write of one statement (its own transaction).
    pub fn pool(&self) -> &SqlitePool {
        self.wrote.notify_one();
        &self.pool
    }

    /// The writer over any pool, with no checkpointer (tests and benchmarks that open a
    /// database file themselves; [`connect`] starts one for its writer).
    pub fn over(pool: SqlitePool) -> Self {
        Writer {
            pool,
            wrote: Arc::default(),
            stop: CancellationToken::new(),
        }
    }

    /// Ends the checkpointer and closes the connection (SQLite checkpoints at the close of
    /// the file's last connection).
    pub async fn close(&self) {
        self.stop.cancel();
        self.pool.close().await;
    }
}

/// The service's database: connections that read, and the one that writes.
#[derive(Clone, Debug)]
pub struct Database {
    /// Reads only: SQLite's `query_only` is on, so a write through one of them is an error.
    /// In WAL mode a reader never waits for the writer.
    pub pool: SqlitePool,
    pub writer: Writer,
}

impl Database {
    pub async fn close(&self) {
        self.pool.close().await;
        self.writer.close().await;
    }
}

/// How long the checkpointer waits after a write before it checkpoints, so that a burst of
/// writes is copied in one checkpoint.
const CHECKPOINT_DELAY: Duration = Duration::from_millis(100);

/// Pages of log past which the writer checkpoints at a commit after all (SQLite's own
/// auto-checkpoint, at 1000 pages by default): a bound on the log should the checkpointer fall
/// behind (some 40 MB).
const WRITER_CHECKPOINT_PAGES: u32 = 10_000;

/// Pages of log (SQLite's own auto-checkpoint threshold, some 4 MB) past which the checkpointer
/// holds the writer for the end of a checkpoint, so that the log starts again from its
/// beginning.
///
/// Why: SQLite starts the log again only at a write that finds all of it copied into the file.
/// Writes come every few milliseconds at the service's rate, and a passive checkpoint takes
/// longer (it syncs the file), so a write always landed during it and the log grew to
/// [`WRITER_CHECKPOINT_PAGES`], where the writer's own checkpoint held the writes behind it for
/// 16–114 ms (`cargo bench --bench writes -- --tasks 4 --rate 80`, the log at 41 MB). With
/// the writer held at the end, the slowest write there took 3–9 ms and the log stayed at 5 MB.
const RESTART_PAGES: i64 = 1000;

/// Copies `writer`'s log into the database file a while after each of its writes, on
/// `connection`, until the writer is closed (see [`checkpoint`]).
async fn checkpointer(mut connection: SqliteConnection, writer: Writer) {
    let Writer { pool, wrote, stop } = writer;
    loop {
        tokio::select! {
            () = wrote.notified() => {}
            () = stop.cancelled() => break,
        }
        tokio::select! {
            () = tokio::time::sleep(CHECKPOINT_DELAY) => {}
            () = stop.cancelled() => break,
        }
        // (At shutdown the writer's pool may close under it.)
        if let Err(e) = checkpoint(&mut connection, &pool).await
            && !stop.is_cancelled()
        {
            tracing::warn!(error = %e, "checkpointing the database's log failed");
        }
    }
    let _ = connection.close().await;
}

/// A passive checkpoint, which waits for no one: the writer goes on appending to the log and
/// the readers reading while it copies what is there. When the log is past [`RESTART_PAGES`]
/// after it, another copies what was written meanwhile, and a last one, with `writer` held,
/// copies the last few writes' pages (a few milliseconds), so that the next write starts the
/// log again (unless a reader is still reading its old pages: the next round tries again; a
/// restarting checkpoint would wait for that reader with the writer held).
async fn checkpoint(connection: &mut SqliteConnection, writer: &SqlitePool) -> sqlx::Result<()> {
    const PASSIVE: &str = "PRAGMA wal_checkpoint(PASSIVE)";
    // (busy, pages in the log, pages of it copied)
    let (_, log, _): (i64, i64, i64) = sqlx::query_as(PASSIVE).fetch_one(&mut *connection).await?;
    if log < RESTART_PAGES {
        return Ok(());
    }
    sqlx::query(PASSIVE).execute(&mut *connection).await?;
    // Held from the pool's queue like any write: the writes meanwhile queue there, in turn.
    let _held = writer.acquire().await?;
    sqlx::query(PASSIVE).execute(&mut *connection).await?;
    Ok(())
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

/// How long a write waits for the lock (another process's writer) or for its turn on the
/// writing connection, and a read for a connection, before the request is answered 503.
const BUSY_TIMEOUT: Duration = Duration::from_secs(5);

/// Connections that read at once; more readers wait for one.
const READERS: u32 = 8;

/// Opens (creating if missing) and migrates the database at `path`: the writing connection
/// first (it sets WAL mode, which the file keeps), then the readers.
pub async fn connect(path: &Path) -> anyhow::Result<Database> {
    let options = SqliteConnectOptions::from_str("sqlite://")?
        .filename(path)
        .foreign_keys(true)
        .busy_timeout(BUSY_TIMEOUT);
    let writer = SqlitePoolOptions::new()
        .max_connections(1)
        .min_connections(1)
        .idle_timeout(None)
        .max_lifetime(None)
        // sqlx pings a connection before handing it out unless told not to: a round trip to
        // the connection's thread and back for every statement, to test a file that cannot
        // hang up. (It pings again when the connection goes back to the pool.)
        .test_before_acquire(false)
        .acquire_timeout(BUSY_TIMEOUT)
        .connect_with(
            options
                .clone()
                .create_if_missing(true)
                .journal_mode(SqliteJournalMode::Wal)
                .synchronous(SqliteSynchronous::Normal)
                .pragma("wal_autocheckpoint", WRITER_CHECKPOINT_PAGES.to_string()),
        )
        .await?;
    migrator().run(&writer).await?;
    let checkpointing = options
        .clone()
        .synchronous(SqliteSynchronous::Normal)
        .connect()
        .await?;
    let pool = SqlitePoolOptions::new()
        .max_connections(READERS)
        .test_before_acquire(false) // (as the writer's)
        .acquire_timeout(BUSY_TIMEOUT)
        .connect_with(options.pragma("query_only", "ON"))
        .await?;
    let writer = Writer::over(writer);
    tokio::spawn(checkpointer(checkpointing, writer.clone()));
    Ok(Database { pool, writer })
}

const SEEDED_KEY: &str = "default_catalog_seeded_at";

/// Seeds the default catalog (and, if asked, the demo inventory) once, on a new database.
/// A database that was seeded before is left alone, whatever the user has done to it since.
pub async fn seed_once(writer: &Writer, with_demo: bool) -> anyhow::Result<bool> {
    let mut tx = writer.begin().await?;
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

/// Whether SQLite gave up waiting for a lock (SQLITE_BUSY or SQLITE_LOCKED, any extended code),
/// or the pool for a connection (the writing one, busy for as long).
pub fn is_busy(err: &sqlx::Error) -> bool {
    matches!(err, sqlx::Error::PoolTimedOut)
        || err
            .as_database_error()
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

    /// Every write goes through the one writing connection: the readers refuse a write, and
    /// transactions begun at once from many tasks, each reading and then writing, all land, in
    /// turn (each sees all the ones before it), on that one connection.
    #[tokio::test]
    async fn writes_go_through_one_connection_and_the_readers_refuse_them() {
        let dir = tempfile::tempdir().unwrap();
        let database = connect(&dir.path().join("writes.db")).await.unwrap();
        let refused = sqlx::query("INSERT INTO meta (key, value) VALUES ('by', 'a reader')")
            .execute(&database.pool)
            .await
            .expect_err("a reader wrote");
        assert!(refused.to_string().contains("readonly"), "{refused}");

        let count = "SELECT COUNT(*) FROM meta";
        let before: i64 = sqlx::query_scalar(count)
            .fetch_one(&database.pool)
            .await
            .unwrap();
        let writes: Vec<_> = (0..32)
            .map(|k| {
                let writer = database.writer.clone();
                tokio::spawn(async move {
                    let mut tx = writer.begin().await.unwrap();
                    let seen: i64 = sqlx::query_scalar(count).fetch_one(&mut *tx).await.unwrap();
                    sqlx::query("INSERT INTO meta (key, value) VALUES (?, ?)")
                        .bind(format!("write {k}"))
                        .bind(seen.to_string())
                        .execute(&mut *tx)
                        .await
                        .unwrap();
                    tx.commit().await.unwrap();
                })
            })
            .collect();
        for write in writes {
            write.await.unwrap();
        }
        assert_eq!(database.writer.pool().size(), 1);
        let seen: Vec<i64> = sqlx::query_scalar(
            "SELECT CAST(value AS INTEGER) FROM meta WHERE key LIKE 'write %' ORDER BY 1",
        )
        .fetch_all(&database.pool)
        .await
        .unwrap();
        assert_eq!(seen, (before..before + 32).collect::<Vec<_>>());
        // A write that waited its turn past the timeout is answered as a busy database.
        assert!(is_busy(&sqlx::Error::PoolTimedOut));
    }

    /// The log is copied into the database file soon after a write, by the checkpointer: a
    /// megabyte written (a quarter of SQLite's own threshold, a fortieth of the writer's) is in
    /// the file while the writer and readers stay open.
    #[tokio::test]
    async fn the_checkpointer_copies_the_log_into_the_file_soon_after_a_write() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("checkpoint.db");
        let database = connect(&path).await.unwrap();
        let before = std::fs::metadata(&path).unwrap().len();
        let megabyte = "x".repeat(1 << 20);
        sqlx::query("INSERT INTO meta (key, value) VALUES ('blob', ?)")
            .bind(&megabyte)
            .execute(database.writer.pool())
            .await
            .unwrap();
        let deadline = std::time::Instant::now() + Duration::from_secs(20);
        while std::fs::metadata(&path).unwrap().len() < before + (1 << 20) {
            assert!(
                std::time::Instant::now() < deadline,
                "the log was not checkpointed"
            );
            tokio::time::sleep(Duration::from_millis(20)).await;
        }
        database.close().await;
    }

    /// Under a steady stream of writes the log starts again from its beginning every few
    /// megabytes: 40 MB written, 100 kB every 2.5 ms, leave a log file (as large as the log has
    /// been: SQLite reuses it from its start) far under the writer's own threshold of some 40 MB,
    /// which is what it reached before.
    #[tokio::test]
    async fn a_steady_stream_of_writes_keeps_the_log_small() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("stream.db");
        let database = connect(&path).await.unwrap();
        let value = "x".repeat(100_000);
        let mut every = tokio::time::interval(Duration::from_micros(2500));
        for k in 0..400 {
            every.tick().await;
            sqlx::query("INSERT INTO meta (key, value) VALUES (?, ?)")
                .bind(format!("stream-{k}"))
                .bind(&value)
                .execute(database.writer.pool())
                .await
                .unwrap();
        }
        let log = std::fs::metadata(path.with_extension("db-wal"))
            .unwrap()
            .len();
        assert!(log < 20_000_000, "the log grew to {log} bytes");
        database.close().await;
    }
}
