//! Why a motion is invalid.

use std::fmt;

/// Why a motion is invalid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MotionFault {
    /// The twist leaves the pusher's robust motion cone at fraction `s` of
    /// the motion, with the given (negative) margin.
    OutsideCone {
        /// Fraction of the motion, in `[0, 1]`.
        s: f64,
        /// Cone margin there (negative).
        margin: f64,
    },
    /// The pusher slips at fraction `s`: the eq. (7) wrench leaves its
    /// friction cone (margin negative).
    Slips {
        /// Fraction of the motion, in `[0, 1]`.
        s: f64,
        /// Eq. (7) margin there (negative).
        margin: f64,
    },
    /// The pad's clearance could not be proved non-negative within the
    /// evaluation budget: it runs within the tolerance of the boundary over
    /// a stretch of the motion (treated as invalid: it cannot be
    /// certified).
    PadUnproven {
        /// Fraction of the motion where the proof stalled.
        s: f64,
    },
    /// The pad leaves the object at fraction `s`, by `-clearance` mm.
    PadOff {
        /// Fraction of the motion, in `[0, 1]`.
        s: f64,
        /// Pad clearance there, mm (negative).
        clearance: f64,
    },
    /// A pad, or the finger reaching up from it, runs into the feature at
    /// fraction `s` (the feature is at least as deep as the object is
    /// thick, so the fingers cannot pass beside it); `clearance` is its
    /// distance from the feature's solid less the pad radius (negative, or
    /// about zero when the pad grazes it over a stretch).
    FingersInFeature {
        /// Fraction of the motion, in `[0, 1]`.
        s: f64,
        /// Clearance there, mm.
        clearance: f64,
    },
    /// A pad, or the finger reaching up from it, reaches below the floor
    /// (`[feature] height` given) at fraction `s`; `clearance` is its
    /// height above the floor less the pad radius.
    FingersBelowFloor {
        /// Fraction of the motion, in `[0, 1]`.
        s: f64,
        /// Clearance there, mm.
        clearance: f64,
    },
}

impl MotionFault {
    /// The fraction of the motion at which the fault was found.
    pub fn at(&self) -> f64 {
        match *self {
            MotionFault::OutsideCone { s, .. }
            | MotionFault::Slips { s, .. }
            | MotionFault::PadUnproven { s }
            | MotionFault::PadOff { s, .. }
            | MotionFault::FingersInFeature { s, .. }
            | MotionFault::FingersBelowFloor { s, .. } => s,
        }
    }
}

impl fmt::Display for MotionFault {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MotionFault::OutsideCone { s, margin } => write!(
                f,
                "the twist leaves the pusher's robust motion cone at {:.1}% of the step (margin {margin:.3e})",
                100.0 * s
            ),
            MotionFault::Slips { s, margin } => write!(
                f,
                "the pusher slips at {:.1}% of the step: the eq. (7) wrench leaves its friction cone (margin {margin:.3e})",
                100.0 * s
            ),
            MotionFault::PadUnproven { s } => write!(
                f,
                "the finger pad's clearance cannot be proved near {:.1}% of the step: it runs along the object's boundary",
                100.0 * s
            ),
            MotionFault::PadOff { s, clearance } => write!(
                f,
                "the finger pad leaves the object at {:.1}% of the step (by {:.4} mm)",
                100.0 * s,
                -clearance
            ),
            MotionFault::FingersInFeature { s, clearance } => write!(
                f,
                "a finger runs into the feature at {:.1}% of the step (clearance {:.4} mm): the feature is at least as deep as the object is thick, so the fingers cannot pass beside it",
                100.0 * s,
                clearance
            ),
            MotionFault::FingersBelowFloor { s, clearance } => write!(
                f,
                "a finger reaches below the floor at {:.1}% of the step (clearance {:.4} mm): the ledge is not tall enough for the fingers to reach past it",
                100.0 * s,
                clearance
            ),
        }
    }
}
