//! Aerodynamic loads, power and efficiency (Section 5.2, Eqs. 5.11–5.24).
//!
//! Two methods:
//! * [`LoadMethod::KatzPlotkin`] — per panel, Eqs. 5.11–5.14 (leading-edge row with
//!   `Γ_{i−1,j} = 0`), local angle α^k of Eq. 5.15, lift/drag directions of Eqs. 5.16–5.19, total
//!   force of Eq. 5.20. `V^k` is the kinematic velocity (free stream minus the panel's motion)
//!   projected on the panel's chordwise tangent τ, and the drag's induced term uses the
//!   downwash `−(V_ind + V_W)·n` from the chordwise bound segments and the wake, the wake's
//!   newest front legs taken together with the coincident trailing-edge bound segments (their
//!   sum is the shed vorticity; without the bound part a steady wing gets thrust, not induced
//!   drag: docs/chapter5-uvlm3d.md) (Katz & Plotkin,
//!   *Low-Speed Aerodynamics*, 2nd ed., Sec. 13.12; the dissertation prints the bracket without
//!   the sign of the projection).
//! * [`LoadMethod::KuttaJoukowski`] — `ρ Γ_e (V_e × l_e)` on every bound segment (each shared
//!   segment once, a shedding segment with the newest wake ring's strength added) with
//!   the local relative velocity at its midpoint, plus the unsteady term `ρ (∂Γ/∂t) A n` per
//!   ring (the method of PteraSoftware).
//!
//! Power input (Eqs. 5.21–5.22) is recorded in two forms:
//! * `cp` — the rate of work of the aerodynamic forces against the wing's flapping and
//!   morphing motion, `P_in = −Σ_k (F^k·n_k)(n_k·V_body^k)` for Katz & Plotkin (only the
//!   normal force works, as in Eq. 5.21) and `−Σ F·V_body` over segments and rings for
//!   Kutta–Joukowski;
//! * `cp_flight` — Eq. 5.21 with `V_motion^k` read as the panel velocity `V^k` of Eq. 5.11,
//!   which the text defines as "due to forward flight, flapping motion, and wing deformation":
//!   `P_in = −Σ_k (F^k·n_k)(n_k·(V_body^k − U i_x))`, the normal force of each panel (Eq. 5.22;
//!   for Kutta–Joukowski the segment and unsteady forces assigned to the panel, as for ΔC_p)
//!   times the normal component of the panel's velocity relative to the still air. It adds to
//!   the flapping power the work of the normal forces' streamwise component in forward flight
//!   (`U Σ F_n n_x`, the pressure drag of a wing without leading-edge suction).
//!
//! Power output (Eq. 5.23) is `T·U` with thrust `T = −F·i_x`.
//! Coefficients use the free-stream dynamic pressure `q = ρU²/2` and the whole planform area
//! `S` (both halves): `C_L = F_z/(qS)`, `C_T = −F_x/(qS)`, `C_P = P_in/(qSU)`; the mean
//! efficiency is `η = C̄_T/C̄_P` (Eq. 5.24).

use crate::geometry::{Symmetry, WingGeometry};
use crate::lattice::Edge;

/// Load method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum LoadMethod {
    /// Eqs. 5.11–5.20.
    KatzPlotkin,
    /// Kutta–Joukowski on bound segments plus the unsteady term.
    KuttaJoukowski,
}

/// Force and power coefficients of one step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Coefficients {
    /// Lift coefficient `F_z/(qS)`.
    pub cl: f64,
    /// Thrust coefficient `−F_x/(qS)`.
    pub ct: f64,
    /// Input power coefficient `P_in/(qSU)`, work against the flapping/morphing motion.
    pub cp: f64,
    /// Input power coefficient of Eq. 5.21 with the panel velocity of Eq. 5.11 (forward flight
    /// included), `P_in/(qSU)` (module docs).
    pub cp_flight: f64,
}

impl Coefficients {
    /// Mean propulsive efficiency `C̄_T/C̄_P` (Eq. 5.24) with the flapping-motion power.
    pub fn eta(&self) -> f64 {
        self.ct / self.cp
    }
    /// Mean propulsive efficiency `C̄_T/C̄_P` (Eq. 5.24) with the Eq. 5.21 power including
    /// forward flight (`cp_flight`).
    pub fn eta_flight(&self) -> f64 {
        self.ct / self.cp_flight
    }
}

/// Geometry of one ring at the current step (Eqs. 5.1–5.2).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PanelFrame {
    /// Control point.
    pub cp: [f64; 3],
    /// Velocity of the control point (wing motion).
    pub vel: [f64; 3],
    /// Unit normal (Eq. 5.1, oriented upwards).
    pub n: [f64; 3],
    /// Unit chordwise tangent (Eq. 5.2, towards the trailing edge).
    pub tau: [f64; 3],
    /// Ring area.
    pub area: f64,
    /// Spanwise width `b` (length of the leading segment).
    pub b: f64,
    /// Chordwise length `c` (mean of the two side segments).
    pub c: f64,
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

impl PanelFrame {
    /// Frame of the ring with corners `c = [P₁, P₂, P₃, P₄]`, control point and its velocity.
    pub fn new(c: [[f64; 3]; 4], cp: [f64; 3], vel: [f64; 3]) -> Self {
        let d13 = sub(c[2], c[0]);
        let d24 = sub(c[3], c[1]);
        // Eq. 5.1 with the corner order of Figure 5.1 mapped to ours: upward normal.
        let nn = cross(d24, d13);
        let an = norm(nn);
        let n = [nn[0] / an, nn[1] / an, nn[2] / an];
        let t = [d13[0] + d24[0], d13[1] + d24[1], d13[2] + d24[2]];
        let at = norm(t);
        Self {
            cp,
            vel,
            n,
            tau: [t[0] / at, t[1] / at, t[2] / at],
            area: 0.5 * an,
            b: norm(sub(c[1], c[0])),
            c: 0.5 * (norm(sub(c[3], c[0])) + norm(sub(c[2], c[1]))),
        }
    }
}

/// Everything the load methods read at one step.
pub(crate) struct LoadContext<'a> {
    pub geom: &'a WingGeometry,
    pub frames: &'a [PanelFrame],
    pub nodes: &'a [[f64; 3]],
    pub node_vel: &'a [[f64; 3]],
    pub edges: &'a [Edge],
    pub gamma: &'a [f64],
    pub gamma_prev: &'a [f64],
    /// Strengths of the newest wake row (one per shedding-line segment; empty at step 0).
    pub wake_new: &'a [f64],
    /// Per bound edge: the newest wake column on it and the orientation sign.
    pub shed_edge: &'a [Option<(usize, f64)>],
    pub vw: &'a [Vec<f64>; 3],
    pub vc: &'a [Vec<f64>; 3],
    pub vmid: &'a [Vec<f64>; 3],
    pub speed: f64,
    pub density: f64,
    pub dt: f64,
}

impl LoadContext<'_> {
    /// `(m, qS)`: the multiplicity of the discretised part (2 for a half wing with its image)
    /// and the free-stream dynamic pressure times the whole planform area.
    pub(crate) fn scales(&self) -> (f64, f64) {
        let mult = match self.geom.symmetry {
            Symmetry::HalfWithImage => 2.0,
            Symmetry::Full => 1.0,
        };
        (
            mult,
            0.5 * self.density * self.speed * self.speed * self.geom.area,
        )
    }

    fn finish(&self, f: [f64; 3], p_in: f64, p_flight: f64) -> Coefficients {
        let (mult, qs) = self.scales();
        Coefficients {
            cl: mult * f[2] / qs,
            ct: -mult * f[0] / qs,
            cp: mult * p_in / (qs * self.speed),
            cp_flight: mult * p_flight / (qs * self.speed),
        }
    }
    /// Normal component of the panel's velocity relative to the still air (the wing frame
    /// moves at `−U i_x` through it): `n·(V_body − U i_x)`.
    fn normal_flight_velocity(&self, fr: &PanelFrame) -> f64 {
        dot(fr.n, fr.vel) - self.speed * fr.n[0]
    }
    fn q(&self) -> f64 {
        0.5 * self.density * self.speed * self.speed
    }

    /// The kinematic and circulation quantities of Katz & Plotkin's panel `k` (Eqs. 5.11–5.15):
    /// the relative velocity, its tangential and normal parts, the local angle's sine and
    /// cosine, and `ΔΓ`, `Γ̄`, `Γ̄_prev` (leading-edge row with `Γ_{i−1,j} = 0`).
    pub(crate) fn kp_panel(&self, k: usize) -> KpPanel {
        let ns = self.geom.ns;
        let fr = &self.frames[k];
        let vk = [self.speed - fr.vel[0], -fr.vel[1], -fr.vel[2]];
        let (vt, vn) = (dot(vk, fr.tau), dot(vk, fr.n));
        let (sa, ca) = vn.atan2(vt).sin_cos();
        let (g, gp) = (self.gamma[k], self.gamma_prev[k]);
        let (dg, gbar, gbar_p) = if k >= ns {
            (
                g - self.gamma[k - ns],
                0.5 * (g + self.gamma[k - ns]),
                0.5 * (gp + self.gamma_prev[k - ns]),
            )
        } else {
            (g, 0.5 * g, 0.5 * gp)
        };
        KpPanel {
            vk,
            vt,
            vn,
            sa,
            ca,
            dg,
            gbar,
            gbar_p,
        }
    }
}

/// See [`LoadContext::kp_panel`].
pub(crate) struct KpPanel {
    pub vk: [f64; 3],
    pub vt: f64,
    pub vn: f64,
    pub sa: f64,
    pub ca: f64,
    pub dg: f64,
    pub gbar: f64,
    pub gbar_p: f64,
}

/// Katz & Plotkin loads; also returns ΔC_p per panel.
pub(crate) fn katz_plotkin(c: &LoadContext<'_>) -> (Coefficients, Vec<f64>) {
    let nr = c.gamma.len();
    let mut f = [0.0; 3];
    let mut p_in = 0.0;
    let mut p_flight = 0.0;
    let mut dcp = vec![0.0; nr];
    for k in 0..nr {
        let fr = &c.frames[k];
        let KpPanel {
            vt,
            sa,
            ca,
            dg,
            gbar,
            gbar_p,
            ..
        } = c.kp_panel(k);
        let dgbar = (gbar - gbar_p) / c.dt;
        let w = [
            c.vc[0][k] + c.vw[0][k],
            c.vc[1][k] + c.vw[1][k],
            c.vc[2][k] + c.vw[2][k],
        ];
        let wn = dot(w, fr.n);
        let rho = c.density;
        let dl = rho * fr.b * (vt * dg + fr.c * dgbar) * ca;
        let dd = rho * fr.b * (-wn * dg + fr.c * dgbar * sa);
        let el = [
            -sa * fr.tau[0] + ca * fr.n[0],
            -sa * fr.tau[1] + ca * fr.n[1],
            -sa * fr.tau[2] + ca * fr.n[2],
        ];
        let ed = [
            ca * fr.tau[0] + sa * fr.n[0],
            ca * fr.tau[1] + sa * fr.n[1],
            ca * fr.tau[2] + sa * fr.n[2],
        ];
        let fk = [
            dl * el[0] + dd * ed[0],
            dl * el[1] + dd * ed[1],
            dl * el[2] + dd * ed[2],
        ];
        for i in 0..3 {
            f[i] += fk[i];
        }
        let fnrm = dot(fk, fr.n);
        p_in -= fnrm * dot(fr.n, fr.vel);
        p_flight -= fnrm * c.normal_flight_velocity(fr);
        dcp[k] = fnrm / (c.q() * fr.area);
    }
    (c.finish(f, p_in, p_flight), dcp)
}

/// Kutta–Joukowski loads; also returns ΔC_p per panel (segment forces assigned to the rings
/// they bound: spanwise segments to the ring behind, chordwise ones half to each side).
pub(crate) fn kutta_joukowski(c: &LoadContext<'_>) -> (Coefficients, Vec<f64>) {
    let nr = c.gamma.len();
    let rho = c.density;
    let mut f = [0.0; 3];
    let mut p_in = 0.0;
    let mut fpan = vec![[0.0f64; 3]; nr];
    for (idx, e) in c.edges.iter().enumerate() {
        let mut g = e.strength(c.gamma);
        // a shedding edge carries the bound Γ and the coincident front leg of the newest wake
        // ring (the previous step's Γ): only their difference, the shed vorticity, is loaded
        if let Some((col, sign)) = c.shed_edge[idx] {
            g += sign * c.wake_new.get(col).copied().unwrap_or(0.0);
        }
        if g == 0.0 {
            continue;
        }
        let (a, b) = (c.nodes[e.a], c.nodes[e.b]);
        let (va, vb) = (c.node_vel[e.a], c.node_vel[e.b]);
        let vbody = [
            0.5 * (va[0] + vb[0]),
            0.5 * (va[1] + vb[1]),
            0.5 * (va[2] + vb[2]),
        ];
        let vrel = [
            c.speed - vbody[0] + c.vmid[0][idx],
            -vbody[1] + c.vmid[1][idx],
            -vbody[2] + c.vmid[2][idx],
        ];
        let fe = cross(vrel, sub(b, a));
        let fe = [rho * g * fe[0], rho * g * fe[1], rho * g * fe[2]];
        for i in 0..3 {
            f[i] += fe[i];
        }
        p_in -= dot(fe, vbody);
        let share: [(Option<usize>, f64); 2] = if e.spanwise {
            [(e.plus.or(e.minus), 1.0), (None, 0.0)]
        } else {
            match (e.plus, e.minus) {
                (Some(p), Some(m)) => [(Some(p), 0.5), (Some(m), 0.5)],
                (p, m) => [(p.or(m), 1.0), (None, 0.0)],
            }
        };
        for (r, w) in share {
            if let Some(r) = r {
                for i in 0..3 {
                    fpan[r][i] += w * fe[i];
                }
            }
        }
    }
    for k in 0..nr {
        let fr = &c.frames[k];
        let s = rho * (c.gamma[k] - c.gamma_prev[k]) / c.dt * fr.area;
        let fu = [s * fr.n[0], s * fr.n[1], s * fr.n[2]];
        for i in 0..3 {
            f[i] += fu[i];
            fpan[k][i] += fu[i];
        }
        p_in -= dot(fu, fr.vel);
    }
    let mut p_flight = 0.0;
    let dcp = (0..nr)
        .map(|k| {
            let fr = &c.frames[k];
            let fnrm = dot(fpan[k], fr.n);
            p_flight -= fnrm * c.normal_flight_velocity(fr);
            fnrm / (c.q() * fr.area)
        })
        .collect();
    (c.finish(f, p_in, p_flight), dcp)
}

/// Mean of the coefficients over records with `t ∈ [t0, t1)`, and `η = C̄_T/C̄_P` with the
/// flapping-motion power ([`Coefficients::eta_flight`] gives the Eq. 5.21 forward-flight form).
pub fn cycle_mean(
    records: &[(f64, Coefficients)],
    t0: f64,
    t1: f64,
) -> Option<(Coefficients, f64)> {
    let sel: Vec<&Coefficients> = records
        .iter()
        .filter(|(t, _)| *t >= t0 - 1e-12 && *t < t1 - 1e-12)
        .map(|(_, c)| c)
        .collect();
    if sel.is_empty() {
        return None;
    }
    let n = sel.len() as f64;
    let m = Coefficients {
        cl: sel.iter().map(|c| c.cl).sum::<f64>() / n,
        ct: sel.iter().map(|c| c.ct).sum::<f64>() / n,
        cp: sel.iter().map(|c| c.cp).sum::<f64>() / n,
        cp_flight: sel.iter().map(|c| c.cp_flight).sum::<f64>() / n,
    };
    Some((m, m.eta()))
}
