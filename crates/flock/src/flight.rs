//! The flight log: every control step and UAV, and the final states. A
//! [`Flight`]'s metrics are computed in `metrics.rs` ([`Flight::metrics`]) and
//! its snapshots taken in `snapshot.rs` ([`Flight::snapshot`]), which read the
//! log; what [`fly_with_sink`](crate::fly_with_sink) returns instead of a log,
//! a [`FlightSummary`](crate::FlightSummary), is the simulator's.

use std::io::{self, Write};

use loft_core::{Budget, EvaluationCounts};
use serde::{Deserialize, Serialize};

use crate::model::UavState;
use crate::perception::AimRule;
use crate::scenario::Scenario;
use crate::settings::WeightLayout;

/// One UAV at one control step: its state at `t`, what it perceived, the weights it
/// chose (Eq. 24) and the predicted criteria of that choice (the state they are
/// evaluated on is the UAV's state at `t + ts`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StepRecord {
    /// Control step (0-based).
    pub step: usize,
    /// Time `t = step · ts` (s).
    pub t: f64,
    /// UAV (0-based).
    pub uav: usize,
    /// State at `t`.
    pub state: UavState,
    /// `|A_o|` at `t`.
    pub detected: usize,
    /// `A_o` at `t` (obstacle indices, 0-based, ascending).
    pub detected_obstacles: Vec<usize>,
    /// `Ind1` (Eq. 9).
    pub nearest_obstacle: Option<usize>,
    /// Steering aim `θ_m` (rad).
    pub theta_m: f64,
    /// Which rule gave `θ_m`.
    pub aim: AimRule,
    /// `|N_i|` at `t`.
    pub neighbours: usize,
    /// `N_i` at `t` (UAV indices, 0-based, ascending).
    #[serde(default)]
    pub neighbour_ids: Vec<usize>,
    /// The layout of [`StepRecord::weights`] (the scenario's).
    #[serde(default)]
    pub weight_layout: WeightLayout,
    /// The chosen weights, the decision vector flown, in `weight_layout`:
    /// [`WeightLayout::Paper`]: `n` components, component `uav` is `w_i^i`, component
    /// `j` weighs UAV `j`; [`WeightLayout::Compact`]: `1 + |N_i|` components, `w_i^i`
    /// first, then one per UAV of `neighbour_ids`, in that order (a record's size does
    /// not grow with the swarm).
    pub weights: Vec<f64>,
    /// `Cost1` of the choice (Eq. 12).
    pub cost1: f64,
    /// `Cost2` of the choice (Eq. 13).
    pub cost2: f64,
    /// `Cost3` of the choice (Eq. 14, predicted).
    pub cost3: f64,
    /// `Cost4` of the choice (Eq. 15, predicted).
    pub cost4: f64,
    /// Graded violation of the choice.
    pub cv: f64,
    /// Base evaluations the optimizer used.
    pub evaluations: u64,
    /// Re-creation evaluations the optimizer used.
    pub recreations: u64,
    /// Size of the optimizer's final first front.
    pub front_size: usize,
    /// Whether no feasible candidate existed (Eq. 24 fallback).
    pub fallback: bool,
}

impl StepRecord {
    /// `w_i^i`, the obstacle-avoidance weight (`None` if the weights are too short
    /// for the layout).
    pub fn self_weight(&self) -> Option<f64> {
        match self.weight_layout {
            WeightLayout::Paper => self.weights.get(self.uav).copied(),
            WeightLayout::Compact => self.weights.first().copied(),
        }
    }

    /// `(j, w_i^j)` for every neighbour `j` of `N_i`, ascending (the weights of UAVs
    /// outside `N_i` have no effect).
    ///
    /// ```
    /// use loft_core::Budget;
    /// use loft_flock::{fly, ConstantWeights, Scenario, WeightLayout};
    /// let mut scenario = Scenario::paper();
    /// scenario.simulation.t_max = 0.0;
    /// scenario.simulation.weight_layout = WeightLayout::Compact;
    /// let flight = fly(&scenario, &ConstantWeights::new(), Budget::unlimited(), 0)?;
    /// let r = &flight.records[4];
    /// assert_eq!(r.weights.len(), 1 + r.neighbours);
    /// assert_eq!(r.neighbour_weights().collect::<Vec<_>>(), [(0, 1.0), (1, 1.0), (2, 1.0), (3, 1.0)]);
    /// assert_eq!(r.paper_weights(5), [1.0; 5]);
    /// # Ok::<(), loft_flock::FlockError>(())
    /// ```
    pub fn neighbour_weights(&self) -> impl Iterator<Item = (usize, f64)> + '_ {
        let offset = match self.weight_layout {
            WeightLayout::Paper => None,
            WeightLayout::Compact => Some(1),
        };
        self.neighbour_ids
            .iter()
            .enumerate()
            .filter_map(move |(k, &j)| {
                let component = offset.map_or(j, |o| o + k);
                self.weights.get(component).map(|&w| (j, w))
            })
    }

    /// The weights in the paper's layout for a swarm of `uavs` (from the compact
    /// layout: the UAVs outside `N_i`, which have no effect, get 0).
    pub fn paper_weights(&self, uavs: usize) -> Vec<f64> {
        match self.weight_layout {
            WeightLayout::Paper => self.weights.clone(),
            WeightLayout::Compact => {
                let mut full = vec![0.0; uavs];
                if let (Some(w), Some(own)) = (self.self_weight(), full.get_mut(self.uav)) {
                    *own = w;
                }
                for (j, w) in self.neighbour_weights() {
                    if let Some(slot) = full.get_mut(j) {
                        *slot = w;
                    }
                }
                full
            }
        }
    }
}

/// Σ_i Cost1_i and Σ_i Cost2_i at one step (the paper's Fig. 6).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CostSums {
    /// Time (s).
    pub t: f64,
    /// Σ_i Cost1_i.
    pub cost1: f64,
    /// Σ_i Cost2_i.
    pub cost2: f64,
}

/// A complete flight: `steps × uavs` records (step-major) and the states at
/// `t = steps · ts`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Flight {
    /// The scenario's name.
    pub scenario: String,
    /// The optimizer's name.
    pub optimizer: String,
    /// The flight's seed.
    pub seed: u64,
    /// The per-decision budget.
    pub budget: Budget,
    /// Sampling period `ts` (s).
    pub ts: f64,
    /// Number of UAVs.
    pub uavs: usize,
    /// Number of control steps.
    pub steps: usize,
    /// The layout of the records' weights (the scenario's).
    #[serde(default)]
    pub weight_layout: WeightLayout,
    /// `records[step * uavs + uav]`.
    pub records: Vec<StepRecord>,
    /// States at `t = steps · ts`.
    pub final_states: Vec<UavState>,
}

impl Flight {
    /// The record of `uav` at `step`.
    pub fn record(&self, step: usize, uav: usize) -> Option<&StepRecord> {
        if step < self.steps && uav < self.uavs {
            self.records.get(step * self.uavs + uav)
        } else {
            None
        }
    }

    /// The records of one step (empty beyond the flight).
    pub fn step_records(&self, step: usize) -> &[StepRecord] {
        let start = step.saturating_mul(self.uavs);
        self.records
            .get(start..start.saturating_add(self.uavs))
            .unwrap_or(&[])
    }

    /// Time of sample `step` (`step · ts`; `step = steps` is the final state).
    pub fn time(&self, step: usize) -> f64 {
        step as f64 * self.ts
    }

    /// Times of the `steps + 1` state samples.
    pub fn times(&self) -> Vec<f64> {
        (0..=self.steps).map(|k| self.time(k)).collect()
    }

    /// State of `uav` at sample `step` (`0..=steps`).
    pub fn state(&self, step: usize, uav: usize) -> Option<UavState> {
        if step == self.steps {
            self.final_states.get(uav).copied()
        } else {
            self.record(step, uav).map(|r| r.state)
        }
    }

    /// The swarm's states at sample `step` (`0..=steps`).
    pub fn states_at(&self, step: usize) -> Option<Vec<UavState>> {
        (0..self.uavs).map(|uav| self.state(step, uav)).collect()
    }

    /// The `steps + 1` states of one UAV.
    pub fn trajectory(&self, uav: usize) -> Vec<UavState> {
        (0..=self.steps)
            .filter_map(|k| self.state(k, uav))
            .collect()
    }

    /// Σ_i Cost1_i and Σ_i Cost2_i per control step (Fig. 6).
    pub fn cost_sums(&self) -> Vec<CostSums> {
        (0..self.steps)
            .map(|k| {
                let records = self.step_records(k);
                CostSums {
                    t: self.time(k),
                    cost1: records.iter().map(|r| r.cost1).sum(),
                    cost2: records.iter().map(|r| r.cost2).sum(),
                }
            })
            .collect()
    }

    /// Evaluations of the whole flight.
    pub fn total_evaluations(&self) -> EvaluationCounts {
        EvaluationCounts {
            base: self.records.iter().map(|r| r.evaluations).sum(),
            recreations: self.records.iter().map(|r| r.recreations).sum(),
        }
    }

    /// Writes the log as CSV, one row per UAV and sample, with a header (the format of
    /// [`CsvStepLog`], which writes the same bytes while a flight streams):
    ///
    /// `step,t,uav,x,y,h,v,psi,lambda,n_detected,detected,nearest,theta_m,aim,neighbours,
    /// cost1,cost2,cost3,cost4,cv,evaluations,recreations,front_size,fallback,` then the
    /// weights: `w0,…,w{n-1}` in the paper's layout, `w_self,weights` in the compact one.
    ///
    /// * `step` 0-based, `t` in s; the state columns are the state at `t`;
    /// * `detected`: the detected obstacles' 0-based indices joined by `;` (empty if
    ///   none); `nearest`: `Ind1` (empty if none); `aim`: `clear`, `gap`,
    ///   `marginal-point` or `abreast-or-past`;
    /// * `cost1..cv`: the predicted criteria of the chosen weights; `fallback` 0/1;
    /// * paper layout: `w0..`: the chosen weights, one column per UAV (component `uav`
    ///   is `w_i^i`); compact layout: `w_self` = `w_i^i` and `weights` = the
    ///   neighbours' weights as `j:w_i^j` pairs joined by `;`, ascending `j` (empty
    ///   without neighbours), so the row length does not grow with the swarm;
    /// * the last `uavs` rows (`step = steps`) hold the final states at `t = steps·ts`
    ///   with every decision column empty.
    ///
    /// Numbers are written in Rust's shortest round-trip form.
    ///
    /// # Errors
    /// The writer's I/O errors.
    pub fn write_csv<W: Write + ?Sized>(&self, out: &mut W) -> io::Result<()> {
        let mut log = CsvStepLog::new(out, self.uavs, self.weight_layout)?;
        log.write_records(&self.records)?;
        log.write_final_states(self.steps, self.time(self.steps), &self.final_states)
    }
}

/// Where a streamed flight ([`fly_with_sink`](crate::fly_with_sink)) hands its step
/// log, one control step at a time, instead of keeping it.
///
/// Closures `FnMut(&[StepRecord]) -> io::Result<()>` are sinks (ignoring the final
/// states); [`CsvStepLog`] writes the CSV step log.
pub trait StepSink {
    /// The records of one control step, in UAV order (called on the flight's thread,
    /// after every UAV of the step has decided).
    ///
    /// # Errors
    /// Any I/O error: the flight stops with [`StreamError::Sink`](crate::StreamError::Sink).
    fn step(&mut self, records: &[StepRecord]) -> io::Result<()>;

    /// The states at `t = steps · ts`, after the last step (default: ignored).
    ///
    /// # Errors
    /// As [`StepSink::step`].
    fn finish(&mut self, steps: usize, t: f64, final_states: &[UavState]) -> io::Result<()> {
        let _ = (steps, t, final_states);
        Ok(())
    }
}

impl<F: FnMut(&[StepRecord]) -> io::Result<()>> StepSink for F {
    fn step(&mut self, records: &[StepRecord]) -> io::Result<()> {
        self(records)
    }
}

/// The CSV step log ([`Flight::write_csv`]'s format, byte for byte) written as the
/// flight goes: the header when created, the rows of each step as it is handed over,
/// the final states at the end.
///
/// ```
/// use loft_core::Budget;
/// use loft_flock::{fly, fly_with_sink, ConstantWeights, CsvStepLog, Scenario};
/// let mut scenario = Scenario::paper();
/// scenario.simulation.t_max = 2.0;
/// let mut log = CsvStepLog::for_scenario(Vec::new(), &scenario)?;
/// let streamed = fly_with_sink(&scenario, &ConstantWeights::new(), Budget::unlimited(), 0, &mut log, &mut |_| {})?;
/// let stored = fly(&scenario, &ConstantWeights::new(), Budget::unlimited(), 0)?;
/// let mut csv = Vec::new();
/// stored.write_csv(&mut csv)?;
/// assert_eq!(log.into_inner(), csv);
/// assert_eq!(streamed.metrics, stored.metrics(&scenario));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug)]
pub struct CsvStepLog<W: Write> {
    out: W,
    uavs: usize,
    layout: WeightLayout,
}

impl<W: Write> CsvStepLog<W> {
    /// Starts the log of a swarm of `uavs` whose weights are in `layout`: writes the
    /// header.
    ///
    /// # Errors
    /// The writer's I/O errors.
    pub fn new(mut out: W, uavs: usize, layout: WeightLayout) -> io::Result<Self> {
        write!(
            out,
            "step,t,uav,x,y,h,v,psi,lambda,n_detected,detected,nearest,theta_m,aim,neighbours,\
             cost1,cost2,cost3,cost4,cv,evaluations,recreations,front_size,fallback"
        )?;
        match layout {
            WeightLayout::Paper => {
                for j in 0..uavs {
                    write!(out, ",w{j}")?;
                }
            }
            WeightLayout::Compact => write!(out, ",w_self,weights")?,
        }
        writeln!(out)?;
        Ok(Self { out, uavs, layout })
    }

    /// The log of `scenario`'s flight (its swarm size and weight layout).
    ///
    /// # Errors
    /// The writer's I/O errors.
    pub fn for_scenario(out: W, scenario: &Scenario) -> io::Result<Self> {
        Self::new(out, scenario.uavs.len(), scenario.simulation.weight_layout)
    }

    /// Writes one row per record.
    ///
    /// # Errors
    /// The writer's I/O errors.
    pub fn write_records(&mut self, records: &[StepRecord]) -> io::Result<()> {
        for r in records {
            self.write_record(r)?;
        }
        Ok(())
    }

    fn write_record(&mut self, r: &StepRecord) -> io::Result<()> {
        let out = &mut self.out;
        let s = &r.state;
        write!(
            out,
            "{},{},{},{},{},{},{},{},{},{},",
            r.step, r.t, r.uav, s.x, s.y, s.h, s.v, s.psi, s.lambda, r.detected,
        )?;
        write_joined(out, r.detected_obstacles.iter())?;
        write!(out, ",")?;
        if let Some(j) = r.nearest_obstacle {
            write!(out, "{j}")?;
        }
        write!(
            out,
            ",{},{},{},{},{},{},{},{},{},{},{},{}",
            r.theta_m,
            aim_name(r.aim),
            r.neighbours,
            r.cost1,
            r.cost2,
            r.cost3,
            r.cost4,
            r.cv,
            r.evaluations,
            r.recreations,
            r.front_size,
            u8::from(r.fallback),
        )?;
        match self.layout {
            WeightLayout::Paper => {
                let converted;
                let weights = if r.weight_layout == WeightLayout::Paper {
                    &r.weights
                } else {
                    converted = r.paper_weights(self.uavs);
                    &converted
                };
                for w in weights {
                    write!(out, ",{w}")?;
                }
            }
            WeightLayout::Compact => {
                write!(out, ",")?;
                if let Some(w) = r.self_weight() {
                    write!(out, "{w}")?;
                }
                write!(out, ",")?;
                let mut first = true;
                for (j, w) in r.neighbour_weights() {
                    let sep = if first { "" } else { ";" };
                    write!(out, "{sep}{j}:{w}")?;
                    first = false;
                }
            }
        }
        writeln!(out)
    }

    /// Writes the final rows: the states at `t = steps · ts`, decision columns empty.
    ///
    /// # Errors
    /// The writer's I/O errors.
    pub fn write_final_states(
        &mut self,
        steps: usize,
        t: f64,
        states: &[UavState],
    ) -> io::Result<()> {
        let weight_columns = match self.layout {
            WeightLayout::Paper => self.uavs,
            WeightLayout::Compact => 2,
        };
        for (uav, s) in states.iter().enumerate() {
            write!(
                self.out,
                "{},{},{},{},{},{},{},{},{}",
                steps, t, uav, s.x, s.y, s.h, s.v, s.psi, s.lambda
            )?;
            // 15 decision columns and the weights, empty.
            for _ in 0..15 + weight_columns {
                write!(self.out, ",")?;
            }
            writeln!(self.out)?;
        }
        Ok(())
    }

    /// Flushes the writer.
    ///
    /// # Errors
    /// The writer's I/O errors.
    pub fn flush(&mut self) -> io::Result<()> {
        self.out.flush()
    }

    /// The writer.
    pub fn into_inner(self) -> W {
        self.out
    }
}

impl<W: Write> StepSink for CsvStepLog<W> {
    fn step(&mut self, records: &[StepRecord]) -> io::Result<()> {
        self.write_records(records)
    }

    fn finish(&mut self, steps: usize, t: f64, final_states: &[UavState]) -> io::Result<()> {
        self.write_final_states(steps, t, final_states)?;
        self.flush()
    }
}

fn write_joined<'a, W: Write + ?Sized>(
    out: &mut W,
    items: impl Iterator<Item = &'a usize>,
) -> io::Result<()> {
    for (k, j) in items.enumerate() {
        if k == 0 {
            write!(out, "{j}")?;
        } else {
            write!(out, ";{j}")?;
        }
    }
    Ok(())
}

fn aim_name(aim: AimRule) -> &'static str {
    match aim {
        AimRule::Clear => "clear",
        AimRule::Gap => "gap",
        AimRule::MarginalPoint => "marginal-point",
        AimRule::AbreastOrPast => "abreast-or-past",
    }
}
