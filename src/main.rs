//! The `sph` command-line program: runs benchmark cases with any scheme and writes
//! snapshots, diagnostics, a summary and plots.

use clap::Parser;
use sph::{cli, ftle, run, spectrum, study};

fn main() {
    let cli = cli::Cli::parse();
    // Held to the end: dropping it finalises MPI. A failure exits without finalising, so that
    // `mpirun` ends the other ranks rather than wait for this one.
    #[cfg(feature = "mpi")]
    let _mpi = sph::ranks::initialize().unwrap_or_else(|message| {
        eprintln!("error: {message}");
        std::process::exit(1)
    });
    let result = match cli.command {
        cli::Command::Run(command) => run::run(&command.args),
        cli::Command::Cases => {
            print!("{}", sph::cases::list());
            Ok(())
        }
        cli::Command::Spectrum(args) => spectrum::run(&args),
        cli::Command::Ftle(args) => ftle::run(&args),
        cli::Command::Study(study) => study::run(&study),
    };
    if let Err(message) = result {
        eprintln!("error: {message}");
        std::process::exit(1);
    }
}
