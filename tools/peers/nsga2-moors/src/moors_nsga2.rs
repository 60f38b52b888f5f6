//! moors 0.2.11's NSGA-II set up as close to loft's Deb-flavour NSGA-II as
//! its API allows, with the two operators moors lacks (Deb's polynomial
//! mutation; Deb's bounded SBX for the second variant) written against its
//! operator traits.

use std::cell::Cell;

use loft::nsga2::{polynomial_mutation_bounded_value, sbx_bounded_variable, SBX_EPSILON};
use moors::{
    ConstraintsFn, CrossoverOperator, MutationOperator, NoDuplicatesCleaner, Nsga2Builder,
    RandomGenerator, RandomSamplingFloat, SimulatedBinaryCrossover,
};
use ndarray::{Array1, Array2, ArrayViewMut1, Ix2};

/// What a moors run hands back: the final population and how many rows the
/// fitness function was called on.
pub struct MoorsRun {
    /// Decision vectors, row-major, `population × dimension`.
    pub decisions: Vec<f64>,
    /// Objective values, row-major, `population × 2`.
    pub objectives: Vec<f64>,
    /// Rows passed to the fitness function over the run.
    pub fitness_rows: u64,
}

/// The SBX used in moors' NSGA-II.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Crossover {
    /// moors' own `SimulatedBinaryCrossover`: every variable that differs is
    /// crossed, unbounded spread (children clamped to the box afterwards by
    /// moors), no child swap.
    Moors,
    /// Deb's bounded SBX (as in loft and Deb's C code): each variable crossed
    /// with probability 0.5, bound-aware spread, children swapped with
    /// probability 0.5; loft's public per-variable kernel.
    Deb,
}

/// The NSGA-II configuration shared by both optimizers.
#[derive(Debug, Clone, Copy)]
pub struct Config {
    /// Decision variables (ZDT1: 30, all in [0, 1]).
    pub dimension: usize,
    /// Population size, also the offspring per generation.
    pub population: usize,
    /// Generations after the initial population.
    pub generations: usize,
    /// SBX distribution index.
    pub crossover_eta: f64,
    /// Probability that a parent pair is crossed.
    pub crossover_probability: f64,
    /// Polynomial-mutation distribution index.
    pub mutation_eta: f64,
    /// Per-variable mutation probability.
    pub mutation_probability: f64,
}

/// Deb's bounded polynomial mutation (loft's public per-variable kernel),
/// each variable with probability `probability`: moors 0.2.11 has no
/// polynomial mutation. moors decides per *individual* whether to call
/// `mutate` (its `mutation_rate`); it is set to 1, so every child reaches
/// this per-variable test, which is Deb's `p_m`.
#[derive(Debug, Clone, Copy)]
pub struct PolynomialMutation {
    eta: f64,
    probability: f64,
}

impl MutationOperator for PolynomialMutation {
    fn mutate<'a>(&self, mut individual: ArrayViewMut1<'a, f64>, rng: &mut impl RandomGenerator) {
        for y in individual.iter_mut() {
            if rng.gen_proability() >= self.probability {
                continue;
            }
            let u = rng.gen_proability();
            *y = polynomial_mutation_bounded_value(*y, 0.0, 1.0, self.eta, u);
        }
    }
}

/// Deb's bounded SBX on the unit box (see [`Crossover::Deb`]). moors applies
/// the pair-level probability `p_c` itself before calling this.
#[derive(Debug, Clone, Copy)]
pub struct DebSbx {
    eta: f64,
}

impl CrossoverOperator for DebSbx {
    fn crossover(
        &self,
        parent_a: &Array1<f64>,
        parent_b: &Array1<f64>,
        rng: &mut impl RandomGenerator,
    ) -> (Array1<f64>, Array1<f64>) {
        let mut child_a = parent_a.clone();
        let mut child_b = parent_b.clone();
        for i in 0..parent_a.len() {
            if rng.gen_proability() > 0.5 {
                continue;
            }
            let (x1, x2) = (parent_a[i], parent_b[i]);
            if (x1 - x2).abs() <= SBX_EPSILON {
                continue;
            }
            let u = rng.gen_proability();
            let (c1, c2) = sbx_bounded_variable(x1, x2, 0.0, 1.0, self.eta, u);
            if rng.gen_proability() <= 0.5 {
                (child_a[i], child_b[i]) = (c2, c1);
            } else {
                (child_a[i], child_b[i]) = (c1, c2);
            }
        }
        (child_a, child_b)
    }
}

/// No constraints, and the unit box as moors' bounds: moors clamps every
/// child to them. (moors' `impl_constraints_fn!` with bounds would also add
/// 2n bound constraints to every evaluation; loft has none for ZDT1.)
#[derive(Debug, Clone, Copy)]
pub struct UnitBox;

impl ConstraintsFn for UnitBox {
    type Dim = Ix2;

    fn call(&self, genes: &Array2<f64>) -> Array2<f64> {
        Array2::zeros((genes.nrows(), 0))
    }

    fn lower_bound(&self) -> Option<f64> {
        Some(0.0)
    }

    fn upper_bound(&self) -> Option<f64> {
        Some(1.0)
    }
}

/// ZDT1 over a population (one row per individual), in the same operation
/// order as `loft::problems::Zdt1` so the values are identical bit for bit.
pub fn zdt1_rows(genes: &Array2<f64>) -> Array2<f64> {
    let m = (genes.ncols() - 1) as f64;
    let mut fitness = Array2::zeros((genes.nrows(), 2));
    for (x, mut f) in genes.outer_iter().zip(fitness.outer_iter_mut()) {
        let f1 = x[0];
        let g = 1.0 + 9.0 / m * x.iter().skip(1).sum::<f64>();
        f[0] = f1;
        f[1] = g * (1.0 - (f1 / g).sqrt());
    }
    fitness
}

/// One moors NSGA-II run on ZDT1 from `seed`.
///
/// # Errors
/// moors' builder or run error, as text.
pub fn run(config: &Config, crossover: Crossover, seed: u64) -> Result<MoorsRun, String> {
    let mutation = PolynomialMutation {
        eta: config.mutation_eta,
        probability: config.mutation_probability,
    };
    match crossover {
        Crossover::Moors => run_with(
            config,
            SimulatedBinaryCrossover::new(config.crossover_eta),
            mutation,
            seed,
        ),
        Crossover::Deb => run_with(
            config,
            DebSbx {
                eta: config.crossover_eta,
            },
            mutation,
            seed,
        ),
    }
}

fn run_with<C: CrossoverOperator>(
    config: &Config,
    crossover: C,
    mutation: PolynomialMutation,
    seed: u64,
) -> Result<MoorsRun, String> {
    let rows = Cell::new(0u64);
    let fitness = |genes: &Array2<f64>| {
        rows.set(rows.get() + genes.nrows() as u64);
        zdt1_rows(genes)
    };
    let mut algorithm = Nsga2Builder::default()
        .sampler(RandomSamplingFloat::new(0.0, 1.0))
        .crossover(crossover)
        .mutation(mutation)
        .fitness_fn(fitness)
        .constraints_fn(UnitBox)
        .duplicates_cleaner(NoDuplicatesCleaner)
        .num_vars(config.dimension)
        .population_size(config.population)
        .num_offsprings(config.population)
        .num_iterations(config.generations)
        .crossover_rate(config.crossover_probability)
        .mutation_rate(1.0)
        .keep_infeasible(true)
        .verbose(false)
        .seed(seed)
        .build()
        .map_err(|e| format!("moors builder: {e}"))?;
    algorithm.run().map_err(|e| format!("moors run: {e}"))?;
    let population = algorithm
        .population
        .take()
        .ok_or("moors returned no population")?;
    Ok(MoorsRun {
        decisions: population.genes.iter().copied().collect(),
        objectives: population.fitness.iter().copied().collect(),
        fitness_rows: rows.get(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use moors::MOORandomGenerator;

    /// Hands out scripted uniform draws (the operators here draw nothing else).
    struct Scripted {
        draws: Vec<f64>,
        inner: MOORandomGenerator,
    }

    impl Scripted {
        fn new(draws: &[f64]) -> Self {
            Self {
                draws: draws.to_vec(),
                inner: MOORandomGenerator::new_from_seed(Some(0)),
            }
        }
    }

    impl RandomGenerator for Scripted {
        type R = <MOORandomGenerator as RandomGenerator>::R;
        fn rng(&mut self) -> &mut Self::R {
            self.inner.rng()
        }
        fn gen_proability(&mut self) -> f64 {
            assert!(!self.draws.is_empty(), "operator drew more than scripted");
            self.draws.remove(0)
        }
    }

    #[test]
    fn deb_sbx_reproduces_the_spec_vector_and_swaps_on_a_low_coin() {
        // loft's spec vector: x = (0.2, 0.6) in [0, 1], η = 20, u = 0.3 →
        // (0.2048063143, 0.5951936879). Draws: take the variable (0.3 <= 0.5),
        // u, then the swap coin.
        let sbx = DebSbx { eta: 20.0 };
        let (a, b) = (ndarray::array![0.2], ndarray::array![0.6]);
        let (c1, c2) = sbx.crossover(&a, &b, &mut Scripted::new(&[0.3, 0.3, 0.9]));
        assert!((c1[0] - 0.2048063143).abs() < 5e-10, "{c1}");
        assert!((c2[0] - 0.5951936879).abs() < 5e-10, "{c2}");
        let (s1, s2) = sbx.crossover(&a, &b, &mut Scripted::new(&[0.3, 0.3, 0.1]));
        assert_eq!((s1[0], s2[0]), (c2[0], c1[0]));
        // A variable not taken (draw > 0.5) keeps the parents' values.
        let (k1, k2) = sbx.crossover(&a, &b, &mut Scripted::new(&[0.7]));
        assert_eq!((k1[0], k2[0]), (0.2, 0.6));
    }

    #[test]
    fn polynomial_mutation_is_per_variable_and_stays_in_the_box() {
        let pm = PolynomialMutation {
            eta: 20.0,
            probability: 0.5,
        };
        let mut x = ndarray::array![0.0, 0.5, 1.0];
        // Variable 0: mutated with u = 0.01 (pushed down, clamped at 0);
        // variable 1: skipped (0.6 >= 0.5); variable 2: mutated with u = 0.99.
        pm.mutate(
            x.view_mut(),
            &mut Scripted::new(&[0.1, 0.01, 0.6, 0.2, 0.99]),
        );
        assert_eq!(x[1], 0.5);
        assert_eq!(
            (x[0], x[2]),
            (
                polynomial_mutation_bounded_value(0.0, 0.0, 1.0, 20.0, 0.01),
                polynomial_mutation_bounded_value(1.0, 0.0, 1.0, 20.0, 0.99)
            )
        );
        assert!(x.iter().all(|v| (0.0..=1.0).contains(v)), "{x}");
    }

    #[test]
    fn a_short_moors_run_keeps_its_population_and_reevaluates_parents() {
        let config = Config {
            dimension: 5,
            population: 10,
            generations: 3,
            crossover_eta: 20.0,
            crossover_probability: 0.9,
            mutation_eta: 20.0,
            mutation_probability: 0.2,
        };
        for crossover in [Crossover::Moors, Crossover::Deb] {
            let run = run(&config, crossover, 1).unwrap();
            assert_eq!(run.objectives.len(), 2 * 10);
            assert_eq!(run.decisions.len(), 5 * 10);
            // 10 initial rows, then 10 parents + 10 children per generation.
            assert_eq!(run.fitness_rows, 10 + 3 * 20);
            assert!(run.decisions.iter().all(|v| (0.0..=1.0).contains(v)));
        }
    }
}
