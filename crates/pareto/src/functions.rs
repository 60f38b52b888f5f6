//! The free functions: each runs one call of a temporary [`ParetoSorter`]
//! (or crowding workspace). An optimizer's inner loop should keep a
//! [`ParetoSorter`] instead, which reuses its buffers.

use crate::algorithm::SortAlgorithm;
use crate::crowding::{check_fronts, check_points, CrowdingVariant, CrowdingWorkspace};
use crate::error::ParetoError;
use crate::fronts::Fronts;
use crate::matrix::ObjectiveMatrix;
use crate::order::ParetoOrder;
use crate::sorter::ParetoSorter;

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

/// Ranks every point by the Pareto sorting scheme (spec §3.2, \[A10\]): fronts
/// by [`SortAlgorithm::Auto`](crate::SortAlgorithm::Auto), paper crowding
/// distance within each front. With `violations`, the fronts are those of
/// Deb's constrained domination. Inner loops should reuse a [`ParetoSorter`]
/// ([`ParetoSorter::order_into`]).
///
/// # Errors
/// As [`constrained_non_dominated_sort`](crate::constrained_non_dominated_sort).
///
/// ```
/// use loft_pareto::{pareto_order, ObjectiveMatrix};
/// let data = [0.0, 1.0,  0.5, 0.5,  1.0, 0.0,  1.0, 1.0];
/// let o = pareto_order(ObjectiveMatrix::new(&data, 2)?, None)?;
/// // Extremes (infinite crowding) first by index, then the interior point, then front 2.
/// assert_eq!(o.order, vec![0, 2, 1, 3]);
/// assert_eq!(o.rank, vec![1, 3, 2, 4]);
/// # Ok::<(), loft_pareto::ParetoError>(())
/// ```
pub fn pareto_order(
    objectives: ObjectiveMatrix<'_>,
    violations: Option<&[f64]>,
) -> Result<ParetoOrder, ParetoError> {
    let mut order = ParetoOrder::default();
    ParetoSorter::new().order_into(objectives, violations, &mut order)?;
    Ok(order)
}

/// Crowding distance of the points `front` (indices into `objectives`),
/// returned in the order of `front`.
///
/// Duplicated points: each objective is sorted by value with ties broken by
/// point index, so of several identical points one may be an extreme (`+∞`)
/// while the others get the (possibly zero) gap to their neighbours. The
/// result is deterministic and the same for any order of `front`. `-0.0` and
/// `0.0` are the same value (ties by index, as in dominance). A range wider
/// than `f64::MAX` (values of opposite signs near `±f64::MAX`) is measured in
/// halves, so every distance is `+∞` or a finite number `>= 0`, never NaN.
///
/// Cost: one sort per objective (radix sort on order-preserving integer keys
/// above 512 points), O(M L) otherwise. Inner loops should reuse buffers with
/// [`ParetoSorter::front_crowding_into`](crate::ParetoSorter::front_crowding_into).
///
/// ```
/// use loft_pareto::{crowding_distance, CrowdingVariant, ObjectiveMatrix, ParetoError};
/// let data = [0.0, 1.0,  0.2, 0.7,  0.5, 0.4,  0.6, 0.35,  1.0, 0.0];
/// let m = ObjectiveMatrix::new(&data, 2)?;
/// let d = crowding_distance(m, &[0, 1, 2, 3, 4], CrowdingVariant::Paper)?;
/// assert!(d[0].is_infinite() && d[4].is_infinite());
/// assert!((d[1] - 1.1).abs() < 1e-12 && (d[2] - 0.75).abs() < 1e-12 && (d[3] - 0.9).abs() < 1e-12);
/// // Point 5 does not exist: an error naming the index and the number of points.
/// assert_eq!(
///     crowding_distance(m, &[0, 5], CrowdingVariant::Paper),
///     Err(ParetoError::IndexOutOfRange { what: "point", index: 5, len: 5 })
/// );
/// # Ok::<(), loft_pareto::ParetoError>(())
/// ```
///
/// # Errors
/// [`ParetoError::IndexOutOfRange`] if an index of `front` is not below
/// `objectives.len()` (the largest such index is named).
pub fn crowding_distance(
    objectives: ObjectiveMatrix<'_>,
    front: &[usize],
    variant: CrowdingVariant,
) -> Result<Vec<f64>, ParetoError> {
    check_points(front, objectives.len())?;
    let mut distance = vec![0.0; front.len()];
    CrowdingWorkspace::default().front_into(objectives, front, variant, &mut distance);
    Ok(distance)
}

/// Crowding distance of every point, computed front by front; `fronts` must
/// come from sorting the same points (as [`try_crowding_distances`], which
/// returns an error instead of panicking).
///
/// ```
/// use loft_pareto::{crowding_distances, non_dominated_sort, CrowdingVariant, ObjectiveMatrix, SortAlgorithm};
/// let data = [0.0, 1.0,  0.5, 0.5,  1.0, 0.0,  1.0, 1.0];
/// let view = ObjectiveMatrix::new(&data, 2)?;
/// let fronts = non_dominated_sort(view, SortAlgorithm::Auto);
/// let d = crowding_distances(view, &fronts, CrowdingVariant::Paper);
/// assert_eq!(d[1], 2.0); // (1 - 0) / 1 in each objective
/// assert!(d[0].is_infinite() && d[2].is_infinite() && d[3].is_infinite());
/// # Ok::<(), loft_pareto::ParetoError>(())
/// ```
///
/// # Panics
/// If `fronts` does not partition exactly the points of `objectives`
/// (`fronts.points() != objectives.len()`), with the message of
/// [`ParetoError::LengthMismatch`]. Use [`try_crowding_distances`] for
/// fronts of unknown origin.
pub fn crowding_distances(
    objectives: ObjectiveMatrix<'_>,
    fronts: &Fronts,
    variant: CrowdingVariant,
) -> Vec<f64> {
    match try_crowding_distances(objectives, fronts, variant) {
        Ok(all) => all,
        Err(e) => panic!("crowding_distances: {e}"),
    }
}

/// [`crowding_distances`] returning an error for fronts of another point set.
///
/// ```
/// use loft_pareto::{try_crowding_distances, CrowdingVariant, Fronts, ObjectiveMatrix, ParetoError};
/// let data = [0.0, 1.0,  1.0, 0.0];
/// let view = ObjectiveMatrix::new(&data, 2)?;
/// let three_points = Fronts::from_ranks(vec![0, 0, 1])?;
/// assert_eq!(
///     try_crowding_distances(view, &three_points, CrowdingVariant::Paper),
///     Err(ParetoError::LengthMismatch { what: "fronts (points)", got: 3, expected: 2 })
/// );
/// # Ok::<(), loft_pareto::ParetoError>(())
/// ```
///
/// # Errors
/// [`ParetoError::LengthMismatch`] (`"fronts (points)"`) if
/// `fronts.points() != objectives.len()`.
pub fn try_crowding_distances(
    objectives: ObjectiveMatrix<'_>,
    fronts: &Fronts,
    variant: CrowdingVariant,
) -> Result<Vec<f64>, ParetoError> {
    check_fronts(fronts, objectives.len())?;
    let mut all = Vec::new();
    CrowdingWorkspace::default().all_into(objectives, fronts, variant, &mut all);
    Ok(all)
}
