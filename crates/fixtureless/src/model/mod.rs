//! The model (layer 2 of docs/design.md): what a regrasp problem and its
//! answer are, on top of the mechanics — the validated [`Task`], the goal
//! test, the in-memory [`Plan`] with its cost and switch rules, and state
//! and motion validity (OMPL's `StateValidityChecker` and `MotionValidator`).

pub mod carry;
pub mod feature;
pub mod goal;
pub mod plan;
pub mod task;
pub mod validity;

pub use carry::box_carry_margin;
pub(crate) use carry::check_start_is_carried;
pub use feature::{
    clearing_width, ledge_stretch_start, not_provided, object_pose_on_feature, Feature, FeatureKind,
};
pub use goal::{GoalBox, GoalRegion};
pub use plan::{
    continuous_angles, edge_cost, plan_cost, pusher_switches, Plan, PlanStep, Propagation, Segment,
    SAME_PUSHER_COST, SWITCH_COST,
};
pub use task::{
    describe_balance, Fingers, ObjectModel, PadFit, Task, Uncertainty, DEFAULT_ANGLE_TOLERANCE_DEG,
    DEFAULT_POSITION_TOLERANCE, DEFAULT_PRESSURE_CONSTANT, GEOMETRY_TOLERANCE,
};
pub use validity::{
    GravityOrientation, KnownPush, MotionFault, MotionProbe, MotionValidator, PushAndPad,
    PushModel, DYNAMICS_RESOLUTION,
};
