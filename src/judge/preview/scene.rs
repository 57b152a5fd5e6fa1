//! The preview's scenes: rows of regions, each one reflectance, and the F–C
//! spread across the picture.

use crate::choice::choice;
use crate::colour::grid::VisibleGrid;
use crate::colour::spectra;
use crate::error::PictureError;

use crate::judge::scene::{DEFAULT_PATCH_PX, Layout, Patch, Scene, SceneSet};

/// Default F–C spread at the right-hand edge of the glass scene, pixels.
pub const DEFAULT_SPREAD_PX: f64 = 32.0;
/// Largest F–C spread accepted, pixels.
pub const MAX_SPREAD_PX: f64 = 4096.0;
/// Default size of each panel, pixels.
pub const DEFAULT_SIZE: (usize, usize) = (1920, 1080);
/// Smallest side of a panel, pixels.
pub const MIN_SIDE: usize = 16;
/// Largest side of a panel, pixels.
pub const MAX_SIDE: usize = 8192;
/// Default height of the eval strip's panels, pixels (their width is the strip's).
pub const EVAL_HEIGHT_PX: usize = 64;

choice! {
    /// Which scene a preview shows.
    #[derive(Debug, Clone, Copy, PartialEq, Eq)]
    pub enum SceneKind {
        /// The held-out reflectance sets, white bars on black and a fine
        /// checkerboard, with the spread growing from 0 at the left edge to the
        /// chosen spread at the right.
        Glass = "glass",
        /// Exactly the periodic strip `specgen eval` scores (judging set, one pixel
        /// per column), at one spread throughout.
        Eval = "eval",
    }
}

/// How the F–C spread varies over a picture.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Spread {
    /// The same spread at every pixel.
    Uniform(f64),
    /// From 0 at the left edge to this at the right, linearly in x.
    Ramp(f64),
}

impl Spread {
    /// The spread at pixel column `px` of a picture `width` pixels wide.
    pub fn at(self, px: usize, width: usize) -> f64 {
        match self {
            Spread::Uniform(s) => s,
            Spread::Ramp(s) => s * (px as f64 + 0.5) / width as f64,
        }
    }

    /// The largest spread in the picture.
    pub fn max(self) -> f64 {
        match self {
            Spread::Uniform(s) | Spread::Ramp(s) => s,
        }
    }
}

/// A scene to preview: a palette of reflectances laid out in rows.
#[derive(Debug, Clone, PartialEq)]
pub struct Picture {
    /// What it shows.
    pub name: String,
    /// Width, pixels.
    pub width: usize,
    /// Height, pixels.
    pub height: usize,
    /// The reflectances the regions show.
    pub palette: Vec<Patch>,
    /// The F–C spread over the picture.
    pub spread: Spread,
    layouts: Vec<Layout>,
    /// Index into `layouts` of each pixel row.
    layout_of_row: Vec<usize>,
}

impl Picture {
    /// Exactly `Scene::standard(set, patch_px)`: one periodic strip, one pixel per
    /// column, repeated on `height` identical rows, at one spread.
    pub fn eval(set: SceneSet, patch_px: usize, height: usize, spread_px: f64) -> Picture {
        let scene = Scene::standard(set, patch_px);
        let width = scene.width();
        Picture {
            name: format!("the {} strip of specgen eval", scene.name),
            width,
            height,
            layouts: vec![scene.layout()],
            layout_of_row: vec![0; height],
            palette: scene.patches,
            spread: Spread::Uniform(spread_px),
        }
    }

    /// Measured reflectances (one band per judging set), white bars of several
    /// widths on black and a fine checkerboard, `width`×`height` pixels, the
    /// spread growing from 0 at the left to `spread_px` at the right.
    pub fn glass(width: usize, height: usize, spread_px: f64) -> Picture {
        let w = width as f64;
        let mut palette = vec![
            Patch {
                name: "black".into(),
                reflectance: vec![0.0; VisibleGrid::LEN],
            },
            Patch {
                name: "white".into(),
                reflectance: vec![1.0; VisibleGrid::LEN],
            },
        ];
        let (black, white) = (0, 1);
        // Every row repeats with the picture's width, so what is displaced past
        // the right edge comes back from the left, as a texture would.
        let mut layouts = vec![Layout::new(&[(0.0, black)], w)];
        let gap = 0;
        let mut bands: Vec<(f64, usize)> = Vec::new();
        let last = VisibleGrid::LAST_NM as f64;
        let sets = spectra::judging_sets();
        for set in sets {
            let first = palette.len();
            for r in set.iter() {
                palette.push(Patch {
                    name: format!("{}: {}", set.name, r.name),
                    reflectance: r.resample(VisibleGrid::FIRST_NM as f64, last, 1.0),
                });
            }
            let count = palette.len() - first;
            let regions: Vec<(f64, usize)> = (0..count)
                .map(|i| ((i as f64 * w / count as f64).round(), first + i))
                .collect();
            layouts.push(Layout::new(&regions, w));
            bands.push((0.40 / sets.len() as f64, layouts.len() - 1));
            bands.push((0.01, gap));
        }
        // White bars of 1, 2, 4 and 8 units, a unit being 2 px at 1920 px wide, in
        // 16 equal cells, so each width appears at four spreads.
        let unit = (w / 960.0).max(1.0).round();
        let cell = w / 16.0;
        let mut regions = vec![(0.0, black)];
        for i in 0..16 {
            let bar = unit * f64::from(1u32 << (i % 4));
            let start = (cell * (i as f64 + 0.5) - bar / 2.0).round();
            regions.push((start, white));
            regions.push((start + bar, black));
        }
        layouts.push(Layout::new(&regions, w));
        bands.push((0.27, layouts.len() - 1));
        bands.push((0.01, gap));
        // A checkerboard of 8 px squares at 1920 px wide, an even number of them
        // across where the width allows, so it repeats without a seam.
        let square = (w / 240.0).round().max(2.0);
        let checker = |phase: usize| {
            let cells = (w / square).ceil() as usize;
            let regions: Vec<(f64, usize)> = (0..cells)
                .map(|i| {
                    (
                        i as f64 * square,
                        if (i + phase) % 2 == 0 { white } else { black },
                    )
                })
                .collect();
            Layout::new(&regions, w)
        };
        layouts.push(checker(0));
        layouts.push(checker(1));
        let (even, odd) = (layouts.len() - 2, layouts.len() - 1);
        let mut layout_of_row = Vec::with_capacity(height);
        let mut band_start = 0.0;
        for &(share, id) in &bands {
            let end = ((band_start + share) * height as f64).round() as usize;
            while layout_of_row.len() < end.min(height) {
                layout_of_row.push(id);
            }
            band_start += share;
        }
        let checker_top = layout_of_row.len();
        while layout_of_row.len() < height {
            let row = ((layout_of_row.len() - checker_top) as f64 / square) as usize;
            layout_of_row.push(if row % 2 == 0 { even } else { odd });
        }
        Picture {
            name: "judging reflectances, white bars on black, a checkerboard".into(),
            width,
            height,
            palette,
            spread: Spread::Ramp(spread_px),
            layouts,
            layout_of_row,
        }
    }

    /// The picture of `kind` with `size` (width, height) and `spread_px`, checked.
    /// The eval strip's width is fixed by its scene: only the height is used.
    pub fn of_kind(
        kind: SceneKind,
        size: (usize, usize),
        spread_px: f64,
    ) -> Result<Picture, PictureError> {
        check_size(size)?;
        check_spread(spread_px)?;
        Ok(match kind {
            SceneKind::Glass => Picture::glass(size.0, size.1, spread_px),
            SceneKind::Eval => {
                Picture::eval(SceneSet::Judging, DEFAULT_PATCH_PX, size.1, spread_px)
            }
        })
    }

    pub(crate) fn layout(&self, y: usize) -> &Layout {
        &self.layouts[self.layout_of_row[y]]
    }

    /// Palette index of pixel (x, y) with no dispersion.
    pub fn patch_at(&self, x: usize, y: usize) -> usize {
        let layout = self.layout(y);
        layout.patches[layout.locate(x as f64 + 0.5).0]
    }
}

/// Refuse a panel size outside [`MIN_SIDE`]..=[`MAX_SIDE`].
pub fn check_size((width, height): (usize, usize)) -> Result<(), PictureError> {
    let ok = |v: usize| (MIN_SIDE..=MAX_SIDE).contains(&v);
    if ok(width) && ok(height) {
        Ok(())
    } else {
        Err(PictureError::Size {
            width,
            height,
            min: MIN_SIDE,
            max: MAX_SIDE,
        })
    }
}

/// Refuse a spread that is negative, NaN, infinite or above [`MAX_SPREAD_PX`].
pub fn check_spread(spread_px: f64) -> Result<(), PictureError> {
    if (0.0..=MAX_SPREAD_PX).contains(&spread_px) {
        Ok(())
    } else {
        Err(PictureError::Spread {
            got: spread_px,
            max: MAX_SPREAD_PX,
        })
    }
}
