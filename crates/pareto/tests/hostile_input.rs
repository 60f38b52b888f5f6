//! Hostile input to the public API of loft-pareto (issue 18): out-of-range
//! indices, NaN, infinities, huge and subnormal values, signed zeros, ragged
//! and empty shapes. Every call returns a typed error or the right value
//! (checked against brute force where one is easy), never a panic, in
//! release builds as in debug builds (no check is a `debug_assert` only).

#![allow(clippy::needless_range_loop)] // index loops mirror the brute-force definitions

mod common;

use common::*;
use loft_pareto::{
    compare, constrained_compare, constrained_dominates, crowding_distance, crowding_distances,
    dominates, non_dominated_sort, pareto_order, try_crowding_distances, try_non_dominated_sort,
    Archive, CrowdingVariant, Dominance, Fronts, Insertion, ObjectiveMatrix, ParetoError,
    ParetoOrder, ParetoSorter, SortAlgorithm,
};
use proptest::prelude::*;

const ALGORITHMS: [SortAlgorithm; 6] = [
    SortAlgorithm::Auto,
    SortAlgorithm::DebFast,
    SortAlgorithm::Sweep2d,
    SortAlgorithm::Sweep3d,
    SortAlgorithm::EnsBs,
    SortAlgorithm::EnsNdt,
];

// ---------------------------------------------------------------------------
// Regression tests: the cases of issue 18 as reproduced.
// ---------------------------------------------------------------------------

/// Item 8: `crowding_distance` with a front index beyond the matrix panicked
/// (index out of bounds in crowding.rs).
#[test]
fn crowding_distance_with_an_out_of_range_index_is_a_typed_error() {
    let data = [0.0, 1.0, 0.5, 0.5, 1.0, 0.0];
    let view = ObjectiveMatrix::new(&data, 2).unwrap();
    for variant in [CrowdingVariant::Paper, CrowdingVariant::DebC] {
        for front in [
            vec![3],
            vec![0, 1, 2, 3],
            vec![0, usize::MAX, 1],
            vec![7, 0, 1],
        ] {
            let largest = *front.iter().max().unwrap();
            let expected = ParetoError::IndexOutOfRange {
                what: "point",
                index: largest,
                len: 3,
            };
            assert_eq!(
                crowding_distance(view, &front, variant),
                Err(expected.clone())
            );
            let mut out = vec![42.0];
            assert_eq!(
                ParetoSorter::new().front_crowding_into(view, &front, variant, &mut out),
                Err(expected.clone())
            );
            assert_eq!(out, vec![42.0], "the output is untouched on error");
            let message = expected.to_string();
            assert!(
                message.contains(&largest.to_string()) && message.contains("length is 3"),
                "{message}"
            );
        }
    }
    // An empty matrix: every index is out of range, the empty front is fine.
    let empty = ObjectiveMatrix::new(&[], 2).unwrap();
    assert_eq!(
        crowding_distance(empty, &[0], CrowdingVariant::Paper),
        Err(ParetoError::IndexOutOfRange {
            what: "point",
            index: 0,
            len: 0
        })
    );
    assert_eq!(
        crowding_distance(empty, &[], CrowdingVariant::Paper),
        Ok(vec![])
    );
}

/// Fronts of another point set: a typed error from the checked entries, a
/// documented panic (with the error's message) from the infallible one.
#[test]
fn crowding_over_fronts_of_another_point_set_is_a_typed_error() {
    let data = [0.0, 1.0, 1.0, 0.0];
    let view = ObjectiveMatrix::new(&data, 2).unwrap();
    for ranks in [vec![0, 0, 0], vec![0]] {
        let fronts = Fronts::from_ranks(ranks.clone()).unwrap();
        let expected = ParetoError::LengthMismatch {
            what: "fronts (points)",
            got: ranks.len(),
            expected: 2,
        };
        assert_eq!(
            try_crowding_distances(view, &fronts, CrowdingVariant::Paper),
            Err(expected.clone())
        );
        let mut out = vec![1.0];
        assert_eq!(
            ParetoSorter::new().crowding_into(view, &fronts, CrowdingVariant::Paper, &mut out),
            Err(expected)
        );
        assert_eq!(out, vec![1.0]);
    }
    let fronts = non_dominated_sort(view, SortAlgorithm::Auto);
    assert_eq!(
        try_crowding_distances(view, &fronts, CrowdingVariant::Paper).unwrap(),
        crowding_distances(view, &fronts, CrowdingVariant::Paper)
    );
}

#[test]
#[should_panic(expected = "fronts (points) has 3 values, expected 2")]
fn infallible_crowding_distances_panics_with_the_typed_message() {
    let data = [0.0, 1.0, 1.0, 0.0];
    let view = ObjectiveMatrix::new(&data, 2).unwrap();
    let fronts = Fronts::from_ranks(vec![0, 0, 0]).unwrap();
    let _ = crowding_distances(view, &fronts, CrowdingVariant::Paper);
}

/// `Fronts::from_ranks(vec![usize::MAX])` overflowed `r + 1` (and a huge
/// rank allocated that many empty fronts); `front(k)` had no checked twin.
#[test]
fn fronts_from_out_of_range_ranks_are_a_typed_error() {
    assert_eq!(
        Fronts::from_ranks(vec![usize::MAX]).unwrap_err(),
        ParetoError::IndexOutOfRange {
            what: "front",
            index: usize::MAX,
            len: 1
        }
    );
    assert_eq!(
        Fronts::from_ranks(vec![0, 1, 3]).unwrap_err(),
        ParetoError::IndexOutOfRange {
            what: "front",
            index: 3,
            len: 3
        }
    );
    let f = Fronts::from_ranks(vec![0, 2, 2]).unwrap();
    assert_eq!(f.fronts(), &[vec![0], vec![], vec![1, 2]]);
    assert_eq!(f.try_front(2), Ok(&[1, 2][..]));
    assert_eq!(
        f.try_front(3),
        Err(ParetoError::IndexOutOfRange {
            what: "front",
            index: 3,
            len: 3
        })
    );
    assert!(Fronts::from_ranks(vec![]).unwrap().is_empty());
}

/// Every index-based accessor has a checked twin naming index and length.
#[test]
fn checked_accessors_name_the_index_and_the_length() {
    let data = [1.0, 2.0, 3.0, 4.0];
    let view = ObjectiveMatrix::new(&data, 2).unwrap();
    assert_eq!(view.try_row(1), Ok(&[3.0, 4.0][..]));
    assert_eq!(view.try_get(1, 0), Ok(3.0));
    let oob = |what, index, len| ParetoError::IndexOutOfRange { what, index, len };
    assert_eq!(view.try_row(2), Err(oob("point", 2, 2)));
    assert_eq!(view.try_get(2, 0), Err(oob("point", 2, 2)));
    assert_eq!(view.try_get(0, 2), Err(oob("objective", 2, 2)));
    let mut a = Archive::new(1, 2);
    a.insert(&[0.5], &[1.0, 2.0], 0.0);
    assert_eq!(a.try_decision(0), Ok(&[0.5][..]));
    assert_eq!(a.try_objectives(0), Ok(&[1.0, 2.0][..]));
    assert_eq!(a.try_violation(0), Ok(0.0));
    assert_eq!(a.try_decision(1), Err(oob("member", 1, 1)));
    assert_eq!(
        a.try_objectives(usize::MAX),
        Err(oob("member", usize::MAX, 1))
    );
    assert_eq!(a.try_violation(1), Err(oob("member", 1, 1)));
}

/// With zero decision variables the member slice is empty, not out of
/// bounds: the accessor still refuses an index beyond the members.
#[test]
#[should_panic(expected = "member index 3 is out of range: the length is 1")]
fn zero_width_member_accessor_refuses_an_index_beyond_the_members() {
    let mut a = Archive::new(0, 2);
    a.insert(&[], &[1.0, 2.0], 0.0);
    let _ = a.decision(3);
}

#[test]
#[should_panic(expected = "objective index 2 out of range for 2 objectives")]
fn objective_accessor_refuses_a_column_beyond_the_row() {
    // `get(0, 2)` used to return the next row's first value.
    let data = [1.0, 2.0, 3.0, 4.0];
    let view = ObjectiveMatrix::new(&data, 2).unwrap();
    let _ = view.get(0, 2);
}

/// Item 14: in release builds `dominates` with different lengths or NaN
/// returned `true` (the checks were `debug_assert`s).
#[test]
fn dominance_with_different_lengths_is_never_true() {
    assert!(!dominates(&[0.0], &[1.0, 1.0]));
    assert!(!dominates(&[0.0, 0.0], &[1.0]));
    assert!(!dominates(&[], &[1.0]));
    assert!(!dominates(&[0.0, 0.0, 0.0], &[1.0, 1.0]));
    assert_eq!(compare(&[0.0], &[1.0, 1.0]), Dominance::Incomparable);
    assert_eq!(compare(&[], &[1.0]), Dominance::Incomparable);
    assert_eq!(compare(&[], &[]), Dominance::Equal);
    // Feasibility decides nothing for vectors that cannot be compared.
    assert!(!constrained_dominates(&[0.0], 0.0, &[1.0, 1.0], 1.0));
    assert_eq!(
        constrained_compare(&[0.0], 0.0, &[1.0, 1.0], 1.0),
        Dominance::Incomparable
    );
}

#[test]
fn nan_never_dominates_and_is_never_dominated() {
    let nan = f64::NAN;
    // The reproduced case: [NaN, 0] "dominated" [1, 1].
    assert!(!dominates(&[nan, 0.0], &[1.0, 1.0]));
    assert!(!dominates(&[1.0, 1.0], &[nan, 2.0]));
    assert!(!dominates(&[0.0, nan], &[0.0, nan]));
    for (a, b) in [
        (vec![nan], vec![0.0]),
        (vec![0.0, nan], vec![1.0, 1.0]),
        (vec![nan, nan], vec![nan, nan]),
        (vec![1.0, 2.0], vec![0.0, nan]),
    ] {
        assert!(!dominates(&a, &b) && !dominates(&b, &a), "{a:?} {b:?}");
        assert_eq!(compare(&a, &b), Dominance::Incomparable, "{a:?} {b:?}");
        assert_eq!(compare(&b, &a), Dominance::Incomparable, "{a:?} {b:?}");
        assert!(!constrained_dominates(&a, 0.0, &b, 0.0));
        assert_eq!(
            constrained_compare(&a, 0.0, &b, 0.0),
            Dominance::Incomparable
        );
    }
    // Infinities are ordinary values.
    assert!(dominates(&[f64::NEG_INFINITY], &[f64::MIN]));
    assert!(dominates(&[f64::MAX, 0.0], &[f64::INFINITY, 0.0]));
    assert_eq!(
        compare(&[f64::INFINITY], &[f64::INFINITY]),
        Dominance::Equal
    );
}

#[test]
fn invalid_violations_make_a_point_incomparable() {
    for bad in [
        f64::NAN,
        -1.0,
        -f64::MIN_POSITIVE,
        f64::INFINITY,
        f64::NEG_INFINITY,
    ] {
        // A feasible point used to "dominate" a NaN-violation point.
        assert!(!constrained_dominates(&[9.0], 0.0, &[1.0], bad), "{bad}");
        assert!(!constrained_dominates(&[1.0], bad, &[9.0], 0.0), "{bad}");
        assert!(!constrained_dominates(&[1.0], bad, &[9.0], 0.5), "{bad}");
        assert_eq!(
            constrained_compare(&[9.0], 0.0, &[1.0], bad),
            Dominance::Incomparable
        );
        assert_eq!(
            constrained_compare(&[1.0], bad, &[1.0], bad),
            Dominance::Incomparable
        );
    }
    // -0.0 is a valid, feasible violation.
    assert!(constrained_dominates(&[1.0], -0.0, &[1.0], 0.5));
}

/// A candidate for an archive: decision, objectives, violation.
type Candidate = (Vec<f64>, Vec<f64>, f64);

/// Item 14: `Archive::insert` with NaN evicted a valid member (release), and
/// a wrong-length `x` misaligned the stored rows.
#[test]
fn archive_insert_with_nan_evicts_nothing() {
    // Two objectives, feasible (the indexed path), three objectives (the
    // scan), infeasible members, and a bounded archive at capacity.
    let cases: Vec<(Archive, Vec<Candidate>)> = vec![
        (
            Archive::new(1, 2),
            vec![
                (vec![0.0], vec![1.0, 2.0], 0.0),
                (vec![1.0], vec![2.0, 1.0], 0.0),
            ],
        ),
        (
            Archive::new(1, 3),
            vec![
                (vec![0.0], vec![1.0, 2.0, 3.0], 0.0),
                (vec![1.0], vec![3.0, 2.0, 1.0], 0.0),
            ],
        ),
        (
            Archive::new(1, 2),
            vec![
                (vec![0.0], vec![1.0, 2.0], 0.5),
                (vec![1.0], vec![2.0, 1.0], 0.5),
            ],
        ),
        (
            Archive::bounded(1, 2, 2),
            vec![
                (vec![0.0], vec![1.0, 2.0], 0.0),
                (vec![1.0], vec![2.0, 1.0], 0.0),
            ],
        ),
    ];
    for (mut archive, members) in cases {
        let m = archive.objective_count();
        for (x, f, cv) in &members {
            assert_eq!(archive.insert(x, f, *cv), Insertion::Added);
        }
        let before = archive.clone();
        let cv = members[0].2;
        let mut bad: Vec<Candidate> = Vec::new();
        for k in 0..m {
            for value in [f64::NAN, f64::NEG_INFINITY, f64::INFINITY] {
                let mut f = vec![0.0; m];
                f[k] = value;
                bad.push((vec![9.0], f, cv));
            }
        }
        bad.push((vec![9.0], vec![0.0; m], f64::NAN));
        bad.push((vec![9.0], vec![0.0; m], -0.5));
        bad.push((vec![9.0], vec![0.0; m], f64::INFINITY));
        bad.push((vec![9.0], vec![0.0; m + 1], cv));
        bad.push((vec![9.0], vec![0.0; m - 1], cv));
        bad.push((vec![], vec![0.0; m], cv));
        bad.push((vec![9.0, 9.0], vec![0.0; m], cv));
        for (x, f, v) in &bad {
            assert_eq!(
                archive.insert(x, f, *v),
                Insertion::Invalid,
                "{x:?} {f:?} {v}"
            );
            assert_eq!(archive, before, "{x:?} {f:?} {v}");
            assert!(archive.try_insert(x, f, *v).is_err(), "{x:?} {f:?} {v}");
            assert_eq!(archive, before);
        }
        // Valid candidates still work afterwards, with aligned rows.
        assert_eq!(archive.insert(&[7.0], &vec![0.0; m], 0.0), Insertion::Added);
        assert_eq!(archive.len(), 1);
        assert_eq!(archive.decision(0), &[7.0]);
        assert_eq!(archive.objectives(0), &vec![0.0; m][..]);
    }
}

#[test]
fn archive_try_insert_names_the_bad_field() {
    let mut a = Archive::new(2, 2);
    assert_eq!(
        a.try_insert(&[0.0], &[0.0, 0.0], 0.0),
        Err(ParetoError::LengthMismatch {
            what: "decision",
            got: 1,
            expected: 2
        })
    );
    assert_eq!(
        a.try_insert(&[0.0, 0.0], &[0.0], 0.0),
        Err(ParetoError::LengthMismatch {
            what: "objectives",
            got: 1,
            expected: 2
        })
    );
    assert!(matches!(
        a.try_insert(&[0.0, 0.0], &[0.0, f64::NAN], 0.0),
        Err(ParetoError::NonFinite { row: 0, column: 1, value }) if value.is_nan()
    ));
    assert!(matches!(
        a.try_insert(&[0.0, 0.0], &[0.0, 0.0], f64::NAN),
        Err(ParetoError::BadViolation { index: 0, value }) if value.is_nan()
    ));
    assert!(a.is_empty());
}

/// Crowding over a range wider than `f64::MAX` (`MAX − (−MAX)`) was NaN
/// (`inf / inf`): the range is now taken in halves.
#[test]
fn crowding_over_a_range_beyond_f64_max_is_exact() {
    let max = f64::MAX;
    // Interior point (0, 0.5): 2 MAX / 2 MAX in objective 1, 1 / 1 in objective 2.
    let data = [-max, 1.0, 0.0, 0.5, max, 0.0];
    let view = ObjectiveMatrix::new(&data, 2).unwrap();
    let d = crowding_distance(view, &[0, 1, 2], CrowdingVariant::Paper).unwrap();
    assert_eq!(d, vec![f64::INFINITY, 2.0, f64::INFINITY]);
    let c = crowding_distance(view, &[0, 1, 2], CrowdingVariant::DebC).unwrap();
    assert_eq!(c[1], 1.0); // (1 + 1) / 2
                           // Quarter of the range: the neighbours of the interior points are 2 MAX
                           // and MAX apart.
    let data = [-max, 4.0, -max / 2.0, 3.0, max / 2.0, 2.0, max, 1.0];
    let view = ObjectiveMatrix::new(&data, 2).unwrap();
    let d = crowding_distance(view, &[0, 1, 2, 3], CrowdingVariant::Paper).unwrap();
    assert_eq!(d[1], 0.75 + 2.0 / 3.0);
    assert_eq!(d[2], 0.75 + 2.0 / 3.0);
    // The fused small path and the general path agree, without NaN.
    for algorithm in [
        SortAlgorithm::Auto,
        SortAlgorithm::Sweep2d,
        SortAlgorithm::DebFast,
    ] {
        let mut order = ParetoOrder::default();
        ParetoSorter::with_algorithm(algorithm)
            .order_into(view, None, &mut order)
            .unwrap();
        assert_eq!(order.crowding, d, "{algorithm:?}");
        assert_eq!(order.order, vec![0, 3, 1, 2], "{algorithm:?}");
    }
}

// ---------------------------------------------------------------------------
// Property tests: arbitrary values and shapes.
// ---------------------------------------------------------------------------

/// Any `f64` a hostile caller might pass: NaN, infinities, the extremes,
/// huge and subnormal values, signed zeros, ordinary grid values.
fn hostile() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => (0i32..4).prop_map(f64::from),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        2 => finite_extreme(),
        1 => any::<f64>(),
    ]
}

/// Finite values at the edges of the range, and signed zeros.
fn finite_extreme() -> impl Strategy<Value = f64> {
    prop::sample::select(vec![
        f64::MAX,
        -f64::MAX,
        1e308,
        -1e308,
        1e200,
        -1e200,
        1e-200,
        -1e-200,
        f64::MIN_POSITIVE,
        f64::from_bits(1),
        -f64::from_bits(1),
        f64::from_bits(0x000f_ffff_ffff_ffff),
        0.0,
        -0.0,
    ])
}

/// A finite value: an ordinary grid value or an extreme one.
fn hostile_finite() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => (0i32..4).prop_map(f64::from),
        2 => finite_extreme(),
        1 => any::<f64>().prop_filter("finite", |v| v.is_finite()),
    ]
}

/// A violation a hostile caller might pass.
fn hostile_violation() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => Just(0.0),
        1 => Just(-0.0),
        2 => (1i32..3).prop_map(f64::from),
        1 => Just(f64::NAN),
        1 => Just(-1.0),
        1 => Just(f64::INFINITY),
        1 => Just(f64::from_bits(1)),
    ]
}

/// The dominance policy written out: lengths equal, no NaN, `<=` everywhere
/// and `<` somewhere.
fn reference_dominates(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len()
        && !a.iter().chain(b).any(|v| v.is_nan())
        && a.iter().zip(b).all(|(x, y)| x <= y)
        && a.iter().zip(b).any(|(x, y)| x < y)
}

fn valid_violation(v: f64) -> bool {
    v.is_finite() && v >= 0.0
}

fn reference_constrained(a: &[f64], cv_a: f64, b: &[f64], cv_b: f64) -> bool {
    if a.len() != b.len() || !valid_violation(cv_a) || !valid_violation(cv_b) {
        return false;
    }
    match (cv_a == 0.0, cv_b == 0.0) {
        (true, false) => true,
        (false, true) => false,
        (false, false) => cv_a < cv_b,
        (true, true) => reference_dominates(a, b),
    }
}

/// The fronts by brute force: peel the points no remaining point dominates.
fn brute_force_ranks(points: &PointSet) -> Vec<usize> {
    let n = points.n();
    let mut rank = vec![usize::MAX; n];
    let mut level = 0;
    while rank.contains(&usize::MAX) {
        let current: Vec<usize> = (0..n)
            .filter(|&i| {
                rank[i] == usize::MAX
                    && !(0..n).any(|j| {
                        rank[j] == usize::MAX && reference_dominates(points.row(j), points.row(i))
                    })
            })
            .collect();
        for &i in &current {
            rank[i] = level;
        }
        level += 1;
    }
    rank
}

prop_compose! {
    /// A finite point set with extreme values (huge, subnormal, ±MAX, ±0).
    fn hostile_points(objectives: std::ops::RangeInclusive<usize>, max_points: usize)
        (m in objectives, n in 0..=max_points)
        (data in prop::collection::vec(hostile_finite(), n * m), m in Just(m))
        -> PointSet {
        PointSet { m, data }
    }
}

/// `x / 4` is exact (no subnormal on the way).
fn quarter_is_exact(x: f64) -> bool {
    (x * 0.25) * 4.0 == x
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1000))]

    /// Dominance on any two vectors (any lengths, any values) follows the
    /// documented policy, and compare agrees with dominates.
    #[test]
    fn dominance_of_arbitrary_vectors_follows_the_policy(
        a in prop::collection::vec(hostile(), 0..4),
        b in prop::collection::vec(hostile(), 0..4),
        cv_a in hostile_violation(),
        cv_b in hostile_violation(),
    ) {
        prop_assert_eq!(dominates(&a, &b), reference_dominates(&a, &b));
        prop_assert!(!(dominates(&a, &b) && dominates(&b, &a)));
        let expected = if reference_dominates(&a, &b) {
            Dominance::Dominates
        } else if reference_dominates(&b, &a) {
            Dominance::Dominated
        } else if a.len() == b.len() && a.iter().zip(&b).all(|(x, y)| x == y) {
            Dominance::Equal
        } else {
            Dominance::Incomparable
        };
        prop_assert_eq!(compare(&a, &b), expected);
        prop_assert_eq!(
            constrained_dominates(&a, cv_a, &b, cv_b),
            reference_constrained(&a, cv_a, &b, cv_b)
        );
        let expected = if reference_constrained(&a, cv_a, &b, cv_b) {
            Dominance::Dominates
        } else if reference_constrained(&b, cv_b, &a, cv_a) {
            Dominance::Dominated
        } else if a.len() == b.len()
            && valid_violation(cv_a)
            && valid_violation(cv_b)
            && cv_a == cv_b
            && a.iter().zip(&b).all(|(x, y)| x == y)
        {
            Dominance::Equal
        } else {
            Dominance::Incomparable
        };
        prop_assert_eq!(constrained_compare(&a, cv_a, &b, cv_b), expected);
    }

    /// A matrix view of any data and width: a view iff the width is positive,
    /// divides the length and every value is finite; else the right error.
    #[test]
    fn objective_matrix_of_arbitrary_data_is_a_view_or_the_right_error(
        data in prop::collection::vec(hostile(), 0..12),
        m in 0usize..5,
    ) {
        match ObjectiveMatrix::new(&data, m) {
            Ok(view) => {
                prop_assert!(m > 0 && data.len() % m == 0 && data.iter().all(|v| v.is_finite()));
                prop_assert_eq!(view.len(), data.len() / m);
            }
            Err(ParetoError::NoObjectives) => prop_assert_eq!(m, 0),
            Err(ParetoError::RaggedMatrix { len, objectives }) => {
                prop_assert!(m > 0 && data.len() % m != 0);
                prop_assert_eq!((len, objectives), (data.len(), m));
            }
            Err(ParetoError::NonFinite { row, column, value }) => {
                let first = data.iter().position(|v| !v.is_finite()).unwrap();
                prop_assert_eq!((row, column), (first / m, first % m));
                prop_assert_eq!(value.to_bits(), data[first].to_bits());
            }
            Err(e) => prop_assert!(false, "unexpected {e:?}"),
        }
    }

    /// Every algorithm sorts extreme finite values into the brute-force fronts.
    #[test]
    fn sorting_extreme_values_matches_brute_force_ranks(points in hostile_points(1..=4, 24)) {
        let expected = brute_force_ranks(&points);
        let view = points.view();
        for algorithm in ALGORITHMS {
            match try_non_dominated_sort(view, algorithm) {
                Ok(fronts) => prop_assert_eq!(fronts.rank(), &expected[..], "{:?}", algorithm),
                Err(ParetoError::UnsupportedObjectives { max, .. }) => {
                    prop_assert!(points.m > max)
                }
                Err(e) => prop_assert!(false, "{algorithm:?}: {e:?}"),
            }
        }
    }

    /// Crowding of extreme values is `+inf` or finite and `>= 0` (never NaN),
    /// at most M for the paper version, and equals the definition computed
    /// on the values divided by 4 (where the range is finite), bit for bit.
    #[test]
    fn crowding_of_extreme_values_is_never_nan(points in hostile_points(1..=3, 20)) {
        let view = points.view();
        let fronts = non_dominated_sort(view, SortAlgorithm::Auto);
        let exact = points.data.iter().all(|&v| quarter_is_exact(v));
        let quarter = PointSet { m: points.m, data: points.data.iter().map(|v| v * 0.25).collect() };
        for front in fronts.fronts() {
            for variant in [CrowdingVariant::Paper, CrowdingVariant::DebC] {
                let d = crowding_distance(view, front, variant).unwrap();
                for &x in &d {
                    prop_assert!(x == f64::INFINITY || (x.is_finite() && x >= 0.0), "{x}");
                    prop_assert!(x == f64::INFINITY || x <= points.m as f64 + 1e-9, "{x}");
                }
                if exact {
                    let reference = reference_crowding(&quarter, front, variant == CrowdingVariant::DebC);
                    prop_assert!(
                        d.iter().zip(&reference).all(|(a, b)| a.to_bits() == b.to_bits()),
                        "{:?} vs {:?}", d, reference
                    );
                }
            }
        }
        // The order of the Pareto sorting scheme: a permutation, its inverse
        // the ranks, no NaN crowding.
        let mut order = ParetoOrder::default();
        let mut sorter = ParetoSorter::new();
        sorter.order_into(view, None, &mut order).unwrap();
        let mut sorted = order.order.clone();
        sorted.sort_unstable();
        prop_assert_eq!(sorted, (0..points.n()).collect::<Vec<_>>());
        for (position, &i) in order.order.iter().enumerate() {
            prop_assert_eq!(order.rank[i], position + 1);
        }
        prop_assert!(order.crowding.iter().all(|c| !c.is_nan()));
        prop_assert_eq!(pareto_order(view, None).unwrap(), order);
    }

    /// Crowding with arbitrary indices: an error naming the largest index
    /// iff one is out of range, else one distance per index.
    #[test]
    fn crowding_with_arbitrary_indices_is_an_error_or_a_value(
        points in hostile_points(1..=3, 8),
        front in prop::collection::vec(prop_oneof![0usize..10, Just(usize::MAX)], 0..8),
    ) {
        let n = points.n();
        let result = crowding_distance(points.view(), &front, CrowdingVariant::Paper);
        match front.iter().copied().max() {
            Some(largest) if largest >= n => prop_assert_eq!(
                result,
                Err(ParetoError::IndexOutOfRange { what: "point", index: largest, len: n })
            ),
            _ => prop_assert_eq!(result.unwrap().len(), front.len()),
        }
    }

    /// Fronts from arbitrary ranks: an error iff a rank is not below the
    /// number of points, else fronts that partition the points by rank.
    #[test]
    fn fronts_from_arbitrary_ranks_are_an_error_or_a_partition(
        rank in prop::collection::vec(prop_oneof![0usize..6, Just(usize::MAX)], 0..8),
    ) {
        let n = rank.len();
        match Fronts::from_ranks(rank.clone()) {
            Ok(fronts) => {
                prop_assert!(rank.iter().all(|&r| r < n));
                prop_assert_eq!(fronts.rank(), &rank[..]);
                for (k, front) in fronts.fronts().iter().enumerate() {
                    prop_assert!(front.iter().all(|&i| rank[i] == k));
                }
                prop_assert_eq!(fronts.fronts().iter().map(Vec::len).sum::<usize>(), n);
            }
            Err(ParetoError::IndexOutOfRange { what: "front", index, len }) => {
                prop_assert_eq!(len, n);
                prop_assert_eq!(Some(index), rank.iter().copied().max());
                prop_assert!(index >= n);
            }
            Err(e) => prop_assert!(false, "unexpected {e:?}"),
        }
    }

    /// An archive offered arbitrary candidates (NaN, infinities, extremes,
    /// wrong lengths, bad violations) refuses exactly the invalid ones,
    /// changing nothing for them, and holds the brute-force non-dominated
    /// set of the valid ones, rows aligned.
    #[test]
    fn archive_of_arbitrary_candidates_is_the_non_dominated_set_of_the_valid_ones(
        m in 1usize..=3,
        candidates in prop::collection::vec(
            (
                prop_oneof![8 => Just(0usize), 1 => Just(1), 1 => Just(2)],
                prop_oneof![8 => Just(0usize), 1 => Just(1), 1 => Just(2)],
                prop::collection::vec(hostile(), 4),
                hostile_violation(),
            ),
            0..30,
        ),
        capacity in prop_oneof![Just(None), (1usize..4).prop_map(Some)],
    ) {
        let mut archive = match capacity {
            None => Archive::new(1, m),
            Some(c) => Archive::bounded(1, m, c),
        };
        // Candidate i: decision [i] (one value, or a wrong length), objectives
        // of length m (or m ± 1).
        let mut valid: Vec<(usize, Vec<f64>, f64)> = Vec::new();
        for (i, (x_shape, f_shape, values, cv)) in candidates.iter().enumerate() {
            let x: Vec<f64> = match x_shape { 0 => vec![i as f64], 1 => vec![], _ => vec![i as f64; 2] };
            let f: Vec<f64> = match f_shape {
                0 => values[..m].to_vec(),
                1 => values[..m - 1].to_vec(),
                _ => values[..m + 1].to_vec(),
            };
            let is_valid = x.len() == 1 && f.len() == m && f.iter().all(|v| v.is_finite())
                && valid_violation(*cv);
            let before = archive.clone();
            let outcome = archive.insert(&x, &f, *cv);
            prop_assert_eq!(outcome == Insertion::Invalid, !is_valid, "{:?} {:?} {}", x, f, cv);
            if !is_valid {
                prop_assert_eq!(&archive, &before);
                continue;
            }
            valid.push((i, f, *cv));
            // Members: valid, aligned (decision i has candidate i's objectives
            // and violation), mutually non-dominated, no duplicates.
            for a in 0..archive.len() {
                let tag = archive.decision(a)[0] as usize;
                let (_, f_tag, cv_tag) = valid.iter().find(|(j, _, _)| *j == tag).unwrap();
                prop_assert_eq!(archive.objectives(a), &f_tag[..]);
                prop_assert_eq!(archive.violation(a).to_bits(), cv_tag.to_bits());
                for b in 0..archive.len() {
                    prop_assert!(!reference_constrained(
                        archive.objectives(b), archive.violation(b),
                        archive.objectives(a), archive.violation(a)
                    ));
                }
            }
            if capacity.is_none() {
                // Exactly the brute-force set: the valid candidates nobody
                // dominates, first of each duplicate group.
                let expected: Vec<usize> = valid
                    .iter()
                    .enumerate()
                    .filter(|&(k, (_, f, cv))| {
                        !valid.iter().any(|(_, g, w)| reference_constrained(g, *w, f, *cv))
                            && !valid[..k].iter().any(|(_, g, w)| g == f && w == cv)
                    })
                    .map(|(_, (j, _, _))| *j)
                    .collect();
                let got: Vec<usize> =
                    (0..archive.len()).map(|a| archive.decision(a)[0] as usize).collect();
                prop_assert_eq!(got, expected);
            } else {
                prop_assert!(archive.len() <= capacity.unwrap());
            }
        }
    }
}
