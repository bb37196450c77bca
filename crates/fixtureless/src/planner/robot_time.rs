//! The robot time of a candidate plan: the objective `robot-time`
//! (docs/design.md §6) prices a plan by the motion `execute` makes of it.

use super::space::Space;
use crate::model::Task;

impl Space {
    /// Seconds of robot motion of the plan `steps` (recorded as `record`
    /// says): the duration of [`crate::execute::execute`]'s motion against
    /// the task's ledge with its default speeds, approach and transfers
    /// included; infinite when it cannot be executed there.
    pub fn robot_time(&self, steps: &[crate::model::PlanStep], record: crate::model::Plan) -> f64 {
        let plan = crate::model::Plan {
            steps: steps.to_vec(),
            ..record
        };
        let settings = crate::execute::ExecuteSettings::default();
        // The plan ends at this space's goal (`plan --goal`, an atlas
        // cell, a goal region), which it is verified against.
        let retargeted;
        let task = if self.task.goal == self.goal.pose && self.task.goal_box == self.goal.bounds {
            &*self.task
        } else {
            retargeted = Task {
                goal: self.goal.pose,
                goal_box: self.goal.bounds,
                ..(*self.task).clone()
            };
            &retargeted
        };
        let Ok(verified) = crate::verify::verified(task, plan) else {
            return f64::INFINITY;
        };
        match crate::execute::execute(&verified, &settings) {
            Ok(m) => m.waypoints.last().map_or(0.0, |w| w.t),
            Err(_) => f64::INFINITY,
        }
    }
}
