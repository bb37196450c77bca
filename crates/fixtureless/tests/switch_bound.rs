//! The proven switch bound with the pad kept on the object (docs/design.md
//! §6, "a proven switch bound"): never above a plan the planner finds, on
//! parts of every family, and a plan that meets it ends the search. Tasks
//! are drawn from the seeded part families, never tuned for.

use fixtureless::examples::{family_task, Family};
use fixtureless::io::{LoadedTask, PlanFile};
use fixtureless::planner::{switch_lower_bound, PlannerSettings, Stop, TrrtStar};
use fixtureless::verify::verify;

fn family(seed: u64, index: u64, of: Option<Family>) -> LoadedTask {
    let text = family_task(seed, index, of).expect("the draw gives a task");
    LoadedTask::from_toml_str(&text, "family.toml").unwrap()
}

/// Settings that stop on iterations only: the same plan on any machine.
fn settings(loaded: &LoadedTask, stop: Stop, iterations: u64) -> PlannerSettings {
    let mut s = loaded.settings.clone();
    s.seed = 1;
    s.stop = stop;
    s.max_iterations = iterations;
    s.time_limit = 600.0;
    s
}

#[test]
fn the_bound_never_exceeds_a_plan_on_the_families() {
    // Two parts of each of the twelve families (draw 3, never planned for).
    let mut deep = 0;
    for index in 0..24 {
        let loaded = family(3, index, None);
        let t = &loaded.task;
        let bound = switch_lower_bound(t, &t.goal_region(), &t.usable_pushers());
        deep += usize::from(bound >= 2);
        let out = TrrtStar::new(t.clone(), settings(&loaded, Stop::Converged, 5_000))
            .unwrap()
            .solve();
        if !out.status.is_solved() {
            continue;
        }
        let report = verify(t, &out.plan);
        assert!(report.ok(), "{}: {:?}", t.name, report.faults);
        let switches = out.plan.pusher_switches();
        assert!(
            bound <= switches,
            "{}: bound {bound}, plan {switches}",
            t.name
        );
        // The outcome reports the bound, or the straight one where the plan
        // is within one switch of that.
        assert!(out.switch_lower_bound <= bound, "{}", t.name);
        assert!(
            out.switch_lower_bound == bound || switches <= out.switch_lower_bound + 1,
            "{}: reported {}, proven {bound}, plan {switches}",
            t.name,
            out.switch_lower_bound
        );
        // And its plan file carries a bound `verify` proves again.
        let file = PlanFile::from_outcome(t, 1, &out);
        assert!(
            file.verify(t).ok(),
            "{}: {:?}",
            t.name,
            file.verify(t).faults
        );
    }
    // The draw has parts whose pad must zig-zag: the bound is not only the
    // straight one there.
    assert!(deep >= 2, "{deep} parts with a bound of two or more");
}

#[test]
fn a_plan_that_meets_the_deeper_bound_ends_the_search() {
    // An I section (`bench --random 16 --random-seed 5 --family
    // i-section`, part 9): a plan of two switches, and the pad
    // needs three segments to cross its web; the straight bound says
    // nothing. Before the deeper bound, `stop = "budget"` spent all of it.
    let loaded = family(5, 9, Some(Family::ISection));
    let t = &loaded.task;
    assert_eq!(
        switch_lower_bound(t, &t.goal_region(), &t.usable_pushers()),
        2
    );
    let budget = 100_000;
    let out = TrrtStar::new(t.clone(), settings(&loaded, Stop::Budget, budget))
        .unwrap()
        .solve();
    assert!(out.status.is_solved());
    assert_eq!(out.plan.pusher_switches(), 2);
    assert_eq!(out.switch_lower_bound, 2);
    assert!(out.iterations < budget / 4, "{} iterations", out.iterations);
}
