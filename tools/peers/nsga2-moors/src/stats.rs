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

/// Two-sided p-value of the Mann–Whitney rank-sum test that `a` and `b`
/// come from one distribution: tied values get their mean rank, and the
/// p-value is the normal approximation without tie or continuity
/// correction (fine for 31 against 31 continuous values).
///
/// # Panics
/// If either sample is empty or holds a NaN.
pub fn rank_sum_p(a: &[f64], b: &[f64]) -> f64 {
    assert!(!a.is_empty() && !b.is_empty(), "empty sample");
    let mut all: Vec<(f64, bool)> = a.iter().map(|&v| (v, true)).collect();
    all.extend(b.iter().map(|&v| (v, false)));
    assert!(all.iter().all(|(v, _)| !v.is_nan()), "NaN in a sample");
    all.sort_by(|x, y| x.0.total_cmp(&y.0));
    let mut rank_sum_a = 0.0;
    let mut i = 0;
    while i < all.len() {
        let mut j = i;
        while j + 1 < all.len() && all[j + 1].0 == all[i].0 {
            j += 1;
        }
        // Ranks i+1 ..= j+1 shared by the tied run.
        let mean_rank = (i + j) as f64 / 2.0 + 1.0;
        rank_sum_a += mean_rank * all[i..=j].iter().filter(|(_, in_a)| *in_a).count() as f64;
        i = j + 1;
    }
    let (n1, n2) = (a.len() as f64, b.len() as f64);
    let u = rank_sum_a - n1 * (n1 + 1.0) / 2.0;
    let sd = (n1 * n2 * (n1 + n2 + 1.0) / 12.0).sqrt();
    let z = (u - n1 * n2 / 2.0) / sd;
    erfc(z.abs() / std::f64::consts::SQRT_2)
}

/// Complementary error function for `x >= 0` (Numerical Recipes' `erfcc`,
/// Chebyshev fit, relative error below 1.2e-7).
fn erfc(x: f64) -> f64 {
    let t = 1.0 / (1.0 + 0.5 * x);
    let poly = -x * x - 1.265_512_23
        + t * (1.000_023_68
            + t * (0.374_091_96
                + t * (0.096_784_18
                    + t * (-0.186_288_06
                        + t * (0.278_868_07
                            + t * (-1.135_203_98
                                + t * (1.488_515_87 + t * (-0.822_152_23 + t * 0.170_872_77))))))));
    t * poly.exp()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn erfc_matches_tabulated_values() {
        // erfc(0) = 1, erfc(1) = 0.157299207050285, erfc(2) = 0.004677734981047.
        for (x, want) in [
            (0.0, 1.0),
            (1.0, 0.157_299_207_050_285),
            (2.0, 0.004_677_734_981_047),
        ] {
            assert!(
                (erfc(x) / want - 1.0).abs() < 2e-7,
                "erfc({x}) = {}",
                erfc(x)
            );
        }
    }

    #[test]
    fn rank_sum_p_matches_hand_computed_values() {
        // Fully separated 3 vs 3: U = 0, z = −4.5/√5.25 = −1.963961, p = 0.049535.
        let p = rank_sum_p(&[1.0, 2.0, 3.0], &[4.0, 5.0, 6.0]);
        assert!((p - 0.049_535).abs() < 1e-5, "{p}");
        // Symmetric in its arguments, and 1 for identical samples (U = n1·n2/2).
        assert_eq!(p, rank_sum_p(&[4.0, 5.0, 6.0], &[1.0, 2.0, 3.0]));
        assert!((rank_sum_p(&[1.0, 2.0], &[1.0, 2.0]) - 1.0).abs() < 2e-7);
        // Ties share their mean rank: a = {1, 2}, b = {2, 3} → ranks 1, 2.5 | 2.5, 4;
        // U = 3.5 − 3 = 0.5, z = (0.5 − 2)/√(20/12) = −1.161895, p = 0.245278.
        let p = rank_sum_p(&[1.0, 2.0], &[2.0, 3.0]);
        assert!((p - 0.245_278).abs() < 1e-5, "{p}");
    }

    #[test]
    fn odd_sample_matches_hand_computed_type_7_quartiles() {
        // Sorted: 1 2 3 4 5 → h = 1, 2, 3 exactly.
        let s = Summary::of(&[5.0, 1.0, 4.0, 2.0, 3.0]);
        assert_eq!(
            (s.min, s.q1, s.median, s.q3, s.max),
            (1.0, 2.0, 3.0, 4.0, 5.0)
        );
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
        assert_eq!(
            (s.min, s.q1, s.median, s.q3, s.max),
            (7.5, 7.5, 7.5, 7.5, 7.5)
        );
    }
}
