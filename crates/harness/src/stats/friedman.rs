//! The Friedman rank test over blocks (Friedman 1937), e.g. algorithms
//! compared over several problems.

use serde::{Deserialize, Serialize};

use crate::error::StatsError;
use crate::stats::ranks::mid_ranks;
use crate::stats::special::chi_square_sf;

/// The result of [`friedman`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FriedmanTest {
    /// The tie-corrected statistic (chi-square with `k - 1` degrees of freedom under H0).
    pub statistic: f64,
    /// Degrees of freedom `k - 1`.
    pub degrees_of_freedom: usize,
    /// `P(χ²_{k-1} >= statistic)`.
    pub p_value: f64,
    /// Mean rank of every treatment over the blocks (1 = smallest value).
    pub mean_ranks: Vec<f64>,
}

/// Friedman's test: `blocks[b][j]` is the value of treatment `j` (an
/// algorithm) in block `b` (a problem, e.g. its median indicator). Values are
/// ranked within each block (mid-ranks for ties) and, as R's `friedman.test`,
/// `Q = 12 Σ_j (R_j - n (k + 1) / 2)² / (n k (k + 1) - Σ (t³ - t) / (k - 1))`.
/// If every block is one big tie, `Q = 0` and `p = 1`.
///
/// # Errors
/// [`StatsError::EmptySample`] (no blocks), [`StatsError::TooFewTreatments`]
/// (`k < 2`), [`StatsError::RaggedBlocks`], [`StatsError::NaN`].
///
/// ```
/// use loft_harness::stats::friedman;
/// // Three treatments always in the same order over four blocks.
/// let blocks = vec![vec![1.0, 2.0, 3.0]; 4];
/// let t = friedman(&blocks)?;
/// assert_eq!(t.statistic, 8.0);
/// assert_eq!(t.mean_ranks, vec![1.0, 2.0, 3.0]);
/// # Ok::<(), loft_harness::StatsError>(())
/// ```
pub fn friedman(blocks: &[Vec<f64>]) -> Result<FriedmanTest, StatsError> {
    let first = blocks.first().ok_or(StatsError::EmptySample)?;
    let k = first.len();
    if k < 2 {
        return Err(StatsError::TooFewTreatments { treatments: k });
    }
    let n = blocks.len();
    let mut rank_sums = vec![0.0; k];
    let mut tie_sum = 0.0;
    for (b, block) in blocks.iter().enumerate() {
        if block.len() != k {
            return Err(StatsError::RaggedBlocks {
                block: b,
                expected: k,
                got: block.len(),
            });
        }
        if let Some(j) = block.iter().position(|v| v.is_nan()) {
            return Err(StatsError::NaN { index: b * k + j });
        }
        let (ranks, ties) = mid_ranks(block);
        for (sum, r) in rank_sums.iter_mut().zip(ranks) {
            *sum += r;
        }
        tie_sum += ties
            .iter()
            .map(|&t| {
                let t = t as f64;
                t * t * t - t
            })
            .sum::<f64>();
    }
    let (nf, kf) = (n as f64, k as f64);
    let expected = nf * (kf + 1.0) / 2.0;
    let spread: f64 = rank_sums.iter().map(|r| (r - expected).powi(2)).sum();
    let denominator = nf * kf * (kf + 1.0) - tie_sum / (kf - 1.0);
    let statistic = if denominator > 0.0 {
        12.0 * spread / denominator
    } else {
        0.0
    };
    let degrees_of_freedom = k - 1;
    Ok(FriedmanTest {
        statistic,
        degrees_of_freedom,
        p_value: chi_square_sf(statistic, degrees_of_freedom as f64),
        mean_ranks: rank_sums.iter().map(|r| r / nf).collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounding_times_example_of_r_documentation() {
        // R ?friedman.test, RoundingTimes (Hollander & Wolfe 1973, p. 140):
        // Friedman chi-squared = 11.143, df = 2, p-value = 0.003805
        // (SciPy 1.17: 11.142857142857132, 0.003805040775511383).
        let data = [
            [5.40, 5.50, 5.55],
            [5.85, 5.70, 5.75],
            [5.20, 5.60, 5.50],
            [5.55, 5.50, 5.40],
            [5.90, 5.85, 5.70],
            [5.45, 5.55, 5.60],
            [5.40, 5.40, 5.35],
            [5.45, 5.50, 5.35],
            [5.25, 5.15, 5.00],
            [5.85, 5.80, 5.70],
            [5.25, 5.20, 5.10],
            [5.65, 5.55, 5.45],
            [5.60, 5.35, 5.45],
            [5.05, 5.00, 4.95],
            [5.50, 5.50, 5.40],
            [5.45, 5.55, 5.50],
            [5.55, 5.55, 5.35],
            [5.45, 5.50, 5.55],
            [5.50, 5.45, 5.25],
            [5.65, 5.60, 5.40],
            [5.70, 5.65, 5.55],
            [6.30, 6.30, 6.25],
        ];
        let blocks: Vec<Vec<f64>> = data.iter().map(|r| r.to_vec()).collect();
        let t = friedman(&blocks).unwrap();
        assert!(
            (t.statistic - 11.142_857_142_857_132).abs() < 1e-9,
            "{}",
            t.statistic
        );
        assert_eq!(t.degrees_of_freedom, 2);
        assert!(
            (t.p_value - 0.003_805_040_775_511_383).abs() < 1e-12,
            "{}",
            t.p_value
        );
    }

    #[test]
    fn bad_blocks_are_errors() {
        assert_eq!(friedman(&[]), Err(StatsError::EmptySample));
        assert_eq!(
            friedman(&[vec![1.0]]),
            Err(StatsError::TooFewTreatments { treatments: 1 })
        );
        assert_eq!(
            friedman(&[vec![1.0, 2.0], vec![1.0]]),
            Err(StatsError::RaggedBlocks {
                block: 1,
                expected: 2,
                got: 1
            })
        );
        let all_tied = friedman(&[vec![1.0, 1.0], vec![2.0, 2.0]]).unwrap();
        assert_eq!((all_tied.statistic, all_tied.p_value), (0.0, 1.0));
    }
}
