//! Legacy VTK (ASCII polydata) output of the lattice, the wake and ΔC_p, readable by ParaView.

use std::fmt::Write as _;

use crate::error::Uvlm3dError;
use crate::solver::UnsteadyVlm;

/// Writes the current wing lattice (cell data `gamma`, `delta_cp`) and wake (cell data
/// `gamma`) of `sim` to `path` as one legacy VTK polydata file.
pub fn write_vtk(sim: &UnsteadyVlm, path: &std::path::Path) -> Result<(), Uvlm3dError> {
    let g = sim.geometry();
    let (nc, ns) = (g.nc, g.ns);
    let wake = sim.wake();
    let nw = wake.x.len();
    let nb = sim.nodes().len();
    let wr = wake.ring_rows();
    let nbr = nc * ns;
    let wc = wake.ncols;
    let nwr = wr * wc.saturating_sub(1);
    let mut s = String::with_capacity(64 * (nb + nw));
    let _ = writeln!(
        s,
        "# vtk DataFile Version 3.0\naerorom uvlm3d step {}\nASCII\nDATASET POLYDATA",
        sim.steps_done()
    );
    let _ = writeln!(s, "POINTS {} double", nb + nw);
    for p in sim.nodes() {
        let _ = writeln!(s, "{:.9e} {:.9e} {:.9e}", p[0], p[1], p[2]);
    }
    for k in 0..nw {
        let _ = writeln!(s, "{:.9e} {:.9e} {:.9e}", wake.x[k], wake.y[k], wake.z[k]);
    }
    let _ = writeln!(s, "POLYGONS {} {}", nbr + nwr, 5 * (nbr + nwr));
    for i in 0..nc {
        for j in 0..ns {
            let [a, b, c, d] = g.corners(i, j);
            let _ = writeln!(s, "4 {a} {b} {c} {d}");
        }
    }
    let w = |r: usize, j: usize| nb + r * wc + j;
    for r in 0..wr {
        for j in 0..wc.saturating_sub(1) {
            let _ = writeln!(
                s,
                "4 {} {} {} {}",
                w(r + 1, j),
                w(r + 1, j + 1),
                w(r, j + 1),
                w(r, j)
            );
        }
    }
    let _ = writeln!(
        s,
        "CELL_DATA {}\nSCALARS gamma double 1\nLOOKUP_TABLE default",
        nbr + nwr
    );
    for v in sim.gamma().iter().chain(wake.gamma.iter()) {
        let _ = writeln!(s, "{v:.9e}");
    }
    let _ = writeln!(s, "SCALARS delta_cp double 1\nLOOKUP_TABLE default");
    for v in sim.delta_cp() {
        let _ = writeln!(s, "{v:.9e}");
    }
    for _ in 0..nwr {
        let _ = writeln!(s, "0");
    }
    let _ = writeln!(s, "SCALARS is_wake int 1\nLOOKUP_TABLE default");
    for k in 0..nbr + nwr {
        let _ = writeln!(s, "{}", u8::from(k >= nbr));
    }
    std::fs::write(path, s).map_err(|e| Uvlm3dError::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    })
}
