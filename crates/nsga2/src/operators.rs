//! Variation operators: simulated binary crossover (SBX) and polynomial mutation,
//! in the two conventions of spec §5.4 (Deb's C code v1.1.6, bounded) and
//! §5.5 (Seshadri's MATLAB code, unbounded / unscaled, then clipped).
//!
//! Each operator exists twice: a pure function of one variable that takes the
//! uniform draw `u` as an argument (so the spec's test vectors check it
//! exactly), and a whole-vector function that draws from an `Rng` in the
//! reference code's order.
//!
//! Probabilities given as parameters (`p_c`, `p_m`) are tested with `u < p`
//! for `u ~ U[0, 1)`, so `p = 0` never and `p = 1` always fires; the fixed
//! per-variable and child-swap coin flips keep Deb's `u <= 0.5`.

use loft_core::Bounds;
use rand::Rng;

use crate::root::root21;

/// Deb's `EPS`: parent values closer than this are not crossed (spec §5.4).
pub const SBX_EPSILON: f64 = 1e-14;

/// Probability that a variable of a crossed pair takes part in SBX (Deb C: 0.5).
pub const SBX_VARIABLE_PROBABILITY: f64 = 0.5;

/// The powers of a distribution index `η` that the operators need,
/// precomputed once per operator call (once per run for the Deb flavour's
/// `_indexed` operators).
#[derive(Debug, Clone, Copy)]
pub(crate) struct DistributionIndex {
    /// `η + 1`.
    plus_one: f64,
    /// `η + 1` as an integer, when it is one (η = 20 in the paper and in
    /// Deb's defaults) and small enough for repeated multiplication.
    integer: Option<i32>,
    /// `1 / (η + 1)`.
    inverse: f64,
}

impl DistributionIndex {
    pub(crate) fn new(eta: f64) -> Self {
        let plus_one = eta + 1.0;
        let integer = (plus_one <= 64.0 && plus_one == plus_one.trunc()).then_some(plus_one as i32);
        Self {
            plus_one,
            integer,
            inverse: 1.0 / plus_one,
        }
    }

    /// `x^(η + 1)`: for an integer exponent the products of `f64::powi`
    /// (ten times faster than `powf` here, equal to it to a few ulps), `powf`
    /// otherwise.
    #[inline]
    fn power(&self, x: f64) -> f64 {
        match self.integer {
            // η = 20 (Deb's default, Table 2): the binary method's six
            // products for 21 = 10101₂, as `powi_inline` would multiply.
            Some(21) => {
                let x4 = (x * x) * (x * x);
                let x16 = (x4 * x4) * (x4 * x4);
                (x * x4) * x16
            }
            Some(k) => powi_inline(x, k),
            None => x.powf(self.plus_one),
        }
    }

    /// `x^(1/(η + 1))` for `x >= 0`. For `η = 20` (Deb's default and Table 2)
    /// [`root21`], within 3 ulps and without libm (\[LN15\]); otherwise
    /// `exp(ln x / (η + 1))`, about twice as fast as `powf` here and within
    /// `|ln x|·2⁻⁵³` of it relatively (below `5e-15` for every argument the
    /// operators produce, `x` in `[2⁻⁵³, 2⁵³]`). `x = 0` gives 0.
    #[inline]
    fn root(&self, x: f64) -> f64 {
        if self.integer == Some(21) {
            root21(x)
        } else {
            (x.ln() * self.inverse).exp()
        }
    }
}

/// `x^k` for `1 <= k`, by the binary method with exactly the products (and
/// their order) of compiler-builtins' `__powidf2`, which `f64::powi` calls for
/// an exponent known only at run time: the same value bit for bit, without
/// the call (the operators take ~1,700 powers per paper-size NSGA-II call).
#[inline]
fn powi_inline(mut x: f64, k: i32) -> f64 {
    debug_assert!(k >= 1);
    let mut k = k as u32;
    let mut product = 1.0;
    loop {
        if k & 1 != 0 {
            product *= x;
        }
        k >>= 1;
        if k == 0 {
            return product;
        }
        x *= x;
    }
}

/// The spread factor `βq` of bounded SBX for one side (Deb C `crossover.c`):
/// `α = 2 − β^−(η_c+1)`; `βq = (uα)^(1/(η_c+1))` if `u <= 1/α`, else
/// `(1/(2 − uα))^(1/(η_c+1))`.
#[inline]
fn bounded_spread(beta: f64, eta_c: &DistributionIndex, u: f64) -> f64 {
    let alpha = 2.0 - 1.0 / eta_c.power(beta);
    if u * alpha <= 1.0 {
        eta_c.root(u * alpha)
    } else {
        eta_c.root(1.0 / (2.0 - u * alpha))
    }
}

/// Bounded SBX of one variable (Deb C v1.1.6, spec §5.4) with the uniform draw
/// `u`, the same for both children. Returns `(c1, c2)` clamped to
/// `[lower, upper]`, where `c1` is the child on the side of the smaller parent
/// value (before Deb's random child swap). The parents must differ by more
/// than [`SBX_EPSILON`] (Deb does not cross closer values) and lie in the bounds.
///
/// ```
/// use loft_nsga2::sbx_bounded_variable;
/// // Spec §10 test vector: y = (0.2, 0.6), bounds [0, 1], η_c = 20, u = 0.3.
/// let (c1, c2) = sbx_bounded_variable(0.2, 0.6, 0.0, 1.0, 20.0, 0.3);
/// assert!((c1 - 0.2048063143).abs() < 1e-9 && (c2 - 0.5951936879).abs() < 1e-9);
/// ```
pub fn sbx_bounded_variable(
    x1: f64,
    x2: f64,
    lower: f64,
    upper: f64,
    eta_c: f64,
    u: f64,
) -> (f64, f64) {
    sbx_bounded_pair(x1, x2, lower, upper, &DistributionIndex::new(eta_c), u)
}

#[inline]
fn sbx_bounded_pair(
    x1: f64,
    x2: f64,
    lower: f64,
    upper: f64,
    eta_c: &DistributionIndex,
    u: f64,
) -> (f64, f64) {
    let (y1, y2) = if x1 < x2 { (x1, x2) } else { (x2, x1) };
    debug_assert!(y2 - y1 > SBX_EPSILON);
    let spread = y2 - y1;
    let beta_low = 1.0 + 2.0 * (y1 - lower) / spread;
    let c1 = 0.5 * ((y1 + y2) - bounded_spread(beta_low, eta_c, u) * spread);
    let beta_high = 1.0 + 2.0 * (upper - y2) / spread;
    let c2 = 0.5 * ((y1 + y2) + bounded_spread(beta_high, eta_c, u) * spread);
    (c1.clamp(lower, upper), c2.clamp(lower, upper))
}

/// Unbounded SBX of one variable (Seshadri's `genetic_operator.m`, spec §5.5)
/// with the uniform draw `u`: `βq = (2u)^(1/(η_c+1))` if `u <= 0.5`, else
/// `(1/(2(1−u)))^(1/(η_c+1))`; `c1 = ½[(1+βq)p1 + (1−βq)p2]`,
/// `c2 = ½[(1−βq)p1 + (1+βq)p2]`. Not clipped (the caller clips).
///
/// ```
/// use loft_nsga2::sbx_unbounded_variable;
/// // Spec §10: the same inputs as the bounded vector, u = 0.3.
/// let (c1, c2) = sbx_unbounded_variable(0.2, 0.6, 20.0, 0.3);
/// assert!((c1 - 0.2048063121).abs() < 1e-9 && (c2 - 0.5951936879).abs() < 1e-9);
/// ```
pub fn sbx_unbounded_variable(p1: f64, p2: f64, eta_c: f64, u: f64) -> (f64, f64) {
    sbx_unbounded_pair(p1, p2, &DistributionIndex::new(eta_c), u)
}

#[inline]
fn sbx_unbounded_pair(p1: f64, p2: f64, eta_c: &DistributionIndex, u: f64) -> (f64, f64) {
    let beta_q = if u <= 0.5 {
        eta_c.root(2.0 * u)
    } else {
        eta_c.root(1.0 / (2.0 * (1.0 - u)))
    };
    let c1 = 0.5 * ((1.0 + beta_q) * p1 + (1.0 - beta_q) * p2);
    let c2 = 0.5 * ((1.0 - beta_q) * p1 + (1.0 + beta_q) * p2);
    (c1, c2)
}

/// Bounded polynomial mutation of one value (Deb C v1.1.6 `mutation.c`, spec
/// §5.4) with the uniform draw `u`; the result is clamped to `[lower, upper]`.
/// A zero-width interval returns `lower` (Deb's formula would divide by zero).
///
/// ```
/// use loft_nsga2::polynomial_mutation_bounded_value;
/// // Spec §10: y = 0.5, bounds [0, 1], η_m = 20.
/// let y = polynomial_mutation_bounded_value(0.5, 0.0, 1.0, 20.0, 0.2);
/// assert!((y - 0.4573053600).abs() < 1e-9);
/// ```
pub fn polynomial_mutation_bounded_value(
    y: f64,
    lower: f64,
    upper: f64,
    eta_m: f64,
    u: f64,
) -> f64 {
    mutate_bounded(y, lower, upper, &DistributionIndex::new(eta_m), u)
}

#[inline]
fn mutate_bounded(y: f64, lower: f64, upper: f64, eta_m: &DistributionIndex, u: f64) -> f64 {
    let width = upper - lower;
    if width <= 0.0 {
        return lower;
    }
    let delta1 = (y - lower) / width;
    let delta2 = (upper - y) / width;
    let delta_q = if u <= 0.5 {
        let value = 2.0 * u + (1.0 - 2.0 * u) * eta_m.power(1.0 - delta1);
        eta_m.root(value) - 1.0
    } else {
        let value = 2.0 * (1.0 - u) + 2.0 * (u - 0.5) * eta_m.power(1.0 - delta2);
        1.0 - eta_m.root(value)
    };
    (y + delta_q * width).clamp(lower, upper)
}

/// Unscaled polynomial mutation of one value (Seshadri, spec §5.5) with the
/// uniform draw `r`: `δ = (2r)^(1/(η_m+1)) − 1` if `r < 0.5`, else
/// `1 − (2(1−r))^(1/(η_m+1))`; returns `y + δ`, not clipped (the caller clips).
/// The step ignores the variable's range, as in the reference code.
///
/// ```
/// use loft_nsga2::polynomial_mutation_unscaled_value;
/// let y = polynomial_mutation_unscaled_value(0.5, 20.0, 0.2);
/// assert!((y - 0.4573053274).abs() < 1e-9);
/// ```
pub fn polynomial_mutation_unscaled_value(y: f64, eta_m: f64, r: f64) -> f64 {
    mutate_unscaled(y, &DistributionIndex::new(eta_m), r)
}

#[inline]
fn mutate_unscaled(y: f64, eta_m: &DistributionIndex, r: f64) -> f64 {
    let delta = if r < 0.5 {
        eta_m.root(2.0 * r) - 1.0
    } else {
        1.0 - eta_m.root(2.0 * (1.0 - r))
    };
    y + delta
}

/// Bounded SBX of two parents into two children (Deb C `realcross`, spec
/// §5.4). Draws: one `u < p_c` for the pair; then per variable one
/// `u <= 0.5` selection draw and, if selected and the parents differ by more
/// than [`SBX_EPSILON`], the spread draw `u` and the child-swap draw
/// `u <= 0.5` (swap: child 1 gets the upper child). Unselected variables, and
/// every variable of an uncrossed pair, are copied (child 1 from parent 1).
///
/// All slices have the problem's dimension; parents must lie in `bounds`, and
/// the children then do too.
///
/// ```
/// use loft_core::{rng_from_seed, Bounds};
/// use loft_nsga2::sbx_bounded;
/// let bounds = Bounds::unit(3)?;
/// let (p1, p2) = ([0.1, 0.5, 0.9], [0.8, 0.5, 0.2]);
/// let (mut c1, mut c2) = ([0.0; 3], [0.0; 3]);
/// sbx_bounded(&p1, &p2, &bounds, 20.0, 1.0, &mut c1, &mut c2, &mut rng_from_seed(1));
/// assert!(bounds.contains(&c1) && bounds.contains(&c2));
/// assert_eq!((c1[1], c2[1]), (0.5, 0.5)); // equal parent values are never crossed
/// # Ok::<(), loft_core::ProblemError>(())
/// ```
#[allow(clippy::too_many_arguments)]
pub fn sbx_bounded<R: Rng + ?Sized>(
    parent1: &[f64],
    parent2: &[f64],
    bounds: &Bounds,
    eta_c: f64,
    crossover_probability: f64,
    child1: &mut [f64],
    child2: &mut [f64],
    rng: &mut R,
) {
    sbx_bounded_indexed(
        parent1,
        parent2,
        bounds,
        &DistributionIndex::new(eta_c),
        crossover_probability,
        child1,
        child2,
        rng,
    );
}

/// [`sbx_bounded`] with the distribution index's powers computed once per run.
#[allow(clippy::too_many_arguments)]
#[inline]
pub(crate) fn sbx_bounded_indexed<R: Rng + ?Sized>(
    parent1: &[f64],
    parent2: &[f64],
    bounds: &Bounds,
    eta_c: &DistributionIndex,
    crossover_probability: f64,
    child1: &mut [f64],
    child2: &mut [f64],
    rng: &mut R,
) {
    child1.copy_from_slice(parent1);
    child2.copy_from_slice(parent2);
    if rng.random::<f64>() >= crossover_probability {
        return;
    }
    let (lower, upper) = (bounds.lower(), bounds.upper());
    let variables = parent1
        .iter()
        .zip(parent2)
        .zip(lower.iter().zip(upper))
        .zip(child1.iter_mut().zip(child2.iter_mut()));
    for (((&x1, &x2), (&lower, &upper)), (child1, child2)) in variables {
        if rng.random::<f64>() > SBX_VARIABLE_PROBABILITY {
            continue;
        }
        if (x1 - x2).abs() <= SBX_EPSILON {
            continue;
        }
        let u: f64 = rng.random();
        let (c1, c2) = sbx_bounded_pair(x1, x2, lower, upper, eta_c, u);
        if rng.random::<f64>() <= 0.5 {
            *child1 = c2;
            *child2 = c1;
        } else {
            *child1 = c1;
            *child2 = c2;
        }
    }
}

/// Bounded polynomial mutation of `x` in place (Deb C `real_mutate_ind`, spec
/// §5.4): per variable one draw `u < p_m`, and if it fires the mutation draw.
///
/// ```
/// use loft_core::{rng_from_seed, Bounds};
/// use loft_nsga2::polynomial_mutation_bounded;
/// let bounds = Bounds::uniform(4, -1.0, 1.0)?;
/// let mut x = [0.0, 0.5, -1.0, 1.0];
/// polynomial_mutation_bounded(&mut x, &bounds, 20.0, 1.0, &mut rng_from_seed(3));
/// assert!(bounds.contains(&x));
/// # Ok::<(), loft_core::ProblemError>(())
/// ```
pub fn polynomial_mutation_bounded<R: Rng + ?Sized>(
    x: &mut [f64],
    bounds: &Bounds,
    eta_m: f64,
    mutation_probability: f64,
    rng: &mut R,
) {
    polynomial_mutation_bounded_indexed(
        x,
        bounds,
        &DistributionIndex::new(eta_m),
        mutation_probability,
        rng,
    );
}

/// [`polynomial_mutation_bounded`] with the distribution index's powers
/// computed once per run.
#[inline]
pub(crate) fn polynomial_mutation_bounded_indexed<R: Rng + ?Sized>(
    x: &mut [f64],
    bounds: &Bounds,
    eta_m: &DistributionIndex,
    mutation_probability: f64,
    rng: &mut R,
) {
    let variables = x.iter_mut().zip(bounds.lower().iter().zip(bounds.upper()));
    for (y, (&lower, &upper)) in variables {
        if rng.random::<f64>() >= mutation_probability {
            continue;
        }
        let u: f64 = rng.random();
        *y = mutate_bounded(*y, lower, upper, eta_m, u);
    }
}

/// Seshadri's crossover of two parents: unbounded SBX on **every** variable
/// (one draw each), children clipped to `bounds` (spec §5.5).
///
/// ```
/// use loft_core::{rng_from_seed, Bounds};
/// use loft_nsga2::sbx_unbounded;
/// let bounds = Bounds::unit(2)?;
/// let (mut c1, mut c2) = ([0.0; 2], [0.0; 2]);
/// sbx_unbounded(&[0.0, 1.0], &[1.0, 0.0], &bounds, 20.0, &mut c1, &mut c2, &mut rng_from_seed(5));
/// assert!(bounds.contains(&c1) && bounds.contains(&c2));
/// # Ok::<(), loft_core::ProblemError>(())
/// ```
pub fn sbx_unbounded<R: Rng + ?Sized>(
    parent1: &[f64],
    parent2: &[f64],
    bounds: &Bounds,
    eta_c: f64,
    child1: &mut [f64],
    child2: &mut [f64],
    rng: &mut R,
) {
    let (lower, upper) = (bounds.lower(), bounds.upper());
    let eta_c = DistributionIndex::new(eta_c);
    for i in 0..parent1.len() {
        let u: f64 = rng.random();
        let (c1, c2) = sbx_unbounded_pair(parent1[i], parent2[i], &eta_c, u);
        child1[i] = c1.clamp(lower[i], upper[i]);
        child2[i] = c2.clamp(lower[i], upper[i]);
    }
}

/// Seshadri's mutation: unscaled polynomial mutation on **every** variable of
/// `x` (one draw each), clipped to `bounds` (spec §5.5).
///
/// ```
/// use loft_core::{rng_from_seed, Bounds};
/// use loft_nsga2::polynomial_mutation_unscaled;
/// let bounds = Bounds::unit(2)?;
/// let mut x = [0.0, 1.0];
/// polynomial_mutation_unscaled(&mut x, &bounds, 20.0, &mut rng_from_seed(5));
/// assert!(bounds.contains(&x));
/// # Ok::<(), loft_core::ProblemError>(())
/// ```
pub fn polynomial_mutation_unscaled<R: Rng + ?Sized>(
    x: &mut [f64],
    bounds: &Bounds,
    eta_m: f64,
    rng: &mut R,
) {
    let (lower, upper) = (bounds.lower(), bounds.upper());
    let eta_m = DistributionIndex::new(eta_m);
    for (i, y) in x.iter_mut().enumerate() {
        let r: f64 = rng.random();
        *y = mutate_unscaled(*y, &eta_m, r).clamp(lower[i], upper[i]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TOL: f64 = 5e-10;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < TOL
    }

    #[test]
    fn sbx_bounded_matches_spec_vectors() {
        let (c1, c2) = sbx_bounded_variable(0.2, 0.6, 0.0, 1.0, 20.0, 0.3);
        assert!(
            close(c1, 0.2048063143) && close(c2, 0.5951936879),
            "{c1} {c2}"
        );
        let (c1, c2) = sbx_bounded_variable(0.2, 0.6, 0.0, 1.0, 20.0, 0.9);
        assert!(
            close(c1, 0.1840693773) && close(c2, 0.6159306448),
            "{c1} {c2}"
        );
        // The parents' order does not matter: c1 is always the lower-side child.
        assert_eq!(
            sbx_bounded_variable(0.6, 0.2, 0.0, 1.0, 20.0, 0.9),
            sbx_bounded_variable(0.2, 0.6, 0.0, 1.0, 20.0, 0.9)
        );
    }

    #[test]
    fn sbx_unbounded_matches_spec_vectors() {
        let (c1, c2) = sbx_unbounded_variable(0.2, 0.6, 20.0, 0.3);
        assert!(
            close(c1, 0.2048063121) && close(c2, 0.5951936879),
            "{c1} {c2}"
        );
        let (c1, c2) = sbx_unbounded_variable(0.2, 0.6, 20.0, 0.9);
        assert!(
            close(c1, 0.1840693552) && close(c2, 0.6159306448),
            "{c1} {c2}"
        );
    }

    #[test]
    fn polynomial_mutation_matches_spec_vectors() {
        let m = |y, u| polynomial_mutation_bounded_value(y, 0.0, 1.0, 20.0, u);
        assert!(close(m(0.5, 0.2), 0.4573053600), "{}", m(0.5, 0.2));
        assert!(close(m(0.5, 0.8), 0.5426946400), "{}", m(0.5, 0.8));
        assert!(close(m(0.05, 0.1), 0.0149239929), "{}", m(0.05, 0.1));
        let s = polynomial_mutation_unscaled_value(0.5, 20.0, 0.2);
        assert!(close(s, 0.4573053274), "{s}");
    }

    #[test]
    fn sbx_bounded_children_are_symmetric_about_the_parents_mean_without_clamping() {
        // With the parents centred in a wide box, both sides see the same β, so
        // the children are symmetric about the mean (a property of Deb's SBX).
        let (c1, c2) = sbx_bounded_variable(-0.5, 0.5, -100.0, 100.0, 5.0, 0.7);
        assert!((c1 + c2).abs() < 1e-12, "{c1} {c2}");
        assert!(c1 < -0.5 && c2 > 0.5); // u > 1/α: the children spread outwards
    }

    #[test]
    fn fast_powers_agree_with_powf() {
        for eta in [0.0, 1.0, 2.5, 15.0, 20.0, 63.0, 100.0] {
            for x in [0.0, 1.1e-16, 1e-9, 0.3, 0.999, 1.0, 1.5, 1e6, 9e15] {
                let index = DistributionIndex::new(eta);
                let (p, q) = (index.power(x), x.powf(eta + 1.0));
                assert!(
                    p == q || (p - q).abs() <= 1e-13 * q.abs(),
                    "{x}^{eta}+1: {p} vs {q}"
                );
                let (r, s) = (index.root(x), x.powf(1.0 / (eta + 1.0)));
                assert!((r - s).abs() <= 1e-14 * s, "{x}^1/({eta}+1): {r} vs {s}");
            }
        }
    }

    #[test]
    fn the_power_21_is_powi_bit_for_bit() {
        let index = DistributionIndex::new(20.0);
        for x in [
            0.0,
            1e-15,
            0.123_456_789,
            0.5,
            0.999_999,
            1.0,
            1.000_001,
            1.5,
            3.0,
        ] {
            let k = std::hint::black_box(21);
            assert_eq!(index.power(x).to_bits(), x.powi(k).to_bits(), "{x}");
        }
    }

    #[test]
    fn inline_powers_equal_powi_bit_for_bit() {
        // `black_box` keeps the exponent a run-time value, so `powi` calls
        // `__powidf2` as it does in the operators.
        for k in 1..=64 {
            for x in [
                0.0, 1e-300, 1.1e-16, 0.3, 0.5, 0.999_999, 1.0, 1.000_001, 1.5, 7.0, 1e10,
            ] {
                let k = std::hint::black_box(k);
                assert_eq!(powi_inline(x, k).to_bits(), x.powi(k).to_bits(), "{x}^{k}");
            }
        }
    }

    #[test]
    fn polynomial_mutation_handles_degenerate_interval() {
        assert_eq!(
            polynomial_mutation_bounded_value(3.0, 3.0, 3.0, 20.0, 0.9),
            3.0
        );
    }

    #[test]
    fn polynomial_mutation_extreme_draws_reach_the_bounds() {
        // u = 0 moves to the lower bound exactly; u -> 1 to the upper bound
        // (up to the 2(1 - u) term: (4e-16 + 0.3^21)^(1/21) = 0.3 + 6e-7).
        let y = polynomial_mutation_bounded_value(0.3, 0.0, 1.0, 20.0, 0.0);
        assert!(y.abs() < 1e-12, "{y}");
        let y = polynomial_mutation_bounded_value(0.3, 0.0, 1.0, 20.0, 1.0 - f64::EPSILON);
        assert!((y - 1.0).abs() < 1e-6, "{y}");
    }
}
