//! Holes in the cross-section (issue 23, item 1): the mechanics subtract
//! them, the pad must lie on material all along every push, pushers live
//! on the outline only.

use fixtureless::execute::{execute, ExecuteSettings};
use fixtureless::io::{LoadedTask, PlanFile};
use fixtureless::planner::TrrtStar;
use fixtureless::verify::{verified, verify};

const NUT: &str = include_str!("../tasks/holes/hex-nut-bore.toml");
const PLATE: &str = include_str!("../tasks/holes/plate-two-holes.toml");

fn load(text: &str) -> Result<LoadedTask, fixtureless::Error> {
    LoadedTask::from_toml_str(text, "holes.toml")
}

/// The least pad clearance over every step of `plan`, sampled finely
/// (an independent check of the validator's proof).
fn least_clearance(loaded: &LoadedTask, plan: &fixtureless::model::Plan) -> f64 {
    let t = &loaded.task;
    plan.steps
        .iter()
        .flat_map(|st| (0..=200).map(move |i| st.at(i as f64 / 200.0)))
        .map(|q| t.pad_fit(q).clearance)
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn the_nut_s_area_centre_and_length_are_the_ring_s() {
    let nut = load(NUT).unwrap().task;
    let o = &nut.object;
    let no_bore = load(&NUT.replace("holes = [", "# holes = [")).unwrap().task;
    let bore =
        fixtureless::geometry::Polygon::new(o.polygon.holes()[0].vertices().to_vec()).unwrap();
    assert!((o.polygon.area() - (no_bore.object.polygon.area() - bore.area())).abs() < 1e-9);
    assert!(o.center_of_mass[0].abs() < 1e-9 && o.center_of_mass[1].abs() < 1e-9);
    // The ring's radius of gyration is larger than the full hexagon's.
    assert!(o.characteristic_length > no_bore.object.characteristic_length);
}

#[test]
fn a_pad_over_the_bore_is_refused_and_says_by_how_much() {
    let over = NUT.replace("start = [-11, 0, 0]", "start = [-5, 0, 0]");
    let e = load(&over).unwrap_err().to_string();
    assert!(
        e.contains("task.start") && e.contains("over hole 0, by 4.491 mm"),
        "{e}"
    );
}

#[test]
fn bad_holes_are_refused_naming_the_hole() {
    let with = |holes: &str| {
        load(&PLATE.replace(
            &PLATE[PLATE.find("holes = [").unwrap()..PLATE.find("mass = ").unwrap()],
            &format!("holes = {holes}\n"),
        ))
    };
    assert!(with("[[[-25, -6], [-19, 0], [-25, 6]]]").is_ok());
    let e = with("[[[70, 0], [80, 0], [75, 5]]]")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("object.holes[0]") && e.contains("not inside"),
        "{e}"
    );
    let e = with("[[[-10, -5], [0, -5], [0, 5], [-10, 5]], [[0, -5], [10, -5], [10, 5], [0, 5]]]")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("object.holes[1]") && e.contains("holes 0 and 1"),
        "{e}"
    );
    let e = with("[[[0, 0], [1, 0], [2, 0]]]").unwrap_err().to_string();
    assert!(
        e.contains("object.holes[0]") && e.contains("zero area"),
        "{e}"
    );
    // A pusher on a hole's edge is not on the object's boundary.
    let text = PLATE.replace(
        "[task]",
        "[[pusher]]\nname = \"bore\"\na = [-19, 0]\nb = [-19.457, 2.296]\nfriction = 0.5\n\n[task]",
    );
    let e = load(&text).unwrap_err().to_string();
    assert!(e.contains("not on the object's boundary"), "{e}");
}

#[test]
fn the_nut_and_the_plate_plan_verify_and_execute_with_the_pad_on_material() {
    for text in [NUT, PLATE] {
        let loaded = load(text).unwrap();
        let task = &loaded.task;
        for seed in 1..=3 {
            let mut settings = loaded.settings.clone();
            settings.seed = seed;
            let out = TrrtStar::new(task.clone(), settings).unwrap().solve();
            assert!(
                out.plan.solved,
                "{} seed {seed}: {:?}",
                task.name, out.status
            );
            let file = PlanFile::from_outcome(task, seed, &out);
            assert!(file.verify(task).ok(), "{:?}", file.verify(task).faults);
            let least = least_clearance(&loaded, &out.plan);
            assert!(
                least >= -1e-9,
                "{} seed {seed}: the pad left the material by {}",
                task.name,
                -least
            );
            let v = verified(task, out.plan).unwrap();
            execute(&v, &ExecuteSettings::default()).unwrap();
        }
    }
}

#[test]
fn a_plan_through_a_hole_is_refused_by_verify_with_the_step_and_the_overlap() {
    // Planned on the plate without holes: the pad goes straight along the
    // centre line, through both holes.
    let solid = load(
        &PLATE
            .replace("holes = [", "# holes = [")
            .replace("\n         [", "\n#         ["),
    )
    .unwrap();
    let out = TrrtStar::new(solid.task.clone(), solid.settings.clone())
        .unwrap()
        .solve();
    assert!(out.plan.solved);
    let holed = load(PLATE).unwrap();
    let report = verify(&holed.task, &out.plan);
    let fault = report
        .faults
        .iter()
        .find(|f| f.contains("runs over hole"))
        .unwrap_or_else(|| panic!("{:?}", report.faults));
    assert!(
        fault.starts_with("step ") && fault.contains("(by "),
        "{fault}"
    );
}
