//! # loft-flock
//!
//! The UAV flocking-among-obstacles problem of Qiu & Duan, "A multi-objective
//! pigeon-inspired optimization approach to UAV distributed flocking among obstacles"
//! (the seed paper, §3 and §5–6), as resolved by the project's spec (`flocking.md`):
//!
//! * the UAV model (Eqs. 3–4): [`UavState`], [`ModelParams`], [`state_rates`],
//!   [`advance_with_commands`];
//! * the self-propelled flocking model (Eqs. 5–8): [`FlockingParams`],
//!   [`flocking_velocity`], [`neighbour_set`];
//! * obstacle perception and gap aiming (Eqs. 9–11): [`Obstacle`], [`AvoidanceParams`],
//!   [`perceive`], [`Perception`], [`avoidance_velocity`];
//! * the control law (Eqs. 25–26): [`ControlParams`], [`control_input`],
//!   [`autopilot_commands`];
//! * the per-UAV decision problem (Eqs. 12–17), a [`loft_core::Problem`]:
//!   [`DecisionProblem`], and the decision rule of Eq. 24: [`select_decision`];
//! * the distributed simulator (§4.6): [`fly`], which flies with **any**
//!   [`loft_core::Optimizer`] (every [`loft_core::Solver`] is one; this crate
//!   depends on no optimizer crate) and checks what it returns before flying it
//!   ([`OutcomeDefect`]); the [`Flight`] log and its [`FlightMetrics`];
//!   [`fly_with_sink`] streams the log to a [`StepSink`] (e.g. the CSV
//!   [`CsvStepLog`]) with the metrics accumulated as it flies
//!   ([`MetricsAccumulator`]) into a [`FlightSummary`], for flights too large to keep;
//! * [`Scenario`]s: the paper's embedded as the default, TOML files otherwise, every
//!   value checked against its physical range ([`limits`]);
//! * two solvers for baselines and tests: [`ConstantWeights`] (the paper's initial
//!   weights `w = 1`, no optimization) and [`RandomSearch`], each with a fixed
//!   schedule that a budget must fit;
//! * [`SwarmSnapshot`]s (the swarm frozen at one time) for the decision-snapshot
//!   experiment.
//!
//! ## A flight
//!
//! ```
//! use loft_core::Budget;
//! use loft_flock::{fly, RandomSearch, Scenario};
//!
//! let mut scenario = Scenario::paper();
//! scenario.simulation.t_max = 2.0; // a short flight for the example
//! let flight = fly(&scenario, &RandomSearch::new(50), Budget::evaluations(50), 42)?;
//! let metrics = flight.metrics(&scenario);
//! assert_eq!(metrics.evaluations_per_decision, 50.0);
//! assert_eq!(metrics.cost4_violations, 0);
//! let mut csv = Vec::new();
//! flight.write_csv(&mut csv)?;
//! assert!(String::from_utf8(csv)?.starts_with("step,t,uav,x,y,h,v,psi,lambda"));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## Conventions
//! SI units, angles in radians wrapped to (-π, π] ([`wrap_angle`]); UAV and obstacle
//! indices are 0-based in the API and in logs (the paper numbers from 1; only
//! `metrics.region_iv` in a scenario uses the paper's 1-based obstacle numbers).
//! Every flight is a pure function of `(scenario, optimizer, budget, seed)`: each
//! decision draws from its own stream `derive_seed(seed, &[step, uav])`, so the
//! result is identical for any number of rayon threads.
//!
//! ## Reading the source
//!
//! The modules are declared below in reading order: each uses only modules
//! declared before it (a test, `tests/module_order.rs`, keeps it so). The
//! parameter structs come first (`settings` holds those that belong to no physics
//! module), then the scenario that gathers and checks them, then what uses them:
//! the prediction and the decision problem, the flight log, its metrics and
//! snapshots, and the simulator on top.
#![warn(missing_docs)]
#![forbid(unsafe_code)]

// In reading order (see "Reading the source" above); the blank lines keep
// rustfmt from sorting the declarations alphabetically.

// Foundations.
mod angles;
mod error;
pub mod limits;

// The UAV and its flock (Eqs. 3–11, 25–26): the model, then what steers it.
mod model;

mod control;
mod flocking;

mod perception;

// Scenarios: the parameter structs of no physics module, then the whole scenario.
mod settings;

mod scenario;

// One decision (Eqs. 12–17 and 24): the prediction, the problem, the choice.
mod prediction;

mod decision;
mod selection;

// Flights: the log, its metrics and snapshots, the simulator.
mod flight;

mod metrics;
mod snapshot;

mod simulator;

// The two optimizers of this crate.
mod baselines;

pub use angles::wrap_angle;
pub use baselines::{ConstantWeights, RandomSearch, RandomSearchState};
pub use control::{autopilot_commands, control_input, dead_zone, ControlParams};
pub use decision::{DecisionCosts, DecisionProblem, Prediction};
pub use error::{FlockError, OutcomeDefect, ScenarioError, StreamError};
pub use flight::{CostSums, CsvStepLog, Flight, StepRecord, StepSink};
pub use flocking::{flocking_velocity, neighbour_set, FlockingParams};
pub use metrics::{FlightMetrics, MetricsAccumulator, UavMetrics};
pub use model::{advance_with_commands, state_rates, Commands, Integrator, ModelParams, UavState};
pub use perception::{
    avoidance_velocity, distance_to_sector, perceive, AimRule, AvoidanceParams, GapMetric,
    Obstacle, Perception, SectorAxis,
};
pub use scenario::{Scenario, MAX_STEPS, MAX_SUB_STEPS, PAPER_SCENARIO_TOML};
pub use selection::{select_decision, Selection};
pub use settings::{
    ControlHold, MetricsSettings, NeighbourPrediction, ObjectiveParams, OptimizerSettings,
    SimulationSettings, UpdateOrder, WeightLayout,
};
pub use simulator::{fly, fly_with_progress, fly_with_sink, FlightProgress, FlightSummary};
pub use snapshot::SwarmSnapshot;
