//! # loft-indicators
//!
//! Quality indicators for sets of objective vectors (all objectives
//! minimised), the numbers by which loft compares optimizers:
//!
//! * [`hypervolume`]: exact, with an explicit reference point, by the fastest
//!   known practical algorithms: a 2-D sweep and the 3-D sweep of Beume et al.
//!   (2009), both O(n log n); a 4-D sweep with incremental 3-D contributions
//!   (the HV4D/HV4D+ scheme of Guerreiro & Fonseca); and WFG (While,
//!   Bradstreet & Barone 2012) for 5 or more objectives, with bounded
//!   exclusive volumes, recursing down to the 4-D sweep ([`HypervolumeAlgorithm`]).
//!   Exact hypervolume is exponential in the number of objectives:
//!   [`hypervolume_work`] estimates its cost, [`hypervolume_limited`] refuses
//!   inputs above a work limit ([`HYPERVOLUME_WORK_LIMIT`] by default), and
//!   [`hypervolume_monte_carlo`] is a seeded estimate with a standard error,
//!   linear in the number of objectives.
//! * [`igd`], [`igd_plus`], [`gd`], [`gd_plus`] (p = 1 by default; GD_p / IGD_p
//!   and Van Veldhuizen's GD through [`DistanceParams`]);
//! * [`additive_epsilon`], [`spacing`] (Schott; L1 or Euclidean) and
//!   [`deb_spread`] (Δ, two objectives).
//!
//! Every function takes row-major `&[f64]` point sets with the number of
//! objectives per row (the convention of loft-pareto), checks its input and
//! returns a typed [`IndicatorError`] instead of panicking. Distance-based
//! indicators take the approximation first and the reference front second
//! (spec §7.2).
//!
//! ## NaN policy
//! A NaN or infinite coordinate anywhere in the input is an
//! [`IndicatorError::NonFinite`] naming the argument, row and column (or
//! [`IndicatorError::NonFiniteReference`] for the reference point): nothing
//! non-finite is ever compared. Sorting uses `f64::total_cmp`.
//!
//! ## Range
//! Finite input never gives `inf`, NaN or a spurious 0: distances, sums and
//! volumes whose intermediate values leave the normal range of `f64`
//! (coordinates near `1e±154` and beyond, or near `±f64::MAX`) are computed
//! again with scaled distances (as `hypot` does) or in power-of-two units,
//! and a value whose magnitude exceeds `f64::MAX` is an
//! [`IndicatorError::NotRepresentable`]. Ordinary inputs never take those
//! paths, so their values are the plain computation's, to the bit.
//!
//! ```
//! use loft_indicators::{igd, IndicatorError};
//! // sqrt(2) · 2e200, although the squared distance overflows.
//! let v = igd(&[1e200, 1e200], &[3e200, 3e200], 2)?;
//! assert!((v / (2f64.sqrt() * 2e200) - 1.0).abs() < 1e-15);
//! // 1e-200 apart, although the squared distance underflows.
//! assert!((igd(&[0.0, 1e-200], &[0.0, 0.0], 2)? / 1e-200 - 1.0).abs() < 1e-15);
//! // A distance beyond f64::MAX is an error, not inf.
//! assert!(matches!(
//!     igd(&[f64::MAX, 0.0], &[-f64::MAX, 0.0], 2),
//!     Err(IndicatorError::NotRepresentable { .. })
//! ));
//! # Ok::<(), IndicatorError>(())
//! ```
//!
//! ```
//! use loft_indicators::{hypervolume, igd, igd_plus};
//! let approximation = [0.1, 0.9, 0.6, 0.6];
//! let true_front = [0.0, 1.0, 0.5, 0.5, 1.0, 0.0];
//! let hv = hypervolume(&approximation, 2, &[1.1, 1.1])?;
//! assert!((hv - 0.35).abs() < 1e-12); // 1.0·0.2 + 0.5·(0.5 − 0.2)
//! assert!(igd_plus(&approximation, &true_front, 2)? <= igd(&approximation, &true_front, 2)?);
//! # Ok::<(), loft_indicators::IndicatorError>(())
//! ```
#![warn(missing_docs)]
#![forbid(unsafe_code)]

mod distance;
mod epsilon;
mod error;
mod hv2d;
mod hv3d;
mod hv4d;
mod hypervolume;
mod input;
mod monte_carlo;
mod radix;
mod rank_set;
mod spacing;
mod spread;
mod staircase;
mod wfg;
mod wide;

pub use distance::{gd, gd_plus, gd_with, igd, igd_plus, igd_with, DistanceParams, GdVariant};
pub use epsilon::additive_epsilon;
pub use error::{IndicatorError, Result};
pub use hypervolume::{
    hypervolume, hypervolume_limited, hypervolume_with, hypervolume_work, HypervolumeAlgorithm,
    HYPERVOLUME_WORK_LIMIT,
};
pub use monte_carlo::{hypervolume_monte_carlo, HypervolumeEstimate, MONTE_CARLO_MAX_SAMPLES};
pub use spacing::{spacing, spacing_with, SpacingDistance};
pub use spread::deb_spread;
