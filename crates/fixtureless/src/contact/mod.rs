//! Contact models (the paper's §IV-A, docs/design.md §3): the finger pads' ellipsoidal
//! limit surface and the pushers' generalized friction cones.

mod balance;
mod finger;
mod pusher;

pub use balance::GravityBalance;
pub use finger::FingerLimitSurface;
pub use pusher::{Pusher, PusherError, PusherGeometry};
