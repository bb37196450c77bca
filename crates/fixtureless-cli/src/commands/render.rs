//! `fixtureless render TASK PLAN.json -o FILE.svg|FILE.html`.

use anyhow::{bail, Context, Result};
use fixtureless::execute::{execute, task_feature, ExecuteSettings};
use fixtureless::plan::PlanFile;
use fixtureless::planner::{TreeNode, TrrtStar};
use fixtureless::render::{plan_html, plan_svg, TreeView};
use fixtureless::task::Task;
use std::path::Path;
use std::process::ExitCode;

/// Re-runs the planner with the plan's seed and propagation: when it
/// reproduces the plan (planning is deterministic), its tree is the plan's.
pub fn replan_tree(task: &Task, plan: &PlanFile) -> std::result::Result<Vec<TreeNode>, String> {
    let mut settings = task.planner.clone();
    settings.seed = plan.seed;
    settings.propagation = plan.propagation();
    let planner = TrrtStar::new(task, settings).map_err(|e| e.to_string())?;
    let out = planner.solve();
    let again = PlanFile::from_outcome(task, plan.seed, &out);
    if again.steps == plan.steps {
        Ok(out.tree)
    } else {
        Err(format!(
            "re-planning with seed {} and the task's settings did not reproduce this plan (was it made with other flags?)",
            plan.seed
        ))
    }
}

/// The HTML page of a plan.
pub fn html(task: &Task, plan: &PlanFile) -> Result<String> {
    let motion = execute(task, plan, task_feature(task), &ExecuteSettings::default())
        .map_err(|e| anyhow::anyhow!("{}: {e}", task.source))?;
    let tree = replan_tree(task, plan);
    let view = match &tree {
        Ok(nodes) => TreeView::Nodes(nodes),
        Err(why) => TreeView::Unavailable(why.clone()),
    };
    Ok(plan_html(task, plan, &motion, view))
}

/// Renders by the output's extension.
pub fn run(task_path: &Path, plan_path: &Path, output: &Path) -> Result<ExitCode> {
    let task = super::load_task(task_path)?;
    let plan = PlanFile::load(plan_path).map_err(anyhow::Error::msg)?;
    let text = match output.extension().and_then(|e| e.to_str()) {
        Some("svg") => plan_svg(&task, &plan)
            .map_err(|e| anyhow::anyhow!("{}: {e}", plan_path.display()))?,
        Some("html") => html(&task, &plan)?,
        _ => bail!(
            "-o {}: the output must end in .svg (the paper's Figs. 4–6) or .html (the animated page)",
            output.display()
        ),
    };
    std::fs::write(output, text).with_context(|| format!("cannot write {}", output.display()))?;
    println!("wrote {}", output.display());
    Ok(ExitCode::SUCCESS)
}
