//! Robust motion cones (the paper's §IV-D, docs/design.md §4), built on
//! the small cone kernel of [`crate::polycone`].

mod motion_cone;

pub use crate::polycone::{
    Constraint, PolyCone, Projection, Vec3, MAX_CONSTRAINTS, MAX_GENERATORS,
};
pub use motion_cone::{ConeProjection, MotionCone, MEMBERSHIP_TOLERANCE};
