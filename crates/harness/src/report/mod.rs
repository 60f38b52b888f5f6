//! Reports: comparison tables (Markdown, LaTeX), run tables (CSV, JSON lines).
mod comparison;
mod tables;

pub use comparison::{
    compare_metric, AlgorithmEntry, Better, Mark, MetricComparison, Pairwise, ALPHA,
};
pub use tables::{
    format_number, format_p, latex_table, markdown_pairwise, markdown_table, median_iqr,
};
mod records;
pub use records::{csv_number, csv_text, json_number, shortest_decimal, CsvWriter};
mod flight_metrics;
mod flocking_report;
pub use flight_metrics::{
    label as metric_label, reading as metric_reading, statistic_value, MetricReading, Missing,
    PaperValue, PAPER_FIGURES, READINGS,
};
pub use flocking_report::{
    flight_collided, flight_succeeded, flocking_comparisons, flocking_runs_csv, paper_table,
    terminal_summary, write_flight_figures, write_flocking_report, KEY_METRICS,
};
mod snapshot_report;
pub use snapshot_report::{snapshot_comparisons, write_snapshot_report};
mod generic_report;
pub use generic_report::{generic_comparisons, generic_runs_csv, write_generic_report};
