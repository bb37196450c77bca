//! Pushers and their generalized friction cones (paper eq. 3, Fig. 2).

use crate::polycone::{PolyCone, Vec3};

/// Where a pusher touches the object, in the object frame O.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PusherGeometry {
    /// A segment `a → b` on the boundary, modelled as point contacts at both
    /// ends. Its inward normal is the left normal of `b − a` as drawn.
    Line {
        /// First endpoint, in polygon order.
        a: [f64; 2],
        /// Second endpoint.
        b: [f64; 2],
    },
    /// A single point contact with an explicit inward normal.
    Point {
        /// The contact point.
        point: [f64; 2],
    },
}

/// Why a pusher cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PusherError {
    /// A coordinate, the normal or the friction is not finite.
    #[error("{0} is not a finite number")]
    NonFinite(&'static str),
    /// The friction coefficient is negative.
    #[error("friction is negative ({0}); it must be >= 0")]
    NegativeFriction(f64),
    /// A line pusher with `a = b`.
    #[error("a and b coincide (zero-length line pusher)")]
    ZeroLength,
    /// A point pusher whose normal is the zero vector.
    #[error("normal is the zero vector")]
    ZeroNormal,
    /// The friction cone cannot be represented (a friction coefficient so
    /// large that its edges are numerically opposite).
    #[error("friction {0} is too large to represent its friction cone; use a value below 1e6")]
    FrictionTooLarge(f64),
    /// A line pusher so short, relative to the object's size, that its two
    /// ends are numerically one point: its wrench cone cannot be built.
    #[error("the face is {0:e} mm long, too short against the object's size for its two ends to be told apart; leave it out, or make it a point pusher")]
    TooShort(f64),
}

/// A pusher: a contact of the object with the environment feature that
/// sticks while the fingers slide (docs/design.md §3).
///
/// Its generalized friction cone `W` (paper eq. 3) is generated, in this
/// order, by `(f, s × f)` for each contact `s` (`a` then `b`, or the point)
/// and each edge `f = n + μ t`, then `f = n − μ t` of its Coulomb cone, with
/// `s × f = s_z f_x − s_x f_z` the moment about O's origin.
#[derive(Debug, Clone, PartialEq)]
pub struct Pusher {
    name: String,
    geometry: PusherGeometry,
    normal: [f64; 2],
    tangent: [f64; 2],
    friction: f64,
    /// The interval `[low, high]` the task gave for `μ_p`, when it gave one;
    /// `friction` is then `low`, the worst value (docs/design.md §3).
    friction_range: Option<[f64; 2]>,
    /// The index of the feature it rests on (`Task::features`; 0 for a
    /// task with one).
    feature: usize,
    generators: Vec<Vec3>,
    /// `W` with moments divided by `moment_scale`, for well-scaled margins.
    cone_scaled: PolyCone,
    moment_scale: f64,
}

/// The moment `s × f = s_z f_x − s_x f_z` about `+Y`.
#[inline]
pub(crate) fn moment(s: [f64; 2], f: [f64; 2]) -> f64 {
    s[1] * f[0] - s[0] * f[1]
}

/// The smallest fraction of its friction a margin holds a pusher to
/// (margins are below 0.5).
const MIN_MARGIN_FRICTION: f64 = 0.5;

impl Pusher {
    /// A line pusher `a → b` with pusher friction `friction` (`μ_p`).
    /// `moment_scale` (mm, e.g. the characteristic length `L`) only sets how
    /// forces and moments are weighed in margins.
    pub fn line(
        name: impl Into<String>,
        a: [f64; 2],
        b: [f64; 2],
        friction: f64,
        moment_scale: f64,
    ) -> Result<Self, PusherError> {
        if !a.iter().chain(b.iter()).all(|x| x.is_finite()) {
            return Err(PusherError::NonFinite("an endpoint"));
        }
        let d = [b[0] - a[0], b[1] - a[1]];
        let len = (d[0] * d[0] + d[1] * d[1]).sqrt();
        if len == 0.0 {
            return Err(PusherError::ZeroLength);
        }
        // A millionth of the part's size (its characteristic length), the
        // polygon's own tolerance: shorter, the two ends are one point to
        // the cone's arithmetic.
        let size = if moment_scale.is_finite() && moment_scale > 0.0 {
            moment_scale
        } else {
            1.0
        };
        if len < 1e-6 * size {
            return Err(PusherError::TooShort(len));
        }
        let t = [d[0] / len, d[1] / len];
        let n = [-t[1] + 0.0, t[0] + 0.0];
        let name = name.into();
        let geometry = PusherGeometry::Line { a, b };
        let pusher = Self::build(name.clone(), geometry, n, friction, moment_scale)?;
        // Margins hold a pusher to as little as half its friction
        // ([`Pusher::with_margin`], `m < 0.5`); a face so short that its
        // cone is only just representable at full friction is not at half
        // (a 1e-6 mm face on a 40 mm part), and is refused here, naming
        // its length, rather than failing when a margin is applied.
        if friction > 0.0 {
            Self::build(
                name,
                geometry,
                n,
                MIN_MARGIN_FRICTION * friction,
                moment_scale,
            )
            .map_err(|_| PusherError::TooShort(len))?;
        }
        Ok(pusher)
    }

    /// A point pusher at `point` with inward `normal` (normalised here).
    pub fn point(
        name: impl Into<String>,
        point: [f64; 2],
        normal: [f64; 2],
        friction: f64,
        moment_scale: f64,
    ) -> Result<Self, PusherError> {
        if !point.iter().all(|x| x.is_finite()) {
            return Err(PusherError::NonFinite("point"));
        }
        if !normal.iter().all(|x| x.is_finite()) {
            return Err(PusherError::NonFinite("normal"));
        }
        let len = (normal[0] * normal[0] + normal[1] * normal[1]).sqrt();
        if len == 0.0 {
            return Err(PusherError::ZeroNormal);
        }
        let n = [normal[0] / len, normal[1] / len];
        Self::build(
            name.into(),
            PusherGeometry::Point { point },
            n,
            friction,
            moment_scale,
        )
    }

    pub(super) fn build(
        name: String,
        geometry: PusherGeometry,
        n: [f64; 2],
        friction: f64,
        moment_scale: f64,
    ) -> Result<Self, PusherError> {
        if !friction.is_finite() {
            return Err(PusherError::NonFinite("friction"));
        }
        if friction < 0.0 {
            return Err(PusherError::NegativeFriction(friction));
        }
        // Tangent: n is the left normal of t, so t = (n_z, −n_x).
        let t = [n[1] + 0.0, -n[0] + 0.0];
        let contacts: &[[f64; 2]] = match &geometry {
            PusherGeometry::Line { a, b } => &[*a, *b],
            PusherGeometry::Point { point } => &[*point],
        };
        let mut generators = Vec::with_capacity(2 * contacts.len());
        for s in contacts {
            for sign in [1.0, -1.0] {
                let f = [n[0] + sign * friction * t[0], n[1] + sign * friction * t[1]];
                generators.push([f[0], f[1], moment(*s, f)]);
            }
        }
        let scale = if moment_scale.is_finite() && moment_scale > 0.0 {
            moment_scale
        } else {
            1.0
        };
        let scaled: Vec<Vec3> = generators
            .iter()
            .map(|g| [g[0], g[1], g[2] / scale])
            .collect();
        // Every generator has a unit component along n, so W is pointed,
        // unless μ is so large that the edges are numerically opposite.
        let cone_scaled = match PolyCone::new(&scaled) {
            Some(c) if friction < 1e6 => c,
            _ if friction >= 1e6 => return Err(PusherError::FrictionTooLarge(friction)),
            // With a representable friction, only a line whose ends are
            // numerically one point fails: say so, not "friction".
            _ => {
                let len = match geometry {
                    PusherGeometry::Line { a, b } => (b[0] - a[0]).hypot(b[1] - a[1]),
                    PusherGeometry::Point { .. } => 0.0,
                };
                return Err(PusherError::TooShort(len));
            }
        };
        Ok(Pusher {
            name,
            geometry,
            normal: n,
            tangent: t,
            friction,
            friction_range: None,
            feature: 0,
            generators,
            cone_scaled,
            moment_scale: scale,
        })
    }

    /// The pusher's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The same pusher under another name (`face@feature`).
    pub fn with_name(mut self, name: impl Into<String>) -> Self {
        self.name = name.into();
        self
    }

    /// Line or point, and where.
    pub fn geometry(&self) -> &PusherGeometry {
        &self.geometry
    }

    /// Whether this is a point pusher.
    pub fn is_point(&self) -> bool {
        matches!(self.geometry, PusherGeometry::Point { .. })
    }

    /// Unit inward normal `n`.
    pub fn normal(&self) -> [f64; 2] {
        self.normal
    }

    /// Unit tangent `t` (for a line pusher, along `b − a`).
    pub fn tangent(&self) -> [f64; 2] {
        self.tangent
    }

    /// Pusher friction coefficient `μ_p` the mechanics uses: the value the
    /// task gave, or the low end of its interval (a push that sticks with
    /// the smallest friction cone sticks with every larger one).
    pub fn friction(&self) -> f64 {
        self.friction
    }

    /// The interval `[low, high]` the task gave for `μ_p`, if any.
    pub fn friction_range(&self) -> Option<[f64; 2]> {
        self.friction_range
    }

    /// The same pusher known to have friction anywhere in `range`; it must
    /// have been built with `range[0]`, the worst value.
    pub fn with_friction_range(mut self, range: [f64; 2]) -> Self {
        debug_assert_eq!(range[0], self.friction);
        self.friction_range = Some(range);
        self
    }

    /// The index of the feature it rests on, in the task's features (a
    /// pusher is a face on a feature: docs/design.md §7).
    pub fn feature(&self) -> usize {
        self.feature
    }

    /// The same face resting on feature `k` (an index into the task's
    /// features).
    pub fn on_feature(mut self, k: usize) -> Self {
        self.feature = k;
        self
    }

    /// Whether this pusher's wrench cone contains `other`'s (docs/design.md
    /// §3): both line pushers with the same inward normal on the same line,
    /// `other`'s segment inside this one's (within `tol` mm), and no more
    /// friction. `W` is generated by the Coulomb edges at the segment's
    /// ends, so a sub-segment at no higher friction generates a sub-cone:
    /// every push `other` holds, this one holds (robust cones, box cones
    /// and sampled dynamics alike: each asks whether a wrench lies in `W`).
    pub fn covers(&self, other: &Pusher, tol: f64) -> bool {
        let (PusherGeometry::Line { a, b }, PusherGeometry::Line { a: c, b: d }) =
            (self.geometry, other.geometry)
        else {
            return false;
        };
        let n = self.normal;
        let same_normal =
            (n[0] - other.normal[0]).abs() <= 1e-12 && (n[1] - other.normal[1]).abs() <= 1e-12;
        let t = self.tangent;
        let off = |p: [f64; 2]| ((p[0] - a[0]) * n[0] + (p[1] - a[1]) * n[1]).abs();
        let along = |p: [f64; 2]| (p[0] - a[0]) * t[0] + (p[1] - a[1]) * t[1];
        let len = along(b);
        let inside = |p: [f64; 2]| off(p) <= tol && along(p) >= -tol && along(p) <= len + tol;
        same_normal && inside(c) && inside(d) && other.friction <= self.friction
    }

    /// The length of a line pusher's segment, mm (0 for a point pusher).
    pub fn length(&self) -> f64 {
        match self.geometry {
            PusherGeometry::Line { a, b } => (b[0] - a[0]).hypot(b[1] - a[1]),
            PusherGeometry::Point { .. } => 0.0,
        }
    }

    /// The contact points: `[a, b]` or `[point]`.
    pub fn contacts(&self) -> Vec<[f64; 2]> {
        match self.geometry {
            PusherGeometry::Line { a, b } => vec![a, b],
            PusherGeometry::Point { point } => vec![point],
        }
    }

    /// The contact midpoint (the point itself for a point pusher).
    pub fn midpoint(&self) -> [f64; 2] {
        match self.geometry {
            PusherGeometry::Line { a, b } => [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])],
            PusherGeometry::Point { point } => point,
        }
    }

    /// The generators of `W` in the documented order, `(f_x, f_z, m)` with
    /// `m` in N·mm per N.
    pub fn wrench_generators(&self) -> &[Vec3] {
        &self.generators
    }

    /// The length (mm) by which moments are divided in margins.
    pub fn moment_scale(&self) -> f64 {
        self.moment_scale
    }

    /// The H-description of `W` in scaled coordinates
    /// `(f_x, f_z, m / moment_scale)` (see [`Pusher::scale_wrench`]).
    pub fn scaled_constraints(&self) -> &[crate::polycone::Constraint] {
        self.cone_scaled.constraints()
    }

    /// Scales a wrench's moment: `(f_x, f_z, m / moment_scale)`.
    #[inline]
    pub fn scale_wrench(&self, w: Vec3) -> Vec3 {
        [w[0], w[1], w[2] / self.moment_scale]
    }

    /// Signed margin of a wrench `w` (moment about O's origin) in `W`:
    /// the smallest facet inequality of the unit wrench, in coordinates
    /// `(f_x, f_z, m / moment_scale)`. Positive strictly inside.
    pub fn wrench_margin(&self, w: Vec3) -> f64 {
        self.cone_scaled.margin(self.scale_wrench(w))
    }

    /// Whether `w ∈ W` within relative tolerance `tol`.
    pub fn contains_wrench(&self, w: Vec3, tol: f64) -> bool {
        self.wrench_margin(w) >= -tol
    }
}

#[cfg(test)]
#[path = "pusher_tests.rs"]
mod tests;
