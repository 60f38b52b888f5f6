//! The MPIO schedule of spec §3.8, shared by basic MPIO and the modified MPIO.
//!
//! One run ([`run_schedule`]):
//!
//! ```text
//! Nc = 1:  X ~ U[X_L, X_U], V ~ U[V_L, V_U] ([A32]); evaluate all N pigeons
//! for Nc = 2..=Nc_max:                          (Nc_max - 1 rounds, [A8])
//!     Pareto sorting scheme on X^{Nc-1} -> ranks N_0^i, first front S1   (Step 1)
//!     X_center = mean of S1 (Eq. 18); A = ND(A ∪ S1); X_g = random member of A (Step 2)
//!     L = leaders(N); the N_d worst ranks are doomed ([A9])
//!     every pigeon not doomed, in index order:                            (Steps 3-4)
//!         rank <= L: general leader, Eqs. 19-20
//!         rank >  L: follower, the hierarchy's rule (Eq. 21 in loft-hmpio)
//!         evaluate; re-create while infeasible (<= K_recreate, [A13]);
//!         greedy retention by constrained dominance ([A14])               (Step 5)
//!     delete the doomed; N <- N - N_d                                     (Step 6)
//! final: Pareto sorting scheme; return the population and its first front
//! ```
//!
//! Table 2 gives `58 + Σ_{k=1}^{19} (58 - 2k) = 780` base evaluations and 20
//! final pigeons, both lines of Eq. 27.
//!
//! Two schedules of Steps 3-5 give the same results (see `fly_round`):
//! for a problem with constraints each pigeon is updated, then evaluated
//! and retained, as above; without constraints (no re-creation can draw in
//! between) all survivors are updated first, then all are evaluated and
//! retained. When no survivor is a follower, Step 1 orders only the fronts
//! from rank `N - N_d` on by crowding distance: the round reads nothing else
//! of the order (`Ranking::sort_tail`).
//!
//! The doomed pigeons are deleted lazily: they are neither updated nor
//! evaluated. Since they hold the worst ranks, no follower learns from them,
//! so the result equals "update everybody, then delete the worst pre-update
//! ranks" except for the random draws the doomed would have consumed.
//!
//! Random draws, all from one `LoftRng` seeded by the run's seed, in this
//! order: at `Nc = 1`, per pigeon its `D` position draws then its `D`
//! velocity draws; per round, the archive index of `X_g` (per iteration),
//! then per pigeon in index order its update's draws (a leader: the archive
//! index if `X_g` is drawn per pigeon, then Eq. 19's `rand_1, rand_2`, per
//! pigeon or per dimension; a follower: its rule's draws), then `D` draws per
//! re-creation.
//!
//! Budget: the schedule runs to `Nc_max` unless the [`Budget`] stops it
//! first. `max_iterations = k` stops after `Nc = k` (the initial evaluation
//! is iteration 1 and always happens); `max_evaluations` is checked before
//! every base evaluation: when it is reached mid-round, the remaining pigeons
//! keep their state, the round's doomed pigeons are still deleted, the
//! observer sees the round and the run ends. A budget below the initial `N`
//! evaluations is [`OptimizeError::BudgetTooSmall`]. Re-creations are not
//! charged to the budget (they are reported in
//! [`EvaluationCounts::recreations`](loft_core::EvaluationCounts)).

use std::cell::RefCell;

use loft_core::{
    copy_row, rng_from_seed, Bounds, Budget, EvaluationError, Evaluator, IterationView, LoftRng,
    Observer, OptimizeError, Outcome, Population, Problem,
};
use loft_pareto::Archive;
use rand::Rng;

use crate::hyperparams::{GlobalBestDraw, MpioParams, ValidMpioParams};
use crate::operators::{
    advance_position, clamp_velocity, fly_leader, landmark_mean, update_velocity, FlightLimits,
    LeaderCoefficients, Pull, RandomDraws,
};
use crate::ranking::Ranking;
use crate::retention::{keeps_old_state, recreate_while_infeasible};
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
    #[inline]
    pub fn position_of_rank(&self, rank: usize) -> &[f64] {
        let j = self.order[rank - 1];
        &self.previous[j * self.dimension..(j + 1) * self.dimension]
    }
}

/// The leadership hierarchy of a flock: how many pigeons are general leaders
/// (they fly by Eqs. 19–20) and what the others do.
///
/// Basic MPIO is [`AllLeaders`]; the modified MPIO's hierarchical learning
/// (Eq. 21) lives in loft-hmpio.
pub trait Hierarchy {
    /// Number of general leaders `L` among `population` pigeons (the pigeons
    /// of rank `<= L`), between 1 and `population`.
    fn leaders(&self, population: usize) -> usize;

    /// Updates a follower: `position` holds `X_i^{Nc-1}` on entry and must
    /// hold `X_i^{Nc}`, inside the bounds, on return.
    fn follow<U: UniformSource + ?Sized>(
        &self,
        view: &FollowerView<'_>,
        position: &mut [f64],
        uniforms: &mut U,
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
    fn follow<U: UniformSource + ?Sized>(&self, _: &FollowerView<'_>, _: &mut [f64], _: &mut U) {}
}

/// The buffers of an MPIO run: kept between runs, a run of the same (or a
/// smaller) size allocates only its [`Outcome`] and the archive's growth.
/// [`run_schedule`] uses one workspace per thread; [`run_schedule_in`] takes
/// an explicit one. The contents never carry over: every run overwrites
/// them, so results do not depend on what ran before.
#[derive(Debug, Clone, Default)]
pub struct Workspace {
    positions: Vec<f64>,
    next_positions: Vec<f64>,
    velocities: Vec<f64>,
    objectives: Vec<f64>,
    violations: Vec<f64>,
    fresh: Vec<bool>,
    candidate: Vec<f64>,
    landmark: Vec<f64>,
    velocity_lower: Vec<f64>,
    velocity_upper: Vec<f64>,
    archive: Option<Archive>,
    ranking: Ranking,
    /// The pigeons deleted in the current round, ascending.
    doomed: Vec<usize>,
}

impl Workspace {
    /// An empty workspace (it allocates on first use).
    pub fn new() -> Self {
        Self::default()
    }
}

thread_local! {
    static WORKSPACE: RefCell<Workspace> = RefCell::new(Workspace::new());
}

/// Runs the MPIO schedule (module docs) with the given hierarchy on
/// `problem`, reporting to `observer` after the initial evaluation and after
/// every round. `optimizer` names the optimizer in errors. Buffers come from
/// a per-thread [`Workspace`] (a fresh one if that is in use, e.g. when a
/// problem or an observer itself runs MPIO).
///
/// ```
/// use loft_core::{Bounds, Budget, FnProblem, NoopObserver};
/// use loft_mpio::{engine::{run_schedule, AllLeaders}, MpioParams};
/// let p = FnProblem::new("schaffer", Bounds::uniform(1, -10.0, 10.0)?, 2, |x, f| {
///     f[0] = x[0] * x[0];
///     f[1] = (x[0] - 2.0).powi(2);
/// })?;
/// let params = MpioParams::paper().check()?;
/// let out = run_schedule("mpio", &params, &AllLeaders, &p, Budget::unlimited(), 7, &mut NoopObserver)?;
/// assert_eq!(out.evaluations.base, 780);
/// assert_eq!(out.population.len(), 20);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// # Errors
/// [`OptimizeError::Problem`] for a malformed problem,
/// [`OptimizeError::Evaluation`] for a failed evaluation, and
/// [`OptimizeError::BudgetTooSmall`] if the budget cannot pay for the initial
/// population.
pub fn run_schedule<H: Hierarchy + ?Sized>(
    optimizer: &str,
    params: &ValidMpioParams,
    hierarchy: &H,
    problem: &dyn Problem,
    budget: Budget,
    seed: u64,
    observer: &mut dyn Observer,
) -> Result<Outcome, OptimizeError> {
    WORKSPACE.with(|cell| {
        let (mut borrowed, mut own);
        let workspace: &mut Workspace = match cell.try_borrow_mut() {
            Ok(b) => {
                borrowed = b;
                &mut borrowed
            }
            // In use further up this thread's stack (a nested run).
            Err(_) => {
                own = Workspace::new();
                &mut own
            }
        };
        run_schedule_in(
            workspace, optimizer, params, hierarchy, problem, budget, seed, observer,
        )
    })
}

/// [`run_schedule`] with an explicit [`Workspace`].
///
/// # Errors
/// As [`run_schedule`].
#[allow(clippy::too_many_arguments)]
pub fn run_schedule_in<H: Hierarchy + ?Sized>(
    workspace: &mut Workspace,
    optimizer: &str,
    params: &ValidMpioParams,
    hierarchy: &H,
    problem: &dyn Problem,
    budget: Budget,
    seed: u64,
    observer: &mut dyn Observer,
) -> Result<Outcome, OptimizeError> {
    let p = params.params();
    let mut evaluator = Evaluator::new(problem)?.with_policy(p.non_finite_policy);
    let bounds = problem.bounds();
    let (d, m) = (problem.dimension(), problem.objectives());
    let constrained = problem.constraints() > 0;
    let mut n = p.population;
    if let Some(given) = budget.max_evaluations {
        if given < n as u64 {
            return Err(OptimizeError::BudgetTooSmall {
                optimizer: optimizer.to_string(),
                needed: n as u64,
                given,
            });
        }
    }
    let Workspace {
        positions,
        next_positions,
        velocities,
        objectives,
        violations,
        fresh,
        candidate,
        landmark,
        velocity_lower,
        velocity_upper,
        archive,
        ranking,
        doomed,
    } = workspace;
    // Every element of these is written before it is read (the initial
    // sampling and evaluation below, the rows built every round), so they
    // are only sized, not cleared: nothing of an earlier run is read.
    positions.resize(n * d, 0.0);
    next_positions.resize(n * d, 0.0);
    velocities.resize(n * d, 0.0);
    objectives.resize(n * m, 0.0);
    violations.resize(n, 0.0);
    // Whether a pigeon's (position, objectives) changed since it was last
    // offered to the archive. Re-offering an unchanged member of the
    // unbounded archive is a no-op (it, or a member that dominates it, is
    // still there), so only fresh first-front members are offered.
    reset(fresh, n, true);
    reset(candidate, m, 0.0);
    reset(landmark, d, 0.0);
    velocity_lower.clear();
    velocity_upper.clear();
    for j in 0..d {
        let (lo, hi) = params.velocity_limit(bounds, j);
        velocity_lower.push(lo);
        velocity_upper.push(hi);
    }
    let archive = match archive {
        Some(a) if a.dimension() == d && a.objective_count() == m && a.capacity().is_none() => {
            a.clear();
            a
        }
        slot => slot.insert(Archive::new(d, m)),
    };
    let mut rng = rng_from_seed(seed);

    // Nc = 1: initial positions and velocities ([A32]), evaluated.
    for (x, v) in positions
        .chunks_exact_mut(d)
        .zip(velocities.chunks_exact_mut(d))
    {
        sample_box(&mut rng, bounds.lower(), bounds.upper(), x);
        for ((v, &lo), &hi) in v
            .iter_mut()
            .zip(velocity_lower.iter())
            .zip(velocity_upper.iter())
        {
            *v = lo + rng.random::<f64>() * (hi - lo);
        }
    }
    for ((x, f), cv) in positions
        .chunks_exact(d)
        .zip(objectives.chunks_exact_mut(m))
        .zip(violations.iter_mut())
    {
        *cv = evaluator.evaluate_to(x, f)?;
    }
    let mut iteration = 1u64;
    observe(
        observer, iteration, &evaluator, d, m, positions, objectives, violations,
    );

    let shape = Shape {
        dimension: d,
        objectives: m,
        constrained,
        bounds,
        velocity_lower,
        velocity_upper,
    };
    while (iteration as usize) < p.max_iterations
        && !budget.is_exhausted(evaluator.counts(), iteration)
    {
        let nc = iteration as usize + 1;
        // Step 1: ranks and landmark (Eq. 18) from X^{Nc-1}. Without
        // followers among the survivors (basic MPIO) the round reads only
        // which pigeons are doomed (the ranks above `N - N_d`) and the first
        // front, so the order within the fronts before them is not needed.
        let survivors = n - p.reduction;
        let leaders = hierarchy.leaders(n);
        let exact_from = if leaders >= survivors { survivors } else { 0 };
        ranking.sort_tail(
            problem,
            &objectives[..n * m],
            &violations[..n],
            constrained,
            exact_from,
        )?;
        landmark_mean(positions, d, ranking.first_front(), landmark);
        // Step 2: archive A = ND(A ∪ S1) and the random global best X_g.
        for &i in ranking.first_front() {
            if fresh[i] {
                archive.insert(
                    &positions[i * d..(i + 1) * d],
                    &objectives[i * m..(i + 1) * m],
                    violations[i],
                );
                fresh[i] = false;
            }
        }
        let global_best = rng.random_range(0..archive.len());
        // Step 6 first: the N_d worst ranks are deleted, the others keep
        // their index order. The doomed are neither updated nor evaluated,
        // so their rows go now (the state of pigeon `i` moves to row
        // `kept(i)`, whole runs of rows at a time), and X^{Nc} is built
        // directly in its compacted rows; X^{Nc-1} (`positions`) stays
        // whole for the followers' view. Every updated pigeon writes its
        // whole row of X^{Nc} (a follower from a copy of its X^{Nc-1}), so
        // X^{Nc-1} is copied into the rows only when the budget stops the
        // round early: the pigeons left over keep their positions.
        doomed.clear();
        doomed.extend_from_slice(&ranking.order()[survivors..n]);
        doomed.sort_unstable();
        let evaluations_allowed = budget
            .remaining_evaluations(evaluator.counts())
            .unwrap_or(u64::MAX);
        if evaluations_allowed < survivors as u64 {
            copy_surviving_rows(&positions[..n * d], next_positions, d, n, doomed);
        }
        delete_rows(velocities, d, n, doomed);
        delete_rows(objectives, m, n, doomed);
        delete_rows(violations, 1, n, doomed);
        delete_rows(fresh, 1, n, doomed);
        // Steps 3-5.
        let round = Round {
            leaders,
            survivors,
            coefficients: LeaderCoefficients::at(
                nc,
                p.max_iterations,
                p.map_compass_factor,
                p.transition_factor,
            ),
            landmark,
            archive_decisions: archive.decision_matrix(),
            global_best,
            evaluations_allowed,
        };
        let rows = Rows {
            positions: &mut next_positions[..survivors * d],
            velocities: &mut velocities[..survivors * d],
            objectives: &mut objectives[..survivors * m],
            violations: &mut violations[..survivors],
            fresh: &mut fresh[..survivors],
        };
        // The round's loop compiled for the dimension when it is small (see
        // `fly_round`), for any other dimension with `D = 0`.
        macro_rules! fly_round_of_dimension {
            ($($dimension:literal)*) => {
                match d {
                    $($dimension => fly_round::<H, $dimension>(
                        p, hierarchy, &shape, &round, &ranking.rank()[..n], ranking.order(),
                        &positions[..n * d], rows, candidate, &mut evaluator, &mut rng,
                    ),)*
                    _ => fly_round::<H, 0>(
                        p, hierarchy, &shape, &round, &ranking.rank()[..n], ranking.order(),
                        &positions[..n * d], rows, candidate, &mut evaluator, &mut rng,
                    ),
                }
            };
        }
        let out_of_budget = fly_round_of_dimension!(1 2 3 4 5 6 7 8)?;
        n = survivors;
        std::mem::swap(positions, next_positions);
        iteration += 1;
        observe(
            observer,
            iteration,
            &evaluator,
            d,
            m,
            &positions[..n * d],
            &objectives[..n * m],
            &violations[..n],
        );
        if out_of_budget {
            break;
        }
    }

    // Final Pareto sort: the population and its (constrained) first front.
    ranking.sort(problem, &objectives[..n * m], &violations[..n], constrained)?;
    Ok(Outcome {
        population: Population::from_parts(
            d,
            m,
            positions[..n * d].to_vec(),
            objectives[..n * m].to_vec(),
            violations[..n].to_vec(),
        )?,
        first_front: ranking.first_front().to_vec(),
        evaluations: evaluator.counts(),
        iterations: iteration,
    })
}

/// What every update of a run needs to know of the problem.
struct Shape<'a> {
    dimension: usize,
    objectives: usize,
    /// Whether the problem has constraints (only then can a candidate be
    /// infeasible, and re-created).
    constrained: bool,
    bounds: &'a Bounds,
    velocity_lower: &'a [f64],
    velocity_upper: &'a [f64],
}

/// The constants of one round's updates (Steps 3-5).
struct Round<'a> {
    /// `L`: the pigeons of rank `<= leaders` are general leaders.
    leaders: usize,
    /// `N - N_d`: the pigeons of rank `> survivors` are doomed.
    survivors: usize,
    coefficients: LeaderCoefficients,
    /// `X_center` (Eq. 18).
    landmark: &'a [f64],
    /// The archive's decision vectors, row-major (the archive does not change
    /// during the updates).
    archive_decisions: &'a [f64],
    /// The archive index of `X_g` drawn for the round.
    global_best: usize,
    /// Base evaluations the budget still allows (`u64::MAX`: unlimited).
    evaluations_allowed: u64,
}

/// The surviving pigeons' state, compacted: row `k` belongs to the `k`-th
/// surviving pigeon in index order. On entry it holds the pigeons'
/// velocities, objectives, violations and archive flags, and the positions
/// `X^{Nc-1}` if the budget stops the round early (otherwise the positions
/// are unset); each update rewrites its row.
struct Rows<'a> {
    positions: &'a mut [f64],
    velocities: &'a mut [f64],
    objectives: &'a mut [f64],
    violations: &'a mut [f64],
    fresh: &'a mut [bool],
}

/// Steps 3-5 of one round: every surviving pigeon, in index order, is
/// updated (a leader by Eqs. 19-20, a follower by the hierarchy's rule),
/// evaluated, re-created while infeasible and retained greedily. Returns
/// whether the budget ran out before every survivor was updated (the rest
/// keep their state).
///
/// Two schedules with the same results, bit for bit:
/// - with constraints, each pigeon is updated, then evaluated, re-created
///   and retained before the next one is updated: a re-creation draws from
///   the generator between two pigeons' updates;
/// - without constraints no candidate is ever infeasible, so only the
///   updates draw, and an update reads only `X^{Nc-1}` and the round's
///   constants: all the updates run first, then all the evaluations. The
///   same draws in the same order and the same operations on the same
///   values, but neither loop waits on the other: the update loop has no
///   call in it (an evaluation is an indirect call, around which the
///   floating-point registers are saved and restored), and consecutive
///   evaluations, independent of each other, overlap in the processor
///   (measured 5–8 % faster per paper-size call, for 3 % more
///   instructions; `docs/performance.md`).
///
/// A function of its own: the engine's round loop around it keeps many
/// buffers alive, and this inner loop gets the registers to itself.
///
/// `D` is the dimension if it is known at compile time (the engine calls a
/// copy for each dimension up to 8), 0 otherwise: with a constant dimension
/// every row is a fixed-length slice, so the per-dimension loops unroll and
/// their length checks and remainder handling fold away. The operations and
/// their order are the same, and so are the results, bit for bit.
#[allow(clippy::too_many_arguments)]
#[inline(never)]
fn fly_round<H: Hierarchy + ?Sized, const D: usize>(
    p: &MpioParams,
    hierarchy: &H,
    shape: &Shape<'_>,
    round: &Round<'_>,
    ranks: &[usize],
    order: &[usize],
    previous_positions: &[f64],
    rows: Rows<'_>,
    candidate: &mut [f64],
    evaluator: &mut Evaluator<'_>,
    rng: &mut LoftRng,
) -> Result<bool, EvaluationError> {
    debug_assert!(D == 0 || D == shape.dimension);
    let d = if D == 0 { shape.dimension } else { D };
    let (m, bounds) = (shape.objectives, shape.bounds);
    let flight = Flight {
        p,
        hierarchy,
        round,
        global_best_per_pigeon: p.global_best_draw == GlobalBestDraw::PerPigeon,
        archive_len: round.archive_decisions.len() / d,
        // Every per-dimension slice cut to `d` once, for the leaders' flights.
        limits: FlightLimits {
            velocity_lower: &shape.velocity_lower[..d],
            velocity_upper: &shape.velocity_upper[..d],
            lower: &bounds.lower()[..d],
            upper: &bounds.upper()[..d],
        },
        landmark: &round.landmark[..d],
        follower_view: FollowerView {
            rank: 0,
            order,
            previous: previous_positions,
            dimension: d,
            bounds,
        },
    };
    // `X_g`: drawn once for the round, or per leader in `Flight::update`.
    let mut global_best = flight.archive_member(round.global_best);
    // The surviving pigeons in index order, `(rank, X_i^{Nc-1})`, and the
    // doomed (already deleted from the rows) left out by each loop.
    let pigeons = || ranks.iter().zip(previous_positions.chunks_exact(d));
    let mut step5 = Retention {
        p,
        bounds,
        candidate,
        evaluator,
    };
    if shape.constrained {
        let mut kept = rows
            .positions
            .chunks_exact_mut(d)
            .zip(rows.velocities.chunks_exact_mut(d))
            .zip(rows.objectives.chunks_exact_mut(m))
            .zip(rows.violations.iter_mut().zip(rows.fresh.iter_mut()));
        let mut evaluated = 0u64;
        for (&rank, previous) in pigeons() {
            if rank > round.survivors {
                continue;
            }
            if evaluated == round.evaluations_allowed {
                return Ok(true);
            }
            // As many rows as survivors: never `None`.
            let Some((((next, velocity), objectives), (violation, fresh))) = kept.next() else {
                break;
            };
            flight.update(rank, previous, next, velocity, &mut global_best, rng);
            evaluated += 1;
            step5.run(previous, next, (objectives, violation, fresh), rng)?;
        }
        return Ok(false);
    }
    // Without constraints: all the updates, then all the evaluations.
    let mut updated = 0u64;
    let mut kept = rows
        .positions
        .chunks_exact_mut(d)
        .zip(rows.velocities.chunks_exact_mut(d));
    for (&rank, previous) in pigeons() {
        if rank > round.survivors {
            continue;
        }
        if updated == round.evaluations_allowed {
            break;
        }
        let Some((next, velocity)) = kept.next() else {
            break;
        };
        flight.update(rank, previous, next, velocity, &mut global_best, rng);
        updated += 1;
    }
    let mut kept = rows
        .positions
        .chunks_exact_mut(d)
        .zip(rows.objectives.chunks_exact_mut(m))
        .zip(rows.violations.iter_mut().zip(rows.fresh.iter_mut()));
    let mut evaluated = 0u64;
    for (&rank, previous) in pigeons() {
        if rank > round.survivors {
            continue;
        }
        if evaluated == updated {
            // The budget stopped the round: is a survivor left over?
            return Ok(kept.next().is_some());
        }
        let Some(((next, objectives), (violation, fresh))) = kept.next() else {
            break;
        };
        evaluated += 1;
        step5.run(previous, next, (objectives, violation, fresh), rng)?;
    }
    Ok(false)
}

/// What every pigeon's update of a round reads (Steps 3-4).
struct Flight<'a, H: ?Sized> {
    p: &'a MpioParams,
    hierarchy: &'a H,
    round: &'a Round<'a>,
    global_best_per_pigeon: bool,
    archive_len: usize,
    limits: FlightLimits<'a>,
    /// `X_center` (Eq. 18), cut to the dimension.
    landmark: &'a [f64],
    follower_view: FollowerView<'a>,
}

impl<'a, H: Hierarchy + ?Sized> Flight<'a, H> {
    /// The decision vector of archive member `i`.
    #[inline(always)]
    fn archive_member(&self, i: usize) -> &'a [f64] {
        let d = self.landmark.len();
        &self.round.archive_decisions[i * d..(i + 1) * d]
    }

    /// Writes `X_i^{Nc}` of the pigeon of rank `rank` into `next` (from
    /// `previous`, its `X_i^{Nc-1}`) and updates its `velocity`: a general
    /// leader by Eqs. 19-20 towards `global_best` (`X_g`, redrawn here when
    /// drawn per pigeon), a follower by the hierarchy's rule.
    #[inline(always)]
    fn update(
        &self,
        rank: usize,
        previous: &[f64],
        next: &mut [f64],
        velocity: &mut [f64],
        global_best: &mut &'a [f64],
        rng: &mut LoftRng,
    ) {
        if rank > self.round.leaders {
            // A follower learns some coordinates and keeps the others.
            copy_row(next, previous);
            follow(self.hierarchy, &self.follower_view, rank, next, rng);
            return;
        }
        if self.global_best_per_pigeon {
            *global_best = self.archive_member(rng.random_range(0..self.archive_len));
        }
        let coefficients = &self.round.coefficients;
        // Eqs. 19-20: velocity, its clamp, the clamped position.
        let pulls = [
            Pull {
                target: global_best,
                weight: coefficients.global_best_weight,
            },
            Pull {
                target: self.landmark,
                weight: coefficients.landmark_weight,
            },
        ];
        if self.p.random_draws == RandomDraws::PerPigeon {
            fly_leader(
                velocity,
                previous,
                coefficients.decay,
                &pulls,
                rng,
                &self.limits,
                next,
            );
        } else {
            update_velocity(
                velocity,
                previous,
                coefficients.decay,
                &pulls,
                self.p.random_draws,
                rng,
            );
            clamp_velocity(
                velocity,
                self.limits.velocity_lower,
                self.limits.velocity_upper,
            );
            advance_position(previous, velocity, self.follower_view.bounds, next);
        }
    }
}

/// Step 5 (seed §5 Step 7) of a round: what the evaluations and the
/// greedy retention use.
struct Retention<'r, 'e> {
    p: &'r MpioParams,
    bounds: &'r Bounds,
    /// The candidate's objective values.
    candidate: &'r mut [f64],
    evaluator: &'r mut Evaluator<'e>,
}

impl Retention<'_, '_> {
    /// Evaluates the updated pigeon `next`, re-creates it while infeasible,
    /// and keeps the new state or, by greedy retention, the old one
    /// (`previous` and `(objectives, violation, archive flag)`, rows of the
    /// compacted buffers).
    #[inline(always)]
    fn run(
        &mut self,
        previous: &[f64],
        next: &mut [f64],
        (old_objectives, old_violation, fresh): (&mut [f64], &mut f64, &mut bool),
        rng: &mut LoftRng,
    ) -> Result<(), EvaluationError> {
        let (candidate, bounds) = (&mut *self.candidate, self.bounds);
        let mut violation = self.evaluator.evaluate_to(next, candidate)?;
        // (A feasible candidate is never re-created: skip the call.)
        if violation > 0.0 {
            let evaluator = &mut *self.evaluator;
            violation = recreate_while_infeasible(
                next,
                candidate,
                violation,
                self.p.recreation_limit,
                |x| sample_box(rng, bounds.lower(), bounds.upper(), x),
                |x, f| evaluator.evaluate_recreation_to(x, f),
            )?
            .0;
        }
        if keeps_old_state(old_objectives, *old_violation, candidate, violation) {
            copy_row(next, previous);
        } else {
            copy_short_row(old_objectives, candidate);
            *old_violation = violation;
            *fresh = true;
        }
        Ok(())
    }
}

/// A follower's update by the hierarchy's rule, out of the leaders' way:
/// in the modified MPIO most pigeons are leaders (`p1 = 0.9` in Table 2),
/// and keeping the call out of line leaves the registers of the update loop
/// to the leaders' path.
#[cold]
#[inline(never)]
fn follow<H: Hierarchy + ?Sized>(
    hierarchy: &H,
    view: &FollowerView<'_>,
    rank: usize,
    position: &mut [f64],
    rng: &mut LoftRng,
) {
    hierarchy.follow(&FollowerView { rank, ..*view }, position, rng);
}

/// A uniform random point of the box `[lower, upper]` into `x`: exactly
/// [`Bounds::sample_into`] (per variable one draw `u`, then
/// `lower + u · (upper - lower)`), with the bounds iterated instead of
/// indexed.
#[inline]
fn sample_box(rng: &mut LoftRng, lower: &[f64], upper: &[f64], x: &mut [f64]) {
    for ((v, &lo), &hi) in x.iter_mut().zip(lower).zip(upper) {
        let u: f64 = rng.random();
        *v = lo + u * (hi - lo);
    }
}

/// Writes the rows of the row-major `source` (`rows` rows of `width`) that
/// are not in `doomed` (ascending, distinct) into the first rows of
/// `destination`, in order: one copy per run of surviving rows.
fn copy_surviving_rows<T: Copy>(
    source: &[T],
    destination: &mut [T],
    width: usize,
    rows: usize,
    doomed: &[usize],
) {
    let mut from = 0;
    let mut to = 0;
    for &end in doomed.iter().chain(std::iter::once(&rows)) {
        let len = (end - from) * width;
        destination[to..to + len].copy_from_slice(&source[from * width..end * width]);
        to += len;
        from = end + 1;
    }
}

/// Deletes the rows `doomed` (ascending, distinct, all `< rows`) of the
/// row-major `buffer` of `rows` rows of `width`: the other rows move up, in
/// order, one move per run of surviving rows.
fn delete_rows<T: Copy>(buffer: &mut [T], width: usize, rows: usize, doomed: &[usize]) {
    for (k, &row) in doomed.iter().enumerate() {
        let end = doomed.get(k + 1).map_or(rows, |&next| next);
        // The rows between the k-th and the next doomed row move up by k + 1.
        buffer.copy_within((row + 1) * width..end * width, (row - k) * width);
    }
}

/// `destination.copy_from_slice(source)` with two values (two objectives,
/// the common case) written out: a `memcpy` call costs more than the copy.
///
/// # Panics
/// If the lengths differ.
#[inline(always)]
fn copy_short_row(destination: &mut [f64], source: &[f64]) {
    if let ([d0, d1], [s0, s1]) = (&mut *destination, source) {
        (*d0, *d1) = (*s0, *s1);
    } else {
        destination.copy_from_slice(source);
    }
}

/// `buffer` with exactly `len` copies of `value` (keeping its capacity).
fn reset<T: Clone>(buffer: &mut Vec<T>, len: usize, value: T) {
    buffer.clear();
    buffer.resize(len, value);
}

#[allow(clippy::too_many_arguments)]
fn observe(
    observer: &mut dyn Observer,
    iteration: u64,
    evaluator: &Evaluator<'_>,
    dimension: usize,
    objectives: usize,
    decisions: &[f64],
    objective_values: &[f64],
    violations: &[f64],
) {
    observer.observe(&IterationView {
        iteration,
        evaluations: evaluator.counts(),
        dimension,
        objectives,
        decisions,
        objective_values,
        violations,
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::operators::LeaderCoefficients;
    use proptest::prelude::*;
    use rand::Rng;

    proptest! {
        /// Deleting rows by runs and copying the surviving rows by runs both
        /// equal the plain filter of the rows (any set of doomed rows,
        /// including none, all, the first, the last and neighbours).
        #[test]
        fn run_wise_deletion_equals_the_row_filter(
            rows in 0usize..12,
            width in 1usize..4,
            doomed_mask in proptest::collection::vec(any::<bool>(), 12),
        ) {
            let doomed: Vec<usize> = (0..rows).filter(|&r| doomed_mask[r]).collect();
            let source: Vec<u32> = (0..(rows * width) as u32).collect();
            let expected: Vec<u32> = source
                .chunks_exact(width)
                .enumerate()
                .filter(|(r, _)| !doomed.contains(r))
                .flat_map(|(_, row)| row.iter().copied())
                .collect();
            let mut in_place = source.clone();
            delete_rows(&mut in_place, width, rows, &doomed);
            prop_assert_eq!(&in_place[..expected.len()], &expected[..]);
            let mut copied = vec![u32::MAX; source.len()];
            copy_surviving_rows(&source, &mut copied, width, rows, &doomed);
            prop_assert_eq!(&copied[..expected.len()], &expected[..]);
            // Nothing beyond the survivors is written.
            prop_assert!(copied[expected.len()..].iter().all(|&v| v == u32::MAX));
        }
    }

    /// A follower rule that draws (so that a follower's place in the draw
    /// sequence matters): the coordinate `rand · D` of the teacher of rank 1.
    struct CopyFromBest;

    impl Hierarchy for CopyFromBest {
        fn leaders(&self, population: usize) -> usize {
            population * 2 / 3
        }

        fn follow<U: UniformSource + ?Sized>(
            &self,
            view: &FollowerView<'_>,
            position: &mut [f64],
            uniforms: &mut U,
        ) {
            let j = ((uniforms.next_uniform() * view.dimension as f64) as usize)
                .min(view.dimension - 1);
            position[j] = view.position_of_rank(1)[j];
        }
    }

    /// One round's setting (besides the dimension `D`).
    #[derive(Debug, Clone, Copy)]
    struct Case {
        dimension: usize,
        draws: RandomDraws,
        per_pigeon_best: bool,
        /// Whether the problem has a constraint (and some candidates are
        /// re-created).
        constrained_problem: bool,
        /// Whether the round runs the interleaved schedule (the one for
        /// constrained problems; valid for any problem).
        interleaved: bool,
        evaluations_allowed: u64,
    }

    /// Runs one round of `fly_round::<_, D>` on a fixed random state of 12
    /// pigeons and returns everything it wrote: the rows, whether the budget
    /// stopped it, the generator's next draw and the evaluation counts. The
    /// position rows are NaN on entry unless the budget stops the round
    /// early (as the engine leaves them), so reading one would show.
    fn one_round<const D: usize>(case: Case) -> RoundWrites {
        let d = case.dimension;
        let objectives_of = |x: &[f64], f: &mut [f64]| {
            f[0] = x[0];
            f[1] = x.iter().skip(1).sum::<f64>() + 1.0 - x[0];
        };
        let problem: Box<dyn Problem> = if case.constrained_problem {
            Box::new(
                loft_core::FnProblemWithConstraints::new(
                    "disc",
                    Bounds::unit(d).expect("d >= 1"),
                    2,
                    1,
                    move |x, f, g| {
                        objectives_of(x, f);
                        // Infeasible outside a disc around the centre.
                        g[0] = x.iter().map(|v| (v - 0.5) * (v - 0.5)).sum::<f64>() - 0.2;
                    },
                )
                .expect("a valid problem"),
            )
        } else {
            Box::new(
                loft_core::FnProblem::new(
                    "plane",
                    Bounds::unit(d).expect("d >= 1"),
                    2,
                    objectives_of,
                )
                .expect("a valid problem"),
            )
        };
        let mut params = MpioParams::paper();
        params.random_draws = case.draws;
        if case.per_pigeon_best {
            params.global_best_draw = GlobalBestDraw::PerPigeon;
        }
        let checked = params.check().expect("valid");
        let p = checked.params();
        let n = 12;
        let mut rng = rng_from_seed(99);
        let mut fill = |len: usize, scale: f64| -> Vec<f64> {
            (0..len).map(|_| scale * rng.random::<f64>()).collect()
        };
        let previous = fill(n * d, 1.0);
        let mut velocities = fill(n * d, 0.05);
        let mut objectives = fill(n * 2, 1.0);
        let mut violations: Vec<f64> = fill(n, 1.0)
            .into_iter()
            .map(|v| {
                if v < 0.5 || !case.constrained_problem {
                    0.0
                } else {
                    v
                }
            })
            .collect();
        let archive = fill(4 * d, 1.0);
        let landmark = fill(d, 1.0);
        // Ranks: a fixed permutation; the two worst are doomed.
        let ranks: Vec<usize> = (0..n).map(|i| (i * 5) % n + 1).collect();
        let mut order = vec![0; n];
        for (i, &r) in ranks.iter().enumerate() {
            order[r - 1] = i;
        }
        let survivors = n - 2;
        let doomed: Vec<usize> = {
            let mut v: Vec<usize> = order[survivors..].to_vec();
            v.sort_unstable();
            v
        };
        let mut next = vec![f64::NAN; survivors * d];
        if case.evaluations_allowed < survivors as u64 {
            copy_surviving_rows(&previous, &mut next, d, n, &doomed);
        }
        delete_rows(&mut velocities, d, n, &doomed);
        delete_rows(&mut objectives, 2, n, &doomed);
        delete_rows(&mut violations, 1, n, &doomed);
        let mut fresh = vec![false; survivors];
        let (velocity_lower, velocity_upper): (Vec<f64>, Vec<f64>) = (0..d)
            .map(|j| checked.velocity_limit(problem.bounds(), j))
            .unzip();
        let shape = Shape {
            dimension: d,
            objectives: 2,
            constrained: case.interleaved,
            bounds: problem.bounds(),
            velocity_lower: &velocity_lower,
            velocity_upper: &velocity_upper,
        };
        let hierarchy = CopyFromBest;
        let round = Round {
            leaders: hierarchy.leaders(n),
            survivors,
            coefficients: LeaderCoefficients::at(3, 20, 0.3, 3.0),
            landmark: &landmark,
            archive_decisions: &archive,
            global_best: 2,
            evaluations_allowed: case.evaluations_allowed,
        };
        let mut evaluator = Evaluator::new(&*problem).expect("valid");
        let mut candidate = vec![0.0; 2];
        let out_of_budget = fly_round::<_, D>(
            p,
            &hierarchy,
            &shape,
            &round,
            &ranks,
            &order,
            &previous,
            Rows {
                positions: &mut next,
                velocities: &mut velocities[..survivors * d],
                objectives: &mut objectives[..survivors * 2],
                violations: &mut violations[..survivors],
                fresh: &mut fresh,
            },
            &mut candidate,
            &mut evaluator,
            &mut rng,
        )
        .expect("evaluations succeed");
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect();
        RoundWrites {
            positions: bits(&next),
            velocities: bits(&velocities[..survivors * d]),
            objectives: bits(&objectives[..survivors * 2]),
            violations: bits(&violations[..survivors]),
            fresh,
            out_of_budget,
            next_draw: rng.random(),
            counts: evaluator.counts(),
        }
    }

    /// What one round wrote, floating-point values as bit patterns.
    #[derive(Debug, PartialEq)]
    struct RoundWrites {
        positions: Vec<u64>,
        velocities: Vec<u64>,
        objectives: Vec<u64>,
        violations: Vec<u64>,
        fresh: Vec<bool>,
        out_of_budget: bool,
        next_draw: u64,
        counts: loft_core::EvaluationCounts,
    }

    /// The round compiled for a constant dimension equals the generic one,
    /// bit for bit and draw for draw, whatever the draw options (leaders,
    /// followers, re-creations and retention all happen in the round), with
    /// and without a budget stop.
    #[test]
    fn dimension_specialised_rounds_equal_the_generic_round() {
        for case in interleaved_cases(true, &[u64::MAX, 10, 6]) {
            let generic = one_round::<0>(case);
            assert_eq!(generic.counts.base, case.evaluations_allowed.min(10));
            assert_eq!(generic.out_of_budget, case.evaluations_allowed < 10);
            assert!(
                generic.counts.recreations > 0,
                "the round re-creates some pigeons"
            );
            assert!(
                generic.fresh.iter().any(|&f| f) && generic.fresh.iter().any(|&f| !f),
                "some pigeons move, some are not"
            );
            assert_eq!(one_round::<5>(case), generic);
            let one = Case {
                dimension: 1,
                ..case
            };
            assert_eq!(one_round::<1>(one), one_round::<0>(one));
        }
    }

    /// For a problem without constraints the two-pass schedule (all
    /// updates, then all evaluations) writes exactly what the interleaved
    /// one does, draw for draw, with and without a budget stop; and no
    /// position is read before it is written.
    #[test]
    fn the_two_pass_round_equals_the_interleaved_round() {
        for case in interleaved_cases(false, &[u64::MAX, 10, 6, 0]) {
            let interleaved = one_round::<5>(case);
            assert_eq!(interleaved.counts.base, case.evaluations_allowed.min(10));
            assert_eq!(interleaved.counts.recreations, 0);
            assert!(interleaved
                .positions
                .iter()
                .all(|&x| !f64::from_bits(x).is_nan()));
            let two_pass = Case {
                interleaved: false,
                ..case
            };
            assert_eq!(one_round::<5>(two_pass), interleaved);
            assert_eq!(one_round::<0>(two_pass), interleaved);
        }
    }

    /// Interleaved rounds of dimension 5 for every draw option and each of
    /// the `budgets`.
    fn interleaved_cases(constrained_problem: bool, budgets: &[u64]) -> Vec<Case> {
        let mut cases = Vec::new();
        for draws in [RandomDraws::PerPigeon, RandomDraws::PerDimension] {
            for per_pigeon_best in [false, true] {
                for &evaluations_allowed in budgets {
                    cases.push(Case {
                        dimension: 5,
                        draws,
                        per_pigeon_best,
                        constrained_problem,
                        interleaved: true,
                        evaluations_allowed,
                    });
                }
            }
        }
        cases
    }

    #[test]
    fn short_row_copy_takes_every_length() {
        for len in 0..6 {
            let source: Vec<f64> = (0..len).map(f64::from).collect();
            let mut destination = vec![-1.0; len as usize];
            copy_short_row(&mut destination, &source);
            assert_eq!(destination, source);
        }
    }
}
