//! The exact O(N log N) two-objective sweep (spec §6.1; Jensen 2003, 2-D case).
//!
//! `last[k]` is the second key of the point added last to front `k`, which is
//! the front's smallest. Points are visited in lexicographic order, so every
//! earlier point is lexicographically smaller; for distinct points, front `k`
//! dominates the current point `p` iff `last[k] <= p_2`. That predicate holds
//! for a prefix of the fronts (`last` is non-decreasing), so a binary search
//! finds `p`'s front. A single objective is the 2-D case with a constant
//! second one.

use crate::keys::insertion_sort_by;

/// Ranks the rows of `keys` (row-major, `m <= 2` columns) visited in
/// lexicographic `order`: a row identical to the previous one takes its
/// front; the others go through [`place`]. Writes the front of row `r` into
/// `rank[r]` and returns the number of fronts.
pub(crate) fn rank_in_order(
    keys: &[u64],
    m: usize,
    order: &[usize],
    last: &mut Vec<u64>,
    rank: &mut [usize],
) -> usize {
    debug_assert!((1..=2).contains(&m));
    last.clear();
    // The previous row's keys and front (no row before the first).
    let mut previous: Option<((u64, u64), usize)> = None;
    for &r in order {
        let row = if m == 2 {
            (keys[2 * r], keys[2 * r + 1])
        } else {
            (keys[r], 0)
        };
        let front = match previous {
            Some((p, front)) if p == row => front,
            _ => place(last, row.1),
        };
        rank[r] = front;
        previous = Some((row, front));
    }
    last.len()
}

/// The front of the next distinct point (in lexicographic order) whose
/// second key is `second`, updating `last`.
#[inline]
fn place(last: &mut Vec<u64>, second: u64) -> usize {
    let k = last.partition_point(|&x| x <= second);
    if k == last.len() {
        last.push(second);
    } else {
        last[k] = second;
    }
    k
}

/// Up to this many rows of two objectives [`SortAlgorithm::Auto`](crate::SortAlgorithm::Auto)
/// ranks with [`rank_small`].
pub(crate) const SMALL: usize = 64;

/// The sweep of [`rank_in_order`] for an optimizer's population (at most
/// [`SMALL`] rows of two objectives), without the key preparation: the
/// rows' `f64` values are sorted by a bucket pass on `f1` and insertion
/// sort, and the sweep runs on them. For finite values `<`, `<=` and `==`
/// order them as the keys do, `-0.0 == 0.0` included. At this size building
/// keys and the general lexicographic sort cost more than the sweep itself;
/// the buffers are on the stack.
///
/// The rows are the points `points` (in row order) of the row-major
/// two-objective `data`. Writes the rows in lexicographic order into
/// `order` (identical rows by row) and the front of row `r` into
/// `rank[r]`; returns the number of fronts.
pub(crate) fn rank_small(
    data: &[f64],
    points: impl Iterator<Item = usize> + Clone,
    order: &mut Vec<usize>,
    rank: &mut [usize],
) -> usize {
    let rows = rank.len();
    assert!(rows <= SMALL, "at most {SMALL} rows");
    let f1 = |i: usize| data[2 * i];
    // Bucket pass: `f1` interpolated between its extremes onto `rows`
    // buckets, so that the insertion sort below has only the few inversions
    // inside buckets to undo (random points leave about N²/4 otherwise).
    // Equal values share a bucket, and the pass is stable.
    let (mut low, mut high) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in points.clone().map(f1) {
        low = if v < low { v } else { low };
        high = if v > high { v } else { high };
    }
    let scale = (rows as f64 - 1.0) / (high - low);
    let scale = if scale.is_finite() && scale > 0.0 {
        scale
    } else {
        0.0
    };
    let mut bucket = [0u8; SMALL];
    let mut starts = [0u8; SMALL + 1];
    for (b, i) in bucket.iter_mut().zip(points.clone()) {
        // In `[0, rows - 1]` up to rounding (`as` saturates below).
        *b = (((f1(i) - low) * scale) as usize).min(rows - 1) as u8;
        starts[usize::from(*b) + 1] += 1;
    }
    for b in 1..rows {
        starts[b] += starts[b - 1];
    }
    let mut sorted = [(0.0, 0.0, 0); SMALL];
    for (r, (&b, i)) in bucket.iter().zip(points).enumerate() {
        let slot = &mut starts[usize::from(b)];
        sorted[usize::from(*slot)] = (data[2 * i], data[2 * i + 1], r);
        *slot += 1;
    }
    let sorted = &mut sorted[..rows];
    // Lexicographic; stable, so identical rows stay by row.
    insertion_sort_by(sorted, |a, b| a.0 > b.0 || (a.0 == b.0 && a.1 > b.1));
    order.clear();
    order.extend(sorted.iter().map(|p| p.2));
    // The sweep of `rank_in_order`, on the values.
    let mut last = [0.0; SMALL];
    let mut fronts = 0;
    let mut previous = (f64::NAN, f64::NAN, 0);
    for &(f1, f2, r) in sorted.iter() {
        let front = if previous.0 == f1 && previous.1 == f2 {
            previous.2
        } else {
            let k = last[..fronts].partition_point(|&x| x <= f2);
            last[k] = f2;
            fronts = fronts.max(k + 1);
            k
        };
        rank[r] = front;
        previous = (f1, f2, front);
    }
    fronts
}
