//! Rows of row-major matrices: every population in loft is stored as one
//! `Vec<f64>` per quantity, `width` values per candidate.

/// Row `i` of a row-major matrix of rows of `width` values.
///
/// # Panics
/// If the matrix has fewer than `i + 1` rows.
#[inline]
pub fn row(matrix: &[f64], i: usize, width: usize) -> &[f64] {
    &matrix[i * width..(i + 1) * width]
}

/// Row `i` of a row-major matrix, writable.
///
/// # Panics
/// If the matrix has fewer than `i + 1` rows.
#[inline]
pub fn row_mut(matrix: &mut [f64], i: usize, width: usize) -> &mut [f64] {
    &mut matrix[i * width..(i + 1) * width]
}

/// Deletes the rows `doomed` (ascending, distinct, all `< rows`) of a
/// row-major `matrix` of `rows` rows of `width`: the other rows move up, in
/// order, and the matrix is truncated to them.
///
/// ```
/// let mut m = vec![0, 0, 1, 1, 2, 2, 3, 3];
/// loft_core::delete_rows(&mut m, 2, &[1, 2]);
/// assert_eq!(m, vec![0, 0, 3, 3]);
/// ```
///
/// # Panics
/// If `doomed` is not ascending or names a row that does not exist.
pub fn delete_rows<T: Copy>(matrix: &mut Vec<T>, width: usize, doomed: &[usize]) {
    let rows = if width == 0 { 0 } else { matrix.len() / width };
    assert!(
        doomed.windows(2).all(|w| w[0] < w[1]) && doomed.last().is_none_or(|&r| r < rows),
        "doomed rows must be ascending and below {rows}"
    );
    for (k, &doomed_row) in doomed.iter().enumerate() {
        let end = doomed.get(k + 1).map_or(rows, |&next| next);
        // The rows between the k-th and the next doomed row move up by k + 1.
        matrix.copy_within((doomed_row + 1) * width..end * width, (doomed_row - k) * width);
    }
    matrix.truncate((rows - doomed.len()) * width);
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// Deletion equals the plain filter of the rows, for any set of
        /// doomed rows (none, all, the first, the last, neighbours).
        #[test]
        fn deleting_rows_equals_the_row_filter(
            rows in 0usize..12,
            width in 1usize..4,
            doomed_mask in proptest::collection::vec(any::<bool>(), 12),
        ) {
            let doomed: Vec<usize> = (0..rows).filter(|&r| doomed_mask[r]).collect();
            let source: Vec<u32> = (0..(rows * width) as u32).collect();
            let expected: Vec<u32> = source
                .chunks_exact(width)
                .enumerate()
                .filter(|(r, _)| !doomed.contains(r))
                .flat_map(|(_, row)| row.iter().copied())
                .collect();
            let mut matrix = source.clone();
            delete_rows(&mut matrix, width, &doomed);
            prop_assert_eq!(matrix, expected);
        }
    }

    #[test]
    #[should_panic(expected = "ascending")]
    fn unsorted_doomed_rows_are_refused() {
        delete_rows(&mut vec![0.0; 6], 2, &[2, 1]);
    }
}
