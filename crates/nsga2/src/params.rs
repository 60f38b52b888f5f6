//! NSGA-II parameters: an unchecked builder, its checked form, and the
//! paper's presets.

use loft_core::NonFinitePolicy;
use serde::{Deserialize, Serialize};

use crate::error::Nsga2Error;

/// Which reference implementation's conventions NSGA-II follows (spec §5.4,
/// §5.5, \[A16\]), with the parameters only that flavour uses.
///
/// ```
/// use loft_nsga2::Nsga2Flavor;
/// assert_eq!(Nsga2Flavor::default(), Nsga2Flavor::Deb);
/// assert_eq!(
///     Nsga2Flavor::seshadri(),
///     Nsga2Flavor::Seshadri { mating_pool: None, tournament_size: 2 }
/// );
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case", deny_unknown_fields)]
#[non_exhaustive]
pub enum Nsga2Flavor {
    /// Deb's C code v1.1.6 (the default, what "NSGA-II" means): `Num` children
    /// per generation from binary tournaments on constrained dominance then
    /// crowding (every individual in exactly two tournaments), bounded SBX and
    /// bounded polynomial mutation (spec §5.4).
    #[default]
    Deb,
    /// Aravind Seshadri's MATLAB code (spec §5.5): a mating pool of `Spool`
    /// tournament winners (tournament size `Stour`, on front rank then
    /// crowding); per pool slot, with probability `p_c` an unbounded SBX of two
    /// random pool members on every variable (two children), otherwise an
    /// unscaled polynomial mutation of one random pool member on every variable
    /// (one child). The seed paper's Table 2 names (`Spool`, `Stour`) are this
    /// code's parameters.
    Seshadri {
        /// Mating-pool size `Spool` (at least 2); `None` = `round(Num/2)`,
        /// Seshadri's default (MATLAB rounds halves up).
        #[serde(default)]
        mating_pool: Option<usize>,
        /// Tournament size `Stour`: distinct candidates per tournament, in
        /// `1..=Num` (Seshadri's default 2).
        #[serde(default = "seshadri_tournament_size")]
        tournament_size: usize,
    },
}

fn seshadri_tournament_size() -> usize {
    2
}

impl Nsga2Flavor {
    /// The Seshadri flavour with its defaults: `Spool = round(Num/2)`, `Stour = 2`.
    pub const fn seshadri() -> Self {
        Self::Seshadri {
            mating_pool: None,
            tournament_size: 2,
        }
    }
}

/// NSGA-II parameters as given by the user (unchecked); [`check`](Self::check)
/// turns them into [`ValidNsga2Params`] or names the impossible value.
///
/// Defaults ([`Nsga2Params::new`] = [`Default`]), those of Deb et al. 2002:
///
/// | parameter | default | symbol |
/// |---|---|---|
/// | `population` | 100 | `Num` (paper Table 2) |
/// | `flavor` | [`Nsga2Flavor::Deb`] (Seshadri's `Spool`, `Stour` are fields of its variant) | \[A16\] |
/// | `crossover_eta` | 20 | `η_c` |
/// | `mutation_eta` | 20 | `η_m` |
/// | `crossover_probability` | 0.9 | `p_c` |
/// | `mutation_probability` | `None` = `1/n` (n = problem dimension) | `p_m` (Deb flavour only) |
/// | `max_generations` | `None` (the [`Budget`](loft_core::Budget) decides) | `Itr_max` |
/// | `non_finite` | [`NonFinitePolicy::Error`] | — |
///
/// ```
/// use loft_nsga2::{Nsga2Flavor, Nsga2Params};
/// let valid = Nsga2Params::new().population(40).crossover_eta(15.0).check()?;
/// assert_eq!(valid.population(), 40);
/// assert_eq!(valid.flavor(), Nsga2Flavor::Deb);
/// assert_eq!(valid.mutation_probability_for(30), 1.0 / 30.0);
///
/// let table = Nsga2Params::paper_table().check()?;
/// assert_eq!((table.mating_pool(), table.tournament_size()), (25, 2));
/// assert_eq!(table.max_generations(), Some(20));
/// # Ok::<(), loft_nsga2::Nsga2Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Nsga2Params {
    population: usize,
    flavor: Nsga2Flavor,
    crossover_eta: f64,
    mutation_eta: f64,
    crossover_probability: f64,
    mutation_probability: Option<f64>,
    max_generations: Option<u64>,
    non_finite: NonFinitePolicy,
}

impl Default for Nsga2Params {
    fn default() -> Self {
        Self::new()
    }
}

impl Nsga2Params {
    /// The defaults listed on [`Nsga2Params`].
    pub fn new() -> Self {
        Self {
            population: 100,
            flavor: Nsga2Flavor::Deb,
            crossover_eta: 20.0,
            mutation_eta: 20.0,
            crossover_probability: 0.9,
            mutation_probability: None,
            max_generations: None,
            non_finite: NonFinitePolicy::Error,
        }
    }

    /// Preset `paper-equal-budget` (spec §5.7, \[A15\]): the seed paper's Table 2
    /// population `Num = 20` and `η_c = η_m = 20`, Deb flavour, no generation
    /// cap of its own, so it stops at the evaluation budget of the comparison
    /// (780 = the modified MPIO's base evaluations, Eq. 27: 20 + 38·20).
    pub fn paper_equal_budget() -> Self {
        Self::new().population(20)
    }

    /// Preset `paper-table`: the literal reading of the seed paper's Table 2
    /// (`Num = 20`, `Itr_max = 20`, `Spool = 25`, `Stour = 2`, `η_c = η_m = 20`)
    /// with Seshadri's operators (spec §5.5, §5.7, \[A16\]).
    pub fn paper_table() -> Self {
        Self::new()
            .population(20)
            .flavor(Nsga2Flavor::Seshadri {
                mating_pool: Some(25),
                tournament_size: 2,
            })
            .max_generations(Some(20))
    }

    /// Population size `Num`.
    pub fn population(mut self, population: usize) -> Self {
        self.population = population;
        self
    }

    /// Reference-implementation flavour, with its own parameters.
    pub fn flavor(mut self, flavor: Nsga2Flavor) -> Self {
        self.flavor = flavor;
        self
    }

    /// SBX distribution index `η_c` (finite, `>= 0`).
    pub fn crossover_eta(mut self, eta: f64) -> Self {
        self.crossover_eta = eta;
        self
    }

    /// Polynomial-mutation distribution index `η_m` (finite, `>= 0`).
    pub fn mutation_eta(mut self, eta: f64) -> Self {
        self.mutation_eta = eta;
        self
    }

    /// Probability `p_c` that a parent pair is crossed (Deb) or that a pool
    /// slot makes two children by crossover rather than one by mutation (Seshadri).
    pub fn crossover_probability(mut self, probability: f64) -> Self {
        self.crossover_probability = probability;
        self
    }

    /// Per-variable mutation probability `p_m` (Deb flavour); `None` = `1/n`.
    pub fn mutation_probability(mut self, probability: Option<f64>) -> Self {
        self.mutation_probability = probability;
        self
    }

    /// The optimizer's own generation cap (`Itr_max`, at least 1); `None` =
    /// only the budget stops the run. With a cap, NSGA-II has a fixed schedule, and a
    /// budget it would end before is refused
    /// ([`OptimizeError::ScheduleTooShort`](loft_core::OptimizeError::ScheduleTooShort)).
    pub fn max_generations(mut self, generations: Option<u64>) -> Self {
        self.max_generations = generations;
        self
    }

    /// What the evaluator does with non-finite objective or constraint values.
    pub fn non_finite(mut self, policy: NonFinitePolicy) -> Self {
        self.non_finite = policy;
        self
    }

    /// Checks every value.
    ///
    /// # Errors
    /// [`Nsga2Error::Population`] (< 2), [`Nsga2Error::OddPopulation`] (Deb
    /// flavour), [`Nsga2Error::DistributionIndex`] (negative, NaN, infinite),
    /// [`Nsga2Error::Probability`] (outside `[0, 1]` or NaN),
    /// [`Nsga2Error::MaxGenerations`] (`Some(0)`), and for the
    /// Seshadri flavour [`Nsga2Error::MatingPool`] (< 2) and
    /// [`Nsga2Error::TournamentSize`] (0 or above the population).
    pub fn check(&self) -> Result<ValidNsga2Params, Nsga2Error> {
        let population = self.population;
        if population < 2 {
            return Err(Nsga2Error::Population { population });
        }
        check_eta("crossover_eta", self.crossover_eta)?;
        check_eta("mutation_eta", self.mutation_eta)?;
        check_probability("crossover_probability", self.crossover_probability)?;
        if let Some(p) = self.mutation_probability {
            check_probability("mutation_probability", p)?;
        }
        if self.max_generations == Some(0) {
            return Err(Nsga2Error::MaxGenerations { generations: 0 });
        }
        let mating_pool = match self.flavor {
            Nsga2Flavor::Deb if !population.is_multiple_of(2) => {
                return Err(Nsga2Error::OddPopulation { population });
            }
            Nsga2Flavor::Deb => population,
            Nsga2Flavor::Seshadri {
                mating_pool,
                tournament_size,
            } => {
                let pool = mating_pool.unwrap_or(population.div_ceil(2));
                if pool < 2 {
                    return Err(Nsga2Error::MatingPool { pool });
                }
                if tournament_size == 0 || tournament_size > population {
                    return Err(Nsga2Error::TournamentSize {
                        size: tournament_size,
                        population,
                    });
                }
                pool
            }
        };
        Ok(ValidNsga2Params {
            params: *self,
            mating_pool,
        })
    }
}

fn check_eta(field: &'static str, value: f64) -> Result<(), Nsga2Error> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(Nsga2Error::DistributionIndex { field, value })
    }
}

fn check_probability(field: &'static str, value: f64) -> Result<(), Nsga2Error> {
    if (0.0..=1.0).contains(&value) {
        Ok(())
    } else {
        Err(Nsga2Error::Probability { field, value })
    }
}

/// Checked NSGA-II parameters (from [`Nsga2Params::check`]), with the
/// flavour's defaults resolved.
///
/// ```
/// use loft_nsga2::{Nsga2Flavor, Nsga2Params};
/// let seshadri = Nsga2Params::new().population(21).flavor(Nsga2Flavor::seshadri()).check()?;
/// assert_eq!((seshadri.mating_pool(), seshadri.tournament_size()), (11, 2)); // round(21/2)
/// assert_eq!((seshadri.min_offspring(), seshadri.max_offspring()), (11, 22));
/// let deb = Nsga2Params::new().population(20).check()?;
/// assert_eq!((deb.mating_pool(), deb.min_offspring(), deb.max_offspring()), (20, 20, 20));
/// # Ok::<(), loft_nsga2::Nsga2Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ValidNsga2Params {
    params: Nsga2Params,
    mating_pool: usize,
}

impl ValidNsga2Params {
    /// The parameters as given.
    pub fn params(&self) -> &Nsga2Params {
        &self.params
    }

    /// Population size `Num`.
    pub fn population(&self) -> usize {
        self.params.population
    }

    /// The flavour, as given.
    pub fn flavor(&self) -> Nsga2Flavor {
        self.params.flavor
    }

    /// SBX distribution index `η_c`.
    pub fn crossover_eta(&self) -> f64 {
        self.params.crossover_eta
    }

    /// Polynomial-mutation distribution index `η_m`.
    pub fn mutation_eta(&self) -> f64 {
        self.params.mutation_eta
    }

    /// Crossover probability `p_c`.
    pub fn crossover_probability(&self) -> f64 {
        self.params.crossover_probability
    }

    /// Per-variable mutation probability `p_m` for a problem of `dimension`
    /// variables (the given value, or `1/dimension`).
    pub fn mutation_probability_for(&self, dimension: usize) -> f64 {
        self.params
            .mutation_probability
            .unwrap_or(1.0 / dimension.max(1) as f64)
    }

    /// The optimizer's own generation cap, if any.
    pub fn max_generations(&self) -> Option<u64> {
        self.params.max_generations
    }

    /// Mating-pool size: `Spool` (Seshadri, its default resolved) or `Num`
    /// (Deb: every individual takes part in two binary tournaments, `Num`
    /// winners in all).
    pub fn mating_pool(&self) -> usize {
        self.mating_pool
    }

    /// Tournament size: `Stour` (Seshadri) or 2 (Deb's binary tournament).
    pub fn tournament_size(&self) -> usize {
        match self.params.flavor {
            Nsga2Flavor::Deb => 2,
            Nsga2Flavor::Seshadri {
                tournament_size, ..
            } => tournament_size,
        }
    }

    /// Non-finite evaluation policy.
    pub fn non_finite(&self) -> NonFinitePolicy {
        self.params.non_finite
    }

    /// Fewest children one generation makes: `Num` (Deb) or `Spool`
    /// (Seshadri, every slot a mutation).
    pub fn min_offspring(&self) -> usize {
        match self.params.flavor {
            Nsga2Flavor::Deb => self.params.population,
            Nsga2Flavor::Seshadri { .. } => self.mating_pool,
        }
    }

    /// Most children one generation makes: `Num` (Deb) or `2·Spool`
    /// (Seshadri, every slot a crossover).
    pub fn max_offspring(&self) -> usize {
        match self.params.flavor {
            Nsga2Flavor::Deb => self.params.population,
            Nsga2Flavor::Seshadri { .. } => 2 * self.mating_pool,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_those_documented() {
        let v = Nsga2Params::default().check().unwrap();
        assert_eq!(v.population(), 100);
        assert_eq!(v.flavor(), Nsga2Flavor::Deb);
        assert_eq!((v.crossover_eta(), v.mutation_eta()), (20.0, 20.0));
        assert_eq!(v.crossover_probability(), 0.9);
        assert_eq!(v.mutation_probability_for(5), 0.2);
        assert_eq!(v.max_generations(), None);
        assert_eq!((v.mating_pool(), v.tournament_size()), (100, 2));
        assert_eq!((v.min_offspring(), v.max_offspring()), (100, 100));
        assert_eq!(v.non_finite(), NonFinitePolicy::Error);
    }

    #[test]
    fn presets_match_table_2() {
        let e = Nsga2Params::paper_equal_budget().check().unwrap();
        assert_eq!((e.population(), e.flavor()), (20, Nsga2Flavor::Deb));
        assert_eq!(e.max_generations(), None);
        let t = Nsga2Params::paper_table().check().unwrap();
        assert_eq!(t.population(), 20);
        assert_eq!(
            t.flavor(),
            Nsga2Flavor::Seshadri {
                mating_pool: Some(25),
                tournament_size: 2
            }
        );
        assert_eq!((t.mating_pool(), t.tournament_size()), (25, 2));
        assert_eq!((t.crossover_eta(), t.mutation_eta()), (20.0, 20.0));
        assert_eq!(t.max_generations(), Some(20));
        assert_eq!((t.min_offspring(), t.max_offspring()), (25, 50));
    }

    #[test]
    fn seshadri_default_pool_is_matlab_round_of_half() {
        let p = |n| {
            let params = Nsga2Params::new().flavor(Nsga2Flavor::seshadri());
            params.population(n).check().unwrap().mating_pool()
        };
        assert_eq!(p(20), 10);
        assert_eq!(p(5), 3); // round(2.5) = 3 in MATLAB
        assert_eq!(p(4), 2);
    }

    #[test]
    fn impossible_values_are_typed_errors_naming_the_field() {
        let base = Nsga2Params::new();
        assert_eq!(
            base.population(0).check(),
            Err(Nsga2Error::Population { population: 0 })
        );
        assert_eq!(
            base.population(21).check(),
            Err(Nsga2Error::OddPopulation { population: 21 })
        );
        let seshadri = |pool, size| Nsga2Flavor::Seshadri {
            mating_pool: pool,
            tournament_size: size,
        };
        assert!(base
            .population(21)
            .flavor(seshadri(None, 2))
            .check()
            .is_ok());
        let field_of = |params: Nsga2Params| match params.check() {
            Err(
                Nsga2Error::DistributionIndex { field, .. } | Nsga2Error::Probability { field, .. },
            ) => field,
            other => panic!("{other:?}"),
        };
        assert_eq!(field_of(base.crossover_eta(-1.0)), "crossover_eta");
        assert_eq!(field_of(base.mutation_eta(f64::NAN)), "mutation_eta");
        assert_eq!(field_of(base.mutation_eta(f64::INFINITY)), "mutation_eta");
        let error = base.crossover_probability(1.5).check().unwrap_err();
        assert_eq!(
            error.to_string(),
            "`crossover_probability` must lie in [0, 1], got 1.5"
        );
        assert_eq!(
            field_of(base.crossover_probability(f64::NAN)),
            "crossover_probability"
        );
        assert_eq!(
            field_of(base.mutation_probability(Some(-0.1))),
            "mutation_probability"
        );
        let s = base.population(10);
        let error = s.flavor(seshadri(Some(1), 2)).check().unwrap_err();
        assert_eq!(error, Nsga2Error::MatingPool { pool: 1 });
        assert!(error.to_string().contains("mating_pool"), "{error}");
        for size in [0, 11] {
            let error = s.flavor(seshadri(None, size)).check().unwrap_err();
            assert_eq!(
                error,
                Nsga2Error::TournamentSize {
                    size,
                    population: 10
                }
            );
            assert!(error.to_string().contains("tournament_size"), "{error}");
        }
        assert_eq!(
            base.max_generations(Some(0)).check(),
            Err(Nsga2Error::MaxGenerations { generations: 0 })
        );
        // The boundary values are allowed.
        assert!(base
            .crossover_eta(0.0)
            .crossover_probability(0.0)
            .mutation_probability(Some(1.0))
            .population(2)
            .max_generations(Some(1))
            .check()
            .is_ok());
        assert!(s.flavor(seshadri(Some(2), 10)).check().is_ok());
    }

    #[test]
    fn parameters_read_back_from_json_with_defaults_for_missing_fields() {
        let table = Nsga2Params::paper_table();
        let json = serde_json::to_string(&table).unwrap();
        assert_eq!(serde_json::from_str::<Nsga2Params>(&json).unwrap(), table);
        let given: Nsga2Params = serde_json::from_str(
            r#"{"population": 30, "flavor": {"seshadri": {"mating_pool": 12}}}"#,
        )
        .unwrap();
        assert_eq!(
            given,
            Nsga2Params::new()
                .population(30)
                .flavor(Nsga2Flavor::Seshadri {
                    mating_pool: Some(12),
                    tournament_size: 2
                })
        );
        let deb: Nsga2Params = serde_json::from_str(r#"{"flavor": "deb"}"#).unwrap();
        assert_eq!(deb, Nsga2Params::new());
        // A Seshadri-only field outside its variant is refused.
        assert!(serde_json::from_str::<Nsga2Params>(r#"{"mating_pool": 12}"#).is_err());
        assert!(
            serde_json::from_str::<Nsga2Params>(r#"{"flavor": {"seshadri": {"pool": 12}}}"#)
                .is_err()
        );
    }
}
