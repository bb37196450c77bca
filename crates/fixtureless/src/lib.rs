//! # fixtureless
//!
//! Robust regrasp planning for a parallel-jaw gripper by *fixtureless
//! fixturing* (N. Chavan-Dafle and A. Rodriguez, "Regrasping by Fixtureless
//! Fixturing", IEEE CASE 2018): the robot pushes the held object against a
//! fixed feature so that the object sticks to the feature while the fingers
//! slide over it. Plans built from robust motion cones hold whatever the
//! object's mass, the grasp force and the finger friction are.
//!
//! The flow, one module each:
//!
//! 1. [`task`]: the TOML task file and its validation into a [`task::Task`];
//! 2. [`geometry`] and [`se2`]: the object's polygon and planar rigid motions
//!    in the paper's `θ_y` convention;
//! 3. [`contact`]: the finger limit surface map `H(p)` and the pushers'
//!    generalized friction cones `W`;
//! 4. [`cone`]: robust motion cones `V_j(q) = cone{H(p)⁻¹ w_i}` —
//!    generation, membership, projection;
//! 5. [`dynamics`]: the parameter-dependent check of eq. (7);
//! 6. [`planner`]: T-RRT* over robust motion cones (the paper's Alg. 1),
//!    with exact motion validation and a status for every outcome;
//! 7. [`plan`]: the plan file format and its independent verification.
//!
//! ```
//! use fixtureless::examples::EXAMPLES;
//! use fixtureless::planner::{PlannerStatus, TrrtStar};
//!
//! let task = EXAMPLES[0].task().unwrap(); // the square prism, goal [20, 0, 0]
//! let outcome = TrrtStar::new(&task, task.planner.clone()).unwrap().solve();
//! assert_eq!(outcome.status, PlannerStatus::Solved);
//! let plan = fixtureless::plan::PlanFile::from_outcome(&task, 1, &outcome);
//! assert!(fixtureless::plan::verify(&task, &plan).ok());
//! ```
//!
//! Conventions are those of the project's DESIGN notes: lengths in mm,
//! angles about `+Y` (clockwise as drawn with `x` right and `z` up), degrees
//! in files, radians inside.

#![warn(missing_docs)]

pub mod cone;
pub mod contact;
pub mod dynamics;
pub mod examples;
pub mod execute;
pub mod geometry;
pub mod plan;
pub mod planner;
pub mod render;
pub mod se2;
pub mod task;

#[cfg(test)]
mod testing;
