//! `springing` command line: a thin layer on the library.

use clap::{Parser, Subcommand};
use springing::beam::DryModes;
use springing::report;
use springing::ship::Ship;
use std::path::PathBuf;
use std::process::ExitCode;

/// Hydroelastic springing analysis of ships.
#[derive(Parser)]
#[command(name = "springing", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Validate a ship file and print a summary.
    Check {
        /// Ship file (TOML).
        file: PathBuf,
    },
    /// Dry modes of the hull girder (Timoshenko finite elements).
    Modes {
        /// Ship file (TOML).
        file: PathBuf,
        /// JSON on stdout instead of a table.
        #[arg(long)]
        json: bool,
        /// Override analysis.elements.
        #[arg(long)]
        elements: Option<usize>,
        /// Override analysis.flexible_modes.
        #[arg(long)]
        modes: Option<usize>,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli.command) {
        Ok(text) => {
            print!("{text}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run(command: Command) -> Result<String, springing::Error> {
    match command {
        Command::Check { file } => {
            let ship = Ship::from_file(&file)?;
            Ok(report::check::summary(&ship))
        }
        Command::Modes {
            file,
            json,
            elements,
            modes,
        } => {
            let mut ship = Ship::from_file(&file)?;
            ship.override_analysis(elements, modes)?;
            let dry = DryModes::new(&ship.structure, &ship.analysis)?;
            Ok(if json {
                format!("{:#}\n", report::modes::json(&ship, &dry))
            } else {
                report::modes::table(&ship, &dry)
            })
        }
    }
}
