//! Order statistics of a small sample.

/// Median, quartiles and range of a sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Summary {
    pub min: f64,
    pub q1: f64,
    pub median: f64,
    pub q3: f64,
    pub max: f64,
}

impl Summary {
    /// Summarises `values` (at least one, none NaN). Quartiles interpolate
    /// linearly between order statistics (Hyndman & Fan type 7, R's and
    /// numpy's default).
    ///
    /// # Panics
    /// If `values` is empty or holds a NaN (a bug of this program: every
    /// value is a measured time, a ratio of two, or a hypervolume).
    pub fn of(values: &[f64]) -> Self {
        assert!(!values.is_empty(), "no values to summarise");
        assert!(values.iter().all(|v| !v.is_nan()), "NaN in {values:?}");
        let mut sorted = values.to_vec();
        sorted.sort_by(f64::total_cmp);
        Self {
            min: sorted[0],
            q1: quantile(&sorted, 0.25),
            median: quantile(&sorted, 0.5),
            q3: quantile(&sorted, 0.75),
            max: sorted[sorted.len() - 1],
        }
    }

    /// Interquartile range `q3 − q1`.
    pub fn iqr(&self) -> f64 {
        self.q3 - self.q1
    }
}

fn quantile(sorted: &[f64], p: f64) -> f64 {
    let h = (sorted.len() - 1) as f64 * p;
    let below = h.floor() as usize;
    let above = (below + 1).min(sorted.len() - 1);
    sorted[below] + (h - below as f64) * (sorted[above] - sorted[below])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn odd_sample_matches_hand_computed_type_7_quartiles() {
        // Sorted: 1 2 3 4 5 → h = 1, 2, 3 exactly.
        let s = Summary::of(&[5.0, 1.0, 4.0, 2.0, 3.0]);
        assert_eq!((s.min, s.q1, s.median, s.q3, s.max), (1.0, 2.0, 3.0, 4.0, 5.0));
        assert_eq!(s.iqr(), 2.0);
    }

    #[test]
    fn even_sample_interpolates() {
        // Sorted: 1 2 4 8; q1 at h = 0.75: 1 + 0.75·1; median at 1.5: 3;
        // q3 at 2.25: 4 + 0.25·4 = 5 (numpy.percentile gives the same).
        let s = Summary::of(&[8.0, 1.0, 4.0, 2.0]);
        assert_eq!((s.q1, s.median, s.q3), (1.75, 3.0, 5.0));
    }

    #[test]
    fn single_value_is_every_statistic() {
        let s = Summary::of(&[7.5]);
        assert_eq!((s.min, s.q1, s.median, s.q3, s.max), (7.5, 7.5, 7.5, 7.5, 7.5));
    }
}
