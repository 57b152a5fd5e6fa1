//! `specgen plot`: one figure of a configuration's sampling.
//!
//! Four parts: the matching functions (and, for the spectral method, the
//! upsampling basis) with the sample wavelengths; the samples with their bins
//! or quadrature weights; the IOR offsets against wavelength; and every K_n as
//! a small 3×3 heat-map. Text is set in DejaVu Sans, compiled in, so the figure
//! is the same on a machine without fonts.

use crate::Choice;
use crate::colour::working_space::ColourSpace;
use crate::config::Config;
use crate::error::PictureError;
use crate::judge::font::register_font;
use crate::methods::Method;
use crate::sampling::Mode;
use crate::table::Table;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::Path;

/// Default figure size, pixels.
pub const DEFAULT_SIZE: (u32, u32) = (1600, 1200);
/// Smallest side of a figure, pixels. Below 31 x 21 the drawing library's
/// polygon fill never returns; from 64 on every panel has room for its axes.
pub const MIN_SIDE: u32 = 64;
/// Largest side of a figure, pixels.
pub const MAX_SIDE: u32 = 8192;
/// Most K_n heat-maps drawn; beyond it an even selection is shown.
pub const MAX_MATRICES_SHOWN: usize = 64;

/// What a figure is written as.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlotFormat {
    /// A PNG bitmap.
    Png,
    /// An SVG drawing (text as text, in the viewer's sans-serif).
    Svg,
}

impl PlotFormat {
    /// Every format, by file extension.
    pub const ALL: [PlotFormat; 2] = [PlotFormat::Png, PlotFormat::Svg];

    /// The file extension, without the dot.
    pub fn extension(self) -> &'static str {
        match self {
            PlotFormat::Png => "png",
            PlotFormat::Svg => "svg",
        }
    }

    /// The format a path's extension names (case-insensitive), if any.
    pub fn of_path(path: &Path) -> Option<PlotFormat> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        PlotFormat::ALL.into_iter().find(|f| f.extension() == ext)
    }
}

/// The figure of `config` (its first frame), as PNG or SVG bytes.
pub fn plot(
    config: &Config,
    format: PlotFormat,
    size: (u32, u32),
) -> Result<Vec<u8>, PictureError> {
    let ok = |v: u32| (MIN_SIDE..=MAX_SIDE).contains(&v);
    if !ok(size.0) || !ok(size.1) {
        return Err(PictureError::Size {
            width: size.0 as usize,
            height: size.1 as usize,
            min: MIN_SIDE as usize,
            max: MAX_SIDE as usize,
        });
    }
    let frames = crate::generate_frames(config)?;
    register_font();
    let failed = |e: String| PictureError::Drawing(e);
    match format {
        PlotFormat::Png => {
            let mut buf = vec![0u8; size.0 as usize * size.1 as usize * 3];
            {
                let root = BitMapBackend::with_buffer(&mut buf, size).into_drawing_area();
                draw(&root, config, &frames).map_err(|e| failed(e.to_string()))?;
                root.present().map_err(|e| failed(e.to_string()))?;
            }
            crate::judge::image::encode_png(size.0 as usize, size.1 as usize, &buf)
        }
        PlotFormat::Svg => {
            let mut svg = String::new();
            {
                let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
                draw(&root, config, &frames).map_err(|e| failed(e.to_string()))?;
                root.present().map_err(|e| failed(e.to_string()))?;
            }
            Ok(svg.into_bytes())
        }
    }
}

type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

const X_COLOUR: RGBColor = RGBColor(200, 40, 40);
const Y_COLOUR: RGBColor = RGBColor(30, 140, 50);
const Z_COLOUR: RGBColor = RGBColor(40, 70, 200);
const SAMPLE_COLOUR: RGBColor = RGBColor(90, 90, 90);

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    config: &Config,
    frames: &[Table],
) -> DrawResult<DB> {
    root.fill(&WHITE)?;
    let table = &frames[0];
    let title = format!(
        "specgen: {}{}",
        crate::judge::caption::describe(config),
        if frames.len() > 1 {
            format!(" (frame 1 of {})", frames.len())
        } else {
            String::new()
        }
    );
    let size = root.dim_in_pixel();
    let title_px = (size.1 as f64 / 40.0).clamp(14.0, 30.0);
    let root = root.titled(&title, ("sans-serif", title_px))?;
    let (top, bottom) = root.split_vertically(root.dim_in_pixel().1 / 2);
    let (cmf_area, bins_area) = top.split_horizontally(top.dim_in_pixel().0 / 2);
    let (offset_area, matrix_area) = bottom.split_horizontally(bottom.dim_in_pixel().0 / 2);
    let range = wavelength_range(table);
    let font = (size.1 as f64 / 60.0).clamp(11.0, 20.0);
    matching_functions(&cmf_area, config, table, range, font)?;
    bins(&bins_area, config, table, range, font)?;
    offsets(&offset_area, config, frames, range, font)?;
    matrices(&matrix_area, table, font)?;
    Ok(())
}

/// 380–780 nm, widened to every sample.
fn wavelength_range(table: &Table) -> (f64, f64) {
    let (lo, hi) = table
        .samples
        .iter()
        .fold((380.0f64, 780.0f64), |(lo, hi), s| {
            let half = 0.5 * s.weight.max(0.0);
            (
                lo.min(s.wavelength_nm - half),
                hi.max(s.wavelength_nm + half),
            )
        });
    (lo.floor(), hi.ceil())
}

/// Points of `f` every nanometre (or finer over short ranges) across `range`.
fn curve(range: (f64, f64), f: impl Fn(f64) -> f64) -> Vec<(f64, f64)> {
    let steps = ((range.1 - range.0).ceil() as usize).max(200);
    (0..=steps)
        .map(|i| {
            let l = range.0 + (range.1 - range.0) * i as f64 / steps as f64;
            (l, f(l))
        })
        .collect()
}

/// The legend box every line chart of the figure draws, top right.
fn legend<'a, DB: DrawingBackend + 'a, CT: CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
    font: f64,
) -> DrawResult<DB> {
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font(("sans-serif", font))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.4))
        .draw()?;
    Ok(())
}

fn legend_line(colour: RGBColor) -> impl Fn((i32, i32)) -> PathElement<(i32, i32)> {
    move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], colour.stroke_width(2))
}

fn matching_functions<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    config: &Config,
    table: &Table,
    range: (f64, f64),
    font: f64,
) -> DrawResult<DB> {
    let cmf: Vec<Vec<(f64, f64)>> = (0..3)
        .map(|k| curve(range, |l| config.cmf().sample(l).0[k]))
        .collect();
    let basis: Vec<Vec<(f64, f64)>> = if let Some(basis) = config.basis() {
        let space_basis = basis.in_space(&config.colour_space);
        (0..3)
            .map(|k| curve(range, |l| space_basis.at(l)[k]))
            .collect()
    } else {
        Vec::new()
    };
    let all = cmf.iter().chain(&basis).flatten().map(|p| p.1);
    let (lo, hi) = all.fold((0.0f64, 0.0f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
    let pad = 0.08 * (hi - lo).max(1e-9);
    let mut chart = ChartBuilder::on(area)
        .caption(
            format!("Matching functions ({})", config.cmf().name()),
            ("sans-serif", font * 1.2),
        )
        .margin(12)
        .x_label_area_size(font * 2.8)
        .y_label_area_size(font * 3.6)
        .build_cartesian_2d(range.0..range.1, (lo - pad).min(0.0)..hi + pad)?;
    chart
        .configure_mesh()
        .x_desc("wavelength (nm)")
        .y_desc(if basis.is_empty() {
            "response"
        } else {
            "response / basis value"
        })
        .label_style(("sans-serif", font))
        .axis_desc_style(("sans-serif", font))
        .light_line_style(WHITE.mix(0.0))
        .x_label_formatter(&|v| format!("{v:.0}"))
        .draw()?;
    for s in &table.samples {
        chart.draw_series(LineSeries::new(
            [(s.wavelength_nm, lo - pad), (s.wavelength_nm, hi + pad)],
            SAMPLE_COLOUR.mix(0.5),
        ))?;
    }
    let colours = [X_COLOUR, Y_COLOUR, Z_COLOUR];
    for (k, name) in ["x(λ)", "y(λ)", "z(λ)"].iter().enumerate() {
        chart
            .draw_series(LineSeries::new(cmf[k].clone(), colours[k].stroke_width(2)))?
            .label(*name)
            .legend(legend_line(colours[k]));
    }
    for (k, name) in ["basis b_r", "basis b_g", "basis b_b"]
        .iter()
        .enumerate()
        .take(basis.len())
    {
        chart
            .draw_series(DashedLineSeries::new(
                basis[k].clone(),
                6,
                4,
                colours[k].stroke_width(2),
            ))?
            .label(*name)
            .legend(move |(x, y)| {
                let style = colours[k].stroke_width(2);
                EmptyElement::at((x, y))
                    + PathElement::new(vec![(0, 0), (6, 0)], style)
                    + PathElement::new(vec![(10, 0), (16, 0)], style)
            });
    }
    chart
        .draw_series(std::iter::once(PathElement::new(
            Vec::<(f64, f64)>::new(),
            SAMPLE_COLOUR,
        )))?
        .label("sample wavelengths")
        .legend(|(x, y)| {
            PathElement::new(vec![(x + 8, y - 6), (x + 8, y + 6)], SAMPLE_COLOUR.mix(0.6))
        });
    legend(&mut chart, font)
}

fn bins<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    config: &Config,
    table: &Table,
    range: (f64, f64),
    font: f64,
) -> DrawResult<DB> {
    let spectral = matches!(config.method, Method::Spectral(_));
    let top = table.samples.iter().map(|s| s.weight).fold(0.0, f64::max) * 1.15;
    let (caption, y_desc) = if spectral {
        (
            "Samples and their bins (tiling 380-780 nm)",
            "bin width (nm)",
        )
    } else if matches!(config.method, Method::Diagonal(d) if d.mode == Mode::Fraunhofer) {
        ("Samples (Fraunhofer lines, unit weights)", "weight")
    } else {
        ("Samples and quadrature weights", "quadrature weight (nm)")
    };
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", font * 1.2))
        .margin(12)
        .x_label_area_size(font * 2.8)
        .y_label_area_size(font * 3.6)
        .build_cartesian_2d(range.0..range.1, 0.0..top.max(1e-9))?;
    chart
        .configure_mesh()
        .x_desc("wavelength (nm)")
        .y_desc(y_desc)
        .label_style(("sans-serif", font))
        .axis_desc_style(("sans-serif", font))
        .light_line_style(WHITE.mix(0.0))
        .x_label_formatter(&|v| format!("{v:.0}"))
        .draw()?;
    if spectral {
        // The bins tile 380 nm upwards in order, each as wide as its weight.
        let mut edge = crate::colour::grid::VisibleGrid::RANGE_NM.0;
        let shades = [RGBColor(200, 215, 240), RGBColor(235, 200, 190)];
        chart.draw_series(table.samples.iter().enumerate().map(|(n, s)| {
            let r = Rectangle::new(
                [(edge, 0.0), (edge + s.weight, s.weight)],
                shades[n % 2].filled(),
            );
            edge += s.weight;
            r
        }))?;
    }
    chart.draw_series(table.samples.iter().map(|s| {
        PathElement::new(
            vec![(s.wavelength_nm, 0.0), (s.wavelength_nm, s.weight)],
            SAMPLE_COLOUR.stroke_width(2),
        )
    }))?;
    chart.draw_series(
        table
            .samples
            .iter()
            .map(|s| Circle::new((s.wavelength_nm, s.weight), 4, BLACK.filled())),
    )?;
    if table.samples.len() <= 12 {
        chart.draw_series(table.samples.iter().map(|s| {
            Text::new(
                format!("{:.1}", s.wavelength_nm),
                (s.wavelength_nm, s.weight),
                ("sans-serif", font * 0.85)
                    .into_font()
                    .color(&BLACK)
                    .pos(Pos::new(HPos::Center, VPos::Bottom)),
            )
        }))?;
    }
    Ok(())
}

fn offsets<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    config: &Config,
    frames: &[Table],
    range: (f64, f64),
    font: f64,
) -> DrawResult<DB> {
    // `generate` succeeded, so the material (if any) resolves.
    let line = curve(range, |l| config.offset_at(l));
    let values = line.iter().map(|p| p.1).chain(
        frames
            .iter()
            .flat_map(|t| t.samples.iter().map(|s| s.offset)),
    );
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((0.0f64, 0.0f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
    let pad = 0.08 * (hi - lo).max(1e-9);
    let source = match config.material {
        Some(m) => format!("{}, measured", m.name),
        None => format!("{} model", config.dispersion.name()),
    };
    let mut chart = ChartBuilder::on(area)
        .caption(
            format!(
                "IOR offsets ({source}; 0 at {} nm)",
                config.reference_line.lines().reference
            ),
            ("sans-serif", font * 1.2),
        )
        .margin(12)
        .x_label_area_size(font * 2.8)
        .y_label_area_size(font * 3.6)
        .build_cartesian_2d(range.0..range.1, lo - pad..hi + pad)?;
    chart
        .configure_mesh()
        .x_desc("wavelength (nm)")
        .y_desc("offset_n = (n(λ) - n_ref) / (n_F - n_C)")
        .label_style(("sans-serif", font))
        .axis_desc_style(("sans-serif", font))
        .light_line_style(WHITE.mix(0.0))
        .x_label_formatter(&|v| format!("{v:.0}"))
        .draw()?;
    chart
        .draw_series(LineSeries::new(line, Z_COLOUR.stroke_width(2)))?
        .label("offset curve")
        .legend(legend_line(Z_COLOUR));
    if frames.len() > 1 {
        chart
            .draw_series(frames[1..].iter().flat_map(|t| t.samples.iter()).map(|s| {
                Circle::new(
                    (s.wavelength_nm, s.offset),
                    2,
                    SAMPLE_COLOUR.mix(0.4).filled(),
                )
            }))?
            .label("other frames' samples")
            .legend(|(x, y)| Circle::new((x + 8, y), 2, SAMPLE_COLOUR.mix(0.4).filled()));
    }
    chart
        .draw_series(
            frames[0]
                .samples
                .iter()
                .map(|s| Circle::new((s.wavelength_nm, s.offset), 5, X_COLOUR.filled())),
        )?
        .label("samples")
        .legend(|(x, y)| Circle::new((x + 8, y), 5, X_COLOUR.filled()));
    legend(&mut chart, font)
}

/// Blue for negative, white for 0, red for positive, full at ±`scale`.
fn diverging(v: f64, scale: f64) -> RGBColor {
    let t = (v / scale).clamp(-1.0, 1.0);
    let (end, f) = if t < 0.0 {
        ([33.0, 102.0, 172.0], -t)
    } else {
        ([178.0, 24.0, 43.0], t)
    };
    let c = |k: usize| (255.0 * (1.0 - f) + end[k] * f).round() as u8;
    RGBColor(c(0), c(1), c(2))
}

/// The RGB the matrices act on, as the K_n panel's caption names it.
fn space_label(space: &ColourSpace) -> String {
    match space {
        ColourSpace::Srgb => "linear sRGB".to_string(),
        ColourSpace::Custom(_) => "linear RGB of the given primaries".to_string(),
        named => format!("linear {}", named.name()),
    }
}

fn matrices<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    table: &Table,
    font: f64,
) -> DrawResult<DB> {
    let n = table.samples.len();
    let shown: Vec<usize> = if n <= MAX_MATRICES_SHOWN {
        (0..n).collect()
    } else {
        (0..MAX_MATRICES_SHOWN)
            .map(|i| i * (n - 1) / (MAX_MATRICES_SHOWN - 1))
            .collect()
    };
    let scale = table
        .samples
        .iter()
        .flat_map(|s| s.matrix.0.iter().flatten().copied())
        .fold(0.0f64, |m, v| m.max(v.abs()))
        .max(1e-12);
    let area = area.margin(8, 8, 8, 8);
    let space = space_label(&table.config.colour_space);
    let caption = if shown.len() < n {
        format!(
            "K_n ({space}, row = output channel), {} of {n} shown",
            shown.len()
        )
    } else {
        format!("K_n ({space}, row = output channel r, column = input c)")
    };
    let area = area.titled(&caption, ("sans-serif", font * 1.2))?;
    let (w, h) = area.dim_in_pixel();
    let legend_h = (font * 2.2) as u32;
    let (grid, legend) = area.split_vertically(h.saturating_sub(legend_h));
    let (gw, gh) = (w as f64, (h.saturating_sub(legend_h)) as f64);
    // The column count that makes the square tiles largest.
    let count = shown.len();
    let cols = (1..=count)
        .max_by(|&a, &b| {
            let side = |c: usize| (gw / c as f64).min(gh / count.div_ceil(c) as f64);
            side(a).total_cmp(&side(b))
        })
        .unwrap_or(1);
    let rows = count.div_ceil(cols);
    let tile = (gw / cols as f64).min(gh / rows as f64);
    let label_px = (tile * 0.16).clamp(8.0, font);
    for (slot, &i) in shown.iter().enumerate() {
        let s = &table.samples[i];
        let (x0, y0) = ((slot % cols) as f64 * tile, (slot / cols) as f64 * tile);
        let label = format!("K{} · {:.1} nm", s.index, s.wavelength_nm);
        grid.draw(&Text::new(
            label,
            ((x0 + tile / 2.0) as i32, (y0 + 2.0) as i32),
            ("sans-serif", label_px)
                .into_font()
                .color(&BLACK)
                .pos(Pos::new(HPos::Center, VPos::Top)),
        ))?;
        let inner = tile - label_px - 8.0;
        let cell = (inner / 3.0).max(1.0);
        let left = x0 + (tile - 3.0 * cell) / 2.0;
        let top = y0 + label_px + 4.0;
        for r in 0..3 {
            for c in 0..3 {
                let v = s.matrix.0[r][c];
                let (cx, cy) = (left + c as f64 * cell, top + r as f64 * cell);
                grid.draw(&Rectangle::new(
                    [
                        (cx as i32, cy as i32),
                        ((cx + cell) as i32, (cy + cell) as i32),
                    ],
                    diverging(v, scale).filled(),
                ))?;
                if cell >= 34.0 {
                    grid.draw(&Text::new(
                        format!("{v:.2}"),
                        ((cx + cell / 2.0) as i32, (cy + cell / 2.0) as i32),
                        ("sans-serif", (cell * 0.28).min(font))
                            .into_font()
                            .color(&BLACK)
                            .pos(Pos::new(HPos::Center, VPos::Center)),
                    ))?;
                }
            }
        }
        grid.draw(&Rectangle::new(
            [
                (left as i32, top as i32),
                ((left + 3.0 * cell) as i32, (top + 3.0 * cell) as i32),
            ],
            BLACK.mix(0.5),
        ))?;
    }
    // The colour scale.
    let bar_w = (w as f64 * 0.4) as i32;
    let (bx, by) = ((w as i32 - bar_w) / 2, (font * 0.4) as i32);
    let bh = (font * 0.8) as i32;
    for x in 0..bar_w {
        let v = scale * (2.0 * x as f64 / (bar_w - 1).max(1) as f64 - 1.0);
        legend.draw(&Rectangle::new(
            [(bx + x, by), (bx + x + 1, by + bh)],
            diverging(v, scale).filled(),
        ))?;
    }
    let style = ("sans-serif", font * 0.9).into_font().color(&BLACK);
    legend.draw(&Text::new(
        format!("-{scale:.3}"),
        (bx - 6, by + bh / 2),
        style.pos(Pos::new(HPos::Right, VPos::Center)),
    ))?;
    legend.draw(&Text::new(
        format!("+{scale:.3}"),
        (bx + bar_w + 6, by + bh / 2),
        style.pos(Pos::new(HPos::Left, VPos::Center)),
    ))?;
    legend.draw(&Text::new(
        "0",
        (bx + bar_w / 2, by + bh),
        style.pos(Pos::new(HPos::Center, VPos::Top)),
    ))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_matrices_are_labelled_with_their_colour_space() {
        let cases = [
            (ColourSpace::Srgb, "linear sRGB"),
            (ColourSpace::DisplayP3, "linear display-p3"),
            (ColourSpace::AcesCg, "linear acescg"),
            (
                ColourSpace::Custom(ColourSpace::Rec2020.primaries()),
                "linear RGB of the given primaries",
            ),
        ];
        for (space, label) in cases {
            assert_eq!(space_label(&space), label);
        }
        let config = Config {
            samples: 4,
            colour_space: ColourSpace::Rec2020,
            ..Config::default()
        };
        let svg = plot(&config, PlotFormat::Svg, (640, 480)).unwrap();
        let svg = String::from_utf8(svg).unwrap();
        let caption = "K_n (linear rec2020, row = output channel r, column = input c)";
        assert!(svg.contains(caption), "no caption {caption:?}");
        assert!(!svg.contains("sRGB"), "an sRGB label in a rec2020 figure");
    }
}
