//! Best-known plans: `bench --reference FILE` plans every task with
//! every mode of the planner at long budgets and keeps the fewest switches
//! any verified plan needed, and prints each task's gap to them; `bench
//! --gap-to FILE` prints the gaps alone.
//!
//! The file (JSON) is keyed by task name and goal, so a reference made on
//! one draw of the random families is read back only for the same tasks:
//!
//! ```json
//! {"about": "...", "tasks": [{"task": "nut-1-0", "goal": [x, z, theta_deg],
//!   "switches": 0, "mode": "long pushes off, 10x budget", "seed": 3}]}
//! ```

use anyhow::{Context, Result};
use fixtureless::io::LoadedTask;
use fixtureless::planner::{plan_many, BatchOptions, PlannerSettings, Query};
use fixtureless::verify::verify;
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::sync::Arc;

/// One task's best-known plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Entry {
    /// Task name.
    pub task: String,
    /// Goal `[x mm, z mm, θ deg]`.
    pub goal: [f64; 3],
    /// The fewest pusher switches of any verified plan found.
    pub switches: usize,
    /// The mode that found it.
    pub mode: String,
    /// Its seed.
    pub seed: u64,
}

/// The reference file.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Reference {
    /// What the file is.
    #[serde(default)]
    pub about: String,
    /// Per task.
    pub tasks: Vec<Entry>,
}

fn same_goal(a: [f64; 3], b: [f64; 3]) -> bool {
    a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-6)
}

impl Reference {
    /// Reads `path`; a missing file is an empty reference when `missing_ok`.
    pub fn load(path: &Path, missing_ok: bool) -> Result<Reference> {
        let text = match std::fs::read_to_string(path) {
            Ok(t) => t,
            Err(e) if missing_ok && e.kind() == std::io::ErrorKind::NotFound => {
                return Ok(Reference::default())
            }
            Err(e) => return Err(e).with_context(|| format!("cannot read {}", path.display())),
        };
        serde_json::from_str(&text)
            .with_context(|| format!("{}: not a bench reference file", path.display()))
    }

    /// Writes `path`.
    pub fn save(&self, path: &Path) -> Result<()> {
        let text = serde_json::to_string_pretty(self).expect("plain data") + "\n";
        std::fs::write(path, text).with_context(|| format!("cannot write {}", path.display()))
    }

    /// The best-known switches of `task` to `goal`.
    pub fn best(&self, task: &str, goal: [f64; 3]) -> Option<&Entry> {
        self.tasks
            .iter()
            .find(|e| e.task == task && same_goal(e.goal, goal))
    }

    /// Keeps `entry` if it beats (or is the first for) its task.
    pub fn offer(&mut self, entry: Entry) {
        match self
            .tasks
            .iter_mut()
            .find(|e| e.task == entry.task && same_goal(e.goal, entry.goal))
        {
            Some(e) if entry.switches < e.switches => *e = entry,
            Some(_) => {}
            None => self.tasks.push(entry),
        }
    }
}

/// The modes a reference run tries: the settings (from the task's) and
/// the mode's name. Budgets are ten times the task's.
pub fn modes(base: &PlannerSettings) -> Vec<(String, PlannerSettings)> {
    let long = |mut s: PlannerSettings| {
        s.max_iterations = s.max_iterations.saturating_mul(10).min(2_000_000);
        s.time_limit = (s.time_limit * 10.0).min(60.0);
        s
    };
    let mut out = vec![("defaults".to_string(), base.clone())];
    out.push(("full budget, 10x".to_string(), {
        let mut s = long(base.clone());
        s.stop = fixtureless::planner::Stop::Budget;
        s
    }));
    out.push(("long pushes off, 10x budget".to_string(), {
        let mut s = long(base.clone());
        s.long_pushes = false;
        s
    }));
    out.push(("wide beam (4x), 10x budget".to_string(), {
        let mut s = long(base.clone());
        s.long_push_beam = s.long_push_beam.saturating_mul(4).min(10_000);
        s
    }));
    out
}

/// Plans `loaded` with every mode over seeds `1..=seeds` and offers each
/// verified plan to `reference`.
pub fn record(
    loaded: &LoadedTask,
    base: &PlannerSettings,
    seeds: u64,
    threads: Option<usize>,
    reference: &mut Reference,
) -> Result<()> {
    let task = Arc::new(loaded.task.clone());
    let goal = task.goal.to_mm_deg();
    let queries: Vec<Query> = (1..=seeds).map(Query::seed).collect();
    let options = BatchOptions {
        threads,
        cancel: None,
    };
    for (mode, settings) in modes(base) {
        let outcomes = plan_many(&task, &settings, &queries, &options)?;
        for (q, o) in queries.iter().zip(&outcomes) {
            if o.status.is_solved() && verify(&task, &o.plan).ok() {
                reference.offer(Entry {
                    task: task.name.clone(),
                    goal,
                    switches: o.plan.pusher_switches(),
                    mode: mode.clone(),
                    seed: q.seed,
                });
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn entry(task: &str, switches: usize) -> Entry {
        Entry {
            task: task.into(),
            goal: [1.0, 2.0, 3.0],
            switches,
            mode: "m".into(),
            seed: 1,
        }
    }

    #[test]
    fn offer_keeps_the_fewest_switches_per_task_and_goal() {
        let mut r = Reference::default();
        r.offer(entry("a", 3));
        r.offer(entry("a", 5));
        r.offer(entry("b", 2));
        r.offer(entry("a", 1));
        assert_eq!(r.best("a", [1.0, 2.0, 3.0]).map(|e| e.switches), Some(1));
        assert_eq!(r.best("b", [1.0, 2.0, 3.0]).map(|e| e.switches), Some(2));
        assert!(r.best("a", [1.0, 2.0, 4.0]).is_none());
        let text = serde_json::to_string(&r).unwrap();
        assert_eq!(serde_json::from_str::<Reference>(&text).unwrap(), r);
    }
}
