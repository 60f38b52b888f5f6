//! The Mann-Whitney U test (Wilcoxon rank-sum test), two-sided.
//!
//! Follows R's `wilcox.test(x, y)` exactly, so results can be checked against it:
//! * `U` is the statistic of the first sample, `U_x = R_x - n_x (n_x + 1) / 2`,
//!   where `R_x` is the sum of the mid-ranks of `x` in the pooled sample
//!   (R calls it `W`). `U_x / (n_x n_y)` is the Vargha-Delaney A12 of `x` over `y`.
//! * **Exact** p-value when both samples have fewer than 50 values and there
//!   are no ties: the null distribution of `U` is counted by the recurrence
//!   `c(m, n, k) = c(m - 1, n, k - n) + c(m, n - 1, k)` (Mann & Whitney 1947)
//!   and `p = min(1, 2 min(P(U <= u), P(U >= u)))`.
//! * Otherwise the **normal approximation with continuity correction and tie
//!   correction**: `z = (U - n_x n_y / 2 - sign · 0.5) / σ`,
//!   `σ² = n_x n_y / 12 · ((N + 1) - Σ (t³ - t) / (N (N - 1)))`, `p = 2 min(Φ(z), Φ(-z))`.
//! * If every value is the same, `σ = 0` and there is no evidence of a
//!   difference: `p = 1` (R returns NaN here).

use serde::{Deserialize, Serialize};

use crate::error::StatsError;
use crate::stats::descriptive::check_sample;
use crate::stats::ranks::mid_ranks;
use crate::stats::special::normal_cdf;

/// Samples below this size (both) without ties get the exact p-value (R's rule).
pub const EXACT_BELOW: usize = 50;

/// How a p-value was computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[non_exhaustive]
pub enum PValueMethod {
    /// From the exact null distribution (no ties, both samples < 50).
    Exact,
    /// Normal approximation with continuity and tie corrections.
    NormalApproximation,
}

/// The result of [`mann_whitney_u`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RankSumTest {
    /// `U` of the first sample (R's `W`).
    pub u: f64,
    /// Two-sided p-value.
    pub p_value: f64,
    /// How `p_value` was computed.
    pub method: PValueMethod,
}

/// Two-sided Mann-Whitney U test of `x` against `y` (see the module docs).
/// Infinite values are allowed (they rank last or first); NaN is an error.
///
/// # Errors
/// [`StatsError::EmptySample`] or [`StatsError::NaN`].
///
/// ```
/// use loft_harness::stats::mann_whitney_u;
/// // R: wilcox.test(c(1, 2, 3), c(4, 5, 6)) -> W = 0, p-value = 0.1
/// let t = mann_whitney_u(&[1.0, 2.0, 3.0], &[4.0, 5.0, 6.0])?;
/// assert_eq!(t.u, 0.0);
/// assert!((t.p_value - 0.1).abs() < 1e-12);
/// # Ok::<(), loft_harness::StatsError>(())
/// ```
pub fn mann_whitney_u(x: &[f64], y: &[f64]) -> Result<RankSumTest, StatsError> {
    check_sample(x)?;
    check_sample(y)?;
    let (nx, ny) = (x.len(), y.len());
    let pooled: Vec<f64> = x.iter().chain(y).copied().collect();
    let (ranks, ties) = mid_ranks(&pooled);
    let rank_sum_x: f64 = ranks[..nx].iter().sum();
    let u = rank_sum_x - (nx * (nx + 1)) as f64 / 2.0;
    let has_ties = ties.iter().any(|&t| t > 1);
    if !has_ties && nx < EXACT_BELOW && ny < EXACT_BELOW {
        // Without ties U is an integer.
        let u_int = u.round() as usize;
        let counts = null_distribution(nx, ny);
        let total: f64 = counts.iter().sum();
        let lower: f64 = counts[..=u_int].iter().sum::<f64>() / total;
        let upper: f64 = counts[u_int..].iter().sum::<f64>() / total;
        let p_value = (2.0 * lower.min(upper)).min(1.0);
        return Ok(RankSumTest {
            u,
            p_value,
            method: PValueMethod::Exact,
        });
    }
    let n = (nx + ny) as f64;
    let product = (nx * ny) as f64;
    let tie_term: f64 = ties
        .iter()
        .map(|&t| {
            let t = t as f64;
            t * t * t - t
        })
        .sum::<f64>()
        / (n * (n - 1.0));
    let sigma = (product / 12.0 * ((n + 1.0) - tie_term)).sqrt();
    let centred = u - product / 2.0;
    let p_value = if sigma > 0.0 {
        let z = (centred - 0.5 * centred.signum()) / sigma;
        (2.0 * normal_cdf(z).min(normal_cdf(-z))).min(1.0)
    } else {
        1.0
    };
    Ok(RankSumTest {
        u,
        p_value,
        method: PValueMethod::NormalApproximation,
    })
}

/// Number of arrangements of `m` x-values and `n` y-values giving each
/// `U = 0..=m n` (no ties). Counts are exact integers in `f64` up to 2^53 and
/// correct to rounding beyond (all additions of non-negative terms).
fn null_distribution(m: usize, n: usize) -> Vec<f64> {
    // previous[j] = distribution for (i - 1, j); built row by row over i.
    let mut previous: Vec<Vec<f64>> = (0..=n).map(|_| vec![1.0]).collect();
    for i in 1..=m {
        let mut current: Vec<Vec<f64>> = Vec::with_capacity(n + 1);
        current.push(vec![1.0]); // (i, 0): U = 0 only.
        for j in 1..=n {
            let mut c = vec![0.0; i * j + 1];
            // c(i, j, k) = c(i - 1, j, k - j) + c(i, j - 1, k)
            for (k, &v) in previous[j].iter().enumerate() {
                c[k + j] += v;
            }
            for (k, &v) in current[j - 1].iter().enumerate() {
                c[k] += v;
            }
            current.push(c);
        }
        previous = current;
    }
    previous.swap_remove(n)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Brute force: enumerate every subset of size m of m + n positions.
    fn brute_force_distribution(m: usize, n: usize) -> Vec<f64> {
        let mut counts = vec![0.0; m * n + 1];
        let total = m + n;
        for mask in 0u32..(1 << total) {
            if mask.count_ones() as usize != m {
                continue;
            }
            // U = number of (x, y) pairs with x above y; position = rank - 1.
            let mut u = 0;
            let mut ys_below = 0;
            for pos in 0..total {
                if mask & (1 << pos) != 0 {
                    u += ys_below;
                } else {
                    ys_below += 1;
                }
            }
            counts[u] += 1.0;
        }
        counts
    }

    #[test]
    fn null_distribution_matches_enumeration() {
        for m in 1..=6 {
            for n in 1..=6 {
                assert_eq!(
                    null_distribution(m, n),
                    brute_force_distribution(m, n),
                    "{m} {n}"
                );
            }
        }
        // The total is C(m + n, m).
        let d = null_distribution(20, 25);
        let total: f64 = d.iter().sum();
        let binomial = (1..=20).fold(1.0, |acc, k| acc * (25 + k) as f64 / k as f64);
        assert!((total - binomial).abs() / binomial < 1e-12);
    }

    #[test]
    fn hollander_wolfe_example_of_r_documentation() {
        // R ?wilcox.test (Hollander & Wolfe 1973, p. 69): W = 35, p-value = 0.1272
        // (one-sided "greater"); two-sided = 0.2544122544122544 (SciPy 1.17, exact).
        let x = [0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46];
        let y = [1.15, 0.88, 0.90, 0.74, 1.21];
        let t = mann_whitney_u(&x, &y).unwrap();
        assert_eq!(t.u, 35.0);
        assert_eq!(t.method, PValueMethod::Exact);
        assert!(
            (t.p_value - 0.254_412_254_412_254_4).abs() < 1e-12,
            "{}",
            t.p_value
        );
        // Symmetric: swapping the samples gives U' = n_x n_y - U and the same p.
        let s = mann_whitney_u(&y, &x).unwrap();
        assert_eq!(s.u, 15.0);
        assert!((s.p_value - t.p_value).abs() < 1e-14);
    }

    #[test]
    fn normal_approximation_with_ties_matches_reference() {
        // SciPy 1.17 mannwhitneyu(method="asymptotic", use_continuity=True),
        // identical to R's wilcox.test(a, b, exact = FALSE, correct = TRUE).
        let a = [1.0, 2.0, 2.0, 3.0, 3.0, 3.0, 4.0, 5.0];
        let b = [3.0, 4.0, 4.0, 5.0, 5.0, 6.0, 7.0, 7.0, 8.0];
        let t = mann_whitney_u(&a, &b).unwrap();
        assert_eq!(t.u, 7.5);
        assert_eq!(t.method, PValueMethod::NormalApproximation);
        assert!(
            (t.p_value - 0.006_373_133_838_085_873).abs() < 1e-12,
            "{}",
            t.p_value
        );
    }

    #[test]
    fn large_samples_use_the_normal_approximation() {
        // 60 vs 60 values (with ties); SciPy 1.17 asymptotic: U = 1325, p = 0.01268268801910141.
        let base = [
            1.1, 2.2, 3.3, 4.4, 5.5, 6.6, 7.7, 8.8, 9.9, 10.0, 11.1, 12.2,
        ];
        let a: Vec<f64> = base.iter().cycle().take(60).copied().collect();
        let b: Vec<f64> = a.iter().map(|v| v + 2.05).collect();
        let t = mann_whitney_u(&a, &b).unwrap();
        assert_eq!(t.u, 1325.0);
        assert!(
            (t.p_value - 0.012_682_688_019_101_41).abs() < 1e-12,
            "{}",
            t.p_value
        );
    }

    #[test]
    fn identical_samples_give_p_one_and_never_is_worst() {
        let t = mann_whitney_u(&[2.0, 2.0], &[2.0, 2.0, 2.0]).unwrap();
        assert_eq!(t.p_value, 1.0);
        assert_eq!(t.u, 3.0);
        let inf = f64::INFINITY;
        let t = mann_whitney_u(&[1.0, 2.0, 3.0, 4.0], &[inf, inf, inf, inf]).unwrap();
        assert_eq!(t.u, 0.0);
        assert!(t.p_value < 0.05);
        assert_eq!(mann_whitney_u(&[], &[1.0]), Err(StatsError::EmptySample));
        assert_eq!(
            mann_whitney_u(&[1.0], &[f64::NAN]),
            Err(StatsError::NaN { index: 0 })
        );
    }
}
