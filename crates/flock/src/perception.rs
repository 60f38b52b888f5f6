//! Obstacle perception and gap aiming, §4.3 (paper §3.3, Eqs. 9–11, \[A18\]–\[A22\],
//! \[A39\], \[A40\]).
//!
//! * Step 1: obstacle `j` is detected (`j ∈ A_o^i`) iff its envelope circle (centre
//!   `c_j`, radius `ρ_j = R_o^j + R2_lim`) meets the attention zone `Z_a^i`, the closed
//!   circular sector with apex `P_xy^i`, radius `R2_comm` and half-angle `θ_lim`,
//!   whose axis is the expected direction `ψ_m` (default \[A18\]) or the yaw.
//!   `Ind1 = argmin_{j ∈ A_o} d_o^{ij}` with the surface distance `d_o = ‖P - c‖ - R_o` (Eq. 9).
//! * Step 2: the largest visual gap between `Ind1` and another detected obstacle
//!   (Eq. 10; angular by default \[A21\], Euclidean option). Angular gaps are measured
//!   through the field of view: bearings relative to the zone's axis, their difference
//!   not wrapped (\[LF1\]), so a pair of obstacles flanking the UAV has its gap ahead.
//! * Step 3: the steering aim `θ_m`: the gap bisector; the marginal point of `Ind1`
//!   with one obstacle or no positive gap \[A39\]; `ψ_m` when the marginal point is not
//!   ahead \[A40\] or nothing is detected. Then `vo = w_i^i ‖ve_{1,2}‖ (cos θ_m, sin θ_m)` (Eq. 11).

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use crate::angles::wrap_angle;
use crate::flocking::FlockingParams;
use crate::model::UavState;

fn default_obstacle_height() -> f64 {
    100.0
}

/// A cylindrical obstacle: centre `(x_o, y_o)`, radius `R_o` and height `H_o`
/// (Table 1 of the paper; height 100 m by default).
///
/// ```
/// let o = loft_flock::Obstacle::new(120.0, 120.0, 5.0, 100.0);
/// assert_eq!(o.surface_distance(nalgebra::Vector2::new(120.0, 100.0)), 15.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Obstacle {
    /// Centre `x_o` (m).
    pub x: f64,
    /// Centre `y_o` (m).
    pub y: f64,
    /// Radius `R_o` (m).
    pub radius: f64,
    /// Height `H_o` (m).
    #[serde(default = "default_obstacle_height")]
    pub height: f64,
}

impl Obstacle {
    /// An obstacle from its centre, radius and height.
    pub fn new(x: f64, y: f64, radius: f64, height: f64) -> Self {
        Self {
            x,
            y,
            radius,
            height,
        }
    }

    /// Centre `c = (x_o, y_o)`.
    pub fn centre(&self) -> Vector2<f64> {
        Vector2::new(self.x, self.y)
    }

    /// Surface distance `d_o = ‖p - c‖ - R_o` \[A20\] (negative inside the obstacle),
    /// without overflow or underflow for any finite point (`‖p - c‖` is finite
    /// whenever `p - c` is).
    ///
    /// ```
    /// let o = loft_flock::Obstacle::new(1e300, 1e300, 5.0, 100.0);
    /// let d = o.surface_distance(nalgebra::Vector2::new(0.0, 110.0));
    /// assert!(d.is_finite() && (d / 1e300 - 2f64.sqrt()).abs() < 1e-15);
    /// ```
    pub fn surface_distance(&self, p: Vector2<f64>) -> f64 {
        planar_distance(p.x - self.x, p.y - self.y) - self.radius
    }

    /// Envelope radius `ρ = R_o + R2_lim` (§4.3).
    pub fn envelope_radius(&self, r2_lim: f64) -> f64 {
        self.radius + r2_lim
    }
}

/// `‖(dx, dy)‖`: `sqrt(dx² + dy²)` (bit for bit what `Vector2::norm` gives) where the
/// square neither overflows nor underflows, `hypot` otherwise, so that no finite
/// difference gives an infinite (or zero) distance.
#[inline]
pub(crate) fn planar_distance(dx: f64, dy: f64) -> f64 {
    let squared = dx * dx + dy * dy;
    if squared.is_finite() && squared >= f64::MIN_POSITIVE {
        squared.sqrt()
    } else {
        dx.hypot(dy)
    }
}

/// Axis of the attention zone \[A18\].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SectorAxis {
    /// The expected direction `ψ_m = atan2(ve_2, ve_1)` (default): detection then depends
    /// on position only, as the paper's fixed regions I–IX imply.
    #[default]
    ExpectedVelocity,
    /// The UAV's current yaw `ψ^i`.
    Yaw,
}

/// Definition of the "gap" between two obstacles \[A21\].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum GapMetric {
    /// Angular ("visual") gap between the facing envelope edges, aim at its bisector (default).
    #[default]
    Angular,
    /// Euclidean gap between the envelopes, aim at its midpoint.
    Euclidean,
}

/// Parameters of the obstacle-avoidance model (§4.3; the paper's §6 values).
///
/// `AvoidanceParams::default()` = `AvoidanceParams::paper()`: `R2_comm = 105 m`,
/// `θ_lim = π/2`, `R2_lim = 10 m`, sector axis `ψ_m`, angular gaps, obstacles detected
/// at any altitude.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AvoidanceParams {
    /// `R2_comm`: horizontal perception range (m), the radius of `Z_a`.
    pub r2_comm: f64,
    /// `θ_lim`: field of view, the half-angle of `Z_a` (rad), in (0, π].
    pub theta_lim: f64,
    /// `R2_lim`: minimum allowable distance between UAVs and obstacles (m), Eq. 14.
    pub r2_lim: f64,
    /// Axis of the attention zone \[A18\].
    pub sector_axis: SectorAxis,
    /// Gap definition \[A21\].
    pub gap_metric: GapMetric,
    /// Whether an obstacle lower than the UAV (`h > H_o`) is ignored by the detection.
    pub ignore_lower_obstacles: bool,
}

impl Default for AvoidanceParams {
    fn default() -> Self {
        Self::paper()
    }
}

impl AvoidanceParams {
    /// The paper's values (§6).
    pub fn paper() -> Self {
        Self {
            r2_comm: 105.0,
            theta_lim: std::f64::consts::FRAC_PI_2,
            r2_lim: 10.0,
            sector_axis: SectorAxis::ExpectedVelocity,
            gap_metric: GapMetric::Angular,
            ignore_lower_obstacles: false,
        }
    }
}

/// What determined the steering aim `θ_m` (§4.3 Step 3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum AimRule {
    /// No obstacle detected: `θ_m = ψ_m`.
    Clear,
    /// The bisector (angular) or midpoint (Euclidean) of the largest positive gap.
    Gap,
    /// The marginal point of the nearest obstacle (one obstacle, or no positive gap \[A39\]).
    MarginalPoint,
    /// The marginal point is abreast of or behind the UAV: `θ_m = ψ_m` \[A40\].
    AbreastOrPast,
}

/// What UAV `i` perceives at time `t` (held for the whole sampling period \[A38\]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Perception {
    /// `A_o^i`: indices (0-based, ascending) of the detected obstacles.
    pub detected: Vec<usize>,
    /// `Ind1`: the nearest detected obstacle (Eq. 9).
    pub nearest: Option<usize>,
    /// `Ind2`: the obstacle of the largest gap (Eq. 10), if two or more are detected.
    pub gap_partner: Option<usize>,
    /// The largest gap `g^{Ind2}` (rad for angular gaps, m for Euclidean ones).
    pub gap: Option<f64>,
    /// The steering aim `θ_m` (rad, in (-π, π]).
    pub theta_m: f64,
    /// Which rule gave `θ_m`.
    pub aim: AimRule,
}

/// Euclidean distance from `point` to the closed circular sector with apex `apex`,
/// axis angle `axis`, half-angle `half_angle` and radius `radius` (0 inside) \[A19\].
///
/// ```
/// use loft_flock::distance_to_sector;
/// use nalgebra::Vector2;
/// let o = Vector2::zeros();
/// let half = std::f64::consts::FRAC_PI_2; // a half-disc facing +x
/// assert_eq!(distance_to_sector(Vector2::new(50.0, 0.0), o, 0.0, half, 105.0), 0.0);
/// assert!((distance_to_sector(Vector2::new(120.0, 0.0), o, 0.0, half, 105.0) - 15.0).abs() < 1e-12);
/// assert!((distance_to_sector(Vector2::new(-10.0, 20.0), o, 0.0, half, 105.0) - 10.0).abs() < 1e-12);
/// ```
pub fn distance_to_sector(
    point: Vector2<f64>,
    apex: Vector2<f64>,
    axis: f64,
    half_angle: f64,
    radius: f64,
) -> f64 {
    let rel = point - apex;
    let range = rel.norm();
    if range == 0.0 {
        return 0.0;
    }
    if half_angle >= std::f64::consts::PI {
        return (range - radius).max(0.0);
    }
    let off_axis = wrap_angle(rel.y.atan2(rel.x) - axis);
    if off_axis.abs() <= half_angle {
        // Within the angular span: inside, or nearest to the arc.
        return (range - radius).max(0.0);
    }
    // Outside the span: the nearest sector point lies on a bounding radius (the arc's
    // nearest point would be an arc end, which is a radius end too).
    [axis - half_angle, axis + half_angle]
        .iter()
        .map(|&edge| {
            let u = Vector2::new(edge.cos(), edge.sin());
            let along = rel.dot(&u).clamp(0.0, radius);
            (rel - u * along).norm()
        })
        .fold(f64::INFINITY, f64::min)
}

/// Perception of UAV `state` among `obstacles` (§4.3 Steps 1–3).
///
/// ```
/// use loft_flock::{perceive, AimRule, AvoidanceParams, FlockingParams, Obstacle, UavState};
/// let obstacles = [Obstacle::new(120.0, 120.0, 5.0, 100.0)];
/// let uav = UavState::new(20.0, 110.0, 50.0, 10.0, 0.0, 0.0);
/// let p = perceive(&uav, &obstacles, &AvoidanceParams::paper(), &FlockingParams::paper());
/// assert_eq!(p.detected, vec![0]);
/// assert_eq!(p.aim, AimRule::MarginalPoint);
/// // The marginal point below the obstacle, (120, 105): aim slightly to the right.
/// assert!((p.theta_m - (-5.0f64).atan2(100.0)).abs() < 1e-12);
/// ```
pub fn perceive(
    state: &UavState,
    obstacles: &[Obstacle],
    avoidance: &AvoidanceParams,
    flocking: &FlockingParams,
) -> Perception {
    let expected_yaw = flocking.expected_yaw();
    let axis = match avoidance.sector_axis {
        SectorAxis::ExpectedVelocity => expected_yaw,
        SectorAxis::Yaw => state.psi,
    };
    let p = state.horizontal_position();
    let detected: Vec<usize> = obstacles
        .iter()
        .enumerate()
        .filter(|(_, o)| !(avoidance.ignore_lower_obstacles && state.h > o.height))
        .filter(|(_, o)| {
            distance_to_sector(o.centre(), p, axis, avoidance.theta_lim, avoidance.r2_comm)
                <= o.envelope_radius(avoidance.r2_lim)
        })
        .map(|(j, _)| j)
        .collect();
    let clear = |detected| Perception {
        detected,
        nearest: None,
        gap_partner: None,
        gap: None,
        theta_m: expected_yaw,
        aim: AimRule::Clear,
    };
    // Eq. 9; ties go to the lower index (strict `<`).
    let Some(nearest) = detected.iter().copied().reduce(|best, j| {
        if obstacles[j].surface_distance(p) < obstacles[best].surface_distance(p) {
            j
        } else {
            best
        }
    }) else {
        return clear(detected);
    };

    let rho = |j: usize| obstacles[j].envelope_radius(avoidance.r2_lim);
    let c1 = obstacles[nearest].centre();
    let bearing = |c: Vector2<f64>| (c.y - p.y).atan2(c.x - p.x);
    let angular_radius = |j: usize| {
        let range = (obstacles[j].centre() - p).norm();
        if range > 0.0 {
            (rho(j) / range).min(1.0).asin()
        } else {
            std::f64::consts::FRAC_PI_2
        }
    };
    // Bearings are measured from the zone's axis, in (-π, π]: the angular gap between
    // two obstacles is the one seen through the field of view, never the one behind
    // the UAV ([LF1]: with `wrap(β_k - β_Ind1)` two obstacles flanking the UAV would
    // show their larger gap behind it and the bisector would turn the UAV round).
    let off_axis = |c: Vector2<f64>| wrap_angle(bearing(c) - axis);
    let off1 = off_axis(c1);
    let alpha1 = angular_radius(nearest);
    // Eq. 10: the largest gap; ties go to the lower index (strict `>`).
    let gap_of = |k: usize| match avoidance.gap_metric {
        GapMetric::Angular => {
            (off_axis(obstacles[k].centre()) - off1).abs() - alpha1 - angular_radius(k)
        }
        GapMetric::Euclidean => (obstacles[k].centre() - c1).norm() - rho(nearest) - rho(k),
    };
    let best_gap = detected
        .iter()
        .copied()
        .filter(|&k| k != nearest)
        .map(|k| (k, gap_of(k)))
        .reduce(|best, cand| if cand.1 > best.1 { cand } else { best });

    let (theta_m, aim) = match best_gap {
        Some((k, g)) if g > 0.0 => {
            let theta = match avoidance.gap_metric {
                GapMetric::Angular => {
                    let delta = off_axis(obstacles[k].centre()) - off1;
                    let sign = if delta < 0.0 { -1.0 } else { 1.0 };
                    axis + off1 + sign * (delta.abs() + alpha1 - angular_radius(k)) / 2.0
                }
                GapMetric::Euclidean => {
                    let ck = obstacles[k].centre();
                    let towards = (ck - c1) / (ck - c1).norm();
                    let midpoint = c1 + towards * (rho(nearest) + g / 2.0);
                    bearing(midpoint)
                }
            };
            (wrap_angle(theta), AimRule::Gap)
        }
        _ => marginal_point_aim(p, c1, rho(nearest), flocking),
    };
    Perception {
        detected,
        nearest: Some(nearest),
        gap_partner: best_gap.map(|(k, _)| k),
        gap: best_gap.map(|(_, g)| g),
        theta_m,
        aim,
    }
}

/// The marginal-point aim \[A22\]\[A40\]: of `c ± ρ n̂` (`n̂ ⟂ ve`) the one nearest the UAV;
/// `ψ_m` if it is not ahead along `ê`.
fn marginal_point_aim(
    p: Vector2<f64>,
    centre: Vector2<f64>,
    rho: f64,
    flocking: &FlockingParams,
) -> (f64, AimRule) {
    let e = flocking.expected_direction();
    let normal = Vector2::new(-e.y, e.x);
    let plus = centre + normal * rho;
    let minus = centre - normal * rho;
    // Tie (the UAV on the line through c along ve): the left-hand point, deterministically.
    let marginal = if (plus - p).norm() <= (minus - p).norm() {
        plus
    } else {
        minus
    };
    let to_marginal = marginal - p;
    if to_marginal.dot(&e) <= 0.0 {
        (flocking.expected_yaw(), AimRule::AbreastOrPast)
    } else {
        (to_marginal.y.atan2(to_marginal.x), AimRule::MarginalPoint)
    }
}

/// The desired obstacle-avoidance velocity of Eq. 11:
/// `vo = w_i^i ‖ve_{1,2}‖ (cos θ_m, sin θ_m)`.
///
/// ```
/// let vo = loft_flock::avoidance_velocity(0.0, 0.5, 10.0);
/// assert_eq!(vo, [5.0, 0.0]);
/// ```
pub fn avoidance_velocity(theta_m: f64, self_weight: f64, expected_speed: f64) -> [f64; 2] {
    let (sin, cos) = theta_m.sin_cos();
    [
        self_weight * expected_speed * cos,
        self_weight * expected_speed * sin,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use std::f64::consts::{FRAC_PI_2, PI};

    fn at(x: f64, y: f64) -> UavState {
        UavState::new(x, y, 50.0, 10.0, 0.0, 0.0)
    }

    fn look(state: &UavState, obstacles: &[Obstacle]) -> Perception {
        perceive(
            state,
            obstacles,
            &AvoidanceParams::paper(),
            &FlockingParams::paper(),
        )
    }

    #[test]
    fn one_obstacle_ahead_is_passed_at_its_marginal_point() {
        let obstacles = [Obstacle::new(100.0, 0.0, 5.0, 100.0)];
        // Slightly left of the centre line: the marginal point (100, 15).
        let p = look(&at(0.0, 1.0), &obstacles);
        assert_eq!(p.detected, vec![0]);
        assert_eq!(p.nearest, Some(0));
        assert_eq!(p.gap_partner, None);
        assert_eq!(p.aim, AimRule::MarginalPoint);
        assert!((p.theta_m - 14.0f64.atan2(100.0)).abs() < 1e-12);
        // Slightly right: (100, -15).
        let p = look(&at(0.0, -1.0), &obstacles);
        assert!((p.theta_m - (-14.0f64).atan2(100.0)).abs() < 1e-12);
        // Out of range: envelope edge at 100 - 15 = 85 ahead of a UAV 106 m away... the
        // zone reaches 105 m, so a centre 120.5 m away is not detected, 119.5 m is.
        assert!(look(&at(-20.5, 0.0), &obstacles).detected.is_empty());
        assert_eq!(look(&at(-19.5, 0.0), &obstacles).detected, vec![0]);
    }

    #[test]
    fn two_obstacles_with_a_gap_aim_at_its_bisector() {
        // Two obstacles 60 m apart across the track; UAV 80 m before them, offset 2 m.
        let obstacles = [
            Obstacle::new(80.0, 30.0, 5.0, 100.0),
            Obstacle::new(80.0, -30.0, 5.0, 100.0),
        ];
        let uav = at(0.0, 2.0);
        let p = look(&uav, &obstacles);
        assert_eq!(p.detected, vec![0, 1]);
        assert_eq!(p.nearest, Some(0)); // 28 m off the track vs 32 m
        assert_eq!(p.gap_partner, Some(1));
        assert_eq!(p.aim, AimRule::Gap);
        // Hand computation of the bisector between the facing envelope edges.
        let b0 = 28.0f64.atan2(80.0);
        let b1 = (-32.0f64).atan2(80.0);
        let a0 = (15.0 / 28.0f64.hypot(80.0)).asin();
        let a1 = (15.0 / 32.0f64.hypot(80.0)).asin();
        let lower_edge_of_0 = b0 - a0;
        let upper_edge_of_1 = b1 + a1;
        let bisector = (lower_edge_of_0 + upper_edge_of_1) / 2.0;
        assert!(
            (p.theta_m - bisector).abs() < 1e-12,
            "{} vs {bisector}",
            p.theta_m
        );
        let gap = lower_edge_of_0 - upper_edge_of_1;
        assert!((p.gap.unwrap() - gap).abs() < 1e-12);
        // Euclidean option: midpoint of the envelopes' gap, (80, 0).
        let avoid = AvoidanceParams {
            gap_metric: GapMetric::Euclidean,
            ..AvoidanceParams::paper()
        };
        let p = perceive(&uav, &obstacles, &avoid, &FlockingParams::paper());
        assert_eq!(p.aim, AimRule::Gap);
        assert!((p.gap.unwrap() - 30.0).abs() < 1e-12);
        assert!((p.theta_m - (-2.0f64).atan2(80.0)).abs() < 1e-12);
    }

    #[test]
    fn the_gap_between_flanking_obstacles_is_ahead_not_behind() {
        // The UAV is between two obstacles abreast of it (the paper's obstacles 2 and 4
        // at x = 240, UAV 9.5 m past them) with a third far ahead. The shorter angular
        // path from obstacle 0 (bearing ≈ -106°) to obstacle 1 (≈ +101°) runs behind
        // the UAV; the visual gap is the 207° through the front, and the aim is ahead.
        let obstacles = [
            Obstacle::new(240.0, 75.0, 5.0, 100.0),
            Obstacle::new(240.0, 155.0, 5.0, 100.0),
            Obstacle::new(360.0, 110.0, 5.0, 100.0),
        ];
        let uav = at(249.5, 106.5);
        let p = look(&uav, &obstacles);
        assert_eq!(p.detected, vec![0, 1, 2]);
        assert_eq!(p.nearest, Some(0));
        assert_eq!(p.aim, AimRule::Gap);
        assert!(
            p.theta_m.abs() < FRAC_PI_2,
            "aim {} points backwards",
            p.theta_m
        );
        // Hand computation: bearings from the axis 0, gap between 0 and 1 through 0 rad.
        let b0 = (75.0f64 - 106.5).atan2(240.0 - 249.5);
        let b1 = (155.0f64 - 106.5).atan2(240.0 - 249.5);
        let a0 = (15.0 / (31.5f64).hypot(9.5)).asin();
        let a1 = (15.0 / (48.5f64).hypot(9.5)).asin();
        assert_eq!(p.gap_partner, Some(1));
        assert!((p.gap.unwrap() - ((b1 - b0) - a0 - a1)).abs() < 1e-12);
        let bisector = ((b0 + a0) + (b1 - a1)) / 2.0;
        assert!((p.theta_m - bisector).abs() < 1e-12);
    }

    #[test]
    fn overlapping_envelopes_fall_back_to_the_marginal_point() {
        // Envelopes (radius 15) of centres 20 m apart overlap: no passage [A39].
        let obstacles = [
            Obstacle::new(80.0, 10.0, 5.0, 100.0),
            Obstacle::new(80.0, -10.0, 5.0, 100.0),
        ];
        let p = look(&at(0.0, 12.0), &obstacles);
        assert_eq!(p.nearest, Some(0));
        assert!(p.gap.unwrap() < 0.0);
        assert_eq!(p.aim, AimRule::MarginalPoint);
        // Marginal point of the nearest obstacle on the UAV's side: (80, 25).
        assert!((p.theta_m - 13.0f64.atan2(80.0)).abs() < 1e-12);
    }

    #[test]
    fn an_obstacle_behind_is_ignored_once_its_envelope_leaves_the_zone() {
        let obstacles = [Obstacle::new(100.0, 0.0, 5.0, 100.0)];
        // 10 m past the centre: the envelope still touches the zone's diameter
        // (distance 10 <= 15), but the marginal point is behind: keep ψ_m [A40].
        let p = look(&at(110.0, 20.0), &obstacles);
        assert_eq!(p.detected, vec![0]);
        assert_eq!(p.aim, AimRule::AbreastOrPast);
        assert_eq!(p.theta_m, 0.0);
        // 16 m past: no longer detected.
        let p = look(&at(116.0, 20.0), &obstacles);
        assert!(p.detected.is_empty());
        assert_eq!(p.aim, AimRule::Clear);
        assert_eq!(p.theta_m, 0.0);
    }

    #[test]
    fn a_uav_inside_an_envelope_detects_it_and_steers_out() {
        let obstacles = [Obstacle::new(100.0, 0.0, 5.0, 100.0)];
        let p = look(&at(95.0, 2.0), &obstacles);
        assert_eq!(p.detected, vec![0]);
        assert_eq!(p.aim, AimRule::MarginalPoint);
        // Marginal point (100, 15): steeply to the left, away from the centre.
        assert!((p.theta_m - 13.0f64.atan2(5.0)).abs() < 1e-12);
        // Even at the centre itself the result is defined.
        let p = look(&at(100.0, 0.0), &obstacles);
        assert_eq!(p.detected, vec![0]);
        assert!(p.theta_m.is_finite());
    }

    #[test]
    fn yaw_axis_option_turns_the_zone_with_the_uav() {
        let obstacles = [Obstacle::new(0.0, 100.0, 5.0, 100.0)]; // due north
        let avoid = AvoidanceParams {
            sector_axis: SectorAxis::Yaw,
            ..AvoidanceParams::paper()
        };
        let east = at(0.0, 0.0);
        let north = UavState {
            psi: FRAC_PI_2,
            ..east
        };
        let f = FlockingParams::paper();
        // Flying east with a half-disc zone: a centre due north is on the diameter.
        assert_eq!(perceive(&east, &obstacles, &avoid, &f).detected, vec![0]);
        let west = UavState { psi: PI, ..east };
        let behind = [Obstacle::new(100.0, 0.0, 5.0, 100.0)];
        assert!(perceive(&west, &behind, &avoid, &f).detected.is_empty());
        assert_eq!(perceive(&north, &obstacles, &avoid, &f).detected, vec![0]);
        // The default axis ψ_m ignores the yaw.
        assert_eq!(look(&west, &behind).detected, vec![0]);
    }

    #[test]
    fn higher_uavs_can_ignore_lower_obstacles() {
        let obstacles = [Obstacle::new(100.0, 0.0, 5.0, 40.0)];
        let uav = at(0.0, 1.0);
        assert_eq!(look(&uav, &obstacles).detected, vec![0]);
        let avoid = AvoidanceParams {
            ignore_lower_obstacles: true,
            ..AvoidanceParams::paper()
        };
        let p = perceive(&uav, &obstacles, &avoid, &FlockingParams::paper());
        assert!(p.detected.is_empty());
    }

    /// Brute-force distance to a sector: the minimum over a dense grid of sector points.
    fn brute_distance(p: Vector2<f64>, axis: f64, half: f64, radius: f64) -> f64 {
        let mut best = f64::INFINITY;
        let (nr, na) = (400, 400);
        for i in 0..=nr {
            let r = radius * i as f64 / nr as f64;
            for k in 0..=na {
                let a = axis - half + 2.0 * half * k as f64 / na as f64;
                let q = Vector2::new(r * a.cos(), r * a.sin());
                best = best.min((p - q).norm());
            }
        }
        best
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(48))]
        #[test]
        fn sector_distance_matches_brute_force(
            x in -200.0f64..200.0, y in -200.0f64..200.0,
            axis in -3.1f64..3.1, half in 0.1f64..3.1,
        ) {
            let p = Vector2::new(x, y);
            let exact = distance_to_sector(p, Vector2::zeros(), axis, half, 105.0);
            let brute = brute_distance(p, axis, half, 105.0);
            // The grid spacing bounds the brute-force error.
            prop_assert!(exact <= brute + 1e-9);
            prop_assert!(brute - exact < 1.0, "exact {exact}, brute {brute}");
        }
    }
}
