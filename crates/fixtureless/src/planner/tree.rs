//! The search tree: nodes with their parent, the pusher and twist of the
//! edge from it and the cost from the root; RRT*'s reparenting with cost
//! propagation; paths back to the root.

use super::nearest::NearestNeighbors;
use super::status::TreeNode;
use crate::model::{edge_cost, PlanStep};
use crate::se2::{Pose, Twist};

#[derive(Debug, Clone)]
pub(crate) struct Node {
    pub q: Pose,
    pub parent: Option<usize>,
    pub pusher: Option<usize>,
    pub twist: Twist,
    pub cost: f64,
    /// Distance to the goal in the metric (T-RRT's configuration cost).
    pub goal_distance: f64,
    children: Vec<usize>,
}

/// The tree and its nearest-neighbour index (same indices).
#[derive(Debug)]
pub(crate) struct Tree {
    nodes: Vec<Node>,
    index: Box<dyn NearestNeighbors>,
}

impl Tree {
    /// A tree with only its root at `q`.
    pub fn new(q: Pose, goal_distance: f64, mut index: Box<dyn NearestNeighbors>) -> Self {
        index.add(q);
        Tree {
            nodes: vec![Node {
                q,
                parent: None,
                pusher: None,
                twist: Twist::ZERO,
                cost: 0.0,
                goal_distance,
                children: Vec::new(),
            }],
            index,
        }
    }

    #[inline]
    pub fn node(&self, i: usize) -> &Node {
        &self.nodes[i]
    }

    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// The node nearest `q`.
    #[inline]
    pub fn nearest(&self, q: Pose) -> usize {
        self.index.nearest(q)
    }

    /// At most `k` nodes within `radius` of `q`, nearest first.
    #[inline]
    pub fn near(&self, q: Pose, radius: f64, k: usize, out: &mut Vec<usize>) {
        self.index.within(q, radius, k, out);
    }

    /// Adds a child of `parent`; returns its index.
    pub fn add(
        &mut self,
        parent: usize,
        pusher: usize,
        q: Pose,
        twist: Twist,
        cost: f64,
        goal_distance: f64,
    ) -> usize {
        let idx = self.nodes.len();
        self.nodes.push(Node {
            q,
            parent: Some(parent),
            pusher: Some(pusher),
            twist,
            cost,
            goal_distance,
            children: Vec::new(),
        });
        self.index.add(q);
        self.nodes[parent].children.push(idx);
        idx
    }

    /// Makes `new_parent` the parent of `n` with a new edge; the costs of
    /// `n`'s subtree follow (a child's edge cost depends on its parent's
    /// pusher).
    pub fn reparent(
        &mut self,
        n: usize,
        new_parent: usize,
        pusher: usize,
        twist: Twist,
        cost: f64,
    ) {
        if let Some(old) = self.nodes[n].parent {
            self.nodes[old].children.retain(|&c| c != n);
        }
        let node = &mut self.nodes[n];
        node.parent = Some(new_parent);
        node.pusher = Some(pusher);
        node.twist = twist;
        node.cost = cost;
        self.nodes[new_parent].children.push(n);
        let mut stack = vec![n];
        while let Some(i) = stack.pop() {
            let (c, p) = (self.nodes[i].cost, self.nodes[i].pusher);
            for k in 0..self.nodes[i].children.len() {
                let ch = self.nodes[i].children[k];
                let jc = self.nodes[ch].pusher.expect("non-root nodes have a pusher");
                self.nodes[ch].cost = c + edge_cost(p, jc);
                stack.push(ch);
            }
        }
    }

    /// The pushes from the root to node `i`.
    pub fn path_to(&self, mut i: usize) -> Vec<PlanStep> {
        let mut steps = Vec::new();
        while let Some(p) = self.nodes[i].parent {
            let n = &self.nodes[i];
            steps.push(PlanStep {
                pusher: n.pusher.expect("non-root nodes have a pusher"),
                from: self.nodes[p].q,
                to: n.q,
                twist: n.twist,
            });
            i = p;
        }
        steps.reverse();
        steps
    }

    /// The node nearest the goal (the first among ties).
    pub fn closest_to_goal(&self) -> usize {
        (0..self.nodes.len())
            .min_by(|&a, &b| {
                self.nodes[a]
                    .goal_distance
                    .total_cmp(&self.nodes[b].goal_distance)
            })
            .unwrap_or(0)
    }

    /// The nodes, for pictures of the search.
    pub fn export(&self) -> Vec<TreeNode> {
        self.nodes
            .iter()
            .map(|n| TreeNode {
                q: n.q,
                parent: n.parent,
                pusher: n.pusher,
            })
            .collect()
    }
}
