//! Execution in the world (DESIGN §7): a plan in the grasp becomes the
//! gripper's motion against a fixed ledge.
//!
//! World frame W: `x` right, `z` up, gravity `−z`, the same `θ_y`
//! convention. The ledge's top surface is `z = z_F` with its top centre at
//! the feature position `F`.
//!
//! - **Pushes.** While pusher `j` is in use the object does not move in the
//!   world: `g_WO,j` turns `n_j` to `+z` (`cos φ_j = n_z`, `sin φ_j = −n_x`)
//!   and puts the pusher's contact midpoint on `F`. The gripper follows
//!   `g_WG = g_WO,j · q⁻¹` as the plan's configuration `q` moves.
//! - **Transfers** (the approach and every change of pusher): lift along
//!   `+z` until the object, turning about the gripper origin, clears the
//!   ledge by the clearance at every instant of the turn; turn and shift at
//!   that height to above the next contact; descend along `−z` ending
//!   exactly at contact. The push that follows starts along its own twist
//!   (the in-cone preload), never with a straight-down overshoot.
//! - **Timing.** Every segment starts and ends at rest with a smoothstep
//!   profile `s(τ) = 3τ² − 2τ³` (peak speed 1.5× the mean); its duration is
//!   set by the slower of the translation and rotation limits.

use crate::dynamics::GRAVITY;
use crate::plan::PlanFile;
use crate::se2::{Pose, Twist};
use crate::task::Task;
use serde::Serialize;
use std::f64::consts::PI;

/// The phase of motion arriving at a waypoint.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Phase {
    /// From the start state to just above the first contact.
    Approach,
    /// Down along `−z` to contact.
    Descend,
    /// Pushing: object still, gripper moving.
    Push,
    /// Up along `+z` off the ledge.
    Lift,
    /// Turning and shifting at the lift height.
    Turn,
}

/// Execution settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExecuteSettings {
    /// Gripper origin speed limit, mm/s.
    pub linear_speed: f64,
    /// Gripper rotation speed limit, deg/s.
    pub angular_speed: f64,
    /// Clearance above the ledge during transfers, mm.
    pub clearance: f64,
    /// Largest distance between waypoints along a push, mm.
    pub max_waypoint_distance: f64,
    /// Largest rotation between waypoints along a push, deg.
    pub max_waypoint_angle: f64,
}

impl Default for ExecuteSettings {
    fn default() -> Self {
        ExecuteSettings {
            linear_speed: 5.0,
            angular_speed: 10.0,
            clearance: 10.0,
            max_waypoint_distance: 2.0,
            max_waypoint_angle: 2.0,
        }
    }
}

/// The ledge.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Feature {
    /// World position of its top centre, mm.
    pub position: [f64; 2],
    /// Its width, mm.
    pub width: f64,
}

/// One waypoint of the gripper's motion.
#[derive(Debug, Clone, PartialEq)]
pub struct Waypoint {
    /// Time, s.
    pub t: f64,
    /// The motion arriving here.
    pub phase: Phase,
    /// The pusher that motion serves (the next one, during transfers).
    pub pusher: usize,
    /// The plan step that motion serves (the next one, during transfers).
    pub step: usize,
    /// Gripper pose in the world (angle continuous).
    pub gripper: Pose,
    /// Where the plan expects the object in the world (angle continuous).
    pub object: Pose,
}

/// Whether the grasp alone holds the object during a transfer.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TransferGrip {
    /// `approach` or `pusher A → pusher B`.
    pub transfer: String,
    /// Lift height above contact, mm.
    pub lift_height: f64,
    /// `1 − sqrt((f/f_max)² + (τ/τ_max)²)` at its worst instant: the weight
    /// and its torque about the pads against the pads' limit surface
    /// (positive: the grasp holds). `None` without mass, grasp force and
    /// finger friction.
    pub grasp_margin: Option<f64>,
    /// `grasp_margin > 0`.
    pub holds: Option<bool>,
}

/// The motion of a plan in the world.
#[derive(Debug, Clone, PartialEq)]
pub struct Motion {
    /// The ledge used.
    pub feature: Feature,
    /// The waypoints, the first the start state.
    pub waypoints: Vec<Waypoint>,
    /// Each transfer (the approach first).
    pub transfers: Vec<TransferGrip>,
}

/// Why a plan cannot be executed against the feature.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct ExecuteError(pub String);

/// The ledge of a task: `[feature]` values, else position `[0, 0]` and a
/// width equal to the longest line pusher.
pub fn task_feature(task: &Task) -> Feature {
    let longest = task
        .pushers
        .iter()
        .filter(|p| !p.is_point())
        .map(|p| {
            let c = p.contacts();
            ((c[1][0] - c[0][0]).powi(2) + (c[1][1] - c[0][1]).powi(2)).sqrt()
        })
        .fold(0.0, f64::max);
    Feature {
        position: task.feature_position.unwrap_or([0.0, 0.0]),
        width: task.feature_width.unwrap_or(longest.max(1.0)),
    }
}

/// `g_WO,j`: the object's world pose while pusher `j` pushes (DESIGN §7).
pub fn object_pose_on_feature(task: &Task, j: usize, feature: &Feature) -> Pose {
    let p = &task.pushers[j];
    let n = p.normal();
    let phi = (-n[0]).atan2(n[1]);
    let m = p.midpoint();
    let r = Pose::new(0.0, 0.0, phi).transform_point(m);
    Pose::new(feature.position[0] - r[0], feature.position[1] - r[1], phi)
}

/// The angle `a + 2πk` nearest `reference`.
fn unwrap_near(a: f64, reference: f64) -> f64 {
    a + 2.0 * PI * ((reference - a) / (2.0 * PI)).round()
}

fn smoothstep(tau: f64) -> f64 {
    tau * tau * (3.0 - 2.0 * tau)
}

/// A segment of motion: the gripper and object poses along `s ∈ [0, 1]`.
struct Segment<'a> {
    phase: Phase,
    pusher: usize,
    step: usize,
    at: Box<dyn Fn(f64) -> (Pose, Pose) + 'a>,
}

impl<'a> Segment<'a> {
    /// A segment in which the gripper carries the object in a fixed grasp
    /// `q` along `gripper(s)`: the object is at `gripper(s) · q`.
    fn carried(
        phase: Phase,
        pusher: usize,
        step: usize,
        q: Pose,
        gripper: impl Fn(f64) -> Pose + 'a,
    ) -> Self {
        Segment {
            phase,
            pusher,
            step,
            at: Box::new(move |s| {
                let g = gripper(s);
                (g, g.compose(q))
            }),
        }
    }
}

/// Turns `plan` into the gripper's motion against the task's ledge.
pub fn execute(
    task: &Task,
    plan: &PlanFile,
    feature: Feature,
    settings: &ExecuteSettings,
) -> Result<Motion, ExecuteError> {
    let err = |m: String| Err(ExecuteError(m));
    if !plan.solved {
        return err("the plan is not solved; only a solved plan can be executed".into());
    }
    if plan.steps.is_empty() {
        return err("the plan has no steps: nothing to execute".into());
    }
    for (name, v) in [
        ("linear speed", settings.linear_speed),
        ("angular speed", settings.angular_speed),
        ("clearance", settings.clearance),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return err(format!("the {name} must be > 0, got {v}"));
        }
    }
    if !(feature.width.is_finite() && feature.width > 0.0) {
        return err(format!(
            "the ledge width must be > 0, got {}",
            feature.width
        ));
    }
    // Pushers of the plan, checked against the ledge.
    let mut idx = Vec::with_capacity(plan.steps.len());
    for (i, st) in plan.steps.iter().enumerate() {
        let Some(j) = task.pushers.iter().position(|p| p.name() == st.pusher) else {
            return err(format!(
                "step {}: the task has no pusher \"{}\"",
                i + 1,
                st.pusher
            ));
        };
        let p = &task.pushers[j];
        if p.is_point() {
            return err(format!(
                "pusher \"{}\" is a point pusher: it needs a narrow feature (a rod, a knife edge), not a flat ledge",
                p.name()
            ));
        }
        let c = p.contacts();
        let len = ((c[1][0] - c[0][0]).powi(2) + (c[1][1] - c[0][1]).powi(2)).sqrt();
        if len > feature.width + 1e-9 {
            return err(format!(
                "pusher \"{}\" is {len:.3} mm long but the ledge is {:.3} mm wide: the whole segment must rest on it",
                p.name(),
                feature.width
            ));
        }
        idx.push(j);
    }
    let top = feature.position[1];
    let vertices = task.object.polygon.vertices().to_vec();
    let lowest = |g: Pose| {
        vertices
            .iter()
            .map(|v| g.transform_point(*v)[1])
            .fold(f64::INFINITY, f64::min)
    };
    // World poses of the object on the ledge, one per push, angles unwrapped
    // to stay continuous.
    let mut placements: Vec<Pose> = Vec::with_capacity(idx.len());
    let mut prev_angle = 0.0;
    let mut prev_pusher = None;
    for (i, &j) in idx.iter().enumerate() {
        let mut g = object_pose_on_feature(task, j, &feature);
        if i == 0 {
            prev_angle = g.theta;
        }
        if prev_pusher == Some(j) {
            g = *placements.last().expect("a previous placement");
        } else {
            g.theta = unwrap_near(g.theta, prev_angle);
        }
        if lowest(g) < top - 1e-6 {
            return err(format!(
                "with pusher \"{}\" on the ledge part of the object would be below the ledge's top",
                task.pushers[j].name()
            ));
        }
        prev_angle = g.theta;
        prev_pusher = Some(j);
        placements.push(g);
    }

    let grip_margin = |g_wg: Pose, q: Pose| -> Option<f64> {
        let prm = task.physical_parameters()?;
        let g_wo = g_wg.compose(q);
        let c = g_wo.transform_point(task.object.center_of_mass);
        let weight = prm.mass * GRAVITY;
        let torque = (c[0] - g_wg.x).abs() * weight;
        let f_max = 2.0 * prm.finger_friction * prm.grasp_force;
        let t_max = f_max * task.fingers.radius * task.fingers.pressure_constant;
        Some(1.0 - ((weight / f_max).powi(2) + (torque / t_max).powi(2)).sqrt())
    };

    let mut transfers = Vec::new();
    let steps = &plan.steps;
    let q_of = |i: usize, s: f64| -> Pose {
        let st = &steps[i];
        st.from_pose().step(Twist::from_array(st.twist).scale(s))
    };
    // Gripper at the start of push i and at the end of push i.
    let gripper_at = |i: usize, s: f64| -> Pose {
        let q = q_of(i, s);
        let mut g = placements[i].compose(q.inverse());
        g.theta = placements[i].theta - q.theta;
        g
    };
    let up = |g: Pose, h: f64| Pose::new(g.x, g.z + h, g.theta);
    let mut segments: Vec<Segment> = Vec::new();

    // Approach: from hovering above the first contact down to the clearance
    // height, then descend to contact.
    {
        let q0 = q_of(0, 0.0);
        let g0 = gripper_at(0, 0.0);
        let h = settings.clearance;
        let start = up(g0, 2.0 * h);
        let j = idx[0];
        segments.push(Segment::carried(Phase::Approach, j, 0, q0, move |s| {
            Pose::new(start.x, start.z + (g0.z + h - start.z) * s, start.theta)
        }));
        segments.push(Segment::carried(Phase::Descend, j, 0, q0, move |s| {
            up(g0, h * (1.0 - s))
        }));
        let margin = grip_margin(start, q0);
        transfers.push(TransferGrip {
            transfer: "approach".to_string(),
            lift_height: 2.0 * h,
            grasp_margin: margin,
            holds: margin.map(|m| m > 0.0),
        });
    }
    for i in 0..steps.len() {
        let j = idx[i];
        if i > 0 && idx[i - 1] != j {
            // Transfer from push i−1 to push i.
            let a = gripper_at(i - 1, 1.0);
            let b = gripper_at(i, 0.0);
            let q = q_of(i, 0.0);
            let turn = move |s: f64| {
                Pose::new(
                    a.x + (b.x - a.x) * s,
                    a.z + (b.z - a.z) * s,
                    a.theta + (b.theta - a.theta) * s,
                )
            };
            // Lift height: the lowest vertex during the turn, at height 0.
            let n = 400;
            let mut low = f64::INFINITY;
            let mut worst_grip: Option<f64> = None;
            for k in 0..=n {
                let g = turn(k as f64 / n as f64);
                low = low.min(lowest(g.compose(q)) - top);
                if let Some(m) = grip_margin(g, q) {
                    worst_grip = Some(worst_grip.map_or(m, |w: f64| w.min(m)));
                }
            }
            let h = (settings.clearance - low).max(settings.clearance);
            segments.push(Segment::carried(Phase::Lift, j, i, q, move |s| {
                up(a, h * s)
            }));
            segments.push(Segment::carried(Phase::Turn, j, i, q, move |s| {
                up(turn(s), h)
            }));
            segments.push(Segment::carried(Phase::Descend, j, i, q, move |s| {
                up(b, h * (1.0 - s))
            }));
            transfers.push(TransferGrip {
                transfer: format!(
                    "{} → {}",
                    task.pushers[idx[i - 1]].name(),
                    task.pushers[j].name()
                ),
                lift_height: h,
                grasp_margin: worst_grip,
                holds: worst_grip.map(|m| m > 0.0),
            });
        }
        let g_wo = placements[i];
        let gripper = &gripper_at;
        segments.push(Segment {
            phase: Phase::Push,
            pusher: j,
            step: i,
            at: Box::new(move |s| (gripper(i, s), g_wo)),
        });
    }

    // Sample every segment with a smooth profile.
    let mut waypoints = Vec::new();
    let (g0, o0) = (segments[0].at)(0.0);
    waypoints.push(Waypoint {
        t: 0.0,
        phase: Phase::Approach,
        pusher: segments[0].pusher,
        step: 0,
        gripper: g0,
        object: o0,
    });
    let mut t = 0.0;
    for seg in &segments {
        // Path length and rotation of the gripper, sampled finely.
        let fine = 64;
        let mut len = 0.0;
        let mut rot: f64 = 0.0;
        let mut prev = (seg.at)(0.0).0;
        for k in 1..=fine {
            let g = (seg.at)(k as f64 / fine as f64).0;
            len += ((g.x - prev.x).powi(2) + (g.z - prev.z).powi(2)).sqrt();
            rot += (g.theta - prev.theta).abs();
            prev = g;
        }
        let rot_deg = rot.to_degrees();
        let duration = 1.5 * (len / settings.linear_speed).max(rot_deg / settings.angular_speed);
        if duration <= 0.0 {
            continue;
        }
        // Smoothstep moves at most 1.5× its mean rate per unit τ.
        let n = ((1.5
            * (len / settings.max_waypoint_distance).max(rot_deg / settings.max_waypoint_angle))
        .ceil() as usize)
            .max(2);
        for k in 1..=n {
            let tau = k as f64 / n as f64;
            let (g, o) = (seg.at)(smoothstep(tau));
            waypoints.push(Waypoint {
                t: t + duration * tau,
                phase: seg.phase,
                pusher: seg.pusher,
                step: seg.step,
                gripper: g,
                object: o,
            });
        }
        t += duration;
    }
    Ok(Motion {
        feature,
        waypoints,
        transfers,
    })
}

/// `motion.json`, exactly the shape other tools read.
#[derive(Debug, Clone, Serialize)]
pub struct MotionFile {
    /// Task name.
    pub task: String,
    /// The ledge.
    pub feature: Feature,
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
            feature: m.feature,
            waypoints: m
                .waypoints
                .iter()
                .map(|w| WaypointRecord {
                    t: w.t,
                    phase: w.phase,
                    pusher: task.pushers[w.pusher].name().to_string(),
                    gripper: w.gripper.to_mm_deg(),
                    object: w.object.to_mm_deg(),
                })
                .collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::examples::EXAMPLES;
    use crate::planner::TrrtStar;

    fn motion(k: usize) -> (Task, PlanFile, Motion) {
        let task = EXAMPLES[k].task().unwrap();
        let out = TrrtStar::new(&task, task.planner.clone()).unwrap().solve();
        let plan = PlanFile::from_outcome(&task, 1, &out);
        let f = task_feature(&task);
        let m = execute(&task, &plan, f, &ExecuteSettings::default()).unwrap();
        (task, plan, m)
    }

    #[test]
    fn placement_turns_the_normal_up_and_puts_the_midpoint_on_the_ledge() {
        let task = EXAMPLES[2].task().unwrap();
        let f = Feature {
            position: [10.0, 5.0],
            width: 100.0,
        };
        for j in 0..task.pushers.len() {
            let g = object_pose_on_feature(&task, j, &f);
            let n = g.rotate_vector(task.pushers[j].normal());
            assert!(n[0].abs() < 1e-12 && (n[1] - 1.0).abs() < 1e-12);
            let m = g.transform_point(task.pushers[j].midpoint());
            assert!((m[0] - 10.0).abs() < 1e-9 && (m[1] - 5.0).abs() < 1e-9);
        }
        // DESIGN §7: bottom 0°, left face −90°, right face +90°, top 180°.
        let deg = |j: usize| object_pose_on_feature(&task, j, &f).theta.to_degrees();
        assert!(deg(0).abs() < 1e-9);
        assert!((deg(1) + 90.0).abs() < 1e-9);
        assert!((deg(2) - 90.0).abs() < 1e-9);
        assert!((deg(3).abs() - 180.0).abs() < 1e-9);
    }

    #[test]
    fn during_pushes_the_object_is_still_with_its_pusher_on_the_ledge() {
        for k in 0..3 {
            let (task, _, m) = motion(k);
            for w in m.waypoints.iter().filter(|w| w.phase == Phase::Push) {
                let p = &task.pushers[w.pusher];
                for c in p.contacts() {
                    let wc = w.object.transform_point(c);
                    assert!((wc[1] - m.feature.position[1]).abs() < 1e-9);
                    assert!((wc[0] - m.feature.position[0]).abs() <= m.feature.width / 2.0 + 1e-9);
                }
                // The gripper's pose composed with q gives the object.
                let g_inv = w.gripper.inverse().compose(w.object);
                assert!(task.object.polygon.contains_disk(
                    g_inv.finger_center(),
                    task.fingers.radius,
                    1e-6
                ));
            }
        }
    }

    #[test]
    fn transfers_keep_every_vertex_above_the_ledge() {
        for k in 0..3 {
            let (task, _, m) = motion(k);
            for w in &m.waypoints {
                for v in task.object.polygon.vertices() {
                    let z = w.object.transform_point(*v)[1];
                    assert!(
                        z >= m.feature.position[1] - 1e-9,
                        "{:?} at {}",
                        w.phase,
                        w.t
                    );
                }
            }
        }
    }

    #[test]
    fn gripper_path_is_continuous_and_time_increases() {
        for k in 0..3 {
            let (_, _, m) = motion(k);
            for pair in m.waypoints.windows(2) {
                let (a, b) = (&pair[0], &pair[1]);
                assert!(b.t > a.t);
                let d = ((b.gripper.x - a.gripper.x).powi(2) + (b.gripper.z - a.gripper.z).powi(2))
                    .sqrt();
                let r = (b.gripper.theta - a.gripper.theta).abs().to_degrees();
                // The waypoint spacing bound holds on every phase.
                assert!(
                    d <= 2.0 + 1e-6 && r <= 2.0 + 1e-6,
                    "{d} mm, {r}° in {:?}",
                    b.phase
                );
                // Speeds respect the limits (5 mm/s, 10°/s).
                let dt = b.t - a.t;
                assert!(d / dt <= 5.0 * 1.5 + 1e-6 && r / dt <= 10.0 * 1.5 + 1e-6);
            }
        }
    }

    #[test]
    fn the_t_shape_transfer_lifts_high_enough_and_the_grasp_holds() {
        let (_, plan, m) = motion(2);
        assert_eq!(plan.pusher_switches, 1);
        assert_eq!(m.transfers.len(), 2);
        let t = &m.transfers[1];
        assert!(t.lift_height >= 10.0);
        assert_eq!(t.holds, Some(true), "{t:?}");
        let phases: Vec<Phase> = m.waypoints.iter().map(|w| w.phase).collect();
        for p in [
            Phase::Approach,
            Phase::Descend,
            Phase::Push,
            Phase::Lift,
            Phase::Turn,
        ] {
            assert!(phases.contains(&p), "{p:?}");
        }
    }

    #[test]
    fn refuses_a_ledge_narrower_than_a_pusher_and_point_pushers() {
        let (task, plan, _) = motion(0);
        let narrow = Feature {
            position: [0.0, 0.0],
            width: 10.0,
        };
        let e = execute(&task, &plan, narrow, &ExecuteSettings::default()).unwrap_err();
        assert!(e.0.contains("long but the ledge is 10.000 mm wide"), "{e}");

        // A point pusher needs a narrow feature, not a flat ledge.
        let text = EXAMPLES[0].toml.to_string()
            + "\n[[pusher]]\nname = \"tip\"\npoint = [0, -12.5]\nnormal = [0, 1]\nfriction = 0.5\n";
        let task = Task::from_toml_str(&text, "tip.toml").unwrap();
        let mut plan = plan.clone();
        plan.steps[0].pusher = "tip".into();
        let e = execute(
            &task,
            &plan,
            task_feature(&task),
            &ExecuteSettings::default(),
        )
        .unwrap_err();
        assert!(
            e.0.contains("point pusher") && e.0.contains("narrow feature"),
            "{e}"
        );
    }
}
