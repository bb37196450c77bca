//! Files (layer 4 of docs/design.md): the task file (TOML), the plan file
//! and the motion file (JSON), and the resolved task that `check --json`
//! prints. Names become indices and degrees radians here, once, in both
//! directions.

pub mod motion_file;
pub mod plan_file;
pub mod resolved;
pub mod task_file;

pub use motion_file::{MotionFile, WaypointRecord};
pub use plan_file::{ParametersRecord, PlanFile, PlanStats, StepRecord};
pub use resolved::ResolvedTask;
pub use task_file::{load_task, task_from_toml, LoadedTask};
