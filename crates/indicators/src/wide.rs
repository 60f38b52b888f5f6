//! Arithmetic beyond the exponent range of `f64`, for the indicators' slow
//! paths: distances and means whose squares, sums or powers would overflow
//! to `inf` or underflow to `0` although the result itself is representable.
//!
//! The fast paths of the indicators compute as they always did and only fall
//! back to these helpers when an intermediate value is not a normal finite
//! number, so results in the ordinary range are unchanged to the bit.

/// `x = m · 2^e` with `0.5 <= |m| < 1`, for finite non-zero `x` (subnormals
/// included); `(x, 0)` for zero and non-finite `x`.
pub(crate) fn frexp(x: f64) -> (f64, i32) {
    if x == 0.0 || !x.is_finite() {
        return (x, 0);
    }
    const EXPONENT: u64 = 0x7ff << 52;
    let (x, shift) = if x.abs() < f64::MIN_POSITIVE {
        // Subnormal: make it normal first (exact).
        (x * pow2(54), -54)
    } else {
        (x, 0)
    };
    let bits = x.to_bits();
    let biased = ((bits & EXPONENT) >> 52) as i32;
    let m = f64::from_bits((bits & !EXPONENT) | (1022 << 52));
    (m, biased - 1022 + shift)
}

/// `2^n` for `-1022 <= n <= 1023` (a normal number), exactly.
fn pow2(n: i32) -> f64 {
    debug_assert!((-1022..=1023).contains(&n));
    f64::from_bits(((n + 1023) as u64) << 52)
}

/// `x · 2^e`, rounded once (to a subnormal or zero if it is that small, to
/// `±inf` if it is too large).
pub(crate) fn ldexp(x: f64, e: i32) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let (m, k) = frexp(x);
    let t = k.saturating_add(e);
    if t > 1024 {
        f64::INFINITY.copysign(x)
    } else if t >= -1021 {
        // `2m` in [1, 2) times a normal power of two: exact.
        (2.0 * m) * pow2(t - 1)
    } else if t >= -1100 {
        // `m · 2^(t + 1074)` is normal and exact; the one multiplication by
        // the smallest subnormal rounds it once.
        (m * pow2(t + 1074)) * f64::from_bits(1)
    } else {
        0.0_f64.copysign(x)
    }
}

/// A non-negative number `m · 2^e` (`m = 0` or `0.5 <= m < 1`) whose exponent
/// is an `i32`: finite far beyond `f64::MAX` and non-zero far below the
/// smallest subnormal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Wide {
    m: f64,
    e: i32,
}

impl Wide {
    pub(crate) const ZERO: Wide = Wide { m: 0.0, e: 0 };

    /// `x` (finite, `>= 0`).
    pub(crate) fn new(x: f64) -> Self {
        debug_assert!(x.is_finite() && x >= 0.0);
        let (m, e) = frexp(x);
        Self { m, e }
    }

    /// `2^e · x` (`x` finite, `>= 0`).
    pub(crate) fn scaled(x: f64, e: i32) -> Self {
        let mut w = Self::new(x);
        if w.m != 0.0 {
            w.e = w.e.saturating_add(e);
        }
        w
    }

    pub(crate) fn is_zero(self) -> bool {
        self.m == 0.0
    }

    /// `self · x` (`x` finite, `>= 0`).
    pub(crate) fn mul(self, x: f64) -> Self {
        let (m, e) = frexp(self.m * x);
        if m == 0.0 {
            return Self::ZERO;
        }
        Self {
            m,
            e: e.saturating_add(self.e),
        }
    }

    /// `self · other`.
    pub(crate) fn mul_wide(self, other: Wide) -> Self {
        let (m, e) = frexp(self.m * other.m);
        if m == 0.0 {
            return Self::ZERO;
        }
        Self {
            m,
            e: e.saturating_add(self.e).saturating_add(other.e),
        }
    }

    /// `self / other` as an `f64` (`other` non-zero; for `self <= other` a
    /// value in `[0, 1]`, exact up to one rounding).
    pub(crate) fn ratio(self, other: Wide) -> f64 {
        debug_assert!(!other.is_zero());
        if self.is_zero() {
            return 0.0;
        }
        ldexp(self.m / other.m, self.e.saturating_sub(other.e))
    }

    /// The nearest `f64`: `inf` if the value is too large, a subnormal or 0
    /// if it is that small.
    pub(crate) fn to_f64(self) -> f64 {
        ldexp(self.m, self.e)
    }

    /// The larger of two.
    pub(crate) fn max(self, other: Wide) -> Wide {
        if self.less_than(other) {
            other
        } else {
            self
        }
    }

    /// The smaller of two.
    pub(crate) fn min(self, other: Wide) -> Wide {
        if other.less_than(self) {
            other
        } else {
            self
        }
    }

    fn less_than(self, other: Wide) -> bool {
        match (self.is_zero(), other.is_zero()) {
            (_, true) => false,
            (true, false) => true,
            (false, false) => self.e < other.e || (self.e == other.e && self.m < other.m),
        }
    }

    /// `base^exponent` for finite `base > 0` and finite `exponent`, also
    /// where the `f64` power overflows or underflows (then through
    /// `2^(exponent · log2 base)`, with a relative error of about
    /// `|exponent · log2 base| · 2^-53`).
    pub(crate) fn powf(base: f64, exponent: f64) -> Wide {
        let direct = base.powf(exponent);
        if direct.is_normal() {
            return Wide::new(direct);
        }
        let l = exponent * base.log2();
        if !l.is_finite() {
            // An exponent of ±inf (a power of 1e-320 or so): the value is
            // beyond every range that matters here.
            return if l > 0.0 {
                Wide::scaled(1.0, i32::MAX)
            } else {
                Wide::ZERO
            };
        }
        let whole = l.floor();
        // Beyond the i32 range the value is 0 or "infinite" for every use here.
        let e = whole.clamp(f64::from(i32::MIN), f64::from(i32::MAX)) as i32;
        Wide::scaled((l - whole).exp2(), e)
    }
}

/// The Euclidean (`L1 = false`) or Manhattan (`L1 = true`) norm of the
/// vector `component(u_k, v_k)` as a [`Wide`], without overflow or harmful
/// underflow: components that overflow (values of opposite signs near
/// `±f64::MAX`) are taken in halves, and the norm is scaled by the largest
/// component, as `hypot` does.
pub(crate) fn wide_norm<const L1: bool>(
    u: &[f64],
    v: &[f64],
    component: impl Fn(f64, f64) -> f64,
) -> Wide {
    let largest = |half: bool| {
        u.iter()
            .zip(v)
            .map(|(&x, &y)| {
                if half {
                    component(x * 0.5, y * 0.5).abs()
                } else {
                    component(x, y).abs()
                }
            })
            .fold(0.0, f64::max)
    };
    let mut half = false;
    let mut t = largest(false);
    if !t.is_finite() {
        half = true;
        t = largest(true);
    }
    if t == 0.0 {
        return Wide::ZERO;
    }
    let sum: f64 = u
        .iter()
        .zip(v)
        .map(|(&x, &y)| {
            let c = if half {
                component(x * 0.5, y * 0.5)
            } else {
                component(x, y)
            };
            let r = c.abs() / t;
            if L1 {
                r
            } else {
                r * r
            }
        })
        .sum();
    let norm = if L1 { sum } else { sum.sqrt() };
    Wide::scaled(t, i32::from(half)).mul(norm)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frexp_and_ldexp_invert_each_other() {
        for x in [
            1.0,
            -3.5,
            f64::MAX,
            f64::MIN_POSITIVE,
            f64::from_bits(1),
            f64::from_bits(0x000f_ffff_ffff_ffff),
            1e-300,
            1e300,
        ] {
            let (m, e) = frexp(x);
            assert!((0.5..1.0).contains(&m.abs()), "{x}: {m}");
            assert_eq!(ldexp(m, e).to_bits(), x.to_bits(), "{x}");
        }
        assert_eq!(ldexp(1.0, 1024), f64::INFINITY);
        assert_eq!(ldexp(1.0, 1023), 2f64.powi(1023));
        assert_eq!(ldexp(1.0, -1074), f64::from_bits(1));
        assert_eq!(ldexp(1.0, -1076), 0.0);
        // 0.75 · 2^-1073 = 1.5 · 2^-1074 rounds to even: 2 · 2^-1074.
        assert_eq!(ldexp(0.75, -1073), f64::from_bits(2));
        assert_eq!(ldexp(3.0, -2000), 0.0);
        assert_eq!(ldexp(f64::from_bits(1), 1074), 1.0);
    }

    #[test]
    fn wide_values_order_and_convert() {
        let big = Wide::scaled(1.5, 2000);
        let small = Wide::scaled(1.5, -2000);
        assert!(Wide::ZERO.less_than(small) && small.less_than(Wide::new(1.0)));
        assert!(Wide::new(1.0).less_than(big));
        assert_eq!(big.to_f64(), f64::INFINITY);
        assert_eq!(small.to_f64(), 0.0);
        assert_eq!(small.ratio(small), 1.0);
        assert_eq!(Wide::new(3.0).ratio(Wide::new(4.0)), 0.75);
        assert_eq!(big.mul_wide(small).to_f64(), 2.25);
        // Powers beyond the f64 range keep their exponent.
        let tiny = Wide::powf(1e-200, 2.0);
        let huge = Wide::powf(1e200, 2.0);
        assert_eq!((tiny.to_f64(), huge.to_f64()), (0.0, f64::INFINITY));
        assert!((tiny.mul_wide(huge).to_f64() - 1.0).abs() < 1e-12);
        assert_eq!(Wide::powf(0.25, 0.5), Wide::new(0.5));
    }

    #[test]
    fn wide_norm_neither_overflows_nor_underflows() {
        let d = |x: f64, y: f64| x - y;
        let n = wide_norm::<false>(&[3e200, 3e200], &[1e200, 1e200], d).to_f64();
        assert!((n / (8f64.sqrt() * 1e200) - 1.0).abs() < 1e-15, "{n}");
        let n = wide_norm::<false>(&[3e-200, 0.0], &[0.0, 4e-200], d).to_f64();
        assert!((n / 5e-200 - 1.0).abs() < 1e-15, "{n}");
        // Components that overflow are halved.
        let n = wide_norm::<true>(&[f64::MAX], &[-f64::MAX], d);
        assert_eq!(n.ratio(Wide::new(f64::MAX)), 2.0);
        assert!(wide_norm::<false>(&[1.0, 2.0], &[1.0, 2.0], d).is_zero());
    }
}
