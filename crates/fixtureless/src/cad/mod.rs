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
//! and its start, and writes the TOML.

pub mod drawing;
pub mod mesh;
mod pad;
pub mod part;
pub mod slice;
mod text;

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
    /// flattened polylines, mm.
    pub tolerance: f64,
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
}

/// Imports the mesh at `path` (`.stl` or `.obj`, by extension).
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
            let loops = drawing::svg_loops(&file, &bytes, settings.tolerance)?;
            let header = drawing::header(&file, "SVG", settings);
            return part::from_drawing(&file, &loops, header, settings);
        }
        "obj" => {
            crate::io::read_bytes(path).map_err(|p| Error::task(&file, "", p))?;
            mesh::Mesh::read_obj(&file, path)?
        }
        _ => {
            return Err(Error::task(
                &file,
                "",
                format!(
                    "is not a part file this version reads: .{ext} (read: .stl, binary or ASCII, .obj and .svg)"
                ),
            ))
        }
    };
    part::from_mesh(&file, &mesh, settings)
}
