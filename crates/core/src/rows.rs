//! Copying short rows (a decision vector, an objective vector) without a
//! `memcpy` call, for the optimizers' inner loops.

/// `destination.copy_from_slice(source)`, with rows of up to eight values
/// copied as fixed-size moves: a slice copy of run-time length calls
/// `memcpy`, whose overhead (and its mispredicted size dispatch) exceeds the
/// copy itself at these lengths, and a paper-size optimizer call copies
/// thousands of 5-variable rows. Longer rows use `copy_from_slice`.
///
/// ```
/// let mut child = [0.0; 5];
/// loft_core::copy_row(&mut child, &[0.1, 0.2, 0.3, 0.4, 0.5]);
/// assert_eq!(child, [0.1, 0.2, 0.3, 0.4, 0.5]);
/// ```
///
/// # Panics
/// If the lengths differ, as `copy_from_slice` does.
#[inline]
pub fn copy_row(destination: &mut [f64], source: &[f64]) {
    macro_rules! fixed_lengths {
        ($($n:literal)*) => {
            match source.len() {
                $( $n if destination.len() == $n => {
                    let to: &mut [f64; $n] = destination.try_into().expect("length checked");
                    let from: &[f64; $n] = source.try_into().expect("length checked");
                    *to = *from;
                } )*
                _ => destination.copy_from_slice(source),
            }
        };
    }
    fixed_lengths!(1 2 3 4 5 6 7 8);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn copies_every_length() {
        for n in 0..=12 {
            let source: Vec<f64> = (0..n).map(|i| i as f64 + 0.5).collect();
            let mut destination = vec![-1.0; n];
            copy_row(&mut destination, &source);
            assert_eq!(destination, source);
        }
    }

    #[test]
    #[should_panic]
    fn different_lengths_panic_like_copy_from_slice() {
        copy_row(&mut [0.0; 3], &[1.0; 4]);
    }
}
