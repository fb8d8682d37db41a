//! 3-D wing kinematics of Section 5.3: rotation sequence, Eq. 5.25 positions with the
//! length-preserving spanwise correction, flapping/plunging (Eqs. 5.26–5.27) and morphing
//! (Eqs. 5.28–5.29), with exact time derivatives for the surface velocity `V_LS` (Eq. 5.6).
//!
//! Frames: `x` points from the leading edge to the trailing edge (downstream), `y` along the
//! right span, `z` up. `X₀` is a point of the undeformed wing with the root leading edge at the
//! origin; twist acts about the leading edge (Section 5.4.2).
//!
//! `[T] = R_y(α) R_x(φ) R_y(β)` with the matrices exactly as printed in Section 5.3,
//! `R_y(θ) = [[cos θ, 0, sin θ], [0, 1, 0], [−sin θ, 0, cos θ]]` (positive θ lowers the trailing
//! edge: nose up) and `R_x(φ) = [[1, 0, 0], [0, cos φ, sin φ], [0, −sin φ, cos φ]]` (positive φ
//! lowers the right tip). A point of the left wing (`y < 0`) is moved as the mirror image of
//! the right one, so that both wings flap symmetrically.

use crate::morphing::ModeShape;
use crate::planar::KinematicsError;
use crate::spline::TimeLaw;

mod adjoint;
pub use adjoint::{FrameAdjoint, MotionParameter};

/// Rotation `R_y(θ)` of Section 5.3 and its derivative `dR_y/dθ`.
pub fn rot_y(theta: f64) -> ([[f64; 3]; 3], [[f64; 3]; 3]) {
    let (s, c) = theta.sin_cos();
    (
        [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]],
        [[-s, 0.0, c], [0.0, 0.0, 0.0], [-c, 0.0, -s]],
    )
}

/// Rotation `R_x(φ)` of Section 5.3 and its derivative `dR_x/dφ`.
pub fn rot_x(phi: f64) -> ([[f64; 3]; 3], [[f64; 3]; 3]) {
    let (s, c) = phi.sin_cos();
    (
        [[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]],
        [[0.0, 0.0, 0.0], [0.0, -s, c], [0.0, -c, -s]],
    )
}

fn matmul(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut r = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
        }
    }
    r
}

fn matvec(a: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    [
        a[0][0] * v[0] + a[0][1] * v[1] + a[0][2] * v[2],
        a[1][0] * v[0] + a[1][1] * v[1] + a[1][2] * v[2],
        a[2][0] * v[0] + a[2][1] * v[1] + a[2][2] * v[2],
    ]
}

/// `[T] = R_y(α) R_x(φ) R_y(β)` and its time derivative for rates `φ̇`, `β̇` (α fixed).
pub fn rotation_sequence(
    alpha: f64,
    phi: f64,
    beta: f64,
    phi_dot: f64,
    beta_dot: f64,
) -> ([[f64; 3]; 3], [[f64; 3]; 3]) {
    let (ra, _) = rot_y(alpha);
    let (rp, drp) = rot_x(phi);
    let (rb, drb) = rot_y(beta);
    let t = matmul(&ra, &matmul(&rp, &rb));
    let d1 = matmul(&ra, &matmul(&drp, &rb));
    let d2 = matmul(&ra, &matmul(&rp, &drb));
    let mut dt = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            dt[i][j] = phi_dot * d1[i][j] + beta_dot * d2[i][j];
        }
    }
    (t, dt)
}

/// Position and velocity of a material point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointState3d {
    /// Position `R(X₀, t)` (Eq. 5.25).
    pub position: [f64; 3],
    /// Velocity `∂R/∂t` (the `dr/dt + ω × r` part of Eq. 5.6, in the ground frame).
    pub velocity: [f64; 3],
}

/// Nodes of the Gauss–Legendre rule used for the length-preserving correction (20 points on
/// `[−1, 1]`; the integrand `√(1 − γ_b'²) − 1` is smooth for `|γ_b'| < 1`, so the rule is exact to
/// round-off for the polynomial mode shapes of Eq. 5.29 at the deflections of Chapter 5).
const GL_N: usize = 20;

fn gauss_legendre() -> ([f64; GL_N], [f64; GL_N]) {
    // Newton iteration on P_n; computed once per call of `new`, cheap (n = 20).
    let mut x = [0.0; GL_N];
    let mut w = [0.0; GL_N];
    let n = GL_N;
    for i in 0..n {
        let mut z = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 0.0;
        for _ in 0..100 {
            let (mut p1, mut p2) = (1.0, 0.0);
            for j in 0..n {
                let p3 = p2;
                p2 = p1;
                p1 = ((2 * j + 1) as f64 * z * p2 - j as f64 * p3) / (j + 1) as f64;
            }
            dp = n as f64 * (z * p1 - p2) / (z * z - 1.0);
            let z1 = z;
            z = z1 - p1 / dp;
            if (z - z1).abs() < 1e-15 {
                break;
            }
        }
        x[i] = z;
        w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
    (x, w)
}

/// Where the fixed root angle α acts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RootPitch {
    /// As printed in Section 5.3: `[T] = R_y(α) R_x(φ) R_y(β)`, α applied last, so it also
    /// tilts the stroke plane (the downstroke moves forward by `sin α`).
    StrokePlane,
    /// `[T] = R_x(φ) R_y(α) R_y(β)`: α is an incidence of the wing about its own spanwise
    /// axis and the stroke plane stays vertical (the set-up of PteraSoftware's flapping
    /// examples, where the root section carries the incidence and the wing flaps about `x`).
    Incidence,
}

/// Prescribed motion of a flapping, plunging, twisting and bending wing (Section 5.3).
#[derive(Debug, Clone)]
pub struct WingKinematics3d {
    span: f64,
    alpha: f64,
    root_pitch: RootPitch,
    flap: TimeLaw,
    plunge: TimeLaw,
    twist: Vec<(ModeShape, TimeLaw)>,
    bend: Vec<(ModeShape, TimeLaw)>,
    gl_x: [f64; GL_N],
    gl_w: [f64; GL_N],
}

/// The state of one point in the wing frame before the rotation (`WingKinematics3d::point`).
struct LocalState {
    /// Span station `|y|`.
    y: f64,
    /// `[β, β̇]`.
    beta: [f64; 2],
    /// Deformed position and its rate.
    xl: [f64; 3],
    xl_dot: [f64; 3],
}

/// Instantaneous scalar state of the laws, evaluated once per time step.
#[derive(Debug, Clone)]
pub struct WingFrame3d {
    /// Flap angle and rate `[φ, φ̇]` (for the adjoint, `adjoint`).
    phi: [f64; 2],
    t: [[f64; 3]; 3],
    dt: [[f64; 3]; 3],
    plunge: [f64; 2],
    twist: Vec<(ModeShape, [f64; 2])>,
    bend: Vec<(ModeShape, [f64; 2])>,
}

impl WingKinematics3d {
    /// A wing of full span `span` (> 0) at fixed root angle `alpha` (rad, |α| < π/2), with flap
    /// angle law `flap` (rad) and plunge law `plunge` (length). No morphing.
    pub fn new(
        span: f64,
        alpha: f64,
        flap: TimeLaw,
        plunge: TimeLaw,
    ) -> Result<Self, KinematicsError> {
        if !(span.is_finite() && span > 0.0) {
            return Err(KinematicsError::OutOfRange {
                field: "span",
                value: span,
                range: "(0, ∞)",
            });
        }
        if !(alpha.is_finite() && alpha.abs() < std::f64::consts::FRAC_PI_2) {
            return Err(KinematicsError::OutOfRange {
                field: "alpha",
                value: alpha,
                range: "(−π/2, π/2)",
            });
        }
        let (gl_x, gl_w) = gauss_legendre();
        Ok(Self {
            span,
            alpha,
            root_pitch: RootPitch::StrokePlane,
            flap,
            plunge,
            twist: Vec::new(),
            bend: Vec::new(),
            gl_x,
            gl_w,
        })
    }

    /// Adds a twist mode `β += β_i(t) F_i(y)` (rad, Eq. 5.28).
    pub fn with_twist(mut self, shape: ModeShape, law: TimeLaw) -> Self {
        self.twist.push((shape, law));
        self
    }

    /// Adds a bending mode `γ_b += γ_{b,i}(t) G_i(y)` (length, Eq. 5.28).
    pub fn with_bending(mut self, shape: ModeShape, law: TimeLaw) -> Self {
        self.bend.push((shape, law));
        self
    }

    /// Chooses where α acts (default [`RootPitch::StrokePlane`], as printed).
    pub fn with_root_pitch(mut self, root_pitch: RootPitch) -> Self {
        self.root_pitch = root_pitch;
        self
    }

    /// Full span `s`.
    pub fn span(&self) -> f64 {
        self.span
    }

    /// Root angle of attack α (rad).
    pub fn alpha(&self) -> f64 {
        self.alpha
    }

    /// True when the wing shape does not change in time (no twist or bending laws that vary),
    /// i.e. the wing is rigid in its body frame.
    pub fn is_rigid(&self) -> bool {
        self.twist
            .iter()
            .chain(self.bend.iter())
            .all(|(_, l)| l.is_zero())
    }

    /// True when the wing only translates (rigid, constant flap angle): then the relative
    /// geometry of the wing and its mirror image never changes and an influence matrix can be
    /// factored once.
    pub fn is_rigid_translation(&self) -> bool {
        self.is_rigid() && self.flap.is_constant()
    }

    /// True when nothing moves (steady flight at fixed α).
    pub fn is_steady(&self) -> bool {
        self.is_rigid() && self.flap.is_constant() && self.plunge.is_constant()
    }

    /// Evaluates the time laws at `t` (call once per step, then [`Self::point`] per node).
    pub fn frame(&self, t: f64) -> WingFrame3d {
        let phi = self.flap.eval(t);
        let (tm, dt) = match self.root_pitch {
            RootPitch::StrokePlane => rotation_sequence(self.alpha, phi[0], 0.0, phi[1], 0.0),
            RootPitch::Incidence => {
                let (rp, drp) = rot_x(phi[0]);
                let (ra, _) = rot_y(self.alpha);
                let d = matmul(&drp, &ra);
                let mut dt = [[0.0; 3]; 3];
                for i in 0..3 {
                    for j in 0..3 {
                        dt[i][j] = phi[1] * d[i][j];
                    }
                }
                (matmul(&rp, &ra), dt)
            }
        };
        let p = self.plunge.eval(t);
        WingFrame3d {
            phi: [phi[0], phi[1]],
            t: tm,
            dt,
            plunge: [p[0], p[1]],
            twist: self
                .twist
                .iter()
                .map(|(s, l)| {
                    let v = l.eval(t);
                    (*s, [v[0], v[1]])
                })
                .collect(),
            bend: self
                .bend
                .iter()
                .map(|(s, l)| {
                    let v = l.eval(t);
                    (*s, [v[0], v[1]])
                })
                .collect(),
        }
    }

    /// `[γ_b', γ̇_b']` (slope and its rate) at `y ≥ 0`.
    fn bend_slope(&self, f: &WingFrame3d, y: f64) -> [f64; 2] {
        let mut s = [0.0; 2];
        for (shape, a) in &f.bend {
            let d = shape.eval(y, self.span)[1];
            s[0] += a[0] * d;
            s[1] += a[1] * d;
        }
        s
    }

    /// Length-preserving correction `γ_b^c(y) = ∫₀^y (√(1 − γ_b'²) − 1) dη` and its rate, so
    /// that the deformed spanwise line `(y + γ_b^c, γ_b)` keeps the arc length `y` from the root.
    pub fn length_correction(&self, f: &WingFrame3d, y: f64) -> Result<[f64; 2], KinematicsError> {
        if f.bend.is_empty() || y == 0.0 {
            return Ok([0.0, 0.0]);
        }
        let (mut c, mut dc) = (0.0, 0.0);
        for k in 0..GL_N {
            let eta = 0.5 * y * (self.gl_x[k] + 1.0);
            let [g, dg] = self.bend_slope(f, eta);
            let r = 1.0 - g * g;
            if r <= 0.0 {
                return Err(KinematicsError::OutOfRange {
                    field: "bending slope |dγ_b/dy|",
                    value: g.abs(),
                    range: "[0, 1)",
                });
            }
            let sq = r.sqrt();
            c += self.gl_w[k] * (sq - 1.0);
            dc += self.gl_w[k] * (-g * dg / sq);
        }
        Ok([0.5 * y * c, 0.5 * y * dc])
    }

    /// The local twist `[β, β̇]` at the point's span station and its deformed position
    /// `X₀ + γ_b^c i_y + γ_b i_z` in the wing frame with its rate (Eq. 5.25 before `[T]`), for
    /// the right-wing image of `x0`.
    fn local_state(&self, f: &WingFrame3d, x0: [f64; 3]) -> Result<LocalState, KinematicsError> {
        let y = x0[1].abs();
        let (mut beta, mut beta_dot) = (0.0, 0.0);
        for (shape, a) in &f.twist {
            let v = shape.eval(y, self.span)[0];
            beta += a[0] * v;
            beta_dot += a[1] * v;
        }
        let (mut gb, mut gb_dot) = (0.0, 0.0);
        for (shape, a) in &f.bend {
            let v = shape.eval(y, self.span)[0];
            gb += a[0] * v;
            gb_dot += a[1] * v;
        }
        let [gc, gc_dot] = self.length_correction(f, y)?;
        Ok(LocalState {
            y,
            beta: [beta, beta_dot],
            xl: [x0[0], y + gc, x0[2] + gb],
            xl_dot: [0.0, gc_dot, gb_dot],
        })
    }

    /// Position and velocity (Eq. 5.25 and its exact time derivative) of the material point
    /// `x0` of the undeformed wing, with frame `f = self.frame(t)`.
    pub fn point(&self, f: &WingFrame3d, x0: [f64; 3]) -> Result<PointState3d, KinematicsError> {
        let mirror = x0[1] < 0.0;
        let LocalState {
            beta: [beta, beta_dot],
            xl,
            xl_dot,
            ..
        } = self.local_state(f, x0)?;
        let (t, dt) = if f.twist.is_empty() {
            (f.t, f.dt)
        } else {
            // f.t is [T] without the twist (β = 0), f.dt its rate; append the local twist R_y(β).
            let (rb, drb) = rot_y(beta);
            let t = matmul(&f.t, &rb);
            let d = matmul(&f.dt, &rb);
            let d2 = matmul(&f.t, &drb);
            let mut dt = [[0.0; 3]; 3];
            for i in 0..3 {
                for j in 0..3 {
                    dt[i][j] = d[i][j] + beta_dot * d2[i][j];
                }
            }
            (t, dt)
        };
        let r = matvec(&t, xl);
        let a = matvec(&dt, xl);
        let b = matvec(&t, xl_dot);
        let mut position = [r[0], r[1], r[2] + f.plunge[0]];
        let mut velocity = [a[0] + b[0], a[1] + b[1], a[2] + b[2] + f.plunge[1]];
        if mirror {
            position[1] = -position[1];
            velocity[1] = -velocity[1];
        }
        Ok(PointState3d { position, velocity })
    }
}
