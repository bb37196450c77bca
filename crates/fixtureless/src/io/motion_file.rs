//! `motion.json`: the gripper's motion in the world, exactly the shape
//! other tools (the MuJoCo replay, robot drivers) read. Pusher indices
//! become names and radians degrees here.

use crate::execute::{Feature, Motion, Phase};
use crate::model::Task;
use serde::Serialize;

/// `motion.json`.
#[derive(Debug, Clone, Serialize)]
pub struct MotionFile {
    /// Task name.
    pub task: String,
    /// The feature, for a task with one (as earlier versions wrote it).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub feature: Option<Feature>,
    /// Every feature of the task, in its order.
    pub features: Vec<Feature>,
    /// The waypoints.
    pub waypoints: Vec<WaypointRecord>,
}

/// One waypoint in `motion.json`.
#[derive(Debug, Clone, Serialize)]
pub struct WaypointRecord {
    /// Time, s.
    pub t: f64,
    /// `approach | descend | push | lift | turn`.
    pub phase: Phase,
    /// Pusher name.
    pub pusher: String,
    /// The name of the feature the pusher rests on (`ledge` for a task's
    /// single unnamed one).
    pub feature: String,
    /// Gripper pose `[x mm, z mm, θ deg]` in the world.
    pub gripper: [f64; 3],
    /// Object pose `[x mm, z mm, θ deg]` in the world.
    pub object: [f64; 3],
}

impl MotionFile {
    /// The file of a motion.
    pub fn new(task: &Task, m: &Motion) -> Self {
        MotionFile {
            task: task.name.clone(),
            feature: (m.features.len() == 1).then(|| m.features[0].clone()),
            features: m.features.clone(),
            waypoints: m
                .waypoints
                .iter()
                .map(|w| WaypointRecord {
                    t: w.t,
                    phase: w.phase,
                    pusher: task.pushers[w.pusher].name().to_string(),
                    feature: task
                        .feature_of(&task.pushers[w.pusher])
                        .name
                        .clone()
                        .unwrap_or_else(|| "ledge".to_string()),
                    gripper: w.gripper.to_mm_deg(),
                    object: w.object.to_mm_deg(),
                })
                .collect(),
        }
    }

    /// Pretty JSON with a final newline.
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).expect("motions serialise");
        s.push('\n');
        s
    }
}
