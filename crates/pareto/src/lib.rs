//! # loft-pareto
//!
//! Pareto dominance and everything built on it, over row-major objective
//! matrices (`&[f64]` with `m` objectives per row, all minimised):
//!
//! * [`dominates`], [`compare`] and Deb's constrained domination
//!   ([`constrained_dominates`], Deb et al. 2002 §V; violation >= 0, 0 = feasible);
//! * non-dominated sorting into fronts ([`non_dominated_sort`],
//!   [`constrained_non_dominated_sort`]) with several algorithms that give the
//!   same answer ([`SortAlgorithm`]: Deb's fast sort as the reference, the
//!   exact O(N log N) two-objective sweep, a three-objective sweep over
//!   per-front staircases, ENS-BS for any number of objectives, and `Auto`);
//! * crowding distance ([`crowding_distance`], paper version and Deb's C variant);
//! * the "Pareto sorting scheme" total order used by the MPIO variants
//!   ([`pareto_order`]: front ascending, crowding descending, index ascending);
//! * [`ParetoSorter`], a reusable workspace doing all of the above without
//!   allocating in an optimizer's inner loop;
//! * a non-dominated [`Archive`] (optionally bounded, crowding truncation;
//!   for two objectives a sorted index makes a rejection one binary search).
//!
//! ## Algorithms
//! Every [`SortAlgorithm`] gives the same fronts (property-tested against
//! Deb's sort, with ties, duplicates and constraints). [`SortAlgorithm::Auto`],
//! the default, picks the exact two-objective sweep for M <= 2, a sweep over
//! per-front staircases for M = 3, and ENS-BS / ENS-NDT for M >= 4 by size;
//! for two objectives and at most 64 points (an optimizer's population) it
//! runs the same sweep on the `f64` values, skipping the integer-key
//! preparation. For two objectives, [`ParetoSorter::order_into`] takes each
//! front's crowding distances from the sort's lexicographic order (the
//! general crowding sorts the front once per objective; the results are the
//! same, bit for bit). On the project's 2-core machine a full ranking of 100,000 uniform random
//! points takes ~5 ms (M = 2) and ~40 ms (M = 3), 10,000 points of M = 5
//! ~12 ms, and the crowding distance of a front of 100,000 points ~4 ms
//! (M = 2); see `docs/performance.md`.
//!
//! ## In an optimizer's inner loop
//! A [`ParetoSorter`] keeps its buffers between calls; `sort_into`,
//! `crowding_into` and `order_into` refill caller-owned [`Fronts`],
//! `Vec<f64>` and [`ParetoOrder`] without allocating once the buffers have
//! grown:
//!
//! ```
//! use loft_pareto::{ObjectiveMatrix, ParetoOrder, ParetoSorter};
//! let mut sorter = ParetoSorter::new();
//! let mut order = ParetoOrder::default();
//! let objectives = vec![0.0, 1.0, 0.5, 0.5, 1.0, 0.0, 1.0, 1.0]; // a population's matrix
//! let violations = vec![0.0, 0.0, 0.0, 0.0];
//! for _generation in 0..10 {
//!     let view = ObjectiveMatrix::new(&objectives, 2)?;
//!     sorter.order_into(view, Some(&violations), &mut order)?;
//!     assert_eq!(order.rank, vec![1, 3, 2, 4]); // the paper's N_0 (1 = best)
//! }
//! # Ok::<(), loft_pareto::ParetoError>(())
//! ```
//!
//! ## NaN policy
//! Objective matrices are checked once, when the [`ObjectiveMatrix`] view is
//! built: a NaN or infinite value is a [`ParetoError::NonFinite`] naming the
//! row and column. Every algorithm after that works on finite values.
//! Dominance uses `<` and `<=`, so `-0.0` and `0.0` are equal; the fast
//! algorithms sort order-preserving integer keys of the values, in which
//! `-0.0` and `0.0` are one key, so they agree with dominance exactly.
//! Violations must be finite and `>= 0` ([`ParetoError::BadViolation`]).
//!
//! The dominance functions on bare slices ([`dominates`], [`compare`],
//! [`constrained_dominates`], [`constrained_compare`]) cannot reject their
//! input, so they define an answer for every input, in release builds as in
//! debug builds:
//!
//! * a vector with a **NaN** objective never dominates and is never
//!   dominated, not even by or of itself (`dominates` is `false` both ways,
//!   `compare` is [`Dominance::Incomparable`]): NaN is "unknown";
//! * **infinities** are ordinary values (`-inf < x < +inf`), `-0.0 == 0.0`;
//! * vectors of **different lengths** are not comparable (`false`,
//!   [`Dominance::Incomparable`]), never compared on a common prefix;
//! * a **violation** that is NaN, negative or infinite makes its point
//!   incomparable (it never dominates and is never dominated).
//!
//! This costs one length comparison per call and no extra comparison per
//! objective; the sorts work on validated matrices with unchecked internal
//! versions. An [`Archive`] rejects such candidates
//! ([`Archive::try_insert`] says why; [`Archive::insert`] returns
//! [`Insertion::Invalid`] and changes nothing).
//!
//! ## Indices
//! Functions taking point indices ([`crowding_distance`], a [`Fronts`] for
//! [`try_crowding_distances`], [`ParetoSorter::front_crowding_into`]) check
//! them once per call: an index beyond the matrix is a
//! [`ParetoError::IndexOutOfRange`] naming the index and the length. The
//! accessors named like slice indexing ([`ObjectiveMatrix::row`],
//! [`Fronts::front`], [`Archive::objectives`], ...) panic like slice
//! indexing; each has a `try_` twin returning that error.
//!
//! ```
//! use loft_pareto::{ObjectiveMatrix, non_dominated_sort, SortAlgorithm};
//! let points = [0.0, 1.0,   1.0, 0.0,   1.0, 1.0,   2.0, 2.0];
//! let view = ObjectiveMatrix::new(&points, 2)?;
//! let fronts = non_dominated_sort(view, SortAlgorithm::Auto);
//! assert_eq!(fronts.fronts(), &[vec![0, 1], vec![2], vec![3]]);
//! assert_eq!(fronts.rank(), &[0, 0, 1, 2]);
//! # Ok::<(), loft_pareto::ParetoError>(())
//! ```
#![warn(missing_docs)]
#![forbid(unsafe_code)]

// Reading order: each module uses only those before it. Leaves:
// `algorithm` (the `SortAlgorithm` choice), `error`, `dominance`, `keys`
// (integer keys and the sorts on them); then `matrix`, `fronts`, `order`
// (the result of the Pareto sorting scheme), `crowding`; the algorithms in
// `sort`; `sorter` (the `ParetoSorter` that prepares and runs them);
// `front_index` and `archive`; and on top `functions`, the free functions.
mod algorithm;
mod archive;
mod crowding;
mod dominance;
mod error;
mod front_index;
mod fronts;
mod functions;
mod keys;
mod matrix;
mod order;
mod sort;
mod sorter;

pub use algorithm::SortAlgorithm;
pub use archive::{Archive, Insertion};
pub use crowding::CrowdingVariant;
pub use dominance::{compare, constrained_compare, constrained_dominates, dominates, Dominance};
pub use error::ParetoError;
pub use fronts::Fronts;
pub use functions::{
    constrained_non_dominated_sort, crowding_distance, crowding_distances, non_dominated_sort,
    pareto_order, try_crowding_distances, try_non_dominated_sort,
};
pub use matrix::ObjectiveMatrix;
pub use order::ParetoOrder;
pub use sorter::ParetoSorter;
