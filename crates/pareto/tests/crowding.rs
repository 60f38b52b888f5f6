//! Crowding distance: the spec's test vector, a straight-from-the-spec
//! reference, extremes, and invariance under scaling and translation.

mod common;

use common::*;
use loft_pareto::{
    crowding_distance, crowding_distances, non_dominated_sort, CrowdingVariant, ObjectiveMatrix,
    ParetoSorter, SortAlgorithm,
};
use proptest::prelude::*;

fn front_of_all(points: &PointSet) -> Vec<usize> {
    (0..points.n()).collect()
}

fn same(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(x, y)| x.to_bits() == y.to_bits() || x == y)
}

fn close(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len()
        && a.iter().zip(b).all(|(x, y)| {
            (x.is_infinite() && y.is_infinite()) || (x - y).abs() <= 1e-9 * (1.0 + x.abs())
        })
}

#[test]
fn spec_test_vector() {
    // algorithms.md §10: front {(0,1),(0.2,0.7),(0.5,0.4),(0.6,0.35),(1,0)} -> [inf, 1.1, 0.75, 0.9, inf].
    let data = [0.0, 1.0, 0.2, 0.7, 0.5, 0.4, 0.6, 0.35, 1.0, 0.0];
    let view = ObjectiveMatrix::new(&data, 2).unwrap();
    let d = crowding_distance(view, &[0, 1, 2, 3, 4], CrowdingVariant::Paper).unwrap();
    assert_eq!(d[0], f64::INFINITY);
    assert_eq!(d[4], f64::INFINITY);
    for (got, want) in d[1..4].iter().zip([1.1, 0.75, 0.9]) {
        assert!((got - want).abs() < 1e-12, "{d:?}");
    }
    // Any order of the front gives the same distances per point.
    let d2 = crowding_distance(view, &[3, 0, 4, 2, 1], CrowdingVariant::Paper).unwrap();
    assert_eq!(
        [d2[1], d2[4], d2[3], d2[0], d2[2]],
        [d[0], d[1], d[2], d[3], d[4]]
    );
    // Deb's C variant: for M = 2 with distinct values the same infinities, finite values halved.
    let c = crowding_distance(view, &[0, 1, 2, 3, 4], CrowdingVariant::DebC).unwrap();
    assert!(c[0].is_infinite() && c[4].is_infinite());
    for (got, want) in c[1..4].iter().zip([0.55, 0.375, 0.45]) {
        assert!((got - want).abs() < 1e-12, "{c:?}");
    }
}

#[test]
fn deb_c_differs_for_three_objectives() {
    // Hand-computed: p0 = (0, 1, .5), p1 = (1, 0, 0), p2 = (.5, .5, 1), p3 = (.25, .75, .25).
    // Paper: p0, p1, p2 are extremes of some objective; p3 adds .5 + .5 + .5.
    // Deb C: only minima are +inf (p0 of f1, p1 of f2 and f3); p2 gets .75 + .75, p3 .5 + .5 + .5,
    // both divided by M = 3.
    let data = [
        0.0, 1.0, 0.5, 1.0, 0.0, 0.0, 0.5, 0.5, 1.0, 0.25, 0.75, 0.25,
    ];
    let view = ObjectiveMatrix::new(&data, 3).unwrap();
    let paper = crowding_distance(view, &[0, 1, 2, 3], CrowdingVariant::Paper).unwrap();
    let deb = crowding_distance(view, &[0, 1, 2, 3], CrowdingVariant::DebC).unwrap();
    assert_eq!(
        paper,
        vec![f64::INFINITY, f64::INFINITY, f64::INFINITY, 1.5]
    );
    assert_eq!(deb, vec![f64::INFINITY, f64::INFINITY, 0.5, 0.5]);
}

#[test]
fn small_fronts_are_infinite() {
    let data = [0.0, 1.0, 1.0, 0.0];
    let view = ObjectiveMatrix::new(&data, 2).unwrap();
    for variant in [CrowdingVariant::Paper, CrowdingVariant::DebC] {
        assert_eq!(
            crowding_distance(view, &[1], variant).unwrap(),
            vec![f64::INFINITY]
        );
        assert_eq!(
            crowding_distance(view, &[1, 0], variant).unwrap(),
            vec![f64::INFINITY; 2]
        );
    }
}

#[test]
fn large_front_uses_radix_path_and_matches_reference() {
    for m in 1..=3 {
        for levels in [None, Some(50)] {
            let points = seeded_points(40 + m as u64, 3000, m, levels);
            let front = front_of_all(&points);
            for deb_c in [false, true] {
                let variant = if deb_c {
                    CrowdingVariant::DebC
                } else {
                    CrowdingVariant::Paper
                };
                let got = crowding_distance(points.view(), &front, variant).unwrap();
                assert!(
                    same(&got, &reference_crowding(&points, &front, deb_c)),
                    "m = {m}"
                );
            }
            // A shuffled front (not ascending) must give the same per-point values.
            let mut shuffled: Vec<usize> = front.iter().rev().copied().collect();
            shuffled.swap(0, 1500);
            let got = crowding_distance(points.view(), &shuffled, CrowdingVariant::Paper).unwrap();
            let reference = reference_crowding(&points, &front, false);
            for (pos, &i) in shuffled.iter().enumerate() {
                assert_eq!(got[pos].to_bits(), reference[i].to_bits());
            }
        }
    }
}

prop_compose! {
    /// Points and a subset of them (in arbitrary order) to treat as a front.
    fn points_and_front()(points in points(1..=5, 40))
        (front in Just((0..points.n()).collect::<Vec<_>>()).prop_shuffle()
            .prop_flat_map(|f| { let l = f.len(); (Just(f), 0..=l) })
            .prop_map(|(f, k)| f[..k].to_vec()),
         points in Just(points))
        -> (PointSet, Vec<usize>) {
        (points, front)
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(500))]

    #[test]
    fn matches_the_reference((points, front) in points_and_front()) {
        for (variant, deb_c) in [(CrowdingVariant::Paper, false), (CrowdingVariant::DebC, true)] {
            let got = crowding_distance(points.view(), &front, variant).unwrap();
            let want = reference_crowding(&points, &front, deb_c);
            prop_assert!(same(&got, &want), "{:?} {:?} vs {:?}", variant, got, want);
            let mut reused = Vec::new();
            ParetoSorter::new().front_crowding_into(points.view(), &front, variant, &mut reused).unwrap();
            prop_assert!(same(&reused, &got));
        }
    }

    #[test]
    fn extremes_are_infinite((points, front) in points_and_front()) {
        let d = crowding_distance(points.view(), &front, CrowdingVariant::Paper).unwrap();
        prop_assert!(d.iter().all(|&x| x >= 0.0));
        for k in 0..points.m {
            let value = |pos: usize| points.row(front[pos])[k];
            if front.is_empty() {
                continue;
            }
            let min = (0..front.len()).map(value).fold(f64::INFINITY, f64::min);
            let max = (0..front.len()).map(value).fold(f64::NEG_INFINITY, f64::max);
            // Some minimiser and some maximiser of every objective are at +inf
            // (the one with the smallest / largest point index).
            let lowest_min = (0..front.len()).filter(|&p| value(p) == min).min_by_key(|&p| front[p]).unwrap();
            let highest_max = (0..front.len()).filter(|&p| value(p) == max).max_by_key(|&p| front[p]).unwrap();
            prop_assert_eq!(d[lowest_min], f64::INFINITY);
            prop_assert_eq!(d[highest_max], f64::INFINITY);
        }
    }

    #[test]
    fn invariant_under_positive_scaling_of_an_objective(
        (points, front) in points_and_front(),
        objective in any::<prop::sample::Index>(),
        power in -8i32..8,
        factor in 0.01f64..100.0,
    ) {
        let k = objective.index(points.m);
        let before = crowding_distance(points.view(), &front, CrowdingVariant::Paper).unwrap();
        // A power of two scales exactly: identical distances.
        let mut exact = points.clone();
        exact.data.iter_mut().skip(k).step_by(points.m).for_each(|v| *v *= 2f64.powi(power));
        prop_assert!(same(&crowding_distance(exact.view(), &front, CrowdingVariant::Paper).unwrap(), &before));
        // Any positive factor: equal up to rounding.
        let mut scaled = points.clone();
        scaled.data.iter_mut().skip(k).step_by(points.m).for_each(|v| *v *= factor);
        let after = crowding_distance(scaled.view(), &front, CrowdingVariant::Paper).unwrap();
        prop_assert!(close(&after, &before), "{:?} vs {:?}", after, before);
    }

    #[test]
    fn invariant_under_translation_of_an_objective(
        points in grid_points(1..=5, 40),
        objective in any::<prop::sample::Index>(),
        shift in -1000i32..1000,
    ) {
        // Integer grids shifted by integers: exact arithmetic, identical distances.
        let front = front_of_all(&points);
        let k = objective.index(points.m);
        let before = crowding_distance(points.view(), &front, CrowdingVariant::Paper).unwrap();
        let mut moved = points.clone();
        moved.data.iter_mut().skip(k).step_by(points.m).for_each(|v| *v += f64::from(shift));
        prop_assert!(same(&crowding_distance(moved.view(), &front, CrowdingVariant::Paper).unwrap(), &before));
    }

    #[test]
    fn all_fronts_at_once_equals_front_by_front(points in points(1..=4, 40)) {
        let view = points.view();
        let fronts = non_dominated_sort(view, SortAlgorithm::Auto);
        let all = crowding_distances(view, &fronts, CrowdingVariant::Paper);
        let mut reused = Vec::new();
        ParetoSorter::new().crowding_into(view, &fronts, CrowdingVariant::Paper, &mut reused).unwrap();
        prop_assert!(same(&all, &reused));
        for front in fronts.fronts() {
            let d = reference_crowding(&points, front, false);
            for (&i, &x) in front.iter().zip(&d) {
                prop_assert_eq!(all[i].to_bits(), x.to_bits());
            }
        }
    }
}

prop_compose! {
    /// A true two-objective front (points `(t, 1 - t)` from a few levels, so
    /// with duplicates) of 1 to 80 points, listed in arbitrary order: the
    /// small-front path (up to 64 points, each objective's insertion sort
    /// started from the previous order reversed) and the general one.
    fn two_objective_front()(levels in 1u32..40, ts in prop::collection::vec(0u32..40, 1..=80))
        (front in Just((0..ts.len()).collect::<Vec<_>>()).prop_shuffle(),
         points in Just(PointSet {
             m: 2,
             data: ts.iter().flat_map(|&t| {
                 let t = f64::from(t % levels) / f64::from(levels);
                 [t, 1.0 - t]
             }).collect(),
         }))
        -> (PointSet, Vec<usize>) {
        (points, front)
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn two_objective_fronts_match_the_reference((points, front) in two_objective_front()) {
        let mut ascending = front.clone();
        ascending.sort_unstable();
        for (variant, deb_c) in [(CrowdingVariant::Paper, false), (CrowdingVariant::DebC, true)] {
            let want = reference_crowding(&points, &front, deb_c);
            let got = crowding_distance(points.view(), &front, variant).unwrap();
            prop_assert!(same(&got, &want), "{:?} {:?} vs {:?}", variant, got, want);
            let want = reference_crowding(&points, &ascending, deb_c);
            let mut reused = Vec::new();
            ParetoSorter::new().front_crowding_into(points.view(), &ascending, variant, &mut reused).unwrap();
            prop_assert!(same(&reused, &want));
        }
    }
}
