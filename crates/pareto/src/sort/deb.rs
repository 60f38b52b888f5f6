//! Deb's fast non-dominated sort (Deb et al. 2002, spec §5.2): the reference oracle.
//!
//! It compares every pair of points with the `f64` dominance of
//! [`crate::dominance`] (not through the integer keys of the fast algorithms),
//! so the property tests check the fast algorithms against an independent
//! implementation.

use crate::dominance::{compare_rows, constrained_compare_rows, Dominance};
use crate::matrix::ObjectiveMatrix;

/// Deb's fast non-dominated sort, plain or constrained (violations checked by
/// the caller). Writes the front of every point into `rank` and returns the
/// number of fronts. O(M N²) time, O(N²) memory.
pub(crate) fn deb_fast_sort(
    objectives: ObjectiveMatrix<'_>,
    violations: Option<&[f64]>,
    rank: &mut Vec<usize>,
) -> usize {
    let n = objectives.len();
    let mut dominated_by_count = vec![0usize; n];
    let mut dominates_list: Vec<Vec<usize>> = vec![Vec::new(); n];
    for p in 0..n {
        for q in (p + 1)..n {
            let relation = match violations {
                None => compare_rows(objectives.row(p), objectives.row(q)),
                Some(cv) => {
                    constrained_compare_rows(objectives.row(p), cv[p], objectives.row(q), cv[q])
                }
            };
            match relation {
                Dominance::Dominates => {
                    dominates_list[p].push(q);
                    dominated_by_count[q] += 1;
                }
                Dominance::Dominated => {
                    dominates_list[q].push(p);
                    dominated_by_count[p] += 1;
                }
                Dominance::Equal | Dominance::Incomparable => {}
            }
        }
    }
    rank.clear();
    rank.resize(n, 0);
    let mut current: Vec<usize> = (0..n).filter(|&p| dominated_by_count[p] == 0).collect();
    let mut level = 0;
    while !current.is_empty() {
        let mut next = Vec::new();
        for &p in &current {
            rank[p] = level;
            for &q in &dominates_list[p] {
                dominated_by_count[q] -= 1;
                if dominated_by_count[q] == 0 {
                    next.push(q);
                }
            }
        }
        level += 1;
        current = next;
    }
    level
}
