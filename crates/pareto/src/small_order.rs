//! The Pareto sorting scheme for small two-objective inputs (at most
//! [`SMALL_2D_MAX`] points) straight from the small sweep: each front is
//! walked through the sweep's positions, in sorted order, for its crowding
//! distances, and its points are put in order (the two `+inf` extremes by
//! point, then the finite distances descending, ties by point, by a bucket
//! pass and insertion sort); no front is sorted by objectives again. The
//! order and the ranks are kept in fixed buffers and written out once.
//!
//! Within a front of two objectives in lexicographic order, points with
//! equal first objectives are duplicates (equal second objectives too:
//! otherwise one would dominate the other), and across groups of duplicates
//! the second objective strictly decreases as the first increases. So a
//! front in the sweep's order (lexicographic, duplicates by index) is its
//! order by (first objective, point), and its order by (second objective,
//! point) is its groups of duplicates reversed, each group ascending by
//! point: exactly the orders the general crowding
//! ([`CrowdingWorkspace`](crate::crowding)) sorts for, with the same
//! tie-breaks. The distances are accumulated as there (objective 1, then
//! objective 2, starting from `0.0`; extremes `+inf`), with the same
//! operations in the same order, so they are bit-identical.
//!
//! The values are the `f64` objectives, not the keys' values (which turn
//! `-0.0` into `0.0`): a difference of two values differs only when both are
//! zeros, where it is `±0.0` either way, and adding `-0.0` instead of `0.0`
//! to a distance that starts at `0.0` changes nothing; a range of `±0.0` is
//! not positive either way.

use crate::keys::key;
use crate::sort::bucket::{range_of, sort_small, Buckets, MASK};
use crate::sort::small2d::{Buffers, SMALL_2D_MAX};

/// A point of a front and its crowding distance.
#[derive(Debug, Clone, Copy, Default)]
struct Crowded {
    crowding: f64,
    index: usize,
}

impl Crowded {
    /// Whether `self` comes after `other` in a front's order: crowding
    /// descending, then point ascending (for distances that are not NaN).
    #[inline]
    fn after(&self, other: &Crowded) -> bool {
        self.crowding < other.crowding
            || (self.crowding == other.crowding && self.index > other.index)
    }
}

/// Up to this many points a front's interior is sorted by plain insertion
/// sort, above by [`sort_small`] (bucket pass first).
const INSERTION_MAX: usize = 16;

/// Buffers of the fused ordering (at most [`SMALL_2D_MAX`] points, like the
/// small sweep's), allocated on first use.
#[derive(Debug, Clone, Default)]
pub(crate) struct SmallOrder {
    buffers: Option<Box<OrderBuffers>>,
}

#[derive(Debug, Clone)]
struct OrderBuffers {
    /// The total order so far (points, best first).
    order: [u8; SMALL_2D_MAX],
    /// Entries of `order` filled.
    filled: usize,
    /// The front being ordered: its points of infinite crowding distance.
    infinite: [usize; SMALL_2D_MAX],
    infinite_len: usize,
    /// The front being ordered: its other points.
    finite: [Crowded; SMALL_2D_MAX],
    finite_len: usize,
    /// Scratch of the sort of `finite`.
    finite_scratch: [Crowded; SMALL_2D_MAX],
    buckets: Buckets,
    /// One front's positions in the sweep's order (general fronts).
    positions: [u8; SMALL_2D_MAX],
    /// One front's distances, in its sweep order (general fronts).
    acc: [f64; SMALL_2D_MAX],
    /// One front's indices into `positions` in ascending order of the
    /// second objective (general fronts).
    second_order: [u8; SMALL_2D_MAX],
    /// Order keys ([`order_key`]) of a front with NaN distances.
    keys: Vec<u128>,
}

impl Default for OrderBuffers {
    fn default() -> Self {
        Self {
            order: [0; SMALL_2D_MAX],
            filled: 0,
            infinite: [0; SMALL_2D_MAX],
            infinite_len: 0,
            finite: [Crowded::default(); SMALL_2D_MAX],
            finite_len: 0,
            finite_scratch: [Crowded::default(); SMALL_2D_MAX],
            buckets: Buckets::default(),
            positions: [0; SMALL_2D_MAX],
            acc: [0.0; SMALL_2D_MAX],
            second_order: [0; SMALL_2D_MAX],
            keys: Vec::new(),
        }
    }
}

/// The key of a point in the order within its front in the general path:
/// crowding descending (the complemented order-preserving key), then point
/// ascending. Only needed where a distance may be NaN (a range that
/// overflowed to infinity): the key places it as the general path does.
#[inline]
fn order_key(crowding: f64, point: usize) -> u128 {
    (u128::from(!key(crowding)) << 64) | point as u128
}

impl SmallOrder {
    /// Starts a new order of at most [`SMALL_2D_MAX`] points (allocating the
    /// buffers on first use).
    pub(crate) fn start(&mut self) {
        self.buffers.get_or_insert_with(Box::default).filled = 0;
    }

    fn buffers(&mut self) -> &mut OrderBuffers {
        self.buffers.as_deref_mut().expect("started")
    }

    /// Writes the order put so far into `order` and the 1-based position of
    /// every point into `rank` (one entry per point put).
    pub(crate) fn finish(&mut self, order: &mut Vec<usize>, rank: &mut Vec<usize>) {
        let b = self.buffers();
        let put = &b.order[..b.filled];
        order.clear();
        order.extend(put.iter().map(|&p| usize::from(p)));
        // Every entry is written: no need to clear.
        rank.resize(put.len(), 0);
        for (position, &p) in (1..).zip(put) {
            rank[usize::from(p)] = position;
        }
    }

    /// Orders one front given point by point (`(point, crowding)`): puts its
    /// points (crowding descending, point ascending).
    pub(crate) fn order_front(&mut self, members: impl Iterator<Item = (usize, f64)>) {
        let b = self.buffers();
        for (point, crowding) in members {
            b.push(point, crowding);
        }
        b.emit();
    }

    /// Crowding distances and order of the feasible fronts of the last
    /// small sweep (`sweep`, two objectives): with `CROWDING`, writes
    /// `crowding[p]` for every ranked point (without, `crowding` is not
    /// touched); puts the fronts' points in order (front ascending,
    /// crowding descending, point ascending).
    ///
    /// Without `CROWDING`, the fronts that end before position `exact_from`
    /// of the order are put in the sweep's order (ascending first
    /// objective) instead of their crowding order: a caller that reads the
    /// order from `exact_from` on only.
    pub(crate) fn order_feasible<const CROWDING: bool>(
        &mut self,
        sweep: &Buffers,
        crowding: &mut [f64],
        exact_from: usize,
    ) {
        let b = self.buffers();
        let sorted = sweep.sorted();
        let at = |position: u8| &sorted[usize::from(position) & MASK];
        for k in 0..sweep.fronts {
            let k = k & MASK;
            let positions = sweep.front(k);
            if !CROWDING && b.filled + positions.len() <= exact_from {
                for &position in positions {
                    b.put(at(position).index);
                }
                continue;
            }
            // (Fronts are never empty.)
            let Some((&head, &tail)) = positions.first().zip(positions.last()) else {
                continue;
            };
            let (first, last) = (at(head), at(tail));
            // The first and last points are extremes of both objectives
            // (`+inf`, in point order); the only ones of a front of one or two.
            if CROWDING {
                crowding[first.index] = f64::INFINITY;
                crowding[last.index] = f64::INFINITY;
            }
            let (low, high) = if first.index < last.index {
                (first.index, last.index)
            } else {
                (last.index, first.index)
            };
            let l = positions.len();
            if l == 1 {
                b.put(low);
                continue;
            }
            let range1 = last.f1 - first.f1;
            let range2 = first.f2 - last.f2;
            let distinct = sweep.duplicate_fronts & (1 << k) == 0;
            if !(l == 2 || (distinct && range1.is_finite() && range2.is_finite())) {
                b.general_front::<CROWDING>(sweep, k, crowding);
                continue;
            }
            b.put(low);
            b.put(high);
            // The interior of a front of distinct points with finite ranges:
            // each interior point's neighbours in the second objective's
            // order are its neighbours in the first's, swapped, and its
            // distance is finite, in `[0, 2]`.
            let interior = l - 2;
            let (mut lowest, mut highest) = (f64::INFINITY, f64::NEG_INFINITY);
            // Each interior point's neighbours in the front's (first
            // objective's) order, carried from one point to the next.
            let (mut before, mut p) = (first, at(positions[1]));
            for (slot, &following) in b.finite[..interior].iter_mut().zip(&positions[2..]) {
                let q = at(following);
                let mut d = 0.0;
                if range1 > 0.0 {
                    d += (q.f1 - before.f1) / range1;
                }
                if range2 > 0.0 {
                    d += (before.f2 - q.f2) / range2;
                }
                if CROWDING {
                    crowding[p.index] = d;
                }
                *slot = Crowded {
                    crowding: d,
                    index: p.index,
                };
                lowest = if -d < lowest { -d } else { lowest };
                highest = if -d > highest { -d } else { highest };
                (before, p) = (p, q);
            }
            b.sort_finite(interior, (lowest, highest));
        }
    }
}

impl OrderBuffers {
    /// Puts `point` next in the order.
    #[inline]
    fn put(&mut self, point: usize) {
        self.order[self.filled & MASK] = point as u8;
        self.filled += 1;
    }

    /// Adds a point of the front being ordered.
    #[inline]
    fn push(&mut self, point: usize, crowding: f64) {
        if crowding == f64::INFINITY {
            self.infinite[self.infinite_len & MASK] = point;
            self.infinite_len += 1;
        } else {
            self.finite[self.finite_len & MASK] = Crowded {
                crowding,
                index: point,
            };
            self.finite_len += 1;
        }
    }

    /// Puts the points of the front being ordered (crowding descending,
    /// point ascending) and empties the front.
    fn emit(&mut self) {
        let (infinite_len, finite_len) = (self.infinite_len, self.finite_len);
        self.infinite_len = 0;
        self.finite_len = 0;
        let finite = &self.finite[..finite_len];
        if finite.iter().any(|c| c.crowding.is_nan()) {
            let mut keys = std::mem::take(&mut self.keys);
            keys.clear();
            keys.extend(
                self.infinite[..infinite_len]
                    .iter()
                    .map(|&i| order_key(f64::INFINITY, i)),
            );
            keys.extend(finite.iter().map(|c| order_key(c.crowding, c.index)));
            keys.sort_unstable();
            keys.iter().for_each(|&k| self.put(k as u64 as usize));
            self.keys = keys;
            return;
        }
        // `+inf` first (the largest distance), by point; then the finite
        // distances.
        let range = range_of(finite.iter().map(|c| -c.crowding));
        self.infinite[..infinite_len].sort_unstable();
        for j in 0..infinite_len {
            self.put(self.infinite[j & MASK]);
        }
        self.sort_finite(finite_len, range);
    }

    /// Sorts the first `len` entries of `finite` (no NaN; `range`: of their
    /// negated distances) and puts their points.
    #[inline(always)]
    fn sort_finite(&mut self, len: usize, range: (f64, f64)) {
        // Most fronts of a population are small: no loop for up to two.
        if len <= 2 {
            if len == 0 {
                return;
            }
            let (a, c) = (self.finite[0], self.finite[1]);
            if len == 1 {
                self.put(a.index);
            } else if c.after(&a) {
                self.put(a.index);
                self.put(c.index);
            } else {
                self.put(c.index);
                self.put(a.index);
            }
            return;
        }
        if len <= INSERTION_MAX {
            let finite = &mut self.finite;
            for i in 1..len {
                let item = finite[i & MASK];
                let mut j = i;
                while j > 0 && finite[(j - 1) & MASK].after(&item) {
                    finite[j & MASK] = finite[(j - 1) & MASK];
                    j -= 1;
                }
                finite[j & MASK] = item;
            }
            for j in 0..len {
                self.put(self.finite[j & MASK].index);
            }
            return;
        }
        let in_scratch = sort_small(
            &mut self.finite,
            &mut self.finite_scratch,
            &mut self.buckets,
            len,
            range,
            |c| -c.crowding,
            Crowded::after,
        );
        for j in 0..len {
            let c = if in_scratch {
                self.finite_scratch[j & MASK]
            } else {
                self.finite[j & MASK]
            };
            self.put(c.index);
        }
    }

    /// Crowding distances and order of front `k` of `sweep`, of at least
    /// two points, some of them identical or with an infinite range (its
    /// distances may be NaN): the general accumulation over the first
    /// objective's order (the sweep's) and the second's (groups of
    /// duplicates reversed, each ascending by point).
    fn general_front<const CROWDING: bool>(
        &mut self,
        sweep: &Buffers,
        k: usize,
        crowding: &mut [f64],
    ) {
        let sorted = sweep.sorted();
        let front = sweep.front(k);
        let l = front.len();
        self.positions[..l].copy_from_slice(front);
        let positions = &self.positions;
        let s = |j: usize| &sorted[usize::from(positions[j & MASK]) & MASK];
        let acc = &mut self.acc[..l];
        acc.fill(0.0);
        // Objective 1: the sweep's order.
        acc[0] = f64::INFINITY;
        acc[l - 1] = f64::INFINITY;
        // A range that overflows is taken in halves, as by the general
        // crowding (`CrowdingWorkspace`), with the same operations.
        let range1 = s(l - 1).f1 - s(0).f1;
        if range1.is_finite() {
            if range1 > 0.0 {
                for (j, a) in acc.iter_mut().enumerate().take(l - 1).skip(1) {
                    *a += (s(j + 1).f1 - s(j - 1).f1) / range1;
                }
            }
        } else {
            let range1 = s(l - 1).f1 * 0.5 - s(0).f1 * 0.5;
            for (j, a) in acc.iter_mut().enumerate().take(l - 1).skip(1) {
                *a += (s(j + 1).f1 * 0.5 - s(j - 1).f1 * 0.5) / range1;
            }
        }
        // Objective 2: groups of duplicates reversed, each ascending.
        let second = &mut self.second_order[..l];
        let mut filled = 0;
        let mut group_end = l;
        while group_end > 0 {
            let mut group_begin = group_end - 1;
            while group_begin > 0 && s(group_begin - 1).same_objectives(s(group_end - 1)) {
                group_begin -= 1;
            }
            for j in group_begin..group_end {
                second[filled] = j as u8;
                filled += 1;
            }
            group_end = group_begin;
        }
        let by_second = |j: usize| usize::from(second[j]) & MASK;
        acc[by_second(0)] = f64::INFINITY;
        acc[by_second(l - 1)] = f64::INFINITY;
        let range2 = s(by_second(l - 1)).f2 - s(by_second(0)).f2;
        if range2.is_finite() {
            if range2 > 0.0 {
                for j in 1..l - 1 {
                    acc[by_second(j)] += (s(by_second(j + 1)).f2 - s(by_second(j - 1)).f2) / range2;
                }
            }
        } else {
            let range2 = s(by_second(l - 1)).f2 * 0.5 - s(by_second(0)).f2 * 0.5;
            for j in 1..l - 1 {
                acc[by_second(j)] +=
                    (s(by_second(j + 1)).f2 * 0.5 - s(by_second(j - 1)).f2 * 0.5) / range2;
            }
        }
        for j in 0..l {
            let point = sorted[usize::from(self.positions[j & MASK]) & MASK].index;
            let d = self.acc[j & MASK];
            if CROWDING {
                crowding[point] = d;
            }
            self.push(point, d);
        }
        self.emit();
    }
}
