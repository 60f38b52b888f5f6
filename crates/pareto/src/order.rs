//! The "Pareto sorting scheme" of the modified MPIO (spec §3.2, \[A10\]).

use crate::error::ParetoError;
use crate::fronts::Fronts;
use crate::matrix::ObjectiveMatrix;
use crate::sorter::ParetoSorter;

/// The total order of the Pareto sorting scheme: fronts ascending, crowding
/// distance descending inside a front, point index ascending on ties.
///
/// `Default` is the empty order, to be filled by
/// [`ParetoSorter::order_into`] (which reuses the vectors).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ParetoOrder {
    /// The fronts (constrained if violations were given).
    pub fronts: Fronts,
    /// Crowding distance of every point (within its front).
    pub crowding: Vec<f64>,
    /// Point indices, best first.
    pub order: Vec<usize>,
    /// Rank of every point in `order`, 1-based (the paper's `N_0^i`; 1 = best).
    pub rank: Vec<usize>,
}

/// The parts of a [`ParetoOrder`] an optimizer's selection reads: the total
/// order, the rank of every point and the first front; without the other
/// fronts' lists and the crowding distances, which cost a sizeable part of
/// [`ParetoSorter::order_into`] at population sizes.
///
/// `Default` is the empty ranking, to be filled by
/// [`ParetoSorter::ranking_into`] (which reuses the vectors). Each field
/// equals the [`ParetoOrder`] field of the same inputs.
///
/// ```
/// use loft_pareto::{ObjectiveMatrix, ParetoRanking, ParetoSorter};
/// let data = [0.0, 1.0,  0.5, 0.5,  1.0, 0.0,  1.0, 1.0];
/// let mut ranking = ParetoRanking::default();
/// ParetoSorter::new().ranking_into(ObjectiveMatrix::new(&data, 2)?, None, &mut ranking)?;
/// assert_eq!(ranking.order, vec![0, 2, 1, 3]);
/// assert_eq!(ranking.rank, vec![1, 3, 2, 4]);
/// assert_eq!(ranking.first_front, vec![0, 1, 2]);
/// # Ok::<(), loft_pareto::ParetoError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct ParetoRanking {
    /// Point indices, best first ([`ParetoOrder::order`]).
    pub order: Vec<usize>,
    /// Rank of every point in `order`, 1-based ([`ParetoOrder::rank`]).
    pub rank: Vec<usize>,
    /// The first front, ascending point indices
    /// ([`Fronts::first`] of [`ParetoOrder::fronts`]; empty for no points).
    pub first_front: Vec<usize>,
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
