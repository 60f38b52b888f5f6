//! The modified MPIO as a [`loft_core::Solver`].

use loft_core::{
    Context, NonFinitePolicy, OptimizeError, PopulationRef, Problem, Schedule, Solver, Step,
};
use loft_mpio::engine::{self, MpioState};

use crate::error::HmpioError;
use crate::hyperparams::{ModifiedMpioParams, ValidModifiedMpioParams};

/// The modified multi-objective pigeon-inspired optimization with
/// hierarchical learning (Qiu & Duan, seed §4; spec §3).
///
/// Every round (`Nc = 2..=Nc_max`) the flock is ranked by the Pareto sorting
/// scheme (non-dominated sort, constrained when the problem has constraints,
/// then crowding distance); the pigeons of rank `<= ceil(p1 N)` are general
/// leaders and fly by Eqs. 19–20 towards a random archive member `X_g` and
/// the first-front mean `X_center` (Eq. 18); the others are ordinary
/// followers and copy, `s_l` times, one coordinate of a pigeon of a better
/// rank plus a learning error (Eq. 21); every updated pigeon is evaluated,
/// re-created while infeasible (up to `K_recreate` times, counted
/// separately), and keeps its old position if that constrained-dominates the
/// new one; then the `N_d` worst ranks are deleted. The schedule, the random
/// draws and the budget rules are those of [`loft_mpio::engine`].
///
/// ```
/// use loft_core::{Bounds, Budget, FnProblem, NoopObserver, Optimizer};
/// use loft_hmpio::{ModifiedMpio, ModifiedMpioParams};
/// let zdt1 = FnProblem::new("zdt1-5", Bounds::unit(5)?, 2, |x, f| {
///     let g = 1.0 + 9.0 * x[1..].iter().sum::<f64>() / 4.0;
///     f[0] = x[0];
///     f[1] = g * (1.0 - (x[0] / g).sqrt());
/// })?;
/// let hmpio = ModifiedMpio::new(ModifiedMpioParams::paper())?;
/// let out = hmpio.run(&zdt1, Budget::unlimited(), 7, &mut NoopObserver)?;
/// assert_eq!((out.evaluations.base, out.population.len(), out.iterations), (780, 20, 19));
/// assert!(!out.first_front.is_empty());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ModifiedMpio {
    params: ValidModifiedMpioParams,
}

impl ModifiedMpio {
    /// The modified MPIO with checked parameters.
    ///
    /// # Errors
    /// As [`ModifiedMpioParams::check`].
    pub fn new(params: ModifiedMpioParams) -> Result<Self, HmpioError> {
        Ok(Self {
            params: params.check()?,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &ValidModifiedMpioParams {
        &self.params
    }
}

impl Solver for ModifiedMpio {
    type State = MpioState;

    fn name(&self) -> &str {
        "hmpio"
    }

    fn non_finite_policy(&self) -> NonFinitePolicy {
        self.params.shared().params().non_finite_policy
    }

    fn initial_evaluations(&self, _: &dyn Problem) -> u64 {
        self.params.shared().params().population as u64
    }

    fn schedule(&self, _: &dyn Problem) -> Option<Schedule> {
        Some(engine::schedule(
            self.params.shared(),
            "size it with `ModifiedMpioParams::for_budget(evaluations, final_population)`",
        ))
    }

    fn init(&self, ctx: &mut Context<'_>) -> Result<MpioState, OptimizeError> {
        engine::initial(self.params.shared(), ctx)
    }

    fn step(&self, state: &mut MpioState, ctx: &mut Context<'_>) -> Result<Step, OptimizeError> {
        engine::round(self.params.shared(), self.params.learning(), state, ctx)
    }

    fn population<'s>(&self, state: &'s MpioState) -> PopulationRef<'s> {
        state.population()
    }
}
