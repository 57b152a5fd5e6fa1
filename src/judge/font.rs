//! The embedded DejaVu font, so pictures need no system fonts.

use plotters::style::FontStyle;
use std::sync::Once;

/// Make DejaVu Sans the "sans-serif" every drawing here asks for.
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
