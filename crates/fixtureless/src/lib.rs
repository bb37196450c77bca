//! # fixtureless
//!
//! Robust regrasp planning for a parallel-jaw gripper by *fixtureless
//! fixturing* (N. Chavan-Dafle and A. Rodriguez, "Regrasping by Fixtureless
//! Fixturing", IEEE CASE 2018): the robot pushes the held object against a
//! fixed feature so that the object sticks to the feature while the fingers
//! slide over it. Plans built from robust motion cones hold whatever the
//! object's mass, the grasp force and the finger friction are.
//!
//! The modules in layers (docs/design.md §9); a module uses only its own
//! layer's and those below, and no two folders use each other:
//!
//! 0. **Mechanics**: [`se2`] (poses, body twists, the metric),
//!    [`geometry`] (the object's polygon), [`polycone`] (the small cone
//!    kernel), [`contact`] (the pads' limit surface `H(p)`, the pushers'
//!    friction cones `W`), [`cone`] (robust motion cones
//!    `V_j(q) = cone{H(p)⁻¹ w_i}`), [`dynamics`] (eq. 7); and [`error`],
//!    the one error type everything returns.
//! 1. **Model**: [`model`]: the validated task, the goal test, the
//!    in-memory plan with its cost and switch rules, state and motion
//!    validity.
//! 2. **Algorithms**: [`planner`] (T-RRT* over robust motion cones, the
//!    paper's Alg. 1, with a status for every outcome, cancellable, and
//!    batch planning in parallel), [`verify`], [`sweep`], [`execute`].
//! 3. **Presentation and files**: [`render`] (the paper's figures, an
//!    animated page), [`io`] (task, plan and motion files, the resolved
//!    task) and the built-in [`examples`].
//!
//! ## The flow
//!
//! | step | call | gives |
//! | --- | --- | --- |
//! | read and validate a task file | [`io::LoadedTask::load`] (or [`io::task_from_toml`]) | [`model::Task`] and [`planner::PlannerSettings`] |
//! | plan | [`planner::TrrtStar::new`] then [`planner::TrrtStar::solve`] ([`planner::plan_many`] for many at once) | [`planner::PlannerOutcome`]: a [`planner::PlannerStatus`] and a [`model::Plan`] |
//! | verify | [`verify::verify`] | the faults, none for a plan that holds |
//! | save, reload | [`io::PlanFile::from_outcome`], [`io::PlanFile::to_json`], [`io::PlanFile::load`] | the plan file other tools read |
//! | check over parameters | [`sweep::sweep`] | where eq. (7) holds and where it slips |
//! | execute against the ledge | [`execute::execute`] | [`execute::Motion`]: the gripper's waypoints, pushes and transfers |
//! | render | [`render::plan_svg`], [`render::cone_svg`], [`render::plan_html`] | the paper's figures and the animated page |
//! | map many goals | [`atlas::Atlas`] ([`atlas`]) | the regrasp atlas |
//!
//! `examples/plan_task.rs` runs it end to end (`cargo run --release -p
//! fixtureless --example plan_task -- TASK.toml OUT_DIR`). In short:
//!
//! ```
//! use fixtureless::examples::EXAMPLES;
//! use fixtureless::io::PlanFile;
//! use fixtureless::planner::{PlannerStatus, TrrtStar};
//! use std::sync::Arc;
//!
//! let loaded = EXAMPLES[0].load().unwrap(); // the square prism, goal [20, 0, 0]
//! let task = Arc::new(loaded.task);
//! let outcome = TrrtStar::new(Arc::clone(&task), loaded.settings).unwrap().solve();
//! assert_eq!(outcome.status, PlannerStatus::Solved);
//! let file = PlanFile::from_outcome(&task, 1, &outcome);
//! assert!(file.verify(&task).ok());
//! // Verified once; execute and sweep take the verified plan.
//! let verified = fixtureless::verify::verified(&task, outcome.plan.clone()).unwrap();
//! let motion = fixtureless::execute::execute(
//!     &verified,
//!     &fixtureless::execute::ExecuteSettings::default(),
//! )
//! .unwrap();
//! assert!(motion.waypoints.len() > 2);
//! let svg = fixtureless::render::plan_svg(&task, &outcome.plan).unwrap();
//! assert!(svg.contains("<svg"));
//! ```
//!
//! Conventions are the paper's (docs/design.md §2): lengths in mm, angles
//! about `+Y` (clockwise as drawn with `x` right and `z` up), degrees in
//! files, radians inside.

#![warn(missing_docs)]

// Layer 0: mechanics.
pub mod cone;
pub mod contact;
pub mod dynamics;
pub mod error;
pub mod geometry;
pub mod limits;
pub mod polycone;
pub mod se2;

// Layer 1: model.
pub mod model;

// Layer 2: algorithms.
pub mod atlas;
pub mod execute;
pub mod planner;
pub mod sweep;
pub mod verify;

// Layer 3: presentation and files.
#[cfg(feature = "import")]
pub mod cad;
pub mod examples;
pub mod io;
pub mod render;

pub use error::{Error, ErrorKind};

#[cfg(test)]
mod testing;
