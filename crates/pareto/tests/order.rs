//! The Pareto sorting scheme (spec §3.2): a total order consistent with
//! fronts and crowding, and the reusable sorter gives the same answer.

mod common;

use common::*;
use loft_pareto::{
    constrained_non_dominated_sort, crowding_distances, pareto_order, CrowdingVariant,
    ObjectiveMatrix, ParetoOrder, ParetoRanking, ParetoSorter, SortAlgorithm,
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

/// `sorter.ranking_into` (a sorter of `algorithm`, possibly used before)
/// gives the order, ranks and first front of `order_into` on a fresh sorter
/// of the same algorithm, or the same error.
fn check_ranking(
    algorithm: SortAlgorithm,
    sorter: &mut ParetoSorter,
    points: &PointSet,
    cv: Option<&[f64]>,
    out: &mut ParetoRanking,
) -> Result<(), TestCaseError> {
    let view = points.view();
    let mut full = ParetoOrder::default();
    let want = ParetoSorter::with_algorithm(algorithm).order_into(view, cv, &mut full);
    let got = sorter.ranking_into(view, cv, out);
    // As text: an error may carry a NaN (unequal to itself).
    prop_assert_eq!(format!("{got:?}"), format!("{want:?}"));
    if want.is_ok() {
        prop_assert_eq!(&out.order, &full.order);
        prop_assert_eq!(&out.rank, &full.rank);
        prop_assert_eq!(&out.first_front, &full.fronts.first().to_vec());
    }
    Ok(())
}

const ALGORITHMS: [SortAlgorithm; 7] = [
    SortAlgorithm::Auto,
    SortAlgorithm::SmallSweep2d,
    SortAlgorithm::Sweep2d,
    SortAlgorithm::Sweep3d,
    SortAlgorithm::EnsBs,
    SortAlgorithm::EnsNdt,
    SortAlgorithm::DebFast,
];

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// The lean ranking equals `order_into`'s fields for every algorithm
    /// (the fused small path and all the general ones, errors for too many
    /// objectives included), one to three objectives, up to 100 points
    /// (beyond the small path's 64), with and without violations, one
    /// sorter reused through inputs of different sizes.
    #[test]
    fn ranking_into_equals_order_into(
        algorithm in prop::sample::select(ALGORITHMS.to_vec()),
        cases in prop::collection::vec((constrained_points(1..=3, 100), any::<bool>()), 1..5),
    ) {
        let mut sorter = ParetoSorter::with_algorithm(algorithm);
        let mut out = ParetoRanking::default();
        for ((points, cv), constrained) in &cases {
            let cv = constrained.then_some(cv.as_slice());
            check_ranking(algorithm, &mut sorter, points, cv, &mut out)?;
        }
    }

    /// The tail ranking: exact from position `from` on (order and ranks),
    /// the first front, and the fronts position by position; `rank` the
    /// inverse of `order`; for every algorithm, with and without
    /// violations, `from` anywhere from 0 to beyond the end.
    #[test]
    fn ranking_tail_into_is_exact_from_its_position(
        algorithm in prop::sample::select(ALGORITHMS.to_vec()),
        ((points, cv), constrained) in (constrained_points(1..=3, 70), any::<bool>()),
        from_fraction in 0.0f64..1.2,
    ) {
        let n = points.n();
        let cv = constrained.then_some(cv.as_slice());
        let view = points.view();
        let mut full = ParetoOrder::default();
        if ParetoSorter::with_algorithm(algorithm).order_into(view, cv, &mut full).is_err() {
            return Ok(()); // the errors are those of `ranking_into` (tested above)
        }
        let from = (from_fraction * n as f64) as usize;
        let mut sorter = ParetoSorter::with_algorithm(algorithm);
        let mut tail = ParetoRanking::default();
        sorter.ranking_tail_into(view, cv, from, &mut tail).unwrap();
        prop_assert_eq!(&tail.first_front, &full.fronts.first().to_vec());
        let start = from.min(n);
        prop_assert_eq!(&tail.order[start..], &full.order[start..]);
        for &i in &full.order[start..] {
            prop_assert_eq!(tail.rank[i], full.rank[i]);
        }
        for (position, (&t, &f)) in tail.order.iter().zip(&full.order).enumerate() {
            prop_assert_eq!(full.fronts.rank()[t], full.fronts.rank()[f], "position {}", position);
            prop_assert_eq!(tail.rank[t], position + 1);
        }
        // The reused sorter then gives the full ranking again.
        let mut again = ParetoRanking::default();
        sorter.ranking_into(view, cv, &mut again).unwrap();
        prop_assert_eq!(&again.order, &full.order);
    }

    #[test]
    fn order_is_fronts_then_crowding_then_index((points, cv) in constrained_points(1..=5, 40)) {
        let o = pareto_order(points.view(), None).unwrap();
        check_order(&points, None, &o)?;
        let o = pareto_order(points.view(), Some(&cv)).unwrap();
        check_order(&points, Some(&cv), &o)?;
    }

    /// Two objectives up to the small-sweep limit and beyond (grid points:
    /// many duplicates and ties): the fused crowding of `order_into` (all
    /// points feasible, `None` or all-zero violations) against the fronts of
    /// Deb's sort and the crowding of the per-front reference.
    #[test]
    fn two_objective_order_matches_the_reference(points in points(2..=2, 70)) {
        let n = points.n();
        let mut sorter = ParetoSorter::new();
        let mut out = ParetoOrder::default();
        sorter.order_into(points.view(), None, &mut out).unwrap();
        check_order(&points, None, &out)?;
        sorter.order_into(points.view(), Some(&vec![0.0; n]), &mut out).unwrap();
        check_order(&points, None, &out)?;
        let mut small = ParetoSorter::with_algorithm(SortAlgorithm::SmallSweep2d);
        small.order_into(points.view(), None, &mut out).unwrap();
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

/// Violations that do not fit are the errors of `order_into`, on the fused
/// path and the general one.
#[test]
fn ranking_into_rejects_bad_violations() {
    let data = [0.0, 1.0, 1.0, 0.0, 0.5, 0.5];
    let points = PointSet {
        m: 2,
        data: data.to_vec(),
    };
    for algorithm in [SortAlgorithm::Auto, SortAlgorithm::Sweep2d] {
        let mut sorter = ParetoSorter::with_algorithm(algorithm);
        let mut out = ParetoRanking::default();
        for cv in [
            vec![0.0, 0.0],
            vec![0.0, -1.0, 0.0],
            vec![0.0, f64::NAN, 0.0],
        ] {
            check_ranking(algorithm, &mut sorter, &points, Some(&cv), &mut out).unwrap();
            assert!(sorter
                .ranking_into(points.view(), Some(&cv), &mut out)
                .is_err());
        }
    }
}

/// The lean ranking of the hand example: infeasible point last; the first
/// front is feasible. With every point infeasible, the first front is the
/// least violating one.
#[test]
fn hand_computed_ranking() {
    let data = [
        0.2, 0.7, 1.0, 1.0, 0.0, 1.0, 0.6, 0.35, 1.0, 0.0, 0.5, 0.4, -1.0, -1.0,
    ];
    let view = ObjectiveMatrix::new(&data, 2).unwrap();
    let mut sorter = ParetoSorter::new();
    let mut out = ParetoRanking::default();
    let cv = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.3];
    sorter.ranking_into(view, Some(&cv), &mut out).unwrap();
    assert_eq!(out.order, vec![2, 4, 0, 3, 5, 1, 6]);
    assert_eq!(out.rank, vec![3, 6, 1, 4, 2, 5, 7]);
    assert_eq!(out.first_front, vec![0, 2, 3, 4, 5]);
    let cv = [0.5, 0.2, 0.5, 0.2, 0.9, 0.5, 0.2];
    sorter.ranking_into(view, Some(&cv), &mut out).unwrap();
    assert_eq!(out.first_front, vec![1, 3, 6]);
    // Front {1, 3, 6}: (1, 1), (0.6, 0.35), (-1, -1); crowding inf, 2, inf:
    // the extremes 1 and 6 by index, then 3.
    assert_eq!(&out.order[..3], &[1, 6, 3]);
    sorter
        .ranking_into(ObjectiveMatrix::new(&[], 2).unwrap(), None, &mut out)
        .unwrap();
    assert_eq!(out, ParetoRanking::default());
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
