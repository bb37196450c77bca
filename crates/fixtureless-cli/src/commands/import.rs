//! `fixtureless import PART -o task.toml`: a mesh (STL, binary or ASCII;
//! OBJ) sliced by the grasp plane, or a drawing (SVG, DXF), made a task file
//! that `check` accepts.

use anyhow::{bail, Context, Result};
use fixtureless::cad::{import, ImportSettings, ALUMINIUM_DENSITY};
use std::path::PathBuf;
use std::process::ExitCode;

/// `import`'s arguments.
#[derive(Debug, Clone, clap::Args)]
pub struct ImportArgs {
    /// The part: a mesh, .stl (binary or ASCII) or .obj, or a drawing, .svg
    /// or .dxf.
    pub part: PathBuf,
    /// The task file to write.
    #[arg(short = 'o', long = "output", value_name = "TASK.toml")]
    pub output: PathBuf,
    /// The grasp plane as an axis and an offset, e.g. "y=12.5" (mm; the
    /// plane normal to y through y = 12.5). Default: through the solid's
    /// centroid, normal to its thinnest principal axis.
    #[arg(long, value_name = "AXIS=OFFSET", conflicts_with_all = ["normal", "point"])]
    pub plane: Option<String>,
    /// The grasp plane's normal NX,NY,NZ (with --point).
    #[arg(
        long,
        value_name = "NX,NY,NZ",
        value_delimiter = ',',
        allow_negative_numbers = true,
        requires = "point"
    )]
    pub normal: Option<Vec<f64>>,
    /// A point of the grasp plane PX,PY,PZ, mm (with --normal).
    #[arg(
        long,
        value_name = "PX,PY,PZ",
        value_delimiter = ',',
        allow_negative_numbers = true,
        requires = "normal"
    )]
    pub point: Option<Vec<f64>>,
    /// Density, kg/m³, for the mass (default: aluminium's, 2700).
    #[arg(long, default_value_t = ALUMINIUM_DENSITY, allow_negative_numbers = true)]
    pub density: f64,
    /// The finger pad's radius, mm (default 5, or the largest pad that fits
    /// the section where that one does not).
    #[arg(long, value_name = "R", allow_negative_numbers = true)]
    pub pad_radius: Option<f64>,
    /// The pushers' friction written into [auto_pushers].
    #[arg(long, default_value_t = 0.5, allow_negative_numbers = true)]
    pub friction: f64,
    /// Simplify the section to within TOL mm (Douglas–Peucker): a curved,
    /// finely tessellated outline becomes fewer faces.
    #[arg(long, value_name = "TOL", allow_negative_numbers = true)]
    pub simplify: Option<f64>,
    /// A drawing's (SVG, DXF) part thickness, mm (default 10, said in the file).
    #[arg(long, value_name = "T", allow_negative_numbers = true)]
    pub thickness: Option<f64>,
    /// How far a drawing's flattened curves may be from its arcs and
    /// Béziers, mm.
    #[arg(
        long,
        value_name = "TOL",
        default_value_t = 0.05,
        allow_negative_numbers = true
    )]
    pub tolerance: f64,
    /// A DXF drawing's unit (mm, cm, dm, m, in, ft, mil, um), instead of
    /// the one the file says ($INSUNITS; a unitless drawing is read in mm).
    #[arg(long, value_name = "UNIT")]
    pub units: Option<String>,
}

fn three(flag: &str, v: &[f64]) -> Result<[f64; 3]> {
    match v {
        [a, b, c] if v.iter().all(|x| x.is_finite()) => Ok([*a, *b, *c]),
        _ => bail!("{flag}: expected three finite numbers X,Y,Z, got {v:?}"),
    }
}

/// The plane of the flags, if any.
fn plane(args: &ImportArgs) -> Result<Option<([f64; 3], [f64; 3])>> {
    if let Some(text) = &args.plane {
        let (axis, offset) = text.split_once('=').with_context(|| {
            format!("--plane: expected AXIS=OFFSET such as y=12.5, got {text:?}")
        })?;
        let k = match axis.trim() {
            "x" | "X" => 0,
            "y" | "Y" => 1,
            "z" | "Z" => 2,
            other => bail!("--plane: the axis must be x, y or z, got {other:?}"),
        };
        let d: f64 = offset
            .trim()
            .parse()
            .ok()
            .filter(|d: &f64| d.is_finite())
            .with_context(|| {
                format!(
                    "--plane: the offset must be a finite number (mm), got {:?}",
                    offset.trim()
                )
            })?;
        let mut n = [0.0; 3];
        let mut p = [0.0; 3];
        n[k] = 1.0;
        p[k] = d;
        return Ok(Some((n, p)));
    }
    match (&args.normal, &args.point) {
        (Some(n), Some(p)) => Ok(Some((three("--normal", n)?, three("--point", p)?))),
        _ => Ok(None),
    }
}

/// Reads, slices and writes; prints what it did.
pub fn run(args: &ImportArgs) -> Result<ExitCode> {
    if !(args.density.is_finite() && args.density > 0.0) {
        bail!(
            "--density: must be a positive number (kg/m³), got {}",
            args.density
        );
    }
    if let Some(r) = args.pad_radius {
        if !(r.is_finite() && r > 0.0) {
            bail!("--pad-radius: must be a positive number (mm), got {r}");
        }
    }
    if !(args.friction.is_finite() && args.friction >= 0.0) {
        bail!(
            "--friction: must be a non-negative number, got {}",
            args.friction
        );
    }
    if let Some(t) = args.simplify {
        if !(t.is_finite() && t > 0.0) {
            bail!("--simplify: must be a positive distance (mm), got {t}");
        }
    }
    for (flag, v) in [
        ("--thickness", args.thickness),
        ("--tolerance", Some(args.tolerance)),
    ] {
        if let Some(v) = v {
            if !(v.is_finite() && v > 0.0) {
                bail!("{flag}: must be a positive length (mm), got {v}");
            }
        }
    }
    let units = match &args.units {
        None => None,
        Some(u) => Some(fixtureless::cad::units::unit_mm(u).with_context(|| {
            format!("--units: expected one of mm, cm, dm, m, in, ft, mil, um, got {u:?}")
        })?),
    };
    let settings = ImportSettings {
        units,
        thickness: args.thickness,
        tolerance: args.tolerance,
        simplify: args.simplify,
        plane: plane(args)?,
        density: args.density,
        pad_radius: args.pad_radius,
        friction: args.friction,
    };
    let part = import(&args.part, &settings).map_err(|e| match e.field() {
        "pad_radius" => anyhow::anyhow!("--pad-radius: {}", e.problem()),
        "units" => anyhow::anyhow!("--units: {}", e.problem()),
        _ => anyhow::anyhow!("{e}"),
    })?;
    // The file must pass `check`: validated before it is written.
    let out = args.output.display().to_string();
    fixtureless::io::LoadedTask::from_toml_str(&part.toml, &out).with_context(|| {
        format!(
            "{}: the imported task does not validate",
            args.part.display()
        )
    })?;
    std::fs::write(&args.output, &part.toml).with_context(|| format!("cannot write {out}"))?;
    let read = match part.plane {
        Some(_) => format!("{} triangles", part.triangles),
        None => "drawing".to_string(),
    };
    println!(
        "{}: {read}; section of {} vertices and {} hole{}, {:.3} mm thick; written to {out}",
        args.part.display(),
        part.outline.len(),
        part.holes.len(),
        if part.holes.len() == 1 { "" } else { "s" },
        part.thickness
    );
    for note in &part.notes {
        println!("note: {note}");
    }
    Ok(ExitCode::SUCCESS)
}
