//! The DTLZ suite (Deb, Thiele, Laumanns & Zitzler 2002/2005, "Scalable test
//! problems for evolutionary multiobjective optimization"; spec §8.2):
//! M objectives, n = M + k − 1 variables in \[0, 1\], the last k of which
//! (`x_M`) are the distance variables; Pareto set `x_M = 0.5` (DTLZ7: 0).

use crate::benchmark::{check_dimension, forward_benchmark_problem, BenchmarkProblem};
use crate::das_dennis::{divisions_for, lattice};
use crate::error::ProblemsError;
use crate::record_front::{integral_of_running_min, record_pieces, spread_over};
use loft_core::{Bounds, Evaluation, EvaluationError, Problem};
use std::f64::consts::{FRAC_PI_2, PI};
use std::sync::OnceLock;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Dtlz1,
    Dtlz2,
    Dtlz3,
    Dtlz4,
    Dtlz7,
}

/// The shared body of the DTLZ problems.
#[derive(Debug, Clone)]
struct Dtlz {
    kind: Kind,
    objectives: usize,
    alpha: f64,
    bounds: Bounds,
    name: String,
    description: &'static str,
}

impl Dtlz {
    fn new(
        kind: Kind,
        label: &'static str,
        description: &'static str,
        objectives: usize,
        k: usize,
    ) -> Result<Self, ProblemsError> {
        if objectives < 2 {
            return Err(ProblemsError::TooFewObjectives {
                problem: label,
                objectives,
                minimum: 2,
            });
        }
        if k < 1 {
            return Err(ProblemsError::TooFewVariables {
                problem: label,
                variables: objectives - 1 + k,
                minimum: objectives,
            });
        }
        Ok(Self {
            kind,
            objectives,
            alpha: 100.0,
            bounds: Bounds::unit(objectives + k - 1)?,
            name: format!("{label}:{objectives}"),
            description,
        })
    }

    fn front_unclipped(&self, points: usize) -> Vec<f64> {
        let m = self.objectives;
        match self.kind {
            Kind::Dtlz7 => dtlz7_front(m, points),
            Kind::Dtlz1 if m == 2 => crate::benchmark::linspace(0.0, 0.5, points)
                .flat_map(|f1| [f1, 0.5 - f1])
                .collect(),
            Kind::Dtlz1 => lattice(divisions_for(points, m), m)
                .into_iter()
                .map(|w| 0.5 * w)
                .collect(),
            _ if m == 2 => crate::benchmark::linspace(0.0, FRAC_PI_2, points)
                .flat_map(|t| [t.sin(), t.cos()])
                .collect(),
            _ => {
                let mut front = lattice(divisions_for(points, m), m);
                for row in front.chunks_exact_mut(m) {
                    let norm = row.iter().map(|v| v * v).sum::<f64>().sqrt();
                    row.iter_mut().for_each(|v| *v /= norm);
                }
                front
            }
        }
    }
}

impl Problem for Dtlz {
    fn name(&self) -> &str {
        &self.name
    }

    fn dimension(&self) -> usize {
        self.bounds.len()
    }

    fn objective_count(&self) -> usize {
        self.objectives
    }

    fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    fn evaluate(&self, x: &[f64], out: &mut Evaluation) -> Result<(), EvaluationError> {
        check_dimension(x, self.bounds.len())?;
        let m = self.objectives;
        let (position, distance) = x.split_at(m - 1);
        let k = distance.len() as f64;
        let f = out.objectives_mut();
        match self.kind {
            Kind::Dtlz1 => {
                let g = rastrigin_like_g(distance);
                // f_j = 0.5 (1+g) Π_{i < M-j} x_i · (1 − x_{M-j}) for j >= 1 (0-based j).
                for (j, fj) in f.iter_mut().enumerate() {
                    let upto = m - 1 - j;
                    let mut v = 0.5 * (1.0 + g) * position[..upto].iter().product::<f64>();
                    if j > 0 {
                        v *= 1.0 - position[upto];
                    }
                    *fj = v;
                }
            }
            Kind::Dtlz2 | Kind::Dtlz3 | Kind::Dtlz4 => {
                let g = if self.kind == Kind::Dtlz3 {
                    rastrigin_like_g(distance)
                } else {
                    distance.iter().map(|v| (v - 0.5) * (v - 0.5)).sum()
                };
                let exponent = if self.kind == Kind::Dtlz4 {
                    self.alpha
                } else {
                    1.0
                };
                let angle = |i: usize| position[i].powf(exponent) * FRAC_PI_2;
                for (j, fj) in f.iter_mut().enumerate() {
                    let upto = m - 1 - j;
                    let mut v = 1.0 + g;
                    for i in 0..upto {
                        v *= angle(i).cos();
                    }
                    if j > 0 {
                        v *= angle(upto).sin();
                    }
                    *fj = v;
                }
            }
            Kind::Dtlz7 => {
                let g = 1.0 + 9.0 / k * distance.iter().sum::<f64>();
                f[..m - 1].copy_from_slice(position);
                let h = m as f64
                    - position
                        .iter()
                        .map(|&fi| fi / (1.0 + g) * (1.0 + (3.0 * PI * fi).sin()))
                        .sum::<f64>();
                f[m - 1] = (1.0 + g) * h;
            }
        }
        Ok(())
    }
}

impl BenchmarkProblem for Dtlz {
    fn true_front(&self, points: usize) -> Vec<f64> {
        let m = self.objectives;
        if points == 0 {
            return Vec::new();
        }
        let mut front = self.front_unclipped(points);
        // Only the coarsest lattice (the M corners) can exceed `points`.
        front.truncate(points * m);
        front
    }

    fn reference_point(&self) -> Vec<f64> {
        let m = self.objectives;
        match self.kind {
            Kind::Dtlz1 => vec![0.55; m],
            Kind::Dtlz7 => {
                let mut r = vec![1.1; m];
                r[m - 1] = 2.2 * m as f64;
                r
            }
            _ => vec![1.1; m],
        }
    }

    fn true_hypervolume_at(&self, r: &[f64]) -> Option<f64> {
        let m = self.objectives;
        if r.len() != m {
            return None;
        }
        match self.kind {
            Kind::Dtlz1 => dtlz1_hypervolume(r),
            Kind::Dtlz7 => dtlz7_hypervolume(r),
            _ => {
                // Π r_i minus the positive orthant of the unit ball, for r >= 1.
                if r.iter().any(|&v| v < 1.0) {
                    return None;
                }
                Some(r.iter().product::<f64>() - unit_ball_volume(m) / 2f64.powi(m as i32))
            }
        }
    }

    fn ideal_point(&self) -> Vec<f64> {
        let m = self.objectives;
        match self.kind {
            Kind::Dtlz7 => {
                let mut v = vec![0.0; m];
                let best = dtlz7_pieces()
                    .iter()
                    .map(|&(_, right)| phi(right))
                    .fold(0.0, f64::max);
                v[m - 1] = 2.0 * m as f64 - (m - 1) as f64 * best;
                v
            }
            _ => vec![0.0; m],
        }
    }

    fn nadir_point(&self) -> Vec<f64> {
        let m = self.objectives;
        match self.kind {
            Kind::Dtlz1 => vec![0.5; m],
            Kind::Dtlz7 => {
                let last = dtlz7_pieces().last().map_or(1.0, |p| p.1);
                let mut v = vec![last; m];
                v[m - 1] = 2.0 * m as f64;
                v
            }
            _ => vec![1.0; m],
        }
    }

    fn description(&self) -> String {
        format!(
            "{} ({} objectives, {} variables)",
            self.description,
            self.objectives,
            self.bounds.len()
        )
    }
}

/// DTLZ1/DTLZ3's `g = 100 [k + Σ ((x_i − 0.5)² − cos 20π(x_i − 0.5))]`.
fn rastrigin_like_g(distance: &[f64]) -> f64 {
    100.0
        * (distance.len() as f64
            + distance
                .iter()
                .map(|v| (v - 0.5) * (v - 0.5) - (20.0 * PI * (v - 0.5)).cos())
                .sum::<f64>())
}

/// Volume of the unit ball in `m` dimensions, `π^{m/2} / Γ(m/2 + 1)`.
fn unit_ball_volume(m: usize) -> f64 {
    // Γ(m/2 + 1) by the recursion Γ(x + 1) = x Γ(x) from Γ(1) = 1 or Γ(1/2) = √π.
    let mut gamma = if m.is_multiple_of(2) { 1.0 } else { PI.sqrt() };
    let mut x = if m.is_multiple_of(2) { 1.0 } else { 0.5 };
    while x < m as f64 / 2.0 + 1.0 - 1e-9 {
        gamma *= x;
        x += 1.0;
    }
    PI.powf(m as f64 / 2.0) / gamma
}

/// DTLZ1: the region `{a ∈ Π [0, r_i] : Σ a >= 0.5}` (what the simplex front
/// Σ f = 0.5 covers), by inclusion–exclusion for the corner
/// `vol{a ∈ Π[0, r_i] : Σ a < s} = (1/M!) Σ_J (−1)^{|J|} (s − Σ_J r_j)_+^M`.
fn dtlz1_hypervolume(r: &[f64]) -> Option<f64> {
    let m = r.len();
    if m > 20 {
        return None;
    }
    if r.iter().any(|&v| v <= 0.0) {
        return Some(0.0);
    }
    let s = 0.5;
    let factorial: f64 = (1..=m).map(|i| i as f64).product();
    let mut corner = 0.0;
    for mask in 0u32..(1 << m) {
        let shift: f64 = (0..m).filter(|&j| mask & (1 << j) != 0).map(|j| r[j]).sum();
        let term = (s - shift).max(0.0).powi(m as i32);
        if mask.count_ones() % 2 == 0 {
            corner += term;
        } else {
            corner -= term;
        }
    }
    Some(r.iter().product::<f64>() - corner / factorial)
}

/// DTLZ7's `φ(t) = t (1 + sin 3πt)`: `f_M = 2M − Σ_{i<M} φ(f_i)` on the front.
fn phi(t: f64) -> f64 {
    t * (1.0 + (3.0 * PI * t).sin())
}

/// The pieces of \[0, 1\] where φ exceeds its running maximum: a point of
/// DTLZ7's front has every `f_i` (i < M) in them (the front is their product,
/// 2^{M−1} disconnected regions); \[0, 0.2514118\] ∪ \[0.6316265, 0.8594008\].
fn dtlz7_pieces() -> &'static [(f64, f64)] {
    static PIECES: OnceLock<Vec<(f64, f64)>> = OnceLock::new();
    PIECES.get_or_init(|| record_pieces(&|t| -phi(t), 0.0, 1.0, 20_000))
}

/// `∫_0^r Φ(a) da`, Φ the running maximum of φ (exact antiderivative
/// `t²/2 + sin(3πt)/(3π)² − t cos(3πt)/(3π)`).
fn integral_of_running_max_phi(r: f64) -> f64 {
    let c = 3.0 * PI;
    let antiderivative = |t: f64| -(t * t / 2.0 + (c * t).sin() / (c * c) - t * (c * t).cos() / c);
    -integral_of_running_min(dtlz7_pieces(), &|t| -phi(t), &antiderivative, r)
}

/// DTLZ7: a point `a` is covered iff `a_M >= 2M − Σ_{i<M} Φ(a_i)`, so for
/// `r_M >= 2M` (the whole front below the reference) and `r_i > 0`,
/// `HV = Π_{i<M} r_i · (r_M − 2M) + Σ_{i<M} (∫_0^{r_i} Φ) Π_{j≠i, j<M} r_j`.
fn dtlz7_hypervolume(r: &[f64]) -> Option<f64> {
    let m = r.len();
    let (position, last) = r.split_at(m - 1);
    if last[0] < 2.0 * m as f64 || position.iter().any(|&v| v <= 0.0) {
        return None;
    }
    let base: f64 = position.iter().product();
    let mut hv = base * (last[0] - 2.0 * m as f64);
    for (i, &ri) in position.iter().enumerate() {
        let others: f64 = position
            .iter()
            .enumerate()
            .filter(|&(j, _)| j != i)
            .map(|(_, v)| v)
            .product();
        hv += integral_of_running_max_phi(ri) * others;
    }
    Some(hv)
}

/// A grid over the product of the pieces: `s` values per axis spread evenly
/// over the pieces' total length, `s^{M−1} <= points` (exactly `points` for M = 2).
fn dtlz7_front(m: usize, points: usize) -> Vec<f64> {
    let axes = m - 1;
    let mut s = (points as f64).powf(1.0 / axes as f64).floor().max(1.0) as usize;
    while s
        .checked_pow(axes as u32)
        .is_none_or(|total| total > points)
        && s > 1
    {
        s -= 1;
    }
    while (s + 1)
        .checked_pow(axes as u32)
        .is_some_and(|total| total <= points)
    {
        s += 1;
    }
    let values = spread_over(dtlz7_pieces(), s);
    let total = s.pow(axes as u32);
    let mut out = Vec::with_capacity(total * m);
    let mut index = vec![0usize; axes];
    for _ in 0..total {
        let mut sum = 0.0;
        for &i in &index {
            out.push(values[i]);
            sum += phi(values[i]);
        }
        out.push(2.0 * m as f64 - sum);
        for digit in index.iter_mut() {
            *digit += 1;
            if *digit < s {
                break;
            }
            *digit = 0;
        }
    }
    out
}

macro_rules! dtlz_problem {
    ($(#[$doc:meta])* $name:ident, $kind:expr, $label:literal, $k:literal, $description:literal) => {
        $(#[$doc])*
        #[derive(Debug, Clone)]
        pub struct $name(Dtlz);

        impl $name {
            #[doc = concat!(
                $label, " with `objectives` objectives and the standard k = ", stringify!($k),
                " distance variables (n = M + ", stringify!($k), " − 1).\n\n# Errors\n",
                "[`ProblemsError::TooFewObjectives`] if `objectives < 2`."
            )]
            pub fn new(objectives: usize) -> Result<Self, ProblemsError> {
                Self::with_distance_variables(objectives, $k)
            }

            #[doc = concat!(
                $label, " with `k` distance variables (n = M + k − 1).\n\n# Errors\n",
                "[`ProblemsError::TooFewObjectives`] if `objectives < 2`, ",
                "[`ProblemsError::TooFewVariables`] if `k < 1`."
            )]
            pub fn with_distance_variables(objectives: usize, k: usize) -> Result<Self, ProblemsError> {
                Ok(Self(Dtlz::new($kind, $label, $description, objectives, k)?))
            }
        }

        forward_benchmark_problem!($name);
    };
}

dtlz_problem!(
    /// DTLZ1 (k = 5): `g = 100 [k + Σ_{x_M} ((x_i − 0.5)² − cos 20π(x_i − 0.5))]`,
    /// `f_1 = ½ x_1⋯x_{M−1}(1+g)`, `f_m = ½ (Π_{i<=M−m} x_i)(1 − x_{M−m+1})(1+g)`,
    /// `f_M = ½ (1 − x_1)(1+g)`. Linear front `Σ f_m = 0.5` (11^k − 1 local fronts).
    ///
    /// Front sample: an even grid (M = 2) or the largest Das–Dennis lattice
    /// with at most `points` points, scaled by 0.5. Reference point:
    /// 1.1 × nadir = (0.55, …). True HV: exact for any reference
    /// (inclusion–exclusion, M <= 20).
    ///
    /// ```
    /// use loft_problems::{BenchmarkProblem, Dtlz1};
    /// use loft_core::Problem;
    /// let p = Dtlz1::new(3)?;
    /// assert_eq!((p.name(), p.dimension()), ("dtlz1:3", 7));
    /// assert!((p.true_hypervolume_at(&[1.1; 3]).unwrap() - 1.310167).abs() < 1e-6);
    /// # Ok::<(), loft_problems::ProblemsError>(())
    /// ```
    Dtlz1, Kind::Dtlz1, "dtlz1", 5, "DTLZ1: linear front, multimodal"
);

dtlz_problem!(
    /// DTLZ2 (k = 10): `g = Σ_{x_M} (x_i − 0.5)²`, `f_1 = (1+g) Π_{i<M} cos(x_i π/2)`,
    /// `f_m = (1+g) (Π_{i<=M−m} cos(x_i π/2)) sin(x_{M−m+1} π/2)`,
    /// `f_M = (1+g) sin(x_1 π/2)`. Spherical front `Σ f_m² = 1`.
    ///
    /// Front sample: even in angle (M = 2) or the largest Das–Dennis lattice
    /// that fits, normalised onto the sphere. True HV: exact for `r >= 1`,
    /// `Π r_i − V_M / 2^M` (V_M the unit-ball volume; 0.807401 for M = 3, r = 1.1).
    Dtlz2, Kind::Dtlz2, "dtlz2", 10, "DTLZ2: spherical front"
);

dtlz_problem!(
    /// DTLZ3 (k = 10): DTLZ2's shape with DTLZ1's multimodal `g`
    /// (3^k − 1 local fronts). Front, sample and HV as DTLZ2.
    Dtlz3, Kind::Dtlz3, "dtlz3", 10, "DTLZ3: spherical front, multimodal"
);

dtlz_problem!(
    /// DTLZ4 (k = 10): DTLZ2 with `x_i → x_i^α`, α = 100, in the position
    /// variables (a strongly biased density). Front, sample and HV as DTLZ2.
    Dtlz4, Kind::Dtlz4, "dtlz4", 10, "DTLZ4: spherical front, biased density"
);

dtlz_problem!(
    /// DTLZ7 (k = 20; "DTLZ6" in the CEC-2002 numbering): `f_m = x_m` (m < M),
    /// `g = 1 + 9/k Σ_{x_M} x_i`, `h = M − Σ_{i<M} f_i/(1+g) (1 + sin 3πf_i)`,
    /// `f_M = (1+g) h`. Front (g = 1): `f_M = 2M − Σ_{i<M} f_i (1 + sin 3πf_i)`
    /// on 2^{M−1} disconnected regions.
    ///
    /// Front sample: the product grid over the non-dominated f_i intervals
    /// (exactly the non-dominated points of a grid on \[0,1\]^{M−1}, without the
    /// filtering). Reference point (1.1, …, 1.1, 2.2M). True HV: exact for
    /// `r_M >= 2M` (2.70189 for M = 3 at the reference point).
    Dtlz7, Kind::Dtlz7, "dtlz7", 20, "DTLZ7: disconnected front (2^(M-1) regions)"
);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dtlz7_pieces_match_the_spec() {
        let p = dtlz7_pieces();
        assert_eq!(p.len(), 2);
        assert!(p[0].0 == 0.0 && (p[0].1 - 0.25141).abs() < 1e-5, "{p:?}");
        assert!(
            (p[1].0 - 0.63163).abs() < 1e-5 && (p[1].1 - 0.85940).abs() < 1e-5,
            "{p:?}"
        );
    }

    #[test]
    fn unit_ball_volumes() {
        assert!((unit_ball_volume(2) - PI).abs() < 1e-12);
        assert!((unit_ball_volume(3) - 4.0 / 3.0 * PI).abs() < 1e-12);
        assert!((unit_ball_volume(4) - PI * PI / 2.0).abs() < 1e-12);
        assert!((unit_ball_volume(5) - 8.0 * PI * PI / 15.0).abs() < 1e-12);
    }
}
