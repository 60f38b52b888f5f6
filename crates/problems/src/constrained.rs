//! Classic constrained two-objective problems (Deb 2001, "Multi-Objective
//! Optimization using Evolutionary Algorithms", §14.1; pymoo's definitions),
//! with constraints in loft-core's `g(x) <= 0` convention (feasible iff every
//! value is <= 0), unscaled.
//!
//! Their true fronts are unions of curves through known Pareto-optimal
//! decisions ([`Piece`]s), sampled densely, filtered for feasibility and
//! non-dominance ([`CurveFront`]); the front sample is spread by arc length and
//! the hypervolume integrated by the trapezoidal rule on 20,000 samples per
//! piece (converged to better than 1e-6 relative, see the tests).

use crate::benchmark::{check_dimension, BenchmarkProblem};
use crate::curve_front::{CurveFront, Piece};
use loft_core::{Bounds, Evaluation, EvaluationError, Problem};
use std::sync::OnceLock;

/// Samples per piece of the dense fronts.
const DENSE: usize = 20_000;

macro_rules! constrained_problem {
    (
        $(#[$doc:meta])* $name:ident, $label:literal, $description:literal,
        dimension: $dim:literal, constraints: $ncons:literal,
        bounds: ($lower:expr, $upper:expr),
        reference: $reference:expr,
        pieces: $pieces:expr,
        evaluate: |$x:ident, $f:ident, $g:ident| $body:block
    ) => {
        $(#[$doc])*
        #[derive(Debug)]
        pub struct $name {
            bounds: Bounds,
            front: OnceLock<CurveFront>,
        }

        impl $name {
            /// The problem (its dense front is computed on first use).
            pub fn new() -> Self {
                let bounds = match Bounds::new($lower.to_vec(), $upper.to_vec()) {
                    Ok(b) => b,
                    // Literal, valid bounds.
                    Err(_) => unreachable!(),
                };
                Self { bounds, front: OnceLock::new() }
            }

            fn front(&self) -> &CurveFront {
                self.front.get_or_init(|| CurveFront::new(self, &$pieces, DENSE))
            }
        }

        impl Default for $name {
            fn default() -> Self {
                Self::new()
            }
        }

        impl Clone for $name {
            fn clone(&self) -> Self {
                Self { bounds: self.bounds.clone(), front: self.front.clone() }
            }
        }

        impl Problem for $name {
            fn name(&self) -> &str {
                $label
            }
            fn dimension(&self) -> usize {
                $dim
            }
            fn objective_count(&self) -> usize {
                2
            }
            fn constraint_count(&self) -> usize {
                $ncons
            }
            fn bounds(&self) -> &Bounds {
                &self.bounds
            }
            fn evaluate(&self, x: &[f64], out: &mut Evaluation) -> Result<(), EvaluationError> {
                check_dimension(x, $dim)?;
                let $x = x;
                let ($f, $g) = out.split_mut();
                $body
                Ok(())
            }
        }

        impl BenchmarkProblem for $name {
            fn true_front(&self, points: usize) -> Vec<f64> {
                self.front().sample(points)
            }
            fn reference_point(&self) -> Vec<f64> {
                $reference.to_vec()
            }
            fn true_hypervolume_at(&self, reference: &[f64]) -> Option<f64> {
                (reference.len() == 2).then(|| self.front().hypervolume(reference))
            }
            fn ideal_point(&self) -> Vec<f64> {
                self.front().ideal()
            }
            fn nadir_point(&self) -> Vec<f64> {
                self.front().nadir()
            }
            fn description(&self) -> String {
                $description.to_string()
            }
        }
    };
}

constrained_problem!(
    /// BNH (Binh & Korn 1997): `f1 = 4x1² + 4x2²`, `f2 = (x1−5)² + (x2−5)²`,
    /// x1 ∈ \[0,5\], x2 ∈ \[0,3\]; `g1 = (x1−5)² + x2² − 25 <= 0`,
    /// `g2 = 7.7 − (x1−8)² − (x2+3)² <= 0`.
    ///
    /// Front (constraints inactive on it): `x1 = x2 ∈ [0,3]` and
    /// `x1 ∈ [3,5], x2 = 3`; f1 ∈ \[0,136\], f2 ∈ \[4,50\]. Reference (150, 55).
    ///
    /// ```
    /// use loft_problems::{BenchmarkProblem, Bnh};
    /// use loft_core::{Evaluation, Problem};
    /// let p = Bnh::new();
    /// let mut e = Evaluation::for_problem(&p);
    /// p.evaluate(&[1.0, 1.0], &mut e)?;
    /// assert_eq!(e.objectives(), &[8.0, 32.0]);
    /// assert!(e.is_feasible());
    /// # Ok::<(), loft_core::EvaluationError>(())
    /// ```
    Bnh, "bnh", "BNH (Binh & Korn): 2 objectives, 2 variables, 2 constraints, convex front",
    dimension: 2, constraints: 2,
    bounds: ([0.0, 0.0], [5.0, 3.0]),
    reference: [150.0, 55.0],
    pieces: [
        Piece { start: 0.0, end: 3.0, path: |t| vec![t, t] },
        Piece { start: 3.0, end: 5.0, path: |t| vec![t, 3.0] },
    ],
    evaluate: |x, f, g| {
        f[0] = 4.0 * x[0] * x[0] + 4.0 * x[1] * x[1];
        f[1] = (x[0] - 5.0).powi(2) + (x[1] - 5.0).powi(2);
        g[0] = (x[0] - 5.0).powi(2) + x[1] * x[1] - 25.0;
        g[1] = 7.7 - (x[0] - 8.0).powi(2) - (x[1] + 3.0).powi(2);
    }
);

constrained_problem!(
    /// SRN (Srinivas & Deb 1994): `f1 = 2 + (x1−2)² + (x2−1)²`,
    /// `f2 = 9x1 − (x2−1)²`, x ∈ \[−20,20\]²; `g1 = x1² + x2² − 225 <= 0`,
    /// `g2 = x1 − 3x2 + 10 <= 0`.
    ///
    /// Front: three pieces. The textbook set `x1 = −2.5, x2 ∈ [2.5, 14.79]`
    /// (the line `f1 + f2 = −0.25`) is only the middle one: the feasible points
    /// with `f1 < 24.5` lie on the active constraint `g2 = 0`
    /// (`x = (3s − 10, s)`, s ∈ \[2.5, 3.7\], down to the smallest feasible
    /// f1 = 10.1), and beyond `x2 = 14.79` the front follows the active
    /// `g1 = 0` circle to the smallest feasible f2. Reference (250, 30).
    Srn, "srn", "SRN (Srinivas & Deb): 2 objectives, 2 variables, 2 constraints",
    dimension: 2, constraints: 2,
    bounds: ([-20.0, -20.0], [20.0, 20.0]),
    reference: [250.0, 30.0],
    pieces: [
        // On g2 = 0; the non-dominated filter keeps s ∈ [2.5, 3.7].
        Piece { start: 2.0, end: 4.5, path: |s| vec![3.0 * s - 10.0, s] },
        Piece { start: 2.5, end: 218.75f64.sqrt(), path: |s| vec![-2.5, s] },
        // On g1 = 0, from the end of the line onwards (θ in degrees).
        Piece {
            start: 99.0,
            end: 135.0,
            path: |deg| {
                let t = deg.to_radians();
                vec![15.0 * t.cos(), 15.0 * t.sin()]
            },
        },
    ],
    evaluate: |x, f, g| {
        f[0] = 2.0 + (x[0] - 2.0).powi(2) + (x[1] - 1.0).powi(2);
        f[1] = 9.0 * x[0] - (x[1] - 1.0).powi(2);
        g[0] = x[0] * x[0] + x[1] * x[1] - 225.0;
        g[1] = x[0] - 3.0 * x[1] + 10.0;
    }
);

constrained_problem!(
    /// TNK (Tanaka et al. 1995): `f1 = x1`, `f2 = x2`, x ∈ \[0,π\]²;
    /// `g1 = 1 + 0.1 cos(16 atan(x1/x2)) − x1² − x2² <= 0`,
    /// `g2 = (x1−0.5)² + (x2−0.5)² − 0.5 <= 0` (atan(x1/x2) as `atan2`, so x2 = 0
    /// is defined).
    ///
    /// Front: the non-dominated, g2-feasible part of the wavy boundary g1 = 0,
    /// sampled densely in the angle θ = atan(x1/x2) (several disconnected
    /// pieces). Reference (1.2, 1.2).
    Tnk, "tnk", "TNK (Tanaka): 2 objectives, 2 variables, 2 constraints, disconnected front",
    dimension: 2, constraints: 2,
    bounds: ([0.0, 0.0], [std::f64::consts::PI, std::f64::consts::PI]),
    reference: [1.2, 1.2],
    pieces: [Piece {
        start: 0.0,
        end: std::f64::consts::FRAC_PI_2,
        path: |theta| {
            let r = (1.0 + 0.1 * (16.0 * theta).cos()).sqrt();
            vec![r * theta.sin(), r * theta.cos()]
        },
    }],
    evaluate: |x, f, g| {
        f[0] = x[0];
        f[1] = x[1];
        g[0] = 1.0 + 0.1 * (16.0 * x[0].atan2(x[1])).cos() - x[0] * x[0] - x[1] * x[1];
        g[1] = (x[0] - 0.5).powi(2) + (x[1] - 0.5).powi(2) - 0.5;
    }
);

constrained_problem!(
    /// OSY (Osyczka & Kundu 1995): `f1 = −[25(x1−2)² + (x2−2)² + (x3−1)² +
    /// (x4−4)² + (x5−1)²]`, `f2 = Σ x_i²`, x1, x2, x6 ∈ \[0,10\], x3, x5 ∈ \[1,5\],
    /// x4 ∈ \[0,6\]; six constraints `g <= 0`: `2 − x1 − x2`, `x1 + x2 − 6`,
    /// `x2 − x1 − 2`, `x1 − 3x2 − 2`, `(x3−3)² + x4 − 4`, `4 − (x5−3)² − x6`.
    ///
    /// Front: the five pieces of Deb (2001) (x4 = x6 = 0): `(5, 1, t, 0, 5, 0)`,
    /// `(5, 1, t, 0, 1, 0)`, `(t, (t−2)/3, 1, 0, 1, 0)`, `(0, 2, t, 0, 1, 0)`,
    /// `(t, 2 − t, 1, 0, 1, 0)`, sampled over their feasible ranges and filtered
    /// (which trims them to the published t ∈ \[4.056, 5\], \[1, 3.732\], ...).
    /// Reference (−15, 85).
    Osy, "osy", "OSY (Osyczka & Kundu): 2 objectives, 6 variables, 6 constraints",
    dimension: 6, constraints: 6,
    bounds: ([0.0, 0.0, 1.0, 0.0, 1.0, 0.0], [10.0, 10.0, 5.0, 6.0, 5.0, 10.0]),
    reference: [-15.0, 85.0],
    pieces: [
        Piece { start: 1.0, end: 5.0, path: |t| vec![5.0, 1.0, t, 0.0, 5.0, 0.0] },
        Piece { start: 1.0, end: 5.0, path: |t| vec![5.0, 1.0, t, 0.0, 1.0, 0.0] },
        Piece { start: 2.0, end: 5.0, path: |t| vec![t, (t - 2.0) / 3.0, 1.0, 0.0, 1.0, 0.0] },
        Piece { start: 1.0, end: 5.0, path: |t| vec![0.0, 2.0, t, 0.0, 1.0, 0.0] },
        Piece { start: 0.0, end: 2.0, path: |t| vec![t, 2.0 - t, 1.0, 0.0, 1.0, 0.0] },
    ],
    evaluate: |x, f, g| {
        f[0] = -(25.0 * (x[0] - 2.0).powi(2)
            + (x[1] - 2.0).powi(2)
            + (x[2] - 1.0).powi(2)
            + (x[3] - 4.0).powi(2)
            + (x[4] - 1.0).powi(2));
        f[1] = x.iter().map(|v| v * v).sum();
        g[0] = 2.0 - x[0] - x[1];
        g[1] = x[0] + x[1] - 6.0;
        g[2] = x[1] - x[0] - 2.0;
        g[3] = x[0] - 3.0 * x[1] - 2.0;
        g[4] = (x[2] - 3.0).powi(2) + x[3] - 4.0;
        g[5] = 4.0 - (x[4] - 3.0).powi(2) - x[5];
    }
);
