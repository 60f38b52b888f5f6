//! The choice of non-dominated sorting algorithm.

/// From this many points [`SortAlgorithm::Auto`] uses ENS-NDT instead of
/// ENS-BS for four or more objectives: below it building the trees costs
/// more than they save (measured crossover 200–500 points, M = 4..6).
const ENS_NDT_FROM: usize = 400;

/// Which non-dominated sorting algorithm to run. All give the same
/// [`Fronts`](crate::Fronts) (the property tests check every one against
/// [`SortAlgorithm::DebFast`]).
///
/// The fast algorithms share one preparation: the objective values become
/// order-preserving integer keys (`-0.0 == 0.0`), the points are sorted
/// lexicographically (radix sort on the first objective above 512 points),
/// and exact duplicates share a front (as in Deb's sort, where identical
/// vectors do not dominate each other). Processing the points in that
/// order, no point can be dominated by a later one.
///
/// | variant | objectives | time |
/// |---|---|---|
/// | [`Auto`](Self::Auto) | any | picks one of the below |
/// | [`DebFast`](Self::DebFast) | any | O(M N²), O(N²) memory |
/// | [`Sweep2d`](Self::Sweep2d) | 1, 2 | O(N log N) |
/// | [`Sweep3d`](Self::Sweep3d) | 1, 2, 3 | O(N log F log S) queries + staircase updates |
/// | [`EnsBs`](Self::EnsBs) | any | O(M N²) worst case, far less on typical inputs |
/// | [`EnsNdt`](Self::EnsNdt) | any | O(M N²) worst case, typically far below ENS-BS for large N |
///
/// Requesting an algorithm for more objectives than it handles is a
/// [`ParetoError::UnsupportedObjectives`](crate::ParetoError::UnsupportedObjectives)
/// from every fallible entry point
/// ([`try_non_dominated_sort`](crate::try_non_dominated_sort),
/// [`constrained_non_dominated_sort`](crate::constrained_non_dominated_sort),
/// [`ParetoSorter`](crate::ParetoSorter)); only the infallible
/// [`non_dominated_sort`](crate::non_dominated_sort) falls back to
/// [`Auto`](Self::Auto) (documented there). [`SortAlgorithm::supports`]
/// tells in advance.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum SortAlgorithm {
    /// Choose by the number of objectives `M` and of points `N` (the default):
    /// `M <= 2` → [`Sweep2d`](Self::Sweep2d); `M = 3` → [`Sweep3d`](Self::Sweep3d);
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
            Self::Sweep2d => Some(2),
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
    pub const CONCRETE: [SortAlgorithm; 5] = [
        SortAlgorithm::DebFast,
        SortAlgorithm::Sweep2d,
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
    /// assert_eq!(SortAlgorithm::Auto.resolve(2, 40), SortAlgorithm::Sweep2d);
    /// assert_eq!(SortAlgorithm::Auto.resolve(3, 40), SortAlgorithm::Sweep3d);
    /// assert_eq!(SortAlgorithm::Auto.resolve(5, 100), SortAlgorithm::EnsBs);
    /// assert_eq!(SortAlgorithm::Auto.resolve(5, 10_000), SortAlgorithm::EnsNdt);
    /// assert_eq!(SortAlgorithm::DebFast.resolve(2, 10), SortAlgorithm::DebFast);
    /// ```
    pub fn resolve(self, objectives: usize, points: usize) -> SortAlgorithm {
        match self {
            Self::Auto => match objectives {
                0..=2 => Self::Sweep2d,
                3 => Self::Sweep3d,
                _ if points < ENS_NDT_FROM => Self::EnsBs,
                _ => Self::EnsNdt,
            },
            concrete => concrete,
        }
    }
}
