//! The decision problem (§4.4–4.5) against a slow reference built from the public
//! model, flocking, perception and control functions, and its defining properties.

use loft_core::{
    Budget, Evaluation, EvaluationError, Evaluator, NoopObserver, Optimizer, Problem, ProblemError,
};
use loft_flock::*;
use rand::Rng;

/// One-step prediction the slow way: the full 6-state RK4 (or Euler) with the control
/// law rebuilt from the public functions at every stage (or held, for
/// `ControlHold::Commands`), neighbours extrapolated to each stage time.
fn reference_prediction(
    scenario: &Scenario,
    states: &[UavState],
    uav: usize,
    w: &[f64],
) -> UavState {
    let sim = &scenario.simulation;
    let (model, flocking, control) = (&scenario.model, &scenario.flocking, &scenario.control);
    let own = states[uav];
    let neighbours = neighbour_set(states, uav, flocking.r1_comm);
    let perception = perceive(&own, &scenario.obstacles, &scenario.avoidance, flocking);
    let (self_weight, weight_of): (f64, Box<dyn Fn(usize, usize) -> f64>) = match sim.weight_layout
    {
        WeightLayout::Paper => (w[uav], Box::new(|j, _| w[j])),
        WeightLayout::Compact => (w[0], Box::new(|_, k| w[1 + k])),
    };
    let law = |s: &UavState, tau: f64| -> Commands {
        // The law sees the UAV's velocity at its clamped speed (what the kinematics fly).
        let seen = UavState {
            v: model.clamp_speed(s.v),
            ..*s
        };
        let others: Vec<(UavState, f64)> = neighbours
            .iter()
            .enumerate()
            .map(|(k, &j)| {
                let o = states[j];
                let v = o.horizontal_velocity();
                let tau = match sim.neighbour_prediction {
                    NeighbourPrediction::ConstantVelocity => tau,
                    NeighbourPrediction::Frozen => 0.0,
                };
                (
                    UavState {
                        x: o.x + v.x * tau,
                        y: o.y + v.y * tau,
                        ..o
                    },
                    weight_of(j, k),
                )
            })
            .collect();
        let vf = flocking_velocity(&seen, &others, flocking);
        let vo = avoidance_velocity(perception.theta_m, self_weight, flocking.expected_speed());
        let hv = seen.horizontal_velocity();
        let u = control_input(vf, vo, [hv.x, hv.y], control.u_lim);
        autopilot_commands(
            s,
            u,
            model,
            control,
            flocking.expected_speed(),
            flocking.expected_yaw(),
        )
    };
    let m = sim.sub_steps();
    let h = sim.ts / m as f64;
    let add = |s: &UavState, k: &[f64; 6], dt: f64| UavState {
        x: s.x + dt * k[0],
        y: s.y + dt * k[1],
        h: s.h + dt * k[2],
        v: s.v + dt * k[3],
        psi: s.psi + dt * k[4],
        lambda: s.lambda + dt * k[5],
    };
    let held = law(&own, 0.0);
    let mut s = own;
    let mut yaw_shift = 0.0;
    for step in 0..m {
        let t0 = step as f64 * h;
        let rates = |st: &UavState, tau: f64| match sim.control_hold {
            ControlHold::Law => state_rates(st, &law(st, tau), model),
            ControlHold::Commands => {
                let c = Commands {
                    yaw: held.yaw + yaw_shift,
                    ..held
                };
                state_rates(st, &c, model)
            }
        };
        let next = match sim.integrator {
            Integrator::Rk4 => {
                let k1 = rates(&s, t0);
                let k2 = rates(&add(&s, &k1, h / 2.0), t0 + h / 2.0);
                let k3 = rates(&add(&s, &k2, h / 2.0), t0 + h / 2.0);
                let k4 = rates(&add(&s, &k3, h), t0 + h);
                let mut k = [0.0; 6];
                for i in 0..6 {
                    k[i] = (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]) / 6.0;
                }
                add(&s, &k, h)
            }
            Integrator::Euler => add(&s, &rates(&s, t0), h),
        };
        s = next;
        s.v = model.clamp_speed(s.v);
        s.lambda = model.clamp_altitude_rate(s.lambda);
        let wrapped = wrap_angle(s.psi);
        yaw_shift += wrapped - s.psi;
        s.psi = wrapped;
    }
    s
}

fn assert_close(a: &UavState, b: &UavState, tol: f64, what: &str) {
    let pairs = [
        (a.x, b.x),
        (a.y, b.y),
        (a.h, b.h),
        (a.v, b.v),
        (a.psi, b.psi),
        (a.lambda, b.lambda),
    ];
    for (k, (p, q)) in pairs.iter().enumerate() {
        assert!(
            (p - q).abs() <= tol,
            "{what}: component {k}: {p} vs {q}\n{a:?}\n{b:?}"
        );
    }
}

/// Swarm states along a constant-weights paper flight: neighbours, obstacles, gaps.
fn paper_swarm_states() -> (Scenario, Vec<(f64, Vec<UavState>)>) {
    let scenario = Scenario::paper();
    let flight = fly(&scenario, &ConstantWeights::new(), Budget::unlimited(), 0).unwrap();
    let steps = [0, 10, 20, 24, 30, 48, 60, 75];
    let states = steps
        .iter()
        .map(|&k| (flight.time(k), flight.states_at(k).unwrap()))
        .collect();
    (scenario, states)
}

#[test]
fn fast_prediction_equals_the_reference_for_every_option() {
    let (paper, swarms) = paper_swarm_states();
    let mut rng = loft_core::rng_from_seed(5);
    let mut variants = vec![paper.clone()];
    let mut v = paper.clone();
    v.simulation.control_hold = ControlHold::Commands;
    variants.push(v);
    let mut v = paper.clone();
    v.simulation.integrator = Integrator::Euler;
    variants.push(v);
    let mut v = paper.clone();
    v.simulation.neighbour_prediction = NeighbourPrediction::Frozen;
    v.simulation.weight_layout = WeightLayout::Compact;
    variants.push(v);
    let mut v = paper.clone();
    v.avoidance.gap_metric = GapMetric::Euclidean;
    v.avoidance.sector_axis = SectorAxis::Yaw;
    variants.push(v);
    // A tight swarm: the collision-avoidance term (Eq. 7) is active.
    let tight: Vec<UavState> = (0..4)
        .map(|i| {
            UavState::new(
                50.0 + 1.2 * i as f64,
                100.0 + 0.7 * i as f64,
                50.0,
                10.0,
                0.1 * i as f64,
                0.0,
            )
        })
        .collect();
    for scenario in &variants {
        for (t, states) in swarms.iter().chain(std::iter::once(&(0.0, tight.clone()))) {
            for uav in 0..states.len() {
                let problem = DecisionProblem::new(scenario, states, uav, *t).unwrap();
                for _ in 0..4 {
                    let w: Vec<f64> = (0..problem.dimension()).map(|_| rng.random()).collect();
                    let fast = problem.predict(&w).unwrap().state;
                    let slow = reference_prediction(scenario, states, uav, &w);
                    assert_close(
                        &fast,
                        &slow,
                        1e-9,
                        &format!("t = {t}, uav {uav}, {:?}", scenario.simulation),
                    );
                }
            }
        }
    }
}

#[test]
fn evaluation_reports_the_costs_of_the_prediction() {
    // Cost1..4 and CV recomputed by hand from the predicted state (Eqs. 12–15).
    let (scenario, swarms) = paper_swarm_states();
    let f = &scenario.flocking;
    let mut rng = loft_core::rng_from_seed(9);
    for (t, states) in &swarms {
        for uav in 0..states.len() {
            let problem = DecisionProblem::new(&scenario, states, uav, *t).unwrap();
            let w: Vec<f64> = (0..5).map(|_| rng.random()).collect();
            let p = problem.predict(&w).unwrap();
            let s = p.state;
            let predicted = |j: usize| {
                let o = states[j];
                let v = o.horizontal_velocity();
                (o.x + v.x * 0.5, o.y + v.y * 0.5, v)
            };
            let detected = !problem.perception().detected.is_empty();
            let cost1 = if detected {
                -s.x // ê = (1, 0)
            } else {
                (10.0 - s.v * s.psi.cos()).abs() + (s.v * s.psi.sin()).abs()
            };
            let mut cost2 = 0.0;
            for &j in problem.neighbours() {
                let (x, y, v) = predicted(j);
                let d = (x - s.x).hypot(y - s.y);
                cost2 += (f.r_desire - d).abs()
                    + (v.x - s.v * s.psi.cos()).abs()
                    + (v.y - s.v * s.psi.sin()).abs();
            }
            let mut cv = 0.0;
            let mut cost3 = 0.0;
            for o in &scenario.obstacles {
                let c = (s.x - o.x).hypot(s.y - o.y) - o.radius;
                if c <= 10.0 {
                    cost3 = 1.0;
                    cv += 1.0 + (10.0 - c) / 10.0;
                }
            }
            let mut cost4 = 0.0;
            for j in (0..5).filter(|&j| j != uav) {
                let (x, y, _) = predicted(j);
                let d = (x - s.x).hypot(y - s.y);
                if d <= 2.0 {
                    cost4 = 1.0;
                    cv += 1.0 + (2.0 - d) / 2.0;
                }
            }
            let c = p.costs;
            assert!(
                (c.cost1 - cost1).abs() < 1e-9 && (c.cost2 - cost2).abs() < 1e-9,
                "{c:?}"
            );
            assert_eq!((c.cost3, c.cost4), (cost3, cost4));
            assert!((c.cv - cv).abs() < 1e-12);
            // And through the Problem interface: objectives (Cost1, Cost2), g = CV.
            let mut out = Evaluation::for_problem(&problem);
            problem.evaluate(&w, &mut out).unwrap();
            assert_eq!(out.objectives(), &[c.cost1, c.cost2]);
            assert_eq!(out.constraints(), &[c.cv]);
            assert_eq!(out.violation(), c.cv);
        }
    }
}

#[test]
fn different_weights_give_different_objectives() {
    let scenario = Scenario::paper();
    let problem = DecisionProblem::new(&scenario, &scenario.uavs, 0, 0.0).unwrap();
    let a = problem.costs(&[1.0; 5]).unwrap();
    let b = problem.costs(&[0.5, 0.2, 0.9, 0.1, 0.7]).unwrap();
    let c = problem.costs(&[0.0; 5]).unwrap();
    assert_ne!((a.cost1, a.cost2), (b.cost1, b.cost2));
    assert_ne!((a.cost1, a.cost2), (c.cost1, c.cost2));
    assert_ne!((b.cost1, b.cost2), (c.cost1, c.cost2));
    // The weight of a UAV outside N_i has no effect: UAV 1 is alone far away.
    let mut states = scenario.uavs.clone();
    states[1].x += 100.0;
    let problem = DecisionProblem::new(&scenario, &states, 0, 0.0).unwrap();
    assert!(!problem.neighbours().contains(&1));
    let x = problem.costs(&[0.5, 0.0, 0.5, 0.5, 0.5]).unwrap();
    let y = problem.costs(&[0.5, 1.0, 0.5, 0.5, 0.5]).unwrap();
    assert_eq!(x, y);
}

#[test]
fn a_zero_self_weight_brakes() {
    // An isolated UAV at the expected velocity: w_i^i = 1 keeps it (u = 0 in the dead
    // zone), w_i^i = 0 removes vo and the control input u = -v decelerates it.
    let mut scenario = Scenario::paper();
    scenario.obstacles.clear();
    let states = [UavState::new(0.0, 0.0, 50.0, 10.0, 0.0, 0.0)];
    let problem = DecisionProblem::new(&scenario, &states, 0, 0.0).unwrap();
    let keep = problem.predict(&[1.0]).unwrap().state;
    let brake = problem.predict(&[0.0]).unwrap().state;
    // w = 0.8: vo = 8 m/s, u_1 = -2, V_c = 8 (above V_min: a milder brake).
    let half = problem.predict(&[0.8]).unwrap().state;
    assert!((keep.v - 10.0).abs() < 1e-12);
    assert!(
        brake.v < half.v && half.v < keep.v,
        "{} {} {}",
        brake.v,
        half.v,
        keep.v
    );
    assert!(brake.x < keep.x);
    // V_c = V - τ_v V = 0, clamped to V_min: V(0.5) = 5 + 5 e^{-0.5}.
    assert!((brake.v - (5.0 + 5.0 * (-0.5f64).exp())).abs() < 1e-6);
    // Alignment cost (nothing detected) is 0 at the expected velocity.
    assert!(problem.costs(&[1.0]).unwrap().cost1.abs() < 1e-9);
}

/// A scenario where only the deciding UAV moves under the law: no neighbours (tiny
/// communication range) and nothing perceived (tiny attention zone), so the hard
/// criteria can be probed by placing another UAV or an obstacle at the predictions.
fn probe_scenario() -> Scenario {
    let mut s = Scenario::paper();
    s.flocking.r1_comm = 1.0;
    s.avoidance.r2_comm = 1e-3;
    s.obstacles.clear();
    s
}

#[test]
fn a_candidate_ending_within_r1_lim_of_another_uav_is_infeasible() {
    let mut scenario = probe_scenario();
    let me = UavState::new(0.0, 0.0, 50.0, 10.0, 0.0, 0.0);
    let alone = DecisionProblem::new(&scenario, &[me], 0, 0.0).unwrap();
    let fast = alone.predict(&[1.0]).unwrap().state; // keeps 10 m/s: x̂ = 5
    let slow = alone.predict(&[0.0]).unwrap().state; // brakes: x̂ ≈ 4.4
    assert!(fast.x - slow.x > 0.5);
    // The other UAV flies east at 10 m/s and will be 1.8 m ahead of the fast
    // prediction; now it is 1.8 m ahead of us: outside R1_comm = 1, so it does not
    // act on the law, but Cost4 checks every UAV.
    let other = UavState::new(fast.x + 1.8 - 5.0, 0.0, 50.0, 10.0, 0.0, 0.0);
    scenario.uavs = vec![me, other];
    let problem = DecisionProblem::new(&scenario, &[me, other], 0, 0.0).unwrap();
    assert!(problem.neighbours().is_empty());
    let c_fast = problem.costs(&[1.0, 0.3]).unwrap();
    let c_slow = problem.costs(&[0.0, 0.3]).unwrap();
    assert_eq!(c_fast.cost4, 1.0);
    assert!(
        (c_fast.cv - (1.0 + (2.0 - 1.8) / 2.0)).abs() < 1e-9,
        "{c_fast:?}"
    );
    assert_eq!(c_slow.cost4, 0.0);
    assert_eq!(c_slow.cv, 0.0);
    assert!(c_slow.is_feasible() && !c_fast.is_feasible());
}

#[test]
fn a_candidate_ending_within_r2_lim_of_an_obstacle_is_infeasible() {
    let mut scenario = probe_scenario();
    let me = UavState::new(0.0, 0.0, 50.0, 10.0, 0.0, 0.0);
    let alone = DecisionProblem::new(&scenario, &[me], 0, 0.0).unwrap();
    let fast = alone.predict(&[1.0]).unwrap().state;
    let slow = alone.predict(&[0.0]).unwrap().state;
    // Obstacle surface 9.8 m beyond the fast prediction (clearance 9.8 <= R2_lim), and
    // ≈ 10.4 m beyond the slow one. Its envelope does not reach the (point-like)
    // attention zone, so the perception, hence the law, is unchanged.
    scenario.obstacles = vec![Obstacle::new(fast.x + 9.8 + 5.0, 0.0, 5.0, 100.0)];
    let problem = DecisionProblem::new(&scenario, &[me], 0, 0.0).unwrap();
    assert!(problem.perception().detected.is_empty());
    let c_fast = problem.costs(&[1.0]).unwrap();
    let c_slow = problem.costs(&[0.0]).unwrap();
    assert_eq!(c_fast.cost3, 1.0);
    assert!((c_fast.cv - (1.0 + 0.2 / 10.0)).abs() < 1e-9, "{c_fast:?}");
    assert_eq!((c_slow.cost3, c_slow.cv), (0.0, 0.0), "{slow:?}");
    // Above the obstacle's top the obstacle does not count (Cost3 needs ĥ <= H_o).
    scenario.obstacles[0].height = 20.0;
    let problem = DecisionProblem::new(&scenario, &[me], 0, 0.0).unwrap();
    assert_eq!(problem.costs(&[1.0]).unwrap().cv, 0.0);
}

#[test]
fn compact_layout_is_the_paper_layout_restricted_to_the_neighbours() {
    let paper = Scenario::paper();
    let mut compact = paper.clone();
    compact.simulation.weight_layout = WeightLayout::Compact;
    let mut states = paper.uavs.clone();
    states[3].y += 60.0; // UAV 3 leaves UAV 1's range
    let full = DecisionProblem::new(&paper, &states, 1, 0.0).unwrap();
    let small = DecisionProblem::new(&compact, &states, 1, 0.0).unwrap();
    assert_eq!(small.neighbours(), &[0, 2, 4]);
    assert_eq!(small.dimension(), 4);
    let w_small = [0.9, 0.1, 0.4, 0.7]; // self, then UAVs 0, 2, 4
    let w_full = [0.1, 0.9, 0.4, 0.123, 0.7];
    assert_eq!(small.costs(&w_small).unwrap(), full.costs(&w_full).unwrap());
    assert_eq!(
        small.paper_weights(&w_small).unwrap(),
        vec![0.1, 0.9, 0.4, 0.0, 0.7]
    );
}

#[test]
fn bad_inputs_are_typed_errors() {
    let scenario = Scenario::paper();
    assert!(matches!(
        DecisionProblem::new(&scenario, &scenario.uavs, 5, 0.0),
        Err(FlockError::UavOutOfRange { uav: 5, uavs: 5 })
    ));
    let problem = DecisionProblem::new(&scenario, &scenario.uavs, 0, 0.0).unwrap();
    assert!(matches!(
        problem.costs(&[1.0; 3]),
        Err(FlockError::DimensionMismatch {
            expected: 5,
            got: 3
        })
    ));
    let mut ev = Evaluator::new(&problem).unwrap();
    let (mut f, mut g) = ([0.0; 2], [0.0; 1]);
    assert_eq!(
        ev.evaluate(&[1.0; 4], &mut f, &mut g),
        Err(EvaluationError::Problem(ProblemError::DimensionMismatch {
            expected: 5,
            got: 4
        }))
    );
    // A buffer not sized for the problem is a shape error, as the evaluator's.
    let mut wrong = Evaluation::new(2, 0);
    assert_eq!(
        problem.evaluate(&[1.0; 5], &mut wrong),
        Err(EvaluationError::Problem(ProblemError::ShapeChanged {
            problem: "uav0-decision".into(),
            what: "constraint count",
            expected: 1,
            got: 0
        }))
    );
    let mut states = scenario.uavs.clone();
    states[2].x = f64::NAN;
    assert!(matches!(
        DecisionProblem::new(&scenario, &states, 0, 0.0),
        Err(FlockError::NonFiniteState { uav: 2, .. })
    ));
    let mut bad = scenario.clone();
    bad.simulation.ts = -1.0;
    assert!(matches!(
        DecisionProblem::new(&bad, &scenario.uavs, 0, 0.0),
        Err(FlockError::Scenario(ScenarioError::NotPositive { .. }))
    ));
}

#[test]
fn optimizers_of_this_crate_solve_the_problem_through_the_trait() {
    let scenario = Scenario::paper();
    let problem = DecisionProblem::new(&scenario, &scenario.uavs, 3, 0.0).unwrap();
    let out = RandomSearch::new(200)
        .run(&problem, Budget::evaluations(120), 4, &mut NoopObserver)
        .unwrap();
    assert_eq!(out.evaluations.base, 120);
    let pop = &out.population;
    let choice = select_decision(pop, &out.first_front).unwrap();
    // Eq. 24: the choice is a feasible member of the front, and no feasible member of
    // the population has a smaller Cost2 (the feasible Cost2 minimum is non-dominated).
    assert!(!choice.fallback && pop.is_feasible(choice.index));
    assert!(out.first_front.contains(&choice.index));
    let chosen = pop.objectives(choice.index);
    for i in (0..pop.len()).filter(|&i| pop.is_feasible(i)) {
        assert!(pop.objectives(i)[1] >= chosen[1], "member {i}");
    }
    // The front is the feasible non-dominated set (brute force).
    let dominates = |a: &[f64], b: &[f64]| {
        a.iter().zip(b).all(|(x, y)| x <= y) && a.iter().zip(b).any(|(x, y)| x < y)
    };
    let brute: Vec<usize> = (0..pop.len())
        .filter(|&i| pop.is_feasible(i))
        .filter(|&i| {
            !(0..pop.len())
                .any(|j| pop.is_feasible(j) && dominates(pop.objectives(j), pop.objectives(i)))
        })
        .collect();
    assert_eq!(out.first_front, brute);
    for (i, x) in out.population.decision_matrix().chunks(5).enumerate() {
        let f = problem.costs(x).unwrap();
        assert_eq!(out.population.objectives(i), &[f.cost1, f.cost2]);
    }
}
