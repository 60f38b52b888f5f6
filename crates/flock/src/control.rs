//! The control law of paper §5 Step 11: the control input (Eq. 25) with its dead
//! zone, and the autopilot inversion (Eq. 26, `τ_i = τ_λ` \[A17\]) with the snapping
//! of the speed and yaw commands.
//!
//! With the inversion, the closed loop is simply "acceleration = u" (saturated):
//! `V̇ = u·e_ψ`, `V ψ̇ = u·n_ψ`, `λ̇ = u_3`.

use serde::{Deserialize, Serialize};

use crate::angles::wrap_angle;
use crate::model::{Commands, ModelParams, UavState};

/// Dead zone and snapping thresholds of the control law (§6 of the paper).
///
/// `ControlParams::default()` = `ControlParams::paper()`: `u_lim = 0.25 m/s²`,
/// `V_xy_c^lim = 0.25 m/s`, `ψ_c^lim = 0.1 rad`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ControlParams {
    /// `u_lim`: dead-zone threshold of the control inputs (m/s²), Eq. 25.
    pub u_lim: f64,
    /// `V_xy_c^lim`: a speed command closer than this to `‖ve_{1,2}‖` snaps to it (m/s), Eq. 26.
    pub speed_tolerance: f64,
    /// `ψ_c^lim`: a yaw command closer than this to `ψ_m` snaps to it (rad), Eq. 26.
    pub yaw_tolerance: f64,
}

impl Default for ControlParams {
    fn default() -> Self {
        Self::paper()
    }
}

impl ControlParams {
    /// The paper's values (§6).
    pub fn paper() -> Self {
        Self {
            u_lim: 0.25,
            speed_tolerance: 0.25,
            yaw_tolerance: 0.1,
        }
    }
}

/// The dead zone of Eq. 25: `|u| < u_lim → 0`.
///
/// ```
/// assert_eq!(loft_flock::dead_zone(0.2, 0.25), 0.0);
/// assert_eq!(loft_flock::dead_zone(-0.3, 0.25), -0.3);
/// ```
#[inline(always)]
pub fn dead_zone(u: f64, u_lim: f64) -> f64 {
    if u.abs() < u_lim {
        0.0
    } else {
        u
    }
}

/// The control input of Eq. 25 with its dead zone:
/// `u_{1,2} = vf_{1,2} + (vo_{1,2} - v_{1,2})`, `u_3 = vf_3`.
///
/// ```
/// let u = loft_flock::control_input([1.0, 0.1, -2.0], [10.0, 0.0], [9.0, 0.0], 0.25);
/// assert_eq!(u, [2.0, 0.0, -2.0]);
/// ```
pub fn control_input(
    flocking_velocity: [f64; 3],
    avoidance_velocity: [f64; 2],
    horizontal_velocity: [f64; 2],
    u_lim: f64,
) -> [f64; 3] {
    [
        dead_zone(
            flocking_velocity[0] + (avoidance_velocity[0] - horizontal_velocity[0]),
            u_lim,
        ),
        dead_zone(
            flocking_velocity[1] + (avoidance_velocity[1] - horizontal_velocity[1]),
            u_lim,
        ),
        dead_zone(flocking_velocity[2], u_lim),
    ]
}

/// The autopilot commands of Eq. 26 for control input `u` (after the dead zone),
/// with the snapping of the paper's Step 11 and `V_c` clamped to `[V_min, V_max]`:
///
/// ```text
/// V_c = τ_v (u_1 cos ψ + u_2 sin ψ) + V          |V_c - ‖ve_{1,2}‖| < V_c^lim → ‖ve_{1,2}‖
/// ψ_c = (τ_ψ / V)(u_2 cos ψ - u_1 sin ψ) + ψ     |wrap(ψ_c - ψ_m)| < ψ_c^lim → ψ_m
/// h_c = h + (τ_h / τ_λ) λ + τ_h u_3
/// ```
///
/// The snapped yaw command is the representative of `ψ_m` nearest the unsnapped one
/// (`ψ_c - wrap(ψ_c - ψ_m)`), so snapping never adds a turn of 2π. `V` in the yaw
/// formula is the clamped speed (never below `V_min > 0`).
///
/// ```
/// use loft_flock::{autopilot_commands, state_rates, ControlParams, ModelParams, UavState};
/// let (model, mut control) = (ModelParams::paper(), ControlParams::paper());
/// control.speed_tolerance = 0.0; // no snapping: check the pure inversion
/// control.yaw_tolerance = 0.0;
/// let s = UavState::new(0.0, 0.0, 40.0, 8.0, 0.4, 1.0);
/// let u = [0.7, -0.3, 2.0];
/// let c = autopilot_commands(&s, u, &model, &control, 10.0, 0.0);
/// let r = state_rates(&s, &c, &model);
/// let (sin, cos) = s.psi.sin_cos();
/// assert!((r[3] - (u[0] * cos + u[1] * sin)).abs() < 1e-12);       // V̇ = u·e_ψ
/// assert!((s.v * r[4] - (u[1] * cos - u[0] * sin)).abs() < 1e-12); // V ψ̇ = u·n_ψ
/// assert!((r[5] - u[2]).abs() < 1e-12);                            // λ̇ = u_3
/// ```
pub fn autopilot_commands(
    state: &UavState,
    u: [f64; 3],
    model: &ModelParams,
    control: &ControlParams,
    expected_speed: f64,
    expected_yaw: f64,
) -> Commands {
    let speed = model.clamp_speed(state.v);
    let (sin, cos) = state.psi.sin_cos();
    let (speed_command, yaw_change) = horizontal_command(
        state.v,
        speed,
        cos,
        sin,
        state.psi,
        u[0],
        u[1],
        model,
        control,
        expected_speed,
        expected_yaw,
    );
    Commands {
        speed: speed_command,
        yaw: state.psi + yaw_change,
        altitude: altitude_command(state.h, state.lambda, u[2], model),
    }
}

/// Horizontal half of Eq. 26 with snapping: returns `(V_c, ψ_c - ψ)`.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn horizontal_command(
    v: f64,
    speed: f64,
    cos: f64,
    sin: f64,
    psi: f64,
    u1: f64,
    u2: f64,
    model: &ModelParams,
    control: &ControlParams,
    expected_speed: f64,
    expected_yaw: f64,
) -> (f64, f64) {
    let mut speed_command = model.tau_v * (u1 * cos + u2 * sin) + v;
    if (speed_command - expected_speed).abs() < control.speed_tolerance {
        speed_command = expected_speed;
    }
    let speed_command = model.clamp_speed(speed_command);
    let mut yaw_change = model.tau_psi / speed * (u2 * cos - u1 * sin);
    let off_expected = wrap_angle(psi + yaw_change - expected_yaw);
    if off_expected.abs() < control.yaw_tolerance {
        yaw_change -= off_expected;
    }
    (speed_command, yaw_change)
}

/// Vertical third of Eq. 26: `h_c = h + (τ_h/τ_λ) λ + τ_h u_3`.
#[inline(always)]
pub(crate) fn altitude_command(h: f64, lambda: f64, u3: f64, model: &ModelParams) -> f64 {
    h + model.tau_h / model.tau_lambda * lambda + model.tau_h * u3
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{advance_with_commands, Integrator};
    use proptest::prelude::*;

    #[test]
    fn snapping_replaces_near_commands_by_the_expected_ones() {
        let model = ModelParams::paper();
        let control = ControlParams::paper();
        // u = 0 (inside the dead zone): V_c = V, ψ_c = ψ, then both snap.
        let s = UavState::new(0.0, 0.0, 50.0, 10.2, 0.05, 0.0);
        let c = autopilot_commands(&s, [0.0, 0.0, 0.0], &model, &control, 10.0, 0.0);
        assert_eq!(c.speed, 10.0);
        assert!(c.yaw.abs() < 1e-15);
        // Far away: no snapping.
        let s = UavState::new(0.0, 0.0, 50.0, 10.3, 0.2, 0.0);
        let c = autopilot_commands(&s, [0.0, 0.0, 0.0], &model, &control, 10.0, 0.0);
        assert_eq!(c.speed, 10.3);
        assert_eq!(c.yaw, 0.2);
        // Snapping across ±π picks the representative next to the command.
        let s = UavState::new(0.0, 0.0, 50.0, 10.0, 3.1, 0.0);
        let c = autopilot_commands(&s, [0.0, 0.0, 0.0], &model, &control, 10.0, -3.12);
        assert!((c.yaw - (-3.12 + std::f64::consts::TAU)).abs() < 1e-12);
        // V_c is clamped.
        let c = autopilot_commands(&s, [100.0, 0.0, 0.0], &model, &control, 10.0, 0.0);
        assert!(c.speed <= model.v_max);
    }

    proptest! {
        /// Eq. 26 inverts the model: over a short step with the commands held, the
        /// velocity changes by `u dt` (to first order).
        #[test]
        fn a_commanded_acceleration_is_obtained(
            // Mostly speeds for which V_c = V + τ_v u·e_ψ stays inside
            // [V_min, V_max]; the few others are skipped below.
            v in 7.5f64..12.5, psi in -3.0f64..3.0,
            u1 in -2.0f64..2.0, u2 in -2.0f64..2.0, u3 in -2.0f64..2.0,
        ) {
            let model = ModelParams::paper();
            // The commanded speed must not be clamped, or the acceleration is not obtained.
            let along = u1 * psi.cos() + u2 * psi.sin();
            prop_assume!((model.v_min..=model.v_max).contains(&(v + model.tau_v * along)));
            let control = ControlParams { u_lim: 0.0, speed_tolerance: 0.0, yaw_tolerance: 0.0 };
            let s = UavState::new(0.0, 0.0, 50.0, v, psi, 0.0);
            let c = autopilot_commands(&s, [u1, u2, u3], &model, &control, 10.0, 0.0);
            let dt = 1e-3;
            let next = advance_with_commands(&s, &c, &model, Integrator::Rk4, dt, dt);
            let dv = (next.horizontal_velocity() - s.horizontal_velocity()) / dt;
            prop_assert!((dv.x - u1).abs() < 0.02 && (dv.y - u2).abs() < 0.02,
                "dv = {dv:?}, u = ({u1}, {u2})");
            prop_assert!(((next.lambda - s.lambda) / dt - u3).abs() < 0.02);
        }
    }
}
