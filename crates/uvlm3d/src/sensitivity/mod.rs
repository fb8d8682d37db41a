//! Exact design sensitivities of the 3-D UVLM by the discrete adjoint of its time march.
//!
//! ## What is differentiated
//! A functional of the load history, `J = Σ_n Σ_c w_{n,c} C_c(t_n)` with `C = (C_L, C_T, C_P,
//! C_P,flight)` of one [`LoadMethod`] ([`Functional`]; cycle means are the weights `1/N` over
//! the window, [`cycle_mean_gradients`]), with respect to every parameter of the wing motion
//! ([`kinematics::wing3d::MotionParameter`]: the root angle, the flapping and plunging laws'
//! means, amplitudes and phases, the morphing laws' amplitudes and phases or spline
//! breakpoints). The derivative is that of the discrete model exactly as
//! [`UnsteadyVlm`](crate::UnsteadyVlm) computes it (the "discrete adjoint"): the same lattice,
//! the same trailing-row placement, the same regularised cores, the same explicit-Euler wake
//! convection (free wake) or rigid translation (prescribed wake), the same load formulas.
//! Nothing is approximated; the only non-differentiable points are those of the model itself
//! (a core's cut-off radius, the Rankine core's edge `h = r_c`), where the one-sided
//! derivative of the branch taken is returned.
//!
//! ## The adjoint equations (notation of Sections 5.1–5.2)
//! Step `n` maps the wing state to `X_n` (ring nodes, with the trailing row moved by the
//! step's travel), the panel frames `(P_k, V_k, n_k, τ_k, A_k, b_k, c_k)` (Eqs. 5.1–5.2), the
//! circulations `Γ_n = A_n⁻¹ b_n` (Eq. 5.7, `b_i = −(V∞ − V_LS + V_W(P_i))·n_i`), the wake
//! `W_n` (Eqs. 5.9–5.10, then a new row on the trailing edge with the previous step's
//! trailing-edge `Γ`) and the loads `C_n` (Eqs. 5.11–5.24). The sweep runs `n = N−1 … 0`
//! carrying the adjoints `Γ̄_n`, `X̄_n`, `W̄_n` and the wake strengths' `γ̄`:
//! 1. `C̄_n = w_n` → reverse of the load formulas (`loads.rs`): `Γ̄_n`, `Γ̄_{n−1}` (the rate
//!    terms), the frames', nodes' and node velocities' adjoints, and the adjoints of the
//!    induced velocities the loads read (at the control points and the segment midpoints);
//!    those go through the reverse of the Biot–Savart sums (`biot_savart.rs`, built on
//!    `uvlm_core::SegmentTangent`) onto the targets, the sources' nodes and strengths.
//! 2. `λ_n = A_n⁻ᵀ Γ̄_n` (the step's influence matrix, refactored), then `b̄_n = λ_n` and
//!    `Ā_n = −λ_n Γ_nᵀ`, i.e. the reverse of `P ↦ −λ_i n_i·V_bound(P_i; Γ_n)` with `Γ_n` held
//!    fixed, and `n̄_i −= λ_i (V∞ − V_LS + V_W)_i + λ_i V_bound(P_i)`.
//! 3. The newest wake row is the trailing row: its adjoint joins `X̄_n`.
//! 4. Reverse of the wing motion (`kinematics::wing3d::WingKinematics3d::point_vjp`, then
//!    `frame_vjp`): `X̄_n`, the frames' and the control points' adjoints become `∂J/∂p`.
//! 5. Reverse of the convection `W_n = W_{n−1} + Δt (V∞ + V(W_{n−1}))`: `W̄_{n−1} = W̄_n +
//!    Δt (∂V/∂W)ᵀ W̄_n`, with the bound lattice of step `n − 1` among the sources (so
//!    `X̄_{n−1}`, `Γ̄_{n−1}` gain terms), and the shed row's `γ̄` → `Γ̄_{n−1}` of the rings it
//!    came from.
//!
//! The forward run stores each step's nodes, frames, circulations, induced velocities and
//! wake positions (memory `O(N_steps · N_wake)`), and refactors each step's matrix in the
//! sweep. Tip shedding is not differentiated ([`Uvlm3dError::OutOfRange`] on
//! `tip_shedding`).

mod biot_savart;
mod loads;
mod sheet;
mod sweep;

use kinematics::wing3d::{MotionParameter, WingKinematics3d};

use crate::error::Uvlm3dError;
use crate::geometry::WingGeometry;
use crate::loads::{Coefficients, LoadMethod};
use crate::solver::{SimulationConfig, StepRecord};

/// A linear functional of the load history: `J = Σ_n w[n]·(C_L, C_T, C_P, C_P,flight)(t_n)`
/// with the coefficients of `method`.
#[derive(Debug, Clone, PartialEq)]
pub struct Functional {
    /// Load method whose coefficients are weighted.
    pub method: LoadMethod,
    /// Per step (`steps` entries) the weights of `C_L`, `C_T`, `C_P`, `C_P,flight`.
    pub weights: Vec<[f64; 4]>,
}

impl Functional {
    /// `J` of the load history `history`.
    pub fn value(&self, history: &[StepRecord]) -> f64 {
        history
            .iter()
            .zip(&self.weights)
            .map(|(r, w)| {
                let c = coefficients(r, self.method);
                w[0] * c.cl + w[1] * c.ct + w[2] * c.cp + w[3] * c.cp_flight
            })
            .sum()
    }
}

/// Values and gradients of a set of functionals.
#[derive(Debug, Clone, PartialEq)]
pub struct FunctionalGradients {
    /// The forward run's load history.
    pub history: Vec<StepRecord>,
    /// The motion parameters, in gradient order.
    pub parameters: Vec<MotionParameter>,
    /// Per functional, `J`.
    pub values: Vec<f64>,
    /// Per functional, `∂J/∂p` for every parameter.
    pub gradients: Vec<Vec<f64>>,
}

fn coefficients(r: &StepRecord, m: LoadMethod) -> Coefficients {
    match m {
        LoadMethod::KatzPlotkin => r.katz_plotkin,
        LoadMethod::KuttaJoukowski => r.kutta_joukowski,
    }
}

/// Runs the simulation of `geom` moving by `kin` with `cfg` and returns the value and the
/// exact gradient of every functional with respect to every motion parameter
/// ([`WingKinematics3d::parameters`]), by one forward run and one backward sweep for all
/// functionals together.
///
/// Errors: those of the simulation; `functionals` empty or with a weight list not of length
/// `cfg.steps` or with non-finite weights; tip shedding (not differentiated).
pub fn functional_gradients(
    geom: WingGeometry,
    kin: WingKinematics3d,
    cfg: SimulationConfig,
    functionals: &[Functional],
) -> Result<FunctionalGradients, Uvlm3dError> {
    if functionals.is_empty() {
        return Err(Uvlm3dError::OutOfRange {
            field: "functionals.len()",
            value: 0.0,
            range: "[1, ∞)",
        });
    }
    for f in functionals {
        if f.weights.len() != cfg.steps {
            return Err(Uvlm3dError::OutOfRange {
                field: "functional weights length",
                value: f.weights.len() as f64,
                range: "equal to the number of steps",
            });
        }
        if let Some(w) = f.weights.iter().flatten().find(|w| !w.is_finite()) {
            return Err(Uvlm3dError::OutOfRange {
                field: "functional weight",
                value: *w,
                range: "finite",
            });
        }
    }
    if cfg.tip_shedding {
        return Err(Uvlm3dError::OutOfRange {
            field: "tip_shedding",
            value: 1.0,
            range: "false (tip shedding is not differentiated)",
        });
    }
    let parameters = kin.parameters();
    let rec = sweep::record(geom, kin, cfg)?;
    let gradients = sweep::sweep(&rec, functionals)?;
    let history = sweep::records(&rec).to_vec();
    let values = functionals.iter().map(|f| f.value(&history)).collect();
    Ok(FunctionalGradients {
        history,
        parameters,
        values,
        gradients,
    })
}

/// One cycle-mean coefficient ([`cycle_mean_gradients`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MeanCoefficient {
    /// `C̄_L`.
    Cl,
    /// `C̄_T`.
    Ct,
    /// `C̄_P` (work against the flapping and morphing motion).
    Cp,
    /// `C̄_P,flight` (Eq. 5.21 with forward flight).
    CpFlight,
}

impl MeanCoefficient {
    /// All four, in the order of [`MeanGradients::d_mean`].
    pub const ALL: [MeanCoefficient; 4] = [
        MeanCoefficient::Cl,
        MeanCoefficient::Ct,
        MeanCoefficient::Cp,
        MeanCoefficient::CpFlight,
    ];
    fn index(self) -> usize {
        self as usize
    }
}

/// Cycle means and their gradients.
#[derive(Debug, Clone, PartialEq)]
pub struct MeanGradients {
    /// The motion parameters, in gradient order.
    pub parameters: Vec<MotionParameter>,
    /// Means over the window of the chosen method's coefficients (all four, whatever was
    /// differentiated).
    pub mean: Coefficients,
    /// Gradients of `C̄_L`, `C̄_T`, `C̄_P`, `C̄_P,flight`; empty for a coefficient not asked
    /// for.
    pub d_mean: [Vec<f64>; 4],
    /// The forward run's load history.
    pub history: Vec<StepRecord>,
}

impl MeanGradients {
    /// `η = C̄_T/C̄_P` (Eq. 5.24) and its gradient (needs `Ct` and `Cp`).
    pub fn eta(&self) -> (f64, Vec<f64>) {
        self.ratio(2)
    }
    /// `η = C̄_T/C̄_P,flight` (Eq. 5.24 with Eq. 5.21's forward-flight power) and its gradient
    /// (needs `Ct` and `CpFlight`).
    pub fn eta_flight(&self) -> (f64, Vec<f64>) {
        self.ratio(3)
    }
    fn ratio(&self, den: usize) -> (f64, Vec<f64>) {
        let (t, p) = (self.mean.ct, [self.mean.cp, self.mean.cp_flight][den - 2]);
        let g = self.d_mean[1]
            .iter()
            .zip(&self.d_mean[den])
            .map(|(dt, dp)| dt / p - t * dp / (p * p))
            .collect();
        (t / p, g)
    }
}

/// Means of the coefficients of `method` over the steps with `t ∈ [t0, t1)` (as
/// [`crate::cycle_mean`] selects them) and the exact gradients of those in `outputs`, by one
/// forward run and one backward sweep ([`functional_gradients`], one functional per output:
/// the sweep's cost grows with their number).
pub fn cycle_mean_gradients(
    geom: WingGeometry,
    kin: WingKinematics3d,
    cfg: SimulationConfig,
    method: LoadMethod,
    window: (f64, f64),
    outputs: &[MeanCoefficient],
) -> Result<MeanGradients, Uvlm3dError> {
    let (t0, t1) = window;
    let sel: Vec<bool> = (0..cfg.steps)
        .map(|n| {
            let t = n as f64 * cfg.dt;
            t >= t0 - 1e-12 && t < t1 - 1e-12
        })
        .collect();
    let count = sel.iter().filter(|s| **s).count();
    if count == 0 {
        return Err(Uvlm3dError::OutOfRange {
            field: "mean window",
            value: t0,
            range: "containing at least one step time",
        });
    }
    let w = 1.0 / count as f64;
    let weights = |c: usize| -> Vec<[f64; 4]> {
        sel.iter()
            .map(|&s| {
                let mut v = [0.0; 4];
                if s {
                    v[c] = w;
                }
                v
            })
            .collect()
    };
    // the four means always (their values), the asked ones differentiated
    let mut functionals: Vec<Functional> = outputs
        .iter()
        .map(|o| Functional {
            method,
            weights: weights(o.index()),
        })
        .collect();
    if functionals.is_empty() {
        functionals.push(Functional {
            method,
            weights: weights(0),
        });
    }
    let r = functional_gradients(geom, kin, cfg, &functionals)?;
    let mean_of = |c: usize| {
        Functional {
            method,
            weights: weights(c),
        }
        .value(&r.history)
    };
    let mean = Coefficients {
        cl: mean_of(0),
        ct: mean_of(1),
        cp: mean_of(2),
        cp_flight: mean_of(3),
    };
    let mut d_mean: [Vec<f64>; 4] = Default::default();
    for (o, g) in outputs.iter().zip(r.gradients) {
        d_mean[o.index()] = g;
    }
    Ok(MeanGradients {
        parameters: r.parameters,
        mean,
        d_mean,
        history: r.history,
    })
}
