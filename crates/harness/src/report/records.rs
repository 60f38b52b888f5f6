//! CSV and JSON-lines helpers shared by the experiment reports.

/// A number in a CSV cell: shortest round-trip decimal, `inf` for `+∞`
/// ("never"), an empty cell for NaN (undefined).
pub fn csv_number(v: f64) -> String {
    if v.is_nan() {
        String::new()
    } else if v == f64::INFINITY {
        "inf".into()
    } else if v == f64::NEG_INFINITY {
        "-inf".into()
    } else {
        shortest_decimal(v)
    }
}

/// The shortest decimal that reads back as exactly `v` (finite), in plain
/// notation, or in exponent notation (`1e300`, `2.5e-9`) where plain notation
/// would run to dozens of digits: for `|v| >= 1e21` or `0 < |v| < 1e-6`, the
/// thresholds of JavaScript's number formatting.
///
/// ```
/// use loft_harness::report::shortest_decimal;
/// assert_eq!(shortest_decimal(0.1), "0.1");
/// assert_eq!(shortest_decimal(1e300), "1e300");
/// assert_eq!(shortest_decimal(-2.5e-9), "-2.5e-9");
/// assert_eq!(shortest_decimal(123456.0), "123456");
/// for v in [1e300, 3.0e-200, 0.1 + 0.2, f64::MAX, f64::MIN_POSITIVE, 5e-324] {
///     assert_eq!(shortest_decimal(v).parse::<f64>().unwrap(), v);
/// }
/// ```
pub fn shortest_decimal(v: f64) -> String {
    let a = v.abs();
    if a != 0.0 && !(1e-6..1e21).contains(&a) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// A CSV cell for text: quoted if it holds a comma, a quote or a newline.
pub fn csv_text(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// A CSV document builder.
#[derive(Debug, Default, Clone)]
pub struct CsvWriter {
    text: String,
}

impl CsvWriter {
    /// A document with the given header.
    pub fn with_header(columns: &[&str]) -> Self {
        let mut w = Self::default();
        w.row(columns.iter().map(|c| csv_text(c)));
        w
    }

    /// Appends a row of already formatted cells.
    pub fn row(&mut self, cells: impl IntoIterator<Item = String>) {
        let cells: Vec<String> = cells.into_iter().collect();
        self.text.push_str(&cells.join(","));
        self.text.push('\n');
    }

    /// The document.
    pub fn finish(self) -> String {
        self.text
    }
}

/// A JSON number, or `null` for a non-finite value ("never" or undefined).
pub fn json_number(v: f64) -> serde_json::Value {
    serde_json::Number::from_f64(v)
        .map(serde_json::Value::Number)
        .unwrap_or(serde_json::Value::Null)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_are_escaped_and_numbers_round_trip() {
        assert_eq!(csv_text("a,b"), "\"a,b\"");
        assert_eq!(csv_text("say \"x\""), "\"say \"\"x\"\"\"");
        assert_eq!(csv_number(0.1 + 0.2).parse::<f64>().unwrap(), 0.1 + 0.2);
        assert_eq!(csv_number(f64::NAN), "");
        let mut w = CsvWriter::with_header(&["a", "b"]);
        w.row(["1".to_string(), csv_number(f64::INFINITY)]);
        assert_eq!(w.finish(), "a,b\n1,inf\n");
        assert_eq!(json_number(f64::INFINITY), serde_json::Value::Null);
    }
}
