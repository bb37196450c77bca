//! `fixtureless.Task`: a validated task file, its planner settings and the
//! text it came from (so it pickles).

use crate::errors::{to_py, IntoPy};
use crate::json;
use fixtureless::cone::MotionCone;
use fixtureless::error::Error;
use fixtureless::io::{LoadedTask, ResolvedTask};
use fixtureless::model::Task as CoreTask;
use fixtureless::planner::PlannerSettings;
use fixtureless::se2::Pose;
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use std::path::Path;
use std::sync::Arc;

/// A regrasp task: the object, the fingers, the pushers, start and goal,
/// and the planner settings of its `[planner]` table. Poses are
/// `[x mm, z mm, θ deg]` (the object's pose in the gripper frame).
#[pyclass(module = "fixtureless._fixtureless", frozen)]
pub struct Task {
    pub task: Arc<CoreTask>,
    pub settings: PlannerSettings,
    /// The TOML text and the name it was read under.
    pub text: String,
    pub source: String,
    /// A goal replacing the file's (`Task.with_goal`), `[x mm, z mm, θ deg]`.
    pub goal: Option<[f64; 3]>,
    /// A goal region replacing the file's goal (`Task.with_goal_region`):
    /// `[x, z, θ]` ranges, mm, mm, deg.
    pub region: Option<[[f64; 2]; 3]>,
}

impl Task {
    /// A task from TOML text read under `source`.
    pub fn from_toml_text(text: String, source: String) -> PyResult<Self> {
        Task::from_text(text, source)
    }

    fn from_text(text: String, source: String) -> PyResult<Self> {
        let LoadedTask { task, settings } = LoadedTask::from_toml_str(&text, &source).py()?;
        Ok(Task {
            task: Arc::new(task),
            settings,
            text,
            source,
            goal: None,
            region: None,
        })
    }
}

/// `[x mm, z mm, θ deg]` as a numpy array.
pub fn pose_array<'py>(py: Python<'py>, q: [f64; 3]) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_vec(py, q.to_vec())
}

#[pymethods]
impl Task {
    /// Reads and validates a task file (TOML), or a built-in task by name
    /// (`"t-shape"`, `"u-channel"`, …) when no such file exists. Raises
    /// `TaskError` naming the file, the field and the problem.
    #[staticmethod]
    fn load(path: std::path::PathBuf) -> PyResult<Self> {
        let source = path.display().to_string();
        if !path.exists() {
            if let Some(toml) = path.to_str().and_then(fixtureless::examples::built_in) {
                return Task::from_text(toml.to_string(), source);
            }
            // The library's message: no such file, no built-in of that
            // name (and which there are).
            if let Err(e) = fixtureless::examples::load_or_built_in(&path) {
                return Err(to_py(e));
            }
        }
        let text = fixtureless::io::read_text(Path::new(&path)).map_err(|problem| {
            crate::errors::to_py(fixtureless::error::Error::task(&source, "", problem))
        })?;
        Task::from_text(text, source)
    }

    /// Parses and validates a task from TOML text; `name` names it in
    /// messages (default `"<string>"`).
    #[staticmethod]
    #[pyo3(signature = (text, name = None))]
    fn from_toml(text: String, name: Option<String>) -> PyResult<Self> {
        Task::from_text(text, name.unwrap_or_else(|| "<string>".to_string()))
    }

    /// A task from a dict of the task file's tables (`{"name": …,
    /// "object": {"polygon": …}, "fingers": …, "pusher": [...], "task":
    /// …}`), validated as a file is; `TaskError.field` names the key.
    #[staticmethod]
    #[pyo3(signature = (d, name = None))]
    fn from_dict(d: &Bound<'_, PyAny>, name: Option<String>) -> PyResult<Self> {
        let source = name.unwrap_or_else(|| "<dict>".to_string());
        let text = json::dumps(d).map_err(|e| {
            to_py(Error::task(
                &source,
                "",
                format!("is not plain data (dicts, lists, numbers, strings): {e}"),
            ))
        })?;
        let value: serde_json::Value = serde_json::from_str(&text)
            .map_err(|e| to_py(Error::task(&source, "", e.to_string())))?;
        let toml = crate::task_text::toml_of_json(&value, &source).py()?;
        Task::from_text(toml, source)
    }

    /// A task from a polygon: `outline` an `(n, 2)` array, a list of
    /// points, or anything with `__geo_interface__` (a shapely Polygon,
    /// its interiors the holes); `holes` a list of such rings. Keywords:
    /// `start`, `goal` or `goal_region` (required), `fingers` (the pad
    /// radius, or a dict of `[fingers]`), `pushers` (`"auto"`: every face;
    /// or a list of `[[pusher]]` dicts), `friction`, `mass`, `thickness`,
    /// `center_of_mass`, `features` (a list of `[[feature]]` dicts),
    /// `planner` (a dict), `name`. Built by `fixtureless._build`.
    #[staticmethod]
    #[pyo3(signature = (outline, holes = None, **kwargs))]
    fn from_polygon(
        py: Python<'_>,
        outline: &Bound<'_, PyAny>,
        holes: Option<&Bound<'_, PyAny>>,
        kwargs: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let build = py.import("fixtureless._build")?;
        let d = build.getattr("task_dict")?.call((outline, holes), kwargs)?;
        Task::from_dict(&d, Some("<polygon>".to_string()))
    }

    /// The task file's text: as read (comments kept), or with the goal of
    /// `with_goal` / `with_goal_region` put in.
    fn to_toml(&self) -> String {
        crate::task_text::with_aim(&self.text, self.goal, self.region)
    }

    /// The same task with another goal (`[x mm, z mm, θ deg]`), the file's
    /// tolerances.
    fn with_goal(&self, goal: [f64; 3]) -> PyResult<Task> {
        self.aimed(goal)
    }

    /// The same task with a goal region instead of its goal: `x`, `z` and
    /// `theta` are `(min, max)` (mm, mm, deg); any pose of the box will do.
    fn with_goal_region(&self, x: [f64; 2], z: [f64; 2], theta: [f64; 2]) -> PyResult<Task> {
        self.regioned([x, z, theta])
    }

    /// Rebuilds a pickled task.
    #[staticmethod]
    #[pyo3(signature = (text, source, goal = None, region = None))]
    fn _restore(
        text: String,
        source: String,
        goal: Option<[f64; 3]>,
        region: Option<[[f64; 2]; 3]>,
    ) -> PyResult<Task> {
        let t = Task::from_text(text, source)?;
        match (goal, region) {
            (Some(g), _) => t.aimed(g),
            (None, Some(r)) => t.regioned(r),
            (None, None) => Ok(t),
        }
    }

    /// The task's name.
    #[getter]
    fn name(&self) -> String {
        self.task.name.clone()
    }

    /// Where the task was read from (a path, or the name given to
    /// `from_toml`).
    #[getter]
    fn source(&self) -> String {
        self.source.clone()
    }

    /// The pushers' names, in file order.
    #[getter]
    fn pushers(&self) -> Vec<String> {
        self.task
            .pushers
            .iter()
            .map(|p| p.name().to_string())
            .collect()
    }

    /// The pushers robust planning may use (balanced, and provided by the
    /// feature).
    #[getter]
    fn usable_pushers(&self) -> Vec<String> {
        self.task
            .usable_pushers()
            .into_iter()
            .map(|j| self.task.pushers[j].name().to_string())
            .collect()
    }

    /// What `fixtureless check` warns of (pushers left out of planning).
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.task.warnings()
    }

    /// The start pose, `np.ndarray (3,)`: x mm, z mm, θ deg.
    #[getter]
    fn start<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        pose_array(py, self.task.start.to_mm_deg())
    }

    /// The goal pose, `np.ndarray (3,)`: x mm, z mm, θ deg.
    #[getter]
    fn goal<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        pose_array(py, self.task.goal.to_mm_deg())
    }

    /// The `[task] goal_region`, when the task has one: a dict `{"x": (min,
    /// max), "z": (min, max), "theta": (min, max)}` (mm, mm, deg), any pose
    /// of which will do (`goal` is then the pose planned towards); `None`
    /// for a goal pose.
    #[getter]
    fn goal_region<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let Some(b) = self.task.goal_box else {
            return Ok(None);
        };
        let d = PyDict::new(py);
        d.set_item("x", (b.x[0], b.x[1]))?;
        d.set_item("z", (b.z[0], b.z[1]))?;
        d.set_item("theta", (b.theta[0].to_degrees(), b.theta[1].to_degrees()))?;
        Ok(Some(d))
    }

    /// The task's first feature (its only one, for a task with a single
    /// `[feature]` table), as `execute`'s motion records it: a dict with
    /// `"position"` (`[x, z]` of its top centre, mm), `"width"` (mm),
    /// `"side_clearance"` (mm: how far the object's other faces stay from
    /// its sides), and `"depth"` (mm along Y), `"height"` (mm above the
    /// floor), `"name"` and `"friction"` (`[low, high]`) when the task gives
    /// them.
    #[getter]
    fn feature<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let text = serde_json::to_string(&self.task.features[0]).expect("features serialise");
        json::loads(py, &text)
    }

    /// Every feature of the task, in its order: a list of dicts like
    /// [`Task::feature`]'s (`[[feature]]` tables are named).
    #[getter]
    fn features<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let text = serde_json::to_string(&self.task.features).expect("features serialise");
        json::loads(py, &text)
    }

    /// The name of the feature each pusher rests on, by pusher name
    /// (`"ledge"` for a task's single unnamed one).
    #[getter]
    fn pusher_features(&self) -> std::collections::BTreeMap<String, String> {
        self.task
            .pushers
            .iter()
            .map(|p| {
                let f = self.task.feature_of(p);
                (
                    p.name().to_string(),
                    f.name.clone().unwrap_or_else(|| "ledge".to_string()),
                )
            })
            .collect()
    }

    /// The resolved task as a dict: exactly what `fixtureless check --json`
    /// prints (defaults filled in, derived quantities, the settings).
    fn check<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json::loads(py, &ResolvedTask::new(&self.task, &self.settings).to_json())
    }

    /// The robust motion cones at pose `at` (`[x mm, z mm, θ deg]`): a dict
    /// with `"finger_center"` (`np.ndarray (2,)`, mm, object frame) and
    /// `"pushers"`: `{name: {"balanced": bool, "generators": np.ndarray
    /// (k, 3)}}`, unit generators `[v_x, v_z, ω rad]` (docs/design.md §4).
    fn cone<'py>(&self, py: Python<'py>, at: [f64; 3]) -> PyResult<Bound<'py, PyDict>> {
        if let Some(why) = fixtureless::limits::configuration_fault(at) {
            return Err(pyo3::exceptions::PyValueError::new_err(format!(
                "at: {why}"
            )));
        }
        let p = Pose::from_mm_deg(at).finger_center();
        let out = PyDict::new(py);
        out.set_item("finger_center", PyArray1::from_vec(py, p.to_vec()))?;
        let pushers = PyDict::new(py);
        let fingers = self.task.limit_surface();
        for (j, pusher) in self.task.pushers.iter().enumerate() {
            let gens = MotionCone::new(pusher, fingers, p).unit_generators();
            let flat: Vec<f64> = gens.iter().flatten().copied().collect();
            let entry = PyDict::new(py);
            entry.set_item("balanced", self.task.balance(j).balanced)?;
            entry.set_item(
                "generators",
                PyArray1::from_vec(py, flat).reshape([gens.len(), 3])?,
            )?;
            pushers.set_item(pusher.name(), entry)?;
        }
        out.set_item("pushers", pushers)?;
        Ok(out)
    }

    /// The object with its pushers and their cones at the start (the
    /// figure of `fixtureless cone`), for Jupyter.
    fn _repr_svg_(&self) -> String {
        fixtureless::render::cone_svg(&self.task, self.task.start.to_mm_deg())
    }

    fn __repr__(&self) -> String {
        format!(
            "Task(name={:?}, source={:?}, pushers={:?})",
            self.task.name,
            self.source,
            self.pushers()
        )
    }

    /// Tasks are equal when read from the same text under the same name,
    /// with the same goal.
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<Task>()
            .map(|o| {
                let o = o.get();
                o.text == self.text
                    && o.source == self.source
                    && o.goal == self.goal
                    && o.region == self.region
            })
            .unwrap_or(false)
    }

    fn __hash__(&self) -> u64 {
        use std::hash::{Hash, Hasher};
        let mut h = std::collections::hash_map::DefaultHasher::new();
        self.text.hash(&mut h);
        self.source.hash(&mut h);
        self.goal.map(|g| g.map(f64::to_bits)).hash(&mut h);
        self.region
            .map(|r| r.map(|v| v.map(f64::to_bits)))
            .hash(&mut h);
        h.finish()
    }

    /// Pickles as its text, name, goal and goal region.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let py = slf.py();
        let ctor = slf.get_type().getattr("_restore")?;
        let me = slf.get();
        let args = (me.text.clone(), me.source.clone(), me.goal, me.region).into_pyobject(py)?;
        PyTuple::new(py, [ctor, args.into_any()])
    }
}
