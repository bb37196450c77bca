//! The README's library example, compiled and run: the block between the
//! markers is the README's ```rust block (tests/readme.rs checks they are
//! the same text).

#[test]
fn readme_library_example_runs() -> Result<(), fixtureless::Error> {
    std::env::set_current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../..")).unwrap();
    // README begin
    use fixtureless::io::{LoadedTask, PlanFile};
    use fixtureless::planner::{
        plan_many, BatchOptions, CancelToken, Query, Termination, TrrtStar,
    };
    use fixtureless::se2::Pose;
    use std::sync::Arc;

    let LoadedTask { task, settings } = LoadedTask::load("examples/tasks/t-shape.toml".as_ref())?;
    let task = Arc::new(task);
    let planner = TrrtStar::new(Arc::clone(&task), settings.clone())?; // Err: invalid input
    let cancel = CancelToken::new(); // cancel.cancel() from any thread
    let outcome = planner.solve_with(&Termination::from_settings(&settings).with_cancel(cancel));
    println!("{}: {} pushes", outcome.status, outcome.plan.steps.len());
    assert!(fixtureless::verify::verify(&task, &outcome.plan).ok());
    print!(
        "{}",
        PlanFile::from_outcome(&task, settings.seed, &outcome).to_json()
    );

    // Goals × seeds in parallel, in input order; an infeasible goal is a status in its slot.
    let queries: Vec<Query> = [None, Some(Pose::from_mm_deg([20.0, 15.0, 0.0]))]
        .into_iter()
        .flat_map(|goal| (1..=4).map(move |seed| Query { goal, seed }))
        .collect();
    let outcomes = plan_many(&task, &settings, &queries, &BatchOptions::default())?;
    // README end
    assert_eq!(outcomes.len(), 8);
    assert!(outcomes.iter().all(|o| o.status.is_solved()));
    Ok(())
}
