//! The CSV tools: `loft rank | nondominated | crowding` (and the number lists of the options).
//!
//! Each reads a file of objective vectors (see [`crate::points_csv`]) and
//! returns what the command prints: one value per input row for `rank` and
//! `crowding` (no header, so output line `i` belongs to data row `i`), the
//! first front's rows unchanged (with the header, if any) for
//! `nondominated`, one value for `hv` and `igd`.

use crate::error::{HarnessError, Result};
use crate::point_tools::{crowding_per_point, first_front_rows, front_numbers};
use crate::points_csv::read_points;

/// Formats a value as the tools print it: shortest round-trip decimal, `inf` for infinity.
pub fn format_value(v: f64) -> String {
    if v == f64::INFINITY {
        "inf".into()
    } else if v == f64::NEG_INFINITY {
        "-inf".into()
    } else {
        crate::report::shortest_decimal(v)
    }
}

/// `loft rank FILE`: the 1-based front number of every row.
///
/// # Errors
/// The reader's errors (file, row, column).
pub fn rank(file: &str) -> Result<String> {
    let points = read_points(file)?;
    Ok(lines(
        front_numbers(&points)?.into_iter().map(|r| r.to_string()),
    ))
}

/// `loft nondominated FILE`: the rows of the first front, in file order.
///
/// # Errors
/// The reader's errors.
pub fn nondominated(file: &str) -> Result<String> {
    let points = read_points(file)?;
    // Header cells are echoed as CSV cells (quoted where needed), with
    // control characters escaped so that nothing from the file reaches the
    // terminal raw.
    let header = points.header.as_ref().map(|h| {
        h.iter()
            .map(|cell| crate::report::csv_text(&cell.escape_debug().to_string()))
            .collect::<Vec<_>>()
            .join(",")
    });
    let rows = first_front_rows(&points)?
        .into_iter()
        .map(|i| points.rows[i].clone());
    Ok(lines(header.into_iter().chain(rows)))
}

/// `loft crowding FILE`: every row's crowding distance within its front.
///
/// # Errors
/// The reader's errors.
pub fn crowding(file: &str) -> Result<String> {
    let points = read_points(file)?;
    Ok(lines(
        crowding_per_point(&points)?.into_iter().map(format_value),
    ))
}

/// Parses a comma-separated list of finite numbers given to `option`.
///
/// # Errors
/// [`HarnessError::InvalidOption`] naming the option and the bad value.
///
/// ```
/// use loft_harness::commands::parse_number_list;
/// assert_eq!(parse_number_list("--ref", "1.1, 2")?, vec![1.1, 2.0]);
/// assert!(parse_number_list("--ref", "1.1,x").is_err());
/// # Ok::<(), loft_harness::HarnessError>(())
/// ```
pub fn parse_number_list(option: &str, text: &str) -> Result<Vec<f64>> {
    let bad = |reason: String| HarnessError::InvalidOption {
        option: option.into(),
        value: text.into(),
        reason,
    };
    let values = text
        .split(',')
        .map(str::trim)
        .enumerate()
        .map(|(k, cell)| match cell.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(bad(format!(
                "item {} (`{cell}`) is not a finite number",
                k + 1
            ))),
        })
        .collect::<Result<Vec<f64>>>()?;
    Ok(values)
}

pub(crate) fn lines(items: impl Iterator<Item = String>) -> String {
    let mut out = String::new();
    for item in items {
        out.push_str(&item);
        out.push('\n');
    }
    out
}
