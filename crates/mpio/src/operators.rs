//! The pigeon operators, as pure functions over slices.
//!
//! Each function implements one equation of the seed paper (Qiu & Duan) or of
//! the original PIO (Duan & Qiao 2014) and takes its random draws from a
//! [`UniformSource`], so it is tested on scripted draws against
//! hand-computed values and used unchanged by the optimizers.

use loft_core::Bounds;
use serde::{Deserialize, Serialize};

use crate::uniform::UniformSource;

/// How many `rand` draws a velocity or landmark update takes (\[A3\]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[non_exhaustive]
pub enum RandomDraws {
    /// One scalar per pigeon, per pull and per update (the PIO convention of
    /// the published implementations; default).
    #[default]
    PerPigeon,
    /// One draw per dimension (a vector `rand`).
    PerDimension,
}

/// The log-blend `ℓ(Nc) = log_{Nc_max}(Nc) = ln Nc / ln Nc_max` of Eq. 19
/// (the paper's `lg_{Nc_max}^{Nc}`, \[A4\]): it moves the pull of a general
/// leader from the global best (`ℓ = 0` at `Nc = 1`) to the landmark
/// (`ℓ = 1` at `Nc = Nc_max`).
///
/// With `max_iterations < 2` there is no update round and the value is
/// defined as 1 (all landmark).
///
/// ```
/// use loft_mpio::log_blend;
/// assert!((log_blend(2, 20) - 0.2313782132).abs() < 1e-10);
/// assert!((log_blend(10, 20) - 0.7686217868).abs() < 1e-10);
/// assert_eq!(log_blend(20, 20), 1.0);
/// ```
pub fn log_blend(iteration: usize, max_iterations: usize) -> f64 {
    if max_iterations < 2 {
        return 1.0;
    }
    (iteration as f64).ln() / (max_iterations as f64).ln()
}

/// One attraction term `rand · weight · (target - X)` of a velocity update.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pull<'a> {
    /// The point pulled towards (`X_g` or `X_center`).
    pub target: &'a [f64],
    /// The term's coefficient (1 in Eq. 1; `f_t (1 - ℓ)` or `f_t ℓ` in Eq. 19).
    pub weight: f64,
}

/// The coefficients of a general leader's velocity update (Eq. 19) at
/// iteration `Nc`: `V ← decay · V + rand_1 · global_best_weight · (X_g - X)
/// + rand_2 · landmark_weight · (X_center - X)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LeaderCoefficients {
    /// `exp(-R · Nc)`.
    pub decay: f64,
    /// `f_t · (1 - ℓ(Nc))`.
    pub global_best_weight: f64,
    /// `f_t · ℓ(Nc)`.
    pub landmark_weight: f64,
}

impl LeaderCoefficients {
    /// The coefficients of Eq. 19 at iteration `iteration` of `max_iterations`,
    /// for map-and-compass factor `R` and transition factor `f_t`.
    ///
    /// ```
    /// use loft_mpio::LeaderCoefficients;
    /// let c = LeaderCoefficients::at(2, 20, 0.3, 3.0);
    /// assert!((c.decay - (-0.6f64).exp()).abs() < 1e-15);
    /// assert!((c.global_best_weight + c.landmark_weight - 3.0).abs() < 1e-12);
    /// ```
    pub fn at(
        iteration: usize,
        max_iterations: usize,
        map_compass_factor: f64,
        transition_factor: f64,
    ) -> Self {
        let blend = log_blend(iteration, max_iterations);
        Self {
            decay: (-map_compass_factor * iteration as f64).exp(),
            global_best_weight: transition_factor * (1.0 - blend),
            landmark_weight: transition_factor * blend,
        }
    }
}

/// The velocity update shared by Eq. 1 (one pull, towards `X_g`, weight 1)
/// and Eq. 19 (two pulls, towards `X_g` and `X_center`):
/// `V ← decay · V + Σ_p rand_p · weight_p · (target_p - X)`.
///
/// Draws: with [`RandomDraws::PerPigeon`] one per pull, in the order of
/// `pulls`; with [`RandomDraws::PerDimension`] one per pull and dimension,
/// dimension-major (`d = 0`: pull 0, pull 1, ...; then `d = 1`, ...).
/// The velocity is not clamped here (see [`clamp_velocity`], Eq. 20).
///
/// ```
/// use loft_mpio::{update_velocity, Pull, RandomDraws, ScriptedUniforms};
/// let mut v = [0.1, -0.2];
/// let x = [0.5, 0.5];
/// let (xg, xc) = ([1.0, 0.0], [0.0, 1.0]);
/// let pulls = [Pull { target: &xg, weight: 2.0 }, Pull { target: &xc, weight: 1.0 }];
/// update_velocity(&mut v, &x, 0.5, &pulls, RandomDraws::PerPigeon, &mut ScriptedUniforms::new([0.5, 0.25]));
/// // v0 = 0.5*0.1 + 0.5*2*(1-0.5) + 0.25*1*(0-0.5) = 0.05 + 0.5 - 0.125
/// assert!((v[0] - 0.425).abs() < 1e-15);
/// // v1 = 0.5*(-0.2) + 0.5*2*(0-0.5) + 0.25*1*(1-0.5) = -0.1 - 0.5 + 0.125
/// assert!((v[1] + 0.475).abs() < 1e-15);
/// ```
#[inline]
pub fn update_velocity<U: UniformSource + ?Sized>(
    velocity: &mut [f64],
    position: &[f64],
    decay: f64,
    pulls: &[Pull<'_>],
    draws: RandomDraws,
    uniforms: &mut U,
) {
    debug_assert_eq!(velocity.len(), position.len());
    match draws {
        RandomDraws::PerPigeon => {
            for v in velocity.iter_mut() {
                *v *= decay;
            }
            for pull in pulls {
                debug_assert_eq!(pull.target.len(), position.len());
                let scale = uniforms.next_uniform() * pull.weight;
                for ((v, &x), &t) in velocity.iter_mut().zip(position).zip(pull.target) {
                    *v += scale * (t - x);
                }
            }
        }
        RandomDraws::PerDimension => {
            for (d, (v, &x)) in velocity.iter_mut().zip(position).enumerate() {
                *v *= decay;
                for pull in pulls {
                    *v += uniforms.next_uniform() * pull.weight * (pull.target[d] - x);
                }
            }
        }
    }
}

/// Velocity clamping of Eq. 20: `V ← clamp(V, V_L, V_U)` per component
/// (\[A5\]; the clamped velocity is the one stored and carried to the next
/// iteration).
///
/// ```
/// use loft_mpio::clamp_velocity;
/// let mut v = [0.2, -0.01, -0.3];
/// clamp_velocity(&mut v, &[-0.05; 3], &[0.05; 3]);
/// assert_eq!(v, [0.05, -0.01, -0.05]);
/// ```
#[inline]
pub fn clamp_velocity(velocity: &mut [f64], lower: &[f64], upper: &[f64]) {
    debug_assert!(velocity.len() == lower.len() && velocity.len() == upper.len());
    for ((v, &lo), &hi) in velocity.iter_mut().zip(lower).zip(upper) {
        *v = v.clamp(lo, hi);
    }
}

/// Position update of Eqs. 1 and 20: `X^{Nc} = clamp(X^{Nc-1} + V^{Nc}, X_L, X_U)`
/// (the seed's "revise ... within [X_L, X_U]", \[A5\]), written into `next`.
///
/// ```
/// use loft_core::Bounds;
/// use loft_mpio::advance_position;
/// let bounds = Bounds::unit(2)?;
/// let mut next = [0.0; 2];
/// advance_position(&[0.98, 0.5], &[0.05, -0.05], &bounds, &mut next);
/// assert_eq!(next, [1.0, 0.45]);
/// # Ok::<(), loft_core::ProblemError>(())
/// ```
#[inline]
pub fn advance_position(previous: &[f64], velocity: &[f64], bounds: &Bounds, next: &mut [f64]) {
    debug_assert!(previous.len() == velocity.len() && previous.len() == next.len());
    let limits = bounds.lower().iter().zip(bounds.upper());
    for (((n, &x), &v), (&lo, &hi)) in next.iter_mut().zip(previous).zip(velocity).zip(limits) {
        *n = clamp_position(x + v, lo, hi);
    }
}

/// The clamp of a moved position into its bounds (Eq. 20,
/// `value.max(lower).min(upper)`) with its two edge cases fixed: a NaN
/// `value` gives `lower`, and when `value` equals a bound (`0.0` and `-0.0`
/// are equal) `value` itself is kept, so the sign of a zero never depends on
/// how `f64::max`/`f64::min` break ties.
///
/// ```
/// use loft_mpio::clamp_position;
/// assert_eq!(clamp_position(1.5, 0.0, 1.0), 1.0);
/// assert_eq!(clamp_position(-0.5, 0.0, 1.0), 0.0);
/// assert_eq!(clamp_position(0.25, 0.0, 1.0), 0.25);
/// assert_eq!(clamp_position(f64::NAN, 0.0, 1.0), 0.0);
/// ```
#[inline(always)]
pub fn clamp_position(value: f64, lower: f64, upper: f64) -> f64 {
    // `!(value < lower)`, not `value > lower`: NaN must fall to `lower`.
    let raised = if value >= lower { value } else { lower };
    // `raised` is not NaN here (`lower` is finite).
    if upper < raised {
        upper
    } else {
        raised
    }
}

/// The landmark of the multi-objective variants, Eq. 18: the arithmetic mean
/// `X_center = (1 / n_X) Σ_{i ∈ S1} X_i` of the positions of the first front
/// `members` (indices of rows of the row-major `positions`), written into
/// `center`. With no members `center` is left unchanged.
///
/// ```
/// use loft_mpio::landmark_mean;
/// let positions = [0.0, 1.0,   0.5, 0.5,   1.0, 0.0];
/// let mut center = [0.0; 2];
/// landmark_mean(&positions, 2, &[0, 2], &mut center);
/// assert_eq!(center, [0.5, 0.5]);
/// ```
#[inline]
pub fn landmark_mean(positions: &[f64], dimension: usize, members: &[usize], center: &mut [f64]) {
    debug_assert_eq!(center.len(), dimension);
    if members.is_empty() {
        return;
    }
    center.fill(0.0);
    for &i in members {
        let row = &positions[i * dimension..(i + 1) * dimension];
        for (c, &x) in center.iter_mut().zip(row) {
            *c += x;
        }
    }
    let count = members.len() as f64;
    for c in center.iter_mut() {
        *c /= count;
    }
}

/// The weighted centre of the original PIO's landmark operator (Eq. 2,
/// reconstructed \[A1\]) over the first `count` rows of `positions`:
/// `X_center = Σ W_i X_i / Σ W_i` (the default, a weighted *average* as the
/// seed says), or with `legacy_np_factor` the 2014 formula
/// `Σ W_i X_i / (N_p Σ W_i)` that the published implementations keep.
///
/// ```
/// use loft_mpio::weighted_center;
/// let positions = [0.0, 0.0,   3.0, 6.0];
/// let mut c = [0.0; 2];
/// weighted_center(&positions, 2, &[2.0, 1.0], false, &mut c);
/// assert_eq!(c, [1.0, 2.0]);
/// weighted_center(&positions, 2, &[2.0, 1.0], true, &mut c);
/// assert_eq!(c, [0.5, 1.0]);
/// ```
pub fn weighted_center(
    positions: &[f64],
    dimension: usize,
    weights: &[f64],
    legacy_np_factor: bool,
    center: &mut [f64],
) {
    debug_assert_eq!(center.len(), dimension);
    center.fill(0.0);
    let mut total = 0.0;
    for (i, &w) in weights.iter().enumerate() {
        let row = &positions[i * dimension..(i + 1) * dimension];
        for (c, &x) in center.iter_mut().zip(row) {
            *c += w * x;
        }
        total += w;
    }
    let divisor = if legacy_np_factor {
        weights.len() as f64 * total
    } else {
        total
    };
    for c in center.iter_mut() {
        *c /= divisor;
    }
}

/// The position move of the original PIO's landmark operator (Eq. 2):
/// `X ← clamp(X + rand · (X_center - X))` (one draw, or one per dimension).
///
/// ```
/// use loft_core::Bounds;
/// use loft_mpio::{landmark_move, RandomDraws, ScriptedUniforms};
/// let mut x = [0.0, 1.0];
/// landmark_move(&mut x, &[1.0, 0.0], &Bounds::unit(2)?, RandomDraws::PerPigeon,
///               &mut ScriptedUniforms::new([0.25]));
/// assert_eq!(x, [0.25, 0.75]);
/// # Ok::<(), loft_core::ProblemError>(())
/// ```
pub fn landmark_move<U: UniformSource + ?Sized>(
    position: &mut [f64],
    center: &[f64],
    bounds: &Bounds,
    draws: RandomDraws,
    uniforms: &mut U,
) {
    let shared = match draws {
        RandomDraws::PerPigeon => Some(uniforms.next_uniform()),
        RandomDraws::PerDimension => None,
    };
    for (j, (x, &c)) in position.iter_mut().zip(center).enumerate() {
        let r = shared.unwrap_or_else(|| uniforms.next_uniform());
        *x = bounds.clamp(j, *x + r * (c - *x));
    }
}

/// The landmark operator's population halving: `N_p ← ceil(N_p / 2)`
/// (the seed's `[·]` is the ceiling, \[A1\]; never below 1).
///
/// ```
/// assert_eq!(loft_mpio::halve_ceiling(58), 29);
/// assert_eq!(loft_mpio::halve_ceiling(29), 15);
/// assert_eq!(loft_mpio::halve_ceiling(1), 1);
/// ```
pub fn halve_ceiling(count: usize) -> usize {
    count.div_ceil(2).max(1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::uniform::ScriptedUniforms;

    #[test]
    fn log_blend_matches_spec_test_vectors() {
        assert!((log_blend(2, 20) - 0.231_378_213_2).abs() < 1e-10);
        assert!((log_blend(10, 20) - 0.768_621_786_8).abs() < 1e-10);
        assert_eq!(log_blend(20, 20), 1.0);
        assert_eq!(log_blend(1, 20), 0.0);
        assert_eq!(log_blend(1, 1), 1.0);
    }

    #[test]
    fn per_dimension_draws_are_dimension_major() {
        let mut v = [0.0, 0.0];
        let x = [0.0, 0.0];
        let (a, b) = ([1.0, 1.0], [10.0, 10.0]);
        let pulls = [
            Pull {
                target: &a,
                weight: 1.0,
            },
            Pull {
                target: &b,
                weight: 1.0,
            },
        ];
        let mut s = ScriptedUniforms::new([0.5, 0.0, 0.0, 0.25]);
        update_velocity(&mut v, &x, 1.0, &pulls, RandomDraws::PerDimension, &mut s);
        assert_eq!(v, [0.5, 2.5]);
        assert_eq!(s.remaining(), 0);
    }

    #[test]
    fn leader_update_with_clamping_by_hand() {
        // Eq. 19 at Nc = 2 of 20 with R = 0.3, f_t = 3, then Eq. 20 with V = ±0.05.
        let c = LeaderCoefficients::at(2, 20, 0.3, 3.0);
        let blend = 2f64.ln() / 20f64.ln();
        let x = [0.5, 0.2, 0.9];
        let mut v = [0.04, -0.01, 0.0];
        let xg = [0.6, 0.2, 0.0];
        let xc = [0.5, 0.3, 1.0];
        let pulls = [
            Pull {
                target: &xg,
                weight: c.global_best_weight,
            },
            Pull {
                target: &xc,
                weight: c.landmark_weight,
            },
        ];
        let mut s = ScriptedUniforms::new([0.5, 0.25]);
        update_velocity(&mut v, &x, c.decay, &pulls, RandomDraws::PerPigeon, &mut s);
        let decay = (-0.6f64).exp();
        let expected = [
            decay * 0.04 + 0.5 * 3.0 * (1.0 - blend) * 0.1,
            decay * -0.01 + 0.25 * 3.0 * blend * 0.1,
            0.5 * 3.0 * (1.0 - blend) * -0.9 + 0.25 * 3.0 * blend * 0.1,
        ];
        for (a, b) in v.iter().zip(expected) {
            assert!((a - b).abs() < 1e-12, "{a} vs {b}");
        }
        // Unclamped: [0.1372, 0.0119, -1.0203]; Eq. 20 clamps the first and the last.
        clamp_velocity(&mut v, &[-0.05; 3], &[0.05; 3]);
        assert_eq!(v[0], 0.05);
        assert!((v[1] - expected[1]).abs() < 1e-12);
        assert_eq!(v[2], -0.05);
        let bounds = Bounds::unit(3).unwrap();
        let mut next = [0.0; 3];
        advance_position(&x, &v, &bounds, &mut next);
        assert!((next[0] - 0.55).abs() < 1e-15);
        assert!((next[2] - 0.85).abs() < 1e-15);
    }

    #[test]
    fn weighted_center_equal_weights_is_the_mean() {
        let p = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let mut c = [0.0; 2];
        weighted_center(&p, 2, &[0.5, 0.5, 0.5], false, &mut c);
        assert!((c[0] - 3.0).abs() < 1e-15 && (c[1] - 4.0).abs() < 1e-15);
    }

    #[test]
    fn landmark_mean_of_no_members_keeps_center() {
        let mut c = [7.0];
        landmark_mean(&[1.0], 1, &[], &mut c);
        assert_eq!(c, [7.0]);
    }

    #[test]
    fn clamp_position_keeps_the_value_on_a_zero_tie() {
        assert_eq!(
            clamp_position(-0.0, 0.0, 1.0).to_bits(),
            (-0.0f64).to_bits()
        );
        assert_eq!(clamp_position(0.0, -1.0, -0.0).to_bits(), 0.0f64.to_bits());
        assert_eq!(clamp_position(f64::INFINITY, 0.0, 1.0), 1.0);
        assert_eq!(clamp_position(f64::NEG_INFINITY, 0.0, 1.0), 0.0);
    }

    proptest::proptest! {
        /// `clamp_position` is `value.max(lower).min(upper)` for every value
        /// (NaN, infinities, subnormals included): the same number always,
        /// the same bits unless `value` ties a bound with the other zero sign
        /// (where `f64::max`/`min` leave the sign open).
        #[test]
        fn clamp_position_is_max_then_min(
            value in proptest::num::f64::ANY,
            a in -3.0f64..3.0,
            b in -3.0f64..3.0,
            pick in 0usize..4,
        ) {
            let (lower, upper) = if a <= b { (a, b) } else { (b, a) };
            // Also values exactly on the bounds.
            let value = [value, lower, upper, -value][pick];
            let ours = clamp_position(value, lower, upper);
            let reference = value.max(lower).min(upper);
            proptest::prop_assert_eq!(ours, reference);
            let zero_tie = ours == 0.0 && (value == lower || value == upper);
            if !zero_tie {
                proptest::prop_assert_eq!(ours.to_bits(), reference.to_bits());
            }
        }

    }
}
