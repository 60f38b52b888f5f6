//! Reading sets of objective vectors from CSV files (the input of the
//! `loft rank | nondominated | crowding | hv | igd` tools).
//!
//! Format: UTF-8 (a leading byte-order mark is ignored), one point per row,
//! numeric columns separated by commas (spaces around a cell are ignored; a
//! cell may be quoted, `"0.5"`, with `""` for a quote inside), every row with
//! the same number of columns. The first non-blank row is a **header** if
//! none of its cells is a number (`f1,f2`); a first row mixing numbers and
//! text is an error on its first non-numeric cell. Blank lines and lines
//! starting with `#` are skipped. Every cell must be a finite number (`nan`,
//! `inf` are rejected). Rows separated by semicolons or tabs are refused with
//! a message saying so (rather than read as a one-column header). Errors name
//! the file, the 1-based line number and the 1-based column; text quoted from
//! the file is escaped (`\u{1b}`, `\0`), so a message never carries control
//! characters to the terminal.

use std::io::Read;
use std::path::Path;

use crate::error::{HarnessError, Result};

/// A set of points read from CSV: `len()` rows of `objectives` values, row-major.
#[derive(Debug, Clone, PartialEq)]
pub struct PointSet {
    /// The header's cells, if the file had one.
    pub header: Option<Vec<String>>,
    /// Values per row.
    pub objectives: usize,
    /// The values, row-major.
    pub values: Vec<f64>,
    /// Every data row's text as it was in the file (trimmed), to echo rows unchanged.
    pub rows: Vec<String>,
}

impl PointSet {
    /// Number of points.
    pub fn len(&self) -> usize {
        self.values.len().checked_div(self.objectives).unwrap_or(0)
    }

    /// Whether there are no points (never, for a parsed set).
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// Point `i`.
    pub fn row(&self, i: usize) -> &[f64] {
        &self.values[i * self.objectives..(i + 1) * self.objectives]
    }
}

/// Reads a point set from `path`, or from standard input if `path` is `-`.
///
/// # Errors
/// [`HarnessError::Read`] and everything [`parse_points`] returns.
pub fn read_points(path: &str) -> Result<PointSet> {
    let name = if path == "-" { "<stdin>" } else { path };
    let bytes = if path == "-" {
        let mut bytes = Vec::new();
        std::io::stdin()
            .read_to_end(&mut bytes)
            .map_err(|source| HarnessError::Read {
                file: name.into(),
                source,
            })?;
        bytes
    } else {
        std::fs::read(Path::new(path)).map_err(|source| HarnessError::Read {
            file: path.into(),
            source,
        })?
    };
    parse_point_bytes(&bytes, name)
}

/// Parses the bytes of a CSV file: checks that they are UTF-8 (naming the
/// line of the first invalid byte), then [`parse_points`].
///
/// # Errors
/// [`HarnessError::NotUtf8`] for bytes that are not UTF-8, and everything
/// [`parse_points`] returns.
///
/// ```
/// use loft_harness::parse_point_bytes;
/// let set = parse_point_bytes(b"\xEF\xBB\xBF0,1\n1,0\n", "bom.csv")?;
/// assert_eq!(set.values, vec![0.0, 1.0, 1.0, 0.0]);
/// let e = parse_point_bytes(b"0,1\n\xFF,0\n", "bad.csv").unwrap_err();
/// assert_eq!(e.to_string(), "bad.csv: cannot read: line 2 is not valid UTF-8");
/// # Ok::<(), loft_harness::HarnessError>(())
/// ```
pub fn parse_point_bytes(bytes: &[u8], file: &str) -> Result<PointSet> {
    let text = std::str::from_utf8(bytes).map_err(|e| {
        let line = 1 + bytes[..e.valid_up_to()]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        HarnessError::NotUtf8 {
            file: file.into(),
            line,
        }
    })?;
    parse_points(text, file)
}

/// Parses CSV text (see the module docs); `file` names it in errors.
///
/// # Errors
/// [`HarnessError::Cell`] (non-numeric or non-finite cell, a row separated
/// by semicolons or tabs, an unterminated quote), [`HarnessError::RaggedRow`],
/// [`HarnessError::EmptyFile`].
///
/// ```
/// use loft_harness::parse_points;
/// let set = parse_points("f1,f2\n0,1\n1, 0\n", "a.csv")?;
/// assert_eq!((set.len(), set.objectives), (2, 2));
/// assert_eq!(set.header.as_deref(), Some(&["f1".to_string(), "f2".to_string()][..]));
/// let err = parse_points("0,1\n1,x\n", "a.csv").unwrap_err();
/// assert_eq!(err.to_string(), "a.csv: row 2, column 2: `x` is not a number");
/// let err = parse_points("0;1\n", "a.csv").unwrap_err();
/// assert!(err.to_string().contains("separated by `;`"), "{err}");
/// # Ok::<(), loft_harness::HarnessError>(())
/// ```
pub fn parse_points(text: &str, file: &str) -> Result<PointSet> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut header = None;
    let mut objectives = 0;
    let mut first_row = 0;
    let mut values = Vec::new();
    let mut rows = Vec::new();
    let mut seen_first = false;
    for (index, line) in text.lines().enumerate() {
        let row = index + 1;
        let cell_error = |column: usize, message: String| HarnessError::Cell {
            file: file.into(),
            row,
            column,
            message,
        };
        let trimmed = line.trim();
        if trimmed.is_empty() || trimmed.starts_with('#') {
            continue;
        }
        let cells = split_row(trimmed).map_err(|message| cell_error(1, message))?;
        if !seen_first {
            seen_first = true;
            if cells.iter().all(|c| c.parse::<f64>().is_err()) {
                if let Some(message) = other_separator(&cells) {
                    return Err(cell_error(1, message));
                }
                header = Some(cells);
                objectives = header.as_ref().map_or(0, Vec::len);
                first_row = row;
                continue;
            }
        }
        if objectives == 0 {
            objectives = cells.len();
            first_row = row;
        } else if cells.len() != objectives {
            return Err(HarnessError::RaggedRow {
                file: file.into(),
                row,
                got: cells.len(),
                first_row,
                expected: objectives,
            });
        }
        for (c, cell) in cells.iter().enumerate() {
            let value = parse_cell(cell).map_err(|message| cell_error(c + 1, message))?;
            values.push(value);
        }
        rows.push(trimmed.to_string());
    }
    if values.is_empty() {
        return Err(HarnessError::EmptyFile { file: file.into() });
    }
    Ok(PointSet {
        header,
        objectives,
        values,
        rows,
    })
}

/// Splits a row at commas outside double quotes; quoted cells lose their
/// quotes (`""` inside is one quote); every cell is trimmed.
fn split_row(row: &str) -> std::result::Result<Vec<String>, String> {
    let mut cells = Vec::new();
    let mut cell = String::new();
    let mut chars = row.chars().peekable();
    let mut quoted = false;
    while let Some(c) = chars.next() {
        match c {
            '"' if quoted && chars.peek() == Some(&'"') => {
                cell.push('"');
                chars.next();
            }
            '"' if quoted => quoted = false,
            '"' if cell.trim().is_empty() => {
                cell.clear();
                quoted = true;
            }
            ',' if !quoted => cells.push(std::mem::take(&mut cell).trim().to_string()),
            c => cell.push(c),
        }
    }
    if quoted {
        return Err("a quoted cell is not closed on its line".into());
    }
    cells.push(cell.trim().to_string());
    Ok(cells)
}

/// A message if a would-be header row is really numbers separated by
/// something other than commas (`0;1`, `0<TAB>1`).
fn other_separator(cells: &[String]) -> Option<String> {
    for (separator, shown) in [(';', "`;`"), ('\t', "tabs"), ('|', "`|`")] {
        if cells.iter().any(|cell| {
            cell.contains(separator)
                && cell
                    .split(separator)
                    .all(|part| part.trim().parse::<f64>().is_ok())
        }) {
            return Some(format!(
                "the row is separated by {shown}, but loft reads comma-separated values \
                 (e.g. convert with `tr '{}' ','`)",
                if separator == '\t' {
                    "\\t".to_string()
                } else {
                    separator.to_string()
                }
            ));
        }
    }
    None
}

fn parse_cell(cell: &str) -> std::result::Result<f64, String> {
    if cell.is_empty() {
        return Err("empty cell".into());
    }
    let shown = || cell.escape_debug().to_string();
    match cell.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(v) => Err(format!("`{}` is not finite ({v})", shown())),
        Err(_) if cell.contains([';', '\t']) => Err(format!(
            "`{}` is not a number (loft reads comma-separated values)",
            shown()
        )),
        Err(_) => Err(format!("`{}` is not a number", shown())),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_is_detected_only_when_no_cell_is_numeric() {
        let set = parse_points("0.5,1e-3\n-2,3\n", "f").unwrap();
        assert_eq!(set.header, None);
        assert_eq!(set.values, vec![0.5, 1e-3, -2.0, 3.0]);
        let err = parse_points("f1,2\n1,2\n", "f").unwrap_err();
        assert_eq!(err.to_string(), "f: row 1, column 1: `f1` is not a number");
    }

    #[test]
    fn errors_name_file_row_and_column() {
        let e = |t: &str| parse_points(t, "p.csv").unwrap_err().to_string();
        assert_eq!(e("1,2\n3\n"), "p.csv: row 2 has 1 columns but row 1 has 2");
        assert_eq!(
            e("a,b\n1,2\n\n# c\n3,4,5\n"),
            "p.csv: row 5 has 3 columns but row 1 has 2"
        );
        assert_eq!(
            e("1,2\n3,nan\n"),
            "p.csv: row 2, column 2: `nan` is not finite (NaN)"
        );
        assert_eq!(
            e("1,inf\n"),
            "p.csv: row 1, column 2: `inf` is not finite (inf)"
        );
        assert_eq!(e("1,,2\n"), "p.csv: row 1, column 2: empty cell");
        assert_eq!(e(""), "p.csv: no data rows");
        assert_eq!(e("f1,f2\n\n"), "p.csv: no data rows");
    }

    #[test]
    fn byte_order_marks_quotes_and_other_separators() {
        let set = parse_points("\u{feff}f1,f2\n0,1\n", "bom.csv").unwrap();
        assert_eq!(
            set.header.as_deref(),
            Some(&["f1".to_string(), "f2".to_string()][..])
        );
        let set = parse_points("\u{feff}0.5,1\n", "bom.csv").unwrap();
        assert_eq!(set.values, vec![0.5, 1.0]);
        let set = parse_points("\"f,1\",\"f\"\"2\"\n\"0\", 1\n", "q.csv").unwrap();
        assert_eq!(
            set.header.unwrap(),
            vec!["f,1".to_string(), "f\"2".to_string()]
        );
        assert_eq!(set.values, vec![0.0, 1.0]);
        let e = |t: &str| parse_points(t, "p.csv").unwrap_err().to_string();
        assert!(e("0;1\n").contains("row 1, column 1: the row is separated by `;`"));
        assert!(e("0\t1\n2\t3\n").contains("separated by tabs"));
        assert!(e("f1;f2\n0;1\n").contains(
            "row 2, column 1: `0;1` is not a number (loft reads comma-separated values)"
        ));
        assert_eq!(
            e("\"0,1\n"),
            "p.csv: row 1, column 1: a quoted cell is not closed on its line"
        );
    }

    #[test]
    fn control_characters_from_the_file_are_escaped_in_messages() {
        let e = parse_points("0,1\n1,\u{1b}[31mred\u{0}\n", "p.csv")
            .unwrap_err()
            .to_string();
        assert!(!e.chars().any(|c| c.is_control()), "{e:?}");
        assert!(e.contains("\\u{1b}[31mred\\0"), "{e}");
    }

    #[test]
    fn missing_file_is_a_read_error() {
        let e = read_points("/nonexistent/loft/points.csv").unwrap_err();
        assert!(matches!(e, HarnessError::Read { .. }));
        assert!(crate::error_chain(&e).starts_with("/nonexistent/loft/points.csv: cannot read: "));
    }
}
