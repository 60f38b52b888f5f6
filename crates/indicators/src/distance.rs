//! Distance-based indicators: GD, IGD, GD+ and IGD+ (spec §7.2).
//!
//! `A` is the approximation (the set being judged), `Z` a sample of the
//! reference (true) front. All are minimised ("smaller is better") and use the
//! Euclidean distance. Cost O(|A| |Z| m), no allocation; the nearest point is
//! found on squared distances and only its distance is rooted (`sqrt` is
//! monotone and correctly rounded, so the result is the same to the bit).

use crate::error::{IndicatorError, Result};
use crate::input::check_points;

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
/// if `A` or `Z` is empty (GD is a mean over `A` of minima over `Z`).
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
    Ok(power_mean(
        approximation,
        reference_front,
        objectives,
        params,
        squared_euclidean,
    ))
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
    Ok(power_mean(
        reference_front,
        approximation,
        objectives,
        params,
        squared_euclidean,
    ))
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
    Ok(power_mean(
        reference_front,
        approximation,
        objectives,
        DistanceParams::new(),
        squared_plus_distance,
    ))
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
    Ok(power_mean(
        approximation,
        reference_front,
        objectives,
        DistanceParams::new(),
        |a, z| squared_plus_distance(z, a),
    ))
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
/// `squared_dist` gives `dist²`; `U` (`outer`) is non-empty (checked by
/// [`check_pair`]).
fn power_mean(
    outer: &[f64],
    inner: &[f64],
    m: usize,
    params: DistanceParams,
    squared_dist: impl Fn(&[f64], &[f64]) -> f64,
) -> f64 {
    let p = params.power;
    let mut sum = 0.0;
    for u in outer.chunks_exact(m) {
        let nearest = inner
            .chunks_exact(m)
            .map(|v| squared_dist(u, v))
            .fold(f64::INFINITY, f64::min)
            .sqrt();
        sum += if p == 1.0 { nearest } else { nearest.powf(p) };
    }
    let n = (outer.len() / m) as f64;
    let root = |s: f64| if p == 1.0 { s } else { s.powf(1.0 / p) };
    match params.variant {
        GdVariant::PowerMean => root(sum / n),
        GdVariant::VanVeldhuizen => root(sum) / n,
    }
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
