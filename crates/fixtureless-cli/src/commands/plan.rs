//! `fixtureless plan TASK [--seed N] [--goal X,Z,THETA | --goal-region XMIN:XMAX,ZMIN:ZMAX,TMIN:TMAX] [-o plan.json] [--json]`.

use crate::format;
use anyhow::{Context, Result};
use fixtureless::io::PlanFile;
use fixtureless::model::Task;
use fixtureless::planner::{PlannerOutcome, PlannerSettings, TrrtStar};
use std::fmt::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;

pub use super::planner_args::PlannerArgs;

/// Plans and prints or writes the plan.
pub fn run(
    path: &Path,
    seed: Option<u64>,
    output: Option<&PathBuf>,
    json: bool,
    aim: &super::Aim,
    args: &PlannerArgs,
    session: &super::Session,
) -> Result<ExitCode> {
    // `--time-limit` counts from here: reading the task and building the
    // planner (seconds on a 10,000-face part before) are part of it.
    let began = std::time::Instant::now();
    let chatter = session.chatter;
    let loaded = super::load_aimed(path, aim)?;
    let task = Arc::new(loaded.task);
    chatter.warnings(&task);
    let settings = args.apply(&loaded.settings, &task.source, seed)?;
    let seed = settings.seed;
    let planner = TrrtStar::new(Arc::clone(&task), settings.clone())?;
    // Ctrl-C stops the run like a budget: the plan so far is reported.
    let termination = fixtureless::planner::Termination::from_settings(planner.settings())
        .remaining(began)
        .with_cancel(session.interrupt.token.clone());
    let outcome = planner.solve_with(&termination);
    let file = PlanFile::from_outcome(&task, seed, &outcome);
    if let Some(out) = output {
        std::fs::write(out, file.to_json())
            .with_context(|| format!("cannot write the plan to {}", out.display()))?;
    }
    if json {
        print!("{}", file.to_json());
    } else {
        print!("{}", summary(&task, seed, &outcome));
        if let Some(out) = output {
            println!("plan written to {}", out.display());
        }
    }
    for note in advice(&task, &settings, &outcome) {
        chatter.note(&note);
    }
    Ok(if outcome.status.is_solved() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(2)
    })
}

/// What the user should know about an outcome and what may help, with the
/// settings spelled as flags ([`fixtureless::planner::diagnose`]).
pub fn advice(task: &Task, settings: &PlannerSettings, o: &PlannerOutcome) -> Vec<String> {
    fixtureless::planner::diagnose(task, settings, o, fixtureless::planner::Spelling::Flags)
}

/// A plan's switch count and its proven lower bound: `1 pusher switch
/// (proven minimum)`, `3 pusher switches; at least 1 needed`.
pub fn switches_and_bound(switches: usize, bound: usize, solved: bool) -> String {
    let n = format!(
        "{switches} pusher switch{}",
        if switches == 1 { "" } else { "es" }
    );
    if !solved {
        if bound > 0 {
            format!("{n}; a plan needs at least {bound}")
        } else {
            n
        }
    } else if switches <= bound {
        format!("{n} (proven minimum)")
    } else {
        format!("{n}; at least {bound} needed")
    }
}

/// The motion of a solved plan, approach and transfers included, as
/// `execute` would move it against the task's features with its default
/// speeds; `None` when unsolved or when it cannot be executed there
/// (`execute` says why).
pub fn executed(task: &Task, o: &PlannerOutcome) -> Option<fixtureless::execute::Motion> {
    if !o.status.is_solved() || o.plan.steps.is_empty() {
        return None;
    }
    let settings = fixtureless::execute::ExecuteSettings::default();
    let verified = fixtureless::verify::verified(task, o.plan.clone()).ok()?;
    fixtureless::execute::execute(&verified, &settings).ok()
}

/// A warning when the grasp alone cannot carry the object through some
/// transfer at the task's own mass, grasp force and finger friction, with
/// the grasp force that would.
fn transfer_warning(task: &Task, motion: &fixtureless::execute::Motion) -> Option<String> {
    let dropped: Vec<_> = motion
        .transfers
        .iter()
        .filter(|t| t.holds == Some(false))
        .collect();
    let worst = dropped.iter().min_by(|a, b| {
        a.grasp_margin
            .partial_cmp(&b.grasp_margin)
            .expect("finite margins")
    })?;
    let need = dropped
        .iter()
        .filter_map(|t| t.least_grasp_force)
        .fold(0.0, f64::max);
    Some(format!(
        "WARNING: the grasp alone cannot carry the object through {} of {} transfers at the task's mass, grasp force and finger friction (worst: {}, margin {:.3}); a grasp force above {need:.2} N would (at finger friction {}; `execute` lists each)",
        dropped.len(),
        motion.transfers.len(),
        worst.transfer,
        worst.grasp_margin.unwrap_or(f64::NAN),
        task.fingers.friction.unwrap_or(f64::NAN),
    ))
}

/// The human summary: pushes grouped by pusher, switches, cost, time,
/// iterations and tree size.
pub fn summary(task: &Task, seed: u64, o: &PlannerOutcome) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "task {}: {} in {:.3} ms ({} iterations, {} nodes, seed {seed}, {})",
        task.name,
        o.status,
        o.plan_time_s * 1e3,
        o.iterations,
        o.nodes,
        match (o.plan.parameters(), o.plan.uncertainty()) {
            (Some(p), _) => format!(
                "sampled dynamics for {} kg, {} N, μ_c {}",
                p.mass, p.grasp_force, p.finger_friction
            ),
            (None, Some(b)) => format!(
                "box cones for {:?} kg, {:?} N, μ_c {:?}",
                b.mass, b.grasp_force, b.finger_friction
            ),
            (None, None) => "robust cones".to_string(),
        }
    );
    let steps = &o.plan.steps;
    let switches = o.plan.pusher_switches();
    let _ = writeln!(
        s,
        "cost {:.1}, {}, {} push{}{}",
        o.cost,
        switches_and_bound(switches, o.switch_lower_bound, o.status.is_solved()),
        steps.len(),
        if steps.len() == 1 { "" } else { "es" },
        if o.status.is_solved() && o.cone_margin > 0.0 {
            format!(
                ", cone margin {} (every push would still stick with {:.0}% of its pusher's friction)",
                o.cone_margin,
                100.0 * (1.0 - o.cone_margin)
            )
        } else {
            String::new()
        }
    );
    if let Some(motion) = executed(task, o) {
        let d = fixtureless::execute::ExecuteSettings::default();
        if let Some(t) = motion.waypoints.last().map(|w| w.t) {
            let _ = writeln!(
                s,
                "robot time {t:.1} s (`execute`'s default speeds: {} mm/s, {}°/s, {} mm clearance; pushes, lifts, turns and descents)",
                d.linear_speed, d.angular_speed, d.clearance
            );
        }
        if let Some(w) = transfer_warning(task, &motion) {
            let _ = writeln!(s, "{w}");
        }
    }
    let mut i = 0;
    let mut group = 0;
    while i < steps.len() {
        let j = steps[i].pusher;
        let mut k = i;
        while k + 1 < steps.len() && steps[k + 1].pusher == j {
            k += 1;
        }
        group += 1;
        let n = k - i + 1;
        let _ = writeln!(
            s,
            "  {group}. {:<12} {n:>3} push{}  {} → {}",
            task.pushers[j].name(),
            if n == 1 { " " } else { "es" },
            format::config(steps[i].from.to_mm_deg()),
            format::config(steps[k].to.to_mm_deg())
        );
        i = k + 1;
    }
    if !o.status.is_solved() {
        let _ = writeln!(
            s,
            "closest pose reached: {} ({:.3} mm from the goal in the task's metric)",
            format::config(o.closest.to_mm_deg()),
            o.closest_distance
        );
    }
    s
}
