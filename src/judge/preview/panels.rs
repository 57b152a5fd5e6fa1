//! Panels stacked into one picture, each under its caption.

use crate::error::PictureError;
use crate::judge::caption::trim;
use crate::judge::font::register_font;
use crate::judge::image::heat;
use plotters::prelude::*;
use std::borrow::Cow;
use std::io::Write;

/// One panel of a composed picture.
#[derive(Debug, Clone, PartialEq)]
pub struct Panel<'a> {
    /// The line above it.
    pub caption: String,
    /// Its 8-bit sRGB pixels, row by row (borrowed from the preview where it
    /// keeps them).
    pub pixels: Cow<'a, [[u8; 3]]>,
    /// For a heat-map: the ΔE its brightest colour stands for, drawn as a scale.
    pub scale: Option<f64>,
}

/// Height of the caption strip above each panel of `width` pixels.
fn caption_height(width: usize) -> usize {
    (width / 40).clamp(22, 48)
}

/// Stack `panels` (each `width`×`height`) under their captions into one PNG.
///
/// The picture is encoded row by row as it is laid out: only one caption
/// strip is ever drawn into a buffer of its own, so composing costs the PNG and
/// no second copy of the panels.
pub fn compose_png(width: usize, height: usize, panels: &[Panel]) -> Result<Vec<u8>, PictureError> {
    compose_png_from(width, height, panels.len(), |i| Panel {
        caption: panels[i].caption.clone(),
        pixels: Cow::Borrowed(&panels[i].pixels),
        scale: panels[i].scale,
    })
}

/// [`compose_png`] of `count` panels, panel `i` made by `panel(i)` just before it
/// is written and dropped after.
pub fn compose_png_from<'a>(
    width: usize,
    height: usize,
    count: usize,
    panel: impl Fn(usize) -> Panel<'a>,
) -> Result<Vec<u8>, PictureError> {
    register_font();
    let caption_h = caption_height(width);
    let total_h = count * (caption_h + height);
    let failed = |e: png::EncodingError| PictureError::Drawing(e.to_string());
    let mut out = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut out, width as u32, total_h as u32);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        encoder.set_compression(png::Compression::Fast);
        encoder.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
        let mut writer = encoder.write_header().map_err(failed)?;
        let mut stream = writer.stream_writer().map_err(failed)?;
        let io = |e: std::io::Error| PictureError::Drawing(e.to_string());
        let mut row = vec![0u8; width * 3];
        for panel in (0..count).map(panel) {
            stream
                .write_all(&caption_strip(width, caption_h, &panel)?)
                .map_err(io)?;
            for pixels in panel.pixels.chunks(width) {
                for (out, p) in row.chunks_exact_mut(3).zip(pixels) {
                    out.copy_from_slice(p);
                }
                stream.write_all(&row).map_err(io)?;
            }
        }
        stream.finish().map_err(failed)?;
    }
    Ok(out)
}

/// The white strip above `panel`, `width`×`caption_h`, with its caption and,
/// for a heat-map, its scale.
fn caption_strip(width: usize, caption_h: usize, panel: &Panel) -> Result<Vec<u8>, PictureError> {
    let mut buf = vec![255u8; width * caption_h * 3];
    {
        let root = BitMapBackend::with_buffer(&mut buf, (width as u32, caption_h as u32))
            .into_drawing_area();
        let font_px = (caption_h as f64 * 0.6).round();
        let drawing = |e: DrawingAreaErrorKind<_>| PictureError::Drawing(e.to_string());
        let mut text_right = width as i32;
        if let Some(scale) = panel.scale {
            let bar_w = (width as i32 / 5).min(320);
            let (x0, y0) = (width as i32 - bar_w - 8, caption_h as i32 / 4);
            let y1 = caption_h as i32 * 3 / 4;
            for x in 0..bar_w {
                let [r, g, b] = heat(x as f64 / (bar_w - 1).max(1) as f64);
                root.draw(&Rectangle::new(
                    [(x0 + x, y0), (x0 + x + 1, y1)],
                    RGBColor(r, g, b).filled(),
                ))
                .map_err(drawing)?;
            }
            let style = ("sans-serif", font_px * 0.8).into_font().color(&BLACK);
            let label = format!("ΔE00 0 … {}+", trim(scale));
            let (lw, _) = root.estimate_text_size(&label, &style).map_err(drawing)?;
            let lx = x0 - lw as i32 - 8;
            root.draw(&Text::new(label, (lx, y0), style))
                .map_err(drawing)?;
            text_right = lx - 16;
        }
        let style = ("sans-serif", font_px).into_font().color(&BLACK);
        let caption = fit(&root, &panel.caption, &style, text_right - 8)?;
        let text_top = ((caption_h as f64 - font_px) / 2.0) as i32;
        root.draw(&Text::new(caption, (8, text_top), style))
            .map_err(drawing)?;
        root.present().map_err(drawing)?;
    }
    Ok(buf)
}

/// `text` shortened with an ellipsis until it fits in `max_px`.
fn fit<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    text: &str,
    style: &TextStyle,
    max_px: i32,
) -> Result<String, PictureError> {
    let mut chars: Vec<char> = text.chars().collect();
    let mut candidate = text.to_string();
    loop {
        let (w, _) = root
            .estimate_text_size(&candidate, style)
            .map_err(|e| PictureError::Drawing(e.to_string()))?;
        if w as i32 <= max_px || chars.is_empty() {
            return Ok(candidate);
        }
        chars.pop();
        candidate = chars.iter().collect::<String>() + "…";
    }
}
