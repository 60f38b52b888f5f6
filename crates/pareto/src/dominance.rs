//! Pareto dominance (all objectives minimised) and Deb's constrained domination.
//!
//! The policy for inputs that cannot be compared (NaN, different lengths,
//! invalid violations) is in the crate docs (`## NaN policy`).

/// How two objective vectors relate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dominance {
    /// The first dominates the second.
    Dominates,
    /// The second dominates the first.
    Dominated,
    /// The vectors are equal in every objective.
    Equal,
    /// Neither dominates and they differ, or they cannot be compared (a NaN,
    /// different lengths or an invalid violation; see the module docs).
    Incomparable,
}

/// Compares `a` and `b` in one pass: which one dominates, or whether they
/// are equal or incomparable.
///
/// A NaN in either vector, or different lengths, give
/// [`Dominance::Incomparable`] (see [the NaN policy](crate#nan-policy)).
///
/// ```
/// use loft_pareto::{compare, Dominance};
/// assert_eq!(compare(&[1.0, 2.0], &[1.0, 3.0]), Dominance::Dominates);
/// assert_eq!(compare(&[1.0, 3.0], &[2.0, 1.0]), Dominance::Incomparable);
/// assert_eq!(compare(&[1.0, 3.0], &[1.0, 3.0]), Dominance::Equal);
/// assert_eq!(compare(&[f64::NAN, 0.0], &[1.0, 1.0]), Dominance::Incomparable);
/// assert_eq!(compare(&[1.0], &[1.0, 3.0]), Dominance::Incomparable);
/// ```
#[inline]
// `!(x <= y)` is the point: one comparison that is also true for NaN.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
pub fn compare(a: &[f64], b: &[f64]) -> Dominance {
    if a.len() != b.len() {
        return Dominance::Incomparable;
    }
    let mut a_better = false;
    let mut b_better = false;
    for (&x, &y) in a.iter().zip(b) {
        if x < y {
            a_better = true;
        } else if !(x <= y) {
            // `y < x`, or a NaN on either side (then nothing is comparable).
            if y < x {
                b_better = true;
            } else {
                return Dominance::Incomparable;
            }
        }
        if a_better && b_better {
            return Dominance::Incomparable;
        }
    }
    relation(a_better, b_better)
}

/// [`compare`] for two rows of one checked matrix (same length, finite):
/// no length check and no NaN branch, for the O(N²) reference sort.
#[inline]
pub(crate) fn compare_rows(a: &[f64], b: &[f64]) -> Dominance {
    debug_assert_eq!(a.len(), b.len());
    let mut a_better = false;
    let mut b_better = false;
    for (&x, &y) in a.iter().zip(b) {
        if x < y {
            a_better = true;
        } else if y < x {
            b_better = true;
        }
        if a_better && b_better {
            return Dominance::Incomparable;
        }
    }
    relation(a_better, b_better)
}

#[inline]
fn relation(a_better: bool, b_better: bool) -> Dominance {
    match (a_better, b_better) {
        (true, false) => Dominance::Dominates,
        (false, true) => Dominance::Dominated,
        (false, false) => Dominance::Equal,
        (true, true) => Dominance::Incomparable,
    }
}

/// `a ≺ b`: `a_k <= b_k` for every k and `a_k < b_k` for at least one.
/// Identical vectors do not dominate each other.
///
/// A NaN in either vector, or different lengths, give `false` (see
/// [the policy](crate#nan-policy)), so `dominates(a, b)` and
/// `dominates(b, a)` are never both true.
///
/// ```
/// use loft_pareto::dominates;
/// assert!(dominates(&[0.0, 1.0], &[0.0, 2.0]));
/// assert!(!dominates(&[0.0, 1.0], &[0.0, 1.0]));
/// assert!(!dominates(&[f64::NAN, 0.0], &[1.0, 1.0]));
/// assert!(!dominates(&[1.0, 1.0], &[f64::NAN, 2.0]));
/// assert!(!dominates(&[0.0], &[1.0, 1.0]));
/// ```
#[inline]
// `!(x <= y)` is the point: one comparison that is also true for NaN.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
pub fn dominates(a: &[f64], b: &[f64]) -> bool {
    if a.len() != b.len() {
        return false;
    }
    let mut strictly = false;
    for (&x, &y) in a.iter().zip(b) {
        // `!(x <= y)` rather than `x > y`: the same one comparison, and a
        // NaN on either side stops here.
        if !(x <= y) {
            return false;
        }
        if x < y {
            strictly = true;
        }
    }
    strictly
}

/// Whether `cv` is a valid total violation: finite and `>= 0` (`-0.0` is
/// feasible).
#[inline]
fn valid_violation(cv: f64) -> bool {
    cv.is_finite() && cv >= 0.0
}

/// Deb's constrained domination `a ≺_c b` (Deb et al. 2002 §V), with total
/// violations `cv >= 0` (0 = feasible): (a) `a` feasible and `b` infeasible;
/// or (b) both infeasible and `cv_a < cv_b`; or (c) both feasible and `a ≺ b`.
///
/// Vectors of different lengths, and a violation that is NaN, negative or
/// infinite, give `false` whatever the other arguments (see
/// [the policy](crate#nan-policy)); NaN objectives as in [`dominates`].
///
/// ```
/// use loft_pareto::constrained_dominates;
/// assert!(constrained_dominates(&[9.0], 0.0, &[1.0], 0.1));  // feasible beats infeasible
/// assert!(constrained_dominates(&[9.0], 0.1, &[1.0], 0.2));  // smaller violation wins
/// assert!(!constrained_dominates(&[1.0], 0.2, &[9.0], 0.2)); // equal violation: no domination
/// assert!(!constrained_dominates(&[9.0], 0.0, &[1.0], f64::NAN)); // invalid violation
/// ```
#[inline]
pub fn constrained_dominates(a: &[f64], cv_a: f64, b: &[f64], cv_b: f64) -> bool {
    if a.len() != b.len() || !valid_violation(cv_a) || !valid_violation(cv_b) {
        return false;
    }
    match (cv_a == 0.0, cv_b == 0.0) {
        (true, false) => true,
        (false, true) => false,
        (false, false) => cv_a < cv_b,
        (true, true) => dominates(a, b),
    }
}

/// [`compare`] under constrained domination.
///
/// Vectors of different lengths, and a violation that is NaN, negative or
/// infinite, give [`Dominance::Incomparable`] (see [the policy](crate#nan-policy));
/// NaN objectives as in [`compare`].
///
/// ```
/// use loft_pareto::{constrained_compare, Dominance};
/// assert_eq!(constrained_compare(&[9.0], 0.0, &[1.0], 0.5), Dominance::Dominates);
/// assert_eq!(constrained_compare(&[1.0], 0.5, &[9.0], 0.5), Dominance::Incomparable);
/// assert_eq!(constrained_compare(&[1.0], -1.0, &[9.0], 0.5), Dominance::Incomparable);
/// ```
pub fn constrained_compare(a: &[f64], cv_a: f64, b: &[f64], cv_b: f64) -> Dominance {
    if a.len() != b.len() || !valid_violation(cv_a) || !valid_violation(cv_b) {
        return Dominance::Incomparable;
    }
    match (cv_a == 0.0, cv_b == 0.0) {
        (true, true) => compare(a, b),
        _ => constrained_compare_rows(a, cv_a, b, cv_b),
    }
}

/// [`constrained_compare`] for two rows of one checked matrix with checked
/// violations (the reference sort).
pub(crate) fn constrained_compare_rows(a: &[f64], cv_a: f64, b: &[f64], cv_b: f64) -> Dominance {
    match (cv_a == 0.0, cv_b == 0.0) {
        (true, false) => Dominance::Dominates,
        (false, true) => Dominance::Dominated,
        (false, false) => match cv_a.total_cmp(&cv_b) {
            std::cmp::Ordering::Less => Dominance::Dominates,
            std::cmp::Ordering::Greater => Dominance::Dominated,
            std::cmp::Ordering::Equal => {
                if a == b {
                    Dominance::Equal
                } else {
                    Dominance::Incomparable
                }
            }
        },
        (true, true) => compare_rows(a, b),
    }
}
