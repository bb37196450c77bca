//! The whole flow from a task file, as a library user writes it: load and
//! validate the task, plan, verify, execute against the ledge, and render
//! the plan figure and the animated page.
//!
//! ```sh
//! cargo run --release -p fixtureless --example plan_task -- examples/tasks/t-shape.toml out/
//! ```
//!
//! With no arguments it plans the paper's T-shape (built in) and writes
//! into `out/`.

use fixtureless::execute::{execute, ExecuteSettings};
use fixtureless::io::{LoadedTask, PlanFile};
use fixtureless::planner::TrrtStar;
use fixtureless::render::{plan_html, plan_svg, TreeView};
use fixtureless::verify::verified;
use std::path::PathBuf;
use std::process::ExitCode;

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    // 1. The task file → the validated task and its planner settings.
    let loaded = match args.next() {
        Some(path) => LoadedTask::load(path.as_ref())?,
        None => fixtureless::examples::EXAMPLES[2].load()?,
    };
    let out = PathBuf::from(args.next().unwrap_or_else(|| "out".to_string()));
    std::fs::create_dir_all(&out)?;
    let task = loaded.task;

    // 2. Plan (T-RRT* over robust motion cones, after the long-push search);
    //    the outcome's status says whether it solved.
    let seed = loaded.settings.seed;
    let outcome = TrrtStar::new(task.clone(), loaded.settings)?.solve();
    println!(
        "{}: {} in {:.3} ms, {} pusher switch(es)",
        task.name,
        outcome.status,
        1e3 * outcome.plan_time_s,
        outcome.plan.pusher_switches()
    );
    if !outcome.status.is_solved() {
        return Err(format!("no plan: {}", outcome.status).into());
    }

    // 3. Verify: every invariant, independently of the planner. A verified
    //    plan is what execute and sweep take.
    let verified = verified(&task, outcome.plan.clone())
        .map_err(|report| format!("the plan does not verify: {:?}", report.faults))?;

    // 4. The plan file other tools read.
    let file = PlanFile::from_outcome(&task, seed, &outcome);
    std::fs::write(out.join("plan.json"), file.to_json())?;

    // 5. Execute: the gripper's motion against the ledge (a transfer per
    //    pusher switch).
    let motion = execute(&verified, &ExecuteSettings::default())?;
    println!(
        "{} waypoints over {:.1} s",
        motion.waypoints.len(),
        motion.waypoints.last().map_or(0.0, |w| w.t)
    );

    // 6. Render: the paper's plan figure (SVG) and the animated page.
    std::fs::write(out.join("plan.svg"), plan_svg(&task, &outcome.plan)?)?;
    let tree = TreeView::Nodes(&outcome.tree);
    std::fs::write(out.join("plan.html"), plan_html(&verified, &motion, tree))?;
    println!(
        "wrote plan.json, plan.svg and plan.html to {}",
        out.display()
    );
    Ok(())
}
