//! The plot: exact-chain rate and joint error against each nuisance's level.

use crate::scenes::{AXES, LEVELS};
use crate::scoring::LevelSummary;

/// Exact-chain rate (top row) and joint error (bottom row) against each nuisance's level.
pub fn plot(
    levels: &[LevelSummary],
    path: &std::path::Path,
    font: &std::path::Path,
) -> Result<(), String> {
    use plotters::prelude::*;
    register_font(font)?;
    let (width, height) = (1800u32, 700u32);
    let mut buffer = vec![0u8; (width * height * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut buffer, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let panels = root.split_evenly((2, AXES.len()));
        let max_error = levels
            .iter()
            .filter_map(|l| l.joint_error_p95_deg)
            .fold(0.1_f64, f64::max)
            * 1.15;
        for (column, axis) in AXES.iter().enumerate() {
            let rows: Vec<&LevelSummary> =
                levels.iter().filter(|l| l.axis == Some(*axis)).collect();
            let values = axis.values();
            let label = move |x: &f64| {
                let k = x.round() as usize;
                if (x - x.round()).abs() < 1e-6 && k < LEVELS {
                    format!("{}", values[k])
                } else {
                    String::new()
                }
            };
            let caption = format!("{:?} ({})", axis, axis.unit());
            let mut top = ChartBuilder::on(&panels[column])
                .caption(&caption, ("sans-serif", 18))
                .margin(8)
                .x_label_area_size(28)
                .y_label_area_size(44)
                .build_cartesian_2d(-0.2..(LEVELS as f64 - 0.8), 0.0..1.05)
                .map_err(|e| e.to_string())?;
            top.configure_mesh()
                .x_labels(LEVELS)
                .light_line_style(WHITE)
                .x_label_formatter(&label)
                .y_desc(if column == 0 { "exact chain rate" } else { "" })
                .draw()
                .map_err(|e| e.to_string())?;
            let points: Vec<(f64, f64)> = rows
                .iter()
                .map(|l| (l.level.unwrap_or(0) as f64, l.exact_chain_rate))
                .collect();
            top.draw_series(LineSeries::new(points.clone(), BLUE.stroke_width(2)))
                .map_err(|e| e.to_string())?
                .label("all scenes")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], BLUE));
            top.draw_series(points.iter().map(|p| Circle::new(*p, 4, BLUE.filled())))
                .map_err(|e| e.to_string())?;
            let seen: Vec<(f64, f64)> = rows
                .iter()
                .filter_map(|l| {
                    l.exact_rate_all_seen
                        .map(|r| (l.level.unwrap_or(0) as f64, r))
                })
                .collect();
            top.draw_series(LineSeries::new(seen.clone(), GREEN.stroke_width(2)))
                .map_err(|e| e.to_string())?
                .label("every module seen")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], GREEN));
            top.draw_series(seen.iter().map(|p| Circle::new(*p, 3, GREEN.filled())))
                .map_err(|e| e.to_string())?;
            if column == 0 {
                top.configure_series_labels()
                    .position(SeriesLabelPosition::LowerLeft)
                    .background_style(WHITE.mix(0.8))
                    .border_style(BLACK)
                    .draw()
                    .map_err(|e| e.to_string())?;
            }

            let mut bottom = ChartBuilder::on(&panels[AXES.len() + column])
                .margin(8)
                .x_label_area_size(28)
                .y_label_area_size(44)
                .build_cartesian_2d(-0.2..(LEVELS as f64 - 0.8), 0.0..max_error)
                .map_err(|e| e.to_string())?;
            bottom
                .configure_mesh()
                .x_labels(LEVELS)
                .light_line_style(WHITE)
                .x_label_formatter(&label)
                .y_desc(if column == 0 { "joint error (°)" } else { "" })
                .draw()
                .map_err(|e| e.to_string())?;
            for (pick, colour, name) in [
                (
                    (|l: &LevelSummary| l.joint_error_median_deg)
                        as fn(&LevelSummary) -> Option<f64>,
                    RED,
                    "median",
                ),
                (|l: &LevelSummary| l.joint_error_p95_deg, MAGENTA, "p95"),
            ] {
                let points: Vec<(f64, f64)> = rows
                    .iter()
                    .filter_map(|l| pick(l).map(|v| (l.level.unwrap_or(0) as f64, v)))
                    .collect();
                bottom
                    .draw_series(LineSeries::new(points.clone(), colour.stroke_width(2)))
                    .map_err(|e| e.to_string())?
                    .label(name)
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], colour));
                bottom
                    .draw_series(points.iter().map(|p| Circle::new(*p, 3, colour.filled())))
                    .map_err(|e| e.to_string())?;
            }
            if column == 0 {
                bottom
                    .configure_series_labels()
                    .background_style(WHITE.mix(0.8))
                    .border_style(BLACK)
                    .draw()
                    .map_err(|e| e.to_string())?;
            }
        }
        root.present().map_err(|e| e.to_string())?;
    }
    save_png(&buffer, width, height, path)
}

/// `font` as plotters' sans-serif.
fn register_font(font: &std::path::Path) -> Result<(), String> {
    let bytes = std::fs::read(font).map_err(|e| format!("font {}: {e}", font.display()))?;
    plotters::style::register_font(
        "sans-serif",
        plotters::style::FontStyle::Normal,
        Box::leak(bytes.into_boxed_slice()),
    )
    .map_err(|_| "not a TrueType font".to_string())
}

/// An RGB buffer drawn by plotters, saved with `image` (so plotters needs no image crate of
/// its own).
fn save_png(buffer: &[u8], width: u32, height: u32, path: &std::path::Path) -> Result<(), String> {
    let file = std::fs::File::create(path).map_err(|e| e.to_string())?;
    let encoder = image::codecs::png::PngEncoder::new_with_quality(
        std::io::BufWriter::new(file),
        image::codecs::png::CompressionType::Best,
        image::codecs::png::FilterType::Adaptive,
    );
    image::ImageEncoder::write_image(
        encoder,
        buffer,
        width,
        height,
        image::ExtendedColorType::Rgb8,
    )
    .map_err(|e| e.to_string())
}

/// One accuracy run, a point of the plot against the number of photos.
pub struct ViewsRun {
    /// The series it belongs to (what the requests said, how the photos were taken).
    pub series: String,
    /// Photos per identification (the mean, where they were taken one at a time).
    pub photos: f64,
    pub exact: f64,
    /// On the clean level of every nuisance.
    pub exact_clean: f64,
}

/// Exact-chain rate against the number of photos, over all levels (left) and on the clean
/// levels (right), one line per series.
pub fn plot_views(
    runs: &[ViewsRun],
    path: &std::path::Path,
    font: &std::path::Path,
) -> Result<(), String> {
    use plotters::prelude::*;
    register_font(font)?;
    let (width, height) = (1200u32, 500u32);
    let mut buffer = vec![0u8; (width * height * 3) as usize];
    let mut series: Vec<&str> = Vec::new();
    for r in runs {
        if !series.contains(&r.series.as_str()) {
            series.push(&r.series);
        }
    }
    let most = runs.iter().map(|r| r.photos).fold(1.0, f64::max);
    {
        let root = BitMapBackend::with_buffer(&mut buffer, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let panels = root.split_evenly((1, 2));
        let colours = [BLUE, RED, GREEN, MAGENTA, CYAN, BLACK];
        for (panel, (caption, pick)) in panels.iter().zip([
            (
                "every nuisance level",
                (|r: &ViewsRun| r.exact) as fn(&ViewsRun) -> f64,
            ),
            ("clean levels", |r: &ViewsRun| r.exact_clean),
        ]) {
            let mut chart = ChartBuilder::on(panel)
                .caption(caption, ("sans-serif", 18))
                .margin(10)
                .x_label_area_size(32)
                .y_label_area_size(48)
                .build_cartesian_2d(0.5..most + 0.5, 0.0..1.05)
                .map_err(|e| e.to_string())?;
            chart
                .configure_mesh()
                .light_line_style(WHITE)
                .x_desc("photos of the robot")
                .y_desc("exact chain rate")
                .draw()
                .map_err(|e| e.to_string())?;
            for (k, name) in series.iter().enumerate() {
                let colour = colours[k % colours.len()];
                let mut points: Vec<(f64, f64)> = runs
                    .iter()
                    .filter(|r| r.series == *name)
                    .map(|r| (r.photos, pick(r)))
                    .collect();
                points.sort_by(|a, b| a.0.total_cmp(&b.0));
                chart
                    .draw_series(LineSeries::new(points.clone(), colour.stroke_width(2)))
                    .map_err(|e| e.to_string())?
                    .label(*name)
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], colour));
                chart
                    .draw_series(points.iter().map(|p| Circle::new(*p, 4, colour.filled())))
                    .map_err(|e| e.to_string())?;
            }
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::LowerRight)
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .draw()
                .map_err(|e| e.to_string())?;
        }
        root.present().map_err(|e| e.to_string())?;
    }
    save_png(&buffer, width, height, path)
}
