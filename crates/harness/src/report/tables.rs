//! Markdown and LaTeX renderings of [`MetricComparison`] tables.

use crate::report::comparison::{Better, MetricComparison};
use crate::stats::{FriedmanTest, Summary};

/// A number as the tables print it: `never` for `+∞`, `–` for NaN, and a
/// precision that keeps three or four significant digits.
///
/// ```
/// use loft_harness::report::format_number;
/// assert_eq!(format_number(27.456), "27.46");
/// assert_eq!(format_number(f64::INFINITY), "never");
/// assert_eq!(format_number(0.000123), "1.23e-4");
/// assert_eq!(format_number(2.83e200), "2.83e200");
/// assert_eq!(format_number(-12_345_678.0), "-1.23e7");
/// ```
pub fn format_number(v: f64) -> String {
    if v.is_nan() {
        return "–".into();
    }
    if v == f64::INFINITY {
        return "never".into();
    }
    if v == f64::NEG_INFINITY {
        return "-inf".into();
    }
    let a = v.abs();
    if a == 0.0 {
        "0".into()
    } else if a >= 1e7 {
        let s = format!("{v:.2e}");
        s.replace("e0", "e")
    } else if a >= 1000.0 {
        format!("{v:.0}")
    } else if a >= 100.0 {
        format!("{v:.1}")
    } else if a >= 1.0 {
        format!("{v:.2}")
    } else if a >= 0.01 {
        format!("{v:.3}")
    } else {
        let s = format!("{v:.2e}");
        s.replace("e-0", "e-").replace("e0", "e")
    }
}

/// `median [IQR]`, with the count of "never" if some runs never got there.
pub fn median_iqr(s: &Summary) -> String {
    let iqr = if s.iqr.is_infinite() {
        "∞".to_string()
    } else {
        format_number(s.iqr)
    };
    let mut text = format!("{} [{}]", format_number(s.median), iqr);
    if s.median.is_infinite() {
        text = format!("never ({}/{})", s.infinite, s.n);
    } else if s.infinite > 0 {
        text.push_str(&format!(" ({}/{} never)", s.infinite, s.n));
    }
    text
}

fn direction_arrow(better: Better) -> &'static str {
    match better {
        Better::Lower => " ↓",
        Better::Higher => " ↑",
        Better::Neither => "",
    }
}

/// The main table: one row per metric, one column per algorithm, cells
/// `median [IQR]` with the best in bold and the mark of the test against the
/// reference (`+` better, `−` worse, `≈` no significant difference).
/// `labels` maps a metric name to a row label (e.g. with its unit).
pub fn markdown_table(comparisons: &[MetricComparison], labels: &dyn Fn(&str) -> String) -> String {
    let Some(first) = comparisons.first() else {
        return String::new();
    };
    let algorithms: Vec<&str> = first.entries.iter().map(|e| e.algorithm.as_str()).collect();
    let mut out = format!("| metric | {} |\n", algorithms.join(" | "));
    out.push_str(&format!("|---|{}\n", "---|".repeat(algorithms.len())));
    for c in comparisons {
        let mut row = format!("| {}{} |", labels(&c.metric), direction_arrow(c.better));
        for name in &algorithms {
            let cell = match c.entries.iter().find(|e| e.algorithm == *name) {
                None => "–".to_string(),
                Some(e) => {
                    let mut cell = median_iqr(&e.summary);
                    if e.best {
                        cell = format!("**{cell}**");
                    }
                    if let Some(mark) = e.versus_reference.and_then(|p| p.mark) {
                        cell.push(' ');
                        cell.push_str(mark.symbol());
                    }
                    cell
                }
            };
            row.push_str(&format!(" {cell} |"));
        }
        out.push_str(&row);
        out.push('\n');
    }
    out
}

/// The pairwise table: for every metric and every algorithm other than the
/// reference, the Holm-adjusted p-value and A12 with its magnitude.
pub fn markdown_pairwise(
    comparisons: &[MetricComparison],
    labels: &dyn Fn(&str) -> String,
) -> String {
    let Some(first) = comparisons.first() else {
        return String::new();
    };
    let others: Vec<&str> = first
        .entries
        .iter()
        .filter(|e| e.algorithm != first.reference)
        .map(|e| e.algorithm.as_str())
        .collect();
    if others.is_empty() {
        return String::new();
    }
    let mut out = format!(
        "| metric | {} |\n|---|{}\n",
        others
            .iter()
            .map(|a| format!("{a} vs {}", first.reference))
            .collect::<Vec<_>>()
            .join(" | "),
        "---|".repeat(others.len())
    );
    for c in comparisons {
        let mut row = format!("| {} |", labels(&c.metric));
        for name in &others {
            let cell = c
                .entries
                .iter()
                .find(|e| e.algorithm == *name)
                .and_then(|e| e.versus_reference)
                .map(|p| {
                    format!(
                        "p {} · A12 {:.2} ({})",
                        format_p(p.p_holm),
                        p.a12,
                        p.magnitude.label()
                    )
                })
                .unwrap_or_else(|| "–".into());
            row.push_str(&format!(" {cell} |"));
        }
        out.push_str(&row);
        out.push('\n');
    }
    out
}

/// A p-value with 2 significant digits, `< 1e-4` below that.
pub fn format_p(p: f64) -> String {
    if p.is_nan() {
        "–".into()
    } else if p < 1e-4 {
        "<1e-4".into()
    } else if p < 0.01 {
        format!("{p:.4}")
    } else {
        format!("{p:.2}")
    }
}

/// The cells after the label of a Friedman table row: statistic (with
/// `decimals` decimals), degrees of freedom, p-value and the mean ranks.
pub(crate) fn friedman_cells(test: &FriedmanTest, decimals: usize) -> String {
    format!(
        "{:.decimals$} | {} | {} | {}",
        test.statistic,
        test.degrees_of_freedom,
        format_p(test.p_value),
        test.mean_ranks
            .iter()
            .map(|r| format!("{r:.2}"))
            .collect::<Vec<_>>()
            .join(" / ")
    )
}

fn latex_escape(text: &str) -> String {
    text.replace('\\', "\\textbackslash{}")
        .replace('_', "\\_")
        .replace('%', "\\%")
        .replace('&', "\\&")
        .replace('#', "\\#")
}

/// The main table as a LaTeX `tabular` (booktabs), same content as
/// [`markdown_table`].
pub fn latex_table(comparisons: &[MetricComparison], labels: &dyn Fn(&str) -> String) -> String {
    let Some(first) = comparisons.first() else {
        return String::new();
    };
    let algorithms: Vec<&str> = first.entries.iter().map(|e| e.algorithm.as_str()).collect();
    let mut out = String::from("% Generated by loft; needs \\usepackage{booktabs}.\n");
    out.push_str(&format!(
        "\\begin{{tabular}}{{l{}}}\n\\toprule\n",
        "r".repeat(algorithms.len())
    ));
    out.push_str(&format!(
        "Metric & {} \\\\\n\\midrule\n",
        algorithms
            .iter()
            .map(|a| latex_escape(a))
            .collect::<Vec<_>>()
            .join(" & ")
    ));
    for c in comparisons {
        let arrow = match c.better {
            Better::Lower => " $\\downarrow$",
            Better::Higher => " $\\uparrow$",
            Better::Neither => "",
        };
        let mut row = format!("{}{}", latex_escape(&labels(&c.metric)), arrow);
        for name in &algorithms {
            let cell = match c.entries.iter().find(|e| e.algorithm == *name) {
                None => "--".to_string(),
                Some(e) => {
                    let mut cell = latex_escape(&median_iqr(&e.summary));
                    if e.best {
                        cell = format!("\\textbf{{{cell}}}");
                    }
                    match e.versus_reference.and_then(|p| p.mark) {
                        Some(crate::report::Mark::Better) => cell.push_str("$^{+}$"),
                        Some(crate::report::Mark::Worse) => cell.push_str("$^{-}$"),
                        Some(crate::report::Mark::Same) => cell.push_str("$^{\\approx}$"),
                        None => {}
                    }
                    cell
                }
            };
            row.push_str(&format!(" & {cell}"));
        }
        out.push_str(&row);
        out.push_str(" \\\\\n");
    }
    out.push_str("\\bottomrule\n\\end{tabular}\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::compare_metric;

    #[test]
    fn tables_show_bold_best_marks_and_never() {
        let samples = vec![
            (
                "hmpio".to_string(),
                (0..10).map(f64::from).collect::<Vec<_>>(),
            ),
            (
                "mpio".to_string(),
                (0..10).map(|v| f64::from(v) + 50.0).collect(),
            ),
            ("nsga2".to_string(), vec![f64::INFINITY; 10]),
        ];
        let c = compare_metric("all_passed", Better::Lower, &samples, "hmpio").unwrap();
        let label = |m: &str| format!("{m} (s)");
        let md = markdown_table(std::slice::from_ref(&c), &label);
        let lines: Vec<&str> = md.lines().collect();
        assert_eq!(lines[0], "| metric | hmpio | mpio | nsga2 |");
        assert_eq!(lines[1], "|---|---|---|---|");
        assert_eq!(
            lines[2],
            "| all_passed (s) ↓ | **4.50 [4.50]** | 54.50 [4.50] − | never (10/10) − |"
        );
        let pw = markdown_pairwise(std::slice::from_ref(&c), &label);
        assert!(
            pw.contains("mpio vs hmpio") && pw.contains("A12 1.00 (large)"),
            "{pw}"
        );
        let tex = latex_table(std::slice::from_ref(&c), &label);
        assert!(tex.contains("\\textbf{4.50 [4.50]}") && tex.contains("all\\_passed"));
        assert!(tex.contains("\\begin{tabular}{lrrr}"));
    }

    #[test]
    fn number_formats() {
        assert_eq!(format_number(0.0), "0");
        assert_eq!(format_number(1234.5), "1234");
        assert_eq!(format_number(123.45), "123.5");
        assert_eq!(format_number(0.5), "0.500");
        assert_eq!(format_number(f64::NAN), "–");
        assert_eq!(format_p(0.0001), "0.0001");
        assert_eq!(format_p(0.00001), "<1e-4");
        assert_eq!(format_p(0.2345), "0.23");
    }
}
