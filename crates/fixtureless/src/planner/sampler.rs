//! State sampling (OMPL's `StateSampler`): the goal with probability
//! `goal_bias`; else a finger centre uniform on the object and an angle
//! from the start–goal band or the whole range; once a plan exists, poses
//! near its intermediate poses ("beacons", RRT*-Smart: J. Nasir et al.,
//! IJARS 10, 2013).

use super::settings::SamplerSettings;
use crate::geometry::Polygon;
use crate::model::PlanStep;
use crate::se2::{rotate, Pose};
use rand::Rng;

/// Draws configurations for one run's tree.
#[derive(Debug, Clone)]
pub(crate) struct Sampler {
    bounds: ([f64; 2], [f64; 2]),
    goal: Pose,
    /// The start's and the goal's angles, rad.
    band_ends: (f64, f64),
    settings: SamplerSettings,
    length: f64,
}

impl Sampler {
    pub fn new(
        polygon: &Polygon,
        start: Pose,
        goal: Pose,
        length: f64,
        settings: &SamplerSettings,
    ) -> Self {
        Sampler {
            bounds: polygon.bounding_box(),
            goal,
            band_ends: (start.theta, goal.theta),
            settings: *settings,
            length,
        }
    }

    /// A random configuration (the paper's `q_rand`) for the object
    /// `polygon` (the one the sampler was made for).
    pub fn sample<R: Rng + ?Sized>(&self, polygon: &Polygon, rng: &mut R) -> Pose {
        if rng.gen::<f64>() < self.settings.goal_bias {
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
        let [mut a, mut b] = self.settings.theta_range;
        if rng.gen::<f64>() < self.settings.theta_band_probability {
            let (ts, tg) = self.band_ends;
            let lo = (ts.min(tg) - self.settings.theta_band).max(a);
            let hi = (ts.max(tg) + self.settings.theta_band).min(b);
            if lo < hi {
                (a, b) = (lo, hi);
            }
        }
        let theta = rng.gen_range(a..=b);
        // p = −R(θ)ᵀ (x, z)  ⇔  (x, z) = −R(θ) p.
        let (s, c) = theta.sin_cos();
        let t = rotate(c, s, p);
        Pose::new(-t[0], -t[1], theta)
    }

    /// With probability `beacon_bias`, when the best plan has intermediate
    /// poses, a pose in a box around one of them.
    pub fn beacon<R: Rng + ?Sized>(&self, best: &[PlanStep], rng: &mut R) -> Option<Pose> {
        if best.len() < 2 || rng.gen::<f64>() >= self.settings.beacon_bias {
            return None;
        }
        let b = best[rng.gen_range(0..best.len() - 1)].to;
        let r = self.settings.beacon_radius;
        let rt = r / self.length;
        Some(Pose::new(
            b.x + rng.gen_range(-r..=r),
            b.z + rng.gen_range(-r..=r),
            b.theta + rng.gen_range(-rt..=rt),
        ))
    }
}
