//! # loft-nsga2
//!
//! NSGA-II (Deb, Pratap, Agarwal & Meyarivan 2002, "A fast and elitist
//! multiobjective genetic algorithm: NSGA-II", IEEE TEVC 6(2):182–197,
//! doi:10.1109/4235.996017) on any [`loft_core::Problem`], as the spec's §5
//! reads it:
//!
//! * [`Nsga2`] is a [`loft_core::Solver`] (name `"nsga2"`), run by loft-core's
//!   executor: a random initial population (iteration 0), then per generation
//!   mating selection, variation, evaluation and elitist (μ + λ) survival by
//!   constrained fronts and crowding distance (via loft-pareto). Constrained
//!   problems are handled by Deb's constrained domination in selection and
//!   survival; every member keeps its constraint values `g_k`.
//! * Two flavours ([`Nsga2Flavor`], \[A16\]): Deb's C code v1.1.6 (default:
//!   crowded binary tournament on constrained dominance, bounded SBX, bounded
//!   polynomial mutation) and Seshadri's MATLAB code (mating pool `Spool`,
//!   tournament size `Stour`, unbounded SBX, unscaled mutation), which the seed
//!   paper's Table 2 parameter names come from; `Spool` and `Stour` are fields
//!   of [`Nsga2Flavor::Seshadri`].
//! * Checked parameters ([`Nsga2Params`] → [`ValidNsga2Params`]) with the
//!   paper's presets [`Nsga2Params::paper_equal_budget`] and
//!   [`Nsga2Params::paper_table`] (\[A15\]).
//! * The operators as pure functions of their uniform draws
//!   ([`sbx_bounded_variable`], [`polynomial_mutation_bounded_value`], ...) and
//!   as whole-vector functions drawing from any `rand::Rng`; the tournaments
//!   ([`deb_tournament`], [`seshadri_tournament_selection`]) and the survival
//!   ([`survivors`]) as functions too.
//!
//! Every evaluation, the initial population's included (\[A36\]), counts
//! against the budget, and `Budget::evaluations(n)` performs exactly `n`.
//!
//! ```
//! use loft_core::{Bounds, Budget, FnProblem, NoopObserver, Optimizer};
//! use loft_nsga2::{Nsga2, Nsga2Params};
//!
//! // The paper's size: population 20, 780 evaluations, 5 variables, 2 objectives.
//! let problem = FnProblem::new("zdt1-5", Bounds::unit(5)?, 2, |x, f| {
//!     let g = 1.0 + 9.0 * x[1..].iter().sum::<f64>() / 4.0;
//!     f[0] = x[0];
//!     f[1] = g * (1.0 - (x[0] / g).sqrt());
//! })?;
//! let nsga2 = Nsga2::new(Nsga2Params::paper_equal_budget())?;
//! let outcome = nsga2.run(&problem, Budget::evaluations(780), 1, &mut NoopObserver)?;
//! assert_eq!(outcome.evaluations.base, 780);
//! assert_eq!(outcome.iterations, 38);
//! assert_eq!(outcome.population.len(), 20);
//! assert!(!outcome.first_front.is_empty());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![warn(missing_docs)]
#![forbid(unsafe_code)]

// Reading order, each module using only those before it: `error`, `params`,
// `root` and `operators`, `selection`, `survival`, `algorithm`.
mod algorithm;
mod error;
mod operators;
mod params;
mod root;
mod selection;
mod survival;

pub use algorithm::{Nsga2, Nsga2State, SESHADRI_PARENT_REDRAWS};
pub use error::Nsga2Error;
pub use operators::{
    polynomial_mutation_bounded, polynomial_mutation_bounded_value, polynomial_mutation_unscaled,
    polynomial_mutation_unscaled_value, sbx_bounded, sbx_bounded_variable, sbx_unbounded,
    sbx_unbounded_variable, SBX_EPSILON, SBX_VARIABLE_PROBABILITY,
};
pub use params::{Nsga2Flavor, Nsga2Params, ValidNsga2Params};
pub use selection::{deb_tournament, seshadri_tournament_selection, RankedPopulation};
pub use survival::survivors;
