//! # loft-hmpio
//!
//! The modified multi-objective pigeon-inspired optimization with
//! hierarchical learning of Qiu & Duan, "A multi-objective pigeon-inspired
//! optimization approach to UAV distributed flocking among obstacles" (the
//! seed paper, §4): the paper's method.
//!
//! * [`ModifiedMpio`] ([`ModifiedMpioParams`], Table 2 as
//!   [`ModifiedMpioParams::paper`]) implements [`loft_core::Optimizer`]
//!   (name `"hmpio"`).
//! * [`HierarchicalLearning`]: general leaders (`N_0^i <= ceil(p1 N)`,
//!   [`leader_count`]) and ordinary followers that learn from upper ranks by
//!   Eq. 21 ([`draw_lesson`]); plugged into the MPIO schedule of
//!   [`loft_mpio::engine`], which it shares with basic MPIO together with the
//!   leader operators of Eqs. 18–20.
//!
//! ```
//! use loft_core::{Bounds, Budget, FnProblem, NoopObserver, Optimizer};
//! use loft_hmpio::{ModifiedMpio, ModifiedMpioParams};
//!
//! // Schaffer N.1 with the paper's parameters: 780 evaluations, 20 pigeons.
//! let p = FnProblem::new("schaffer", Bounds::uniform(1, -10.0, 10.0)?, 2, |x, f| {
//!     f[0] = x[0] * x[0];
//!     f[1] = (x[0] - 2.0).powi(2);
//! })?;
//! let out = ModifiedMpio::new(ModifiedMpioParams::paper())?
//!     .run(&p, Budget::unlimited(), 1, &mut NoopObserver)?;
//! assert_eq!((out.evaluations.base, out.population.len()), (780, 20));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![warn(missing_docs)]
#![forbid(unsafe_code)]

mod algorithm;
mod error;
mod hyperparams;
mod learning;

pub use algorithm::ModifiedMpio;
pub use error::HmpioError;
pub use hyperparams::{ModifiedMpioParams, ValidModifiedMpioParams};
pub use learning::{draw_lesson, leader_count, HierarchicalLearning, LearningNoise, Lesson};
