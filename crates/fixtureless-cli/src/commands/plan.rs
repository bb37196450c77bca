//! `fixtureless plan TASK [--seed N] [--goal X,Z,THETA] [-o plan.json] [--json]`.

use crate::format;
use anyhow::{Context, Result};
use fixtureless::io::PlanFile;
use fixtureless::model::Task;
use fixtureless::planner::{PlannerOutcome, PlannerSettings, Stop, TrrtStar};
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
    goal: Option<[f64; 3]>,
    args: &PlannerArgs,
    session: &super::Session,
) -> Result<ExitCode> {
    let chatter = session.chatter;
    let loaded = super::load_aimed(path, goal)?;
    let task = Arc::new(loaded.task);
    chatter.warnings(&task);
    let settings = args.apply(&loaded.settings, &task.source, seed)?;
    let seed = settings.seed;
    let planner = TrrtStar::new(Arc::clone(&task), settings.clone())?;
    // Ctrl-C stops the run like a budget: the plan so far is reported.
    let termination = fixtureless::planner::Termination::from_settings(planner.settings())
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

/// Plans with more than this many pusher switches get a note.
const MANY_SWITCHES: usize = 3;

/// What the user should know about an outcome and what may help: a budget
/// that ran out, a plan with many switches (each a lift, a turn and a
/// descent on the robot), no usable pusher. `settings` are the ones the
/// outcome was planned with (its budgets and stopping rule).
pub fn advice(task: &Task, settings: &PlannerSettings, o: &PlannerOutcome) -> Vec<String> {
    use fixtureless::planner::PlannerStatus as S;
    // Only the notes that print it pay for it (it tries every face).
    let more_pushers = || {
        match usable_new_faces(task) {
        0 => String::new(),
        n => format!(
            ", more pushers (`[auto_pushers] edges = true` makes every face one: {n} more would be usable)"
        ),
    }
    };
    let usable = task.usable_pushers();
    let left_out = task.pushers.len() - usable.len();
    let feature = if left_out > 0 {
        format!(
            ", or another feature ({left_out} of {} pushers cannot be used; see the warnings)",
            task.pushers.len()
        )
    } else {
        String::new()
    };
    let mut notes = Vec::new();
    // The cone bounds hold for robust plans only.
    let robust = o.plan.propagation == fixtureless::model::Propagation::RobustCones;
    let needs_switch = robust
        && !usable.is_empty()
        && fixtureless::planner::switch_lower_bound(task, &task.goal_region(), &usable) > 0;
    let goal = task.goal_region();
    let unreachable =
        robust && !usable.is_empty() && !fixtureless::planner::pad_can_reach(task, &goal, &usable);
    if !o.status.is_solved() && unreachable {
        // Which pushers left out would open the way, and why they are out.
        let mut in_use = vec![false; task.pushers.len()];
        usable.iter().for_each(|&j| in_use[j] = true);
        let helpers: Vec<String> = (0..task.pushers.len())
            .filter(|&j| !in_use[j])
            .filter(|&j| {
                let mut with = usable.clone();
                with.push(j);
                fixtureless::planner::pad_can_reach(task, &goal, &with)
            })
            .map(|j| {
                let why = match fixtureless::model::not_provided(task, j) {
                    Some(_) => "cannot rest on the feature",
                    None => "not gravity-balanced",
                };
                format!("\"{}\" ({why})", task.pushers[j].name())
            })
            .collect();
        notes.push(format!(
            "no plan can exist with the usable pushers: together they can slide the pad over the object only in directions that do not lead from its start to its goal position{}",
            if helpers.is_empty() {
                String::new()
            } else {
                format!("; pushers that would: {}", helpers.join(", "))
            }
        ));
    } else if !o.status.is_solved() && needs_switch {
        notes.push(
            "no single usable pusher can slide the pad from its start to its goal position: the plan needs at least one switch"
                .to_string(),
        );
    }
    match o.status {
        S::IterationBudgetSpent | S::TimeBudgetSpent | S::Cancelled if !unreachable => notes.push(format!(
            "not solved: {}; the closest pose reached is {:.3} mm from the goal. What may help: a larger budget (--max-iterations, --time-limit){}{feature}",
            o.status, o.closest_distance, more_pushers()
        )),
        S::NoUsablePusher => notes.push(format!(
            "no pusher can be used: every one is unbalanced or cannot rest on the feature (see the warnings). What may help{}",
            match more_pushers() {
                m if m.is_empty() => ": another feature".to_string(),
                m => m.replacen(", more", ": more", 1),
            }
        )),
        _ => {}
    }
    let switches = o.plan.pusher_switches();
    if o.status.is_solved() && switches > MANY_SWITCHES {
        // A run that spent its budget needs a larger one; one that stopped
        // because its rounds stopped finding fewer switches needs only to
        // go on.
        let spent = o.iterations >= settings.max_iterations || o.plan_time_s >= settings.time_limit;
        let what = if spent || settings.stop == Stop::Budget {
            format!(
                "a larger budget (e.g. --max-iterations {}, --time-limit {}) with `--stop budget`, which widens the search until the budget is spent",
                settings.max_iterations.saturating_mul(10),
                settings.time_limit * 10.0
            )
        } else {
            "`--stop budget`, which keeps widening the search until the budget (--max-iterations, --time-limit) is spent".to_string()
        };
        notes.push(format!(
            "this plan changes pusher {switches} times (at least {} needed), and each change costs the robot a lift, a turn and a descent. What may help: {what}{}{feature}",
            o.switch_lower_bound,
            more_pushers()
        ));
    }
    notes
}

/// How many faces of the object are no pusher of `task` but would be
/// usable ones (provided by the feature, gravity-balanced, tolerating the
/// orientation error) at the largest friction of its pushers: the
/// "more pushers" hint is printed only when there are some.
fn usable_new_faces(task: &Task) -> usize {
    let polygon = &task.object.polygon;
    let tol = 1e-6 * polygon.diameter();
    // The pushers' segments by their ends on a grid of cells `tol` wide: a
    // face is looked up among the pushers near its ends, not all of them.
    let cell = |p: [f64; 2]| ((p[0] / tol).floor() as i64, (p[1] / tol).floor() as i64);
    let mut by_end: std::collections::HashMap<(i64, i64), Vec<[[f64; 2]; 2]>> =
        std::collections::HashMap::new();
    for p in &task.pushers {
        if let [c0, c1] = p.contacts()[..] {
            by_end.entry(cell(c0)).or_default().push([c0, c1]);
            by_end.entry(cell(c1)).or_default().push([c1, c0]);
        }
    }
    let near = |p: [f64; 2], q: [f64; 2]| (p[0] - q[0]).hypot(p[1] - q[1]) <= tol;
    let is_pusher = |a: [f64; 2], b: [f64; 2]| {
        let (i, k) = cell(a);
        (i - 1..=i + 1).any(|x| {
            (k - 1..=k + 1).any(|z| {
                by_end
                    .get(&(x, z))
                    .is_some_and(|v| v.iter().any(|&[e, f]| near(e, a) && near(f, b)))
            })
        })
    };
    let mu = task
        .pushers
        .iter()
        .map(|p| p.friction())
        .fold(0.0, f64::max);
    if mu <= 0.0 {
        return 0;
    }
    let scale = task.metric().length;
    let mut with = task.clone();
    let before = with.pushers.len();
    for (k, (a, b)) in fixtureless::io::task_file::auto::faces(polygon)
        .into_iter()
        .enumerate()
    {
        if is_pusher(a, b) {
            continue;
        }
        if let Ok(p) = fixtureless::contact::Pusher::line(format!("face-{k}"), a, b, mu, scale) {
            with.pushers.push(p);
        }
    }
    // Only the new faces are tried (each check looks at every edge).
    let feature = with.feature();
    (before..with.pushers.len())
        .filter(|&j| with.is_usable(j, &feature))
        .count()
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

/// Seconds of robot motion of a solved plan, approach and transfers
/// included, as `execute` would move it against the task's ledge with its
/// default speeds; `None` when unsolved or when it cannot be executed
/// there (`execute` says why).
pub fn robot_time(task: &Task, o: &PlannerOutcome) -> Option<f64> {
    if !o.status.is_solved() || o.plan.steps.is_empty() {
        return None;
    }
    let settings = fixtureless::execute::ExecuteSettings::default();
    let motion = fixtureless::execute::execute(task, &o.plan, task.feature(), &settings).ok()?;
    motion.waypoints.last().map(|w| w.t)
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
        match (o.plan.parameters, o.plan.uncertainty) {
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
    if let Some(t) = robot_time(task, o) {
        let d = fixtureless::execute::ExecuteSettings::default();
        let _ = writeln!(
            s,
            "robot time {t:.1} s (`execute`'s default speeds: {} mm/s, {}°/s, {} mm clearance; pushes, lifts, turns and descents)",
            d.linear_speed, d.angular_speed, d.clearance
        );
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
