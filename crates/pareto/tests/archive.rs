//! The archive holds exactly the non-dominated, de-duplicated set of
//! everything inserted (brute force), and a bounded archive follows its
//! documented truncation rule.

#![allow(clippy::needless_range_loop)] // index loops mirror the brute-force definitions

mod common;

use common::*;
use loft_pareto::{constrained_dominates, Archive, Insertion, ObjectiveMatrix};
use proptest::prelude::*;

/// Brute force: the candidates no candidate dominates, first of each
/// (objectives, violation) duplicate group, in insertion order.
fn expected_members(points: &PointSet, cv: &[f64]) -> Vec<usize> {
    let n = points.n();
    (0..n)
        .filter(|&i| {
            !(0..n).any(|j| constrained_dominates(points.row(j), cv[j], points.row(i), cv[i]))
                && !(0..i).any(|j| points.row(j) == points.row(i) && cv[j] == cv[i])
        })
        .collect()
}

/// The documented rule, implemented naively: members as candidate indices.
fn reference_bounded(points: &PointSet, cv: &[f64], capacity: usize) -> Vec<usize> {
    let mut members: Vec<usize> = Vec::new();
    for c in 0..points.n() {
        let (f, v) = (points.row(c), cv[c]);
        if members.iter().any(|&a| {
            constrained_dominates(points.row(a), cv[a], f, v) || (points.row(a) == f && cv[a] == v)
        }) {
            continue;
        }
        members.retain(|&a| !constrained_dominates(f, v, points.row(a), cv[a]));
        members.push(c);
        if members.len() > capacity {
            // Crowding over all members (point index order = insertion order here).
            let d = reference_crowding(points, &members, false);
            members.remove(truncation_victim(&d));
        }
    }
    members
}

fn contents(archive: &Archive) -> Vec<usize> {
    (0..archive.len())
        .map(|i| archive.decision(i)[0] as usize)
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn unbounded_archive_is_the_non_dominated_deduplicated_set((points, cv) in constrained_points(1..=5, 50)) {
        let mut archive = Archive::new(1, points.m);
        for i in 0..points.n() {
            let outcome = archive.insert(&[i as f64], points.row(i), cv[i]);
            prop_assert_eq!(outcome == Insertion::Added, contents(&archive).last() == Some(&i));
        }
        let expected = expected_members(&points, &cv);
        prop_assert_eq!(contents(&archive), expected.clone());
        for (k, &i) in expected.iter().enumerate() {
            prop_assert_eq!(archive.objectives(k), points.row(i));
            prop_assert_eq!(archive.violation(k), cv[i]);
        }
        // Batch insertion is the same as one by one.
        let mut batch = Archive::new(1, points.m);
        let decisions: Vec<f64> = (0..points.n()).map(|i| i as f64).collect();
        batch.insert_all(points.view(), &decisions, Some(&cv)).unwrap();
        prop_assert_eq!(&batch, &archive);
    }

    #[test]
    fn evictions_keep_whole_rows_in_insertion_order((points, cv) in constrained_points(1..=3, 50)) {
        // Three-value decision rows: the run-wise compaction moves decisions,
        // objectives and violations together.
        let row = |i: usize| [i as f64, i as f64 + 0.5, -(i as f64)];
        let mut archive = Archive::new(3, points.m);
        for i in 0..points.n() {
            archive.insert(&row(i), points.row(i), cv[i]);
        }
        let expected = expected_members(&points, &cv);
        prop_assert_eq!(archive.len(), expected.len());
        for (k, &i) in expected.iter().enumerate() {
            prop_assert_eq!(archive.decision(k), &row(i)[..]);
            prop_assert_eq!(archive.objectives(k), points.row(i));
            prop_assert_eq!(archive.violation(k), cv[i]);
        }
    }

    #[test]
    fn insertion_outcomes_are_reported_correctly((points, cv) in constrained_points(1..=4, 40)) {
        let mut archive = Archive::new(1, points.m);
        for i in 0..points.n() {
            let (f, v) = (points.row(i), cv[i]);
            let dominated = (0..archive.len())
                .any(|a| constrained_dominates(archive.objectives(a), archive.violation(a), f, v));
            let duplicate = (0..archive.len())
                .any(|a| archive.objectives(a) == f && archive.violation(a) == v);
            let expected = if dominated {
                Insertion::Dominated
            } else if duplicate {
                Insertion::Duplicate
            } else {
                Insertion::Added
            };
            prop_assert_eq!(archive.insert(&[i as f64], f, v), expected);
        }
    }

    #[test]
    fn bounded_archive_follows_the_truncation_rule(
        (points, cv) in constrained_points(1..=4, 50),
        capacity in 1usize..12,
    ) {
        let mut archive = Archive::bounded(1, points.m, capacity);
        for i in 0..points.n() {
            archive.insert(&[i as f64], points.row(i), cv[i]);
            prop_assert!(archive.len() <= capacity);
            // Members are mutually non-dominated and distinct.
            for a in 0..archive.len() {
                for b in 0..archive.len() {
                    prop_assert!(!constrained_dominates(
                        archive.objectives(a), archive.violation(a),
                        archive.objectives(b), archive.violation(b)));
                    if a != b {
                        prop_assert!(archive.objectives(a) != archive.objectives(b)
                            || archive.violation(a) != archive.violation(b));
                    }
                }
            }
        }
        prop_assert_eq!(contents(&archive), reference_bounded(&points, &cv, capacity));
        // While the capacity is never exceeded, a bounded archive is the unbounded one.
        let mut unbounded = Archive::new(1, points.m);
        let mut largest = 0;
        for i in 0..points.n() {
            unbounded.insert(&[i as f64], points.row(i), cv[i]);
            largest = largest.max(unbounded.len());
        }
        if largest <= capacity {
            prop_assert_eq!(contents(&archive), contents(&unbounded));
        }
    }
}

#[test]
fn feasible_members_replace_infeasible_ones() {
    let mut a = Archive::new(1, 2);
    assert_eq!(a.insert(&[0.0], &[0.0, 0.0], 0.5), Insertion::Added);
    assert_eq!(a.insert(&[1.0], &[5.0, 5.0], 0.5), Insertion::Added); // same violation: kept
    assert_eq!(a.insert(&[2.0], &[5.0, 5.0], 0.5), Insertion::Duplicate);
    assert_eq!(a.insert(&[3.0], &[9.0, 9.0], 0.7), Insertion::Dominated);
    assert_eq!(a.insert(&[4.0], &[9.0, 9.0], 0.2), Insertion::Added); // smaller violation: evicts both
    assert_eq!(a.len(), 1);
    assert_eq!(a.insert(&[5.0], &[7.0, 7.0], 0.0), Insertion::Added); // feasible: evicts
    assert_eq!(a.insert(&[6.0], &[-1.0, -1.0], 0.1), Insertion::Dominated);
    assert_eq!((a.len(), a.decision(0)), (1, &[5.0][..]));
    assert_eq!(a.violations(), &[0.0]);
}

#[test]
fn eviction_keeps_insertion_order() {
    let mut a = Archive::new(1, 2);
    for (i, f) in [[0.0, 9.0], [3.0, 3.0], [1.0, 8.0], [4.0, 2.0], [9.0, 0.0]]
        .iter()
        .enumerate()
    {
        a.insert(&[i as f64], f, 0.0);
    }
    assert_eq!(a.len(), 5);
    // (2, 2) dominates (3, 3) and (4, 2) only.
    assert_eq!(a.insert(&[5.0], &[2.0, 2.0], 0.0), Insertion::Added);
    assert_eq!(contents(&a), vec![0, 2, 4, 5]);
    assert_eq!(
        a.objective_matrix(),
        &[0.0, 9.0, 1.0, 8.0, 9.0, 0.0, 2.0, 2.0]
    );
    assert_eq!(a.decision_matrix(), &[0.0, 2.0, 4.0, 5.0]);
}

#[test]
fn checked_insertion_rejects_bad_input() {
    let mut a = Archive::bounded(2, 2, 4);
    assert_eq!(a.capacity(), Some(4));
    assert_eq!((a.dimension(), a.objective_count()), (2, 2));
    assert!(a.try_insert(&[0.0], &[0.0, 0.0], 0.0).is_err());
    assert!(a
        .try_insert(&[0.0, 0.0], &[0.0, f64::INFINITY], 0.0)
        .is_err());
    assert!(a.try_insert(&[0.0, 0.0], &[0.0, 0.0], -1.0).is_err());
    assert!(a.try_insert(&[0.0, 0.0], &[0.0, 0.0], f64::NAN).is_err());
    assert_eq!(
        a.try_insert(&[0.0, 0.0], &[0.0, 0.0], 0.0),
        Ok(Insertion::Added)
    );
    let f = [1.0, 1.0];
    assert!(a
        .insert_all(ObjectiveMatrix::new(&f, 2).unwrap(), &[0.0], None)
        .is_err());
    assert_eq!(a.len(), 1);
}
