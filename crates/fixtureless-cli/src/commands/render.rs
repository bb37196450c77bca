//! `fixtureless render TASK PLAN.json -o FILE.svg|FILE.html`.

use anyhow::{bail, Context, Result};
use fixtureless::execute::{execute, ExecuteSettings};
use fixtureless::io::{LoadedTask, PlanFile};
use fixtureless::planner::{TreeNode, TrrtStar};
use fixtureless::render::{plan_html, plan_svg, TreeView};
use fixtureless::verify::VerifiedPlan;
use std::path::Path;
use std::process::ExitCode;

/// Re-runs the planner with the plan's seed and propagation: when it
/// reproduces the plan (planning is deterministic), its tree is the plan's.
pub fn replan_tree(
    loaded: &LoadedTask,
    plan: &PlanFile,
) -> std::result::Result<Vec<TreeNode>, String> {
    let task = &loaded.task;
    let mut settings = loaded.settings.clone();
    settings.seed = plan.seed;
    settings.propagation = plan.propagation();
    let planner = TrrtStar::new(task.clone(), settings).map_err(|e| e.to_string())?;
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

/// The HTML page of a plan (`file`, verified as `plan`).
pub fn html(loaded: &LoadedTask, file: &PlanFile, verified: &VerifiedPlan<'_>) -> Result<String> {
    let task = &loaded.task;
    let motion = execute(verified, &ExecuteSettings::default())
        .map_err(|e| anyhow::anyhow!("{}: {e}", task.source))?;

    let tree = replan_tree(loaded, file);
    let view = match &tree {
        Ok(nodes) => TreeView::Nodes(nodes),
        Err(why) => TreeView::Unavailable(why.clone()),
    };
    Ok(plan_html(verified, &motion, view))
}

/// Renders by the output's extension.
pub fn run(
    task_path: &Path,
    plan_path: &Path,
    output: &Path,
    aim: &super::Aim,
) -> Result<ExitCode> {
    let loaded = super::load_aimed(task_path, aim)?;
    let task = &loaded.task;
    let file = super::load_plan(plan_path)?;
    let shown = plan_path.display().to_string();
    let text = match output.extension().and_then(|e| e.to_str()) {
        Some("svg") => {
            if file.steps.is_empty() {
                bail!("{shown}: the plan has no steps to draw");
            }
            let plan = super::verified(&file, task, &shown)?;
            plan_svg(task, plan.plan()).map_err(|e| anyhow::anyhow!("{shown}: {e}"))?
        }
        Some("html") => {
            let plan = super::verified(&file, task, &shown)?;
            html(&loaded, &file, &plan)?
        }
        _ => bail!(
            "-o {}: the output must end in .svg (the paper's Figs. 4–6) or .html (the animated page)",
            output.display()
        ),
    };
    std::fs::write(output, text).with_context(|| format!("cannot write {}", output.display()))?;
    println!("wrote {}", output.display());
    Ok(ExitCode::SUCCESS)
}
