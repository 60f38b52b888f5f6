//! The ZDT suite (Zitzler, Deb & Thiele 2000, "Comparison of multiobjective
//! evolutionary algorithms: empirical results", Evol. Comput. 8(2):173–195;
//! spec §8.1): two objectives, `f1 = x1` (ZDT6: `1 − e^{−4x1} sin⁶ 6πx1`),
//! `f2 = g · h(f1, g)`; Pareto set `x_i = 0` for `i >= 2`.

use crate::benchmark::{check_dimension, forward_benchmark_problem, linspace, BenchmarkProblem};
use crate::error::ProblemsError;
use crate::record_front::{integral_of_running_min, record_pieces, spread_over};
use loft_core::{Bounds, Evaluation, EvaluationError, Problem};
use std::f64::consts::PI;
use std::sync::OnceLock;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Zdt1,
    Zdt2,
    Zdt3,
    Zdt4,
    Zdt6,
}

/// The shared body of the ZDT problems.
#[derive(Debug, Clone)]
struct Zdt {
    kind: Kind,
    bounds: Bounds,
    label: &'static str,
    description: &'static str,
}

impl Zdt {
    fn new(
        kind: Kind,
        label: &'static str,
        description: &'static str,
        n: usize,
    ) -> Result<Self, ProblemsError> {
        if n < 2 {
            return Err(ProblemsError::TooFewVariables {
                problem: label,
                variables: n,
                minimum: 2,
            });
        }
        let bounds = if kind == Kind::Zdt4 {
            let mut lower = vec![-5.0; n];
            let mut upper = vec![5.0; n];
            lower[0] = 0.0;
            upper[0] = 1.0;
            Bounds::new(lower, upper)?
        } else {
            Bounds::unit(n)?
        };
        Ok(Self {
            kind,
            bounds,
            label,
            description,
        })
    }

    /// The true front `f2 = F(f1)` (g = 1).
    fn front_f2(&self, f1: f64) -> f64 {
        match self.kind {
            Kind::Zdt1 | Kind::Zdt4 => 1.0 - f1.sqrt(),
            Kind::Zdt2 | Kind::Zdt6 => 1.0 - f1 * f1,
            Kind::Zdt3 => zdt3_front(f1),
        }
    }

    /// The f1 range of the true front, as non-dominated pieces.
    fn pieces(&self) -> Vec<(f64, f64)> {
        match self.kind {
            Kind::Zdt3 => zdt3_pieces().to_vec(),
            Kind::Zdt6 => vec![(zdt6_min_f1(), 1.0)],
            _ => vec![(0.0, 1.0)],
        }
    }
}

impl Problem for Zdt {
    fn name(&self) -> &str {
        self.label
    }

    fn dimension(&self) -> usize {
        self.bounds.len()
    }

    fn objective_count(&self) -> usize {
        2
    }

    fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    fn evaluate(&self, x: &[f64], out: &mut Evaluation) -> Result<(), EvaluationError> {
        let n = self.bounds.len();
        check_dimension(x, n)?;
        let tail = &x[1..];
        let m = (n - 1) as f64;
        let (f1, g) = match self.kind {
            Kind::Zdt1 | Kind::Zdt2 | Kind::Zdt3 => {
                (x[0], 1.0 + 9.0 / m * tail.iter().sum::<f64>())
            }
            Kind::Zdt4 => (
                x[0],
                1.0 + 10.0 * m
                    + tail
                        .iter()
                        .map(|v| v * v - 10.0 * (4.0 * PI * v).cos())
                        .sum::<f64>(),
            ),
            Kind::Zdt6 => (
                1.0 - (-4.0 * x[0]).exp() * (6.0 * PI * x[0]).sin().powi(6),
                1.0 + 9.0 * (tail.iter().sum::<f64>() / m).powf(0.25),
            ),
        };
        let ratio = f1 / g;
        let h = match self.kind {
            Kind::Zdt1 | Kind::Zdt4 => 1.0 - ratio.sqrt(),
            Kind::Zdt2 | Kind::Zdt6 => 1.0 - ratio * ratio,
            Kind::Zdt3 => 1.0 - ratio.sqrt() - ratio * (10.0 * PI * f1).sin(),
        };
        let f = out.objectives_mut();
        f[0] = f1;
        f[1] = g * h;
        Ok(())
    }
}

impl BenchmarkProblem for Zdt {
    fn true_front(&self, points: usize) -> Vec<f64> {
        let f1s: Vec<f64> = match self.kind {
            Kind::Zdt3 => spread_over(zdt3_pieces(), points),
            _ => {
                let (a, b) = self.pieces()[0];
                linspace(a, b, points).collect()
            }
        };
        f1s.into_iter()
            .flat_map(|f1| [f1, self.front_f2(f1)])
            .collect()
    }

    fn reference_point(&self) -> Vec<f64> {
        vec![1.1, 1.1]
    }

    /// `HV = ∫_0^{r1} (r2 − M(a)) da` with `M` the running minimum of the
    /// front (exact antiderivatives), for `r1 >= max f1` and `r2 >= max f2`.
    fn true_hypervolume_at(&self, r: &[f64]) -> Option<f64> {
        if r.len() != 2 {
            return None;
        }
        let (r1, r2) = (r[0], r[1]);
        let pieces = self.pieces();
        let (first, last) = (pieces[0].0, pieces[pieces.len() - 1].1);
        if r1 < last || r2 < self.front_f2(first) {
            return None;
        }
        let covered = match self.kind {
            // ∫_0^1 (1 − √a) da + (r1 − 1)·0
            Kind::Zdt1 | Kind::Zdt4 => 1.0 - 2.0 / 3.0,
            Kind::Zdt2 => 1.0 - 1.0 / 3.0,
            Kind::Zdt6 => {
                let a = first;
                (1.0 - a) - (1.0 - a * a * a) / 3.0
            }
            Kind::Zdt3 => {
                integral_of_running_min(zdt3_pieces(), &zdt3_front, &zdt3_antiderivative, r1)
            }
        };
        // Area under the running minimum from the front's first f1 to r1
        // (f2 of the front is 0 at f1 = 1 except for ZDT3, handled above).
        let under = match self.kind {
            Kind::Zdt3 => covered,
            _ => covered + (r1 - last) * self.front_f2(last),
        };
        Some((r1 - first) * r2 - under)
    }

    fn ideal_point(&self) -> Vec<f64> {
        let pieces = self.pieces();
        let min_f2 = pieces
            .iter()
            .map(|&(_, right)| self.front_f2(right))
            .fold(f64::INFINITY, f64::min);
        vec![pieces[0].0, min_f2]
    }

    fn nadir_point(&self) -> Vec<f64> {
        let pieces = self.pieces();
        vec![pieces[pieces.len() - 1].1, self.front_f2(pieces[0].0)]
    }

    fn description(&self) -> String {
        format!("{} ({} variables)", self.description, self.bounds.len())
    }
}

/// ZDT3's front `f2 = 1 − √f1 − f1 sin(10π f1)`.
fn zdt3_front(t: f64) -> f64 {
    1.0 - t.sqrt() - t * (10.0 * PI * t).sin()
}

/// An antiderivative of [`zdt3_front`]
/// (`∫ t sin(ct) dt = sin(ct)/c² − t cos(ct)/c`).
fn zdt3_antiderivative(t: f64) -> f64 {
    let c = 10.0 * PI;
    t - 2.0 / 3.0 * t.powf(1.5) - ((c * t).sin() / (c * c) - t * (c * t).cos() / c)
}

/// The five f1 intervals of ZDT3's front, computed to machine precision
/// (they match the published 0.0830015, 0.1822287, … of spec §8.1).
fn zdt3_pieces() -> &'static [(f64, f64)] {
    static PIECES: OnceLock<Vec<(f64, f64)>> = OnceLock::new();
    PIECES.get_or_init(|| record_pieces(&zdt3_front, 0.0, 1.0, 20_000))
}

/// The smallest f1 of ZDT6: `1 − e^{−4x} sin⁶(6πx)` at `x = atan(9π)/(6π)`,
/// where `d/dx [e^{−4x} sin⁶ 6πx] = 0` first (`tan 6πx = 9π`).
fn zdt6_min_f1() -> f64 {
    let x = (9.0 * PI).atan() / (6.0 * PI);
    1.0 - (-4.0 * x).exp() * (6.0 * PI * x).sin().powi(6)
}

macro_rules! zdt_problem {
    ($(#[$doc:meta])* $name:ident, $kind:expr, $label:literal, $n:literal, $description:literal) => {
        $(#[$doc])*
        #[derive(Debug, Clone)]
        pub struct $name(Zdt);

        impl $name {
            #[doc = concat!("The standard ", $label, " with ", stringify!($n), " variables.")]
            pub fn new() -> Self {
                match Self::with_dimension($n) {
                    Ok(p) => p,
                    // The standard dimension always satisfies the minimum.
                    Err(_) => unreachable!(),
                }
            }

            #[doc = concat!(
                $label, " with `dimension` variables.\n\n# Errors\n",
                "[`ProblemsError::TooFewVariables`] if `dimension < 2`."
            )]
            pub fn with_dimension(dimension: usize) -> Result<Self, ProblemsError> {
                Ok(Self(Zdt::new($kind, $label, $description, dimension)?))
            }
        }

        impl Default for $name {
            fn default() -> Self {
                Self::new()
            }
        }

        forward_benchmark_problem!($name);
    };
}

zdt_problem!(
    /// ZDT1: `g = 1 + 9/(n−1) Σ_{i>=2} x_i`, `h = 1 − √(f1/g)`, x ∈ \[0,1\]^n
    /// (n = 30). Convex front `f2 = 1 − √f1`, f1 ∈ \[0,1\].
    ///
    /// Front sample: an even f1 grid (spec §8). True HV: exact,
    /// `(r1 − 0)·r2 − 1/3` for `r >= (1, 1)` (0.876667 at r = 1.1).
    ///
    /// ```
    /// use loft_problems::{BenchmarkProblem, Zdt1};
    /// use loft_core::{Evaluation, Problem};
    /// let p = Zdt1::new();
    /// let mut e = Evaluation::for_problem(&p);
    /// let mut x = vec![0.0; 30];
    /// x[0] = 0.25;
    /// p.evaluate(&x, &mut e)?;
    /// assert_eq!(e.objectives(), &[0.25, 0.5]);
    /// # Ok::<(), loft_core::EvaluationError>(())
    /// ```
    Zdt1, Kind::Zdt1, "zdt1", 30, "ZDT1: 2 objectives, convex front"
);

zdt_problem!(
    /// ZDT2: as ZDT1 with `h = 1 − (f1/g)²`. Concave front `f2 = 1 − f1²`.
    ///
    /// Front sample: an even f1 grid. True HV: exact (0.543333 at r = 1.1).
    Zdt2, Kind::Zdt2, "zdt2", 30, "ZDT2: 2 objectives, concave front"
);

zdt_problem!(
    /// ZDT3: as ZDT1 with `h = 1 − √(f1/g) − (f1/g) sin(10π f1)`. Front of five
    /// disconnected pieces of `f2 = 1 − √f1 − f1 sin(10π f1)`.
    ///
    /// Front sample: f1 spread evenly over the total length of the five pieces
    /// (their ends computed to machine precision), so every point is
    /// non-dominated and there are exactly `points`. True HV: exact
    /// antiderivative over the pieces (1.331763 at r = 1.1).
    Zdt3, Kind::Zdt3, "zdt3", 30, "ZDT3: 2 objectives, disconnected front (5 pieces)"
);

zdt_problem!(
    /// ZDT4: x1 ∈ \[0,1\], x_i ∈ \[−5,5\], `g = 1 + 10(n−1) + Σ_{i>=2} (x_i² −
    /// 10 cos 4πx_i)` (21^9 local fronts), `h = 1 − √(f1/g)` (n = 10).
    /// Front as ZDT1.
    Zdt4, Kind::Zdt4, "zdt4", 10, "ZDT4: 2 objectives, convex front, multimodal"
);

zdt_problem!(
    /// ZDT6: `f1 = 1 − e^{−4x1} sin⁶(6πx1)`, `g = 1 + 9 (Σ_{i>=2} x_i/(n−1))^{1/4}`,
    /// `h = 1 − (f1/g)²` (n = 10). Front `f2 = 1 − f1²` for
    /// f1 ∈ \[0.2807753191, 1\] (non-uniform density along the front).
    ///
    /// Front sample: an even f1 grid on that interval. True HV: exact
    /// (0.507878 at r = 1.1).
    Zdt6, Kind::Zdt6, "zdt6", 10, "ZDT6: 2 objectives, concave front, biased density"
);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zdt3_pieces_match_the_published_intervals() {
        let published = [
            (0.0, 0.0830015),
            (0.1822287, 0.2577624),
            (0.4093137, 0.4538821),
            (0.6183968, 0.6525117),
            (0.8233318, 0.8518329),
        ];
        let pieces = zdt3_pieces();
        assert_eq!(pieces.len(), 5);
        for (got, want) in pieces.iter().zip(published) {
            assert!((got.0 - want.0).abs() < 1e-6, "{got:?} vs {want:?}");
            assert!((got.1 - want.1).abs() < 1e-6, "{got:?} vs {want:?}");
        }
        let min_f2 = pieces
            .iter()
            .map(|p| zdt3_front(p.1))
            .fold(f64::INFINITY, f64::min);
        assert!((min_f2 + 0.773369).abs() < 1e-6);
    }

    #[test]
    fn zdt6_front_starts_where_the_spec_says() {
        // The spec's 0.2807753191 is from a numeric search; the stationary
        // point tan 6πx = 9π gives 0.2807753188153...
        assert!((zdt6_min_f1() - 0.2807753191).abs() < 1e-9);
        let x = (9.0 * PI).atan() / (6.0 * PI);
        let f = |x: f64| 1.0 - (-4.0 * x).exp() * (6.0 * PI * x).sin().powi(6);
        assert!(f(x - 1e-6) > f(x) && f(x + 1e-6) > f(x));
    }
}
