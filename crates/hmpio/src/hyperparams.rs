//! Parameters of the modified MPIO.

use loft_mpio::{MpioParams, ValidMpioParams};
use serde::{Deserialize, Serialize};

use crate::error::HmpioError;
use crate::learning::{HierarchicalLearning, LearningNoise};

/// Parameters of the modified MPIO (seed §4, spec §3): the schedule and
/// leader parameters shared with basic MPIO, plus the hierarchy.
///
/// An unchecked builder; [`Default`] is [`paper`](Self::paper), the seed's
/// Table 2: the shared part as [`MpioParams::paper`] (`N = 58`,
/// `Nc_max = 20`, `N_d = 2`, `V_U = -V_L = 0.05`, `R = 0.3`, `f_t = 3`,
/// `K_recreate = 20`) and
///
/// | field | paper symbol | default |
/// |---|---|---|
/// | `leader_fraction` | `p1` | 0.9 |
/// | `learning_error` | `e` (Eq. 21) | 0.01 |
/// | `learning_strength` | `s_l` (Eq. 21) | 2 |
/// | `learning_noise` | — (\[A6\]) | [`LearningNoise::Positive`] |
///
/// ```
/// use loft_hmpio::ModifiedMpioParams;
/// let p = ModifiedMpioParams::paper();
/// assert_eq!(p.base_evaluations(), 780);
/// let q = ModifiedMpioParams { leader_fraction: 1.5, ..ModifiedMpioParams::paper() };
/// assert!(q.check().is_err());
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ModifiedMpioParams {
    /// The parameters shared with basic MPIO.
    pub shared: MpioParams,
    /// Percentage of general leaders `p1` in `(0, 1]`: the pigeons of rank
    /// `N_0^i <= ceil(p1 N)` are general leaders (Table 2: 0.9).
    pub leader_fraction: f64,
    /// Learning error `e` of Eq. 21 (Table 2: 0.01).
    pub learning_error: f64,
    /// Learning strength `s_l`: lessons per follower and round (Table 2: 2).
    pub learning_strength: usize,
    /// Distribution of `rand` in `e · rand`.
    pub learning_noise: LearningNoise,
}

impl Default for ModifiedMpioParams {
    /// [`ModifiedMpioParams::paper`].
    fn default() -> Self {
        Self::paper()
    }
}

impl ModifiedMpioParams {
    /// The seed's Table 2: `N 58, Nc_max 20, N_d 2, V ±0.05, R 0.3, f_t 3,
    /// p1 0.9, e 0.01, s_l 2`.
    pub fn paper() -> Self {
        Self {
            shared: MpioParams::paper(),
            leader_fraction: 0.9,
            learning_error: 0.01,
            learning_strength: 2,
            learning_noise: LearningNoise::Positive,
        }
    }

    /// Table 2 with the schedule sized for a budget, as
    /// [`MpioParams::fit_to_budget`] (keeps `N_d` and the rest).
    ///
    /// ```
    /// use loft_hmpio::ModifiedMpioParams;
    /// let p = ModifiedMpioParams::for_budget(25_000, 100)?;
    /// assert_eq!((p.shared.population, p.shared.max_iterations), (330, 116));
    /// assert_eq!(p.base_evaluations(), 24_940);
    /// # Ok::<(), loft_hmpio::HmpioError>(())
    /// ```
    ///
    /// # Errors
    /// As [`MpioParams::fit_to_budget`].
    pub fn for_budget(evaluations: u64, final_population: usize) -> Result<Self, HmpioError> {
        Self::paper().fit_to_budget(evaluations, final_population)
    }

    /// These parameters with the schedule sized for a budget
    /// ([`MpioParams::fit_to_budget`]).
    ///
    /// # Errors
    /// As [`MpioParams::fit_to_budget`].
    pub fn fit_to_budget(
        mut self,
        evaluations: u64,
        final_population: usize,
    ) -> Result<Self, HmpioError> {
        self.shared = self.shared.fit_to_budget(evaluations, final_population)?;
        Ok(self)
    }

    /// Base evaluations of the schedule (Eq. 27; 780 for Table 2).
    pub fn base_evaluations(&self) -> u64 {
        self.shared.base_evaluations()
    }

    /// The final population `N - N_d (Nc_max - 1)`, if at least 1.
    pub fn final_population(&self) -> Option<usize> {
        self.shared.final_population()
    }

    /// Checks the parameters.
    ///
    /// # Errors
    /// [`HmpioError::Shared`] (see [`MpioParams::check`]),
    /// [`HmpioError::LeaderFraction`] or [`HmpioError::LearningError`].
    pub fn check(&self) -> Result<ValidModifiedMpioParams, HmpioError> {
        let shared = self.shared.check()?;
        let p1 = self.leader_fraction;
        if !(p1 > 0.0 && p1 <= 1.0) {
            return Err(HmpioError::LeaderFraction { value: p1 });
        }
        let e = self.learning_error;
        if !(e.is_finite() && e >= 0.0) {
            return Err(HmpioError::LearningError { value: e });
        }
        Ok(ValidModifiedMpioParams {
            shared,
            learning: HierarchicalLearning {
                leader_fraction: p1,
                learning_error: e,
                learning_strength: self.learning_strength,
                learning_noise: self.learning_noise,
            },
            params: self.clone(),
        })
    }
}

/// Checked [`ModifiedMpioParams`].
#[derive(Debug, Clone, PartialEq)]
pub struct ValidModifiedMpioParams {
    params: ModifiedMpioParams,
    shared: ValidMpioParams,
    learning: HierarchicalLearning,
}

impl ValidModifiedMpioParams {
    /// The parameters.
    pub fn params(&self) -> &ModifiedMpioParams {
        &self.params
    }

    /// The checked shared part.
    pub fn shared(&self) -> &ValidMpioParams {
        &self.shared
    }

    /// The hierarchy (leaders and Eq. 21).
    pub fn learning(&self) -> &HierarchicalLearning {
        &self.learning
    }

    /// Base evaluations of the schedule (780 for Table 2).
    pub fn base_evaluations(&self) -> u64 {
        self.shared.base_evaluations()
    }

    /// Pigeons left at the end (20 for Table 2).
    pub fn final_population(&self) -> usize {
        self.shared.final_population()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use loft_mpio::MpioError;

    #[test]
    fn leader_fraction_outside_unit_interval_is_an_error() {
        for value in [0.0, -0.1, 1.0 + 1e-12, f64::NAN, f64::INFINITY] {
            let p = ModifiedMpioParams {
                leader_fraction: value,
                ..ModifiedMpioParams::paper()
            };
            assert!(
                matches!(p.check(), Err(HmpioError::LeaderFraction { .. })),
                "{value}"
            );
        }
        let one = ModifiedMpioParams {
            leader_fraction: 1.0,
            ..ModifiedMpioParams::paper()
        };
        assert!(one.check().is_ok());
    }

    #[test]
    fn other_errors_are_typed() {
        let p = ModifiedMpioParams {
            learning_error: -1.0,
            ..ModifiedMpioParams::paper()
        };
        assert!(matches!(p.check(), Err(HmpioError::LearningError { .. })));
        let mut q = ModifiedMpioParams::paper();
        q.shared.reduction = 4; // 58 - 4 * 19 < 1
        assert!(matches!(
            q.check(),
            Err(HmpioError::Shared(MpioError::PopulationExhausted { .. }))
        ));
        let mut r = ModifiedMpioParams::paper();
        r.shared.velocity_lower = 0.1;
        assert!(matches!(
            r.check(),
            Err(HmpioError::Shared(MpioError::VelocityLimits { .. }))
        ));
    }

    #[test]
    fn table_2_schedule() {
        let p = ModifiedMpioParams::paper().check().unwrap();
        assert_eq!(p.base_evaluations(), 780);
        assert_eq!(p.final_population(), 20);
    }
}
