//! The parameter structs of a [`Scenario`](crate::Scenario) that belong to no
//! physics module: how the simulation runs ([`SimulationSettings`] and its
//! choices), the weights of the second objective ([`ObjectiveParams`]), the
//! settings of the flight metrics ([`MetricsSettings`]) and the optimizer preset
//! ([`OptimizerSettings`]). They are plain data with the paper's values as
//! defaults, and depend on nothing but the UAV model's [`Integrator`]: the
//! scenario (which checks them), the prediction, the decision problem and the
//! metrics all read them from here.

use serde::{Deserialize, Serialize};

use crate::model::Integrator;

/// The order in which the UAVs of one control step decide and move \[A25\].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum UpdateOrder {
    /// Every UAV decides from the states at `t`, then all move (default; decisions in
    /// parallel).
    #[default]
    Synchronous,
    /// The seed's literal Steps 2–12: UAV `i` moves before UAV `i + 1` decides
    /// (Gauss–Seidel; sequential).
    Sequential,
}

/// What is held constant over a sampling period \[A38\].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ControlHold {
    /// The weights and the perception are held; the control law (Eqs. 25–26) is
    /// re-evaluated at every integration stage (default).
    #[default]
    Law,
    /// Zero-order hold on the autopilot commands computed at `t`.
    Commands,
}

/// How a UAV predicts its neighbours over a sampling period (§4.5 step 4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum NeighbourPrediction {
    /// Constant-velocity extrapolation from their broadcast states at `t` (default).
    #[default]
    ConstantVelocity,
    /// Frozen at their positions at `t` (velocities still the broadcast ones).
    Frozen,
}

/// Layout of the decision vector (flocking.md, "Decision vector").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum WeightLayout {
    /// The paper's layout: `n` components, component `i` is the obstacle-avoidance
    /// weight `w_i^i`, component `j ≠ i` weighs neighbour `j` (no effect outside `N_i`).
    /// Default.
    #[default]
    Paper,
    /// `1 + |N_i|` components: `w_i^i` first, then the neighbours in ascending order.
    Compact,
}

/// Simulation settings (§4.6, \[A26\], \[A33\], \[A38\]).
///
/// Defaults: `ts = 0.5 s`, `t_max = 49.5 s` (100 control steps), RK4 with
/// `sub_step = 0.05 s`, synchronous updates, the law re-evaluated at every stage,
/// constant-velocity neighbour prediction, the paper's weight layout.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimulationSettings {
    /// `ts`: sampling period (s).
    pub ts: f64,
    /// `T_max`: time of the last decision (s); decisions are taken at
    /// `t = 0, ts, …` while `t < T_max` and once more at the first `t >= T_max`
    /// (the seed's Step 13).
    pub t_max: f64,
    /// Integration method.
    pub integrator: Integrator,
    /// Integration sub-step (s); must divide `ts`.
    pub sub_step: f64,
    /// Update order of the UAVs within a step.
    pub update_order: UpdateOrder,
    /// What is held over a sampling period.
    pub control_hold: ControlHold,
    /// Prediction of the neighbours.
    pub neighbour_prediction: NeighbourPrediction,
    /// Layout of the decision vector.
    pub weight_layout: WeightLayout,
}

impl Default for SimulationSettings {
    fn default() -> Self {
        Self {
            ts: 0.5,
            t_max: 49.5,
            integrator: Integrator::Rk4,
            sub_step: 0.05,
            update_order: UpdateOrder::Synchronous,
            control_hold: ControlHold::Law,
            neighbour_prediction: NeighbourPrediction::ConstantVelocity,
            weight_layout: WeightLayout::Paper,
        }
    }
}

impl SimulationSettings {
    /// Number of control steps: `ceil(t_max / ts) + 1` (100 for the paper, \[A33\]).
    pub fn steps(&self) -> usize {
        ((self.t_max / self.ts - 1e-9).ceil().max(0.0) as usize) + 1
    }

    /// Integration sub-steps per sampling period (`ts / sub_step`, 10 for the paper).
    pub fn sub_steps(&self) -> usize {
        (self.ts / self.sub_step).round().max(1.0) as usize
    }
}

/// Which optimizer preset a scenario is meant to be flown with. loft-flock never
/// builds an optimizer (it flies with any `&dyn Optimizer`); the harness and the
/// command line read this.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct OptimizerSettings {
    /// Preset name (`"paper"`: Table 2 of the paper).
    pub preset: String,
}

impl Default for OptimizerSettings {
    fn default() -> Self {
        Self {
            preset: "paper".to_string(),
        }
    }
}

/// Weights of the second objective (Eq. 13).
///
/// `ObjectiveParams::default()` = `ObjectiveParams::paper()`: `f1 = f2 = 1`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ObjectiveParams {
    /// `f1`: weight of the flocking-geometry term of Eq. 13.
    pub f1: f64,
    /// `f2`: weight of the velocity-alignment term of Eq. 13.
    pub f2: f64,
}

impl Default for ObjectiveParams {
    fn default() -> Self {
        Self::paper()
    }
}

impl ObjectiveParams {
    /// The paper's values (§6).
    pub fn paper() -> Self {
        Self { f1: 1.0, f2: 1.0 }
    }
}

/// Settings of the flight metrics.
///
/// `MetricsSettings::default()` = `MetricsSettings::paper()`: region IV is where
/// obstacles 2 and 4 (1-based) and only they are detected; convergence tolerances
/// `0.25 m/s`, `0.1 rad`, `1 m`, `0.25 m/s`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MetricsSettings {
    /// The obstacle set (1-based obstacle numbers, as the paper numbers them) that
    /// defines "region IV" of the paper's Fig. 4(b): the part of the plane where a
    /// UAV detects exactly these obstacles. Empty, or naming an obstacle the scenario
    /// does not have: no region-IV metric.
    pub region_iv: Vec<usize>,
    /// Speed convergence: `|V - ‖ve_{1,2}‖| <=` this (m/s).
    pub speed_tolerance: f64,
    /// Yaw convergence: `|wrap(ψ - ψ_m)| <=` this (rad).
    pub yaw_tolerance: f64,
    /// Altitude convergence: `|h - h_e| <=` this (m).
    pub altitude_tolerance: f64,
    /// Altitude-rate convergence: `|λ| <=` this (m/s).
    pub altitude_rate_tolerance: f64,
}

impl Default for MetricsSettings {
    fn default() -> Self {
        Self::paper()
    }
}

impl MetricsSettings {
    /// The paper's reading (§6 and Fig. 4).
    pub fn paper() -> Self {
        Self {
            region_iv: vec![2, 4],
            speed_tolerance: 0.25,
            yaw_tolerance: 0.1,
            altitude_tolerance: 1.0,
            altitude_rate_tolerance: 0.25,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_follow_the_seeds_loop() {
        let mut s = SimulationSettings::default();
        assert_eq!(s.steps(), 100);
        assert_eq!(s.sub_steps(), 10);
        s.t_max = 49.7; // decisions at 0, …, 49.5 and at 50 (the first t >= T_max)
        assert_eq!(s.steps(), 101);
        s.t_max = 0.0;
        assert_eq!(s.steps(), 1);
    }
}
