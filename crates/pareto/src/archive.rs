//! A non-dominated archive (external archive `A` of the MPIO variants, spec §3.4).

use crate::crowding::{CrowdingVariant, CrowdingWorkspace};
use crate::dominance::{compare_rows, Dominance};
use crate::error::ParetoError;
use crate::front_index::{FrontIndex, Placement};
use crate::matrix::{check_violations, remove_rows, ObjectiveMatrix};

/// What happened to a candidate offered to an [`Archive`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Insertion {
    /// Added (possibly evicting members it dominates).
    Added,
    /// Rejected: a member dominates it (constrained domination).
    Dominated,
    /// Rejected: a member has exactly the same objective vector and violation.
    Duplicate,
    /// Rejected without being compared: the candidate does not fit the
    /// archive (wrong lengths, a non-finite objective, or a violation that is
    /// not finite and `>= 0`). The archive is unchanged;
    /// [`Archive::try_insert`] returns the reason as a [`ParetoError`].
    Invalid,
}

/// Non-dominated archive under Deb's constrained domination: it holds the
/// non-dominated, de-duplicated set of everything inserted (so as soon as a
/// feasible candidate exists it holds only feasible members). Members are
/// (decision, objectives, violation) triples kept in insertion order; of
/// several candidates with the same objective vector and violation the first
/// is kept.
///
/// With a capacity, an insertion that overflows it drops the most crowded
/// member (smallest crowding distance, paper version, over all members; ties:
/// the newest such member is dropped, possibly the candidate just added).
///
/// Cost of an insertion: O(1) when feasibility decides (feasible beats
/// infeasible; among infeasible candidates only the smallest violation
/// survives, so all members share one violation). Feasible members of two
/// objectives are also kept in a side index sorted by the first objective,
/// so a feasible two-objective candidate costs one O(log A) search of the A
/// members when it is rejected, plus an O(A) move of the index when it is
/// added (and an in-place compaction of the members it evicts); other
/// candidates one O(M A) scan plus the compaction. A bounded archive adds one
/// crowding computation (O(M A log A)) per overflow, with reused buffers.
///
/// ```
/// use loft_pareto::{Archive, Insertion};
/// let mut a = Archive::new(1, 2);
/// assert_eq!(a.insert(&[0.1], &[1.0, 2.0], 0.0), Insertion::Added);
/// assert_eq!(a.insert(&[0.2], &[2.0, 1.0], 0.0), Insertion::Added);
/// assert_eq!(a.insert(&[0.3], &[2.0, 3.0], 0.0), Insertion::Dominated);
/// assert_eq!(a.insert(&[0.4], &[1.0, 2.0], 0.0), Insertion::Duplicate);
/// assert_eq!(a.insert(&[0.5], &[0.5, 0.5], 0.0), Insertion::Added); // evicts both
/// assert_eq!(a.len(), 1);
/// assert_eq!(a.decision(0), &[0.5]);
/// assert_eq!(a.insert(&[0.6], &[0.0, 0.0], 0.1), Insertion::Dominated); // infeasible
/// ```
#[derive(Clone)]
pub struct Archive {
    dimension: usize,
    objectives: usize,
    capacity: Option<usize>,
    decisions: Vec<f64>,
    objective_values: Vec<f64>,
    violations: Vec<f64>,
    /// For two objectives and feasible members: the members sorted by the
    /// first objective (empty otherwise; derived from the members, so not
    /// part of the value).
    front: FrontIndex,
    /// Buffers for the crowding truncation (not part of the value).
    crowding: CrowdingWorkspace,
    members: Vec<usize>,
    distance: Vec<f64>,
    /// Slots of evicted members (a reused buffer).
    evicted: Vec<usize>,
}

impl Archive {
    /// An empty, unbounded archive for the given shape.
    pub fn new(dimension: usize, objectives: usize) -> Self {
        Self {
            dimension,
            objectives,
            capacity: None,
            decisions: Vec::new(),
            objective_values: Vec::new(),
            violations: Vec::new(),
            front: FrontIndex::default(),
            crowding: CrowdingWorkspace::default(),
            members: Vec::new(),
            distance: Vec::new(),
            evicted: Vec::new(),
        }
    }

    /// An empty archive holding at most `capacity` members (at least 1).
    ///
    /// ```
    /// use loft_pareto::Archive;
    /// let mut a = Archive::bounded(0, 2, 3);
    /// for i in 0..=10 {
    ///     let t = f64::from(i) / 10.0;
    ///     a.insert(&[], &[t, 1.0 - t], 0.0);
    /// }
    /// assert_eq!(a.len(), 3);
    /// // The extremes have infinite crowding and are never dropped.
    /// assert_eq!(a.objectives(0), &[0.0, 1.0]);
    /// assert_eq!(a.objectives(2), &[1.0, 0.0]);
    /// ```
    pub fn bounded(dimension: usize, objectives: usize, capacity: usize) -> Self {
        let mut a = Self::new(dimension, objectives);
        a.capacity = Some(capacity.max(1));
        a
    }

    /// Number of members.
    pub fn len(&self) -> usize {
        self.violations.len()
    }

    /// Whether the archive is empty.
    pub fn is_empty(&self) -> bool {
        self.violations.is_empty()
    }

    /// The capacity (`None`: unbounded).
    pub fn capacity(&self) -> Option<usize> {
        self.capacity
    }

    /// Length of the decision vectors.
    pub fn dimension(&self) -> usize {
        self.dimension
    }

    /// Number of objectives.
    pub fn objective_count(&self) -> usize {
        self.objectives
    }

    /// Removes every member (keeps the buffers).
    pub fn clear(&mut self) {
        self.decisions.clear();
        self.objective_values.clear();
        self.violations.clear();
        self.front.clear();
    }

    /// Decision vector of member `i`.
    ///
    /// # Panics
    /// If `i >= self.len()`, like slice indexing; [`Self::try_decision`]
    /// returns an error instead.
    pub fn decision(&self, i: usize) -> &[f64] {
        // Checked here too: with zero decision variables the slice below
        // would be empty, not out of bounds.
        if let Err(e) = self.check_member(i) {
            panic!("{e}");
        }
        &self.decisions[i * self.dimension..(i + 1) * self.dimension]
    }

    /// Objective vector of member `i`.
    ///
    /// # Panics
    /// If `i >= self.len()`, like slice indexing; [`Self::try_objectives`]
    /// returns an error instead.
    pub fn objectives(&self, i: usize) -> &[f64] {
        if let Err(e) = self.check_member(i) {
            panic!("{e}");
        }
        self.member_objectives(i)
    }

    /// Objective vector of member `i < self.len()` (the scans' accessor).
    #[inline]
    fn member_objectives(&self, i: usize) -> &[f64] {
        &self.objective_values[i * self.objectives..(i + 1) * self.objectives]
    }

    /// Violation of member `i`.
    ///
    /// # Panics
    /// If `i >= self.len()`, like slice indexing; [`Self::try_violation`]
    /// returns an error instead.
    pub fn violation(&self, i: usize) -> f64 {
        self.violations[i]
    }

    /// Decision vector of member `i`, checked.
    ///
    /// ```
    /// use loft_pareto::{Archive, ParetoError};
    /// let mut a = Archive::new(1, 2);
    /// a.insert(&[0.5], &[1.0, 2.0], 0.0);
    /// assert_eq!(a.try_decision(0)?, &[0.5]);
    /// assert_eq!(a.try_decision(1), Err(ParetoError::IndexOutOfRange { what: "member", index: 1, len: 1 }));
    /// # Ok::<(), ParetoError>(())
    /// ```
    ///
    /// # Errors
    /// [`ParetoError::IndexOutOfRange`] (`"member"`) if `i >= self.len()`.
    pub fn try_decision(&self, i: usize) -> Result<&[f64], ParetoError> {
        self.check_member(i)?;
        Ok(self.decision(i))
    }

    /// Objective vector of member `i`, checked.
    ///
    /// # Errors
    /// [`ParetoError::IndexOutOfRange`] (`"member"`) if `i >= self.len()`.
    pub fn try_objectives(&self, i: usize) -> Result<&[f64], ParetoError> {
        self.check_member(i)?;
        Ok(self.objectives(i))
    }

    /// Violation of member `i`, checked.
    ///
    /// # Errors
    /// [`ParetoError::IndexOutOfRange`] (`"member"`) if `i >= self.len()`.
    pub fn try_violation(&self, i: usize) -> Result<f64, ParetoError> {
        self.check_member(i)?;
        Ok(self.violation(i))
    }

    fn check_member(&self, i: usize) -> Result<(), ParetoError> {
        if i < self.len() {
            Ok(())
        } else {
            Err(ParetoError::IndexOutOfRange {
                what: "member",
                index: i,
                len: self.len(),
            })
        }
    }

    /// All objective vectors, row-major.
    pub fn objective_matrix(&self) -> &[f64] {
        &self.objective_values
    }

    /// All decision vectors, row-major.
    pub fn decision_matrix(&self) -> &[f64] {
        &self.decisions
    }

    /// All violations.
    pub fn violations(&self) -> &[f64] {
        &self.violations
    }

    /// Offers a candidate: `x` of [`Self::dimension`] values, `f` of
    /// [`Self::objective_count`] finite values, and a violation that is
    /// finite and `>= 0`.
    ///
    /// A candidate that does not fit (wrong lengths, a NaN or infinite
    /// objective, a NaN, negative or infinite violation) is checked for in
    /// every build and returns [`Insertion::Invalid`] without touching the
    /// archive: no member is evicted or compared with it.
    /// [`Self::try_insert`] returns the reason as an error instead.
    ///
    /// ```
    /// use loft_pareto::{Archive, Insertion};
    /// let mut a = Archive::new(1, 2);
    /// assert_eq!(a.insert(&[0.1], &[1.0, 1.0], 0.0), Insertion::Added);
    /// assert_eq!(a.insert(&[0.2], &[f64::NAN, 0.0], 0.0), Insertion::Invalid);
    /// assert_eq!(a.insert(&[0.3, 0.4], &[0.0, 0.0], 0.0), Insertion::Invalid);
    /// assert_eq!((a.len(), a.decision(0)), (1, &[0.1][..]));
    /// ```
    pub fn insert(&mut self, x: &[f64], f: &[f64], violation: f64) -> Insertion {
        // The usual case first, with as little as possible before the
        // search (rejections are the majority): two objectives, a feasible
        // candidate, feasible members, so the sorted index decides. Its
        // checks are the ones the match does not already make.
        let outcome = match (f, self.violations.first()) {
            (&[c1, c2], Some(&member_violation))
                if self.objectives == 2
                    && member_violation == 0.0
                    && violation == 0.0
                    && x.len() == self.dimension
                    && c1.is_finite()
                    && c2.is_finite() =>
            {
                match self.front.place(c1, c2) {
                    Placement::Dominated => return Insertion::Dominated,
                    Placement::Duplicate => return Insertion::Duplicate,
                    Placement::Dominates { start, end } => {
                        self.add_feasible_2d(x, c1, c2, violation, start, end)
                    }
                }
            }
            _ => {
                if self.check_candidate(x, f, violation).is_err() {
                    return Insertion::Invalid;
                }
                self.insert_by_class(x, f, violation)
            }
        };
        debug_assert!(self.front_is_consistent());
        outcome
    }

    /// Whether a candidate fits the archive.
    ///
    /// # Errors
    /// As [`Self::try_insert`].
    fn check_candidate(&self, x: &[f64], f: &[f64], violation: f64) -> Result<(), ParetoError> {
        if x.len() != self.dimension {
            return Err(ParetoError::LengthMismatch {
                what: "decision",
                got: x.len(),
                expected: self.dimension,
            });
        }
        if f.len() != self.objectives {
            return Err(ParetoError::LengthMismatch {
                what: "objectives",
                got: f.len(),
                expected: self.objectives,
            });
        }
        if let Some(column) = f.iter().position(|v| !v.is_finite()) {
            return Err(ParetoError::NonFinite {
                row: 0,
                column,
                value: f[column],
            });
        }
        if !(violation.is_finite() && violation >= 0.0) {
            return Err(ParetoError::BadViolation {
                index: 0,
                value: violation,
            });
        }
        Ok(())
    }

    /// [`Self::insert`] in every case but the indexed one (two objectives, a
    /// feasible candidate and feasible members): an empty archive, a
    /// candidate or members infeasible, or not two objectives.
    // Out of line, as `add_feasible_2d`: `insert` stays a short function
    // for its most frequent outcome, a rejection by the index.
    #[inline(never)]
    fn insert_by_class(&mut self, x: &[f64], f: &[f64], violation: f64) -> Insertion {
        if self.is_empty() {
            return self.start(x, f, violation);
        }
        // All members share one feasibility class: all feasible, or all
        // infeasible with the same (smallest seen) violation.
        let member_violation = self.violations[0];
        match (member_violation == 0.0, violation == 0.0) {
            (true, false) => Insertion::Dominated,
            (false, true) => {
                self.clear();
                self.start(x, f, violation)
            }
            (false, false) => {
                if violation > member_violation {
                    return Insertion::Dominated;
                }
                if violation < member_violation {
                    self.clear();
                    return self.start(x, f, violation);
                }
                // Same violation: nobody dominates; only duplicates are rejected.
                if (0..self.len()).any(|i| self.member_objectives(i) == f) {
                    return Insertion::Duplicate;
                }
                self.push(x, f, violation)
            }
            // Both feasible: not two objectives (see `insert`).
            (true, true) => self.insert_feasible_scan(x, f, violation),
        }
    }

    /// Adds a feasible two-objective candidate that no member weakly
    /// dominates, evicting the members at `start..end` of the sorted index
    /// (those it dominates). The same outcome and the same member rows as
    /// [`Self::insert_feasible_scan`]: members are mutually non-dominated, so
    /// either one weakly dominates the candidate (at most one can equal it)
    /// or none does and it evicts exactly the members it dominates.
    #[inline(never)]
    fn add_feasible_2d(
        &mut self,
        x: &[f64],
        c1: f64,
        c2: f64,
        violation: f64,
        start: usize,
        end: usize,
    ) -> Insertion {
        // `violation` is `0.0` or `-0.0`: stored as given, as by the scan.
        let len = self.len();
        let slots = self.front.replace_dominated(start, end, c1, c2);
        remove_member_rows(
            &mut self.decisions,
            &mut self.objective_values,
            &mut self.violations,
            (self.dimension, 2, len),
            slots,
        );
        self.push(x, &[c1, c2], violation)
    }

    /// Feasible candidate and members, any number of objectives: one scan.
    fn insert_feasible_scan(&mut self, x: &[f64], f: &[f64], violation: f64) -> Insertion {
        // The first member comparable with the candidate decides: it is
        // dominated or a duplicate, or member `i` is the first it dominates.
        // Members are mutually non-dominated, so no later member can dominate
        // or equal a candidate that dominates member `i`.
        let mut first_evicted = None;
        for i in 0..self.len() {
            match compare_rows(self.member_objectives(i), f) {
                Dominance::Dominates => return Insertion::Dominated,
                Dominance::Equal => return Insertion::Duplicate,
                Dominance::Dominated => {
                    first_evicted = Some(i);
                    break;
                }
                Dominance::Incomparable => {}
            }
        }
        if let Some(first) = first_evicted {
            self.evict_dominated_from(first, f);
        }
        self.push(x, f, violation)
    }

    /// The first member of an empty archive (also after [`Self::clear`]).
    fn start(&mut self, x: &[f64], f: &[f64], violation: f64) -> Insertion {
        debug_assert!(self.is_empty());
        if let (&[f1, f2], 2, true) = (f, self.objectives, violation == 0.0) {
            self.front.start(f1, f2);
        }
        self.push(x, f, violation)
    }

    /// Whether the sorted index is that of the members: for two objectives
    /// and feasible members, empty otherwise.
    fn front_is_consistent(&self) -> bool {
        if self.objectives == 2 && self.violations.first() == Some(&0.0) {
            self.front.matches(&self.objective_values)
        } else {
            self.front.is_empty()
        }
    }

    /// [`Self::insert`] with the reason for an invalid candidate: never
    /// [`Insertion::Invalid`].
    ///
    /// # Errors
    /// [`ParetoError::LengthMismatch`] (`"decision"` or `"objectives"`),
    /// [`ParetoError::NonFinite`] (row 0, the column of the bad objective),
    /// [`ParetoError::BadViolation`] (index 0).
    ///
    /// ```
    /// use loft_pareto::{Archive, ParetoError};
    /// let mut a = Archive::new(1, 2);
    /// assert!(matches!(a.try_insert(&[0.0], &[1.0, f64::NAN], 0.0), Err(ParetoError::NonFinite { column: 1, .. })));
    /// assert!(matches!(a.try_insert(&[0.0], &[1.0], 0.0), Err(ParetoError::LengthMismatch { .. })));
    /// assert!(a.is_empty());
    /// ```
    pub fn try_insert(
        &mut self,
        x: &[f64],
        f: &[f64],
        violation: f64,
    ) -> Result<Insertion, ParetoError> {
        self.check_candidate(x, f, violation)?;
        Ok(self.insert(x, f, violation))
    }

    /// Offers every row of `objectives` in order, with the matching rows of
    /// `decisions` (row-major, `dimension` per row) and `violations` (all 0
    /// if `None`): the same as inserting them one by one. Returns how many
    /// were added (some may have been evicted again by later rows).
    ///
    /// # Errors
    /// [`ParetoError::LengthMismatch`] or [`ParetoError::ViolationCount`] /
    /// [`ParetoError::BadViolation`]; nothing is inserted then.
    ///
    /// ```
    /// use loft_pareto::{Archive, ObjectiveMatrix};
    /// let f = [1.0, 2.0,  2.0, 1.0,  3.0, 3.0];
    /// let x = [0.1, 0.2, 0.3];
    /// let mut a = Archive::new(1, 2);
    /// assert_eq!(a.insert_all(ObjectiveMatrix::new(&f, 2)?, &x, None)?, 2);
    /// assert_eq!(a.len(), 2);
    /// # Ok::<(), loft_pareto::ParetoError>(())
    /// ```
    pub fn insert_all(
        &mut self,
        objectives: ObjectiveMatrix<'_>,
        decisions: &[f64],
        violations: Option<&[f64]>,
    ) -> Result<usize, ParetoError> {
        let n = objectives.len();
        if objectives.objectives() != self.objectives && n > 0 {
            return Err(ParetoError::LengthMismatch {
                what: "objectives",
                got: objectives.objectives(),
                expected: self.objectives,
            });
        }
        if decisions.len() != n * self.dimension {
            return Err(ParetoError::LengthMismatch {
                what: "decisions",
                got: decisions.len(),
                expected: n * self.dimension,
            });
        }
        if let Some(cv) = violations {
            check_violations(cv, n)?;
        }
        let mut added = 0;
        for i in 0..n {
            let x = &decisions[i * self.dimension..(i + 1) * self.dimension];
            let cv = violations.map_or(0.0, |cv| cv[i]);
            if self.insert(x, objectives.row(i), cv) == Insertion::Added {
                added += 1;
            }
        }
        Ok(added)
    }

    /// Appends a member (the index, if any, already has it); a bounded
    /// archive that overflows then drops its most crowded member.
    #[inline(always)]
    fn push(&mut self, x: &[f64], f: &[f64], violation: f64) -> Insertion {
        self.decisions.extend_from_slice(x);
        self.objective_values.extend_from_slice(f);
        self.violations.push(violation);
        if let Some(cap) = self.capacity {
            if self.len() > cap {
                self.drop_most_crowded();
            }
        }
        Insertion::Added
    }

    /// Removes, keeping the order, every member from `first` on that `f`
    /// dominates (member `first` is one).
    fn evict_dominated_from(&mut self, first: usize, f: &[f64]) {
        let mut evicted = std::mem::take(&mut self.evicted);
        evicted.clear();
        evicted.push(first);
        evicted.extend(
            (first + 1..self.len())
                .filter(|&i| compare_rows(self.member_objectives(i), f) == Dominance::Dominated),
        );
        self.remove_members(&evicted);
        self.evicted = evicted;
    }

    /// Removes the members `slots` (ascending), keeping the order of the others.
    fn remove_members(&mut self, slots: &[usize]) {
        let shape = (self.dimension, self.objectives, self.len());
        remove_member_rows(
            &mut self.decisions,
            &mut self.objective_values,
            &mut self.violations,
            shape,
            slots,
        );
    }

    fn remove(&mut self, i: usize) {
        if !self.front.is_empty() {
            self.front.remove_slot(i);
        }
        self.remove_members(&[i]);
    }

    fn drop_most_crowded(&mut self) {
        let matrix = match ObjectiveMatrix::new(&self.objective_values, self.objectives.max(1)) {
            Ok(m) => m,
            Err(_) => {
                // Unreachable: members are checked finite on insertion. Drop
                // the newest rather than panic.
                self.remove(self.len() - 1);
                return;
            }
        };
        self.members.clear();
        self.members.extend(0..self.len());
        self.distance.clear();
        self.distance.resize(self.len(), 0.0);
        self.crowding.front_into(
            matrix,
            &self.members,
            CrowdingVariant::Paper,
            &mut self.distance,
        );
        // The smallest distance; on ties the last (newest) such member.
        let mut worst = 0;
        for i in 1..self.distance.len() {
            if self.distance[i].total_cmp(&self.distance[worst]).is_le() {
                worst = i;
            }
        }
        self.remove(worst);
    }
}

impl PartialEq for Archive {
    fn eq(&self, other: &Self) -> bool {
        self.dimension == other.dimension
            && self.objectives == other.objectives
            && self.capacity == other.capacity
            && self.decisions == other.decisions
            && self.objective_values == other.objective_values
            && self.violations == other.violations
    }
}

impl std::fmt::Debug for Archive {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Archive")
            .field("dimension", &self.dimension)
            .field("objectives", &self.objectives)
            .field("capacity", &self.capacity)
            .field("decisions", &self.decisions)
            .field("objective_values", &self.objective_values)
            .field("violations", &self.violations)
            .finish()
    }
}

/// Removes the rows `slots` (ascending, distinct) from the row-major
/// decisions, objectives and violations of `len` members of
/// `(dimension, objectives)` values.
fn remove_member_rows(
    decisions: &mut Vec<f64>,
    objective_values: &mut Vec<f64>,
    violations: &mut Vec<f64>,
    (dimension, objectives, len): (usize, usize, usize),
    slots: &[usize],
) {
    remove_rows(decisions, dimension, len, slots);
    remove_rows(objective_values, objectives, len, slots);
    remove_rows(violations, 1, len, slots);
}
