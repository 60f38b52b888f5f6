//! Parameters of the MPIO schedule shared by basic MPIO and the modified MPIO.

use loft_core::{Bounds, NonFinitePolicy};
use serde::{Deserialize, Serialize};

use crate::error::MpioError;
use crate::operators::RandomDraws;

/// How often the random global best `X_g` is drawn from the archive (\[A12\]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[non_exhaustive]
pub enum GlobalBestDraw {
    /// One `X_g` per iteration for every leader (seed Step 2: "randomly select
    /// a position ... as the current global best"; default).
    #[default]
    PerIteration,
    /// A fresh `X_g` for every general leader.
    PerPigeon,
}

/// How the velocity limits `V_L`, `V_U` are read on a problem whose box is
/// not the unit box (\[LM3\] in docs/paper-map.md). On `[0, 1]^D` (the
/// paper's decision space) both readings are the same.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[non_exhaustive]
pub enum VelocityScaling {
    /// `V_L` and `V_U` are fractions of each variable's width
    /// `X_U(d) - X_L(d)` (default: the same search behaviour on any box).
    #[default]
    RelativeToWidth,
    /// `V_L` and `V_U` are absolute, the same for every variable.
    Absolute,
}

/// Parameters of the MPIO schedule (seed §4, spec §3) shared by basic MPIO
/// ([`BasicMpio`](crate::BasicMpio)) and the modified MPIO (crate loft-hmpio).
///
/// An unchecked builder: set the fields, then [`check`](Self::check) (or
/// pass it to [`BasicMpio::new`](crate::BasicMpio::new), which checks).
/// [`Default`] is [`paper`](Self::paper), the seed's Table 2:
///
/// | field | paper symbol | default |
/// |---|---|---|
/// | `population` | `N` | 58 |
/// | `max_iterations` | `Nc_max` (`Nc_max^3`) | 20 |
/// | `reduction` | `N_d` | 2 |
/// | `velocity_lower`, `velocity_upper` | `V_L`, `V_U` (Eq. 20) | -0.05, 0.05 |
/// | `velocity_scaling` | — | [`VelocityScaling::RelativeToWidth`] |
/// | `map_compass_factor` | `R` (Eq. 19) | 0.3 |
/// | `transition_factor` | `f_t` (Eq. 19) | 3 |
/// | `recreation_limit` | `K_recreate` (\[A13\]) | 20 |
/// | `global_best_draw` | — (\[A12\]) | [`GlobalBestDraw::PerIteration`] |
/// | `random_draws` | — (\[A3\]) | [`RandomDraws::PerPigeon`] |
/// | `non_finite_policy` | — | [`NonFinitePolicy::Error`] |
///
/// ```
/// use loft_mpio::MpioParams;
/// let p = MpioParams::paper();
/// assert_eq!(p.base_evaluations(), 780);          // Eq. 27, first line
/// assert_eq!(p.final_population(), Some(20));     // Eq. 27, second line
/// let bigger = MpioParams { population: 100, max_iterations: 40, ..MpioParams::paper() };
/// assert_eq!(bigger.check()?.final_population(), 22);
/// let empty = MpioParams { max_iterations: 30, ..MpioParams::paper() };
/// assert!(empty.check().is_err()); // 58 - 2 * 29 = 0 pigeons
/// # Ok::<(), loft_mpio::MpioError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MpioParams {
    /// Initial number of pigeons `N` (Table 2: 58).
    pub population: usize,
    /// Maximum iteration `Nc_max` (the seed's `Nc_max^3`; Table 2: 20):
    /// `Nc = 1` is the initial evaluation, `Nc = 2..=Nc_max` the update rounds.
    pub max_iterations: usize,
    /// Pigeons deleted after every round, `N_d` (Table 2: 2).
    pub reduction: usize,
    /// Lower velocity limit `V_L` of Eq. 20 (Table 2: -0.05).
    pub velocity_lower: f64,
    /// Upper velocity limit `V_U` of Eq. 20 (Table 2: 0.05).
    pub velocity_upper: f64,
    /// Whether `V_L`, `V_U` are relative to each variable's width (default) or absolute.
    pub velocity_scaling: VelocityScaling,
    /// Map-and-compass factor `R` of Eq. 19 (Table 2: 0.3).
    pub map_compass_factor: f64,
    /// Transition factor `f_t` of Eq. 19 (Table 2: 3).
    pub transition_factor: f64,
    /// Re-creations of an infeasible pigeon per round, `K_recreate` (\[A13\], default 20).
    pub recreation_limit: usize,
    /// One random global best per iteration (default) or per pigeon (\[A12\]).
    pub global_best_draw: GlobalBestDraw,
    /// Scalar `rand` per pigeon (default) or per dimension (\[A3\]).
    pub random_draws: RandomDraws,
    /// What the evaluator does with non-finite objective values (default: error).
    pub non_finite_policy: NonFinitePolicy,
}

impl Default for MpioParams {
    /// [`MpioParams::paper`].
    fn default() -> Self {
        Self::paper()
    }
}

impl MpioParams {
    /// The seed's Table 2 (shared "Modified MPIO/MPIO" part): `N = 58`,
    /// `Nc_max = 20`, `N_d = 2`, `V_U = -V_L = 0.05`, `R = 0.3`, `f_t = 3`, with
    /// the spec's defaults for what the paper leaves open.
    pub fn paper() -> Self {
        Self {
            population: 58,
            max_iterations: 20,
            reduction: 2,
            velocity_lower: -0.05,
            velocity_upper: 0.05,
            velocity_scaling: VelocityScaling::RelativeToWidth,
            map_compass_factor: 0.3,
            transition_factor: 3.0,
            recreation_limit: 20,
            global_best_draw: GlobalBestDraw::PerIteration,
            random_draws: RandomDraws::PerPigeon,
            non_finite_policy: NonFinitePolicy::Error,
        }
    }

    /// The paper's parameters with the schedule sized for a budget: see
    /// [`fit_to_budget`](Self::fit_to_budget).
    ///
    /// ```
    /// use loft_mpio::MpioParams;
    /// // Table 2 is the schedule of its own budget:
    /// let p = MpioParams::for_budget(780, 20)?;
    /// assert_eq!((p.population, p.max_iterations), (58, 20));
    /// // The generic comparisons at 25,000 evaluations:
    /// let q = MpioParams::for_budget(25_000, 100)?;
    /// assert_eq!((q.population, q.max_iterations, q.base_evaluations()), (330, 116, 24_940));
    /// # Ok::<(), loft_mpio::MpioError>(())
    /// ```
    ///
    /// # Errors
    /// As [`fit_to_budget`](Self::fit_to_budget).
    pub fn for_budget(evaluations: u64, final_population: usize) -> Result<Self, MpioError> {
        Self::paper().fit_to_budget(evaluations, final_population)
    }

    /// Sizes the schedule for an evaluation budget, keeping `N_d` and every
    /// other parameter: the final population is `final_population` and the
    /// number of rounds `K = Nc_max - 1` is the largest with
    /// `base_evaluations = (K + 1) F + N_d K (K + 1) / 2 <= evaluations`
    /// (Eq. 27 with `F = N - N_d (Nc_max - 1)`), so `N = F + N_d K`. The budget
    /// left unused is less than one more round. With `N_d = 0` the population
    /// stays `F` and `Nc_max = floor(evaluations / F)`.
    ///
    /// # Errors
    /// [`MpioError::EmptyPopulation`] if `final_population == 0`;
    /// [`MpioError::BudgetTooSmall`] if `evaluations < final_population`.
    pub fn fit_to_budget(
        mut self,
        evaluations: u64,
        final_population: usize,
    ) -> Result<Self, MpioError> {
        if final_population == 0 {
            return Err(MpioError::EmptyPopulation);
        }
        if evaluations < final_population as u64 {
            return Err(MpioError::BudgetTooSmall {
                evaluations,
                final_population,
            });
        }
        let rounds = max_rounds(
            evaluations,
            final_population as u128,
            self.reduction as u128,
        );
        self.population = final_population + self.reduction * rounds as usize;
        self.max_iterations = rounds as usize + 1;
        Ok(self)
    }

    /// Base evaluations of the whole schedule (Eq. 27, first line):
    /// `N Nc_max - N_d Nc_max (Nc_max - 1) / 2` = 780 for Table 2. For
    /// parameters that fail [`check`](Self::check) it counts each round's
    /// population as at least 0.
    pub fn base_evaluations(&self) -> u64 {
        // Closed form of sum_{k < Nc_max} max(0, N - N_d k): the first m terms
        // are positive, m = min(Nc_max, ceil(N / N_d)). A loop over the rounds
        // would take seconds for the schedules of huge budgets.
        let (n, d, rounds) = (
            self.population as u128,
            self.reduction as u128,
            self.max_iterations as u128,
        );
        let positive = if d == 0 {
            rounds
        } else {
            rounds.min(n.div_ceil(d))
        };
        let total = positive * n - d * positive * positive.saturating_sub(1) / 2;
        total.min(u64::MAX as u128) as u64
    }

    /// The final population `N - N_d (Nc_max - 1)` (Eq. 27, second line), or
    /// `None` if the schedule would leave fewer than one pigeon.
    pub fn final_population(&self) -> Option<usize> {
        let deleted = (self.reduction as u128) * (self.max_iterations.max(1) as u128 - 1);
        let remaining = (self.population as u128).checked_sub(deleted)?;
        (remaining >= 1).then_some(remaining as usize)
    }

    /// Checks the parameters.
    ///
    /// # Errors
    /// [`MpioError::EmptyPopulation`], [`MpioError::NoIterations`],
    /// [`MpioError::PopulationExhausted`], [`MpioError::VelocityLimits`],
    /// [`MpioError::MapCompassFactor`] or [`MpioError::TransitionFactor`].
    pub fn check(&self) -> Result<ValidMpioParams, MpioError> {
        if self.population == 0 {
            return Err(MpioError::EmptyPopulation);
        }
        if self.max_iterations == 0 {
            return Err(MpioError::NoIterations);
        }
        let final_population = self
            .final_population()
            .ok_or(MpioError::PopulationExhausted {
                population: self.population,
                reduction: self.reduction,
                max_iterations: self.max_iterations,
            })?;
        if !(self.velocity_lower.is_finite()
            && self.velocity_upper.is_finite()
            && self.velocity_lower <= self.velocity_upper)
        {
            return Err(MpioError::VelocityLimits {
                lower: self.velocity_lower,
                upper: self.velocity_upper,
            });
        }
        if !(self.map_compass_factor.is_finite() && self.map_compass_factor >= 0.0) {
            return Err(MpioError::MapCompassFactor {
                value: self.map_compass_factor,
            });
        }
        if !(self.transition_factor.is_finite() && self.transition_factor >= 0.0) {
            return Err(MpioError::TransitionFactor {
                value: self.transition_factor,
            });
        }
        Ok(ValidMpioParams {
            params: self.clone(),
            final_population,
        })
    }
}

/// The largest `K` with `(K + 1) F + N_d K (K + 1) / 2 <= E`, given `E >= F >= 1`.
fn max_rounds(evaluations: u64, final_population: u128, reduction: u128) -> u128 {
    let cost = |k: u128| (k + 1) * final_population + reduction * k * (k + 1) / 2;
    let budget = evaluations as u128;
    // Root of (N_d / 2) K² + (F + N_d / 2) K + F - E = 0 as a first guess,
    // then exact integer correction (the float guess is off by at most a few).
    let (a, b, c) = (
        reduction as f64 / 2.0,
        final_population as f64 + reduction as f64 / 2.0,
        final_population as f64 - budget as f64,
    );
    let guess = if a == 0.0 {
        -c / b
    } else {
        (-b + (b * b - 4.0 * a * c).sqrt()) / (2.0 * a)
    };
    let mut k = guess.max(0.0).floor() as u128;
    while k > 0 && cost(k) > budget {
        k -= 1;
    }
    while cost(k + 1) <= budget {
        k += 1;
    }
    k
}

/// Checked [`MpioParams`], with the derived quantities of the schedule.
#[derive(Debug, Clone, PartialEq)]
pub struct ValidMpioParams {
    params: MpioParams,
    final_population: usize,
}

impl ValidMpioParams {
    /// The parameters.
    pub fn params(&self) -> &MpioParams {
        &self.params
    }

    /// Base evaluations of the whole schedule (780 for Table 2).
    pub fn base_evaluations(&self) -> u64 {
        self.params.base_evaluations()
    }

    /// Pigeons left at the end of the schedule, `N - N_d (Nc_max - 1) >= 1`.
    pub fn final_population(&self) -> usize {
        self.final_population
    }

    /// Per-variable velocity limits `(V_L(d), V_U(d))` on `bounds`, following
    /// [`VelocityScaling`].
    pub fn velocity_limits(&self, bounds: &Bounds) -> (Vec<f64>, Vec<f64>) {
        (0..bounds.len())
            .map(|j| self.velocity_limit(bounds, j))
            .unzip()
    }

    /// The velocity limits `(V_L(j), V_U(j))` of variable `j` of `bounds`.
    pub fn velocity_limit(&self, bounds: &Bounds, j: usize) -> (f64, f64) {
        let p = &self.params;
        match p.velocity_scaling {
            VelocityScaling::RelativeToWidth => {
                let w = bounds.width(j);
                (p.velocity_lower * w, p.velocity_upper * w)
            }
            VelocityScaling::Absolute => (p.velocity_lower, p.velocity_upper),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_2_schedule() {
        let p = MpioParams::paper().check().unwrap();
        assert_eq!(p.base_evaluations(), 780);
        assert_eq!(p.final_population(), 20);
        // Eq. 27 closed form.
        let (n, nc, nd) = (58u64, 20u64, 2u64);
        assert_eq!(n * nc - nd * nc * (nc - 1) / 2, 780);
    }

    #[test]
    fn typed_errors_name_the_parameter() {
        let base = MpioParams::paper();
        assert_eq!(
            MpioParams {
                population: 0,
                ..base.clone()
            }
            .check(),
            Err(MpioError::EmptyPopulation)
        );
        assert_eq!(
            MpioParams {
                max_iterations: 0,
                ..base.clone()
            }
            .check(),
            Err(MpioError::NoIterations)
        );
        assert_eq!(
            MpioParams {
                max_iterations: 30,
                ..base.clone()
            }
            .check(),
            Err(MpioError::PopulationExhausted {
                population: 58,
                reduction: 2,
                max_iterations: 30
            })
        );
        // Exactly one pigeon left is fine: 58 - 3 * 19 = 1.
        assert_eq!(
            MpioParams {
                reduction: 3,
                ..base.clone()
            }
            .check()
            .unwrap()
            .final_population(),
            1
        );
        assert!(matches!(
            MpioParams {
                velocity_lower: 0.1,
                ..base.clone()
            }
            .check(),
            Err(MpioError::VelocityLimits { .. })
        ));
        assert!(matches!(
            MpioParams {
                velocity_upper: f64::NAN,
                ..base.clone()
            }
            .check(),
            Err(MpioError::VelocityLimits { .. })
        ));
        assert!(matches!(
            MpioParams {
                map_compass_factor: -0.1,
                ..base.clone()
            }
            .check(),
            Err(MpioError::MapCompassFactor { .. })
        ));
        assert!(matches!(
            MpioParams {
                transition_factor: f64::NAN,
                ..base
            }
            .check(),
            Err(MpioError::TransitionFactor { .. })
        ));
    }

    #[test]
    fn fit_to_budget_is_the_largest_schedule_within_the_budget() {
        for evaluations in [20u64, 21, 100, 779, 780, 781, 5_000, 25_000, 1_000_000] {
            for final_population in [1usize, 7, 20, 100] {
                for reduction in [0usize, 1, 2, 5] {
                    let base = MpioParams {
                        reduction,
                        ..MpioParams::paper()
                    };
                    let fitted = base.fit_to_budget(evaluations, final_population);
                    if evaluations < final_population as u64 {
                        assert!(matches!(fitted, Err(MpioError::BudgetTooSmall { .. })));
                        continue;
                    }
                    let p = fitted.unwrap();
                    let valid = p.check().unwrap();
                    assert_eq!(valid.final_population(), final_population);
                    assert!(p.base_evaluations() <= evaluations);
                    let one_more = MpioParams {
                        population: p.population + reduction,
                        max_iterations: p.max_iterations + 1,
                        ..p.clone()
                    };
                    assert!(one_more.base_evaluations() > evaluations);
                }
            }
        }
        assert_eq!(
            MpioParams::paper().fit_to_budget(10, 0),
            Err(MpioError::EmptyPopulation)
        );
    }

    #[test]
    fn velocity_limits_scale_with_width_by_default() {
        let bounds = Bounds::new(vec![0.0, -5.0], vec![1.0, 5.0]).unwrap();
        let p = MpioParams::paper().check().unwrap();
        let (lo, hi) = p.velocity_limits(&bounds);
        assert_eq!(lo, vec![-0.05, -0.5]);
        assert_eq!(hi, vec![0.05, 0.5]);
        let abs = MpioParams {
            velocity_scaling: VelocityScaling::Absolute,
            ..MpioParams::paper()
        }
        .check()
        .unwrap();
        assert_eq!(abs.velocity_limits(&bounds).1, vec![0.05, 0.05]);
    }
}
