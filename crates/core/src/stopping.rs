//! Observers that stop a run: on a target value of an indicator, or when
//! the indicator has stagnated.
//!
//! The indicator is a closure of the observed population (loft-core knows no
//! indicator itself: pass, for instance, a hypervolume from
//! `loft_indicators`). Both observers minimise: a smaller value is better
//! (negate a quantity to maximise, e.g. `-hypervolume`).

use crate::observer::{Control, IterationView, Observer};

/// Stops the run once `indicator(view) <= target`.
///
/// ```
/// use loft_core::{Control, Observer, stopping::Target};
/// # use loft_core::{EvaluationCounts, IterationView, Population, PopulationRef};
/// # let population = Population::new(1, 1, 0);
/// # let view = IterationView { iteration: 0, evaluations: EvaluationCounts::default(), population: PopulationRef::of(&population) };
/// let mut target = Target::new(0.5, |_: &IterationView<'_>| 0.4);
/// assert_eq!(target.observe(&view), Control::Stop);
/// ```
pub struct Target<F> {
    target: f64,
    indicator: F,
    /// The last value computed.
    pub last: Option<f64>,
}

impl<F: FnMut(&IterationView<'_>) -> f64> Target<F> {
    /// Stop when `indicator <= target`.
    pub fn new(target: f64, indicator: F) -> Self {
        Self {
            target,
            indicator,
            last: None,
        }
    }
}

impl<F: FnMut(&IterationView<'_>) -> f64> Observer for Target<F> {
    fn observe(&mut self, view: &IterationView<'_>) -> Control {
        let value = (self.indicator)(view);
        self.last = Some(value);
        if value <= self.target {
            Control::Stop
        } else {
            Control::Continue
        }
    }
}

/// Stops the run when the best value of `indicator` has not improved by more
/// than `min_improvement` for `patience` consecutive iterations.
///
/// The best value so far is kept; an iteration improves it if its value is
/// below `best - min_improvement`. A NaN value never improves. With
/// `patience = k`, the run stops at the k-th iteration in a row without
/// improvement (the initial population sets the first best value).
///
/// ```
/// use loft_core::{Control, Observer, stopping::Stagnation};
/// # use loft_core::{EvaluationCounts, IterationView, Population, PopulationRef};
/// # let population = Population::new(1, 1, 0);
/// # let view = IterationView { iteration: 0, evaluations: EvaluationCounts::default(), population: PopulationRef::of(&population) };
/// let mut values = [1.0, 0.5, 0.49, 0.485, 0.484].into_iter();
/// let mut stalled = Stagnation::new(0.02, 2, move |_: &IterationView<'_>| values.next().unwrap());
/// let verdicts: Vec<Control> = (0..5).map(|_| stalled.observe(&view)).collect();
/// // 1.0 sets the best; 0.5 improves; 0.49 and 0.485 do not improve by more than 0.02: stop.
/// assert_eq!(verdicts[..4], [Control::Continue, Control::Continue, Control::Continue, Control::Stop]);
/// ```
pub struct Stagnation<F> {
    min_improvement: f64,
    patience: u64,
    indicator: F,
    best: Option<f64>,
    without_improvement: u64,
}

impl<F: FnMut(&IterationView<'_>) -> f64> Stagnation<F> {
    /// Stop after `patience` iterations without an improvement greater than
    /// `min_improvement` (`patience` of 0 is taken as 1).
    pub fn new(min_improvement: f64, patience: u64, indicator: F) -> Self {
        Self {
            min_improvement,
            patience: patience.max(1),
            indicator,
            best: None,
            without_improvement: 0,
        }
    }

    /// The best value seen so far.
    pub fn best(&self) -> Option<f64> {
        self.best
    }
}

impl<F: FnMut(&IterationView<'_>) -> f64> Observer for Stagnation<F> {
    fn observe(&mut self, view: &IterationView<'_>) -> Control {
        let value = (self.indicator)(view);
        match self.best {
            None if !value.is_nan() => self.best = Some(value),
            Some(best) if value < best - self.min_improvement => {
                self.best = Some(value);
                self.without_improvement = 0;
            }
            _ => {
                self.without_improvement += 1;
                if self.without_improvement >= self.patience {
                    return Control::Stop;
                }
            }
        }
        Control::Continue
    }
}
