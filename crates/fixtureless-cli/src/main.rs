//! `fixtureless`: plan robust regrasps by fixtureless fixturing.
//!
//! With no arguments it runs the default job on the built-in examples.

mod args;
mod commands;
mod format;

use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

/// Regrasp planning for a parallel-jaw gripper by pushing the held object
/// against fixed features ("fixtureless fixturing", Chavan-Dafle & Rodriguez
/// 2018). Lengths in mm, angles in degrees about +Y (clockwise as drawn).
#[derive(Debug, Parser)]
#[command(name = "fixtureless", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Validate a task file and print what was understood.
    Check {
        /// The task file (TOML).
        task: PathBuf,
    },
    /// Print the robust motion cone of every pusher at a configuration.
    Cone {
        /// The task file (TOML).
        task: PathBuf,
        /// The configuration X,Z,THETA (mm, mm, deg), e.g. --at=-5,2,10.
        #[arg(long, value_name = "X,Z,THETA", allow_hyphen_values = true,
              value_parser = args::parse_configuration)]
        at: [f64; 3],
        /// Print JSON for other tools.
        #[arg(long)]
        json: bool,
    },
    /// Check the built-in examples (the default job).
    Examples,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Some(Command::Check { task }) => commands::check::run(&task),
        Some(Command::Cone { task, at, json }) => commands::cone::run(&task, at, json),
        Some(Command::Examples) | None => commands::examples::run(),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(1)
        }
    }
}
