//! `fixtureless cone TASK --at X,Z,THETA [--json]`.

use crate::format;
use anyhow::{Context, Result};
use fixtureless::cone::MotionCone;
use fixtureless::model::Task;
use fixtureless::se2::Pose;
use serde::Serialize;
use std::fmt::Write;
use std::path::Path;
use std::process::ExitCode;

/// The `--json` shape (other tools read it).
#[derive(Debug, Serialize)]
pub struct ConeReport {
    /// `[x, z, θ deg]`.
    pub at: [f64; 3],
    /// The finger centre in the object frame.
    pub finger_center: [f64; 2],
    /// One entry per pusher, in file order.
    pub pushers: Vec<PusherCone>,
}

/// One pusher's cone.
#[derive(Debug, Serialize)]
pub struct PusherCone {
    /// Pusher name.
    pub name: String,
    /// Gravity-balanced (usable robustly).
    pub balanced: bool,
    /// Unit generators `[v_x, v_z, ω rad]`.
    pub generators: Vec<[f64; 3]>,
}

/// Computes the report.
pub fn cone_report(task: &Task, at: [f64; 3]) -> ConeReport {
    let q = Pose::from_mm_deg(at);
    let p = q.finger_center();
    let fingers = task.limit_surface();
    let pushers = task
        .pushers
        .iter()
        .enumerate()
        .map(|(j, pusher)| PusherCone {
            name: pusher.name().to_string(),
            balanced: task.balance(j).balanced,
            generators: MotionCone::new(pusher, fingers, p).unit_generators(),
        })
        .collect();
    ConeReport {
        at,
        finger_center: p,
        pushers,
    }
}

/// Prints the cones.
pub fn run(
    path: &Path,
    at: [f64; 3],
    json: bool,
    output: Option<&Path>,
    chatter: super::Chatter,
) -> Result<ExitCode> {
    let task = super::load_task(path)?;
    if let Some(out) = output {
        if out.extension().and_then(|e| e.to_str()) != Some("svg") {
            anyhow::bail!("-o {}: the cone figure is written as .svg", out.display());
        }
        std::fs::write(out, fixtureless::render::cone_svg(&task, at))
            .with_context(|| format!("cannot write {}", out.display()))?;
    }
    let report = cone_report(&task, at);
    let finite = report.finger_center.iter().all(|x| x.is_finite())
        && report
            .pushers
            .iter()
            .all(|p| p.generators.iter().flatten().all(|x| x.is_finite()));
    if !finite {
        anyhow::bail!(
            "--at {}: the cones there cannot be computed in floating point",
            format::config(at)
        );
    }
    let fit = task.pad_fit(Pose::from_mm_deg(at));
    if !fit.fits() {
        chatter.warn(
            &task.source,
            &format!(
                "at {} the finger pad does not fit inside the object (it crosses the boundary by {:.3} mm)",
                format::config(at),
                -fit.clearance
            ),
        );
    }
    if json {
        println!("{}", serde_json::to_string(&report)?);
    } else {
        chatter.warnings(&task);
        print!("{}", human(&report));
        if let Some(out) = output {
            println!("cone figure written to {}", out.display());
        }
    }
    Ok(ExitCode::SUCCESS)
}

fn human(r: &ConeReport) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "robust motion cones at {} (finger centre {} in the object)",
        format::config(r.at),
        format::point(r.finger_center)
    );
    let _ = writeln!(s, "generators are unit twists [v_x, v_z, ω rad]");
    for p in &r.pushers {
        let _ = writeln!(
            s,
            "  {} ({})",
            p.name,
            if p.balanced {
                "gravity-balanced"
            } else {
                "not balanced: not used robustly"
            }
        );
        for g in &p.generators {
            let _ = writeln!(s, "    [{:+.6}, {:+.6}, {:+.6}]", g[0], g[1], g[2]);
        }
    }
    s
}
