//! Three-objective sweep with one 2-D staircase per front.
//!
//! Points are processed in lexicographic order, so every possible dominator
//! of a point comes before it and already has its front. Among earlier,
//! distinct points `q` dominates `p` iff `q_2 <= p_2` and `q_3 <= p_3`; so each
//! front only needs the staircase (the minimal elements) of its members'
//! `(f2, f3)` projections: front `k` dominates `p` iff the staircase entry
//! with the largest `f2 <= p_2` has `f3 <= p_3`. "Front `k` dominates `p`"
//! holds for a prefix of the fronts (as in ENS, Zhang et al. 2015), so `p`'s
//! front is found by binary search over the fronts.
//!
//! Cost: O(N log F log S) for the queries (F fronts, staircases of at most S
//! entries) plus the staircase updates. A staircase is a sorted `Vec`: the
//! updates move entries in memory, O(S) in the worst case but cheap because
//! staircases of random and of all-non-dominated inputs stay short (see
//! `docs/performance.md`); the bench covers both.

use super::{first_front_without_dominator, open_front};
use crate::keys::rows_equal;

/// A front's staircase: `(f2, f3)` keys, `f2` strictly increasing, `f3` strictly decreasing.
pub(crate) type Staircase = Vec<(u64, u64)>;

/// Whether some entry of `stairs` weakly dominates `(p2, p3)`.
#[inline]
fn staircase_dominates(stairs: &[(u64, u64)], p2: u64, p3: u64) -> bool {
    let below = stairs.partition_point(|e| e.0 <= p2);
    below > 0 && stairs[below - 1].1 <= p3
}

/// Adds `(p2, p3)`, not weakly dominated by any entry, removing the entries it dominates.
#[inline]
fn staircase_insert(stairs: &mut Staircase, p2: u64, p3: u64) {
    let start = stairs.partition_point(|e| e.0 < p2);
    let mut end = start;
    while end < stairs.len() && stairs[end].1 >= p3 {
        end += 1;
    }
    if end == start {
        stairs.insert(start, (p2, p3));
    } else {
        stairs[start] = (p2, p3);
        stairs.drain(start + 1..end);
    }
}

/// Ranks the rows of `keys` (row-major, `m <= 3` columns; missing objectives
/// are constant) visited in lexicographic `order`: a row identical to the
/// previous one takes its front. Writes the front of row `r` into `rank[r]`
/// and returns the number of fronts. `pool` keeps the staircases between
/// calls (only the first `F` are used).
pub(crate) fn rank_in_order(
    keys: &[u64],
    m: usize,
    order: &[usize],
    pool: &mut Vec<Staircase>,
    rank: &mut [usize],
) -> usize {
    debug_assert!((1..=3).contains(&m));
    let mut fronts = 0;
    let mut previous: Option<usize> = None;
    for &r in order {
        let row = &keys[r * m..(r + 1) * m];
        if let Some(p) = previous.filter(|&p| rows_equal(&keys[p * m..(p + 1) * m], row)) {
            rank[r] = rank[p];
            previous = Some(r);
            continue;
        }
        previous = Some(r);
        let p2 = if m >= 2 { row[1] } else { 0 };
        let p3 = if m >= 3 { row[2] } else { 0 };
        let lo = first_front_without_dominator(fronts, |k| staircase_dominates(&pool[k], p2, p3));
        if lo == fronts {
            open_front(pool, &mut fronts);
        }
        staircase_insert(&mut pool[lo], p2, p3);
        rank[r] = lo;
    }
    fronts
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn staircase_keeps_only_minimal_projections() {
        let mut s = Staircase::new();
        staircase_insert(&mut s, 5, 5);
        staircase_insert(&mut s, 2, 8);
        staircase_insert(&mut s, 8, 1);
        assert_eq!(s, vec![(2, 8), (5, 5), (8, 1)]);
        assert!(staircase_dominates(&s, 5, 5));
        assert!(staircase_dominates(&s, 6, 6));
        assert!(!staircase_dominates(&s, 4, 6));
        assert!(!staircase_dominates(&s, 1, 100));
        // (3, 4) dominates (5, 5) but not (2, 8) or (8, 1).
        staircase_insert(&mut s, 3, 4);
        assert_eq!(s, vec![(2, 8), (3, 4), (8, 1)]);
        // Same f2, smaller f3 replaces.
        staircase_insert(&mut s, 2, 7);
        assert_eq!(s, vec![(2, 7), (3, 4), (8, 1)]);
        // Dominates everything.
        staircase_insert(&mut s, 0, 0);
        assert_eq!(s, vec![(0, 0)]);
    }
}
