//! Carrying the object in the grasp alone (docs/design.md §7, "what
//! robustness covers"): during every transfer (the approach and each change
//! of pusher) no feature supports the object, so the pads must hold its
//! weight and the weight's torque about them. Robust pushes do not depend
//! on mass, grasp force and finger friction, but transfers do; for a plan
//! over a known `[uncertainty]` box the planner can and must make them hold.

use super::Task;
use crate::dynamics::{ParameterBox, GRAVITY};
use crate::se2::Pose;

/// The pads' carrying margin at configuration `q` for the worst of the
/// box, whatever the gripper's orientation: `1 − sqrt((f/f_max)² +
/// (τ/τ_max)²)` ([`crate::contact::FingerLimitSurface::holding_margin`])
/// with the heaviest mass and the weakest friction `μ_c N` of the box (both
/// ratios grow with `m / (μ_c N)`), and the weight's torque about the pads
/// at its largest, `m g |c − p|` (gravity perpendicular to the line from
/// the pads to the centre of mass). A transfer turns the object, so its
/// gravity direction sweeps an arc; this bound holds for every arc.
/// Positive: the grasp alone holds the object at `q` in any transfer.
pub fn box_carry_margin(task: &Task, b: &ParameterBox, q: Pose) -> f64 {
    let p = q.finger_center();
    let c = task.object.center_of_mass;
    let weight = b.mass[1] * GRAVITY;
    let torque = weight * (c[0] - p[0]).hypot(c[1] - p[1]);
    task.limit_surface()
        .holding_margin(weight, torque, b.finger_friction[0], b.grasp_force[0])
}

/// A box plan starts with the approach, carried by the grasp alone: at the
/// box's worst ([`crate::model::box_carry_margin`]) the grasp must hold the
/// object at the start, or no plan over the box can be executed.
pub(crate) fn check_start_is_carried(
    task: &Task,
    b: &crate::dynamics::ParameterBox,
) -> Result<(), crate::error::Error> {
    let margin = crate::model::box_carry_margin(task, b, task.start);
    if margin >= 0.0 {
        return Ok(());
    }
    let p = task.start.finger_center();
    let c = task.object.center_of_mass;
    let weight = b.mass[1] * crate::dynamics::GRAVITY;
    let f_max = 2.0 * b.finger_friction[0] * b.grasp_force[0];
    let rc = task.fingers.radius * task.fingers.pressure_constant;
    let reach = if f_max > weight {
        format!(
            "the pads would have to be within {:.1} mm of the centre of mass",
            rc * ((f_max / weight).powi(2) - 1.0).sqrt()
        )
    } else {
        "no grasp position can (the weight alone exceeds the pads' friction)".to_string()
    };
    Err(crate::error::Error::task(
        &task.source,
        "uncertainty",
        format!(
            "at the box's heaviest, weakest corner ({} kg, grasp force {} N, finger friction {}) the grasp alone cannot carry the object at its start to the ledge: the pads are {:.1} mm from the centre of mass and {reach} (carrying margin {:.3}); narrow the box (a lighter part, a firmer grasp, more finger friction) or start nearer the centre of mass",
            crate::limits::show(b.mass[1]),
            crate::limits::show(b.grasp_force[0]),
            crate::limits::show(b.finger_friction[0]),
            (c[0] - p[0]).hypot(c[1] - p[1]),
            margin
        ),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::examples::EXAMPLES;

    #[test]
    fn the_margin_falls_with_the_pads_distance_from_the_centre_of_mass() {
        let task = EXAMPLES[2].task().unwrap();
        let b = ParameterBox {
            mass: [0.05, 0.2],
            grasp_force: [10.0, 20.0],
            finger_friction: [0.4, 0.8],
        };
        let c = task.object.center_of_mass;
        // Pads on the centre of mass: only the weight, 0.2 g / (2 · 0.4 · 10).
        let at_com = box_carry_margin(&task, &b, Pose::new(-c[0], -c[1], 0.0));
        assert!((at_com - (1.0 - 0.2 * GRAVITY / 8.0)).abs() < 1e-12);
        // Farther away, less; the T's start (22.5 mm right of the bar's
        // centre, 29 mm from the centre of mass) cannot be carried at the
        // heavy, weak corner of this box.
        let start = box_carry_margin(&task, &b, task.start);
        assert!(start < 0.0 && start < at_com);
        // A lighter, firmer box carries it.
        let firm = ParameterBox {
            mass: [0.05, 0.062],
            grasp_force: [15.0, 20.0],
            finger_friction: [0.8, 1.0],
        };
        assert!(box_carry_margin(&task, &firm, task.start) > 0.0);
    }
}
