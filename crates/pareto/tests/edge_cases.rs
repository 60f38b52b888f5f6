//! Edge cases: empty input, one point, identical points, one objective, bad input.

mod common;

use loft_pareto::{
    constrained_non_dominated_sort, crowding_distance, pareto_order, try_non_dominated_sort,
    CrowdingVariant, Fronts, ObjectiveMatrix, ParetoError, ParetoSorter, SortAlgorithm,
};

fn all_algorithms() -> impl Iterator<Item = SortAlgorithm> {
    std::iter::once(SortAlgorithm::Auto).chain(SortAlgorithm::CONCRETE)
}

#[test]
fn empty_input() {
    for m in 1..=4 {
        let view = ObjectiveMatrix::new(&[], m).unwrap();
        assert!(view.is_empty());
        for algorithm in all_algorithms().filter(|a| a.supports(m)) {
            let f = try_non_dominated_sort(view, algorithm).unwrap();
            assert!(f.is_empty() && f.first().is_empty() && f.points() == 0);
            let f = constrained_non_dominated_sort(view, &[], algorithm).unwrap();
            assert!(f.is_empty());
        }
        let o = pareto_order(view, None).unwrap();
        assert!(o.order.is_empty() && o.rank.is_empty() && o.crowding.is_empty());
        assert!(crowding_distance(view, &[], CrowdingVariant::Paper)
            .unwrap()
            .is_empty());
    }
}

#[test]
fn one_point() {
    for m in 1..=4 {
        let data = vec![0.5; m];
        let view = ObjectiveMatrix::new(&data, m).unwrap();
        for algorithm in all_algorithms().filter(|a| a.supports(m)) {
            let f = try_non_dominated_sort(view, algorithm).unwrap();
            assert_eq!(f.fronts(), &[vec![0]]);
            let f = constrained_non_dominated_sort(view, &[0.7], algorithm).unwrap();
            assert_eq!(f.fronts(), &[vec![0]]);
        }
        let o = pareto_order(view, None).unwrap();
        assert_eq!((o.order.clone(), o.rank.clone()), (vec![0], vec![1]));
        assert_eq!(o.crowding, vec![f64::INFINITY]);
    }
}

#[test]
fn all_points_identical() {
    for m in 1..=5 {
        let data = vec![3.25; m * 700];
        let view = ObjectiveMatrix::new(&data, m).unwrap();
        for algorithm in all_algorithms().filter(|a| a.supports(m)) {
            let f = try_non_dominated_sort(view, algorithm).unwrap();
            assert_eq!(f.len(), 1, "{algorithm:?}");
            assert_eq!(f.first().len(), 700);
        }
        // Zero range in every objective: the two extremes (by index) are +inf, the rest 0.
        let front: Vec<usize> = (0..700).collect();
        let d = crowding_distance(view, &front, CrowdingVariant::Paper).unwrap();
        assert!(d[0].is_infinite() && d[699].is_infinite());
        assert!(d[1..699].iter().all(|&x| x == 0.0));
        // Identical infeasible points with one violation: one front too.
        let cv = vec![0.5; 700];
        let f = constrained_non_dominated_sort(view, &cv, SortAlgorithm::Auto).unwrap();
        assert_eq!(f.len(), 1);
    }
}

#[test]
fn one_objective_ranks_by_distinct_value() {
    let data = [3.0, 1.0, 2.0, 1.0, 5.0, 3.0];
    let view = ObjectiveMatrix::new(&data, 1).unwrap();
    for algorithm in all_algorithms() {
        let f = try_non_dominated_sort(view, algorithm).unwrap();
        assert_eq!(f.rank(), &[2, 0, 1, 0, 3, 2], "{algorithm:?}");
    }
    let o = pareto_order(view, None).unwrap();
    // Front 0 = {1, 3}: both infinite crowding (size 2), index order.
    assert_eq!(o.order, vec![1, 3, 2, 0, 5, 4]);
}

#[test]
fn nan_and_infinity_are_rejected_with_row_and_column() {
    let data = [0.0, 1.0, 2.0, f64::NAN, 4.0, 5.0];
    assert!(matches!(
        ObjectiveMatrix::new(&data, 2),
        Err(ParetoError::NonFinite { row: 1, column: 1, value }) if value.is_nan()
    ));
    let data = [0.0, 1.0, 2.0, 3.0, f64::NEG_INFINITY, 5.0];
    assert_eq!(
        ObjectiveMatrix::new(&data, 3).unwrap_err(),
        ParetoError::NonFinite {
            row: 1,
            column: 1,
            value: f64::NEG_INFINITY
        }
    );
    let message = ObjectiveMatrix::new(&[f64::INFINITY], 1)
        .unwrap_err()
        .to_string();
    assert!(
        message.contains("row 0") && message.contains("column 0"),
        "{message}"
    );
}

#[test]
fn malformed_matrices_and_violations_are_typed_errors() {
    assert_eq!(
        ObjectiveMatrix::new(&[1.0], 0).unwrap_err(),
        ParetoError::NoObjectives
    );
    assert_eq!(
        ObjectiveMatrix::new(&[1.0, 2.0, 3.0], 2).unwrap_err(),
        ParetoError::RaggedMatrix {
            len: 3,
            objectives: 2
        }
    );
    let data = [0.0, 1.0, 1.0, 0.0];
    let view = ObjectiveMatrix::new(&data, 2).unwrap();
    assert_eq!(
        constrained_non_dominated_sort(view, &[0.0], SortAlgorithm::Auto).unwrap_err(),
        ParetoError::ViolationCount {
            violations: 1,
            points: 2
        }
    );
    for bad in [-0.1, f64::NAN, f64::INFINITY] {
        let err =
            constrained_non_dominated_sort(view, &[0.0, bad], SortAlgorithm::Auto).unwrap_err();
        assert!(
            matches!(err, ParetoError::BadViolation { index: 1, .. }),
            "{err:?}"
        );
        assert!(pareto_order(view, Some(&[bad, 0.0])).is_err());
        assert!(ParetoSorter::new()
            .sort_into(view, Some(&[bad, 0.0]), &mut Fronts::default())
            .is_err());
    }
    // -0.0 is a valid (feasible) violation.
    let f = constrained_non_dominated_sort(view, &[-0.0, 0.0], SortAlgorithm::Auto).unwrap();
    assert_eq!(f.rank(), &[0, 0]);
}
