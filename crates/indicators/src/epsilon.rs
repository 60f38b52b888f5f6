//! The additive epsilon indicator.

use crate::distance::check_pair;
use crate::error::{IndicatorError, Result};

/// Additive ε-indicator I_ε+(A, Z) = `max_{z∈Z} min_{a∈A} max_k (a_k − z_k)`:
/// the smallest ε such that every `z` is weakly dominated by some `a − ε`
/// (Zitzler, Thiele, Laumanns, Fonseca & da Fonseca 2003, IEEE TEVC 7(2);
/// spec §7.2). Smaller is better; `<= 0` iff `A` weakly dominates `Z`.
///
/// ```
/// use loft_indicators::additive_epsilon;
/// let a = [0.1, 0.9, 0.6, 0.6];
/// let z = [0.0, 1.0, 0.5, 0.5, 1.0, 0.0];
/// assert!((additive_epsilon(&a, &z, 2)? - 0.6).abs() < 1e-12);
/// assert_eq!(additive_epsilon(&z, &z, 2)?, 0.0);
/// # Ok::<(), loft_indicators::IndicatorError>(())
/// ```
///
/// # Errors
/// Input errors as [`hypervolume`](crate::hypervolume);
/// [`IndicatorError::EmptySet`] if `A` or `Z` is empty;
/// [`IndicatorError::NotRepresentable`] if the value is beyond `±f64::MAX`
/// (coordinates of opposite signs near `±f64::MAX`). Differences of
/// subnormal values are exact, so there is no underflow.
pub fn additive_epsilon(
    approximation: &[f64],
    reference_front: &[f64],
    objectives: usize,
) -> Result<f64> {
    check_pair(
        approximation,
        reference_front,
        objectives,
        "additive epsilon",
    )?;
    let m = objectives;
    let mut worst = f64::NEG_INFINITY;
    for z in reference_front.chunks_exact(m) {
        let mut best = f64::INFINITY;
        for a in approximation.chunks_exact(m) {
            let shift = a
                .iter()
                .zip(z)
                .map(|(ak, zk)| ak - zk)
                .fold(f64::NEG_INFINITY, f64::max);
            best = best.min(shift);
            if best <= worst {
                // This z cannot raise the maximum any more.
                break;
            }
        }
        worst = worst.max(best);
    }
    // Inputs are finite, so only a difference beyond ±f64::MAX is infinite;
    // one that is not the answer is compared correctly as infinite, so the
    // answer is infinite only if its true value is beyond f64::MAX.
    if worst.is_finite() {
        Ok(worst)
    } else {
        Err(IndicatorError::NotRepresentable {
            indicator: "additive epsilon",
        })
    }
}
