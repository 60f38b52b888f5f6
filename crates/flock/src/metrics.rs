//! Flight metrics (flocking.md §6): progress, convergence, safety, formation, the
//! paper's Fig. 6 integrals and the optimizer's effort, from a logged [`Flight`].
//!
//! Every time metric is sampled at the control instants `t = k·ts`, `k = 0..=steps`
//! (the last sample is the final state), so its resolution is `ts`. "Never" is `None`.

use serde::{Deserialize, Serialize};

use crate::angles::wrap_angle;
use crate::flight::{Flight, StepRecord};
use crate::model::UavState;
use crate::perception::perceive;
use crate::scenario::Scenario;

/// The metrics of one flight: flat numeric fields (`Option` = "never" / undefined).
/// [`FlightMetrics::fields`] lists them for tabulation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FlightMetrics {
    /// First time every UAV is beyond every obstacle envelope along `ê`
    /// (`P·ê > max_j (c_j·ê + ρ_j)`); the paper: ≈ 27 s (modified MPIO).
    pub all_passed_time: Option<f64>,
    /// Time by which every UAV has entered region IV (first sample at which it detects
    /// exactly the `metrics.region_iv` set); the paper: ≈ 14.5 s.
    pub region_iv_entry_time: Option<f64>,
    /// Earliest first detection of an obstacle by any UAV.
    pub first_detection_time: Option<f64>,
    /// Latest last detection of an obstacle by any UAV.
    pub last_detection_time: Option<f64>,
    /// Mean horizontal speed over UAVs and samples (m/s).
    pub mean_speed: f64,
    /// Smallest final position along `ê` (m).
    pub final_progress_min: f64,
    /// Mean final position along `ê` (m).
    pub final_progress_mean: f64,
    /// Earliest time after which every UAV's speed stays within tolerance of `‖ve‖`.
    pub speed_convergence_time: Option<f64>,
    /// Earliest time after which every UAV's yaw stays within tolerance of `ψ_m`.
    pub yaw_convergence_time: Option<f64>,
    /// Earliest time after which every altitude stays within tolerance of `h_e`.
    pub altitude_convergence_time: Option<f64>,
    /// Earliest time after which every altitude rate stays within tolerance of 0.
    pub altitude_rate_convergence_time: Option<f64>,
    /// Smallest horizontal distance between two UAVs (m); `None` for one UAV.
    pub min_inter_uav_distance: Option<f64>,
    /// Smallest surface distance to an obstacle below whose top the UAV flies (m);
    /// `None` if there is none.
    pub min_obstacle_clearance: Option<f64>,
    /// UAV-samples with an obstacle clearance `<= R2_lim` (`Cost3 = 1` on the real flight).
    pub cost3_violations: u64,
    /// UAV-pair-samples closer than `R1_lim` (`Cost4 = 1` on the real flight).
    pub cost4_violations: u64,
    /// Mean over samples of the mean `|d^{ij} - R_desire|` over neighbour pairs (m);
    /// `None` if no sample has a neighbour pair.
    pub formation_error_mean: Option<f64>,
    /// The same at the final sample.
    pub formation_error_final: Option<f64>,
    /// Mean polarisation `|Σ v_i| / Σ |v_i|` (horizontal) over samples.
    pub polarisation_mean: f64,
    /// Polarisation at the final sample.
    pub polarisation_final: f64,
    /// Largest number of connected components of the `R1_comm` graph.
    pub components_max: u64,
    /// Components at the final sample.
    pub components_final: u64,
    /// `∫ Σ_i Cost1_i dt` over the control steps (Fig. 6a).
    pub cost1_integral: f64,
    /// `∫ Σ_i Cost2_i dt` over the control steps (Fig. 6b).
    pub cost2_integral: f64,
    /// Decisions taken (`steps × uavs`).
    pub decisions: u64,
    /// Mean base evaluations per decision.
    pub evaluations_per_decision: f64,
    /// Mean re-creation evaluations per decision.
    pub recreations_per_decision: f64,
    /// Decisions whose final population held no feasible candidate (Eq. 24 fallback).
    pub infeasible_decisions: u64,
}

impl FlightMetrics {
    /// `(name, value)` of every field, in declaration order (counts as `f64`).
    pub fn fields(&self) -> Vec<(&'static str, Option<f64>)> {
        vec![
            ("all_passed_time", self.all_passed_time),
            ("region_iv_entry_time", self.region_iv_entry_time),
            ("first_detection_time", self.first_detection_time),
            ("last_detection_time", self.last_detection_time),
            ("mean_speed", Some(self.mean_speed)),
            ("final_progress_min", Some(self.final_progress_min)),
            ("final_progress_mean", Some(self.final_progress_mean)),
            ("speed_convergence_time", self.speed_convergence_time),
            ("yaw_convergence_time", self.yaw_convergence_time),
            ("altitude_convergence_time", self.altitude_convergence_time),
            (
                "altitude_rate_convergence_time",
                self.altitude_rate_convergence_time,
            ),
            ("min_inter_uav_distance", self.min_inter_uav_distance),
            ("min_obstacle_clearance", self.min_obstacle_clearance),
            ("cost3_violations", Some(self.cost3_violations as f64)),
            ("cost4_violations", Some(self.cost4_violations as f64)),
            ("formation_error_mean", self.formation_error_mean),
            ("formation_error_final", self.formation_error_final),
            ("polarisation_mean", Some(self.polarisation_mean)),
            ("polarisation_final", Some(self.polarisation_final)),
            ("components_max", Some(self.components_max as f64)),
            ("components_final", Some(self.components_final as f64)),
            ("cost1_integral", Some(self.cost1_integral)),
            ("cost2_integral", Some(self.cost2_integral)),
            ("decisions", Some(self.decisions as f64)),
            (
                "evaluations_per_decision",
                Some(self.evaluations_per_decision),
            ),
            (
                "recreations_per_decision",
                Some(self.recreations_per_decision),
            ),
            (
                "infeasible_decisions",
                Some(self.infeasible_decisions as f64),
            ),
        ]
    }
}

/// Per-UAV metrics (not flat, so kept apart from [`FlightMetrics`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UavMetrics {
    /// The UAV (0-based).
    pub uav: usize,
    /// First sample with an obstacle detected.
    pub first_detection_time: Option<f64>,
    /// Last sample with an obstacle detected.
    pub last_detection_time: Option<f64>,
    /// First sample in region IV.
    pub region_iv_entry_time: Option<f64>,
    /// First sample beyond every obstacle envelope along `ê`.
    pub passed_time: Option<f64>,
    /// Smallest obstacle clearance (m).
    pub min_obstacle_clearance: Option<f64>,
    /// Mean speed (m/s).
    pub mean_speed: f64,
    /// Final position along `ê` (m).
    pub final_progress: f64,
}

/// What the metrics need of the scenario, computed once.
#[derive(Debug, Clone)]
struct Geometry<'a> {
    scenario: &'a Scenario,
    e: [f64; 2],
    pass_line: f64,
    region: Vec<usize>,
}

impl<'a> Geometry<'a> {
    fn new(scenario: &'a Scenario) -> Self {
        let e = scenario.flocking.expected_direction();
        let r2 = scenario.avoidance.r2_lim;
        let pass_line = scenario
            .obstacles
            .iter()
            .map(|o| o.x * e.x + o.y * e.y + o.envelope_radius(r2))
            .fold(f64::NEG_INFINITY, f64::max);
        let numbers = &scenario.metrics.region_iv;
        let mut region: Vec<usize> = if numbers
            .iter()
            .all(|&n| n >= 1 && n <= scenario.obstacles.len())
        {
            numbers.iter().map(|&n| n - 1).collect()
        } else {
            Vec::new()
        };
        region.sort_unstable();
        region.dedup();
        Self {
            scenario,
            e: [e.x, e.y],
            pass_line,
            region,
        }
    }

    fn progress(&self, s: &UavState) -> f64 {
        s.x * self.e[0] + s.y * self.e[1]
    }

    fn clearance(&self, s: &UavState) -> Option<f64> {
        self.scenario
            .obstacles
            .iter()
            .filter(|o| s.h <= o.height)
            .map(|o| o.surface_distance(s.horizontal_position()))
            .reduce(f64::min)
    }
}

impl Flight {
    /// The flight metrics of flocking.md §6 under `scenario` (the scenario flown: its
    /// obstacles, ranges, expected velocity and metric settings), computed by a
    /// [`MetricsAccumulator`] fed the stored steps (so a streamed flight's metrics
    /// are the same, bit for bit).
    ///
    /// ```
    /// use loft_core::Budget;
    /// use loft_flock::{fly, ConstantWeights, Scenario};
    /// let mut scenario = Scenario::paper();
    /// scenario.simulation.t_max = 14.5;
    /// let flight = fly(&scenario, &ConstantWeights::new(), Budget::unlimited(), 0)?;
    /// let m = flight.metrics(&scenario);
    /// assert_eq!(m.first_detection_time, Some(0.0)); // obstacle 1 is seen from the start
    /// assert_eq!(m.decisions, 150);
    /// assert_eq!(m.cost4_violations, 0); // no two UAVs within R1_lim
    /// assert!(m.fields().iter().any(|(name, _)| *name == "region_iv_entry_time"));
    /// # Ok::<(), loft_flock::FlockError>(())
    /// ```
    pub fn metrics(&self, scenario: &Scenario) -> FlightMetrics {
        self.accumulated(scenario).0
    }

    /// Per-UAV metrics under `scenario`.
    pub fn uav_metrics(&self, scenario: &Scenario) -> Vec<UavMetrics> {
        self.accumulated(scenario).1
    }

    fn accumulated(&self, scenario: &Scenario) -> (FlightMetrics, Vec<UavMetrics>) {
        let mut accumulator = MetricsAccumulator::with_shape(scenario, self.uavs, self.ts);
        for k in 0..self.steps {
            // Whatever records a truncated flight has of step k.
            let start = k.saturating_mul(self.uavs).min(self.records.len());
            let end = start.saturating_add(self.uavs).min(self.records.len());
            accumulator.push_step(&self.records[start..end]);
        }
        accumulator.finish(&self.final_states)
    }
}

/// Per-UAV running values of a [`MetricsAccumulator`].
#[derive(Debug, Clone, Default)]
struct UavRun {
    first_detection: Option<f64>,
    last_detection: Option<f64>,
    region_entry: Option<f64>,
    passed: Option<f64>,
    clearance: Option<f64>,
    speed_sum: f64,
    samples: usize,
}

/// The convergence criteria of [`FlightMetrics`], in the order of its fields: speed,
/// yaw, altitude, altitude rate.
const CRITERIA: usize = 4;

/// The flight metrics computed step by step, for a flight whose records are not kept
/// ([`fly_with_sink`](crate::fly_with_sink)): feed every control step's records in
/// order with [`MetricsAccumulator::push_step`], then the final states to
/// [`MetricsAccumulator::finish`]. Memory: O(UAVs), whatever the number of steps.
/// The result equals [`Flight::metrics`] and [`Flight::uav_metrics`] of the same
/// flight, bit for bit (they are computed by this accumulator).
///
/// ```
/// use loft_core::Budget;
/// use loft_flock::{fly, ConstantWeights, MetricsAccumulator, Scenario};
/// let mut scenario = Scenario::paper();
/// scenario.simulation.t_max = 5.0;
/// let flight = fly(&scenario, &ConstantWeights::new(), Budget::unlimited(), 0)?;
/// let mut accumulator = MetricsAccumulator::new(&scenario);
/// for k in 0..flight.steps {
///     accumulator.push_step(flight.step_records(k));
/// }
/// let (metrics, per_uav) = accumulator.finish(&flight.final_states);
/// assert_eq!(metrics, flight.metrics(&scenario));
/// assert_eq!(per_uav, flight.uav_metrics(&scenario));
/// # Ok::<(), loft_flock::FlockError>(())
/// ```
#[derive(Debug, Clone)]
pub struct MetricsAccumulator<'a> {
    geometry: Geometry<'a>,
    uavs: usize,
    ts: f64,
    /// Samples fed so far (sample `k` is at `t = k · ts`).
    samples: usize,
    per_uav: Vec<UavRun>,
    /// Per convergence criterion, the last sample at which some UAV was outside its
    /// tolerance (or missing).
    last_unconverged: [Option<usize>; CRITERIA],
    min_inter: Option<f64>,
    min_clearance: Option<f64>,
    cost3_violations: u64,
    cost4_violations: u64,
    formation_sum: f64,
    formation_samples: usize,
    polarisation_sum: f64,
    components_max: u64,
    decisions: u64,
    base_evaluations: u64,
    recreations: u64,
    infeasible_decisions: u64,
    /// Σ_k Σ_i Cost1_i (folded as `Iterator::sum` folds the per-step sums).
    cost1_sum: f64,
    cost2_sum: f64,
    /// Union-find scratch of the `R1_comm` graph.
    parent: Vec<usize>,
}

/// What the last sample needs to report: formation error, polarisation, components.
type SampleSummary = (Option<f64>, f64, u64);

impl<'a> MetricsAccumulator<'a> {
    /// An accumulator for a flight of `scenario` (its UAV count and `ts`).
    pub fn new(scenario: &'a Scenario) -> Self {
        Self::with_shape(scenario, scenario.uavs.len(), scenario.simulation.ts)
    }

    fn with_shape(scenario: &'a Scenario, uavs: usize, ts: f64) -> Self {
        Self {
            geometry: Geometry::new(scenario),
            uavs,
            ts,
            samples: 0,
            per_uav: vec![UavRun::default(); uavs],
            last_unconverged: [None; CRITERIA],
            min_inter: None,
            min_clearance: None,
            cost3_violations: 0,
            cost4_violations: 0,
            formation_sum: 0.0,
            formation_samples: 0,
            polarisation_sum: 0.0,
            components_max: 0,
            decisions: 0,
            base_evaluations: 0,
            recreations: 0,
            infeasible_decisions: 0,
            cost1_sum: std::iter::empty::<f64>().sum(),
            cost2_sum: std::iter::empty::<f64>().sum(),
            parent: Vec::new(),
        }
    }

    fn time(&self, sample: usize) -> f64 {
        sample as f64 * self.ts
    }

    /// Feeds the records of the next control step (in UAV order; one per UAV). A step
    /// with records missing (a truncated [`Flight`]) counts as a sample at which the
    /// swarm metrics are undefined and the swarm is not converged, and its
    /// `Σ Cost` are left out of the integrals; its records still count as decisions
    /// and in the per-UAV metrics.
    pub fn push_step(&mut self, records: &[StepRecord]) {
        let complete = records.len() == self.uavs;
        self.decisions += records.len() as u64;
        for r in records {
            self.base_evaluations += r.evaluations;
            self.recreations += r.recreations;
            self.infeasible_decisions += u64::from(r.fallback);
        }
        if complete {
            self.cost1_sum += records.iter().map(|r| r.cost1).sum::<f64>();
            self.cost2_sum += records.iter().map(|r| r.cost2).sum::<f64>();
        }
        let t = self.time(self.samples);
        for (uav, r) in records.iter().take(self.uavs).enumerate() {
            self.uav_sample(uav, t, &r.state, &r.detected_obstacles);
        }
        let states: Vec<UavState> = records.iter().take(self.uavs).map(|r| r.state).collect();
        self.swarm_sample(&states, complete);
    }

    /// Feeds the final states (`t = steps · ts`) and returns the flight metrics and
    /// the per-UAV metrics.
    pub fn finish(mut self, final_states: &[UavState]) -> (FlightMetrics, Vec<UavMetrics>) {
        let t = self.time(self.samples);
        let sc = self.geometry.scenario;
        for (uav, s) in final_states.iter().take(self.uavs).enumerate() {
            let detected = perceive(s, &sc.obstacles, &sc.avoidance, &sc.flocking).detected;
            self.uav_sample(uav, t, s, &detected);
        }
        let states = &final_states[..final_states.len().min(self.uavs)];
        let last = self.swarm_sample(states, final_states.len() == self.uavs);
        self.report(final_states, last)
    }

    fn uav_sample(&mut self, uav: usize, t: f64, s: &UavState, detected: &[usize]) {
        let g = &self.geometry;
        let run = &mut self.per_uav[uav];
        if !detected.is_empty() {
            run.first_detection.get_or_insert(t);
            run.last_detection = Some(t);
        }
        if run.region_entry.is_none() && !g.region.is_empty() && detected == g.region {
            run.region_entry = Some(t);
        }
        if run.passed.is_none() && g.progress(s) > g.pass_line {
            run.passed = Some(t);
        }
        if let Some(c) = g.clearance(s) {
            run.clearance = Some(run.clearance.map_or(c, |m| m.min(c)));
        }
        run.speed_sum += s.v;
        run.samples += 1;
    }

    /// The swarm metrics of one sample; `None` (and the sample counts as
    /// unconverged) if a UAV is missing.
    fn swarm_sample(&mut self, states: &[UavState], complete: bool) -> Option<SampleSummary> {
        let sample = self.samples;
        self.samples += 1;
        let sc = self.geometry.scenario;
        let flocking = &sc.flocking;
        let (expected_speed, expected_yaw) = (flocking.expected_speed(), flocking.expected_yaw());
        let tol = &sc.metrics;
        let converged: [&dyn Fn(&UavState) -> bool; CRITERIA] = [
            &|s| (s.v - expected_speed).abs() <= tol.speed_tolerance,
            &|s| wrap_angle(s.psi - expected_yaw).abs() <= tol.yaw_tolerance,
            &|s| (s.h - flocking.h_e).abs() <= tol.altitude_tolerance,
            &|s| s.lambda.abs() <= tol.altitude_rate_tolerance,
        ];
        for (last, ok) in self.last_unconverged.iter_mut().zip(converged) {
            if !(complete && states.iter().all(ok)) {
                *last = Some(sample);
            }
        }
        if !complete {
            return None;
        }
        let r2_lim = sc.avoidance.r2_lim;
        for s in states {
            if let Some(c) = self.geometry.clearance(s) {
                self.min_clearance = Some(self.min_clearance.map_or(c, |m| m.min(c)));
                if c <= r2_lim {
                    self.cost3_violations += 1;
                }
            }
        }
        let mut pair_error = 0.0;
        let mut pairs = 0usize;
        let parent = &mut self.parent;
        parent.clear();
        parent.extend(0..states.len());
        for i in 0..states.len() {
            for j in i + 1..states.len() {
                let d = states[i].horizontal_distance(&states[j]);
                self.min_inter = Some(self.min_inter.map_or(d, |m: f64| m.min(d)));
                if d <= flocking.r1_lim {
                    self.cost4_violations += 1;
                }
                if d <= flocking.r1_comm {
                    pair_error += (d - flocking.r_desire).abs();
                    pairs += 1;
                    let (a, b) = (find(parent, i), find(parent, j));
                    parent[a] = b;
                }
            }
        }
        let formation = (pairs > 0).then(|| pair_error / pairs as f64);
        if let Some(f) = formation {
            self.formation_sum += f;
            self.formation_samples += 1;
        }
        let components = (0..states.len()).filter(|&i| find(parent, i) == i).count() as u64;
        self.components_max = self.components_max.max(components);
        let (mut sx, mut sy, mut norms) = (0.0, 0.0, 0.0);
        for s in states {
            let v = s.horizontal_velocity();
            sx += v.x;
            sy += v.y;
            norms += v.norm();
        }
        let polarisation = if norms > 0.0 {
            sx.hypot(sy) / norms
        } else {
            1.0
        };
        self.polarisation_sum += polarisation;
        Some((formation, polarisation, components))
    }

    fn report(
        &self,
        final_states: &[UavState],
        last: Option<SampleSummary>,
    ) -> (FlightMetrics, Vec<UavMetrics>) {
        let g = &self.geometry;
        let per_uav: Vec<UavMetrics> = self
            .per_uav
            .iter()
            .enumerate()
            .map(|(uav, run)| UavMetrics {
                uav,
                first_detection_time: run.first_detection,
                last_detection_time: run.last_detection,
                region_iv_entry_time: run.region_entry,
                passed_time: run.passed,
                min_obstacle_clearance: run.clearance,
                mean_speed: run.speed_sum / run.samples.max(1) as f64,
                final_progress: final_states.get(uav).map_or(f64::NAN, |s| g.progress(s)),
            })
            .collect();
        let all_of = |f: &dyn Fn(&UavMetrics) -> Option<f64>| -> Option<f64> {
            per_uav
                .iter()
                .map(f)
                .try_fold(f64::NEG_INFINITY, |acc, v| v.map(|v| acc.max(v)))
                .filter(|_| !per_uav.is_empty())
        };
        let region_iv_entry_time = if g.region.is_empty() {
            None
        } else {
            all_of(&|m| m.region_iv_entry_time)
        };
        // Earliest sample after which a criterion holds to the end: the one after its
        // last failure; never if it fails at the last sample.
        let convergence = |criterion: usize| match self.last_unconverged[criterion] {
            None => Some(self.time(0)),
            Some(last) if last + 1 < self.samples => Some(self.time(last + 1)),
            Some(_) => None,
        };
        let per_decision = |x: u64| {
            if self.decisions > 0 {
                x as f64 / self.decisions as f64
            } else {
                0.0
            }
        };
        let mean_speed = if per_uav.is_empty() {
            0.0
        } else {
            per_uav.iter().map(|m| m.mean_speed).sum::<f64>() / per_uav.len() as f64
        };
        let progress: Vec<f64> = per_uav.iter().map(|m| m.final_progress).collect();
        let (formation_final, polarisation_final, components_final) =
            last.unwrap_or((None, 1.0, 0));
        let metrics = FlightMetrics {
            all_passed_time: all_of(&|m| m.passed_time),
            region_iv_entry_time,
            first_detection_time: per_uav
                .iter()
                .filter_map(|m| m.first_detection_time)
                .reduce(f64::min),
            last_detection_time: per_uav
                .iter()
                .filter_map(|m| m.last_detection_time)
                .reduce(f64::max),
            mean_speed,
            final_progress_min: progress.iter().copied().fold(f64::INFINITY, f64::min),
            final_progress_mean: progress.iter().sum::<f64>() / progress.len().max(1) as f64,
            speed_convergence_time: convergence(0),
            yaw_convergence_time: convergence(1),
            altitude_convergence_time: convergence(2),
            altitude_rate_convergence_time: convergence(3),
            min_inter_uav_distance: self.min_inter,
            min_obstacle_clearance: self.min_clearance,
            cost3_violations: self.cost3_violations,
            cost4_violations: self.cost4_violations,
            formation_error_mean: (self.formation_samples > 0)
                .then(|| self.formation_sum / self.formation_samples as f64),
            formation_error_final: formation_final,
            polarisation_mean: self.polarisation_sum / self.samples as f64,
            polarisation_final,
            components_max: self.components_max,
            components_final,
            cost1_integral: self.cost1_sum * self.ts,
            cost2_integral: self.cost2_sum * self.ts,
            decisions: self.decisions,
            evaluations_per_decision: per_decision(self.base_evaluations),
            recreations_per_decision: per_decision(self.recreations),
            infeasible_decisions: self.infeasible_decisions,
        };
        (metrics, per_uav)
    }
}

fn find(parent: &mut [usize], mut i: usize) -> usize {
    while parent[i] != i {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    i
}
