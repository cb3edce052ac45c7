//! SVG plots with plotters' SVG backend (text is written as SVG `<text>`, so no font
//! library is needed).

use std::path::Path;

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::ReportError;

/// A named data series.
pub struct Series {
    /// Legend label.
    pub label: String,
    /// `(x, y)` points.
    pub points: Vec<(f64, f64)>,
}

/// Draws the legend at `position` and writes the file: the last step of every plot.
fn finish<'a, CT: CoordTranslate>(
    mut chart: ChartContext<'a, SVGBackend<'a>, CT>,
    root: &DrawingArea<SVGBackend<'a>, plotters::coord::Shift>,
    position: SeriesLabelPosition,
    path: &Path,
) -> Result<(), ReportError> {
    chart
        .configure_series_labels()
        .label_font(("sans-serif", 15))
        .position(position)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(|e| plot_error(path, e))?;
    root.present().map_err(|e| plot_error(path, e))
}

fn plot_error(path: &Path, e: impl std::fmt::Display) -> ReportError {
    ReportError::Plot {
        file: path.display().to_string(),
        message: e.to_string(),
    }
}

const SIZE: (u32, u32) = (900, 540);

fn colour(i: usize) -> RGBColor {
    const COLOURS: [RGBColor; 10] = [
        RGBColor(31, 119, 180),
        RGBColor(255, 127, 14),
        RGBColor(44, 160, 44),
        RGBColor(214, 39, 40),
        RGBColor(148, 103, 189),
        RGBColor(140, 86, 75),
        RGBColor(227, 119, 194),
        RGBColor(127, 127, 127),
        RGBColor(188, 189, 34),
        RGBColor(23, 190, 207),
    ];
    COLOURS[i % COLOURS.len()]
}

/// A log–log line chart. The y axis starts at the decade of the smallest positive value,
/// but not below `floor`; smaller values (and zeros) are drawn on the bottom edge.
pub fn log_log(
    path: &Path,
    title: &str,
    x_desc: &str,
    y_desc: &str,
    floor: f64,
    series: &[Series],
) -> Result<(), ReportError> {
    let all = || series.iter().flat_map(|s| s.points.iter());
    // The lowest decade at or below the smallest positive value (but not below `floor`).
    let lowest = all()
        .map(|p| p.1)
        .filter(|&y| y > 0.0)
        .fold(f64::INFINITY, f64::min);
    let floor = if lowest.is_finite() {
        10f64.powf(lowest.log10().floor()).max(floor)
    } else {
        floor
    };
    let x_max = all().map(|p| p.0).fold(1.0f64, f64::max);
    let y_max = all().map(|p| p.1).fold(floor * 10.0, f64::max) * 10.0;
    let root = SVGBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE).map_err(|e| plot_error(path, e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(75)
        .build_cartesian_2d((1.0f64..x_max).log_scale(), (floor..y_max).log_scale())
        .map_err(|e| plot_error(path, e))?;
    chart
        .configure_mesh()
        .axis_desc_style(("sans-serif", 17))
        .label_style(("sans-serif", 15))
        .x_desc(x_desc)
        .y_desc(y_desc)
        .x_label_formatter(&|x| format!("{x:.0e}"))
        .y_label_formatter(&|y| format!("{y:.0e}"))
        .draw()
        .map_err(|e| plot_error(path, e))?;
    for (i, s) in series.iter().enumerate() {
        let c = colour(i / 2);
        // Even series solid, odd series (the renormalised twins) dashed by thinner stroke.
        let style = if i % 2 == 0 {
            c.stroke_width(2)
        } else {
            c.stroke_width(1)
        };
        let pts: Vec<(f64, f64)> = s.points.iter().map(|&(x, y)| (x, y.max(floor))).collect();
        chart
            .draw_series(LineSeries::new(pts.clone(), style))
            .map_err(|e| plot_error(path, e))?
            .label(s.label.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
        if i % 2 == 1 {
            chart
                .draw_series(pts.iter().map(|&p| Circle::new(p, 3, c.filled())))
                .map_err(|e| plot_error(path, e))?;
        }
    }
    finish(chart, &root, SeriesLabelPosition::UpperLeft, path)
}

/// A grouped bar chart: one group per category, one bar per series (`values[c]` of each).
pub fn grouped_bars(
    path: &Path,
    title: &str,
    y_desc: &str,
    categories: &[String],
    series: &[(String, Vec<f64>)],
) -> Result<(), ReportError> {
    let n = categories.len().max(1);
    let y_max = series
        .iter()
        .flat_map(|s| s.1.iter().copied())
        .fold(0.0f64, f64::max)
        .max(1e-12)
        * 1.15;
    let root = SVGBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE).map_err(|e| plot_error(path, e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(75)
        .build_cartesian_2d(0.0f64..n as f64, 0.0f64..y_max)
        .map_err(|e| plot_error(path, e))?;
    chart
        .configure_mesh()
        .axis_desc_style(("sans-serif", 17))
        .label_style(("sans-serif", 15))
        .disable_x_mesh()
        .y_desc(y_desc)
        .x_label_formatter(&|_| String::new())
        .draw()
        .map_err(|e| plot_error(path, e))?;
    // Category names under the middle of each group, in pixels of the whole picture.
    let style =
        TextStyle::from(("sans-serif", 15).into_font()).pos(Pos::new(HPos::Center, VPos::Top));
    for (c, name) in categories.iter().enumerate() {
        let (x, y) = chart.backend_coord(&(c as f64 + 0.5, 0.0));
        root.draw(&Text::new(name.clone(), (x, y + 8), style.clone()))
            .map_err(|e| plot_error(path, e))?;
    }
    let width = 0.8 / series.len().max(1) as f64;
    for (s, (label, values)) in series.iter().enumerate() {
        let c = colour(s);
        chart
            .draw_series(values.iter().enumerate().map(|(k, &v)| {
                let x0 = k as f64 + 0.1 + s as f64 * width;
                Rectangle::new([(x0, 0.0), (x0 + width * 0.9, v)], c.filled())
            }))
            .map_err(|e| plot_error(path, e))?
            .label(label.clone())
            .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 12, y + 5)], c.filled()));
    }
    finish(chart, &root, SeriesLabelPosition::UpperRight, path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn svg_plots_contain_their_text() {
        let dir = std::env::temp_dir().join(format!("xtask-plots-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let line = dir.join("line.svg");
        let s = Series {
            label: "dq series".into(),
            points: vec![(1.0, 1e-16), (10.0, 1e-15), (100.0, 0.0)],
        };
        log_log(&line, "Drift title", "N", "error", 1e-18, &[s]).unwrap();
        let text = std::fs::read_to_string(&line).unwrap();
        assert!(text.contains("<svg") && text.contains("<text"));
        assert!(text.contains("Drift title") && text.contains("dq series"));
        let bars = dir.join("bars.svg");
        grouped_bars(
            &bars,
            "Bars title",
            "ns",
            &["compose".into(), "point".into()],
            &[
                ("dq".into(), vec![1.0, 2.0]),
                ("matrix4".into(), vec![3.0, 4.0]),
            ],
        )
        .unwrap();
        let text = std::fs::read_to_string(&bars).unwrap();
        assert!(
            text.contains("Bars title") && text.contains("compose") && text.contains("matrix4")
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
