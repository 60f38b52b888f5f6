//! Basic MPIO as a [`loft_core::Optimizer`].

use loft_core::{
    Context, NonFinitePolicy, OptimizeError, PopulationRef, Problem, Schedule, Solver, Step,
};

use crate::engine::{self, AllLeaders, MpioState};
use crate::error::MpioError;
use crate::hyperparams::{MpioParams, ValidMpioParams};

/// Basic multi-objective pigeon-inspired optimization (Qiu & Duan 2015, the
/// seed's reference \[21\]) — **a reconstruction** (\[A30\]).
///
/// The 2015 paper could not be obtained. From the seed, which presents the
/// modified MPIO as basic MPIO plus hierarchical learning and lists one
/// "Modified MPIO/MPIO" parameter set in Table 2, basic MPIO is read as the
/// modified MPIO with `p1 = 1`: every pigeon is a general leader and flies by
/// Eqs. 19–20 (map-and-compass and landmark blended by `ℓ(Nc)`), with the
/// Pareto sorting scheme, the landmark of Eq. 18, the external archive and
/// random global best (Step 2), greedy retention, re-creation of infeasible
/// pigeons and the `N_d` population reduction all carried over (see
/// [`engine`](crate::engine) for the schedule). There is no Eq. 21 step.
///
/// ```
/// use loft_core::{Bounds, Budget, FnProblem, NoopObserver, Optimizer};
/// use loft_mpio::{BasicMpio, MpioParams};
/// let p = FnProblem::new("schaffer", Bounds::uniform(1, -10.0, 10.0)?, 2, |x, f| {
///     f[0] = x[0] * x[0];
///     f[1] = (x[0] - 2.0).powi(2);
/// })?;
/// let mpio = BasicMpio::new(MpioParams::paper())?;
/// let out = mpio.run(&p, Budget::unlimited(), 42, &mut NoopObserver)?;
/// assert_eq!((out.evaluations.base, out.population.len(), out.iterations), (780, 20, 19));
/// // The Pareto set of Schaffer N.1 is [0, 2].
/// for x in out.front().decision_matrix() {
///     assert!((-0.1..=2.1).contains(x));
/// }
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct BasicMpio {
    params: ValidMpioParams,
}

impl BasicMpio {
    /// Basic MPIO with checked parameters.
    ///
    /// # Errors
    /// As [`MpioParams::check`].
    pub fn new(params: MpioParams) -> Result<Self, MpioError> {
        Ok(Self {
            params: params.check()?,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &ValidMpioParams {
        &self.params
    }
}

impl Solver for BasicMpio {
    type State = MpioState;

    fn name(&self) -> &str {
        "mpio"
    }

    fn non_finite_policy(&self) -> NonFinitePolicy {
        self.params.params().non_finite_policy
    }

    fn initial_evaluations(&self, _: &dyn Problem) -> u64 {
        self.params.params().population as u64
    }

    fn schedule(&self, _: &dyn Problem) -> Option<Schedule> {
        Some(engine::schedule(
            &self.params,
            "size it with `MpioParams::for_budget(evaluations, final_population)`",
        ))
    }

    fn init(&self, ctx: &mut Context<'_>) -> Result<MpioState, OptimizeError> {
        engine::initial(&self.params, ctx)
    }

    fn step(&self, state: &mut MpioState, ctx: &mut Context<'_>) -> Result<Step, OptimizeError> {
        engine::round(&self.params, &AllLeaders, state, ctx)
    }

    fn population<'s>(&self, state: &'s MpioState) -> PopulationRef<'s> {
        state.population()
    }
}
