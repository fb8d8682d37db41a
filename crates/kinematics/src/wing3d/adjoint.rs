//! Reverse-mode (adjoint) derivatives of the wing kinematics with respect to the parameters of
//! its time laws, for the design sensitivities of the 3-D UVLM.
//!
//! A point's state (Eq. 5.25 and its time derivative) depends on the parameters only through
//! the scalars of one [`WingFrame3d`]: the root angle α, the flap angle and rate `φ, φ̇`, the
//! plunge and its rate, and each twist and bending mode's amplitude and rate. The reverse of
//! [`WingKinematics3d::point`] ([`WingKinematics3d::point_vjp`]) maps adjoints of positions and
//! velocities onto those scalars ([`FrameAdjoint`]); the reverse of [`WingKinematics3d::frame`]
//! ([`WingKinematics3d::frame_vjp`]) maps them onto the law parameters. Everything is
//! differentiated exactly (no differences): the rotation sequence by its factors' derivatives,
//! the length-preserving correction through its Gauss–Legendre rule.

use super::{GL_N, LocalState, WingFrame3d, WingKinematics3d, matmul};
use crate::planar::KinematicsError;
use crate::spline::{LawParameter, TimeLaw};

/// A parameter of the wing motion (see [`WingKinematics3d::parameters`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MotionParameter {
    /// The fixed root angle α (rad).
    Alpha,
    /// A parameter of the flap-angle law (rad).
    Flap(LawParameter),
    /// A parameter of the plunge law (length).
    Plunge(LawParameter),
    /// A parameter of the time law of twist mode `mode` (in the order the modes were added).
    Twist {
        /// Index of the twist mode.
        mode: usize,
        /// Parameter of its law.
        law: LawParameter,
    },
    /// A parameter of the time law of bending mode `mode`.
    Bending {
        /// Index of the bending mode.
        mode: usize,
        /// Parameter of its law.
        law: LawParameter,
    },
}

/// Adjoints of the scalars of one [`WingFrame3d`]: `∂J/∂α`, `∂J/∂[φ, φ̇]`, `∂J/∂[h, ḣ]` and
/// `∂J/∂[a, ȧ]` of every twist and bending mode amplitude, accumulated by
/// [`WingKinematics3d::point_vjp`].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FrameAdjoint {
    /// `∂J/∂α`.
    pub alpha: f64,
    /// `∂J/∂φ`, `∂J/∂φ̇`.
    pub phi: [f64; 2],
    /// `∂J/∂h`, `∂J/∂ḣ`.
    pub plunge: [f64; 2],
    /// Per twist mode, `∂J/∂β_i`, `∂J/∂β̇_i`.
    pub twist: Vec<[f64; 2]>,
    /// Per bending mode, `∂J/∂γ_i`, `∂J/∂γ̇_i`.
    pub bend: Vec<[f64; 2]>,
}

impl FrameAdjoint {
    /// Resets every entry to zero (keeps the mode counts).
    pub fn clear(&mut self) {
        self.alpha = 0.0;
        self.phi = [0.0; 2];
        self.plunge = [0.0; 2];
        self.twist.iter_mut().for_each(|a| *a = [0.0; 2]);
        self.bend.iter_mut().for_each(|a| *a = [0.0; 2]);
    }
}

type M3 = [[f64; 3]; 3];

/// `d^k R_y/dθ^k` for `k = 0, 1, 2`.
fn ry_d(theta: f64, k: u8) -> M3 {
    let (s, c) = theta.sin_cos();
    match k {
        0 => [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]],
        1 => [[-s, 0.0, c], [0.0, 0.0, 0.0], [-c, 0.0, -s]],
        _ => [[-c, 0.0, -s], [0.0, 0.0, 0.0], [s, 0.0, -c]],
    }
}

/// `d^k R_x/dφ^k` for `k = 0, 1, 2`.
fn rx_d(phi: f64, k: u8) -> M3 {
    let (s, c) = phi.sin_cos();
    match k {
        0 => [[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]],
        1 => [[0.0, 0.0, 0.0], [0.0, -s, c], [0.0, -c, -s]],
        _ => [[0.0, 0.0, 0.0], [0.0, -c, -s], [0.0, s, -c]],
    }
}

fn inner(a: &M3, b: &M3) -> f64 {
    let mut s = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            s += a[i][j] * b[i][j];
        }
    }
    s
}

fn tmatvec(a: &M3, v: [f64; 3]) -> [f64; 3] {
    [
        a[0][0] * v[0] + a[1][0] * v[1] + a[2][0] * v[2],
        a[0][1] * v[0] + a[1][1] * v[1] + a[2][1] * v[2],
        a[0][2] * v[0] + a[1][2] * v[1] + a[2][2] * v[2],
    ]
}

fn axpy(a: f64, x: &M3, b: f64, y: &M3) -> M3 {
    let mut r = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            r[i][j] = a * x[i][j] + b * y[i][j];
        }
    }
    r
}

fn outer(a: [f64; 3], b: [f64; 3]) -> M3 {
    let mut r = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            r[i][j] = a[i] * b[j];
        }
    }
    r
}

impl WingKinematics3d {
    /// The differentiable parameters of the motion, in the order of every gradient of
    /// [`Self::frame_vjp`]: α, the flap law's, the plunge law's, each twist mode's, then each
    /// bending mode's ([`TimeLaw::parameters`]).
    pub fn parameters(&self) -> Vec<MotionParameter> {
        let mut p = vec![MotionParameter::Alpha];
        p.extend(
            self.flap
                .parameters()
                .into_iter()
                .map(MotionParameter::Flap),
        );
        p.extend(
            self.plunge
                .parameters()
                .into_iter()
                .map(MotionParameter::Plunge),
        );
        for (mode, (_, law)) in self.twist.iter().enumerate() {
            p.extend(
                law.parameters()
                    .into_iter()
                    .map(|law| MotionParameter::Twist { mode, law }),
            );
        }
        for (mode, (_, law)) in self.bend.iter().enumerate() {
            p.extend(
                law.parameters()
                    .into_iter()
                    .map(|law| MotionParameter::Bending { mode, law }),
            );
        }
        p
    }

    /// A zero [`FrameAdjoint`] sized for this motion's modes.
    pub fn frame_adjoint(&self) -> FrameAdjoint {
        FrameAdjoint {
            twist: vec![[0.0; 2]; self.twist.len()],
            bend: vec![[0.0; 2]; self.bend.len()],
            ..FrameAdjoint::default()
        }
    }

    /// `d^(ka) d^(kp) d^(kb) T / dα^ka dφ^kp dβ^kb` of the rotation sequence of
    /// [`super::RootPitch`] with the local twist `R_y(β)` appended.
    fn rotation_derivative(&self, phi: f64, beta: f64, ka: u8, kp: u8, kb: u8) -> M3 {
        let (ra, rp, rb) = (ry_d(self.alpha, ka), rx_d(phi, kp), ry_d(beta, kb));
        match self.root_pitch {
            super::RootPitch::StrokePlane => matmul(&ra, &matmul(&rp, &rb)),
            super::RootPitch::Incidence => matmul(&matmul(&rp, &ra), &rb),
        }
    }

    /// Reverse of [`Self::point`]: given the adjoints `position_bar`, `velocity_bar` of the
    /// moved state of the undeformed point `x0` at frame `f`, adds the adjoints of the frame's
    /// scalars to `acc` (from [`Self::frame_adjoint`]). Same errors as [`Self::point`].
    pub fn point_vjp(
        &self,
        f: &WingFrame3d,
        x0: [f64; 3],
        position_bar: [f64; 3],
        velocity_bar: [f64; 3],
        acc: &mut FrameAdjoint,
    ) -> Result<(), KinematicsError> {
        let (mut pb, mut vb) = (position_bar, velocity_bar);
        if x0[1] < 0.0 {
            pb[1] = -pb[1];
            vb[1] = -vb[1];
        }
        let LocalState {
            y,
            beta: [beta, beta_dot],
            xl,
            xl_dot,
        } = self.local_state(f, x0)?;
        let [phi, phi_dot] = f.phi;
        let d = |ka, kp, kb| self.rotation_derivative(phi, beta, ka, kp, kb);
        let (t, t_a, t_p, t_b) = (d(0, 0, 0), d(1, 0, 0), d(0, 1, 0), d(0, 0, 1));
        let t_dot = axpy(phi_dot, &t_p, beta_dot, &t_b);
        // position = T xl + h e_z, velocity = Ṫ xl + T ẋl + ḣ e_z
        acc.plunge[0] += pb[2];
        acc.plunge[1] += vb[2];
        let txp = tmatvec(&t, pb);
        let tdv = tmatvec(&t_dot, vb);
        let xl_bar = [txp[0] + tdv[0], txp[1] + tdv[1], txp[2] + tdv[2]];
        let xl_dot_bar = tmatvec(&t, vb);
        let o1 = outer(pb, xl);
        let o2 = outer(vb, xl_dot);
        let t_bar = axpy(1.0, &o1, 1.0, &o2);
        let t_dot_bar = outer(vb, xl);
        let dd = |a: &M3, b: &M3| axpy(phi_dot, a, beta_dot, b);
        acc.phi[0] += inner(&t_bar, &t_p) + inner(&t_dot_bar, &dd(&d(0, 2, 0), &d(0, 1, 1)));
        acc.phi[1] += inner(&t_dot_bar, &t_p);
        acc.alpha += inner(&t_bar, &t_a) + inner(&t_dot_bar, &dd(&d(1, 1, 0), &d(1, 0, 1)));
        let beta_bar = inner(&t_bar, &t_b) + inner(&t_dot_bar, &dd(&d(0, 1, 1), &d(0, 0, 2)));
        let beta_dot_bar = inner(&t_dot_bar, &t_b);
        for ((shape, _), a) in self.twist.iter().zip(acc.twist.iter_mut()) {
            let v = shape.eval(y, self.span)[0];
            a[0] += beta_bar * v;
            a[1] += beta_dot_bar * v;
        }
        for ((shape, _), a) in self.bend.iter().zip(acc.bend.iter_mut()) {
            let v = shape.eval(y, self.span)[0];
            a[0] += xl_bar[2] * v;
            a[1] += xl_dot_bar[2] * v;
        }
        self.length_correction_vjp(f, y, [xl_bar[1], xl_dot_bar[1]], acc);
        Ok(())
    }

    /// Reverse of [`Self::length_correction`] (through its Gauss–Legendre rule): adds to the
    /// bending adjoints of `acc` the contribution of `bar = [∂J/∂γ_b^c, ∂J/∂γ̇_b^c]` at `y`.
    fn length_correction_vjp(
        &self,
        f: &WingFrame3d,
        y: f64,
        bar: [f64; 2],
        acc: &mut FrameAdjoint,
    ) {
        if f.bend.is_empty() || y == 0.0 {
            return;
        }
        for k in 0..GL_N {
            let eta = 0.5 * y * (self.gl_x[k] + 1.0);
            let [g, dg] = self.bend_slope(f, eta);
            let sq = (1.0 - g * g).sqrt();
            let w = 0.5 * y * self.gl_w[k];
            // γ_b^c = (y/2) Σ w (√(1 − g²) − 1), γ̇_b^c = (y/2) Σ w (−g ġ/√(1 − g²))
            let g_bar = w * (bar[0] * (-g / sq) + bar[1] * (-dg / (sq * sq * sq)));
            let dg_bar = w * bar[1] * (-g / sq);
            for ((shape, _), a) in self.bend.iter().zip(acc.bend.iter_mut()) {
                let s = shape.eval(eta, self.span)[1];
                a[0] += g_bar * s;
                a[1] += dg_bar * s;
            }
        }
    }

    /// Reverse of [`Self::frame`] at time `t`: adds `∂J/∂p` for every parameter of
    /// [`Self::parameters`] (in that order) to `grad`, from the frame adjoint `acc`.
    ///
    /// # Panics
    /// If `grad` is shorter than [`Self::parameters`] or `acc` was not made by
    /// [`Self::frame_adjoint`] of this motion.
    pub fn frame_vjp(&self, t: f64, acc: &FrameAdjoint, grad: &mut [f64]) {
        grad[0] += acc.alpha;
        let mut k = 1;
        let mut d = Vec::new();
        let mut law = |l: &TimeLaw, a: [f64; 2], k: &mut usize| {
            d.clear();
            l.parameter_derivatives(t, &mut d);
            for dp in &d {
                grad[*k] += a[0] * dp[0] + a[1] * dp[1];
                *k += 1;
            }
        };
        law(&self.flap, acc.phi, &mut k);
        law(&self.plunge, acc.plunge, &mut k);
        for ((_, l), a) in self.twist.iter().zip(&acc.twist) {
            law(l, *a, &mut k);
        }
        for ((_, l), a) in self.bend.iter().zip(&acc.bend) {
            law(l, *a, &mut k);
        }
    }
}
