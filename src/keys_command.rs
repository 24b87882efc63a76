//! `chainsight keys`: make, list and revoke API keys on the service's database file, from the
//! machine it runs on (the way to make the first admin key).

use std::path::PathBuf;

use crate::db::{self, keys::Role};

#[derive(Debug, clap::Args)]
pub struct KeysArgs {
    /// The service's SQLite database file.
    #[arg(
        long,
        env = "CHAINSIGHT_DATABASE",
        default_value = "./chainsight.db",
        global = true
    )]
    pub database: PathBuf,

    #[command(subcommand)]
    pub action: KeysAction,
}

#[derive(Debug, clap::Subcommand)]
pub enum KeysAction {
    /// Make a key; its secret is printed once and never again.
    Create {
        #[arg(long)]
        name: String,
        /// reader (GET), operator (identify, scans, cameras), inventory (modules, module
        /// types), admin (everything, keys included).
        #[arg(long, value_parser = ["reader", "operator", "inventory", "admin"])]
        role: String,
    },
    /// List the keys (names, roles, when made and revoked; never their secrets).
    List,
    /// Revoke a key: it no longer authenticates.
    Revoke {
        #[arg(long)]
        name: String,
    },
}

/// A storage error in words (an invalid name says which rule it broke).
fn said(err: db::Error) -> anyhow::Error {
    match err {
        db::Error::Invalid(errors) => anyhow::anyhow!(
            "{}",
            errors
                .iter()
                .map(|e| e.detail.clone())
                .collect::<Vec<_>>()
                .join("; ")
        ),
        other => anyhow::anyhow!(other),
    }
}

/// Runs the command; returns what to print.
pub async fn run(args: KeysArgs) -> anyhow::Result<String> {
    let database = db::connect(&args.database).await?;
    let (pool, writer) = (&database.pool, &database.writer);
    // The CLI writes as no key: the audit says so.
    let audit = |action: &'static str, name: String, detail: serde_json::Value| {
        let writer = writer.clone();
        async move {
            let resource = format!("/v1/keys/{name}");
            db::audit::record(&writer, None, action, &resource, &detail).await
        }
    };
    let out = match args.action {
        KeysAction::Create { name, role } => {
            let role = Role::parse(&role).ok_or_else(|| anyhow::anyhow!("unknown role {role}"))?;
            let (record, secret) = db::keys::create(writer, &name, role).await.map_err(said)?;
            let detail = serde_json::json!({"role": record.role, "by": "chainsight keys"});
            audit("key.create", name, detail).await.map_err(said)?;
            format!(
                "made {} key `{}`; send it as `X-API-Key: {secret}` (it is not shown again)\n{secret}",
                record.role.as_str(),
                record.name
            )
        }
        KeysAction::List => {
            serde_json::to_string_pretty(&db::keys::list(pool).await.map_err(said)?)?
        }
        KeysAction::Revoke { name } => {
            let record = db::keys::revoke(writer, &name).await.map_err(said)?;
            let detail = serde_json::json!({"by": "chainsight keys"});
            audit("key.revoke", name, detail).await.map_err(said)?;
            format!("revoked key `{}`", record.name)
        }
    };
    database.close().await;
    Ok(out)
}
