//! Service configuration, from flags and `CHAINSIGHT_*` environment variables.

use crate::pipeline::detect::FamilyLimits;
use std::net::SocketAddr;
use std::path::PathBuf;

#[derive(Debug, Clone, clap::Args)]
pub struct Settings {
    /// Address and port to listen on.
    #[arg(long, env = "CHAINSIGHT_LISTEN", default_value = "127.0.0.1:8080")]
    pub listen: SocketAddr,

    /// SQLite database file; created, migrated and seeded on first start.
    #[arg(long, env = "CHAINSIGHT_DATABASE", default_value = "./chainsight.db")]
    pub database: PathBuf,

    /// Seed the demo inventory (three or more serials of every default type) into a new
    /// database. The default catalog of module types is always seeded.
    #[arg(
        long,
        env = "CHAINSIGHT_SEED_DEMO",
        default_value_t = true,
        action = clap::ArgAction::Set,
        value_name = "BOOL"
    )]
    pub seed_demo: bool,

    /// Largest JSON request body accepted, in bytes.
    #[arg(long, env = "CHAINSIGHT_MAX_JSON_BYTES", default_value_t = 1 << 20)]
    pub max_json_bytes: usize,

    /// Largest image upload accepted, in bytes.
    #[arg(long, env = "CHAINSIGHT_MAX_IMAGE_BYTES", default_value_t = 40 << 20)]
    pub max_image_bytes: usize,

    /// Largest image accepted, in pixels (checked from the header before decoding).
    #[arg(
        long,
        env = "CHAINSIGHT_MAX_IMAGE_PIXELS",
        default_value_t = 50_000_000
    )]
    pub max_image_pixels: u64,

    /// Most photos one identification may take (several `image` parts of one request); the
    /// body limit (`--max-image-bytes`) holds for all of them together.
    #[arg(long, env = "CHAINSIGHT_MAX_PHOTOS", default_value_t = 8)]
    pub max_photos: usize,

    /// Most modules one robot may have (a chain string or `modules` list given to
    /// `/v1/robots/describe`); past it the request is a 422. At most 1000 (`MAX_MODULES`).
    #[arg(long, env = "CHAINSIGHT_MAX_MODULES", default_value_t = 64,
          value_parser = clap::value_parser!(u16).range(1..=crate::model::MAX_MODULES as i64))]
    pub max_modules: u16,

    /// Tag families the detectors decode, each with the largest Hamming distance they correct
    /// (`family:distance`, comma-separated). A request chooses among these (422 otherwise);
    /// the decode tables' size follows from this list alone.
    #[arg(long, env = "CHAINSIGHT_TAG_FAMILIES", default_value = "tag36h11:2")]
    pub tag_families: FamilyLimits,

    /// Memory the decode tables of all workers' detectors may take together, MiB. The
    /// service refuses to start when `--tag-families` times `--workers` needs more.
    #[arg(long, env = "CHAINSIGHT_DETECTOR_MEMORY_MIB", default_value_t = 1024)]
    pub detector_memory_mib: u64,

    /// Page size of list endpoints when the request gives no `limit`.
    #[arg(long, env = "CHAINSIGHT_DEFAULT_PAGE_SIZE", default_value_t = 50)]
    pub default_page_size: u32,

    /// Worker threads that run detection and solving; by default one per CPU core.
    #[arg(long, env = "CHAINSIGHT_WORKERS")]
    pub workers: Option<usize>,

    /// Photos that may wait for a worker; past that a request gets 503 with Retry-After.
    #[arg(long, env = "CHAINSIGHT_QUEUE_DEPTH", default_value_t = 8)]
    pub queue_depth: usize,

    /// How long a photo may take, queueing included, before the request gives up (ms).
    #[arg(long, env = "CHAINSIGHT_JOB_DEADLINE_MS", default_value_t = 60_000)]
    pub job_deadline_ms: u64,

    /// How long the photo of an identification is kept (in the database, table
    /// `identification_photos`) for its overlay, seconds; 0 keeps none. The record itself
    /// is kept for good.
    #[arg(
        long,
        env = "CHAINSIGHT_PHOTO_RETENTION_S",
        default_value_t = 7 * 24 * 3600
    )]
    pub photo_retention_s: u64,

    /// An open scan to which no photo was added for this long, seconds, is closed as it
    /// stands and its photos are deleted (a phone that walked away leaves nothing behind).
    #[arg(long, env = "CHAINSIGHT_SCAN_IDLE_S", default_value_t = 24 * 3600)]
    pub scan_idle_s: u64,

    /// How long a client may take to send a request's headers, seconds; past it the
    /// connection is closed (a client that trickles headers cannot hold a connection).
    #[arg(long, env = "CHAINSIGHT_HEADER_READ_TIMEOUT_S", default_value_t = 10)]
    pub header_read_timeout_s: u64,

    /// How long shutdown waits for open connections to finish their requests, seconds;
    /// then they are closed. Accepted identifications are finished and stored either way.
    #[arg(long, env = "CHAINSIGHT_SHUTDOWN_GRACE_S", default_value_t = 30)]
    pub shutdown_grace_s: u64,

    /// Requests per second each API key may make, sustained (a token bucket); 0 turns the
    /// limit off. Past it: 429 with Retry-After.
    #[arg(long, env = "CHAINSIGHT_RATE_LIMIT_PER_S", default_value_t = 50)]
    pub rate_limit_per_s: u32,

    /// Requests a key may make at once above the sustained rate (the bucket's size).
    #[arg(long, env = "CHAINSIGHT_RATE_LIMIT_BURST", default_value_t = 200)]
    pub rate_limit_burst: u32,

    /// Origins a browser page may call the API from (CORS), comma-separated, e.g.
    /// `https://lab.example`; none by default (no CORS headers).
    #[arg(long, env = "CHAINSIGHT_CORS_ORIGINS", value_delimiter = ',')]
    pub cors_origins: Vec<String>,

    /// Host names the service answers for, comma-separated; by default any, except that a
    /// service on loopback answers loopback names only (against DNS rebinding).
    #[arg(long, env = "CHAINSIGHT_ALLOWED_HOSTS", value_delimiter = ',')]
    pub allowed_hosts: Vec<String>,

    /// Address for Prometheus metrics (`GET /metrics`), a listener of its own; none by
    /// default.
    #[arg(long, env = "CHAINSIGHT_METRICS_LISTEN")]
    pub metrics_listen: Option<SocketAddr>,

    /// Log format: `text` for people, `json` (one object per line, with the request ID) for
    /// log collectors.
    #[arg(long, env = "CHAINSIGHT_LOG_FORMAT", default_value = "text", value_parser = ["text", "json"])]
    pub log_format: String,

    /// Log filter (tracing's EnvFilter syntax).
    #[arg(long, env = "CHAINSIGHT_LOG", default_value = "info,sqlx=warn")]
    pub log: String,
}

impl Settings {
    /// Checks what cannot be checked flag by flag: the detectors' memory against its budget.
    pub fn check(&self) -> anyhow::Result<()> {
        let per_worker = self
            .tag_families
            .table_bytes()
            .map_err(|e| anyhow::anyhow!(e))?;
        let total = per_worker * self.worker_count() as u64;
        let budget = self.detector_memory_mib << 20;
        anyhow::ensure!(
            total <= budget,
            "--tag-families needs {} MiB of decode tables per worker, {} MiB for {} workers, \
             over --detector-memory-mib {}",
            per_worker >> 20,
            total >> 20,
            self.worker_count(),
            self.detector_memory_mib
        );
        Ok(())
    }

    /// The worker count in effect.
    pub fn worker_count(&self) -> usize {
        self.workers.unwrap_or_else(|| {
            std::thread::available_parallelism()
                .map(|n| n.get())
                .unwrap_or(1)
        })
    }

    /// Settings for a service on `database`, everything else at its default.
    pub fn for_database(database: PathBuf) -> Self {
        use clap::Parser;
        #[derive(clap::Parser)]
        struct Wrapper {
            #[command(flatten)]
            settings: Settings,
        }
        let mut settings = Wrapper::parse_from(["chainsight"]).settings;
        settings.database = database;
        settings
    }
}
