//! Schott's spacing.

use crate::error::{IndicatorError, Result};
use crate::input::check_points;
use crate::wide::{wide_norm, Wide};

/// The distance between neighbours used by [`spacing_with`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum SpacingDistance {
    /// `Σ_k |f_k^i − f_k^j|`, Schott's original (1995). The default.
    #[default]
    Manhattan,
    /// The Euclidean distance, as some libraries use.
    Euclidean,
}

/// Schott's spacing SP = `sqrt( (1/(n−1)) Σ_i (d̄ − d_i)² )` with
/// `d_i = min_{j≠i} Σ_k |f_k^i − f_k^j|` and `d̄` their mean (Schott 1995,
/// MSc thesis, MIT; spec §7.2). 0 means evenly spaced. Needs no reference front.
///
/// ```
/// use loft_indicators::spacing;
/// let front = [0.0, 1.0, 0.2, 0.7, 0.5, 0.4, 0.6, 0.35, 1.0, 0.0];
/// assert!((spacing(&front, 2)? - 0.2583602137).abs() < 1e-10);
/// # Ok::<(), loft_indicators::IndicatorError>(())
/// ```
///
/// # Errors
/// Input errors as [`hypervolume`](crate::hypervolume);
/// [`IndicatorError::TooFewPoints`] with fewer than 2 points (the `1/(n−1)`
/// and the nearest neighbour are undefined);
/// [`IndicatorError::NotRepresentable`] if the value exceeds `f64::MAX`.
/// Distances whose squares or sums leave the normal range are scaled (as
/// by `hypot`), so there is no overflow or underflow short of that.
pub fn spacing(points: &[f64], objectives: usize) -> Result<f64> {
    spacing_with(points, objectives, SpacingDistance::Manhattan)
}

/// [`spacing`] with a choice of neighbour distance.
///
/// # Errors
/// As [`spacing`].
pub fn spacing_with(points: &[f64], objectives: usize, distance: SpacingDistance) -> Result<f64> {
    let n = check_points(points, objectives, "points")?;
    if n < 2 {
        return Err(IndicatorError::TooFewPoints {
            indicator: "spacing",
            needed: 2,
            got: n,
        });
    }
    match plain_spacing(points, objectives, distance) {
        Some(value) => Ok(value),
        None => robust_spacing(points, objectives, distance),
    }
}

/// The component `|x − y|` of both neighbour distances.
#[inline]
fn gap(x: f64, y: f64) -> f64 {
    (x - y).abs()
}

/// The nearest neighbour's distance (Manhattan) or squared distance
/// (Euclidean) of point `i`, by the plain computation.
fn plain_nearest(points: &[f64], m: usize, i: usize, distance: SpacingDistance) -> f64 {
    let a = &points[i * m..(i + 1) * m];
    let others = points
        .chunks_exact(m)
        .enumerate()
        .filter(|&(j, _)| j != i)
        .map(|(_, b)| b);
    match distance {
        SpacingDistance::Manhattan => others
            .map(|b| a.iter().zip(b).map(|(x, y)| (x - y).abs()).sum::<f64>())
            .fold(f64::INFINITY, f64::min),
        // The smallest square, rooted once: `sqrt` is monotone and correctly
        // rounded, so this is the smallest rooted distance to the bit.
        SpacingDistance::Euclidean => others
            .map(|b| a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum::<f64>())
            .fold(f64::INFINITY, f64::min),
    }
}

/// Whether point `i` has an exact duplicate.
fn has_duplicate(points: &[f64], m: usize, i: usize) -> bool {
    let a = &points[i * m..(i + 1) * m];
    points
        .chunks_exact(m)
        .enumerate()
        .any(|(j, b)| j != i && a == b)
}

/// Spacing by the plain computation, or `None` where an intermediate value
/// under- or overflowed (then [`robust_spacing`] takes over; ordinary inputs
/// never get there, so their values are unchanged to the bit).
fn plain_spacing(points: &[f64], m: usize, distance: SpacingDistance) -> Option<f64> {
    let n = points.len() / m;
    let mut nearest = Vec::with_capacity(n);
    for i in 0..n {
        let d = plain_nearest(points, m, i, distance);
        let d = match distance {
            // Differences of finite values are exact when subnormal: only
            // an overflow can spoil a Manhattan distance.
            SpacingDistance::Manhattan if d.is_finite() => d,
            SpacingDistance::Euclidean
                if d.is_normal() || (d == 0.0 && has_duplicate(points, m, i)) =>
            {
                d.sqrt()
            }
            _ => return None,
        };
        nearest.push(d);
    }
    let mean = nearest.iter().sum::<f64>() / n as f64;
    let var = nearest.iter().map(|d| (mean - d) * (mean - d)).sum::<f64>() / (n - 1) as f64;
    let accurate = if var == 0.0 {
        nearest.iter().all(|&d| mean - d == 0.0)
    } else {
        var.is_normal()
    };
    accurate.then(|| var.sqrt())
}

/// Spacing without overflow or harmful underflow: neighbour distances as
/// [`Wide`] numbers (scaled as by `hypot` where the plain ones are not
/// accurate), then the standard deviation of the distances divided by the
/// largest, times the largest.
fn robust_spacing(points: &[f64], m: usize, distance: SpacingDistance) -> Result<f64> {
    let n = points.len() / m;
    let nearest: Vec<Wide> = (0..n)
        .map(|i| {
            let d = plain_nearest(points, m, i, distance);
            match distance {
                SpacingDistance::Manhattan if d.is_finite() => return Wide::new(d),
                SpacingDistance::Euclidean if d.is_normal() => return Wide::new(d.sqrt()),
                SpacingDistance::Euclidean if d == 0.0 && has_duplicate(points, m, i) => {
                    return Wide::ZERO
                }
                _ => {}
            }
            let a = &points[i * m..(i + 1) * m];
            points
                .chunks_exact(m)
                .enumerate()
                .filter(|&(j, _)| j != i)
                .map(|(_, b)| match distance {
                    SpacingDistance::Manhattan => wide_norm::<true>(a, b, gap),
                    SpacingDistance::Euclidean => wide_norm::<false>(a, b, gap),
                })
                .reduce(Wide::min)
                .unwrap_or(Wide::ZERO)
        })
        .collect();
    let largest = nearest.iter().copied().fold(Wide::ZERO, Wide::max);
    if largest.is_zero() {
        return Ok(0.0);
    }
    // Distances over the largest are in [0, 1]; their mean is at least 1/n,
    // so a deviation is 0 or far above the underflow threshold.
    let scaled: Vec<f64> = nearest.iter().map(|d| d.ratio(largest)).collect();
    let mean = scaled.iter().sum::<f64>() / n as f64;
    let var = scaled.iter().map(|d| (mean - d) * (mean - d)).sum::<f64>() / (n - 1) as f64;
    let value = largest.mul(var.sqrt()).to_f64();
    if value.is_finite() {
        Ok(value)
    } else {
        Err(IndicatorError::NotRepresentable {
            indicator: "spacing",
        })
    }
}
