//! State sampling (OMPL's `StateSampler`): the goal with probability
//! `goal_bias`; else a finger centre uniform on the object and an angle
//! from the start–goal band or the whole range; once a plan exists, poses
//! near its intermediate poses ("beacons", RRT*-Smart: J. Nasir et al.,
//! IJARS 10, 2013).

use super::settings::PlannerSettings;
use crate::geometry::Polygon;
use crate::model::PlanStep;
use crate::se2::{rotate, Pose};
use rand::Rng;

/// Draws configurations for one run's tree.
#[derive(Debug, Clone)]
pub(crate) struct Sampler {
    bounds: ([f64; 2], [f64; 2]),
    goal: Pose,
    /// The start's and the goal's angles, degrees.
    band_ends: (f64, f64),
    goal_bias: f64,
    theta_range: [f64; 2],
    theta_band_probability: f64,
    theta_band: f64,
    beacon_bias: f64,
    beacon_radius: f64,
    length: f64,
}

impl Sampler {
    pub fn new(
        polygon: &Polygon,
        start: Pose,
        goal: Pose,
        length: f64,
        s: &PlannerSettings,
    ) -> Self {
        Sampler {
            bounds: polygon.bounding_box(),
            goal,
            band_ends: (start.theta.to_degrees(), goal.theta.to_degrees()),
            goal_bias: s.goal_bias,
            theta_range: s.theta_range,
            theta_band_probability: s.theta_band_probability,
            theta_band: s.theta_band,
            beacon_bias: s.beacon_bias,
            beacon_radius: s.beacon_radius,
            length,
        }
    }

    /// A random configuration (the paper's `q_rand`) for the object
    /// `polygon` (the one the sampler was made for).
    pub fn sample<R: Rng + ?Sized>(&self, polygon: &Polygon, rng: &mut R) -> Pose {
        if rng.gen::<f64>() < self.goal_bias {
            return self.goal;
        }
        let (lo, hi) = self.bounds;
        let mut p = [0.0; 2];
        for _ in 0..16 {
            p = [rng.gen_range(lo[0]..=hi[0]), rng.gen_range(lo[1]..=hi[1])];
            if polygon.contains(p) {
                break;
            }
        }
        let [mut a, mut b] = self.theta_range;
        if rng.gen::<f64>() < self.theta_band_probability {
            let (ts, tg) = self.band_ends;
            let lo = (ts.min(tg) - self.theta_band).max(a);
            let hi = (ts.max(tg) + self.theta_band).min(b);
            if lo < hi {
                (a, b) = (lo, hi);
            }
        }
        let theta = rng.gen_range(a..=b).to_radians();
        // p = −R(θ)ᵀ (x, z)  ⇔  (x, z) = −R(θ) p.
        let (s, c) = theta.sin_cos();
        let t = rotate(c, s, p);
        Pose::new(-t[0], -t[1], theta)
    }

    /// With probability `beacon_bias`, when the best plan has intermediate
    /// poses, a pose in a box around one of them.
    pub fn beacon<R: Rng + ?Sized>(&self, best: &[PlanStep], rng: &mut R) -> Option<Pose> {
        if best.len() < 2 || rng.gen::<f64>() >= self.beacon_bias {
            return None;
        }
        let b = best[rng.gen_range(0..best.len() - 1)].to;
        let r = self.beacon_radius;
        let rt = r / self.length;
        Some(Pose::new(
            b.x + rng.gen_range(-r..=r),
            b.z + rng.gen_range(-r..=r),
            b.theta + rng.gen_range(-rt..=rt),
        ))
    }
}
