//! `fixtureless sweep TASK PLAN.json`.

use anyhow::Result;
use fixtureless::sweep::{sweep_tilted, SweepGrid, SweepReport};
use std::fmt::Write;
use std::path::Path;
use std::process::ExitCode;

/// The grid's values as given on the command line (`None`: the default).
pub struct Grid {
    /// `--mass`.
    pub mass: Option<Vec<f64>>,
    /// `--grasp-force`.
    pub grasp_force: Option<Vec<f64>>,
    /// `--finger-friction`.
    pub finger_friction: Option<Vec<f64>>,
}

/// Sweeps the plan over the grid, the world tilted by `tilt` degrees; exit
/// 0 whatever it finds (a slip is a finding, not an error).
pub fn run(
    task_path: &Path,
    plan_path: &Path,
    given: Grid,
    tilt: f64,
    json: bool,
    aim: &super::Aim,
) -> Result<ExitCode> {
    let Grid {
        mass,
        grasp_force,
        finger_friction,
    } = given;
    if !(tilt.is_finite() && tilt.abs() <= 90.0) {
        anyhow::bail!("--tilt: must be within ±90°, got {tilt}");
    }
    let task = super::load_aimed(task_path, aim)?.task;
    let file = super::load_plan(plan_path)?;
    let shown = plan_path.display().to_string();
    // Verified first: a grid is built from the plan's own box only once
    // that box is known to be valid (a tampered box is the plan's fault,
    // not a flag's).
    let plan = super::verified(&file, &task, &shown)?;
    let given = [
        ("mass", mass.is_some()),
        ("grasp_force", grasp_force.is_some()),
        ("finger_friction", finger_friction.is_some()),
    ];
    // A box plan is swept at its box's corners and just outside them; any
    // other plan around the task's own values.
    let defaults = || match file.uncertainty {
        Some(b) => Ok(SweepGrid::around_box(&b.into())),
        None => SweepGrid::around_task(&task).map_err(anyhow::Error::from),
    };
    let grid = SweepGrid {
        mass: match mass {
            Some(v) => v,
            None => defaults()?.mass,
        },
        grasp_force: match grasp_force {
            Some(v) => v,
            None => defaults()?.grasp_force,
        },
        finger_friction: match finger_friction {
            Some(v) => v,
            None => defaults()?.finger_friction,
        },
    };
    grid.validate().map_err(|e| {
        let flag = e.field().replace('_', "-");
        if given.iter().any(|&(f, g)| g && f == e.field()) {
            anyhow::anyhow!("--{flag}: {}", e.problem())
        } else {
            anyhow::anyhow!(
                "the default {flag} values of the sweep (around {}; give --{flag} to choose them): {}",
                if file.uncertainty.is_some() { format!("the box of {shown}") } else { format!("the values of {}", task.source) },
                e.problem()
            )
        }
    })?;
    let report = sweep_tilted(&plan, &grid, tilt).map_err(|e| anyhow::anyhow!("{shown}: {e}"))?;
    if json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        print!("{}", human(&report, file.cone_margin));
    }
    Ok(ExitCode::SUCCESS)
}

fn list(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x}"))
        .collect::<Vec<_>>()
        .join(", ")
}

fn human(r: &SweepReport, claimed: Option<f64>) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "sweep of a {} plan of {} ({} orientation), {} steps",
        r.propagation,
        r.task,
        r.orientation,
        r.steps.len()
    );
    let _ = writeln!(
        s,
        "grid: mass [{}] kg × grasp force [{}] N × finger friction [{}]",
        list(&r.grid.mass),
        list(&r.grid.grasp_force),
        list(&r.grid.finger_friction)
    );
    if r.tilt_deg != 0.0 {
        let _ = writeln!(
            s,
            "the world tilted by {}° (gravity turned about +Y)",
            r.tilt_deg
        );
    }
    let _ = writeln!(
        s,
        "slipping (step, parameter) pairs: {} of {} ({:.1}%), worst margin {:.4}",
        r.slipping_pairs,
        r.pairs,
        100.0 * r.slip_fraction,
        r.worst_margin
    );
    match r.cone_margin {
        Some(m) => {
            let planned = match claimed {
                Some(c) => format!("planned with cone_margin {c}"),
                None => "the plan claims none".to_string(),
            };
            let _ = writeln!(
                s,
                "cone margin kept by every push: {m:.4} ({planned}): each still sticks with {:.0}% of its pusher's friction",
                100.0 * (1.0 - m),
            );
        }
        None => {
            let _ = writeln!(s, "cone margin: none (a push does not hold)");
        }
    }
    if let Some(w) = &r.worst {
        let _ = writeln!(
            s,
            "worst: step {} at mass {} kg, grasp force {} N, finger friction {}",
            w.step, w.mass, w.grasp_force, w.finger_friction
        );
    }
    for st in &r.steps {
        if st.slipping > 0 {
            let _ = writeln!(
                s,
                "  step {:>3} ({}): slips at {} grid points, margin {:.4}",
                st.step, st.pusher, st.slipping, st.worst_margin
            );
        }
    }
    match &r.transfers {
        Some(ts) => {
            let points =
                r.grid.mass.len() * r.grid.grasp_force.len() * r.grid.finger_friction.len();
            let dropping: usize = ts.iter().map(|t| t.dropping).sum();
            let _ = writeln!(
                s,
                "transfers the grasp alone cannot carry (transfer, parameter) pairs: {dropping} of {}",
                ts.len() * points
            );
            for t in ts.iter().filter(|t| t.dropping > 0) {
                let _ = writeln!(
                    s,
                    "  {} (weight {:.1} mm from the pads): drops at {} grid point{}, worst margin {:.3} at mass {} kg, grasp force {} N, finger friction {}",
                    t.transfer, t.lever_arm, t.dropping, if t.dropping == 1 { "" } else { "s" }, t.worst_margin, t.mass, t.grasp_force, t.finger_friction
                );
            }
        }
        None => {
            let _ = writeln!(s, "transfers: not swept in a tilted world");
        }
    }
    s
}
