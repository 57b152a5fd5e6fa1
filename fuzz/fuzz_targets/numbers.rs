//! The number writers read back to the value they wrote: the shortest f32 and
//! f64 literals exactly, the fixed 8-decimal forms to half a unit in the last
//! place, C's %g to six significant digits.

#![no_main]

use libfuzzer_sys::fuzz_target;
use specgen::experimental::number::{f32_literal, f64_literal, fixed, fixed_signed, general};

fuzz_target!(|data: [u8; 8]| {
    let v = f64::from_le_bytes(data);
    if !v.is_finite() {
        return;
    }
    let f = v as f32;
    if f.is_finite() {
        let text = f32_literal(v);
        assert!(
            text.contains('.') || text.contains('e'),
            "{text} is not a float literal"
        );
        assert!(!text.starts_with("-0.0") || f != 0.0, "{text}");
        assert_eq!(text.parse::<f32>().unwrap(), f, "{text} for {v:e}");
    }
    let text = f64_literal(v);
    assert!(text.contains('.') || text.contains('e'), "{text}");
    assert_eq!(
        text.parse::<f64>().unwrap(),
        if v == 0.0 { 0.0 } else { v },
        "{text}"
    );
    if v.abs() < 1e12 {
        for text in [fixed(v), fixed_signed(v).trim_start().to_string()] {
            let back: f64 = text.parse().unwrap();
            let ulp = v.abs() * f64::EPSILON * 4.0;
            assert!((back - v).abs() <= 5e-9 + ulp, "{text} for {v:e}");
            assert_eq!(
                text.split_once('.').map(|(_, d)| d.len()),
                Some(8),
                "{text}"
            );
        }
    }
    let g = general(v);
    let back: f64 = g.parse().unwrap();
    assert!((back - v).abs() <= 5e-6 * v.abs(), "{g} for {v:e}");
});
