//! Panels stacked into one picture, each under its caption.

use crate::error::PictureError;
use crate::judge::caption::trim;
use crate::judge::font::register_font;
use crate::judge::image::{encode_png, heat};
use plotters::prelude::*;

/// One panel of a composed picture.
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    /// The line above it.
    pub caption: String,
    /// Its 8-bit sRGB pixels, row by row.
    pub pixels: Vec<[u8; 3]>,
    /// For a heat-map: the ΔE its brightest colour stands for, drawn as a scale.
    pub scale: Option<f64>,
}

/// Height of the caption strip above each panel of `width` pixels.
fn caption_height(width: usize) -> usize {
    (width / 40).clamp(22, 48)
}

/// Stack `panels` (each `width`×`height`) under their captions into one PNG.
pub fn compose_png(width: usize, height: usize, panels: &[Panel]) -> Result<Vec<u8>, PictureError> {
    register_font();
    let caption_h = caption_height(width);
    let total_h = panels.len() * (caption_h + height);
    let mut buf = vec![0u8; width * total_h * 3];
    for (i, panel) in panels.iter().enumerate() {
        let top = i * (caption_h + height) + caption_h;
        let start = top * width * 3;
        for (j, p) in panel.pixels.iter().enumerate() {
            buf[start + 3 * j..start + 3 * j + 3].copy_from_slice(p);
        }
    }
    {
        let root = BitMapBackend::with_buffer(&mut buf, (width as u32, total_h as u32))
            .into_drawing_area();
        let font_px = (caption_h as f64 * 0.6).round();
        let drawing = |e: DrawingAreaErrorKind<_>| PictureError::Drawing(e.to_string());
        for (i, panel) in panels.iter().enumerate() {
            let top = (i * (caption_h + height)) as i32;
            let strip = [(0, top), (width as i32, top + caption_h as i32)];
            root.draw(&Rectangle::new(strip, WHITE.filled()))
                .map_err(drawing)?;
            let mut text_right = width as i32;
            if let Some(scale) = panel.scale {
                let bar_w = (width as i32 / 5).min(320);
                let (x0, y0) = (width as i32 - bar_w - 8, top + caption_h as i32 / 4);
                let y1 = top + caption_h as i32 * 3 / 4;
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
            let text_top = top + ((caption_h as f64 - font_px) / 2.0) as i32;
            root.draw(&Text::new(caption, (8, text_top), style))
                .map_err(drawing)?;
        }
        root.present().map_err(drawing)?;
    }
    encode_png(width, total_h, &buf)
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
