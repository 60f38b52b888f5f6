//! The two-objective sweep for small inputs (an optimizer's population).
//!
//! The same sweep as [`super::sweep2d`], without its preparation: the
//! points, at most [`SMALL_2D_MAX`], go from the objective matrix straight
//! into a fixed-size buffer by a bucket pass on the first objective, are
//! insertion-sorted there (no key matrix, no packed comparison sort, no
//! second pass over runs of equal first values) and swept once. The sweep
//! keeps what the fused ordering of `order_into` ([`crate::small_order`])
//! needs: each front's points linked in sorted order, and one bit set of
//! point indices per front, from which the `Fronts` lists come. The
//! insertion sort's O(N²) worst case is why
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
/// fronts): indices are masked instead of bounds-checked, and nothing is
/// resized per call. "Position" is a position in the sorted points.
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
    /// After [`Small2d::rank`]: the first position of each front.
    pub(crate) head: [u8; SMALL_2D_MAX],
    /// After [`Small2d::rank`]: the last position of each front.
    pub(crate) tail: [u8; SMALL_2D_MAX],
    /// After [`Small2d::rank`]: the next position in the same front
    /// (positions of a front ascend; meaningless at its tail).
    pub(crate) next: [u8; SMALL_2D_MAX],
    /// After [`Small2d::rank`]: the number of points of each front.
    pub(crate) sizes: [u8; SMALL_2D_MAX],
    /// After [`Small2d::rank`]: bit `k` set if front `k` holds identical points.
    pub(crate) duplicate_fronts: u64,
    /// After [`Small2d::rank`]: bit `i` of `members[k]` set if point `i`
    /// is in front `k` (feasible fronts, then the infeasible ones the
    /// caller adds).
    pub(crate) members: [u64; SMALL_2D_MAX],
    /// `last[k]`: the smallest second objective of front `k` so far (see
    /// `sweep2d`), then `+inf` up to entry 16 (the scan's sentinel). 256
    /// entries, so that a `u8` index needs no bounds check.
    last: [f64; 256],
}

impl Default for Buffers {
    fn default() -> Self {
        Self {
            sorted: [Point2d::default(); SMALL_2D_MAX],
            len: 0,
            feasible: [0; SMALL_2D_MAX],
            buckets: Buckets::default(),
            fronts: 0,
            head: [0; SMALL_2D_MAX],
            tail: [0; SMALL_2D_MAX],
            next: [0; SMALL_2D_MAX],
            sizes: [0; SMALL_2D_MAX],
            duplicate_fronts: 0,
            members: [0; SMALL_2D_MAX],
            last: [0.0; 256],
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
    /// what is kept; the ranks are in `members`). Returns the number of
    /// fronts.
    pub(crate) fn rank(
        &mut self,
        objectives: ObjectiveMatrix<'_>,
        violations: Option<&[f64]>,
        infeasible: &mut Vec<(u64, usize)>,
    ) -> usize {
        let b = self.buffers();
        b.sort(objectives, violations, infeasible);
        b.sweep()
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

    /// Ranks the sorted points with the 2-D sweep (see [`Small2d::rank`]).
    fn sweep(&mut self) -> usize {
        let n = self.len;
        let Self {
            sorted,
            head,
            tail,
            next,
            sizes,
            members,
            last,
            ..
        } = self;
        // `+inf` beyond the last front, up to 16 entries: the linear
        // scan's sentinel.
        last[..16].fill(f64::INFINITY);
        let mut fronts = 0;
        let mut duplicate_fronts = 0u64;
        // The previous point's objectives (NaN, equal to nothing, before the
        // first point) and front.
        let (mut previous_f1, mut previous_f2) = (f64::NAN, f64::NAN);
        let mut previous_front = 0;
        for (position, p) in sorted[..n].iter().enumerate() {
            let k = if p.f1 == previous_f1 && p.f2 == previous_f2 {
                // An identical point: the same front.
                duplicate_fronts |= 1 << previous_front;
                previous_front
            } else {
                // `last` ascends (then `+inf`): the first front whose
                // smallest second objective exceeds `p.f2`. A population has
                // few fronts, where a linear scan (`+inf` stops it) beats a
                // binary search: its branches are predicted, while the
                // search's dependent loads wait for the previous point's
                // store (measured; same answer).
                let k = if fronts < 16 {
                    let mut k = 0u8;
                    while last[usize::from(k)] <= p.f2 {
                        k += 1;
                    }
                    usize::from(k)
                } else {
                    last[..fronts].partition_point(|&x| x <= p.f2)
                };
                last[k & 255] = p.f2;
                if k == fronts {
                    fronts += 1;
                    head[k & MASK] = position as u8;
                    tail[k & MASK] = position as u8;
                    sizes[k & MASK] = 0;
                    members[k & MASK] = 0;
                }
                k & MASK
            };
            // For a new front this links its head to itself, harmlessly.
            next[usize::from(tail[k]) & MASK] = position as u8;
            tail[k] = position as u8;
            sizes[k] += 1;
            members[k] |= 1 << (p.index & MASK);
            (previous_f1, previous_f2, previous_front) = (p.f1, p.f2, k);
        }
        self.fronts = fronts;
        self.duplicate_fronts = duplicate_fronts;
        fronts
    }
}
