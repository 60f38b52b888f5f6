//! Validation of row-major point sets (the crate's one input convention).

use crate::error::{IndicatorError, Result};

/// Checks that `data` is a finite row-major matrix of `objectives` columns and
/// returns its number of rows. `which` names the argument in errors.
pub(crate) fn check_points(data: &[f64], objectives: usize, which: &'static str) -> Result<usize> {
    if objectives == 0 {
        return Err(IndicatorError::NoObjectives);
    }
    if !data.len().is_multiple_of(objectives) {
        return Err(IndicatorError::RaggedInput {
            which,
            len: data.len(),
            objectives,
        });
    }
    if let Some(pos) = data.iter().position(|v| !v.is_finite()) {
        return Err(IndicatorError::NonFinite {
            which,
            row: pos / objectives,
            column: pos % objectives,
            value: data[pos],
        });
    }
    Ok(data.len() / objectives)
}

/// Checks a reference point against `objectives`.
pub(crate) fn check_reference(reference: &[f64], objectives: usize) -> Result<()> {
    if reference.len() != objectives {
        return Err(IndicatorError::ReferenceLength {
            expected: objectives,
            got: reference.len(),
        });
    }
    if let Some(index) = reference.iter().position(|v| !v.is_finite()) {
        return Err(IndicatorError::NonFiniteReference {
            index,
            value: reference[index],
        });
    }
    Ok(())
}
