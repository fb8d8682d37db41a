//! Edge connectivity of ring lattices: every shared segment is stored (and evaluated) once,
//! with strength equal to the difference of the two rings it separates (Section 5.1).

use uvlm_core::Segments3d;

/// A bound lattice edge between nodes `a → b`, with strength `Γ[plus] − Γ[minus]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Edge {
    /// Start node index.
    pub a: usize,
    /// End node index.
    pub b: usize,
    /// Ring whose circulation counts `+`.
    pub plus: Option<usize>,
    /// Ring whose circulation counts `−`.
    pub minus: Option<usize>,
    /// True for spanwise (bound-vortex) edges, false for chordwise (trailing) ones.
    pub spanwise: bool,
}

impl Edge {
    /// Strength from ring circulations `g`.
    #[inline]
    pub fn strength(&self, g: &[f64]) -> f64 {
        self.plus.map_or(0.0, |k| g[k]) - self.minus.map_or(0.0, |k| g[k])
    }
}

/// Edges of an `nc × ns` ring grid on a `(nc+1) × (ns+1)` node grid (row-major by chordwise
/// row). Spanwise edges `N(i,j) → N(i,j+1)` carry `Γ(i,j) − Γ(i−1,j)`; chordwise edges
/// `N(i,j) → N(i+1,j)` carry `Γ(i,j−1) − Γ(i,j)`. With `skip_root`, the chordwise edges on
/// `j = 0` are left out: in the root-plane image they cancel exactly.
pub fn grid_edges(nc: usize, ns: usize, skip_root: bool) -> Vec<Edge> {
    let node = |i: usize, j: usize| i * (ns + 1) + j;
    let ring = |i: usize, j: usize| i * ns + j;
    let mut e = Vec::with_capacity((nc + 1) * ns + nc * (ns + 1));
    for i in 0..=nc {
        for j in 0..ns {
            e.push(Edge {
                a: node(i, j),
                b: node(i, j + 1),
                plus: (i < nc).then(|| ring(i, j)),
                minus: (i > 0).then(|| ring(i - 1, j)),
                spanwise: true,
            });
        }
    }
    for i in 0..nc {
        for j in usize::from(skip_root)..=ns {
            e.push(Edge {
                a: node(i, j),
                b: node(i + 1, j),
                plus: (j > 0).then(|| ring(i, j - 1)),
                minus: (j < ns).then(|| ring(i, j)),
                spanwise: false,
            });
        }
    }
    e
}

/// Fills `segs` with `edges` at node positions `nodes` and ring circulations `g`, keeping only
/// the edges selected by `keep` and dropping zero-strength ones. Reuses `segs`' capacity.
pub fn fill_segments(
    segs: &mut Segments3d,
    edges: &[Edge],
    nodes: &[[f64; 3]],
    g: &[f64],
    keep: impl Fn(&Edge) -> bool,
) {
    segs.clear();
    for e in edges {
        if !keep(e) {
            continue;
        }
        let s = e.strength(g);
        if s != 0.0 {
            segs.push(nodes[e.a], nodes[e.b], s);
        }
    }
}

/// Strength of the spanwise segment `(m, j) → (m, j + 1)` (`j < ns`) of a ring sheet with ring
/// strengths `gamma` (`ns` per ring row, `rr` ring rows): `Γ(m − 1, j) − Γ(m, j)`, a ring that
/// does not exist counting zero.
#[inline]
pub(crate) fn spanwise_strength(gamma: &[f64], ns: usize, rr: usize, m: usize, j: usize) -> f64 {
    let g = |k: usize, j: usize| gamma[k * ns + j];
    (if m > 0 { g(m - 1, j) } else { 0.0 }) - if m < rr { g(m, j) } else { 0.0 }
}

/// Strength of the chordwise segment `(k + 1, j) → (k, j)` (`j ≤ ns`) of the same sheet:
/// `Γ(k, j − 1) − Γ(k, j)`.
#[inline]
pub(crate) fn chordwise_strength(gamma: &[f64], ns: usize, k: usize, j: usize) -> f64 {
    let g = |k: usize, j: usize| gamma[k * ns + j];
    (if j > 0 { g(k, j - 1) } else { 0.0 }) - if j < ns { g(k, j) } else { 0.0 }
}

/// Wake sheet shed from the trailing edge: node rows oldest first, the last row on the
/// trailing edge; ring row `k` lies between node rows `k` and `k + 1`. Memory is linear in the
/// number of rows (SoA, capacity reserved for the whole run).
#[derive(Debug, Clone, Default)]
pub struct WakeSheet {
    /// Nodes per row (`ns + 1`).
    pub ncols: usize,
    /// Node `x`.
    pub x: Vec<f64>,
    /// Node `y`.
    pub y: Vec<f64>,
    /// Node `z`.
    pub z: Vec<f64>,
    /// Ring circulations, `ns` per ring row.
    pub gamma: Vec<f64>,
}

impl WakeSheet {
    /// Empty wake for `ns` spanwise rings, with room for `rows` node rows.
    pub fn with_capacity(ns: usize, rows: usize) -> Self {
        let n = (ns + 1) * rows;
        Self {
            ncols: ns + 1,
            x: Vec::with_capacity(n),
            y: Vec::with_capacity(n),
            z: Vec::with_capacity(n),
            gamma: Vec::with_capacity(ns * rows),
        }
    }

    /// Node rows.
    pub fn node_rows(&self) -> usize {
        self.x.len() / self.ncols.max(1)
    }

    /// Ring rows.
    pub fn ring_rows(&self) -> usize {
        self.node_rows().saturating_sub(1)
    }

    /// Number of wake rings.
    pub fn rings(&self) -> usize {
        self.gamma.len()
    }

    /// Node `(row, j)`.
    #[inline]
    pub fn node(&self, row: usize, j: usize) -> [f64; 3] {
        let k = row * self.ncols + j;
        [self.x[k], self.y[k], self.z[k]]
    }

    /// Appends a node row.
    pub fn push_nodes(&mut self, nodes: impl Iterator<Item = [f64; 3]>) {
        for p in nodes {
            self.x.push(p[0]);
            self.y.push(p[1]);
            self.z.push(p[2]);
        }
    }

    /// Fills `segs` with the wake's edges, each shared edge once (spanwise edge on node row
    /// `m`: `Γ(m−1) − Γ(m)`; chordwise edges downstream-directed: `Γ(k, j−1) − Γ(k, j)`).
    /// The trailing-edge row carries the newest ring's `+Γ`, which combines with the bound
    /// trailing-edge segment `−Γ_TE`.
    pub fn fill_segments(&self, segs: &mut Segments3d, skip_root: bool) {
        segs.clear();
        let ns = self.ncols - 1;
        let rr = self.ring_rows();
        for m in 0..=rr {
            for j in 0..ns {
                let s = spanwise_strength(&self.gamma, ns, rr, m, j);
                if s != 0.0 {
                    segs.push(self.node(m, j), self.node(m, j + 1), s);
                }
            }
        }
        for k in 0..rr {
            for j in usize::from(skip_root)..=ns {
                let s = chordwise_strength(&self.gamma, ns, k, j);
                if s != 0.0 {
                    segs.push(self.node(k + 1, j), self.node(k, j), s);
                }
            }
        }
    }
}

/// The separation line along which the wake is shed: the trailing edge of the ring lattice and,
/// with tip shedding, its side edge(s) at the tip(s), as one polyline of bound nodes (the wake
/// sheet's columns). Each segment of the line coincides with one bound edge and sheds, every
/// step, a wake ring with the previous circulation of the single ring that edge bounds.
#[derive(Debug, Clone, PartialEq)]
pub struct SheddingLine {
    /// Bound node indices along the line.
    pub nodes: Vec<usize>,
    /// For segment `c` (`nodes[c] → nodes[c + 1]`): the bound ring whose Γ it sheds.
    pub rings: Vec<usize>,
    /// For segment `c`: the bound edge it lies on and `+1`/`−1` when the edge runs the same /
    /// the opposite way.
    pub edges: Vec<(usize, f64)>,
    /// Column of the root- (or left-) side trailing-edge node; the trailing edge spans columns
    /// `te_start ..= te_start + ns`.
    pub te_start: usize,
}

impl SheddingLine {
    /// Line of an `nc × ns` lattice with `edges` from [`grid_edges`]. With `tips`, the tip side
    /// edges are added: the right one (`j = ns`, from the trailing edge forward to the leading
    /// edge) and, unless `half` (root image), the left one (`j = 0`, from the leading edge back
    /// to the trailing edge).
    pub fn new(nc: usize, ns: usize, edges: &[Edge], tips: bool, half: bool) -> Self {
        let node = |i: usize, j: usize| i * (ns + 1) + j;
        let ring = |i: usize, j: usize| i * ns + j;
        let mut nodes = Vec::new();
        let mut rings = Vec::new();
        if tips && !half {
            for i in 0..nc {
                nodes.push(node(i, 0));
                rings.push(ring(i, 0));
            }
        }
        let te_start = nodes.len();
        for j in 0..ns {
            nodes.push(node(nc, j));
            rings.push(ring(nc - 1, j));
        }
        nodes.push(node(nc, ns));
        if tips {
            for i in (0..nc).rev() {
                nodes.push(node(i, ns));
                rings.push(ring(i, ns - 1));
            }
        }
        let edges = nodes
            .windows(2)
            .map(|w| {
                edges
                    .iter()
                    .enumerate()
                    .find_map(|(k, e)| {
                        if (e.a, e.b) == (w[0], w[1]) {
                            Some((k, 1.0))
                        } else if (e.a, e.b) == (w[1], w[0]) {
                            Some((k, -1.0))
                        } else {
                            None
                        }
                    })
                    .expect("every segment of the shedding line is a lattice edge")
            })
            .collect();
        Self {
            nodes,
            rings,
            edges,
            te_start,
        }
    }

    /// Wake rings shed per step.
    pub fn segments(&self) -> usize {
        self.rings.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shedding_line_is_the_trailing_edge_without_tips_and_wraps_the_tips_with_them() {
        let (nc, ns) = (3, 4);
        let node = |i: usize, j: usize| i * (ns + 1) + j;
        let ring = |i: usize, j: usize| i * ns + j;
        let edges = grid_edges(nc, ns, true);
        // no tips: the trailing-edge node row, shedding the last ring row, edges in their own
        // direction (tip shedding off reduces to plain trailing-edge shedding)
        let te = SheddingLine::new(nc, ns, &edges, false, true);
        assert_eq!(te.nodes, (0..=ns).map(|j| node(nc, j)).collect::<Vec<_>>());
        assert_eq!(
            te.rings,
            (0..ns).map(|j| ring(nc - 1, j)).collect::<Vec<_>>()
        );
        assert!(te.edges.iter().all(|&(_, s)| s == 1.0));
        assert_eq!(te.te_start, 0);
        // half wing with tips: TE then the right tip forward to the leading edge, the tip
        // edges run against their lattice direction
        let half = SheddingLine::new(nc, ns, &edges, true, true);
        assert_eq!(half.segments(), ns + nc);
        assert_eq!(half.nodes[ns + nc], node(0, ns));
        assert_eq!(half.rings[ns], ring(nc - 1, ns - 1));
        assert!(half.edges[ns..].iter().all(|&(_, s)| s == -1.0));
        // full wing with tips: left tip from the leading edge back, TE, right tip
        let full_edges = grid_edges(nc, ns, false);
        let full = SheddingLine::new(nc, ns, &full_edges, true, false);
        assert_eq!(full.segments(), ns + 2 * nc);
        assert_eq!(full.te_start, nc);
        assert_eq!(full.nodes[0], node(0, 0));
        assert_eq!(full.nodes[nc], node(nc, 0));
        assert!(full.edges[..nc].iter().all(|&(_, s)| s == 1.0));
    }
}
