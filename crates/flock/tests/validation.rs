//! Scenario validation against hostile values: every
//! numeric field within its documented physical range (`loft_flock::limits`), no
//! derived quantity that overflows, no flight that starts in a collision.

use loft_core::Budget;
use loft_flock::limits::{MAX_COORDINATE, MAX_LENGTH, MAX_STATE_COORDINATE, MIN_LENGTH};
use loft_flock::*;
use proptest::prelude::*;

fn invalid(text: &str) -> ScenarioError {
    Scenario::from_toml_str(text).unwrap_err()
}

/// The field an error names (`None` for the errors that name UAVs or obstacles).
fn field_of(e: &ScenarioError) -> Option<&str> {
    match e {
        ScenarioError::NotFinite { field, .. }
        | ScenarioError::NotPositive { field, .. }
        | ScenarioError::Negative { field, .. }
        | ScenarioError::OutOfRange { field, .. }
        | ScenarioError::NotZeroOrWithin { field, .. }
        | ScenarioError::TooLarge { field, .. } => Some(field),
        ScenarioError::InvertedRange { lower_field, .. } => Some(lower_field),
        _ => None,
    }
}

/// The cases: an obstacle centre or radius so large that the squared distance
/// overflows used to give an infinite clearance and let a UAV start inside it.
#[test]
fn overflowing_obstacles_are_refused_with_the_range() {
    let inside_huge = "[[uavs]]\nx = 0.0\ny = 110.0\nh = 50.0\n\
                       [[obstacles]]\nx = 2e200\ny = 0.0\nradius = 3e200\n";
    let e = invalid(inside_huge);
    assert_eq!(
        e,
        ScenarioError::OutOfRange {
            field: "obstacles[0].x".into(),
            value: 2e200,
            min: -MAX_COORDINATE,
            max: MAX_COORDINATE
        }
    );
    // Short numbers in the message, not 201 digits.
    assert_eq!(
        e.to_string(),
        "obstacles[0].x = 2e200 is outside the allowed range [-10000000, 10000000]"
    );
    let radius_only = "[[obstacles]]\nx = 300.0\ny = 0.0\nradius = 3e200\n";
    assert!(matches!(
        invalid(radius_only),
        ScenarioError::OutOfRange { ref field, value, max, .. }
            if field == "obstacles[0].radius" && value == 3e200 && max == MAX_LENGTH
    ));
    let far = "[[obstacles]]\nx = 1e300\ny = 1e300\nradius = 5.0\n";
    assert!(matches!(
        invalid(far),
        ScenarioError::OutOfRange { ref field, .. } if field == "obstacles[0].x"
    ));
    // The same geometry scaled into the range is caught as what it is: a UAV inside
    // an obstacle.
    let inside = "[[uavs]]\nx = 0.0\ny = 110.0\nh = 50.0\n\
                  [[obstacles]]\nx = 2e6\ny = 0.0\nradius = 3e6\n";
    match invalid(inside) {
        ScenarioError::UavInsideEnvelope {
            uav: 0,
            obstacle: 0,
            distance,
            envelope,
        } => {
            assert_eq!(distance, 2e6f64.hypot(110.0));
            assert_eq!(envelope, 3e6 + 10.0);
        }
        other => panic!("unexpected {other:?}"),
    }
}

/// An obstacle at the edge of the range: the clearance metric is finite and right.
#[test]
fn far_obstacles_at_the_limit_give_finite_clearances() {
    let mut scenario = Scenario::paper();
    scenario.simulation.t_max = 1.0;
    scenario.obstacles = vec![Obstacle::new(MAX_COORDINATE, MAX_COORDINATE, 5.0, 100.0)];
    let flight = fly(&scenario, &ConstantWeights::new(), Budget::unlimited(), 0).unwrap();
    let m = flight.metrics(&scenario);
    let clearance = m.min_obstacle_clearance.unwrap();
    // Every UAV is within 200 m of the origin, the centre ≈ 1.414e7 m away.
    assert!(clearance.is_finite());
    assert!(
        (clearance - MAX_COORDINATE * 2f64.sqrt()).abs() < 300.0,
        "{clearance}"
    );
    assert_eq!(m.cost3_violations, 0);
}

/// Every numeric field of a scenario: a NaN, an infinity or a value beyond its range
/// is an error naming that field; nothing is accepted that the simulator's arithmetic
/// cannot carry.
#[test]
fn every_numeric_field_is_range_checked() {
    // (TOML with `V` for the value, the field named, whether 1e300 is acceptable:
    // thresholds that are only compared).
    let uav = |key: &str| {
        let mut fields = vec![("x", "0.0"), ("y", "0.0"), ("h", "50.0")];
        match fields.iter_mut().find(|(k, _)| *k == key) {
            Some(slot) => slot.1 = "V",
            None => fields.push((key, "V")),
        }
        let body: Vec<String> = fields.iter().map(|(k, v)| format!("{k} = {v}")).collect();
        format!("[[uavs]]\n{}\n", body.join("\n"))
    };
    let obstacle = |key: &str| {
        let mut fields = [
            ("x", "300.0"),
            ("y", "0.0"),
            ("radius", "5.0"),
            ("height", "100.0"),
        ];
        fields.iter_mut().find(|(k, _)| *k == key).unwrap().1 = "V";
        let body: Vec<String> = fields.iter().map(|(k, v)| format!("{k} = {v}")).collect();
        format!("[[obstacles]]\n{}\n", body.join("\n"))
    };
    let mut cases: Vec<(String, String, bool)> = Vec::new();
    let sections: [(&str, &[&str]); 7] = [
        ("simulation", &["ts", "t_max", "sub_step"]),
        (
            "model",
            &[
                "tau_v",
                "tau_psi",
                "tau_h",
                "tau_lambda",
                "v_min",
                "v_max",
                "lambda_min",
                "lambda_max",
                "n_max",
                "g",
            ],
        ),
        (
            "flocking",
            &[
                "k_f", "k_c", "k_avn", "k_ahe", "k_ve", "r1_comm", "r1_lim", "r_desire", "h_e",
            ],
        ),
        ("avoidance", &["r2_comm", "theta_lim", "r2_lim"]),
        ("objectives", &["f1", "f2"]),
        ("control", &["u_lim", "speed_tolerance", "yaw_tolerance"]),
        (
            "metrics",
            &[
                "speed_tolerance",
                "yaw_tolerance",
                "altitude_tolerance",
                "altitude_rate_tolerance",
            ],
        ),
    ];
    for (section, keys) in sections {
        for key in keys {
            let compared_only = matches!(section, "control" | "metrics");
            cases.push((
                format!("[{section}]\n{key} = V\n"),
                format!("{section}.{key}"),
                compared_only,
            ));
        }
    }
    for (k, ve) in ["[V, 0.0, 0.0]", "[10.0, V, 0.0]", "[10.0, 0.0, V]"]
        .iter()
        .enumerate()
    {
        cases.push((
            format!("[flocking]\nve = {ve}\n"),
            format!("flocking.ve[{k}]"),
            false,
        ));
    }
    for key in ["x", "y", "h", "v", "psi", "lambda"] {
        cases.push((uav(key), format!("uavs[0].{key}"), false));
    }
    for key in ["x", "y", "radius", "height"] {
        cases.push((obstacle(key), format!("obstacles[0].{key}"), false));
    }
    assert_eq!(cases.len(), 3 + 10 + 9 + 3 + 2 + 3 + 4 + 3 + 6 + 4);
    for (template, field, compared_only) in &cases {
        for value in ["nan", "inf", "-inf", "1e300", "-1e300"] {
            let text = template.replace('V', value);
            let result = Scenario::from_toml_str(&text);
            if *compared_only && value == "1e300" {
                result.unwrap_or_else(|e| panic!("{text}: {e}"));
                continue;
            }
            let e = result.expect_err(&text);
            assert_eq!(field_of(&e), Some(field.as_str()), "{text}: {e}");
            assert!(e.to_string().starts_with(field.as_str()), "{e}");
        }
    }
}

/// Values that divide (or are divided by) must not be vanishingly small.
#[test]
fn divisors_have_a_lower_bound() {
    for (text, field) in [
        ("[flocking]\nr1_lim = 1e-300\n", "flocking.r1_lim"),
        ("[model]\nv_min = 1e-300\n", "model.v_min"),
        ("[model]\ntau_psi = 1e-300\n", "model.tau_psi"),
        ("[simulation]\nts = 1e-300\n", "simulation.ts"),
        ("[simulation]\nsub_step = 1e-300\n", "simulation.sub_step"),
    ] {
        let e = invalid(text);
        assert!(
            matches!(e, ScenarioError::OutOfRange { field: ref f, .. } if f == field),
            "{text}: {e:?}"
        );
    }
    // R2_lim may be switched off (0), but a positive margin divides the violation.
    Scenario::from_toml_str("[avoidance]\nr2_lim = 0.0\n").unwrap();
    Scenario::from_toml_str(&format!("[avoidance]\nr2_lim = {MIN_LENGTH:e}\n")).unwrap();
    assert_eq!(
        invalid("[avoidance]\nr2_lim = 1e-300\n"),
        ScenarioError::NotZeroOrWithin {
            field: "avoidance.r2_lim".into(),
            value: 1e-300,
            min: MIN_LENGTH,
            max: MAX_LENGTH
        }
    );
    assert_eq!(
        invalid("[avoidance]\nr2_lim = 1e-300\n").to_string(),
        "avoidance.r2_lim = 1e-300 must be 0 or within [1e-6, 10000000]"
    );
}

/// The case: two UAVs 1e-9 m apart at the same altitude.
#[test]
fn uavs_starting_within_r1_lim_are_a_collision() {
    let pair = |dx: f64, h2: f64| {
        format!(
            "[[uavs]]\nx = 0.0\ny = 0.0\nh = 50.0\n[[uavs]]\nx = {dx:e}\ny = 0.0\nh = {h2}\n\
             [[uavs]]\nx = 50.0\ny = 0.0\nh = 50.0\n"
        )
    };
    let e = invalid(&pair(1e-9, 50.0));
    assert_eq!(
        e,
        ScenarioError::UavsTooClose {
            first: 0,
            second: 1,
            distance: 1e-9,
            r1_lim: 2.0
        }
    );
    assert_eq!(
        e.to_string(),
        "uavs[0] and uavs[1] start 1e-9 m apart horizontally, within flocking.r1_lim = 2 m: \
         the flight would start in a collision"
    );
    // Horizontal distance, as Cost4 and the collision count measure it: another
    // altitude does not help; R1_lim itself is a collision (d <= R1_lim).
    assert!(matches!(
        invalid(&pair(1.5, 80.0)),
        ScenarioError::UavsTooClose { first: 0, second: 1, distance, .. } if distance == 1.5
    ));
    assert!(matches!(
        invalid(&pair(2.0, 50.0)),
        ScenarioError::UavsTooClose { .. }
    ));
    Scenario::from_toml_str(&pair(2.0 + 1e-9, 50.0)).unwrap();
    // A smaller R1_lim accepts the pair.
    let text = format!("[flocking]\nr1_lim = 1.0\n{}", pair(1.5, 50.0));
    Scenario::from_toml_str(&text).unwrap();
    // The paper's start is valid (its closest pair is 3.1 m apart).
    Scenario::paper().validate().unwrap();
}

/// The pair reported is the first `(i, j)` in lexicographic order, with its distance;
/// distance 0 keeps its own error.
#[test]
fn the_first_colliding_pair_is_reported() {
    let mut s = Scenario::paper();
    s.uavs = vec![
        UavState::new(0.0, 0.0, 50.0, 10.0, 0.0, 0.0),
        UavState::new(30.0, 0.0, 50.0, 10.0, 0.0, 0.0),
        UavState::new(30.5, 0.0, 50.0, 10.0, 0.0, 0.0), // 0.5 m from UAV 1
        UavState::new(0.0, 1.0, 50.0, 10.0, 0.0, 0.0),  // 1 m from UAV 0
    ];
    s.obstacles.clear();
    assert_eq!(
        s.validate().unwrap_err(),
        ScenarioError::UavsTooClose {
            first: 0,
            second: 3,
            distance: 1.0,
            r1_lim: 2.0
        }
    );
    s.uavs[2] = UavState::new(0.0, 1.0, 70.0, 10.0, 0.0, 0.0);
    assert_eq!(
        s.validate().unwrap_err(),
        ScenarioError::UavsTooClose {
            first: 0,
            second: 2,
            distance: 1.0,
            r1_lim: 2.0
        }
    );
    s.uavs[3] = s.uavs[0];
    assert_eq!(
        s.validate().unwrap_err(),
        ScenarioError::UavsTooClose {
            first: 0,
            second: 2,
            distance: 1.0,
            r1_lim: 2.0
        }
    );
    s.uavs[2].x = 100.0;
    assert_eq!(
        s.validate().unwrap_err(),
        ScenarioError::CoincidentUavs {
            first: 0,
            second: 3,
            x: 0.0,
            y: 0.0
        }
    );
}

/// A swarm state no valid flight reaches is refused by the decision problem (it is a
/// public entry point: snapshots of arbitrary states).
#[test]
fn decision_states_beyond_the_limits_are_refused() {
    let scenario = Scenario::paper();
    let mut states = scenario.uavs.clone();
    states[3].y = 1e300;
    assert_eq!(
        DecisionProblem::new(&scenario, &states, 0, 0.0).unwrap_err(),
        FlockError::StateOutOfRange {
            uav: 3,
            component: "y",
            value: 1e300,
            limit: MAX_STATE_COORDINATE
        }
    );
    let mut states = scenario.uavs.clone();
    states[1].psi = -1e300;
    let e = DecisionProblem::new(&scenario, &states, 0, 0.0).unwrap_err();
    assert!(matches!(
        e,
        FlockError::StateOutOfRange {
            uav: 1,
            component: "psi",
            ..
        }
    ));
    assert_eq!(
        e.to_string(),
        "state of UAV 1: psi = -1e300 is outside [-1000000, 1000000]"
    );
    let snapshot = SwarmSnapshot::new(0, 0.0, states);
    assert!(matches!(
        snapshot.decision_problems(&scenario),
        Err(FlockError::StateOutOfRange { uav: 1, .. })
    ));
}

/// Brute force: the first pair `(i, j)` closer than `limit`.
fn first_close_pair(uavs: &[UavState], limit: f64) -> Option<(usize, usize, f64)> {
    (0..uavs.len())
        .flat_map(|i| (i + 1..uavs.len()).map(move |j| (i, j)))
        .map(|(i, j)| (i, j, uavs[i].horizontal_distance(&uavs[j])))
        .find(|&(_, _, d)| d <= limit)
}

fn scaled(value: f64, exponent: f64) -> f64 {
    value * 10f64.powf(exponent)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, max_global_rejects: 100_000, ..ProptestConfig::default() })]

    /// The pair check (a sweep in x) reports exactly the pair brute force finds,
    /// including UAVs sharing an x and pairs at exactly R1_lim.
    #[test]
    fn the_pair_check_matches_brute_force(
        points in proptest::collection::vec((0u8..40, 0u8..40), 1..30),
        r1_lim_tenths in 5u8..40,
    ) {
        let r1_lim = f64::from(r1_lim_tenths) / 10.0;
        let mut s = Scenario::paper();
        s.obstacles.clear();
        s.flocking.r1_lim = r1_lim;
        // Half-metre lattice: many equal x, distances exactly at R1_lim.
        s.uavs = points
            .iter()
            .map(|&(x, y)| UavState::new(f64::from(x) / 2.0, f64::from(y) / 2.0, 50.0, 10.0, 0.0, 0.0))
            .collect();
        let got = s.validate();
        match first_close_pair(&s.uavs, r1_lim) {
            None => prop_assert_eq!(got, Ok(())),
            Some((first, second, 0.0)) => prop_assert_eq!(got, Err(ScenarioError::CoincidentUavs {
                first, second, x: s.uavs[first].x, y: s.uavs[first].y,
            })),
            Some((first, second, distance)) => prop_assert_eq!(got, Err(ScenarioError::UavsTooClose {
                first, second, distance, r1_lim,
            })),
        }
    }

    /// Anything validation accepts, however extreme within the ranges, flies without
    /// a non-finite state or metric (no overflow in any derived quantity).
    #[test]
    fn accepted_extremes_fly_to_finite_values(
        obstacle in (-1.0f64..1.0, -1.0f64..1.0, -7.0f64..7.0, 0.0f64..7.0),
        swarm in (-1.0f64..1.0, -1.0f64..1.0, 0.5f64..6.0, 0.0f64..1.0),
        gains in proptest::collection::vec(-12.0f64..12.0, 7),
        ranges in (-6.0f64..7.0, -6.0f64..7.0, -6.0f64..7.0),
        speeds in (-3.0f64..4.0, 0.0f64..1.0),
    ) {
        let mut s = Scenario::paper();
        s.simulation.t_max = 0.5;
        let (ox, oy, radius, height) = obstacle;
        s.obstacles = vec![Obstacle::new(
            scaled(ox, 7.0),
            scaled(oy, 7.0),
            scaled(1.0, radius),
            scaled(1.0, height),
        )];
        // Five UAVs in a row `10^spacing` m apart, R1_lim below the spacing.
        let (dx, dy, spacing, r1_lim) = swarm;
        for (k, uav) in s.uavs.iter_mut().enumerate() {
            uav.x = scaled(dx, 6.0) * 5.0 + k as f64 * scaled(1.0, spacing);
            uav.y = scaled(dy, 6.0) * 5.0;
        }
        let f = &mut s.flocking;
        f.r1_lim = scaled(1.0, -6.0 + r1_lim * (spacing - 0.4 + 6.0));
        f.k_f = scaled(1.0, gains[0]);
        f.k_c = scaled(1.0, gains[1]);
        f.k_avn = scaled(1.0, gains[2]);
        f.k_ahe = scaled(1.0, gains[3]);
        f.k_ve = scaled(1.0, gains[4]);
        s.objectives.f1 = scaled(1.0, gains[5]);
        s.objectives.f2 = scaled(1.0, gains[6]);
        f.r1_comm = scaled(1.0, ranges.1);
        f.r_desire = scaled(1.0, ranges.2);
        s.avoidance.r2_lim = scaled(1.0, ranges.0);
        s.avoidance.r2_comm = scaled(1.0, ranges.1);
        let (v_max, v_min_fraction) = speeds;
        s.model.v_max = scaled(1.0, v_max);
        s.model.v_min = (s.model.v_max * v_min_fraction).max(1e-3);
        for uav in &mut s.uavs {
            uav.v = s.model.v_min;
        }
        // A UAV inside the (random, possibly huge) obstacle's envelope is refused.
        prop_assume!(s.validate().is_ok());
        let flight = fly(&s, &ConstantWeights::new(), Budget::unlimited(), 0).unwrap();
        prop_assert!(flight.final_states.iter().all(UavState::is_finite));
        for (name, value) in flight.metrics(&s).fields() {
            prop_assert!(value.is_none_or(f64::is_finite), "{name} = {value:?}");
        }
    }
}

/// A TOML error is one line that starts with the place and names the cause
/// (the parser's own message puts the cause on the fifth of six lines).
#[test]
fn toml_errors_are_one_line_with_line_column_and_cause() {
    let cases = [
        (
            "name = \"x\"\n[simulation]\nfoo = 1\n",
            "line 3, column 1: unknown field `foo`",
        ),
        (
            "name = \"x\"\n[simulation]\nts = \"fast\"\n",
            "line 3, column 6: invalid type",
        ),
        ("name = \"x\"\n[simulation\n", "line 2, column"),
        ("name = \"été\"\nbad key = 1\n", "line 2, column 5"),
    ];
    for (text, expected) in cases {
        let e = Scenario::from_toml_str(text).unwrap_err();
        let message = e.to_string();
        assert!(matches!(e, ScenarioError::Syntax { .. }), "{e:?}");
        assert!(
            message.starts_with(expected),
            "{message:?} does not start with {expected:?}"
        );
        assert!(!message.contains('\n'), "{message:?}");
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(1000))]

    /// Arbitrary text (biased towards scenario-like TOML) never panics the
    /// reader: a scenario or a typed error, on one line without control
    /// characters.
    #[test]
    fn the_scenario_reader_never_panics(
        pieces in proptest::collection::vec(proptest::prop_oneof![
            proptest::strategy::Just("name = \"s\"\n".to_string()),
            proptest::strategy::Just("[simulation]\n".to_string()),
            proptest::strategy::Just("[[uavs]]\n".to_string()),
            proptest::strategy::Just("[[obstacles]]\n".to_string()),
            proptest::strategy::Just("x = 1e308\n".to_string()),
            proptest::strategy::Just("t_max = -1\n".to_string()),
            proptest::strategy::Just("ts = nan\n".to_string()),
            proptest::strategy::Just("radius = inf\n".to_string()),
            proptest::strategy::Just("\u{0}\u{1b}[2J\"".to_string()),
            "[ -~]{0,12}\n",
            proptest::arbitrary::any::<String>(),
        ], 0..12),
    ) {
        let text: String = pieces.concat();
        if let Err(e) = Scenario::from_toml_str(&text) {
            let message = e.to_string();
            proptest::prop_assert!(!message.chars().any(char::is_control), "{:?}", message);
        }
    }
}
