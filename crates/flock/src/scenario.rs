//! Scenarios (§5): the paper scenario embedded as the default, and TOML files with
//! the same fields, every field defaulting to the paper's value.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::control::ControlParams;
use crate::error::ScenarioError;
use crate::flocking::FlockingParams;
use crate::limits::{
    MAX_ANGLE, MAX_COORDINATE, MAX_DURATION, MAX_FLIGHT_TIME, MAX_GAIN, MAX_LENGTH, MAX_SPEED,
    MIN_DURATION, MIN_LENGTH, MIN_SPEED,
};
use crate::model::{ModelParams, UavState};
use crate::perception::{planar_distance, AvoidanceParams, Obstacle};
use crate::settings::{MetricsSettings, ObjectiveParams, OptimizerSettings, SimulationSettings};

/// The paper scenario as a TOML file (Tables 1–2 and §6 of the paper), embedded in the
/// binary. `Scenario::paper()` equals this file parsed (a test checks it).
pub const PAPER_SCENARIO_TOML: &str = include_str!("../scenarios/paper.toml");

/// Largest number of RK4/Euler sub-steps per sampling period accepted.
pub const MAX_SUB_STEPS: usize = 100_000;
/// Largest number of control steps accepted.
pub const MAX_STEPS: usize = 10_000_000;

/// A complete flocking scenario: simulation settings, model, flocking, avoidance,
/// control and objective parameters, the UAVs' initial states and the obstacles.
///
/// `Scenario::default()` = `Scenario::paper()`. In a TOML file every field defaults to
/// the paper's value, unknown fields are rejected, and a list given in the file
/// (`[[uavs]]`, `[[obstacles]]`) replaces the paper's list. Every number must lie in
/// its physical range (the table of [`crate::limits`]: e.g. coordinates within
/// ±1e7 m), and the start must be collision-free ([`Scenario::validate`]).
///
/// ```
/// use loft_flock::Scenario;
/// let paper = Scenario::paper();
/// assert_eq!(paper.uavs.len(), 5);
/// assert_eq!(paper.obstacles.len(), 6);
/// assert_eq!(paper.simulation.steps(), 100);
///
/// let faster = Scenario::from_toml_str("[flocking]\nve = [12.0, 0.0, 0.0]\n")?;
/// assert_eq!(faster.flocking.ve[0], 12.0);
/// assert_eq!(faster.uavs, paper.uavs);
///
/// let err = Scenario::from_toml_str("[simulation]\nts = -0.5\n").unwrap_err();
/// assert!(err.to_string().contains("simulation.ts = -0.5"));
/// # Ok::<(), loft_flock::ScenarioError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Scenario {
    /// A short name for reports.
    pub name: String,
    /// Simulation settings.
    pub simulation: SimulationSettings,
    /// UAV model (Eqs. 3–4).
    pub model: ModelParams,
    /// Flocking model (Eqs. 5–8).
    pub flocking: FlockingParams,
    /// Obstacle avoidance (Eqs. 9–11).
    pub avoidance: AvoidanceParams,
    /// Control law (Eqs. 25–26).
    pub control: ControlParams,
    /// Objective weights (Eq. 13).
    pub objectives: ObjectiveParams,
    /// Flight-metric settings.
    pub metrics: MetricsSettings,
    /// The optimizer preset the scenario is meant for.
    pub optimizer: OptimizerSettings,
    /// Initial states of the UAVs (Table 1).
    pub uavs: Vec<UavState>,
    /// The obstacles (Table 1).
    pub obstacles: Vec<Obstacle>,
}

impl Default for Scenario {
    fn default() -> Self {
        Self::paper()
    }
}

impl Scenario {
    /// The paper's scenario (§6; Table 1): five UAVs at `V = 10 m/s, ψ = 0, λ = 0`, six
    /// obstacles 100 m high, every parameter at the paper's value.
    pub fn paper() -> Self {
        let uav = |x, y, h| UavState::new(x, y, h, 10.0, 0.0, 0.0);
        let obstacle = |x, y| Obstacle::new(x, y, 5.0, 100.0);
        Self {
            name: "paper".to_string(),
            simulation: SimulationSettings::default(),
            model: ModelParams::paper(),
            flocking: FlockingParams::paper(),
            avoidance: AvoidanceParams::paper(),
            control: ControlParams::paper(),
            objectives: ObjectiveParams::paper(),
            metrics: MetricsSettings::paper(),
            optimizer: OptimizerSettings::default(),
            uavs: vec![
                uav(14.6929, 107.3676, 68.1682),
                uav(21.2809, 116.6406, 34.8423),
                uav(20.3911, 113.6529, 24.6351),
                uav(3.5699, 108.9509, 96.377),
                uav(10.2116, 111.558, 30.1431),
            ],
            obstacles: vec![
                obstacle(120.0, 120.0),
                obstacle(240.0, 75.0),
                obstacle(350.0, 40.0),
                obstacle(240.0, 155.0),
                obstacle(360.0, 110.0),
                obstacle(350.0, 180.0),
            ],
        }
    }

    /// Parses and validates a scenario from TOML text.
    ///
    /// # Errors
    /// [`ScenarioError::Syntax`] (syntax, types, unknown fields: one line with
    /// the line, column and cause) or any validation error of
    /// [`Scenario::validate`].
    pub fn from_toml_str(text: &str) -> Result<Self, ScenarioError> {
        let scenario: Scenario = toml::from_str(text).map_err(|e| syntax_error(text, &e))?;
        scenario.validate()?;
        Ok(scenario)
    }

    /// Reads, parses and validates a scenario file.
    ///
    /// # Errors
    /// [`ScenarioError::Io`], or as [`Scenario::from_toml_str`].
    pub fn from_path(path: &Path) -> Result<Self, ScenarioError> {
        let text = std::fs::read_to_string(path).map_err(|e| ScenarioError::Io {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        Self::from_toml_str(&text)
    }

    /// The scenario as TOML text (round-trips through [`Scenario::from_toml_str`]).
    ///
    /// # Errors
    /// [`ScenarioError::Parse`] if a value cannot be written as TOML (a non-finite
    /// number).
    pub fn to_toml_string(&self) -> Result<String, ScenarioError> {
        toml::to_string(self).map_err(|e| ScenarioError::Parse {
            message: e.to_string(),
        })
    }

    /// Number of control steps (100 for the paper).
    pub fn steps(&self) -> usize {
        self.simulation.steps()
    }

    /// Checks the whole scenario: [`Scenario::validate_parameters`], then the initial
    /// states: a non-empty list; every component finite and within its range
    /// ([`crate::limits`]: positions within ±`MAX_COORDINATE`, the yaw within
    /// ±`MAX_ANGLE`, speed and altitude rate within their saturations); no two UAVs
    /// closer horizontally than `flocking.r1_lim` (the flight would start in a
    /// collision, `Cost4 = 1`); no UAV inside or on an obstacle envelope
    /// `‖P - c‖ <= R_o + R2_lim` below the obstacle's height (it would start in
    /// violation of `Cost3`).
    ///
    /// # Errors
    /// The first problem found, naming the field and the value (for a pair of UAVs,
    /// the pair `(i, j)`, `i < j`, that comes first).
    pub fn validate(&self) -> Result<(), ScenarioError> {
        self.validate_parameters()?;
        if self.uavs.is_empty() {
            return Err(ScenarioError::NoUavs);
        }
        for (i, s) in self.uavs.iter().enumerate() {
            for (name, value) in [
                ("x", s.x),
                ("y", s.y),
                ("h", s.h),
                ("v", s.v),
                ("psi", s.psi),
                ("lambda", s.lambda),
            ] {
                finite(&format!("uavs[{i}].{name}"), value)?;
            }
            for (name, value) in [("x", s.x), ("y", s.y), ("h", s.h)] {
                coordinate(&format!("uavs[{i}].{name}"), value)?;
            }
            within(&format!("uavs[{i}].psi"), s.psi, -MAX_ANGLE, MAX_ANGLE)?;
            within(
                &format!("uavs[{i}].v"),
                s.v,
                self.model.v_min,
                self.model.v_max,
            )?;
            within(
                &format!("uavs[{i}].lambda"),
                s.lambda,
                self.model.lambda_min,
                self.model.lambda_max,
            )?;
        }
        if let Some((first, second, distance)) =
            closest_first_pair(&self.uavs, self.flocking.r1_lim)
        {
            return Err(if distance == 0.0 {
                ScenarioError::CoincidentUavs {
                    first,
                    second,
                    x: self.uavs[first].x,
                    y: self.uavs[first].y,
                }
            } else {
                ScenarioError::UavsTooClose {
                    first,
                    second,
                    distance,
                    r1_lim: self.flocking.r1_lim,
                }
            });
        }
        for (i, s) in self.uavs.iter().enumerate() {
            for (j, o) in self.obstacles.iter().enumerate() {
                let distance = planar_distance(s.x - o.x, s.y - o.y);
                let envelope = o.envelope_radius(self.avoidance.r2_lim);
                if distance <= envelope && s.h <= o.height {
                    return Err(ScenarioError::UavInsideEnvelope {
                        uav: i,
                        obstacle: j,
                        distance,
                        envelope,
                    });
                }
            }
        }
        Ok(())
    }

    /// Checks every parameter and the obstacles, each within its finite range
    /// ([`crate::limits`]), but not the UAV list (a swarm state in mid-flight may
    /// legitimately be inside an envelope).
    ///
    /// # Errors
    /// The first problem found, naming the field and the value.
    pub fn validate_parameters(&self) -> Result<(), ScenarioError> {
        let s = &self.simulation;
        duration("simulation.ts", s.ts)?;
        non_negative("simulation.t_max", s.t_max)?;
        within("simulation.t_max", s.t_max, 0.0, MAX_FLIGHT_TIME)?;
        duration("simulation.sub_step", s.sub_step)?;
        let ratio = s.ts / s.sub_step;
        if ratio > MAX_SUB_STEPS as f64 {
            return Err(ScenarioError::TooLarge {
                field: "simulation.ts / simulation.sub_step".to_string(),
                value: ratio,
                max: MAX_SUB_STEPS as f64,
            });
        }
        if ratio.round() < 1.0 || (ratio - ratio.round()).abs() > 1e-9 * ratio.max(1.0) {
            return Err(ScenarioError::SubStepDoesNotDivide {
                ts: s.ts,
                sub_step: s.sub_step,
            });
        }
        let steps = s.t_max / s.ts;
        if steps > MAX_STEPS as f64 {
            return Err(ScenarioError::TooLarge {
                field: "simulation.t_max / simulation.ts".to_string(),
                value: steps,
                max: MAX_STEPS as f64,
            });
        }

        let m = &self.model;
        duration("model.tau_v", m.tau_v)?;
        duration("model.tau_psi", m.tau_psi)?;
        duration("model.tau_h", m.tau_h)?;
        duration("model.tau_lambda", m.tau_lambda)?;
        positive("model.v_min", m.v_min)?;
        within("model.v_min", m.v_min, MIN_SPEED, MAX_SPEED)?;
        positive("model.v_max", m.v_max)?;
        within("model.v_max", m.v_max, MIN_SPEED, MAX_SPEED)?;
        ordered("model.v_min", m.v_min, "model.v_max", m.v_max)?;
        within("model.lambda_min", m.lambda_min, -MAX_SPEED, MAX_SPEED)?;
        within("model.lambda_max", m.lambda_max, -MAX_SPEED, MAX_SPEED)?;
        ordered(
            "model.lambda_min",
            m.lambda_min,
            "model.lambda_max",
            m.lambda_max,
        )?;
        positive("model.n_max", m.n_max)?;
        within("model.n_max", m.n_max, 0.0, MAX_GAIN)?;
        positive("model.g", m.g)?;
        within("model.g", m.g, 0.0, MAX_GAIN)?;

        let f = &self.flocking;
        gain("flocking.k_f", f.k_f)?;
        gain("flocking.k_c", f.k_c)?;
        gain("flocking.k_avn", f.k_avn)?;
        gain("flocking.k_ahe", f.k_ahe)?;
        gain("flocking.k_ve", f.k_ve)?;
        positive("flocking.r1_comm", f.r1_comm)?;
        length("flocking.r1_comm", f.r1_comm)?;
        positive("flocking.r1_lim", f.r1_lim)?;
        within("flocking.r1_lim", f.r1_lim, MIN_LENGTH, MAX_LENGTH)?;
        length("flocking.r_desire", f.r_desire)?;
        finite("flocking.h_e", f.h_e)?;
        coordinate("flocking.h_e", f.h_e)?;
        for (k, v) in f.ve.iter().enumerate() {
            within(&format!("flocking.ve[{k}]"), *v, -MAX_SPEED, MAX_SPEED)?;
        }
        if f.expected_speed() == 0.0 {
            return Err(ScenarioError::ZeroExpectedVelocity { ve: f.ve });
        }

        let a = &self.avoidance;
        positive("avoidance.r2_comm", a.r2_comm)?;
        length("avoidance.r2_comm", a.r2_comm)?;
        positive("avoidance.theta_lim", a.theta_lim)?;
        within(
            "avoidance.theta_lim",
            a.theta_lim,
            0.0,
            std::f64::consts::PI,
        )?;
        non_negative("avoidance.r2_lim", a.r2_lim)?;
        if a.r2_lim != 0.0 && !(MIN_LENGTH..=MAX_LENGTH).contains(&a.r2_lim) {
            return Err(ScenarioError::NotZeroOrWithin {
                field: "avoidance.r2_lim".to_string(),
                value: a.r2_lim,
                min: MIN_LENGTH,
                max: MAX_LENGTH,
            });
        }

        // Thresholds that are only compared: any finite non-negative value is safe.
        let c = &self.control;
        non_negative("control.u_lim", c.u_lim)?;
        non_negative("control.speed_tolerance", c.speed_tolerance)?;
        non_negative("control.yaw_tolerance", c.yaw_tolerance)?;

        gain("objectives.f1", self.objectives.f1)?;
        gain("objectives.f2", self.objectives.f2)?;

        for (j, o) in self.obstacles.iter().enumerate() {
            finite(&format!("obstacles[{j}].x"), o.x)?;
            finite(&format!("obstacles[{j}].y"), o.y)?;
            coordinate(&format!("obstacles[{j}].x"), o.x)?;
            coordinate(&format!("obstacles[{j}].y"), o.y)?;
            length(&format!("obstacles[{j}].radius"), o.radius)?;
            length(&format!("obstacles[{j}].height"), o.height)?;
        }
        let t = &self.metrics;
        non_negative("metrics.speed_tolerance", t.speed_tolerance)?;
        non_negative("metrics.yaw_tolerance", t.yaw_tolerance)?;
        non_negative("metrics.altitude_tolerance", t.altitude_tolerance)?;
        non_negative("metrics.altitude_rate_tolerance", t.altitude_rate_tolerance)?;
        for &number in &self.metrics.region_iv {
            // 1-based; a number beyond the obstacle list (e.g. the paper's default in a
            // scenario with fewer obstacles) only leaves the region-IV metric undefined.
            if number == 0 {
                return Err(ScenarioError::UnknownRegionObstacle {
                    value: number,
                    obstacles: self.obstacles.len(),
                });
            }
        }
        Ok(())
    }
}

/// The pair `(i, j)`, `i < j`, that comes first among the UAVs closer horizontally
/// than `limit` (`d <= limit`), with its distance.
///
/// A sweep over the UAVs sorted by `x` (a pair further apart in `x` than `limit` is
/// further apart than `limit`): O(n log n) plus the pairs within `limit` in `x`,
/// instead of every pair.
fn closest_first_pair(uavs: &[UavState], limit: f64) -> Option<(usize, usize, f64)> {
    let mut order: Vec<usize> = (0..uavs.len()).collect();
    order.sort_by(|&a, &b| uavs[a].x.total_cmp(&uavs[b].x).then(a.cmp(&b)));
    let mut first: Option<(usize, usize, f64)> = None;
    for (k, &a) in order.iter().enumerate() {
        for &b in &order[k + 1..] {
            if uavs[b].x - uavs[a].x > limit {
                break;
            }
            let d = uavs[a].horizontal_distance(&uavs[b]);
            if d <= limit {
                let pair = (a.min(b), a.max(b));
                if first.is_none_or(|(i, j, _)| pair < (i, j)) {
                    first = Some((pair.0, pair.1, d));
                }
            }
        }
    }
    first
}

fn finite(field: &str, value: f64) -> Result<(), ScenarioError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(ScenarioError::NotFinite {
            field: field.to_string(),
            value,
        })
    }
}

fn positive(field: &str, value: f64) -> Result<(), ScenarioError> {
    finite(field, value)?;
    if value > 0.0 {
        Ok(())
    } else {
        Err(ScenarioError::NotPositive {
            field: field.to_string(),
            value,
        })
    }
}

fn non_negative(field: &str, value: f64) -> Result<(), ScenarioError> {
    finite(field, value)?;
    if value >= 0.0 {
        Ok(())
    } else {
        Err(ScenarioError::Negative {
            field: field.to_string(),
            value,
        })
    }
}

fn within(field: &str, value: f64, min: f64, max: f64) -> Result<(), ScenarioError> {
    finite(field, value)?;
    if value >= min && value <= max {
        Ok(())
    } else {
        Err(ScenarioError::OutOfRange {
            field: field.to_string(),
            value,
            min,
            max,
        })
    }
}

/// A position coordinate: finite and within ±[`MAX_COORDINATE`].
fn coordinate(field: &str, value: f64) -> Result<(), ScenarioError> {
    within(field, value, -MAX_COORDINATE, MAX_COORDINATE)
}

/// A length: within `[0, MAX_LENGTH]` (`Negative` below 0).
fn length(field: &str, value: f64) -> Result<(), ScenarioError> {
    non_negative(field, value)?;
    within(field, value, 0.0, MAX_LENGTH)
}

/// A duration: positive and within `[MIN_DURATION, MAX_DURATION]`.
fn duration(field: &str, value: f64) -> Result<(), ScenarioError> {
    positive(field, value)?;
    within(field, value, MIN_DURATION, MAX_DURATION)
}

/// A gain or factor: within `[0, MAX_GAIN]` (`Negative` below 0).
fn gain(field: &str, value: f64) -> Result<(), ScenarioError> {
    non_negative(field, value)?;
    within(field, value, 0.0, MAX_GAIN)
}

fn ordered(
    lower_field: &str,
    lower: f64,
    upper_field: &str,
    upper: f64,
) -> Result<(), ScenarioError> {
    if lower <= upper {
        Ok(())
    } else {
        Err(ScenarioError::InvertedRange {
            lower_field: lower_field.to_string(),
            lower,
            upper_field: upper_field.to_string(),
            upper,
        })
    }
}

/// The TOML parser's error as one line: where (line and column of the start
/// of its span) and why (its message without the quoted source, control
/// characters escaped).
fn syntax_error(text: &str, e: &toml::de::Error) -> ScenarioError {
    let mut start = e.span().map_or(0, |span| span.start).min(text.len());
    while !text.is_char_boundary(start) {
        start -= 1;
    }
    let before = &text[..start];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    let message = e
        .message()
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
        .escape_debug()
        .to_string();
    ScenarioError::Syntax {
        line,
        column,
        message,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn embedded_file_is_the_paper_scenario() {
        let parsed = Scenario::from_toml_str(PAPER_SCENARIO_TOML).unwrap();
        assert_eq!(parsed, Scenario::paper());
        // Every field defaults to the paper's value: the empty file is the paper too.
        assert_eq!(Scenario::from_toml_str("").unwrap(), Scenario::paper());
        Scenario::paper().validate().unwrap();
    }

    #[test]
    fn toml_round_trip() {
        let text = Scenario::paper().to_toml_string().unwrap();
        assert_eq!(Scenario::from_toml_str(&text).unwrap(), Scenario::paper());
    }

    fn invalid(text: &str) -> ScenarioError {
        Scenario::from_toml_str(text).unwrap_err()
    }

    #[test]
    fn bad_files_name_the_field_and_value() {
        assert_eq!(
            invalid("[simulation]\nts = 0.0\n"),
            ScenarioError::NotPositive {
                field: "simulation.ts".into(),
                value: 0.0
            }
        );
        assert_eq!(
            invalid("[avoidance]\nr2_comm = -105.0\n"),
            ScenarioError::NotPositive {
                field: "avoidance.r2_comm".into(),
                value: -105.0
            }
        );
        assert_eq!(
            invalid("[flocking]\nk_f = -0.1\n"),
            ScenarioError::Negative {
                field: "flocking.k_f".into(),
                value: -0.1
            }
        );
        assert!(matches!(
            invalid("[simulation]\nsub_step = 0.03\n"),
            ScenarioError::SubStepDoesNotDivide { sub_step, .. } if sub_step == 0.03
        ));
        assert!(matches!(
            invalid("[simulation]\nsub_step = 1.0\n"),
            ScenarioError::SubStepDoesNotDivide { .. }
        ));
        assert!(matches!(
            invalid("[model]\ntau_v = nan\n"),
            ScenarioError::NotFinite { ref field, value } if field == "model.tau_v" && value.is_nan()
        ));
        assert!(matches!(
            invalid("[model]\nv_min = 16.0\n"),
            ScenarioError::InvertedRange { ref lower_field, lower, .. }
                if lower_field == "model.v_min" && lower == 16.0
        ));
        assert_eq!(invalid("uavs = []\n"), ScenarioError::NoUavs);
        assert_eq!(
            invalid("[[uavs]]\nx = 0.0\ny = 0.0\nh = 50.0\n[[uavs]]\nx = 0.0\ny = 0.0\nh = 60.0\n"),
            ScenarioError::CoincidentUavs {
                first: 0,
                second: 1,
                x: 0.0,
                y: 0.0
            }
        );
        match invalid("[[uavs]]\nx = 110.0\ny = 120.0\nh = 50.0\n") {
            ScenarioError::UavInsideEnvelope {
                uav: 0,
                obstacle: 0,
                distance,
                envelope,
            } => assert_eq!((distance, envelope), (10.0, 15.0)),
            other => panic!("unexpected {other:?}"),
        }
        // Above the obstacle's height is not inside its envelope.
        Scenario::from_toml_str("[[uavs]]\nx = 110.0\ny = 120.0\nh = 150.0\n").unwrap();
        assert!(matches!(
            invalid("[[uavs]]\nx = 0.0\ny = 0.0\nh = 50.0\nv = 20.0\n"),
            ScenarioError::OutOfRange { ref field, value, .. } if field == "uavs[0].v" && value == 20.0
        ));
        assert!(matches!(
            invalid("[[obstacles]]\nx = 1.0\ny = 2.0\nradius = -5.0\n"),
            ScenarioError::Negative { ref field, .. } if field == "obstacles[0].radius"
        ));
        assert_eq!(
            invalid("[flocking]\nve = [0.0, 0.0, 1.0]\n"),
            ScenarioError::ZeroExpectedVelocity {
                ve: [0.0, 0.0, 1.0]
            }
        );
        assert!(matches!(
            invalid("[avoidance]\ntheta_lim = 4.0\n"),
            ScenarioError::OutOfRange { ref field, .. } if field == "avoidance.theta_lim"
        ));
        assert_eq!(
            invalid("[metrics]\nregion_iv = [0, 4]\n"),
            ScenarioError::UnknownRegionObstacle {
                value: 0,
                obstacles: 6
            }
        );
        // The default region in a scenario with fewer obstacles is not an error.
        Scenario::from_toml_str("[[obstacles]]\nx = 300.0\ny = 0.0\nradius = 5.0\n").unwrap();
    }

    #[test]
    fn unknown_fields_and_wrong_types_are_named() {
        let e = invalid("[simulation]\ntss = 0.5\n").to_string();
        assert!(e.contains("unknown field `tss`"), "{e}");
        let e = invalid("[[uavs]]\nx = 0.0\ny = 0.0\nh = 50.0\nspeed = 3.0\n").to_string();
        assert!(e.contains("unknown field `speed`"), "{e}");
        let e = invalid("[simulation]\nintegrator = \"rk5\"\n").to_string();
        assert!(e.contains("rk5"), "{e}");
        let e = invalid("[[uavs]]\nx = 0.0\ny = 0.0\n").to_string();
        assert!(e.contains("missing field `h`"), "{e}");
        let e = invalid("nmae = \"x\"\n").to_string();
        assert!(e.contains("unknown field `nmae`"), "{e}");
    }

    #[test]
    fn io_error_names_the_path() {
        let e = Scenario::from_path(Path::new("/definitely/not/here.toml")).unwrap_err();
        assert!(matches!(e, ScenarioError::Io { .. }));
        assert!(e.to_string().contains("/definitely/not/here.toml"));
    }
}
