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
    /// The same validator, with the fingers kept out of `feature` (`None`:
    /// they pass beside it). [`MotionValidator::new`] takes the task's
    /// [`crate::model::Task::finger_blocking_feature`]; `execute` checks
    /// against the ledge it is given.
    pub fn with_finger_feature(mut self, feature: Option<Feature>) -> Self {
        self.finger_feature = feature;
        self
    }

    /// The feature the fingers must stay out of, if any.
    pub fn finger_feature(&self) -> Option<Feature> {
        self.finger_feature
    }

    /// The same validator, with the pads and fingers kept above the floor
    /// of `feature` (`None`, or a feature of unknown height: no floor).
    /// [`MotionValidator::new`] takes the task's feature.
    pub fn with_floor(mut self, feature: Option<Feature>) -> Self {
        self.floor_feature = feature.filter(|f| f.floor().is_some());
        self
    }

    /// The finger at `q` in the world while `pusher` rests on `feature`.
    fn finger_at(&self, q: Pose, g_wo: Pose) -> FingerOutline {
        let a = g_wo.theta - q.theta;
        FingerOutline {
            pad: g_wo.transform_point(q.finger_center()),
            up: [a.sin(), a.cos()],
            length: self.finger_length,
            radius: self.pad_radius,
        }
    }

    /// How far (mm) the finger at `q` is from the feature's solid while
    /// `pusher` rests on it, less the pad radius; `None` when the fingers
    /// pass beside the feature.
    pub fn finger_clearance(&self, q: Pose, pusher: &Pusher) -> Option<f64> {
        let f = self.finger_feature?;
        let g = object_pose_on(pusher, &f);
        Some(finger_clearance(&self.finger_at(q, g), &f))
    }

    /// The pads (and the fingers above them) clear of the feature all along
    /// the push `from · exp(s v)` of `pusher`; `Ok` when they pass beside
    /// it.
    pub fn check_fingers(&self, from: Pose, v: Twist, pusher: &Pusher) -> Result<(), MotionFault> {
        let Some(f) = self.finger_feature.or(self.floor_feature) else {
            return Ok(());
        };
        let g = object_pose_on(pusher, &f);
        let path = PadPath::new(from, v);
        let speed = path.speed(v) + self.finger_length * v.omega.abs();
        // (clearance from the feature's solid, from the floor)
        let both = |s: f64| {
            let finger = self.finger_at(from.step(v.scale(s)), g);
            let solid = self
                .finger_feature
                .map_or(f64::INFINITY, |b| finger_clearance(&finger, &b));
            let floor = self
                .floor_feature
                .and_then(|b| b.floor())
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
