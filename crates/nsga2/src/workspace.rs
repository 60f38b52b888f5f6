//! The buffers of a run, kept per thread so that successive runs reuse them
//! (the UAV simulator calls NSGA-II 500 times per flight).

use std::cell::RefCell;

use loft_pareto::SortAlgorithm;

use crate::params::{Nsga2Flavor, ValidNsga2Params};
use crate::selection::RankedPopulation;
use crate::survival::Survival;

/// One generation's storage: `slots` rows of decisions, objectives and
/// violations (parents in rows `0..Num`, children after them), and the rank
/// and crowding distance of the `Num` parents.
#[derive(Debug, Default)]
pub(crate) struct Generation {
    pub(crate) decisions: Vec<f64>,
    pub(crate) objective_values: Vec<f64>,
    pub(crate) violations: Vec<f64>,
    pub(crate) rank: Vec<usize>,
    pub(crate) crowding: Vec<f64>,
}

impl Generation {
    /// Sizes the buffers (contents unspecified: every row is written before it is read).
    fn resize(&mut self, slots: usize, parents: usize, dimension: usize, objectives: usize) {
        self.decisions.resize(slots * dimension, 0.0);
        self.objective_values.resize(slots * objectives, 0.0);
        self.violations.resize(slots, 0.0);
        self.rank.resize(parents, 0);
        self.crowding.resize(parents, 0.0);
    }

    /// What breeding reads and writes, borrowed at once: the first `parents`
    /// rows ranked (for the tournaments), their decisions, and the children's
    /// decision rows after them.
    // `always`: left to the inliner, the breeding loops lost ~0.3 % of
    // paper_call's instructions to a worse layout.
    #[inline(always)]
    pub(crate) fn breeding_view(
        &mut self,
        parents: usize,
        dimension: usize,
        objectives: usize,
    ) -> (RankedPopulation<'_>, &[f64], &mut [f64]) {
        let ranked = RankedPopulation {
            objectives,
            objective_values: &self.objective_values[..parents * objectives],
            violations: &self.violations[..parents],
            rank: &self.rank,
            crowding: &self.crowding,
        };
        let (parent_decisions, children) = self.decisions.split_at_mut(parents * dimension);
        (ranked, parent_decisions, children)
    }
}

/// Everything a run writes to, apart from its result.
#[derive(Debug, Default)]
pub(crate) struct Workspace {
    /// The population being bred: parents in rows `0..Num`, children after.
    pub(crate) current: Generation,
    /// Where survival writes the next parents (then swapped with `current`).
    pub(crate) next: Generation,
    pub(crate) survival: Survival,
    /// Deb: the first permutation; Seshadri: the mating pool.
    pub(crate) scratch_a: Vec<usize>,
    /// Deb: the second permutation; Seshadri: the tournament candidates.
    pub(crate) scratch_b: Vec<usize>,
}

impl Workspace {
    /// Sizes every buffer for a run of `params` on a problem of `dimension`
    /// variables and `objectives` objectives.
    pub(crate) fn prepare(
        &mut self,
        params: &ValidNsga2Params,
        dimension: usize,
        objectives: usize,
        algorithm: SortAlgorithm,
    ) {
        let n = params.population();
        let slots = n + params.max_offspring();
        self.current.resize(slots, n, dimension, objectives);
        self.next.resize(slots, n, dimension, objectives);
        self.survival.prepare(algorithm);
        let (a, b) = match params.flavor() {
            Nsga2Flavor::Deb => (n, n),
            Nsga2Flavor::Seshadri => (params.mating_pool(), params.tournament_size()),
        };
        self.scratch_a.resize(a, 0);
        self.scratch_b.resize(b, 0);
    }
}

thread_local! {
    /// The workspace of this thread's runs (as loft-mpio's engine does, [LN11]).
    static WORKSPACE: RefCell<Workspace> = RefCell::new(Workspace::default());
}

/// Calls `f` with this thread's workspace, or with a fresh one if that is in
/// use further up the stack (a run nested inside a problem or an observer).
/// Reuse changes no result (every buffer is overwritten before it is read);
/// it removes the allocations and page faults of a fresh run.
pub(crate) fn with_workspace<T>(f: impl FnOnce(&mut Workspace) -> T) -> T {
    WORKSPACE.with(|cell| match cell.try_borrow_mut() {
        Ok(mut workspace) => f(&mut workspace),
        Err(_) => f(&mut Workspace::default()),
    })
}
