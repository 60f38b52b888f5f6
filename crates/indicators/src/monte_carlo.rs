//! A Monte-Carlo estimate of the hypervolume, with a standard error: the
//! explicit alternative to the exact hypervolume where that is too costly
//! (many objectives).

use loft_core::seeding::rng_from_seed;
use rand::RngCore;

use crate::error::{IndicatorError, Result};
use crate::hypervolume::{check_input, scaled_boxes, HypervolumeAlgorithm};
use crate::wide::ldexp;

/// The largest sample count [`hypervolume_monte_carlo`] accepts: `2^32`
/// (about 4.3e9; the count stays exact in an `f64`, and the standard error
/// at that count is below `2^-17` of the sampled box's volume).
pub const MONTE_CARLO_MAX_SAMPLES: u64 = 1 << 32;

/// A hypervolume estimate from [`hypervolume_monte_carlo`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HypervolumeEstimate {
    /// The estimate `V · h / S`: `h` of the `S` samples drawn uniformly in
    /// the box of volume `V` were dominated.
    pub value: f64,
    /// The binomial standard error `V · sqrt(f (1 − f) / S)`, `f = h / S`.
    /// It is 0 when every sample or none was dominated, which for few
    /// samples says little.
    pub standard_error: f64,
    /// The number of samples `S`.
    pub samples: u64,
    /// The number `h` of samples dominated.
    pub hits: u64,
    /// The volume `V` of the sampled box: from the reference point to the
    /// best value of each objective among the points strictly better than
    /// it (the dominated region lies inside).
    pub box_volume: f64,
}

/// A Monte-Carlo estimate of [`hypervolume`](crate::hypervolume) with its
/// standard error: `samples` points drawn uniformly in the box spanned by the
/// reference point and the best value of each objective (among the points
/// strictly better than the reference in every objective), counted as
/// dominated if some point is better or equal in every objective.
///
/// Deterministic: a function of the input, `samples` and `seed` only, drawn
/// from loft's named portable generator
/// (`loft_core::seeding::rng_from_seed(seed)`, PCG-64 MCG), the uniform
/// coordinates built from its 64-bit outputs by this function itself
/// (`(x >> 11) · 2^-53`), so no library default can change a result.
///
/// Cost O(samples · N · M) time and O(N M) memory, linear in the number of
/// objectives M where the exact hypervolume is exponential. The error
/// shrinks as `1 / sqrt(samples)`; the estimate is unbiased.
///
/// Coordinates near `±f64::MAX` or tiny ones are handled as by the exact
/// [`hypervolume`](crate::hypervolume) (per-objective power-of-two units).
///
/// ```
/// use loft_indicators::{hypervolume, hypervolume_monte_carlo};
/// let front = [0.0, 1.0, 0.5, 0.5, 1.0, 0.0];
/// let exact = hypervolume(&front, 2, &[2.0, 2.0])?; // 3.25
/// let mc = hypervolume_monte_carlo(&front, 2, &[2.0, 2.0], 100_000, 7)?;
/// assert!((mc.value - exact).abs() < 4.0 * mc.standard_error);
/// assert_eq!(mc, hypervolume_monte_carlo(&front, 2, &[2.0, 2.0], 100_000, 7)?);
/// assert_eq!(mc.box_volume, 4.0);
/// # Ok::<(), loft_indicators::IndicatorError>(())
/// ```
///
/// # Errors
/// The input errors of [`hypervolume`](crate::hypervolume);
/// [`IndicatorError::InvalidSamples`] unless `1 <= samples <=`
/// [`MONTE_CARLO_MAX_SAMPLES`]; [`IndicatorError::NotRepresentable`] if the
/// estimate or the box volume exceeds `f64::MAX`.
pub fn hypervolume_monte_carlo(
    points: &[f64],
    objectives: usize,
    reference: &[f64],
    samples: u64,
    seed: u64,
) -> Result<HypervolumeEstimate> {
    if !(1..=MONTE_CARLO_MAX_SAMPLES).contains(&samples) {
        return Err(IndicatorError::InvalidSamples {
            samples,
            max: MONTE_CARLO_MAX_SAMPLES,
        });
    }
    check_input(points, objectives, reference, HypervolumeAlgorithm::Auto)?;
    let m = objectives;
    // Boxes [0, q] in maximisation space, each objective's largest extent
    // in [1, 2): the sampled box is [0, largest] per objective.
    let (mut boxes, exponent) = scaled_boxes(points, reference);
    if boxes.is_empty() {
        return Ok(HypervolumeEstimate {
            value: 0.0,
            standard_error: 0.0,
            samples,
            hits: 0,
            box_volume: 0.0,
        });
    }
    let extent: Vec<f64> = (0..m)
        .map(|k| boxes.iter().skip(k).step_by(m).copied().fold(0.0, f64::max))
        .collect();
    sort_by_volume(&mut boxes, m);
    let mut rng = rng_from_seed(seed);
    let mut sample = vec![0.0; m];
    let mut hits = 0u64;
    for _ in 0..samples {
        for (x, &e) in sample.iter_mut().zip(&extent) {
            *x = unit(rng.next_u64()) * e;
        }
        let covered = boxes
            .chunks_exact(m)
            .any(|b| b.iter().zip(&sample).all(|(bk, xk)| xk <= bk));
        hits += u64::from(covered);
    }
    // In the scaled units the box volume is below 2^M; back by 2^E.
    let unit_volume: f64 = extent.iter().product();
    let f = hits as f64 / samples as f64;
    let error = (f * (1.0 - f) / samples as f64).sqrt();
    let e = exponent.clamp(i64::from(i32::MIN), i64::from(i32::MAX)) as i32;
    let box_volume = ldexp(unit_volume, e);
    let value = ldexp(unit_volume * f, e);
    let standard_error = ldexp(unit_volume * error, e);
    if !(box_volume.is_finite() && value.is_finite() && standard_error.is_finite()) {
        return Err(IndicatorError::NotRepresentable {
            indicator: "Monte-Carlo hypervolume",
        });
    }
    Ok(HypervolumeEstimate {
        value,
        standard_error,
        samples,
        hits,
        box_volume,
    })
}

/// A uniform number in `[0, 1)` from 64 random bits: the top 53 bits as a
/// multiple of `2^-53` (every such multiple equally likely).
#[inline]
fn unit(bits: u64) -> f64 {
    (bits >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// Orders the boxes (rows of `m`) by volume, largest first (ties by their
/// order before), so that a covered sample finds its box early.
fn sort_by_volume(boxes: &mut Vec<f64>, m: usize) {
    let mut rows: Vec<(f64, usize)> = boxes
        .chunks_exact(m)
        .enumerate()
        .map(|(i, b)| (b.iter().product(), i))
        .collect();
    rows.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
    let sorted: Vec<f64> = rows
        .iter()
        .flat_map(|&(_, i)| boxes[i * m..(i + 1) * m].iter().copied())
        .collect();
    *boxes = sorted;
}
