//! Re-creation of infeasible pigeons (seed Step 5 and §5 Step 7; spec §3.7,
//! \[A13\]). Greedy retention itself is constrained domination
//! ([`loft_pareto::constrained_dominates`], \[A14\]): a pigeon keeps its old
//! position and objective values iff the old state constrained-dominates the
//! new one.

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
/// // Feasible iff x < 0.5; the resampler proposes 0.7, then 0.2.
/// let mut proposals = [0.7, 0.2].into_iter();
/// let (cv, made) = recreate_while_infeasible(
///     &mut x, 0.4, 20,
///     |x| x[0] = proposals.next().unwrap(),
///     |x| Ok::<f64, ()>((x[0] - 0.5).max(0.0)),
/// )?;
/// assert_eq!((x[0], cv, made), (0.2, 0.0, 2));
/// # Ok::<(), ()>(())
/// ```
pub fn recreate_while_infeasible<E>(
    position: &mut [f64],
    violation: f64,
    limit: usize,
    mut resample: impl FnMut(&mut [f64]),
    mut evaluate: impl FnMut(&[f64]) -> Result<f64, E>,
) -> Result<(f64, usize), E> {
    let mut violation = violation;
    let mut made = 0;
    while violation > 0.0 && made < limit {
        resample(position);
        violation = evaluate(position)?;
        made += 1;
    }
    Ok((violation, made))
}
