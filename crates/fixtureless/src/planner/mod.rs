//! Regrasp planning over robust motion cones (DESIGN §6): the planning
//! vocabulary of OMPL — settings, a state validity checker and motion
//! validator, the planner, its termination conditions and its status.

pub mod settings;
pub mod status;
pub mod trrt_star;
pub mod validity;

pub use settings::{PlannerSettings, Propagation};
pub use status::{plan_cost, pusher_switches, PlanStep, PlannerOutcome, PlannerStatus, TreeNode};
pub use trrt_star::{SetupError, TrrtStar};
pub use validity::{GravityOrientation, MotionFault, MotionValidator, DYNAMICS_RESOLUTION};
