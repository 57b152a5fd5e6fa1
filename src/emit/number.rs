//! Number formatting shared by the emitters.

/// Fixed, 8 decimals, a space where a minus sign would stand (C++'s
/// `std::fixed << std::showpos` with the `+` blanked, as the reference tool prints
/// matrix entries). Negative zero keeps its sign, as it does there.
pub(crate) fn fixed_signed(value: f64) -> String {
    if value.is_sign_negative() {
        format!("{value:.8}")
    } else {
        format!(" {value:.8}")
    }
}

/// The shortest decimal that reads back as the same f32 (at most 9 significant
/// digits), always with a `.` or an exponent so every target parses it as a
/// float, and never `-0` (a zero's sign carries no meaning here and `-0.0` reads
/// as a negated literal in some languages). `value` is rounded to f32 first;
/// the writers only pass values that are finite as f32.
pub(crate) fn f32_literal(value: f64) -> String {
    let v = value as f32;
    if v == 0.0 {
        return "0.0".to_string();
    }
    // Debug, unlike Display, keeps the `.0` on integral values and switches to
    // exponent form for very small or large magnitudes.
    format!("{v:?}")
}

/// The shortest decimal that reads back as the same f64, with a `.` or an
/// exponent and never `-0` (C++'s doubles).
pub(crate) fn f64_literal(value: f64) -> String {
    if value == 0.0 {
        return "0.0".to_string();
    }
    format!("{value:?}")
}

/// Fixed, 8 decimals, sign only when negative.
pub(crate) fn fixed(value: f64) -> String {
    format!("{value:.8}")
}

/// C's `%g`: 6 significant digits, trailing zeros dropped, exponent form for
/// very small or large magnitudes (as `std::cout` prints a double by default).
pub(crate) fn general(value: f64) -> String {
    if value == 0.0 || !value.is_finite() {
        return format!("{value}");
    }
    let exponent = format!("{value:.5e}");
    let (mantissa, exp) = exponent.split_once('e').expect("exponent form has an 'e'");
    let exp: i32 = exp.parse().expect("exponent is an integer");
    if !(-4..6).contains(&exp) {
        // A signed exponent of at least two digits, as printf writes it.
        return format!("{}e{exp:+03}", trim_zeros(mantissa));
    }
    let decimals = (5 - exp).max(0) as usize;
    trim_zeros(&format!("{value:.decimals$}")).to_string()
}

fn trim_zeros(s: &str) -> &str {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Every writer reads back to the value it wrote: the shortest f32 and f64
    /// literals exactly (and they are float literals), the fixed 8-decimal
    /// forms to half a unit of the 8th decimal, %g to 6 significant digits.
    fn reads_back(v: f64) {
        if !v.is_finite() {
            return;
        }
        let f = v as f32;
        if f.is_finite() {
            let text = f32_literal(v);
            assert!(text.contains('.') || text.contains('e'), "{text}");
            assert!(!text.starts_with("-0.0") || f != 0.0, "{text}");
            assert_eq!(text.parse::<f32>().unwrap(), f, "{text} for {v:e}");
        }
        let text = f64_literal(v);
        assert!(text.contains('.') || text.contains('e'), "{text}");
        let want = if v == 0.0 { 0.0 } else { v };
        assert_eq!(text.parse::<f64>().unwrap(), want, "{text}");
        if v.abs() < 1e12 {
            for text in [fixed(v), fixed_signed(v).trim_start().to_string()] {
                let back: f64 = text.parse().unwrap();
                let ulp = v.abs() * f64::EPSILON * 4.0;
                assert!((back - v).abs() <= 5e-9 + ulp, "{text} for {v:e}");
                let decimals = text.split_once('.').map(|(_, d)| d.len());
                assert_eq!(decimals, Some(8), "{text}");
            }
        }
        let g = general(v);
        let back: f64 = g.parse().unwrap();
        assert!((back - v).abs() <= 5e-6 * v.abs(), "{g} for {v:e}");
    }

    #[test]
    fn edge_values_read_back() {
        let f32_max = f64::from(f32::MAX);
        for v in [
            0.1,
            -0.0,
            f32_max,
            -f32_max,
            f32_max * 1.5,
            5e-324,
            1e-310,
            0.5e-8,
        ] {
            reads_back(v);
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(4096))]

        #[test]
        fn any_bit_pattern_reads_back(bits in any::<u64>()) {
            reads_back(f64::from_bits(bits));
        }

        #[test]
        fn values_of_table_size_read_back(v in -1e3f64..1e3) {
            reads_back(v);
        }
    }

    #[test]
    fn signed_fixed_pads_positive_values() {
        assert_eq!(fixed_signed(0.00581637), " 0.00581637");
        assert_eq!(fixed_signed(-0.11782236), "-0.11782236");
        assert_eq!(fixed_signed(-0.0), "-0.00000000");
        assert_eq!(fixed_signed(-1e-12), "-0.00000000");
        assert_eq!(fixed_signed(0.0), " 0.00000000");
    }

    #[test]
    fn general_matches_printf_g() {
        assert_eq!(general(1.0), "1");
        assert_eq!(general(0.903921234), "0.903921");
        assert_eq!(general(106.857149), "106.857");
        assert_eq!(general(123456.7), "123457");
        assert_eq!(general(1234567.0), "1.23457e+06");
        assert_eq!(general(0.0001234), "0.0001234");
        assert_eq!(general(0.00001234), "1.234e-05");
        assert_eq!(general(-2.5), "-2.5");
        assert_eq!(general(999999.7), "1e+06");
        // Zero and the values without an exponent form are written as they are.
        assert_eq!(general(0.0), "0");
        assert_eq!(general(f64::NAN), "NaN");
        assert_eq!(general(f64::INFINITY), "inf");
        assert_eq!(general(f64::NEG_INFINITY), "-inf");
    }

    #[test]
    fn f64_literals_are_the_shortest_round_trip_with_a_point_or_exponent() {
        assert_eq!(f64_literal(1.0), "1.0");
        assert_eq!(f64_literal(-2.0), "-2.0");
        assert_eq!(f64_literal(0.1), "0.1");
        assert_eq!(f64_literal(1.0 / 3.0), "0.3333333333333333");
        assert_eq!(f64_literal(-1e-300), "-1e-300");
        assert_eq!(f64_literal(6.02214076e23), "6.02214076e23");
        // Zero of either sign is written without one.
        assert_eq!(f64_literal(0.0), "0.0");
        assert_eq!(f64_literal(-0.0), "0.0");
        for v in [0.005_816_370_2, -0.117_822_36, 1e-9, 123_456_789.125] {
            assert_eq!(f64_literal(v).parse::<f64>().unwrap(), v);
        }
    }

    #[test]
    fn general_writes_two_digit_exponents_of_either_sign() {
        assert_eq!(general(1.5e100), "1.5e+100");
        assert_eq!(general(-2.5e-7), "-2.5e-07");
        assert_eq!(general(1e6), "1e+06");
        assert_eq!(general(1e-5), "1e-05");
    }

    #[test]
    fn fixed_has_eight_decimals_and_a_sign_only_when_negative() {
        assert_eq!(fixed(0.70795215), "0.70795215");
        assert_eq!(fixed(-0.29204785), "-0.29204785");
        assert_eq!(fixed(0.0), "0.00000000");
        assert_eq!(fixed(1.0 / 3.0), "0.33333333");
        assert_eq!(fixed(2.0 / 3.0), "0.66666667");
    }
}
