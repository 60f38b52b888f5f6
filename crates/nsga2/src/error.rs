//! Typed errors of loft-nsga2.

use thiserror::Error;

/// An impossible NSGA-II parameter value: each variant names the field of
/// [`Nsga2Params`](crate::Nsga2Params) (or of its
/// [`Nsga2Flavor`](crate::Nsga2Flavor)) and the value given.
///
/// Run-time failures (a malformed problem, a failed evaluation, a budget too
/// small for the initial population) are [`loft_core::OptimizeError`]s instead.
///
/// ```
/// use loft_nsga2::{Nsga2Error, Nsga2Params};
/// let error = Nsga2Params::new().population(1).check().unwrap_err();
/// assert_eq!(error, Nsga2Error::Population { population: 1 });
/// assert_eq!(error.to_string(), "`population` must be at least 2, got 1");
/// ```
#[derive(Error, Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Nsga2Error {
    /// Fewer than two individuals: nothing to select or recombine.
    #[error("`population` must be at least 2, got {population}")]
    Population {
        /// The population size given.
        population: usize,
    },
    /// The Deb flavour pairs tournament winners into parent pairs and makes two
    /// children per pair, so its population must be even.
    #[error(
        "`population` must be even for the Deb flavour (parents are paired), got {population}"
    )]
    OddPopulation {
        /// The population size given.
        population: usize,
    },
    /// A distribution index (`η_c`, `η_m`) that is negative or not finite.
    #[error("`{field}` must be finite and >= 0, got {value}")]
    DistributionIndex {
        /// `"crossover_eta"` or `"mutation_eta"`.
        field: &'static str,
        /// The value given.
        value: f64,
    },
    /// A probability outside `[0, 1]` (or NaN).
    #[error("`{field}` must lie in [0, 1], got {value}")]
    Probability {
        /// `"crossover_probability"` or `"mutation_probability"`.
        field: &'static str,
        /// The value given.
        value: f64,
    },
    /// A generation cap of zero: the solver's steps are generations, so a cap
    /// must allow one (a run of the initial population alone is
    /// `Budget::iterations(0)`).
    #[error("`max_generations` must be at least 1 (`Budget::iterations(0)` runs the initial population alone), got {generations}")]
    MaxGenerations {
        /// The cap given.
        generations: u64,
    },
    /// A Seshadri mating pool of fewer than two parents (crossover needs two).
    #[error("`Nsga2Flavor::Seshadri::mating_pool` must be at least 2, got {pool}")]
    MatingPool {
        /// The pool size given.
        pool: usize,
    },
    /// A Seshadri tournament of zero candidates or of more distinct candidates
    /// than the population holds.
    #[error("`Nsga2Flavor::Seshadri::tournament_size` must lie in 1..={population} (the population), got {size}")]
    TournamentSize {
        /// The tournament size given.
        size: usize,
        /// The population size.
        population: usize,
    },
}
