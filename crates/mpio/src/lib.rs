//! # loft-mpio
//!
//! Basic multi-objective pigeon-inspired optimization (MPIO) and the pigeon
//! operators it shares with the modified MPIO of crate `loft-hmpio`, after
//! Qiu & Duan, "A multi-objective pigeon-inspired optimization approach to
//! UAV distributed flocking among obstacles" (the seed paper), and Duan &
//! Qiao, "Pigeon-inspired optimization: a new swarm intelligence optimizer
//! for air robot path planning", IJICC 7(1):24–37, 2014.
//!
//! * [`operators`]: the pigeon operators as pure functions over slices, with
//!   their `rand` draws taken from a [`UniformSource`] (scripted in tests):
//!   the log-blend `ℓ(Nc)` and velocity update of Eq. 19 (which with one
//!   pull is Eq. 1), velocity clamping (Eq. 20), the clamped position update,
//!   the landmark mean of the first front (Eq. 18), PIO's weighted centre and
//!   landmark move (Eq. 2).
//! * [`retention`]: re-creation of infeasible pigeons (greedy retention is
//!   constrained domination).
//! * [`engine`]: the MPIO schedule of spec §3.8 as the two steps of a
//!   [`loft_core::Solver`], over a pluggable [`Hierarchy`](engine::Hierarchy)
//!   of leaders and followers, with the external [`loft_pareto::Archive`] and
//!   the random global best.
//! * [`BasicMpio`] ([`MpioParams`]): basic MPIO, every pigeon a general
//!   leader — a reconstruction of Qiu & Duan 2015 (\[A30\]).
//! * [`Pio`] ([`PioParams`]): the original single-objective PIO, Eqs. 1–2.
//!
//! ```
//! use loft_core::{Bounds, Budget, FnProblem, NoopObserver, Optimizer};
//! use loft_mpio::{BasicMpio, MpioParams};
//!
//! let zdt1 = FnProblem::new("zdt1-5", Bounds::unit(5)?, 2, |x, f| {
//!     let g = 1.0 + 9.0 * x[1..].iter().sum::<f64>() / 4.0;
//!     f[0] = x[0];
//!     f[1] = g * (1.0 - (x[0] / g).sqrt());
//! })?;
//! let out = BasicMpio::new(MpioParams::paper())?.run(&zdt1, Budget::unlimited(), 3, &mut NoopObserver)?;
//! assert_eq!((out.evaluations.base, out.population.len(), out.iterations), (780, 20, 19));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! Randomness comes from one `loft_core::LoftRng` per run, seeded by the
//! run's seed: the same seed gives the same result. Objective values are
//! finite by the evaluator's policy, so every comparison of them is total.
#![warn(missing_docs)]
#![forbid(unsafe_code)]

mod algorithm;
pub mod engine;
mod error;
mod hyperparams;
pub mod operators;
mod pio;
mod pio_params;
pub mod retention;
mod uniform;

pub use algorithm::BasicMpio;
pub use error::{MpioError, PioError};
pub use hyperparams::{GlobalBestDraw, MpioParams, ValidMpioParams, VelocityScaling};
pub use operators::{
    advance_position, clamp_position, clamp_velocity, halve_ceiling, landmark_mean, landmark_move,
    log_blend, update_velocity, weighted_center, LeaderCoefficients, Pull, RandomDraws,
};
pub use pio::{Pio, PioOutcome};
pub use pio_params::{LandmarkSchedule, PioParams, ValidPioParams};
pub use retention::recreate_while_infeasible;
pub use uniform::{ScriptedUniforms, UniformSource};
