//! Loops from pieces: a drawing's lines, arcs and open polylines joined end
//! to end (ends within a distance meet) into closed loops. What cannot be
//! closed is counted, not guessed.

use std::collections::HashMap;

/// The closed loops the `pieces` (polylines, each two points or more) join
/// into, ends within `join` meeting, and the number of open chains left.
pub fn loops(pieces: &[Vec<[f64; 2]>], join: f64) -> (Vec<Vec<[f64; 2]>>, usize) {
    let join = join.max(1e-12);
    let cell = |p: [f64; 2]| ((p[0] / join).floor() as i64, (p[1] / join).floor() as i64);
    // Every piece's two ends, by grid cell of side `join`.
    let mut grid: HashMap<(i64, i64), Vec<(usize, bool)>> = HashMap::new();
    for (i, p) in pieces.iter().enumerate() {
        if p.len() < 2 {
            continue;
        }
        grid.entry(cell(p[0])).or_default().push((i, false));
        grid.entry(cell(p[p.len() - 1]))
            .or_default()
            .push((i, true));
    }
    let end = |i: usize, last: bool| {
        let p = &pieces[i];
        if last {
            p[p.len() - 1]
        } else {
            p[0]
        }
    };
    let near = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).hypot(a[1] - b[1]) <= join;
    let mut used = vec![false; pieces.len()];
    let (mut out, mut open) = (Vec::new(), 0);
    for first in 0..pieces.len() {
        if used[first] || pieces[first].len() < 2 {
            continue;
        }
        used[first] = true;
        let mut ring = pieces[first].clone();
        let start = ring[0];
        loop {
            let tip = *ring.last().expect("a chain has points");
            if ring.len() > 2 && near(tip, start) {
                ring.pop();
                out.push(ring);
                break;
            }
            let (cx, cz) = cell(tip);
            let next = (cx - 1..=cx + 1)
                .flat_map(|x| (cz - 1..=cz + 1).map(move |z| (x, z)))
                .filter_map(|c| grid.get(&c))
                .flatten()
                .find(|&&(i, last)| !used[i] && near(end(i, last), tip))
                .copied();
            match next {
                Some((i, last)) => {
                    used[i] = true;
                    let p = &pieces[i];
                    if last {
                        ring.extend(p.iter().rev().skip(1));
                    } else {
                        ring.extend(p.iter().skip(1));
                    }
                }
                None => {
                    open += 1;
                    break;
                }
            }
        }
    }
    (out, open)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn four_lines_in_any_order_and_direction_close_a_square() {
        let pieces = vec![
            vec![[10.0, 0.0], [10.0, 10.0]],
            vec![[0.0, 0.0], [10.0, 0.0]],
            vec![[0.0, 10.0], [0.0, 0.0]],
            vec![[0.0, 10.0], [10.0, 10.0]],
        ];
        let (loops, open) = loops(&pieces, 1e-6);
        assert_eq!(open, 0);
        assert_eq!(loops.len(), 1);
        assert_eq!(loops[0].len(), 4);
    }

    #[test]
    fn a_gap_wider_than_the_join_leaves_an_open_chain() {
        let pieces = vec![
            vec![[0.0, 0.0], [10.0, 0.0]],
            vec![[10.0, 0.0], [10.0, 10.0]],
            vec![[10.0, 10.0], [0.0, 10.0]],
            vec![[0.0, 10.0], [0.0, 0.5]],
        ];
        assert_eq!(loops(&pieces, 0.1), (vec![], 1));
        let (closed, open) = loops(&pieces, 1.0);
        assert_eq!((closed.len(), open), (1, 0));
    }
}
