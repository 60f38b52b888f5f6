//! Mating selection: Deb's crowded binary tournament on constrained dominance
//! (`tourselect.c`, spec §5.4) and Seshadri's rank tournament (spec §5.5).

use loft_core::row;
use loft_pareto::{constrained_compare, Dominance};
use rand::Rng;

/// Read-only view of a ranked population for selection: objectives
/// (row-major, `objectives` per row), total violations, and each
/// individual's front rank (0-based) and crowding distance.
#[derive(Debug, Clone, Copy)]
pub struct RankedPopulation<'a> {
    /// Objectives per row.
    pub objectives: usize,
    /// Objective values, row-major.
    pub objective_values: &'a [f64],
    /// Total violation per individual (0 = feasible).
    pub violations: &'a [f64],
    /// Front index per individual (0 = first front).
    pub rank: &'a [usize],
    /// Crowding distance per individual (within its front).
    pub crowding: &'a [f64],
}

impl RankedPopulation<'_> {
    /// Number of individuals.
    pub fn len(&self) -> usize {
        self.violations.len()
    }

    /// Whether the population is empty.
    pub fn is_empty(&self) -> bool {
        self.violations.is_empty()
    }

    fn objectives(&self, i: usize) -> &[f64] {
        row(self.objective_values, i, self.objectives)
    }
}

/// Deb's binary tournament (`tourselect.c`): constrained dominance first (not
/// the rank), then the larger crowding distance, then a fair coin
/// (`u <= 0.5` picks `a`).
///
/// ```
/// use loft_core::rng_from_seed;
/// use loft_nsga2::{deb_tournament, RankedPopulation};
/// let f = [0.0, 0.0,  1.0, 1.0,  0.5, 2.0];
/// let population = RankedPopulation {
///     objectives: 2, objective_values: &f, violations: &[0.0, 0.0, 0.0],
///     rank: &[0, 1, 1], crowding: &[f64::INFINITY, 0.3, 0.7],
/// };
/// let mut rng = rng_from_seed(0);
/// assert_eq!(deb_tournament(population, 1, 0, &mut rng), 0); // dominance wins
/// assert_eq!(deb_tournament(population, 1, 2, &mut rng), 2); // then crowding
/// ```
pub fn deb_tournament<R: Rng + ?Sized>(
    population: RankedPopulation<'_>,
    a: usize,
    b: usize,
    rng: &mut R,
) -> usize {
    let cv = population.violations;
    match constrained_compare(
        population.objectives(a),
        cv[a],
        population.objectives(b),
        cv[b],
    ) {
        Dominance::Dominates => a,
        Dominance::Dominated => b,
        Dominance::Equal | Dominance::Incomparable => {
            let (da, db) = (population.crowding[a], population.crowding[b]);
            if da > db {
                a
            } else if db > da {
                b
            } else if rng.random::<f64>() <= 0.5 {
                a
            } else {
                b
            }
        }
    }
}

/// Two independent random permutations of `0..a1.len()` into `a1` and `a2`
/// (of equal length), drawn interleaved as in Deb's `tourselect.c`: step `i`
/// swaps `a1[i]` with `a1[rnd(i, n-1)]`, then `a2[i]` with `a2[rnd(i, n-1)]`.
pub(crate) fn two_permutations<R: Rng + ?Sized>(a1: &mut [usize], a2: &mut [usize], rng: &mut R) {
    let n = a1.len();
    for (i, (x, y)) in a1.iter_mut().zip(a2.iter_mut()).enumerate() {
        *x = i;
        *y = i;
    }
    for i in 0..n {
        let r = rng.random_range(i..n);
        a1.swap(i, r);
        let r = rng.random_range(i..n);
        a2.swap(i, r);
    }
}

/// The tournaments of one Deb generation, two per parent pair, in Deb's
/// order, from the two permutations `a1`, `a2` of an even `n`: pair `p`'s
/// parents are the winners of its two contests, and it makes children `2p`
/// and `2p + 1`.
///
/// For `n` a multiple of 4 this is exactly `tourselect.c`: for `i = 0, 4,
/// 8, …` the pair `(a1[i] vs a1[i+1], a1[i+2] vs a1[i+3])`, then the same
/// with `a2`. For `n ≡ 2 (mod 4)` (Deb's code refuses it) the last pair is
/// `(a1[n-2] vs a1[n-1], a2[n-2] vs a2[n-1])`: still `n` children, and every
/// individual still takes part in exactly two tournaments (\[LN1\]).
pub(crate) fn deb_contests<'a>(
    a1: &'a [usize],
    a2: &'a [usize],
) -> impl Iterator<Item = [(usize, usize); 2]> + 'a {
    let n = a1.len();
    let whole = (0..n / 4).flat_map(move |q| {
        let i = 4 * q;
        [a1, a2].map(|a| [(a[i], a[i + 1]), (a[i + 2], a[i + 3])])
    });
    let last = (n % 4 == 2).then(|| [(a1[n - 2], a1[n - 1]), (a2[n - 2], a2[n - 1])]);
    whole.chain(last)
}

/// Seshadri's `tournament_selection.m` (spec §5.5): fills `pool` with the
/// winners of `pool.len()` tournaments, each among `candidates.len()`
/// distinct individuals drawn uniformly (the MATLAB `round(pop·rand)` index is
/// non-uniform; spec asks for a uniform draw). Winner: the lowest rank, ties
/// the largest crowding distance, ties the first drawn. Tournaments draw with
/// replacement across one another, so the pool may exceed the population.
///
/// `candidates` is scratch space; its length is the tournament size
/// (`1..=population.len()`).
///
/// ```
/// use loft_core::rng_from_seed;
/// use loft_nsga2::{seshadri_tournament_selection, RankedPopulation};
/// let f = [0.0; 8];
/// let population = RankedPopulation {
///     objectives: 2, objective_values: &f, violations: &[0.0; 4],
///     rank: &[1, 0, 1, 2], crowding: &[1.0; 4],
/// };
/// // A tournament of the whole population always picks the single best rank.
/// let (mut pool, mut candidates) = ([9; 6], [0; 4]);
/// seshadri_tournament_selection(population, &mut pool, &mut candidates, &mut rng_from_seed(7));
/// assert_eq!(pool, [1; 6]);
/// ```
pub fn seshadri_tournament_selection<R: Rng + ?Sized>(
    population: RankedPopulation<'_>,
    pool: &mut [usize],
    candidates: &mut [usize],
    rng: &mut R,
) {
    let n = population.len();
    let size = candidates.len();
    debug_assert!(size >= 1 && size <= n);
    for slot in pool.iter_mut() {
        for j in 0..size {
            let mut c = rng.random_range(0..n);
            while candidates[..j].contains(&c) {
                c = rng.random_range(0..n);
            }
            candidates[j] = c;
        }
        let mut best = candidates[0];
        for &c in &candidates[1..] {
            let (rc, rb) = (population.rank[c], population.rank[best]);
            if rc < rb || (rc == rb && population.crowding[c] > population.crowding[best]) {
                best = c;
            }
        }
        *slot = best;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use loft_core::rng_from_seed;

    #[test]
    fn permutations_are_permutations() {
        let mut rng = rng_from_seed(11);
        for n in [2usize, 4, 6, 20, 22] {
            let (mut a1, mut a2) = (vec![0; n], vec![0; n]);
            two_permutations(&mut a1, &mut a2, &mut rng);
            for a in [&a1, &a2] {
                let mut s = a.clone();
                s.sort_unstable();
                assert_eq!(s, (0..n).collect::<Vec<_>>());
            }
        }
    }

    #[test]
    fn every_individual_is_in_exactly_two_tournaments_and_n_children_are_made() {
        let mut rng = rng_from_seed(3);
        for n in [2usize, 4, 6, 10, 20, 22, 100] {
            let (mut a1, mut a2) = (vec![0; n], vec![0; n]);
            two_permutations(&mut a1, &mut a2, &mut rng);
            let mut appearances = vec![0; n];
            let mut pairs = 0;
            for contests in deb_contests(&a1, &a2) {
                for (a, b) in contests {
                    appearances[a] += 1;
                    appearances[b] += 1;
                }
                pairs += 1;
            }
            assert!(appearances.iter().all(|&c| c == 2), "n = {n}");
            assert_eq!(pairs, n / 2, "n = {n}");
        }
    }

    #[test]
    fn deb_order_for_multiples_of_four_and_the_last_pair_otherwise() {
        // Identity permutations make the pairing visible: Deb's loop forms
        // (0v1, 2v3) from a1, then (0v1, 2v3) from a2, then (4v5, 6v7) ...
        let a: Vec<usize> = (0..8).collect();
        let seen: Vec<_> = deb_contests(&a, &a).collect();
        let expected = [
            [(0, 1), (2, 3)],
            [(0, 1), (2, 3)],
            [(4, 5), (6, 7)],
            [(4, 5), (6, 7)],
        ];
        assert_eq!(seen, expected);
        let (a1, a2): (Vec<usize>, Vec<usize>) = ((0..6).collect(), (10..16).collect());
        let seen: Vec<_> = deb_contests(&a1, &a2).collect();
        assert_eq!(
            seen,
            [[(0, 1), (2, 3)], [(10, 11), (12, 13)], [(4, 5), (14, 15)]]
        );
    }

    #[test]
    fn deb_tournament_uses_constrained_dominance_before_crowding() {
        let f = [5.0, 5.0, 0.0, 0.0, 1.0, 1.0];
        let p = RankedPopulation {
            objectives: 2,
            objective_values: &f,
            violations: &[0.0, 0.5, 0.2],
            rank: &[0, 2, 1],
            crowding: &[0.0, f64::INFINITY, f64::INFINITY],
        };
        let mut rng = rng_from_seed(1);
        // Feasible beats infeasible despite worse objectives and crowding.
        assert_eq!(deb_tournament(p, 1, 0, &mut rng), 0);
        // Smaller violation wins among infeasible ones.
        assert_eq!(deb_tournament(p, 1, 2, &mut rng), 2);
    }

    #[test]
    fn deb_tournament_ties_are_a_fair_coin() {
        let f = [0.0, 1.0, 1.0, 0.0];
        let p = RankedPopulation {
            objectives: 2,
            objective_values: &f,
            violations: &[0.0, 0.0],
            rank: &[0, 0],
            crowding: &[f64::INFINITY, f64::INFINITY],
        };
        let mut rng = rng_from_seed(9);
        let wins = (0..4000)
            .filter(|_| deb_tournament(p, 0, 1, &mut rng) == 0)
            .count();
        // Binomial(4000, 0.5): 6 standard deviations is about 190.
        assert!((1810..=2190).contains(&wins), "{wins}");
    }

    #[test]
    fn seshadri_tournament_prefers_rank_then_crowding() {
        let f = [0.0; 6];
        let p = RankedPopulation {
            objectives: 2,
            objective_values: &f,
            violations: &[0.0; 3],
            rank: &[1, 0, 0],
            crowding: &[9.0, 0.5, 2.0],
        };
        let (mut pool, mut candidates) = ([0; 5], [0; 3]);
        seshadri_tournament_selection(p, &mut pool, &mut candidates, &mut rng_from_seed(2));
        assert_eq!(pool, [2; 5]);
        // Size-2 tournaments: individual 0 (worst rank) can never win.
        let mut pool = [0; 200];
        let mut candidates = [0; 2];
        seshadri_tournament_selection(p, &mut pool, &mut candidates, &mut rng_from_seed(2));
        assert!(pool.iter().all(|&w| w != 0));
        assert!(pool.contains(&1) && pool.contains(&2));
    }
}
