//! Regrasp planning over robust motion cones (docs/design.md §6), in OMPL's
//! vocabulary: the settings, the space information ([`space`]: task, goal
//! region, validator, usable pushers), a state sampler, a nearest-neighbour
//! structure behind a trait, the tree, one propagator per mode, path
//! simplification, the termination condition, the planner loop, its
//! status, and batch planning in parallel.

pub mod batch;
pub mod diagnose;
mod dominance;
mod fewest_switches;
mod goal_centre;
mod goal_connect;
mod long_pushes;
pub mod nearest;
mod pad_cone;
mod pad_distance;
mod pad_links;
mod preferred_margin;
mod propagation;
mod roadmap;
mod robot_time;
mod sampler;
mod search;
pub mod settings;
mod simplify;
pub mod space;
pub mod status;
pub mod switch_bound;
pub mod termination;
mod transition;
mod tree;
pub mod trrt_star;

pub use batch::{plan_many, plan_many_with, BatchOptions, Query};
pub use diagnose::{diagnose, Spelling};
pub use nearest::{LinearNearest, NearestNeighbors};
pub use settings::{Objective, PlannerSettings, Propagation, Stop};
pub use space::pad_can_reach;
pub use status::{PlannerOutcome, PlannerStatus, TreeNode};
pub use switch_bound::{segments_needed, switch_lower_bound, PadReach};
pub use termination::{CancelToken, Termination};
pub use trrt_star::{plan, TrrtStar};
