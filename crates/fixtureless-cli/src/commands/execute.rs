//! `fixtureless execute TASK PLAN.json -o motion.json`.

use anyhow::{Context, Result};
use fixtureless::execute::{execute, ExecuteSettings};
use fixtureless::io::MotionFile;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Speeds and clearance from the command line.
#[derive(Debug, Clone, clap::Args)]
pub struct ExecuteArgs {
    /// Gripper origin speed limit, mm/s.
    #[arg(long, default_value_t = 5.0, allow_negative_numbers = true)]
    pub speed: f64,
    /// Gripper rotation speed limit, deg/s.
    #[arg(long, default_value_t = 10.0, allow_negative_numbers = true)]
    pub angular_speed: f64,
    /// Clearance above the ledge during transfers, mm.
    #[arg(long, default_value_t = 10.0, allow_negative_numbers = true)]
    pub clearance: f64,
}

/// Writes the motion and prints a summary with the grasp margins.
pub fn run(
    task_path: &Path,
    plan_path: &Path,
    output: &PathBuf,
    aim: &super::Aim,
    args: &ExecuteArgs,
) -> Result<ExitCode> {
    let task = super::load_aimed(task_path, aim)?.task;
    let file = super::load_plan(plan_path)?;
    let context = format!("{} with {}", plan_path.display(), task.source);
    let settings = ExecuteSettings {
        linear_speed: args.speed,
        angular_speed: args.angular_speed,
        clearance: args.clearance,
        ..ExecuteSettings::default()
    };
    let plan = super::verified(&file, &task, &plan_path.display().to_string())?;
    let motion = execute(&plan, &settings).map_err(|e| {
        let flag = match e.field() {
            "linear_speed" => Some("--speed"),
            "angular_speed" => Some("--angular-speed"),
            "clearance" => Some("--clearance"),
            _ => None,
        };
        match (e.kind(), flag) {
            (fixtureless::ErrorKind::Argument, Some(flag)) => anyhow::anyhow!("{flag}: {e}"),
            _ => anyhow::anyhow!("{context}: {e}"),
        }
    })?;
    let text = MotionFile::new(&task, &motion).to_json();
    std::fs::write(output, text).with_context(|| format!("cannot write {}", output.display()))?;
    let last = motion.waypoints.last().expect("a motion has waypoints");
    let against = match motion.features.as_slice() {
        [f] if f.name.is_none() => format!(
            "a ledge {} mm wide at ({}, {})",
            f.width, f.position[0], f.position[1]
        ),
        fs => {
            let names: Vec<String> = fs
                .iter()
                .map(|f| {
                    format!(
                        "{} ({} mm wide at ({}, {}))",
                        f.name.as_deref().unwrap_or("ledge"),
                        f.width,
                        f.position[0],
                        f.position[1]
                    )
                })
                .collect();
            format!("{} features: {}", fs.len(), names.join(", "))
        }
    };
    println!(
        "{}: {} waypoints over {:.1} s against {against}; written to {}",
        task.name,
        motion.waypoints.len(),
        last.t,
        output.display()
    );
    let mu_c = task.fingers.friction.unwrap_or(f64::NAN);
    for t in &motion.transfers {
        let grip = match (t.grasp_margin, t.holds, t.least_grasp_force) {
            (Some(m), Some(true), Some(n)) => format!(
                "the grasp alone holds the weight (margin {m:.3}; with a grasp force down to {n:.2} N at finger friction {mu_c})"
            ),
            (Some(m), _, Some(n)) => format!(
                "WARNING: the grasp alone does not hold the weight (margin {m:.3}; it needs a grasp force above {n:.2} N at finger friction {mu_c})"
            ),
            _ => "grasp margin not computed (the task lacks mass, grasp force or finger friction)"
                .to_string(),
        };
        println!(
            "  transfer {}: lift {:.1} mm; {grip}",
            t.transfer, t.lift_height
        );
    }
    Ok(ExitCode::SUCCESS)
}
