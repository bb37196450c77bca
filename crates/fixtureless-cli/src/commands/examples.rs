//! The default job on the built-in examples.

use anyhow::Result;
use fixtureless::examples::EXAMPLES;
use std::process::ExitCode;

/// Validates the paper's three regrasps and prints them with their cones at
/// the start.
pub fn run() -> Result<ExitCode> {
    for ex in EXAMPLES {
        let task = ex.task()?;
        print!("{}", super::check::report(&task));
        println!();
    }
    Ok(ExitCode::SUCCESS)
}
