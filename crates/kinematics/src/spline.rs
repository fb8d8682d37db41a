//! Scalar time laws for the 3-D wing modes (Section 5.3.1, Section 5.5.4): trigonometric laws
//! (Eq. 5.26) and periodic cubic splines through `m` equally spaced breakpoints (Figure 5.10),
//! both with exact first and second time derivatives.

use std::f64::consts::TAU;

use crate::planar::KinematicsError;

fn finite(field: &'static str, value: f64) -> Result<f64, KinematicsError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(KinematicsError::NotFinite { field, value })
    }
}

fn positive(field: &'static str, value: f64) -> Result<f64, KinematicsError> {
    finite(field, value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(KinematicsError::OutOfRange {
            field,
            value,
            range: "(0, ∞)",
        })
    }
}

/// A C² periodic cubic spline `q(t)` of period `T` through `m ≥ 3` equally spaced breakpoints
/// `q(iT/m) = q_i`, `i = 0..m−1` (the value at `t = T` is `q_0` again: Table 5.6's "first and
/// eighth are equal").
///
/// The second derivatives `M_i` at the knots solve the cyclic tridiagonal system
/// `M_{i−1} + 4M_i + M_{i+1} = 6(q_{i+1} − 2q_i + q_{i−1})/h²` (indices mod `m`), which makes
/// `q`, `q̇` and `q̈` continuous and periodic.
#[derive(Debug, Clone, PartialEq)]
pub struct PeriodicSpline {
    period: f64,
    h: f64,
    q: Vec<f64>,
    m2: Vec<f64>,
}

impl PeriodicSpline {
    /// Spline of period `period` (> 0) through `values` (at least 3, finite).
    pub fn new(period: f64, values: &[f64]) -> Result<Self, KinematicsError> {
        positive("period", period)?;
        let m = values.len();
        if m < 3 {
            return Err(KinematicsError::OutOfRange {
                field: "values.len()",
                value: m as f64,
                range: "[3, ∞)",
            });
        }
        for &v in values {
            finite("values", v)?;
        }
        let h = period / m as f64;
        let rhs: Vec<f64> = (0..m)
            .map(|i| {
                let qm = values[(i + m - 1) % m];
                let qp = values[(i + 1) % m];
                6.0 * (qp - 2.0 * values[i] + qm) / (h * h)
            })
            .collect();
        let m2 = solve_cyclic(m, &rhs);
        Ok(Self {
            period,
            h,
            q: values.to_vec(),
            m2,
        })
    }

    /// Period `T`.
    pub fn period(&self) -> f64 {
        self.period
    }

    /// Breakpoint values `q_i`.
    pub fn values(&self) -> &[f64] {
        &self.q
    }

    /// `[q(t), q̇(t), q̈(t)]`, for any real `t` (wrapped into one period).
    pub fn eval(&self, t: f64) -> [f64; 3] {
        let (i, j, a, b) = self.interval(t);
        let h = self.h;
        let (mi, mj) = (self.m2[i], self.m2[j]);
        let (qi, qj) = (self.q[i], self.q[j]);
        let q = mi * a * a * a / (6.0 * h)
            + mj * b * b * b / (6.0 * h)
            + (qi / h - mi * h / 6.0) * a
            + (qj / h - mj * h / 6.0) * b;
        let dq = -mi * a * a / (2.0 * h) + mj * b * b / (2.0 * h) - (qi / h - mi * h / 6.0)
            + (qj / h - mj * h / 6.0);
        let ddq = mi * a / h + mj * b / h;
        [q, dq, ddq]
    }

    /// `[∂q(t)/∂q_l, ∂q̇(t)/∂q_l]` for every breakpoint value `q_l` (the spline is linear in
    /// them), appended to `out`.
    ///
    /// The knot curvatures are `M = S q` with `S` the inverse of the cyclic matrix times the
    /// periodic second difference; both are circulant, so `S_il = s_{(i−l) mod m}` with `s`
    /// the curvatures of the spline through the unit breakpoint vector `e_0`.
    pub fn value_derivatives(&self, t: f64, out: &mut Vec<[f64; 2]>) {
        let m = self.q.len();
        let h = self.h;
        let mut r = vec![0.0; m];
        r[0] = -12.0 / (h * h);
        r[1] += 6.0 / (h * h);
        r[m - 1] += 6.0 / (h * h);
        let s = solve_cyclic(m, &r);
        let (i, j, a, b) = self.interval(t);
        for l in 0..m {
            let (sil, sjl) = (s[(i + m - l) % m], s[(j + m - l) % m]);
            let (di, dj) = (f64::from(u8::from(i == l)), f64::from(u8::from(j == l)));
            let dq = sil * (a * a * a / (6.0 * h) - h * a / 6.0)
                + sjl * (b * b * b / (6.0 * h) - h * b / 6.0)
                + di * a / h
                + dj * b / h;
            let ddq = sil * (h / 6.0 - a * a / (2.0 * h)) + sjl * (b * b / (2.0 * h) - h / 6.0)
                - di / h
                + dj / h;
            out.push([dq, ddq]);
        }
    }

    /// Interval of `t`: left knot `i`, right knot `j`, distances `a` to the right knot and `b`
    /// to the left one.
    fn interval(&self, t: f64) -> (usize, usize, f64, f64) {
        let m = self.q.len();
        let tau = t.rem_euclid(self.period);
        let mut i = (tau / self.h).floor() as usize;
        if i >= m {
            i = m - 1;
        }
        let a = (i as f64 + 1.0) * self.h - tau;
        let b = tau - i as f64 * self.h;
        (i, (i + 1) % m, a, b)
    }
}

/// Solves the cyclic system `x_{i−1} + 4x_i + x_{i+1} = r_i` (Sherman–Morrison on the Thomas
/// algorithm; the matrix is strictly diagonally dominant, so no pivoting is needed).
fn solve_cyclic(m: usize, r: &[f64]) -> Vec<f64> {
    // A = B + u vᵀ with u = (γ, 0, …, 0, 1), v = (1, 0, …, 0, 1/γ), γ = −4.
    let gamma = -4.0;
    let mut diag = vec![4.0; m];
    diag[0] -= gamma;
    diag[m - 1] -= 1.0 / gamma;
    let thomas = |d: &[f64], rhs: &[f64]| -> Vec<f64> {
        let mut c = vec![0.0; m];
        let mut x = vec![0.0; m];
        c[0] = 1.0 / d[0];
        x[0] = rhs[0] / d[0];
        for i in 1..m {
            let den = d[i] - c[i - 1];
            c[i] = 1.0 / den;
            x[i] = (rhs[i] - x[i - 1]) / den;
        }
        for i in (0..m - 1).rev() {
            x[i] -= c[i] * x[i + 1];
        }
        x
    };
    let y = thomas(&diag, r);
    let mut u = vec![0.0; m];
    u[0] = gamma;
    u[m - 1] = 1.0;
    let z = thomas(&diag, &u);
    let vy = y[0] + y[m - 1] / gamma;
    let vz = z[0] + z[m - 1] / gamma;
    let f = vy / (1.0 + vz);
    y.iter().zip(&z).map(|(a, b)| a - f * b).collect()
}

/// A parameter of a [`TimeLaw`] (see [`TimeLaw::parameters`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum LawParameter {
    /// The value of a [`TimeLaw::Constant`].
    Value,
    /// The mean `M` of a [`TimeLaw::Trig`].
    Mean,
    /// The amplitude `A` of a [`TimeLaw::Trig`].
    Amplitude,
    /// The phase `ψ` (rad) of a [`TimeLaw::Trig`].
    Phase,
    /// The breakpoint value `q_i` of a [`TimeLaw::Spline`].
    Breakpoint(usize),
}

/// Time law of one wing degree of freedom (flap angle, plunge, modal twist or bending amplitude).
#[derive(Debug, Clone, PartialEq)]
pub enum TimeLaw {
    /// `q(t) = value`.
    Constant(f64),
    /// Eq. 5.26: `q(t) = M + A sin(2π f t + ψ)`, `f` in cycles per unit time.
    Trig {
        /// Mean `M`.
        mean: f64,
        /// Amplitude `A`.
        amplitude: f64,
        /// Frequency `f` (cycles per unit time; the reduced frequency is `k = 2π f c/(2U)`).
        frequency: f64,
        /// Phase `ψ` (rad).
        phase: f64,
    },
    /// Periodic cubic spline through equally spaced breakpoints (Section 5.5.4).
    Spline(PeriodicSpline),
}

impl TimeLaw {
    /// Eq. 5.26 law, checked (finite parameters, `frequency ≥ 0`).
    pub fn trig(
        mean: f64,
        amplitude: f64,
        frequency: f64,
        phase: f64,
    ) -> Result<Self, KinematicsError> {
        finite("mean", mean)?;
        finite("amplitude", amplitude)?;
        finite("frequency", frequency)?;
        if frequency < 0.0 {
            return Err(KinematicsError::OutOfRange {
                field: "frequency",
                value: frequency,
                range: "[0, ∞)",
            });
        }
        finite("phase", phase)?;
        Ok(TimeLaw::Trig {
            mean,
            amplitude,
            frequency,
            phase,
        })
    }

    /// `[q, q̇, q̈]` at time `t`.
    pub fn eval(&self, t: f64) -> [f64; 3] {
        match self {
            TimeLaw::Constant(v) => [*v, 0.0, 0.0],
            TimeLaw::Trig {
                mean,
                amplitude,
                frequency,
                phase,
            } => {
                let w = TAU * frequency;
                let (s, c) = (w * t + phase).sin_cos();
                [
                    mean + amplitude * s,
                    amplitude * w * c,
                    -amplitude * w * w * s,
                ]
            }
            TimeLaw::Spline(s) => s.eval(t),
        }
    }

    /// The parameters of the law that design sensitivities are taken with respect to (the
    /// frequency is not one: it sets the period of the whole simulation).
    pub fn parameters(&self) -> Vec<LawParameter> {
        match self {
            TimeLaw::Constant(_) => vec![LawParameter::Value],
            TimeLaw::Trig { .. } => vec![
                LawParameter::Mean,
                LawParameter::Amplitude,
                LawParameter::Phase,
            ],
            TimeLaw::Spline(s) => (0..s.values().len())
                .map(LawParameter::Breakpoint)
                .collect(),
        }
    }

    /// `[∂q(t)/∂p, ∂q̇(t)/∂p]` for every parameter `p` of [`Self::parameters`], in that order,
    /// appended to `out` (exact: Eq. 5.26 differentiated by hand, the spline by linearity).
    pub fn parameter_derivatives(&self, t: f64, out: &mut Vec<[f64; 2]>) {
        match self {
            TimeLaw::Constant(_) => out.push([1.0, 0.0]),
            TimeLaw::Trig {
                amplitude,
                frequency,
                phase,
                ..
            } => {
                let w = TAU * frequency;
                let (s, c) = (w * t + phase).sin_cos();
                out.push([1.0, 0.0]);
                out.push([s, w * c]);
                out.push([amplitude * c, -amplitude * w * s]);
            }
            TimeLaw::Spline(s) => s.value_derivatives(t, out),
        }
    }

    /// True when the law is identically zero (lets solvers skip work).
    pub fn is_zero(&self) -> bool {
        match self {
            TimeLaw::Constant(v) => *v == 0.0,
            TimeLaw::Trig {
                mean, amplitude, ..
            } => *mean == 0.0 && *amplitude == 0.0,
            TimeLaw::Spline(s) => s.values().iter().all(|v| *v == 0.0),
        }
    }

    /// True when the law does not depend on time.
    pub fn is_constant(&self) -> bool {
        match self {
            TimeLaw::Constant(_) => true,
            TimeLaw::Trig {
                amplitude,
                frequency,
                ..
            } => *amplitude == 0.0 || *frequency == 0.0,
            TimeLaw::Spline(s) => s.values().windows(2).all(|w| w[0] == w[1]),
        }
    }
}

/// Frequency `f` (cycles per unit time) of reduced frequency `k = ωc/(2U)`, `ω = 2πf`
/// (Eq. 5.27's `k = ω(c/2)/U_c` with `ω` the angular frequency).
pub fn frequency_from_reduced(k: f64, chord: f64, speed: f64) -> f64 {
    k * speed / (std::f64::consts::PI * chord)
}
