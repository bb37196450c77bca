//! Nearest-neighbour queries over the tree's configurations (OMPL's
//! `NearestNeighbors`), behind a trait so that a spatial index can replace
//! the linear scan without touching the planner.

use crate::se2::{Metric, Pose};

/// A set of configurations, indexed in insertion order, answering nearest
/// and radius queries in a metric.
pub trait NearestNeighbors: std::fmt::Debug + Send + Sync {
    /// Adds `q`; its index is the number of configurations before it.
    fn add(&mut self, q: Pose);
    /// The index of the configuration nearest `q` (the lowest index among
    /// ties); the set must not be empty.
    fn nearest(&self, q: Pose) -> usize;
    /// The at most `k` configurations within `radius` of `q`, nearest first
    /// (ties by index), into `out`.
    fn within(&self, q: Pose, radius: f64, k: usize, out: &mut Vec<usize>);
    /// How many configurations there are.
    fn len(&self) -> usize;
    /// Whether there are none.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// The linear scan: exact, and fastest for the few hundred nodes regrasp
/// trees have.
#[derive(Debug, Clone)]
pub struct LinearNearest {
    metric: Metric,
    poses: Vec<Pose>,
}

impl LinearNearest {
    /// An empty set in `metric`.
    pub fn new(metric: Metric) -> Self {
        LinearNearest {
            metric,
            poses: Vec::new(),
        }
    }
}

impl NearestNeighbors for LinearNearest {
    fn add(&mut self, q: Pose) {
        self.poses.push(q);
    }

    fn nearest(&self, q: Pose) -> usize {
        let mut best = (f64::INFINITY, 0);
        for (i, p) in self.poses.iter().enumerate() {
            let d = self.metric.distance_squared(*p, q);
            if d < best.0 {
                best = (d, i);
            }
        }
        best.1
    }

    fn within(&self, q: Pose, radius: f64, k: usize, out: &mut Vec<usize>) {
        let r2 = radius.powi(2);
        let mut within: Vec<(f64, usize)> = self
            .poses
            .iter()
            .enumerate()
            .filter_map(|(i, p)| {
                let d = self.metric.distance_squared(*p, q);
                (d <= r2).then_some((d, i))
            })
            .collect();
        if within.len() > k {
            within.select_nth_unstable_by(k, |a, b| a.0.total_cmp(&b.0));
            within.truncate(k);
        }
        within.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        out.clear();
        out.extend(within.into_iter().map(|(_, i)| i));
    }

    fn len(&self) -> usize {
        self.poses.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_and_within_follow_the_metric_and_break_ties_by_index() {
        let mut nn = LinearNearest::new(Metric::new(10.0));
        for q in [
            Pose::new(0.0, 0.0, 0.0),
            Pose::new(1.0, 0.0, 0.0),
            Pose::new(0.0, 0.0, 0.05), // 0.5 mm away in the metric
            Pose::new(-1.0, 0.0, 0.0),
        ] {
            nn.add(q);
        }
        assert_eq!(nn.len(), 4);
        assert_eq!(nn.nearest(Pose::new(0.1, 0.0, 0.0)), 0);
        assert_eq!(nn.nearest(Pose::new(0.0, 0.0, 0.04)), 2);
        let mut out = Vec::new();
        nn.within(Pose::new(0.0, 0.0, 0.0), 1.0, 8, &mut out);
        assert_eq!(out, vec![0, 2, 1, 3]);
        nn.within(Pose::new(0.0, 0.0, 0.0), 1.0, 2, &mut out);
        assert_eq!(out, vec![0, 2]);
    }
}
