//! A reusable workspace for sorting, crowding and ordering in optimizers' inner loops.

use crate::crowding::{check_fronts, check_points, CrowdingVariant, CrowdingWorkspace};
use crate::error::ParetoError;
use crate::fronts::Fronts;
use crate::keys::{insertion_sort, key, lexicographic_order, sort_pairs, SortBuffers};
use crate::matrix::{check_violations, ObjectiveMatrix};
use crate::order::{ParetoOrder, ParetoRanking};
use crate::small_order::SmallOrder;
use crate::sort::ndt::NdtWorkspace;
use crate::sort::small2d::{Small2d, SMALL_2D_MAX};
use crate::sort::sweep3d::Staircase;
use crate::sort::{deb, ens, ndt, sweep2d, sweep3d, SortAlgorithm};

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
    /// Point index of each row of `keys` (the rows being sorted: all points, or the feasible ones).
    subset: Vec<usize>,
    /// Integer keys of the rows being sorted, row-major.
    keys: Vec<u64>,
    /// Lexicographic order of the rows of `keys`.
    order: Vec<usize>,
    /// The distinct rows of `keys` in lexicographic order.
    distinct_rows: Vec<u64>,
    /// For each row of `keys`, its distinct row.
    distinct_of: Vec<usize>,
    /// Front of each distinct row.
    distinct_rank: Vec<usize>,
    /// Front of each row (when the rows are the feasible subset).
    row_rank: Vec<usize>,
    buffers: SortBuffers,
    sweep2d_last: Vec<u64>,
    /// [`SortAlgorithm::SmallSweep2d`]'s points and results.
    small: Small2d,
    /// The fused ordering of small two-objective inputs.
    small_order: SmallOrder,
    staircases: Vec<Staircase>,
    ens_fronts: Vec<Vec<u64>>,
    ndt: NdtWorkspace,
    /// `(violation key, point)` of the infeasible points.
    infeasible: Vec<(u64, usize)>,
    crowding: CrowdingWorkspace,
    /// `(descending crowding key, point)` pairs of one front, for `order_into`.
    order_pairs: Vec<(u64, usize)>,
    /// One infeasible front's distances, for the fused ordering.
    front_distance: Vec<f64>,
    /// One infeasible front's points, for [`Self::ranking_into`].
    front_points: Vec<usize>,
    /// [`Self::ranking_into`]'s full order, where it has no lean path.
    full_order: ParetoOrder,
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
        let n = objectives.len();
        let m = objectives.objectives();
        self.algorithm.check(m)?;
        if let Some(cv) = violations {
            check_violations(cv, n)?;
        }
        let algorithm = self.algorithm.resolve(m, n);
        if algorithm == SortAlgorithm::DebFast {
            let count = deb::deb_fast_sort(objectives, violations, out.rank_buffer());
            out.rebuild_fronts(count);
            return Ok(());
        }
        // `resolve` over all `n` points: `Auto` picks the small sweep for up
        // to `SMALL_2D_MAX` points of at most two objectives. Asked for more
        // points, the small sweep is the general path's `Sweep2d` (the
        // same fronts, without the small sweep's O(N²) worst case).
        if algorithm == SortAlgorithm::SmallSweep2d && n <= SMALL_2D_MAX {
            self.sort_small_2d(objectives, violations, out);
            return Ok(());
        }
        // The rows to sort by dominance: all points, or the feasible ones.
        self.subset.clear();
        self.infeasible.clear();
        self.keys.clear();
        match violations {
            None => self
                .keys
                .extend(objectives.as_slice().iter().map(|&v| key(v))),
            Some(cv) => {
                for (i, &v) in cv.iter().enumerate() {
                    if v == 0.0 {
                        self.subset.push(i);
                        self.keys.extend(objectives.row(i).iter().map(|&v| key(v)));
                    } else {
                        self.infeasible.push((key(v), i));
                    }
                }
            }
        }
        let rows = self.keys.len() / m;
        let algorithm = self.algorithm.resolve(m, rows);
        let rank = out.rank_buffer();
        let feasible_fronts = if violations.is_none() {
            // Rows are the points: rank them in place.
            self.rank_rows(m, algorithm, rank)
        } else {
            let mut row_rank = std::mem::take(&mut self.row_rank);
            let fronts = self.rank_rows(m, algorithm, &mut row_rank);
            rank.clear();
            rank.resize(n, 0);
            for (&i, &r) in self.subset.iter().zip(&row_rank) {
                rank[i] = r;
            }
            self.row_rank = row_rank;
            fronts
        };
        let count = rank_infeasible(
            &mut self.infeasible,
            &mut self.buffers,
            feasible_fronts,
            |k, i| rank[i] = k,
        );
        out.rebuild_fronts(count);
        debug_assert!(out.fronts().iter().all(|f| !f.is_empty()));
        Ok(())
    }

    /// [`SortAlgorithm::SmallSweep2d`] (`m <= 2`; violations checked by the
    /// caller): the feasible points go straight to the small sweep, which
    /// writes the fronts into `out`. Returns the number of feasible fronts.
    fn sort_small_2d(
        &mut self,
        objectives: ObjectiveMatrix<'_>,
        violations: Option<&[f64]>,
        out: &mut Fronts,
    ) -> usize {
        self.infeasible.clear();
        let feasible_fronts = self
            .small
            .rank::<true>(objectives, violations, &mut self.infeasible);
        let b = self.small.buffers();
        let mut count = feasible_fronts;
        if !self.infeasible.is_empty() {
            // At most one infeasible front per infeasible point.
            let spare = feasible_fronts..feasible_fronts + self.infeasible.len();
            b.members[spare.clone()].fill(0);
            b.sizes[spare].fill(0);
            count = rank_infeasible(
                &mut self.infeasible,
                &mut self.buffers,
                feasible_fronts,
                |k, i| {
                    b.members[k] |= 1 << i;
                    b.sizes[k] += 1;
                },
            );
        }
        out.set_from_members(objectives.len(), &b.members[..count], &b.sizes[..count]);
        debug_assert!(out.fronts().iter().all(|f| !f.is_empty()));
        feasible_fronts
    }

    /// [`Self::sort_into`] returning a new [`Fronts`].
    ///
    /// # Errors
    /// As [`Self::sort_into`].
    pub fn sort(
        &mut self,
        objectives: ObjectiveMatrix<'_>,
        violations: Option<&[f64]>,
    ) -> Result<Fronts, ParetoError> {
        let mut fronts = Fronts::default();
        self.sort_into(objectives, violations, &mut fronts)?;
        Ok(fronts)
    }

    /// Crowding distance of every point of `objectives`, front by front
    /// (`fronts` from sorting the same points), into `out` (resized to the
    /// number of points). As [`try_crowding_distances`](crate::try_crowding_distances).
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

    /// Crowding distance of the points `front` (indices into `objectives`),
    /// in the order of `front`, into `out` (resized to `front.len()`).
    /// As [`crowding_distance`](crate::crowding_distance).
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
    /// As [`pareto_order`](crate::pareto_order). For two objectives and at
    /// most 64 points (the optimizers' populations, with
    /// [`SortAlgorithm::Auto`] or [`SortAlgorithm::SmallSweep2d`]) one fused
    /// pass computes all of it from the small sweep's sorted points, with
    /// the same results bit for bit.
    ///
    /// # Errors
    /// As [`Self::sort_into`].
    pub fn order_into(
        &mut self,
        objectives: ObjectiveMatrix<'_>,
        violations: Option<&[f64]>,
        out: &mut ParetoOrder,
    ) -> Result<(), ParetoError> {
        if self.takes_fused_small_path(objectives, violations)? {
            self.order_small_2d(objectives, violations, out);
            return Ok(());
        }
        self.sort_into(objectives, violations, &mut out.fronts)?;
        self.crowding.all_into(
            objectives,
            &out.fronts,
            CrowdingVariant::Paper,
            &mut out.crowding,
        );
        self.order_fronts(out);
        out.rank.clear();
        out.rank.resize(out.order.len(), 0);
        for (position, &i) in out.order.iter().enumerate() {
            out.rank[i] = position + 1;
        }
        Ok(())
    }

    /// [`Self::order_into`] for two objectives with the small sweep
    /// (violations checked): the fronts of [`Self::sort_small_2d`], then the
    /// crowding and order of the feasible fronts straight from the sweep's
    /// sorted points ([`SmallOrder`]), and of the infeasible fronts through
    /// the general crowding.
    fn order_small_2d(
        &mut self,
        objectives: ObjectiveMatrix<'_>,
        violations: Option<&[f64]>,
        out: &mut ParetoOrder,
    ) {
        let n = objectives.len();
        let feasible_fronts = self.sort_small_2d(objectives, violations, &mut out.fronts);
        // Every entry of `crowding` is written below.
        out.crowding.resize(n, 0.0);
        self.small_order.start();
        self.small_order
            .order_feasible::<true>(self.small.buffers(), &mut out.crowding, 0);
        // Infeasible fronts: the general crowding (their points are not
        // sorted by objectives).
        for front in &out.fronts.fronts()[feasible_fronts..] {
            let distance = &mut self.front_distance;
            distance.clear();
            distance.resize(front.len(), 0.0);
            self.crowding
                .front_into(objectives, front, CrowdingVariant::Paper, distance);
            for (&i, &d) in front.iter().zip(distance.iter()) {
                out.crowding[i] = d;
            }
            self.small_order
                .order_front(front.iter().copied().zip(distance.iter().copied()));
        }
        self.small_order.finish(&mut out.order, &mut out.rank);
        debug_assert_eq!(out.order.len(), n);
    }

    /// The order, ranks and first front of [`Self::order_into`] into `out`
    /// (reusing its vectors), equal to the [`ParetoOrder`] fields of the
    /// same call; what the MPIO variants read of the scheme each round. For
    /// two objectives and at most 64 points (with [`SortAlgorithm::Auto`]
    /// or [`SortAlgorithm::SmallSweep2d`]) the fused pass of `order_into`
    /// without what only a [`ParetoOrder`] holds: no front lists but the
    /// first, no crowding vector. Otherwise `order_into` into the sorter's
    /// own [`ParetoOrder`].
    ///
    /// # Errors
    /// As [`Self::sort_into`].
    pub fn ranking_into(
        &mut self,
        objectives: ObjectiveMatrix<'_>,
        violations: Option<&[f64]>,
        out: &mut ParetoRanking,
    ) -> Result<(), ParetoError> {
        self.ranking_tail_into(objectives, violations, 0, out)
    }

    /// [`Self::ranking_into`] for a caller that reads the order only from
    /// position `from` (0-based) on, as basic MPIO does (its only use of the
    /// order is the `N_d` worst points). Exact: the first front, the fronts
    /// (the points at the positions of each front are those of the front),
    /// and the order and ranks of every point of a front that reaches
    /// position `from` or beyond, so `order[from..]` and the ranks of its
    /// points equal those of [`Self::ranking_into`]. Within a front that
    /// ends before `from` the points may be in another order (on the fused
    /// small path: ascending first objective, without computing crowding
    /// distances); `rank` is the inverse of `order` throughout.
    ///
    /// ```
    /// use loft_pareto::{ObjectiveMatrix, ParetoRanking, ParetoSorter};
    /// // Front 1: (0, 1), (0.5, 0.5), (1, 0); front 2: (1, 1).
    /// let data = [0.0, 1.0,  0.5, 0.5,  1.0, 0.0,  1.0, 1.0];
    /// let mut sorter = ParetoSorter::new();
    /// let (mut tail, mut full) = (ParetoRanking::default(), ParetoRanking::default());
    /// sorter.ranking_tail_into(ObjectiveMatrix::new(&data, 2)?, None, 3, &mut tail)?;
    /// sorter.ranking_into(ObjectiveMatrix::new(&data, 2)?, None, &mut full)?;
    /// assert_eq!(tail.order[3..], full.order[3..]);
    /// assert_eq!(tail.first_front, full.first_front);
    /// // The first front, which ends before position 3, is by first objective.
    /// assert_eq!(tail.order, vec![0, 1, 2, 3]);
    /// assert_eq!(full.order, vec![0, 2, 1, 3]);
    /// # Ok::<(), loft_pareto::ParetoError>(())
    /// ```
    ///
    /// # Errors
    /// As [`Self::sort_into`].
    pub fn ranking_tail_into(
        &mut self,
        objectives: ObjectiveMatrix<'_>,
        violations: Option<&[f64]>,
        from: usize,
        out: &mut ParetoRanking,
    ) -> Result<(), ParetoError> {
        if self.takes_fused_small_path(objectives, violations)? {
            self.ranking_small_2d(objectives, violations, from, out);
            return Ok(());
        }
        // The caller's order and rank vectors go through the full order (no copy).
        let mut full = std::mem::take(&mut self.full_order);
        std::mem::swap(&mut full.order, &mut out.order);
        std::mem::swap(&mut full.rank, &mut out.rank);
        let result = self.order_into(objectives, violations, &mut full);
        std::mem::swap(&mut full.order, &mut out.order);
        std::mem::swap(&mut full.rank, &mut out.rank);
        out.first_front.clear();
        if result.is_ok() {
            out.first_front.extend_from_slice(full.fronts.first());
        }
        self.full_order = full;
        result
    }

    /// Whether `order_into` and `ranking_tail_into` take the fused small
    /// two-objective path ([LP9]): two objectives, at most 64 points and an
    /// algorithm that resolves to the small sweep; the violations are
    /// checked then (the other paths check them themselves).
    ///
    /// # Errors
    /// [`ParetoError::ViolationCount`], [`ParetoError::BadViolation`].
    #[inline]
    fn takes_fused_small_path(
        &self,
        objectives: ObjectiveMatrix<'_>,
        violations: Option<&[f64]>,
    ) -> Result<bool, ParetoError> {
        let (n, m) = (objectives.len(), objectives.objectives());
        if m != 2 || n > SMALL_2D_MAX || self.algorithm.resolve(m, n) != SortAlgorithm::SmallSweep2d
        {
            return Ok(false);
        }
        if let Some(cv) = violations {
            check_violations(cv, n)?;
        }
        Ok(true)
    }

    /// [`Self::ranking_into`] for two objectives with the small sweep
    /// (violations checked): [`Self::order_small_2d`] without the front
    /// lists (the sweep's positions only; the first front gathered from them)
    /// and without writing crowding distances out. The infeasible fronts
    /// are the runs of equal violation of the sorted `(violation, point)`
    /// pairs, each ascending by point as in the front lists.
    fn ranking_small_2d(
        &mut self,
        objectives: ObjectiveMatrix<'_>,
        violations: Option<&[f64]>,
        exact_from: usize,
        out: &mut ParetoRanking,
    ) {
        self.infeasible.clear();
        let feasible_fronts =
            self.small
                .rank::<false>(objectives, violations, &mut self.infeasible);
        let sweep = self.small.buffers();
        self.small_order.start();
        self.small_order
            .order_feasible::<false>(sweep, &mut [], exact_from);
        out.first_front.clear();
        if feasible_fronts > 0 {
            sweep.front_into(0, &mut out.first_front);
        }
        if !self.infeasible.is_empty() {
            sort_pairs(&mut self.infeasible, &mut self.buffers.radix);
            let mut rest = &self.infeasible[..];
            while let Some(&(violation, _)) = rest.first() {
                let end = rest
                    .iter()
                    .position(|&(v, _)| v != violation)
                    .unwrap_or(rest.len());
                let points = &mut self.front_points;
                points.clear();
                points.extend(rest[..end].iter().map(|&(_, i)| i));
                if out.first_front.is_empty() {
                    out.first_front.extend_from_slice(points);
                }
                let distance = &mut self.front_distance;
                distance.clear();
                distance.resize(points.len(), 0.0);
                self.crowding
                    .front_into(objectives, points, CrowdingVariant::Paper, distance);
                self.small_order
                    .order_front(points.iter().copied().zip(distance.iter().copied()));
                rest = &rest[end..];
            }
        }
        self.small_order.finish(&mut out.order, &mut out.rank);
        debug_assert_eq!(out.order.len(), objectives.len());
    }

    /// The order of [`Self::order_into`] from its fronts and crowding.
    fn order_fronts(&mut self, out: &mut ParetoOrder) {
        out.order.clear();
        for front in out.fronts.fronts() {
            // Crowding descending, then index ascending: sort by the
            // complemented key (crowding is >= 0 or +inf, never NaN).
            self.order_pairs.clear();
            self.order_pairs
                .extend(front.iter().map(|&i| (!key(out.crowding[i]), i)));
            if self.order_pairs.len() <= 64 {
                insertion_sort(&mut self.order_pairs);
            } else {
                self.order_pairs.sort_unstable();
            }
            out.order.extend(self.order_pairs.iter().map(|&(_, i)| i));
        }
    }

    /// Ranks the rows of `self.keys` (`m` columns) with a fast algorithm,
    /// writing the front of row `r` into `row_rank[r]` (resized); returns the
    /// number of fronts. The rows are put in lexicographic order; the sweeps
    /// walk that order directly (a duplicate of the previous row takes its
    /// front); ENS-BS and ENS-NDT first copy the distinct rows in that order,
    /// for memory locality in their scans.
    fn rank_rows(
        &mut self,
        m: usize,
        algorithm: SortAlgorithm,
        row_rank: &mut Vec<usize>,
    ) -> usize {
        let rows = self.keys.len() / m;
        row_rank.clear();
        row_rank.resize(rows, 0);
        if rows == 0 {
            return 0;
        }
        lexicographic_order(&self.keys, m, &mut self.order, &mut self.buffers);
        match algorithm {
            // SmallSweep2d only reaches here for more than `SMALL_2D_MAX`
            // points (asked for, or through `Auto` with few feasible ones).
            SortAlgorithm::Sweep2d | SortAlgorithm::SmallSweep2d => {
                return sweep2d::rank_in_order(
                    &self.keys,
                    m,
                    &self.order,
                    &mut self.sweep2d_last,
                    row_rank,
                )
            }
            SortAlgorithm::Sweep3d => {
                return sweep3d::rank_in_order(
                    &self.keys,
                    m,
                    &self.order,
                    &mut self.staircases,
                    row_rank,
                )
            }
            _ => {}
        }
        self.distinct_rows.clear();
        self.distinct_of.clear();
        self.distinct_of.resize(rows, 0);
        let mut distinct = 0;
        let mut previous: &[u64] = &[];
        for &r in &self.order {
            let row = &self.keys[r * m..(r + 1) * m];
            // Identical rows are adjacent in lexicographic order.
            if distinct == 0 || !rows_equal(previous, row) {
                self.distinct_rows.extend_from_slice(row);
                distinct += 1;
            }
            self.distinct_of[r] = distinct - 1;
            previous = row;
        }
        self.distinct_rank.clear();
        self.distinct_rank.resize(distinct, 0);
        let fronts = match algorithm {
            // ENS-NDT indexes points with u32 (beyond that, ENS-BS: same answer).
            SortAlgorithm::EnsNdt if distinct < u32::MAX as usize => ndt::rank_sorted_distinct(
                &self.distinct_rows,
                m,
                &mut self.ndt,
                &mut self.distinct_rank,
            ),
            // EnsBs; Auto and DebFast never reach here (resolved / handled by the caller).
            _ => ens::rank_sorted_distinct(
                &self.distinct_rows,
                m,
                &mut self.ens_fronts,
                &mut self.distinct_rank,
            ),
        };
        for (r, &d) in row_rank.iter_mut().zip(&self.distinct_of) {
            *r = self.distinct_rank[d];
        }
        fronts
    }
}

/// Whether two rows of keys are identical (a plain loop: rows are short, and
/// slice equality would call `memcmp`).
#[inline]
pub(crate) fn rows_equal(a: &[u64], b: &[u64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x == y)
}

/// Gives the infeasible `(violation key, point)` pairs of `infeasible`
/// their fronts after the `feasible_fronts` feasible ones (one front per
/// distinct violation, ascending): sorts them and calls `assign(front,
/// point)` for each. Returns the total number of fronts.
fn rank_infeasible(
    infeasible: &mut Vec<(u64, usize)>,
    buffers: &mut SortBuffers,
    feasible_fronts: usize,
    mut assign: impl FnMut(usize, usize),
) -> usize {
    let mut count = feasible_fronts;
    if !infeasible.is_empty() {
        sort_pairs(infeasible, &mut buffers.radix);
        let mut previous = infeasible[0].0;
        count += 1;
        for &(v, i) in infeasible.iter() {
            if v != previous {
                previous = v;
                count += 1;
            }
            assign(count - 1, i);
        }
    }
    count
}
