//! The Pareto sorting scheme (spec §3.2): a total order consistent with
//! fronts and crowding, and the reusable sorter gives the same answer.

mod common;

use common::*;
use loft_pareto::{
    constrained_non_dominated_sort, crowding_distances, pareto_order, CrowdingVariant,
    ObjectiveMatrix, ParetoOrder, ParetoSorter, SortAlgorithm,
};
use proptest::prelude::*;

fn check_order(
    points: &PointSet,
    cv: Option<&[f64]>,
    o: &ParetoOrder,
) -> Result<(), TestCaseError> {
    let n = points.n();
    let view = points.view();
    let fronts = match cv {
        Some(cv) => constrained_non_dominated_sort(view, cv, SortAlgorithm::DebFast).unwrap(),
        None => {
            constrained_non_dominated_sort(view, &vec![0.0; n], SortAlgorithm::DebFast).unwrap()
        }
    };
    prop_assert_eq!(&o.fronts, &fronts);
    let crowding = crowding_distances(view, &fronts, CrowdingVariant::Paper);
    prop_assert_eq!(&o.crowding, &crowding);
    let mut sorted = o.order.clone();
    sorted.sort_unstable();
    prop_assert_eq!(sorted, (0..n).collect::<Vec<_>>());
    for (position, &i) in o.order.iter().enumerate() {
        prop_assert_eq!(o.rank[i], position + 1);
    }
    for w in o.order.windows(2) {
        let (a, b) = (w[0], w[1]);
        let key = |i: usize| {
            (
                fronts.rank()[i],
                std::cmp::Reverse(crowding[i].to_bits()),
                i,
            )
        };
        // crowding >= 0, so comparing bit patterns orders the values.
        prop_assert!(key(a) < key(b), "{} before {}", a, b);
    }
    Ok(())
}

/// `sorter.order_into` (a sorter of `algorithm`, possibly used before)
/// gives the result of `order_into` on a fresh sorter of the same
/// algorithm, or the same error.
fn check_reused(
    algorithm: SortAlgorithm,
    sorter: &mut ParetoSorter,
    points: &PointSet,
    cv: Option<&[f64]>,
    out: &mut ParetoOrder,
) -> Result<(), TestCaseError> {
    let view = points.view();
    let mut fresh = ParetoOrder::default();
    let want = ParetoSorter::with_algorithm(algorithm).order_into(view, cv, &mut fresh);
    let got = sorter.order_into(view, cv, out);
    // As text: an error may carry a NaN (unequal to itself).
    prop_assert_eq!(format!("{got:?}"), format!("{want:?}"));
    if want.is_ok() {
        prop_assert_eq!(&*out, &fresh);
    }
    Ok(())
}

const ALGORITHMS: [SortAlgorithm; 6] = [
    SortAlgorithm::Auto,
    SortAlgorithm::Sweep2d,
    SortAlgorithm::Sweep3d,
    SortAlgorithm::EnsBs,
    SortAlgorithm::EnsNdt,
    SortAlgorithm::DebFast,
];

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// Every algorithm (errors for too many objectives included) gives the
    /// order of Deb's fronts and the reference crowding, one to three
    /// objectives, up to 100 points, with and without violations; one
    /// sorter reused through inputs of different sizes gives what a fresh
    /// one gives.
    #[test]
    fn every_algorithm_gives_the_order_and_a_reused_sorter_too(
        algorithm in prop::sample::select(ALGORITHMS.to_vec()),
        cases in prop::collection::vec((constrained_points(1..=3, 100), any::<bool>()), 1..5),
    ) {
        let mut sorter = ParetoSorter::with_algorithm(algorithm);
        let mut out = ParetoOrder::default();
        for ((points, cv), constrained) in &cases {
            let cv = constrained.then_some(cv.as_slice());
            check_reused(algorithm, &mut sorter, points, cv, &mut out)?;
            if algorithm.supports(points.m) {
                check_order(points, cv, &out)?;
            }
        }
    }

    #[test]
    fn order_is_fronts_then_crowding_then_index((points, cv) in constrained_points(1..=5, 40)) {
        let o = pareto_order(points.view(), None).unwrap();
        check_order(&points, None, &o)?;
        let o = pareto_order(points.view(), Some(&cv)).unwrap();
        check_order(&points, Some(&cv), &o)?;
    }

    /// Two objectives (grid points: many duplicates and ties): the crowding
    /// of `order_into` (all points feasible, `None` or all-zero violations)
    /// against the fronts of Deb's sort and the crowding of the per-front
    /// reference.
    #[test]
    fn two_objective_order_matches_the_reference(points in points(2..=2, 70)) {
        let n = points.n();
        let mut sorter = ParetoSorter::new();
        let mut out = ParetoOrder::default();
        sorter.order_into(points.view(), None, &mut out).unwrap();
        check_order(&points, None, &out)?;
        sorter.order_into(points.view(), Some(&vec![0.0; n]), &mut out).unwrap();
        check_order(&points, None, &out)?;
    }

    #[test]
    fn reused_sorter_gives_the_same_order(sets in prop::collection::vec(constrained_points(1..=5, 30), 1..6)) {
        let mut sorter = ParetoSorter::new();
        let mut out = ParetoOrder::default();
        for (points, cv) in &sets {
            sorter.order_into(points.view(), Some(cv), &mut out).unwrap();
            prop_assert_eq!(&out, &pareto_order(points.view(), Some(cv)).unwrap());
            sorter.order_into(points.view(), None, &mut out).unwrap();
            prop_assert_eq!(&out, &pareto_order(points.view(), None).unwrap());
        }
    }
}

/// Violations that do not fit are typed errors of `order_into`, with
/// `Auto` and with an explicit algorithm, and a failed call leaves the
/// sorter usable.
#[test]
fn order_into_rejects_bad_violations() {
    let data = [0.0, 1.0, 1.0, 0.0, 0.5, 0.5];
    let points = PointSet {
        m: 2,
        data: data.to_vec(),
    };
    for algorithm in [SortAlgorithm::Auto, SortAlgorithm::Sweep2d] {
        let mut sorter = ParetoSorter::with_algorithm(algorithm);
        let mut out = ParetoOrder::default();
        for cv in [
            vec![0.0, 0.0],
            vec![0.0, -1.0, 0.0],
            vec![0.0, f64::NAN, 0.0],
        ] {
            check_reused(algorithm, &mut sorter, &points, Some(&cv), &mut out).unwrap();
            assert!(sorter
                .order_into(points.view(), Some(&cv), &mut out)
                .is_err());
        }
        check_reused(algorithm, &mut sorter, &points, None, &mut out).unwrap();
    }
}

/// The hand example with violations: the infeasible point last, the first
/// front feasible; with every point infeasible, the first front is the
/// least violating one.
#[test]
fn hand_computed_constrained_order() {
    let data = [
        0.2, 0.7, 1.0, 1.0, 0.0, 1.0, 0.6, 0.35, 1.0, 0.0, 0.5, 0.4, -1.0, -1.0,
    ];
    let view = ObjectiveMatrix::new(&data, 2).unwrap();
    let mut sorter = ParetoSorter::new();
    let mut out = ParetoOrder::default();
    let cv = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.3];
    sorter.order_into(view, Some(&cv), &mut out).unwrap();
    assert_eq!(out.order, vec![2, 4, 0, 3, 5, 1, 6]);
    assert_eq!(out.rank, vec![3, 6, 1, 4, 2, 5, 7]);
    assert_eq!(out.fronts.first(), &[0, 2, 3, 4, 5]);
    let cv = [0.5, 0.2, 0.5, 0.2, 0.9, 0.5, 0.2];
    sorter.order_into(view, Some(&cv), &mut out).unwrap();
    assert_eq!(out.fronts.first(), &[1, 3, 6]);
    // Front {1, 3, 6}: (1, 1), (0.6, 0.35), (-1, -1); crowding inf, 2, inf:
    // the extremes 1 and 6 by index, then 3.
    assert_eq!(&out.order[..3], &[1, 6, 3]);
    sorter
        .order_into(ObjectiveMatrix::new(&[], 2).unwrap(), None, &mut out)
        .unwrap();
    assert_eq!(out, ParetoOrder::default());
}

#[test]
fn hand_computed_order() {
    // Front 0: (0,1), (0.2,0.7), (0.5,0.4), (0.6,0.35), (1,0) with crowding [inf, 1.1, 0.75, 0.9, inf];
    // front 1: (1,1). Point 5 is infeasible and last.
    let data = [
        0.2, 0.7, 1.0, 1.0, 0.0, 1.0, 0.6, 0.35, 1.0, 0.0, 0.5, 0.4, -1.0, -1.0,
    ];
    let cv = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.3];
    let o = pareto_order(ObjectiveMatrix::new(&data, 2).unwrap(), Some(&cv)).unwrap();
    assert_eq!(o.order, vec![2, 4, 0, 3, 5, 1, 6]);
    assert_eq!(o.rank, vec![3, 6, 1, 4, 2, 5, 7]);
    assert_eq!(o.fronts.rank(), &[0, 1, 0, 0, 0, 0, 2]);
}
