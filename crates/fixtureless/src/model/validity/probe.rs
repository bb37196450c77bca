//! One motion checked against several pushers ([`MotionProbe`]: what the
//! cone check computes before it looks at a pusher), and parts of a push
//! that held ([`MotionValidator::check_part_push_and_pad`]).

use super::pad_path::{fraction_in_interval, PadPath};
use super::{MotionFault, MotionValidator, PushModel, CONE_TOLERANCE};
use crate::contact::Pusher;
use crate::se2::{Pose, Twist};
use std::f64::consts::PI;

/// A motion `from · exp(s v)` as [`MotionValidator::probe`] prepares it
/// for cone checks: its pads' path and the required wrench `H(p) v` at
/// both ends, which do not depend on the pusher.
#[derive(Debug, Clone)]
pub struct MotionProbe {
    from: Pose,
    v: Twist,
    path: PadPath,
    start: crate::polycone::Vec3,
    end: std::cell::OnceCell<crate::polycone::Vec3>,
}

/// Which check of [`MotionValidator::check_part_push_and_pad`] failed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PushAndPad {
    /// The push (cone or eq. (7), or the fingers): nothing is known of the
    /// pad.
    Push(MotionFault),
    /// The pad, after the push held.
    Pad(MotionFault),
}

/// What a caller of [`MotionValidator::check_part_push_and_pad`] already
/// knows of a motion's push.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum KnownPush {
    /// Nothing: the push (cone or eq. (7), and the fingers) is checked.
    Nothing,
    /// The push model holds (its closed-form reach covers the motion):
    /// only the fingers are checked of the push.
    Model,
    /// The whole push holds (it is a part of a push that held).
    Push,
}

impl PushAndPad {
    /// The fault.
    pub fn fault(self) -> MotionFault {
        match self {
            PushAndPad::Push(f) | PushAndPad::Pad(f) => f,
        }
    }
}

impl MotionValidator {
    /// What [`MotionValidator::check_cone`] computes of a motion before it
    /// looks at a pusher, to try several pushers on one motion.
    pub fn probe(&self, from: Pose, v: Twist) -> MotionProbe {
        self.probe_from_pad(from, from.finger_center(), v)
    }

    /// [`MotionValidator::probe`] with the pads' place at `from` known:
    /// `pad` must be `from.finger_center()`.
    pub(crate) fn probe_from_pad(&self, from: Pose, pad: [f64; 2], v: Twist) -> MotionProbe {
        debug_assert_eq!(pad, from.finger_center());
        let path = PadPath::from_pad(pad, v);
        MotionProbe {
            from,
            v,
            path,
            start: self.fingers.h(path.at(0.0), v),
            end: std::cell::OnceCell::new(),
        }
    }

    /// [`MotionValidator::check_cone`] of a probed motion.
    pub fn check_cone_probed(
        &self,
        probe: &MotionProbe,
        pusher: &Pusher,
    ) -> Result<(), MotionFault> {
        let (path, v) = (&probe.path, probe.v);
        let margin_ok = |s: f64, margin: f64| -> Result<(), MotionFault> {
            if margin >= -CONE_TOLERANCE {
                Ok(())
            } else {
                Err(MotionFault::OutsideCone { s, margin })
            }
        };
        let at = |s: f64| margin_ok(s, pusher.wrench_margin(self.fingers.h(path.at(s), v)));
        margin_ok(0.0, pusher.wrench_margin(probe.start))?;
        // Most motions tried are outside every cone at their start: the
        // end is computed for the first pusher that holds there.
        let end = *probe.end.get_or_init(|| self.fingers.h(path.at(1.0), v));
        margin_ok(1.0, pusher.wrench_margin(end))?;
        let Some((c0, w)) = path.turn else {
            return Ok(()); // H(p) v is constant along a translation.
        };
        let p = path.start;
        let e1 = [p[0] - c0[0], p[1] - c0[1]];
        let e2 = [-e1[1], e1[0]];
        let k = pusher.moment_scale();
        let b_vec = [e1[1], -e1[0], (c0[0] * e1[0] + c0[1] * e1[1]) / k];
        let c_vec = [e2[1], -e2[0], (c0[0] * e2[0] + c0[1] * e2[1]) / k];
        let dot = |n: [f64; 3], x: [f64; 3]| n[0] * x[0] + n[1] * x[1] + n[2] * x[2];
        for con in pusher.scaled_constraints() {
            let b = w * dot(con.normal, b_vec);
            let c = w * dot(con.normal, c_vec);
            let phi0 = c.atan2(b); // maximum of b cos φ + c sin φ
            let candidates: &[f64] = if con.equality {
                &[phi0, phi0 + PI]
            } else {
                &[phi0 + PI]
            };
            for &phi in candidates {
                if let Some(s) = fraction_in_interval(phi, w) {
                    at(s)?;
                }
            }
        }
        Ok(())
    }

    /// [`MotionValidator::check_push`] of a probed motion.
    pub fn check_push_probed(
        &self,
        probe: &MotionProbe,
        pusher: &Pusher,
        model: PushModel,
    ) -> Result<(), MotionFault> {
        match model {
            PushModel::RobustCone => {
                self.check_cone_probed(probe, pusher)?;
                self.check_fingers(probe.from, probe.v, pusher)
            }
            _ => self.check_push_unprobed(probe.from, probe.v, pusher, model),
        }
    }

    /// [`MotionValidator::check_push_and_pad`] of a motion of which the
    /// caller knows what `known` says: when the whole push holds, only the
    /// pad is checked; when the model holds, the fingers and the pad.
    /// Under robust cones a part of a motion whose push held holds, since
    /// the cone and the fingers' clearance are checked exactly along the
    /// whole motion. Eq. (7) is checked at points spaced along the motion
    /// itself, so a part of a push that held is known to hold only within
    /// eq. (7)'s closed-form reach ([`MotionValidator::dynamics_reach`]);
    /// the caller says so. The fault, if any, says whether the push held
    /// ([`PushAndPad`]).
    pub fn check_part_push_and_pad(
        &self,
        from: Pose,
        v: Twist,
        pusher: &Pusher,
        model: PushModel,
        known: KnownPush,
    ) -> Result<(), PushAndPad> {
        self.check_part_push_and_pad_from(from, None, v, pusher, model, known)
    }

    /// [`MotionValidator::check_part_push_and_pad`] with the pads'
    /// clearance at `from` ([`MotionValidator::clearance`]) known to the
    /// caller, who checks many pushes from one pose.
    pub(crate) fn check_part_push_and_pad_from(
        &self,
        from: Pose,
        start_clearance: Option<f64>,
        v: Twist,
        pusher: &Pusher,
        model: PushModel,
        known: KnownPush,
    ) -> Result<(), PushAndPad> {
        let pad = || {
            self.check_pad_on(&PadPath::new(from, v), v, start_clearance)
                .map_err(PushAndPad::Pad)
        };
        match known {
            // Only the pad: the wrenches of a probe are not needed.
            KnownPush::Push => return pad(),
            KnownPush::Model => {
                self.check_fingers(from, v, pusher)
                    .map_err(PushAndPad::Push)?;
                return pad();
            }
            KnownPush::Nothing => {}
        }
        if model != PushModel::RobustCone {
            return match self.check_push_unprobed(from, v, pusher, model) {
                Err(fault) => Err(PushAndPad::Push(fault)),
                Ok(()) => pad(),
            };
        }
        let probe = self.probe(from, v);
        self.check_push_probed(&probe, pusher, model)
            .map_err(PushAndPad::Push)?;
        self.check_pad_on(&probe.path, probe.v, start_clearance)
            .map_err(PushAndPad::Pad)
    }

    /// [`MotionValidator::check_pad`] of a probed motion.
    pub fn check_pad_probed(&self, probe: &MotionProbe) -> Result<(), MotionFault> {
        self.check_pad_on(&probe.path, probe.v, None)
    }
}
