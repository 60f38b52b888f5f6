//! Two-objective fronts made of curves in decision space (the constrained
//! classics): each piece is a path `x(t)` through Pareto-optimal decisions;
//! a dense sample of every piece is evaluated, infeasible samples dropped,
//! the union filtered to its non-dominated points, and the result used for
//! the front sample (by arc length) and the hypervolume (trapezoidal rule).

use loft_core::{Evaluation, Problem};

/// A path `x(t)`, `t ∈ [start, end]`, in decision space.
pub(crate) struct Piece {
    pub(crate) start: f64,
    pub(crate) end: f64,
    pub(crate) path: fn(f64) -> Vec<f64>,
}

/// The non-dominated dense sample of a curve front, sorted by f1 ascending
/// (f2 then strictly descending).
#[derive(Debug, Clone)]
pub(crate) struct CurveFront {
    points: Vec<[f64; 2]>,
    /// Whether point `i` and point `i + 1` are neighbouring samples of the
    /// same piece (so the front is continuous between them).
    joined: Vec<bool>,
}

/// Constraint tolerance for samples on an active constraint, which rounding
/// can push a hair outside.
const TOLERANCE: f64 = 1e-9;

impl CurveFront {
    /// Samples every piece at `samples` points.
    pub(crate) fn new(problem: &dyn Problem, pieces: &[Piece], samples: usize) -> Self {
        let mut eval = Evaluation::new(problem.objective_count(), problem.constraint_count());
        // (f1, f2, piece, sample index)
        let mut all: Vec<(f64, f64, usize, usize)> = Vec::new();
        for (k, piece) in pieces.iter().enumerate() {
            for i in 0..samples {
                let t = piece.start + (piece.end - piece.start) * i as f64 / (samples - 1) as f64;
                let x = (piece.path)(t);
                if problem.evaluate(&x, &mut eval).is_err() {
                    continue;
                }
                if eval.constraints().iter().any(|&g| g > TOLERANCE) {
                    continue;
                }
                let f = eval.objectives();
                all.push((f[0], f[1], k, i));
            }
        }
        all.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
        let mut kept: Vec<(f64, f64, usize, usize)> = Vec::new();
        for p in all {
            if kept.last().is_none_or(|last| p.1 < last.1) {
                if kept.last().is_some_and(|last| last.0 == p.0) {
                    kept.pop();
                }
                kept.push(p);
            }
        }
        let joined = kept
            .windows(2)
            .map(|w| w[0].2 == w[1].2 && w[0].3.abs_diff(w[1].3) == 1)
            .collect();
        Self {
            points: kept.iter().map(|p| [p.0, p.1]).collect(),
            joined,
        }
    }

    /// `n` points spread evenly by arc length over the continuous runs
    /// (gaps between runs are not counted), each a sample of the dense front.
    pub(crate) fn sample(&self, n: usize) -> Vec<f64> {
        if n == 0 || self.points.is_empty() {
            return Vec::new();
        }
        // Cumulative length along the front, counting only joined segments.
        let mut cumulative = Vec::with_capacity(self.points.len());
        let mut total = 0.0;
        cumulative.push(0.0);
        for (i, w) in self.points.windows(2).enumerate() {
            if self.joined[i] {
                total += ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt();
            }
            cumulative.push(total);
        }
        let mut out = Vec::with_capacity(2 * n);
        for j in 0..n {
            let s = if n > 1 {
                total * j as f64 / (n - 1) as f64
            } else {
                0.0
            };
            let i = cumulative
                .partition_point(|&c| c < s)
                .min(self.points.len() - 1);
            out.extend_from_slice(&self.points[i]);
        }
        out
    }

    /// `∫ (r2 − M(a))_+ da` over `a < r1` with the front continuous between
    /// joined samples (trapezoids) and a staircase across gaps.
    pub(crate) fn hypervolume(&self, r: &[f64]) -> f64 {
        let inside: Vec<usize> = (0..self.points.len())
            .filter(|&i| self.points[i][0] < r[0] && self.points[i][1] < r[1])
            .collect();
        let mut hv = 0.0;
        for (k, &i) in inside.iter().enumerate() {
            let p = self.points[i];
            let next_x = inside.get(k + 1).map_or(r[0], |&j| self.points[j][0]);
            // Staircase: the region right of p up to the next point, above p.
            hv += (next_x - p[0]) * (r[1] - p[1]);
            if let Some(&j) = inside.get(k + 1) {
                if j == i + 1 && self.joined[i] {
                    // The curve between neighbouring samples: add the triangle
                    // between the chord and the staircase step.
                    let q = self.points[j];
                    hv += 0.5 * (q[0] - p[0]) * (p[1] - q[1]);
                }
            }
        }
        hv
    }

    /// Componentwise minimum.
    pub(crate) fn ideal(&self) -> Vec<f64> {
        match (self.points.first(), self.points.last()) {
            (Some(a), Some(b)) => vec![a[0], b[1]],
            _ => vec![0.0, 0.0],
        }
    }

    /// Componentwise maximum.
    pub(crate) fn nadir(&self) -> Vec<f64> {
        match (self.points.first(), self.points.last()) {
            (Some(a), Some(b)) => vec![b[0], a[1]],
            _ => vec![0.0, 0.0],
        }
    }
}
