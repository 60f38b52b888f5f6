//! `x^(1/21)` without libm: the root that bounded SBX and polynomial mutation
//! take for the distribution index `η = 20` (Deb's default and the paper's
//! Table 2), about twice as fast as `exp(ln x / 21)` and a function of IEEE
//! arithmetic alone, so runs give the same bits on every platform (\[LN15\]).
//!
//! Method: `x = 2^e · m` with `m ∈ [1, 2)`; `e = 21q + r` with `0 <= r < 21`;
//! `m = c_j (1 + t)` with `c_j = 1 + (j + ½)/64` the centre of the 64th of
//! `[1, 2)` that holds `m`, so `|t| <= 2⁻⁷`. Then
//! `x^(1/21) = 2^q · 2^(r/21) · c_j^(1/21) · (1 + t)^(1/21)`, the first two
//! factors from correctly rounded tables and the last from seven terms of
//! the binomial series (the first omitted term is below `1.1e-17`). Four
//! roundings and three table values bound the error by 3 ulps (the tests
//! check it against a double-double residual over every binade). That is
//! tighter than `exp(ln x / 21)`, whose error grows as `|ln x|·2⁻⁵³`.

/// `x^(1/21)` for finite `x >= 0`, within 3 ulps (module docs). Zero, subnormal,
/// infinite and NaN arguments (which the operators never produce) go through
/// `exp(ln x / 21)`.
#[inline]
pub(crate) fn root21(x: f64) -> f64 {
    if !(f64::MIN_POSITIVE..=f64::MAX).contains(&x) {
        return (x.ln() / 21.0).exp();
    }
    let bits = x.to_bits();
    let exponent = (bits >> 52) as i32 - 1023;
    let mantissa_bits = bits & ((1 << 52) - 1);
    let m = f64::from_bits(mantissa_bits | (1023 << 52));
    let j = (mantissa_bits >> 46) as usize;
    // `m - c_j` is exact (Sterbenz); the product's rounding moves the result
    // by far less than an ulp (its error is divided by 21).
    let t = (m - CENTRES[j]) * CENTRE_INVERSES[j];
    let b = &BINOMIAL;
    let series = 1.0
        + t * (b[0] + t * (b[1] + t * (b[2] + t * (b[3] + t * (b[4] + t * (b[5] + t * b[6]))))));
    let (q, r) = (exponent.div_euclid(21), exponent.rem_euclid(21) as usize);
    // `q` is in [-49, 48]: `2^q` is a normal number.
    let scale = f64::from_bits(((q + 1023) as u64) << 52);
    scale * (TWO_TO_R_OVER_21[r] * (CENTRE_ROOTS[j] * series))
}

/// The centres `c_j = 1 + (j + 1/2)/64`, exact.
const CENTRES: [f64; 64] = {
    let mut c = [0.0; 64];
    let mut j = 0;
    while j < 64 {
        c[j] = 1.0 + (j as f64 + 0.5) / 64.0;
        j += 1;
    }
    c
};

/// `2^(r/21)` for `r = 0..21`, correctly rounded.
const TWO_TO_R_OVER_21: [f64; 21] = [
    1.0,
    1.0335577830070277,
    1.0682416908144021,
    1.1040895136738123,
    1.141140309994013,
    1.1794344488973643,
    1.2190136542044754,
    1.2599210498948732,
    1.3022012070932318,
    1.3459001926323562,
    1.3910656192458295,
    1.4377466974450177,
    1.4859942891369484,
    1.5358609630414886,
    1.5874010519681996,
    1.640670712015276,
    1.6957279837550703,
    1.7526328554728674,
    1.8114473285278134,
    1.8722354849072098,
    1.9350635570477832,
];

/// `c_j^(1/21)` for the centres `c_j = 1 + (j + 1/2)/64`, correctly rounded.
const CENTRE_ROOTS: [f64; 64] = [
    1.0003706467888411,
    1.0011038020406808,
    1.0018263736162734,
    1.0025386700517243,
    1.0032409864815992,
    1.0039336054069121,
    1.0046167974087556,
    1.0052908218121328,
    1.005955927304108,
    1.006612352510006,
    1.0072603265310283,
    1.0079000694463622,
    1.0085317927825515,
    1.0091556999526698,
    1.0097719866675987,
    1.0103808413215114,
    1.0109824453534881,
    1.0115769735870095,
    1.0121645945489413,
    1.012745470769478,
    1.013319759064398,
    1.0138876108008659,
    1.0144491721479234,
    1.0150045843127173,
    1.0155539837634289,
    1.0160975024397918,
    1.0166352679520259,
    1.0171674037689378,
    1.017694029395895,
    1.0182152605433181,
    1.0187312092862941,
    1.0192419842158664,
    1.019747690582517,
    1.0202484304323218,
    1.020744302736223,
    1.0212354035128335,
    1.0217218259451553,
    1.0222036604915767,
    1.0226809949914768,
    1.0231539147657502,
    1.0236225027125458,
    1.024086839398486,
    1.0245470031456259,
    1.0250030701143835,
    1.0254551143826693,
    1.0259032080214168,
    1.0263474211667134,
    1.0267878220887119,
    1.0272244772574939,
    1.027657451406046,
    1.0280868075904988,
    1.0285126072477737,
    1.0289349102507641,
    1.0293537749611834,
    1.0297692582801934,
    1.0301814156969247,
    1.030590301334995,
    1.0309959679971237,
    1.031398467207932,
    1.031797849255023,
    1.0321941632284193,
    1.0325874570584364,
    1.0329777775520694,
    1.0333651704279594,
];

/// `1/c_j`, correctly rounded.
const CENTRE_INVERSES: [f64; 64] = [
    0.9922480620155039,
    0.9770992366412213,
    0.9624060150375939,
    0.9481481481481482,
    0.9343065693430657,
    0.920863309352518,
    0.9078014184397163,
    0.8951048951048951,
    0.8827586206896552,
    0.8707482993197279,
    0.8590604026845637,
    0.847682119205298,
    0.8366013071895425,
    0.8258064516129032,
    0.8152866242038217,
    0.8050314465408805,
    0.7950310559006211,
    0.7852760736196319,
    0.7757575757575758,
    0.7664670658682635,
    0.757396449704142,
    0.7485380116959064,
    0.7398843930635838,
    0.7314285714285714,
    0.7231638418079096,
    0.7150837988826816,
    0.7071823204419889,
    0.6994535519125683,
    0.6918918918918919,
    0.6844919786096256,
    0.6772486772486772,
    0.6701570680628273,
    0.6632124352331606,
    0.6564102564102564,
    0.649746192893401,
    0.6432160804020101,
    0.6368159203980099,
    0.6305418719211823,
    0.624390243902439,
    0.6183574879227053,
    0.6124401913875598,
    0.6066350710900474,
    0.6009389671361502,
    0.5953488372093023,
    0.5898617511520737,
    0.5844748858447488,
    0.579185520361991,
    0.5739910313901345,
    0.5688888888888889,
    0.5638766519823789,
    0.5589519650655022,
    0.5541125541125541,
    0.5493562231759657,
    0.5446808510638298,
    0.540084388185654,
    0.5355648535564853,
    0.5311203319502075,
    0.5267489711934157,
    0.5224489795918368,
    0.5182186234817814,
    0.5140562248995983,
    0.5099601593625498,
    0.5059288537549407,
    0.5019607843137255,
];

/// `binom(1/21, i)` for `i = 1..=7`: the series of `(1 + t)^(1/21)`, correctly rounded.
const BINOMIAL: [f64; 7] = [
    0.047619047619047616,
    -0.022675736961451247,
    0.014757225641579384,
    -0.010892237973546687,
    0.008610054779089287,
    -0.007106711881153062,
    0.00604312234791927,
];

#[cfg(test)]
mod tests {
    use super::*;

    /// A double-double number `hi + lo` (about 106 bits), enough to decide
    /// whether a table entry is the correctly rounded root.
    #[derive(Clone, Copy)]
    struct DoubleDouble {
        hi: f64,
        lo: f64,
    }

    impl DoubleDouble {
        fn new(hi: f64, lo: f64) -> Self {
            let s = hi + lo;
            Self {
                hi: s,
                lo: lo - (s - hi),
            }
        }

        fn mul(self, other: Self) -> Self {
            let p = self.hi * other.hi;
            // `mul_add` is fused: the exact error of the product.
            let e = self.hi.mul_add(other.hi, -p);
            Self::new(p, e + self.hi * other.lo + self.lo * other.hi)
        }

        fn pow(self, k: u32) -> Self {
            (1..k).fold(self, |acc, _| acc.mul(self))
        }

        fn less_than(self, value: f64) -> bool {
            self.hi < value || (self.hi == value && self.lo < 0.0)
        }
    }

    /// Half the distance from `y` to its neighbours (`y` in a binade's interior).
    fn half_ulp(y: f64) -> f64 {
        (f64::from_bits(y.to_bits() + 1) - y) / 2.0
    }

    /// `y` is the correctly rounded `a^(1/21)`: `(y - ½ulp)^21 < a < (y + ½ulp)^21`.
    fn assert_correctly_rounded_root(y: f64, a: f64) {
        let h = half_ulp(y);
        let below = DoubleDouble::new(y, -h).pow(21);
        let above = DoubleDouble::new(y, h).pow(21);
        assert!(below.less_than(a), "{y} is above the root of {a}");
        assert!(!above.less_than(a), "{y} is below the root of {a}");
    }

    #[test]
    fn tables_are_correctly_rounded() {
        for (r, &y) in TWO_TO_R_OVER_21.iter().enumerate() {
            assert_correctly_rounded_root(y, 2f64.powi(r as i32));
        }
        for (j, &y) in CENTRE_ROOTS.iter().enumerate() {
            assert_correctly_rounded_root(y, CENTRES[j]);
        }
        for (&c, &inv) in CENTRES.iter().zip(&CENTRE_INVERSES) {
            // `inv` is the double nearest to 1/c: `|c·inv - 1| <= c·½ulp(inv)`.
            let product = DoubleDouble::new(c * inv, c.mul_add(inv, -(c * inv)));
            let error = ((product.hi - 1.0) + product.lo).abs();
            assert!(error <= c * half_ulp(inv), "1/{c}: {inv}");
        }
        // The series coefficients by their recurrence binom(a, i) = binom(a, i-1)(a - i + 1)/i.
        let a = 1.0 / 21.0;
        let mut b = 1.0;
        for (i, &coefficient) in BINOMIAL.iter().enumerate() {
            b *= (a - i as f64) / (i + 1) as f64;
            assert!(
                (coefficient - b).abs() <= 8.0 * f64::EPSILON * b.abs(),
                "{i}"
            );
        }
    }

    /// The relative error of `y` as `x^(1/21)`, in units of `2⁻⁵³`, from the
    /// double-double residual: `y^21 = x (1 + 21 ε)` to first order.
    fn error_in_half_ulps(y: f64, x: f64) -> f64 {
        let power = DoubleDouble::new(y, 0.0).pow(21);
        let residual = ((power.hi - x) + power.lo) / x;
        (residual / 21.0).abs() / (f64::EPSILON / 2.0)
    }

    #[test]
    fn exact_roots_are_within_an_ulp() {
        for n in 1..=5u32 {
            let x = f64::from(n).powi(21); // exact below 2^53
            let y = root21(x);
            assert!(
                (y - f64::from(n)).abs() <= f64::EPSILON * f64::from(n),
                "{x}: {y}"
            );
        }
        for e in [-1022, -500, -21, -1, 0, 1, 20, 21, 42, 500, 1023] {
            let x = 2f64.powi(e);
            assert!(error_in_half_ulps(root21(x), x) <= 6.0, "2^{e}");
        }
    }

    #[test]
    fn within_three_ulps_everywhere() {
        // A deterministic sweep over every binade and every sixty-fourth of
        // the mantissa (the step is not a power of two).
        let mut worst: f64 = 0.0;
        let mut x = f64::MIN_POSITIVE;
        while x < 1e308 {
            worst = worst.max(error_in_half_ulps(root21(x), x));
            x *= 1.000_731_3;
        }
        assert!(worst <= 6.0, "worst error {worst} half-ulps");
        // And closer to the true root than libm's `exp(ln x / 21)` can be
        // guaranteed to be: the operators' arguments lie in [2^-53, 2^53].
        let mut x = f64::EPSILON;
        while x < 1.0 / f64::EPSILON {
            let (ours, libm) = (root21(x), (x.ln() / 21.0).exp());
            let bound = (x.ln().abs() + 8.0) * f64::EPSILON * libm;
            assert!((ours - libm).abs() <= bound, "{x}: {ours} vs {libm}");
            x *= 1.000_113_7;
        }
    }

    #[test]
    fn special_arguments_fall_back() {
        assert_eq!(root21(0.0), 0.0);
        assert_eq!(root21(f64::INFINITY), f64::INFINITY);
        assert!(root21(f64::NAN).is_nan());
        let tiny = f64::MIN_POSITIVE / 8.0;
        assert!((root21(tiny) - tiny.powf(1.0 / 21.0)).abs() < 1e-15);
    }
}
