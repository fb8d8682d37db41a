//! A scalar root finder for the studies' one-dimensional solves (trim angles, critical
//! parameters).

/// Brent's root finder (inverse quadratic interpolation safeguarded by bisection; R. P. Brent,
/// *Algorithms for Minimization without Derivatives*, 1973, ch. 4) on a bracket `[a₀, b₀]`
/// with the values `f(a₀)`, `f(b₀)` of opposite signs (or one of them zero, which is returned).
/// Stops when the bracket is below `rel_tol · max(|b|, 1e-3 |b₀ − a₀|)` (the floor lets a root
/// at 0 terminate) or `f = 0`, after at most 200 evaluations. The caller checks the bracket;
/// an error of `f` is passed on.
pub fn brent<E, F: FnMut(f64) -> Result<f64, E>>(
    mut f: F,
    (a0, fa0): (f64, f64),
    (b0, fb0): (f64, f64),
    rel_tol: f64,
) -> Result<f64, E> {
    let (mut a, mut fa, mut b, mut fb) = (a0, fa0, b0, fb0);
    if fa == 0.0 {
        return Ok(a);
    }
    if fb == 0.0 {
        return Ok(b);
    }
    let floor = 1e-3 * (b0 - a0).abs();
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..200 {
        if fb.signum() == fc.signum() {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        // Relative tolerance, with an absolute floor of 1e-3 of the initial bracket so that a
        // root at μ = 0 terminates.
        let tol = 0.5 * rel_tol * b.abs().max(floor) + f64::MIN_POSITIVE;
        let m = 0.5 * (c - b);
        if m.abs() <= tol || fb == 0.0 {
            return Ok(b);
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol { d } else { tol * m.signum() };
        fb = f(b)?;
    }
    Ok(b)
}

#[cfg(test)]
mod tests {
    use super::brent;

    #[test]
    fn finds_the_root_of_a_cubic_and_a_root_at_zero() {
        // x³ − 2x − 5 = 0 (Newton's example): 2.0945514815423265
        let f = |x: f64| Ok::<f64, ()>(x * x * x - 2.0 * x - 5.0);
        let r = brent(f, (2.0, f(2.0).unwrap()), (3.0, f(3.0).unwrap()), 1e-14).unwrap();
        assert!((r - 2.094_551_481_542_326_5).abs() < 1e-13, "{r}");
        let g = |x: f64| Ok::<f64, ()>(x.sin());
        let r = brent(g, (-1.0, g(-1.0).unwrap()), (0.5, g(0.5).unwrap()), 1e-12).unwrap();
        assert!(r.abs() < 1e-14, "{r}");
    }

    #[test]
    fn an_error_of_the_function_is_passed_on() {
        let f = |x: f64| if x > 0.7 { Err("out") } else { Ok(x - 0.9) };
        assert_eq!(brent(f, (0.0, -0.9), (1.0, 0.1), 1e-12), Err("out"));
    }
}
