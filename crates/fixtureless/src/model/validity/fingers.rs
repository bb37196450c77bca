//! The fingers and the feature (docs/design.md §7, "Fingers and the
//! feature"): when the feature is at least as deep along `Y` as the object
//! is thick, the fingers cannot pass beside it, so during every push the
//! pads, and the fingers reaching up from them, must stay out of the
//! ledge's solid. While pusher `j` rests on the ledge the object does not
//! move in the world (`g_WO,j`), so the condition is a state constraint per
//! pusher on the configuration: the pad at `g_WO,j · p(s)` and the finger
//! reaching from it along the gripper's `+z` (at world angle `φ_j − θ(s)`,
//! for the object's diameter) at least the pad radius from the solid
//! ([`finger_clearance`]). It is proved along the push by the same bisection
//! as the pad's fit, with the speed bound `|u| + ℓ|ω|`: no point of a finger
//! of length `ℓ` moves faster.

use super::pad_path::{prove_clearance, PadPath, Unproved};
use super::{MotionFault, MotionValidator};
use crate::contact::Pusher;
use crate::model::feature::{finger_clearance, object_pose_on, FingerOutline};
use crate::model::Feature;
use crate::se2::{Pose, Twist};

impl MotionValidator {
    /// Whether the fingers must stay out of some feature (one at least as
    /// deep as the object is thick) or above a floor.
    pub fn checks_fingers(&self) -> bool {
        !self.finger_features.is_empty() || self.floor.is_some()
    }

    /// The features the fingers must stay out of (empty: they pass beside
    /// every one).
    pub fn finger_features(&self) -> &[Feature] {
        &self.finger_features
    }

    /// The finger at `q` in the world while the object is at `g_wo`.
    fn finger_at(&self, q: Pose, g_wo: Pose) -> FingerOutline {
        let a = g_wo.theta - q.theta;
        FingerOutline {
            pad: g_wo.transform_point(q.finger_center()),
            up: [a.sin(), a.cos()],
            length: self.finger_length,
            radius: self.pad_radius,
        }
    }

    /// The object's world pose while `pusher` rests on its feature.
    fn placed(&self, pusher: &Pusher) -> Pose {
        object_pose_on(pusher, &self.features[pusher.feature()])
    }

    /// How far (mm) the finger at `q` is from the nearest solid it must
    /// stay out of while `pusher` rests on its feature, less the pad
    /// radius; `None` when the fingers pass beside every feature.
    pub fn finger_clearance(&self, q: Pose, pusher: &Pusher) -> Option<f64> {
        if self.finger_features.is_empty() {
            return None;
        }
        let finger = self.finger_at(q, self.placed(pusher));
        Some(self.solid_clearance(&finger))
    }

    fn solid_clearance(&self, finger: &FingerOutline) -> f64 {
        self.finger_features
            .iter()
            .map(|b| finger_clearance(finger, b))
            .fold(f64::INFINITY, f64::min)
    }

    /// The pads (and the fingers above them) clear of every feature they
    /// cannot pass beside, and above the floor, all along the push `from ·
    /// exp(s v)` of `pusher`; `Ok` when there is nothing to clear.
    pub fn check_fingers(&self, from: Pose, v: Twist, pusher: &Pusher) -> Result<(), MotionFault> {
        if !self.checks_fingers() {
            return Ok(());
        }
        let g = self.placed(pusher);
        let path = PadPath::new(from, v);
        let speed = path.speed(v) + self.finger_length * v.omega.abs();
        // (clearance from the features' solids, from the floor)
        let both = |s: f64| {
            let finger = self.finger_at(from.step(v.scale(s)), g);
            let solid = self.solid_clearance(&finger);
            let floor = self
                .floor
                .map_or(f64::INFINITY, |z| floor_clearance(&finger, z));
            (solid, floor)
        };
        let fault = |s: f64, clearance: f64| {
            let (solid, floor) = both(s);
            if floor < solid {
                MotionFault::FingersBelowFloor { s, clearance }
            } else {
                MotionFault::FingersInFeature { s, clearance }
            }
        };
        prove_clearance(speed, |s| {
            let (a, b) = both(s);
            a.min(b)
        })
        .map_err(|e| match e {
            Unproved::Below { s, clearance } => fault(s, clearance),
            Unproved::Stalled { s } => fault(s, 0.0),
        })
    }
}

/// How far (mm) a finger is above the floor at height `floor`, less its
/// half-width: its lowest point is one of the segment's ends. 1-Lipschitz
/// in the finger's points, as the solid's clearance is.
fn floor_clearance(finger: &FingerOutline, floor: f64) -> f64 {
    let end = finger.pad[1] + finger.length * finger.up[1];
    finger.pad[1].min(end) - floor - finger.radius
}
