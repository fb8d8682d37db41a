//! Biot–Savart velocity of a structured ring sheet (the wake), node by node — the `O(N_w²)`
//! part of a free-wake step.
//!
//! `uvlm-core`'s generic kernel treats every segment on its own: two square roots (`|r₁|`,
//! `|r₂|`) per segment–point interaction, plus one for a Vatistas core. On the wake sheet each
//! node is shared by up to four segments, so for a block of `TB` (16) targets the distances
//! `r = P − N` and `|r|` are computed once per **node** and row by row (two node rows of a
//! block stay in L1); the spanwise segments of a row (`j → j + 1`) and the chordwise segments
//! to the previous row (`(m, j) → (m − 1, j)`) then read them. Eq. 5.3 is evaluated as
//! `V = Γ/(4π) · (r₁ × r₂) · (|r₁| + |r₂|)(|r₁||r₂| − r₁·r₂) / (|r₁||r₂| D)` with
//! `D = |r₁ × r₂|²` regularised exactly as in `uvlm-core` (`D + r_c²|r₀|²` for Scully,
//! `√(D² + r_c⁴|r₀|⁴)` for Vatistas `n = 2`, the same cut-offs), so a Scully or cut-off core
//! costs no square root per interaction and a Vatistas core one. The target loop is a
//! branch-free map over `TB` lanes (monomorphised per core, AVX-512 or AVX2 chosen at run
//! time, no fast-math), zero-strength segments (the root chordwise ones, cancelled by the image) are
//! skipped, and blocks of targets are split over rayon tasks. Measured on issue 6's free-wake
//! case: 1.9 s instead of 3.5 s of CPU for the whole run with PteraSoftware's cores, 2.5 s
//! instead of 4.3 s with the default Vatistas core (see docs/performance.md).

use rayon::prelude::*;
use uvlm_core::Core3d;

use crate::error::Uvlm3dError;
use crate::lattice::{WakeSheet, chordwise_strength, spanwise_strength};

/// Relative cut-off of `Core3d::Singular` (as in `uvlm-core`: `h > 1e-12 |r₀|`).
const REL_TINY2: f64 = 1e-24;
const INV_4PI: f64 = 0.25 * std::f64::consts::FRAC_1_PI;

/// Per-segment data of a [`WakeSheet`] (strengths over 4π and core constants) for
/// [`add_sheet_velocity`]; rebuild with [`SheetSources::fill`] whenever the sheet's nodes or
/// strengths change (capacity is kept between fills).
#[derive(Debug, Default, Clone)]
pub struct SheetSources {
    ncols: usize,
    nodes: usize,
    /// Spanwise segment `i` (`i → i + 1`): `Γ/4π`, zero at row ends.
    gs: Vec<f64>,
    /// Its core constant and end-point threshold.
    ks: Vec<f64>,
    ts: Vec<f64>,
    /// Chordwise segment `i` (`i + ncols → i`).
    gc: Vec<f64>,
    kc: Vec<f64>,
    tc: Vec<f64>,
    /// Segments with non-zero strength (for interaction counts).
    active: usize,
    /// Core of the last fill.
    reg: Option<Reg>,
}

#[derive(Debug, Clone, Copy)]
enum Reg {
    Singular,
    CutOff { eps2: f64 },
    Rankine { rc2: f64 },
    Scully { rc2: f64 },
    Vatistas2 { rc2: f64 },
}

impl Reg {
    fn of(core: Core3d) -> Self {
        match core {
            Core3d::Singular => Reg::Singular,
            Core3d::CutOff { eps } => Reg::CutOff { eps2: eps * eps },
            Core3d::Rankine { rc } => Reg::Rankine { rc2: rc * rc },
            Core3d::Scully { rc } => Reg::Scully { rc2: rc * rc },
            Core3d::Vatistas2 { rc } => Reg::Vatistas2 { rc2: rc * rc },
        }
    }
    /// `(k, t)`: the per-segment core constant and the squared end-point distance below which
    /// the interaction is zero (the conventions of `uvlm-core`'s kernels).
    fn consts(self, r02: f64) -> (f64, f64) {
        match self {
            Reg::Singular => (REL_TINY2 * r02 * r02, REL_TINY2 * r02),
            Reg::CutOff { eps2 } => (eps2 * r02, eps2),
            Reg::Rankine { rc2 } | Reg::Scully { rc2 } => (rc2 * r02, REL_TINY2 * r02),
            Reg::Vatistas2 { rc2 } => {
                let k = rc2 * r02;
                (k * k, REL_TINY2 * r02)
            }
        }
    }
}

impl SheetSources {
    /// Segment data of `w` with `core`; with `skip_root`, the chordwise segments on `j = 0`
    /// are dropped (they cancel with their root-plane image).
    pub fn fill(&mut self, w: &WakeSheet, core: Core3d, skip_root: bool) {
        let nc = w.ncols;
        let ns = nc.saturating_sub(1);
        let nodes = w.x.len();
        let rr = w.ring_rows();
        let reg = Reg::of(core);
        self.ncols = nc;
        self.nodes = nodes;
        self.active = 0;
        for v in [
            &mut self.gs,
            &mut self.ks,
            &mut self.ts,
            &mut self.gc,
            &mut self.kc,
            &mut self.tc,
        ] {
            v.clear();
        }
        if nodes < 2 || ns == 0 {
            return;
        }
        let r02 = |a: usize, b: usize| {
            let (dx, dy, dz) = (w.x[b] - w.x[a], w.y[b] - w.y[a], w.z[b] - w.z[a]);
            dx * dx + dy * dy + dz * dz
        };
        let push = |gv: &mut Vec<f64>, kv: &mut Vec<f64>, tv: &mut Vec<f64>, s: f64, l2| {
            let (k, t) = reg.consts(l2);
            gv.push(s * INV_4PI);
            kv.push(k);
            tv.push(t);
            usize::from(s != 0.0)
        };
        for i in 0..nodes - 1 {
            let (m, j) = (i / nc, i % nc);
            let s = if j < ns {
                spanwise_strength(&w.gamma, ns, rr, m, j)
            } else {
                0.0
            };
            self.active += push(&mut self.gs, &mut self.ks, &mut self.ts, s, r02(i, i + 1));
        }
        for i in 0..nodes.saturating_sub(nc) {
            let (k, j) = (i / nc, i % nc);
            let s = if skip_root && j == 0 {
                0.0
            } else {
                chordwise_strength(&w.gamma, ns, k, j)
            };
            self.active += push(&mut self.gc, &mut self.kc, &mut self.tc, s, r02(i + nc, i));
        }
        self.reg = Some(reg);
    }

    /// Segments with non-zero strength.
    pub fn len(&self) -> usize {
        self.active
    }

    /// True when no segment has a non-zero strength.
    pub fn is_empty(&self) -> bool {
        self.active == 0
    }
}

/// Regularisation of one interaction, monomorphised so that the target loop is branch-free.
trait Regul: Copy + Send + Sync {
    /// Denominator `D` from `c2 = |r₁ × r₂|²` and the segment constant `k`.
    fn den(&self, c2: f64, k: f64) -> f64;
    /// Whether the interaction counts (`n1s`, `n2s` = squared end-point distances).
    fn ok(&self, c2: f64, k: f64, n1s: f64, n2s: f64, t: f64) -> bool;
}
#[derive(Clone, Copy)]
struct CutLike;
#[derive(Clone, Copy)]
struct RankineR;
#[derive(Clone, Copy)]
struct ScullyR;
#[derive(Clone, Copy)]
struct Vatistas2R;
impl Regul for CutLike {
    #[inline(always)]
    fn den(&self, c2: f64, _k: f64) -> f64 {
        c2
    }
    #[inline(always)]
    fn ok(&self, c2: f64, k: f64, n1s: f64, n2s: f64, t: f64) -> bool {
        (c2 > k) & (n1s > t) & (n2s > t)
    }
}
impl Regul for RankineR {
    #[inline(always)]
    fn den(&self, c2: f64, k: f64) -> f64 {
        c2.max(k)
    }
    #[inline(always)]
    fn ok(&self, _c2: f64, _k: f64, n1s: f64, n2s: f64, t: f64) -> bool {
        (n1s > t) & (n2s > t)
    }
}
impl Regul for ScullyR {
    #[inline(always)]
    fn den(&self, c2: f64, k: f64) -> f64 {
        c2 + k
    }
    #[inline(always)]
    fn ok(&self, _c2: f64, _k: f64, n1s: f64, n2s: f64, t: f64) -> bool {
        (n1s > t) & (n2s > t)
    }
}
impl Regul for Vatistas2R {
    #[inline(always)]
    fn den(&self, c2: f64, k: f64) -> f64 {
        (c2 * c2 + k).sqrt()
    }
    #[inline(always)]
    fn ok(&self, _c2: f64, _k: f64, n1s: f64, n2s: f64, t: f64) -> bool {
        (n1s > t) & (n2s > t)
    }
}

/// Targets per block: two node rows of distances for a block stay in L1.
const TB: usize = 16;

/// Distances from the block's targets to the nodes of one sheet row, `[node][target]`.
#[derive(Clone, Default)]
struct RowBuf {
    rx: Vec<[f64; TB]>,
    ry: Vec<[f64; TB]>,
    rz: Vec<[f64; TB]>,
    rn: Vec<[f64; TB]>,
}

impl RowBuf {
    fn fit(&mut self, n: usize) {
        for b in [&mut self.rx, &mut self.ry, &mut self.rz, &mut self.rn] {
            b.resize(n, [0.0; TB]);
        }
    }
}

/// Scratch of one rayon task (grown once, reused for every block).
#[derive(Clone, Default)]
struct Scratch {
    cur: RowBuf,
    prev: RowBuf,
}

#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn segment_block<R: Regul>(
    reg: R,
    a: (&[f64; TB], &[f64; TB], &[f64; TB], &[f64; TB]),
    b: (&[f64; TB], &[f64; TB], &[f64; TB], &[f64; TB]),
    g: f64,
    k: f64,
    t: f64,
    acc: &mut [[f64; TB]; 3],
) {
    for i in 0..TB {
        let (f, [cx, cy, cz]) = segment_factor(
            reg,
            [a.0[i], a.1[i], a.2[i], a.3[i]],
            [b.0[i], b.1[i], b.2[i], b.3[i]],
            k,
            t,
        );
        let gf = g * f;
        acc[0][i] += gf * cx;
        acc[1][i] += gf * cy;
        acc[2][i] += gf * cz;
    }
}

/// Biot–Savart factor of one straight segment from its end-point vectors `r₁`, `r₂` (target
/// minus node, with their lengths as the fourth entry): the induced velocity per unit
/// circulation is `f·(r₁ × r₂)`, `f = (|r₁| + |r₂|)(|r₁||r₂| − r₁·r₂) / (|r₁||r₂| D)` with the
/// core's denominator `D` (the segment law written with the end-point vectors only), and
/// `f = 0` where the core cuts the interaction off. Returns `(f, r₁ × r₂)`; multiply by
/// `Γ/(4π)`.
#[inline(always)]
fn segment_factor<R: Regul>(reg: R, r1: [f64; 4], r2: [f64; 4], k: f64, t: f64) -> (f64, [f64; 3]) {
    let [x1, y1, z1, n1] = r1;
    let [x2, y2, z2, n2] = r2;
    let cx = y1 * z2 - z1 * y2;
    let cy = z1 * x2 - x1 * z2;
    let cz = x1 * y2 - y1 * x2;
    let c2 = cx * cx + cy * cy + cz * cz;
    let d = x1 * x2 + y1 * y2 + z1 * z2;
    let p = n1 * n2;
    let f = (n1 + n2) * (p - d) / (p * reg.den(c2, k));
    let f = if reg.ok(c2, k, n1 * n1, n2 * n2, t) {
        f
    } else {
        0.0
    };
    (f, [cx, cy, cz])
}

/// Velocity at `TB` targets `p` (block arrays) from the whole sheet.
#[inline(always)]
fn block_velocity<R: Regul>(
    reg: R,
    src: &SheetSources,
    w: &WakeSheet,
    p: (&[f64; TB], &[f64; TB], &[f64; TB]),
    s: &mut Scratch,
) -> [[f64; TB]; 3] {
    let nc = src.ncols;
    let rows = src.nodes / nc;
    let mut acc = [[0.0f64; TB]; 3];
    for m in 0..rows {
        {
            let c = &mut s.cur;
            for j in 0..nc {
                let q = m * nc + j;
                let (nx, ny, nz) = (w.x[q], w.y[q], w.z[q]);
                let (rx, ry, rz, rn) = (&mut c.rx[j], &mut c.ry[j], &mut c.rz[j], &mut c.rn[j]);
                for i in 0..TB {
                    let (a, b, cc) = (p.0[i] - nx, p.1[i] - ny, p.2[i] - nz);
                    rx[i] = a;
                    ry[i] = b;
                    rz[i] = cc;
                    rn[i] = (a * a + b * b + cc * cc).sqrt();
                }
            }
        }
        let c = &s.cur;
        // spanwise segments of row m: node j → j + 1
        for j in 0..nc - 1 {
            let q = m * nc + j;
            let g = src.gs[q];
            if g == 0.0 {
                continue;
            }
            segment_block(
                reg,
                (&c.rx[j], &c.ry[j], &c.rz[j], &c.rn[j]),
                (&c.rx[j + 1], &c.ry[j + 1], &c.rz[j + 1], &c.rn[j + 1]),
                g,
                src.ks[q],
                src.ts[q],
                &mut acc,
            );
        }
        // chordwise segments between rows m (start) and m − 1 (end)
        if m > 0 {
            let pv = &s.prev;
            for j in 0..nc {
                let q = (m - 1) * nc + j;
                let g = src.gc[q];
                if g == 0.0 {
                    continue;
                }
                segment_block(
                    reg,
                    (&c.rx[j], &c.ry[j], &c.rz[j], &c.rn[j]),
                    (&pv.rx[j], &pv.ry[j], &pv.rz[j], &pv.rn[j]),
                    g,
                    src.kc[q],
                    src.tc[q],
                    &mut acc,
                );
            }
        }
        std::mem::swap(&mut s.cur, &mut s.prev);
    }
    acc
}

#[inline(always)]
fn run_targets<R: Regul>(
    reg: R,
    src: &SheetSources,
    w: &WakeSheet,
    image: bool,
    t: (&[f64], &[f64], &[f64]),
    out: (&mut [f64], &mut [f64], &mut [f64]),
    s: &mut Scratch,
) {
    let (tx, ty, tz) = t;
    let (u, v, ww) = out;
    s.cur.fit(src.ncols);
    s.prev.fit(src.ncols);
    let n = tx.len();
    let mut start = 0;
    while start < n {
        let end = (start + TB).min(n);
        // pad the block with copies of its last target
        let mut bx = [0.0; TB];
        let mut by = [0.0; TB];
        let mut bz = [0.0; TB];
        for i in 0..TB {
            let k = (start + i).min(end - 1);
            bx[i] = tx[k];
            by[i] = ty[k];
            bz[i] = tz[k];
        }
        let d = block_velocity(reg, src, w, (&bx, &by, &bz), s);
        for i in 0..end - start {
            u[start + i] += d[0][i];
            v[start + i] += d[1][i];
            ww[start + i] += d[2][i];
        }
        if image {
            // V_img(P) = M V(MP), M = diag(1, −1, 1)
            for y in by.iter_mut() {
                *y = -*y;
            }
            let d = block_velocity(reg, src, w, (&bx, &by, &bz), s);
            for i in 0..end - start {
                u[start + i] += d[0][i];
                v[start + i] -= d[1][i];
                ww[start + i] += d[2][i];
            }
        }
        start = end;
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn run_targets_avx2<R: Regul>(
    reg: R,
    src: &SheetSources,
    w: &WakeSheet,
    image: bool,
    t: (&[f64], &[f64], &[f64]),
    out: (&mut [f64], &mut [f64], &mut [f64]),
    s: &mut Scratch,
) {
    run_targets(reg, src, w, image, t, out, s)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
fn run_targets_avx512<R: Regul>(
    reg: R,
    src: &SheetSources,
    w: &WakeSheet,
    image: bool,
    t: (&[f64], &[f64], &[f64]),
    out: (&mut [f64], &mut [f64], &mut [f64]),
    s: &mut Scratch,
) {
    run_targets(reg, src, w, image, t, out, s)
}

fn dispatch_reg<R: Regul>(
    reg: R,
    src: &SheetSources,
    w: &WakeSheet,
    image: bool,
    t: (&[f64], &[f64], &[f64]),
    out: (&mut [f64], &mut [f64], &mut [f64]),
    s: &mut Scratch,
) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::is_x86_feature_detected!("avx512f") {
            // SAFETY: the only requirement of a `#[target_feature]` function is that the CPU
            // supports the feature, detected at run time just above.
            #[allow(unsafe_code)]
            unsafe {
                run_targets_avx512(reg, src, w, image, t, out, s)
            };
            return;
        }
        if std::is_x86_feature_detected!("avx2") {
            // SAFETY: as above.
            #[allow(unsafe_code)]
            unsafe {
                run_targets_avx2(reg, src, w, image, t, out, s)
            };
            return;
        }
    }
    run_targets(reg, src, w, image, t, out, s)
}

fn dispatch(
    reg: Reg,
    src: &SheetSources,
    w: &WakeSheet,
    image: bool,
    t: (&[f64], &[f64], &[f64]),
    out: (&mut [f64], &mut [f64], &mut [f64]),
    s: &mut Scratch,
) {
    match reg {
        Reg::Singular | Reg::CutOff { .. } => dispatch_reg(CutLike, src, w, image, t, out, s),
        Reg::Rankine { .. } => dispatch_reg(RankineR, src, w, image, t, out, s),
        Reg::Scully { .. } => dispatch_reg(ScullyR, src, w, image, t, out, s),
        Reg::Vatistas2 { .. } => dispatch_reg(Vatistas2R, src, w, image, t, out, s),
    }
}

/// Adds to `(u, v, w)` the velocity at targets `(x, y, z)` induced by the sheet `w` whose
/// segment data `src` was filled from it (its core), with the root-plane image
/// `V_img(P) = M V(MP)`, `M = diag(1, −1, 1)`, when `image`. Rayon over blocks of targets when
/// the work is large enough. Equal to `uvlm-core`'s segment kernels on
/// [`WakeSheet::fill_segments`] to round-off.
///
/// Errors: target and output slices of unequal lengths, or `src` not filled from a sheet of
/// `w`'s shape (filled before a shedding).
pub fn add_sheet_velocity(
    x: &[f64],
    y: &[f64],
    z: &[f64],
    w: &WakeSheet,
    src: &SheetSources,
    image: bool,
    out: (&mut [f64], &mut [f64], &mut [f64]),
) -> Result<(), Uvlm3dError> {
    let (u, v, ww) = out;
    let n = x.len();
    if [y.len(), z.len(), u.len(), v.len(), ww.len()]
        .iter()
        .any(|&l| l != n)
    {
        return Err(Uvlm3dError::OutOfRange {
            field: "sheet velocity targets/outputs",
            value: n as f64,
            range: "x, y, z, u, v, w of equal length",
        });
    }
    let Some(reg) = src.reg else { return Ok(()) };
    if src.nodes != w.x.len()
        || src.ncols != w.ncols
        || w.y.len() != w.x.len()
        || w.z.len() != w.x.len()
    {
        return Err(Uvlm3dError::OutOfRange {
            field: "sheet sources",
            value: src.nodes as f64,
            range: "filled from the sheet's current nodes (refill after shedding)",
        });
    }
    if src.active == 0 || n == 0 {
        return Ok(());
    }
    let work = x.len() * (src.gs.len() + src.gc.len());
    if work < 1 << 15 {
        let mut s = Scratch::default();
        dispatch(reg, src, w, image, (x, y, z), (u, v, ww), &mut s);
        return Ok(());
    }
    let threads = rayon::current_num_threads().max(1);
    let chunk = x.len().div_ceil(4 * threads).max(TB).div_ceil(TB) * TB;
    u.par_chunks_mut(chunk)
        .zip(v.par_chunks_mut(chunk))
        .zip(ww.par_chunks_mut(chunk))
        .zip(x.par_chunks(chunk))
        .zip(y.par_chunks(chunk).zip(z.par_chunks(chunk)))
        .for_each_init(Scratch::default, |s, ((((u, v), ww), x), (y, z))| {
            dispatch(reg, src, w, image, (x, y, z), (u, v, ww), s)
        });
    Ok(())
}

/// Node-based row of an influence matrix: for one control point `p` with normal `nrm`, adds to
/// `row[plus] += V_e·n`, `row[minus] −= V_e·n` the unit-strength normal wash of every lattice
/// edge `e` (with the root image when `image`), computing the distance to each node once
/// (`rel` is scratch of `nodes.len()` entries). `consts[e]` are the edges' core constants from
/// [`edge_consts`]. Same regularisation as `uvlm-core`'s `segment_velocity`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn influence_row(
    core: Core3d,
    consts: &[(f64, f64)],
    edges: &[crate::lattice::Edge],
    nodes: &[[f64; 3]],
    p: [f64; 3],
    nrm: [f64; 3],
    image: bool,
    rel: &mut Vec<[f64; 4]>,
    row: &mut [f64],
) {
    match Reg::of(core) {
        Reg::Singular | Reg::CutOff { .. } => {
            influence_row_r(CutLike, consts, edges, nodes, p, nrm, image, rel, row)
        }
        Reg::Rankine { .. } => {
            influence_row_r(RankineR, consts, edges, nodes, p, nrm, image, rel, row)
        }
        Reg::Scully { .. } => {
            influence_row_r(ScullyR, consts, edges, nodes, p, nrm, image, rel, row)
        }
        Reg::Vatistas2 { .. } => {
            influence_row_r(Vatistas2R, consts, edges, nodes, p, nrm, image, rel, row)
        }
    }
}

/// Core constants `(k, t)` of each edge for [`influence_row`].
pub(crate) fn edge_consts(
    core: Core3d,
    edges: &[crate::lattice::Edge],
    nodes: &[[f64; 3]],
    out: &mut Vec<(f64, f64)>,
) {
    let reg = Reg::of(core);
    out.clear();
    out.extend(edges.iter().map(|e| {
        let (a, b) = (nodes[e.a], nodes[e.b]);
        let d = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        reg.consts(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])
    }));
}

#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn influence_row_r<R: Regul>(
    reg: R,
    consts: &[(f64, f64)],
    edges: &[crate::lattice::Edge],
    nodes: &[[f64; 3]],
    p: [f64; 3],
    nrm: [f64; 3],
    image: bool,
    rel: &mut Vec<[f64; 4]>,
    row: &mut [f64],
) {
    let passes: &[([f64; 3], [f64; 3])] = if image {
        // V_img(P)·n = (M V(MP))·n = V(MP)·(M n)
        &[(p, nrm), ([p[0], -p[1], p[2]], [nrm[0], -nrm[1], nrm[2]])]
    } else {
        &[(p, nrm)]
    };
    for &(q, n) in passes {
        rel.clear();
        rel.extend(nodes.iter().map(|x| {
            let (a, b, c) = (q[0] - x[0], q[1] - x[1], q[2] - x[2]);
            [a, b, c, (a * a + b * b + c * c).sqrt()]
        }));
        for (e, &(k, t)) in edges.iter().zip(consts) {
            let (f, [cx, cy, cz]) = segment_factor(reg, rel[e.a], rel[e.b], k, t);
            let vn = INV_4PI * f * (cx * n[0] + cy * n[1] + cz * n[2]);
            if let Some(i) = e.plus {
                row[i] += vn;
            }
            if let Some(i) = e.minus {
                row[i] -= vn;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use uvlm_core::{Segments3d, accumulate_velocity_3d};

    fn sheet() -> WakeSheet {
        // 7 node rows × 6 columns of a wavy sheet, ring strengths of both signs
        let (rows, ns) = (7usize, 5usize);
        let mut w = WakeSheet::with_capacity(ns, rows);
        for r in 0..rows {
            w.push_nodes((0..=ns).map(|j| {
                let (rf, jf) = (r as f64, j as f64);
                [1.0 + 0.3 * rf, 0.2 * jf, 0.05 * (rf + 0.7 * jf).sin()]
            }));
        }
        for k in 0..(rows - 1) * ns {
            w.gamma.push(0.3 * (k as f64 * 0.9).cos() + 0.05);
        }
        w
    }

    #[test]
    fn sheet_kernel_equals_generic_segments_for_every_core() {
        // Same Eq. 5.3, two evaluation orders: agreement to round-off (1e-12 relative to the
        // largest velocity), with and without the root image, targets on, near and off the
        // sheet (on a node: that node's segments contribute exactly zero in both).
        let w = sheet();
        let mut tx = vec![0.3, 1.31, 1.6, 2.5, 1.9];
        let mut ty = vec![0.1, 0.41, 0.6, -0.3, 0.2];
        let mut tz = vec![0.2, 0.01, -0.05, 0.1, w.z[3 * 6 + 1]];
        tx[4] = w.x[3 * 6 + 1];
        ty[4] = w.y[3 * 6 + 1];
        for k in 0..40 {
            let f = k as f64;
            tx.push(0.8 + 0.05 * f);
            ty.push(-0.2 + 0.03 * f);
            tz.push(0.04 * (0.3 * f).sin());
        }
        let n = tx.len();
        for core in [
            Core3d::Singular,
            Core3d::CutOff { eps: 1e-6 },
            Core3d::Rankine { rc: 0.05 },
            Core3d::Scully { rc: 0.05 },
            Core3d::Vatistas2 { rc: 0.05 },
        ] {
            for image in [false, true] {
                let mut src = SheetSources::default();
                src.fill(&w, core, image);
                let (mut u, mut v, mut ww) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
                add_sheet_velocity(&tx, &ty, &tz, &w, &src, image, (&mut u, &mut v, &mut ww))
                    .unwrap();
                let mut segs = Segments3d::new();
                w.fill_segments(&mut segs, image);
                assert_eq!(segs.len(), src.len());
                let (mut a, mut b, mut c) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
                accumulate_velocity_3d(&tx, &ty, &tz, &segs, core, &mut a, &mut b, &mut c).unwrap();
                if image {
                    let ym: Vec<f64> = ty.iter().map(|y| -y).collect();
                    let (mut d, mut e, mut f) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
                    accumulate_velocity_3d(&tx, &ym, &tz, &segs, core, &mut d, &mut e, &mut f)
                        .unwrap();
                    for i in 0..n {
                        a[i] += d[i];
                        b[i] -= e[i];
                        c[i] += f[i];
                    }
                }
                // stale sources (sheet grew after the fill) and ragged slices are errors
                let mut grown = w.clone();
                grown.push_nodes((0..w.ncols).map(|j| [5.0, 0.2 * j as f64, 0.0]));
                assert!(
                    add_sheet_velocity(
                        &tx,
                        &ty,
                        &tz,
                        &grown,
                        &src,
                        image,
                        (&mut u, &mut v, &mut ww)
                    )
                    .is_err()
                );
                assert!(
                    add_sheet_velocity(
                        &tx[1..],
                        &ty,
                        &tz,
                        &w,
                        &src,
                        image,
                        (&mut u, &mut v, &mut ww)
                    )
                    .is_err()
                );
                let scale = a
                    .iter()
                    .chain(&b)
                    .chain(&c)
                    .fold(0.0f64, |m, x| m.max(x.abs()));
                assert!(scale > 0.1, "{core:?}");
                for i in 0..n {
                    for (p, q) in [(u[i], a[i]), (v[i], b[i]), (ww[i], c[i])] {
                        assert!(p.is_finite(), "{core:?} target {i}");
                        assert!(
                            (p - q).abs() <= 1e-12 * scale,
                            "{core:?} {image} {i}: {p} vs {q}"
                        );
                    }
                }
            }
        }
    }
}
