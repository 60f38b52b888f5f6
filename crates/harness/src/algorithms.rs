//! The algorithms the harness compares, and the equal-budget rule (Eq. 27).
//!
//! Every comparison gives each optimizer the **same number of base
//! evaluations**: the modified MPIO's schedule sets it (Eq. 27: `N Nc_max -
//! N_d Nc_max (Nc_max - 1) / 2` = 780 for Table 2), basic MPIO runs the same
//! schedule, and NSGA-II runs with a population equal to the MPIO's final
//! population until it has used that many evaluations. Re-creations of
//! infeasible pigeons ([A13]) are counted separately and not charged.

use loft_core::{Budget, Optimizer};
use loft_hmpio::{ModifiedMpio, ModifiedMpioParams};
use loft_mpio::{BasicMpio, MpioParams};
use loft_nsga2::{Nsga2, Nsga2Params};
use serde::{Deserialize, Serialize};

use crate::error::{HarnessError, Result};

/// An algorithm (or controller) of the comparisons.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
#[non_exhaustive]
pub enum Algorithm {
    /// The modified MPIO with hierarchical learning (the paper's method).
    Hmpio,
    /// Basic MPIO.
    Mpio,
    /// NSGA-II (Deb et al. 2002).
    Nsga2,
    /// No optimization: constant weights w = 1 (flocking baseline only).
    Constant,
}

impl Algorithm {
    /// Every algorithm, in report order (the reference first).
    pub const ALL: [Algorithm; 4] = [Self::Hmpio, Self::Mpio, Self::Nsga2, Self::Constant];
    /// The three optimizers.
    pub const OPTIMIZERS: [Algorithm; 3] = [Self::Hmpio, Self::Mpio, Self::Nsga2];
    /// The reference of every significance test.
    pub const REFERENCE: Algorithm = Self::Hmpio;

    /// The name used on the command line and in reports.
    pub fn name(&self) -> &'static str {
        match self {
            Self::Hmpio => "hmpio",
            Self::Mpio => "mpio",
            Self::Nsga2 => "nsga2",
            Self::Constant => "constant",
        }
    }

    /// One line for `loft list`.
    pub fn description(&self) -> &'static str {
        match self {
            Self::Hmpio => "modified MPIO with hierarchical learning (Qiu & Duan, the paper's method)",
            Self::Mpio => "basic multi-objective pigeon-inspired optimization (modified MPIO with p1 = 1, [A30])",
            Self::Nsga2 => "NSGA-II (Deb et al. 2002), population = the MPIO's final population",
            Self::Constant => "no optimization: constant weights w = 1 (flocking baseline only)",
        }
    }

    /// Parses a name.
    ///
    /// # Errors
    /// [`HarnessError::UnknownAlgorithm`] listing the known names.
    ///
    /// ```
    /// use loft_harness::Algorithm;
    /// assert_eq!(Algorithm::parse("nsga2")?, Algorithm::Nsga2);
    /// assert!(Algorithm::parse("pso").is_err());
    /// # Ok::<(), loft_harness::HarnessError>(())
    /// ```
    pub fn parse(name: &str) -> Result<Self> {
        Self::ALL
            .into_iter()
            .find(|a| a.name() == name.trim().to_ascii_lowercase())
            .ok_or_else(|| HarnessError::UnknownAlgorithm {
                name: name.into(),
                known: Self::ALL.map(|a| a.name()).join(", "),
            })
    }

    /// Parses a comma-separated list, in order. A name given twice is an
    /// error, as a problem given twice to `--problems` is.
    ///
    /// # Errors
    /// [`HarnessError::UnknownAlgorithm`] for the first unknown name, and
    /// [`HarnessError::InvalidOption`] for a duplicate or an empty list.
    pub fn parse_list(text: &str) -> Result<Vec<Self>> {
        let mut list = Vec::new();
        for name in text.split(',').map(str::trim).filter(|s| !s.is_empty()) {
            let a = Self::parse(name)?;
            if list.contains(&a) {
                return Err(HarnessError::InvalidOption {
                    option: "--algorithms".into(),
                    value: text.into(),
                    reason: format!("`{a}` is named twice; name each algorithm once"),
                });
            }
            list.push(a);
        }
        if list.is_empty() {
            return Err(HarnessError::InvalidOption {
                option: "--algorithms".into(),
                value: text.into(),
                reason: "name at least one algorithm".into(),
            });
        }
        Ok(list)
    }
}

impl std::fmt::Display for Algorithm {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// The equal-budget rule of a comparison (Eq. 27).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct EqualBudget {
    /// Base evaluations per optimizer run (= the modified MPIO's schedule).
    pub base_evaluations: u64,
    /// The MPIO's final population = NSGA-II's population.
    pub final_population: usize,
    /// The modified MPIO's initial population `N`.
    pub mpio_population: usize,
    /// The modified MPIO's `Nc_max`.
    pub mpio_iterations: usize,
    /// The modified MPIO's `N_d`.
    pub mpio_reduction: usize,
    /// Whether this is the paper's Table 2 (NSGA-II preset `paper_equal_budget`)
    /// or a schedule sized for a requested budget.
    pub paper: bool,
}

impl EqualBudget {
    /// The paper's budget: Table 2's modified MPIO, 780 base evaluations,
    /// final population 20.
    ///
    /// ```
    /// let b = loft_harness::EqualBudget::paper();
    /// assert_eq!((b.base_evaluations, b.final_population), (780, 20));
    /// ```
    pub fn paper() -> Self {
        let p = ModifiedMpioParams::paper();
        Self::from_params(&p, true)
    }

    /// The modified MPIO's schedule sized for `evaluations` with
    /// `final_population` survivors ([`ModifiedMpioParams::for_budget`]);
    /// its base evaluations (at most `evaluations`) become everyone's budget.
    ///
    /// # Errors
    /// [`HarnessError::InvalidOption`] for a budget that cannot hold the
    /// final population.
    pub fn for_evaluations(evaluations: u64, final_population: usize) -> Result<Self> {
        let p = ModifiedMpioParams::for_budget(evaluations, final_population).map_err(|e| {
            HarnessError::InvalidOption {
                option: "--evaluations".into(),
                value: evaluations.to_string(),
                reason: format!("with --population {final_population}: {e}"),
            }
        })?;
        Ok(Self::from_params(&p, false))
    }

    fn from_params(p: &ModifiedMpioParams, paper: bool) -> Self {
        Self {
            base_evaluations: p.base_evaluations(),
            final_population: p.final_population().unwrap_or(1),
            mpio_population: p.shared.population,
            mpio_iterations: p.shared.max_iterations,
            mpio_reduction: p.shared.reduction,
            paper,
        }
    }

    /// The rule in words, printed in every report.
    pub fn rule(&self) -> String {
        format!(
            "Equal budgets (Eq. 27): every optimizer gets the modified MPIO's {} base evaluations per run \
             (N = {}, N_d = {}, Nc_max = {}: N·Nc_max − N_d·Nc_max(Nc_max−1)/2 = {}, final population {}). \
             Basic MPIO runs the same schedule; NSGA-II (population {}, {}) stops at {} base evaluations. \
             Re-creations of infeasible pigeons are counted separately and not charged to the budget. \
             The constant-weights baseline evaluates nothing.",
            self.base_evaluations,
            self.mpio_population,
            self.mpio_reduction,
            self.mpio_iterations,
            self.base_evaluations,
            self.final_population,
            self.final_population,
            if self.paper {
                "preset paper_equal_budget: Deb flavour, η_c = η_m = 20"
            } else {
                "Deb flavour, η_c = η_m = 20"
            },
            self.base_evaluations,
        )
    }

    /// The optimizer of `algorithm` under this budget, with the budget to pass
    /// to `run`. The constant baseline is not built here (it lives in
    /// loft-flock); use [`crate::flocking`] for it.
    ///
    /// # Errors
    /// [`HarnessError::Optimizer`] if parameters are rejected;
    /// [`HarnessError::InvalidOption`] for [`Algorithm::Constant`].
    pub fn optimizer(&self, algorithm: Algorithm) -> Result<(Box<dyn Optimizer>, Budget)> {
        let fail = |e: crate::error::BoxedError| HarnessError::Configuration {
            algorithm: algorithm.name().into(),
            source: e,
        };
        let mpio = || -> MpioParams {
            MpioParams {
                population: self.mpio_population,
                max_iterations: self.mpio_iterations,
                reduction: self.mpio_reduction,
                ..MpioParams::paper()
            }
        };
        Ok(match algorithm {
            Algorithm::Hmpio => {
                let params = ModifiedMpioParams {
                    shared: mpio(),
                    ..ModifiedMpioParams::paper()
                };
                let o = ModifiedMpio::new(params).map_err(|e| fail(e.into()))?;
                (Box::new(o), Budget::unlimited())
            }
            Algorithm::Mpio => {
                let o = BasicMpio::new(mpio()).map_err(|e| fail(e.into()))?;
                (Box::new(o), Budget::unlimited())
            }
            Algorithm::Nsga2 => {
                let params = if self.paper {
                    Nsga2Params::paper_equal_budget()
                } else {
                    Nsga2Params::new()
                        .population(self.final_population)
                        .crossover_eta(20.0)
                        .mutation_eta(20.0)
                };
                let o = Nsga2::new(params).map_err(|e| fail(e.into()))?;
                (Box::new(o), Budget::evaluations(self.base_evaluations))
            }
            Algorithm::Constant => {
                return Err(HarnessError::InvalidOption {
                    option: "--algorithms".into(),
                    value: "constant".into(),
                    reason: "the constant-weights baseline only flies the UAV swarm \
                             (loft paper, fly, snapshot)"
                        .into(),
                })
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_lists_are_checked() {
        for a in Algorithm::ALL {
            assert_eq!(Algorithm::parse(a.name()).unwrap(), a);
        }
        assert_eq!(Algorithm::parse(" HMPIO ").unwrap(), Algorithm::Hmpio);
        let e = Algorithm::parse("pso").unwrap_err().to_string();
        assert_eq!(
            e,
            "unknown algorithm `pso` (known: hmpio, mpio, nsga2, constant)"
        );
        assert_eq!(
            Algorithm::parse_list("nsga2, mpio").unwrap(),
            vec![Algorithm::Nsga2, Algorithm::Mpio]
        );
        let e = Algorithm::parse_list("nsga2, mpio,NSGA2")
            .unwrap_err()
            .to_string();
        assert!(e.contains("`nsga2` is named twice"), "{e}");
        assert!(Algorithm::parse_list(" , ").is_err());
    }

    #[test]
    fn the_paper_budget_is_780_and_sized_budgets_never_exceed_the_request() {
        let b = EqualBudget::paper();
        assert_eq!(
            (b.mpio_population, b.mpio_iterations, b.mpio_reduction),
            (58, 20, 2)
        );
        assert!(b.rule().contains("780 base evaluations"));
        let g = EqualBudget::for_evaluations(25_000, 100).unwrap();
        assert_eq!(g.base_evaluations, 24_940);
        assert!(g.base_evaluations <= 25_000);
        assert!(EqualBudget::for_evaluations(10, 100).is_err());
        for a in Algorithm::OPTIMIZERS {
            let (o, budget) = b.optimizer(a).unwrap();
            assert_eq!(o.name(), a.name());
            assert_eq!(budget.max_evaluations.is_some(), a == Algorithm::Nsga2);
        }
        assert!(b.optimizer(Algorithm::Constant).is_err());
    }
}
