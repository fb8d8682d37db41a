//! Reverse of the induced velocity of a segment set at a set of targets (Eq. 5.3 summed over
//! segments, with the root image): the adjoints of the targets, the nodes the segments join
//! and the ring circulations their strengths are differences of.

use rayon::prelude::*;
use uvlm_core::{Core3d, SegmentTangent};

use crate::lattice::Edge;

/// Segments of a lattice: the bound edges kept (every one, whatever its current strength: a
/// zero strength still has a derivative).
#[derive(Debug, Clone, Default)]
pub(crate) struct SegmentSet {
    pub segs: Vec<Edge>,
}

impl SegmentSet {
    /// The bound `edges` selected by `keep`.
    pub fn from_edges(edges: &[Edge], keep: impl Fn(&Edge) -> bool) -> Self {
        Self {
            segs: edges.iter().filter(|e| keep(e)).copied().collect(),
        }
    }
}

/// The sources of one pass: segments, node positions, ring circulations, core, image.
pub(crate) struct Sources<'a> {
    pub set: &'a SegmentSet,
    pub nodes: &'a [[f64; 3]],
    pub gamma: &'a [f64],
    pub core: Core3d,
    pub image: bool,
}

/// Adjoint outputs of one pass, one vector per lane (added to).
pub(crate) struct SourceAdjoint<'a> {
    pub targets: &'a mut [Vec<[f64; 3]>],
    pub nodes: &'a mut [Vec<[f64; 3]>],
    /// `None` when the circulations are held fixed (the influence matrix's derivative).
    pub gamma: Option<&'a mut [Vec<f64>]>,
}

/// One task's adjoints: its targets', and every node's and circulation's.
type ChunkAdjoint = (Vec<[f64; 3]>, Vec<[f64; 3]>, Vec<f64>);

/// Targets per task; fixed, so that sums are the same for any thread count.
const CHUNK: usize = 64;

/// Velocity of the sources at `p` (for the reverse of the influence matrix, which needs the
/// bound velocity vector at the control points).
pub(crate) fn velocity(src: &Sources<'_>, p: [f64; 3]) -> [f64; 3] {
    let mut v = [0.0; 3];
    let mut add = |q: [f64; 3], sy: f64| {
        for s in &src.set.segs {
            let t = SegmentTangent::new(q, src.nodes[s.a], src.nodes[s.b], src.core);
            let u = t.velocity(s.strength(src.gamma));
            v[0] += u[0];
            v[1] += sy * u[1];
            v[2] += u[2];
        }
    };
    add(p, 1.0);
    if src.image {
        add([p[0], -p[1], p[2]], -1.0);
    }
    v
}

/// Reverse of `V(P_i) = Σ_s V_s(P_i)` for every target `P_i` and every lane `l` with velocity
/// adjoint `vbar[l][i]`: adds `∂J_l/∂P_i`, `∂J_l/∂(node)` and (unless held fixed) `∂J_l/∂Γ`.
pub(crate) fn velocity_vjp(
    src: &Sources<'_>,
    targets: &[[f64; 3]],
    vbar: &[Vec<[f64; 3]>],
    out: SourceAdjoint<'_>,
) {
    let lanes = vbar.len();
    let nn = src.nodes.len();
    let ng = src.gamma.len();
    let with_gamma = out.gamma.is_some();
    let chunks: Vec<ChunkAdjoint> = (0..targets.len().div_ceil(CHUNK))
        .into_par_iter()
        .map(|c| {
            let range = c * CHUNK..((c + 1) * CHUNK).min(targets.len());
            let len = range.len();
            let mut tb = vec![[0.0; 3]; len * lanes];
            let mut nb = vec![[0.0; 3]; nn * lanes];
            let mut gb = vec![0.0; if with_gamma { ng * lanes } else { 0 }];
            for (ti, i) in range.enumerate() {
                if (0..lanes).all(|l| vbar[l][i] == [0.0; 3]) {
                    continue;
                }
                let p = targets[i];
                for (q, sy) in [(p, 1.0), ([p[0], -p[1], p[2]], -1.0)]
                    .into_iter()
                    .take(if src.image { 2 } else { 1 })
                {
                    for s in &src.set.segs {
                        let t = SegmentTangent::new(q, src.nodes[s.a], src.nodes[s.b], src.core);
                        let g = s.strength(src.gamma);
                        for l in 0..lanes {
                            let v = vbar[l][i];
                            let adj = t.vjp(g, [v[0], sy * v[1], v[2]]);
                            let tbl = &mut tb[l * len + ti];
                            tbl[0] += adj.p[0];
                            tbl[1] += sy * adj.p[1];
                            tbl[2] += adj.p[2];
                            for d in 0..3 {
                                nb[l * nn + s.a][d] += adj.a[d];
                                nb[l * nn + s.b][d] += adj.b[d];
                            }
                            if with_gamma {
                                if let Some(k) = s.plus {
                                    gb[l * ng + k] += adj.gamma;
                                }
                                if let Some(k) = s.minus {
                                    gb[l * ng + k] -= adj.gamma;
                                }
                            }
                        }
                    }
                }
            }
            (tb, nb, gb)
        })
        .collect();
    let SourceAdjoint {
        targets: t_out,
        nodes: n_out,
        gamma: g_out,
    } = out;
    let mut g_out = g_out;
    for (c, (tb, nb, gb)) in chunks.iter().enumerate() {
        let start = c * CHUNK;
        let len = tb.len() / lanes.max(1);
        for l in 0..lanes {
            for k in 0..len {
                for d in 0..3 {
                    t_out[l][start + k][d] += tb[l * len + k][d];
                }
            }
            for k in 0..nn {
                for d in 0..3 {
                    n_out[l][k][d] += nb[l * nn + k][d];
                }
            }
            if let Some(g) = g_out.as_deref_mut() {
                for k in 0..ng {
                    g[l][k] += gb[l * ng + k];
                }
            }
        }
    }
}
