//! The paper's three regrasps (Table II), built into the library so that the
//! default job and the tests run anywhere. The files live in the crate's
//! `tasks/` folder (so the crate packages on its own); the repository's
//! `examples/tasks/` links to it.

use crate::error::Error;
use crate::io::LoadedTask;
use crate::model::Task;
use crate::planner::PlannerSettings;

pub mod families;
pub use families::{family_task, Family, FAMILIES};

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

/// The hard suite (`tasks/hard/`): regressions of shapes the paper's three
/// do not cover, built in like them.
pub const HARD: [(&str, &str); 7] = [
    ("l-bracket", include_str!("../tasks/hard/l-bracket.toml")),
    ("polygon-24", include_str!("../tasks/hard/polygon-24.toml")),
    (
        "rectangle-low-friction",
        include_str!("../tasks/hard/rectangle-low-friction.toml"),
    ),
    (
        "square-turn-180",
        include_str!("../tasks/hard/square-turn-180.toml"),
    ),
    (
        "trapezoid-all-faces",
        include_str!("../tasks/hard/trapezoid-all-faces.toml"),
    ),
    ("trapezoid", include_str!("../tasks/hard/trapezoid.toml")),
    ("u-channel", include_str!("../tasks/hard/u-channel.toml")),
];

/// The TOML text of the built-in task called `name` (its file name
/// without `.toml`, which is also its `[task] name`: `t-shape`,
/// `u-channel`, …), if there is one.
pub fn built_in(name: &str) -> Option<&'static str> {
    let name = name.strip_suffix(".toml").unwrap_or(name);
    EXAMPLES
        .iter()
        .map(|e| (e.file.trim_end_matches(".toml"), e.toml))
        .chain(HARD)
        .find(|(n, _)| *n == name)
        .map(|(_, toml)| toml)
}

/// Reads a task file, or, when no file is at `path` and `path` is a
/// built-in task's name (`t-shape`, `u-channel`, …: [`built_in`]), that
/// task: wherever a task file is taken (every command, Python's
/// `Task.load`), a built-in name works. A missing file that is no
/// built-in's name is an error that lists them.
pub fn load_or_built_in(path: &std::path::Path) -> Result<LoadedTask, Error> {
    if !path.exists() {
        if let Some(toml) = path.to_str().and_then(built_in) {
            return LoadedTask::from_toml_str(toml, path.to_str().unwrap_or_default());
        }
        let name = path.display().to_string();
        if path.components().count() == 1 && path.extension().is_none() {
            return Err(Error::task(
                &name,
                "",
                format!(
                    "no such file, and no built-in task of that name (built in: {})",
                    built_in_names().join(", ")
                ),
            ));
        }
    }
    LoadedTask::load(path)
}

/// The names of the built-in tasks, in [`EXAMPLES`] then [`HARD`] order.
pub fn built_in_names() -> Vec<&'static str> {
    EXAMPLES
        .iter()
        .map(|e| e.file.trim_end_matches(".toml"))
        .chain(HARD.iter().map(|(n, _)| *n))
        .collect()
}

/// A random regrasp task, seeded: a star-shaped polygon of 4 to 12
/// vertices (20–50 mm from its centre), every face a pusher
/// (`[auto_pushers]`, μ_p 0.3–0.8), pads of radius 5 mm, and a start and a
/// goal where the pad fits, the goal turned by up to ±45°. Returned as task
/// file text, so that it is validated like any file; the same `seed` and
/// `index` give the same text. `None` when the draw gives no pad position
/// (rare: retry with another index).
pub fn random_task(seed: u64, index: u64) -> Option<String> {
    use rand::{Rng, SeedableRng};
    let mut rng =
        rand_chacha::ChaCha8Rng::seed_from_u64(seed ^ index.wrapping_mul(0x9E37_79B9_7F4A_7C15));
    let n = rng.gen_range(4..=12usize);
    let mut angles: Vec<f64> = (0..n)
        .map(|k| (k as f64 + rng.gen_range(0.15..0.85)) * std::f64::consts::TAU / n as f64)
        .collect();
    angles.sort_by(f64::total_cmp);
    let vertices: Vec<[f64; 2]> = angles
        .iter()
        .map(|a| {
            let r = rng.gen_range(20.0..50.0f64);
            [
                (r * a.cos() * 1e3).round() / 1e3,
                (r * a.sin() * 1e3).round() / 1e3,
            ]
        })
        .collect();
    let polygon = crate::geometry::Polygon::new(vertices.clone()).ok()?;
    let radius = 5.0;
    let pad = |rng: &mut rand_chacha::ChaCha8Rng| -> Option<[f64; 2]> {
        let (lo, hi) = polygon.bounding_box();
        (0..200).find_map(|_| {
            let p = [rng.gen_range(lo[0]..hi[0]), rng.gen_range(lo[1]..hi[1])];
            let p = [(p[0] * 1e3).round() / 1e3, (p[1] * 1e3).round() / 1e3];
            (polygon.disk_clearance(p, radius) > 0.5).then_some(p)
        })
    };
    let p0 = pad(&mut rng)?;
    let p1 = pad(&mut rng)?;
    let theta = (rng.gen_range(-45.0..45.0f64) * 10.0).round() / 10.0;
    let mu = (rng.gen_range(0.3..0.8f64) * 100.0).round() / 100.0;
    // q = −R(θ) p puts the pad's centre at p in the object.
    let q = |p: [f64; 2], deg: f64| {
        let (s, c) = deg.to_radians().sin_cos();
        let r = crate::se2::rotate(c, s, p);
        [-r[0] + 0.0, -r[1] + 0.0, deg]
    };
    let (start, goal) = (q(p0, 0.0), q(p1, theta));
    let poly: Vec<String> = vertices
        .iter()
        .map(|v| format!("[{}, {}]", v[0], v[1]))
        .collect();
    Some(format!(
        "# A random task (seed {seed}, index {index}).\nname = \"random-{seed}-{index}\"\n\n[object]\npolygon = [{}]\nmass = 0.1\nthickness = 20\n\n[fingers]\nradius = {radius}\nfriction = 0.8\ngrasp_force = 15.0\n\n[auto_pushers]\nedges = true\nfriction = {mu}\n\n[task]\nstart = [{}, {}, {}]\ngoal = [{}, {}, {}]\n",
        poly.join(", "),
        start[0], start[1], start[2], goal[0], goal[1], goal[2]
    ))
}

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
    fn random_tasks_are_valid_and_reproducible() {
        let mut valid = 0;
        for i in 0..40 {
            let a = random_task(7, i);
            assert_eq!(a, random_task(7, i));
            if let Some(text) = a {
                let t = crate::io::task_from_toml(&text, "random.toml")
                    .unwrap_or_else(|e| panic!("{e}\n{text}"));
                assert!(t.pushers.len() >= 4);
                valid += 1;
            }
        }
        assert!(valid >= 35, "{valid}");
        assert_ne!(random_task(7, 0), random_task(8, 0));
    }

    #[test]
    fn t_shape_centre_of_mass_is_below_the_bar_centre() {
        let t = EXAMPLES[2].task().unwrap();
        let c = t.object.center_of_mass;
        assert!((c[0] + 22.5).abs() < 1e-9);
        // Bar 1750 mm² at z = 0, stem 625 mm² at z = −25.
        assert!((c[1] - (-25.0 * 625.0 / 2375.0)).abs() < 1e-9);
    }

    #[test]
    fn every_built_in_task_is_found_by_its_own_name() {
        // The name is the file's stem and the task's `name`, so a plan made
        // from the built-in verifies against the file and back.
        for name in built_in_names() {
            let toml = built_in(name).unwrap();
            let t = crate::io::task_from_toml(toml, name).unwrap();
            assert_eq!(t.name, name);
            assert_eq!(built_in(&format!("{name}.toml")), Some(toml));
        }
        assert_eq!(built_in_names().len(), 10);
        assert_eq!(built_in("no-such-task"), None);
    }
}
