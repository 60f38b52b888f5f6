//! The one-step prediction of §4.5: UAV `i` integrated over one sampling period under
//! a candidate weight vector, with the control law (Eqs. 25–26) re-evaluated at every
//! integration stage \[A38\] against its neighbours extrapolated to the stage time.
//!
//! This is the hot loop of the whole project (≈ 3.9·10⁵ predictions per paper flight),
//! so everything that does not depend on `w` is computed once per decision:
//! the neighbours' positions at every stage time (a table of `2m + 1` rows for `m`
//! sub-steps: RK4's stages fall on whole and half sub-steps), their velocities, the
//! avoidance direction of Eq. 11 and the whole vertical channel (it depends neither on
//! `w` nor on the horizontal state). Per evaluation only the horizontal state
//! `(x, y, V, ψ)` is integrated; `f_f` and `f_avn` are linear in `w`, and the weighted
//! velocity sum of Eq. 8 is formed once per evaluation. No allocation per evaluation.

use crate::angles::wrap_angle;
use crate::control::{altitude_command, dead_zone, ControlParams};
use crate::flocking::FlockingParams;
use crate::model::{vertical_rates, Integrator, ModelParams, UavState};
use crate::settings::{ControlHold, NeighbourPrediction, SimulationSettings};

/// The horizontal state `(x, y, V, ψ)` integrated per candidate.
pub(crate) type Horizontal = [f64; 4];

/// Everything of one decision that the candidates share.
#[derive(Debug, Clone)]
pub(crate) struct Predictor {
    model: ModelParams,
    control: ControlParams,
    hold: ControlHold,
    integrator: Integrator,
    sub_step: f64,
    sub_steps: usize,
    k_f: f64,
    k_c: f64,
    k_avn: f64,
    r_desire_sq: f64,
    r1_lim_sq: f64,
    inv_r1_lim: f64,
    /// `1/τ_v`, `1/τ_ψ`, `n_max g`: no division by a constant in the hot loop.
    inv_tau_v: f64,
    inv_tau_psi: f64,
    turn_limit: f64,
    expected_speed: f64,
    expected_yaw: f64,
    /// `‖ve_{1,2}‖ (cos θ_m, sin θ_m)`: Eq. 11 is `w_i^i` times this.
    avoidance_direction: [f64; 2],
    own: UavState,
    self_component: usize,
    /// Decision component of neighbour `k`.
    components: Vec<usize>,
    /// Horizontal velocity of neighbour `k` (broadcast at `t`, constant over the period).
    velocities: Vec<[f64; 2]>,
    /// Row `q` (time `t + q h / 2`), column `k`: horizontal position of neighbour `k`.
    positions: Vec<[f64; 2]>,
    /// `(ĥ, λ̂)` at `t + ts`.
    vertical_end: [f64; 2],
}

impl Predictor {
    /// Precomputes a decision's shared terms. `neighbours` are `(decision component,
    /// state at t)` of the members of `N_i`.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn new(
        simulation: &SimulationSettings,
        model: &ModelParams,
        flocking: &FlockingParams,
        control: &ControlParams,
        own: UavState,
        self_component: usize,
        neighbours: &[(usize, UavState)],
        theta_m: f64,
    ) -> Self {
        let sub_steps = simulation.sub_steps();
        let sub_step = simulation.ts / sub_steps as f64;
        let rows = 2 * sub_steps + 1;
        let components = neighbours.iter().map(|&(c, _)| c).collect();
        let velocities: Vec<[f64; 2]> = neighbours
            .iter()
            .map(|(_, s)| {
                let v = s.horizontal_velocity();
                [v.x, v.y]
            })
            .collect();
        let mut positions = Vec::with_capacity(rows * neighbours.len());
        for q in 0..rows {
            let tau = match simulation.neighbour_prediction {
                NeighbourPrediction::ConstantVelocity => q as f64 * sub_step / 2.0,
                NeighbourPrediction::Frozen => 0.0,
            };
            for (k, (_, s)) in neighbours.iter().enumerate() {
                positions.push([s.x + velocities[k][0] * tau, s.y + velocities[k][1] * tau]);
            }
        }
        let expected_speed = flocking.expected_speed();
        let (sin_m, cos_m) = theta_m.sin_cos();
        let mut predictor = Self {
            model: *model,
            control: *control,
            hold: simulation.control_hold,
            integrator: simulation.integrator,
            sub_step,
            sub_steps,
            k_f: flocking.k_f,
            k_c: flocking.k_c,
            k_avn: flocking.k_avn,
            r_desire_sq: flocking.r_desire * flocking.r_desire,
            r1_lim_sq: flocking.r1_lim * flocking.r1_lim,
            inv_r1_lim: 1.0 / flocking.r1_lim,
            inv_tau_v: 1.0 / model.tau_v,
            inv_tau_psi: 1.0 / model.tau_psi,
            turn_limit: model.n_max * model.g,
            expected_speed,
            expected_yaw: flocking.expected_yaw(),
            avoidance_direction: [expected_speed * cos_m, expected_speed * sin_m],
            own,
            self_component,
            components,
            velocities,
            positions,
            vertical_end: [own.h, own.lambda],
        };
        predictor.vertical_end = predictor.integrate_vertical(flocking);
        predictor
    }

    /// Neighbours' horizontal positions at `t + ts`.
    pub(crate) fn neighbour_end_positions(&self) -> &[[f64; 2]] {
        let nn = self.components.len();
        &self.positions[2 * self.sub_steps * nn..]
    }

    /// Neighbours' horizontal velocities.
    pub(crate) fn neighbour_velocities(&self) -> &[[f64; 2]] {
        &self.velocities
    }

    /// `(ĥ, λ̂)` at `t + ts` (the same for every candidate).
    pub(crate) fn vertical_end(&self) -> [f64; 2] {
        self.vertical_end
    }

    /// Integrates the horizontal state over one period under weights `w`
    /// (`w.len()` is the problem's dimension, checked by the caller).
    pub(crate) fn horizontal_end(&self, w: &[f64]) -> Horizontal {
        let w_self = w[self.self_component];
        let vo = [
            w_self * self.avoidance_direction[0],
            w_self * self.avoidance_direction[1],
        ];
        // Eq. 8 is linear in w: Σ w_j (v^j - v^i) = Σ w_j v^j - (Σ w_j) v^i.
        let mut sum_w = 0.0;
        let mut sum_wv = [0.0, 0.0];
        for (k, &c) in self.components.iter().enumerate() {
            let wk = w[c];
            sum_w += wk;
            sum_wv[0] += wk * self.velocities[k][0];
            sum_wv[1] += wk * self.velocities[k][1];
        }
        let law = Law {
            w,
            vo,
            sum_w,
            sum_wv,
        };
        let mut s: Horizontal = [self.own.x, self.own.y, self.own.v, self.own.psi];
        let h = self.sub_step;
        match self.hold {
            ControlHold::Law => {
                for step in 0..self.sub_steps {
                    let q = 2 * step;
                    // One sin_cos per sub-step: the stages' yaws differ from the
                    // sub-step's by small increments, whose sine and cosine are
                    // series (see `small_sin_cos`), rotated onto the sub-step's.
                    let trig = s[3].sin_cos();
                    s = match self.integrator {
                        Integrator::Rk4 => {
                            let k1 = self.law_rates(&s, trig, q, &law);
                            let s2 = offset(&s, &k1, h / 2.0);
                            let k2 =
                                self.law_rates(&s2, rotate(trig, h / 2.0 * k1[3]), q + 1, &law);
                            let s3 = offset(&s, &k2, h / 2.0);
                            let k3 =
                                self.law_rates(&s3, rotate(trig, h / 2.0 * k2[3]), q + 1, &law);
                            let s4 = offset(&s, &k3, h);
                            let k4 = self.law_rates(&s4, rotate(trig, h * k3[3]), q + 2, &law);
                            rk4_combine(&s, &k1, &k2, &k3, &k4, h)
                        }
                        Integrator::Euler => offset(&s, &self.law_rates(&s, trig, q, &law), h),
                    };
                    s[2] = self.model.clamp_speed(s[2]);
                    s[3] = wrap_angle(s[3]);
                }
            }
            ControlHold::Commands => {
                let (speed_command, yaw_change) = self.law_command(&s, 0, &law);
                let mut yaw_command = s[3] + yaw_change;
                for _ in 0..self.sub_steps {
                    s = match self.integrator {
                        Integrator::Rk4 => {
                            let k1 = self.held_rates(&s, speed_command, yaw_command);
                            let k2 = self.held_rates(
                                &offset(&s, &k1, h / 2.0),
                                speed_command,
                                yaw_command,
                            );
                            let k3 = self.held_rates(
                                &offset(&s, &k2, h / 2.0),
                                speed_command,
                                yaw_command,
                            );
                            let k4 =
                                self.held_rates(&offset(&s, &k3, h), speed_command, yaw_command);
                            rk4_combine(&s, &k1, &k2, &k3, &k4, h)
                        }
                        Integrator::Euler => {
                            offset(&s, &self.held_rates(&s, speed_command, yaw_command), h)
                        }
                    };
                    s[2] = self.model.clamp_speed(s[2]);
                    // Shift the held command with the wrapped yaw (no spurious 2π turn).
                    let wrapped = wrap_angle(s[3]);
                    yaw_command += wrapped - s[3];
                    s[3] = wrapped;
                }
            }
        }
        s
    }

    /// Eqs. 5–8, 11, 25 and 26 at stage state `s` and stage row `q`: the autopilot
    /// commands `(V_c, ψ_c - ψ)`.
    #[inline(always)]
    fn law_command(&self, s: &Horizontal, q: usize, law: &Law<'_>) -> (f64, f64) {
        let [x, y, v, psi] = *s;
        let (sin, cos) = psi.sin_cos();
        let speed = self.model.clamp_speed(v);
        self.command_at(x, y, v, speed, 1.0 / speed, cos, sin, psi, q, law)
    }

    /// The control law at one stage (the same arithmetic as
    /// `control::horizontal_command`, with the constants' reciprocals precomputed).
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn command_at(
        &self,
        x: f64,
        y: f64,
        v: f64,
        speed: f64,
        inv_speed: f64,
        cos: f64,
        sin: f64,
        psi: f64,
        q: usize,
        law: &Law<'_>,
    ) -> (f64, f64) {
        let vx = speed * cos;
        let vy = speed * sin;
        let nn = self.components.len();
        let row = &self.positions[q * nn..(q + 1) * nn];
        let (mut gx, mut gy, mut rx, mut ry) = (0.0, 0.0, 0.0, 0.0);
        for (p, &c) in row.iter().zip(&self.components) {
            let dx = p[0] - x;
            let dy = p[1] - y;
            let d2 = dx * dx + dy * dy;
            if d2 > 0.0 {
                // Eq. 6: w_j (P^j - P^i)(1 - R_desire² / d²).
                let factor = law.w[c] * (1.0 - self.r_desire_sq / d2);
                gx += factor * dx;
                gy += factor * dy;
                if d2 <= self.r1_lim_sq {
                    // Eq. 7: (1/d - 1/R1_lim)² (P^i - P^j) / d.
                    let d = d2.sqrt();
                    let gain = (1.0 / d - self.inv_r1_lim).powi(2) / d;
                    rx -= gain * dx;
                    ry -= gain * dy;
                }
            }
        }
        let vfx = self.k_f * gx + self.k_c * rx + self.k_avn * (law.sum_wv[0] - law.sum_w * vx);
        let vfy = self.k_f * gy + self.k_c * ry + self.k_avn * (law.sum_wv[1] - law.sum_w * vy);
        // Eq. 25 with the dead zone.
        let u1 = dead_zone(vfx + (law.vo[0] - vx), self.control.u_lim);
        let u2 = dead_zone(vfy + (law.vo[1] - vy), self.control.u_lim);
        // Eq. 26 with snapping and the V_c clamp.
        let mut speed_command = self.model.tau_v * (u1 * cos + u2 * sin) + v;
        if (speed_command - self.expected_speed).abs() < self.control.speed_tolerance {
            speed_command = self.expected_speed;
        }
        let speed_command = self.model.clamp_speed(speed_command);
        let mut yaw_change = self.model.tau_psi * inv_speed * (u2 * cos - u1 * sin);
        let off_expected = wrap_angle(psi + yaw_change - self.expected_yaw);
        if off_expected.abs() < self.control.yaw_tolerance {
            yaw_change -= off_expected;
        }
        (speed_command, yaw_change)
    }

    /// The law and Eq. 3 at stage state `s`, whose yaw has sine and cosine `trig`.
    #[inline(always)]
    fn law_rates(&self, s: &Horizontal, trig: (f64, f64), q: usize, law: &Law<'_>) -> Horizontal {
        let [x, y, v, psi] = *s;
        let (sin, cos) = trig;
        let speed = self.model.clamp_speed(v);
        let inv_speed = 1.0 / speed;
        let (speed_command, yaw_change) =
            self.command_at(x, y, v, speed, inv_speed, cos, sin, psi, q, law);
        self.rates(v, speed, inv_speed, cos, sin, speed_command, yaw_change)
    }

    /// Eq. 3 with its saturations (as `model::horizontal_rates`, reciprocals precomputed).
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn rates(
        &self,
        v: f64,
        speed: f64,
        inv_speed: f64,
        cos: f64,
        sin: f64,
        speed_command: f64,
        yaw_change: f64,
    ) -> Horizontal {
        let mut v_dot = (speed_command - v) * self.inv_tau_v;
        if (v >= self.model.v_max && v_dot > 0.0) || (v <= self.model.v_min && v_dot < 0.0) {
            v_dot = 0.0;
        }
        let limit = self.turn_limit * inv_speed;
        let psi_dot = (yaw_change * self.inv_tau_psi).max(-limit).min(limit);
        [speed * cos, speed * sin, v_dot, psi_dot]
    }

    #[inline(always)]
    fn held_rates(&self, s: &Horizontal, speed_command: f64, yaw_command: f64) -> Horizontal {
        let [_, _, v, psi] = *s;
        let (sin, cos) = psi.sin_cos();
        let speed = self.model.clamp_speed(v);
        self.rates(
            v,
            speed,
            1.0 / speed,
            cos,
            sin,
            speed_command,
            yaw_command - psi,
        )
    }

    /// The vertical channel over one period (Eq. 5 `k = 3`, Eqs. 25–26): independent
    /// of `w` and of the horizontal state, so integrated once per decision.
    fn integrate_vertical(&self, flocking: &FlockingParams) -> [f64; 2] {
        let command = |h: f64, lambda: f64| {
            let u3 = dead_zone(
                flocking.k_ahe * (flocking.h_e - h) + flocking.k_ve * (flocking.ve[2] - lambda),
                self.control.u_lim,
            );
            altitude_command(h, lambda, u3, &self.model)
        };
        let held = command(self.own.h, self.own.lambda);
        let rates = |s: [f64; 2]| {
            let hc = match self.hold {
                ControlHold::Law => command(s[0], s[1]),
                ControlHold::Commands => held,
            };
            vertical_rates(s[0], s[1], hc, &self.model)
        };
        let h = self.sub_step;
        let mut s = [self.own.h, self.own.lambda];
        let add = |s: [f64; 2], k: [f64; 2], dt: f64| [s[0] + dt * k[0], s[1] + dt * k[1]];
        for _ in 0..self.sub_steps {
            s = match self.integrator {
                Integrator::Rk4 => {
                    let k1 = rates(s);
                    let k2 = rates(add(s, k1, h / 2.0));
                    let k3 = rates(add(s, k2, h / 2.0));
                    let k4 = rates(add(s, k3, h));
                    [
                        s[0] + h / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0]),
                        s[1] + h / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1]),
                    ]
                }
                Integrator::Euler => add(s, rates(s), h),
            };
            s[1] = self.model.clamp_altitude_rate(s[1]);
        }
        s
    }
}

/// `(sin, cos)` of `ψ + δ` from `(sin ψ, cos ψ)` and a small increment `δ`.
#[inline(always)]
fn rotate(trig: (f64, f64), delta: f64) -> (f64, f64) {
    let (s, c) = trig;
    let (sd, cd) = small_sin_cos(delta);
    (s * cd + c * sd, c * cd - s * sd)
}

/// `(sin δ, cos δ)`: Taylor series for `|δ| <= 0.3` (truncation below 1e-19, i.e. as
/// accurate as the library to within rounding), the library otherwise. An RK4 stage
/// turns by at most `h ψ̇_max`, and ψ̇ is below 1 rad/s in practice, so the series
/// nearly always applies.
#[inline(always)]
fn small_sin_cos(delta: f64) -> (f64, f64) {
    if delta.abs() > 0.3 {
        return delta.sin_cos();
    }
    const S: [f64; 6] = [
        -1.0 / 6.0,
        1.0 / 120.0,
        -1.0 / 5040.0,
        1.0 / 362_880.0,
        -1.0 / 39_916_800.0,
        1.0 / 6_227_020_800.0,
    ];
    const C: [f64; 7] = [
        -1.0 / 2.0,
        1.0 / 24.0,
        -1.0 / 720.0,
        1.0 / 40_320.0,
        -1.0 / 3_628_800.0,
        1.0 / 479_001_600.0,
        -1.0 / 87_178_291_200.0,
    ];
    let x2 = delta * delta;
    // Horner in x²: sin to x^13, cos to x^14.
    let sin = delta
        * (1.0 + x2 * (S[0] + x2 * (S[1] + x2 * (S[2] + x2 * (S[3] + x2 * (S[4] + x2 * S[5]))))));
    let cos = 1.0
        + x2 * (C[0]
            + x2 * (C[1] + x2 * (C[2] + x2 * (C[3] + x2 * (C[4] + x2 * (C[5] + x2 * C[6]))))));
    (sin, cos)
}

/// The candidate-dependent terms of the control law, formed once per evaluation.
struct Law<'w> {
    w: &'w [f64],
    vo: [f64; 2],
    sum_w: f64,
    sum_wv: [f64; 2],
}

#[inline(always)]
fn offset(s: &Horizontal, k: &Horizontal, h: f64) -> Horizontal {
    [
        s[0] + h * k[0],
        s[1] + h * k[1],
        s[2] + h * k[2],
        s[3] + h * k[3],
    ]
}

#[inline(always)]
fn rk4_combine(
    s: &Horizontal,
    k1: &Horizontal,
    k2: &Horizontal,
    k3: &Horizontal,
    k4: &Horizontal,
    h: f64,
) -> Horizontal {
    let mut out = *s;
    for i in 0..4 {
        out[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn small_angle_series_match_the_library(d in -0.6f64..0.6) {
            let (s, c) = small_sin_cos(d);
            prop_assert!((s - d.sin()).abs() <= 2e-16, "sin {d}: {s} vs {}", d.sin());
            prop_assert!((c - d.cos()).abs() <= 2e-16, "cos {d}: {c} vs {}", d.cos());
        }

        #[test]
        fn rotation_adds_angles(a in -3.2f64..3.2, d in -0.6f64..0.6) {
            let (s, c) = rotate(a.sin_cos(), d);
            prop_assert!((s - (a + d).sin()).abs() <= 1e-15);
            prop_assert!((c - (a + d).cos()).abs() <= 1e-15);
        }
    }
}
