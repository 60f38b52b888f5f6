//! The "Pareto sorting scheme" of the modified MPIO (spec §3.2, \[A10\]).

use crate::fronts::Fronts;

/// The total order of the Pareto sorting scheme: fronts ascending, crowding
/// distance descending inside a front, point index ascending on ties.
///
/// `Default` is the empty order, to be filled by
/// [`ParetoSorter::order_into`](crate::ParetoSorter::order_into) (which
/// reuses the vectors) or returned by [`pareto_order`](crate::pareto_order).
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
