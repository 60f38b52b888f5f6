//! Hypervolume: the vectors of spec §10, brute-force references, invariants.

mod common;

use common::{close, coordinate, grid_hypervolume, inclusion_exclusion_hypervolume, point_set};
use loft_core::seeding::rng_from_seed;
use loft_indicators::{hypervolume, hypervolume_with, HypervolumeAlgorithm, IndicatorError};
use proptest::prelude::*;
use rand::Rng;

const ALL: [HypervolumeAlgorithm; 7] = [
    HypervolumeAlgorithm::Auto,
    HypervolumeAlgorithm::Sweep2d,
    HypervolumeAlgorithm::Sweep3d,
    HypervolumeAlgorithm::Sweep4d,
    HypervolumeAlgorithm::Wfg,
    HypervolumeAlgorithm::WfgSweepBase,
    HypervolumeAlgorithm::WfgBounded,
];

/// Every algorithm that accepts `m` objectives.
fn algorithms_for(m: usize) -> Vec<HypervolumeAlgorithm> {
    ALL.iter()
        .copied()
        .filter(|&a| match a {
            HypervolumeAlgorithm::Sweep2d => m == 2,
            HypervolumeAlgorithm::Sweep3d => m == 3,
            HypervolumeAlgorithm::Sweep4d => m == 4,
            _ => true,
        })
        .collect()
}

/// The hypervolume by every algorithm for `m` objectives, asserting they all
/// agree (within [`close`]); returns the first algorithm's value.
fn agreed_hypervolume(pts: &[f64], m: usize, reference: &[f64], context: &str) -> f64 {
    let values: Vec<f64> = algorithms_for(m)
        .into_iter()
        .map(|a| hypervolume_with(pts, m, reference, a).unwrap())
        .collect();
    for v in &values {
        assert!(close(*v, values[0]), "{context}: {values:?}");
    }
    values[0]
}

#[test]
fn spec_vector_2d() {
    let front = [0.0, 1.0, 0.5, 0.5, 1.0, 0.0];
    for a in algorithms_for(2) {
        assert_eq!(
            hypervolume_with(&front, 2, &[2.0, 2.0], a).unwrap(),
            3.25,
            "{a:?}"
        );
    }
}

#[test]
fn spec_vector_3d() {
    let front = [1.0, 0.0, 1.0, 1.0, 1.0, 0.0, -1.0, 2.0, 2.0];
    for a in algorithms_for(3) {
        assert_eq!(
            hypervolume_with(&front, 3, &[5.0, 5.0, 5.0], a).unwrap(),
            114.0,
            "{a:?}"
        );
    }
    assert_eq!(inclusion_exclusion_hypervolume(&front, 3, &[5.0; 3]), 114.0);
}

#[test]
fn one_objective_is_the_best_gap() {
    assert_eq!(hypervolume(&[3.0, 1.0, 2.0], 1, &[4.0]).unwrap(), 3.0);
    assert_eq!(hypervolume(&[5.0], 1, &[4.0]).unwrap(), 0.0);
}

#[test]
fn documented_values_for_degenerate_sets() {
    for m in 1..=6 {
        let r = vec![1.0; m];
        assert_eq!(hypervolume(&[], m, &r).unwrap(), 0.0);
        // On the reference point or beyond it in one objective: nothing.
        let mut p = vec![0.0; m];
        p[m - 1] = 1.0;
        assert_eq!(hypervolume(&p, m, &r).unwrap(), 0.0);
        // A single point: its box.
        let p = vec![0.5; m];
        assert!(close(
            hypervolume(&p, m, &r).unwrap(),
            0.5f64.powi(m as i32)
        ));
    }
}

#[test]
fn typed_errors_name_the_fault() {
    assert_eq!(
        hypervolume(&[0.0], 0, &[]),
        Err(IndicatorError::NoObjectives)
    );
    assert!(matches!(
        hypervolume(&[0.0, 1.0, 2.0], 2, &[3.0, 3.0]),
        Err(IndicatorError::RaggedInput {
            len: 3,
            objectives: 2,
            ..
        })
    ));
    assert!(matches!(
        hypervolume(&[0.0, 1.0, f64::NAN, 2.0], 2, &[3.0, 3.0]),
        Err(IndicatorError::NonFinite {
            row: 1,
            column: 0,
            ..
        })
    ));
    assert!(matches!(
        hypervolume(&[0.0, f64::INFINITY], 2, &[3.0, 3.0]),
        Err(IndicatorError::NonFinite {
            row: 0,
            column: 1,
            ..
        })
    ));
    assert_eq!(
        hypervolume(&[0.0, 1.0], 2, &[3.0]),
        Err(IndicatorError::ReferenceLength {
            expected: 2,
            got: 1
        })
    );
    assert!(matches!(
        hypervolume(&[0.0, 1.0], 2, &[3.0, f64::INFINITY]),
        Err(IndicatorError::NonFiniteReference { index: 1, .. })
    ));
    assert!(matches!(
        hypervolume_with(&[0.0, 1.0], 2, &[3.0, 3.0], HypervolumeAlgorithm::Sweep3d),
        Err(IndicatorError::UnsupportedObjectives { objectives: 2, .. })
    ));
    assert!(matches!(
        hypervolume_with(&[0.0], 1, &[3.0], HypervolumeAlgorithm::Wfg),
        Err(IndicatorError::UnsupportedObjectives { objectives: 1, .. })
    ));
}

#[test]
fn the_two_brute_force_references_agree() {
    let mut rng = rng_from_seed(7);
    for _ in 0..200 {
        let m = rng.random_range(2..=4);
        let n = rng.random_range(0..=7);
        let pts: Vec<f64> = (0..n * m)
            .map(|_| f64::from(rng.random_range(0..4)))
            .collect();
        let r = vec![4.0; m];
        assert!(close(
            grid_hypervolume(&pts, m, &r),
            inclusion_exclusion_hypervolume(&pts, m, &r)
        ));
    }
}

/// Points on the positive unit sphere (all mutually non-dominated).
fn sphere(n: usize, m: usize, seed: u64) -> Vec<f64> {
    let mut rng = rng_from_seed(seed);
    let mut out = Vec::with_capacity(n * m);
    for _ in 0..n {
        let v: Vec<f64> = (0..m).map(|_| rng.random::<f64>() + 1e-9).collect();
        let norm = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        out.extend(v.iter().map(|x| x / norm));
    }
    out
}

#[test]
fn algorithms_agree_on_larger_fronts() {
    for m in 2..=6 {
        for (n, seed) in [(60usize, 1u64), (150, 2)] {
            let pts = sphere(n, m, seed + 10 * m as u64);
            agreed_hypervolume(&pts, m, &vec![1.1; m], &format!("m = {m}, n = {n}"));
        }
    }
}

#[test]
fn algorithms_agree_with_dominated_points_and_heavy_ties() {
    let mut rng = rng_from_seed(99);
    for m in 2..=5 {
        for _ in 0..20 {
            let n = rng.random_range(20..80);
            let pts: Vec<f64> = (0..n * m)
                .map(|_| f64::from(rng.random_range(0..6)))
                .collect();
            let r = vec![6.0; m];
            let value = agreed_hypervolume(&pts, m, &r, &format!("m = {m}"));
            if n <= 30 || m <= 3 {
                assert!(close(value, grid_hypervolume(&pts, m, &r)));
            }
        }
    }
}

#[test]
fn bounded_wfg_agrees_in_six_to_nine_objectives_with_ties() {
    // The bounded recursion has its own code for every row width 4..=8 and
    // falls back to plain WFG from 10 objectives on.
    let mut rng = rng_from_seed(1234);
    for m in 5..=10 {
        for _ in 0..6 {
            let n = rng.random_range(10..40);
            let pts: Vec<f64> = (0..n * m)
                .map(|_| {
                    if rng.random::<f64>() < 0.7 {
                        f64::from(rng.random_range(0..4))
                    } else {
                        rng.random::<f64>() * 4.0
                    }
                })
                .collect();
            let r = vec![4.5; m];
            let plain = hypervolume_with(&pts, m, &r, HypervolumeAlgorithm::Wfg).unwrap();
            let bounded = hypervolume_with(&pts, m, &r, HypervolumeAlgorithm::WfgBounded).unwrap();
            assert!(close(plain, bounded), "m = {m}: {plain} vs {bounded}");
        }
    }
}

#[test]
fn sphere_volume_converges_to_the_closed_form() {
    // HV of the positive unit sphere with r = 1: 1 − V_m / 2^m, approached from below.
    let pts = sphere(20_000, 3, 5);
    let hv = hypervolume(&pts, 3, &[1.0; 3]).unwrap();
    let exact = 1.0 - std::f64::consts::PI / 6.0;
    assert!(hv < exact && exact - hv < 0.02, "{hv} vs {exact}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn every_algorithm_equals_the_cell_decomposition((m, pts) in point_set(7), r in 3.0f64..6.0) {
        let reference = vec![r; m];
        let expected = grid_hypervolume(&pts, m, &reference);
        for a in algorithms_for(m) {
            let got = hypervolume_with(&pts, m, &reference, a).unwrap();
            prop_assert!(close(got, expected), "{:?}: {} vs {}", a, got, expected);
        }
    }

    #[test]
    fn bounded_wfg_equals_the_cell_decomposition_in_5_and_6_objectives(
        m in 5usize..=6,
        pts in prop::collection::vec(coordinate(), 0..=60),
        r in 4.0f64..6.0,
    ) {
        // Up to 12 points in 5-D (10 in 6-D), enough for slabs, two-free
        // staircases and the boxes they contain to occur together.
        let pts = &pts[..pts.len() / m * m];
        let reference = vec![r; m];
        let expected = grid_hypervolume(pts, m, &reference);
        let got = hypervolume_with(pts, m, &reference, HypervolumeAlgorithm::WfgBounded).unwrap();
        prop_assert!(close(got, expected), "{} vs {}", got, expected);
    }

    #[test]
    fn adding_a_dominated_point_changes_nothing(
        (m, pts) in point_set(7),
        pick in any::<prop::sample::Index>(),
        offsets in prop::collection::vec(0.0f64..2.0, 5),
    ) {
        prop_assume!(!pts.is_empty());
        let reference = vec![5.0; m];
        let n = pts.len() / m;
        let i = pick.index(n);
        let mut more = pts.clone();
        more.extend((0..m).map(|k| pts[i * m + k] + offsets[k]));
        let before = hypervolume(&pts, m, &reference).unwrap();
        let after = hypervolume(&more, m, &reference).unwrap();
        prop_assert!(close(before, after), "{} vs {}", before, after);
    }

    #[test]
    fn adding_a_point_never_decreases_it(
        (m, pts) in point_set(7),
        extra in prop::collection::vec(-1.0f64..5.0, 5),
    ) {
        let reference = vec![5.0; m];
        let mut more = pts.clone();
        more.extend_from_slice(&extra[..m]);
        let before = hypervolume(&pts, m, &reference).unwrap();
        let after = hypervolume(&more, m, &reference).unwrap();
        prop_assert!(after >= before - 1e-9 * (1.0 + before));
        // If the new point is strictly inside the box, it adds its exclusive part exactly.
        let expected = grid_hypervolume(&more, m, &reference);
        prop_assert!(close(after, expected));
    }

    #[test]
    fn invariant_under_permutation_and_duplication(
        (m, pts) in point_set(8),
        seed in any::<u64>(),
    ) {
        let reference = vec![4.5; m];
        let n = pts.len() / m;
        let mut rows: Vec<&[f64]> = pts.chunks_exact(m).collect();
        let mut rng = rng_from_seed(seed);
        for i in (1..n).rev() {
            rows.swap(i, rng.random_range(0..=i));
        }
        let shuffled: Vec<f64> = rows.iter().flat_map(|r| r.iter().copied()).collect();
        let doubled: Vec<f64> = shuffled.iter().chain(pts.iter()).copied().collect();
        let base = hypervolume(&pts, m, &reference).unwrap();
        prop_assert!(close(base, hypervolume(&shuffled, m, &reference).unwrap()));
        prop_assert!(close(base, hypervolume(&doubled, m, &reference).unwrap()));
    }
}
