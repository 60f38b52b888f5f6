//! Non-dominated sorting: one entry point, several algorithms, one answer.

pub(crate) mod bucket;
pub(crate) mod deb;
pub(crate) mod ens;
pub(crate) mod ndt;
pub(crate) mod small2d;
pub(crate) mod sweep2d;
pub(crate) mod sweep3d;

use crate::error::ParetoError;
use crate::fronts::Fronts;
use crate::matrix::ObjectiveMatrix;
use crate::sorter::ParetoSorter;

/// From this many points [`SortAlgorithm::Auto`] uses ENS-NDT instead of
/// ENS-BS for four or more objectives: below it building the trees costs
/// more than they save (measured crossover 200–500 points, M = 4..6).
const ENS_NDT_FROM: usize = 400;

/// Which non-dominated sorting algorithm to run. All give the same [`Fronts`]
/// (the property tests check every one against [`SortAlgorithm::DebFast`]).
///
/// The fast algorithms (but [`SmallSweep2d`](Self::SmallSweep2d), which
/// sorts the `f64` values themselves) share one preparation: the objective values become
/// order-preserving integer keys (`-0.0 == 0.0`), the points are sorted
/// lexicographically (radix sort on the first objective above 512 points), and
/// exact duplicates are merged (they share a front, as in Deb's sort, where
/// identical vectors do not dominate each other). Processing the distinct
/// points in that order, no point can be dominated by a later one.
///
/// | variant | objectives | time |
/// |---|---|---|
/// | [`Auto`](Self::Auto) | any | picks one of the below |
/// | [`DebFast`](Self::DebFast) | any | O(M N²), O(N²) memory |
/// | [`Sweep2d`](Self::Sweep2d) | 1, 2 | O(N log N) |
/// | [`SmallSweep2d`](Self::SmallSweep2d) | 1, 2 | O(N²) worst case, fastest up to ~64 points |
/// | [`Sweep3d`](Self::Sweep3d) | 1, 2, 3 | O(N log F log S) queries + staircase updates |
/// | [`EnsBs`](Self::EnsBs) | any | O(M N²) worst case, far less on typical inputs |
/// | [`EnsNdt`](Self::EnsNdt) | any | O(M N²) worst case, typically far below ENS-BS for large N |
///
/// Requesting an algorithm for more objectives than it handles is a
/// [`ParetoError::UnsupportedObjectives`] from every fallible entry point
/// ([`try_non_dominated_sort`], [`constrained_non_dominated_sort`],
/// [`ParetoSorter`]); only the infallible [`non_dominated_sort`] falls back to
/// [`Auto`](Self::Auto) (documented there). [`SortAlgorithm::supports`] tells in advance.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum SortAlgorithm {
    /// Choose by the number of objectives `M` and of points `N` (the default):
    /// `M <= 2` → [`SmallSweep2d`](Self::SmallSweep2d) up to 64 points,
    /// [`Sweep2d`](Self::Sweep2d) above; `M = 3` → [`Sweep3d`](Self::Sweep3d);
    /// `M >= 4` → [`EnsBs`](Self::EnsBs) below 400 points, [`EnsNdt`](Self::EnsNdt)
    /// from 400 (for constrained sorting, `N` is the number of feasible
    /// points). The rule and the figures behind it are in
    /// `docs/performance.md` (loft-pareto).
    #[default]
    Auto,
    /// Deb's fast non-dominated sort (Deb et al. 2002, spec §5.2), O(M N²)
    /// time and O(N²) memory: the reference oracle of the property tests. It
    /// works on the `f64` values directly, independently of the key
    /// preparation of the fast algorithms.
    DebFast,
    /// The exact two-objective sweep (spec §6.1; Jensen 2003, 2-D case),
    /// O(N log N): each front keeps its smallest `f2`, and a binary search over
    /// the fronts places each point. One objective is handled as two with a
    /// constant second one.
    Sweep2d,
    /// The two-objective sweep of [`Sweep2d`](Self::Sweep2d) for small
    /// inputs (an optimizer's population, up to 64 points): the `f64`
    /// points are sorted by a bucket pass on the first objective and
    /// insertion sort instead of the general key sort, and ranked into
    /// fixed-size buffers by branch-free passes, one per front;
    /// [`ParetoSorter::order_into`] and [`ParetoSorter::ranking_into`]
    /// compute the crowding distances and the order straight from them.
    /// O(N²) worst case, the fastest choice up to a few dozen points;
    /// asked for more than 64 points it runs [`Sweep2d`](Self::Sweep2d)'s
    /// path (same fronts). One objective is handled as two with a constant
    /// second one.
    SmallSweep2d,
    /// Three-objective sweep: in `f1` order, each front keeps the 2-D
    /// staircase of its members' `(f2, f3)` (a sorted vector), and a binary
    /// search over the fronts places each point, querying a staircase by
    /// binary search: O(N log F log S) for N points, F fronts and staircases
    /// of at most S entries, plus the staircase updates. Handles fewer
    /// objectives as constant extra ones.
    Sweep3d,
    /// ENS-BS (Zhang, Tian, Cheng, Jin 2015, IEEE TEVC 19(2):201–213):
    /// binary search over the fronts, each front scanned newest member first.
    /// Any number of objectives; worst case O(M N²) (everything in one front).
    EnsBs,
    /// ENS-NDT (Gustavsson & Syberfeldt 2018, Evolutionary Computation
    /// 26(1):89–116): ENS-BS whose domination query per front is a bucket
    /// k-d tree (splits at medians of objectives 2..M, computed once for all
    /// points; buckets of 8). Any number of objectives; worst case O(M N²)
    /// (e.g. points `(x, ..., x, -x)`), typically much faster than ENS-BS on
    /// large fronts.
    EnsNdt,
}

impl SortAlgorithm {
    /// The most objectives the algorithm sorts (`None`: any number).
    ///
    /// ```
    /// use loft_pareto::SortAlgorithm;
    /// assert_eq!(SortAlgorithm::Sweep2d.max_objectives(), Some(2));
    /// assert_eq!(SortAlgorithm::EnsBs.max_objectives(), None);
    /// ```
    pub fn max_objectives(self) -> Option<usize> {
        match self {
            Self::Sweep2d | Self::SmallSweep2d => Some(2),
            Self::Sweep3d => Some(3),
            Self::Auto | Self::DebFast | Self::EnsBs | Self::EnsNdt => None,
        }
    }

    /// Whether the algorithm sorts points of `objectives` objectives (`>= 1`).
    ///
    /// ```
    /// use loft_pareto::SortAlgorithm;
    /// assert!(SortAlgorithm::Sweep2d.supports(1));
    /// assert!(!SortAlgorithm::Sweep2d.supports(3));
    /// ```
    pub fn supports(self, objectives: usize) -> bool {
        self.max_objectives().is_none_or(|max| objectives <= max)
    }

    /// Every concrete algorithm (not [`Auto`](Self::Auto)), for tests and benches.
    pub const CONCRETE: [SortAlgorithm; 6] = [
        SortAlgorithm::DebFast,
        SortAlgorithm::Sweep2d,
        SortAlgorithm::SmallSweep2d,
        SortAlgorithm::Sweep3d,
        SortAlgorithm::EnsBs,
        SortAlgorithm::EnsNdt,
    ];

    /// The algorithm [`Auto`](Self::Auto) runs for `points` points of
    /// `objectives` objectives (the concrete algorithm itself otherwise).
    ///
    /// ```
    /// use loft_pareto::SortAlgorithm;
    /// assert_eq!(SortAlgorithm::Auto.resolve(2, 100_000), SortAlgorithm::Sweep2d);
    /// assert_eq!(SortAlgorithm::Auto.resolve(2, 40), SortAlgorithm::SmallSweep2d);
    /// assert_eq!(SortAlgorithm::Auto.resolve(5, 100), SortAlgorithm::EnsBs);
    /// assert_eq!(SortAlgorithm::Auto.resolve(5, 10_000), SortAlgorithm::EnsNdt);
    /// assert_eq!(SortAlgorithm::DebFast.resolve(2, 10), SortAlgorithm::DebFast);
    /// ```
    pub fn resolve(self, objectives: usize, points: usize) -> SortAlgorithm {
        match self {
            Self::Auto => match objectives {
                0..=2 if points <= small2d::SMALL_2D_MAX => Self::SmallSweep2d,
                0..=2 => Self::Sweep2d,
                3 => Self::Sweep3d,
                _ if points < ENS_NDT_FROM => Self::EnsBs,
                _ => Self::EnsNdt,
            },
            concrete => concrete,
        }
    }

    /// `Ok(())` if the algorithm sorts `objectives` objectives, else the typed error.
    pub(crate) fn check(self, objectives: usize) -> Result<(), ParetoError> {
        match self.max_objectives() {
            Some(max) if objectives > max => Err(ParetoError::UnsupportedObjectives {
                algorithm: self,
                objectives,
                max,
            }),
            _ => Ok(()),
        }
    }
}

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

/// Sorts the points of `objectives` into non-dominated fronts.
///
/// Infallible: if `algorithm` does not support the number of objectives
/// (e.g. [`SortAlgorithm::Sweep2d`] for 3), [`SortAlgorithm::Auto`] is used
/// instead; the answer is the same, only the speed differs. Use
/// [`try_non_dominated_sort`] to get an error instead, and a
/// [`ParetoSorter`] to reuse buffers across calls.
///
/// ```
/// use loft_pareto::{non_dominated_sort, ObjectiveMatrix, SortAlgorithm};
/// let data = [1.0, 1.0,  1.0, 1.0,  0.0, 2.0,  2.0, 2.0];
/// let view = ObjectiveMatrix::new(&data, 2)?;
/// let f = non_dominated_sort(view, SortAlgorithm::DebFast);
/// // Exact duplicates share a front; (2, 2) is dominated by (1, 1).
/// assert_eq!(f.rank(), &[0, 0, 0, 1]);
/// assert_eq!(non_dominated_sort(view, SortAlgorithm::Sweep2d), f);
/// # Ok::<(), loft_pareto::ParetoError>(())
/// ```
pub fn non_dominated_sort(objectives: ObjectiveMatrix<'_>, algorithm: SortAlgorithm) -> Fronts {
    let algorithm = if algorithm.supports(objectives.objectives()) {
        algorithm
    } else {
        SortAlgorithm::Auto
    };
    let mut fronts = Fronts::default();
    ParetoSorter::with_algorithm(algorithm)
        .sort_into(objectives, None, &mut fronts)
        .expect("supported algorithm, no violations: sorting cannot fail");
    fronts
}

/// [`non_dominated_sort`] that reports an unsupported algorithm instead of
/// falling back.
///
/// # Errors
/// [`ParetoError::UnsupportedObjectives`].
///
/// ```
/// use loft_pareto::{try_non_dominated_sort, ObjectiveMatrix, ParetoError, SortAlgorithm};
/// let data = [1.0, 2.0, 3.0];
/// let view = ObjectiveMatrix::new(&data, 3)?;
/// assert!(matches!(
///     try_non_dominated_sort(view, SortAlgorithm::Sweep2d),
///     Err(ParetoError::UnsupportedObjectives { objectives: 3, max: 2, .. })
/// ));
/// assert_eq!(try_non_dominated_sort(view, SortAlgorithm::Sweep3d)?.rank(), &[0]);
/// # Ok::<(), loft_pareto::ParetoError>(())
/// ```
pub fn try_non_dominated_sort(
    objectives: ObjectiveMatrix<'_>,
    algorithm: SortAlgorithm,
) -> Result<Fronts, ParetoError> {
    let mut fronts = Fronts::default();
    ParetoSorter::with_algorithm(algorithm).sort_into(objectives, None, &mut fronts)?;
    Ok(fronts)
}

/// Sorts under Deb's constrained domination (spec §5.6): feasible points
/// (violation 0) first, by Pareto dominance with `algorithm`; infeasible
/// points after them, one front per distinct violation value in increasing
/// order (two infeasible points with the same violation do not dominate each
/// other). These are exactly the fronts of Deb's sort under `≺_c`.
///
/// # Errors
/// [`ParetoError::ViolationCount`], [`ParetoError::BadViolation`] or
/// [`ParetoError::UnsupportedObjectives`].
///
/// ```
/// use loft_pareto::{constrained_non_dominated_sort, ObjectiveMatrix, SortAlgorithm};
/// let data = [0.0, 0.0,  1.0, 1.0,  5.0, 5.0,  0.5, 0.5];
/// let cv = [0.3, 0.0, 0.0, 0.1];
/// let f = constrained_non_dominated_sort(ObjectiveMatrix::new(&data, 2)?, &cv, SortAlgorithm::Auto)?;
/// assert_eq!(f.rank(), &[3, 0, 1, 2]);
/// # Ok::<(), loft_pareto::ParetoError>(())
/// ```
pub fn constrained_non_dominated_sort(
    objectives: ObjectiveMatrix<'_>,
    violations: &[f64],
    algorithm: SortAlgorithm,
) -> Result<Fronts, ParetoError> {
    let mut fronts = Fronts::default();
    ParetoSorter::with_algorithm(algorithm).sort_into(objectives, Some(violations), &mut fronts)?;
    Ok(fronts)
}
