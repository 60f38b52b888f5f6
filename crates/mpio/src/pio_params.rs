//! Parameters of the original single-objective PIO (spec §1).

use serde::{Deserialize, Serialize};

use crate::error::PioError;
use crate::operators::RandomDraws;

/// How `landmark_iterations` (`Nc2_max`) is counted (\[A37\]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[non_exhaustive]
pub enum LandmarkSchedule {
    /// `Nc2_max` is the last iteration: the landmark operator runs for
    /// `Nc1_max < Nc <= Nc2_max` (the seed's wording; default).
    #[default]
    Cumulative,
    /// `Nc2_max` is the number of landmark iterations after the `Nc1_max`
    /// map-and-compass iterations (the 2014 paper's separate counts).
    Separate,
}

/// Parameters of the original PIO (Duan & Qiao 2014), the single-objective
/// reference of the pigeon operators. An unchecked builder; the defaults
/// ([`Default`]) are ours, since the seed gives no PIO parameters
/// (\[LM10\] in docs/paper-map.md):
///
/// | field | symbol | default |
/// |---|---|---|
/// | `population` | `N` | 30 |
/// | `map_compass_iterations` | `Nc1_max` | 150 |
/// | `landmark_iterations` | `Nc2_max` | 200 (cumulative: 50 landmark iterations) |
/// | `landmark_schedule` | — (\[A37\]) | [`LandmarkSchedule::Cumulative`] |
/// | `map_compass_factor` | `R` (Eq. 1) | 0.3 (the seed's value) |
/// | `random_draws` | — (\[A3\]) | [`RandomDraws::PerPigeon`] |
/// | `legacy_np_factor` | — (\[A1\]) | `false` (normalised weighted mean) |
/// | `weight_epsilon` | `ε` in `W = 1 / (fitness + ε)` | 1e-12 |
/// | `initial_velocity_lower/upper` | — | 0, 1 (the 2014 code's `U[0, 1]`) |
///
/// ```
/// use loft_mpio::PioParams;
/// let p = PioParams { population: 10, ..PioParams::default() };
/// assert_eq!(p.check()?.total_iterations(), 200);
/// # Ok::<(), loft_mpio::PioError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PioParams {
    /// Number of pigeons `N`.
    pub population: usize,
    /// Iterations of the map-and-compass operator, `Nc1_max` (Eq. 1).
    pub map_compass_iterations: usize,
    /// `Nc2_max`: the last iteration (cumulative, default) or the number of
    /// landmark iterations (separate), see [`LandmarkSchedule`].
    pub landmark_iterations: usize,
    /// How `landmark_iterations` is counted.
    pub landmark_schedule: LandmarkSchedule,
    /// Map-and-compass factor `R` of Eq. 1.
    pub map_compass_factor: f64,
    /// Scalar `rand` per pigeon (default) or per dimension.
    pub random_draws: RandomDraws,
    /// Use the 2014 centre `Σ W X / (N_p Σ W)` instead of the weighted mean.
    pub legacy_np_factor: bool,
    /// `ε` of the landmark weight `W = 1 / (fitness + ε)` (Eq. 2).
    pub weight_epsilon: f64,
    /// Lower end of the initial velocity range.
    pub initial_velocity_lower: f64,
    /// Upper end of the initial velocity range.
    pub initial_velocity_upper: f64,
}

impl Default for PioParams {
    fn default() -> Self {
        Self {
            population: 30,
            map_compass_iterations: 150,
            landmark_iterations: 200,
            landmark_schedule: LandmarkSchedule::Cumulative,
            map_compass_factor: 0.3,
            random_draws: RandomDraws::PerPigeon,
            legacy_np_factor: false,
            weight_epsilon: 1e-12,
            initial_velocity_lower: 0.0,
            initial_velocity_upper: 1.0,
        }
    }
}

impl PioParams {
    /// Checks the parameters.
    ///
    /// # Errors
    /// [`PioError::EmptyPopulation`], [`PioError::Iterations`],
    /// [`PioError::MapCompassFactor`], [`PioError::WeightEpsilon`] or
    /// [`PioError::InitialVelocity`].
    pub fn check(&self) -> Result<ValidPioParams, PioError> {
        if self.population == 0 {
            return Err(PioError::EmptyPopulation);
        }
        if self.landmark_schedule == LandmarkSchedule::Cumulative
            && self.landmark_iterations < self.map_compass_iterations
        {
            return Err(PioError::Iterations {
                map_compass: self.map_compass_iterations,
                landmark_end: self.landmark_iterations,
            });
        }
        if !(self.map_compass_factor.is_finite() && self.map_compass_factor >= 0.0) {
            return Err(PioError::MapCompassFactor {
                value: self.map_compass_factor,
            });
        }
        if !(self.weight_epsilon.is_finite() && self.weight_epsilon > 0.0) {
            return Err(PioError::WeightEpsilon {
                value: self.weight_epsilon,
            });
        }
        if !(self.initial_velocity_lower.is_finite()
            && self.initial_velocity_upper.is_finite()
            && self.initial_velocity_lower <= self.initial_velocity_upper)
        {
            return Err(PioError::InitialVelocity {
                lower: self.initial_velocity_lower,
                upper: self.initial_velocity_upper,
            });
        }
        Ok(ValidPioParams(self.clone()))
    }
}

/// Checked [`PioParams`].
#[derive(Debug, Clone, PartialEq)]
pub struct ValidPioParams(PioParams);

impl ValidPioParams {
    /// The parameters.
    pub fn params(&self) -> &PioParams {
        &self.0
    }

    /// The last iteration of the landmark phase (`Nc2_max`, cumulative).
    pub fn total_iterations(&self) -> usize {
        match self.0.landmark_schedule {
            LandmarkSchedule::Cumulative => self.0.landmark_iterations,
            LandmarkSchedule::Separate => {
                self.0.map_compass_iterations + self.0.landmark_iterations
            }
        }
    }
}
