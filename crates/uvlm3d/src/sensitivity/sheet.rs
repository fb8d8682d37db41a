//! Reverse of the induced velocity of a structured ring sheet (the wake, or the bound lattice
//! seen as one) at a set of targets: the adjoint counterpart of `crate::sheet`'s node-based
//! kernel. For a block of `TB` targets the distances to each node are computed once per node
//! row and shared by the up to four segments meeting there; each segment's linearised law
//! (`uvlm_core::linearise`, the same code as `SegmentTangent`) is evaluated for the block as
//! straight-line loops over the targets, then contracted with every lane's velocity adjoint.
//! The end points' and strengths' adjoints are summed over the block before they are
//! scattered, once per segment and lane.

use rayon::prelude::*;
use uvlm_core::{Core3d, Invariants, LawKind, LinearLaw};

use crate::lattice::{chordwise_strength, spanwise_strength};

const TB: usize = 4;
/// Targets per task (a multiple of `TB`); fixed, so sums do not depend on the thread count.
const CHUNK: usize = 64;

/// A sheet of `rows × ncols` nodes (row-major) with ring strengths `gamma` (`ncols − 1` per
/// ring row), as `lattice::WakeSheet` and `SheetSources::fill` define its segments.
pub(crate) struct Sheet<'a> {
    pub ncols: usize,
    pub x: &'a [f64],
    pub y: &'a [f64],
    pub z: &'a [f64],
    pub gamma: &'a [f64],
    pub core: Core3d,
    /// Leave out the root chordwise segments (cancelled by the image).
    pub skip_root: bool,
    /// Add the root-plane image.
    pub image: bool,
}

impl Sheet<'_> {
    fn rows(&self) -> usize {
        self.x.len() / self.ncols
    }
    /// Strengths of the spanwise segment leaving node `q` and of the chordwise one arriving
    /// at node `q` from the next row (zero where there is none).
    fn strengths(&self) -> (Vec<f64>, Vec<f64>) {
        let (nc, ns, rows) = (self.ncols, self.ncols - 1, self.rows());
        let rr = rows.saturating_sub(1);
        let mut gs = vec![0.0; self.x.len()];
        let mut gc = vec![0.0; self.x.len()];
        for m in 0..rows {
            for j in 0..ns {
                gs[m * nc + j] = spanwise_strength(self.gamma, ns, rr, m, j);
            }
        }
        for k in 0..rr {
            for j in usize::from(self.skip_root)..nc {
                gc[k * nc + j] = chordwise_strength(self.gamma, ns, k, j);
            }
        }
        (gs, gc)
    }
}

type Block = [[f64; TB]; 3];

#[derive(Clone, Default)]
struct Row {
    x: Vec<[f64; TB]>,
    y: Vec<[f64; TB]>,
    z: Vec<[f64; TB]>,
    n: Vec<[f64; TB]>,
    /// `1/|r|`.
    inv: Vec<[f64; TB]>,
}

type Rel<'a> = (
    &'a [f64; TB],
    &'a [f64; TB],
    &'a [f64; TB],
    &'a [f64; TB],
    &'a [f64; TB],
);

fn at(r: &Row, j: usize) -> Rel<'_> {
    (&r.x[j], &r.y[j], &r.z[j], &r.n[j], &r.inv[j])
}

impl Row {
    fn fit(&mut self, n: usize) {
        for b in [
            &mut self.x,
            &mut self.y,
            &mut self.z,
            &mut self.n,
            &mut self.inv,
        ] {
            b.resize(n, [0.0; TB]);
        }
    }
}

/// Per-task accumulators: node adjoints `[node][lane]` and the spanwise / chordwise segments'
/// strength adjoints `[node][lane]`.
struct Acc {
    nodes: Vec<[f64; 3]>,
    gs: Vec<f64>,
    gc: Vec<f64>,
}

/// One segment `a → b` against a block: adds the targets' adjoints to `tacc[l]` and returns
/// nothing; the end points' and the strength's adjoints are added to `acc` at `(a, b, seg)`.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn segment<L: LinearLaw>(
    law: L,
    r1: Rel<'_>,
    r2: Rel<'_>,
    g: f64,
    vbar: &[Block],
    tacc: &mut [Block],
    out: (&mut [[f64; 3]], &mut [[f64; 3]], &mut [f64]),
) {
    let lanes = vbar.len();
    let mut phi = [0.0; TB];
    let mut c = [[0.0; TB]; 3];
    let mut d1 = [[0.0; TB]; 3];
    let mut d2 = [[0.0; TB]; 3];
    let mut r1v = [[0.0; TB]; 3];
    let mut r2v = [[0.0; TB]; 3];
    for i in 0..TB {
        let (x1, y1, z1, s1) = (r1.0[i], r1.1[i], r1.2[i], r1.3[i]);
        let (x2, y2, z2, s2) = (r2.0[i], r2.1[i], r2.2[i], r2.3[i]);
        let cx = y1 * z2 - z1 * y2;
        let cy = z1 * x2 - x1 * z2;
        let cz = x1 * y2 - y1 * x2;
        let (ox, oy, oz) = (x1 - x2, y1 - y2, z1 - z2);
        let l = law.lin(Invariants {
            c2: cx * cx + cy * cy + cz * cz,
            e: x1 * x2 + y1 * y2 + z1 * z2,
            s1,
            s2,
            inv_s1: r1.4[i],
            inv_s2: r2.4[i],
            r02: ox * ox + oy * oy + oz * oz,
        });
        // r₂ × c and c × r₁
        let (ax, ay, az) = (y2 * cz - z2 * cy, z2 * cx - x2 * cz, x2 * cy - y2 * cx);
        let (bx, by, bz) = (cy * z1 - cz * y1, cz * x1 - cx * z1, cx * y1 - cy * x1);
        phi[i] = l.phi;
        c[0][i] = cx;
        c[1][i] = cy;
        c[2][i] = cz;
        d1[0][i] = l.a1 * x1 + l.b * x2 + l.kc * ax + l.k0 * ox;
        d1[1][i] = l.a1 * y1 + l.b * y2 + l.kc * ay + l.k0 * oy;
        d1[2][i] = l.a1 * z1 + l.b * z2 + l.kc * az + l.k0 * oz;
        d2[0][i] = l.a2 * x2 + l.b * x1 + l.kc * bx - l.k0 * ox;
        d2[1][i] = l.a2 * y2 + l.b * y1 + l.kc * by - l.k0 * oy;
        d2[2][i] = l.a2 * z2 + l.b * z1 + l.kc * bz - l.k0 * oz;
        r1v[0][i] = x1;
        r1v[1][i] = y1;
        r1v[2][i] = z1;
        r2v[0][i] = x2;
        r2v[1][i] = y2;
        r2v[2][i] = z2;
    }
    let (a_out, b_out, s_out) = out;
    for l in 0..lanes {
        let v = &vbar[l];
        let t = &mut tacc[l];
        // per-target partial sums (a reduction across the block would stop the loop from
        // vectorising); summed in a fixed order below
        let (mut sa, mut sb) = ([[0.0; TB]; 3], [[0.0; TB]; 3]);
        let mut sg = [0.0; TB];
        for i in 0..TB {
            let vc = v[0][i] * c[0][i] + v[1][i] * c[1][i] + v[2][i] * c[2][i];
            let pb = g * vc;
            let cb = g * phi[i];
            let (cbx, cby, cbz) = (cb * v[0][i], cb * v[1][i], cb * v[2][i]);
            let (x1, y1, z1) = (r1v[0][i], r1v[1][i], r1v[2][i]);
            let (x2, y2, z2) = (r2v[0][i], r2v[1][i], r2v[2][i]);
            // r̄₁ = φ̄ ∂φ/∂r₁ + r₂ × c̄, r̄₂ = φ̄ ∂φ/∂r₂ + c̄ × r₁
            let r1b = [
                pb * d1[0][i] + (y2 * cbz - z2 * cby),
                pb * d1[1][i] + (z2 * cbx - x2 * cbz),
                pb * d1[2][i] + (x2 * cby - y2 * cbx),
            ];
            let r2b = [
                pb * d2[0][i] + (cby * z1 - cbz * y1),
                pb * d2[1][i] + (cbz * x1 - cbx * z1),
                pb * d2[2][i] + (cbx * y1 - cby * x1),
            ];
            for k in 0..3 {
                t[k][i] += r1b[k] + r2b[k];
                sa[k][i] -= r1b[k];
                sb[k][i] -= r2b[k];
            }
            sg[i] += phi[i] * vc;
        }
        for k in 0..3 {
            a_out[l][k] += sa[k].iter().sum::<f64>();
            b_out[l][k] += sb[k].iter().sum::<f64>();
        }
        s_out[l] += sg.iter().sum::<f64>();
    }
}

/// One block of targets (`p`, padded) against the whole sheet, one image side.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn block<L: LinearLaw>(
    law: L,
    sheet: &Sheet<'_>,
    gs: &[f64],
    gc: &[f64],
    p: &Block,
    vbar: &[Block],
    tacc: &mut [Block],
    acc: &mut Acc,
    rows: (&mut Row, &mut Row),
) {
    let lanes = vbar.len();
    let nc = sheet.ncols;
    let (mut cur, mut prev) = rows;
    for m in 0..sheet.rows() {
        for j in 0..nc {
            let q = m * nc + j;
            let (nx, ny, nz) = (sheet.x[q], sheet.y[q], sheet.z[q]);
            for i in 0..TB {
                let (a, b, c) = (p[0][i] - nx, p[1][i] - ny, p[2][i] - nz);
                cur.x[j][i] = a;
                cur.y[j][i] = b;
                cur.z[j][i] = c;
                let r = (a * a + b * b + c * c).sqrt();
                cur.n[j][i] = r;
                cur.inv[j][i] = 1.0 / r;
            }
        }
        for j in 0..nc - 1 {
            let q = m * nc + j;
            let (lo, hi) = acc.nodes.split_at_mut((q + 1) * lanes);
            segment(
                law,
                at(cur, j),
                at(cur, j + 1),
                gs[q],
                vbar,
                tacc,
                (
                    &mut lo[q * lanes..],
                    &mut hi[..lanes],
                    &mut acc.gs[q * lanes..(q + 1) * lanes],
                ),
            );
        }
        if m > 0 {
            for j in usize::from(sheet.skip_root)..nc {
                let (qa, qb) = (m * nc + j, (m - 1) * nc + j);
                let (lo, hi) = acc.nodes.split_at_mut(qa * lanes);
                segment(
                    law,
                    at(cur, j),
                    at(prev, j),
                    gc[qb],
                    vbar,
                    tacc,
                    (
                        &mut hi[..lanes],
                        &mut lo[qb * lanes..(qb + 1) * lanes],
                        &mut acc.gc[qb * lanes..(qb + 1) * lanes],
                    ),
                );
            }
        }
        std::mem::swap(&mut cur, &mut prev);
    }
}

/// Reverse of the sheet's induced velocity at `targets` for the lanes' velocity adjoints
/// `vbar[l][i]`: adds `∂J_l/∂P_i` to `t_out`, `∂J_l/∂(node)` to `n_out` and `∂J_l/∂γ` to
/// `g_out` (ring strengths).
pub(crate) fn sheet_vjp(
    sheet: &Sheet<'_>,
    targets: &[[f64; 3]],
    vbar: &[Vec<[f64; 3]>],
    t_out: &mut [Vec<[f64; 3]>],
    n_out: &mut [Vec<[f64; 3]>],
    g_out: &mut [Vec<f64>],
) {
    let lanes = vbar.len();
    let nn = sheet.x.len();
    if nn < 2 || targets.is_empty() || lanes == 0 {
        return;
    }
    let (gs, gc) = sheet.strengths();
    let work = Work {
        sheet,
        gs: &gs,
        gc: &gc,
        targets,
        vbar,
    };
    let tasks: Vec<(Vec<[f64; 3]>, Acc)> = (0..targets.len().div_ceil(CHUNK))
        .into_par_iter()
        .map(|c| match LawKind::of(sheet.core) {
            LawKind::Singular(l) => task(l, &work, c),
            LawKind::CutOff(l) => task(l, &work, c),
            LawKind::Rankine(l) => task(l, &work, c),
            LawKind::Scully(l) => task(l, &work, c),
            LawKind::Vatistas2(l) => task(l, &work, c),
        })
        .collect();
    reduce(sheet, &tasks, lanes, t_out, n_out, g_out);
}

/// The inputs shared by the tasks of one pass.
struct Work<'a> {
    sheet: &'a Sheet<'a>,
    gs: &'a [f64],
    gc: &'a [f64],
    targets: &'a [[f64; 3]],
    vbar: &'a [Vec<[f64; 3]>],
}

/// The adjoints of the targets of task `c` and its partial node and strength adjoints, with
/// AVX2 when the CPU has it (the same arithmetic, no fused operations: the same bits).
fn task<L: LinearLaw>(law: L, w: &Work<'_>, c: usize) -> (Vec<[f64; 3]>, Acc) {
    #[cfg(target_arch = "x86_64")]
    {
        if std::is_x86_feature_detected!("avx2") {
            // SAFETY: the only requirement of a `#[target_feature]` function is that the CPU
            // supports the feature, detected at run time just above.
            #[allow(unsafe_code)]
            return unsafe { task_avx2(law, w, c) };
        }
    }
    task_generic(law, w, c)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn task_avx2<L: LinearLaw>(law: L, w: &Work<'_>, c: usize) -> (Vec<[f64; 3]>, Acc) {
    task_generic(law, w, c)
}

#[inline(always)]
fn task_generic<L: LinearLaw>(law: L, w: &Work<'_>, c: usize) -> (Vec<[f64; 3]>, Acc) {
    let Work {
        sheet,
        gs,
        gc,
        targets,
        vbar,
    } = *w;
    let lanes = vbar.len();
    let nn = sheet.x.len();
    {
        {
            let range = c * CHUNK..((c + 1) * CHUNK).min(targets.len());
            let mut acc = Acc {
                nodes: vec![[0.0; 3]; nn * lanes],
                gs: vec![0.0; nn * lanes],
                gc: vec![0.0; nn * lanes],
            };
            let mut tb = vec![[0.0; 3]; range.len() * lanes];
            let (mut r1, mut r2) = (Row::default(), Row::default());
            r1.fit(sheet.ncols);
            r2.fit(sheet.ncols);
            let mut start = range.start;
            while start < range.end {
                let end = (start + TB).min(range.end);
                let sides = if sheet.image { 2 } else { 1 };
                for side in 0..sides {
                    let sy = if side == 0 { 1.0 } else { -1.0 };
                    let mut p: Block = [[0.0; TB]; 3];
                    let mut v: Vec<Block> = vec![[[0.0; TB]; 3]; lanes];
                    for i in 0..TB {
                        let k = (start + i).min(end - 1);
                        let t = targets[k];
                        p[0][i] = t[0];
                        p[1][i] = sy * t[1];
                        p[2][i] = t[2];
                        if start + i < end {
                            for l in 0..lanes {
                                let w = vbar[l][k];
                                v[l][0][i] = w[0];
                                v[l][1][i] = sy * w[1];
                                v[l][2][i] = w[2];
                            }
                        }
                    }
                    if v.iter()
                        .all(|b| b.iter().all(|r| r.iter().all(|x| *x == 0.0)))
                    {
                        continue;
                    }
                    let mut tacc: Vec<Block> = vec![[[0.0; TB]; 3]; lanes];
                    block(
                        law,
                        sheet,
                        gs,
                        gc,
                        &p,
                        &v,
                        &mut tacc,
                        &mut acc,
                        (&mut r1, &mut r2),
                    );
                    for i in 0..end - start {
                        let ti = start + i - range.start;
                        for l in 0..lanes {
                            let o = &mut tb[l * range.len() + ti];
                            o[0] += tacc[l][0][i];
                            o[1] += sy * tacc[l][1][i];
                            o[2] += tacc[l][2][i];
                        }
                    }
                }
                start = end;
            }
            (tb, acc)
        }
    }
}

/// Sums the tasks' adjoints in task order into the outputs.
fn reduce(
    sheet: &Sheet<'_>,
    tasks: &[(Vec<[f64; 3]>, Acc)],
    lanes: usize,
    t_out: &mut [Vec<[f64; 3]>],
    n_out: &mut [Vec<[f64; 3]>],
    g_out: &mut [Vec<f64>],
) {
    let nn = sheet.x.len();
    let (nc, ns) = (sheet.ncols, sheet.ncols - 1);
    let rr = sheet.rows().saturating_sub(1);
    for (c, (tb, acc)) in tasks.iter().enumerate() {
        let start = c * CHUNK;
        let len = tb.len() / lanes;
        for l in 0..lanes {
            for k in 0..len {
                for d in 0..3 {
                    t_out[l][start + k][d] += tb[l * len + k][d];
                }
            }
            for q in 0..nn {
                for d in 0..3 {
                    n_out[l][q][d] += acc.nodes[q * lanes + l][d];
                }
            }
            // spanwise segment at node (m, j): γ(m − 1, j) − γ(m, j); chordwise (k, j):
            // γ(k, j − 1) − γ(k, j)
            for q in 0..nn {
                let (m, j) = (q / nc, q % nc);
                let s = acc.gs[q * lanes + l];
                if j < ns && s != 0.0 {
                    if m > 0 {
                        g_out[l][(m - 1) * ns + j] += s;
                    }
                    if m < rr {
                        g_out[l][m * ns + j] -= s;
                    }
                }
                let s = acc.gc[q * lanes + l];
                if m < rr && s != 0.0 {
                    if j > 0 {
                        g_out[l][m * ns + j - 1] += s;
                    }
                    if j < ns {
                        g_out[l][m * ns + j] -= s;
                    }
                }
            }
        }
    }
}
