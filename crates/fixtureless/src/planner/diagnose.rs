//! The planner's diagnosis of an outcome: why it is not solved or long, and
//! what may help (a larger budget, `stop = "budget"`, more pushers, another
//! feature), each hint printed only where it helps. The CLI prints these
//! as `note:` lines; Python returns them as `Plan.notes`.

use super::settings::PlannerSettings;
use super::status::PlannerOutcome;
use crate::contact::Pusher;
use crate::model::Task;

/// How the notes spell a setting: as the CLI's flags or as Python's
/// keywords.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Spelling {
    /// `--max-iterations N`, `--stop budget`.
    Flags,
    /// `max_iterations=N`, `stop="budget"`.
    Keywords,
}

impl Spelling {
    /// `key` (a `[planner]` setting) set to `value`.
    pub fn setting(self, key: &str, value: &str) -> String {
        match self {
            Spelling::Flags => format!("--{} {value}", key.replace('_', "-")),
            Spelling::Keywords if value.parse::<f64>().is_ok() || value.len() == 1 => {
                format!("{key}={value}")
            }
            Spelling::Keywords => format!("{key}=\"{value}\""),
        }
    }
}

/// Plans with more than this many pusher switches get a note.
const MANY_SWITCHES: usize = 3;

/// What the user should know about an outcome and what may help: a budget
/// that ran out, a plan with many switches (each a lift, a turn and a
/// descent on the robot), no usable pusher, a goal no usable pusher leads
/// to. `settings` are the ones the outcome was planned with (its budgets
/// and stopping rule); `spelling` writes the settings as the caller gives
/// them (`--max-iterations N` or `max_iterations=N`). Every note is one
/// that helps on a case where it is printed (the CLI's `tests/hints.rs`).
pub fn diagnose(
    task: &Task,
    settings: &PlannerSettings,
    o: &PlannerOutcome,
    spelling: Spelling,
) -> Vec<String> {
    use super::PlannerStatus as S;
    let set = |key: &str, value: &str| spelling.setting(key, value);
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
    // Left-out faces a narrower ledge would hold clear of its sides, and
    // balanced there (only the notes that print it pay for it).
    let clearing = || {
        (0..task.pushers.len())
            .filter(|&j| !task.is_usable(j))
            .filter_map(|j| crate::model::clearing_width(task, j))
            .filter(|(_, q)| {
                q.gravity_balance(task.object.center_of_mass, task.balance_tolerance())
                    .balanced
            })
            .count()
    };
    let feature = || {
        match (left_out, clearing()) {
        (0, _) => String::new(),
        (_, 0) => format!(
            ", or another feature ({left_out} of {} pushers cannot be used; see the warnings)",
            task.pushers.len()
        ),
        (_, k) => format!(
            ", or another feature ({left_out} of {} pushers cannot be used; see the warnings), or a narrower ledge (on it {k} of them would rest clear of its sides; `check` names the width)",
            task.pushers.len()
        ),
    }
    };
    let mut notes = Vec::new();
    // The cone bounds hold for robust plans only.
    let robust = o.plan.propagation() == crate::model::Propagation::RobustCones;
    let needs_switch = robust
        && !usable.is_empty()
        && super::switch_bound::switch_lower_bound(task, &task.goal_region(), &usable) > 0;
    let goal = task.goal_region();
    let unreachable =
        robust && !usable.is_empty() && !super::space::pad_can_reach(task, &goal, &usable);
    if !o.status.is_solved() && unreachable {
        // Which pushers left out would open the way, and why they are out.
        let mut in_use = vec![false; task.pushers.len()];
        usable.iter().for_each(|&j| in_use[j] = true);
        let helpers: Vec<String> = (0..task.pushers.len())
            .filter(|&j| !in_use[j])
            .filter(|&j| {
                let mut with = usable.clone();
                with.push(j);
                super::space::pad_can_reach(task, &goal, &with)
            })
            .map(|j| {
                let why = match crate::model::not_provided(task, j) {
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
            "not solved: {}; the closest pose reached is {:.3} mm from the goal. What may help: a larger budget ({}, {}){}{}",
            o.status, o.closest_distance, set("max_iterations", "N"), set("time_limit", "T"), more_pushers(), feature()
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
    // A plan with the proven fewest switches of these pushers gets none:
    // no budget can shorten it.
    if o.status.is_solved() && switches > MANY_SWITCHES && switches > o.switch_lower_bound {
        // A larger budget with `stop = "budget"`, whether or not this run
        // spent its own: since `"converged"` widens until four rounds in a
        // row find no fewer switches, going on to the same budget gave
        // fewer on none of the 96 family parts where it was printed (it
        // had on 4 of 11 when the rounds stopped after two); ten times the
        // budget did on one (docs/measured.md).
        let what = format!(
            "a larger budget (e.g. {}, {}) with `{}`, which widens the search until the budget is spent",
            set("max_iterations", &settings.max_iterations.saturating_mul(10).to_string()),
            set("time_limit", &(settings.time_limit * 10.0).to_string()),
            set("stop", "budget")
        );
        notes.push(format!(
            "this plan changes pusher {switches} times (at least {} needed), and each change costs the robot a lift, a turn and a descent. What may help: {what}{}{}",
            o.switch_lower_bound,
            more_pushers(),
            feature()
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
    for (k, (a, b)) in crate::geometry::faces(polygon).into_iter().enumerate() {
        if is_pusher(a, b) {
            continue;
        }
        if let Ok(p) = Pusher::line(format!("face-{k}"), a, b, mu, scale) {
            // One on every feature (a face the task already has on one
            // feature is skipped on all: a count, not a list).
            for f in 0..task.features.len() {
                with.pushers.push(p.clone().on_feature(f));
            }
        }
    }
    // A feature of no given width is as wide as the longest line pusher,
    // so the new faces widen it, as they would in the task the hint asks
    // for.
    let longest = with.pushers[before..]
        .iter()
        .map(Pusher::length)
        .fold(0.0, f64::max);
    for f in with.features.iter_mut().filter(|f| !f.width_given) {
        f.width = f.width.max(longest);
    }
    // Only the new faces are tried (each check looks at every edge).
    (before..with.pushers.len())
        .filter(|&j| with.is_usable(j))
        .count()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn settings_are_spelled_as_the_caller_gives_them() {
        assert_eq!(
            Spelling::Flags.setting("max_iterations", "N"),
            "--max-iterations N"
        );
        assert_eq!(Spelling::Flags.setting("stop", "budget"), "--stop budget");
        assert_eq!(
            Spelling::Keywords.setting("max_iterations", "5000"),
            "max_iterations=5000"
        );
        assert_eq!(
            Spelling::Keywords.setting("time_limit", "T"),
            "time_limit=T"
        );
        assert_eq!(
            Spelling::Keywords.setting("stop", "budget"),
            "stop=\"budget\""
        );
    }

    #[test]
    fn a_proven_minimal_plan_has_nothing_to_say_and_a_long_one_names_stop_budget() {
        let l = crate::examples::EXAMPLES[2].load().unwrap();
        let out = super::super::TrrtStar::new(l.task.clone(), l.settings.clone())
            .unwrap()
            .solve();
        assert!(diagnose(&l.task, &l.settings, &out, Spelling::Flags).is_empty());
        let u = crate::io::LoadedTask::from_toml_str(
            crate::examples::built_in("u-channel").unwrap(),
            "u",
        )
        .unwrap();
        let mut s = u.settings.clone();
        s.time_limit = 600.0; // the iteration budget decides
        let out = super::super::TrrtStar::new(u.task.clone(), s.clone())
            .unwrap()
            .solve();
        assert!(out.plan.pusher_switches() > 3);
        let notes = diagnose(&u.task, &s, &out, Spelling::Keywords);
        assert!(
            notes.iter().any(|n| n.contains("stop=\"budget\"")),
            "{notes:?}"
        );
    }
}
