//! The fewest-switch search over segments and its stopping rules
//! (docs/design.md §6): curved single-pusher paths where straight pushes
//! need a switch, a switch count that never rises with the budget under
//! `stop = "budget"`, the first plan under `"first"`, the proven bound in
//! every outcome and the plan file's check of it, the bound with the pad
//! kept on the object never above a plan. Tasks are drawn from the
//! seeded part families, never tuned for.

use fixtureless::examples::{family_task, Family};
use fixtureless::io::{LoadedTask, PlanFile};
use fixtureless::planner::{switch_lower_bound, PlannerSettings, PlannerStatus, Stop, TrrtStar};
use fixtureless::verify::verify;

fn family(index: u64) -> LoadedTask {
    let text = family_task(1, index, None).expect("the draw gives a task");
    LoadedTask::from_toml_str(&text, "family.toml").unwrap()
}

/// Settings that stop on iterations only: the same plan on any machine.
fn settings(loaded: &LoadedTask, seed: u64, stop: Stop, iterations: u64) -> PlannerSettings {
    let mut s = loaded.settings.clone();
    s.seed = seed;
    s.stop = stop;
    s.max_iterations = iterations;
    s.time_limit = 600.0;
    s
}

fn solve(loaded: &LoadedTask, s: PlannerSettings) -> fixtureless::planner::PlannerOutcome {
    let out = TrrtStar::new(loaded.task.clone(), s).unwrap().solve();
    if out.status.is_solved() {
        let report = verify(&loaded.task, &out.plan);
        assert!(report.ok(), "{}: {:?}", loaded.task.name, report.faults);
    }
    out
}

#[test]
fn a_curved_segment_needs_no_switch_where_straight_pushes_needed_one() {
    // Before segments, the long-push search returned 1 switch on these
    // (a Z section turned 35°, a slotted block turned −61°; seed 1): no
    // straight push of one pusher reaches their goals, but a path of
    // several pushes with one pusher does. They were found on the full
    // cones (cone margin 0). (A key turned −64° was a third; since the last
    // push may end anywhere within the goal's tolerances, one straight
    // push reaches its goal.)
    for index in [5, 46] {
        let loaded = family(index);
        let mut s = settings(&loaded, 1, Stop::Converged, 20_000);
        s.cone_margin = 0.0;
        let out = solve(&loaded, s);
        assert_eq!(out.status, PlannerStatus::Solved, "{}", loaded.task.name);
        assert_eq!(out.plan.pusher_switches(), 0, "{}", loaded.task.name);
        assert!(out.plan.steps.len() >= 2, "{}", loaded.task.name);
    }
}

#[test]
fn a_segment_grows_for_more_than_three_rounds() {
    // A notched block of the families (`bench --random 8 --random-seed 9
    // --family notched`, part 7) whose regrasp is one segment of five
    // pushes of one face: with three rounds per layer continuing each
    // kept pose with its own pusher, the search returned 1 switch on every
    // seed 1-6; with six, 0 on every one of them.
    let text = family_task(9, 7, Some(fixtureless::examples::Family::Notched)).unwrap();
    let loaded = LoadedTask::from_toml_str(&text, "notched.toml").unwrap();
    for seed in 1..=3 {
        let out = solve(&loaded, settings(&loaded, seed, Stop::Converged, 20_000));
        assert_eq!(out.status, PlannerStatus::Solved, "seed {seed}");
        assert_eq!(out.plan.pusher_switches(), 0, "seed {seed}");
        assert!(
            out.plan.steps.len() >= 4,
            "seed {seed}: {} pushes",
            out.plan.steps.len()
        );
    }
}

#[test]
fn converged_widens_past_two_rounds_that_found_no_fewer_switches() {
    // An L section of the families (`bench --random 48 --random-seed 7`,
    // part 40): the second and third rounds find no fewer switches than
    // the first, and a wider one later finds a plan of 2. Stopping after
    // two such rounds returned 10 and 6 switches on seeds 2 and 3; after
    // four, 2 on both.
    let text = family_task(7, 40, None).unwrap();
    let loaded = LoadedTask::from_toml_str(&text, "l-section.toml").unwrap();
    assert!(
        loaded.task.name.starts_with("l-section"),
        "{}",
        loaded.task.name
    );
    for seed in 2..=3 {
        let out = solve(&loaded, settings(&loaded, seed, Stop::Converged, 20_000));
        assert_eq!(out.status, PlannerStatus::Solved, "seed {seed}");
        assert!(
            out.plan.pusher_switches() <= 3,
            "seed {seed}: {} switches",
            out.plan.pusher_switches()
        );
    }
}

#[test]
fn the_translation_layers_find_a_plan_the_beam_missed() {
    // A notched block of the families (`bench --random 8 --random-seed 9
    // --family notched`, part 5): the rounds' beam returned 3 switches on
    // seeds 1-3; the exhaustive layers of pure translations (at the
    // start's grasp angle) find 1: two pushes that keep the angle, and a
    // last one into the goal.
    let text = family_task(9, 5, Some(fixtureless::examples::Family::Notched)).unwrap();
    let loaded = LoadedTask::from_toml_str(&text, "notched.toml").unwrap();
    for seed in 1..=3 {
        let out = solve(&loaded, settings(&loaded, seed, Stop::Converged, 20_000));
        assert_eq!(out.status, PlannerStatus::Solved, "seed {seed}");
        assert!(out.plan.pusher_switches() <= 1, "seed {seed}");
        let steps = &out.plan.steps;
        let translations = steps.iter().filter(|s| s.twist.omega == 0.0).count();
        assert!(
            translations >= 2,
            "seed {seed}: {translations} translations"
        );
    }
}

#[test]
fn more_budget_never_gives_more_switches_under_stop_budget() {
    // A gear, a U section and an I section, whose default plans are above
    // the proven bound.
    for index in [1, 30, 31] {
        let loaded = family(index);
        let mut last = usize::MAX;
        for iterations in [500, 2_000, 8_000] {
            let out = solve(&loaded, settings(&loaded, 2, Stop::Budget, iterations));
            if !out.status.is_solved() {
                assert_eq!(last, usize::MAX, "{} lost its plan", loaded.task.name);
                continue;
            }
            let k = out.plan.pusher_switches();
            assert!(
                k <= last,
                "{}: {k} switches at {iterations} iterations, {last} with fewer",
                loaded.task.name
            );
            last = k;
        }
        assert!(last < usize::MAX, "{}", loaded.task.name);
    }
}

#[test]
fn the_budget_buys_fewer_switches_than_the_first_plan() {
    let loaded = family(30); // a U section
    let first = solve(&loaded, settings(&loaded, 1, Stop::First, 20_000));
    let converged = solve(&loaded, settings(&loaded, 1, Stop::Converged, 20_000));
    let budget = solve(&loaded, settings(&loaded, 1, Stop::Budget, 20_000));
    let k = |o: &fixtureless::planner::PlannerOutcome| o.plan.pusher_switches();
    assert!(first.iterations <= converged.iterations);
    assert!(k(&converged) <= k(&first));
    assert!(k(&budget) <= k(&converged));
    assert!(
        k(&budget) < k(&first),
        "first {}, budget {}",
        k(&first),
        k(&budget)
    );
}

#[test]
fn converged_widens_while_the_rounds_find_fewer_switches() {
    // A U section and a slotted block whose first round's plan is far
    // above the bound: before `"converged"` widened, it kept that plan
    // (12 and 41 switches at seed 1; 6 and 21 after).
    for index in [30, 34] {
        let loaded = family(index);
        let first = solve(&loaded, settings(&loaded, 1, Stop::First, 20_000));
        let converged = solve(&loaded, settings(&loaded, 1, Stop::Converged, 20_000));
        let (kf, kc) = (
            first.plan.pusher_switches(),
            converged.plan.pusher_switches(),
        );
        assert!(
            5 * kc <= 3 * kf,
            "{}: first {kf}, converged {kc}",
            loaded.task.name
        );
    }
}

#[test]
fn a_proven_minimum_ends_the_run_under_every_stop() {
    let t = fixtureless::examples::EXAMPLES[2].load().unwrap();
    for stop in [Stop::First, Stop::Converged, Stop::Budget] {
        let out = solve(&t, settings(&t, 1, stop, 20_000));
        assert_eq!(out.switch_lower_bound, 1);
        assert_eq!(out.plan.pusher_switches(), 1, "{stop:?}");
        // Nowhere near the budget: one switch is proven to be needed.
        assert!(out.iterations < 1_000, "{stop:?}: {}", out.iterations);
    }
}

#[test]
fn a_plan_file_cannot_claim_a_bound_that_is_not_proven() {
    let t = fixtureless::examples::EXAMPLES[2].load().unwrap();
    let out = solve(&t, settings(&t, 1, Stop::Converged, 20_000));
    let mut file = PlanFile::from_outcome(&t.task, 1, &out);
    assert_eq!(file.switch_lower_bound, Some(1));
    assert!(file.verify(&t.task).ok());
    file.switch_lower_bound = Some(2);
    let faults = file.verify(&t.task).faults;
    assert!(
        faults.iter().any(|f| f.contains("only 1 can be proven")),
        "{faults:?}"
    );
    // The square's offset needs no switch: a bound of 1 is false.
    let sq = fixtureless::examples::EXAMPLES[0].load().unwrap();
    let out = solve(&sq, settings(&sq, 1, Stop::Converged, 20_000));
    let mut file = PlanFile::from_outcome(&sq.task, 1, &out);
    file.switch_lower_bound = Some(1);
    let faults = file.verify(&sq.task).faults;
    assert!(
        faults.iter().any(|f| f.contains("only 0 can be proven")),
        "{faults:?}"
    );
}

#[test]
fn box_cones_plan_through_the_fewest_switch_search() {
    // T-RRT*'s sampled unit steps alone gave 5 switches on both (seed 1,
    // 20,000 iterations, 1.4–1.8 s); the segments search finds 1 and 4.
    let uncertainty =
        "\n[uncertainty]\nmass = [0.05, 0.15]\ngrasp_force = [15, 25]\nfinger_friction = [0.7, 0.9]\n";
    for (name, most) in [("l-bracket", 2), ("u-channel", 4)] {
        let path = format!("{}/tasks/hard/{name}.toml", env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(path).unwrap() + uncertainty;
        let loaded = LoadedTask::from_toml_str(&text, "box.toml").unwrap();
        let mut s = settings(&loaded, 1, Stop::Converged, 20_000);
        s.propagation = fixtureless::planner::Propagation::BoxCones;
        let out = solve(&loaded, s);
        assert_eq!(out.status, PlannerStatus::Solved, "{name}");
        let k = out.plan.pusher_switches();
        assert!(k <= most, "{name}: {k} switches");
        assert!(
            out.iterations < 5_000,
            "{name}: {} iterations",
            out.iterations
        );
    }
}

#[test]
fn the_robot_time_objective_picks_a_faster_plan() {
    // The 24-gon, once the case here (37.9 s by switches), now gets its
    // fastest plan under either objective: a single push into the goal's
    // tolerances.
    let path = format!(
        "{}/tasks/hard/rectangle-low-friction.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let loaded = LoadedTask::load(std::path::Path::new(&path)).unwrap();
    let seconds = |objective| {
        let mut s = settings(&loaded, 1, Stop::Converged, 20_000);
        s.objective = objective;
        let out = solve(&loaded, s);
        assert!(out.status.is_solved());
        let settings = fixtureless::execute::ExecuteSettings::default();
        let m = fixtureless::execute::execute(
            &fixtureless::verify::verified(&loaded.task, out.plan.clone()).unwrap(),
            &settings,
        )
        .unwrap();
        m.waypoints.last().unwrap().t
    };
    let by_switches = seconds(fixtureless::planner::Objective::Switches);
    let by_time = seconds(fixtureless::planner::Objective::RobotTime);
    // Seed 1: 39.3 s by switches, 37.7 s by robot time.
    assert!(
        by_time < by_switches - 1.0,
        "{by_time} s, {by_switches} s by switches"
    );
}

#[test]
fn a_z_section_flange_to_flange_is_solved_at_defaults() {
    // Only its two outer flange faces are usable, so the pad zig-zags
    // along each flange: 74 switches, past the 64 layers the search once
    // gave up at (then unsolved by every mode).
    // Its web faces fit the default ledge exactly, a flange flush beside
    // it: `side_clearance = 0` keeps them, as the planner this guards
    // had them (with the default 1 mm clearance the part takes 75
    // switches on seed 1, docs/measured.md).
    let text = family_task(2, 17, None)
        .unwrap()
        .replace("[task]", "[feature]\nside_clearance = 0\n[task]");
    let loaded = LoadedTask::from_toml_str(&text, "z.toml").unwrap();
    assert!(loaded.task.name.starts_with("z-section"));
    let out = solve(&loaded, settings(&loaded, 1, Stop::Converged, 20_000));
    assert_eq!(out.status, PlannerStatus::Solved);
    // The pad slides along a 1.9 mm corridor of the lower flange: with
    // pushes that also turn the object, each leg was followed by one that
    // turned it back (69 switches on seed 1); the wider rounds' pure
    // translations slide it from wall to wall at a fixed angle.
    let switches = out.plan.pusher_switches();
    assert!(switches <= 40, "{switches} switches");
}

#[test]
fn a_goal_one_push_reaches_within_its_tolerances_needs_no_switch() {
    // A slotted plate (family seed 2, part 46) turned 22°: no push of one
    // pusher ends on the goal pose; one push ends within the tolerances.
    // (The case was a key, family seed 2, part 3, whose one push rested on
    // a face that fitted the default ledge exactly, the key's head flush
    // beside it: not provided since the features' side clearance.)
    let text = family_task(2, 46, None).unwrap();
    let loaded = LoadedTask::from_toml_str(&text, "slotted.toml").unwrap();
    for seed in [1, 3] {
        let out = solve(&loaded, settings(&loaded, seed, Stop::Converged, 20_000));
        assert_eq!(out.status, PlannerStatus::Solved);
        assert_eq!(out.plan.pusher_switches(), 0, "seed {seed}");
        assert_eq!(out.plan.steps.len(), 1, "seed {seed}");
        let end = out.plan.steps[0].to;
        assert_ne!(
            end, loaded.task.goal,
            "seed {seed}: ends within the tolerances, not on the goal"
        );
    }
}

#[test]
fn ranking_by_the_segments_to_go_finds_plans_with_fewer_switches() {
    // The beam's third ranking counts the segments the pad still needs
    // (`planner/pad_links.rs`). Without it, seed 1 gave a nut of the
    // families (`bench --random 48 --random-seed 7`, part 12) 2 switches
    // and a U section (part 18) 9; with it 1 and 7.
    for (index, most) in [(12, 1), (18, 7)] {
        let text = family_task(7, index, None).unwrap();
        let loaded = LoadedTask::from_toml_str(&text, "family.toml").unwrap();
        let s = settings(&loaded, 1, Stop::Converged, loaded.settings.max_iterations);
        let out = solve(&loaded, s);
        assert!(out.status.is_solved(), "{}", loaded.task.name);
        let switches = out.plan.pusher_switches();
        assert!(
            switches <= most,
            "{}: {switches} switches",
            loaded.task.name
        );
    }
}

/// Part `index` of draw `seed` (of one family, or of each in turn).
fn family_of(seed: u64, index: u64, of: Option<Family>) -> LoadedTask {
    let text = family_task(seed, index, of).expect("the draw gives a task");
    LoadedTask::from_toml_str(&text, "family.toml").unwrap()
}

// The proven switch bound with the pad kept on the object (docs/design.md
// §6, "a proven switch bound"): never above a plan the planner finds, on
// parts of every family, and a plan that meets it ends the search.

#[test]
fn the_bound_never_exceeds_a_plan_on_the_families() {
    // Two parts of each of the twelve families (draw 3, never planned for).
    let mut deep = 0;
    for index in 0..24 {
        let loaded = family_of(3, index, None);
        let t = &loaded.task;
        let bound = switch_lower_bound(t, &t.goal_region(), &t.usable_pushers());
        deep += usize::from(bound >= 2);
        let out = TrrtStar::new(t.clone(), settings(&loaded, 1, Stop::Converged, 5_000))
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
    let loaded = family_of(5, 9, Some(Family::ISection));
    let t = &loaded.task;
    assert_eq!(
        switch_lower_bound(t, &t.goal_region(), &t.usable_pushers()),
        2
    );
    let budget = 100_000;
    let out = TrrtStar::new(t.clone(), settings(&loaded, 1, Stop::Budget, budget))
        .unwrap()
        .solve();
    assert!(out.status.is_solved());
    assert_eq!(out.plan.pusher_switches(), 2);
    assert_eq!(out.switch_lower_bound, 2);
    assert!(out.iterations < budget / 4, "{} iterations", out.iterations);
}

#[test]
fn a_zig_zag_down_a_notch_drops_as_steeply_as_the_wedge_edges_let_it() {
    // A notched block of the held-out draw (`bench --random 48
    // --random-seed 2`, part 45): the pad zig-zags down the notch in pure
    // translations, two faces in turn, each leg dropping as much as its
    // cone's translation wedge lets it. Along the wedge's edges pulled in
    // as far as the generators are (12 %), 6 switches on every seed; just
    // inside them, 4, which the pad's own bound proves the fewest.
    let loaded = family_of(2, 45, None);
    assert_eq!(loaded.task.name, "notched-2-45");
    let t = &loaded.task;
    let iterations = loaded.settings.max_iterations;
    let out = TrrtStar::new(t.clone(), settings(&loaded, 1, Stop::Converged, iterations))
        .unwrap()
        .solve();
    assert!(out.status.is_solved());
    assert!(verify(t, &out.plan).ok());
    assert_eq!(out.plan.pusher_switches(), 4);
    assert_eq!(out.switch_lower_bound, 4);
}
