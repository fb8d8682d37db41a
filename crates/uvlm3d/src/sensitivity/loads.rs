//! Reverse of the load methods (Section 5.2: Katz & Plotkin, Eqs. 5.11–5.20; Kutta–Joukowski)
//! and of the power forms (Eqs. 5.21–5.23), line by line against `crate::loads`.

use crate::loads::{Coefficients, KpPanel, LoadContext, PanelFrame};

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
fn add(acc: &mut [f64; 3], s: f64, v: [f64; 3]) {
    acc[0] += s * v[0];
    acc[1] += s * v[1];
    acc[2] += s * v[2];
}

/// Adjoint of one [`PanelFrame`].
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct FrameBar {
    pub cp: [f64; 3],
    pub vel: [f64; 3],
    pub n: [f64; 3],
    pub tau: [f64; 3],
    pub area: f64,
    pub b: f64,
    pub c: f64,
}

/// Adjoints of everything the loads of one step read (one lane), added to.
#[derive(Debug, Clone, Default)]
pub(crate) struct LoadBar {
    pub gamma: Vec<f64>,
    pub gamma_prev: Vec<f64>,
    pub frames: Vec<FrameBar>,
    pub nodes: Vec<[f64; 3]>,
    pub node_vel: Vec<[f64; 3]>,
    pub vw: Vec<[f64; 3]>,
    pub vc: Vec<[f64; 3]>,
    pub vmid: Vec<[f64; 3]>,
    pub wake_new: Vec<f64>,
}

impl LoadBar {
    pub fn zeros(rings: usize, nodes: usize, edges: usize, shed: usize) -> Self {
        Self {
            gamma: vec![0.0; rings],
            gamma_prev: vec![0.0; rings],
            frames: vec![FrameBar::default(); rings],
            nodes: vec![[0.0; 3]; nodes],
            node_vel: vec![[0.0; 3]; nodes],
            vw: vec![[0.0; 3]; rings],
            vc: vec![[0.0; 3]; rings],
            vmid: vec![[0.0; 3]; edges],
            wake_new: vec![0.0; shed],
        }
    }
}

/// `(F̄, P̄_in, P̄_flight)` from the coefficient adjoints (reverse of `LoadContext::finish`).
fn finish_bar(c: &LoadContext<'_>, bar: Coefficients) -> ([f64; 3], f64, f64) {
    let (mult, qs) = c.scales();
    (
        [-mult * bar.ct / qs, 0.0, mult * bar.cl / qs],
        mult * bar.cp / (qs * c.speed),
        mult * bar.cp_flight / (qs * c.speed),
    )
}

fn inv_dt(c: &LoadContext<'_>) -> f64 {
    // dt = ∞ at the first step: the rate terms vanish there
    if c.dt.is_finite() { 1.0 / c.dt } else { 0.0 }
}

/// Reverse of `loads::katz_plotkin` for the coefficient adjoint `bar`.
pub(crate) fn katz_plotkin_vjp(c: &LoadContext<'_>, bar: Coefficients, out: &mut LoadBar) {
    let ns = c.geom.ns;
    let (fbar, pin_bar, pf_bar) = finish_bar(c, bar);
    let rho = c.density;
    let idt = inv_dt(c);
    for k in 0..c.gamma.len() {
        let fr: &PanelFrame = &c.frames[k];
        let KpPanel {
            vk,
            vt,
            vn,
            sa,
            ca,
            dg,
            gbar,
            gbar_p,
        } = c.kp_panel(k);
        let dgbar = (gbar - gbar_p) * idt;
        let w = [
            c.vc[0][k] + c.vw[0][k],
            c.vc[1][k] + c.vw[1][k],
            c.vc[2][k] + c.vw[2][k],
        ];
        let wn = dot(w, fr.n);
        let lb = vt * dg + fr.c * dgbar;
        let db = -wn * dg + fr.c * dgbar * sa;
        let dl = rho * fr.b * lb * ca;
        let dd = rho * fr.b * db;
        let el: [f64; 3] = std::array::from_fn(|i| -sa * fr.tau[i] + ca * fr.n[i]);
        let ed: [f64; 3] = std::array::from_fn(|i| ca * fr.tau[i] + sa * fr.n[i]);
        let fk: [f64; 3] = std::array::from_fn(|i| dl * el[i] + dd * ed[i]);
        let fnrm = dot(fk, fr.n);
        let nv = dot(fr.n, fr.vel);
        let q = nv - c.speed * fr.n[0];
        // reverse
        let fb = &mut out.frames[k];
        let fnrm_bar = -pin_bar * nv - pf_bar * q;
        add(&mut fb.n, -pin_bar * fnrm, fr.vel);
        add(&mut fb.n, -pf_bar * fnrm, fr.vel);
        fb.n[0] += pf_bar * fnrm * c.speed;
        add(&mut fb.vel, -(pin_bar + pf_bar) * fnrm, fr.n);
        let fk_bar: [f64; 3] = std::array::from_fn(|i| fbar[i] + fnrm_bar * fr.n[i]);
        add(&mut fb.n, fnrm_bar, fk);
        let (dl_bar, dd_bar) = (dot(fk_bar, el), dot(fk_bar, ed));
        let (mut sa_bar, mut ca_bar) = (0.0, 0.0);
        // el = −sa τ + ca n, ed = ca τ + sa n (ēl = dl f̄k, ēd = dd f̄k)
        sa_bar += -dl * dot(fk_bar, fr.tau) + dd * dot(fk_bar, fr.n);
        ca_bar += dl * dot(fk_bar, fr.n) + dd * dot(fk_bar, fr.tau);
        add(&mut fb.tau, -sa * dl + ca * dd, fk_bar);
        add(&mut fb.n, ca * dl + sa * dd, fk_bar);
        // dl = ρ b (vt dg + c dḡ) ca, dd = ρ b (−wn dg + c dḡ sa)
        fb.b += dl_bar * rho * lb * ca + dd_bar * rho * db;
        ca_bar += dl_bar * rho * fr.b * lb;
        let lb_bar = dl_bar * rho * fr.b * ca;
        let db_bar = dd_bar * rho * fr.b;
        let vt_bar_l = lb_bar * dg;
        let mut dg_bar = lb_bar * vt - db_bar * wn;
        fb.c += lb_bar * dgbar + db_bar * dgbar * sa;
        let dgbar_bar = lb_bar * fr.c + db_bar * fr.c * sa;
        sa_bar += db_bar * fr.c * dgbar;
        let wn_bar = -db_bar * dg;
        let w_bar = [wn_bar * fr.n[0], wn_bar * fr.n[1], wn_bar * fr.n[2]];
        add(&mut fb.n, wn_bar, w);
        add(&mut out.vc[k], 1.0, w_bar);
        add(&mut out.vw[k], 1.0, w_bar);
        // θ = atan2(vn, vt), (sa, ca) = (sin θ, cos θ)
        let th_bar = sa_bar * ca - ca_bar * sa;
        let r2 = vt * vt + vn * vn;
        let vt_bar = vt_bar_l - th_bar * vn / r2;
        let vn_bar = th_bar * vt / r2;
        add(&mut fb.tau, vt_bar, vk);
        add(&mut fb.n, vn_bar, vk);
        let vk_bar: [f64; 3] = std::array::from_fn(|i| vt_bar * fr.tau[i] + vn_bar * fr.n[i]);
        add(&mut fb.vel, -1.0, vk_bar);
        // circulations
        let gbar_bar = dgbar_bar * idt;
        let gbar_p_bar = -dgbar_bar * idt;
        if k >= ns {
            out.gamma[k] += dg_bar + 0.5 * gbar_bar;
            out.gamma[k - ns] += -dg_bar + 0.5 * gbar_bar;
            out.gamma_prev[k] += 0.5 * gbar_p_bar;
            out.gamma_prev[k - ns] += 0.5 * gbar_p_bar;
        } else {
            dg_bar += 0.5 * gbar_bar;
            out.gamma[k] += dg_bar;
            out.gamma_prev[k] += 0.5 * gbar_p_bar;
        }
    }
}

/// Reverse of `loads::kutta_joukowski` for the coefficient adjoint `bar`.
pub(crate) fn kutta_joukowski_vjp(c: &LoadContext<'_>, bar: Coefficients, out: &mut LoadBar) {
    let nr = c.gamma.len();
    let rho = c.density;
    let idt = inv_dt(c);
    let (fbar, pin_bar, pf_bar) = finish_bar(c, bar);
    // forward pass for the panel forces (the flight power reads them)
    let mut fpan = vec![[0.0f64; 3]; nr];
    let share = |e: &crate::lattice::Edge| -> [(Option<usize>, f64); 2] {
        if e.spanwise {
            [(e.plus.or(e.minus), 1.0), (None, 0.0)]
        } else {
            match (e.plus, e.minus) {
                (Some(p), Some(m)) => [(Some(p), 0.5), (Some(m), 0.5)],
                (p, m) => [(p.or(m), 1.0), (None, 0.0)],
            }
        }
    };
    let edge_force = |idx: usize| {
        let e = &c.edges[idx];
        let mut g = e.strength(c.gamma);
        if let Some((col, sign)) = c.shed_edge[idx] {
            g += sign * c.wake_new.get(col).copied().unwrap_or(0.0);
        }
        let (a, b) = (c.nodes[e.a], c.nodes[e.b]);
        let (va, vb) = (c.node_vel[e.a], c.node_vel[e.b]);
        let vbody: [f64; 3] = std::array::from_fn(|i| 0.5 * (va[i] + vb[i]));
        let vrel = [
            c.speed - vbody[0] + c.vmid[0][idx],
            -vbody[1] + c.vmid[1][idx],
            -vbody[2] + c.vmid[2][idx],
        ];
        let l = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let x = cross(vrel, l);
        (g, vbody, vrel, l, x)
    };
    for (idx, e) in c.edges.iter().enumerate() {
        let (g, _, _, _, x) = edge_force(idx);
        for (r, w) in share(e) {
            if let Some(r) = r {
                add(&mut fpan[r], w * rho * g, x);
            }
        }
    }
    let mut fpan_bar = vec![[0.0f64; 3]; nr];
    for k in 0..nr {
        let fr = &c.frames[k];
        let s = rho * (c.gamma[k] - c.gamma_prev[k]) * idt * fr.area;
        add(&mut fpan[k], s, fr.n);
        // p_flight −= (fpan·n)(n·vel − U n_x)
        let fnrm = dot(fpan[k], fr.n);
        let q = dot(fr.n, fr.vel) - c.speed * fr.n[0];
        let fb = &mut out.frames[k];
        let (fn_bar, q_bar) = (-pf_bar * q, -pf_bar * fnrm);
        fpan_bar[k] = [fn_bar * fr.n[0], fn_bar * fr.n[1], fn_bar * fr.n[2]];
        add(&mut fb.n, fn_bar, fpan[k]);
        add(&mut fb.n, q_bar, fr.vel);
        fb.n[0] -= q_bar * c.speed;
        add(&mut fb.vel, q_bar, fr.n);
        // unsteady term fu = s n, F += fu, fpan += fu, p_in −= fu·vel
        let fu = [s * fr.n[0], s * fr.n[1], s * fr.n[2]];
        let fu_bar: [f64; 3] =
            std::array::from_fn(|i| fbar[i] + fpan_bar[k][i] - pin_bar * fr.vel[i]);
        add(&mut fb.vel, -pin_bar, fu);
        let s_bar = dot(fu_bar, fr.n);
        add(&mut fb.n, s, fu_bar);
        let ds = rho * idt * fr.area;
        out.gamma[k] += s_bar * ds;
        out.gamma_prev[k] -= s_bar * ds;
        fb.area += s_bar * rho * (c.gamma[k] - c.gamma_prev[k]) * idt;
    }
    for (idx, e) in c.edges.iter().enumerate() {
        let (g, vbody, vrel, l, x) = edge_force(idx);
        let fe = [rho * g * x[0], rho * g * x[1], rho * g * x[2]];
        let mut fe_bar: [f64; 3] = std::array::from_fn(|i| fbar[i] - pin_bar * vbody[i]);
        for (r, w) in share(e) {
            if let Some(r) = r {
                add(&mut fe_bar, w, fpan_bar[r]);
            }
        }
        let mut vbody_bar = [-pin_bar * fe[0], -pin_bar * fe[1], -pin_bar * fe[2]];
        let g_bar = rho * dot(fe_bar, x);
        let vrel_bar = cross(l, fe_bar).map(|v| rho * g * v);
        let l_bar = cross(fe_bar, vrel).map(|v| rho * g * v);
        add(&mut vbody_bar, -1.0, vrel_bar);
        add(&mut out.vmid[idx], 1.0, vrel_bar);
        add(&mut out.node_vel[e.a], 0.5, vbody_bar);
        add(&mut out.node_vel[e.b], 0.5, vbody_bar);
        add(&mut out.nodes[e.b], 1.0, l_bar);
        add(&mut out.nodes[e.a], -1.0, l_bar);
        if let Some(k) = e.plus {
            out.gamma[k] += g_bar;
        }
        if let Some(k) = e.minus {
            out.gamma[k] -= g_bar;
        }
        if let Some((col, sign)) = c.shed_edge[idx]
            && col < out.wake_new.len()
            && col < c.wake_new.len()
        {
            out.wake_new[col] += sign * g_bar;
        }
    }
}

/// Reverse of `PanelFrame::new(corners, cp, vel)`: adds the corners' adjoints to `corners`
/// and returns the control point's position and velocity adjoints (passed through).
pub(crate) fn frame_vjp(corners: [[f64; 3]; 4], fb: &FrameBar, cbar: &mut [[f64; 3]; 4]) {
    let c = corners;
    let sub = |a: [f64; 3], b: [f64; 3]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let norm = |a: [f64; 3]| dot(a, a).sqrt();
    let d13 = sub(c[2], c[0]);
    let d24 = sub(c[3], c[1]);
    let nn = cross(d24, d13);
    let an = norm(nn);
    let n = nn.map(|v| v / an);
    let t: [f64; 3] = std::array::from_fn(|i| d13[i] + d24[i]);
    let at = norm(t);
    let tau = t.map(|v| v / at);
    // n = nn/|nn|, area = |nn|/2
    let nd = dot(n, fb.n);
    let nn_bar: [f64; 3] =
        std::array::from_fn(|i| (fb.n[i] - n[i] * nd) / an + 0.5 * fb.area * n[i]);
    let td = dot(tau, fb.tau);
    let t_bar: [f64; 3] = std::array::from_fn(|i| (fb.tau[i] - tau[i] * td) / at);
    // nn = d24 × d13
    let mut d24_bar = cross(d13, nn_bar);
    let mut d13_bar = cross(nn_bar, d24);
    add(&mut d24_bar, 1.0, t_bar);
    add(&mut d13_bar, 1.0, t_bar);
    add(&mut cbar[2], 1.0, d13_bar);
    add(&mut cbar[0], -1.0, d13_bar);
    add(&mut cbar[3], 1.0, d24_bar);
    add(&mut cbar[1], -1.0, d24_bar);
    // b = |c₁ − c₀|, c = (|c₃ − c₀| + |c₂ − c₁|)/2
    let unit = |a: [f64; 3]| {
        let l = norm(a);
        a.map(|v| v / l)
    };
    let u10 = unit(sub(c[1], c[0]));
    add(&mut cbar[1], fb.b, u10);
    add(&mut cbar[0], -fb.b, u10);
    let u30 = unit(sub(c[3], c[0]));
    add(&mut cbar[3], 0.5 * fb.c, u30);
    add(&mut cbar[0], -0.5 * fb.c, u30);
    let u21 = unit(sub(c[2], c[1]));
    add(&mut cbar[2], 0.5 * fb.c, u21);
    add(&mut cbar[1], -0.5 * fb.c, u21);
}
