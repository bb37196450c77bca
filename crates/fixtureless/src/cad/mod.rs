//! Parts as users have them (issue 23): a mesh (STL, binary or ASCII; OBJ)
//! sliced by the grasp plane into the task's outline and holes, its
//! thickness the part's extent along the plane's normal, its mass from a
//! density, written as a task file that `check` accepts and that says where
//! it came from.
//!
//! The flow: [`mesh`] reads the file and the solid's mass properties,
//! [`self::slice`] cuts it by the plane (by default through the solid's centroid,
//! normal to its thinnest principal axis), and [`part`] turns the loops into
//! a polygon with holes (nesting decides which is which), chooses the pad
//! and its start, and writes the TOML. A drawing gives its loops directly:
//! [`svg`] and [`self::dxf`], their curves flattened by [`curve`], a DXF's
//! loose lines and arcs joined by `chain`.

mod chain;
pub mod curve;
pub mod dxf;
pub mod mesh;
mod pad;
pub mod part;
pub mod slice;
pub mod svg;
mod text;
pub mod units;

use crate::error::Error;
use std::path::Path;

/// Aluminium's density, kg/m³: the default.
pub const ALUMINIUM_DENSITY: f64 = 2700.0;
/// The default finger pad radius, mm (a common soft pad).
pub const DEFAULT_PAD_RADIUS: f64 = 5.0;
/// A drawing's part thickness when none is given, mm.
pub const DEFAULT_THICKNESS: f64 = 10.0;

/// How to cut and describe the part.
#[derive(Debug, Clone, PartialEq)]
pub struct ImportSettings {
    /// The grasp plane: `(normal, point)`; `None`: through the solid's
    /// centroid, normal to its thinnest principal axis.
    pub plane: Option<([f64; 3], [f64; 3])>,
    /// Density, kg/m³.
    pub density: f64,
    /// The finger pad's radius, mm; `None`: [`DEFAULT_PAD_RADIUS`], or the
    /// largest pad that fits the section when that one does not.
    pub pad_radius: Option<f64>,
    /// The pushers' friction written into `[auto_pushers]`.
    pub friction: f64,
    /// Simplify the section (Douglas–Peucker, by `geo`) to within this
    /// distance, mm: a curved, finely tessellated outline becomes fewer
    /// faces. `None`: as cut.
    pub simplify: Option<f64>,
    /// A drawing's part thickness, mm (a drawing cannot say); `None`:
    /// [`DEFAULT_THICKNESS`], said in the file.
    pub thickness: Option<f64>,
    /// How far a drawing's curves (arcs, Béziers) may be from their
    /// flattened polylines, mm; a DXF's loose ends this close meet.
    pub tolerance: f64,
    /// A DXF drawing's unit in mm, instead of the one its `$INSUNITS`
    /// says (a unitless drawing is read in mm). `None`: the file's.
    pub units: Option<f64>,
}

impl Default for ImportSettings {
    fn default() -> Self {
        ImportSettings {
            plane: None,
            density: ALUMINIUM_DENSITY,
            pad_radius: None,
            friction: 0.5,
            simplify: None,
            thickness: None,
            tolerance: 0.05,
            units: None,
        }
    }
}

/// An imported part: the task file's text and what went into it.
#[derive(Debug, Clone, PartialEq)]
pub struct ImportedPart {
    /// The task file.
    pub toml: String,
    /// The section: outline (counter-clockwise) and holes, mm.
    pub outline: Vec<[f64; 2]>,
    /// The holes.
    pub holes: Vec<Vec<[f64; 2]>>,
    /// The part's extent along the plane's normal, mm.
    pub thickness: f64,
    /// The solid's volume, mm³.
    pub volume: f64,
    /// The plane cut by (a mesh's; `None` for a drawing).
    pub plane: Option<slice::Plane>,
    /// Triangles read.
    pub triangles: usize,
    /// What the file held that is not in the part (a drawing's open
    /// chains, splines), one sentence each; also in the file's header.
    pub notes: Vec<String>,
}

/// Imports the part at `path`: a mesh (`.stl`, `.obj`) or a drawing
/// (`.svg`, `.dxf`), by extension.
pub fn import(path: &Path, settings: &ImportSettings) -> Result<ImportedPart, Error> {
    let file = path.display().to_string();
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .unwrap_or_default();
    let mesh = match ext.as_str() {
        "stl" => {
            let bytes = crate::io::read_bytes(path).map_err(|p| Error::task(&file, "", p))?;
            mesh::Mesh::read_stl(&file, &bytes)?
        }
        "svg" => {
            let bytes = crate::io::read_bytes(path).map_err(|p| Error::task(&file, "", p))?;
            if settings.units.is_some() {
                return Err(Error::task(
                    &file,
                    "units",
                    "an SVG says its own units (width=\"80mm\", or px at 96 to the inch); --units is for DXF",
                ));
            }
            let loops = svg::svg_loops(&file, &bytes, settings.tolerance)?;
            let header = drawing_header(&file, "SVG", "its units turned to mm at 96 px to the inch", settings);
            return part::from_drawing(&file, &loops, header, settings);
        }
        "dxf" => {
            let bytes = crate::io::read_bytes(path).map_err(|p| Error::task(&file, "", p))?;
            let found = self::dxf::dxf_loops(&file, &bytes, settings.tolerance, settings.units)?;
            let mut header = drawing_header(&file, "DXF", &format!("units: {}", found.units), settings);
            header.extend(found.left_out.iter().map(|l| format!("Left out: {l}.")));
            let notes = found.left_out.iter().map(|l| format!("left out: {l}")).collect();
            let mut part = part::from_drawing(&file, &found.loops, header, settings)?;
            part.notes = notes;
            return Ok(part);
        }
        "obj" => {
            let bytes = crate::io::read_bytes(path).map_err(|p| Error::task(&file, "", p))?;
            mesh::Mesh::read_obj(&file, &bytes)?
        }
        _ => {
            return Err(Error::task(
                &file,
                "",
                format!(
                    "is not a part file this version reads: .{ext} (read: .stl, binary or ASCII, .obj, .svg and .dxf)"
                ),
            ))
        }
    };
    part::from_mesh(&file, &mesh, settings)
}

/// The comment lines of a drawing's task file: where it came from, its
/// units, the tolerance, the thickness assumed.
fn drawing_header(file: &str, kind: &str, units: &str, s: &ImportSettings) -> Vec<String> {
    vec![
        format!(
            "Imported by `fixtureless import` from {} ({kind}, {units};",
            file.replace('\n', " ")
        ),
        format!(
            "curves flattened to within {} mm, --tolerance).",
            s.tolerance
        ),
        match s.thickness {
            Some(t) => format!("Thickness {t} mm (--thickness)."),
            None => format!(
                "Thickness {DEFAULT_THICKNESS} mm: assumed, a drawing cannot say (--thickness)."
            ),
        },
    ]
}
