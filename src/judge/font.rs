//! The embedded DejaVu font, so pictures need no system fonts.
//!
//! Compiled to WebAssembly for a browser, plotters measures text with the
//! page's own fonts instead (and draws SVG only), so there is nothing to register.

#[cfg(not(target_arch = "wasm32"))]
use plotters::style::FontStyle;
#[cfg(not(target_arch = "wasm32"))]
use std::sync::Once;

/// Make DejaVu Sans the "sans-serif" every drawing here asks for.
#[cfg(not(target_arch = "wasm32"))]
pub(crate) fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The bytes are a valid TrueType font compiled in; a refusal would only
        // leave text undrawn, which the drawing calls then report.
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            dejavu::sans::regular(),
        );
        let _ = plotters::style::register_font("sans-serif", FontStyle::Bold, dejavu::sans::bold());
    });
}

/// In a browser the page's fonts are used: nothing to register.
#[cfg(target_arch = "wasm32")]
pub(crate) fn register_font() {}
