//! Distance-based indicators: GD, IGD, GD+ and IGD+ (spec §7.2).
//!
//! `A` is the approximation (the set being judged), `Z` a sample of the
//! reference (true) front. All are minimised ("smaller is better") and use the
//! Euclidean distance. Cost O(|A| |Z| m), no allocation; the nearest point is
//! found on squared distances and only its distance is rooted (`sqrt` is
//! monotone and correctly rounded, so the result is the same to the bit).
//!
//! No overflow or underflow: where a squared distance, a power or a sum
//! leaves the normal range (coordinates near `1e±154` and beyond), the
//! indicator is recomputed with scaled distances (as `hypot` does) and a
//! scaled mean, so e.g. the IGD of `{(1e200, 1e200)}` against
//! `{(3e200, 3e200)}` is `2.83e200` and distances of `1e-200` are not `0`.
//! A value beyond `f64::MAX` is [`IndicatorError::NotRepresentable`], never
//! `inf`. Ordinary inputs take the plain path only (no extra allocation).

use crate::error::{IndicatorError, Result};
use crate::input::check_points;
use crate::wide::{wide_norm, Wide};

/// How GD_p averages the distances (spec §7.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum GdVariant {
    /// `( (1/|A|) Σ_a d_a^p )^{1/p}`: the power mean, as in moocore and
    /// pymoo, so that GD_1 is the mean distance. The default.
    #[default]
    PowerMean,
    /// Van Veldhuizen's original `( Σ_a d_a^p )^{1/p} / |A|` (1999, with p = 2),
    /// which shrinks with the size of `A` for a fixed quality.
    VanVeldhuizen,
}

/// Parameters of [`gd_with`] / [`igd_with`]: the power `p` and the averaging.
///
/// Unchecked builder; [`DistanceParams::check`] (called by the indicator
/// functions) rejects a non-finite or non-positive `p`.
///
/// ```
/// use loft_indicators::{gd_with, DistanceParams, GdVariant};
/// let a = [0.0, 2.0];
/// let z = [0.0, 0.0];
/// let params = DistanceParams::new().power(2.0).variant(GdVariant::VanVeldhuizen);
/// // distances to the nearest z: 0 and 2
/// assert_eq!(gd_with(&a, &z, 1, params)?, 1.0); // sqrt(0² + 2²) / 2
/// assert_eq!(gd_with(&a, &z, 1, DistanceParams::new())?, 1.0); // (0 + 2) / 2
/// # Ok::<(), loft_indicators::IndicatorError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DistanceParams {
    power: f64,
    variant: GdVariant,
}

impl Default for DistanceParams {
    fn default() -> Self {
        Self::new()
    }
}

impl DistanceParams {
    /// Defaults: `p = 1`, [`GdVariant::PowerMean`].
    pub fn new() -> Self {
        Self {
            power: 1.0,
            variant: GdVariant::PowerMean,
        }
    }

    /// Sets the power `p` (must be finite and > 0).
    pub fn power(mut self, power: f64) -> Self {
        self.power = power;
        self
    }

    /// Sets the averaging.
    pub fn variant(mut self, variant: GdVariant) -> Self {
        self.variant = variant;
        self
    }

    /// The power `p`.
    pub fn get_power(&self) -> f64 {
        self.power
    }

    /// The averaging.
    pub fn get_variant(&self) -> GdVariant {
        self.variant
    }

    /// The parameters if valid.
    ///
    /// # Errors
    /// [`IndicatorError::InvalidPower`] if `p` is not finite or not > 0.
    pub fn check(self) -> Result<Self> {
        if self.power.is_finite() && self.power > 0.0 {
            Ok(self)
        } else {
            Err(IndicatorError::InvalidPower { power: self.power })
        }
    }
}

/// Generational distance GD_1(A, Z) = `(1/|A|) Σ_{a∈A} min_{z∈Z} ‖a − z‖`
/// (Van Veldhuizen & Lamont 1998; the power-mean form of spec §7.2, p = 1).
///
/// ```
/// use loft_indicators::gd;
/// let a = [0.1, 0.9, 0.6, 0.6];
/// let z = [0.0, 1.0, 0.5, 0.5, 1.0, 0.0];
/// assert!((gd(&a, &z, 2)? - 0.1414213562).abs() < 1e-10);
/// # Ok::<(), loft_indicators::IndicatorError>(())
/// ```
///
/// # Errors
/// Input errors as [`hypervolume`](crate::hypervolume); [`IndicatorError::EmptySet`]
/// if `A` or `Z` is empty (GD is a mean over `A` of minima over `Z`);
/// [`IndicatorError::NotRepresentable`] if the value exceeds `f64::MAX`
/// (see [the range guarantee](crate#range)).
pub fn gd(approximation: &[f64], reference_front: &[f64], objectives: usize) -> Result<f64> {
    gd_with(
        approximation,
        reference_front,
        objectives,
        DistanceParams::new(),
    )
}

/// GD_p(A, Z) with the power and averaging of `params`:
/// `( (1/|A|) Σ_a min_z ‖a − z‖^p )^{1/p}` or Van Veldhuizen's
/// `( Σ_a min_z ‖a − z‖^p )^{1/p} / |A|`.
///
/// # Errors
/// As [`gd`], plus [`IndicatorError::InvalidPower`].
pub fn gd_with(
    approximation: &[f64],
    reference_front: &[f64],
    objectives: usize,
    params: DistanceParams,
) -> Result<f64> {
    let params = params.check()?;
    check_pair(approximation, reference_front, objectives, "GD")?;
    power_mean(
        "GD",
        approximation,
        reference_front,
        objectives,
        params,
        squared_euclidean,
        difference,
    )
}

/// Inverted generational distance IGD_1(A, Z) = GD_1(Z, A) =
/// `(1/|Z|) Σ_{z∈Z} min_{a∈A} ‖z − a‖` (Coello & Reyes Sierra 2004; spec §7.2).
///
/// ```
/// use loft_indicators::igd;
/// let a = [0.1, 0.9, 0.6, 0.6];
/// let z = [0.0, 1.0, 0.5, 0.5, 1.0, 0.0];
/// assert!((igd(&a, &z, 2)? - 0.3346509892).abs() < 1e-10);
/// # Ok::<(), loft_indicators::IndicatorError>(())
/// ```
///
/// # Errors
/// As [`gd`].
pub fn igd(approximation: &[f64], reference_front: &[f64], objectives: usize) -> Result<f64> {
    igd_with(
        approximation,
        reference_front,
        objectives,
        DistanceParams::new(),
    )
}

/// IGD_p(A, Z) = GD_p(Z, A) with the power and averaging of `params`
/// (the average is over `Z`).
///
/// # Errors
/// As [`gd_with`].
pub fn igd_with(
    approximation: &[f64],
    reference_front: &[f64],
    objectives: usize,
    params: DistanceParams,
) -> Result<f64> {
    let params = params.check()?;
    check_pair(approximation, reference_front, objectives, "IGD")?;
    power_mean(
        "IGD",
        reference_front,
        approximation,
        objectives,
        params,
        squared_euclidean,
        difference,
    )
}

/// IGD+(A, Z) = `(1/|Z|) Σ_{z∈Z} min_{a∈A} d⁺(z, a)` with
/// `d⁺(z, a) = sqrt( Σ_k max(a_k − z_k, 0)² )`: only the objectives in which
/// `a` is worse than `z` count (Ishibuchi, Masuda, Tanigaki & Nojima, EMO 2015;
/// spec §7.2). Weakly Pareto-compliant; IGD+ <= IGD.
///
/// ```
/// use loft_indicators::igd_plus;
/// let a = [0.1, 0.9, 0.6, 0.6];
/// let z = [0.0, 1.0, 0.5, 0.5, 1.0, 0.0];
/// assert!((igd_plus(&a, &z, 2)? - 0.2804737854).abs() < 1e-10);
/// # Ok::<(), loft_indicators::IndicatorError>(())
/// ```
///
/// # Errors
/// As [`gd`].
pub fn igd_plus(approximation: &[f64], reference_front: &[f64], objectives: usize) -> Result<f64> {
    check_pair(approximation, reference_front, objectives, "IGD+")?;
    // Over z ∈ Z, distance from z to a ∈ A: d⁺(z, a).
    power_mean(
        "IGD+",
        reference_front,
        approximation,
        objectives,
        DistanceParams::new(),
        squared_plus_distance,
        plus_component,
    )
}

/// GD+(A, Z) = `(1/|A|) Σ_{a∈A} min_{z∈Z} d⁺(z, a)`, `d⁺` as in [`igd_plus`]
/// (Ishibuchi et al. 2015; spec §7.2). GD+ <= GD.
///
/// ```
/// use loft_indicators::gd_plus;
/// let a = [0.1, 0.9, 0.6, 0.6];
/// let z = [0.0, 1.0, 0.5, 0.5, 1.0, 0.0];
/// assert!((gd_plus(&a, &z, 2)? - 0.1207106781).abs() < 1e-10);
/// # Ok::<(), loft_indicators::IndicatorError>(())
/// ```
///
/// # Errors
/// As [`gd`].
pub fn gd_plus(approximation: &[f64], reference_front: &[f64], objectives: usize) -> Result<f64> {
    check_pair(approximation, reference_front, objectives, "GD+")?;
    power_mean(
        "GD+",
        approximation,
        reference_front,
        objectives,
        DistanceParams::new(),
        |a, z| squared_plus_distance(z, a),
        |a, z| plus_component(z, a),
    )
}

/// Validates `A` and `Z` and returns their sizes; both must be non-empty.
pub(crate) fn check_pair(
    approximation: &[f64],
    reference_front: &[f64],
    objectives: usize,
    indicator: &'static str,
) -> Result<(usize, usize)> {
    let a = check_points(approximation, objectives, "approximation")?;
    let z = check_points(reference_front, objectives, "reference front")?;
    if a == 0 {
        return Err(IndicatorError::EmptySet {
            indicator,
            which: "approximation",
        });
    }
    if z == 0 {
        return Err(IndicatorError::EmptySet {
            indicator,
            which: "reference front",
        });
    }
    Ok((a, z))
}

/// `( mean or sum over u ∈ U of min_{v∈V} dist(u, v)^p )^{1/p}`, where
/// `squared_dist` gives `dist²` and `component(u_k, v_k)` the components of
/// the vector whose Euclidean norm `dist` is (`squared_dist` is their sum of
/// squares); `U` (`outer`) is non-empty (checked by [`check_pair`]).
///
/// The plain computation runs first, as it always has. Only if one of its
/// values is not a normal finite number where it should be (a squared
/// distance that underflowed or overflowed, a power or a sum that did) is
/// the indicator computed again without overflow ([`robust_power_mean`]), so
/// results in the ordinary range are unchanged to the bit.
///
/// # Errors
/// [`IndicatorError::NotRepresentable`] if the value exceeds `f64::MAX`.
fn power_mean(
    indicator: &'static str,
    outer: &[f64],
    inner: &[f64],
    m: usize,
    params: DistanceParams,
    squared_dist: impl Fn(&[f64], &[f64]) -> f64 + Copy,
    component: impl Fn(f64, f64) -> f64 + Copy,
) -> Result<f64> {
    match plain_power_mean(outer, inner, m, params, squared_dist, component) {
        Some(value) => Ok(value),
        None => robust_power_mean(indicator, outer, inner, m, params, squared_dist, component),
    }
}

/// The plain [`power_mean`], or `None` where an intermediate value under-
/// or overflowed.
fn plain_power_mean(
    outer: &[f64],
    inner: &[f64],
    m: usize,
    params: DistanceParams,
    squared_dist: impl Fn(&[f64], &[f64]) -> f64,
    component: impl Fn(f64, f64) -> f64,
) -> Option<f64> {
    let p = params.power;
    let mut sum = 0.0;
    for u in outer.chunks_exact(m) {
        let squared = inner
            .chunks_exact(m)
            .map(|v| squared_dist(u, v))
            .fold(f64::INFINITY, f64::min);
        // A normal minimum is accurate (a pair that underflowed would be
        // below it, one that overflowed is farther anyway); 0 only if some
        // pair is at distance exactly 0.
        if !(squared.is_normal() || (squared == 0.0 && at_zero(u, inner, m, &component))) {
            return None;
        }
        let nearest = squared.sqrt();
        let term = if p == 1.0 { nearest } else { nearest.powf(p) };
        if !(term.is_normal() || nearest == 0.0) {
            return None;
        }
        sum += term;
    }
    let n = (outer.len() / m) as f64;
    let root = |s: f64| if p == 1.0 { s } else { s.powf(1.0 / p) };
    let value = match params.variant {
        GdVariant::PowerMean => root(sum / n),
        GdVariant::VanVeldhuizen => root(sum) / n,
    };
    (value.is_normal() || sum == 0.0).then_some(value)
}

/// Whether some `v` of `inner` is at distance exactly 0 from `u` (every
/// component exactly 0).
fn at_zero(u: &[f64], inner: &[f64], m: usize, component: impl Fn(f64, f64) -> f64) -> bool {
    inner
        .chunks_exact(m)
        .any(|v| u.iter().zip(v).all(|(&x, &y)| component(x, y) == 0.0))
}

/// [`power_mean`] without overflow or harmful underflow: each nearest
/// distance as a [`Wide`] (the plain one where it is accurate, else scaled
/// as by `hypot`), the mean of powers scaled by the largest distance, the
/// power and root through [`Wide::powf`].
fn robust_power_mean(
    indicator: &'static str,
    outer: &[f64],
    inner: &[f64],
    m: usize,
    params: DistanceParams,
    squared_dist: impl Fn(&[f64], &[f64]) -> f64,
    component: impl Fn(f64, f64) -> f64 + Copy,
) -> Result<f64> {
    let p = params.power;
    let nearest: Vec<Wide> = outer
        .chunks_exact(m)
        .map(|u| {
            let squared = inner
                .chunks_exact(m)
                .map(|v| squared_dist(u, v))
                .fold(f64::INFINITY, f64::min);
            if squared.is_normal() {
                Wide::new(squared.sqrt())
            } else if squared == 0.0 && at_zero(u, inner, m, component) {
                Wide::ZERO
            } else {
                inner
                    .chunks_exact(m)
                    .map(|v| wide_norm::<false>(u, v, component))
                    .reduce(Wide::min)
                    .unwrap_or(Wide::ZERO)
            }
        })
        .collect();
    let largest = nearest.iter().copied().fold(Wide::ZERO, Wide::max);
    if largest.is_zero() {
        return Ok(0.0);
    }
    // Σ (d / largest)^p is in [1, n]: no overflow, and the terms that
    // underflow are below 2^-1022 of the largest one.
    let sum: f64 = nearest
        .iter()
        .map(|d| {
            let r = d.ratio(largest);
            if p == 1.0 {
                r
            } else {
                r.powf(p)
            }
        })
        .sum();
    let n = nearest.len() as f64;
    let factor = match params.variant {
        GdVariant::PowerMean => Wide::powf(sum / n, 1.0 / p),
        GdVariant::VanVeldhuizen => Wide::powf(sum, 1.0 / p).mul(1.0 / n),
    };
    let value = largest.mul_wide(factor).to_f64();
    if value.is_finite() {
        Ok(value)
    } else {
        Err(IndicatorError::NotRepresentable { indicator })
    }
}

/// `u_k − v_k`, a component of the Euclidean distance.
#[inline]
fn difference(x: f64, y: f64) -> f64 {
    x - y
}

/// `max(a_k − z_k, 0)`, a component of `d⁺(z, a)`.
#[inline]
fn plus_component(z: f64, a: f64) -> f64 {
    (a - z).max(0.0)
}

/// `‖a − b‖²`.
#[inline]
fn squared_euclidean(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum::<f64>()
}

/// `d⁺(z, a)²`: the squared Euclidean norm of how much worse `a` is than `z`.
#[inline]
fn squared_plus_distance(z: &[f64], a: &[f64]) -> f64 {
    a.iter()
        .zip(z)
        .map(|(ak, zk)| {
            let d = (ak - zk).max(0.0);
            d * d
        })
        .sum::<f64>()
}
