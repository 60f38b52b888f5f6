//! Numbers as loft writes them in CSV and text.

/// The shortest decimal that reads back as exactly `v`, in plain notation, or
/// in exponent notation (`1e300`, `2.5e-9`) where plain notation would run to
/// dozens of digits: for `|v| >= 1e21` or `0 < |v| < 1e-6`, the thresholds
/// of JavaScript's number formatting. `NaN`, `inf` and `-inf` as Rust prints
/// them.
///
/// ```
/// use loft_core::shortest_decimal;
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
    if a.is_finite() && a != 0.0 && !(1e-6..1e21).contains(&a) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}
