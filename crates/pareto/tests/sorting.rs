//! Non-dominated sorting: every algorithm agrees with Deb's fast sort, and the
//! fronts have their defining properties.

mod common;

use common::*;
use loft_pareto::{
    constrained_non_dominated_sort, non_dominated_sort, try_non_dominated_sort, Fronts,
    ObjectiveMatrix, ParetoError, ParetoSorter, SortAlgorithm,
};
use proptest::prelude::*;

/// Every algorithm applicable to `m` objectives, `Auto` included.
fn algorithms_for(m: usize) -> Vec<SortAlgorithm> {
    std::iter::once(SortAlgorithm::Auto)
        .chain(SortAlgorithm::CONCRETE)
        .filter(|a| a.supports(m))
        .collect()
}

fn agree_with_deb(points: &PointSet, cv: Option<&[f64]>) -> Result<(), TestCaseError> {
    let view = points.view();
    let reference = match cv {
        None => non_dominated_sort(view, SortAlgorithm::DebFast),
        Some(cv) => constrained_non_dominated_sort(view, cv, SortAlgorithm::DebFast).unwrap(),
    };
    check_fronts(points, cv, &reference).map_err(TestCaseError::fail)?;
    for algorithm in algorithms_for(points.m) {
        let fronts = match cv {
            None => try_non_dominated_sort(view, algorithm).unwrap(),
            Some(cv) => constrained_non_dominated_sort(view, cv, algorithm).unwrap(),
        };
        prop_assert_eq!(&fronts, &reference, "{:?}, m = {}", algorithm, points.m);
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn every_algorithm_agrees_with_deb(points in points(1..=6, 40)) {
        agree_with_deb(&points, None)?;
    }

    #[test]
    fn every_algorithm_agrees_with_deb_on_grids_with_many_ties(points in grid_points(1..=6, 60)) {
        agree_with_deb(&points, None)?;
    }

    #[test]
    fn constrained_sorting_agrees_with_deb((points, cv) in constrained_points(1..=6, 40)) {
        agree_with_deb(&points, Some(&cv))?;
    }

    #[test]
    fn fronts_have_their_defining_properties((points, cv) in constrained_points(1..=6, 40)) {
        let fronts = non_dominated_sort(points.view(), SortAlgorithm::Auto);
        check_fronts(&points, None, &fronts).map_err(TestCaseError::fail)?;
        let fronts = constrained_non_dominated_sort(points.view(), &cv, SortAlgorithm::Auto).unwrap();
        check_fronts(&points, Some(&cv), &fronts).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn invariant_under_row_permutation((points, perm) in permuted_points(1..=6, 40)) {
        let shuffled = points.permuted(&perm);
        for algorithm in algorithms_for(points.m) {
            let original = try_non_dominated_sort(points.view(), algorithm).unwrap();
            let moved = try_non_dominated_sort(shuffled.view(), algorithm).unwrap();
            // Row j of `shuffled` is row perm[j] of `points`.
            for (j, &i) in perm.iter().enumerate() {
                prop_assert_eq!(moved.rank()[j], original.rank()[i], "{:?}", algorithm);
            }
        }
    }

    /// One sorter and one output reused across a sequence of unrelated inputs.
    #[test]
    fn reused_sorter_agrees_with_deb(
        sets in prop::collection::vec(constrained_points(1..=6, 30), 1..6)
    ) {
        for algorithm in algorithms_for(1) {
            let mut sorter = ParetoSorter::with_algorithm(algorithm);
            let mut out = Fronts::default();
            for (points, cv) in &sets {
                let view = points.view();
                if !algorithm.supports(points.m) {
                    prop_assert!(sorter.sort_into(view, None, &mut out).is_err());
                    continue;
                }
                sorter.sort_into(view, None, &mut out).unwrap();
                prop_assert_eq!(&out, &non_dominated_sort(view, SortAlgorithm::DebFast));
                sorter.sort_into(view, Some(cv), &mut out).unwrap();
                prop_assert_eq!(
                    &out,
                    &constrained_non_dominated_sort(view, cv, SortAlgorithm::DebFast).unwrap()
                );
            }
        }
    }
}

proptest! {
    // Above 512 rows the lexicographic order uses the radix sort: test that path too.
    #![proptest_config(ProptestConfig::with_cases(12))]

    #[test]
    fn large_inputs_agree_with_deb(points in points(1..=6, 700)) {
        agree_with_deb(&points, None)?;
    }

    #[test]
    fn large_constrained_inputs_agree_with_deb((points, cv) in constrained_points(1..=4, 700)) {
        agree_with_deb(&points, Some(&cv))?;
    }
}

/// Fixed-seed inputs of a few thousand points (radix path, many fronts) for
/// every algorithm, grids and continuous.
#[test]
fn seeded_thousands_agree_with_deb() {
    for m in 1..=5 {
        for (seed, levels) in [(1, None), (2, Some(4)), (3, Some(40))] {
            let points = seeded_points(seed * 10 + m as u64, 2500, m, levels);
            agree_with_deb(&points, None).unwrap();
        }
    }
}

/// Optimizer population sizes and a little beyond, with ties and with a
/// varying share of infeasible points.
#[test]
fn population_sizes_agree_with_deb() {
    use rand::Rng;
    for m in 1..=2 {
        for n in [1, 2, 17, 40, 63, 64, 65, 66, 100, 130] {
            for (seed, levels) in [(1, None), (2, Some(5))] {
                let points = seeded_points(seed * 1000 + n as u64 * 10 + m as u64, n, m, levels);
                agree_with_deb(&points, None).unwrap();
                let mut rng = loft_core::rng_from_seed(seed + n as u64);
                for infeasible_share in [0.1, 0.5, 0.9] {
                    let cv: Vec<f64> = (0..n)
                        .map(|_| {
                            if rng.random::<f64>() < infeasible_share {
                                f64::from(rng.random_range(1..4u32))
                            } else {
                                0.0
                            }
                        })
                        .collect();
                    agree_with_deb(&points, Some(&cv)).unwrap();
                }
            }
        }
    }
}

/// All points mutually non-dominated (on the simplex `sum = 1`): one front.
#[test]
fn points_on_a_simplex_form_one_front() {
    for m in 2..=5 {
        let mut points = seeded_points(7, 1500, m, None);
        for row in points.data.chunks_mut(m) {
            let s: f64 = row.iter().sum();
            row.iter_mut().for_each(|v| *v /= s);
        }
        // Normalising may leave a few pairs comparable by rounding; Deb decides.
        agree_with_deb(&points, None).unwrap();
        let f = non_dominated_sort(points.view(), SortAlgorithm::Auto);
        assert!(f.first().len() > 1400, "m = {m}: {}", f.first().len());
    }
    // Exactly anti-correlated integer points: exactly one front.
    let data: Vec<f64> = (0..1000)
        .flat_map(|i| [f64::from(i), f64::from(999 - i)])
        .collect();
    let view = ObjectiveMatrix::new(&data, 2).unwrap();
    for algorithm in algorithms_for(2) {
        assert_eq!(try_non_dominated_sort(view, algorithm).unwrap().len(), 1);
    }
}

/// A chain: point i dominates point i + 1, so n fronts of one point.
#[test]
fn a_chain_gives_one_front_per_point() {
    for m in 1..=6 {
        let data: Vec<f64> = (0..800).rev().flat_map(|i| vec![f64::from(i); m]).collect();
        let view = ObjectiveMatrix::new(&data, m).unwrap();
        for algorithm in algorithms_for(m) {
            let f = try_non_dominated_sort(view, algorithm).unwrap();
            assert_eq!(f.len(), 800, "{algorithm:?}");
            assert_eq!(f.rank()[0], 799);
            assert_eq!(f.rank()[799], 0);
        }
    }
}

#[test]
fn hand_computed_fronts() {
    // Two fronts in 2-D with a tie in f1 and one in f2.
    let data = [1.0, 3.0, 1.0, 2.0, 2.0, 2.0, 3.0, 1.0, 3.0, 0.5, 0.5, 4.0];
    let view = ObjectiveMatrix::new(&data, 2).unwrap();
    for algorithm in algorithms_for(2) {
        let f = try_non_dominated_sort(view, algorithm).unwrap();
        assert_eq!(f.rank(), &[1, 0, 1, 1, 0, 0], "{algorithm:?}");
        assert_eq!(f.fronts(), &[vec![1, 4, 5], vec![0, 2, 3]]);
    }
    // 3-D: (0,0,1) and (0,1,0) and (1,0,0) non-dominated; (1,1,1) behind all; (0,1,1) behind two.
    let data = [
        1.0, 1.0, 1.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0,
    ];
    let view = ObjectiveMatrix::new(&data, 3).unwrap();
    for algorithm in algorithms_for(3) {
        let f = try_non_dominated_sort(view, algorithm).unwrap();
        assert_eq!(f.rank(), &[2, 0, 1, 0, 0], "{algorithm:?}");
    }
}

#[test]
fn duplicates_share_a_front() {
    // Spec §10: exact duplicates share a front, with every algorithm.
    for m in 1..=4 {
        let mut data = Vec::new();
        for _ in 0..3 {
            data.extend(vec![1.0; m]);
            data.extend(vec![2.0; m]);
        }
        let view = ObjectiveMatrix::new(&data, m).unwrap();
        for algorithm in algorithms_for(m) {
            let f = try_non_dominated_sort(view, algorithm).unwrap();
            assert_eq!(
                f.fronts(),
                &[vec![0, 2, 4], vec![1, 3, 5]],
                "{algorithm:?} m = {m}"
            );
        }
    }
}

#[test]
fn signed_zeros_are_equal() {
    // (-0, 5) and (0, 3): the second dominates the first although -0 < 0 in total order.
    let data = [-0.0, 5.0, 0.0, 3.0, -0.0, 3.0];
    let view = ObjectiveMatrix::new(&data, 2).unwrap();
    for algorithm in algorithms_for(2) {
        let f = try_non_dominated_sort(view, algorithm).unwrap();
        assert_eq!(f.rank(), &[1, 0, 0], "{algorithm:?}");
    }
}

#[test]
fn constrained_fronts_by_hand() {
    // Feasible: (0,1), (1,0), (1,1); infeasible: cv 0.5 twice (one front), cv 0.2.
    let data = [
        0.0, 1.0, 1.0, 0.0, 1.0, 1.0, -5.0, -5.0, -6.0, 0.0, 9.0, 9.0,
    ];
    let cv = [0.0, 0.0, 0.0, 0.5, 0.5, 0.2];
    let view = ObjectiveMatrix::new(&data, 2).unwrap();
    for algorithm in algorithms_for(2) {
        let f = constrained_non_dominated_sort(view, &cv, algorithm).unwrap();
        assert_eq!(f.rank(), &[0, 0, 1, 3, 3, 2], "{algorithm:?}");
    }
    // No feasible point at all: fronts by violation only.
    let cv = [0.3, 0.1, 0.3, 0.2, 0.1, 0.4];
    let f = constrained_non_dominated_sort(view, &cv, SortAlgorithm::Auto).unwrap();
    assert_eq!(f.rank(), &[2, 0, 2, 1, 0, 3]);
}

#[test]
fn unsupported_algorithm_is_a_typed_error_or_a_documented_fallback() {
    let data = [0.0, 1.0, 2.0, 2.0, 1.0, 0.0, 3.0, 3.0, 3.0];
    let view = ObjectiveMatrix::new(&data, 3).unwrap();
    let expected = non_dominated_sort(view, SortAlgorithm::DebFast);
    assert_eq!(
        try_non_dominated_sort(view, SortAlgorithm::Sweep2d),
        Err(ParetoError::UnsupportedObjectives {
            algorithm: SortAlgorithm::Sweep2d,
            objectives: 3,
            max: 2
        })
    );
    assert!(matches!(
        constrained_non_dominated_sort(view, &[0.0; 3], SortAlgorithm::Sweep2d),
        Err(ParetoError::UnsupportedObjectives { .. })
    ));
    assert!(ParetoSorter::with_algorithm(SortAlgorithm::Sweep2d)
        .sort_into(view, None, &mut Fronts::default())
        .is_err());
    // The infallible entry point falls back to Auto: same answer.
    assert_eq!(non_dominated_sort(view, SortAlgorithm::Sweep2d), expected);
    let data4 = [0.0; 8];
    let view4 = ObjectiveMatrix::new(&data4, 4).unwrap();
    assert!(matches!(
        try_non_dominated_sort(view4, SortAlgorithm::Sweep3d),
        Err(ParetoError::UnsupportedObjectives {
            max: 3,
            objectives: 4,
            ..
        })
    ));
    assert_eq!(
        non_dominated_sort(view4, SortAlgorithm::Sweep3d).rank(),
        &[0, 0]
    );
}
