//! Timing: every segment sampled with a smoothstep profile
//! `s(τ) = 3τ² − 2τ³`, starting and ending at rest, its duration set by the
//! slower of the speed limits, its waypoints no farther apart than the
//! settings allow (docs/design.md §7).

use super::{ExecuteSettings, Phase, Segment, Waypoint};
use crate::error::Error;
use crate::limits::MAX_WAYPOINTS;

fn smoothstep(tau: f64) -> f64 {
    tau * tau * (3.0 - 2.0 * tau)
}

/// Points at which a segment is sampled for its length and rotation.
const FINE: usize = 64;

/// Path length (mm) and rotation (deg) of the gripper along a segment,
/// sampled finely.
fn extent(seg: &Segment<'_>) -> (f64, f64) {
    let mut len = 0.0;
    let mut rot: f64 = 0.0;
    let mut prev = (seg.at)(0.0).0;
    for k in 1..=FINE {
        let g = (seg.at)(k as f64 / FINE as f64).0;
        len += ((g.x - prev.x).powi(2) + (g.z - prev.z).powi(2)).sqrt();
        rot += (g.theta - prev.theta).abs();
        prev = g;
    }
    (len, rot.to_degrees())
}

/// Waypoints of a segment: smoothstep moves at most 1.5× its mean rate
/// per unit τ.
fn count(len: f64, rot_deg: f64, settings: &ExecuteSettings) -> f64 {
    (1.5 * (len / settings.max_waypoint_distance).max(rot_deg / settings.max_waypoint_angle))
        .ceil()
        .max(2.0)
}

/// The waypoints of `segments`, the first the start state; a motion that
/// needs more than [`MAX_WAYPOINTS`] is refused before any is made.
pub(crate) fn waypoints(
    segments: &[Segment<'_>],
    settings: &ExecuteSettings,
) -> Result<Vec<Waypoint>, Error> {
    let extents: Vec<(f64, f64)> = segments.iter().map(extent).collect();
    let total: f64 = extents
        .iter()
        .map(|&(len, rot)| count(len, rot, settings))
        .sum();
    if total.is_nan() || total > MAX_WAYPOINTS as f64 {
        return Err(Error::plan(
            "steps",
            format!(
                "the motion would need {total:.3e} waypoints; at most {MAX_WAYPOINTS} are made (the plan's pushes or the clearance are too long)"
            ),
        ));
    }
    let mut waypoints = Vec::with_capacity(total as usize + 1);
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
    for (seg, &(len, rot_deg)) in segments.iter().zip(&extents) {
        let duration = 1.5 * (len / settings.linear_speed).max(rot_deg / settings.angular_speed);
        if duration <= 0.0 {
            continue;
        }
        let n = count(len, rot_deg, settings) as usize;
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
    Ok(waypoints)
}
