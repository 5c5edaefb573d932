//! PNG plots of a run, with the exact solution beside the computed one.

use std::path::Path;
use std::sync::Once;

use plotters::prelude::*;
use plotters::style::FontStyle;

use crate::case::History;
use crate::cases::tgv2d::TaylorGreen2d;

/// DejaVu Sans (its licence is beside it): plots render the same on every machine.
static FONT: &[u8] = include_bytes!("../assets/fonts/DejaVuSans.ttf");

fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        plotters::style::register_font("sans-serif", FontStyle::Normal, FONT)
            .unwrap_or_else(|_| panic!("the bundled font is valid"));
    });
}

/// max|v| against time with the exact U e^{bt} (log scale), and the L1 error of |v|.
pub fn tgv2d(path: &Path, history: &History, case: &TaylorGreen2d, scheme: &str) -> Result<(), String> {
    register_font();
    let (times, max_velocity) = (history.times(), history.column("max_velocity"));
    let (exact, l1) = (history.column("max_velocity_exact"), history.column("l1_velocity"));
    let fail = |e: &dyn std::fmt::Display| format!("cannot draw {}: {e}", path.display());
    let root = BitMapBackend::new(path, (1200, 500)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| fail(&e))?;
    let (left, right) = root.split_horizontally(600);
    let t_end = times.last().copied().unwrap_or(1.0).max(1e-12);
    let pairs = || max_velocity.iter().zip(&exact);
    let v_max = pairs().map(|(v, e)| v.max(*e)).fold(0.0, f64::max) * 1.1;
    let v_min = pairs().map(|(v, e)| v.min(*e)).fold(f64::INFINITY, f64::min) * 0.9;
    let computed: Vec<(f64, f64)> = times.iter().copied().zip(max_velocity.iter().copied()).collect();
    let errors: Vec<(f64, f64)> = times.iter().copied().zip(l1.iter().copied()).collect();
    let mut chart = ChartBuilder::on(&left)
        .caption(format!("tgv2d, {scheme}, nx = {}, Re = {}: max|v|", case.nx, case.re), ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..t_end, (v_min.max(1e-12)..v_max.max(1e-12)).log_scale())
        .map_err(|e| fail(&e))?;
    chart
        .configure_mesh()
        .x_desc("t")
        .y_desc("max |v|")
        .y_labels(10)
        .y_label_formatter(&|v| format!("{v:.2}"))
        .label_style(("sans-serif", 14))
        .draw()
        .map_err(|e| fail(&e))?;
    let exact: Vec<(f64, f64)> =
        (0..=200).map(|k| t_end * k as f64 / 200.0).map(|t| (t, case.u * (case.decay_rate() * t).exp())).collect();
    chart
        .draw_series(LineSeries::new(exact, BLACK.stroke_width(2)))
        .map_err(|e| fail(&e))?
        .label("exact U e^(bt)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK));
    chart
        .draw_series(LineSeries::new(computed.iter().copied(), RED.stroke_width(2)))
        .map_err(|e| fail(&e))?
        .label(scheme)
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED));
    chart.draw_series(computed.iter().map(|&p| Circle::new(p, 3, RED.filled()))).map_err(|e| fail(&e))?;
    chart
        .configure_series_labels()
        .background_style(WHITE)
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .draw()
        .map_err(|e| fail(&e))?;

    let l1_max = l1.iter().copied().fold(0.0, f64::max).max(1e-6) * 1.1;
    let mut chart = ChartBuilder::on(&right)
        .caption("L1 error of |v|", ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..t_end, 0.0..l1_max)
        .map_err(|e| fail(&e))?;
    chart
        .configure_mesh()
        .x_desc("t")
        .y_desc("mean | |v| - |v_exact| | / mean |v_exact|")
        .label_style(("sans-serif", 14))
        .draw()
        .map_err(|e| fail(&e))?;
    chart.draw_series(LineSeries::new(errors.iter().copied(), RED.stroke_width(2))).map_err(|e| fail(&e))?;
    chart.draw_series(errors.iter().map(|&p| Circle::new(p, 3, RED.filled()))).map_err(|e| fail(&e))?;
    root.present().map_err(|e| fail(&e))
}

/// E(k) on log-log axes, with the fitted slope, a reference slope and k_R marked.
pub fn spectrum(
    path: &Path,
    spectrum: &sph_runtime::analysis::spectrum::EnergySpectrum,
    fit: &sph_runtime::analysis::SlopeFit,
    reference_slope: f64,
    kernel_wavenumber: f64,
    title: &str,
) -> Result<(), String> {
    register_font();
    let fail = |e: &dyn std::fmt::Display| format!("cannot draw {}: {e}", path.display());
    let points: Vec<(f64, f64)> =
        spectrum.energy.iter().enumerate().skip(1).filter(|(_, e)| **e > 0.0).map(|(m, e)| (m as f64, *e)).collect();
    if points.is_empty() {
        return Err(format!("cannot draw {}: the spectrum is zero", path.display()));
    }
    let k_max = points.iter().map(|p| p.0).fold(1.0, f64::max).max(kernel_wavenumber) * 1.2;
    let (e_min, e_max) = points.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), p| (lo.min(p.1), hi.max(p.1)));
    let root = BitMapBackend::new(path, (800, 600)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| fail(&e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d((0.8..k_max).log_scale(), (e_min * 0.5..e_max * 2.0).log_scale())
        .map_err(|e| fail(&e))?;
    chart
        .configure_mesh()
        .x_desc("k / Δk")
        .y_desc("E(k)")
        .x_labels(8)
        .x_label_formatter(&|k| format!("{k:.0}"))
        .y_label_formatter(&|e| format!("{e:.0e}"))
        .label_style(("sans-serif", 14))
        .draw()
        .map_err(|e| fail(&e))?;
    chart
        .draw_series(LineSeries::new(points.clone(), BLUE.stroke_width(2)))
        .map_err(|e| fail(&e))?
        .label("E(k)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE));
    let k0 = points[0].0.max(1.0);
    let e0 = points[0].1;
    let reference: Vec<(f64, f64)> = [k0, k_max].iter().map(|&k| (k, e0 * (k / k0).powf(reference_slope))).collect();
    chart
        .draw_series(LineSeries::new(reference, BLACK.stroke_width(1)))
        .map_err(|e| fail(&e))?
        .label(format!("k^{reference_slope:.2}"))
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK));
    let fitted: Vec<(f64, f64)> =
        points.iter().filter(|p| p.0 >= 1.0).map(|p| (p.0, (fit.intercept + fit.slope * p.0.ln()).exp())).collect();
    chart
        .draw_series(LineSeries::new(fitted, RED.stroke_width(1)))
        .map_err(|e| fail(&e))?
        .label(format!("fit: slope {:.2}", fit.slope))
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED));
    chart
        .draw_series(LineSeries::new(
            vec![(kernel_wavenumber, e_min * 0.5), (kernel_wavenumber, e_max * 2.0)],
            GREEN.stroke_width(2),
        ))
        .map_err(|e| fail(&e))?
        .label("k_R = 2π / support")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], GREEN));
    chart
        .configure_series_labels()
        .background_style(WHITE)
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .draw()
        .map_err(|e| fail(&e))?;
    root.present().map_err(|e| fail(&e))
}

/// A scalar carried by particles, as coloured dots at (x, y) (blue low, red high; the
/// colours span the 1st to 99th percentile).
pub fn scalar_field(
    path: &Path,
    points: &[(f64, f64, f64)],
    xs: (f64, f64),
    ys: (f64, f64),
    title: &str,
) -> Result<(), String> {
    register_font();
    let fail = |e: &dyn std::fmt::Display| format!("cannot draw {}: {e}", path.display());
    let root = BitMapBackend::new(path, (760, 700)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| fail(&e))?;
    let caption = |lo: f64, hi: f64, min: f64, max: f64| {
        format!("{title}: {lo:.3} (blue) to {hi:.3} (red), of {min:.3} to {max:.3}")
    };
    draw_scalar_field(&root, points, xs, ys, (&caption, 18)).map_err(|e| fail(&e))?;
    root.present().map_err(|e| fail(&e))
}

/// One tile of [`scalar_fields`]: a caption and the particles' (x, y, value).
pub struct FieldTile {
    /// The caption (the colour range is added to it).
    pub title: String,
    /// The points.
    pub points: Vec<(f64, f64, f64)>,
}

/// Several fields of one box as tiles, `columns` to a row, each with its own colour range
/// (the 1st to 99th percentile, in the caption): the same flow computed by several models,
/// side by side.
pub fn scalar_fields(
    path: &Path,
    tiles: &[FieldTile],
    columns: usize,
    xs: (f64, f64),
    ys: (f64, f64),
) -> Result<(), String> {
    register_font();
    let fail = |e: &dyn std::fmt::Display| format!("cannot draw {}: {e}", path.display());
    let columns = columns.clamp(1, tiles.len().max(1));
    let rows = tiles.len().div_ceil(columns).max(1);
    let root = BitMapBackend::new(path, (460 * columns as u32, 450 * rows as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| fail(&e))?;
    for (area, tile) in root.split_evenly((rows, columns)).iter().zip(tiles) {
        let caption = |lo: f64, hi: f64, _: f64, _: f64| format!("{}: {lo:.1} to {hi:.1}", tile.title);
        draw_scalar_field(area, &tile.points, xs, ys, (&caption, 15)).map_err(|e| fail(&e))?;
    }
    root.present().map_err(|e| fail(&e))
}

/// The caption of a field from its colour range (1st and 99th percentile) and its extremes,
/// and the caption's size in points.
type Caption<'a> = (&'a dyn Fn(f64, f64, f64, f64) -> String, u32);

/// Draws [`scalar_field`]'s picture on `area`.
fn draw_scalar_field<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    points: &[(f64, f64, f64)],
    xs: (f64, f64),
    ys: (f64, f64),
    (caption, font): Caption,
) -> Result<(), String> {
    let fail = |e: &dyn std::fmt::Display| e.to_string();
    // The colours span the 1st to 99th percentile, so that a few extreme particles (at a
    // body's surface, say) do not wash out the rest; those beyond take the end colours.
    let mut sorted: Vec<f64> = points.iter().map(|p| p.2).filter(|v| v.is_finite()).collect();
    sorted.sort_by(f64::total_cmp);
    let percentile = |q: f64| sorted.get(((sorted.len().max(1) - 1) as f64 * q).round() as usize).copied();
    let (lo, hi) = (percentile(0.01).unwrap_or(0.0), percentile(0.99).unwrap_or(1.0));
    let (min, max) = (sorted.first().copied().unwrap_or(0.0), sorted.last().copied().unwrap_or(1.0));
    let span = if hi > lo { hi - lo } else { 1.0 };
    let (width, _) = area.dim_in_pixel();
    let mut chart = ChartBuilder::on(area)
        .caption(caption(lo, hi, min, max), ("sans-serif", font))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(xs.0..xs.1, ys.0..ys.1)
        .map_err(|e| fail(&e))?;
    chart.configure_mesh().x_desc("x").y_desc("y").label_style(("sans-serif", 14)).draw().map_err(|e| fail(&e))?;
    // A dot about the particles' spacing across, the spacing from the area the points cover.
    let finite: Vec<&(f64, f64, f64)> = points.iter().filter(|p| p.2.is_finite()).collect();
    let (x_lo, x_hi, y_lo, y_hi) =
        finite.iter().fold((f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY), |(a, b, c, d), p| {
            (a.min(p.0), b.max(p.0), c.min(p.1), d.max(p.1))
        });
    let spacing = ((x_hi - x_lo) * (y_hi - y_lo) / finite.len().max(1) as f64).sqrt();
    let pixels = (width as f64 - 120.0).max(100.0) * spacing / (xs.1 - xs.0).max(ys.1 - ys.0);
    let size = (0.5 * pixels).clamp(1.0, 6.0) as i32;
    chart
        .draw_series(points.iter().filter(|p| p.2.is_finite()).map(|&(x, y, v)| {
            let s = ((v - lo) / span).clamp(0.0, 1.0);
            Circle::new((x, y), size, HSLColor(0.66 * (1.0 - s), 0.9, 0.5).filled())
        }))
        .map_err(|e| fail(&e))?;
    Ok(())
}

/// One panel of [`curves`]: a title and labelled lines of (x, y) points.
pub struct Panel {
    /// The panel's caption.
    pub title: String,
    /// The lines, each a label and its points.
    pub lines: Vec<(String, Vec<(f64, f64)>)>,
}

/// Panels side by side, each with its lines in distinct colours and a legend; `y_desc` is
/// the y axis, t the x axis. Each panel has its own y range, fitted to its lines.
pub fn curves(path: &Path, panels: &[Panel], y_desc: &str) -> Result<(), String> {
    register_font();
    let fail = |e: &dyn std::fmt::Display| format!("cannot draw {}: {e}", path.display());
    let width = 700 * panels.len() as u32;
    let root = BitMapBackend::new(path, (width, 560)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| fail(&e))?;
    for (area, panel) in root.split_evenly((1, panels.len())).iter().zip(panels) {
        let points = panel.lines.iter().flat_map(|l| l.1.iter());
        let (x_max, y_min, y_max) = points
            .fold((0.0f64, f64::INFINITY, f64::NEG_INFINITY), |(x, lo, hi), p| (x.max(p.0), lo.min(p.1), hi.max(p.1)));
        if !y_min.is_finite() {
            return Err(format!("cannot draw {}: panel `{}` has no points", path.display(), panel.title));
        }
        let pad = 0.05 * (y_max - y_min).max(1e-12 * y_max.abs().max(1e-300));
        let mut chart = ChartBuilder::on(area)
            .caption(&panel.title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(80)
            .build_cartesian_2d(0.0..x_max.max(1e-12), (y_min - pad)..(y_max + pad))
            .map_err(|e| fail(&e))?;
        chart
            .configure_mesh()
            .x_desc("t")
            .y_desc(y_desc)
            .y_label_formatter(&|y| if y.abs() < 1e-2 && *y != 0.0 { format!("{y:.2e}") } else { format!("{y:.4}") })
            .label_style(("sans-serif", 14))
            .draw()
            .map_err(|e| fail(&e))?;
        for (k, (label, line)) in panel.lines.iter().enumerate() {
            let colour = Palette99::pick(k).to_rgba();
            let style = if label.starts_with("exact") { BLACK.stroke_width(2) } else { colour.stroke_width(2) };
            chart
                .draw_series(LineSeries::new(line.iter().copied(), style))
                .map_err(|e| fail(&e))?
                .label(label.as_str())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerLeft)
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .label_font(("sans-serif", 14))
            .draw()
            .map_err(|e| fail(&e))?;
    }
    root.present().map_err(|e| fail(&e))
}

/// How a [`Series`] is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mark {
    /// A line through the points.
    Line,
    /// A dot at each point.
    Dots,
    /// An open circle at each point (reference data).
    Circles,
}

/// A labelled set of points in a [`Chart`].
pub struct Series {
    /// The legend's label.
    pub label: String,
    /// The points.
    pub points: Vec<(f64, f64)>,
    /// How it is drawn.
    pub mark: Mark,
}

impl Series {
    /// A series drawn as `mark`.
    pub fn new(label: impl Into<String>, points: Vec<(f64, f64)>, mark: Mark) -> Self {
        Series { label: label.into(), points, mark }
    }
}

/// One panel of [`charts`]: a title, its axes and its series.
pub struct Chart {
    /// The caption.
    pub title: String,
    /// The x axis.
    pub x_label: String,
    /// The y axis.
    pub y_label: String,
    /// The series, in distinct colours: references (labels starting with `exact`, or drawn
    /// as circles) in black, then grey and dark colours, the computed ones in bright colours.
    pub series: Vec<Series>,
}

/// Panels side by side, each fitted to its points, with a legend: the figures of the cases.
pub fn charts(path: &Path, charts: &[Chart]) -> Result<(), String> {
    register_font();
    let fail = |e: &dyn std::fmt::Display| format!("cannot draw {}: {e}", path.display());
    let width = 640 * charts.len().max(1) as u32;
    let root = BitMapBackend::new(path, (width, 540)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| fail(&e))?;
    for (area, chart) in root.split_evenly((1, charts.len().max(1))).iter().zip(charts) {
        let points =
            || chart.series.iter().flat_map(|s| s.points.iter()).filter(|p| p.0.is_finite() && p.1.is_finite());
        let (x_lo, x_hi, y_lo, y_hi) = points()
            .fold((f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY), |(a, b, c, d), p| {
                (a.min(p.0), b.max(p.0), c.min(p.1), d.max(p.1))
            });
        if !x_lo.is_finite() {
            return Err(format!("cannot draw {}: panel `{}` has no points", path.display(), chart.title));
        }
        let pad = |lo: f64, hi: f64| {
            let span = (hi - lo).max(1e-12 * hi.abs().max(1.0));
            (lo - 0.05 * span, hi + 0.05 * span)
        };
        let ((x0, x1), (y0, y1)) = (pad(x_lo, x_hi), pad(y_lo, y_hi));
        let mut plot = ChartBuilder::on(area)
            .caption(&chart.title, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|e| fail(&e))?;
        // A tick a rounding away from zero is zero; small ticks of a small range in e-notation.
        let tiny = 1e-9 * (y1 - y0);
        let y_label = |y: &f64| match y.abs() {
            a if a < tiny => "0".to_string(),
            a if a < 1e-2 => format!("{y:.2e}"),
            _ => format!("{y:.3}"),
        };
        plot.configure_mesh()
            .x_desc(chart.x_label.as_str())
            .y_desc(chart.y_label.as_str())
            .y_label_formatter(&y_label)
            .label_style(("sans-serif", 14))
            .draw()
            .map_err(|e| fail(&e))?;
        // References in black, then greys and dark colours; computations in bright ones.
        let references = [BLACK, RGBColor(130, 130, 130), RGBColor(150, 70, 0), RGBColor(100, 0, 140)];
        let (mut colours, mut referenced) = (0, 0);
        for series in &chart.series {
            let reference = series.label.starts_with("exact") || series.mark == Mark::Circles;
            let colour = if reference {
                referenced += 1;
                references[(referenced - 1) % references.len()].to_rgba()
            } else {
                colours += 1;
                Palette99::pick(colours).to_rgba()
            };
            let points = series.points.iter().copied();
            let drawn = match series.mark {
                Mark::Line => plot.draw_series(LineSeries::new(points, colour.stroke_width(2))),
                Mark::Dots => plot.draw_series(points.map(|p| Circle::new(p, 2, colour.filled()))),
                Mark::Circles => plot.draw_series(points.map(|p| Circle::new(p, 4, colour.stroke_width(1)))),
            };
            let mark = series.mark;
            drawn.map_err(|e| fail(&e))?.label(series.label.as_str()).legend(move |(x, y)| match mark {
                Mark::Line => PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2)).into_dyn(),
                Mark::Dots => Circle::new((x + 10, y), 3, colour.filled()).into_dyn(),
                Mark::Circles => Circle::new((x + 10, y), 4, colour.stroke_width(1)).into_dyn(),
            });
        }
        plot.configure_series_labels()
            .position(emptiest_corner(chart, (x0, x1), (y0, y1)))
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .label_font(("sans-serif", 14))
            .draw()
            .map_err(|e| fail(&e))?;
    }
    root.present().map_err(|e| fail(&e))
}

/// The corner of a chart's frame with the fewest points near it, for its legend.
fn emptiest_corner(chart: &Chart, (x0, x1): (f64, f64), (y0, y1): (f64, f64)) -> SeriesLabelPosition {
    let corners = [
        (SeriesLabelPosition::UpperRight, 1.0, 1.0),
        (SeriesLabelPosition::UpperLeft, 0.0, 1.0),
        (SeriesLabelPosition::LowerRight, 1.0, 0.0),
        (SeriesLabelPosition::LowerLeft, 0.0, 0.0),
    ];
    let near = |cx: f64, cy: f64| {
        chart
            .series
            .iter()
            .flat_map(|s| s.points.iter())
            .filter(|p| {
                let (u, v) = ((p.0 - x0) / (x1 - x0), (p.1 - y0) / (y1 - y0));
                (u - cx).abs() < 0.4 && (v - cy).abs() < 0.3
            })
            .count()
    };
    corners.into_iter().min_by_key(|&(_, cx, cy)| near(cx, cy)).map(|c| c.0).expect("four corners")
}
