//! `ParetoSorter::order_into` and `sort_into` for two objectives against a
//! reference computed independently: fronts from Deb's sort, crowding
//! distances straight from the definition (and from the general per-front
//! crowding), the order by (front, crowding descending, index). Crowding is
//! compared bit for bit, since for two objectives `order_into` takes each
//! front's crowding from the sort's lexicographic order instead of sorting
//! the front again. Inputs: optimizer population sizes and beyond, from
//! small grids (ties, duplicates, `-0.0`), layered sets with any number of
//! fronts, huge values (ranges that overflow, taken in halves), with and
//! without violations; every algorithm; one sorter is reused across inputs
//! of different sizes.

mod common;

use common::*;
use loft_pareto::{
    constrained_non_dominated_sort, crowding_distances, CrowdingVariant, Fronts, ObjectiveMatrix,
    ParetoOrder, ParetoSorter, SortAlgorithm,
};
use proptest::prelude::*;

/// The order-preserving key of the fast algorithms, written out again
/// (`-0.0` and `0.0` share one): the general path orders a front by the
/// complement of the crowding distance's key, which also places NaN.
fn key(x: f64) -> u64 {
    let bits = (x + 0.0).to_bits();
    if bits >> 63 == 1 {
        !bits
    } else {
        bits | (1 << 63)
    }
}

/// Paper crowding distances of `front` (ascending indices) from the
/// definition: per objective, the front sorted by (value, index) with
/// `-0.0 == 0.0`; extremes `+inf`; interior points add the gap between their
/// neighbours over the range (values taken as `x + 0.0`, as the integer keys
/// of the general path give them back), objective after objective from 0;
/// a range that overflows is taken in halves.
fn reference_crowding(points: &PointSet, front: &[usize]) -> Vec<f64> {
    let l = front.len();
    let mut d = vec![0.0; l];
    if l <= 2 {
        return vec![f64::INFINITY; l];
    }
    for k in 0..points.m {
        let value = |r: usize| points.row(front[r])[k] + 0.0;
        let mut by_value: Vec<usize> = (0..l).collect();
        by_value.sort_by(|&a, &b| value(a).partial_cmp(&value(b)).unwrap().then(a.cmp(&b)));
        d[by_value[0]] = f64::INFINITY;
        d[by_value[l - 1]] = f64::INFINITY;
        let range = value(by_value[l - 1]) - value(by_value[0]);
        if range.is_finite() {
            if range > 0.0 {
                for w in by_value.windows(3) {
                    d[w[1]] += (value(w[2]) - value(w[0])) / range;
                }
            }
        } else {
            // A range beyond f64::MAX: gaps and range in halves (exact for
            // such values), so the quotients are finite, never NaN.
            let half = |r: usize| value(r) * 0.5;
            let range = half(by_value[l - 1]) - half(by_value[0]);
            for w in by_value.windows(3) {
                d[w[1]] += (half(w[2]) - half(w[0])) / range;
            }
        }
    }
    d
}

/// The reference order and crowding of `points` under `violations`.
fn reference(points: &PointSet, violations: Option<&[f64]>) -> ParetoOrder {
    let n = points.n();
    let view = points.view();
    let zeros = vec![0.0; n];
    let fronts =
        constrained_non_dominated_sort(view, violations.unwrap_or(&zeros), SortAlgorithm::DebFast)
            .unwrap();
    let mut crowding = vec![0.0; n];
    for front in fronts.fronts() {
        for (&i, &d) in front.iter().zip(&reference_crowding(points, front)) {
            crowding[i] = d;
        }
    }
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by_key(|&i| (fronts.rank()[i], !key(crowding[i]), i));
    let mut rank = vec![0; n];
    for (position, &i) in order.iter().enumerate() {
        rank[i] = position + 1;
    }
    ParetoOrder {
        fronts,
        crowding,
        order,
        rank,
    }
}

fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

/// `order_into` and `sort_into` of `sorter` on `points` equal the reference.
fn check(
    sorter: &mut ParetoSorter,
    points: &PointSet,
    violations: Option<&[f64]>,
) -> Result<(), TestCaseError> {
    let want = reference(points, violations);
    let view = points.view();
    // The general crowding (what `order_into` computes for fronts with
    // duplicates or overflowing ranges) agrees with the definition, bit for
    // bit.
    let general = crowding_distances(view, &want.fronts, CrowdingVariant::Paper);
    prop_assert!(
        same_bits(&general, &want.crowding),
        "{:?} vs {:?}",
        general,
        want.crowding
    );
    let mut got = ParetoOrder::default();
    sorter.order_into(view, violations, &mut got).unwrap();
    prop_assert_eq!(&got.fronts, &want.fronts);
    prop_assert!(
        same_bits(&got.crowding, &want.crowding),
        "crowding {:?} vs {:?}",
        got.crowding,
        want.crowding
    );
    prop_assert_eq!(&got.order, &want.order);
    prop_assert_eq!(&got.rank, &want.rank);
    let mut fronts = Fronts::default();
    sorter.sort_into(view, violations, &mut fronts).unwrap();
    prop_assert_eq!(&fronts, &want.fronts);
    Ok(())
}

/// A grid value: an integer in `0..levels` over `scale`, `0` sometimes `-0.0`.
fn grid_value(levels: u32, scale: f64) -> impl Strategy<Value = f64> {
    (0..levels, any::<bool>()).prop_map(move |(v, negative_zero)| {
        if v == 0 && negative_zero {
            -0.0
        } else {
            f64::from(v) / scale
        }
    })
}

prop_compose! {
    /// Up to 130 two-objective points on a small grid.
    fn grid_2d()(n in 0usize..=130, levels in 1u32..7, scale in prop::sample::select(vec![1.0, 3.0, 1e-3]))
        (data in prop::collection::vec(grid_value(levels, scale), 2 * n)) -> PointSet {
        PointSet { m: 2, data }
    }
}

prop_compose! {
    /// Up to 130 points in `layers` fronts: layer `k` on the line
    /// `f1 + f2 = 2k + 1` (every point of a layer dominates every point of
    /// the next), positions on a grid (duplicates), layers shuffled.
    fn layered_2d()(n in 1usize..=130, layers in 1usize..=64)
        (cells in prop::collection::vec((0..layers, 0u32..8), n)) -> PointSet {
        let data = cells
            .iter()
            .flat_map(|&(k, t)| {
                let t = f64::from(t) / 8.0;
                [k as f64 + t, k as f64 + 1.0 - t]
            })
            .collect();
        PointSet { m: 2, data }
    }
}

prop_compose! {
    /// Up to 130 points with some huge values: ranges that overflow to
    /// infinity, measured in halves by both paths (finite distances, never
    /// NaN).
    fn huge_2d()(n in 0usize..=130)
        (data in prop::collection::vec(
            prop_oneof![
                3 => (0u32..4).prop_map(f64::from),
                1 => prop::sample::select(vec![f64::MAX, -f64::MAX, 1e308, -1e308]),
            ],
            2 * n,
        )) -> PointSet {
        PointSet { m: 2, data }
    }
}

/// Any of the point sets above, or continuous ones (ties unlikely).
fn points_2d() -> impl Strategy<Value = PointSet> {
    prop_oneof![
        3 => grid_2d(),
        2 => layered_2d(),
        1 => huge_2d(),
        2 => continuous_points(2..=2, 130),
    ]
}

/// Violations for `n` points: 0 (feasible) often, else from a few values
/// (ties, so infeasible fronts of several points) or continuous.
fn violations_for(n: usize) -> impl Strategy<Value = Option<Vec<f64>>> {
    prop_oneof![
        1 => Just(None),
        1 => Just(Some(vec![0.0; n])),
        3 => prop::collection::vec(
            prop_oneof![
                4 => Just(0.0),
                2 => prop::sample::select(vec![0.5, 1.0, 2.0]),
                1 => 0.001f64..3.0,
            ],
            n,
        )
        .prop_map(Some),
    ]
}

prop_compose! {
    fn case()(points in points_2d())
        (violations in violations_for(points.n()), points in Just(points))
        -> (PointSet, Option<Vec<f64>>) {
        (points, violations)
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(600))]

    #[test]
    fn order_into_equals_the_reference((points, violations) in case()) {
        for algorithm in std::iter::once(SortAlgorithm::Auto).chain(SortAlgorithm::CONCRETE) {
            check(&mut ParetoSorter::with_algorithm(algorithm), &points, violations.as_deref())?;
        }
    }

    /// One sorter through inputs of different sizes and feasibility: no
    /// state of one call leaks into the next.
    #[test]
    fn a_reused_sorter_equals_the_reference(cases in prop::collection::vec(case(), 1..8)) {
        let mut sorter = ParetoSorter::new();
        for (points, violations) in &cases {
            check(&mut sorter, points, violations.as_deref())?;
        }
    }
}

/// Every number of fronts from 1 to 64 (a front per layer, shuffled), up
/// to one point per front.
#[test]
fn every_number_of_fronts_up_to_64() {
    use rand::seq::SliceRandom;
    let mut rng = loft_core::rng_from_seed(64);
    let mut sorter = ParetoSorter::new();
    for layers in 1..=64usize {
        for n in [layers, 64] {
            let mut cells: Vec<usize> = (0..n).map(|j| j % layers).collect();
            cells.shuffle(&mut rng);
            let data: Vec<f64> = cells
                .iter()
                .enumerate()
                .flat_map(|(j, &k)| {
                    let t = (j % 7) as f64 / 7.0;
                    [k as f64 + t, k as f64 + 1.0 - t]
                })
                .collect();
            let points = PointSet { m: 2, data };
            check(&mut sorter, &points, None).unwrap();
            assert_eq!(reference(&points, None).fronts.len(), layers);
        }
    }
}

#[test]
fn edge_cases_equal_the_reference() {
    let mut sorter = ParetoSorter::new();
    let sets: Vec<Vec<f64>> = vec![
        vec![],
        vec![0.5, 0.5],
        vec![-0.0, 0.0, 0.0, -0.0],
        vec![1.0; 2 * 64],
        [[-0.0, 1.0], [0.0, 1.0], [1.0, -0.0], [1.0, 0.0], [0.5, 0.5]].concat(),
        (0..64)
            .flat_map(|i| [f64::from(i), f64::from(63 - i)])
            .collect(),
        (0..64).flat_map(|i| [f64::from(i), f64::from(i)]).collect(),
    ];
    for data in sets {
        let points = PointSet { m: 2, data };
        let n = points.n();
        check(&mut sorter, &points, None).unwrap();
        check(&mut sorter, &points, Some(&vec![0.0; n])).unwrap();
        check(&mut sorter, &points, Some(&vec![0.25; n])).unwrap();
        let mixed: Vec<f64> = (0..n).map(|i| [0.0, 1.0, 0.0, 2.0][i % 4]).collect();
        check(&mut sorter, &points, Some(&mixed)).unwrap();
    }
}

/// The scheme's hand example (spec §3.2).
#[test]
fn hand_computed_order_2d() {
    let data = [0.0, 1.0, 0.2, 0.7, 0.5, 0.4, 0.6, 0.35, 1.0, 0.0, 1.0, 1.0];
    let mut out = ParetoOrder::default();
    ParetoSorter::new()
        .order_into(ObjectiveMatrix::new(&data, 2).unwrap(), None, &mut out)
        .unwrap();
    assert_eq!(out.fronts.rank(), &[0, 0, 0, 0, 0, 1]);
    // Front 0 crowding: [inf, 1.1, 0.75, 0.9, inf]; front 1: inf.
    assert_eq!(out.order, vec![0, 4, 1, 3, 2, 5]);
    assert_eq!(out.rank, vec![1, 3, 5, 4, 2, 6]);
    let expected = [f64::INFINITY, 1.1, 0.75, 0.9, f64::INFINITY, f64::INFINITY];
    assert_eq!(out.crowding.len(), expected.len());
    for (i, (&got, &want)) in out.crowding.iter().zip(&expected).enumerate() {
        let close = if want.is_infinite() {
            got == want
        } else {
            (got - want).abs() < 1e-12
        };
        assert!(close, "crowding[{i}] = {got}, expected {want}");
    }
}
