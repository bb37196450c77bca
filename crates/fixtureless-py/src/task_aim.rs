//! A task aimed at another goal or a goal region (`Task.with_goal`,
//! `Task.with_goal_region`, `fx.plan(goal=…)`), checked as a file's goal.

use crate::errors::to_py;
use crate::task::Task;
use fixtureless::error::Error;
use fixtureless::model::GoalBox;
use fixtureless::se2::Pose;
use pyo3::prelude::*;
use std::sync::Arc;

impl Task {
    /// The same task aimed at `goal` (`[x mm, z mm, θ deg]`), checked as a
    /// task file's goal is (the limits, the pad fitting there): a
    /// `TaskError` naming `goal` otherwise.
    pub fn aimed(&self, goal: [f64; 3]) -> PyResult<Task> {
        let task = self
            .task
            .aimed_at(goal)
            .map_err(|why| to_py(Error::task(&self.source, "goal", why)))?;
        Ok(Task {
            task: Arc::new(task),
            settings: self.settings.clone(),
            text: self.text.clone(),
            source: self.source.clone(),
            goal: Some(goal),
            region: None,
        })
    }

    /// `goal` checked as [`Task::aimed`] checks it, without making the
    /// task: the pose to plan to.
    pub fn checked_goal(&self, goal: [f64; 3]) -> PyResult<Pose> {
        match self.task.goal_fault(goal) {
            Some(why) => Err(to_py(Error::task(&self.source, "goal", why))),
            None => Ok(Pose::from_mm_deg(goal)),
        }
    }

    /// The same task with the goal region `[x, z, θ]` (`[min, max]` each,
    /// mm, mm, deg): a `TaskError` naming `goal_region.x` (or `.z`,
    /// `.theta`) when a range is invalid, or `goal_region` when the pad
    /// fits at no pose of it.
    pub fn regioned(&self, r: [[f64; 2]; 3]) -> PyResult<Task> {
        let b = GoalBox::from_mm_deg(r[0], r[1], r[2]).map_err(|(axis, problem)| {
            to_py(Error::task(
                &self.source,
                format!("goal_region.{axis}"),
                problem,
            ))
        })?;
        let task = self.task.with_goal_region(b).ok_or_else(|| {
            to_py(Error::task(
                &self.source,
                "goal_region",
                format!(
                    "the finger pad (radius {} mm) fits inside the object at no pose of the region",
                    self.task.fingers.radius
                ),
            ))
        })?;
        Ok(Task {
            task: Arc::new(task),
            settings: self.settings.clone(),
            text: self.text.clone(),
            source: self.source.clone(),
            goal: None,
            region: Some(r),
        })
    }
}
