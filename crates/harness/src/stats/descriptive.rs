//! Descriptive statistics of one sample: median, quartiles, mean, standard
//! deviation, extremes, success rate.
//!
//! ## Values that never happened
//! Many flight metrics are times of events that may never occur ("speeds
//! never converge"). They enter the statistics as `+∞`: that ranks "never"
//! after every finite time in the rank tests and makes a median "never" when
//! more than half of the runs never got there. The mean, standard deviation,
//! minimum and maximum are taken over the finite values only, and
//! [`Summary::infinite`] says how many were left out. NaN is rejected.

use serde::{Deserialize, Serialize};

use crate::error::StatsError;

/// The `p`-quantile of sorted values by linear interpolation between order
/// statistics: Hyndman & Fan (1996) definition 7, the default of R's
/// `quantile` and NumPy's `percentile`: `h = (n - 1) p`,
/// `Q(p) = x[⌊h⌋] + (h - ⌊h⌋) (x[⌊h⌋ + 1] - x[⌊h⌋])` (0-based).
/// Infinite values are allowed (an interpolation towards `+∞` is `+∞`).
///
/// Returns NaN for an empty slice or `p` outside `[0, 1]`.
///
/// ```
/// use loft_harness::stats::quantile_sorted;
/// let x = [1.0, 2.0, 3.0, 4.0];
/// assert_eq!(quantile_sorted(&x, 0.5), 2.5);
/// assert_eq!(quantile_sorted(&x, 0.25), 1.75);
/// ```
pub fn quantile_sorted(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() || !(0.0..=1.0).contains(&p) {
        return f64::NAN;
    }
    let h = (sorted.len() - 1) as f64 * p;
    let lower = h.floor() as usize;
    let fraction = h - lower as f64;
    let low = sorted[lower];
    if fraction == 0.0 || lower + 1 >= sorted.len() {
        return low;
    }
    let high = sorted[lower + 1];
    if high == low {
        return low;
    }
    if high.is_infinite() {
        return high;
    }
    low + fraction * (high - low)
}

/// The summary of one sample as reported in every table of loft.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    /// Number of values (finite and infinite).
    pub n: usize,
    /// How many values are `+∞` or `-∞` ("never").
    pub infinite: usize,
    /// Median (definition 7; may be `+∞`).
    pub median: f64,
    /// First quartile (definition 7).
    pub q1: f64,
    /// Third quartile (definition 7).
    pub q3: f64,
    /// Interquartile range `q3 - q1` (`+∞` if `q3` is).
    pub iqr: f64,
    /// Mean of the finite values (NaN if none).
    pub mean: f64,
    /// Sample standard deviation (divisor `n - 1`) of the finite values
    /// (NaN if fewer than two).
    pub sd: f64,
    /// Smallest finite value (NaN if none).
    pub min: f64,
    /// Largest finite value (NaN if none).
    pub max: f64,
}

/// Summarises a sample (see the module docs for infinite values).
///
/// # Errors
/// [`StatsError::EmptySample`] or [`StatsError::NaN`].
///
/// ```
/// use loft_harness::stats::summarize;
/// let s = summarize(&[3.0, 1.0, 2.0, f64::INFINITY])?;
/// assert_eq!((s.median, s.infinite, s.max), (2.5, 1, 3.0));
/// assert_eq!(s.mean, 2.0);
/// # Ok::<(), loft_harness::StatsError>(())
/// ```
pub fn summarize(values: &[f64]) -> Result<Summary, StatsError> {
    check_sample(values)?;
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let finite: Vec<f64> = sorted.iter().copied().filter(|v| v.is_finite()).collect();
    let q1 = quantile_sorted(&sorted, 0.25);
    let q3 = quantile_sorted(&sorted, 0.75);
    let iqr = if q1 == q3 { 0.0 } else { q3 - q1 };
    let (mean, sd) = mean_and_sd(&finite);
    Ok(Summary {
        n: values.len(),
        infinite: values.len() - finite.len(),
        median: quantile_sorted(&sorted, 0.5),
        q1,
        q3,
        iqr,
        mean,
        sd,
        min: finite.first().copied().unwrap_or(f64::NAN),
        max: finite.last().copied().unwrap_or(f64::NAN),
    })
}

/// Mean and sample standard deviation (Welford's update, stable for large
/// offsets). NaN where undefined.
fn mean_and_sd(values: &[f64]) -> (f64, f64) {
    if values.is_empty() {
        return (f64::NAN, f64::NAN);
    }
    let mut mean = 0.0;
    let mut m2 = 0.0;
    for (k, &v) in values.iter().enumerate() {
        let delta = v - mean;
        mean += delta / (k + 1) as f64;
        m2 += delta * (v - mean);
    }
    let sd = if values.len() > 1 {
        (m2 / (values.len() - 1) as f64).sqrt()
    } else {
        f64::NAN
    };
    (mean, sd)
}

/// Fraction of `true` flags (e.g. flights without a hard-constraint
/// violation); NaN for no flags.
///
/// ```
/// assert_eq!(loft_harness::stats::success_rate(&[true, false, true, true]), 0.75);
/// ```
pub fn success_rate(flags: &[bool]) -> f64 {
    if flags.is_empty() {
        return f64::NAN;
    }
    flags.iter().filter(|&&f| f).count() as f64 / flags.len() as f64
}

/// Rejects empty samples and NaN.
pub(crate) fn check_sample(values: &[f64]) -> Result<(), StatsError> {
    if values.is_empty() {
        return Err(StatsError::EmptySample);
    }
    if let Some(index) = values.iter().position(|v| v.is_nan()) {
        return Err(StatsError::NaN { index });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_follow_definition_seven() {
        // R: quantile(c(1, 2, 3, 4, 5, 6, 7, 8, 9, 10)) -> 1.00 3.25 5.50 7.75 10.00
        let x: Vec<f64> = (1..=10).map(f64::from).collect();
        assert_eq!(quantile_sorted(&x, 0.0), 1.0);
        assert_eq!(quantile_sorted(&x, 0.25), 3.25);
        assert_eq!(quantile_sorted(&x, 0.5), 5.5);
        assert_eq!(quantile_sorted(&x, 0.75), 7.75);
        assert_eq!(quantile_sorted(&x, 1.0), 10.0);
        // R: quantile(c(7, 15, 36, 39, 40, 41), c(.25, .75)) -> 20.25 39.75
        let y = [7.0, 15.0, 36.0, 39.0, 40.0, 41.0];
        assert!((quantile_sorted(&y, 0.25) - 20.25).abs() < 1e-12);
        assert!((quantile_sorted(&y, 0.75) - 39.75).abs() < 1e-12);
        assert!(quantile_sorted(&[], 0.5).is_nan());
        assert!(quantile_sorted(&y, 1.5).is_nan());
    }

    #[test]
    fn summary_of_a_textbook_sample() {
        // 2, 4, 4, 4, 5, 5, 7, 9: mean 5, sample sd sqrt(32 / 7).
        let s = summarize(&[9.0, 4.0, 2.0, 4.0, 5.0, 4.0, 7.0, 5.0]).unwrap();
        assert_eq!(s.n, 8);
        assert_eq!(s.mean, 5.0);
        assert!((s.sd - (32.0f64 / 7.0).sqrt()).abs() < 1e-12);
        assert_eq!((s.min, s.max, s.median), (2.0, 9.0, 4.5));
        assert_eq!((s.q1, s.q3), (4.0, 5.5));
        assert_eq!(s.iqr, 1.5);
    }

    #[test]
    fn never_values_move_the_median_but_not_the_mean() {
        let inf = f64::INFINITY;
        let s = summarize(&[1.0, inf, inf]).unwrap();
        assert_eq!(s.median, inf);
        assert_eq!(s.infinite, 2);
        assert_eq!(s.mean, 1.0);
        assert!(s.sd.is_nan());
        let all_never = summarize(&[inf, inf]).unwrap();
        assert_eq!(all_never.iqr, 0.0);
        assert!(all_never.min.is_nan());
        assert_eq!(summarize(&[1.0, 2.0, inf, inf]).unwrap().q3, inf);
    }

    #[test]
    fn bad_samples_are_errors() {
        assert_eq!(summarize(&[]), Err(StatsError::EmptySample));
        assert_eq!(
            summarize(&[1.0, f64::NAN]),
            Err(StatsError::NaN { index: 1 })
        );
        assert!(success_rate(&[]).is_nan());
    }

    #[test]
    fn welford_is_stable_for_large_offsets() {
        let base = 1e9;
        let s = summarize(&[base + 4.0, base + 7.0, base + 13.0, base + 16.0]).unwrap();
        assert!((s.sd - 30f64.sqrt()).abs() < 1e-6);
    }
}
