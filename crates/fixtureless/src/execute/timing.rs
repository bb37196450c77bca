//! Timing: every segment sampled with a smoothstep profile
//! `s(τ) = 3τ² − 2τ³`, starting and ending at rest, its duration set by the
//! slower of the speed limits, its waypoints no farther apart than the
//! settings allow (docs/design.md §7).

use super::{ExecuteSettings, Phase, Segment, Waypoint};

fn smoothstep(tau: f64) -> f64 {
    tau * tau * (3.0 - 2.0 * tau)
}

/// Points at which a segment is sampled for its length and rotation.
const FINE: usize = 64;

/// The waypoints of `segments`, the first the start state.
pub(crate) fn waypoints(segments: &[Segment<'_>], settings: &ExecuteSettings) -> Vec<Waypoint> {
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
    for seg in segments {
        // Path length and rotation of the gripper, sampled finely.
        let mut len = 0.0;
        let mut rot: f64 = 0.0;
        let mut prev = (seg.at)(0.0).0;
        for k in 1..=FINE {
            let g = (seg.at)(k as f64 / FINE as f64).0;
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
    waypoints
}
