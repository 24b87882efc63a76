use clap::{Parser, Subcommand};
use tracing_subscriber::EnvFilter;

use chainsight::Settings;

/// chainsight: turns a photo of a modular robot into its kinematic model.
#[derive(Parser)]
#[command(version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Start the HTTP service.
    Serve(Box<Settings>),
    /// Render a synthetic scene of a robot with its ground truth.
    Render(Box<chainsight::scenes::RenderArgs>),
    /// Identify the robot in a photo against the inventory, without the service; prints the
    /// answer as JSON (nothing is stored).
    Identify(chainsight::identify_command::IdentifyArgs),
    /// Make, list and revoke API keys in the service's database.
    Keys(chainsight::keys_command::KeysArgs),
}

async fn shutdown_signal() {
    let ctrl_c = async {
        let _ = tokio::signal::ctrl_c().await;
    };
    #[cfg(unix)]
    let terminate = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut signal) => {
                signal.recv().await;
            }
            Err(_) => std::future::pending::<()>().await,
        }
    };
    #[cfg(not(unix))]
    let terminate = std::future::pending::<()>();
    tokio::select! {
        () = ctrl_c => {},
        () = terminate => {},
    }
    tracing::info!("shutting down");
}

#[tokio::main]
async fn main() -> anyhow::Result<()> {
    let cli = Cli::parse();
    match cli.command {
        Command::Serve(settings) => {
            let filter = EnvFilter::try_new(&settings.log)?;
            if settings.log_format == "json" {
                tracing_subscriber::fmt()
                    .json()
                    .with_current_span(true)
                    .with_env_filter(filter)
                    .init();
            } else {
                tracing_subscriber::fmt().with_env_filter(filter).init();
            }
            let listener = tokio::net::TcpListener::bind(settings.listen).await?;
            tracing::info!(address = %listener.local_addr()?, "listening");
            let state = chainsight::prepare(*settings).await?;
            chainsight::serve(listener, state, shutdown_signal()).await
        }
        Command::Render(args) => {
            let (image, truth) = chainsight::scenes::run(*args).await?;
            println!("wrote {} and {}", image.display(), truth.display());
            Ok(())
        }
        Command::Keys(args) => {
            println!("{}", chainsight::keys_command::run(args).await?);
            Ok(())
        }
        Command::Identify(args) => {
            let answer = chainsight::identify_command::run(args).await?;
            println!("{}", serde_json::to_string_pretty(&answer)?);
            Ok(())
        }
    }
}
