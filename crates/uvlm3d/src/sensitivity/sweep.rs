//! The recorded forward march and the backward (adjoint) sweep through it.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::lu::partial_pivoting::{factor, solve};
use faer::{Mat, MatRef, Par};
use kinematics::wing3d::{FrameAdjoint, WingFrame3d, WingKinematics3d};

use super::Functional;
use super::biot_savart::{SegmentSet, SourceAdjoint, Sources, velocity, velocity_vjp};
use super::loads::{LoadBar, frame_vjp, katz_plotkin_vjp, kutta_joukowski_vjp};
use super::sheet::{Sheet, sheet_vjp};
use crate::error::Uvlm3dError;
use crate::geometry::{Collocation, Symmetry, WingGeometry};
use crate::loads::{Coefficients, LoadContext, LoadMethod};
use crate::solver::{
    SimulationConfig, StepRecord, StepSnapshot, TrailingEdgeRow, UnsteadyVlm, WakeModel,
    assemble_influence, root_on_plane,
};

type Lanes3 = Vec<Vec<[f64; 3]>>;
type Lanes = Vec<Vec<f64>>;

fn zeros3(lanes: usize, n: usize) -> Lanes3 {
    vec![vec![[0.0; 3]; n]; lanes]
}
fn zeros(lanes: usize, n: usize) -> Lanes {
    vec![vec![0.0; n]; lanes]
}
fn add3(a: &mut [f64; 3], s: f64, b: [f64; 3]) {
    a[0] += s * b[0];
    a[1] += s * b[1];
    a[2] += s * b[2];
}

/// A finished forward run with everything the sweep reads.
pub(crate) struct Recording {
    pub solver: UnsteadyVlm,
    pub snaps: Vec<StepSnapshot>,
}

pub(crate) fn record(
    geom: WingGeometry,
    kin: WingKinematics3d,
    cfg: SimulationConfig,
) -> Result<Recording, Uvlm3dError> {
    let mut solver = UnsteadyVlm::new(geom, kin, cfg)?;
    let mut snaps = Vec::with_capacity(cfg.steps);
    for _ in 0..cfg.steps {
        solver.step()?;
        snaps.push(solver.snapshot());
    }
    Ok(Recording { solver, snaps })
}

fn soa(p: &[[f64; 3]]) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    (
        p.iter().map(|v| v[0]).collect(),
        p.iter().map(|v| v[1]).collect(),
        p.iter().map(|v| v[2]).collect(),
    )
}

/// `a −= b`, lane by lane.
fn subtract(a: &mut [Vec<f64>], b: &[Vec<f64>]) {
    for (x, y) in a.iter_mut().zip(b) {
        for (p, q) in x.iter_mut().zip(y) {
            *p -= q;
        }
    }
}

fn wake_nodes(s: &StepSnapshot) -> Vec<[f64; 3]> {
    (0..s.wake_x.len())
        .map(|k| [s.wake_x[k], s.wake_y[k], s.wake_z[k]])
        .collect()
}

/// Adjoints of one step's wing state, per lane.
struct WingBar {
    /// Lattice nodes (with the moved trailing row) and their velocities.
    nodes: Lanes3,
    node_vel: Lanes3,
    frames: Vec<Vec<super::loads::FrameBar>>,
}

/// Backward sweep: `∂J_l/∂p` for every functional `l` and motion parameter `p`.
pub(crate) fn sweep(rec: &Recording, functionals: &[Functional]) -> Result<Lanes, Uvlm3dError> {
    let lanes = functionals.len();
    let s = &rec.solver;
    let geom = s.geometry();
    let cfg = *s.config();
    let (kin, edges, shed, shed_edge) = s.structure();
    let image = geom.symmetry == Symmetry::HalfWithImage;
    let nr = geom.rings();
    let nn = geom.nodes.len();
    let ne = edges.len();
    let nshed = shed.segments();
    let ncols = nshed + 1;
    let steps = rec.snaps.len();
    let params = kin.parameters().len();
    let wake_gamma = &s.wake().gamma;
    let all_edges = SegmentSet::from_edges(edges, |_| true);
    let chord_edges = SegmentSet::from_edges(edges, |e| !e.spanwise || e.plus.is_none());

    let mut grad = zeros(lanes, params);
    // Γ̄ of the current and the previous step, X̄ of the previous step's lattice nodes
    let mut g_cur = zeros(lanes, nr);
    let mut g_prev = zeros(lanes, nr);
    let mut x_prev = zeros3(lanes, nn);
    // wake node and strength adjoints (sized to the wake after the current step's shedding)
    let mut w_bar: Lanes3 = zeros3(lanes, rec.snaps[steps - 1].wake_x.len());
    let mut gw_bar: Lanes = zeros(lanes, wake_gamma.len());
    let mut fa: Vec<FrameAdjoint> = (0..lanes).map(|_| kin.frame_adjoint()).collect();
    let mut lu = LuWork::new(nr);
    let zero_g = vec![0.0; nr];

    for n in (0..steps).rev() {
        let snap = &rec.snaps[n];
        let gamma_prev = if n > 0 {
            &rec.snaps[n - 1].gamma
        } else {
            &zero_g
        };
        let wake_len = n * nshed;
        let bound_src = Sources {
            set: &all_edges,
            nodes: &snap.nodes,
            gamma: &snap.gamma,
            core: cfg.bound_core,
            image,
        };
        let wake_sheet = Sheet {
            ncols,
            x: &snap.wake_x,
            y: &snap.wake_y,
            z: &snap.wake_z,
            gamma: &wake_gamma[..wake_len],
            core: cfg.wake_core,
            skip_root: image,
            image,
        };
        let (bx, by, bz) = soa(&snap.nodes);
        let neg_gamma: Vec<f64> = snap.gamma.iter().map(|g| -g).collect();
        let bound_sheet = Sheet {
            ncols: geom.ns + 1,
            x: &bx,
            y: &by,
            z: &bz,
            gamma: &neg_gamma,
            core: cfg.bound_core,
            skip_root: image,
            image,
        };
        let mut wb = WingBar {
            nodes: std::mem::replace(&mut x_prev, zeros3(lanes, nn)),
            node_vel: zeros3(lanes, nn),
            frames: vec![Vec::new(); lanes],
        };
        // 7'. loads
        let ctx = LoadContext {
            geom,
            frames: &snap.frames,
            nodes: &snap.nodes,
            node_vel: &snap.node_vel,
            edges,
            gamma: &snap.gamma,
            gamma_prev,
            wake_new: &wake_gamma[wake_len.saturating_sub(nshed)..wake_len],
            shed_edge,
            vw: &snap.vw,
            vc: &snap.vc,
            vmid: &snap.vmid,
            speed: cfg.speed,
            density: cfg.density,
            dt: if n == 0 { f64::INFINITY } else { cfg.dt },
        };
        let mut vw_bar = zeros3(lanes, nr);
        let mut vc_bar = zeros3(lanes, nr);
        let mut vmid_bar = zeros3(lanes, ne);
        for (l, f) in functionals.iter().enumerate() {
            let w = f.weights[n];
            let bar = Coefficients {
                cl: w[0],
                ct: w[1],
                cp: w[2],
                cp_flight: w[3],
            };
            let mut lb = LoadBar::zeros(nr, nn, ne, nshed);
            match f.method {
                LoadMethod::KatzPlotkin => katz_plotkin_vjp(&ctx, bar, &mut lb),
                LoadMethod::KuttaJoukowski => kutta_joukowski_vjp(&ctx, bar, &mut lb),
            }
            for k in 0..nr {
                g_cur[l][k] += lb.gamma[k];
                g_prev[l][k] += lb.gamma_prev[k];
            }
            for k in 0..nn {
                add3(&mut wb.nodes[l][k], 1.0, lb.nodes[k]);
                add3(&mut wb.node_vel[l][k], 1.0, lb.node_vel[k]);
            }
            for c in 0..lb.wake_new.len().min(wake_len) {
                gw_bar[l][wake_len - nshed + c] += lb.wake_new[c];
            }
            wb.frames[l] = lb.frames;
            vw_bar[l] = lb.vw;
            vc_bar[l] = lb.vc;
            vmid_bar[l] = lb.vmid;
        }
        let cps: Vec<[f64; 3]> = snap.frames.iter().map(|f| f.cp).collect();
        let mut cp_bar = zeros3(lanes, nr);
        // vc: chordwise and trailing-edge bound segments at the control points
        velocity_vjp(
            &Sources {
                set: &chord_edges,
                ..bound_src
            },
            &cps,
            &vc_bar,
            SourceAdjoint {
                targets: &mut cp_bar,
                nodes: &mut wb.nodes,
                gamma: Some(&mut g_cur),
            },
        );
        // vmid: bound lattice and wake at the edge midpoints
        let mids: Vec<[f64; 3]> = edges
            .iter()
            .map(|e| {
                let (a, b) = (snap.nodes[e.a], snap.nodes[e.b]);
                std::array::from_fn(|i| 0.5 * (a[i] + b[i]))
            })
            .collect();
        let mut mid_bar = zeros3(lanes, ne);
        let mut neg_bar = zeros(lanes, nr);
        sheet_vjp(
            &bound_sheet,
            &mids,
            &vmid_bar,
            &mut mid_bar,
            &mut wb.nodes,
            &mut neg_bar,
        );
        subtract(&mut g_cur, &neg_bar);
        sheet_vjp(
            &wake_sheet,
            &mids,
            &vmid_bar,
            &mut mid_bar,
            &mut w_bar,
            &mut gw_bar,
        );
        for l in 0..lanes {
            for (e, mb) in edges.iter().zip(&mid_bar[l]) {
                add3(&mut wb.nodes[l][e.a], 0.5, *mb);
                add3(&mut wb.nodes[l][e.b], 0.5, *mb);
            }
        }
        // 5'. the solve: λ = A⁻ᵀ Γ̄, then b̄ = λ and Ā = −λ Γᵀ
        let lambda = lu.solve_transpose(geom, edges, snap, cfg, image, &g_cur, n)?;
        let mut a_bar = zeros3(lanes, nr);
        for l in 0..lanes {
            for i in 0..nr {
                let fr = &snap.frames[i];
                let li = lambda[l][i];
                a_bar[l][i] = fr.n.map(|v| -li * v);
                let v = [
                    cfg.speed - fr.vel[0] + snap.vw[0][i],
                    -fr.vel[1] + snap.vw[1][i],
                    -fr.vel[2] + snap.vw[2][i],
                ];
                let fb = &mut wb.frames[l][i];
                add3(&mut fb.n, -li, v);
                add3(&mut fb.vel, li, fr.n);
                add3(&mut vw_bar[l][i], -li, fr.n);
            }
        }
        // n̄ from the matrix: Ā_ij = −λ_i Γ_j with A_ij = n_i·V_j(cp_i)
        for (i, cp) in cps.iter().enumerate() {
            if (0..lanes).all(|l| lambda[l][i] == 0.0) {
                continue;
            }
            let v = velocity(&bound_src, *cp);
            for l in 0..lanes {
                add3(&mut wb.frames[l][i].n, -lambda[l][i], v);
            }
        }
        // Γ held fixed: the strengths' adjoints of this pass are dropped
        let mut fixed = zeros(lanes, nr);
        sheet_vjp(
            &bound_sheet,
            &cps,
            &a_bar,
            &mut cp_bar,
            &mut wb.nodes,
            &mut fixed,
        );
        sheet_vjp(
            &wake_sheet,
            &cps,
            &vw_bar,
            &mut cp_bar,
            &mut w_bar,
            &mut gw_bar,
        );
        for l in 0..lanes {
            for i in 0..nr {
                add3(&mut wb.frames[l][i].cp, 1.0, cp_bar[l][i]);
            }
        }
        // 3'. the newest wake row is the lattice's shedding line
        let last = n * ncols;
        for l in 0..lanes {
            for (c, &k) in shed.nodes.iter().enumerate() {
                let b = w_bar[l][last + c];
                add3(&mut wb.nodes[l][k], 1.0, b);
            }
            w_bar[l].truncate(last);
        }
        // 2'. the wing's motion
        wing_vjp(
            kin,
            geom,
            &cfg,
            n as f64 * cfg.dt,
            &mut wb,
            &mut fa,
            &mut grad,
        )?;
        // 1'. the convection and shedding of this step
        if n > 0 {
            for l in 0..lanes {
                for c in 0..nshed {
                    g_prev[l][shed.rings[c]] += gw_bar[l][wake_len - nshed + c];
                }
                gw_bar[l].truncate(wake_len - nshed);
                if image {
                    for r in 0..n {
                        w_bar[l][r * ncols][1] = 0.0;
                    }
                }
            }
            if cfg.wake == WakeModel::Free {
                let before = &rec.snaps[n - 1];
                let w0 = wake_nodes(before);
                let vbar: Lanes3 = w_bar
                    .iter()
                    .map(|w| w.iter().map(|v| v.map(|x| x * cfg.dt)).collect())
                    .collect();
                // the bound lattice of step n − 1 (ring strengths −Γ, the wake core)
                let (px, py, pz) = soa(&before.nodes);
                let neg: Vec<f64> = before.gamma.iter().map(|g| -g).collect();
                let mut neg_bar = zeros(lanes, nr);
                sheet_vjp(
                    &Sheet {
                        ncols: geom.ns + 1,
                        x: &px,
                        y: &py,
                        z: &pz,
                        gamma: &neg,
                        core: cfg.wake_core,
                        skip_root: image,
                        image,
                    },
                    &w0,
                    &vbar,
                    &mut w_bar,
                    &mut x_prev,
                    &mut neg_bar,
                );
                subtract(&mut g_prev, &neg_bar);
                let mut tb = zeros3(lanes, w0.len());
                sheet_vjp(
                    &Sheet {
                        ncols,
                        x: &before.wake_x,
                        y: &before.wake_y,
                        z: &before.wake_z,
                        gamma: &wake_gamma[..wake_len - nshed],
                        core: cfg.wake_core,
                        skip_root: image,
                        image,
                    },
                    &w0,
                    &vbar,
                    &mut tb,
                    &mut w_bar,
                    &mut gw_bar,
                );
                for l in 0..lanes {
                    for (w, t) in w_bar[l].iter_mut().zip(&tb[l]) {
                        add3(w, 1.0, *t);
                    }
                }
            }
        }
        std::mem::swap(&mut g_cur, &mut g_prev);
        for g in g_prev.iter_mut() {
            g.iter_mut().for_each(|v| *v = 0.0);
        }
    }
    Ok(grad)
}

/// Reverse of `UnsteadyVlm::update_wing` at `t`: maps the lattice, frame and node-velocity
/// adjoints of `wb` onto the motion parameters.
fn wing_vjp(
    kin: &WingKinematics3d,
    geom: &WingGeometry,
    cfg: &SimulationConfig,
    t: f64,
    wb: &mut WingBar,
    fa: &mut [FrameAdjoint],
    grad: &mut [Vec<f64>],
) -> Result<(), Uvlm3dError> {
    let f: WingFrame3d = kin.frame(t);
    let (nc, ns) = (geom.nc, geom.ns);
    let image = geom.symmetry == Symmetry::HalfWithImage;
    let lanes = fa.len();
    for a in fa.iter_mut() {
        a.clear();
    }
    // the moved trailing row: x = x_TE + h (U i_x − v_TE), velocity v_TE
    if let TrailingEdgeRow::StepFraction(frac) = cfg.trailing_edge_row {
        let h = frac * cfg.dt;
        for j in 0..=ns {
            let k = geom.node(nc, j);
            for l in 0..lanes {
                let (mut xb, mut vb) = (wb.nodes[l][k], wb.node_vel[l][k]);
                if image && j == 0 {
                    xb[1] = 0.0;
                    vb[1] = 0.0;
                }
                let v_bar = [vb[0] - h * xb[0], vb[1] - h * xb[1], vb[2] - h * xb[2]];
                kin.point_vjp(&f, geom.trailing_edge()[j], xb, v_bar, &mut fa[l])?;
                wb.nodes[l][k] = [0.0; 3];
                wb.node_vel[l][k] = [0.0; 3];
            }
        }
    }
    // panel frames from the corners (the wing's own geometry, before the trailing-row move)
    let pts = match geom.collocation {
        Collocation::RingCentroid => &geom.nodes,
        Collocation::PanelThreeQuarter => &geom.panel_nodes,
    };
    let moved: Vec<[f64; 3]> = pts
        .iter()
        .map(|x0| kin.point(&f, *x0).map(|s| root_on_plane(*x0, s).position))
        .collect::<Result<_, _>>()?;
    let mut corner_bar = zeros3(lanes, pts.len());
    for i in 0..nc {
        for j in 0..ns {
            let k = i * ns + j;
            let idx = geom.corners(i, j);
            let c = idx.map(|n| moved[n]);
            for l in 0..lanes {
                let mut cb = [[0.0; 3]; 4];
                frame_vjp(c, &wb.frames[l][k], &mut cb);
                for (q, n) in idx.iter().enumerate() {
                    add3(&mut corner_bar[l][*n], 1.0, cb[q]);
                }
                let fb = &wb.frames[l][k];
                kin.point_vjp(&f, geom.control_points[k], fb.cp, fb.vel, &mut fa[l])?;
            }
        }
    }
    let on_plane = |x0: [f64; 3], mut b: [f64; 3]| {
        if x0[1] == 0.0 {
            b[1] = 0.0;
        }
        b
    };
    for l in 0..lanes {
        if geom.collocation == Collocation::RingCentroid {
            for k in 0..geom.nodes.len() {
                add3(&mut wb.nodes[l][k], 1.0, corner_bar[l][k]);
            }
        } else {
            for (k, x0) in geom.panel_nodes.iter().enumerate() {
                let b = on_plane(*x0, corner_bar[l][k]);
                kin.point_vjp(&f, *x0, b, [0.0; 3], &mut fa[l])?;
            }
        }
        for (k, x0) in geom.nodes.iter().enumerate() {
            let (xb, vb) = (
                on_plane(*x0, wb.nodes[l][k]),
                on_plane(*x0, wb.node_vel[l][k]),
            );
            if xb != [0.0; 3] || vb != [0.0; 3] {
                kin.point_vjp(&f, *x0, xb, vb, &mut fa[l])?;
            }
        }
        kin.frame_vjp(t, &fa[l], &mut grad[l]);
    }
    Ok(())
}

/// Influence matrix of one step, refactored for the transposed solves.
struct LuWork {
    a_rm: Vec<f64>,
    edge_k: Vec<(f64, f64)>,
    lu: Mat<f64>,
    perm: Vec<usize>,
    perm_inv: Vec<usize>,
    mem: MemBuffer,
}

impl LuWork {
    fn new(nr: usize) -> Self {
        let req =
            factor::lu_in_place_scratch::<usize, f64>(nr, nr, Par::Seq, Default::default()).or(
                solve::solve_transpose_in_place_scratch::<usize, f64>(nr, 8, Par::Seq),
            );
        Self {
            a_rm: vec![0.0; nr * nr],
            edge_k: Vec::new(),
            lu: Mat::zeros(nr, nr),
            perm: vec![0; nr],
            perm_inv: vec![0; nr],
            mem: MemBuffer::new(req),
        }
    }

    /// `λ_l = A⁻ᵀ ḡ_l` with the step's influence matrix.
    #[allow(clippy::too_many_arguments)]
    fn solve_transpose(
        &mut self,
        geom: &WingGeometry,
        edges: &[crate::lattice::Edge],
        snap: &StepSnapshot,
        cfg: SimulationConfig,
        image: bool,
        gbar: &[Vec<f64>],
        step: usize,
    ) -> Result<Lanes, Uvlm3dError> {
        let nr = geom.rings();
        assemble_influence(
            cfg.bound_core,
            edges,
            &snap.nodes,
            &snap.frames,
            image,
            &mut self.edge_k,
            &mut self.a_rm,
        );
        self.lu
            .copy_from(MatRef::from_row_major_slice(&self.a_rm, nr, nr));
        factor::lu_in_place(
            self.lu.as_mut(),
            &mut self.perm,
            &mut self.perm_inv,
            Par::Seq,
            MemStack::new(&mut self.mem),
            Default::default(),
        );
        let mut out = Vec::with_capacity(gbar.len());
        for g in gbar {
            let mut rhs = Mat::<f64>::from_fn(nr, 1, |i, _| g[i]);
            let perm = faer::perm::PermRef::new_checked(&self.perm, &self.perm_inv, nr);
            solve::solve_transpose_in_place(
                self.lu.as_ref(),
                self.lu.as_ref(),
                perm,
                rhs.as_mut(),
                Par::Seq,
                MemStack::new(&mut self.mem),
            );
            let x: Vec<f64> = (0..nr).map(|i| rhs[(i, 0)]).collect();
            if x.iter().any(|v| !v.is_finite()) {
                return Err(Uvlm3dError::Diverged {
                    step,
                    what: "adjoint circulation",
                });
            }
            out.push(x);
        }
        Ok(out)
    }
}

/// The step records of the recording (for the values of the functionals).
pub(crate) fn records(rec: &Recording) -> &[StepRecord] {
    rec.solver.history()
}
