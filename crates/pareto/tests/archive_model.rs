//! The archive against a straightforward model of its documented semantics
//! (a list of members scanned in full with constrained domination, stable
//! eviction, append, crowding truncation from the definition), compared
//! after every operation: the returned `Insertion`, the length, and every
//! stored value bit for bit (so also the storage order and signed zeros).
//! Inputs have many ties (small grids, `-0.0` for zero, violations from a
//! small set, also `-0.0`), one to three objectives, decision rows of 0 to 2
//! values, bounded and unbounded archives, and the odd `clear`.

mod common;

use common::{reference_crowding, truncation_victim, PointSet};
use loft_core::rng_from_seed;
use loft_pareto::{constrained_dominates, Archive, Insertion, ObjectiveMatrix};
use proptest::prelude::*;
use rand::Rng;

#[derive(Debug, Clone)]
struct Member {
    x: Vec<f64>,
    f: Vec<f64>,
    cv: f64,
}

/// The model: every member compared with every candidate.
#[derive(Debug)]
struct Model {
    capacity: Option<usize>,
    members: Vec<Member>,
}

impl Model {
    fn insert(&mut self, x: &[f64], f: &[f64], cv: f64) -> Insertion {
        if self
            .members
            .iter()
            .any(|a| constrained_dominates(&a.f, a.cv, f, cv))
        {
            return Insertion::Dominated;
        }
        if self.members.iter().any(|a| a.f == f && a.cv == cv) {
            return Insertion::Duplicate;
        }
        self.members
            .retain(|a| !constrained_dominates(f, cv, &a.f, a.cv));
        self.members.push(Member {
            x: x.to_vec(),
            f: f.to_vec(),
            cv,
        });
        if let Some(capacity) = self.capacity {
            if self.members.len() > capacity {
                // Paper crowding over all members in storage order; the
                // smallest distance goes, the newest on ties.
                let points = PointSet {
                    m: f.len(),
                    data: self.members.iter().flat_map(|a| a.f.clone()).collect(),
                };
                let all: Vec<usize> = (0..self.members.len()).collect();
                let d = reference_crowding(&points, &all, false);
                self.members.remove(truncation_victim(&d));
            }
        }
        Insertion::Added
    }
}

fn bits(values: &[f64]) -> Vec<u64> {
    values.iter().map(|v| v.to_bits()).collect()
}

/// The archive's whole storage equals the model's, bit for bit.
fn same_storage(archive: &Archive, model: &Model) -> Result<(), TestCaseError> {
    prop_assert_eq!(archive.len(), model.members.len());
    let x: Vec<f64> = model.members.iter().flat_map(|a| a.x.clone()).collect();
    let f: Vec<f64> = model.members.iter().flat_map(|a| a.f.clone()).collect();
    let cv: Vec<f64> = model.members.iter().map(|a| a.cv).collect();
    prop_assert_eq!(bits(archive.decision_matrix()), bits(&x));
    prop_assert_eq!(bits(archive.objective_matrix()), bits(&f));
    prop_assert_eq!(bits(archive.violations()), bits(&cv));
    Ok(())
}

/// How an operation reaches the archive.
#[derive(Debug, Clone, Copy)]
enum Via {
    Insert,
    TryInsert,
    InsertAll,
}

#[derive(Debug, Clone)]
enum Op {
    Offer { f: Vec<f64>, cv: f64, via: Via },
    Clear,
}

/// A grid value `k * step` for `k` in `0..levels`; zero is `-0.0` half the time.
fn grid_value(levels: u32, step: f64) -> impl Strategy<Value = f64> {
    (0..levels, any::<bool>()).prop_map(move |(k, negative_zero)| {
        if k == 0 && negative_zero {
            -0.0
        } else {
            f64::from(k) * step
        }
    })
}

fn violation() -> impl Strategy<Value = f64> {
    prop_oneof![
        6 => Just(0.0),
        2 => Just(-0.0),
        2 => prop::sample::select(vec![0.5, 1.0, 2.0]),
    ]
}

fn op(m: usize, levels: u32, step: f64, infeasible: bool) -> impl Strategy<Value = Op> {
    let offer = (
        prop::collection::vec(grid_value(levels, step), m),
        violation(),
        prop::sample::select(vec![
            Via::Insert,
            Via::Insert,
            Via::TryInsert,
            Via::InsertAll,
        ]),
    )
        .prop_map(move |(f, cv, via)| Op::Offer {
            f,
            cv: if infeasible { cv } else { cv.min(0.0) },
            via,
        });
    prop_oneof![40 => offer, 1 => Just(Op::Clear)]
}

prop_compose! {
    /// Objective count (two objectives most often), decision length,
    /// capacity, and a sequence of operations on a grid.
    fn scenario()
        (m in prop_oneof![1 => Just(1usize), 4 => Just(2usize), 1 => Just(3usize)],
         dimension in 0usize..3,
         capacity in prop_oneof![2 => Just(None), 1 => (1usize..8).prop_map(Some)],
         levels in 1u32..14,
         step in prop::sample::select(vec![0.5, 1.0, 0.25]),
         infeasible in prop::bool::weighted(0.3),
         n in 0usize..150)
        (ops in prop::collection::vec(op(m, levels, step, infeasible), n),
         m in Just(m), dimension in Just(dimension), capacity in Just(capacity))
        -> (usize, usize, Option<usize>, Vec<Op>) {
        (m, dimension, capacity, ops)
    }
}

/// Runs `ops` on an archive and on the model, comparing after each one.
fn run(
    m: usize,
    dimension: usize,
    capacity: Option<usize>,
    ops: &[Op],
) -> Result<(), TestCaseError> {
    let mut archive = match capacity {
        Some(c) => Archive::bounded(dimension, m, c),
        None => Archive::new(dimension, m),
    };
    let mut model = Model {
        capacity,
        members: Vec::new(),
    };
    for (i, op) in ops.iter().enumerate() {
        match op {
            Op::Clear => {
                archive.clear();
                model.members.clear();
            }
            Op::Offer { f, cv, via } => {
                // A distinct decision row per offer, so the stored rows show
                // exactly which candidates are kept, and in which order.
                let x: Vec<f64> = (0..dimension).map(|k| i as f64 + 0.25 * k as f64).collect();
                let expected = model.insert(&x, f, *cv);
                let got = match via {
                    Via::Insert => archive.insert(&x, f, *cv),
                    Via::TryInsert => archive.try_insert(&x, f, *cv).expect("valid input"),
                    Via::InsertAll => {
                        let before = archive.len();
                        let view = ObjectiveMatrix::new(f, m).expect("finite");
                        let added = archive.insert_all(view, &x, Some(&[*cv])).expect("valid");
                        // One row: added iff the outcome is `Added`; tell
                        // the rejections apart by the model's answer.
                        prop_assert_eq!(added == 1, expected == Insertion::Added);
                        if added == 0 {
                            prop_assert_eq!(archive.len(), before);
                        }
                        if added == 1 {
                            Insertion::Added
                        } else {
                            expected
                        }
                    }
                };
                prop_assert_eq!(got, expected, "offer {} {:?} cv {}", i, f, cv);
            }
        }
        same_storage(&archive, &model)?;
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(600))]

    #[test]
    fn archive_matches_the_model_after_every_operation((m, dimension, capacity, ops) in scenario()) {
        run(m, dimension, capacity, &ops)?;
    }
}

/// Larger archives than the grids give: 3,000 two-objective candidates
/// converging to a front (the archive grows to hundreds of members, and
/// late candidates evict long runs), unbounded and bounded, some on a coarse
/// grid (ties), with a few infeasible candidates among the first.
#[test]
fn converging_streams_match_the_model() {
    for seed in 0..6u64 {
        let mut rng = rng_from_seed(seed);
        let grid = if seed % 2 == 0 { 0.0 } else { 1.0 / 256.0 };
        let snap = |v: f64| {
            if grid > 0.0 {
                (v / grid).round() * grid
            } else {
                v
            }
        };
        let ops: Vec<Op> = (0..3_000)
            .map(|i| {
                let t: f64 = rng.random();
                let g = 1.0 + 2.0 * (-6.0 * f64::from(i) / 3_000.0).exp() * rng.random::<f64>();
                let cv = if i < 50 && rng.random::<f64>() < 0.5 {
                    rng.random::<f64>()
                } else {
                    0.0
                };
                Op::Offer {
                    f: vec![snap(t), snap(g - (t * g).sqrt())],
                    cv,
                    via: Via::Insert,
                }
            })
            .collect();
        let capacity = if seed < 4 { None } else { Some(40) };
        run(2, 1, capacity, &ops).unwrap();
    }
}
