//! The decision rule of Eq. 24 (paper §5 Step 10, \[A29\]).
//!
//! `w_i = X_{i*}` with `i* = argmin_{j ∈ S1} Cost2_j` over the **feasible** members of the
//! final first front `S1`; ties go to the smaller `Cost1`, then to the smaller index.
//! If `S1` holds no feasible member but the population does (an optimizer whose front
//! ignores the constraint), the same rule runs over the feasible members of the
//! population. If nothing is feasible, the fallback picks the least `CV`, then the
//! smaller `Cost2`, `Cost1` and index, and says so.
//!
//! NaN policy: values are compared with `f64::total_cmp` (a NaN sorts after every
//! number); the simulator's evaluator rejects non-finite objectives before this point.

use std::cmp::Ordering;

use loft_core::Population;
use serde::{Deserialize, Serialize};

/// The candidate chosen by Eq. 24.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Selection {
    /// Index into the population.
    pub index: usize,
    /// Whether no feasible candidate existed (least-violation fallback).
    pub fallback: bool,
}

/// Why Eq. 24 cannot choose.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum SelectionProblem {
    Empty,
    TooFewObjectives(usize),
    FrontIndex(usize),
}

impl std::fmt::Display for SelectionProblem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Empty => write!(f, "the final population is empty"),
            Self::TooFewObjectives(m) => {
                write!(f, "the population has {m} objectives; Eq. 24 needs 2")
            }
            Self::FrontIndex(i) => write!(f, "first-front index {i} is outside the population"),
        }
    }
}

/// Applies Eq. 24 to a final population and its first front (objective 0 = Cost1,
/// objective 1 = Cost2). Returns `None` for an empty population, fewer than two
/// objectives, or a front index outside the population.
///
/// ```
/// use loft_core::Population;
/// use loft_flock::select_decision;
/// let mut p = Population::new(1, 2, 1);
/// p.push(&[0.1], &[-5.0, 3.0], &[0.0], 0.0);
/// p.push(&[0.2], &[-9.0, 1.0], &[0.5], 0.5); // best Cost2, but infeasible
/// p.push(&[0.3], &[-4.0, 2.0], &[-1.0], 0.0);
/// let s = select_decision(&p, &[0, 2]).unwrap();
/// assert_eq!((s.index, s.fallback), (2, false));
/// ```
pub fn select_decision(population: &Population, first_front: &[usize]) -> Option<Selection> {
    try_select(population, first_front).ok()
}

pub(crate) fn try_select(
    population: &Population,
    first_front: &[usize],
) -> Result<Selection, SelectionProblem> {
    if population.is_empty() {
        return Err(SelectionProblem::Empty);
    }
    if population.objective_count() < 2 {
        return Err(SelectionProblem::TooFewObjectives(
            population.objective_count(),
        ));
    }
    if let Some(&bad) = first_front.iter().find(|&&i| i >= population.len()) {
        return Err(SelectionProblem::FrontIndex(bad));
    }
    let by_cost2 = |a: &usize, b: &usize| -> Ordering {
        let (fa, fb) = (population.objectives(*a), population.objectives(*b));
        fa[1]
            .total_cmp(&fb[1])
            .then(fa[0].total_cmp(&fb[0]))
            .then(a.cmp(b))
    };
    let feasible_front = first_front
        .iter()
        .copied()
        .filter(|&i| population.is_feasible(i))
        .min_by(by_cost2);
    if let Some(index) = feasible_front {
        return Ok(Selection {
            index,
            fallback: false,
        });
    }
    if let Some(index) = (0..population.len())
        .filter(|&i| population.is_feasible(i))
        .min_by(by_cost2)
    {
        return Ok(Selection {
            index,
            fallback: false,
        });
    }
    let index = (0..population.len())
        .min_by(|a, b| {
            population
                .violation(*a)
                .total_cmp(&population.violation(*b))
                .then(by_cost2(a, b))
        })
        .ok_or(SelectionProblem::Empty)?;
    Ok(Selection {
        index,
        fallback: true,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn population(rows: &[([f64; 2], f64)]) -> Population {
        let mut p = Population::new(1, 2, 1);
        for (i, (f, cv)) in rows.iter().enumerate() {
            p.push(&[i as f64], f, &[*cv], *cv);
        }
        p
    }

    #[test]
    fn minimum_cost2_then_cost1_then_index() {
        let p = population(&[
            ([-1.0, 2.0], 0.0),
            ([-3.0, 1.0], 0.0),
            ([-4.0, 1.0], 0.0),
            ([-4.0, 1.0], 0.0),
            ([-9.0, 0.5], 0.0), // not in the front given: ignored
        ]);
        let s = select_decision(&p, &[0, 1, 2, 3]).unwrap();
        assert_eq!(
            s,
            Selection {
                index: 2,
                fallback: false
            }
        );
    }

    #[test]
    fn infeasible_front_members_are_skipped_and_fallback_is_flagged() {
        let p = population(&[([0.0, 5.0], 0.0), ([0.0, 1.0], 2.0)]);
        // The front (wrongly) holds only the infeasible point: the feasible one wins.
        let s = select_decision(&p, &[1]).unwrap();
        assert_eq!(
            s,
            Selection {
                index: 0,
                fallback: false
            }
        );
        // Nothing feasible: least CV, then Cost2.
        let p = population(&[([0.0, 1.0], 3.0), ([0.0, 4.0], 1.5), ([0.0, 2.0], 1.5)]);
        let s = select_decision(&p, &[0, 1, 2]).unwrap();
        assert_eq!(
            s,
            Selection {
                index: 2,
                fallback: true
            }
        );
    }

    #[test]
    fn unusable_outcomes_are_refused() {
        assert_eq!(select_decision(&Population::new(1, 2, 1), &[]), None);
        let mut single = Population::new(1, 1, 0);
        single.push(&[0.0], &[1.0], &[], 0.0);
        assert_eq!(
            try_select(&single, &[0]),
            Err(SelectionProblem::TooFewObjectives(1))
        );
        let p = population(&[([0.0, 1.0], 0.0)]);
        assert_eq!(try_select(&p, &[3]), Err(SelectionProblem::FrontIndex(3)));
    }
}
