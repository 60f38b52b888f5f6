//! The MPIO schedule of the seed paper's §4 (spec §3.8), shared by basic MPIO
//! and the modified MPIO, as the two steps of a [`loft_core::Solver`]:
//!
//! ```text
//! initial (iteration 0, the paper's Nc = 1):
//!     X ~ U[X_L, X_U], V ~ U[V_L, V_U] ([A32]); evaluate all N pigeons
//! round (iterations 1 ..= Nc_max - 1, the paper's Nc = 2 ..= Nc_max, [A8]):
//!     Pareto sorting scheme on X^{Nc-1} -> ranks N_0^i, first front S1   (Step 1)
//!     X_center = mean of S1 (Eq. 18); A = ND(A ∪ S1); X_g = random member of A (Step 2)
//!     L = leaders(N); the N_d worst ranks are doomed ([A9])
//!     every pigeon not doomed, in index order:                            (Steps 3-4)
//!         rank <= L: general leader, Eqs. 19-20
//!         rank >  L: follower, the hierarchy's rule (Eq. 21 in loft-hmpio)
//!         evaluate; re-create while infeasible (<= K_recreate, [A13]);
//!         keep the old state if it constrained-dominates the new one ([A14]) (Step 5)
//!     delete the doomed; N <- N - N_d                                     (Step 6)
//! ```
//!
//! Table 2 gives `58 + Σ_{k=1}^{19} (58 - 2k) = 780` base evaluations and 20
//! final pigeons, both lines of Eq. 27. The tags in brackets are the
//! readings of the paper recorded in `docs/paper-reading.md`.
//!
//! **The doomed are skipped, not updated.** They hold the worst ranks, so no
//! follower learns from them, and Step 6 deletes them whatever their update
//! would give: the result equals "update everybody, then delete the worst
//! pre-update ranks" except for the evaluations and random draws the doomed
//! would have consumed, which the schedule's budget (Eq. 27) does not count
//! either.
//!
//! **Random draws**, all from the run's generator, in this order: initially,
//! per pigeon its `D` position draws then its `D` velocity draws; per round,
//! the archive index of `X_g`, then per surviving pigeon in index order its
//! update's draws (a leader: the archive index if `X_g` is drawn per pigeon,
//! then Eq. 19's `rand_1, rand_2`, per pigeon or per dimension; a follower:
//! its rule's draws), then `D` draws per re-creation.
//!
//! **Budget.** The executor counts iterations and enforces the budget. When
//! the base evaluations run out in a round, the pigeons not yet updated keep
//! their state (they are not updated, so they draw nothing), the round's
//! doomed are still deleted, and the round ends. Re-creations are not charged
//! to the budget ([`EvaluationCounts::recreations`](loft_core::EvaluationCounts)).

use loft_core::{
    row, row_mut, Bounds, Context, LoftRng, OptimizeError, PopulationRef, Problem, Schedule, Step,
};
use loft_pareto::{constrained_dominates, Archive, ObjectiveMatrix, ParetoOrder, ParetoSorter};
use rand::Rng;

use crate::hyperparams::{GlobalBestDraw, ValidMpioParams};
use crate::operators::{
    advance_position, clamp_velocity, landmark_mean, update_velocity, LeaderCoefficients, Pull,
};
use crate::retention::recreate_while_infeasible;
use crate::uniform::UniformSource;

/// What an ordinary follower sees of the flock when it learns (spec §3.6):
/// the ranks computed on `X^{Nc-1}` and the positions `X^{Nc-1}` themselves
/// (the update is synchronous).
#[derive(Debug, Clone, Copy)]
pub struct FollowerView<'a> {
    /// The follower's rank `N_0^i` (1-based; at least 2 for a follower).
    pub rank: usize,
    /// Pigeon indices by rank, best first (`order[r - 1]` has rank `r`).
    pub order: &'a [usize],
    /// Positions `X^{Nc-1}` of the whole flock, row-major.
    pub previous: &'a [f64],
    /// Number of decision variables `D`.
    pub dimension: usize,
    /// The search space `[X_L, X_U]`.
    pub bounds: &'a Bounds,
}

impl FollowerView<'_> {
    /// Position `X_j^{Nc-1}` of the pigeon of rank `rank` (1-based).
    pub fn position_of_rank(&self, rank: usize) -> &[f64] {
        row(self.previous, self.order[rank - 1], self.dimension)
    }
}

/// The leadership hierarchy of a flock: how many pigeons are general leaders
/// (they fly by Eqs. 19–20) and what the others do.
///
/// Basic MPIO is [`AllLeaders`]; the modified MPIO's hierarchical learning
/// (Eq. 21) lives in loft-hmpio.
pub trait Hierarchy: Send + Sync {
    /// Number of general leaders `L` among `population` pigeons (the pigeons
    /// of rank `<= L`), between 1 and `population`.
    fn leaders(&self, population: usize) -> usize;

    /// Updates a follower: `position` holds `X_i^{Nc-1}` on entry and must
    /// hold `X_i^{Nc}`, inside the bounds, on return.
    fn follow(
        &self,
        view: &FollowerView<'_>,
        position: &mut [f64],
        uniforms: &mut dyn UniformSource,
    );
}

/// Every pigeon is a general leader: basic MPIO (\[A30\], `p1 = 1`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct AllLeaders;

impl Hierarchy for AllLeaders {
    fn leaders(&self, population: usize) -> usize {
        population
    }

    /// Never called (there are no followers); leaves the position unchanged.
    fn follow(&self, _: &FollowerView<'_>, _: &mut [f64], _: &mut dyn UniformSource) {}
}

/// The state of an MPIO run between rounds: the flock (rows `0..len`) and
/// what the rounds reuse.
#[derive(Debug, Clone)]
pub struct MpioState {
    dimension: usize,
    objective_count: usize,
    constraint_count: usize,
    /// Rounds done (the executor's iteration count).
    rounds: usize,
    /// `X^{Nc-1}`, one row per pigeon.
    positions: Vec<f64>,
    velocities: Vec<f64>,
    objectives: Vec<f64>,
    constraints: Vec<f64>,
    violations: Vec<f64>,
    /// Whether a pigeon's state changed since it was last offered to the
    /// archive: an unchanged member of the unbounded archive is still there
    /// (or dominated by a member that is), so offering it again is a no-op.
    fresh: Vec<bool>,
    archive: Archive,
    sorter: ParetoSorter,
    order: ParetoOrder,
    /// Per-variable velocity limits `V_L(d)`, `V_U(d)` (Eq. 20).
    velocity_lower: Vec<f64>,
    velocity_upper: Vec<f64>,
    /// Buffers of a round, kept to spare an allocation per round: `X^{Nc}`
    /// as it is built, the landmark, a candidate's values, the doomed.
    next: Vec<f64>,
    landmark: Vec<f64>,
    candidate_f: Vec<f64>,
    candidate_g: Vec<f64>,
    doomed: Vec<usize>,
}

impl MpioState {
    /// Number of pigeons.
    pub fn len(&self) -> usize {
        self.violations.len()
    }

    /// Whether the flock is empty (never, for a valid schedule).
    pub fn is_empty(&self) -> bool {
        self.violations.is_empty()
    }

    /// The flock as a population view.
    pub fn population(&self) -> PopulationRef<'_> {
        PopulationRef {
            dimension: self.dimension,
            objective_count: self.objective_count,
            constraint_count: self.constraint_count,
            decisions: &self.positions,
            objective_values: &self.objectives,
            constraint_values: &self.constraints,
            violations: &self.violations,
        }
    }

    /// The external archive `A` (Step 2): the non-dominated positions found
    /// so far, among the first fronts of the rounds.
    pub fn archive(&self) -> &Archive {
        &self.archive
    }
}

/// The fixed schedule of `params` (Eq. 27), for [`loft_core::Solver::schedule`].
pub fn schedule(params: &ValidMpioParams, resize_hint: &str) -> Schedule {
    Schedule {
        evaluations: params.base_evaluations(),
        iterations: params.params().max_iterations as u64 - 1,
        resize_hint: resize_hint.to_string(),
    }
}

/// The initial flock (iteration 0): positions and velocities drawn uniformly
/// (\[A32\]), every pigeon evaluated.
///
/// # Errors
/// Evaluation errors.
pub fn initial(
    params: &ValidMpioParams,
    ctx: &mut Context<'_>,
) -> Result<MpioState, OptimizeError> {
    let problem = ctx.problem();
    let bounds = problem.bounds();
    let (d, m, c) = (
        problem.dimension(),
        problem.objective_count(),
        problem.constraint_count(),
    );
    let n = params.params().population;
    let (velocity_lower, velocity_upper) = params.velocity_limits(bounds);
    let mut state = MpioState {
        dimension: d,
        objective_count: m,
        constraint_count: c,
        rounds: 0,
        positions: vec![0.0; n * d],
        velocities: vec![0.0; n * d],
        objectives: vec![0.0; n * m],
        constraints: vec![0.0; n * c],
        violations: vec![0.0; n],
        fresh: vec![true; n],
        archive: Archive::new(d, m),
        sorter: ParetoSorter::new(),
        order: ParetoOrder::default(),
        velocity_lower,
        velocity_upper,
        next: Vec::with_capacity(n * d),
        landmark: vec![0.0; d],
        candidate_f: vec![0.0; m],
        candidate_g: vec![0.0; c],
        doomed: Vec::with_capacity(params.params().reduction),
    };
    let rng = &mut ctx.rng;
    for i in 0..n {
        sample_box(rng, bounds, row_mut(&mut state.positions, i, d));
        for ((v, &lo), &hi) in row_mut(&mut state.velocities, i, d)
            .iter_mut()
            .zip(&state.velocity_lower)
            .zip(&state.velocity_upper)
        {
            *v = lo + rng.random::<f64>() * (hi - lo);
        }
    }
    for i in 0..n {
        state.violations[i] = ctx.evaluator.evaluate(
            row(&state.positions, i, d),
            row_mut(&mut state.objectives, i, m),
            row_mut(&mut state.constraints, i, c),
        )?;
    }
    Ok(state)
}

/// One round (Steps 1–6; see the module docs). Returns
/// [`Step::Finished`] after the schedule's last round (`Nc = Nc_max`).
///
/// # Errors
/// Evaluation errors, and a ranking failure (impossible for values that
/// came out of the evaluator: they are finite).
pub fn round<H: Hierarchy + ?Sized>(
    params: &ValidMpioParams,
    hierarchy: &H,
    state: &mut MpioState,
    ctx: &mut Context<'_>,
) -> Result<Step, OptimizeError> {
    let p = params.params();
    let problem = ctx.problem();
    let bounds = problem.bounds();
    let (d, m, c) = (
        state.dimension,
        state.objective_count,
        state.constraint_count,
    );
    let n = state.len();
    let survivors = n - p.reduction;
    let nc = state.rounds + 2;

    // Step 1: the Pareto sorting scheme on X^{Nc-1} (constrained domination
    // when the problem has constraints), and the landmark of Eq. 18.
    rank(problem, state)?;
    landmark_mean(
        &state.positions,
        d,
        state.order.fronts.first(),
        &mut state.landmark,
    );
    // Step 2: A = ND(A ∪ S1) and the random global best X_g.
    for &i in state.order.fronts.first() {
        if state.fresh[i] {
            state.archive.insert(
                row(&state.positions, i, d),
                row(&state.objectives, i, m),
                state.violations[i],
            );
            state.fresh[i] = false;
        }
    }
    let archive = state.archive.decision_matrix();
    let archive_len = state.archive.len();
    let mut global_best = ctx.rng.random_range(0..archive_len);

    // Steps 3-5, every surviving pigeon in index order.
    let leaders = hierarchy.leaders(n);
    let coefficients = LeaderCoefficients::at(
        nc,
        p.max_iterations,
        p.map_compass_factor,
        p.transition_factor,
    );
    // X^{Nc} starts as X^{Nc-1}: a follower changes some coordinates of its
    // row, a pigeon the budget stops keeps all of them.
    state.next.clone_from(&state.positions);
    let MpioState {
        positions: previous,
        next,
        velocities,
        objectives,
        constraints,
        violations,
        fresh,
        order,
        landmark,
        candidate_f,
        candidate_g,
        velocity_lower,
        velocity_upper,
        ..
    } = state;
    for i in 0..n {
        let pigeon_rank = order.rank[i];
        if pigeon_rank > survivors {
            continue; // doomed: deleted in Step 6
        }
        if ctx.evaluator.is_exhausted() {
            break; // the rest keep their state
        }
        let x_old = row(previous, i, d);
        let x_new = row_mut(next, i, d);
        let velocity = row_mut(velocities, i, d);
        if pigeon_rank > leaders {
            // An ordinary follower learns some coordinates and keeps the others.
            let view = FollowerView {
                rank: pigeon_rank,
                order: &order.order,
                previous,
                dimension: d,
                bounds,
            };
            hierarchy.follow(&view, x_new, &mut ctx.rng);
        } else {
            // A general leader: Eqs. 19-20.
            if p.global_best_draw == GlobalBestDraw::PerPigeon {
                global_best = ctx.rng.random_range(0..archive_len);
            }
            let pulls = [
                Pull {
                    target: row(archive, global_best, d),
                    weight: coefficients.global_best_weight,
                },
                Pull {
                    target: landmark,
                    weight: coefficients.landmark_weight,
                },
            ];
            update_velocity(
                velocity,
                x_old,
                coefficients.decay,
                &pulls,
                p.random_draws,
                &mut ctx.rng,
            );
            clamp_velocity(velocity, velocity_lower, velocity_upper);
            advance_position(x_old, velocity, bounds, x_new);
        }
        // Step 5: evaluate, re-create while infeasible, retain greedily.
        let mut violation = ctx.evaluator.evaluate(x_new, candidate_f, candidate_g)?;
        if violation > 0.0 {
            let (rng, evaluator) = (&mut ctx.rng, &mut ctx.evaluator);
            violation = recreate_while_infeasible(
                x_new,
                violation,
                p.recreation_limit,
                |x| sample_box(rng, bounds, x),
                |x| evaluator.evaluate_recreation(x, candidate_f, candidate_g),
            )?
            .0;
        }
        let old_f = row_mut(objectives, i, m);
        if constrained_dominates(old_f, violations[i], candidate_f, violation) {
            x_new.copy_from_slice(x_old);
        } else {
            old_f.copy_from_slice(candidate_f);
            row_mut(constraints, i, c).copy_from_slice(candidate_g);
            violations[i] = violation;
            fresh[i] = true;
        }
    }
    std::mem::swap(previous, next);

    // Step 6: the N_d worst ranks leave the flock.
    let mut doomed = std::mem::take(&mut state.doomed);
    doomed.clear();
    doomed.extend_from_slice(&state.order.order[survivors..n]);
    doomed.sort_unstable();
    delete_pigeons(state, &doomed);
    state.doomed = doomed;
    state.rounds += 1;
    Ok(if state.rounds + 1 >= p.max_iterations {
        Step::Finished
    } else {
        Step::Continue
    })
}

/// The Pareto sorting scheme of the flock into `state.order`.
fn rank(problem: &dyn Problem, state: &mut MpioState) -> Result<(), OptimizeError> {
    let invalid = |e: loft_pareto::ParetoError| OptimizeError::InvalidOutcome {
        reason: format!("cannot rank the flock of `{}`: {e}", problem.name()),
    };
    let matrix = ObjectiveMatrix::new(&state.objectives, state.objective_count).map_err(invalid)?;
    let violations = (state.constraint_count > 0).then_some(&state.violations[..]);
    state
        .sorter
        .order_into(matrix, violations, &mut state.order)
        .map_err(invalid)
}

/// Deletes the pigeons `doomed` (ascending) from every row buffer.
fn delete_pigeons(state: &mut MpioState, doomed: &[usize]) {
    let (d, m, c) = (
        state.dimension,
        state.objective_count,
        state.constraint_count,
    );
    loft_core::delete_rows(&mut state.positions, d, doomed);
    loft_core::delete_rows(&mut state.velocities, d, doomed);
    loft_core::delete_rows(&mut state.objectives, m, doomed);
    loft_core::delete_rows(&mut state.constraints, c, doomed);
    loft_core::delete_rows(&mut state.violations, 1, doomed);
    loft_core::delete_rows(&mut state.fresh, 1, doomed);
}

/// A uniform random point of the box into `x`: per variable one draw `u`,
/// then `lower + u · (upper - lower)` ([`Bounds::sample_into`]).
fn sample_box(rng: &mut LoftRng, bounds: &Bounds, x: &mut [f64]) {
    for ((v, &lo), &hi) in x.iter_mut().zip(bounds.lower()).zip(bounds.upper()) {
        let u: f64 = rng.random();
        *v = lo + u * (hi - lo);
    }
}
