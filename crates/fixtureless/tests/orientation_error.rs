//! `[uncertainty] orientation_error`: pushers that cannot balance gravity
//! over the whole arc of directions are left out and refused by `verify`;
//! eq. (7) is checked over the arc (three corners of a triangle holding it)
//! and agrees with dense sampling of the arc.

use fixtureless::dynamics::{stable_push_check, upright_gravity_direction};
use fixtureless::io::LoadedTask;
use fixtureless::model::{GravityOrientation, MotionValidator};
use fixtureless::planner::{Propagation, TrrtStar};
use fixtureless::verify::verify;

const T: &str = include_str!("../tasks/t-shape.toml");

fn with_error(deg: f64) -> LoadedTask {
    let text = format!("{T}\n[uncertainty]\norientation_error = {deg}\n");
    LoadedTask::from_toml_str(&text, "t.toml").unwrap()
}

fn names(t: &fixtureless::model::Task, js: &[usize]) -> Vec<String> {
    js.iter()
        .map(|&j| t.pushers[j].name().to_string())
        .collect()
}

#[test]
fn pushers_that_do_not_tolerate_the_error_are_left_out_and_refused() {
    let none = with_error(0.0);
    let ten = with_error(10.0);
    assert_eq!(
        none.task.usable_pushers(),
        LoadedTask::from_toml_str(T, "t.toml")
            .unwrap()
            .task
            .usable_pushers()
    );
    // bar-left and bar-right tolerate 9.6°: out at 10°.
    let d = ten.task.orientation_tolerance(1).unwrap().to_degrees();
    assert!((d - 9.602).abs() < 1e-3, "{d}");
    assert_eq!(
        names(&ten.task, &ten.task.usable_pushers()),
        ["stem-bottom", "bar-top"]
    );
    assert_eq!(ten.task.warnings().len(), 2);
    // The default plan of seed 1 pushes with bar-left: refused at 10°.
    let plan = TrrtStar::new(none.task.clone(), none.settings.clone())
        .unwrap()
        .solve()
        .plan;
    assert!(plan.steps.iter().any(|s| s.pusher == 1));
    assert!(verify(&none.task, &plan).ok());
    let faults = verify(&ten.task, &plan).faults;
    assert!(
        faults
            .iter()
            .any(|f| f.contains("orientation error of 10.000°")),
        "{faults:?}"
    );
    // Planned at 10°, it is certified at 10°.
    let mut s = ten.settings.clone();
    s.time_limit = 600.0;
    let out = TrrtStar::new(ten.task.clone(), s).unwrap().solve();
    assert!(out.status.is_solved());
    assert!(verify(&ten.task, &out.plan).ok());
}

#[test]
fn an_orientation_error_out_of_range_names_the_field() {
    for bad in ["-1", "90", "nan"] {
        let text = format!("{T}\n[uncertainty]\norientation_error = {bad}\n");
        let e = LoadedTask::from_toml_str(&text, "t.toml").unwrap_err();
        assert_eq!(e.field(), "uncertainty.orientation_error", "{bad}: {e}");
    }
}

#[test]
fn the_eq7_check_over_the_arc_is_sound_against_dense_sampling() {
    // The prior planners' pushes of the T, checked with a 5° error: where
    // the three-corner test passes, every sampled direction of the arc
    // passes too.
    let base = LoadedTask::from_toml_str(T, "t.toml").unwrap();
    let five = with_error(5.0);
    let mut s = base.settings.clone();
    s.propagation = Propagation::SampledDynamics;
    s.time_limit = 600.0;
    let params = base.task.physical_parameters().unwrap();
    let v5 = MotionValidator::new(&five.task);
    let mut checked = (0, 0);
    for seed in 1..=4 {
        s.seed = seed;
        let plan = TrrtStar::new(base.task.clone(), s.clone())
            .unwrap()
            .solve()
            .plan;
        for st in &plan.steps {
            let p = &base.task.pushers[st.pusher];
            for k in 0..=4 {
                let f = k as f64 / 4.0;
                let m5 =
                    v5.push_margin_at(st.from, st.twist, f, p, params, GravityOrientation::Upright);
                let q = st.at(f);
                let g0 = upright_gravity_direction(q.theta);
                let dense = (0..=200)
                    .map(|i| {
                        let a = (-5.0 + 10.0 * i as f64 / 200.0f64).to_radians();
                        let (sn, cs) = a.sin_cos();
                        let g = [cs * g0[0] - sn * g0[1], sn * g0[0] + cs * g0[1]];
                        stable_push_check(
                            p,
                            base.task.limit_surface(),
                            q.finger_center(),
                            base.task.object.center_of_mass,
                            g,
                            params,
                            st.twist,
                        )
                        .margin
                    })
                    .fold(f64::INFINITY, f64::min);
                if m5 >= 0.0 {
                    assert!(dense >= -1e-9, "seed {seed}: corners {m5} but arc {dense}");
                    checked.0 += 1;
                } else {
                    checked.1 += 1;
                }
                // The arc's worst is never better than the corners claim by
                // more than the triangle's slack.
                assert!(m5 <= dense + 1e-9 || m5 < 0.0);
            }
        }
    }
    assert!(checked.0 > 0, "no step passed the 5° test: {checked:?}");
}
