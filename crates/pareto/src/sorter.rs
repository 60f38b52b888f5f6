//! A reusable workspace for sorting, crowding and ordering in optimizers' inner loops.

use crate::algorithm::SortAlgorithm;
use crate::crowding::{check_fronts, check_points, CrowdingVariant, CrowdingWorkspace};
use crate::error::ParetoError;
use crate::fronts::Fronts;
use crate::keys::{
    insertion_sort_by, key, lexicographic_order, rows_equal, sort_pairs, SortBuffers,
};
use crate::matrix::{check_violations, ObjectiveMatrix};
use crate::order::ParetoOrder;
use crate::sort::ndt::NdtWorkspace;
use crate::sort::sweep3d::Staircase;
use crate::sort::{deb, ens, ndt, sweep2d, sweep3d};

/// Non-dominated sorting, crowding distance and the Pareto sorting scheme
/// with buffers kept between calls. Buffers only grow, so once they have
/// reached the sizes a population needs (after the first generations of an
/// optimizer), further calls allocate nothing; only a front larger than any
/// before may still grow a buffer, and [`SortAlgorithm::DebFast`] (the
/// O(N²)-memory oracle) always allocates.
///
/// One sorter per thread; it is cheap to create (no allocation until used).
/// Results are identical to the free functions ([`non_dominated_sort`](crate::non_dominated_sort),
/// [`constrained_non_dominated_sort`](crate::constrained_non_dominated_sort),
/// [`crowding_distance`](crate::crowding_distance), [`pareto_order`](crate::pareto_order)),
/// which are thin wrappers around a temporary sorter.
///
/// ```
/// use loft_pareto::{CrowdingVariant, Fronts, ObjectiveMatrix, ParetoOrder, ParetoSorter};
/// let mut sorter = ParetoSorter::new();
/// let mut fronts = Fronts::default();
/// let mut crowding = Vec::new();
/// let mut order = ParetoOrder::default();
/// // An optimizer's loop: the same buffers every generation.
/// for generation in 0..3 {
///     let shift = generation as f64;
///     let objectives = [0.0 + shift, 1.0, 0.5 + shift, 0.5, 1.0 + shift, 0.0, 1.0 + shift, 1.0];
///     let violations = [0.0, 0.0, 0.0, 0.2];
///     let view = ObjectiveMatrix::new(&objectives, 2)?;
///     sorter.sort_into(view, Some(&violations), &mut fronts)?;
///     assert_eq!(fronts.rank(), &[0, 0, 0, 1]);
///     sorter.crowding_into(view, &fronts, CrowdingVariant::Paper, &mut crowding)?;
///     assert_eq!(crowding[1], 2.0);
///     // Fronts, crowding and the total order of the Pareto sorting scheme in one call.
///     sorter.order_into(view, Some(&violations), &mut order)?;
///     assert_eq!(order.order, vec![0, 2, 1, 3]);
///     assert_eq!(order.rank, vec![1, 3, 2, 4]);
/// }
/// # Ok::<(), loft_pareto::ParetoError>(())
/// ```
#[derive(Debug, Clone, Default)]
pub struct ParetoSorter {
    algorithm: SortAlgorithm,
    /// The rows sorted by dominance are all the points or, with violations,
    /// the feasible ones: then `feasible[r]` is the point of row `r`.
    feasible: Vec<usize>,
    /// Whether the rows are the feasible points (`feasible` is in use).
    constrained: bool,
    /// Integer keys of the rows, row-major.
    keys: Vec<u64>,
    /// Lexicographic order of the rows (after a sort by a fast algorithm).
    lexicographic: Vec<usize>,
    /// Front of each row.
    row_front: Vec<usize>,
    /// The distinct rows of `keys` in lexicographic order (for ENS).
    distinct_rows: Vec<u64>,
    /// For each row of `keys`, its distinct row.
    distinct_of: Vec<usize>,
    /// Front of each distinct row.
    distinct_front: Vec<usize>,
    buffers: SortBuffers,
    sweep2d_last: Vec<u64>,
    staircases: Vec<Staircase>,
    ens_fronts: Vec<Vec<u64>>,
    ndt: NdtWorkspace,
    /// `(violation key, point)` of the infeasible points.
    infeasible: Vec<(u64, usize)>,
    crowding: CrowdingWorkspace,
    /// `order_into`: the feasible points grouped by front, each front in
    /// lexicographic order (two objectives).
    by_front: Vec<usize>,
    /// `order_into`: where each front starts in `by_front`, and its end.
    front_starts: Vec<usize>,
    /// `order_into`: one front's distances, in the order of its point list.
    front_distance: Vec<f64>,
}

impl ParetoSorter {
    /// A sorter using [`SortAlgorithm::Auto`].
    pub fn new() -> Self {
        Self::default()
    }

    /// A sorter using `algorithm` (checked against the number of objectives at each call).
    pub fn with_algorithm(algorithm: SortAlgorithm) -> Self {
        Self {
            algorithm,
            ..Self::default()
        }
    }

    /// The algorithm requested.
    pub fn algorithm(&self) -> SortAlgorithm {
        self.algorithm
    }

    /// Sorts `objectives` into non-dominated fronts, written into `out`
    /// (reusing its vectors). With `violations`, under Deb's constrained
    /// domination, as [`constrained_non_dominated_sort`](crate::constrained_non_dominated_sort):
    /// the feasible points are sorted with the sorter's algorithm, the
    /// infeasible ones follow, one front per distinct violation, ascending.
    ///
    /// # Errors
    /// [`ParetoError::ViolationCount`], [`ParetoError::BadViolation`],
    /// [`ParetoError::UnsupportedObjectives`]; `out` is unspecified after an error.
    pub fn sort_into(
        &mut self,
        objectives: ObjectiveMatrix<'_>,
        violations: Option<&[f64]>,
        out: &mut Fronts,
    ) -> Result<(), ParetoError> {
        self.sort_fronts(objectives, violations, out).map(|_| ())
    }

    /// [`Self::sort_into`], returning the number of feasible fronts (all of
    /// them without violations) and whether the rows were ranked in
    /// lexicographic order (`self.lexicographic`, `self.row_front`), which
    /// every algorithm but Deb's does.
    fn sort_fronts(
        &mut self,
        objectives: ObjectiveMatrix<'_>,
        violations: Option<&[f64]>,
        out: &mut Fronts,
    ) -> Result<(usize, bool), ParetoError> {
        let n = objectives.len();
        let m = objectives.objectives();
        if let Some(max) = self.algorithm.max_objectives().filter(|&max| m > max) {
            return Err(ParetoError::UnsupportedObjectives {
                algorithm: self.algorithm,
                objectives: m,
                max,
            });
        }
        if let Some(cv) = violations {
            check_violations(cv, n)?;
        }
        if self.algorithm == SortAlgorithm::DebFast {
            let count = deb::deb_fast_sort(objectives, violations, out.rank_buffer());
            out.rebuild_fronts(count);
            return Ok((count, false));
        }
        // The rows to sort by dominance: all points, or the feasible ones.
        self.constrained = violations.is_some();
        self.feasible.clear();
        self.infeasible.clear();
        if let Some(cv) = violations {
            for (i, &v) in cv.iter().enumerate() {
                if v == 0.0 {
                    self.feasible.push(i);
                } else {
                    self.infeasible.push((key(v), i));
                }
            }
        }
        let rows = if self.constrained {
            self.feasible.len()
        } else {
            n
        };
        // The fronts of the rows, written straight into `out` when the
        // rows are the points.
        let mut row_front = std::mem::take(&mut self.row_front);
        let rank = out.rank_buffer();
        let feasible_fronts = self.rank_rows(
            objectives,
            rows,
            if self.constrained {
                &mut row_front
            } else {
                rank
            },
        );
        if self.constrained {
            rank.clear();
            rank.resize(n, 0);
            for (&i, &front) in self.feasible.iter().zip(&row_front) {
                rank[i] = front;
            }
        }
        self.row_front = row_front;
        // Infeasible points after the feasible fronts: one front per
        // distinct violation, ascending.
        let mut count = feasible_fronts;
        if !self.infeasible.is_empty() {
            sort_pairs(&mut self.infeasible, &mut self.buffers.radix);
            let mut previous = None;
            for &(v, i) in &self.infeasible {
                if previous != Some(v) {
                    previous = Some(v);
                    count += 1;
                }
                rank[i] = count - 1;
            }
        }
        out.rebuild_fronts(count);
        Ok((feasible_fronts, true))
    }

    /// Crowding distance of every point within its front of `fronts`
    /// (which must be the fronts of `objectives`: same number of points),
    /// into `out` (resized to the number of points). As
    /// [`try_crowding_distances`](crate::try_crowding_distances).
    ///
    /// # Errors
    /// [`ParetoError::LengthMismatch`] if `fronts` has another number of
    /// points than `objectives`; `out` is unchanged then.
    pub fn crowding_into(
        &mut self,
        objectives: ObjectiveMatrix<'_>,
        fronts: &Fronts,
        variant: CrowdingVariant,
        out: &mut Vec<f64>,
    ) -> Result<(), ParetoError> {
        check_fronts(fronts, objectives.len())?;
        self.crowding.all_into(objectives, fronts, variant, out);
        Ok(())
    }

    /// Crowding distance of the points `front` into `out` (resized to
    /// `front.len()`), in the order of `front`. As
    /// [`crowding_distance`](crate::crowding_distance).
    ///
    /// # Errors
    /// [`ParetoError::IndexOutOfRange`] if an index of `front` is not below
    /// `objectives.len()`; `out` is unchanged then.
    pub fn front_crowding_into(
        &mut self,
        objectives: ObjectiveMatrix<'_>,
        front: &[usize],
        variant: CrowdingVariant,
        out: &mut Vec<f64>,
    ) -> Result<(), ParetoError> {
        check_points(front, objectives.len())?;
        out.clear();
        out.resize(front.len(), 0.0);
        self.crowding.front_into(objectives, front, variant, out);
        Ok(())
    }

    /// The Pareto sorting scheme (spec §3.2) into `out`, reusing its vectors:
    /// fronts (constrained if `violations` is given), paper crowding distance
    /// within each front, the total order (front ascending, crowding
    /// descending, index ascending) and the 1-based rank of every point.
    /// As [`pareto_order`](crate::pareto_order).
    ///
    /// # Errors
    /// As [`Self::sort_into`].
    pub fn order_into(
        &mut self,
        objectives: ObjectiveMatrix<'_>,
        violations: Option<&[f64]>,
        out: &mut ParetoOrder,
    ) -> Result<(), ParetoError> {
        let (feasible_fronts, in_order) =
            self.sort_fronts(objectives, violations, &mut out.fronts)?;
        let n = objectives.len();
        // Two objectives: the crowding of a feasible front comes from its
        // points in the sort's lexicographic order (see `crowding_2d`).
        let two_objectives = in_order && objectives.objectives() == 2;
        if two_objectives {
            let row_front = std::mem::take(&mut self.row_front);
            let ranks = if self.constrained {
                &row_front[..]
            } else {
                out.fronts.rank()
            };
            self.group_by_front(feasible_fronts, ranks);
            self.row_front = row_front;
        }
        out.crowding.clear();
        out.crowding.resize(n, 0.0);
        out.order.clear();
        for (k, front) in out.fronts.fronts().iter().enumerate() {
            let mut start = out.order.len();
            let sorted = (two_objectives && k < feasible_fronts)
                .then(|| &self.by_front[self.front_starts[k]..self.front_starts[k + 1]])
                .filter(|points| crowding_2d(objectives.as_slice(), points, &mut out.crowding));
            match sorted {
                // The extremes (`+inf`) first, by index, then the interior
                // points (finite distances), sorted below.
                Some(&[first, ref interior @ .., last]) => {
                    out.order.push(first.min(last));
                    out.order.push(first.max(last));
                    start += 2;
                    out.order.extend_from_slice(interior);
                }
                Some(points) => out.order.extend_from_slice(points),
                None => {
                    self.general_crowding(objectives, front, &mut out.crowding);
                    out.order.extend_from_slice(front);
                }
            }
            // Crowding descending, then index ascending (crowding is never
            // NaN, so this is a total order).
            let (segment, crowding) = (&mut out.order[start..], &out.crowding);
            if segment.len() <= 64 {
                insertion_sort_by(segment, |&a, &b| {
                    crowding[a] < crowding[b] || (crowding[a] == crowding[b] && a > b)
                });
            } else {
                segment
                    .sort_unstable_by(|&a, &b| crowding[b].total_cmp(&crowding[a]).then(a.cmp(&b)));
            }
        }
        out.rank.clear();
        out.rank.resize(n, 0);
        for (position, &i) in out.order.iter().enumerate() {
            out.rank[i] = position + 1;
        }
        Ok(())
    }

    /// Paper crowding of the points `front` written into `crowding`.
    fn general_crowding(
        &mut self,
        objectives: ObjectiveMatrix<'_>,
        front: &[usize],
        crowding: &mut [f64],
    ) {
        let distance = &mut self.front_distance;
        distance.clear();
        distance.resize(front.len(), 0.0);
        self.crowding
            .front_into(objectives, front, CrowdingVariant::Paper, distance);
        for (&i, &d) in front.iter().zip(distance.iter()) {
            crowding[i] = d;
        }
    }

    /// Lists the points of the rows of the `fronts` fronts of the last
    /// sort front by front, each front in lexicographic order, into
    /// `by_front` (front `k` at `front_starts[k]..front_starts[k + 1]`): a
    /// counting sort of the lexicographic order by front.
    fn group_by_front(&mut self, fronts: usize, row_front: &[usize]) {
        let starts = &mut self.front_starts;
        starts.clear();
        starts.resize(fronts + 1, 0);
        for &front in row_front {
            starts[front + 1] += 1;
        }
        for k in 0..fronts {
            starts[k + 1] += starts[k];
        }
        // `starts[k + 1]` serves as front `k`'s cursor: it ends at front
        // `k`'s end, which is where front `k + 1` starts.
        starts.rotate_right(1);
        starts[0] = 0;
        self.by_front.clear();
        self.by_front.resize(row_front.len(), 0);
        for &r in &self.lexicographic {
            let cursor = &mut starts[row_front[r] + 1];
            self.by_front[*cursor] = r;
            *cursor += 1;
        }
        if self.constrained {
            for r in &mut self.by_front {
                *r = self.feasible[*r];
            }
        }
    }

    /// Ranks the `rows` rows (all points of `objectives`, or the feasible
    /// ones) with a fast algorithm, writing the front of row `r` into
    /// `row_front[r]` (resized) and the rows in lexicographic order into
    /// `lexicographic`; returns the number of fronts.
    ///
    /// Two objectives and at most [`sweep2d::SMALL`] rows with `Auto` (an
    /// optimizer's population): [`sweep2d::rank_small`] on the values.
    /// Otherwise the rows become integer keys in lexicographic order; the
    /// sweeps walk that order directly (a duplicate of the previous row
    /// takes its front); ENS-BS and ENS-NDT first copy the distinct rows in
    /// that order, for memory locality in their scans.
    fn rank_rows(
        &mut self,
        objectives: ObjectiveMatrix<'_>,
        rows: usize,
        row_front: &mut Vec<usize>,
    ) -> usize {
        let m = objectives.objectives();
        row_front.clear();
        row_front.resize(rows, 0);
        let order = &mut self.lexicographic;
        if self.algorithm == SortAlgorithm::Auto && m == 2 && rows <= sweep2d::SMALL {
            let data = objectives.as_slice();
            return if self.constrained {
                sweep2d::rank_small(data, self.feasible.iter().copied(), order, row_front)
            } else {
                sweep2d::rank_small(data, 0..rows, order, row_front)
            };
        }
        self.keys.clear();
        if self.constrained {
            for &i in &self.feasible {
                self.keys.extend(objectives.row(i).iter().map(|&v| key(v)));
            }
        } else {
            self.keys
                .extend(objectives.as_slice().iter().map(|&v| key(v)));
        }
        lexicographic_order(&self.keys, m, order, &mut self.buffers);
        if rows == 0 {
            return 0;
        }
        let (keys, order) = (&self.keys, &self.lexicographic);
        let algorithm = self.algorithm.resolve(m, rows);
        match algorithm {
            SortAlgorithm::Sweep2d => {
                return sweep2d::rank_in_order(keys, m, order, &mut self.sweep2d_last, row_front)
            }
            SortAlgorithm::Sweep3d => {
                return sweep3d::rank_in_order(keys, m, order, &mut self.staircases, row_front)
            }
            _ => {}
        }
        self.distinct_rows.clear();
        self.distinct_of.clear();
        self.distinct_of.resize(rows, 0);
        let mut distinct = 0;
        let mut previous: &[u64] = &[];
        for &r in order {
            let row = &keys[r * m..(r + 1) * m];
            // Identical rows are adjacent in lexicographic order.
            if distinct == 0 || !rows_equal(previous, row) {
                self.distinct_rows.extend_from_slice(row);
                distinct += 1;
            }
            self.distinct_of[r] = distinct - 1;
            previous = row;
        }
        self.distinct_front.clear();
        self.distinct_front.resize(distinct, 0);
        let fronts = match algorithm {
            // ENS-NDT indexes points with u32 (beyond that, ENS-BS: same answer).
            SortAlgorithm::EnsNdt if distinct < u32::MAX as usize => ndt::rank_sorted_distinct(
                &self.distinct_rows,
                m,
                &mut self.ndt,
                &mut self.distinct_front,
            ),
            // EnsBs; Auto and DebFast never reach here (resolved / handled by the caller).
            _ => ens::rank_sorted_distinct(
                &self.distinct_rows,
                m,
                &mut self.ens_fronts,
                &mut self.distinct_front,
            ),
        };
        for (f, &d) in row_front.iter_mut().zip(&self.distinct_of) {
            *f = self.distinct_front[d];
        }
        fronts
    }
}

/// Paper crowding distances of one front of two objectives (row-major
/// `data`) given as its points in lexicographic order, written into
/// `crowding`; `false` (and `crowding` partly written) if the front holds
/// identical points or a range that overflows, which the general crowding
/// handles.
///
/// In a front, two points with the same `f1` are identical (otherwise one
/// would dominate the other), so a front of distinct points in
/// lexicographic order has `f1` strictly increasing and `f2` strictly
/// decreasing: its `f2` order is the reverse, and each interior point's
/// neighbours in both objectives are its neighbours in this order. That
/// is the order the general crowding sorts each objective into (ties by
/// point never arise), so the distances are the same, bit for bit: the
/// general one adds objective 1's gap, then objective 2's, to `0.0`
/// (`0.0 + g == g` for the gaps, which are `>= +0.0`), with the values
/// `-0.0` and `0.0` merged, which changes no gap between distinct values.
fn crowding_2d(data: &[f64], front: &[usize], crowding: &mut [f64]) -> bool {
    let at = |i: usize| (data[2 * i], data[2 * i + 1]);
    let [first, .., last] = *front else {
        // One point, or none.
        for &i in front {
            crowding[i] = f64::INFINITY;
        }
        return true;
    };
    let ((first1, first2), (last1, last2)) = (at(first), at(last));
    let range1 = last1 - first1;
    let range2 = first2 - last2;
    if !(range1.is_finite() && range2.is_finite()) {
        return false;
    }
    crowding[first] = f64::INFINITY;
    crowding[last] = f64::INFINITY;
    let (mut before, mut current) = (at(first), at(front[1]));
    for (&i, &next) in front[1..].iter().zip(&front[2..]) {
        let after = at(next);
        if current.0 == before.0 {
            return false;
        }
        crowding[i] = (after.0 - before.0) / range1 + (before.1 - after.1) / range2;
        (before, current) = (current, after);
    }
    // The last pair (the loop compared all the others).
    current.0 != before.0
}
