//! `fixtureless check TASK`.

use crate::format;
use anyhow::Result;
use fixtureless::contact::PusherGeometry;
use fixtureless::io::ResolvedTask;
use fixtureless::model::{describe_balance, not_provided, Task};
use fixtureless::planner::PlannerSettings;
use std::fmt::Write;
use std::path::Path;
use std::process::ExitCode;

/// Validates the task and prints it: for people, or with `json` the
/// resolved task for other tools (warnings are then part of the JSON).
pub fn run(path: &Path, json: bool, chatter: super::Chatter) -> Result<ExitCode> {
    let loaded = super::load(path)?;
    if json {
        print!(
            "{}",
            ResolvedTask::new(&loaded.task, &loaded.settings).to_json()
        );
    } else {
        chatter.warnings(&loaded.task);
        print!("{}", report(&loaded.task, &loaded.settings));
    }
    Ok(ExitCode::SUCCESS)
}

/// The human report of a validated task planned with `settings`.
pub fn report(task: &Task, settings: &PlannerSettings) -> String {
    let mut s = String::new();
    let o = &task.object;
    let _ = writeln!(s, "task {} ({})", task.name, task.source);
    let _ = writeln!(
        s,
        "object: {} vertices{}, area {:.1} mm², centre of mass {} mm ({}), L = {:.3} mm ({}){}",
        o.polygon.len(),
        match o.polygon.holes().len() {
            0 => String::new(),
            1 => " and a hole (the area, centre and L without it)".to_string(),
            k => format!(" and {k} holes (the area, centre and L without them)"),
        },
        o.polygon.area(),
        format::point(o.center_of_mass),
        if o.center_of_mass_given {
            "given"
        } else {
            "area centroid"
        },
        o.characteristic_length,
        if o.characteristic_length_given {
            "given"
        } else {
            "radius of gyration"
        },
        o.mass.map(|m| format!(", mass {m} kg")).unwrap_or_default()
    );
    let f = &task.fingers;
    let _ = writeln!(
        s,
        "fingers: pad radius {} mm, c = {}{}{}",
        f.radius,
        f.pressure_constant,
        f.friction
            .map(|m| format!(", μ_c = {m}"))
            .unwrap_or_default(),
        f.grasp_force
            .map(|n| format!(", grasp force {n} N"))
            .unwrap_or_default()
    );
    let many = task.features.iter().any(|f| f.name.is_some());
    for f in &task.features {
        feature_lines(&mut s, task, f, many);
    }
    let finger_validator = fixtureless::model::MotionValidator::new(task);
    for (k, f) in task.features.iter().enumerate() {
        let on: Vec<usize> = (0..task.pushers.len())
            .filter(|&j| task.pushers[j].feature() == k)
            .collect();
        if many {
            let provided = on.iter().filter(|&&j| not_provided(task, j).is_none());
            let _ = writeln!(
                s,
                "pushers on {}: it can press {} of {} faces",
                f.label(),
                provided.count(),
                on.len()
            );
        } else {
            let _ = writeln!(s, "pushers:");
        }
        for &j in &on {
            pusher_lines(&mut s, task, j, &finger_validator);
        }
    }
    for (label, q) in [("start", task.start), ("goal", task.goal)] {
        let fit = task.pad_fit(q);
        let _ = writeln!(
            s,
            "{label:<5} {}: finger centre {} in the object, pad fits (clearance {:.3} mm)",
            format::config(q.to_mm_deg()),
            format::point(fit.finger_center),
            fit.clearance
        );
    }
    if let Some(b) = &task.goal_box {
        let _ = writeln!(
            s,
            "goal region: x [{}, {}] mm, z [{}, {}] mm, θ [{}, {}]°: any pose of it will do (the goal above is the pose planned towards: the region's centre, or its pose nearest the centre where the pad fits)",
            b.x[0],
            b.x[1],
            b.z[0],
            b.z[1],
            fixtureless::limits::show(b.theta[0].to_degrees()),
            fixtureless::limits::show(b.theta[1].to_degrees())
        );
    }
    let usable = task.usable_pushers();
    let bound = if usable.is_empty() {
        "no usable pusher".to_string()
    } else if !fixtureless::planner::pad_can_reach(task, &task.goal_region(), &usable)
        || fixtureless::planner::segments_needed(task, &task.goal_region(), &usable)
            == Some(fixtureless::planner::PadReach::Never)
    {
        "no plan can exist (the pad, kept on the object, cannot reach its goal position from its start with the usable pushers' cones, in any number of runs of pushes)".to_string()
    } else {
        match fixtureless::planner::switch_lower_bound(task, &task.goal_region(), &usable) {
            0 => "no lower bound (a single usable pusher's cone contains the pad's displacement)"
                .to_string(),
            1 => "at least 1 (no single usable pusher can slide the pad from its start to its goal position)"
                .to_string(),
            k => format!(
                "at least {k} (the pad, kept on the object, needs {} runs of pushes from its start to its goal position, each inside one usable pusher's cone)",
                k + 1
            ),
        }
    };
    let _ = writeln!(s, "pusher switches needed (robust planning): {bound}");
    let m = settings.cone_margin;
    if m > 0.0 {
        let preferred = settings.preferred_cone_margin;
        let first = if preferred > m {
            format!(
                "; a plan with the fewest switches is first looked for with {preferred} (preferred_cone_margin)"
            )
        } else {
            String::new()
        };
        let _ = writeln!(
            s,
            "cone margin {m} ([planner] cone_margin): every planned push still sticks with {:.0}% of its pusher's friction{first}",
            100.0 * (1.0 - m),
        );
    } else {
        let _ = writeln!(
            s,
            "cone margin 0 ([planner] cone_margin): planned pushes may run on the cones' boundary"
        );
    }
    let _ = writeln!(
        s,
        "goal tolerance: {} mm, {}°",
        task.position_tolerance,
        task.angle_tolerance.to_degrees()
    );
    s
}

/// The lines of one feature: always for a named one (`[[feature]]`); for
/// a task's single ledge only its height and depth, when given (older
/// files print as they did).
fn feature_lines(s: &mut String, task: &Task, f: &fixtureless::model::Feature, many: bool) {
    if many {
        let mut what = format!(
            "feature {}: a ledge {} mm wide, top centre {}",
            f.name.as_deref().unwrap_or("ledge"),
            format::short(f.width),
            format::point(f.position)
        );
        if let Some(h) = f.height {
            let _ = write!(what, ", {} mm tall", format::short(h));
        }
        if let Some(d) = f.depth {
            let _ = write!(what, ", {} mm deep", format::short(d));
        }
        if let Some([lo, hi]) = f.friction {
            if lo == hi {
                let _ = write!(what, ", μ_p = {lo}");
            } else {
                let _ = write!(what, ", μ_p in [{lo}, {hi}]");
            }
        }
        let _ = writeln!(s, "{what}");
        if f.depth
            .is_some_and(|d| task.object.thickness.is_some_and(|t| d >= t))
        {
            let _ = writeln!(
                s,
                "  at least the object's thickness deep: the pads and the fingers reaching up from them must stay out of it"
            );
        }
        return;
    }
    if let Some(h) = f.height {
        let _ = writeln!(
            s,
            "feature: a ledge {} mm wide and {} mm tall (the floor at z = {}), top centre {}; no push puts the object, a pad or a finger below the floor",
            format::short(f.width),
            format::short(h),
            format::short(f.floor().unwrap_or(0.0)),
            format::point(f.position)
        );
    }
    if let Some(d) = f.depth {
        let fingers = match task.object.thickness {
            Some(t) if d >= t => format!(
                "at least the object's {t} mm thickness: the pads and the fingers reaching up from them must stay out of it"
            ),
            Some(t) => format!("thinner than the object ({t} mm): the fingers pass beside it"),
            None => "the object's thickness is not given".to_string(),
        };
        let _ = writeln!(
            s,
            "feature: a ledge {} mm wide and {d} mm deep, top centre {}; {fingers}",
            format::short(f.width),
            format::point(f.position)
        );
    }
}

/// The lines of pusher `j`: its geometry and friction, its balance, whether
/// its feature can provide it, the fingers at the start.
fn pusher_lines(
    s: &mut String,
    task: &Task,
    j: usize,
    finger_validator: &fixtureless::model::MotionValidator,
) {
    let p = &task.pushers[j];
    let kind = match p.geometry() {
        PusherGeometry::Line { a, b } => {
            format!("line {} → {}", format::point(*a), format::point(*b))
        }
        PusherGeometry::Point { point } => format!("point {}", format::point(*point)),
    };
    let b = task.balance(j);
    let mu = match p.friction_range() {
        Some([lo, hi]) => format!("μ_p in [{lo}, {hi}] (planned with {lo}, the worst)"),
        None => format!("μ_p = {}", p.friction()),
    };
    let _ = writeln!(
        s,
        "  {:<12} {kind}, normal {}, {mu}",
        p.name(),
        format::point(p.normal()),
    );
    let _ = writeln!(
        s,
        "  {:<12} {}: {}",
        "",
        if b.balanced {
            "gravity-balanced"
        } else {
            "NOT gravity-balanced (left out of robust planning)"
        },
        describe_balance(p, b)
    );
    if let Some(d) = task.orientation_tolerance(j) {
        let verdict = if task.tolerates_orientation_error(j) {
            String::new()
        } else {
            format!(
                " (NOT the task's {:.3}°: left out of robust planning)",
                task.orientation_error.to_degrees()
            )
        };
        let _ = writeln!(
            s,
            "  {:<12} tolerates a gripper orientation error up to {:.3}°{verdict}",
            "",
            d.to_degrees()
        );
    }
    let on = task.feature_of(p);
    let feature = match (not_provided(task, j), &on.name) {
        (None, None) => "the ledge can provide it".to_string(),
        (None, Some(_)) => format!("{} can press it", on.label()),
        (Some(why), None) => format!("NOT provided by the ledge (left out of planning): {why}"),
        (Some(why), Some(_)) => format!(
            "NOT pressed by {} (left out of planning): {why}",
            on.label()
        ),
    };
    let _ = writeln!(s, "  {:<12} {feature}", "");
    let solid = if on.name.is_none() {
        "the ledge"
    } else {
        "every feature"
    };
    if let Some(c) = finger_validator.finger_clearance(task.start, p) {
        let verdict = if c >= 0.0 {
            format!("clear of {solid} by {c:.3} mm")
        } else {
            format!("run into {solid}: this pusher cannot be used from the start")
        };
        let _ = writeln!(s, "  {:<12} fingers at the start: {verdict}", "");
    }
}
