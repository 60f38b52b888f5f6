//! The flight metrics as they were computed before streaming (the whole stored
//! flight at once, sample-major loops per metric), kept as an independent reference:
//! the accumulator behind `Flight::metrics` and `fly_with_sink` must give the same
//! values, bit for bit, on any flight, including truncated ones.

#![allow(dead_code)]

use loft_flock::{perceive, wrap_angle, Flight, FlightMetrics, Scenario, UavMetrics, UavState};

/// What the metrics need of the scenario, computed once.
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
            .map(|o| (s.horizontal_position() - o.centre()).norm() - o.radius)
            .reduce(f64::min)
    }
}

fn detected_at(flight: &Flight, geometry: &Geometry<'_>, step: usize, uav: usize) -> Vec<usize> {
    if let Some(r) = flight.record(step, uav) {
        return r.detected_obstacles.clone();
    }
    match flight.state(step, uav) {
        Some(s) => {
            let sc = geometry.scenario;
            perceive(&s, &sc.obstacles, &sc.avoidance, &sc.flocking).detected
        }
        None => Vec::new(),
    }
}

/// Earliest sample time after which `ok` holds for every UAV to the end; `None` if it
/// fails at the last sample.
fn convergence_time(flight: &Flight, ok: impl Fn(&UavState) -> bool) -> Option<f64> {
    let mut earliest = None;
    for k in (0..=flight.steps).rev() {
        let all = (0..flight.uavs).all(|i| flight.state(k, i).is_some_and(|s| ok(&s)));
        if all {
            earliest = Some(flight.time(k));
        } else {
            break;
        }
    }
    earliest
}

pub fn metrics(flight: &Flight, scenario: &Scenario) -> FlightMetrics {
    let this = flight;
    let g = Geometry::new(scenario);
    let per_uav = uav_metrics(this, scenario);
    let samples = this.steps + 1;
    let flocking = &scenario.flocking;
    let r2_lim = scenario.avoidance.r2_lim;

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
    let all_passed_time = all_of(&|m| m.passed_time);
    let first_detection_time = per_uav
        .iter()
        .filter_map(|m| m.first_detection_time)
        .reduce(f64::min);
    let last_detection_time = per_uav
        .iter()
        .filter_map(|m| m.last_detection_time)
        .reduce(f64::max);

    let expected_speed = flocking.expected_speed();
    let expected_yaw = flocking.expected_yaw();
    let tol = &scenario.metrics;
    let speed_convergence_time = convergence_time(this, |s| {
        (s.v - expected_speed).abs() <= tol.speed_tolerance
    });
    let yaw_convergence_time = convergence_time(this, |s| {
        wrap_angle(s.psi - expected_yaw).abs() <= tol.yaw_tolerance
    });
    let altitude_convergence_time = convergence_time(this, |s| {
        (s.h - flocking.h_e).abs() <= tol.altitude_tolerance
    });
    let altitude_rate_convergence_time =
        convergence_time(this, |s| s.lambda.abs() <= tol.altitude_rate_tolerance);

    let mut min_inter = None::<f64>;
    let mut min_clearance = None::<f64>;
    let mut cost3_violations = 0u64;
    let mut cost4_violations = 0u64;
    let mut formation_sum = 0.0;
    let mut formation_samples = 0usize;
    let mut formation_final = None;
    let mut polarisation_sum = 0.0;
    let mut polarisation_final = 1.0;
    let mut components_max = 0u64;
    let mut components_final = 0u64;
    for k in 0..samples {
        let Some(states) = this.states_at(k) else {
            continue;
        };
        for s in &states {
            if let Some(c) = g.clearance(s) {
                min_clearance = Some(min_clearance.map_or(c, |m: f64| m.min(c)));
                if c <= r2_lim {
                    cost3_violations += 1;
                }
            }
        }
        let mut pair_error = 0.0;
        let mut pairs = 0usize;
        let mut parent: Vec<usize> = (0..states.len()).collect();
        for i in 0..states.len() {
            for j in i + 1..states.len() {
                let d = states[i].horizontal_distance(&states[j]);
                min_inter = Some(min_inter.map_or(d, |m: f64| m.min(d)));
                if d <= flocking.r1_lim {
                    cost4_violations += 1;
                }
                if d <= flocking.r1_comm {
                    pair_error += (d - flocking.r_desire).abs();
                    pairs += 1;
                    let (a, b) = (find(&mut parent, i), find(&mut parent, j));
                    parent[a] = b;
                }
            }
        }
        let formation = (pairs > 0).then(|| pair_error / pairs as f64);
        if let Some(f) = formation {
            formation_sum += f;
            formation_samples += 1;
        }
        let components = (0..states.len())
            .filter(|&i| find(&mut parent, i) == i)
            .count() as u64;
        components_max = components_max.max(components);
        let (mut sx, mut sy, mut norms) = (0.0, 0.0, 0.0);
        for s in &states {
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
        polarisation_sum += polarisation;
        if k + 1 == samples {
            formation_final = formation;
            polarisation_final = polarisation;
            components_final = components;
        }
    }

    let decisions = this.records.len() as u64;
    let counts = this.total_evaluations();
    let per_decision = |x: u64| {
        if decisions > 0 {
            x as f64 / decisions as f64
        } else {
            0.0
        }
    };
    let sums = this.cost_sums();
    let mean_speed = if per_uav.is_empty() {
        0.0
    } else {
        per_uav.iter().map(|m| m.mean_speed).sum::<f64>() / per_uav.len() as f64
    };
    let progress: Vec<f64> = per_uav.iter().map(|m| m.final_progress).collect();
    FlightMetrics {
        all_passed_time,
        region_iv_entry_time,
        first_detection_time,
        last_detection_time,
        mean_speed,
        final_progress_min: progress.iter().copied().fold(f64::INFINITY, f64::min),
        final_progress_mean: progress.iter().sum::<f64>() / progress.len().max(1) as f64,
        speed_convergence_time,
        yaw_convergence_time,
        altitude_convergence_time,
        altitude_rate_convergence_time,
        min_inter_uav_distance: min_inter,
        min_obstacle_clearance: min_clearance,
        cost3_violations,
        cost4_violations,
        formation_error_mean: (formation_samples > 0)
            .then(|| formation_sum / formation_samples as f64),
        formation_error_final: formation_final,
        polarisation_mean: polarisation_sum / samples as f64,
        polarisation_final,
        components_max,
        components_final,
        cost1_integral: sums.iter().map(|s| s.cost1).sum::<f64>() * this.ts,
        cost2_integral: sums.iter().map(|s| s.cost2).sum::<f64>() * this.ts,
        decisions,
        evaluations_per_decision: per_decision(counts.base),
        recreations_per_decision: per_decision(counts.recreations),
        infeasible_decisions: this.records.iter().filter(|r| r.fallback).count() as u64,
    }
}

/// Per-UAV metrics under `scenario`.
pub fn uav_metrics(this: &Flight, scenario: &Scenario) -> Vec<UavMetrics> {
    let g = Geometry::new(scenario);
    (0..this.uavs)
        .map(|uav| {
            let mut first = None;
            let mut last = None;
            let mut region_entry = None;
            let mut passed = None;
            let mut clearance = None::<f64>;
            let mut speed_sum = 0.0;
            let mut count = 0usize;
            for k in 0..=this.steps {
                let Some(s) = this.state(k, uav) else {
                    continue;
                };
                let t = this.time(k);
                let detected = detected_at(this, &g, k, uav);
                if !detected.is_empty() {
                    first.get_or_insert(t);
                    last = Some(t);
                }
                if region_entry.is_none() && !g.region.is_empty() && detected == g.region {
                    region_entry = Some(t);
                }
                if passed.is_none() && g.progress(&s) > g.pass_line {
                    passed = Some(t);
                }
                if let Some(c) = g.clearance(&s) {
                    clearance = Some(clearance.map_or(c, |m| m.min(c)));
                }
                speed_sum += s.v;
                count += 1;
            }
            let final_progress = this
                .final_states
                .get(uav)
                .map_or(f64::NAN, |s| g.progress(s));
            UavMetrics {
                uav,
                first_detection_time: first,
                last_detection_time: last,
                region_iv_entry_time: region_entry,
                passed_time: passed,
                min_obstacle_clearance: clearance,
                mean_speed: speed_sum / count.max(1) as f64,
                final_progress,
            }
        })
        .collect()
}

fn find(parent: &mut [usize], mut i: usize) -> usize {
    while parent[i] != i {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    i
}
