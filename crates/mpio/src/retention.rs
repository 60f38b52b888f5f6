//! Re-creation of infeasible pigeons and greedy retention (seed Step 5 and
//! §5 Step 7; spec §3.7, \[A13\], \[A14\]).

use loft_pareto::constrained_dominates;

/// Re-creates an infeasible pigeon "within the search space" (\[A13\]): while
/// its violation is positive and fewer than `limit` re-creations were made,
/// `resample` draws a new position (uniform in the box) and `evaluate`
/// evaluates it (charged to the re-creation counter by the caller). If the
/// last sample is still infeasible it is kept, and constrained domination
/// ranks it.
///
/// `violation` is the violation of the position already evaluated; returns
/// the final violation and the number of re-creations made (`<= limit`, and 0
/// for a feasible pigeon).
///
/// # Errors
/// The first error of `evaluate`.
///
/// ```
/// use loft_mpio::recreate_while_infeasible;
/// let mut x = [0.9];
/// let mut f = [0.0];
/// // Feasible iff x < 0.5; the resampler proposes 0.7, then 0.2.
/// let mut proposals = [0.7, 0.2].into_iter();
/// let (cv, made) = recreate_while_infeasible(
///     &mut x, &mut f, 0.4, 20,
///     |x| x[0] = proposals.next().unwrap(),
///     |x, f| { f[0] = x[0]; Ok::<f64, ()>((x[0] - 0.5).max(0.0)) },
/// )?;
/// assert_eq!((x[0], cv, made), (0.2, 0.0, 2));
/// # Ok::<(), ()>(())
/// ```
pub fn recreate_while_infeasible<E>(
    position: &mut [f64],
    objectives: &mut [f64],
    violation: f64,
    limit: usize,
    mut resample: impl FnMut(&mut [f64]),
    mut evaluate: impl FnMut(&[f64], &mut [f64]) -> Result<f64, E>,
) -> Result<(f64, usize), E> {
    let mut violation = violation;
    let mut made = 0;
    while violation > 0.0 && made < limit {
        resample(position);
        violation = evaluate(position, objectives)?;
        made += 1;
    }
    Ok((violation, made))
}

/// Greedy retention (seed Step 5, \[A14\]): whether the pigeon keeps its old
/// position and objective values, i.e. whether the old state
/// constrained-dominates the new one (`X^{Nc-1} ≺_c X^{Nc}`; for feasible
/// points the seed's `≺` on the soft objectives). The new velocity is kept
/// either way.
///
/// ```
/// use loft_mpio::keeps_old_state;
/// assert!(keeps_old_state(&[1.0, 1.0], 0.0, &[1.0, 2.0], 0.0));  // old dominates
/// assert!(!keeps_old_state(&[1.0, 1.0], 0.0, &[0.0, 2.0], 0.0)); // incomparable: move
/// assert!(!keeps_old_state(&[1.0, 1.0], 0.0, &[1.0, 1.0], 0.0)); // equal: move
/// assert!(keeps_old_state(&[9.0, 9.0], 0.0, &[0.0, 0.0], 0.5));  // feasible beats infeasible
/// ```
#[inline]
pub fn keeps_old_state(
    old_objectives: &[f64],
    old_violation: f64,
    new_objectives: &[f64],
    new_violation: f64,
) -> bool {
    if let ([a0, a1], [b0, b1], true, true) = (
        old_objectives,
        new_objectives,
        old_violation == 0.0,
        new_violation == 0.0,
    ) {
        // Both feasible with two objectives (the common case): `dominates`,
        // decided on the differences `d = a - b`. For values whose
        // difference is not NaN, `a > b` iff `d > 0` and `a < b` iff `d < 0`
        // (exact in IEEE arithmetic: a difference of distinct values is never
        // zero, an overflow keeps its sign, and zeros of either sign are
        // equal), so the old state dominates iff `max(d) <= 0 < -min(d)`.
        // Why not the comparisons themselves: each of them alone is a coin
        // flip for a moving flock, and the branch on the first one, which
        // waits for the candidate's evaluation, is mispredicted about half
        // the time, each time discarding the work on the next evaluations;
        // `max(d) <= 0` is nearly always false (the verdict is nearly always
        // "move"), so it is predicted and the evaluations overlap.
        let (d0, d1) = (a0 - b0, a1 - b1);
        if !(d0.is_nan() | d1.is_nan()) {
            let (low, high) = if d0 < d1 { (d0, d1) } else { (d1, d0) };
            return high <= 0.0 && low < 0.0;
        }
        // A NaN difference (a NaN or two equal infinities): the comparisons
        // of `dominates`, whose policy is that a vector with a NaN never
        // dominates and is never dominated (`a <= b` is false for a NaN).
        return a0 <= b0 && a1 <= b1 && (a0 < b0 || a1 < b1);
    }
    constrained_dominates(old_objectives, old_violation, new_objectives, new_violation)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Values whose differences overflow (`±MAX`), are subnormal or zero of
    /// either sign, or NaN (equal infinities).
    const EDGES: [f64; 9] = [
        f64::MAX,
        -f64::MAX,
        f64::MIN_POSITIVE,
        5e-324,
        -5e-324,
        0.0,
        -0.0,
        f64::INFINITY,
        f64::NEG_INFINITY,
    ];

    proptest::proptest! {
        /// The two-objective shortcut is constrained domination, for any
        /// values (NaN, infinities, signed zeros and equal values included).
        #[test]
        fn keeps_old_state_is_constrained_domination(
            a in proptest::array::uniform2(proptest::num::f64::ANY),
            b in proptest::array::uniform2(proptest::num::f64::ANY),
            small in proptest::array::uniform4(-1i8..=1),
            cv in proptest::array::uniform2(proptest::prop_oneof![proptest::strategy::Just(0.0), 0.0f64..1.0]),
            edge in proptest::array::uniform4(0usize..EDGES.len()),
        ) {
            // Many ties: a third of the cases use values from {-1, 0, 1};
            // another third the values where a difference overflows,
            // underflows to a subnormal, or is NaN.
            let tie = |i: usize| f64::from(small[i]);
            let e = |i: usize| EDGES[edge[i]];
            for (old, new) in [
                (a, b),
                ([tie(0), tie(1)], [tie(2), tie(3)]),
                ([e(0), e(1)], [e(2), e(3)]),
            ] {
                proptest::prop_assert_eq!(
                    keeps_old_state(&old, cv[0], &new, cv[1]),
                    constrained_dominates(&old, cv[0], &new, cv[1])
                );
            }
        }
    }
}
