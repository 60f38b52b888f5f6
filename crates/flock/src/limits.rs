//! The physical range of every scenario value ([`Scenario::validate`](crate::Scenario::validate)).
//!
//! The ranges are far beyond any realistic flight (a coordinate of 10,000 km, a speed of
//! 10 km/s), and small enough that no quantity the simulator derives from them can
//! overflow or lose all precision: squared distances, the inverse of `R1_lim`, gains
//! times distances, `n_max g / V`, the graded violation. A value outside its range is a
//! [`ScenarioError`](crate::ScenarioError) naming the field, the value and the range,
//! never an infinite clearance or a silently clamped NaN later.
//!
//! | Values | Range |
//! |---|---|
//! | UAV `x`, `y`, `h`; obstacle `x`, `y`; `flocking.h_e` | `[-MAX_COORDINATE, MAX_COORDINATE]` = ±1e7 m |
//! | obstacle `radius`, `height`; `flocking.r_desire` | `[0, MAX_LENGTH]` = [0, 1e7] m |
//! | `flocking.r1_comm`, `avoidance.r2_comm` | `(0, MAX_LENGTH]` |
//! | `flocking.r1_lim` (a divisor) | `[MIN_LENGTH, MAX_LENGTH]` = [1e-6, 1e7] m |
//! | `avoidance.r2_lim` (a divisor when on) | 0, or `[MIN_LENGTH, MAX_LENGTH]` |
//! | `model.v_min`, `model.v_max` | `[MIN_SPEED, MAX_SPEED]` = [1e-3, 1e4] m/s |
//! | `model.lambda_min`, `model.lambda_max`, `flocking.ve[k]` | `[-MAX_SPEED, MAX_SPEED]` |
//! | UAV `v`, `lambda` | within the model's saturations |
//! | UAV `psi` | `[-MAX_ANGLE, MAX_ANGLE]` = ±1e6 rad (wrapped to (-π, π] at the start) |
//! | `simulation.ts`, `simulation.sub_step`, `model.tau_*` | `[MIN_DURATION, MAX_DURATION]` = [1e-6, 1e6] s |
//! | `simulation.t_max` | `[0, MAX_FLIGHT_TIME]` = [0, 1e9] s (and at most [`MAX_STEPS`](crate::MAX_STEPS) steps) |
//! | `flocking.k_*`, `objectives.f1`, `f2` | `[0, MAX_GAIN]` = [0, 1e12] |
//! | `model.n_max`, `model.g` | `(0, MAX_GAIN]` |
//! | `avoidance.theta_lim` | `(0, π]` |
//! | thresholds only compared (`control.*`, `metrics.*_tolerance`) | finite, `>= 0` |
//!
//! A flight of a valid scenario therefore keeps every position within
//! `MAX_COORDINATE + MAX_SPEED · MAX_FLIGHT_TIME` ≈ 1e13 m: a swarm state handed to
//! [`DecisionProblem::new`](crate::DecisionProblem::new) beyond
//! [`MAX_STATE_COORDINATE`] (or with a speed or altitude rate beyond [`MAX_SPEED`],
//! or a yaw beyond [`MAX_ANGLE`]) comes from elsewhere and is refused.
//!
//! ```
//! use loft_flock::{limits, Scenario, ScenarioError};
//! let far = "[[obstacles]]\nx = 2e200\ny = 0.0\nradius = 3e200\n";
//! let err = Scenario::from_toml_str(far).unwrap_err();
//! assert!(matches!(err, ScenarioError::OutOfRange { max, .. } if max == limits::MAX_COORDINATE));
//! assert_eq!(
//!     err.to_string(),
//!     "obstacles[0].x = 2e200 is outside the allowed range [-10000000, 10000000]"
//! );
//! ```

/// Largest magnitude of a position coordinate of the scenario (UAV `x`, `y`, `h`,
/// obstacle centres, `flocking.h_e`), in m.
pub const MAX_COORDINATE: f64 = 1e7;
/// Largest length (radii, heights, ranges), in m.
pub const MAX_LENGTH: f64 = 1e7;
/// Smallest non-zero length that divides (`flocking.r1_lim`, `avoidance.r2_lim`), in m.
pub const MIN_LENGTH: f64 = 1e-6;
/// Smallest `model.v_min` (the yaw law divides by the speed), in m/s.
pub const MIN_SPEED: f64 = 1e-3;
/// Largest magnitude of a speed or altitude rate, in m/s.
pub const MAX_SPEED: f64 = 1e4;
/// Largest magnitude of an initial yaw, in rad.
pub const MAX_ANGLE: f64 = 1e6;
/// Smallest sampling period, sub-step or time constant, in s.
pub const MIN_DURATION: f64 = 1e-6;
/// Largest sampling period, sub-step or time constant, in s.
pub const MAX_DURATION: f64 = 1e6;
/// Largest `simulation.t_max`, in s.
pub const MAX_FLIGHT_TIME: f64 = 1e9;
/// Largest gain or factor (`flocking.k_*`, `objectives.f*`, `model.n_max`, `model.g`).
pub const MAX_GAIN: f64 = 1e12;
/// Largest magnitude of a position in a swarm state during a flight, in m (a valid
/// scenario stays below `MAX_COORDINATE + MAX_SPEED · MAX_FLIGHT_TIME` ≈ 1e13 m).
pub const MAX_STATE_COORDINATE: f64 = 1e15;
/// Largest in-memory step log [`fly`](crate::fly) keeps (a lower estimate of the
/// records' size), in bytes: 4 GiB. Longer or larger flights stream their log with
/// [`fly_with_sink`](crate::fly_with_sink).
pub const MAX_STORED_LOG_BYTES: u64 = 4 << 30;
