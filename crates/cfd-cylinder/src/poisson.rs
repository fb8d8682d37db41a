//! Fast Poisson solver on the log-polar grid: FFT in θ, one tridiagonal solve in ξ per mode.
//!
//! Solves the 5-point discretisation of ψ_ξξ + ψ_θθ = f with Dirichlet values on the wall row
//! (i = 0) and the far-field row (i = n_r − 1). Taking the discrete Fourier transform in θ
//! diagonalises the periodic second difference exactly, with eigenvalue −κ_k,
//! κ_k = (2 − 2 cos kΔθ)/Δθ², so each wavenumber k = 0 … n_θ/2 gives the tridiagonal system
//! ψ̂_{i−1} − (2 + κ_k Δξ²) ψ̂_i + ψ̂_{i+1} = Δξ² f̂_i, solved by the Thomas algorithm with
//! factors precomputed once. The result is the exact solution of the second-order finite-difference
//! equations (no iteration, no tolerance). Two real rows are transformed with one complex FFT.

use std::sync::Arc;

use rayon::prelude::*;
use rustfft::num_complex::Complex64;
use rustfft::{Fft, FftPlanner};

/// Per-task FFT buffers, allocated once.
struct FftWork {
    buf: Vec<Complex64>,
    scratch: Vec<Complex64>,
}

/// Precomputed direct solver; see the module docs.
pub struct PoissonSolver {
    n_r: usize,
    n_t: usize,
    n_half: usize,
    fwd: Arc<dyn Fft<f64>>,
    inv: Arc<dyn Fft<f64>>,
    /// Thomas factors 1/denominator, `[k * n_r + i]`, for interior i.
    inv_denom: Vec<f64>,
    /// Spectra row-major `[i * n_half + k]`.
    spec_rows: Vec<Complex64>,
    /// Spectra mode-major `[k * n_r + i]`.
    spec_modes: Vec<Complex64>,
    work: Vec<FftWork>,
    /// Rows per parallel block (even).
    block_rows: usize,
    dxi: f64,
    /// r_i² when the θ-mean mode is solved from the wall (see [`PoissonSolver::with_mean_from_wall`]).
    mean_wall: Option<Vec<f64>>,
}

/// θ-mean mode with both conditions on the wall: no slip (ghost ψ_{−1} = ψ_1, i.e. Thom's formula
/// ω̄_0 = −2(ψ̄_1 − ψ̄_0)/(a²Δξ²)) and zero mean wall vorticity flux, ∮∂ω/∂ξ dθ = 0, which is the
/// single-valuedness of the surface pressure (∂p/∂θ = Re⁻¹ ∂ω/∂ξ on a resting wall). The mean
/// wall vorticity follows by one-sided extrapolation ω̄_0 = (4ω̄_1 − ω̄_2)/3, then ψ̄ is marched
/// outward; the far-field mean ψ̄ floats, carrying the net circulation of the domain.
fn march_mean_mode(x: &mut [Complex64], r2: &[f64], dxi2: f64) {
    let n = x.len();
    let w1 = -x[1] / (dxi2 * r2[1]);
    let w2 = -x[2] / (dxi2 * r2[2]);
    let w0 = (w1 * 4.0 - w2) / 3.0;
    // keep the interior right-hand sides while marching: x_{i+1} = 2x_i − x_{i−1} + d_i
    let mut d_prev = x[1];
    x[1] = x[0] - w0 * (0.5 * dxi2 * r2[0]);
    for i in 1..n - 1 {
        let d_i = d_prev;
        d_prev = if i + 1 < n - 1 {
            x[i + 1]
        } else {
            Complex64::new(0.0, 0.0)
        };
        x[i + 1] = x[i] * 2.0 - x[i - 1] + d_i;
    }
}

impl std::fmt::Debug for PoissonSolver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PoissonSolver")
            .field("n_r", &self.n_r)
            .field("n_theta", &self.n_t)
            .finish()
    }
}

impl PoissonSolver {
    /// Factor the solver for an `n_r × n_theta` grid with spacings `dxi`, `dtheta`.
    pub fn new(n_r: usize, n_t: usize, dxi: f64, dtheta: f64) -> Self {
        let n_half = n_t / 2 + 1;
        let mut planner = FftPlanner::new();
        let fwd = planner.plan_fft_forward(n_t);
        let inv = planner.plan_fft_inverse(n_t);
        let mut inv_denom = vec![0.0; n_half * n_r];
        for k in 0..n_half {
            let kappa = (2.0 - 2.0 * (k as f64 * dtheta).cos()) / (dtheta * dtheta);
            let b = -(2.0 + kappa * dxi * dxi);
            let row = &mut inv_denom[k * n_r..(k + 1) * n_r];
            let mut c_prev = 0.0;
            for i in 1..n_r - 1 {
                let denom = b - c_prev;
                row[i] = 1.0 / denom;
                c_prev = row[i];
            }
        }
        let n_pairs = n_r.div_ceil(2);
        let n_blocks = (rayon::current_num_threads() * 2).clamp(1, n_pairs);
        let block_rows = 2 * n_pairs.div_ceil(n_blocks);
        let scratch_len = fwd
            .get_inplace_scratch_len()
            .max(inv.get_inplace_scratch_len());
        let work = (0..n_r.div_ceil(block_rows))
            .map(|_| FftWork {
                buf: vec![Complex64::new(0.0, 0.0); n_t],
                scratch: vec![Complex64::new(0.0, 0.0); scratch_len],
            })
            .collect();
        PoissonSolver {
            n_r,
            n_t,
            n_half,
            fwd,
            inv,
            inv_denom,
            spec_rows: vec![Complex64::new(0.0, 0.0); n_r * n_half],
            spec_modes: vec![Complex64::new(0.0, 0.0); n_r * n_half],
            work,
            block_rows,
            dxi,
            mean_wall: None,
        }
    }

    /// Solve the θ-mean mode from the wall instead of with Dirichlet values at both ends (the
    /// far-field mean of ψ then floats); `r` are the radii of the rows. The private `march_mean_mode` does the march.
    pub fn with_mean_from_wall(mut self, r: &[f64]) -> Self {
        self.mean_wall = Some(r.iter().map(|r| r * r).collect());
        self
    }

    /// Solve. `rhs` holds, row-major `(n_r, n_theta)`: on row 0 the wall values of ψ, on row
    /// n_r − 1 the far-field values of ψ, and on interior rows Δξ² f. The solution is written to
    /// `psi` (same layout; boundary rows reproduce the given values).
    pub fn solve(&mut self, rhs: &[f64], psi: &mut [f64]) {
        let (n_r, n_t, n_half) = (self.n_r, self.n_t, self.n_half);
        debug_assert_eq!(rhs.len(), n_r * n_t);
        debug_assert_eq!(psi.len(), n_r * n_t);
        let br = self.block_rows;
        let fwd = &self.fwd;
        // 1. forward real FFTs, two rows per complex transform
        self.spec_rows
            .par_chunks_mut(br * n_half)
            .zip(rhs.par_chunks(br * n_t))
            .zip(self.work.par_iter_mut())
            .for_each(|((spec, rows), w)| {
                let nrows = rows.len() / n_t;
                let mut p = 0;
                while p < nrows {
                    let two = p + 1 < nrows;
                    let a = &rows[p * n_t..(p + 1) * n_t];
                    for j in 0..n_t {
                        let im = if two { rows[(p + 1) * n_t + j] } else { 0.0 };
                        w.buf[j] = Complex64::new(a[j], im);
                    }
                    fwd.process_with_scratch(&mut w.buf, &mut w.scratch);
                    for k in 0..n_half {
                        let z = w.buf[k];
                        let zc = w.buf[(n_t - k) % n_t].conj();
                        spec[p * n_half + k] = (z + zc) * 0.5;
                        if two {
                            // (z − conj z_{N−k}) / (2i)
                            let d = z - zc;
                            spec[(p + 1) * n_half + k] = Complex64::new(d.im * 0.5, -d.re * 0.5);
                        }
                    }
                    p += 2;
                }
            });
        // 2. transpose to mode-major
        let src = &self.spec_rows;
        self.spec_modes
            .par_chunks_mut(n_r)
            .enumerate()
            .for_each(|(k, dst)| {
                for i in 0..n_r {
                    dst[i] = src[i * n_half + k];
                }
            });
        // 3. tridiagonal solve per mode (sub- and super-diagonal 1, diagonal b_k)
        let inv_denom = &self.inv_denom;
        let mean_wall = self.mean_wall.as_deref();
        let dxi2 = self.dxi * self.dxi;
        self.spec_modes
            .par_chunks_mut(n_r)
            .enumerate()
            .for_each(|(k, x)| {
                if k == 0
                    && let Some(r2) = mean_wall
                {
                    march_mean_mode(x, r2, dxi2);
                    return;
                }
                let f = &inv_denom[k * n_r..(k + 1) * n_r];
                let last = n_r - 1;
                // forward sweep: x_i <- d'_i
                x[1] -= x[0];
                x[last - 1] -= x[last];
                x[1] *= f[1];
                for i in 2..last {
                    x[i] = (x[i] - x[i - 1]) * f[i];
                }
                // back substitution, c'_i = f_i
                for i in (1..last - 1).rev() {
                    x[i] -= x[i + 1] * f[i];
                }
            });
        // 4. transpose back
        let src = &self.spec_modes;
        self.spec_rows
            .par_chunks_mut(n_half)
            .enumerate()
            .for_each(|(i, dst)| {
                for k in 0..n_half {
                    dst[k] = src[k * n_r + i];
                }
            });
        // 5. inverse FFTs, two rows per transform
        let inv = &self.inv;
        let scale = 1.0 / n_t as f64;
        psi.par_chunks_mut(br * n_t)
            .zip(self.spec_rows.par_chunks(br * n_half))
            .zip(self.work.par_iter_mut())
            .for_each(|((rows, spec), w)| {
                let nrows = rows.len() / n_t;
                let mut p = 0;
                while p < nrows {
                    let two = p + 1 < nrows;
                    for k in 0..n_half {
                        let a = spec[p * n_half + k];
                        let b = if two {
                            spec[(p + 1) * n_half + k]
                        } else {
                            Complex64::new(0.0, 0.0)
                        };
                        // W_k = A_k + i B_k ; W_{N−k} = conj(A_k) + i conj(B_k)
                        w.buf[k] = Complex64::new(a.re - b.im, a.im + b.re);
                        if k != 0 && k != n_t - k {
                            w.buf[n_t - k] = Complex64::new(a.re + b.im, -a.im + b.re);
                        }
                    }
                    inv.process_with_scratch(&mut w.buf, &mut w.scratch);
                    for j in 0..n_t {
                        rows[p * n_t + j] = w.buf[j].re * scale;
                        if two {
                            rows[(p + 1) * n_t + j] = w.buf[j].im * scale;
                        }
                    }
                    p += 2;
                }
            });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The solver must reproduce a discrete field exactly: apply the 5-point operator to a random
    /// smooth-plus-noise ψ, solve, compare (round-off only).
    #[test]
    fn inverts_the_five_point_operator() {
        for &(n_r, n_t) in &[(17usize, 16usize), (24, 32), (9, 8)] {
            let dxi = 0.07;
            let dth = 2.0 * std::f64::consts::PI / n_t as f64;
            let mut psi = vec![0.0; n_r * n_t];
            let mut s = 12345u64;
            for v in psi.iter_mut() {
                s = s
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                *v = ((s >> 11) as f64 / (1u64 << 53) as f64) - 0.5;
            }
            let mut rhs = psi.clone();
            for i in 1..n_r - 1 {
                for j in 0..n_t {
                    let jp = (j + 1) % n_t;
                    let jm = (j + n_t - 1) % n_t;
                    let c = psi[i * n_t + j];
                    let lap_xi = psi[(i + 1) * n_t + j] - 2.0 * c + psi[(i - 1) * n_t + j];
                    let lap_th = (psi[i * n_t + jp] - 2.0 * c + psi[i * n_t + jm]) * (dxi * dxi)
                        / (dth * dth);
                    rhs[i * n_t + j] = lap_xi + lap_th;
                }
            }
            let mut solver = PoissonSolver::new(n_r, n_t, dxi, dth);
            let mut out = vec![0.0; n_r * n_t];
            solver.solve(&rhs, &mut out);
            let err = out
                .iter()
                .zip(&psi)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            // Thomas + FFT are backward stable: error at a small multiple of round-off.
            assert!(err < 1e-11, "n_r={n_r} n_t={n_t}: max error {err}");
        }
    }
}
