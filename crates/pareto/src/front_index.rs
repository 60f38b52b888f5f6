//! The sorted side index of a feasible two-objective [`Archive`](crate::Archive)
//! (\[LP10\] in `docs/paper-map.md`).
//!
//! Feasible members of an archive are mutually non-dominated and pairwise
//! different (`==` per objective, so `-0.0` equals `0.0`). For two objectives
//! that makes their `f1` values pairwise different too (two members with equal
//! `f1` would be equal or one would dominate the other), so sorted by `f1`
//! ascending they are sorted by `f2` strictly descending: a staircase. A
//! candidate `(c1, c2)` then meets the archive in one place of the staircase:
//! if any member weakly dominates it, the one with the largest `f1 <= c1` does,
//! and the members it dominates are one contiguous run from that place on.

use crate::matrix::remove_rows;

/// One member in the staircase: its objectives and its insertion number.
#[derive(Debug, Clone, Copy)]
struct Step {
    f1: f64,
    f2: f64,
    /// Insertion number (see [`FrontIndex::numbers`]).
    number: u64,
}

/// Where a candidate `(c1, c2)` meets the staircase.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Placement {
    /// A member dominates the candidate.
    Dominated,
    /// A member has the candidate's objective vector.
    Duplicate,
    /// The candidate dominates the members at positions `start..end` of the
    /// staircase (none when `start == end`) and belongs at `start`.
    Dominates { start: usize, end: usize },
}

/// The staircase of a feasible two-objective archive: every member once, by
/// `f1` ascending. Empty while the archive is empty, infeasible, or does not
/// have two objectives.
///
/// Steps name their members by insertion number rather than storage slot:
/// an eviction moves the slots of all later members down, but numbers stay,
/// and since members are stored in insertion order, the numbers by slot
/// ([`Self::numbers`]) ascend, so a number's slot is a binary search away.
/// (Slots in the steps would need every step renumbered per eviction.)
#[derive(Debug, Clone, Default)]
pub(crate) struct FrontIndex {
    steps: Vec<Step>,
    /// The insertion number of the member in each storage slot (ascending).
    numbers: Vec<u64>,
    /// The number the next member gets.
    next: u64,
    /// The slots [`Self::replace_dominated`] returns (a reused buffer).
    evicted: Vec<usize>,
}

impl FrontIndex {
    pub(crate) fn is_empty(&self) -> bool {
        self.steps.is_empty()
    }

    pub(crate) fn clear(&mut self) {
        self.steps.clear();
        self.numbers.clear();
        self.next = 0;
    }

    /// Where `(c1, c2)` meets the staircase, with the comparisons of
    /// [`compare`](crate::compare) (`<`, `<=`, `==` on the values).
    #[inline]
    pub(crate) fn place(&self, c1: f64, c2: f64) -> Placement {
        let steps = &self.steps;
        // Members with f1 <= c1 form a prefix; the last of them has the
        // smallest f2 of the prefix, so it weakly dominates the candidate
        // if any member does.
        let after = steps.partition_point(|s| s.f1 <= c1);
        let mut start = after;
        if let Some(last) = after.checked_sub(1).map(|i| steps[i]) {
            if last.f2 <= c2 {
                return if last.f1 == c1 && last.f2 == c2 {
                    Placement::Duplicate
                } else {
                    Placement::Dominated
                };
            }
            // Same f1 and a larger f2: the candidate dominates it.
            if last.f1 == c1 {
                start -= 1;
            }
        }
        // From `start` on f1 >= c1, with f2 descending: the dominated run
        // lasts while f2 >= c2 (none is equal, or it would have been found).
        let mut end = start;
        while end < steps.len() && steps[end].f2 >= c2 {
            end += 1;
        }
        Placement::Dominates { start, end }
    }

    /// Records the first member of an archive, `(f1, f2)`.
    pub(crate) fn start(&mut self, f1: f64, f2: f64) {
        self.clear();
        self.steps.push(Step { f1, f2, number: 0 });
        self.numbers.push(0);
        self.next = 1;
    }

    /// Applies [`Placement::Dominates`] `{ start, end }` for a candidate
    /// `(c1, c2)` that the archive appends once the dominated members are
    /// removed: drops their steps and records the candidate at `start`.
    /// Returns the storage slots of the dominated members, ascending (the
    /// rows the archive must remove).
    pub(crate) fn replace_dominated(
        &mut self,
        start: usize,
        end: usize,
        c1: f64,
        c2: f64,
    ) -> &[usize] {
        let number = self.next;
        self.next += 1;
        let step = Step {
            f1: c1,
            f2: c2,
            number,
        };
        // Every step's number is some slot's number.
        self.evicted.clear();
        for s in &self.steps[start..end] {
            self.evicted
                .push(self.numbers.partition_point(|&n| n < s.number));
        }
        self.evicted.sort_unstable();
        if start == end {
            self.steps.insert(start, step);
        } else {
            self.steps[start] = step;
            self.steps.drain(start + 1..end);
        }
        let len = self.numbers.len();
        remove_rows(&mut self.numbers, 1, len, &self.evicted);
        self.numbers.push(number);
        &self.evicted
    }

    /// The member in storage slot `slot` was removed (stable removal).
    pub(crate) fn remove_slot(&mut self, slot: usize) {
        let number = self.numbers.remove(slot);
        if let Some(at) = self.steps.iter().position(|s| s.number == number) {
            self.steps.remove(at);
        }
    }

    /// Whether this is the staircase of the two-objective rows `objectives`
    /// (row-major): one step per row, `f1` strictly ascending, `f2` strictly
    /// descending, slot numbers ascending, and each step's values
    /// bit-identical to the row of its number's slot. (Used by the archive's
    /// debug assertions.)
    pub(crate) fn matches(&self, objectives: &[f64]) -> bool {
        let rows = objectives.len() / 2;
        self.steps.len() == rows
            && self.numbers.len() == rows
            && self.numbers.windows(2).all(|w| w[0] < w[1])
            && self
                .steps
                .windows(2)
                .all(|w| w[0].f1 < w[1].f1 && w[0].f2 > w[1].f2)
            && self.steps.iter().all(|s| {
                self.numbers.binary_search(&s.number).is_ok_and(|slot| {
                    objectives[2 * slot].to_bits() == s.f1.to_bits()
                        && objectives[2 * slot + 1].to_bits() == s.f2.to_bits()
                })
            })
    }
}
