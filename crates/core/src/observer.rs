//! Observing a run iteration by iteration, and stopping it.

use crate::evaluator::EvaluationCounts;
use crate::outcome::{Population, PopulationRef};

/// What an [`Observer`] sees: the population after an iteration (or the
/// initial population, iteration 0) and the evaluations used so far.
#[derive(Debug, Clone, Copy)]
pub struct IterationView<'a> {
    /// Iterations completed: 0 for the initial population, then 1, 2, ...
    pub iteration: u64,
    /// Evaluations used so far.
    pub evaluations: EvaluationCounts,
    /// The population.
    pub population: PopulationRef<'a>,
}

/// What an [`Observer`] tells the run after seeing an iteration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Control {
    /// Go on (the default).
    #[default]
    Continue,
    /// End the run now; its outcome is the population just observed, with
    /// [`Termination::Observer`](crate::Termination::Observer).
    Stop,
}

/// Called by the [`Executor`](crate::Executor) with the initial population
/// (iteration 0) and after every iteration. It may stop the run by returning
/// [`Control::Stop`]. The default does nothing and goes on, so an observer
/// overrides only what it needs; the harness uses one to record
/// indicator-versus-evaluations curves, and [`crate::stopping`] has
/// observers that stop a run on a target or on stagnation.
///
/// A pair of observers is an observer (both see every iteration; the run
/// stops if either says so).
///
/// ```
/// use loft_core::{Control, IterationView, Observer};
/// struct Count(u64);
/// impl Observer for Count {
///     fn observe(&mut self, _view: &IterationView<'_>) -> Control {
///         self.0 += 1;
///         Control::Continue
///     }
/// }
/// ```
pub trait Observer {
    /// Receives the population after an iteration.
    fn observe(&mut self, view: &IterationView<'_>) -> Control {
        let _ = view;
        Control::Continue
    }
}

impl<O: Observer + ?Sized> Observer for &mut O {
    fn observe(&mut self, view: &IterationView<'_>) -> Control {
        (**self).observe(view)
    }
}

impl<A: Observer, B: Observer> Observer for (A, B) {
    fn observe(&mut self, view: &IterationView<'_>) -> Control {
        let a = self.0.observe(view);
        let b = self.1.observe(view);
        if a == Control::Stop || b == Control::Stop {
            Control::Stop
        } else {
            Control::Continue
        }
    }
}

/// An observer that ignores everything.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoopObserver;

impl Observer for NoopObserver {}

/// An observer that keeps a copy of every population it sees (for curves
/// and tests).
#[derive(Debug, Clone, Default)]
pub struct RecordingObserver {
    /// One entry per observed iteration, the initial population first.
    pub records: Vec<IterationRecord>,
}

/// One iteration as [`RecordingObserver`] keeps it.
#[derive(Debug, Clone, PartialEq)]
pub struct IterationRecord {
    /// Iterations completed (0 = the initial population).
    pub iteration: u64,
    /// Evaluations used.
    pub evaluations: EvaluationCounts,
    /// The population.
    pub population: Population,
}

impl Observer for RecordingObserver {
    fn observe(&mut self, view: &IterationView<'_>) -> Control {
        self.records.push(IterationRecord {
            iteration: view.iteration,
            evaluations: view.evaluations,
            population: view.population.to_population(),
        });
        Control::Continue
    }
}
