//! `fixtureless.Plan`: a plan exactly as `fixtureless plan --json` writes
//! it, with numpy views of its poses and twists, and the task it was
//! planned for when known (for its figure).

use crate::errors::IntoPy;
use crate::task::Task;
use fixtureless::io::PlanFile;
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

/// A regrasp plan: a list of straight pushes, each with one pusher.
#[pyclass(module = "fixtureless._fixtureless", frozen)]
pub struct Plan {
    pub file: PlanFile,
    /// The task it was planned for (planning, or `Plan.from_json(text,
    /// task)`), shared by every plan of a batch.
    pub task: Option<Py<Task>>,
    /// The goal it was planned to when a call gave one (`goal=`,
    /// `plan_many`'s goals): the task is aimed at it only when the figure
    /// is drawn, so a batch of many goals holds one task, not one per goal.
    pub goal: Option<[f64; 3]>,
    /// What `plan` found to say about the outcome and what may help
    /// ([`fixtureless::planner::diagnose`], settings spelled as keywords).
    pub notes: Vec<String>,
}

impl Plan {
    fn flat(rows: impl Iterator<Item = [f64; 3]>) -> (Vec<f64>, usize) {
        let mut n = 0;
        let mut out = Vec::new();
        for r in rows {
            out.extend_from_slice(&r);
            n += 1;
        }
        (out, n)
    }
}

#[pymethods]
impl Plan {
    /// Reads a plan from the JSON of `fixtureless plan --json`; `task`
    /// (optional) is the task it belongs to, for its figure. Raises
    /// `PlanError` naming the field.
    #[staticmethod]
    #[pyo3(signature = (text, task = None))]
    fn from_json(text: &str, task: Option<Py<Task>>) -> PyResult<Self> {
        let file = PlanFile::from_json(text, "<string>").py()?;
        Ok(Plan {
            file,
            task,
            goal: None,
            notes: Vec::new(),
        })
    }

    /// Rebuilds a pickled plan: its JSON, task and goal.
    #[staticmethod]
    #[pyo3(signature = (text, task = None, goal = None, notes = Vec::new()))]
    fn _restore(
        py: Python<'_>,
        text: &str,
        task: Option<Py<Task>>,
        goal: Option<[f64; 3]>,
        notes: Vec<String>,
    ) -> PyResult<Self> {
        let file = PlanFile::from_json(text, "<string>").py()?;
        if let (Some(t), Some(g)) = (&task, goal) {
            t.bind(py).get().checked_goal(g)?;
        }
        Ok(Plan {
            file,
            task,
            goal,
            notes,
        })
    }

    /// What the planner found to say about this outcome and what may help
    /// (a larger budget, `stop="budget"`, more pushers, another feature):
    /// the notes the CLI prints, with the settings spelled as keywords.
    /// Empty for plans read from JSON or planned by `plan_many`.
    #[getter]
    fn notes(&self) -> Vec<String> {
        self.notes.clone()
    }

    /// The JSON `fixtureless plan --json` prints for this plan, byte for
    /// byte.
    fn to_json(&self) -> String {
        self.file.to_json()
    }

    /// Whether the plan reaches the goal.
    #[getter]
    fn solved(&self) -> bool {
        self.file.solved
    }

    /// Why the planner stopped: `"solved"`, `"iteration_budget_spent"`,
    /// `"time_budget_spent"`, `"cancelled"`, `"no_usable_pusher"`,
    /// `"invalid_start"`, `"invalid_goal"` or `"goal_unreachable"`.
    #[getter]
    fn status(&self) -> String {
        self.file
            .status
            .clone()
            .unwrap_or_else(|| "solved".to_string())
    }

    /// The plan's cost: 1 per pusher change (the first push included), 0.1
    /// per push that keeps the pusher.
    #[getter]
    fn cost(&self) -> f64 {
        self.file.cost
    }

    /// Changes of pusher between consecutive pushes.
    #[getter]
    fn pusher_switches(&self) -> usize {
        self.file.pusher_switches
    }

    /// The fewest switches any plan to this goal needs, as the planner
    /// proved it (`None` for a plan loaded from a file without it).
    #[getter]
    fn switch_lower_bound(&self) -> Option<usize> {
        self.file.switch_lower_bound
    }

    /// The cone margin every push keeps, as the plan claims it (`verify`
    /// checks it): each push still sticks with `1 - cone_margin` of its
    /// pusher's friction. `None` for a plan made with none.
    #[getter]
    fn cone_margin(&self) -> Option<f64> {
        self.file.cone_margin
    }

    /// The planner seed.
    #[getter]
    fn seed(&self) -> u64 {
        self.file.seed
    }

    /// Planning time, seconds.
    #[getter]
    fn plan_time_s(&self) -> f64 {
        self.file.stats.plan_time_s
    }

    /// The propagation the plan was made with: `"robust-cones"` (certified
    /// for any mass, grasp force and finger friction),
    /// `"sampled-dynamics"` (the prior planners', for the `parameters` it
    /// assumed) or `"box-cones"` (for every parameter of its `uncertainty`
    /// box).
    #[getter]
    fn propagation(&self) -> &'static str {
        match self.file.propagation() {
            fixtureless::model::Propagation::RobustCones => "robust-cones",
            fixtureless::model::Propagation::SampledDynamics => "sampled-dynamics",
            fixtureless::model::Propagation::BoxCones => "box-cones",
        }
    }

    /// Planner iterations.
    #[getter]
    fn iterations(&self) -> u64 {
        self.file.stats.iterations
    }

    /// The pose reached nearest the goal, for an unsolved plan
    /// (`np.ndarray (3,)`, x mm, z mm, θ deg), else `None`.
    #[getter]
    fn closest<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.file.closest.map(|q| crate::task::pose_array(py, q))
    }

    /// `np.ndarray (n+1, 3)`: the start, then each push's end pose; x mm,
    /// z mm, θ deg. Empty (0, 3) for a plan without pushes whose task is
    /// unknown.
    #[getter]
    fn poses<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let start = match (self.file.steps.first(), &self.task) {
            (Some(s), _) => Some(s.from),
            (None, Some(t)) => Some(t.get().task.start.to_mm_deg()),
            (None, None) => None,
        };
        let rows = start
            .into_iter()
            .chain(self.file.steps.iter().map(|s| s.to));
        let (flat, n) = Plan::flat(rows);
        PyArray1::from_vec(py, flat).reshape([n, 3])
    }

    /// `np.ndarray (n, 3)`: each push's body twist `[v_x mm, v_z mm, ω
    /// rad]` (the push is `from · exp(twist)`). ω is in radians while the
    /// poses are in degrees, as `plan --json` writes them;
    /// `np.degrees(plan.twists[:, 2])` gives degrees.
    #[getter]
    fn twists<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let (flat, n) = Plan::flat(self.file.steps.iter().map(|s| s.twist));
        PyArray1::from_vec(py, flat).reshape([n, 3])
    }

    /// The pusher of each push, by name.
    #[getter]
    fn pushers(&self) -> Vec<String> {
        self.file.steps.iter().map(|s| s.pusher.clone()).collect()
    }

    /// The task's name, as the plan records it.
    #[getter]
    fn task_name(&self) -> String {
        self.file.task.clone()
    }

    /// The plan figure (the paper's Figs. 4–6) as SVG, for Jupyter; `None`
    /// when the plan's task is unknown or the plan has no pushes.
    fn _repr_svg_(&self, py: Python<'_>) -> Option<String> {
        let task = self.task.as_ref()?.bind(py).get();
        let aimed;
        let task = match self.goal {
            Some(g) => {
                aimed = task.aimed(g).ok()?;
                &aimed
            }
            None => task,
        };
        let plan = self.file.resolve(&task.task, "<plan>").ok()?;
        fixtureless::render::plan_svg(&task.task, &plan).ok()
    }

    fn __repr__(&self) -> String {
        format!(
            "Plan(task={:?}, status={:?}, pushes={}, pusher_switches={}, cost={:.1}, seed={})",
            self.file.task,
            self.status(),
            self.file.steps.len(),
            self.file.pusher_switches,
            self.file.cost,
            self.file.seed
        )
    }

    /// Plans are equal when their JSON is (timing included).
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<Plan>()
            .map(|o| o.get().file == self.file)
            .unwrap_or(false)
    }

    /// Pickles as its JSON, its task and its goal.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let py = slf.py();
        let ctor = slf.get_type().getattr("_restore")?;
        let me = slf.get();
        let task = me.task.as_ref().map(|t| t.clone_ref(py));
        let args = (me.file.to_json(), task, me.goal, me.notes.clone()).into_pyobject(py)?;
        PyTuple::new(py, [ctor, args.into_any()])
    }
}
