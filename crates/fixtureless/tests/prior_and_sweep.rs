//! The prior planners' propagation (sampled dynamics) beside the robust
//! cones, and the robustness sweep that tells them apart.

use fixtureless::examples::EXAMPLES;
use fixtureless::io::PlanFile;
use fixtureless::model::Task;
use fixtureless::planner::{PlannerSettings, PlannerStatus, Propagation, TrrtStar};
use fixtureless::sweep::{SweepGrid, SweepReport};

/// Sweeps a plan file (verified against its task).
fn sweep(task: &Task, file: &PlanFile, grid: &SweepGrid) -> Result<SweepReport, String> {
    let plan = file
        .verified(task, "plan.json")
        .map_err(|e| e.to_string())?;
    fixtureless::sweep::sweep(&plan, grid).map_err(|e| e.to_string())
}

/// Verifies a plan file against its task.
fn verify(task: &Task, file: &PlanFile) -> fixtureless::verify::VerifyReport {
    file.verify(task)
}

/// Parses a task file's text.
fn load(text: &str, name: &str) -> (Task, PlannerSettings) {
    let l =
        fixtureless::io::LoadedTask::from_toml_str(text, name).unwrap_or_else(|e| panic!("{e}"));
    (l.task, l.settings)
}

fn settings(task: &Task, seed: u64, propagation: Propagation) -> PlannerSettings {
    let mut s = EXAMPLES
        .iter()
        .find(|e| e.file == task.source)
        .map(|e| e.settings().unwrap())
        .unwrap_or_default();
    s.seed = seed;
    s.time_limit = 600.0;
    s.propagation = propagation;
    s
}

fn plan(task: &Task, seed: u64, propagation: Propagation) -> PlanFile {
    let out = TrrtStar::new(task.clone(), settings(task, seed, propagation))
        .unwrap()
        .solve();
    PlanFile::from_outcome(task, seed, &out)
}

#[test]
fn sampled_dynamics_plans_are_deterministic_and_verify_under_their_parameters() {
    for ex in EXAMPLES {
        let task = ex.task().unwrap();
        for seed in [1, 2, 3] {
            let mut a = plan(&task, seed, Propagation::SampledDynamics);
            let mut b = plan(&task, seed, Propagation::SampledDynamics);
            a.stats.plan_time_s = 0.0;
            b.stats.plan_time_s = 0.0;
            assert_eq!(a.to_json(), b.to_json(), "{} seed {seed}", ex.file);
            if !a.solved {
                continue;
            }
            assert_eq!(a.propagation, Some(Propagation::SampledDynamics));
            let p = a.parameters.unwrap();
            assert_eq!(Some(p.mass), task.object.mass);
            assert_eq!(Some(p.grasp_force), task.fingers.grasp_force);
            assert_eq!(Some(p.finger_friction), task.fingers.friction);
            let report = verify(&task, &a);
            assert!(report.ok(), "{} seed {seed}: {:?}", ex.file, report.faults);
        }
    }
}

#[test]
fn sampled_dynamics_solves_most_seeds() {
    for ex in EXAMPLES {
        let task = ex.task().unwrap();
        let solved = (1..=20)
            .filter(|&s| plan(&task, s, Propagation::SampledDynamics).solved)
            .count();
        assert!(solved >= 15, "{}: {solved}/20", ex.file);
    }
}

#[test]
fn robust_plans_carry_no_propagation_fields() {
    let task = EXAMPLES[0].task().unwrap();
    let p = plan(&task, 1, Propagation::RobustCones);
    let json = p.to_json();
    assert!(!json.contains("propagation") && !json.contains("parameters"));
}

#[test]
fn a_sampled_plan_is_not_a_robust_plan() {
    // Read as a robust plan (its propagation field dropped), a sampled plan
    // leaves the robust cones somewhere: it relied on the parameters.
    let mut found = false;
    for ex in EXAMPLES {
        let task = ex.task().unwrap();
        // T-RRT*'s sampled unit steps (the fewest-switch search draws its
        // directions from the robust cones, so its plans may stay in them).
        let mut s = settings(&task, 1, Propagation::SampledDynamics);
        s.direct_connection = false;
        let out = TrrtStar::new(task.clone(), s).unwrap().solve();
        let mut p = PlanFile::from_outcome(&task, 1, &out);
        if !p.solved {
            continue;
        }
        p.propagation = None;
        p.parameters = None;
        if verify(&task, &p)
            .faults
            .iter()
            .any(|f| f.contains("robust motion cone"))
        {
            found = true;
        }
    }
    assert!(found);
}

#[test]
fn sampled_mode_refuses_a_task_without_mass() {
    let text = EXAMPLES[0].toml.replace("mass = 0.202", "");
    let (task, _) = load(&text, "no-mass.toml");
    let err = TrrtStar::new(
        task.clone(),
        settings(&task, 1, Propagation::SampledDynamics),
    )
    .unwrap_err();
    assert_eq!(err.field(), "object.mass");
    assert!(
        err.to_string().contains("object.mass") && err.to_string().contains("sampled-dynamics")
    );
    // The robust planner does not need it.
    let out = TrrtStar::new(task.clone(), settings(&task, 1, Propagation::RobustCones))
        .unwrap()
        .solve();
    assert_eq!(out.status, PlannerStatus::Solved);

    let text = EXAMPLES[0].toml.replace("grasp_force = 15.0", "");
    let (task, _) = load(&text, "no-force.toml");
    let err = TrrtStar::new(
        task.clone(),
        settings(&task, 1, Propagation::SampledDynamics),
    )
    .unwrap_err();
    assert_eq!(err.field(), "fingers.grasp_force");
}

#[test]
fn robust_plans_slip_nowhere_on_the_grid() {
    for ex in EXAMPLES {
        let task = ex.task().unwrap();
        let p = plan(&task, 1, Propagation::RobustCones);
        let grid = SweepGrid::around_task(&task).unwrap();
        let r = sweep(&task, &p, &grid).unwrap();
        assert_eq!(r.orientation, "gravity-balancing");
        assert_eq!(r.pairs, 27 * p.steps.len());
        assert_eq!(r.slipping_pairs, 0, "{}: {:?}", ex.file, r.worst);
        assert_eq!(r.slip_fraction, 0.0);
        assert!(r.worst_margin >= -1e-9, "{}", r.worst_margin);
        // Far outside the grid too: the robustness is for any parameters.
        let wide = SweepGrid {
            mass: vec![1e-3, 100.0],
            grasp_force: vec![0.1, 1000.0],
            finger_friction: vec![0.01, 5.0],
        };
        assert_eq!(sweep(&task, &p, &wide).unwrap().slipping_pairs, 0);
    }
}

#[test]
fn sampled_plans_slip_off_their_nominal_parameters() {
    let mut slipped_somewhere = false;
    for ex in EXAMPLES {
        let task = ex.task().unwrap();
        let p = plan(&task, 1, Propagation::SampledDynamics);
        if !p.solved {
            continue;
        }
        // At the nominal point they hold (that is what they were planned for).
        let nominal = SweepGrid {
            mass: vec![task.object.mass.unwrap()],
            grasp_force: vec![task.fingers.grasp_force.unwrap()],
            finger_friction: vec![task.fingers.friction.unwrap()],
        };
        let r = sweep(&task, &p, &nominal).unwrap();
        assert_eq!(r.orientation, "upright");
        assert_eq!(r.slipping_pairs, 0, "{}: {:?}", ex.file, r.worst);
        let r = sweep(&task, &p, &SweepGrid::around_task(&task).unwrap()).unwrap();
        if r.slipping_pairs > 0 {
            slipped_somewhere = true;
            assert!(r.worst_margin < 0.0);
            let w = r.worst.unwrap();
            assert!(r.steps[w.step - 1].slipping > 0);
        }
    }
    assert!(slipped_somewhere);
}

#[test]
fn sweep_figures_for_the_square_prism() {
    // One robust and one sampled plan of the square prism, seed 1: the
    // robust one holds on the whole default grid; the sampled one slips
    // (a heavy object held lightly slides down the side faces).
    let task = EXAMPLES[0].task().unwrap();
    let grid = SweepGrid::around_task(&task).unwrap();
    assert_eq!(
        grid.mass.len() * grid.grasp_force.len() * grid.finger_friction.len(),
        27
    );
    let robust = sweep(&task, &plan(&task, 1, Propagation::RobustCones), &grid).unwrap();
    assert_eq!((robust.slipping_pairs, robust.pairs), (0, 27));
    let sampled_plan = plan(&task, 1, Propagation::SampledDynamics);
    assert!(sampled_plan.solved);
    let sampled = sweep(&task, &sampled_plan, &grid).unwrap();
    assert!(sampled.slip_fraction > 0.1, "{}", sampled.slip_fraction);
    let w = sampled.worst.unwrap();
    // The worst case is the heaviest object with the weakest grasp.
    assert_eq!(w.mass, grid.mass[2]);
    assert_eq!(w.grasp_force, grid.grasp_force[0]);
}

#[test]
fn sweep_needs_the_task_values_or_a_grid() {
    let text = EXAMPLES[0].toml.replace("friction = 0.8\n", "");
    let (task, _) = load(&text, "no-mu.toml");
    let err = SweepGrid::around_task(&task).unwrap_err().to_string();
    assert!(
        err.contains("no-mu.toml") && err.contains("fingers.friction"),
        "{err}"
    );
    let bad = SweepGrid {
        mass: vec![-1.0],
        grasp_force: vec![1.0],
        finger_friction: vec![0.5],
    };
    let p = plan(&task, 1, Propagation::RobustCones);
    assert!(sweep(&task, &p, &bad).unwrap_err().contains("mass"));
}

/// A tilted world: the paper's T plan (bar-left, then stem-bottom) with
/// almost no grasp (0.02 N) holds while the tilt is within the pushers'
/// orientation tolerance (bar-left's 9.6°) and slips at bar-left beyond it
/// on the side its centre of mass tips over; with the task's 15 N grasp it
/// holds at every tilt tried. A zero tilt is the plain sweep.
#[test]
fn a_tilted_sweep_slips_beyond_the_orientation_tolerance_and_not_within() {
    let task = EXAMPLES[2].task().unwrap();
    let file = plan(&task, 1, Propagation::RobustCones);
    let v = file.verified(&task, "plan.json").unwrap();
    assert!((task.orientation_tolerance(1).unwrap().to_degrees() - 9.602).abs() < 1e-3);
    let weak = SweepGrid {
        mass: vec![0.062],
        grasp_force: vec![0.02],
        finger_friction: vec![0.8],
    };
    let tilted =
        |deg: f64, grid: &SweepGrid| fixtureless::sweep::sweep_tilted(&v, grid, deg).unwrap();
    for deg in [-9.0, 9.0, 9.6, 15.0] {
        assert_eq!(tilted(deg, &weak).slipping_pairs, 0, "{deg}°");
    }
    for deg in [-11.0, -15.0] {
        let r = tilted(deg, &weak);
        assert!(r.slipping_pairs > 0, "{deg}°");
        let worst = r.worst.as_ref().unwrap().step;
        assert_eq!(
            r.steps[worst - 1].pusher,
            "bar-left",
            "bar-left is the pusher that slips"
        );
        assert_eq!(r.tilt_deg, deg);
    }
    let firm = SweepGrid {
        grasp_force: vec![15.0],
        ..weak.clone()
    };
    for deg in [-30.0, -15.0, 15.0, 30.0] {
        assert_eq!(tilted(deg, &firm).slipping_pairs, 0, "{deg}° at 15 N");
    }
    let plain = fixtureless::sweep::sweep(&v, &firm).unwrap();
    assert_eq!(plain, tilted(0.0, &firm));
    assert!(fixtureless::sweep::sweep_tilted(&v, &firm, 120.0).is_err());
}

/// Pushes are robust to any parameters, transfers are not: the sweep's
/// transfers agree with `execute`'s margin at the task's own point, and a
/// transfer drops exactly at the grid points where the grasp force is
/// below the least one `execute` names for it (scaled by mass and finger
/// friction: the margin's ratios go as `m / (μ_c N)`).
#[test]
fn the_sweep_s_transfers_drop_where_the_grasp_is_below_the_least_force() {
    let ex = EXAMPLES
        .iter()
        .find(|e| e.file.contains("t-shape"))
        .unwrap();
    let task = ex.task().unwrap();
    let p = plan(&task, 1, Propagation::RobustCones);
    let verified = p.verified(&task, "plan.json").unwrap();
    let motion = fixtureless::execute::execute(&verified, &Default::default()).unwrap();
    let at_task = SweepGrid {
        mass: vec![task.object.mass.unwrap()],
        grasp_force: vec![task.fingers.grasp_force.unwrap()],
        finger_friction: vec![task.fingers.friction.unwrap()],
    };
    let r = sweep(&task, &p, &at_task).unwrap();
    let ts = r.transfers.unwrap();
    assert_eq!(ts.len(), motion.transfers.len());
    for (s, e) in ts.iter().zip(&motion.transfers) {
        assert_eq!(s.transfer, e.transfer);
        assert!((s.worst_margin - e.grasp_margin.unwrap()).abs() < 1e-12);
    }
    let (m0, mu0) = (task.object.mass.unwrap(), task.fingers.friction.unwrap());
    let grid = SweepGrid {
        mass: vec![m0, 4.0 * m0],
        grasp_force: vec![0.05, 0.2, 0.8, 3.2],
        finger_friction: vec![0.5 * mu0, mu0],
    };
    let r = sweep(&task, &p, &grid).unwrap();
    let mut dropping = 0;
    for (s, e) in r.transfers.unwrap().iter().zip(&motion.transfers) {
        let least = e.least_grasp_force.unwrap();
        let expected = grid
            .mass
            .iter()
            .flat_map(|m| grid.grasp_force.iter().map(move |n| (m, n)))
            .flat_map(|(m, n)| grid.finger_friction.iter().map(move |mu| (m, n, mu)))
            .filter(|&(m, n, mu)| *n <= least * (m / m0) * (mu0 / mu))
            .count();
        assert_eq!(s.dropping, expected, "{s:?}");
        dropping += s.dropping;
    }
    assert!(dropping > 0 && dropping < 2 * 16, "{dropping}");
    // A tilted world leaves the transfers out rather than guess.
    let plan = p.verified(&task, "plan.json").unwrap();
    let tilted = fixtureless::sweep::sweep_tilted(&plan, &grid, 5.0).unwrap();
    assert!(tilted.transfers.is_none());
}
