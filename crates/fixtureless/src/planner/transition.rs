//! T-RRT's transition test (L. Jaillet, J. Cortés, T. Siméon,
//! "Sampling-Based Path Planning on Configuration-Space Costmaps", IEEE
//! T-RO 26(4), 2010, Alg. 2) with configuration cost = distance to the
//! goal: downhill moves always pass; an uphill move of cost slope
//! `σ = Δc / d` passes with probability `exp(−σ / T)`; the temperature `T`
//! falls by `factor` after an accepted uphill move and rises by it after
//! `max_failures` rejected ones.

use super::settings::TransitionSettings;
use rand::Rng;

#[derive(Debug, Clone)]
pub(crate) struct TransitionTest {
    temperature: f64,
    failures: u32,
    factor: f64,
    max_failures: u32,
}

impl TransitionTest {
    pub fn new(s: &TransitionSettings) -> Self {
        TransitionTest {
            temperature: s.initial_temperature,
            failures: 0,
            factor: s.temperature_factor,
            max_failures: s.max_failures,
        }
    }

    /// Whether a move from cost `c_parent` to `c_child` over distance `d`
    /// passes.
    pub fn accept<R: Rng + ?Sized>(
        &mut self,
        c_parent: f64,
        c_child: f64,
        d: f64,
        rng: &mut R,
    ) -> bool {
        if c_child <= c_parent {
            return true;
        }
        let slope = (c_child - c_parent) / d.max(1e-12);
        let p = (-slope / self.temperature).exp();
        if rng.gen::<f64>() < p {
            self.temperature /= self.factor;
            self.failures = 0;
            true
        } else {
            self.failures += 1;
            if self.failures > self.max_failures {
                self.temperature *= self.factor;
                self.failures = 0;
            }
            false
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn downhill_always_passes_and_rejections_heat_up() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        let mut t = TransitionTest::new(&TransitionSettings {
            initial_temperature: 1e-9,
            temperature_factor: 2.0,
            max_failures: 2,
        });
        assert!(t.accept(5.0, 4.0, 1.0, &mut rng));
        for _ in 0..3 {
            assert!(!t.accept(4.0, 5.0, 1.0, &mut rng));
        }
        assert_eq!(t.temperature, 2e-9);
    }
}
