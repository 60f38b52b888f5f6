//! The Vargha-Delaney A12 effect size (Vargha & Delaney 2000, J. Educ. Behav. Stat. 25(2)).

use serde::{Deserialize, Serialize};

use crate::error::StatsError;
use crate::stats::descriptive::check_sample;

/// `A12(x, y) = P(X > Y) + ½ P(X = Y)` over all pairs: 0.5 means no
/// difference; for a metric where smaller is better, `A12 < 0.5` says `x`
/// tends to be better. Equals `U_x / (n_x n_y)` of the rank-sum test.
///
/// # Errors
/// [`StatsError::EmptySample`] or [`StatsError::NaN`].
///
/// ```
/// use loft_harness::stats::vargha_delaney_a12;
/// assert_eq!(vargha_delaney_a12(&[3.0, 4.0], &[1.0, 2.0])?, 1.0);
/// assert_eq!(vargha_delaney_a12(&[1.0, 2.0], &[2.0, 1.0])?, 0.5);
/// # Ok::<(), loft_harness::StatsError>(())
/// ```
pub fn vargha_delaney_a12(x: &[f64], y: &[f64]) -> Result<f64, StatsError> {
    check_sample(x)?;
    check_sample(y)?;
    // Sort y once and count by binary search: O((n + m) log m).
    let mut sorted = y.to_vec();
    sorted.sort_by(f64::total_cmp);
    let mut wins = 0.0;
    for &v in x {
        let below = sorted.partition_point(|&w| w < v);
        let not_above = sorted.partition_point(|&w| w <= v);
        wins += below as f64 + 0.5 * (not_above - below) as f64;
    }
    Ok(wins / (x.len() * y.len()) as f64)
}

/// Vargha & Delaney's magnitude labels for `|A12 - 0.5|`: negligible below
/// 0.06, small below 0.14, medium below 0.21, large otherwise (thresholds
/// 0.56, 0.64, 0.71 of the paper).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[non_exhaustive]
pub enum EffectMagnitude {
    /// `|A12 - 0.5| < 0.06`.
    Negligible,
    /// `< 0.14`.
    Small,
    /// `< 0.21`.
    Medium,
    /// `>= 0.21`.
    Large,
}

impl EffectMagnitude {
    /// The magnitude of an A12 value.
    ///
    /// ```
    /// use loft_harness::stats::EffectMagnitude;
    /// assert_eq!(EffectMagnitude::of(0.2), EffectMagnitude::Large);
    /// assert_eq!(EffectMagnitude::of(0.53), EffectMagnitude::Negligible);
    /// ```
    pub fn of(a12: f64) -> Self {
        let distance = (a12 - 0.5).abs();
        // Compare on the A12 scale (0.56, 0.64, 0.71) so the published
        // thresholds are met exactly despite rounding of a12 - 0.5.
        let a = 0.5 + distance;
        if a < 0.56 {
            Self::Negligible
        } else if a < 0.64 {
            Self::Small
        } else if a < 0.71 {
            Self::Medium
        } else {
            Self::Large
        }
    }

    /// A short label (`negligible`, `small`, `medium`, `large`).
    pub fn label(&self) -> &'static str {
        match self {
            Self::Negligible => "negligible",
            Self::Small => "small",
            Self::Medium => "medium",
            Self::Large => "large",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::stats::mann_whitney_u;

    fn brute_force(x: &[f64], y: &[f64]) -> f64 {
        let mut s = 0.0;
        for &a in x {
            for &b in y {
                s += if a > b {
                    1.0
                } else if a == b {
                    0.5
                } else {
                    0.0
                };
            }
        }
        s / (x.len() * y.len()) as f64
    }

    #[test]
    fn equals_pair_counting_and_the_u_statistic() {
        let x = [
            0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46, 1.15,
        ];
        let y = [1.15, 0.88, 0.90, 0.74, 1.21, 0.88];
        let a = vargha_delaney_a12(&x, &y).unwrap();
        assert!((a - brute_force(&x, &y)).abs() < 1e-15);
        let u = mann_whitney_u(&x, &y).unwrap().u;
        assert!((a - u / (x.len() * y.len()) as f64).abs() < 1e-15);
        // Complementary: A12(x, y) + A12(y, x) = 1.
        assert!((a + vargha_delaney_a12(&y, &x).unwrap() - 1.0).abs() < 1e-15);
    }

    #[test]
    fn published_thresholds() {
        assert_eq!(EffectMagnitude::of(0.5), EffectMagnitude::Negligible);
        assert_eq!(EffectMagnitude::of(0.56), EffectMagnitude::Small);
        assert_eq!(EffectMagnitude::of(0.44), EffectMagnitude::Small);
        assert_eq!(EffectMagnitude::of(0.64), EffectMagnitude::Medium);
        assert_eq!(EffectMagnitude::of(0.71), EffectMagnitude::Large);
        assert_eq!(EffectMagnitude::of(0.0), EffectMagnitude::Large);
    }
}
