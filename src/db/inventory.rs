//! The catalog and the inventory's tags, kept in memory between changes, so that a photo's
//! lookups wait on no query: a worker thread had made three round trips to the database a
//! photo, and the request two more for the catalog, each a hand-off between threads.
//!
//! One read of `inventory_version` per request tells whether the copy still holds. Triggers
//! move it on every change to the tables the copy is made of, whichever connection or process
//! makes the change. The copy holds every tag, so its size and the time to make it again
//! grow with the inventory (bounded by the tag families' ID counts); it is made again only
//! after a change, by one request at a time.

use std::sync::{Arc, Mutex};

use sqlx::SqlitePool;

use super::Result;
use crate::model::Catalog;
use crate::pipeline::lookup::InventorySnapshot;

/// What the pipeline reads from the database, as of one `inventory_version`.
pub struct Inventory {
    pub version: i64,
    pub catalog: Catalog,
    pub tags: InventorySnapshot,
}

/// The latest copy made; each request asks it for the current one.
#[derive(Default)]
pub struct InventoryCache {
    latest: Mutex<Option<Arc<Inventory>>>,
    /// One copy is made at a time: the requests that find the copy stale together wait for
    /// the first one's instead of each making its own (a burst of photos after a change would
    /// otherwise hold as many copies as requests).
    making: tokio::sync::Mutex<()>,
}

impl InventoryCache {
    /// A copy at least as new as the database when this is called: the one held, or a new
    /// one when the version has moved since it was made.
    pub async fn current(&self, pool: &SqlitePool) -> Result<Arc<Inventory>> {
        let version = version(pool).await?;
        if let Some(held) = self.held_since(version) {
            return Ok(held);
        }
        let _making = self.making.lock().await;
        if let Some(held) = self.held_since(version) {
            return Ok(held);
        }
        let fresh = Arc::new(load(pool).await?);
        *self.latest.lock().unwrap_or_else(|e| e.into_inner()) = Some(fresh.clone());
        Ok(fresh)
    }

    fn held_since(&self, version: i64) -> Option<Arc<Inventory>> {
        self.latest
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .clone()
            .filter(|held| held.version >= version)
    }
}

/// A copy made now. The version is read before what it counts: a change in between makes the
/// copy newer than its version says, and the next request makes it again. (Read the other way
/// round, a copy made before a change could be kept under the version after it.)
pub async fn load(pool: &SqlitePool) -> Result<Inventory> {
    let version = version(pool).await?;
    let catalog = super::load_catalog(pool).await?;
    let tags = super::tags::snapshot(pool, &catalog).await?;
    Ok(Inventory {
        version,
        catalog,
        tags,
    })
}

async fn version(pool: &SqlitePool) -> Result<i64> {
    Ok(
        sqlx::query_scalar("SELECT version FROM inventory_version WHERE id = 1")
            .fetch_one(pool)
            .await?,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pipeline::lookup::{ModuleStatus, TagInventory};

    async fn seeded(path: &std::path::Path) -> crate::db::Database {
        let database = crate::db::connect(path).await.unwrap();
        crate::db::seed_once(&database.writer, true).await.unwrap();
        database
    }

    #[tokio::test]
    async fn the_copy_is_kept_until_any_connection_changes_the_inventory() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("inventory.db");
        let pool = seeded(&path).await.pool;
        let cache = InventoryCache::default();
        let first = cache.current(&pool).await.unwrap();
        assert!(!first.tags.is_empty() && !first.catalog.types.is_empty());
        let again = cache.current(&pool).await.unwrap();
        assert!(
            Arc::ptr_eq(&first, &again),
            "nothing changed: the same copy"
        );

        // A second pool on the same file stands for another process.
        let other = crate::db::connect(&path).await.unwrap();
        let (family, id, serial): (String, i64, String) = sqlx::query_as(
            "SELECT t.family, t.tag_id, m.serial FROM tags t JOIN modules m ON m.id = t.module_id
             ORDER BY t.tag_id LIMIT 1",
        )
        .fetch_one(&other.pool)
        .await
        .unwrap();
        let id = id as u32;
        let status =
            |inventory: &Inventory| inventory.tags.resolve(&family, &[id]).unwrap()[&id].status;
        assert_eq!(status(&first), ModuleStatus::Active);
        sqlx::query("UPDATE modules SET status = 'damaged' WHERE serial = ?")
            .bind(&serial)
            .execute(other.writer.pool())
            .await
            .unwrap();
        let after = cache.current(&pool).await.unwrap();
        assert!(after.version > first.version);
        assert_eq!(status(&after), ModuleStatus::Damaged, "{serial}");
        assert!(Arc::ptr_eq(&after, &cache.current(&pool).await.unwrap()));
    }

    #[tokio::test]
    async fn requests_that_find_the_copy_stale_together_share_one_new_copy() {
        let dir = tempfile::tempdir().unwrap();
        let database = seeded(&dir.path().join("inventory.db")).await;
        let pool = database.pool;
        let cache = Arc::new(InventoryCache::default());
        let old = cache.current(&pool).await.unwrap();
        sqlx::query("UPDATE modules SET notes = 'moved' WHERE id = (SELECT MIN(id) FROM modules)")
            .execute(database.writer.pool())
            .await
            .unwrap();
        let asks: Vec<_> = (0..8)
            .map(|_| {
                let (cache, pool) = (cache.clone(), pool.clone());
                tokio::spawn(async move { cache.current(&pool).await.unwrap() })
            })
            .collect();
        let mut copies = Vec::new();
        for ask in asks {
            copies.push(ask.await.unwrap());
        }
        assert!(copies.iter().all(|c| c.version > old.version));
        assert!(
            copies.iter().all(|c| Arc::ptr_eq(c, &copies[0])),
            "one copy made for all eight"
        );
    }

    #[tokio::test]
    async fn every_change_to_what_the_copy_is_made_of_moves_the_version() {
        let dir = tempfile::tempdir().unwrap();
        let database = seeded(&dir.path().join("inventory.db")).await;
        let pool = &database.pool;
        let free_id: i64 =
            sqlx::query_scalar("SELECT MAX(tag_id) + 1 FROM tags WHERE family = 'tag36h11'")
                .fetch_one(pool)
                .await
                .unwrap();
        let slot: String =
            sqlx::query_scalar("SELECT name FROM tag_slots WHERE type_code = 'T' LIMIT 1")
                .fetch_one(pool)
                .await
                .unwrap();
        let tag = format!(
            "INSERT INTO tags (family, tag_id, module_id, type_code, slot)
             SELECT 'tag36h11', {free_id}, id, 'T', '{slot}' FROM modules WHERE serial = 'ZZ-1'"
        );
        let changes = [
            "INSERT INTO module_types (code, name, kind, geometry) VALUES ('ZZ', 'z', 'link', '{}')",
            "UPDATE module_types SET name = 'zz' WHERE code = 'ZZ'",
            "DELETE FROM module_types WHERE code = 'ZZ'",
            "INSERT INTO interface_sizes (name, diameter_m) VALUES ('zz', 0.05)",
            "UPDATE interface_sizes SET diameter_m = 0.06 WHERE name = 'zz'",
            "DELETE FROM interface_sizes WHERE name = 'zz'",
            "INSERT INTO modules (serial, type_code) VALUES ('ZZ-1', 'T')",
            "UPDATE modules SET notes = 'n' WHERE serial = 'ZZ-1'",
            &tag,
            "UPDATE tags SET tag_id = tag_id WHERE family = 'tag36h11' AND module_id = (SELECT id FROM modules WHERE serial = 'ZZ-1')",
            "DELETE FROM tags WHERE module_id = (SELECT id FROM modules WHERE serial = 'ZZ-1')",
            "DELETE FROM modules WHERE serial = 'ZZ-1'",
        ];
        for change in changes {
            let before = version(pool).await.unwrap();
            let done = sqlx::query(sqlx::AssertSqlSafe(change.to_string()))
                .execute(database.writer.pool())
                .await
                .unwrap();
            assert_eq!(done.rows_affected(), 1, "{change}");
            assert_eq!(version(pool).await.unwrap(), before + 1, "{change}");
        }
    }
}
