//! A plan of a million pushes is judged on its mechanics, not on the
//! floating-point dust of its cost: the recorded cost is compared with a
//! relative tolerance.

use fixtureless::examples::EXAMPLES;
use fixtureless::io::{PlanFile, PlanStats, StepRecord};

fn plan(steps: usize, cost: f64) -> PlanFile {
    // A million zero pushes with the left face at the start, then none to
    // the goal: the plan is not solved, but every step is mechanically
    // valid and the bookkeeping is what is judged.
    PlanFile {
        task: "square-prism-offset".into(),
        solved: false,
        seed: 1,
        stats: PlanStats {
            plan_time_s: 0.0,
            iterations: 0,
            nodes: 1,
        },
        cost,
        pusher_switches: 0,
        switch_lower_bound: None,
        cone_margin: None,
        steps: vec![
            StepRecord {
                pusher: "left".into(),
                from: [0.0, 0.0, 0.0],
                to: [0.0, 0.0, 0.0],
                twist: [0.0, 0.0, 0.0],
            };
            steps
        ],
        status: Some("iteration_budget_spent".into()),
        closest: Some([0.0, 0.0, 0.0]),
        propagation: None,
        parameters: None,
        uncertainty: None,
    }
}

#[test]
fn a_million_step_plan_with_the_exact_cost_has_no_cost_fault() {
    let task = EXAMPLES[0].task().unwrap();
    let n = 1_000_000;
    // What another tool writes: 1 + 0.1 (n − 1), exactly; summing 0.1 a
    // million times differs from it by about 1e-6.
    let exact = 1.0 + 0.1 * (n as f64 - 1.0);
    let faults = plan(n, exact).verify(&task).faults;
    assert!(
        !faults.iter().any(|f| f.starts_with("cost is")),
        "{:?}",
        &faults[..faults.len().min(3)]
    );
    assert_eq!(
        faults,
        vec!["the plan is not solved (iteration_budget_spent)".to_string()]
    );
    // A real mismatch is still a fault.
    let faults = plan(n, exact + 0.1).verify(&task).faults;
    assert!(
        faults.iter().any(|f| f.starts_with("cost is")),
        "{faults:?}"
    );
}
