//! Contact models (the paper's §IV-A, docs/design.md §3): the finger pads' ellipsoidal
//! limit surface, the pushers' generalized friction cones and their margins.

mod balance;
mod finger;
mod margin;
mod pusher;

pub use balance::GravityBalance;
pub use finger::FingerLimitSurface;
pub use pusher::{Pusher, PusherError, PusherGeometry};
