//! Hostile input to the public API of loft-indicators (issue 18): values at
//! and beyond the edges of the `f64` range (overflow and underflow of
//! distances, powers, sums and volumes), NaN and infinities, ragged and
//! empty shapes; the cost limit of the exact hypervolume and its
//! Monte-Carlo estimate. Every call returns a typed error or the right
//! value, never `inf`, NaN or a panic.

mod common;

use common::*;
use loft_core::seeding::rng_from_seed;
use loft_indicators::*;
use proptest::prelude::*;
use rand::Rng;

/// `x · 2^s` by exact steps (but the last, which may round into the
/// subnormal range).
fn scale2(x: f64, s: i32) -> f64 {
    let mut x = x;
    let mut s = s;
    while s > 1000 {
        x *= 2f64.powi(1000);
        s -= 1000;
    }
    while s < -1000 {
        x *= 2f64.powi(-1000);
        s += 1000;
    }
    x * 2f64.powi(s)
}

/// `a` and `b` agree to `rel` relative, or both are below the subnormal
/// noise floor `2^-1060`.
fn agree(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()) + 2f64.powi(-1060)
}

/// The Euclidean norm of `component(u_k, v_k)` by `f64::hypot` (an
/// independent implementation), the components halved if one overflows.
/// `inf` if the norm exceeds `f64::MAX`.
fn hypot_norm(u: &[f64], v: &[f64], component: impl Fn(f64, f64) -> f64) -> f64 {
    let plain: Vec<f64> = u.iter().zip(v).map(|(&x, &y)| component(x, y)).collect();
    if plain.iter().all(|d| d.is_finite()) {
        plain.iter().fold(0.0, |acc, &d| acc.hypot(d))
    } else {
        let half = u
            .iter()
            .zip(v)
            .map(|(&x, &y)| component(x * 0.5, y * 0.5))
            .fold(0.0, |acc: f64, d| acc.hypot(d));
        2.0 * half
    }
}

/// The mean of non-negative values without overflow (`inf` only if the
/// mean itself exceeds `f64::MAX`).
fn mean(values: &[f64]) -> f64 {
    let n = values.len() as f64;
    let sum: f64 = values.iter().sum();
    if sum.is_finite() {
        sum / n
    } else {
        2.0 * (values.iter().map(|v| v * 0.5).sum::<f64>() / n)
    }
}

/// Reference `GD_1`-type mean over `outer` of the nearest distance in `inner`.
fn reference_mean_distance(
    outer: &[f64],
    inner: &[f64],
    m: usize,
    component: impl Fn(f64, f64) -> f64 + Copy,
) -> f64 {
    let nearest: Vec<f64> = outer
        .chunks_exact(m)
        .map(|u| {
            inner
                .chunks_exact(m)
                .map(|v| hypot_norm(u, v, component))
                .fold(f64::INFINITY, f64::min)
        })
        .collect();
    mean(&nearest)
}

fn difference(x: f64, y: f64) -> f64 {
    x - y
}

// ---------------------------------------------------------------------------
// Regression tests: the cases of issue 18 as reproduced.
// ---------------------------------------------------------------------------

/// Item 15: IGD of `1e200` coordinates was `inf` (true 2.83e200).
#[test]
fn igd_of_1e200_coordinates_is_the_true_distance() {
    let a = [1e200, 1e200];
    let z = [3e200, 3e200];
    let truth = 2e200 * 2f64.sqrt(); // 2.8284271247461903e200
    for value in [
        igd(&a, &z, 2).unwrap(),
        gd(&a, &z, 2).unwrap(),
        igd_plus(&z, &a, 2).unwrap(),
        gd_plus(&z, &a, 2).unwrap(),
    ] {
        assert!(agree(value, truth, 1e-15), "{value:e}");
    }
    // A dominates Z: its plus distances are 0.
    assert_eq!(igd_plus(&a, &z, 2).unwrap(), 0.0);
    assert_eq!(gd_plus(&a, &z, 2).unwrap(), 0.0);
    // Powers: GD_2 and Van Veldhuizen's GD of one distance are the distance.
    let p2 = DistanceParams::new().power(2.0);
    assert!(agree(gd_with(&a, &z, 2, p2).unwrap(), truth, 1e-15));
    assert!(agree(
        igd_with(&a, &z, 2, p2.variant(GdVariant::VanVeldhuizen)).unwrap(),
        truth,
        1e-15
    ));
    // Sums that overflow: four distances of 1e308 have mean 1e308.
    let far = [0.0, 0.0, 0.0, 0.0];
    let near = [1e308, 1e308, 1e308, 1e308];
    assert!(agree(gd(&far, &near, 1).unwrap(), 1e308, 1e-15));
    assert!(agree(igd(&far, &near, 1).unwrap(), 1e308, 1e-15));
}

/// Item 15: distances of `1e-200` gave 0 (their squares underflow).
#[test]
fn distances_of_1e_minus_200_are_not_zero() {
    let a = [0.0, 1e-200];
    let z = [0.0, 0.0];
    for value in [
        igd(&a, &z, 2).unwrap(),
        gd(&a, &z, 2).unwrap(),
        igd_plus(&a, &z, 2).unwrap(),
        gd_plus(&a, &z, 2).unwrap(),
    ] {
        assert!(agree(value, 1e-200, 1e-15), "{value:e}");
    }
    // Z dominates A... the other way round: the plus distances are 0.
    assert_eq!(igd_plus(&z, &a, 2).unwrap(), 0.0);
    let p2 = DistanceParams::new().power(2.0);
    assert!(agree(gd_with(&a, &z, 2, p2).unwrap(), 1e-200, 1e-15));
    // 3-4-5 at 1e-200.
    assert!(agree(
        igd(&[3e-200, 0.0], &[0.0, 4e-200], 2).unwrap(),
        5e-200,
        1e-15
    ));
    // A point exactly on the front is at distance 0, tiny ones are not.
    let front = [0.0, 0.0, 1e-300, 0.0];
    assert!(agree(igd(&[0.0, 0.0], &front, 2).unwrap(), 0.5e-300, 1e-15));
    assert_eq!(gd(&[0.0, 0.0], &front, 2).unwrap(), 0.0);
    // Subnormal distances are as exact as the format allows.
    let tiny = f64::from_bits(3);
    assert_eq!(igd(&[tiny], &[0.0], 1).unwrap(), tiny);
}

#[test]
fn values_beyond_f64_max_are_an_error_not_inf() {
    let max = f64::MAX;
    let not_representable =
        |r: Result<f64>| matches!(r, Err(IndicatorError::NotRepresentable { .. }));
    assert!(not_representable(igd(&[max, 0.0], &[-max, 0.0], 2)));
    assert!(not_representable(gd(&[max, max], &[0.0, 0.0], 2)));
    assert!(not_representable(igd_plus(&[max, max], &[-max, -max], 2)));
    assert!(not_representable(gd_plus(&[max, max], &[-max, -max], 2)));
    // Van Veldhuizen's GD_p of four distances d is 4^(1/p − 1) d: beyond
    // f64::MAX for p = 0.01 and d = 1e300; the power mean is d.
    let p = DistanceParams::new().power(0.01);
    let four = [0.0; 4];
    assert!(not_representable(gd_with(
        &four,
        &[1e300],
        1,
        p.variant(GdVariant::VanVeldhuizen)
    )));
    assert!(agree(gd_with(&four, &[1e300], 1, p).unwrap(), 1e300, 1e-12));
    assert!(not_representable(additive_epsilon(&[max], &[-max], 1)));
    assert!(not_representable(additive_epsilon(&[-max], &[max], 1)));
    // Nearest neighbours 2 MAX, 0, 0: SP = sqrt(4/3) MAX.
    assert!(not_representable(spacing(&[-max, max, max], 1)));
    assert!(not_representable(hypervolume(
        &[-max, -max],
        2,
        &[max, max]
    )));
    assert!(not_representable(hypervolume(&[-max], 1, &[max])));
    // `loft hv` near f64::MAX: (7e307)² does not fit.
    assert!(not_representable(hypervolume(
        &[1e308, 1e308],
        2,
        &[1.7e308, 1.7e308]
    )));
    let message = hypervolume(&[-max], 1, &[max]).unwrap_err().to_string();
    assert!(
        message.contains("hypervolume") && message.contains("f64::MAX"),
        "{message}"
    );
    // But the values that fit are computed.
    assert_eq!(additive_epsilon(&[max], &[0.0], 1).unwrap(), max);
    assert!(agree(igd(&[max], &[0.0], 1).unwrap(), max, 1e-15));
    assert!(agree(spacing(&[-max, 0.0, max], 1).unwrap(), 0.0, 0.0));
    // Nearest neighbours 1.5 MAX, MAX / 2, MAX / 2: SP = MAX / sqrt(3).
    let sp = spacing(&[-max, max, 0.5 * max], 1).unwrap();
    assert!(agree(sp, max / 3f64.sqrt(), 1e-15), "{sp:e}");
}

#[test]
fn spacing_and_spread_of_huge_and_tiny_sets() {
    // Nearest neighbours 1, 1, 2 (× scale): mean 4/3, deviations 1/3, 1/3,
    // 2/3: SP = sqrt((1/9 + 1/9 + 4/9) / 2) = 1/sqrt(3).
    for scale in [1.0, 1e300, 1e-300, 1e-310] {
        let points = [0.0, scale, 3.0 * scale];
        let truth = scale / 3f64.sqrt();
        for distance in [SpacingDistance::Manhattan, SpacingDistance::Euclidean] {
            let sp = spacing_with(&points, 1, distance).unwrap();
            let tol = if scale < 1e-300 { 1e-9 } else { 1e-15 };
            assert!(agree(sp, truth, tol), "{scale:e} {distance:?}: {sp:e}");
        }
    }
    // Deb's spread is a ratio of distances: the same at every scale.
    let a = [0.0, 1.0, 0.25, 0.6, 0.5, 0.5, 1.0, 0.0];
    let z = [0.0, 1.2, 1.2, 0.0];
    let base = deb_spread(&a, &z, 2).unwrap();
    // (Down to 2^-1000: below, the scaled coordinates are not exact.)
    for s in [-1000, -700, -300, 300, 700, 1020] {
        let sa: Vec<f64> = a.iter().map(|&v| scale2(v, s)).collect();
        let sz: Vec<f64> = z.iter().map(|&v| scale2(v, s)).collect();
        let scaled = deb_spread(&sa, &sz, 2).unwrap();
        assert!(agree(scaled, base, 1e-14), "2^{s}: {scaled} vs {base}");
    }
}

/// Item 15: `loft hv` near `f64::MAX` gave `inf`; tiny boxes gave 0.
#[test]
fn hypervolume_near_the_edges_of_the_range_is_exact_or_an_error() {
    let max = f64::MAX;
    assert_eq!(hypervolume(&[0.0, 0.0], 2, &[max, 0.5]).unwrap(), max / 2.0);
    // Extent 2 MAX (beyond f64) times 1e-300: 3.6e8.
    let v = hypervolume(&[-max, 0.0], 2, &[max, 1e-300]).unwrap();
    assert!(agree(v, 2.0 * 1e-300 * max, 1e-15), "{v:e}");
    // Products that underflow on the way.
    let v = hypervolume(&[0.0, 0.0, 0.0], 3, &[1e-200, 1e-200, 1e300]).unwrap();
    assert!(agree(v, 1e-100, 1e-14), "{v:e}");
    let v = hypervolume(&[0.0, 0.0], 2, &[1e-160, 1e-160]).unwrap();
    assert!(agree(v, 1e-320, 1e-3), "{v:e}");
    // Every algorithm and number of objectives, at huge and tiny scales:
    // the unit-cube staircase has volume 1 - Π... computed exactly at scale.
    let mut rng = rng_from_seed(18);
    for m in 1..=6 {
        let n = 8;
        let points: Vec<f64> = (0..n * m).map(|_| rng.random::<f64>()).collect();
        let reference = vec![1.0; m];
        let base = hypervolume(&points, m, &reference).unwrap();
        assert!(base > 0.0);
        let shifts: Vec<i32> = (0..m)
            .map(|k| [900, -900, 500, -500, 1000, -1000][k])
            .collect();
        let total: i32 = shifts.iter().sum();
        let scaled_points: Vec<f64> = points
            .iter()
            .enumerate()
            .map(|(i, &v)| scale2(v, shifts[i % m]))
            .collect();
        let scaled_reference: Vec<f64> = (0..m).map(|k| scale2(1.0, shifts[k])).collect();
        let expected = scale2(base, total);
        let mut algorithms = vec![HypervolumeAlgorithm::Auto];
        if m >= 2 {
            algorithms.extend([HypervolumeAlgorithm::Wfg, HypervolumeAlgorithm::WfgBounded]);
        }
        for algorithm in algorithms {
            let got = hypervolume_with(&scaled_points, m, &scaled_reference, algorithm).unwrap();
            assert!(
                agree(got, expected, 1e-12),
                "m = {m} {algorithm:?}: {got:e} vs {expected:e}"
            );
        }
    }
}

/// Item 9: `loft hv` on 15 columns × 100 rows ran for over 60 s. The
/// limited entry refuses it at once, naming M, N and the limit.
#[test]
fn exact_hypervolume_is_refused_above_the_work_limit() {
    let mut rng = rng_from_seed(9);
    let points: Vec<f64> = (0..15 * 100).map(|_| rng.random::<f64>()).collect();
    let reference = [1.1; 15];
    let err = hypervolume_limited(&points, 15, &reference, HYPERVOLUME_WORK_LIMIT).unwrap_err();
    match err {
        IndicatorError::TooCostly {
            objectives,
            points,
            work,
            limit,
        } => {
            assert_eq!(
                (objectives, points, limit),
                (15, 100, HYPERVOLUME_WORK_LIMIT)
            );
            assert_eq!(work, hypervolume_work(100, 15));
        }
        other => panic!("{other:?}"),
    }
    let message = hypervolume_limited(&points, 15, &reference, HYPERVOLUME_WORK_LIMIT)
        .unwrap_err()
        .to_string();
    for part in ["100 points", "15 objectives", "1.00e9", "Monte-Carlo"] {
        assert!(message.contains(part), "{message}");
    }
    // Only the points inside the reference box count.
    let mut few = points.clone();
    for row in few.chunks_exact_mut(15).skip(10) {
        row[0] = 2.0;
    }
    let limited = hypervolume_limited(&few, 15, &reference, HYPERVOLUME_WORK_LIMIT).unwrap();
    assert_eq!(limited, hypervolume(&few[..150], 15, &reference).unwrap());
    // Input errors come first; bad limits are errors.
    let mut bad = points.clone();
    bad[7] = f64::NAN;
    assert!(matches!(
        hypervolume_limited(&bad, 15, &reference, HYPERVOLUME_WORK_LIMIT),
        Err(IndicatorError::NonFinite {
            row: 0,
            column: 7,
            ..
        })
    ));
    for limit in [f64::NAN, 0.0, -1.0, f64::NEG_INFINITY] {
        assert!(matches!(
            hypervolume_limited(&few, 15, &reference, limit),
            Err(IndicatorError::InvalidWorkLimit { .. })
        ));
    }
    let front = [0.0, 1.0, 0.5, 0.5, 1.0, 0.0];
    assert_eq!(
        hypervolume_limited(&front, 2, &[2.0, 2.0], f64::INFINITY).unwrap(),
        3.25
    );
}

#[test]
fn the_work_limit_admits_the_documented_sizes() {
    let admitted = |n, m| hypervolume_work(n, m) <= HYPERVOLUME_WORK_LIMIT;
    for (n, m) in [
        (39_000_000, 2),
        (39_000_000, 3),
        (31_000, 4),
        (31_000, 5),
        (3_900, 6),
    ] {
        assert!(admitted(n, m), "{n} × {m}");
    }
    for (n, m) in [(370, 8), (100, 10), (25, 15), (1_000_000_000, 1)] {
        assert!(admitted(n, m), "{n} × {m}");
    }
    for (n, m) in [
        (41_000_000, 2),
        (32_000, 4),
        (32_000, 5),
        (4_100, 6),
        (380, 8),
        (101, 10),
        (26, 15),
    ] {
        assert!(!admitted(n, m), "{n} × {m}");
    }
    // The benchmarked sizes and the paper's fronts are admitted.
    assert!(admitted(1_000, 5) && admitted(100_000, 3) && admitted(1_000, 4));
}

/// The Monte-Carlo estimate agrees with the exact hypervolume within a few
/// standard errors (fixed seeds: the check is deterministic).
#[test]
fn monte_carlo_hypervolume_agrees_with_the_exact_value() {
    for (case, (m, n)) in [(2, 10), (3, 12), (4, 15), (5, 8), (6, 6), (8, 5)]
        .into_iter()
        .enumerate()
    {
        // Points on the unit simplex: mutually non-dominated, so no one box
        // fills the sampled box.
        let mut rng = rng_from_seed(100 + case as u64);
        let mut points = Vec::with_capacity(n * m);
        for _ in 0..n {
            let v: Vec<f64> = (0..m)
                .map(|_| -(rng.random::<f64>().max(1e-300)).ln())
                .collect();
            let sum: f64 = v.iter().sum();
            points.extend(v.iter().map(|x| x / sum));
        }
        let reference = vec![1.0; m];
        let exact = hypervolume(&points, m, &reference).unwrap();
        let brute = inclusion_exclusion_hypervolume(&points, m, &reference);
        assert!(close(exact, brute), "{exact} vs {brute}");
        let mc = hypervolume_monte_carlo(&points, m, &reference, 200_000, case as u64).unwrap();
        assert!(mc.standard_error > 0.0);
        assert!(
            (mc.value - exact).abs() < 4.0 * mc.standard_error,
            "m = {m}: {} ± {} vs {exact}",
            mc.value,
            mc.standard_error
        );
        assert!(mc.value <= mc.box_volume && exact <= mc.box_volume);
        assert_eq!(mc.samples, 200_000);
        assert_eq!(mc.value, mc.box_volume * (mc.hits as f64 / 200_000.0));
        // Four times the samples: half the error.
        let more = hypervolume_monte_carlo(&points, m, &reference, 800_000, case as u64).unwrap();
        assert!((more.standard_error / mc.standard_error - 0.5).abs() < 0.05);
    }
}

#[test]
fn monte_carlo_hypervolume_is_a_function_of_the_seed() {
    let mut rng = rng_from_seed(5);
    let points: Vec<f64> = (0..40 * 4).map(|_| rng.random::<f64>()).collect();
    let reference = [1.0; 4];
    let a = hypervolume_monte_carlo(&points, 4, &reference, 10_000, 1).unwrap();
    let b = hypervolume_monte_carlo(&points, 4, &reference, 10_000, 1).unwrap();
    let c = hypervolume_monte_carlo(&points, 4, &reference, 10_000, 2).unwrap();
    assert_eq!(a, b);
    assert_ne!(a.hits, c.hits);
    // Pinned: a change here changes every recorded Monte-Carlo result.
    let pinned = hypervolume_monte_carlo(&[0.5, 0.5], 2, &[1.0, 1.0], 1_000, 42).unwrap();
    assert_eq!(pinned.box_volume, 0.25);
    assert_eq!(pinned.hits, 1_000); // a single box is the sampled box
    let two = [0.0, 0.5, 0.5, 0.0];
    let pinned = hypervolume_monte_carlo(&two, 2, &[1.0, 1.0], 1_000, 42).unwrap();
    assert_eq!(pinned.box_volume, 1.0);
    assert_eq!(pinned.hits, PINNED_HITS);
}

/// Hits of the pinned two-box estimate (true fraction 0.75; 758 is 0.6
/// standard errors above 750).
const PINNED_HITS: u64 = 758;

/// Where the exact hypervolume is refused, the estimate is cheap.
#[test]
fn monte_carlo_runs_where_the_exact_hypervolume_is_refused() {
    let mut rng = rng_from_seed(9);
    let points: Vec<f64> = (0..15 * 100).map(|_| rng.random::<f64>()).collect();
    let reference = [1.1; 15];
    let mc = hypervolume_monte_carlo(&points, 15, &reference, 20_000, 3).unwrap();
    assert!(mc.value > 0.0 && mc.value <= mc.box_volume && mc.standard_error > 0.0);
}

#[test]
fn monte_carlo_rejects_bad_sample_counts_and_input() {
    for samples in [0, MONTE_CARLO_MAX_SAMPLES + 1, u64::MAX] {
        assert_eq!(
            hypervolume_monte_carlo(&[0.0, 0.0], 2, &[1.0, 1.0], samples, 0),
            Err(IndicatorError::InvalidSamples {
                samples,
                max: MONTE_CARLO_MAX_SAMPLES
            })
        );
    }
    assert!(matches!(
        hypervolume_monte_carlo(&[0.0, f64::NAN], 2, &[1.0, 1.0], 10, 0),
        Err(IndicatorError::NonFinite { .. })
    ));
    assert!(matches!(
        hypervolume_monte_carlo(&[0.0, 0.0], 2, &[1.0], 10, 0),
        Err(IndicatorError::ReferenceLength { .. })
    ));
    let empty = hypervolume_monte_carlo(&[], 3, &[1.0; 3], 10, 0).unwrap();
    assert_eq!(
        (empty.value, empty.standard_error, empty.hits),
        (0.0, 0.0, 0)
    );
    // Huge and tiny boxes are estimated in scaled units.
    let huge = hypervolume_monte_carlo(&[-f64::MAX, 0.0], 2, &[f64::MAX, 1e-300], 100, 0).unwrap();
    assert!(agree(huge.value, 2.0 * f64::MAX * 1e-300, 1e-15));
    assert!(matches!(
        hypervolume_monte_carlo(&[-f64::MAX, -f64::MAX], 2, &[f64::MAX, f64::MAX], 10, 0),
        Err(IndicatorError::NotRepresentable { .. })
    ));
}

// ---------------------------------------------------------------------------
// Property tests: arbitrary values and shapes.
// ---------------------------------------------------------------------------

/// Finite values at the edges of the range, and signed zeros.
fn finite_extreme() -> impl Strategy<Value = f64> {
    prop::sample::select(vec![
        f64::MAX,
        -f64::MAX,
        1e308,
        -1e308,
        1e200,
        -1e200,
        1e154,
        1e-154,
        1e-200,
        -1e-200,
        1e-310,
        f64::MIN_POSITIVE,
        f64::from_bits(1),
        -f64::from_bits(1),
        0.0,
        -0.0,
    ])
}

/// A finite value: ordinary, extreme or any finite `f64`.
fn hostile_finite() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => (0i32..4).prop_map(f64::from),
        3 => finite_extreme(),
        1 => any::<f64>().prop_filter("finite", |v| v.is_finite()),
    ]
}

/// Any value, NaN and infinities included.
fn hostile() -> impl Strategy<Value = f64> {
    prop_oneof![
        8 => hostile_finite(),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
    ]
}

fn valid_points(data: &[f64], m: usize) -> bool {
    m > 0 && data.len().is_multiple_of(m) && data.iter().all(|v| v.is_finite())
}

/// Every public indicator on the input: `(name, result)`.
fn all_indicators(
    a: &[f64],
    z: &[f64],
    m: usize,
    r: &[f64],
    p: f64,
) -> Vec<(&'static str, Result<f64>)> {
    let params = DistanceParams::new().power(p);
    let vv = params.variant(GdVariant::VanVeldhuizen);
    let mut out = vec![
        ("igd", igd(a, z, m)),
        ("gd", gd(a, z, m)),
        ("igd+", igd_plus(a, z, m)),
        ("gd+", gd_plus(a, z, m)),
        ("gd_p", gd_with(a, z, m, params)),
        ("igd_p", igd_with(a, z, m, params)),
        ("gd_vv", gd_with(a, z, m, vv)),
        ("epsilon", additive_epsilon(a, z, m)),
        ("spacing", spacing(a, m)),
        ("spacing_l2", spacing_with(a, m, SpacingDistance::Euclidean)),
        ("spread", deb_spread(a, z, m)),
        ("hv", hypervolume(a, m, r)),
        (
            "hv_limited",
            hypervolume_limited(a, m, r, HYPERVOLUME_WORK_LIMIT),
        ),
        (
            "hv_mc",
            hypervolume_monte_carlo(a, m, r, 64, 1).map(|e| e.value),
        ),
    ];
    for algorithm in [
        HypervolumeAlgorithm::Sweep2d,
        HypervolumeAlgorithm::Sweep3d,
        HypervolumeAlgorithm::Sweep4d,
        HypervolumeAlgorithm::Wfg,
        HypervolumeAlgorithm::WfgSweepBase,
        HypervolumeAlgorithm::WfgBounded,
    ] {
        out.push(("hv_with", hypervolume_with(a, m, r, algorithm)));
    }
    out
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(600))]

    /// Any values and shapes: a typed error exactly for invalid input (or a
    /// value beyond f64::MAX), else a finite value, never a panic.
    #[test]
    fn every_indicator_on_arbitrary_input_is_an_error_or_a_finite_value(
        m in 0usize..5,
        a in prop::collection::vec(hostile(), 0..13),
        z in prop::collection::vec(hostile(), 0..13),
        r in prop::collection::vec(hostile(), 0..5),
        p in prop_oneof![Just(1.0), Just(2.0), Just(0.5), hostile()],
    ) {
        let inputs_valid = valid_points(&a, m) && valid_points(&z, m);
        for (name, result) in all_indicators(&a, &z, m, &r, p) {
            match result {
                Ok(v) => {
                    prop_assert!(v.is_finite(), "{name}: {v}");
                    if name != "epsilon" {
                        prop_assert!(v >= 0.0, "{name}: {v}");
                    }
                    prop_assert!(valid_points(&a, m), "{name} accepted invalid points");
                    if name.ends_with("_p") || name == "gd_vv" {
                        prop_assert!(p.is_finite() && p > 0.0, "{name} accepted p = {p}");
                    }
                    if !name.starts_with("hv") && !name.starts_with("spacing") {
                        prop_assert!(inputs_valid, "{name} accepted an invalid front");
                    }
                    if name.starts_with("hv") {
                        prop_assert!(r.len() == m && r.iter().all(|v| v.is_finite()));
                    }
                }
                Err(IndicatorError::NotRepresentable { .. }) => {
                    prop_assert!(valid_points(&a, m), "{name}");
                }
                Err(IndicatorError::NonFinite { which, row, column, value }) => {
                    let data = if which == "reference front" { &z } else { &a };
                    let first = data.iter().position(|v| !v.is_finite());
                    prop_assert_eq!(first, Some(row * m + column), "{}", name);
                    prop_assert_eq!(value.to_bits(), data[row * m + column].to_bits());
                }
                Err(IndicatorError::NoObjectives) => prop_assert_eq!(m, 0),
                Err(IndicatorError::RaggedInput { len, objectives, .. }) => {
                    prop_assert!(len % objectives != 0)
                }
                Err(_) => {}
            }
        }
    }

    /// Single points: every distance indicator is the distance, by an
    /// independent `hypot`, or not representable exactly when it exceeds
    /// f64::MAX.
    #[test]
    fn distance_of_two_extreme_points_is_the_hypot_distance(
        m in 1usize..4,
        u in prop::collection::vec(hostile_finite(), 3),
        v in prop::collection::vec(hostile_finite(), 3),
    ) {
        let (u, v) = (&u[..m], &v[..m]);
        let euclid = hypot_norm(u, v, difference);
        let plus = hypot_norm(u, v, |x, y| (y - x).max(0.0)); // d+(z = u, a = v)
        let checks = [
            (igd(v, u, m), euclid),
            (gd(u, v, m), euclid),
            (igd_plus(v, u, m), plus),
            (gd_plus(v, u, m), plus),
        ];
        for (got, want) in checks {
            if want.is_infinite() {
                prop_assert!(matches!(got, Err(IndicatorError::NotRepresentable { .. })), "{:?}", got);
            } else if want <= f64::MAX * (1.0 - 1e-14) {
                let got = got.unwrap();
                prop_assert!(agree(got, want, 1e-14), "{:e} vs {:e}", got, want);
            }
        }
    }

    /// Small sets of extreme values: GD, IGD, GD+ and IGD+ are the means of
    /// the nearest `hypot` distances.
    #[test]
    fn distance_indicators_of_extreme_sets_match_the_reference(
        m in 1usize..4,
        na in 1usize..5,
        nz in 1usize..5,
        values in prop::collection::vec(hostile_finite(), 24),
    ) {
        let a = &values[..na * m];
        let z = &values[12..12 + nz * m];
        let plus = |x: f64, y: f64| (y - x).max(0.0);
        let checks = [
            ("gd", gd(a, z, m), reference_mean_distance(a, z, m, difference)),
            ("igd", igd(a, z, m), reference_mean_distance(z, a, m, difference)),
            ("igd+", igd_plus(a, z, m), reference_mean_distance(z, a, m, plus)),
            ("gd+", gd_plus(a, z, m), reference_mean_distance(a, z, m, |x, y| plus(y, x))),
        ];
        for (name, got, want) in checks {
            if want.is_infinite() || want > f64::MAX * (1.0 - 1e-13) {
                // Some nearest distance is beyond f64::MAX: a finite mean of
                // it is possible, but at least MAX / n.
                if let Ok(v) = got {
                    prop_assert!(v >= f64::MAX / 8.0, "{name}: {v:e}");
                }
            } else {
                let got = got.unwrap();
                prop_assert!(agree(got, want, 1e-13), "{name}: {got:e} vs {want:e}");
            }
        }
    }

    /// Indicators scale with a power of two applied to every coordinate
    /// (hypervolume: one power per objective), far beyond the range where
    /// the plain computation over- or underflows.
    #[test]
    fn indicators_scale_with_powers_of_two(
        m in 1usize..5,
        na in 2usize..6,
        nz in 1usize..5,
        base in prop::collection::vec(prop_oneof![(0i32..5).prop_map(f64::from), 0.0f64..4.0], 40),
        s in -1100i32..1100,
        shifts in prop::collection::vec(-1000i32..1000, 4),
    ) {
        let a = &base[..na * m];
        let z = &base[20..20 + nz * m];
        let up = |x: &[f64]| x.iter().map(|&v| scale2(v, s)).collect::<Vec<f64>>();
        let exact = a.iter().chain(z).all(|&v| scale2(scale2(v, s), -s) == v);
        let (sa, sz) = (up(a), up(z));
        type Indicator = fn(&[f64], &[f64], usize) -> Result<f64>;
        let pairs: [(&str, Indicator); 5] = [
            ("igd", igd),
            ("gd", gd),
            ("igd+", igd_plus),
            ("gd+", gd_plus),
            ("epsilon", additive_epsilon),
        ];
        let mut checks: Vec<(&str, Result<f64>, f64)> = pairs
            .iter()
            .map(|&(name, f)| (name, f(&sa, &sz, m), scale2(f(a, z, m).unwrap(), s)))
            .collect();
        for distance in [SpacingDistance::Manhattan, SpacingDistance::Euclidean] {
            checks.push((
                "spacing",
                spacing_with(&sa, m, distance),
                scale2(spacing_with(a, m, distance).unwrap(), s),
            ));
        }
        if m == 2 {
            checks.push(("spread", deb_spread(&sa, &sz, m), deb_spread(a, z, m).unwrap()));
        }
        if exact {
            for (name, got, want) in checks {
                if want.is_infinite() {
                    prop_assert!(matches!(got, Err(IndicatorError::NotRepresentable { .. })), "{name}: {got:?}");
                } else if want.abs() < f64::MAX / 2.0 {
                    let got = got.unwrap();
                    // Near the subnormal range the scaled value has few bits.
                    let tol = if want != 0.0 && want.abs() < 1e-290 { 1e-6 } else { 1e-13 };
                    // Spacing and spread subtract nearly equal distances: their
                    // error is relative to the distances (coordinates <= 4 · 2^s),
                    // not to the result, and the plain and scaled paths round
                    // differently.
                    let cancellation = match name {
                        "spacing" => 1e-12 * scale2(8.0, s),
                        "spread" => 1e-12,
                        _ => 0.0,
                    };
                    prop_assert!(
                        agree(got, want, tol) || (got - want).abs() <= cancellation,
                        "{name} at 2^{s}: {got:e} vs {want:e}"
                    );
                }
            }
        }
        // Hypervolume, one power of two per objective.
        let reference: Vec<f64> = (0..m).map(|k| scale2(4.5, shifts[k])).collect();
        let scaled: Vec<f64> = a.iter().enumerate().map(|(i, &v)| scale2(v, shifts[i % m])).collect();
        let exact_hv = a.iter().enumerate().all(|(i, &v)| scale2(scale2(v, shifts[i % m]), -shifts[i % m]) == v);
        let total: i32 = shifts[..m].iter().sum();
        let base_hv = hypervolume(a, m, &vec![4.5; m]).unwrap();
        let want = scale2(base_hv, total);
        let got = hypervolume(&scaled, m, &reference);
        if exact_hv {
            if want.is_infinite() {
                prop_assert!(matches!(got, Err(IndicatorError::NotRepresentable { .. })), "{:?}", got);
            } else if want < f64::MAX / 2.0 && (want == 0.0 || want > 1e-290) {
                let got = got.unwrap();
                prop_assert!(agree(got, want, 1e-12), "hv: {got:e} vs {want:e}");
            }
        }
    }

    /// The Monte-Carlo estimate on arbitrary finite sets: deterministic,
    /// within `[0, box]`, with a consistent count and error.
    #[test]
    fn monte_carlo_on_extreme_sets_is_deterministic_and_bounded(
        m in 1usize..4,
        n in 0usize..6,
        values in prop::collection::vec(hostile_finite(), 18),
        reference in prop::collection::vec(hostile_finite(), 3),
        seed in any::<u64>(),
    ) {
        let points = &values[..n * m];
        let reference = &reference[..m];
        let first = hypervolume_monte_carlo(points, m, reference, 256, seed);
        prop_assert_eq!(&first, &hypervolume_monte_carlo(points, m, reference, 256, seed));
        match first {
            Ok(e) => {
                prop_assert!(e.value.is_finite() && e.value >= 0.0 && e.value <= e.box_volume);
                prop_assert!(e.standard_error.is_finite() && e.standard_error >= 0.0);
                prop_assert!(e.hits <= e.samples && e.samples == 256);
                if let Ok(exact) = hypervolume(points, m, reference) {
                    prop_assert!(exact <= e.box_volume * (1.0 + 1e-12));
                }
            }
            Err(IndicatorError::NotRepresentable { .. }) => {}
            Err(other) => prop_assert!(false, "{other:?}"),
        }
    }

    /// The work estimate is monotone in both arguments.
    #[test]
    fn hypervolume_work_is_monotone(n in 0usize..100_000, m in 0usize..40) {
        prop_assert!(hypervolume_work(n, m) <= hypervolume_work(n + 1, m));
        if n > 0 {
            prop_assert!(hypervolume_work(n, m) <= hypervolume_work(n, m + 1));
        }
    }
}
