//! The time-marching 3-D UVLM (Sections 5.1–5.2): no-penetration (Eq. 5.7), trailing-edge
//! shedding, free (Eqs. 5.9–5.10) or prescribed wake, loads and power every step.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::lu::partial_pivoting::{factor, solve};
use faer::{Mat, MatRef, Par};
use kinematics::wing3d::{PointState3d, WingKinematics3d};
use rayon::prelude::*;
use uvlm_core::{Core3d, Segments3d};

use crate::error::{Uvlm3dError, count, positive};
use crate::geometry::{Symmetry, WingGeometry};
use crate::lattice::{Edge, SheddingLine, WakeSheet, fill_segments, grid_edges};
use crate::loads::{self, Coefficients, LoadMethod, PanelFrame};
use crate::sheet::{SheetSources, add_sheet_velocity, edge_consts, influence_row};
use crate::velocity::{ImageScratch, add_velocity};

/// How the wake moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WakeModel {
    /// Force-free wake: every node convected with the local velocity (Eqs. 5.9–5.10, explicit
    /// Euler with the velocities of the previous step).
    Free,
    /// Prescribed (non-rolling) wake: nodes convected with the free stream only.
    Prescribed,
}

/// Where the trailing segment of the last ring row (the bound vortex that the newest wake row
/// joins) lies behind the trailing edge.
///
/// Between two steps the trailing edge sheds the vorticity `Γ_TE(t_n) − Γ_TE(t_{n−1})`; the
/// lattice lumps it on that segment. Katz & Plotkin (*Low-Speed Aerodynamics*, 2nd ed.,
/// Sec. 13.1, "the latest wake vortex ... placed at 0.2–0.3 of the distance travelled during
/// the time step") and PteraSoftware (`_initialize_panel_vortices_at`, after T. Lambert's
/// thesis) put it a fraction of the step's relative travel behind the trailing edge, so that
/// the lumped vortex sits near the centroid of the vorticity it stands for at any time step.
/// A fixed quarter-panel offset (the steady-VLM convention) instead puts it at 0.25 Δc however
/// long the step is: with `U Δt` = 4.7 panel chords (issue 6's case at 40 steps per cycle) it
/// is far too close to the last control points and damps the response (C̄_T 18 % low; it
/// converges only as `U Δt → Δc`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TrailingEdgeRow {
    /// A quarter of the last panel behind the trailing edge, rigidly attached to the wing.
    QuarterPanel,
    /// `x_TE + f (V∞ − V_TE) Δt`: the fraction `f ∈ (0, 1]` of the distance the fluid travels
    /// past the trailing edge in one step (`V_TE` the trailing edge's own velocity, exact
    /// kinematics). `f = 0.25` is PteraSoftware's value and within Katz & Plotkin's 0.2–0.3.
    StepFraction(f64),
}

/// Parameters of a run. Dimensional: any consistent units (the coefficients do not depend on
/// them); the dimensionless form of Eq. 5.4 is `speed = 1`, `dt = 1` with lengths in chordwise
/// panel lengths.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimulationConfig {
    /// Free-stream speed `U` along `+x` (> 0).
    pub speed: f64,
    /// Fluid density ρ (> 0).
    pub density: f64,
    /// Time step (> 0).
    pub dt: f64,
    /// Number of steps (≥ 1).
    pub steps: usize,
    /// Wake model.
    pub wake: WakeModel,
    /// Regularised core of the wake segments (wake–wake and wake–wing interactions).
    pub wake_core: Core3d,
    /// Core of the bound segments (a small cut-off: control points never lie on them).
    pub bound_core: Core3d,
    /// Method whose panel loads give ΔC_p (both methods' coefficients are always recorded).
    pub panel_loads: LoadMethod,
    /// Placement of the last ring row's trailing segment.
    pub trailing_edge_row: TrailingEdgeRow,
    /// Shed wake from the wing tip side edge(s) too, not only from the trailing edge (the
    /// "with tip vorticity shedding" model of Section 5.4; off by default, the dissertation's
    /// recommended model).
    pub tip_shedding: bool,
}

impl SimulationConfig {
    /// Defaults for a wing of root chord `chord` with `nc` chordwise panels: `U = 1`, `ρ = 1`,
    /// free wake, wake core (Vatistas n = 2) of radius 0.1 panel chord, bound cut-off 1e-8 chord,
    /// trailing-edge row at a quarter of the step's travel ([`TrailingEdgeRow::StepFraction`]).
    pub fn new(chord: f64, nc: usize, dt: f64, steps: usize) -> Self {
        Self {
            speed: 1.0,
            density: 1.0,
            dt,
            steps,
            wake: WakeModel::Free,
            wake_core: Core3d::Vatistas2 {
                rc: 0.1 * chord / nc.max(1) as f64,
            },
            bound_core: Core3d::CutOff { eps: 1e-8 * chord },
            panel_loads: LoadMethod::KatzPlotkin,
            trailing_edge_row: TrailingEdgeRow::StepFraction(0.25),
            tip_shedding: false,
        }
    }

    fn validate(&self) -> Result<(), Uvlm3dError> {
        positive("speed", self.speed)?;
        positive("density", self.density)?;
        positive("dt", self.dt)?;
        count("steps", self.steps, 1)?;
        self.wake_core.validate()?;
        self.bound_core.validate()?;
        if let TrailingEdgeRow::StepFraction(f) = self.trailing_edge_row
            && !(f > 0.0 && f <= 1.0)
        {
            return Err(Uvlm3dError::OutOfRange {
                field: "trailing_edge_row fraction",
                value: f,
                range: "(0, 1]",
            });
        }
        Ok(())
    }
}

/// Loads of one step, by both methods.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepRecord {
    /// Time `t_n = n·dt`.
    pub t: f64,
    /// Katz & Plotkin panel method (Eqs. 5.11–5.20).
    pub katz_plotkin: Coefficients,
    /// Kutta–Joukowski on every bound segment plus `ρ ∂Γ/∂t A n`.
    pub kutta_joukowski: Coefficients,
}

/// Kinematics, edges, shedding line and the shed edge of every bound edge of a run.
pub(crate) type RunStructure<'a> = (
    &'a WingKinematics3d,
    &'a [Edge],
    &'a SheddingLine,
    &'a [Option<(usize, f64)>],
);

/// The state of one step kept for the adjoint sweep: ring nodes (with the moved trailing
/// row) and their velocities, panel frames, circulations, the wake, wing-segment and midpoint
/// velocities, and the wake node positions after the step's shedding.
#[derive(Debug, Clone)]
pub(crate) struct StepSnapshot {
    pub nodes: Vec<[f64; 3]>,
    pub node_vel: Vec<[f64; 3]>,
    pub frames: Vec<PanelFrame>,
    pub gamma: Vec<f64>,
    pub vw: [Vec<f64>; 3],
    pub vc: [Vec<f64>; 3],
    pub vmid: [Vec<f64>; 3],
    pub wake_x: Vec<f64>,
    pub wake_y: Vec<f64>,
    pub wake_z: Vec<f64>,
}

/// Time-marching solver state. Build with [`UnsteadyVlm::new`], advance with
/// [`UnsteadyVlm::step`] or [`UnsteadyVlm::run`].
pub struct UnsteadyVlm {
    geom: WingGeometry,
    kin: WingKinematics3d,
    cfg: SimulationConfig,
    edges: Vec<Edge>,
    shed: SheddingLine,
    // per bound edge: the newest wake column lying on it and its orientation sign
    shed_edge: Vec<Option<(usize, f64)>>,
    n: usize,
    // current wing state
    nodes: Vec<[f64; 3]>,
    node_vel: Vec<[f64; 3]>,
    /// Moved panel corners (filled only under [`crate::Collocation::PanelThreeQuarter`]).
    panel_nodes: Vec<[f64; 3]>,
    frames: Vec<PanelFrame>,
    gamma: Vec<f64>,
    gamma_prev: Vec<f64>,
    // wake
    wake: WakeSheet,
    wake_u: Vec<f64>,
    wake_v: Vec<f64>,
    wake_w: Vec<f64>,
    // linear algebra
    a_rm: Vec<f64>,
    lu: Mat<f64>,
    perm: Vec<usize>,
    perm_inv: Vec<usize>,
    mem: MemBuffer,
    rhs: Mat<f64>,
    factored: bool,
    constant_matrix: bool,
    te_offset: Vec<[f64; 3]>,
    edge_k: Vec<(f64, f64)>,
    // sources and scratch
    bound_segs: Segments3d,
    chord_segs: Segments3d,
    wake_src: SheetSources,
    // the bound lattice as a sheet (nodes, ring strengths −Γ) for the wake-convection pass
    bound_sheet: WakeSheet,
    bound_src: SheetSources,
    cp: [Vec<f64>; 3],
    vw: [Vec<f64>; 3],
    vc: [Vec<f64>; 3],
    mid: [Vec<f64>; 3],
    vmid: [Vec<f64>; 3],
    scratch: ImageScratch,
    dcp: Vec<f64>,
    b0: Vec<f64>,
    interactions: u64,
    history: Vec<StepRecord>,
}

impl std::fmt::Debug for UnsteadyVlm {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("UnsteadyVlm")
            .field("rings", &self.geom.rings())
            .field("step", &self.n)
            .field("wake_rings", &self.wake.rings())
            .finish()
    }
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Row-major influence matrix (Eq. 5.7's `A`) of the bound `edges` at node positions `nodes`
/// on the control points and normals of `frames`, with the root image when `image`
/// (`edge_k` is scratch for the edges' core constants).
pub(crate) fn assemble_influence(
    core: Core3d,
    edges: &[Edge],
    nodes: &[[f64; 3]],
    frames: &[PanelFrame],
    image: bool,
    edge_k: &mut Vec<(f64, f64)>,
    a_rm: &mut [f64],
) {
    let nr = frames.len();
    edge_consts(core, edges, nodes, edge_k);
    let consts = &*edge_k;
    // Each shared edge is evaluated once per control point (node distances once per node);
    // its normal wash is then added to the two rings it separates.
    a_rm.par_chunks_mut(nr)
        .enumerate()
        .for_each_init(Vec::new, |rel, (i, row)| {
            row.fill(0.0);
            influence_row(
                core,
                consts,
                edges,
                nodes,
                frames[i].cp,
                frames[i].n,
                image,
                rel,
                row,
            );
        });
}

/// The moved state of the undeformed point `x0`, kept on the symmetry plane when `x0` is a
/// root point (`y = 0`: the imaged half's first column, the full wing's shared middle column).
/// Flapping about the root x-axis moves root points with z ≠ 0 (camber) off the plane; keeping
/// them on it means the two halves neither overlap nor leave a gap and the root edge carries no
/// net vorticity. (A lattice per half whose root edges separate instead, as in PteraSoftware,
/// puts a spurious root-vortex pair there: docs/chapter5-uvlm3d.md.)
pub(crate) fn root_on_plane(x0: [f64; 3], mut s: PointState3d) -> PointState3d {
    if x0[1] == 0.0 {
        s.position[1] = 0.0;
        s.velocity[1] = 0.0;
    }
    s
}

impl UnsteadyVlm {
    /// Solver for wing `geom` moving by `kin` (its span must equal the geometry's).
    pub fn new(
        geom: WingGeometry,
        kin: WingKinematics3d,
        cfg: SimulationConfig,
    ) -> Result<Self, Uvlm3dError> {
        cfg.validate()?;
        if (kin.span() - geom.span).abs() > 1e-9 * geom.span {
            return Err(Uvlm3dError::OutOfRange {
                field: "kinematics span",
                value: kin.span(),
                range: "equal to the geometry's full span",
            });
        }
        let nr = geom.rings();
        let skip_root = geom.symmetry == Symmetry::HalfWithImage;
        let edges = grid_edges(geom.nc, geom.ns, skip_root);
        let shed = SheddingLine::new(geom.nc, geom.ns, &edges, cfg.tip_shedding, skip_root);
        let mut shed_edge = vec![None; edges.len()];
        for (c, &(e, sign)) in shed.edges.iter().enumerate() {
            shed_edge[e] = Some((c, sign));
        }
        let rows = cfg.steps + 1;
        let wake = WakeSheet::with_capacity(shed.segments(), rows);
        let wn = wake.x.capacity();
        let scratch_req =
            factor::lu_in_place_scratch::<usize, f64>(nr, nr, Par::Seq, Default::default())
                .or(solve::solve_in_place_scratch::<usize, f64>(nr, 1, Par::Seq));
        let constant_matrix = kin.is_rigid_translation();
        let ne = edges.len();
        let v3 = |n: usize| {
            [
                Vec::with_capacity(n),
                Vec::with_capacity(n),
                Vec::with_capacity(n),
            ]
        };
        Ok(Self {
            nodes: geom.nodes.clone(),
            node_vel: vec![[0.0; 3]; geom.nodes.len()],
            panel_nodes: match geom.collocation {
                crate::Collocation::RingCentroid => Vec::new(),
                crate::Collocation::PanelThreeQuarter => geom.panel_nodes.clone(),
            },
            frames: vec![PanelFrame::default(); nr],
            gamma: vec![0.0; nr],
            gamma_prev: vec![0.0; nr],
            wake,
            wake_u: Vec::with_capacity(wn),
            wake_v: Vec::with_capacity(wn),
            wake_w: Vec::with_capacity(wn),
            a_rm: vec![0.0; nr * nr],
            lu: Mat::zeros(nr, nr),
            perm: vec![0; nr],
            perm_inv: vec![0; nr],
            mem: MemBuffer::new(scratch_req),
            rhs: Mat::zeros(nr, 1),
            factored: false,
            constant_matrix,
            te_offset: vec![[f64::NAN; 3]; geom.ns + 1],
            edge_k: Vec::with_capacity(ne),
            bound_segs: Segments3d::with_capacity(ne),
            chord_segs: Segments3d::with_capacity(ne),
            wake_src: SheetSources::default(),
            bound_sheet: WakeSheet::with_capacity(geom.ns, geom.nc + 1),
            bound_src: SheetSources::default(),
            cp: v3(nr),
            vw: v3(nr),
            vc: v3(nr),
            mid: v3(ne),
            vmid: v3(ne),
            scratch: ImageScratch::default(),
            dcp: vec![0.0; nr],
            b0: Vec::with_capacity(nr),
            interactions: 0,
            history: Vec::with_capacity(cfg.steps),
            edges,
            shed,
            shed_edge,
            n: 0,
            geom,
            kin,
            cfg,
        })
    }

    /// Geometry.
    pub fn geometry(&self) -> &WingGeometry {
        &self.geom
    }
    /// Configuration.
    pub fn config(&self) -> &SimulationConfig {
        &self.cfg
    }
    /// Steps taken.
    pub fn steps_done(&self) -> usize {
        self.n
    }
    /// Ring circulations of the last step (`nc × ns`, row-major by chordwise row).
    pub fn gamma(&self) -> &[f64] {
        &self.gamma
    }
    /// Current wing ring nodes.
    pub fn nodes(&self) -> &[[f64; 3]] {
        &self.nodes
    }
    /// Wake sheet.
    pub fn wake(&self) -> &WakeSheet {
        &self.wake
    }
    /// ΔC_p of each panel at the last step (normal force / (q A), positive upwards).
    pub fn delta_cp(&self) -> &[f64] {
        &self.dcp
    }
    /// History of loads.
    pub fn history(&self) -> &[StepRecord] {
        &self.history
    }
    /// Segment–point interactions evaluated so far (images counted).
    pub fn interactions(&self) -> u64 {
        self.interactions
    }

    /// The state of the last step that the adjoint sweep reads ([`crate::sensitivity`]).
    pub(crate) fn snapshot(&self) -> StepSnapshot {
        StepSnapshot {
            nodes: self.nodes.clone(),
            node_vel: self.node_vel.clone(),
            frames: self.frames.clone(),
            gamma: self.gamma.clone(),
            vw: self.vw.clone(),
            vc: self.vc.clone(),
            vmid: self.vmid.clone(),
            wake_x: self.wake.x.clone(),
            wake_y: self.wake.y.clone(),
            wake_z: self.wake.z.clone(),
        }
    }

    /// The fixed parts of the run: kinematics, edges, shedding line and the shed edge of every
    /// bound edge.
    pub(crate) fn structure(&self) -> RunStructure<'_> {
        (&self.kin, &self.edges, &self.shed, &self.shed_edge)
    }

    fn image(&self) -> bool {
        self.geom.symmetry == Symmetry::HalfWithImage
    }

    fn count_interactions(&mut self, targets: usize, sources: usize) {
        let f = if self.image() { 2 } else { 1 };
        self.interactions += (f * targets * sources) as u64;
    }

    /// Runs all remaining steps.
    pub fn run(&mut self) -> Result<&[StepRecord], Uvlm3dError> {
        while self.n < self.cfg.steps {
            self.step()?;
        }
        Ok(&self.history)
    }

    /// Advances one time step and returns its loads.
    pub fn step(&mut self) -> Result<StepRecord, Uvlm3dError> {
        let n = self.n;
        let dt = self.cfg.dt;
        let t = n as f64 * dt;
        let image = self.image();
        let (nc, ns) = (self.geom.nc, self.geom.ns);
        // 1. convect the wake with the velocities of the previous step (Eqs. 5.9–5.10)
        if n > 0 {
            let m = self.wake.x.len();
            for b in [&mut self.wake_u, &mut self.wake_v, &mut self.wake_w] {
                b.clear();
                b.resize(m, 0.0);
            }
            if self.cfg.wake == WakeModel::Free {
                // The bound lattice is a ring sheet too (LE row first, so with −Γ: see
                // `bound_sheet`); wake nodes come close to its segments (the newest row sits
                // on the trailing row), so those interactions use the wake core as well.
                add_sheet_velocity(
                    &self.wake.x,
                    &self.wake.y,
                    &self.wake.z,
                    &self.bound_sheet,
                    &self.bound_src,
                    image,
                    (&mut self.wake_u, &mut self.wake_v, &mut self.wake_w),
                )?;
                add_sheet_velocity(
                    &self.wake.x,
                    &self.wake.y,
                    &self.wake.z,
                    &self.wake,
                    &self.wake_src,
                    image,
                    (&mut self.wake_u, &mut self.wake_v, &mut self.wake_w),
                )?;
                let s = self.bound_segs.len() + self.wake_src.len();
                self.count_interactions(m, s);
            }
            let u = self.cfg.speed;
            for k in 0..m {
                let (du, dv, dw) = (self.wake_u[k] + u, self.wake_v[k], self.wake_w[k]);
                if !(du.is_finite() && dv.is_finite() && dw.is_finite()) {
                    return Err(Uvlm3dError::Diverged {
                        step: n,
                        what: "wake velocity",
                    });
                }
                self.wake.x[k] += du * dt;
                self.wake.y[k] += dv * dt;
                self.wake.z[k] += dw * dt;
            }
            if image {
                // root nodes stay in the symmetry plane (their image velocity has no y part
                // analytically; this removes round-off drift)
                for r in 0..self.wake.node_rows() {
                    self.wake.y[r * self.wake.ncols] = 0.0;
                }
            }
            for &r in &self.shed.rings {
                self.wake.gamma.push(self.gamma[r]);
            }
        }
        // 2. move the wing to t_n
        self.update_wing(t)?;
        // 3. new trailing-edge node row; check it lies downstream of the TE
        let te_row = nc;
        if n > 0 {
            let last = self.wake.node_rows() - 1;
            for j in 0..=ns {
                let p = self.nodes[self.geom.node(te_row, j)];
                let q = self.wake.node(last, self.shed.te_start + j);
                let jr = j.min(ns - 1);
                let tau = self.frames[(nc - 1) * ns + jr].tau;
                if dot(sub(q, p), tau) <= 0.0 {
                    return Err(Uvlm3dError::WakeCrossesWing { step: n, dt });
                }
            }
        }
        {
            let (line, nodes) = (&self.shed, &self.nodes);
            self.wake.push_nodes(line.nodes.iter().map(|&k| nodes[k]));
        }
        self.wake_src.fill(&self.wake, self.cfg.wake_core, image);
        // 4. influence matrix
        if !(self.factored && self.constant_matrix) {
            self.assemble_and_factor(n)?;
        }
        // 5. right-hand side: −(V∞ − V_LS + V_W)·n (Eq. 5.7)
        let nr = self.geom.rings();
        for c in self.vw.iter_mut() {
            c.clear();
            c.resize(nr, 0.0);
        }
        {
            let [vx, vy, vz] = &mut self.vw;
            add_sheet_velocity(
                &self.cp[0],
                &self.cp[1],
                &self.cp[2],
                &self.wake,
                &self.wake_src,
                image,
                (vx, vy, vz),
            )?;
        }
        self.count_interactions(nr, self.wake_src.len());
        let u = self.cfg.speed;
        for i in 0..nr {
            let f = &self.frames[i];
            let v = [
                u - f.vel[0] + self.vw[0][i],
                -f.vel[1] + self.vw[1][i],
                -f.vel[2] + self.vw[2][i],
            ];
            self.rhs[(i, 0)] = -dot(v, f.n);
        }
        self.solve(n)?;
        self.gamma_prev.copy_from_slice(&self.gamma);
        for i in 0..nr {
            self.gamma[i] = self.rhs[(i, 0)];
        }
        // 6. sources with the new circulations
        let g = &self.gamma;
        fill_segments(&mut self.bound_segs, &self.edges, &self.nodes, g, |_| true);
        if self.cfg.wake == WakeModel::Free {
            // A sheet's spanwise segment on node row m carries g(m−1) − g(m) and its chordwise
            // ones run downstream-row → upstream-row; the bound lattice's rows run the other
            // way (leading edge first), so the same segments need g = −Γ.
            let b = &mut self.bound_sheet;
            b.x.clear();
            b.y.clear();
            b.z.clear();
            b.gamma.clear();
            b.push_nodes(self.nodes.iter().copied());
            b.gamma.extend(g.iter().map(|x| -x));
            self.bound_src.fill(b, self.cfg.wake_core, image);
        }
        // K&P's w_ind: the chordwise bound segments, plus the trailing-edge spanwise segments
        // (no ring behind them), which coincide with the newest wake row's front legs in
        // `vw`: only their sum, the shed vorticity, belongs to "the wake" (alone, the front
        // legs put a lifting vortex at the trailing edge whose upwash turns the induced drag
        // of a steady wing into thrust)
        fill_segments(&mut self.chord_segs, &self.edges, &self.nodes, g, |e| {
            !e.spanwise || e.plus.is_none()
        });
        // 7. loads
        let rec = self.loads(n, t)?;
        self.history.push(rec);
        self.n += 1;
        Ok(rec)
    }

    fn update_wing(&mut self, t: f64) -> Result<(), Uvlm3dError> {
        let f = self.kin.frame(t);
        for (k, x0) in self.geom.nodes.iter().enumerate() {
            let s = root_on_plane(*x0, self.kin.point(&f, *x0)?);
            self.nodes[k] = s.position;
            self.node_vel[k] = s.velocity;
        }
        if self.geom.collocation == crate::Collocation::PanelThreeQuarter {
            for (k, x0) in self.geom.panel_nodes.iter().enumerate() {
                self.panel_nodes[k] = root_on_plane(*x0, self.kin.point(&f, *x0)?).position;
            }
        }
        let (nc, ns) = (self.geom.nc, self.geom.ns);
        for c in self.cp.iter_mut() {
            c.clear();
        }
        let g = &self.geom;
        // the moved ring corners, or the moved panel corners (`WingGeometry::frame_nodes`)
        let pts = match g.collocation {
            crate::Collocation::RingCentroid => &self.nodes,
            crate::Collocation::PanelThreeQuarter => &self.panel_nodes,
        };
        for i in 0..nc {
            for j in 0..ns {
                let k = i * ns + j;
                let s = self.kin.point(&f, g.control_points[k])?;
                let c = g.corners(i, j).map(|n| pts[n]);
                self.frames[k] = PanelFrame::new(c, s.position, s.velocity);
                self.cp[0].push(s.position[0]);
                self.cp[1].push(s.position[1]);
                self.cp[2].push(s.position[2]);
            }
        }
        // The panel frames (normals, areas) above use the wing's own quarter-panel geometry;
        // only the vortex lattice's trailing row moves with the step (see TrailingEdgeRow).
        if let TrailingEdgeRow::StepFraction(frac) = self.cfg.trailing_edge_row {
            let h = frac * self.cfg.dt;
            let u = self.cfg.speed;
            for j in 0..=ns {
                let s = self.kin.point(&f, self.geom.trailing_edge()[j])?;
                let v = s.velocity;
                let k = self.geom.node(nc, j);
                let off = [h * (u - v[0]), -h * v[1], -h * v[2]];
                self.nodes[k] = [
                    s.position[0] + off[0],
                    s.position[1] + off[1],
                    s.position[2] + off[2],
                ];
                self.node_vel[k] = v;
                // A wing that only translates keeps its factored matrix only while the
                // trailing row keeps its offset (constant velocity).
                if self.te_offset[j] != off {
                    self.te_offset[j] = off;
                    self.factored = false;
                }
            }
            if self.image() {
                let k = self.geom.node(nc, 0);
                self.nodes[k][1] = 0.0;
                self.node_vel[k][1] = 0.0;
            }
        }
        Ok(())
    }

    fn assemble_and_factor(&mut self, step: usize) -> Result<(), Uvlm3dError> {
        let nr = self.geom.rings();
        assemble_influence(
            self.cfg.bound_core,
            &self.edges,
            &self.nodes,
            &self.frames,
            self.image(),
            &mut self.edge_k,
            &mut self.a_rm,
        );
        let ne = self.edges.len();
        self.count_interactions(nr, ne);
        let a = MatRef::from_row_major_slice(&self.a_rm, nr, nr);
        self.lu.copy_from(a);
        let stack = MemStack::new(&mut self.mem);
        factor::lu_in_place(
            self.lu.as_mut(),
            &mut self.perm,
            &mut self.perm_inv,
            Par::Seq,
            stack,
            Default::default(),
        );
        // A zero or tiny pivot means a singular lattice (coincident control points, collapsed
        // panels): refuse rather than return garbage.
        let mut dmax = 0.0f64;
        let mut dmin = f64::INFINITY;
        for i in 0..nr {
            let d = self.lu[(i, i)].abs();
            dmax = dmax.max(d);
            dmin = dmin.min(d);
        }
        if !(dmin.is_finite() && dmin > 1e-13 * dmax) {
            return Err(Uvlm3dError::SingularMatrix {
                step,
                residual: if dmax > 0.0 { dmin / dmax } else { f64::NAN },
            });
        }
        self.factored = true;
        Ok(())
    }

    fn solve(&mut self, step: usize) -> Result<(), Uvlm3dError> {
        let nr = self.geom.rings();
        let bnorm: f64 = (0..nr).map(|i| self.rhs[(i, 0)].abs()).fold(0.0, f64::max);
        self.b0.clear();
        self.b0.extend((0..nr).map(|i| self.rhs[(i, 0)]));
        let b0 = &self.b0;
        let stack = MemStack::new(&mut self.mem);
        let perm = faer::perm::PermRef::new_checked(&self.perm, &self.perm_inv, nr);
        solve::solve_in_place(
            self.lu.as_ref(),
            self.lu.as_ref(),
            perm,
            self.rhs.as_mut(),
            Par::Seq,
            stack,
        );
        // residual check against the unfactored matrix
        let mut rmax = 0.0f64;
        let mut xmax = 0.0f64;
        for i in 0..nr {
            let row = &self.a_rm[i * nr..(i + 1) * nr];
            let mut s = -b0[i];
            for j in 0..nr {
                s += row[j] * self.rhs[(j, 0)];
            }
            rmax = rmax.max(s.abs());
            xmax = xmax.max(self.rhs[(i, 0)].abs());
        }
        let amax = self.a_rm.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let rel = rmax / (amax * xmax * nr as f64 + bnorm + f64::MIN_POSITIVE);
        if !(rel.is_finite() && rel < 1e-8) {
            return Err(Uvlm3dError::SingularMatrix {
                step,
                residual: rel,
            });
        }
        Ok(())
    }

    fn loads(&mut self, n: usize, t: f64) -> Result<StepRecord, Uvlm3dError> {
        let nr = self.geom.rings();
        let image = self.image();
        // velocities at control points from the chordwise and trailing-edge bound segments
        // (K&P's w_ind, see the end of `step`)
        for c in self.vc.iter_mut() {
            c.clear();
            c.resize(nr, 0.0);
        }
        {
            let [x, y, z] = &mut self.vc;
            add_velocity(
                &self.cp[0],
                &self.cp[1],
                &self.cp[2],
                &self.chord_segs,
                self.cfg.bound_core,
                image,
                (x, y, z),
                &mut self.scratch,
            )?;
        }
        // velocities at bound edge midpoints (Kutta–Joukowski)
        for c in self.mid.iter_mut() {
            c.clear();
        }
        for e in &self.edges {
            let (a, b) = (self.nodes[e.a], self.nodes[e.b]);
            for k in 0..3 {
                self.mid[k].push(0.5 * (a[k] + b[k]));
            }
        }
        let ne = self.edges.len();
        for c in self.vmid.iter_mut() {
            c.clear();
            c.resize(ne, 0.0);
        }
        {
            let [x, y, z] = &mut self.vmid;
            add_velocity(
                &self.mid[0],
                &self.mid[1],
                &self.mid[2],
                &self.bound_segs,
                self.cfg.bound_core,
                image,
                (&mut *x, &mut *y, &mut *z),
                &mut self.scratch,
            )?;
            add_sheet_velocity(
                &self.mid[0],
                &self.mid[1],
                &self.mid[2],
                &self.wake,
                &self.wake_src,
                image,
                (x, y, z),
            )?;
        }
        self.count_interactions(nr, self.chord_segs.len());
        self.count_interactions(ne, self.bound_segs.len() + self.wake_src.len());
        let dt = if n == 0 { f64::INFINITY } else { self.cfg.dt };
        let ctx = loads::LoadContext {
            geom: &self.geom,
            frames: &self.frames,
            nodes: &self.nodes,
            node_vel: &self.node_vel,
            edges: &self.edges,
            gamma: &self.gamma,
            gamma_prev: &self.gamma_prev,
            wake_new: &self.wake.gamma
                [self.wake.gamma.len().saturating_sub(self.shed.segments())..],
            shed_edge: &self.shed_edge,
            vw: &self.vw,
            vc: &self.vc,
            vmid: &self.vmid,
            speed: self.cfg.speed,
            density: self.cfg.density,
            dt,
        };
        let (kp, dcp_kp) = loads::katz_plotkin(&ctx);
        let (kj, dcp_kj) = loads::kutta_joukowski(&ctx);
        self.dcp = match self.cfg.panel_loads {
            LoadMethod::KatzPlotkin => dcp_kp,
            LoadMethod::KuttaJoukowski => dcp_kj,
        };
        for c in [
            kp.cl,
            kp.ct,
            kp.cp,
            kp.cp_flight,
            kj.cl,
            kj.ct,
            kj.cp,
            kj.cp_flight,
        ] {
            if !c.is_finite() {
                return Err(Uvlm3dError::Diverged {
                    step: n,
                    what: "load coefficient",
                });
            }
        }
        Ok(StepRecord {
            t,
            katz_plotkin: kp,
            kutta_joukowski: kj,
        })
    }
}
