//! State validity and motion validation (OMPL's `StateValidityChecker` and
//! `MotionValidator`): the grasp is maintained and a constant-twist motion
//! stays inside one pusher's robust motion cone all along.
//!
//! Both checks are exact up to tolerance, not sampled at a resolution, so the
//! planner and `verify` can never disagree because of a step size:
//!
//! - **Cone.** Along `q(s) = q_a · exp(s v)`, `s ∈ [0, 1]`, the pads' centre
//!   in O turns about the twist's instantaneous centre `c₀ = (v_z, −v_x)/ω`:
//!   `p(s) = c₀ + R(−sω) d_a`, `d_a = p_a − c₀`. With `d = p − c₀` the
//!   required wrench is `H(p) v = ω (d_z, −d_x, (r c)² + |d|² + c₀ · d)`,
//!   affine in `(cos sω, sin sω)`. Each facet inequality of `W` is therefore
//!   `a + b cos φ + c sin φ ≥ 0` on `φ ∈ [0, ω]`, whose minimum is at an end
//!   or at `φ = atan2(c, b) + π`; the margin is evaluated there directly.
//!   For a pure translation `H(p) v` is constant.
//! - **Pad.** The pad's clearance (signed distance of its centre to the
//!   boundary minus its radius) is 1-Lipschitz in the centre, which moves at
//!   constant speed `|u|`; intervals are bisected until the Lipschitz bound
//!   proves the clearance non-negative or a sample shows it negative.

mod cone_reach;
mod dynamics_reach;
mod fault;
mod fingers;
mod pad_path;
mod probe;

pub use fault::MotionFault;
pub use probe::{KnownPush, MotionProbe, PushAndPad};

use super::feature::Feature;
use super::task::{Task, GEOMETRY_TOLERANCE};
use crate::cone::MotionCone;
use crate::contact::{FingerLimitSurface, Pusher};
use crate::dynamics::{least_stable_push_margin, PhysicalParameters};
use crate::geometry::Polygon;
use crate::se2::{Metric, Pose, Twist};
use pad_path::{prove_clearance_from, PadPath, Unproved};

mod push_model;
pub use push_model::{GravityOrientation, PushModel};

/// Spacing (mm, in the task's metric) of the points at which eq. (7) is
/// checked along a motion; eq. (7) is not a cone in twist space, so it is
/// checked at points (both ends included), the same ones in planning,
/// `verify` and `sweep`.
pub const DYNAMICS_RESOLUTION: f64 = 0.25;

/// Checks states and motions of one task. It owns what it needs of the
/// task (`Send + Sync + 'static`).
#[derive(Debug, Clone)]
pub struct MotionValidator {
    polygon: Polygon,
    pad_radius: f64,
    center_of_mass: [f64; 2],
    metric: Metric,
    fingers: FingerLimitSurface,
    /// The task's orientation error (rad): eq. (7) must hold for every
    /// gravity direction within it.
    orientation_error: f64,
    /// The task's features, where the pushers rest (see `fingers.rs`).
    features: std::sync::Arc<[Feature]>,
    /// The features the fingers must stay out of: those they cannot pass
    /// beside.
    finger_features: std::sync::Arc<[Feature]>,
    /// The floor the pads and fingers must stay above, when a feature's
    /// height gives it.
    floor: Option<f64>,
    /// How far the fingers reach from the pads (mm): the object's
    /// diameter, so that they reach past it to the palm.
    finger_length: f64,
}

/// Relative tolerance of cone checks along motions.
const CONE_TOLERANCE: f64 = crate::cone::MEMBERSHIP_TOLERANCE;

impl MotionValidator {
    /// A validator for `task`.
    pub fn new(task: &Task) -> Self {
        MotionValidator {
            polygon: task.object.polygon.clone(),
            pad_radius: task.fingers.radius,
            center_of_mass: task.object.center_of_mass,
            metric: task.metric(),
            fingers: task.limit_surface(),
            orientation_error: task.orientation_error,
            features: task.features.clone().into(),
            finger_features: task.finger_blocking_features().into(),
            floor: task.floor(),
            finger_length: task.object.polygon.diameter(),
        }
    }

    /// Pad clearance (mm) at configuration `q`.
    #[inline]
    pub fn clearance(&self, q: Pose) -> f64 {
        self.polygon
            .disk_clearance(q.finger_center(), self.pad_radius)
    }

    /// Whether the grasp is maintained at `q`: the whole pad on the object.
    #[inline]
    pub fn state_valid(&self, q: Pose) -> bool {
        Self::clearance_holds(self.clearance(q))
    }

    /// Whether a pads' clearance ([`MotionValidator::clearance`]) keeps
    /// the grasp: [`MotionValidator::state_valid`] of a pose whose
    /// clearance the caller has computed.
    #[inline]
    pub fn clearance_holds(clearance: f64) -> bool {
        clearance >= -GEOMETRY_TOLERANCE
    }

    /// The signed margin of twist `v` in `pusher`'s robust motion cone
    /// with the pads at `pad` (object frame; [`MotionCone::margin`], without
    /// building the cone's generators).
    #[inline]
    pub fn cone_margin(&self, pusher: &Pusher, pad: [f64; 2], v: Twist) -> f64 {
        pusher.wrench_margin(self.fingers.h(pad, v))
    }

    /// The robust motion cone of `pusher` at `q`.
    #[inline]
    pub fn cone<'a>(&self, pusher: &'a Pusher, q: Pose) -> MotionCone<'a> {
        MotionCone::new(pusher, self.fingers, q.finger_center())
    }

    /// The whole motion `q(s) = from · exp(s v)`: inside the cone of
    /// `pusher`, with the pad on the object and the fingers clear of the
    /// features and the floor ([`MotionValidator::check_fingers`]) for all
    /// `s ∈ [0, 1]`.
    pub fn check_motion(&self, from: Pose, v: Twist, pusher: &Pusher) -> Result<(), MotionFault> {
        self.check_cone(from, v, pusher)?;
        self.check_pad(from, v)?;
        self.check_fingers(from, v, pusher)
    }

    /// Cone membership all along the motion (exact, see the module docs).
    pub fn check_cone(&self, from: Pose, v: Twist, pusher: &Pusher) -> Result<(), MotionFault> {
        self.check_cone_probed(&self.probe(from, v), pusher)
    }

    /// The points `s ∈ [0, 1]` at which eq. (7) is checked along `v`.
    pub fn dynamics_points(&self, v: Twist) -> impl Iterator<Item = f64> {
        let len = self.metric.twist_norm(v);
        let n = ((len / DYNAMICS_RESOLUTION).ceil() as usize).clamp(1, 100_000);
        (0..=n).map(move |k| k as f64 / n as f64)
    }

    /// Eq. (7) at fraction `s` of the motion: the margin of the pusher
    /// wrench that balances the finger friction and gravity.
    pub fn push_margin_at(
        &self,
        from: Pose,
        v: Twist,
        s: f64,
        pusher: &Pusher,
        params: PhysicalParameters,
        gravity: GravityOrientation,
    ) -> f64 {
        self.push_margin_tilted(from, v, s, pusher, params, gravity, 0.0)
    }

    /// [`MotionValidator::push_margin_at`] with the world tilted: gravity
    /// turned by `tilt` (rad, about `+Y`, the paper's sense) from its
    /// direction under `gravity`, as when the wrist is off by that much.
    #[allow(clippy::too_many_arguments)]
    pub fn push_margin_tilted(
        &self,
        from: Pose,
        v: Twist,
        s: f64,
        pusher: &Pusher,
        params: PhysicalParameters,
        gravity: GravityOrientation,
        tilt: f64,
    ) -> f64 {
        let path = PadPath::new(from, v);
        self.push_margin_on(
            &path,
            from,
            v,
            s,
            pusher,
            &[params],
            gravity,
            tilt,
            f64::NEG_INFINITY,
        )
    }

    /// The least eq. (7) margin over `params` at fraction `s` of the
    /// motion: the pad position and gravity are the same for every set, so
    /// they are found once ([`least_stable_push_margin`], which stops at
    /// the first margin below `stop_below`).
    #[allow(clippy::too_many_arguments)]
    fn push_margin_on(
        &self,
        path: &PadPath,
        from: Pose,
        v: Twist,
        s: f64,
        pusher: &Pusher,
        params: &[PhysicalParameters],
        gravity: GravityOrientation,
        tilt: f64,
        stop_below: f64,
    ) -> f64 {
        let pad = path.at(s);
        let margin = |g: [f64; 2]| {
            least_stable_push_margin(
                pusher,
                self.fingers,
                pad,
                self.center_of_mass,
                g,
                params,
                v,
                stop_below,
            )
        };
        // Every direction is checked (the margin reported is the least).
        self.gravity_directions(from, v, s, pusher, gravity, tilt)
            .as_slice()
            .iter()
            .fold(f64::INFINITY, |least, &g| nan_min(least, margin(g)))
    }

    /// The eq. (7) margin of `model` at fraction `s` of the motion: the
    /// parameters' (gripper upright), or the worst over the box's corners
    /// (pusher normal up); `None` for the robust-cone model, which has no
    /// eq. (7).
    pub fn model_margin_at(
        &self,
        from: Pose,
        v: Twist,
        s: f64,
        pusher: &Pusher,
        model: PushModel,
    ) -> Option<f64> {
        let path = PadPath::new(from, v);
        let on = |params: &[PhysicalParameters], gravity| {
            self.push_margin_on(
                &path,
                from,
                v,
                s,
                pusher,
                params,
                gravity,
                0.0,
                f64::NEG_INFINITY,
            )
        };
        match model {
            PushModel::RobustCone => None,
            PushModel::StablePush(p) => Some(on(&[p], GravityOrientation::Upright)),
            PushModel::BoxCones(b) => Some(on(&b.corners(), GravityOrientation::Balancing)),
        }
    }

    /// Eq. (7) along the whole motion, at [`MotionValidator::dynamics_points`]:
    /// the pusher sticks for every one of the parameter sets `params` (one
    /// set, or a box's corners) and the orientation.
    pub fn check_stable_push(
        &self,
        from: Pose,
        v: Twist,
        pusher: &Pusher,
        params: &[PhysicalParameters],
        gravity: GravityOrientation,
    ) -> Result<(), MotionFault> {
        let path = PadPath::new(from, v);
        // Ends first: most candidates fail there.
        for s in [0.0, 1.0].into_iter().chain(self.dynamics_points(v)) {
            if self.surely_stable_on(&path, from, v, s, pusher, params, gravity) {
                continue;
            }
            let margin = self.push_margin_on(
                &path,
                from,
                v,
                s,
                pusher,
                params,
                gravity,
                0.0,
                -CONE_TOLERANCE,
            );
            // NaN (parameters outside the domain) is no margin: it slips.
            if margin.is_nan() || margin < -CONE_TOLERANCE {
                return Err(MotionFault::Slips { s, margin });
            }
        }
        Ok(())
    }

    /// The push `from · exp(s v)` under `model`, without the pad check: the
    /// robust cone all along, or eq. (7) at [`MotionValidator::dynamics_points`].
    pub fn check_push(
        &self,
        from: Pose,
        v: Twist,
        pusher: &Pusher,
        model: PushModel,
    ) -> Result<(), MotionFault> {
        match model {
            PushModel::RobustCone => self.check_push_probed(&self.probe(from, v), pusher, model),
            _ => self.check_push_unprobed(from, v, pusher, model),
        }
    }

    /// [`MotionValidator::check_push`] under eq. (7), which has no use for
    /// a probe.
    pub(super) fn check_push_unprobed(
        &self,
        from: Pose,
        v: Twist,
        pusher: &Pusher,
        model: PushModel,
    ) -> Result<(), MotionFault> {
        match model {
            PushModel::RobustCone => self.check_cone(from, v, pusher),
            PushModel::StablePush(params) => {
                self.check_stable_push(from, v, pusher, &[params], GravityOrientation::Upright)
            }
            PushModel::BoxCones(b) => {
                self.check_stable_push(from, v, pusher, &b.corners(), GravityOrientation::Balancing)
            }
        }?;
        self.check_fingers(from, v, pusher)
    }

    /// The push under `model` and the pad on the object, all along it.
    pub fn check_push_and_pad(
        &self,
        from: Pose,
        v: Twist,
        pusher: &Pusher,
        model: PushModel,
    ) -> Result<(), MotionFault> {
        self.check_part_push_and_pad(from, v, pusher, model, KnownPush::Nothing)
            .map_err(PushAndPad::fault)
    }

    /// Pad fit all along the motion (Lipschitz bisection).
    pub fn check_pad(&self, from: Pose, v: Twist) -> Result<(), MotionFault> {
        self.check_pad_on(&PadPath::new(from, v), v, None)
    }

    /// [`MotionValidator::check_pad`] along `path`; `start_clearance`, when
    /// the caller knows it, is [`MotionValidator::clearance`] at its start.
    pub(super) fn check_pad_on(
        &self,
        path: &PadPath,
        v: Twist,
        start_clearance: Option<f64>,
    ) -> Result<(), MotionFault> {
        let (polygon, r) = (&self.polygon, self.pad_radius);
        let clearance = |s: f64| polygon.disk_clearance(path.at(s), r);
        let c_start = start_clearance.unwrap_or_else(|| clearance(0.0));
        debug_assert_eq!(c_start.to_bits(), clearance(0.0).to_bits());
        prove_clearance_from(path.speed(v), c_start, clearance).map_err(|e| match e {
            Unproved::Below { s, clearance } => MotionFault::PadOff { s, clearance },
            Unproved::Stalled { s } => MotionFault::PadUnproven { s },
        })
    }
}

#[cfg(test)]
mod tests;

/// The lesser of two margins, NaN when either is (`f64::min` would drop the
/// NaN and keep the other margin, certifying a push it never checked).
fn nan_min(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else {
        a.min(b)
    }
}
