//! The per-UAV decision problem of §4.4–4.5 (paper Eqs. 12–17): UAV `i` at time `t`
//! chooses its weight vector `w_i ∈ [0, 1]^n` by minimising `(Cost1, Cost2)` of its
//! one-step prediction subject to `Cost3 = Cost4 = 0`.

use loft_core::{Bounds, Evaluation, EvaluationError, Problem, ProblemError};
use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use crate::error::FlockError;
use crate::flocking::neighbour_set;
use crate::limits::{MAX_ANGLE, MAX_SPEED, MAX_STATE_COORDINATE};
use crate::model::UavState;
use crate::perception::{perceive, Obstacle, Perception};
use crate::prediction::{Horizontal, Predictor};
use crate::scenario::Scenario;
use crate::settings::{NeighbourPrediction, ObjectiveParams, WeightLayout};

/// The four criteria of one candidate (Eqs. 12–15) and its graded violation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DecisionCosts {
    /// `Cost1` (Eq. 12): progress `-P̂·ê` if obstacles are detected at `t`, else the
    /// alignment `|ve_1 - x̂̇| + |ve_2 - ŷ̇|`.
    pub cost1: f64,
    /// `Cost2` (Eq. 13): `Σ_{j ∈ N_i} f1 |R_desire - d̂^{ij}| + f2 (|x̂̇^j - x̂̇^i| + |ŷ̇^j - ŷ̇^i|)`.
    pub cost2: f64,
    /// `Cost3` (Eq. 14): 1 if the predicted position is within `R2_lim` of an obstacle's
    /// surface (any obstacle, below its height), else 0.
    pub cost3: f64,
    /// `Cost4` (Eq. 15): 1 if the predicted position is within `R1_lim` of another UAV's
    /// predicted position, else 0.
    pub cost4: f64,
    /// Graded violation `CV = Σ_obstacles (1 + (R2_lim - d̂_o)/R2_lim) + Σ_UAVs (1 + (R1_lim - d̂)/R1_lim)`
    /// over the violated pairs; 0 exactly when `Cost3 = Cost4 = 0`.
    pub cv: f64,
}

impl DecisionCosts {
    /// Whether both hard criteria hold (Eq. 17).
    pub fn is_feasible(&self) -> bool {
        self.cv == 0.0
    }
}

/// UAV `i`'s decision problem at time `t` (§4.4–4.5), a [`loft_core::Problem`]:
///
/// * decision `w ∈ [0, 1]^dimension` in the scenario's [`WeightLayout`] (the paper's:
///   `n` components, component `i` = `w_i^i`, component `j` = `w_i^j`);
/// * two objectives `(Cost1, Cost2)` of the one-step prediction of UAV `i` under `w`;
/// * one constraint `g = CV >= 0` (so `Σ max(0, g) = CV`; feasible iff
///   `Cost3 = Cost4 = 0`).
///
/// The perception (`A_o`, `θ_m`), the neighbour set `N_i` and the neighbours'
/// extrapolations are computed once, when the problem is built; an evaluation only
/// integrates UAV `i`'s horizontal state (≈ 1 µs, no allocation).
///
/// ```
/// use loft_core::{Evaluation, Problem};
/// use loft_flock::{DecisionProblem, Scenario};
/// let scenario = Scenario::paper();
/// let problem = DecisionProblem::new(&scenario, &scenario.uavs, 0, 0.0)?;
/// assert_eq!(problem.dimension(), 5);
/// let mut out = Evaluation::for_problem(&problem);
/// problem.evaluate(&[1.0; 5], &mut out)?;
/// let costs = problem.costs(&[1.0; 5])?;
/// assert_eq!(out.objectives(), &[costs.cost1, costs.cost2]);
/// // Obstacle 1 is detected from the start, so Cost1 is the (negated) progress.
/// assert!(costs.cost1 < 0.0);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone)]
pub struct DecisionProblem {
    name: String,
    uav: usize,
    time: f64,
    uavs: usize,
    layout: WeightLayout,
    bounds: Bounds,
    own: UavState,
    perception: Perception,
    neighbours: Vec<usize>,
    self_component: usize,
    predictor: Predictor,
    // Objective and constraint data.
    progress_axis: Vector2<f64>,
    obstacles_detected: bool,
    ve: [f64; 2],
    r_desire: f64,
    objectives: ObjectiveParams,
    r1_lim: f64,
    r2_lim: f64,
    /// Divisor of the obstacle term of CV: `R2_lim`, or 1 when `R2_lim = 0` (a zero
    /// margin is graded per metre of penetration instead).
    r2_scale: f64,
    obstacles: Vec<Obstacle>,
    /// Predicted horizontal positions at `t + ts` of every other UAV (for Cost4).
    others_end: Vec<[f64; 2]>,
}

/// The predicted state of a candidate and its criteria.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Prediction {
    /// UAV `i`'s state at `t + ts` under the candidate.
    pub state: UavState,
    /// Its criteria.
    pub costs: DecisionCosts,
}

impl DecisionProblem {
    /// UAV `uav`'s decision problem for the swarm state `states` at time `time`
    /// (`time` is only recorded). The scenario's parameters are validated; its UAV
    /// list is not used (the swarm is `states`).
    ///
    /// # Errors
    /// [`FlockError::Scenario`] for invalid parameters, [`FlockError::UavOutOfRange`],
    /// [`FlockError::NonFiniteState`] or [`FlockError::StateOutOfRange`] (a state
    /// beyond [`crate::limits`]); [`FlockError::Problem`] if the decision bounds
    /// cannot be built (never for a swarm of at least one UAV).
    pub fn new(
        scenario: &Scenario,
        states: &[UavState],
        uav: usize,
        time: f64,
    ) -> Result<Self, FlockError> {
        scenario.validate_parameters()?;
        Self::build(scenario, states, uav, time)
    }

    /// As [`DecisionProblem::new`] without re-validating the parameters (the
    /// simulator validates once per flight).
    pub(crate) fn build(
        scenario: &Scenario,
        states: &[UavState],
        uav: usize,
        time: f64,
    ) -> Result<Self, FlockError> {
        if uav >= states.len() {
            return Err(FlockError::UavOutOfRange {
                uav,
                uavs: states.len(),
            });
        }
        for (j, s) in states.iter().enumerate() {
            check_state(j, s)?;
        }
        let own = states[uav];
        let flocking = &scenario.flocking;
        let neighbours = neighbour_set(states, uav, flocking.r1_comm);
        let perception = perceive(&own, &scenario.obstacles, &scenario.avoidance, flocking);
        let layout = scenario.simulation.weight_layout;
        let (dimension, self_component) = match layout {
            WeightLayout::Paper => (states.len(), uav),
            WeightLayout::Compact => (1 + neighbours.len(), 0),
        };
        let neighbour_terms: Vec<(usize, UavState)> = neighbours
            .iter()
            .enumerate()
            .map(|(k, &j)| {
                let component = match layout {
                    WeightLayout::Paper => j,
                    WeightLayout::Compact => 1 + k,
                };
                (component, states[j])
            })
            .collect();
        let predictor = Predictor::new(
            &scenario.simulation,
            &scenario.model,
            flocking,
            &scenario.control,
            own,
            self_component,
            &neighbour_terms,
            perception.theta_m,
        );
        let ts = scenario.simulation.ts;
        let others_end = states
            .iter()
            .enumerate()
            .filter(|&(j, _)| j != uav)
            .map(|(_, s)| match scenario.simulation.neighbour_prediction {
                NeighbourPrediction::ConstantVelocity => {
                    let v = s.horizontal_velocity();
                    [s.x + v.x * ts, s.y + v.y * ts]
                }
                NeighbourPrediction::Frozen => [s.x, s.y],
            })
            .collect();
        // `dimension >= 1` (the UAV itself), so the unit box always exists; the
        // error is kept typed rather than assumed away.
        let bounds =
            Bounds::unit(dimension).map_err(|source| FlockError::Problem { uav, source })?;
        Ok(Self {
            name: format!("uav{uav}-decision"),
            uav,
            time,
            uavs: states.len(),
            layout,
            bounds,
            own,
            obstacles_detected: !perception.detected.is_empty(),
            perception,
            neighbours,
            self_component,
            predictor,
            progress_axis: flocking.expected_direction(),
            ve: [flocking.ve[0], flocking.ve[1]],
            r_desire: flocking.r_desire,
            objectives: scenario.objectives,
            r1_lim: flocking.r1_lim,
            r2_lim: scenario.avoidance.r2_lim,
            r2_scale: if scenario.avoidance.r2_lim > 0.0 {
                scenario.avoidance.r2_lim
            } else {
                1.0
            },
            obstacles: scenario.obstacles.clone(),
            others_end,
        })
    }

    /// The deciding UAV (0-based).
    pub fn uav(&self) -> usize {
        self.uav
    }

    /// The decision time `t` (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The deciding UAV's state at `t`.
    pub fn own_state(&self) -> &UavState {
        &self.own
    }

    /// What the UAV perceives at `t` (held for the period).
    pub fn perception(&self) -> &Perception {
        &self.perception
    }

    /// `N_i` (0-based UAV indices, ascending).
    pub fn neighbours(&self) -> &[usize] {
        &self.neighbours
    }

    /// The decision-vector layout.
    pub fn layout(&self) -> WeightLayout {
        self.layout
    }

    /// Index of `w_i^i` in the decision vector.
    pub fn self_component(&self) -> usize {
        self.self_component
    }

    /// `w` in the paper's layout (`n` components). In the compact layout the
    /// components of UAVs outside `N_i` (which have no effect) are 0.
    ///
    /// # Errors
    /// [`FlockError::DimensionMismatch`].
    pub fn paper_weights(&self, w: &[f64]) -> Result<Vec<f64>, FlockError> {
        self.check(w)?;
        Ok(match self.layout {
            WeightLayout::Paper => w.to_vec(),
            WeightLayout::Compact => {
                let mut full = vec![0.0; self.uavs];
                full[self.uav] = w[0];
                for (k, &j) in self.neighbours.iter().enumerate() {
                    full[j] = w[1 + k];
                }
                full
            }
        })
    }

    /// The predicted state at `t + ts` and the criteria of candidate `w`.
    ///
    /// # Errors
    /// [`FlockError::DimensionMismatch`].
    pub fn predict(&self, w: &[f64]) -> Result<Prediction, FlockError> {
        self.check(w)?;
        let end = self.predictor.horizontal_end(w);
        let [h, lambda] = self.predictor.vertical_end();
        Ok(Prediction {
            state: UavState::new(end[0], end[1], h, end[2], end[3], lambda),
            costs: self.costs_of(&end),
        })
    }

    /// The criteria of candidate `w` (Eqs. 12–15 and CV).
    ///
    /// # Errors
    /// [`FlockError::DimensionMismatch`].
    pub fn costs(&self, w: &[f64]) -> Result<DecisionCosts, FlockError> {
        self.check(w)?;
        Ok(self.costs_of(&self.predictor.horizontal_end(w)))
    }

    fn check(&self, w: &[f64]) -> Result<(), FlockError> {
        if w.len() == self.bounds.len() {
            Ok(())
        } else {
            Err(FlockError::DimensionMismatch {
                expected: self.bounds.len(),
                got: w.len(),
            })
        }
    }

    /// Eqs. 12–15 and CV on the predicted horizontal state.
    #[inline]
    fn costs_of(&self, end: &Horizontal) -> DecisionCosts {
        let [x, y, v, psi] = *end;
        let (sin, cos) = psi.sin_cos();
        let (vx, vy) = (v * cos, v * sin);
        let cost1 = if self.obstacles_detected {
            -(x * self.progress_axis.x + y * self.progress_axis.y)
        } else {
            (self.ve[0] - vx).abs() + (self.ve[1] - vy).abs()
        };
        let mut cost2 = 0.0;
        for (p, u) in self
            .predictor
            .neighbour_end_positions()
            .iter()
            .zip(self.predictor.neighbour_velocities())
        {
            let d = distance(p[0] - x, p[1] - y);
            cost2 += self.objectives.f1 * (self.r_desire - d).abs()
                + self.objectives.f2 * ((u[0] - vx).abs() + (u[1] - vy).abs());
        }
        let mut cost3 = 0.0;
        let mut cost4 = 0.0;
        let mut cv = 0.0;
        let h = self.predictor.vertical_end()[0];
        for o in &self.obstacles {
            if h > o.height {
                continue;
            }
            let clearance = distance(x - o.x, y - o.y) - o.radius;
            if clearance <= self.r2_lim {
                cost3 = 1.0;
                cv += 1.0 + (self.r2_lim - clearance) / self.r2_scale;
            }
        }
        for p in &self.others_end {
            let d = distance(p[0] - x, p[1] - y);
            if d <= self.r1_lim {
                cost4 = 1.0;
                cv += 1.0 + (self.r1_lim - d) / self.r1_lim;
            }
        }
        DecisionCosts {
            cost1,
            cost2,
            cost3,
            cost4,
            cv,
        }
    }
}

/// A swarm state the model can integrate: finite, with positions within
/// ±`MAX_STATE_COORDINATE`, speed and altitude rate within ±`MAX_SPEED` and the yaw
/// within ±`MAX_ANGLE` ([`crate::limits`]; no flight of a valid scenario leaves them).
fn check_state(uav: usize, s: &UavState) -> Result<(), FlockError> {
    if !s.is_finite() {
        return Err(FlockError::NonFiniteState {
            uav,
            state: format!("{s:?}"),
        });
    }
    let components = [
        ("x", s.x, MAX_STATE_COORDINATE),
        ("y", s.y, MAX_STATE_COORDINATE),
        ("h", s.h, MAX_STATE_COORDINATE),
        ("v", s.v, MAX_SPEED),
        ("psi", s.psi, MAX_ANGLE),
        ("lambda", s.lambda, MAX_SPEED),
    ];
    match components
        .iter()
        .find(|(_, value, limit)| value.abs() > *limit)
    {
        Some(&(component, value, limit)) => Err(FlockError::StateOutOfRange {
            uav,
            component,
            value,
            limit,
        }),
        None => Ok(()),
    }
}

/// `‖(dx, dy)‖` without `hypot`'s overflow care (5% of an evaluation; the
/// flight's distances are nowhere near overflow: [`check_state`] and the scenario's
/// ranges keep every coordinate below 1e15 m).
#[inline(always)]
fn distance(dx: f64, dy: f64) -> f64 {
    (dx * dx + dy * dy).sqrt()
}

impl Problem for DecisionProblem {
    fn name(&self) -> &str {
        &self.name
    }

    fn dimension(&self) -> usize {
        self.bounds.len()
    }

    fn objective_count(&self) -> usize {
        2
    }

    fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    fn constraint_count(&self) -> usize {
        1
    }

    fn evaluate(&self, x: &[f64], out: &mut Evaluation) -> Result<(), EvaluationError> {
        if x.len() != self.bounds.len() {
            return Err(ProblemError::DimensionMismatch {
                expected: self.bounds.len(),
                got: x.len(),
            }
            .into());
        }
        let (f, g) = out.split_mut();
        // A buffer not sized for this problem is a caller's shape error, reported
        // as the evaluator reports rows of the wrong shape.
        for (what, expected, got) in [
            ("objective count", 2, f.len()),
            ("constraint count", 1, g.len()),
        ] {
            if got != expected {
                return Err(ProblemError::ShapeChanged {
                    problem: self.name.clone(),
                    what,
                    expected,
                    got,
                }
                .into());
            }
        }
        let costs = self.costs_of(&self.predictor.horizontal_end(x));
        f[0] = costs.cost1;
        f[1] = costs.cost2;
        g[0] = costs.cv;
        Ok(())
    }
}
