//! Robustness sweep of a plan: for every step and every point of a grid of
//! mass, grasp force and finger friction, does the pusher still stick
//! (eq. 7), in the orientation the plan uses — gravity-balancing for robust
//! plans, upright for sampled-dynamics plans?

use crate::cone::MEMBERSHIP_TOLERANCE;
use crate::dynamics::PhysicalParameters;
use crate::error::Error;
use crate::limits;
use crate::model::{GravityOrientation, MotionValidator, Task};
use crate::verify::VerifiedPlan;
use serde::Serialize;

/// Default multipliers of the task's mass.
pub const MASS_FACTORS: [f64; 3] = [0.25, 1.0, 4.0];
/// Default multipliers of the task's grasp force.
pub const GRASP_FORCE_FACTORS: [f64; 3] = [0.25, 1.0, 4.0];
/// Default multipliers of the task's finger friction.
pub const FINGER_FRICTION_FACTORS: [f64; 3] = [0.5, 1.0, 2.0];

/// The parameter grid, in absolute values.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepGrid {
    /// Masses, kg.
    pub mass: Vec<f64>,
    /// Grasp forces, N.
    pub grasp_force: Vec<f64>,
    /// Finger friction coefficients.
    pub finger_friction: Vec<f64>,
}

impl SweepGrid {
    /// The default grid around the task's values; the error names the
    /// missing field.
    pub fn around_task(task: &Task) -> Result<SweepGrid, Error> {
        let need = |v: Option<f64>, field: &str| {
            v.ok_or_else(|| {
                Error::task(
                    &task.source,
                    field,
                    "is required by the sweep's default grid (or give the values as flags)",
                )
            })
        };
        let m = need(task.object.mass, "object.mass")?;
        Ok(SweepGrid {
            mass: MASS_FACTORS.iter().map(|f| f * m).collect(),
            grasp_force: need(task.fingers.grasp_force, "fingers.grasp_force")
                .map(|n| GRASP_FORCE_FACTORS.iter().map(|f| f * n).collect())?,
            finger_friction: need(task.fingers.friction, "fingers.friction")
                .map(|m| FINGER_FRICTION_FACTORS.iter().map(|f| f * m).collect())?,
        })
    }

    /// The default grid of a box-cones plan: on each axis the box's ends
    /// and points just outside them (`0.8 × low`, `low`, `high`,
    /// `1.25 × high`), so the box's eight corners are swept with their
    /// neighbours outside the box.
    pub fn around_box(b: &crate::dynamics::ParameterBox) -> SweepGrid {
        // The points just outside are kept inside the parameter's domain (a
        // box reaching 1e6 N is swept up to 1e6 N, not at an invalid
        // 1.25e6 N).
        let axis = |[lo, hi]: [f64; 2], (min, max): (f64, f64)| {
            // Rounded to 1e-9 so 0.8 × 0.05 prints as 0.04.
            let r = |x: f64| (x * 1e9).round() / 1e9;
            let mut v = vec![
                r(0.8 * lo).clamp(min, max),
                lo,
                hi,
                r(1.25 * hi).clamp(min, max),
            ];
            v.dedup();
            v
        };
        SweepGrid {
            mass: axis(b.mass, limits::MASS),
            grasp_force: axis(b.grasp_force, limits::GRASP_FORCE),
            finger_friction: axis(b.finger_friction, limits::FRICTION),
        }
    }

    /// Checks that every value is positive and finite (friction may be 0).
    pub fn validate(&self) -> Result<(), Error> {
        for (field, name, vals, (lo, hi), unit) in [
            ("mass", "mass", &self.mass, limits::MASS, " kg"),
            (
                "grasp_force",
                "grasp force",
                &self.grasp_force,
                limits::GRASP_FORCE,
                " N",
            ),
            (
                "finger_friction",
                "finger friction",
                &self.finger_friction,
                limits::FRICTION,
                "",
            ),
        ] {
            if vals.is_empty() {
                return Err(Error::argument(field, format!("the {name} list is empty")));
            }
            for v in vals {
                if !(v.is_finite() && *v >= lo && *v <= hi) {
                    return Err(Error::argument(
                        field,
                        format!(
                            "{name} {} is not a valid value (the range is [{lo:e}, {hi:e}]{unit})",
                            limits::show(*v)
                        ),
                    ));
                }
            }
        }
        Ok(())
    }

    fn points(&self) -> impl Iterator<Item = PhysicalParameters> + '_ {
        self.mass.iter().flat_map(move |&m| {
            self.grasp_force.iter().flat_map(move |&n| {
                self.finger_friction
                    .iter()
                    .map(move |&mu| PhysicalParameters {
                        mass: m,
                        grasp_force: n,
                        finger_friction: mu,
                    })
            })
        })
    }
}

/// One step's results over the grid.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepStep {
    /// Step number, from 1.
    pub step: usize,
    /// Its pusher.
    pub pusher: String,
    /// Grid points at which it slips.
    pub slipping: usize,
    /// Its smallest eq. (7) margin over the grid (negative: slips).
    pub worst_margin: f64,
    /// The cone margin its push keeps under the plan's own model
    /// ([`crate::verify::kept_margin`]; `None`: none, it does not hold).
    pub cone_margin: Option<f64>,
}

/// The grid point and step with the smallest margin.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WorstCase {
    /// Step number, from 1.
    pub step: usize,
    /// Mass, kg.
    pub mass: f64,
    /// Grasp force, N.
    pub grasp_force: f64,
    /// Finger friction.
    pub finger_friction: f64,
    /// The margin.
    pub margin: f64,
}

/// One transfer's grasp over the grid: the approach or a change of pusher,
/// carried by the grasp alone ([`crate::execute::TransferGrip`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepTransfer {
    /// `approach` or `pusher A → pusher B`.
    pub transfer: String,
    /// The weight's largest lever arm about the pads in it, mm.
    pub lever_arm: f64,
    /// Grid points at which the grasp alone cannot carry it.
    pub dropping: usize,
    /// Its smallest grasp margin over the grid (negative: the object
    /// slips in the grasp), and where.
    pub worst_margin: f64,
    /// Mass, kg, of the worst point.
    pub mass: f64,
    /// Grasp force, N, of the worst point.
    pub grasp_force: f64,
    /// Finger friction of the worst point.
    pub finger_friction: f64,
}

/// What `fixtureless sweep` reports (`--json` prints it).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepReport {
    /// Task name.
    pub task: String,
    /// The plan's propagation.
    pub propagation: String,
    /// `gravity-balancing` or `upright`.
    pub orientation: String,
    /// The grid.
    pub grid: SweepGrid,
    /// The world's tilt, degrees (gravity turned about `+Y`); absent when
    /// zero.
    #[serde(skip_serializing_if = "is_zero")]
    pub tilt_deg: f64,
    /// (step, grid point) pairs evaluated.
    pub pairs: usize,
    /// Pairs at which the pusher slips.
    pub slipping_pairs: usize,
    /// `slipping_pairs / pairs`.
    pub slip_fraction: f64,
    /// The smallest margin of all pairs.
    pub worst_margin: f64,
    /// Where it occurs.
    pub worst: Option<WorstCase>,
    /// The smallest cone margin any push keeps (docs/design.md §4,
    /// "margin"): every push still holds with `(1 − m)` of its pusher's
    /// friction.
    pub cone_margin: Option<f64>,
    /// Per step.
    pub steps: Vec<SweepStep>,
    /// Per transfer of `execute`'s motion (the approach first), in an
    /// untilted world; absent when the world is tilted.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub transfers: Option<Vec<SweepTransfer>>,
}

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

/// Evaluates a verified plan over `grid`; an invalid grid is an error
/// naming the parameter.
pub fn sweep(plan: &VerifiedPlan<'_>, grid: &SweepGrid) -> Result<SweepReport, Error> {
    sweep_tilted(plan, grid, 0.0)
}

/// [`sweep`] with the world tilted by `tilt_deg` (gravity turned about
/// `+Y` in the paper's sense: what a wrist off by that much does), to
/// predict where a plan slips beyond the orientation error it tolerates.
pub fn sweep_tilted(
    verified: &VerifiedPlan<'_>,
    grid: &SweepGrid,
    tilt_deg: f64,
) -> Result<SweepReport, Error> {
    let (task, plan) = (verified.task(), verified.plan());
    grid.validate()?;
    if !(tilt_deg.is_finite() && tilt_deg.abs() <= 90.0) {
        return Err(Error::plan(
            "tilt",
            format!("the tilt must be within ±90°, got {tilt_deg}"),
        ));
    }
    let tilt = tilt_deg.to_radians();
    if plan.steps.is_empty() {
        return Err(Error::plan("steps", "the plan has no pushes to sweep"));
    }
    let validator = MotionValidator::new(task);
    let orientation = GravityOrientation::of(plan.propagation());
    let mut steps = Vec::new();
    let mut pairs = 0;
    let mut slipping_pairs = 0;
    let mut worst: Option<WorstCase> = None;
    let checker = crate::verify::StepChecker::of(task, plan.model);
    for (i, st) in plan.steps.iter().enumerate() {
        let pusher = &task.pushers[st.pusher];
        let from = st.from;
        let v = st.twist;
        let points: Vec<f64> = validator.dynamics_points(v).collect();
        let mut row = SweepStep {
            step: i + 1,
            pusher: pusher.name().to_string(),
            slipping: 0,
            worst_margin: f64::INFINITY,
            cone_margin: checker.kept_margin(st),
        };
        for prm in grid.points() {
            let margin = points
                .iter()
                .map(|&s| validator.push_margin_tilted(from, v, s, pusher, prm, orientation, tilt))
                .fold(f64::INFINITY, f64::min);
            if !margin.is_finite() {
                return Err(Error::plan(
                    format!("steps[{i}]"),
                    format!(
                        "step {}: eq. (7) is not finite at mass {} kg, grasp force {} N, finger friction {}",
                        i + 1,
                        prm.mass,
                        prm.grasp_force,
                        prm.finger_friction
                    ),
                ));
            }
            pairs += 1;
            if margin < -MEMBERSHIP_TOLERANCE {
                row.slipping += 1;
                slipping_pairs += 1;
            }
            row.worst_margin = row.worst_margin.min(margin);
            if worst.as_ref().is_none_or(|w| margin < w.margin) {
                worst = Some(WorstCase {
                    step: i + 1,
                    mass: prm.mass,
                    grasp_force: prm.grasp_force,
                    finger_friction: prm.finger_friction,
                    margin,
                });
            }
        }
        steps.push(row);
    }
    let transfers = if tilt_deg == 0.0 {
        Some(transfers_over(verified, grid)?)
    } else {
        None
    };
    Ok(SweepReport {
        task: task.name.clone(),
        propagation: plan.propagation().as_str().to_string(),
        orientation: orientation.as_str().to_string(),
        grid: grid.clone(),
        tilt_deg,
        pairs,
        slipping_pairs,
        slip_fraction: if pairs == 0 {
            0.0
        } else {
            slipping_pairs as f64 / pairs as f64
        },
        worst_margin: worst.as_ref().map(|w| w.margin).unwrap_or(0.0),
        worst,
        cone_margin: steps
            .iter()
            .map(|st| st.cone_margin)
            .try_fold(f64::INFINITY, |acc, m| m.map(|m| acc.min(m))),
        steps,
        transfers,
    })
}

/// Each transfer of the plan's motion with `execute`'s default settings
/// (the lift height does not change a lever arm) over `grid`.
fn transfers_over(
    verified: &VerifiedPlan<'_>,
    grid: &SweepGrid,
) -> Result<Vec<SweepTransfer>, Error> {
    let task = verified.task();
    let motion = crate::execute::execute(verified, &crate::execute::ExecuteSettings::default())?;
    Ok(motion
        .transfers
        .iter()
        .map(|t| {
            let mut row = SweepTransfer {
                transfer: t.transfer.clone(),
                lever_arm: t.lever_arm,
                dropping: 0,
                worst_margin: f64::INFINITY,
                mass: 0.0,
                grasp_force: 0.0,
                finger_friction: 0.0,
            };
            for prm in grid.points() {
                let m = t.margin_at(task, &prm);
                row.dropping += usize::from(m <= 0.0);
                if m < row.worst_margin {
                    row.worst_margin = m;
                    row.mass = prm.mass;
                    row.grasp_force = prm.grasp_force;
                    row.finger_friction = prm.finger_friction;
                }
            }
            row
        })
        .collect())
}
