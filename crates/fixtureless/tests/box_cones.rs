//! Box cones: pushes that stick for every mass, grasp force and finger
//! friction of the task's `[uncertainty]` box, with every pusher the ledge
//! provides, balanced or not. Eq. (7) is affine in `(μ_c N, m)` for a fixed
//! twist, so the box's four corners decide it; these tests check that
//! against random parameters inside the box, and that box plans exist where
//! no robust plan can.

use fixtureless::dynamics::PhysicalParameters;
use fixtureless::execute::{execute, ExecuteSettings};
use fixtureless::io::{LoadedTask, PlanFile};
use fixtureless::model::{box_carry_margin, GravityOrientation, MotionValidator, Propagation};
use fixtureless::planner::{PlannerStatus, TrrtStar};
use fixtureless::verify::verify;
use rand::{Rng, SeedableRng};

/// A box the grasp can carry the hard tasks' starts through: at its
/// heaviest, weakest corner the pads hold the weight and its torque
/// (docs/design.md §7); a weaker one is refused (see below).
const BOX: &str =
    "\n[uncertainty]\nmass = [0.05, 0.15]\ngrasp_force = [15, 25]\nfinger_friction = [0.7, 0.9]\n";
/// The example box: at 0.2 kg, 10 N and μ_c 0.4 the grasp alone
/// cannot carry either task's start to the ledge.
const WEAK_BOX: &str =
    "\n[uncertainty]\nmass = [0.05, 0.2]\ngrasp_force = [10, 20]\nfinger_friction = [0.4, 0.8]\n";

fn hard(name: &str, extra: &str) -> LoadedTask {
    let path = format!("{}/tasks/hard/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(path).unwrap() + extra;
    LoadedTask::from_toml_str(&text, &format!("{name}.toml")).unwrap()
}

fn solve(
    loaded: &LoadedTask,
    seed: u64,
    propagation: Propagation,
) -> fixtureless::planner::PlannerOutcome {
    let mut s = loaded.settings.clone();
    s.seed = seed;
    s.propagation = propagation;
    s.time_limit = 600.0; // the iteration budget decides: the same on any machine
    TrrtStar::new(loaded.task.clone(), s).unwrap().solve()
}

#[test]
fn the_l_bracket_has_a_box_plan_where_no_robust_plan_exists() {
    let t = hard("l-bracket", BOX);
    assert_eq!(
        solve(&t, 1, Propagation::RobustCones).status,
        PlannerStatus::GoalUnreachable
    );
    let out = solve(&t, 1, Propagation::BoxCones);
    assert!(out.status.is_solved(), "{}", out.status);
    let plan = &out.plan;
    assert_eq!(plan.propagation(), Propagation::BoxCones);
    assert!(
        verify(&t.task, plan).ok(),
        "{:?}",
        verify(&t.task, plan).faults
    );
    // It pushes with faces that cannot balance gravity alone.
    assert!(plan
        .steps
        .iter()
        .any(|s| !t.task.balance(s.pusher).balanced));
    execute(
        &fixtureless::verify::verified(&t.task, plan.clone()).unwrap(),
        &ExecuteSettings::default(),
    )
    .unwrap();
}

#[test]
fn the_u_channels_box_plan_has_at_most_half_the_robust_switches() {
    let t = hard("u-channel", BOX);
    let robust = solve(&t, 3, Propagation::RobustCones);
    let boxed = solve(&t, 3, Propagation::BoxCones);
    assert!(robust.status.is_solved() && boxed.status.is_solved());
    let (r, b) = (robust.plan.pusher_switches(), boxed.plan.pusher_switches());
    assert!(2 * b <= r, "box {b} switches against robust {r}");
    assert!(verify(&t.task, &boxed.plan).ok());
}

#[test]
fn every_step_holds_inside_the_box_where_the_corners_say_so() {
    let t = hard("l-bracket", BOX);
    let out = solve(&t, 1, Propagation::BoxCones);
    let b = t.task.uncertainty.parameter_box().unwrap();
    let v = MotionValidator::new(&t.task);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let mut checked = 0;
    for st in &out.plan.steps {
        let p = &t.task.pushers[st.pusher];
        for f in [0.0, 0.5, 1.0] {
            for corner in b.corners() {
                let m = v.push_margin_at(
                    st.from,
                    st.twist,
                    f,
                    p,
                    corner,
                    GravityOrientation::Balancing,
                );
                assert!(m >= -1e-9, "a corner slips: {m}");
            }
            for _ in 0..20 {
                let params = PhysicalParameters {
                    mass: rng.gen_range(b.mass[0]..=b.mass[1]),
                    grasp_force: rng.gen_range(b.grasp_force[0]..=b.grasp_force[1]),
                    finger_friction: rng.gen_range(b.finger_friction[0]..=b.finger_friction[1]),
                };
                let m = v.push_margin_at(
                    st.from,
                    st.twist,
                    f,
                    p,
                    params,
                    GravityOrientation::Balancing,
                );
                assert!(m >= -1e-9, "inside the box it slips: {m} at {params:?}");
                checked += 1;
            }
        }
    }
    assert!(checked >= 60);
}

#[test]
fn box_cones_need_the_whole_box_and_plans_record_it() {
    let partial = "\n[uncertainty]\nmass = [0.05, 0.2]\nfinger_friction = [0.4, 0.8]\n";
    let t = hard("l-bracket", partial);
    let mut s = t.settings.clone();
    s.propagation = Propagation::BoxCones;
    let e = TrrtStar::new(t.task.clone(), s).unwrap_err();
    assert_eq!(e.field(), "uncertainty.grasp_force", "{e}");
    let e = LoadedTask::from_toml_str(
        &(std::fs::read_to_string(format!(
            "{}/tasks/hard/l-bracket.toml",
            env!("CARGO_MANIFEST_DIR")
        ))
        .unwrap()
            + "\n[uncertainty]\nmass = [0.2, 0.05]\n"),
        "x.toml",
    )
    .unwrap_err();
    assert_eq!(e.field(), "uncertainty.mass");

    // The plan file records the propagation and the box; verify holds the
    // plan to the task's box.
    let t = hard("l-bracket", BOX);
    let out = solve(&t, 1, Propagation::BoxCones);
    let file = PlanFile::from_outcome(&t.task, 1, &out);
    let json = file.to_json();
    assert!(json.contains("\"propagation\": \"box-cones\"") && json.contains("\"uncertainty\""));
    let back = PlanFile::from_json(&json, "p.json").unwrap();
    assert_eq!(back, file);
    assert!(back.verify(&t.task).ok());
    let mut narrow = back.clone();
    narrow.uncertainty.as_mut().unwrap().mass = [0.05, 0.1];
    assert!(narrow
        .verify(&t.task)
        .faults
        .iter()
        .any(|f| f.contains("does not cover")));
    let mut none = back.clone();
    none.uncertainty = None;
    assert!(none
        .verify(&t.task)
        .faults
        .iter()
        .any(|f| f.contains("records no uncertainty")));
    // A task without a box cannot certify it.
    let plain = hard("l-bracket", "");
    assert!(back
        .verify(&plain.task)
        .faults
        .iter()
        .any(|f| f.contains("gives no uncertainty.mass")));
}

#[test]
fn a_box_plan_sweeps_clean_at_its_corners() {
    use fixtureless::sweep::{sweep, SweepGrid};
    let t = hard("l-bracket", BOX);
    let out = solve(&t, 1, Propagation::BoxCones);
    let b = t.task.uncertainty.parameter_box().unwrap();
    let corners = SweepGrid {
        mass: b.mass.to_vec(),
        grasp_force: b.grasp_force.to_vec(),
        finger_friction: b.finger_friction.to_vec(),
    };
    let report = sweep(
        &fixtureless::verify::verified(&t.task, out.plan.clone()).unwrap(),
        &corners,
    )
    .unwrap();
    assert_eq!(report.slipping_pairs, 0, "{report:?}");
    // The default grid of a box plan: the corners and just outside.
    let g = SweepGrid::around_box(&b);
    assert_eq!(g.grasp_force, vec![12.0, 15.0, 25.0, 31.25]);
    assert_eq!(g.mass.len(), 4);
    assert!((g.mass[0] - 0.04).abs() < 1e-12 && (g.mass[3] - 0.1875).abs() < 1e-12);
}

#[test]
fn a_box_the_grasp_cannot_carry_through_the_approach_is_refused_with_the_reach_needed() {
    for name in ["l-bracket", "u-channel"] {
        let t = hard(name, WEAK_BOX);
        let mut s = t.settings.clone();
        s.propagation = Propagation::BoxCones;
        let e = TrrtStar::new(t.task.clone(), s).unwrap_err();
        assert_eq!(e.field(), "uncertainty", "{e}");
        let msg = e.to_string();
        assert!(
            msg.contains("cannot carry the object at its start")
                && msg.contains("would have to be within"),
            "{msg}"
        );
    }
}

#[test]
fn every_transfer_of_a_box_plan_is_carried_at_the_boxs_worst() {
    for (name, seed) in [("l-bracket", 1), ("u-channel", 3)] {
        let t = hard(name, BOX);
        let out = solve(&t, seed, Propagation::BoxCones);
        assert!(out.status.is_solved());
        let b = t.task.uncertainty.parameter_box().unwrap();
        let steps = &out.plan.steps;
        assert!(box_carry_margin(&t.task, &b, t.task.start) >= 0.0);
        let mut switches = 0;
        for w in steps.windows(2) {
            if w[0].pusher != w[1].pusher {
                switches += 1;
                let m = box_carry_margin(&t.task, &b, w[1].from);
                assert!(
                    m >= 0.0,
                    "{name}: a transfer at {:?} is not carried ({m})",
                    w[1].from
                );
            }
        }
        assert!(switches >= 1);
    }
    // `verify` checks the same: the plan re-labelled as holding over the
    // weak box, against a task with that box, fails at its approach.
    let t = hard("l-bracket", BOX);
    let out = solve(&t, 1, Propagation::BoxCones);
    let mut file = PlanFile::from_outcome(&t.task, 1, &out);
    let u = file.uncertainty.as_mut().unwrap();
    (u.mass, u.grasp_force, u.finger_friction) = ([0.05, 0.2], [10.0, 20.0], [0.4, 0.8]);
    let weak = hard("l-bracket", WEAK_BOX);
    let faults = file.verify(&weak.task).faults;
    assert!(
        faults.iter().any(
            |f| f.starts_with("step 1: the approach starts where the grasp alone cannot carry")
        ),
        "{faults:?}"
    );
}

/// Regression: two ways a box plan switched pushers where the grasp cannot
/// carry the box's worst corner, both seen on this family U-section (seed
/// 3, refused by `verify` at step 13): the push into a backward pose
/// switched onto its pusher there unchecked, and a goal node's path refused
/// when it was recorded was offered again, unchecked, after rewiring
/// (`Roadmap::refresh_best`). Every plan offered is now checked, however
/// it was found.
#[test]
fn every_box_plan_of_a_family_u_section_has_its_transfers_carried() {
    let text = fixtureless::examples::families::family_task(2, 30, None).unwrap() + BOX;
    let t = LoadedTask::from_toml_str(&text, "u-section-2-30.toml").unwrap();
    assert!(t.task.name.starts_with("u-section"), "{}", t.task.name);
    let mut solved = 0;
    for seed in 1..=5 {
        let out = solve(&t, seed, Propagation::BoxCones);
        if !out.status.is_solved() {
            continue;
        }
        solved += 1;
        let file = PlanFile::from_outcome(&t.task, seed, &out);
        let faults = file.verify(&t.task).faults;
        assert!(faults.is_empty(), "seed {seed}: {faults:?}");
    }
    assert!(solved >= 4, "{solved} of 5 seeds solved");
}

#[test]
fn a_recorded_box_widened_past_the_domain_is_no_certificate() {
    // The hidden suite's false certificate: a grasp force widened to
    // [15, 1e308] N overflowed eq. (7) to NaN margins, which `f64::min`
    // dropped, and the plan verified. A recorded box is range-checked
    // against the task file's domain, and a NaN margin fails.
    let t = hard("l-bracket", BOX);
    let out = solve(&t, 1, Propagation::BoxCones);
    let file = PlanFile::from_outcome(&t.task, 1, &out);
    assert!(file.verify(&t.task).ok());
    let tampered = |edit: &dyn Fn(&mut fixtureless::io::UncertaintyRecord)| {
        let mut f = file.clone();
        edit(f.uncertainty.as_mut().unwrap());
        f.verify(&t.task).faults
    };
    for faults in [
        tampered(&|u| u.grasp_force = [15.0, 1e308]),
        tampered(&|u| u.grasp_force = [15.0, f64::INFINITY]),
        tampered(&|u| u.mass = [0.0, 0.15]),
        tampered(&|u| u.finger_friction = [0.7, 1e300]),
    ] {
        assert!(
            faults
                .iter()
                .any(|f| f.contains("uncertainty box is not valid")),
            "{faults:?}"
        );
    }
    let reversed = tampered(&|u| u.grasp_force = [25.0, 15.0]);
    assert!(
        reversed.iter().any(|f| f.contains("low end above")),
        "{reversed:?}"
    );
    // Through the JSON a tool would write, too.
    let json = file.to_json().replace(
        "\"grasp_force\": [\n      15.0,\n      25.0\n    ]",
        "\"grasp_force\": [15.0, 1e308]",
    );
    assert!(json.contains("1e308"), "the edit must reach the file");
    let back = PlanFile::from_json(&json, "p.json").unwrap();
    assert!(!back.verify(&t.task).ok());
}
