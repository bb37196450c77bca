//! Triangle meshes as users have them (STL, binary or ASCII, by `stl_io`;
//! OBJ by `tobj`), with shared vertices, and their mass properties: the
//! volume, centroid and second moments of the solid they bound (the
//! divergence theorem over signed tetrahedra from the origin), and its
//! principal axes (cyclic Jacobi on the 3 × 3 covariance).

use crate::error::Error;
use std::collections::HashMap;
use std::io::{Read, Seek};

/// Most triangles a mesh may have.
pub const MAX_TRIANGLES: usize = 5_000_000;

/// A triangle mesh: vertices shared between triangles (equal positions are
/// one vertex), triangles as vertex indices.
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    /// Vertex positions, mm.
    pub vertices: Vec<[f64; 3]>,
    /// Triangles, counter-clockwise seen from outside (for a sign of the
    /// volume only; the section does not rely on it).
    pub triangles: Vec<[usize; 3]>,
}

/// The solid's mass properties.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassProperties {
    /// Volume, mm³ (positive).
    pub volume: f64,
    /// Centroid, mm.
    pub centroid: [f64; 3],
    /// Principal axes, unit, by increasing spread (the first: the thinnest
    /// direction).
    pub axes: [[f64; 3]; 3],
}

fn fail(file: &str, problem: impl Into<String>) -> Error {
    Error::task(file, "", problem)
}

impl Mesh {
    /// Reads an STL file (binary or ASCII). A binary file's size must match
    /// the triangle count it declares, and the count is bounded, before
    /// anything is allocated for it.
    pub fn read_stl(file: &str, bytes: &[u8]) -> Result<Mesh, Error> {
        let ascii = bytes.starts_with(b"solid")
            && bytes
                .windows(5)
                .take(4096)
                .any(|w| w.eq_ignore_ascii_case(b"facet"));
        if !ascii {
            if bytes.len() < 84 {
                return Err(fail(
                    file,
                    format!(
                        "is not an STL file: {} bytes, shorter than a binary STL's 84-byte header",
                        bytes.len()
                    ),
                ));
            }
            let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as usize;
            if n > MAX_TRIANGLES {
                return Err(fail(
                    file,
                    format!("declares {n} triangles; at most {MAX_TRIANGLES} are supported"),
                ));
            }
            let want = 84 + 50 * n;
            if bytes.len() != want {
                return Err(fail(
                    file,
                    format!(
                        "is a truncated or padded binary STL: it declares {n} triangles ({want} bytes) but holds {} bytes",
                        bytes.len()
                    ),
                ));
            }
        }
        let mut cursor = std::io::Cursor::new(bytes);
        let mesh = read_indexed(&mut cursor)
            .map_err(|e| fail(file, format!("is not a readable STL file: {e}")))?;
        let vertices: Vec<[f64; 3]> = mesh
            .vertices
            .iter()
            .map(|v| [v.0[0] as f64, v.0[1] as f64, v.0[2] as f64])
            .collect();
        let triangles = mesh.faces.iter().map(|f| f.vertices).collect();
        Mesh::checked(file, vertices, triangles)
    }

    /// Reads an OBJ file's bytes (every object's faces, triangulated),
    /// merging equal positions into one vertex; materials are not read.
    pub fn read_obj(file: &str, bytes: &[u8]) -> Result<Mesh, Error> {
        let options = tobj::LoadOptions {
            triangulate: true,
            single_index: false,
            ..Default::default()
        };
        let mut reader = std::io::BufReader::new(bytes);
        let (models, _) = tobj::load_obj_buf(&mut reader, &options, |_| {
            Err(tobj::LoadError::OpenFileFailed)
        })
        .map_err(|e| fail(file, format!("is not a readable OBJ file: {e}")))?;
        let mut vertices: Vec<[f64; 3]> = Vec::new();
        let mut index: HashMap<[u64; 3], usize> = HashMap::new();
        let mut triangles = Vec::new();
        for m in &models {
            let p = &m.mesh.positions;
            let mut id = |k: usize| -> Result<usize, Error> {
                let v = p.get(3 * k..3 * k + 3).ok_or_else(|| {
                    fail(
                        file,
                        format!("a face refers to vertex {k}, which is not there"),
                    )
                })?;
                let v = [v[0] as f64, v[1] as f64, v[2] as f64];
                let key = v.map(f64::to_bits);
                Ok(*index.entry(key).or_insert_with(|| {
                    vertices.push(v);
                    vertices.len() - 1
                }))
            };
            for t in m.mesh.indices.chunks(3) {
                if t.len() == 3 {
                    triangles.push([id(t[0] as usize)?, id(t[1] as usize)?, id(t[2] as usize)?]);
                }
            }
        }
        Mesh::checked(file, vertices, triangles)
    }

    fn checked(
        file: &str,
        vertices: Vec<[f64; 3]>,
        triangles: Vec<[usize; 3]>,
    ) -> Result<Mesh, Error> {
        if triangles.is_empty() {
            return Err(fail(file, "has no triangles"));
        }
        if triangles.len() > MAX_TRIANGLES {
            return Err(fail(
                file,
                format!(
                    "has {} triangles; at most {MAX_TRIANGLES} are supported",
                    triangles.len()
                ),
            ));
        }
        if let Some(i) = vertices
            .iter()
            .position(|v| !v.iter().all(|c| c.is_finite()))
        {
            return Err(fail(file, format!("vertex {i} is not a finite point")));
        }
        Ok(Mesh {
            vertices,
            triangles,
        })
    }

    /// The solid's volume, centroid and principal axes; `None` when it
    /// encloses no volume (an open sheet).
    pub fn mass_properties(&self) -> Option<MassProperties> {
        // Relative to the first vertex, for precision far from the origin.
        let o = self.vertices[0];
        let rel = |i: usize| {
            let v = self.vertices[i];
            [v[0] - o[0], v[1] - o[1], v[2] - o[2]]
        };
        let (mut vol, mut c) = (0.0, [0.0; 3]);
        // ∫ x_i x_j dV over the solid, from each signed tetrahedron.
        let mut m2 = [[0.0; 3]; 3];
        for t in &self.triangles {
            let (a, b, d) = (rel(t[0]), rel(t[1]), rel(t[2]));
            let det = a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0])
                + a[2] * (b[0] * d[1] - b[1] * d[0]);
            let v6 = det / 6.0;
            vol += v6;
            for k in 0..3 {
                c[k] += v6 * (a[k] + b[k] + d[k]) / 4.0;
            }
            for i in 0..3 {
                for j in 0..3 {
                    let s = a[i] * a[j] + b[i] * b[j] + d[i] * d[j];
                    let sum_i = a[i] + b[i] + d[i];
                    let sum_j = a[j] + b[j] + d[j];
                    m2[i][j] += v6 * (s + sum_i * sum_j) / 20.0;
                }
            }
        }
        if vol == 0.0 || !vol.is_finite() {
            return None;
        }
        let centroid = [c[0] / vol, c[1] / vol, c[2] / vol];
        let mut cov = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                cov[i][j] = m2[i][j] / vol - centroid[i] * centroid[j];
            }
        }
        Some(MassProperties {
            volume: vol.abs(),
            centroid: [centroid[0] + o[0], centroid[1] + o[1], centroid[2] + o[2]],
            axes: principal_axes(cov),
        })
    }
}

fn read_indexed<R: Read + Seek>(r: &mut R) -> std::io::Result<stl_io::IndexedMesh> {
    stl_io::read_stl(r)
}

/// The eigenvectors of a symmetric 3 × 3 matrix by increasing eigenvalue
/// (cyclic Jacobi rotations), each turned to point along the positive
/// world axis it is nearest.
#[allow(clippy::needless_range_loop)] // the rotation's index arithmetic
pub fn principal_axes(m: [[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut a = m;
    let mut v = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for _ in 0..50 {
        let off = a[0][1].abs() + a[0][2].abs() + a[1][2].abs();
        let scale = a[0][0].abs() + a[1][1].abs() + a[2][2].abs();
        if off <= 1e-15 * scale.max(1e-300) {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            if a[p][q].abs() <= 1e-300 {
                continue;
            }
            let theta = 0.5 * (a[q][q] - a[p][p]) / a[p][q];
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let t = if theta == 0.0 { 1.0 } else { t };
            let (cs, sn) = (1.0 / (t * t + 1.0).sqrt(), t / (t * t + 1.0).sqrt());
            // A ← Jᵀ A J, V ← V J.
            for k in 0..3 {
                let (akp, akq) = (a[k][p], a[k][q]);
                a[k][p] = cs * akp - sn * akq;
                a[k][q] = sn * akp + cs * akq;
            }
            for k in 0..3 {
                let (apk, aqk) = (a[p][k], a[q][k]);
                a[p][k] = cs * apk - sn * aqk;
                a[q][k] = sn * apk + cs * aqk;
            }
            for row in v.iter_mut() {
                let (vkp, vkq) = (row[p], row[q]);
                row[p] = cs * vkp - sn * vkq;
                row[q] = sn * vkp + cs * vkq;
            }
        }
    }
    let mut order = [0, 1, 2];
    order.sort_by(|&i, &j| a[i][i].total_cmp(&a[j][j]));
    order.map(|k| {
        let mut e = [v[0][k], v[1][k], v[2][k]];
        let big = (0..3)
            .max_by(|&i, &j| e[i].abs().total_cmp(&e[j].abs()))
            .expect("three components");
        if e[big] < 0.0 {
            e = e.map(|x| -x);
        }
        e
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_axes_of_a_diagonal_matrix_are_the_world_axes_by_spread() {
        let axes = principal_axes([[4.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 9.0]]);
        assert_eq!(axes, [[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]);
    }

    #[test]
    fn a_turned_matrix_gives_its_turned_axes() {
        // diag(1, 4, 9) turned 30° about z.
        let (c, s) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
        let r = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]];
        let d = [1.0, 4.0, 9.0];
        let mut m = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                m[i][j] = (0..3).map(|k| r[i][k] * d[k] * r[j][k]).sum();
            }
        }
        let axes = principal_axes(m);
        for k in 0..3 {
            let want = [r[0][k], r[1][k], r[2][k]];
            let dot: f64 = (0..3).map(|i| axes[k][i] * want[i]).sum();
            assert!((dot.abs() - 1.0).abs() < 1e-12, "{k}: {:?}", axes[k]);
        }
    }

    #[test]
    fn a_truncated_binary_stl_and_a_huge_count_are_refused_before_reading() {
        let mut bytes = vec![0u8; 84];
        bytes[80..84].copy_from_slice(&2u32.to_le_bytes());
        bytes.extend(vec![0u8; 60]);
        let e = Mesh::read_stl("a.stl", &bytes).unwrap_err().to_string();
        assert!(
            e.contains("declares 2 triangles (184 bytes) but holds 144"),
            "{e}"
        );
        bytes[80..84].copy_from_slice(&10_000_000u32.to_le_bytes());
        let e = Mesh::read_stl("a.stl", &bytes).unwrap_err().to_string();
        assert!(e.contains("declares 10000000 triangles"), "{e}");
        let e = Mesh::read_stl("a.stl", b"abc").unwrap_err().to_string();
        assert!(e.contains("shorter than"), "{e}");
    }
}
