//! `chainsight identify`: photos through the pipeline's entry on this machine, against an
//! inventory database, without the service; prints the answer `/v1/identify` would give
//! (nothing is stored). The thin layer between the database, the files and the pipeline.

use std::path::PathBuf;

use anyhow::Context as _;

use crate::db;
use crate::db::inventory::Inventory;
use crate::pipeline::camera::NamedCamera;
use crate::pipeline::detect::{Detectors, FamilyLimits};
use crate::pipeline::intake::Limits;
use crate::pipeline::{self, Cancel, Context, IdentifyAnswer, PhotoOptions, View};

#[derive(Debug, Clone, clap::Args)]
pub struct IdentifyArgs {
    /// The inventory to look tags up in (created and seeded if missing).
    #[arg(long, env = "CHAINSIGHT_DATABASE", default_value = "./chainsight.db")]
    pub database: PathBuf,
    /// The request options as JSON, as in the `options` part of `/v1/identify`, e.g.
    /// '{"fx":1171.5,"base":"I-001"}'.
    #[arg(long, default_value = "{}")]
    pub options: String,
    /// The photos (JPEG or PNG): one, or several of one robot standing still.
    #[arg(required = true)]
    pub photos: Vec<PathBuf>,
}

/// Identifies the photos `args` names, together.
pub async fn run(args: IdentifyArgs) -> anyhow::Result<IdentifyAnswer> {
    let options: PhotoOptions =
        serde_json::from_str(&args.options).context("--options is not valid options JSON")?;
    options.validate().map_err(anyhow::Error::msg)?;
    let images = args
        .photos
        .iter()
        .map(|p| std::fs::read(p).with_context(|| format!("reading {}", p.display())))
        .collect::<anyhow::Result<Vec<Vec<u8>>>>()?;
    let database = db::connect(&args.database).await?;
    db::seed_once(&database.writer, true).await?;
    let profile = match options.profile_name() {
        Some(name) => Some(db::cameras::named(&database.pool, name).await?),
        None => None,
    };
    let inventory = db::inventory::load(&database.pool).await?;
    let answer = tokio::task::spawn_blocking(move || {
        identify(&images, &options, profile.as_ref(), &inventory)
    })
    .await??;
    database.close().await;
    Ok(answer)
}

fn identify(
    images: &[Vec<u8>],
    options: &PhotoOptions,
    profile: Option<&NamedCamera>,
    inventory: &Inventory,
) -> anyhow::Result<IdentifyAnswer> {
    let views: Vec<View> = images
        .iter()
        .map(|image| View::new(image, options, profile))
        .collect();
    // The operator's own run decodes what the options ask for, once checked for size.
    let config = options.detector();
    let families = FamilyLimits::only(&config.family, config.max_hamming);
    families.table_bytes().map_err(|e| anyhow::anyhow!(e))?;
    let mut detectors = Detectors::new(families);
    let mut context = Context {
        catalog: &inventory.catalog,
        inventory: &inventory.tags,
        // A file of the operator's own, on the operator's machine: no request limits.
        limits: Limits {
            max_bytes: usize::MAX,
            max_pixels: u64::MAX,
        },
        detectors: &mut detectors,
        cancel: &Cancel::default(),
    };
    Ok(pipeline::identify(&views, options, &mut context)?.answer)
}
