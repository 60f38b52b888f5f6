//! The non-dominated sorting algorithms, each ranking rows of integer keys
//! (see [`crate::keys`]) visited in lexicographic order, and Deb's sort as
//! the reference. [`crate::ParetoSorter`] prepares the keys and the order and
//! picks the algorithm.

pub(crate) mod deb;
pub(crate) mod ens;
pub(crate) mod ndt;
pub(crate) mod sweep2d;
pub(crate) mod sweep3d;

/// The front a point joins in the ENS scheme (Zhang et al. 2015): the first
/// of the `fronts` fronts for which `has_dominator(k)` is false, `fronts` if
/// every one holds a dominator. "Front `k` holds a dominator of the point"
/// holds for a prefix of the fronts (points are processed in lexicographic
/// order), so a binary search finds it. Shared by ENS-BS, ENS-NDT and the
/// three-objective sweep, which differ only in the per-front query.
#[inline]
pub(crate) fn first_front_without_dominator(
    fronts: usize,
    mut has_dominator: impl FnMut(usize) -> bool,
) -> usize {
    let (mut lo, mut hi) = (0, fronts);
    while lo < hi {
        let mid = lo + (hi - lo) / 2;
        if has_dominator(mid) {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    lo
}

/// Makes front `*fronts` available in `pool` (emptied, reusing a buffer of an
/// earlier call when there is one) and counts it.
#[inline]
pub(crate) fn open_front<T>(pool: &mut Vec<Vec<T>>, fronts: &mut usize) {
    if pool.len() == *fronts {
        pool.push(Vec::new());
    }
    pool[*fronts].clear();
    *fronts += 1;
}
