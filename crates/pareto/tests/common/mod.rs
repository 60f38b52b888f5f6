//! Shared proptest strategies and checkers for loft-pareto's integration tests.
#![allow(dead_code)]

use loft_pareto::{constrained_dominates, dominates, Fronts, ObjectiveMatrix};
use proptest::prelude::*;

/// A point set: `data` row-major with `m` objectives per row.
#[derive(Debug, Clone)]
pub struct PointSet {
    pub m: usize,
    pub data: Vec<f64>,
}

impl PointSet {
    pub fn n(&self) -> usize {
        self.data.len() / self.m
    }

    pub fn view(&self) -> ObjectiveMatrix<'_> {
        ObjectiveMatrix::new(&self.data, self.m).expect("strategies generate finite values")
    }

    pub fn row(&self, i: usize) -> &[f64] {
        &self.data[i * self.m..(i + 1) * self.m]
    }

    /// The rows reordered: row `j` of the result is row `perm[j]` of `self`.
    pub fn permuted(&self, perm: &[usize]) -> PointSet {
        let mut data = Vec::with_capacity(self.data.len());
        for &i in perm {
            data.extend_from_slice(self.row(i));
        }
        PointSet { m: self.m, data }
    }
}

/// One grid value: an integer in `0..levels`, `0` sometimes written `-0.0`
/// (equal to `0.0` in dominance; the fast algorithms must agree).
fn grid_value(levels: u32) -> impl Strategy<Value = f64> {
    (0..levels, any::<bool>()).prop_map(|(v, negative_zero)| {
        if v == 0 && negative_zero {
            -0.0
        } else {
            f64::from(v)
        }
    })
}

prop_compose! {
    /// Integer-grid points: few levels per objective, so many ties and exact duplicates.
    pub fn grid_points(objectives: std::ops::RangeInclusive<usize>, max_points: usize)
        (m in objectives, n in 0..=max_points, levels in 1u32..6)
        (data in prop::collection::vec(grid_value(levels), n * m), m in Just(m))
        -> PointSet {
        PointSet { m, data }
    }
}

prop_compose! {
    /// Continuous points in `[-1, 1]^m` (ties unlikely), with a few rows duplicated on purpose.
    pub fn continuous_points(objectives: std::ops::RangeInclusive<usize>, max_points: usize)
        (m in objectives, n in 0..=max_points)
        (mut data in prop::collection::vec(-1.0f64..1.0, n * m),
         copies in prop::collection::vec((any::<prop::sample::Index>(), any::<prop::sample::Index>()), 0..4),
         m in Just(m))
        -> PointSet {
        let n = data.len() / m;
        if n > 0 {
            for (from, to) in copies {
                let (from, to) = (from.index(n), to.index(n));
                for k in 0..m {
                    data[to * m + k] = data[from * m + k];
                }
            }
        }
        PointSet { m, data }
    }
}

/// Grid or continuous points.
pub fn points(
    objectives: std::ops::RangeInclusive<usize>,
    max_points: usize,
) -> impl Strategy<Value = PointSet> {
    prop_oneof![
        grid_points(objectives.clone(), max_points),
        continuous_points(objectives, max_points),
    ]
}

/// Violations for `n` points: about half feasible (0), the others from a
/// small set of values (ties) or continuous.
pub fn violations(n: usize) -> impl Strategy<Value = Vec<f64>> {
    prop::collection::vec(
        prop_oneof![
            3 => Just(0.0),
            2 => prop::sample::select(vec![0.5, 1.0, 2.0]),
            1 => 0.001f64..3.0,
        ],
        n,
    )
}

prop_compose! {
    /// Points with violations.
    pub fn constrained_points(objectives: std::ops::RangeInclusive<usize>, max_points: usize)
        (points in points(objectives, max_points))
        (cv in violations(points.n()), points in Just(points))
        -> (PointSet, Vec<f64>) {
        (points, cv)
    }
}

prop_compose! {
    /// Points and a permutation of their rows.
    pub fn permuted_points(objectives: std::ops::RangeInclusive<usize>, max_points: usize)
        (points in points(objectives, max_points))
        (perm in Just((0..points.n()).collect::<Vec<_>>()).prop_shuffle(), points in Just(points))
        -> (PointSet, Vec<usize>) {
        (points, perm)
    }
}

/// `a` dominates `b`, plain or constrained.
pub fn beats(points: &PointSet, cv: Option<&[f64]>, a: usize, b: usize) -> bool {
    match cv {
        None => dominates(points.row(a), points.row(b)),
        Some(cv) => constrained_dominates(points.row(a), cv[a], points.row(b), cv[b]),
    }
}

/// Checks the defining properties of non-dominated fronts directly (no oracle):
/// the fronts partition the points, `rank` and `fronts` agree, each front is
/// ascending and non-empty, every point of front `k > 0` is dominated by some
/// point of front `k - 1`, and by no point of a front `>= k`.
pub fn check_fronts(points: &PointSet, cv: Option<&[f64]>, fronts: &Fronts) -> Result<(), String> {
    let n = points.n();
    if fronts.points() != n || fronts.rank().len() != n {
        return Err(format!("{} ranks for {n} points", fronts.points()));
    }
    let mut seen = vec![false; n];
    for (k, front) in fronts.fronts().iter().enumerate() {
        if front.is_empty() {
            return Err(format!("front {k} is empty"));
        }
        if !front.windows(2).all(|w| w[0] < w[1]) {
            return Err(format!("front {k} not strictly ascending: {front:?}"));
        }
        for &i in front {
            if seen[i] {
                return Err(format!("point {i} in two fronts"));
            }
            seen[i] = true;
            if fronts.rank()[i] != k {
                return Err(format!(
                    "point {i} in front {k} but rank {}",
                    fronts.rank()[i]
                ));
            }
        }
    }
    if let Some(i) = seen.iter().position(|s| !s) {
        return Err(format!("point {i} in no front"));
    }
    for i in 0..n {
        let k = fronts.rank()[i];
        if k > 0
            && !fronts.fronts()[k - 1]
                .iter()
                .any(|&j| beats(points, cv, j, i))
        {
            return Err(format!(
                "point {i} of front {k} not dominated by front {}",
                k - 1
            ));
        }
        for j in 0..n {
            if fronts.rank()[j] >= k && beats(points, cv, j, i) {
                return Err(format!(
                    "point {i} of front {k} dominated by point {j} of front {}",
                    fronts.rank()[j]
                ));
            }
        }
    }
    Ok(())
}

/// A small deterministic generator for the larger fixed-seed tests.
pub fn seeded_points(seed: u64, n: usize, m: usize, levels: Option<u32>) -> PointSet {
    use rand::Rng;
    let mut rng = loft_core::rng_from_seed(seed);
    let data = (0..n * m)
        .map(|_| match levels {
            Some(l) => f64::from(rng.random_range(0..l)),
            None => rng.random::<f64>(),
        })
        .collect();
    PointSet { m, data }
}

/// Crowding distance straight from spec §5.3 (and Deb's C variant), sorting
/// with `total_cmp` and ties by point index: the reference for the fast code.
pub fn reference_crowding(points: &PointSet, front: &[usize], deb_c: bool) -> Vec<f64> {
    let l = front.len();
    let mut d = vec![0.0; l];
    if l == 0 {
        return d;
    }
    if l <= 2 {
        return vec![f64::INFINITY; l];
    }
    for k in 0..points.m {
        let mut order: Vec<usize> = (0..l).collect();
        // `+ 0.0` treats -0.0 as 0.0, as the library documents.
        order.sort_by(|&a, &b| {
            (points.row(front[a])[k] + 0.0)
                .total_cmp(&(points.row(front[b])[k] + 0.0))
                .then(front[a].cmp(&front[b]))
        });
        let v = |w: usize| points.row(front[order[w]])[k];
        let range = v(l - 1) - v(0);
        d[order[0]] = f64::INFINITY;
        if !deb_c {
            d[order[l - 1]] = f64::INFINITY;
        }
        for w in 1..l - 1 {
            if range > 0.0 && d[order[w]] != f64::INFINITY {
                d[order[w]] += (v(w + 1) - v(w - 1)) / range;
            }
        }
    }
    if deb_c {
        for x in d.iter_mut().filter(|x| x.is_finite()) {
            *x /= points.m as f64;
        }
    }
    d
}

/// The member a bounded archive evicts, given every member's crowding
/// distance in storage order: the smallest distance, the newest on ties.
pub fn truncation_victim(distances: &[f64]) -> usize {
    let mut worst = 0;
    for i in 1..distances.len() {
        if distances[i] <= distances[worst] {
            worst = i;
        }
    }
    worst
}
