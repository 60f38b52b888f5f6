//! Crowding distance (Deb et al. 2002, §III-B; spec §5.3, \[A11\]).

use crate::error::ParetoError;
use crate::fronts::Fronts;
use crate::keys::{insertion_sort, key, sort_pairs, value, SortBuffers};
use crate::matrix::ObjectiveMatrix;

/// Up to this many points a front's objectives are sorted by insertion sort
/// (each objective after the first starting from the previous one's order,
/// reversed), above by [`sort_pairs`].
const SMALL_FRONT: usize = 64;

/// Which crowding-distance definition to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum CrowdingVariant {
    /// The paper's version (default): per objective, both extremes of the
    /// front get `+∞`; interior points add the gap between their neighbours
    /// divided by the front's range; an objective of zero range contributes 0;
    /// fronts of one or two points are all `+∞`.
    #[default]
    Paper,
    /// Deb's C code v1.1.6 (`crowddist.c`): only the minimum of each objective
    /// gets `+∞`, points already at `+∞` are skipped, zero range adds 0, and
    /// the finite distances are divided by the number of objectives.
    DebC,
}

/// Checks that every index of `points` is below `len`.
///
/// # Errors
/// [`ParetoError::IndexOutOfRange`] naming the largest index.
#[inline]
pub(crate) fn check_points(points: &[usize], len: usize) -> Result<(), ParetoError> {
    // The largest index is the one to report, if any is out of range.
    match points.iter().copied().max() {
        Some(index) if index >= len => Err(ParetoError::IndexOutOfRange {
            what: "point",
            index,
            len,
        }),
        _ => Ok(()),
    }
}

/// Checks that `fronts` partitions `0..points` (its fronts always partition
/// `0..fronts.points()`, so comparing the counts suffices).
///
/// # Errors
/// [`ParetoError::LengthMismatch`] (`"fronts (points)"`).
#[inline]
pub(crate) fn check_fronts(fronts: &Fronts, points: usize) -> Result<(), ParetoError> {
    if fronts.points() == points {
        Ok(())
    } else {
        Err(ParetoError::LengthMismatch {
            what: "fronts (points)",
            got: fronts.points(),
            expected: points,
        })
    }
}

/// Reusable buffers for crowding distances.
#[derive(Debug, Default, Clone)]
pub(crate) struct CrowdingWorkspace {
    /// Front positions ordered by point index (the tie-break order).
    by_index: Vec<usize>,
    /// Distances in `by_index` order.
    accumulated: Vec<f64>,
    /// Scratch for one front's distances (used by `all_into`).
    front_distance: Vec<f64>,
    buffers: SortBuffers,
}

impl CrowdingWorkspace {
    /// Crowding distances of `front`, written into `out` (length `front.len()`) in front order.
    pub(crate) fn front_into(
        &mut self,
        objectives: ObjectiveMatrix<'_>,
        front: &[usize],
        variant: CrowdingVariant,
        out: &mut [f64],
    ) {
        let l = front.len();
        debug_assert_eq!(out.len(), l);
        if l == 0 {
            return;
        }
        if l <= 2 {
            out.fill(f64::INFINITY);
            return;
        }
        let m = objectives.objectives();
        // Ties go by point index: work in point-index order of the front
        // (the fronts of `Fronts` are ascending already).
        let ascending = front.windows(2).all(|w| w[0] <= w[1]);
        self.by_index.clear();
        if !ascending {
            self.by_index.extend(0..l);
            self.by_index.sort_unstable_by_key(|&pos| (front[pos], pos));
        }
        self.accumulated.clear();
        self.accumulated.resize(l, 0.0);
        let acc = &mut self.accumulated;
        let data = objectives.as_slice();
        let small = l <= SMALL_FRONT;
        for k in 0..m {
            let pairs = &mut self.buffers.pairs;
            if small && k > 0 {
                // Start from the previous objective's order reversed: on a
                // front of two objectives that is the next objective's order
                // up to ties, so the insertion sort has next to nothing to
                // do. The sorted result is the same from any start (tags are
                // distinct), so the distances are those of the reference.
                pairs.reverse();
                for pair in pairs.iter_mut() {
                    let i = if ascending {
                        front[pair.1]
                    } else {
                        front[self.by_index[pair.1]]
                    };
                    pair.0 = key(data[i * m + k]);
                }
            } else {
                pairs.clear();
                if ascending {
                    pairs.extend(
                        front
                            .iter()
                            .enumerate()
                            .map(|(r, &i)| (key(data[i * m + k]), r)),
                    );
                } else {
                    pairs.extend(
                        self.by_index
                            .iter()
                            .enumerate()
                            .map(|(r, &pos)| (key(data[front[pos] * m + k]), r)),
                    );
                }
            }
            if small {
                insertion_sort(pairs);
            } else {
                sort_pairs(pairs, &mut self.buffers.radix);
            }
            let pairs = &self.buffers.pairs;
            let (min, max) = (value(pairs[0].0), value(pairs[l - 1].0));
            let range = max - min;
            acc[pairs[0].1] = f64::INFINITY;
            if variant == CrowdingVariant::Paper {
                acc[pairs[l - 1].1] = f64::INFINITY;
            }
            // Paper: every interior point adds its gap; DebC: those not at
            // +inf. Values of opposite signs near ±MAX overflow the range
            // (and gaps): then both are taken in halves, which is exact but
            // for subnormal values (whose gaps over such a range are 0
            // anyway), with the same quotients.
            let halves = max * 0.5 - min * 0.5;
            match (variant, range.is_finite()) {
                (CrowdingVariant::Paper, true) if range > 0.0 => {
                    add_gaps::<false, false>(pairs, acc, range);
                }
                (CrowdingVariant::DebC, true) if range > 0.0 => {
                    add_gaps::<true, false>(pairs, acc, range);
                }
                (CrowdingVariant::Paper, false) => add_gaps::<false, true>(pairs, acc, halves),
                (CrowdingVariant::DebC, false) => add_gaps::<true, true>(pairs, acc, halves),
                _ => {}
            }
        }
        if variant == CrowdingVariant::DebC {
            for d in acc.iter_mut().filter(|d| d.is_finite()) {
                *d /= m as f64;
            }
        }
        if ascending {
            out.copy_from_slice(acc);
        } else {
            for (r, &pos) in self.by_index.iter().enumerate() {
                out[pos] = acc[r];
            }
        }
    }

    /// Crowding distance of every point (front by front) into `out` (resized to the points).
    pub(crate) fn all_into(
        &mut self,
        objectives: ObjectiveMatrix<'_>,
        fronts: &Fronts,
        variant: CrowdingVariant,
        out: &mut Vec<f64>,
    ) {
        out.clear();
        out.resize(objectives.len(), 0.0);
        let mut front_distance = std::mem::take(&mut self.front_distance);
        for front in fronts.fronts() {
            front_distance.clear();
            front_distance.resize(front.len(), 0.0);
            self.front_into(objectives, front, variant, &mut front_distance);
            for (&i, &d) in front.iter().zip(&front_distance) {
                out[i] = d;
            }
        }
        self.front_distance = front_distance;
    }
}

/// Adds `(next - previous) / range` to the distance of every interior point
/// of `pairs` (sorted `(key, position)` pairs), skipping distances at `+inf`
/// if `SKIP_INFINITE` (Deb's C code), with the values halved if `HALVES`.
#[inline(always)]
fn add_gaps<const SKIP_INFINITE: bool, const HALVES: bool>(
    pairs: &[(u64, usize)],
    acc: &mut [f64],
    range: f64,
) {
    let f = |v: f64| if HALVES { v * 0.5 } else { v };
    for w in pairs.windows(3) {
        let d = &mut acc[w[1].1];
        if !SKIP_INFINITE || *d != f64::INFINITY {
            *d += (f(value(w[2].0)) - f(value(w[0].0))) / range;
        }
    }
}
