//! Steady vortex-lattice method: the ring lattice with a wake of one ring row per spanwise
//! station reaching `far · span` downstream along the free stream, of the trailing-edge ring's
//! circulation (the steady Kutta condition, Katz & Plotkin Sec. 12.3). Loads by
//! Kutta–Joukowski on the bound segments (the trailing-edge segment cancels with the wake's).

use faer::Mat;
use faer::prelude::*;
use rayon::prelude::*;
use uvlm_core::{Core3d, ring_velocity, segment_velocity};

use crate::error::{Uvlm3dError, finite, positive};
use crate::geometry::{Symmetry, WingGeometry};
use crate::lattice::grid_edges;
use crate::loads::PanelFrame;

/// Steady result.
#[derive(Debug, Clone, PartialEq)]
pub struct SteadySolution {
    /// Lift coefficient (whole wing, `qS`).
    pub cl: f64,
    /// Induced drag coefficient.
    pub cdi: f64,
    /// Ring circulations per unit `U` (`nc × ns`).
    pub gamma: Vec<f64>,
}

/// Solves the steady VLM for `geom` pitched nose-up by `alpha` (rad) about the root leading
/// edge in a free stream `U = 1` along `+x`; `far` (> 1) is the wake length in spans.
pub fn steady_vlm(
    geom: &WingGeometry,
    alpha: f64,
    far: f64,
) -> Result<SteadySolution, Uvlm3dError> {
    finite("alpha", alpha)?;
    positive("far", far)?;
    let (sa, ca) = alpha.sin_cos();
    // R_y(α) of Section 5.3 (nose up for α > 0)
    let rot = |p: [f64; 3]| [ca * p[0] + sa * p[2], p[1], -sa * p[0] + ca * p[2]];
    let nodes: Vec<[f64; 3]> = geom.nodes.iter().map(|p| rot(*p)).collect();
    let frame_nodes: Vec<[f64; 3]> = geom.frame_nodes().iter().map(|p| rot(*p)).collect();
    let (nc, ns) = (geom.nc, geom.ns);
    let nr = nc * ns;
    let image = geom.symmetry == Symmetry::HalfWithImage;
    let core = Core3d::CutOff {
        eps: 1e-8 * geom.root_chord,
    };
    let frames: Vec<PanelFrame> = (0..nr)
        .map(|k| {
            let (i, j) = (k / ns, k % ns);
            let c = geom.corners(i, j).map(|n| frame_nodes[n]);
            PanelFrame::new(c, rot(geom.control_points[k]), [0.0; 3])
        })
        .collect();
    let edges = grid_edges(nc, ns, image);
    let lw = far * geom.span;
    let wake_ring = |j: usize| {
        let a = nodes[geom.node(nc, j)];
        let b = nodes[geom.node(nc, j + 1)];
        [a, b, [b[0] + lw, b[1], b[2]], [a[0] + lw, a[1], a[2]]]
    };
    let with_image = |p: [f64; 3], f: &dyn Fn([f64; 3]) -> [f64; 3]| {
        let mut v = f(p);
        if image {
            let w = f([p[0], -p[1], p[2]]);
            v[0] += w[0];
            v[1] -= w[1];
            v[2] += w[2];
        }
        v
    };
    let mut a_rm = vec![0.0; nr * nr];
    a_rm.par_chunks_mut(nr).enumerate().for_each(|(i, row)| {
        let p = frames[i].cp;
        let n = frames[i].n;
        for e in &edges {
            let v = with_image(p, &|q| {
                segment_velocity(q, nodes[e.a], nodes[e.b], 1.0, core)
            });
            let vn = v[0] * n[0] + v[1] * n[1] + v[2] * n[2];
            if let Some(k) = e.plus {
                row[k] += vn;
            }
            if let Some(k) = e.minus {
                row[k] -= vn;
            }
        }
        for j in 0..ns {
            let c = wake_ring(j);
            let v = with_image(p, &|q| ring_velocity(q, c, 1.0, core));
            row[(nc - 1) * ns + j] += v[0] * n[0] + v[1] * n[1] + v[2] * n[2];
        }
    });
    let a = Mat::from_fn(nr, nr, |i, j| a_rm[i * nr + j]);
    let b = Mat::from_fn(nr, 1, |i, _| -frames[i].n[0]);
    let lu = a.partial_piv_lu();
    let x = lu.solve(&b);
    let gamma: Vec<f64> = (0..nr).map(|i| x[(i, 0)]).collect();
    if gamma.iter().any(|g| !g.is_finite()) {
        return Err(Uvlm3dError::SingularMatrix {
            step: 0,
            residual: f64::NAN,
        });
    }
    // Kutta–Joukowski: F = ρ Γ (V × l) with V = free stream + induced at the segment midpoint.
    let mut f = [0.0; 3];
    for e in &edges {
        let g = e.strength(&gamma);
        if g == 0.0 || (e.spanwise && e.plus.is_none()) {
            continue; // the trailing-edge segment cancels with the wake's leading segment
        }
        let (pa, pb) = (nodes[e.a], nodes[e.b]);
        let m = [
            0.5 * (pa[0] + pb[0]),
            0.5 * (pa[1] + pb[1]),
            0.5 * (pa[2] + pb[2]),
        ];
        let mut v = [1.0, 0.0, 0.0];
        for e2 in &edges {
            let g2 = e2.strength(&gamma);
            if g2 == 0.0 || (e2.spanwise && e2.plus.is_none()) {
                continue;
            }
            let w = with_image(m, &|q| {
                segment_velocity(q, nodes[e2.a], nodes[e2.b], g2, core)
            });
            for k in 0..3 {
                v[k] += w[k];
            }
        }
        for j in 0..ns {
            let c = wake_ring(j);
            // wake ring without its leading segment (which cancels the bound TE segment)
            let g2 = gamma[(nc - 1) * ns + j];
            for s in 1..4 {
                let w = with_image(m, &|q| segment_velocity(q, c[s], c[(s + 1) % 4], g2, core));
                for k in 0..3 {
                    v[k] += w[k];
                }
            }
        }
        let l = [pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]];
        let fe = [
            g * (v[1] * l[2] - v[2] * l[1]),
            g * (v[2] * l[0] - v[0] * l[2]),
            g * (v[0] * l[1] - v[1] * l[0]),
        ];
        for k in 0..3 {
            f[k] += fe[k];
        }
    }
    let mult = if image { 2.0 } else { 1.0 };
    let qs = 0.5 * geom.area;
    // lift ⟂ free stream (z), drag ∥ free stream (x), ρ = U = 1
    Ok(SteadySolution {
        cl: mult * f[2] / qs,
        cdi: mult * f[0] / qs,
        gamma,
    })
}
