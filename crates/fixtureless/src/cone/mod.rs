//! Robust motion cones (the paper's §IV-D, DESIGN §4) and the small cone
//! kernel they share with the friction cones.

mod motion_cone;
mod polycone;

pub use motion_cone::{MotionCone, MEMBERSHIP_TOLERANCE};
pub use polycone::{Constraint, PolyCone, Projection, Vec3, MAX_CONSTRAINTS, MAX_GENERATORS};
