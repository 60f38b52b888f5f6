//! Frozen swarm states for the decision-snapshot experiment: build each UAV's decision
//! problem at a chosen time of a reference flight and let every algorithm solve that
//! same problem many times.

use serde::{Deserialize, Serialize};

use crate::decision::DecisionProblem;
use crate::error::FlockError;
use crate::flight::Flight;
use crate::model::UavState;
use crate::scenario::Scenario;

/// The swarm's states at one time.
///
/// ```
/// use loft_flock::{Scenario, SwarmSnapshot};
/// let scenario = Scenario::paper();
/// let snapshot = SwarmSnapshot::initial(&scenario);
/// let problem = snapshot.decision_problem(&scenario, 4)?;
/// assert_eq!(problem.uav(), 4);
/// assert_eq!(problem.neighbours(), &[0, 1, 2, 3]);
/// # Ok::<(), loft_flock::FlockError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SwarmSnapshot {
    /// Control step of the flight it was taken from (0 for a scenario's start).
    pub step: usize,
    /// Time (s).
    pub t: f64,
    /// Every UAV's state.
    pub states: Vec<UavState>,
}

impl SwarmSnapshot {
    /// A snapshot of arbitrary states.
    pub fn new(step: usize, t: f64, states: Vec<UavState>) -> Self {
        Self { step, t, states }
    }

    /// The scenario's initial states (`t = 0`).
    pub fn initial(scenario: &Scenario) -> Self {
        Self::new(0, 0.0, scenario.uavs.clone())
    }

    /// The swarm of `flight` at sample `step` (`0..=flight.steps`; `steps` is the
    /// final state).
    ///
    /// # Errors
    /// [`FlockError::StepOutOfRange`].
    pub fn from_flight(flight: &Flight, step: usize) -> Result<Self, FlockError> {
        let states = flight.states_at(step).ok_or(FlockError::StepOutOfRange {
            step,
            steps: flight.steps,
        })?;
        Ok(Self::new(step, flight.time(step), states))
    }

    /// UAV `uav`'s decision problem for this swarm state under `scenario`'s parameters
    /// (owning: it does not borrow the snapshot or the scenario).
    ///
    /// # Errors
    /// [`FlockError::UavOutOfRange`], [`FlockError::Scenario`] for invalid parameters,
    /// [`FlockError::NonFiniteState`].
    pub fn decision_problem(
        &self,
        scenario: &Scenario,
        uav: usize,
    ) -> Result<DecisionProblem, FlockError> {
        DecisionProblem::new(scenario, &self.states, uav, self.t)
    }

    /// Every UAV's decision problem.
    ///
    /// # Errors
    /// As [`SwarmSnapshot::decision_problem`].
    pub fn decision_problems(
        &self,
        scenario: &Scenario,
    ) -> Result<Vec<DecisionProblem>, FlockError> {
        scenario.validate_parameters()?;
        (0..self.states.len())
            .map(|uav| DecisionProblem::build(scenario, &self.states, uav, self.t))
            .collect()
    }
}

impl Flight {
    /// The swarm frozen at sample `step` (`0..=steps`), for the decision-snapshot
    /// experiment.
    ///
    /// # Errors
    /// [`FlockError::StepOutOfRange`].
    pub fn snapshot(&self, step: usize) -> Result<SwarmSnapshot, FlockError> {
        SwarmSnapshot::from_flight(self, step)
    }
}
