//! What the inventory kept in memory costs at its largest: every ID of every tag family the
//! database knows given to a module, then the time to make the copy again after a change, the
//! time of a request's check when nothing changed, and the copy's heap bytes.
//!
//! `cargo bench --bench inventory`. The number of tags is bounded by the families' ID counts
//! (table `tag_families`, from the catalog), so this is the bound the README gives.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicIsize, Ordering};
use std::time::Instant;

use chainsight::db::{self, inventory::InventoryCache, modules::NewModule};

/// Counts the heap bytes live, so the copy's size is measured, not estimated.
struct Counting;

static LIVE: AtomicIsize = AtomicIsize::new(0);

// SAFETY: every call goes to the system allocator unchanged; only a counter is added.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        LIVE.fetch_add(layout.size() as isize, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        LIVE.fetch_sub(layout.size() as isize, Ordering::Relaxed);
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

fn median(mut values: Vec<f64>) -> f64 {
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}

#[tokio::main(flavor = "current_thread")]
async fn main() {
    let dir = tempfile::tempdir().unwrap();
    let database = db::connect(&dir.path().join("inventory.db")).await.unwrap();
    let pool = database.pool.clone();
    db::seed_once(&database.writer, true).await.unwrap();
    // Modules of the large joint until no family has an ID left.
    let families: Vec<(String, i64)> =
        sqlx::query_as("SELECT name, id_count FROM tag_families ORDER BY name")
            .fetch_all(&pool)
            .await
            .unwrap();
    let started = Instant::now();
    for (family, _) in &families {
        for k in 0.. {
            let new = NewModule {
                serial: format!("fill-{family}-{k}"),
                type_code: "T".into(),
                bus_id: None,
                status: db::modules::Status::Active,
                notes: String::new(),
                family: Some(family.clone()),
                tags: Vec::new(),
            };
            if db::modules::create(&database.writer, &new).await.is_err() {
                break;
            }
        }
    }
    let tags: i64 = sqlx::query_scalar("SELECT COUNT(*) FROM tags")
        .fetch_one(&pool)
        .await
        .unwrap();
    let ids: i64 = families.iter().map(|(_, n)| n).sum();
    let modules: i64 = sqlx::query_scalar("SELECT COUNT(*) FROM modules")
        .fetch_one(&pool)
        .await
        .unwrap();
    println!(
        "{tags} tags on {modules} modules (the families hold {ids} IDs; filled in {:.1} s)",
        started.elapsed().as_secs_f64()
    );

    let before = LIVE.load(Ordering::Relaxed);
    let copy = db::inventory::load(&pool).await.unwrap();
    let bytes = LIVE.load(Ordering::Relaxed) - before;
    println!(
        "one copy: {} tags, {:.2} MiB of heap ({:.0} bytes a tag), catalog included",
        copy.tags.len(),
        bytes as f64 / (1 << 20) as f64,
        bytes as f64 / copy.tags.len() as f64
    );
    drop(copy);

    let mut made = Vec::new();
    for _ in 0..9 {
        let start = Instant::now();
        drop(db::inventory::load(&pool).await.unwrap());
        made.push(start.elapsed().as_secs_f64() * 1e3);
    }
    let cache = InventoryCache::default();
    drop(cache.current(&pool).await.unwrap());
    let mut checked = Vec::new();
    for _ in 0..200 {
        let start = Instant::now();
        drop(cache.current(&pool).await.unwrap());
        checked.push(start.elapsed().as_secs_f64() * 1e3);
    }
    println!(
        "making the copy again after a change: {:.1} ms (median of 9); a request's check when nothing changed: {:.3} ms (median of 200)",
        median(made),
        median(checked)
    );
}
