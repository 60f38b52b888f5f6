//! The computations behind the CSV tools: front numbers, the first front and
//! crowding distances of a [`PointSet`], all objectives minimised.

use loft_pareto::{
    crowding_distances, non_dominated_sort, CrowdingVariant, ObjectiveMatrix, SortAlgorithm,
};

use crate::error::{HarnessError, Result};
use crate::points_csv::PointSet;

fn matrix(points: &PointSet) -> Result<ObjectiveMatrix<'_>> {
    // The CSV reader already rejects non-finite cells; this cannot fail for a parsed set.
    ObjectiveMatrix::new(&points.values, points.objectives).map_err(|e| HarnessError::Indicator {
        indicator: "non-dominated sort".into(),
        source: e.into(),
    })
}

/// The 1-based front number of every point (1 = non-dominated, the paper's S1).
///
/// # Errors
/// Only for a malformed hand-built [`PointSet`].
///
/// ```
/// use loft_harness::{parse_points, front_numbers};
/// let set = parse_points("0,1\n1,0\n1,1\n2,2\n", "-")?;
/// assert_eq!(front_numbers(&set)?, vec![1, 1, 2, 3]);
/// # Ok::<(), loft_harness::HarnessError>(())
/// ```
pub fn front_numbers(points: &PointSet) -> Result<Vec<usize>> {
    let fronts = non_dominated_sort(matrix(points)?, SortAlgorithm::Auto);
    Ok(fronts.rank().iter().map(|r| r + 1).collect())
}

/// Indices (ascending) of the points of the first front.
///
/// # Errors
/// Only for a malformed hand-built [`PointSet`].
pub fn first_front_rows(points: &PointSet) -> Result<Vec<usize>> {
    let fronts = non_dominated_sort(matrix(points)?, SortAlgorithm::Auto);
    let mut first = fronts.first().to_vec();
    first.sort_unstable();
    Ok(first)
}

/// The crowding distance of every point within its own front (paper
/// version: extremes `+∞`, gaps normalised by the front's range).
///
/// # Errors
/// Only for a malformed hand-built [`PointSet`].
pub fn crowding_per_point(points: &PointSet) -> Result<Vec<f64>> {
    let view = matrix(points)?;
    let fronts = non_dominated_sort(view, SortAlgorithm::Auto);
    Ok(crowding_distances(view, &fronts, CrowdingVariant::Paper))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::points_csv::parse_points;

    #[test]
    fn crowding_vector_of_the_spec() {
        // algorithms.md §10: front {(0,1),(0.2,0.7),(0.5,0.4),(0.6,0.35),(1,0)} -> [∞, 1.1, 0.75, 0.9, ∞],
        // plus a dominated pair that forms a second front of two (both ∞).
        let set = parse_points("0,1\n0.2,0.7\n0.5,0.4\n0.6,0.35\n1,0\n2,2\n3,1.5\n", "t").unwrap();
        assert_eq!(front_numbers(&set).unwrap(), vec![1, 1, 1, 1, 1, 2, 2]);
        let d = crowding_per_point(&set).unwrap();
        assert!(d[0].is_infinite() && d[4].is_infinite() && d[5].is_infinite());
        for (got, want) in d[1..4].iter().zip([1.1, 0.75, 0.9]) {
            assert!((got - want).abs() < 1e-12);
        }
        assert_eq!(first_front_rows(&set).unwrap(), vec![0, 1, 2, 3, 4]);
    }

    #[test]
    fn duplicates_share_a_front() {
        let set = parse_points("1,1\n1,1\n0,2\n", "t").unwrap();
        assert_eq!(front_numbers(&set).unwrap(), vec![1, 1, 1]);
    }
}
