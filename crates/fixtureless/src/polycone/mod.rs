//! Small pointed polyhedral cones in ℝ³ (up to four generators): the shared
//! kernel of the pushers' generalized friction cones and the robust motion
//! cones.
//!
//! A cone `K = cone{g_1 … g_k} = { Σ λ_i g_i : λ_i ≥ 0 }`. The cones here are
//! always *pointed* (every pusher force has a positive component along the
//! pusher normal), so `K` is described exactly by
//! - rank 3: its facet normals `n_f` (`x ∈ K ⇔ n_f · x ≥ 0` for all `f`);
//! - rank 2: the normal `N` of its plane and its two extreme rays (a flat fan);
//! - rank 1: its single ray.
//!
//! Membership uses a relative tolerance: `x` is inside when every facet
//! inequality holds within `tol · |x|`, with unit facet normals (docs/design.md §4:
//! 1e-9).

/// Maximum number of generators (a line pusher's four friction-cone edges).
pub const MAX_GENERATORS: usize = 4;

/// Three-vectors as plain arrays; the kernels below are small and hot.
pub type Vec3 = [f64; 3];

#[inline]
pub(crate) fn dot3(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[inline]
pub(crate) fn cross3(a: Vec3, b: Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[inline]
pub(crate) fn norm3(a: Vec3) -> f64 {
    dot3(a, a).sqrt()
}

#[inline]
pub(crate) fn scale3(a: Vec3, s: f64) -> Vec3 {
    [a[0] * s, a[1] * s, a[2] * s]
}

#[inline]
pub(crate) fn unit3(a: Vec3) -> Vec3 {
    let n = norm3(a);
    if n > 0.0 {
        scale3(a, 1.0 / n)
    } else {
        a
    }
}

/// Relative tolerance used to decide rank and extreme rays.
const RANK_EPS: f64 = 1e-12;

/// Maximum number of linear constraints describing a cone.
pub const MAX_CONSTRAINTS: usize = 4;

/// One linear constraint of a cone's H-description, with a unit normal `n`:
/// `n · x ≥ 0` (inequality) or `n · x = 0` (equality).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Constraint {
    /// Unit normal.
    pub normal: Vec3,
    /// Whether the constraint is an equality (the cone is flat along it).
    pub equality: bool,
}

impl Constraint {
    fn ge(normal: Vec3) -> Self {
        Constraint {
            normal,
            equality: false,
        }
    }
    fn eq(normal: Vec3) -> Self {
        Constraint {
            normal,
            equality: true,
        }
    }
    /// The constraint's signed slack for a unit vector: `n · x̂` for an
    /// inequality, `−|n · x̂|` for an equality.
    #[inline]
    pub fn slack(&self, x: Vec3) -> f64 {
        let d = dot3(self.normal, x);
        if self.equality {
            -d.abs()
        } else {
            d
        }
    }
}

/// Two unit vectors orthogonal to unit `d` and to each other.
fn orthonormal_complement(d: Vec3) -> (Vec3, Vec3) {
    let helper = if d[0].abs() < 0.9 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let a = unit3(cross3(d, helper));
    let b = cross3(d, a);
    (a, b)
}

/// A pointed polyhedral cone with at most four generators.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PolyCone {
    generators: [Vec3; MAX_GENERATORS],
    len: usize,
    rank: usize,
    constraints: [Constraint; MAX_CONSTRAINTS],
    constraint_count: usize,
}

/// The result of projecting a vector onto a cone.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Projection {
    /// The nearest point of the cone in the weighted metric.
    pub point: Vec3,
    /// Weighted squared distance from the projected vector to `point`.
    pub distance_squared: f64,
    /// Whether the vector was already inside (then `point` is the vector).
    pub inside: bool,
}

impl PolyCone {
    /// Builds the cone of `generators` (1 to 4 of them; zero vectors are kept
    /// but contribute nothing). Returns `None` for an empty list, more than
    /// four generators, non-finite entries or a cone that is not pointed.
    pub fn new(generators: &[Vec3]) -> Option<Self> {
        if generators.is_empty() || generators.len() > MAX_GENERATORS {
            return None;
        }
        let mut g = [[0.0; 3]; MAX_GENERATORS];
        for (dst, src) in g.iter_mut().zip(generators) {
            if !src.iter().all(|x| x.is_finite()) {
                return None;
            }
            *dst = *src;
        }
        let len = generators.len();
        let (rank, list) = Self::describe(&g[..len])?;
        let mut constraints = [Constraint::ge([0.0; 3]); MAX_CONSTRAINTS];
        constraints[..list.len()].copy_from_slice(&list);
        Some(PolyCone {
            generators: g,
            len,
            rank,
            constraints,
            constraint_count: list.len(),
        })
    }

    /// Rank and H-description: facets of a solid cone; the plane and the two
    /// edges of a flat fan; the line of a ray; `{0}` as three equalities.
    fn describe(g: &[Vec3]) -> Option<(usize, Vec<Constraint>)> {
        let units: Vec<Vec3> = g
            .iter()
            .filter(|v| norm3(**v) > 0.0)
            .map(|v| unit3(*v))
            .collect();
        if units.is_empty() {
            return Some((
                0,
                vec![
                    Constraint::eq([1.0, 0.0, 0.0]),
                    Constraint::eq([0.0, 1.0, 0.0]),
                    Constraint::eq([0.0, 0.0, 1.0]),
                ],
            ));
        }
        // Rank 3?
        let mut solid = false;
        for i in 0..units.len() {
            for j in (i + 1)..units.len() {
                for k in (j + 1)..units.len() {
                    if dot3(cross3(units[i], units[j]), units[k]).abs() > 1e-9 {
                        solid = true;
                    }
                }
            }
        }
        if solid {
            let mut normals: Vec<Vec3> = Vec::with_capacity(MAX_CONSTRAINTS);
            for i in 0..units.len() {
                for j in (i + 1)..units.len() {
                    let c = cross3(units[i], units[j]);
                    if norm3(c) <= 1e-9 {
                        continue;
                    }
                    // A thin facet's normal is off by ~ε/|c| (docs/design.md
                    // §3); the pair itself lies on its plane: not asked.
                    let tol = RANK_EPS.max(8.0 * f64::EPSILON / norm3(c));
                    let c = unit3(c);
                    let (mut pos, mut neg) = (false, false);
                    for (k, u) in units.iter().enumerate() {
                        if k == i || k == j {
                            continue;
                        }
                        let d = dot3(c, *u);
                        pos |= d > tol;
                        neg |= d < -tol;
                    }
                    let n = match (pos, neg) {
                        (true, false) => c,
                        (false, true) => scale3(c, -1.0),
                        _ => continue,
                    };
                    let dup = normals.iter().any(|m| dot3(*m, n) > 1.0 - 1e-12);
                    if !dup {
                        if normals.len() == MAX_CONSTRAINTS {
                            return None;
                        }
                        normals.push(n);
                    }
                }
            }
            if normals.len() < 3 {
                return None; // not pointed
            }
            return Some((3, normals.into_iter().map(Constraint::ge).collect()));
        }
        // Rank 2 or 1: find the widest pair.
        let mut best: Option<(usize, usize, f64)> = None;
        for i in 0..units.len() {
            for j in (i + 1)..units.len() {
                let s = norm3(cross3(units[i], units[j]));
                let c = dot3(units[i], units[j]);
                let angle = s.atan2(c);
                if s > 1e-9 && best.is_none_or(|b| angle > b.2) {
                    best = Some((i, j, angle));
                }
            }
        }
        match best {
            None => {
                // All parallel: pointed only if all point the same way.
                let d = units[0];
                if units.iter().any(|u| dot3(*u, d) < 0.0) {
                    return None;
                }
                let (a, b) = orthonormal_complement(d);
                Some((
                    1,
                    vec![Constraint::eq(a), Constraint::eq(b), Constraint::ge(d)],
                ))
            }
            Some((i, j, _)) => {
                let normal = unit3(cross3(units[i], units[j]));
                // In-plane edge normals pointing into the fan.
                let e1 = unit3(cross3(normal, units[i]));
                let e2 = unit3(cross3(units[j], normal));
                // Every generator must lie in the fan, else it is not pointed.
                for u in &units {
                    if dot3(e1, *u) < -1e-9 || dot3(e2, *u) < -1e-9 {
                        return None;
                    }
                }
                Some((
                    2,
                    vec![
                        Constraint::eq(normal),
                        Constraint::ge(e1),
                        Constraint::ge(e2),
                    ],
                ))
            }
        }
    }

    /// The generators, in the order given.
    pub fn generators(&self) -> &[Vec3] {
        &self.generators[..self.len]
    }

    /// The rank of the cone (0 to 3): 3 for solid cones, 2 for flat fans.
    pub fn rank(&self) -> usize {
        self.rank
    }

    /// The H-description: `x ∈ K ⇔` every constraint holds.
    pub fn constraints(&self) -> &[Constraint] {
        &self.constraints[..self.constraint_count]
    }

    /// Signed margin of `x`: the smallest facet inequality `n_f · x̂`, with
    /// unit normals and `x̂ = x/|x|` (flat cones count the distance from their
    /// plane as a violation). Positive strictly inside, zero on the boundary,
    /// negative outside; `0` for `x = 0`; NaN for an `x` that is not
    /// finite (arithmetic that overflowed), which then fails every
    /// `margin >= -tol` test: the facet slacks would be NaN, and a `min`
    /// over them would report `+∞`, strictly inside.
    #[inline]
    pub fn margin(&self, x: Vec3) -> f64 {
        let n = norm3(x);
        if n == 0.0 {
            return 0.0;
        }
        if !n.is_finite() {
            return f64::NAN;
        }
        let xs = scale3(x, 1.0 / n);
        let mut m = f64::INFINITY;
        for c in self.constraints() {
            m = m.min(c.slack(xs));
        }
        m
    }

    /// Whether `x ∈ K` within relative tolerance `tol`.
    #[inline]
    pub fn contains(&self, x: Vec3, tol: f64) -> bool {
        self.margin(x) >= -tol
    }

    /// Projects `x` onto the cone in the weighted metric
    /// `|y|²_w = Σ w_i y_i²`: `min_λ≥0 |x − Σ λ_i g_i|²_w`.
    ///
    /// Exact for any pointed cone with up to four generators: when `x` is
    /// outside, the optimum lies on a face spanned by one or two generators,
    /// so the best feasible candidate over all singles and pairs is optimal
    /// (closed-form 1×1 and 2×2 normal equations; no QP solver).
    pub fn project(&self, x: Vec3, weights: Vec3, tol: f64) -> Projection {
        if self.contains(x, tol) {
            return Projection {
                point: x,
                distance_squared: 0.0,
                inside: true,
            };
        }
        Self::project_onto_faces(&self.generators[..self.len], x, weights)
    }

    /// The best point over the cone's one- and two-generator faces: the
    /// projection of `x` when `x` lies outside the cone of `g`.
    pub(crate) fn project_onto_faces(g: &[Vec3], x: Vec3, weights: Vec3) -> Projection {
        let wdot = |a: Vec3, b: Vec3| {
            a[0] * b[0] * weights[0] + a[1] * b[1] * weights[1] + a[2] * b[2] * weights[2]
        };
        let xx = wdot(x, x);
        let mut best = Projection {
            point: [0.0; 3],
            distance_squared: xx,
            inside: false,
        };
        let mut gg = [0.0; MAX_GENERATORS];
        let mut gx = [0.0; MAX_GENERATORS];
        for i in 0..g.len() {
            gg[i] = wdot(g[i], g[i]);
            gx[i] = wdot(g[i], x);
            if gg[i] > 0.0 && gx[i] > 0.0 {
                let l = gx[i] / gg[i];
                let d2 = xx - l * gx[i];
                if d2 < best.distance_squared {
                    best = Projection {
                        point: scale3(g[i], l),
                        distance_squared: d2,
                        inside: false,
                    };
                }
            }
        }
        for i in 0..g.len() {
            for j in (i + 1)..g.len() {
                let gij = wdot(g[i], g[j]);
                let det = gg[i] * gg[j] - gij * gij;
                if det <= 1e-14 * gg[i] * gg[j] {
                    continue;
                }
                let li = (gx[i] * gg[j] - gx[j] * gij) / det;
                let lj = (gx[j] * gg[i] - gx[i] * gij) / det;
                if li <= 0.0 || lj <= 0.0 {
                    continue;
                }
                let d2 = xx - li * gx[i] - lj * gx[j];
                if d2 < best.distance_squared {
                    let p = [
                        li * g[i][0] + lj * g[j][0],
                        li * g[i][1] + lj * g[j][1],
                        li * g[i][2] + lj * g[j][2],
                    ];
                    best = Projection {
                        point: p,
                        distance_squared: d2.max(0.0),
                        inside: false,
                    };
                }
            }
        }
        best
    }
}

#[cfg(test)]
mod tests;
