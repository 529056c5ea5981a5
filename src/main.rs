//! `springing` command line: a thin layer on the library.

use clap::{Parser, Subcommand};
use springing::beam::DryModes;
use springing::report;
use springing::sections::coefficients::SectionSolver;
use springing::sections::hull::HullSections;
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
    /// 2-D section hydrodynamics of every hull station: heave added mass,
    /// damping and radiated wave amplitude.
    Sections {
        /// Ship file (TOML) with a [hull] table.
        file: PathBuf,
        /// JSON on stdout instead of a table.
        #[arg(long)]
        json: bool,
        /// Lowest frequency, rad/s.
        #[arg(long, default_value_t = 0.2)]
        omega_min: f64,
        /// Highest frequency, rad/s.
        #[arg(long, default_value_t = 3.0)]
        omega_max: f64,
        /// Number of frequencies (equally spaced).
        #[arg(long, default_value_t = 15)]
        count: usize,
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
        Command::Sections {
            file,
            json,
            omega_min,
            omega_max,
            count,
        } => {
            let ship = Ship::from_file(&file)?;
            let grid = springing::ship::FrequencyGrid::new(
                omega_min,
                omega_max,
                count,
                ["--omega-min", "--omega-max", "--count"],
            )
            .map_err(|e| springing::InputError::Invalid {
                file: file.clone(),
                errors: vec![e],
            })?;
            let hull = ship
                .hull
                .as_ref()
                .ok_or_else(|| springing::InputError::Invalid {
                    file: file.clone(),
                    errors: vec![springing::FieldError::new(
                        "hull",
                        "missing",
                        "a [hull] table (see docs/ship-format.md)",
                    )],
                })?;
            let progress = |done: usize, total: usize| {
                if done % 50 == 0 || done == total {
                    eprint!("\rsections: {done}/{total} section solves");
                    if done == total {
                        eprintln!();
                    }
                }
            };
            let sections = HullSections::new(
                hull,
                grid.values(),
                ship.gravity,
                ship.water_density,
                &SectionSolver::default(),
                &progress,
            )?;
            Ok(if json {
                format!("{:#}\n", report::sections::json(&ship, &sections))
            } else {
                report::sections::table(&ship, &sections)
            })
        }
    }
}
