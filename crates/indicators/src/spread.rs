//! Deb's spread Δ for two objectives.

use crate::distance::check_pair;
use crate::error::{IndicatorError, Result};
use crate::wide::{wide_norm, Wide};

/// Deb's spread Δ(A, Z) = `(d_f + d_l + Σ_i |d_i − d̄|) / (d_f + d_l + (N − 1) d̄)`
/// for two objectives (Deb, Pratap, Agarwal & Meyarivan 2002, IEEE TEVC 6(2),
/// Eq. 1; spec §7.2): `A` sorted by the first objective, `d_i` the N − 1
/// Euclidean gaps between consecutive points, `d̄` their mean, and `d_f`, `d_l`
/// the distances from the extreme points of the reference front `Z` (smallest
/// and largest first objective) to the first and last points of `A`.
/// 0 for an evenly spread set that reaches both extremes.
///
/// ```
/// use loft_indicators::deb_spread;
/// let z = [0.0, 1.0, 1.0, 0.0];
/// let even = [0.0, 1.0, 0.5, 0.5, 1.0, 0.0];
/// assert_eq!(deb_spread(&even, &z, 2)?, 0.0);
/// # Ok::<(), loft_indicators::IndicatorError>(())
/// ```
///
/// # Errors
/// Input errors as [`hypervolume`](crate::hypervolume);
/// [`IndicatorError::UnsupportedObjectives`] unless `objectives == 2`;
/// [`IndicatorError::EmptySet`]; [`IndicatorError::TooFewPoints`] if `A` has
/// fewer than 2 points. If every term is 0 (all of `A` on one extreme point
/// of `Z`), Δ is 0. Distances whose squares leave the normal range are
/// scaled (Δ is a ratio of distances, so it is always representable).
pub fn deb_spread(
    approximation: &[f64],
    reference_front: &[f64],
    objectives: usize,
) -> Result<f64> {
    let (n, _) = check_pair(approximation, reference_front, objectives, "spread")?;
    if objectives != 2 {
        return Err(IndicatorError::UnsupportedObjectives {
            what: "Deb's spread",
            supported: "exactly 2",
            objectives,
        });
    }
    if n < 2 {
        return Err(IndicatorError::TooFewPoints {
            indicator: "spread",
            needed: 2,
            got: n,
        });
    }
    let lexicographic = |a: &[f64], b: &[f64]| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1]));
    let mut a: Vec<&[f64]> = approximation.chunks_exact(2).collect();
    a.sort_by(|x, y| lexicographic(x, y));
    let z_first = reference_front
        .chunks_exact(2)
        .min_by(|x, y| lexicographic(x, y))
        .unwrap_or(&[0.0, 0.0]);
    let z_last = reference_front
        .chunks_exact(2)
        .max_by(|x, y| lexicographic(x, y))
        .unwrap_or(&[0.0, 0.0]);
    plain_spread(&a, z_first, z_last).map_or_else(|| robust_spread(&a, z_first, z_last), Ok)
}

/// Δ from `a` (sorted) and the extremes of `Z`, by the plain computation;
/// `None` where a squared distance is not a normal finite number (nor an
/// exact 0) or a sum overflowed, so that ordinary inputs keep their values
/// to the bit and the others go to [`robust_spread`].
fn plain_spread(a: &[&[f64]], z_first: &[f64], z_last: &[f64]) -> Option<f64> {
    let n = a.len();
    let dist = |p: &[f64], q: &[f64]| {
        let squared = (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2);
        (squared.is_normal() || (squared == 0.0 && p == q)).then(|| squared.sqrt())
    };
    let gaps: Vec<f64> = a
        .windows(2)
        .map(|w| dist(w[0], w[1]))
        .collect::<Option<_>>()?;
    let mean = gaps.iter().sum::<f64>() / gaps.len() as f64;
    let d_f = dist(z_first, a[0])?;
    let d_l = dist(z_last, a[n - 1])?;
    let numerator = d_f + d_l + gaps.iter().map(|d| (d - mean).abs()).sum::<f64>();
    let denominator = d_f + d_l + (n - 1) as f64 * mean;
    if !(numerator.is_finite() && denominator.is_finite()) {
        return None;
    }
    Some(if denominator == 0.0 {
        0.0
    } else {
        numerator / denominator
    })
}

/// Δ without overflow or harmful underflow: the distances as [`Wide`]
/// numbers (scaled as by `hypot`), divided by the largest of them (Δ does
/// not change when every distance is scaled by one factor).
fn robust_spread(a: &[&[f64]], z_first: &[f64], z_last: &[f64]) -> Result<f64> {
    let n = a.len();
    let dist = |p: &[f64], q: &[f64]| wide_norm::<false>(p, q, |x, y| x - y);
    let gaps: Vec<Wide> = a.windows(2).map(|w| dist(w[0], w[1])).collect();
    let (d_f, d_l) = (dist(z_first, a[0]), dist(z_last, a[n - 1]));
    let largest = gaps.iter().copied().fold(d_f.max(d_l), Wide::max);
    if largest.is_zero() {
        return Ok(0.0);
    }
    // The denominator is at least the largest distance (1 after scaling):
    // the scaled distances that underflow do not matter.
    let gaps: Vec<f64> = gaps.iter().map(|d| d.ratio(largest)).collect();
    let (d_f, d_l) = (d_f.ratio(largest), d_l.ratio(largest));
    let mean = gaps.iter().sum::<f64>() / gaps.len() as f64;
    let numerator = d_f + d_l + gaps.iter().map(|d| (d - mean).abs()).sum::<f64>();
    let denominator = d_f + d_l + (n - 1) as f64 * mean;
    Ok(numerator / denominator)
}
