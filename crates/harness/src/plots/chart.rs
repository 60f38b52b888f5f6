//! Figure primitives over plotters' SVG backend: panels of line charts,
//! scatter plots, box plots and top-down trajectory maps, rendered to an SVG
//! string (the caller writes it into the output folder).
//!
//! plotters is built without font features: its SVG backend writes labels
//! as `<text>` elements and only *estimates* their size for the layout, so
//! no font file is needed and the viewer's `sans-serif` font draws them.

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::error::{HarnessError, Result};
use crate::plots::style::FONT;

/// One line (or point cloud) of a panel.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend label.
    pub label: String,
    /// Points `(x, y)`; non-finite ones are skipped.
    pub points: Vec<(f64, f64)>,
    /// Colour.
    pub color: RGBColor,
}

/// A panel of line or scatter series with axes.
#[derive(Debug, Clone, Default)]
pub struct Panel {
    /// Panel caption.
    pub title: String,
    /// X-axis label.
    pub x_label: String,
    /// Y-axis label.
    pub y_label: String,
    /// The series.
    pub series: Vec<Series>,
    /// Draw points instead of lines.
    pub scatter: bool,
    /// Show a legend.
    pub legend: bool,
}

/// A box of a box-plot panel.
#[derive(Debug, Clone)]
pub struct BoxGroup {
    /// Label under the box.
    pub label: String,
    /// The sample (non-finite values are counted in the label, not drawn).
    pub values: Vec<f64>,
    /// Colour.
    pub color: RGBColor,
}

/// A panel of box plots (Tukey: box = quartiles, whiskers = most extreme
/// values within 1.5 IQR, points beyond drawn individually).
#[derive(Debug, Clone, Default)]
pub struct BoxPanel {
    /// Panel caption.
    pub title: String,
    /// Y-axis label.
    pub y_label: String,
    /// The boxes, left to right.
    pub groups: Vec<BoxGroup>,
}

/// A circle in data coordinates (obstacle, envelope).
#[derive(Debug, Clone, Copy)]
pub struct Disc {
    /// Centre x.
    pub x: f64,
    /// Centre y.
    pub y: f64,
    /// Radius.
    pub radius: f64,
    /// Filled (obstacle) or outline only (envelope).
    pub filled: bool,
}

/// A top-down map: discs (obstacles and their envelopes) and paths.
#[derive(Debug, Clone, Default)]
pub struct MapPanel {
    /// Panel caption.
    pub title: String,
    /// Obstacles and envelopes.
    pub discs: Vec<Disc>,
    /// One path per UAV.
    pub paths: Vec<Series>,
}

/// Anything a figure can hold.
#[derive(Debug, Clone)]
pub enum Figure {
    /// Line or scatter panels.
    Lines(Vec<Panel>),
    /// Box-plot panels.
    Boxes(Vec<BoxPanel>),
    /// Map panels.
    Maps(Vec<MapPanel>),
}

fn draw_error(what: &str, e: impl std::fmt::Display) -> HarnessError {
    HarnessError::Output {
        path: what.to_string(),
        source: format!("drawing failed: {e}").into(),
    }
}

/// A range `[lo, hi]` covering the finite values with 5 % padding; `[v-1, v+1]`
/// for a single value, `[0, 1]` for none.
pub fn padded_range(values: impl IntoIterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.into_iter().filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo <= 1e-12 * lo.abs().max(1.0) {
        return (lo - 1.0, hi + 1.0);
    }
    let pad = 0.05 * (hi - lo);
    (lo - pad, hi + pad)
}

/// Tick labels with a precision suited to the axis span: integers above 100,
/// one decimal above 1, otherwise up to three significant decimals.
fn tick_label(span: f64) -> impl Fn(&f64) -> String {
    move |v: &f64| {
        if span >= 100.0 {
            format!("{v:.0}")
        } else if span >= 1.0 {
            format!("{v:.1}")
        } else if span >= 0.01 {
            format!("{v:.3}")
        } else {
            format!("{v:.2e}")
        }
    }
}

/// Renders a figure of `panels` laid out in `columns` columns to an SVG string.
/// `name` appears in error messages.
///
/// # Errors
/// [`HarnessError::Output`] if plotters fails.
pub fn render(name: &str, title: &str, figure: &Figure, columns: usize) -> Result<String> {
    let count = match figure {
        Figure::Lines(p) => p.len(),
        Figure::Boxes(p) => p.len(),
        Figure::Maps(p) => p.len(),
    }
    .max(1);
    let columns = columns.clamp(1, count);
    let rows = count.div_ceil(columns);
    let (panel_w, panel_h) = match figure {
        Figure::Maps(_) => (520u32, 360u32),
        _ => (480u32, 320u32),
    };
    let size = (panel_w * columns as u32, panel_h * rows as u32 + 40);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| draw_error(name, e))?;
        let root = root
            .titled(title, (FONT, 22))
            .map_err(|e| draw_error(name, e))?;
        let areas = root.split_evenly((rows, columns));
        match figure {
            Figure::Lines(panels) => {
                for (area, panel) in areas.iter().zip(panels) {
                    draw_line_panel(area, panel).map_err(|e| draw_error(name, e))?;
                }
            }
            Figure::Boxes(panels) => {
                for (area, panel) in areas.iter().zip(panels) {
                    draw_box_panel(area, panel).map_err(|e| draw_error(name, e))?;
                }
            }
            Figure::Maps(panels) => {
                for (area, panel) in areas.iter().zip(panels) {
                    draw_map_panel(area, panel).map_err(|e| draw_error(name, e))?;
                }
            }
        }
        root.present().map_err(|e| draw_error(name, e))?;
    }
    Ok(svg)
}

type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;
type DrawResult = std::result::Result<(), Box<dyn std::error::Error>>;

fn draw_line_panel(area: &Area<'_>, panel: &Panel) -> DrawResult {
    let xs = panel
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.0));
    let ys = panel
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1));
    let (x0, x1) = padded_range(xs);
    let (y0, y1) = padded_range(ys);
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, (FONT, 16))
        .margin(8)
        .x_label_area_size(40)
        .y_label_area_size(72)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    let (x_format, y_format) = (tick_label(x1 - x0), tick_label(y1 - y0));
    chart
        .configure_mesh()
        .x_desc(panel.x_label.as_str())
        .y_desc(panel.y_label.as_str())
        .x_labels(7)
        .y_labels(8)
        .x_label_formatter(&x_format)
        .y_label_formatter(&y_format)
        .label_style((FONT, 12))
        .light_line_style(WHITE.mix(0.0))
        .draw()?;
    for s in &panel.series {
        let color = s.color;
        let points: Vec<(f64, f64)> = s
            .points
            .iter()
            .copied()
            .filter(|p| p.0.is_finite() && p.1.is_finite())
            .collect();
        let drawn = if panel.scatter {
            chart.draw_series(
                points
                    .iter()
                    .map(move |&p| Circle::new(p, 3, color.filled())),
            )?
        } else {
            chart.draw_series(LineSeries::new(points, color.stroke_width(2)))?
        };
        if panel.legend {
            drawn.label(s.label.as_str()).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2))
            });
        }
    }
    if panel.legend && !panel.series.is_empty() {
        chart
            .configure_series_labels()
            .label_font((FONT, 12))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()?;
    }
    Ok(())
}

/// Tukey box statistics of the finite values: (q1, median, q3, low whisker,
/// high whisker, outliers).
fn box_statistics(values: &[f64]) -> Option<(f64, f64, f64, f64, f64, Vec<f64>)> {
    let mut v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    let q = |p| crate::stats::quantile_sorted(&v, p);
    let (q1, median, q3) = (q(0.25), q(0.5), q(0.75));
    let fence = 1.5 * (q3 - q1);
    let low = v.iter().copied().find(|&x| x >= q1 - fence).unwrap_or(q1);
    let high = v
        .iter()
        .rev()
        .copied()
        .find(|&x| x <= q3 + fence)
        .unwrap_or(q3);
    let outliers = v.iter().copied().filter(|&x| x < low || x > high).collect();
    Some((q1, median, q3, low, high, outliers))
}

fn draw_box_panel(area: &Area<'_>, panel: &BoxPanel) -> DrawResult {
    let n = panel.groups.len().max(1);
    let (y0, y1) = padded_range(panel.groups.iter().flat_map(|g| g.values.iter().copied()));
    let labels: Vec<String> = panel
        .groups
        .iter()
        .map(|g| {
            let never = g.values.iter().filter(|v| !v.is_finite()).count();
            if never > 0 {
                format!("{} ({} never)", g.label, never)
            } else {
                g.label.clone()
            }
        })
        .collect();
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, (FONT, 16))
        .margin(8)
        .x_label_area_size(40)
        .y_label_area_size(72)
        .build_cartesian_2d(-0.5f64..(n as f64 - 0.5), y0..y1)?;
    let y_format = tick_label(y1 - y0);
    chart
        .configure_mesh()
        .y_desc(panel.y_label.as_str())
        .y_label_formatter(&y_format)
        .x_labels(n)
        .x_label_formatter(&|x| {
            let k = x.round();
            if (x - k).abs() < 1e-6 && k >= 0.0 && (k as usize) < labels.len() {
                labels[k as usize].clone()
            } else {
                String::new()
            }
        })
        .label_style((FONT, 12))
        .light_line_style(WHITE.mix(0.0))
        .draw()?;
    for (k, g) in panel.groups.iter().enumerate() {
        let Some((q1, median, q3, low, high, outliers)) = box_statistics(&g.values) else {
            continue;
        };
        let c = k as f64;
        let color = g.color;
        chart.draw_series(std::iter::once(Rectangle::new(
            [(c - 0.3, q1), (c + 0.3, q3)],
            color.mix(0.25).filled(),
        )))?;
        chart.draw_series(std::iter::once(Rectangle::new(
            [(c - 0.3, q1), (c + 0.3, q3)],
            color.stroke_width(2),
        )))?;
        for segment in [
            vec![(c - 0.3, median), (c + 0.3, median)],
            vec![(c, q3), (c, high)],
            vec![(c, q1), (c, low)],
            vec![(c - 0.15, high), (c + 0.15, high)],
            vec![(c - 0.15, low), (c + 0.15, low)],
        ] {
            chart.draw_series(std::iter::once(PathElement::new(
                segment,
                color.stroke_width(2),
            )))?;
        }
        chart.draw_series(
            outliers
                .into_iter()
                .map(move |y| Circle::new((c, y), 3, color.stroke_width(1))),
        )?;
    }
    Ok(())
}

fn circle_outline(d: &Disc) -> Vec<(f64, f64)> {
    (0..=72)
        .map(|k| {
            let a = k as f64 / 72.0 * std::f64::consts::TAU;
            (d.x + d.radius * a.cos(), d.y + d.radius * a.sin())
        })
        .collect()
}

fn draw_map_panel(area: &Area<'_>, panel: &MapPanel) -> DrawResult {
    let xs = panel
        .paths
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.0))
        .chain(
            panel
                .discs
                .iter()
                .flat_map(|d| [d.x - d.radius, d.x + d.radius]),
        );
    let ys = panel
        .paths
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .chain(
            panel
                .discs
                .iter()
                .flat_map(|d| [d.y - d.radius, d.y + d.radius]),
        );
    let (mut x0, mut x1) = padded_range(xs);
    let (mut y0, mut y1) = padded_range(ys);
    // Equal scale on both axes so that circles look round: widen the
    // narrower range to the plot area's aspect ratio.
    let (w, h) = area.dim_in_pixel();
    let aspect = (w.saturating_sub(72)).max(1) as f64 / (h.saturating_sub(60)).max(1) as f64;
    let (dx, dy) = (x1 - x0, y1 - y0);
    if dx / dy > aspect {
        let grow = dx / aspect - dy;
        y0 -= grow / 2.0;
        y1 += grow / 2.0;
    } else {
        let grow = dy * aspect - dx;
        x0 -= grow / 2.0;
        x1 += grow / 2.0;
    }
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, (FONT, 16))
        .margin(8)
        .x_label_area_size(34)
        .y_label_area_size(52)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    let (x_format, y_format) = (tick_label(x1 - x0), tick_label(y1 - y0));
    chart
        .configure_mesh()
        .x_desc("x (m)")
        .y_desc("y (m)")
        .x_label_formatter(&x_format)
        .y_label_formatter(&y_format)
        .label_style((FONT, 12))
        .light_line_style(WHITE.mix(0.0))
        .draw()?;
    for d in &panel.discs {
        let outline = circle_outline(d);
        if d.filled {
            chart.draw_series(std::iter::once(Polygon::new(
                outline,
                BLACK.mix(0.6).filled(),
            )))?;
        } else {
            chart.draw_series(std::iter::once(PathElement::new(outline, BLACK.mix(0.5))))?;
        }
    }
    for s in &panel.paths {
        let color = s.color;
        chart
            .draw_series(LineSeries::new(
                s.points.iter().copied(),
                color.stroke_width(2),
            ))?
            .label(s.label.as_str())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2))
            });
    }
    if !panel.paths.is_empty() {
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .label_font((FONT, 11))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()?;
    }
    Ok(())
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// Parses `xml` with a real XML parser (roxmltree) and returns the
    /// element names in document order.
    pub(crate) fn check_well_formed(xml: &str) -> std::result::Result<Vec<String>, String> {
        let doc = roxmltree::Document::parse(xml).map_err(|e| e.to_string())?;
        Ok(doc
            .descendants()
            .filter(|n| n.is_element())
            .map(|n| n.tag_name().name().to_string())
            .collect())
    }

    #[test]
    fn every_figure_kind_renders_well_formed_svg_with_its_labels() {
        let series = |label: &str, k: usize| Series {
            label: label.into(),
            points: (0..20).map(|i| (i as f64, (i * k) as f64)).collect(),
            color: RGBColor(10, 20, 30),
        };
        let lines = Figure::Lines(vec![Panel {
            title: "speeds".into(),
            x_label: "t (s)".into(),
            y_label: "V (m/s)".into(),
            series: vec![series("uav 1", 1), series("uav 2", 2)],
            scatter: false,
            legend: true,
        }]);
        let svg = render("lines", "Figure title", &lines, 2).unwrap();
        let names = check_well_formed(&svg).unwrap();
        assert!(names.iter().any(|n| n == "polyline"));
        for text in [
            "Figure title",
            "speeds",
            "t (s)",
            "V (m/s)",
            "uav 1",
            "uav 2",
        ] {
            assert!(svg.contains(text), "missing label {text}");
        }
        let boxes = Figure::Boxes(vec![BoxPanel {
            title: "passed".into(),
            y_label: "s".into(),
            groups: vec![
                BoxGroup {
                    label: "hmpio".into(),
                    values: vec![1.0, 2.0, 3.0, 10.0, f64::INFINITY],
                    color: RGBColor(1, 2, 3),
                },
                BoxGroup {
                    label: "nsga2".into(),
                    values: vec![2.0, 2.5],
                    color: RGBColor(1, 2, 3),
                },
            ],
        }]);
        let svg = render("boxes", "Boxes", &boxes, 1).unwrap();
        check_well_formed(&svg).unwrap();
        assert!(svg.contains("hmpio (1 never)") && svg.contains("nsga2"));
        let maps = Figure::Maps(vec![MapPanel {
            title: "hmpio".into(),
            discs: vec![
                Disc {
                    x: 120.0,
                    y: 120.0,
                    radius: 5.0,
                    filled: true,
                },
                Disc {
                    x: 120.0,
                    y: 120.0,
                    radius: 15.0,
                    filled: false,
                },
            ],
            paths: vec![series("uav 1", 1)],
        }]);
        let svg = render("maps", "Top-down", &maps, 1).unwrap();
        let names = check_well_formed(&svg).unwrap();
        assert!(names.iter().any(|n| n == "polygon"));
    }

    #[test]
    fn box_statistics_follow_tukey() {
        let (q1, m, q3, low, high, out) = box_statistics(&[1.0, 2.0, 3.0, 4.0, 100.0]).unwrap();
        assert_eq!((q1, m, q3), (2.0, 3.0, 4.0));
        assert_eq!((low, high), (1.0, 4.0));
        assert_eq!(out, vec![100.0]);
        assert!(box_statistics(&[f64::INFINITY]).is_none());
    }
}
