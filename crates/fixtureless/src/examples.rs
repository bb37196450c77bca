//! The paper's three regrasps (Table II), built into the library so that the
//! default job and the tests run anywhere. The files live in the crate's
//! `tasks/` folder (so the crate packages on its own); the repository's
//! `examples/tasks/` links to it.

use crate::error::Error;
use crate::io::LoadedTask;
use crate::model::Task;
use crate::planner::PlannerSettings;

/// A built-in example task.
#[derive(Debug, Clone, Copy)]
pub struct Example {
    /// The file name under `tasks/` (and the repository's `examples/tasks/`).
    pub file: &'static str,
    /// The TOML text.
    pub toml: &'static str,
    /// The paper's median plan time with robust motion cones (Table II), s.
    pub paper_time_s: f64,
    /// The paper's median time with the prior planners' propagation, s.
    pub paper_prior_time_s: f64,
    /// Pusher switches in the paper's plan (Figs. 4–6).
    pub paper_switches: usize,
}

impl Example {
    /// Parses and validates the example's task.
    pub fn task(&self) -> Result<Task, Error> {
        self.load().map(|l| l.task)
    }

    /// The example's planner settings (its `[planner]` table).
    pub fn settings(&self) -> Result<PlannerSettings, Error> {
        self.load().map(|l| l.settings)
    }

    /// Parses and validates the example: task and settings.
    pub fn load(&self) -> Result<LoadedTask, Error> {
        LoadedTask::from_toml_str(self.toml, self.file)
    }
}

/// The paper's three regrasps, in Table II's order.
pub const EXAMPLES: [Example; 3] = [
    Example {
        file: "square-prism-offset.toml",
        toml: include_str!("../tasks/square-prism-offset.toml"),
        paper_time_s: 0.39,
        paper_prior_time_s: 2.83,
        paper_switches: 0,
    },
    Example {
        file: "rectangular-prism-general.toml",
        toml: include_str!("../tasks/rectangular-prism-general.toml"),
        paper_time_s: 0.65,
        paper_prior_time_s: 2.54,
        paper_switches: 0,
    },
    Example {
        file: "t-shape.toml",
        toml: include_str!("../tasks/t-shape.toml"),
        paper_time_s: 0.60,
        paper_prior_time_s: 0.82,
        paper_switches: 1,
    },
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn examples_validate_and_all_pushers_are_balanced() {
        for ex in EXAMPLES {
            let t = ex.task().unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(t.usable_pushers().len(), t.pushers.len(), "{}", ex.file);
            assert!(t.warnings().is_empty());
        }
    }

    #[test]
    fn t_shape_centre_of_mass_is_below_the_bar_centre() {
        let t = EXAMPLES[2].task().unwrap();
        let c = t.object.center_of_mass;
        assert!((c[0] + 22.5).abs() < 1e-9);
        // Bar 1750 mm² at z = 0, stem 625 mm² at z = −25.
        assert!((c[1] - (-25.0 * 625.0 / 2375.0)).abs() < 1e-9);
    }
}
