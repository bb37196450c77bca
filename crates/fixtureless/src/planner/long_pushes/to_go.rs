//! The long-push search's sense of direction: how far a pose is from the
//! goal (the pad's geodesic over the object, [`super::super::pad_distance`],
//! the turn left, and the segments the pad still needs,
//! [`super::super::pad_links`]), and the twist it would like to take.

use super::super::pad_distance::PadDistance;
use super::super::pad_links::PadLinks;
use super::super::space::Space;
use crate::se2::{wrap_angle, Pose, Twist};

pub(super) struct Heuristic<'s> {
    /// The space's field ([`Space::pad_distance`]), built once per goal.
    pad: &'s PadDistance,
    /// The segments the pad still needs.
    links: &'s PadLinks,
    rankings: Vec<Ranking>,
    goal_theta: f64,
    length: f64,
}

/// A pose's distance to the goal in two parts: the pad's geodesic (mm) and
/// the turn left (`L · |Δθ|`, mm).
#[derive(Debug, Clone, Copy)]
pub(super) struct ToGo {
    pad: f64,
    turn: f64,
    /// The segments still needed ([`PadLinks`]).
    links: f64,
}

impl ToGo {
    /// The rank under ranking `r`.
    pub(super) fn rank(self, r: Ranking) -> f64 {
        r.links * self.links + self.pad + r.turn * self.turn
    }
}

/// One way to rank poses by what they have to go: the weight of the turn
/// left, and the price of a segment still needed (mm).
#[derive(Debug, Clone, Copy)]
pub(super) struct Ranking {
    turn: f64,
    links: f64,
}

/// Weights of the turn in two of the rankings that share the beam: the
/// plain sum, and one that lets the pad travel first (a narrow passage may
/// need the object turned on the way). The third ranking adds the
/// segments the pad still needs ([`PadLinks`]) at [`LINK_PRICE`] each.
pub(super) const TURN_WEIGHTS: [f64; 2] = [1.0, 0.1];

/// The price of a segment still needed, in object diameters of the pad's
/// travel (0.3, 1 and 3 gave the same switches on 192 family parts within
/// one: docs/measured.md, "Segments to go").
const LINK_PRICE: f64 = 1.0;

impl<'s> Heuristic<'s> {
    pub(super) fn new(space: &'s Space) -> Self {
        let mut rankings: Vec<Ranking> = TURN_WEIGHTS
            .iter()
            .map(|&turn| Ranking { turn, links: 0.0 })
            .collect();
        rankings.push(Ranking {
            turn: 1.0,
            links: LINK_PRICE * space.task.object.polygon.diameter(),
        });
        Heuristic {
            pad: space.pad_distance(),
            links: space.pad_links(),
            rankings,
            goal_theta: space.goal.pose.theta,
            length: space.metric.length,
        }
    }

    /// The best rank of `poses` under each ranking.
    pub(super) fn best_ranks(&self, poses: &[super::Kept]) -> Vec<f64> {
        self.rankings
            .iter()
            .map(|&r| {
                poses
                    .iter()
                    .filter_map(|k| k.to_go.map(|t| t.rank(r)))
                    .fold(f64::INFINITY, f64::min)
            })
            .collect()
    }

    /// The rankings that share the beam.
    pub(super) fn rankings(&self) -> &[Ranking] {
        &self.rankings
    }

    pub(super) fn at(&self, q: Pose) -> ToGo {
        let p = q.finger_center();
        ToGo {
            pad: self.pad.at(p),
            turn: self.length * wrap_angle(q.theta - self.goal_theta).abs(),
            links: f64::from(self.links.at(p)),
        }
    }

    /// The twist the search would like from `q`: the pad a few cells down
    /// the geodesic, the object turned towards the goal's angle by at most
    /// [`AIM_TURN`].
    pub(super) fn aim(&self, q: Pose) -> Twist {
        let p = q.finger_center();
        let d = self.pad.downhill(p, AIM_CELLS);
        let turn = wrap_angle(self.goal_theta - q.theta).clamp(-AIM_TURN, AIM_TURN);
        q.twist_to(pose_with_pad([p[0] + d[0], p[1] + d[1]], q.theta + turn))
    }
}

/// Grid cells of the aim's look-ahead.
const AIM_CELLS: usize = 4;
/// The aim's largest turn, rad.
const AIM_TURN: f64 = 0.3;
/// Pushers fanned out per pose when there are more: those whose cones
/// come nearest the aim.
pub(super) const FAN_PUSHERS: usize = 4;

/// The configuration with the pad centre at `p` (object frame) and angle
/// `theta`: the inverse of [`Pose::finger_center`].
fn pose_with_pad(p: [f64; 2], theta: f64) -> Pose {
    let (sin, cos) = theta.sin_cos();
    let t = crate::se2::rotate(cos, sin, p);
    Pose::new(-t[0], -t[1], theta)
}
