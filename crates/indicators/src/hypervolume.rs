//! The hypervolume indicator (all objectives minimised, explicit reference point).

use crate::error::{IndicatorError, Result};
use crate::input::{check_points, check_reference};
use crate::wide::{frexp, ldexp};
use crate::{
    hv2d::hv2d,
    hv3d::hv3d,
    hv4d::hv4d,
    wfg::{wfg, wfg_bounded},
};

/// Which exact hypervolume algorithm to use. Every choice gives the same value
/// (up to floating-point rounding); they differ in speed and in the numbers of
/// objectives they accept.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum HypervolumeAlgorithm {
    /// The fastest exact algorithm for the number of objectives: a sort for 1,
    /// [`Sweep2d`](Self::Sweep2d) for 2, [`Sweep3d`](Self::Sweep3d) for 3,
    /// [`Sweep4d`](Self::Sweep4d) for 4 and [`WfgBounded`](Self::WfgBounded)
    /// for 5 or more. The default.
    #[default]
    Auto,
    /// 2-D sort and sweep, O(n log n). Only for 2 objectives.
    Sweep2d,
    /// 3-D dimension sweep of Beume et al. (2009), O(n log n). Only for 3 objectives.
    Sweep3d,
    /// 4-D dimension sweep with incremental 3-D contributions (the scheme of
    /// HV4D/HV4D+, Guerreiro & Fonseca), O(n² log n) worst case. Only for 4 objectives.
    Sweep4d,
    /// WFG (While, Bradstreet & Barone 2012) with slicing, recursing down to the
    /// 2-D sweep: the plain general algorithm, any number of objectives >= 2.
    Wfg,
    /// WFG recursing down to the 4-D sweep (or to the input's own sweep if it
    /// has fewer objectives): any number of objectives >= 2.
    WfgSweepBase,
    /// WFG with bounded exclusive volumes, recursing down to the 4-D sweep:
    /// each point's limit set is first cut down by its slabs (limit boxes
    /// clipped in every coordinate but one, which shrink the box to be
    /// measured) and by its boxes clipped in all coordinates but two (2-D
    /// staircases that contain most of the rest), so the 4-D sweep sees a small
    /// fraction of WFG's limit set (on 5-D fronts, under 1/5). Any number of objectives >= 2;
    /// the fastest for 5 or more.
    WfgBounded,
}

/// Hypervolume of `points` (row-major, `objectives` per row, all minimised)
/// with respect to `reference`: the Lebesgue measure of
/// `⋃_p [p_1, r_1] × … × [p_m, r_m]` over the points `p` that are strictly
/// better than `r` in every objective (the others contribute nothing).
///
/// Exact, with the fastest algorithm for the number of objectives
/// ([`HypervolumeAlgorithm::Auto`]; see [`hypervolume_with`]). Duplicated and
/// dominated points are allowed and change nothing. The hypervolume of an
/// empty set, or of a set that nothing improves on the reference point, is 0.
///
/// **Cost.** O(N log N) for up to 3 objectives and O(N² log N) for 4, but
/// exponential in the number of objectives M beyond: on hard (mutually
/// non-dominated) fronts the time grows roughly as `N^((M−1)/2)`, so
/// 15 objectives × 100 points takes hours. [`hypervolume_work`] estimates
/// the work; [`hypervolume_limited`] refuses inputs above a limit, and
/// [`hypervolume_monte_carlo`](crate::hypervolume_monte_carlo) estimates the
/// value with an error bar at a cost linear in M and N.
///
/// **Range.** Values beyond `f64::MAX` are an error, not `inf`; coordinates
/// near `±f64::MAX` and tiny boxes (whose products leave the normal range)
/// are computed in per-objective power-of-two scales (an exact change of
/// units, the volume scaling by their product), which only differs from the
/// plain computation where that one overflowed or underflowed.
///
/// Source: Zitzler & Thiele 1998 (the "S metric"); spec §7.1.
///
/// ```
/// use loft_indicators::hypervolume;
/// let front = [0.0, 1.0, 0.5, 0.5, 1.0, 0.0];
/// assert_eq!(hypervolume(&front, 2, &[2.0, 2.0])?, 3.25);
/// let front3 = [1.0, 0.0, 1.0, 1.0, 1.0, 0.0, -1.0, 2.0, 2.0];
/// assert_eq!(hypervolume(&front3, 3, &[5.0, 5.0, 5.0])?, 114.0);
/// assert_eq!(hypervolume(&[], 2, &[1.0, 1.0])?, 0.0);
/// // 1e200 × 1e200 exceeds f64::MAX: an error, not inf.
/// assert!(hypervolume(&[0.0, 0.0], 2, &[1e200, 1e200]).is_err());
/// // The intermediate 1e-200 · 1e-200 underflows, the volume does not.
/// let v = hypervolume(&[0.0, 0.0, 0.0], 3, &[1e-200, 1e-200, 1e300])?;
/// assert!((v / 1e-100 - 1.0).abs() < 1e-12);
/// # Ok::<(), loft_indicators::IndicatorError>(())
/// ```
///
/// # Errors
/// [`IndicatorError::NoObjectives`], [`IndicatorError::RaggedInput`],
/// [`IndicatorError::NonFinite`] (naming row and column),
/// [`IndicatorError::ReferenceLength`] or [`IndicatorError::NonFiniteReference`];
/// [`IndicatorError::NotRepresentable`] if the volume exceeds `f64::MAX`;
/// [`IndicatorError::TooManyPoints`] above `u32::MAX` points inside the
/// reference box (the sweeps index points with 32 bits).
pub fn hypervolume(points: &[f64], objectives: usize, reference: &[f64]) -> Result<f64> {
    hypervolume_with(points, objectives, reference, HypervolumeAlgorithm::Auto)
}

/// [`hypervolume`] with an explicit choice of algorithm.
///
/// ```
/// use loft_indicators::{hypervolume_with, HypervolumeAlgorithm};
/// let front = [1.0, 0.0, 1.0, 1.0, 1.0, 0.0, -1.0, 2.0, 2.0];
/// let r = [5.0, 5.0, 5.0];
/// let sweep = hypervolume_with(&front, 3, &r, HypervolumeAlgorithm::Sweep3d)?;
/// let wfg = hypervolume_with(&front, 3, &r, HypervolumeAlgorithm::Wfg)?;
/// assert_eq!((sweep, wfg), (114.0, 114.0));
/// # Ok::<(), loft_indicators::IndicatorError>(())
/// ```
///
/// # Errors
/// As [`hypervolume`], plus [`IndicatorError::UnsupportedObjectives`] if the
/// algorithm does not handle this number of objectives (e.g. `Sweep3d` on 2).
pub fn hypervolume_with(
    points: &[f64],
    objectives: usize,
    reference: &[f64],
    algorithm: HypervolumeAlgorithm,
) -> Result<f64> {
    check_input(points, objectives, reference, algorithm)?;
    exact(points, reference, algorithm)
}

/// The work limit of [`hypervolume_limited`] that the CLI uses by default:
/// `1e9` units of [`hypervolume_work`], about 10 s on one core of the
/// project's machine for the hardest fronts (points on a sphere), far less
/// on typical ones. It admits up to ~40 million points in 2 or 3
/// objectives, ~31,000 in 4 or 5, ~4,000 in 6, ~370 in 8, 100 in 10 and 25
/// in 15 objectives.
pub const HYPERVOLUME_WORK_LIMIT: f64 = 1e9;

/// An estimate of the work of the exact [`hypervolume`] of `points` mutually
/// non-dominated points in `objectives` objectives, in units of roughly
/// 1–10 ns on the project's machine (calibrated on points on a sphere, the
/// hard case; fronts with many dominated points cost much less):
///
/// | objectives M | work |
/// |---|---|
/// | 1 | N |
/// | 2, 3 | N log2 N |
/// | 4 | N² |
/// | ≥ 5 | min(N^((M−1)/2), M · 2^N) |
///
/// The bound for 5 or more objectives follows the measured growth of WFG
/// with bounding (this crate's algorithm) on such fronts: about
/// `N^((M−1)/2)` in N, and about `M · 2^N` for few points in many
/// objectives. The estimate is monotone in N and M and saturates at
/// `f64::INFINITY`.
///
/// ```
/// use loft_indicators::{hypervolume_work, HYPERVOLUME_WORK_LIMIT};
/// assert!(hypervolume_work(100_000, 2) < HYPERVOLUME_WORK_LIMIT);
/// assert!(hypervolume_work(1_000, 5) < HYPERVOLUME_WORK_LIMIT);
/// assert!(hypervolume_work(100, 15) > HYPERVOLUME_WORK_LIMIT); // the 60 s case
/// assert_eq!(hypervolume_work(0, 15), 0.0);
/// ```
pub fn hypervolume_work(points: usize, objectives: usize) -> f64 {
    let n = points as f64;
    match (points, objectives) {
        (0, _) | (_, 0) => 0.0,
        (_, 1) => n,
        (_, 2 | 3) => n * n.log2().max(1.0),
        (_, 4) => n * n,
        (_, m) => {
            let m = m as f64;
            let slicing = n.powf((m - 1.0) / 2.0);
            let inclusion_exclusion = m * 2f64.powf(n);
            slicing.min(inclusion_exclusion)
        }
    }
}

/// The exact [`hypervolume`], refused with [`IndicatorError::TooCostly`]
/// when [`hypervolume_work`] of the input exceeds `work_limit` (pass
/// [`HYPERVOLUME_WORK_LIMIT`] for the documented default, `f64::INFINITY`
/// for no limit). N is the number of points strictly better than the
/// reference point in every objective (the others cost nothing). Everything
/// is checked, in O(N M), before any volume is computed.
///
/// ```
/// use loft_indicators::{hypervolume_limited, IndicatorError, HYPERVOLUME_WORK_LIMIT};
/// let front = [0.0, 1.0, 0.5, 0.5, 1.0, 0.0];
/// assert_eq!(hypervolume_limited(&front, 2, &[2.0, 2.0], HYPERVOLUME_WORK_LIMIT)?, 3.25);
/// // 100 points in 15 objectives: refused at once, with M, N and the limit.
/// let many = vec![0.5; 15 * 100];
/// let err = hypervolume_limited(&many, 15, &[1.0; 15], HYPERVOLUME_WORK_LIMIT).unwrap_err();
/// assert!(matches!(err, IndicatorError::TooCostly { objectives: 15, points: 100, .. }));
/// # Ok::<(), IndicatorError>(())
/// ```
///
/// # Errors
/// As [`hypervolume`]; [`IndicatorError::InvalidWorkLimit`] for a NaN or
/// non-positive limit; [`IndicatorError::TooCostly`] naming M, N, the
/// estimated work and the limit.
pub fn hypervolume_limited(
    points: &[f64],
    objectives: usize,
    reference: &[f64],
    work_limit: f64,
) -> Result<f64> {
    if work_limit.is_nan() || work_limit <= 0.0 {
        return Err(IndicatorError::InvalidWorkLimit { limit: work_limit });
    }
    check_input(points, objectives, reference, HypervolumeAlgorithm::Auto)?;
    let inside = points
        .chunks_exact(objectives)
        .filter(|p| p.iter().zip(reference).all(|(a, r)| a < r))
        .count();
    let work = hypervolume_work(inside, objectives);
    if work > work_limit {
        return Err(IndicatorError::TooCostly {
            objectives,
            points: inside,
            work,
            limit: work_limit,
        });
    }
    exact(points, reference, HypervolumeAlgorithm::Auto)
}

/// The input checks of [`hypervolume_with`].
pub(crate) fn check_input(
    points: &[f64],
    objectives: usize,
    reference: &[f64],
    algorithm: HypervolumeAlgorithm,
) -> Result<()> {
    check_points(points, objectives, "points")?;
    check_reference(reference, objectives)?;
    let supported = match algorithm {
        HypervolumeAlgorithm::Auto => None,
        HypervolumeAlgorithm::Sweep2d => (objectives != 2).then_some(("Sweep2d", "exactly 2")),
        HypervolumeAlgorithm::Sweep3d => (objectives != 3).then_some(("Sweep3d", "exactly 3")),
        HypervolumeAlgorithm::Sweep4d => (objectives != 4).then_some(("Sweep4d", "exactly 4")),
        HypervolumeAlgorithm::Wfg
        | HypervolumeAlgorithm::WfgSweepBase
        | HypervolumeAlgorithm::WfgBounded => (objectives < 2).then_some(("WFG", "2 or more")),
    };
    if let Some((what, supported)) = supported {
        return Err(IndicatorError::UnsupportedObjectives {
            what,
            supported,
            objectives,
        });
    }
    Ok(())
}

/// The exact hypervolume of checked input: the plain computation on the
/// boxes of [`to_maximisation_space`] where all of it stays in the normal
/// range, else [`scaled`].
fn exact(points: &[f64], reference: &[f64], algorithm: HypervolumeAlgorithm) -> Result<f64> {
    let objectives = reference.len();
    let (q, smallest, largest) = to_maximisation_space(points, reference);
    if q.is_empty() {
        return Ok(0.0);
    }
    let n = q.len() / objectives;
    if n > u32::MAX as usize {
        return Err(IndicatorError::TooManyPoints {
            indicator: "hypervolume",
            points: n,
            max: u32::MAX as usize,
        });
    }
    // With every coordinate in [2^-L, 2^L], L = 1000 / M, no product of M
    // coordinates leaves the normal range, and a normal result shows that
    // the sums and differences did not either (the volume is at least that
    // of each box). Anything else is measured in scaled units.
    let l = 1000 / objectives.min(1000) as i32;
    let (low, high) = (ldexp(1.0, -l), ldexp(1.0, l));
    if (low..=high).contains(&smallest) && (low..=high).contains(&largest) {
        let volume = compute(&q, objectives, algorithm);
        if volume.is_normal() {
            return Ok(volume);
        }
    }
    scaled(points, reference, algorithm)
}

/// The hypervolume in per-objective power-of-two units: every coordinate of
/// objective `k` is divided by `2^e_k`, the power of two that brings the
/// objective's largest coordinate into `[1, 2)` (exact, but for coordinates
/// that become subnormal: those boxes are below `2^-1022` of the largest in
/// that objective), the volume computed there and multiplied by
/// `2^(Σ e_k)`. In an objective where some `r_k − p_k` overflows (values of
/// opposite signs near `±f64::MAX`) every coordinate is `r_k/2 − p_k/2`,
/// with one more factor 2.
fn scaled(points: &[f64], reference: &[f64], algorithm: HypervolumeAlgorithm) -> Result<f64> {
    let m = reference.len();
    let (kept, exponent) = scaled_boxes(points, reference);
    if kept.is_empty() {
        return Ok(0.0);
    }
    let volume = compute(&kept, m, algorithm);
    let e = exponent.clamp(i64::from(i32::MIN), i64::from(i32::MAX)) as i32;
    let value = ldexp(volume, e);
    if value.is_finite() {
        Ok(value)
    } else {
        Err(IndicatorError::NotRepresentable {
            indicator: "hypervolume",
        })
    }
}

/// The boxes of the points strictly better than `reference` in the units of
/// [`scaled`]: the coordinates (each objective's largest in `[1, 2)`, boxes
/// with an extent that underflowed to 0 left out) and the exponent `E` of
/// the unit volume (a volume `v` in these units is `v · 2^E`).
pub(crate) fn scaled_boxes(points: &[f64], reference: &[f64]) -> (Vec<f64>, i64) {
    let m = reference.len();
    let inside = || {
        points
            .chunks_exact(m)
            .filter(|p| p.iter().zip(reference).all(|(a, r)| a < r))
    };
    let halve: Vec<bool> = (0..m)
        .map(|k| inside().any(|p| (reference[k] - p[k]).is_infinite()))
        .collect();
    let mut q: Vec<f64> =
        inside()
            .flat_map(|p| {
                p.iter().zip(reference).zip(&halve).map(|((a, r), &half)| {
                    if half {
                        r * 0.5 - a * 0.5
                    } else {
                        r - a
                    }
                })
            })
            .collect();
    let mut exponent: i64 = halve.iter().map(|&h| i64::from(h)).sum();
    for k in 0..m {
        let largest = q.iter().skip(k).step_by(m).copied().fold(0.0, f64::max);
        let e = frexp(largest).1 - 1;
        exponent += i64::from(e);
        for c in q.iter_mut().skip(k).step_by(m) {
            *c = ldexp(*c, -e);
        }
    }
    let mut kept = Vec::with_capacity(q.len());
    for p in q.chunks_exact(m) {
        if p.iter().all(|&c| c > 0.0) {
            kept.extend_from_slice(p);
        }
    }
    (kept, exponent)
}

/// The volume of the boxes `q` by `algorithm` (checked against the number of
/// objectives by the caller).
fn compute(q: &[f64], objectives: usize, algorithm: HypervolumeAlgorithm) -> f64 {
    match (algorithm, objectives) {
        (_, 1) => q.iter().copied().fold(0.0, f64::max),
        (HypervolumeAlgorithm::Wfg, d) => wfg(q, d, 2),
        (HypervolumeAlgorithm::WfgSweepBase, d) => wfg(q, d, 4),
        (HypervolumeAlgorithm::Auto | HypervolumeAlgorithm::Sweep2d, 2) => hv2d(q),
        (HypervolumeAlgorithm::Auto | HypervolumeAlgorithm::Sweep3d, 3) => hv3d(q),
        (HypervolumeAlgorithm::Auto | HypervolumeAlgorithm::Sweep4d, 4) => hv4d(q),
        (_, d) => wfg_bounded(q, d),
    }
}

/// `r - p` for every point strictly better than `r` in every objective: all
/// algorithms work on the union of boxes anchored at the origin, `[0, r - p]`.
/// (A difference beyond `f64::MAX` is `inf` here; [`exact`] then takes the
/// [`scaled`] path.)
pub(crate) fn to_maximisation_space(points: &[f64], reference: &[f64]) -> (Vec<f64>, f64, f64) {
    let m = reference.len();
    let mut q = Vec::with_capacity(points.len());
    // The smallest and largest coordinate come with the pass: a second pass
    // over the boxes, for the range check of `exact`, measured 25 % of a 2-D
    // hypervolume of 100,000 points.
    let (mut smallest, mut largest) = (f64::INFINITY, 0.0f64);
    for p in points.chunks_exact(m) {
        if p.iter().zip(reference).all(|(a, r)| a < r) {
            q.extend(p.iter().zip(reference).map(|(a, r)| {
                let c = r - a;
                // Not `f64::min`/`max`: the values are not NaN (checked), and
                // the comparisons are cheaper than their NaN handling.
                if c < smallest {
                    smallest = c;
                }
                if c > largest {
                    largest = c;
                }
                c
            }));
        }
    }
    (q, smallest, largest)
}
