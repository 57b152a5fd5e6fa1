//! Gauss–Legendre quadrature on [-1, 1].

/// Nodes (ascending) and weights of the `n`-point Gauss–Legendre rule on [-1, 1].
///
/// Newton's method on the Legendre polynomial P_n from the asymptotic guess
/// cos(π(i + ¾)/(n + ½)), iterated until the step is below 1e-14. The steps and
/// their order follow the reference tool exactly, so its wavelengths and
/// weights are reproduced to the last bit.
pub(crate) fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    const EPS: f64 = 1e-14;
    const MAX_STEPS: usize = 100;
    let mut x = vec![0.0; n];
    let mut w = vec![0.0; n];
    let nf = n as f64;
    for i in 0..n.div_ceil(2) {
        let mut z = (std::f64::consts::PI * (i as f64 + 0.75) / (nf + 0.5)).cos();
        // From that guess Newton's method converges in a handful of steps; a
        // bounded loop turns a step that never converges into a panic, not a hang.
        'newton: {
            for _ in 0..MAX_STEPS {
                // Three-term recurrence for P_n(z) (p1) and P_{n-1}(z) (p2).
                let mut p1 = 1.0;
                let mut p2 = 0.0;
                for j in 0..n {
                    let p3 = p2;
                    p2 = p1;
                    let jf = j as f64;
                    p1 = ((2.0 * jf + 1.0) * z * p2 - jf * p3) / (jf + 1.0);
                }
                let pp = nf * (z * p1 - p2) / (z * z - 1.0);
                z -= p1 / pp;
                if (p1 / pp).abs() <= EPS {
                    x[i] = -z;
                    x[n - 1 - i] = z;
                    w[i] = 2.0 / ((1.0 - z * z) * pp * pp);
                    w[n - 1 - i] = w[i];
                    break 'newton;
                }
            }
            panic!("Gauss-Legendre node {i} of {n} did not converge in {MAX_STEPS} Newton steps");
        }
    }
    (x, w)
}

#[cfg(test)]
mod tests {
    use super::gauss_legendre;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-14
    }

    #[test]
    fn two_points_are_plus_and_minus_one_over_root_three() {
        let (x, w) = gauss_legendre(2);
        assert!((x[1] - 1.0 / 3f64.sqrt()).abs() < 1e-15 && (x[0] + x[1]).abs() < 1e-15);
        assert!((w[0] - 1.0).abs() < 1e-15 && (w[1] - 1.0).abs() < 1e-15);
    }

    #[test]
    fn three_and_four_points_match_closed_forms() {
        let (x, w) = gauss_legendre(3);
        let r = (3.0f64 / 5.0).sqrt();
        assert!(close(x[0], -r) && close(x[1], 0.0) && close(x[2], r));
        assert!(close(w[0], 5.0 / 9.0) && close(w[1], 8.0 / 9.0) && close(w[2], 5.0 / 9.0));

        let (x, w) = gauss_legendre(4);
        let inner = (3.0 / 7.0 - 2.0 / 7.0 * (6.0f64 / 5.0).sqrt()).sqrt();
        let outer = (3.0 / 7.0 + 2.0 / 7.0 * (6.0f64 / 5.0).sqrt()).sqrt();
        let w_inner = (18.0 + 30.0f64.sqrt()) / 36.0;
        let w_outer = (18.0 - 30.0f64.sqrt()) / 36.0;
        assert!(close(x[0], -outer) && close(x[1], -inner));
        assert!(close(x[2], inner) && close(x[3], outer));
        assert!(close(w[0], w_outer) && close(w[1], w_inner));
        assert!(close(w[2], w_inner) && close(w[3], w_outer));
    }

    #[test]
    fn five_points_match_tabulated_values() {
        // Abramowitz & Stegun, Handbook of Mathematical Functions, Table 25.4.
        let (x, w) = gauss_legendre(5);
        let nodes = [0.906179845938664, 0.538469310105683, 0.0];
        let weights = [0.236926885056189, 0.478628670499366, 0.568888888888889];
        for k in 0..3 {
            assert!((x[4 - k] - nodes[k]).abs() < 1e-14);
            assert!((x[k] + nodes[k]).abs() < 1e-14);
            assert!((w[k] - weights[k]).abs() < 1e-14);
        }
    }

    #[test]
    fn rules_integrate_polynomials_exactly_and_sum_to_two() {
        for n in [3, 6, 8, 17, 64, 1024] {
            let (x, w) = gauss_legendre(n);
            assert!(
                x.windows(2).all(|p| p[0] < p[1]),
                "nodes ascend for n = {n}"
            );
            assert!((w.iter().sum::<f64>() - 2.0).abs() < 1e-12, "n = {n}");
            // ∫ x^(2n-2) dx over [-1, 1] = 2 / (2n - 1), exact for an n-point rule.
            let k = (2 * n - 2).min(40) as i32;
            let approx: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(k)).sum();
            assert!((approx - 2.0 / (k as f64 + 1.0)).abs() < 1e-12, "n = {n}");
        }
    }
}
