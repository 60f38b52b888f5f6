//! The two-objective sweep for small inputs (an optimizer's population).
//!
//! The fronts of [`super::sweep2d`], without its preparation: the points,
//! at most [`SMALL_2D_MAX`], go from the objective matrix straight into a
//! fixed-size buffer by a bucket pass on the first objective, are
//! insertion-sorted there (no key matrix, no packed comparison sort, no
//! second pass over runs of equal first values), then peeled front by
//! front, each front a branch-free sweep over the points still left (see
//! [`Buffers::sweep`]). It keeps what the fused ordering of `order_into`
//! and `ranking_into` ([`crate::small_order`]) needs: each front's
//! positions in sorted order and, for `order_into`, one bit set of point
//! indices per front, from which the `Fronts` lists come. The insertion
//! sort's O(N²) worst case (and the peeling's, O(N · fronts)) is why
//! [`SortAlgorithm::Auto`](super::SortAlgorithm::Auto) uses it only up to
//! [`SMALL_2D_MAX`] points.
//!
//! It compares the `f64` values themselves, not the order-preserving keys of
//! [`crate::keys`]: for finite values (all an
//! [`ObjectiveMatrix`](crate::ObjectiveMatrix) holds) `<`, `<=` and `==`
//! order them exactly as the keys do, `-0.0 == 0.0` included, and the
//! conversions to and from keys were a large part of the cost at this size.

use super::bucket::{insertion_sort, range_of, Buckets, MASK};
use crate::matrix::ObjectiveMatrix;

/// Up to this many points (feasible points, for constrained sorting)
/// [`SortAlgorithm::Auto`](super::SortAlgorithm::Auto) picks the small sweep
/// for one or two objectives.
pub(crate) const SMALL_2D_MAX: usize = 64;
// The buffers' index masks (and the bit sets of `u64`) rely on it.
const _: () = assert!(SMALL_2D_MAX == super::bucket::MAX_ITEMS && SMALL_2D_MAX.is_power_of_two());

/// One point to rank: its two objectives (the second `0.0` for a single
/// objective) and its index.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Point2d {
    pub(crate) f1: f64,
    pub(crate) f2: f64,
    pub(crate) index: usize,
}

impl Point2d {
    /// Whether `self` comes after `other` in lexicographic order of the
    /// objectives (`-0.0 == 0.0`; identical points are not after each
    /// other, so a stable sort keeps them in index order).
    #[inline]
    pub(crate) fn after(&self, other: &Point2d) -> bool {
        self.f1 > other.f1 || (self.f1 == other.f1 && self.f2 > other.f2)
    }

    /// Whether `self` and `other` are the same objective vector.
    #[inline]
    pub(crate) fn same_objectives(&self, other: &Point2d) -> bool {
        self.f1 == other.f1 && self.f2 == other.f2
    }
}

/// The small sweep's buffers and, after [`Small2d::rank`], its results,
/// allocated on first use (a sorter is cheap to create).
#[derive(Debug, Clone, Default)]
pub(crate) struct Small2d {
    buffers: Option<Box<Buffers>>,
}

/// Fixed-size buffers (at most [`SMALL_2D_MAX`] points, so at most as many
/// fronts): indices are masked instead of bounds-checked (or are `u8` into
/// buffers of 256 entries), and nothing is resized per call. "Position" is a
/// position in the sorted points.
#[derive(Debug, Clone)]
pub(crate) struct Buffers {
    /// The points ranked (the feasible ones) in lexicographic order,
    /// identical points by index; the first `len` entries are used.
    sorted: [Point2d; SMALL_2D_MAX],
    /// Number of points ranked.
    len: usize,
    /// The indices of the feasible points, when some are not.
    feasible: [u8; SMALL_2D_MAX],
    buckets: Buckets,
    /// After [`Small2d::rank`]: the number of feasible fronts.
    pub(crate) fronts: usize,
    /// After [`Small2d::rank`]: the positions of front 0, ascending, then
    /// those of front 1, and so on.
    by_front: [u8; 256],
    /// After [`Small2d::rank`]: the first entry of each front in `by_front`.
    starts: [u8; SMALL_2D_MAX],
    /// After [`Small2d::rank`]: the number of points of each front.
    pub(crate) sizes: [u8; SMALL_2D_MAX],
    /// After [`Small2d::rank`]: bit `k` set if front `k` holds identical points.
    pub(crate) duplicate_fronts: u64,
    /// After [`Small2d::rank`] with `MEMBERS`: bit `i` of `members[k]` set
    /// if point `i` is in front `k` (feasible fronts, then the infeasible
    /// ones the caller adds).
    pub(crate) members: [u64; SMALL_2D_MAX],
    /// The sweep's second objective of each position.
    f2: [f64; 256],
    /// The sweep's flags: 1 at a position whose point is identical to the
    /// previous position's (written only if some neighbours share their
    /// first objective).
    duplicate: [u8; 256],
    /// The sweep's positions not in a front yet, ascending.
    remaining: [u8; 256],
    /// The sweep's front of each position.
    front_of: [u8; 256],
}

impl Default for Buffers {
    fn default() -> Self {
        Self {
            sorted: [Point2d::default(); SMALL_2D_MAX],
            len: 0,
            feasible: [0; SMALL_2D_MAX],
            buckets: Buckets::default(),
            fronts: 0,
            by_front: [0; 256],
            starts: [0; SMALL_2D_MAX],
            sizes: [0; SMALL_2D_MAX],
            duplicate_fronts: 0,
            members: [0; SMALL_2D_MAX],
            f2: [0.0; 256],
            duplicate: [0; 256],
            remaining: [0; 256],
            front_of: [0; 256],
        }
    }
}

impl Small2d {
    /// The buffers of the last [`Self::rank`] (allocated on first use).
    pub(crate) fn buffers(&mut self) -> &mut Buffers {
        self.buffers.get_or_insert_with(Box::default)
    }

    /// Ranks the points of `objectives` (`m <= 2`, at most [`SMALL_2D_MAX`]
    /// points) whose violation is 0 (all points without `violations`),
    /// pushing `(violation key, point)` of the others onto `infeasible`:
    /// sorts them lexicographically and sweeps them (see [`Buffers`] for
    /// what is kept; with `MEMBERS` the ranks are also in `members`, without
    /// it `members` is not written). Returns the number of fronts.
    pub(crate) fn rank<const MEMBERS: bool>(
        &mut self,
        objectives: ObjectiveMatrix<'_>,
        violations: Option<&[f64]>,
        infeasible: &mut Vec<(u64, usize)>,
    ) -> usize {
        let b = self.buffers();
        b.sort(objectives, violations, infeasible);
        b.sweep::<MEMBERS>()
    }
}

impl Buffers {
    /// The points in lexicographic order (identical points by index).
    #[inline]
    pub(crate) fn sorted(&self) -> &[Point2d; SMALL_2D_MAX] {
        &self.sorted
    }

    /// Fills `sorted` with the feasible points (see [`Small2d::rank`]) in
    /// lexicographic order, identical points by index: a bucket pass on the
    /// first objective straight from `objectives` (no copy of the points in
    /// input order), then insertion sort.
    fn sort(
        &mut self,
        objectives: ObjectiveMatrix<'_>,
        violations: Option<&[f64]>,
        infeasible: &mut Vec<(u64, usize)>,
    ) {
        let n = objectives.len();
        assert!(
            n <= SMALL_2D_MAX,
            "the small sweep takes at most {SMALL_2D_MAX} points"
        );
        let mut len = n;
        if let Some(cv) = violations {
            len = 0;
            for (index, &v) in cv.iter().enumerate() {
                if v == 0.0 {
                    self.feasible[len & MASK] = index as u8;
                    len += 1;
                } else {
                    infeasible.push((crate::keys::key(v), index));
                }
            }
        }
        self.len = len;
        let data = objectives.as_slice();
        match (objectives.objectives(), len == n) {
            (2, true) => {
                // Sliced to the points, so that indexing needs no check.
                let data = &data[..2 * len];
                self.sort_points(|j| j, |i| (data[2 * i], data[2 * i + 1]));
            }
            (2, false) => {
                let feasible = self.feasible;
                self.sort_points(
                    |j| usize::from(feasible[j & MASK]),
                    |i| (data[2 * i], data[2 * i + 1]),
                );
            }
            (_, true) => self.sort_points(|j| j, |i| (data[i], 0.0)),
            (_, false) => {
                let feasible = self.feasible;
                self.sort_points(|j| usize::from(feasible[j & MASK]), |i| (data[i], 0.0));
            }
        }
    }

    /// [`Self::sort`] of the `len` points `index(0..len)`, point `i` having
    /// the objectives `objectives(i)`.
    #[inline]
    fn sort_points(
        &mut self,
        index: impl Fn(usize) -> usize,
        objectives: impl Fn(usize) -> (f64, f64),
    ) {
        let len = self.len;
        let point = |j: usize| {
            let i = index(j);
            let (f1, f2) = objectives(i);
            Point2d { f1, f2, index: i }
        };
        let f1 = |j: usize| objectives(index(j)).0;
        let range = range_of((0..len).map(f1));
        if self.buckets.assign(len, range, f1) {
            for j in 0..len {
                self.sorted[self.buckets.slot(j)] = point(j);
            }
        } else {
            for (j, slot) in self.sorted[..len].iter_mut().enumerate() {
                *slot = point(j);
            }
        }
        insertion_sort(&mut self.sorted, len, Point2d::after);
    }

    /// The positions of front `k` (after [`Small2d::rank`], `k` below its
    /// number of fronts), ascending.
    #[inline]
    pub(crate) fn front(&self, k: usize) -> &[u8] {
        let start = usize::from(self.starts[k & MASK]);
        &self.by_front[start..start + usize::from(self.sizes[k & MASK])]
    }

    /// Appends the points of front `k` (after [`Small2d::rank`], `k` below
    /// its number of fronts) to `out`, ascending: gathered into a bit set,
    /// listed lowest first.
    pub(crate) fn front_into(&self, k: usize, out: &mut Vec<usize>) {
        let mut bits = self.front_bits(k);
        out.extend((0..self.sizes[k & MASK]).map(|_| {
            let i = bits.trailing_zeros() as usize;
            bits &= bits.wrapping_sub(1);
            i
        }));
    }

    /// The points of front `k` as a bit set.
    #[inline]
    fn front_bits(&self, k: usize) -> u64 {
        self.front(k).iter().fold(0u64, |bits, &position| {
            bits | 1 << (self.sorted[usize::from(position) & MASK].index & MASK)
        })
    }

    /// Ranks the sorted points (see [`Small2d::rank`]) by peeling: front
    /// after front, one pass over the points not in a front yet, in sorted
    /// order. Each pass is the 2-D sweep of a single front: a point joins
    /// it if its second objective is below the smallest of the points that
    /// joined before it (then nothing of the pass dominates it, and it
    /// dominates nothing that joined: their first objectives are at most
    /// its own, their second ones larger), or if it is identical to the
    /// point before it and that point joined. The sweep over all fronts at
    /// once (`sweep2d`: each point searches the fronts' smallest second
    /// objectives) gives the same fronts, each in ascending position, but
    /// its search loop's exit is mispredicted about once per point; here
    /// every decision is arithmetic and only a pass's end is a branch
    /// (measured faster for populations although it costs more
    /// instructions, see `docs/performance.md`). O(N · fronts).
    ///
    /// Identical points are neighbours in sorted order (the sort keeps them
    /// together), and the passes keep them together and in order, so each
    /// pass sees an identical point right after its twin. They are looked
    /// for only where two neighbours share their first objective.
    fn sweep<const MEMBERS: bool>(&mut self) -> usize {
        let n = self.len;
        let Self {
            sorted,
            by_front,
            starts,
            sizes,
            f2,
            duplicate,
            remaining,
            front_of,
            ..
        } = self;
        for (value, p) in f2.iter_mut().zip(&sorted[..n]) {
            *value = p.f2;
        }
        // Sorted lexicographically, a point is not before the previous one:
        // it is identical to it unless one of its objectives is greater,
        // i.e. if neither is (values are finite; `-0.0` and `0.0` are
        // equal). So only neighbours with equal first objectives can be
        // identical, and only then are they looked for.
        let not_after = |w: &[Point2d]| u8::from(w[1].f1 <= w[0].f1) & u8::from(w[1].f2 <= w[0].f2);
        let equal_first = sorted[..n]
            .windows(2)
            .fold(0u8, |any, w| any | u8::from(w[1].f1 <= w[0].f1));
        let mut any_duplicate = 0u8;
        if equal_first != 0 {
            duplicate[0] = 0;
            for (flag, w) in duplicate[1..].iter_mut().zip(sorted[..n].windows(2)) {
                *flag = not_after(w);
                any_duplicate |= *flag;
            }
        }
        // The first pass takes the positions in order; the next ones those
        // the previous pass left in `remaining`.
        let mut left = n as u8;
        let mut fronts = 0u8;
        let mut duplicate_fronts = 0u64;
        while left > 0 {
            let duplicate = |position: u8| duplicate[usize::from(position)];
            let (kept, duplicates) = match (any_duplicate, fronts) {
                (0, 0) => peel::<true>(left, 0, f2, remaining, front_of, |_| 0),
                (0, _) => peel::<false>(left, fronts, f2, remaining, front_of, |_| 0),
                (_, 0) => peel::<true>(left, 0, f2, remaining, front_of, duplicate),
                _ => peel::<false>(left, fronts, f2, remaining, front_of, duplicate),
            };
            sizes[usize::from(fronts) & MASK] = left - kept;
            duplicate_fronts |= u64::from(duplicates) << (fronts & MASK as u8);
            fronts += 1;
            left = kept;
        }
        // The fronts' positions, ascending within each: a counting sort by
        // front (`starts` as the cursors first).
        let mut start = 0u8;
        for (cursor, &size) in starts.iter_mut().zip(&sizes[..usize::from(fronts)]) {
            *cursor = start;
            start += size;
        }
        for position in 0..n as u8 {
            let cursor = &mut starts[usize::from(front_of[usize::from(position)]) & MASK];
            by_front[usize::from(*cursor)] = position;
            *cursor += 1;
        }
        // Each cursor ends at its front's end: back to the start.
        for (cursor, &size) in starts.iter_mut().zip(&sizes[..usize::from(fronts)]) {
            *cursor -= size;
        }
        let fronts = usize::from(fronts);
        self.fronts = fronts;
        self.duplicate_fronts = duplicate_fronts;
        if MEMBERS {
            for k in 0..fronts {
                self.members[k & MASK] = self.front_bits(k);
            }
        }
        fronts
    }
}

/// One pass of [`Buffers::sweep`]: front `front` from the `left`
/// positions of `remaining` (ascending; `f2`: second objective by
/// position), or if `FIRST` from the positions `0..left`. Writes `front`
/// into `front_of` for every position of the pass (a position left for
/// later passes is overwritten there) and moves the positions not in the
/// front to the start of `remaining`, in order (in place: a position is
/// moved only to an entry already read).
/// `duplicate(position)` is 1 if the point at `position` is identical to
/// the previous position's (then it joins the front if and only if that
/// point did). Returns the number of positions left and 1 if the front
/// holds identical points.
#[inline(always)]
fn peel<const FIRST: bool>(
    left: u8,
    front: u8,
    f2: &[f64; 256],
    remaining: &mut [u8; 256],
    front_of: &mut [u8; 256],
    duplicate: impl Fn(u8) -> u8,
) -> (u8, u8) {
    let mut smallest = f64::INFINITY;
    let (mut joined, mut kept, mut duplicates) = (0u8, 0u8, 0u8);
    for i in 0..left {
        let position = if FIRST { i } else { remaining[usize::from(i)] };
        let value = f2[usize::from(position)];
        let below = value < smallest;
        let identical = duplicate(position);
        joined = u8::from(below) | (identical & joined);
        duplicates |= identical & joined;
        front_of[usize::from(position)] = front;
        remaining[usize::from(kept)] = position;
        kept += joined ^ 1;
        smallest = if below { value } else { smallest };
    }
    (kept, duplicates)
}
