//! Linear stability: eigenvalue sweeps, the critical (Hopf) parameter, and the critical
//! eigenvectors with their normalisation.

use crate::eigen::{C64, check_matrix, dot_t, eigenpairs, eigenvalues, left_eigenvector};
use crate::error::{NormalFormError, Result, ensure};
use crate::family::ParametricMatrix;
use nalgebra::{DMatrix, DVector};

/// How the right eigenvector `p` of the critical eigenvalue `+iω` is scaled. The left eigenvector
/// is always scaled so that `qᵀ p = 1` (plain transpose, no conjugate).
///
/// Physical results do not depend on the *phase* of `p` (β is invariant, Λ and the per-state
/// amplitudes depend on `|p|` only), but Λ scales with the *norm* of `p`: Λ ∝ |c|² for `p → c p`,
/// while the LCO amplitude `a` scales as `1/|c|` so that the physical amplitudes `a |p_j|` are
/// invariant.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum Normalization {
    /// `‖p‖₂ = 1`, phase chosen so that the component of largest modulus is real and positive
    /// (the lowest index wins ties). The default; reproduces the pitch–plunge coefficients of the
    /// dissertation (NOTES.md, "Normalisation").
    #[default]
    UnitNorm,
    /// `p_j = 1` for the given component index `j`.
    Component(usize),
    /// `wᵀ p = 1` for a real weight vector `w` (e.g. the values of the mode shapes at the wing
    /// tip, so that the tip deflection has unit amplitude; NOTES.md, Goland χ^a).
    Functional(DVector<f64>),
}

impl Normalization {
    /// Rescales `p` in place according to the rule.
    ///
    /// # Errors
    /// `DimensionMismatch` (index or weight length), `Singular` if the chosen component or
    /// functional of `p` vanishes.
    pub fn apply(&self, p: &mut DVector<C64>) -> Result<()> {
        let n = p.len();
        let nrm = p.norm();
        if !(nrm > 0.0) {
            return Err(NormalFormError::Singular {
                what: "eigenvector is zero".to_string(),
            });
        }
        let factor = match self {
            Normalization::UnitNorm => {
                let mut jmax = 0;
                for j in 0..n {
                    // Tie-break on the lowest index up to rounding, so that the phase is stable.
                    if p[j].norm() > p[jmax].norm() * (1.0 + 1e-9) {
                        jmax = j;
                    }
                }
                let pj = p[jmax];
                (pj / pj.norm()) * nrm
            }
            Normalization::Component(j) => {
                if *j >= n {
                    return Err(NormalFormError::DimensionMismatch {
                        what: format!("Normalization::Component index {j} (must be < {n})"),
                        expected: n,
                        found: j + 1,
                    });
                }
                p[*j]
            }
            Normalization::Functional(w) => {
                if w.len() != n {
                    return Err(NormalFormError::DimensionMismatch {
                        what: "Normalization::Functional weight vector".to_string(),
                        expected: n,
                        found: w.len(),
                    });
                }
                if w.iter().any(|x| !x.is_finite()) {
                    return Err(NormalFormError::NonFinite {
                        what: "Normalization::Functional weight vector".to_string(),
                    });
                }
                p.iter().zip(w.iter()).map(|(a, b)| a * b).sum()
            }
        };
        if !(factor.norm() > 1e-12 * nrm) {
            return Err(NormalFormError::Singular {
                what: format!(
                    "normalisation {self:?}: the selected component/functional of the eigenvector vanishes"
                ),
            });
        }
        for z in p.iter_mut() {
            *z /= factor;
        }
        Ok(())
    }
}

/// Which eigenvalue of `A(μ_c)` is the critical one.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum PairSelection {
    /// The eigenvalue with positive imaginary part and the largest real part (the one a sweep
    /// sees crossing first). The default.
    #[default]
    LargestRealPart,
    /// The eigenvalue nearest to the given complex number (e.g. `iω` of a known flutter mode).
    Nearest(C64),
}

/// Largest real part over the eigenvalues with `Im λ > imag_tol · max(1, max|λ|)` together with that
/// eigenvalue, or `None` when there is no complex pair.
pub fn critical_eigenvalue(eigs: &[C64], imag_tol: f64) -> Option<C64> {
    let scale = eigs.iter().map(|z| z.norm()).fold(1.0, f64::max);
    eigs.iter()
        .copied()
        .filter(|z| z.im > imag_tol * scale)
        .max_by(|a, b| a.re.total_cmp(&b.re))
}

/// Eigenvalues of a parametrised matrix on a grid, ordered into continuous branches.
#[derive(Debug, Clone, PartialEq)]
pub struct EigenSweep {
    /// Parameter values, as supplied.
    pub mu: Vec<f64>,
    /// `branches[k][i]`: eigenvalue of branch `k` at `mu[i]`. Branches follow each eigenvalue by
    /// continuity (greedy nearest-neighbour matching between consecutive grid points), which is
    /// what a root-locus plot needs; at `mu[0]` they are sorted by descending imaginary part.
    pub branches: Vec<Vec<C64>>,
}

impl EigenSweep {
    /// Largest real part over all branches at grid point `i`.
    pub fn max_real_part(&self, i: usize) -> f64 {
        self.branches
            .iter()
            .map(|b| b[i].re)
            .fold(f64::NEG_INFINITY, f64::max)
    }
}

/// Evaluates the eigenvalues of `family` at every `mu` and tracks them by continuity.
///
/// # Errors
/// Errors of the family, `NonFinite` (parameter or matrix), `NotSquare`, `DimensionMismatch` (size
/// changes along the sweep), `EigenFailed`.
pub fn eigenvalue_sweep<P: ParametricMatrix + ?Sized>(
    family: &P,
    mu: &[f64],
) -> Result<EigenSweep> {
    let mut branches: Vec<Vec<C64>> = Vec::new();
    let mut n = None;
    for (i, &m) in mu.iter().enumerate() {
        if !m.is_finite() {
            return Err(NormalFormError::NonFinite {
                what: format!("sweep parameter mu[{i}]"),
            });
        }
        let a = family.matrix(m)?;
        check_matrix(&a, &format!("A(mu = {m})"), n)?;
        n = Some(a.nrows());
        let mut eigs = eigenvalues(&a)?;
        if i == 0 {
            eigs.sort_by(|x, y| y.im.total_cmp(&x.im).then(y.re.total_cmp(&x.re)));
            branches = eigs.into_iter().map(|z| vec![z]).collect();
            continue;
        }
        // Greedy matching: pair (branch, eigenvalue) by increasing distance.
        let prev: Vec<C64> = branches.iter().map(|b| b[i - 1]).collect();
        let mut cand: Vec<(f64, usize, usize)> = Vec::with_capacity(prev.len() * eigs.len());
        for (k, z0) in prev.iter().enumerate() {
            for (j, z) in eigs.iter().enumerate() {
                cand.push(((z - z0).norm(), k, j));
            }
        }
        cand.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut used_b = vec![false; prev.len()];
        let mut used_e = vec![false; eigs.len()];
        let mut assign = vec![usize::MAX; prev.len()];
        for (_, k, j) in cand {
            if !used_b[k] && !used_e[j] {
                used_b[k] = true;
                used_e[j] = true;
                assign[k] = j;
            }
        }
        for (k, b) in branches.iter_mut().enumerate() {
            b.push(eigs[assign[k]]);
        }
    }
    Ok(EigenSweep {
        mu: mu.to_vec(),
        branches,
    })
}

/// Settings of the Hopf-point search [`find_hopf`].
#[derive(Debug, Clone, PartialEq)]
pub struct HopfSearch {
    /// Lower end of the parameter range.
    pub mu_min: f64,
    /// Upper end of the parameter range (`> mu_min`).
    pub mu_max: f64,
    /// Number of grid points used to bracket the first sign change (≥ 2; default 64). A crossing
    /// followed by a re-crossing within one grid cell is missed, so keep cells small compared
    /// with the parameter scale of the eigenvalue variation.
    pub n_grid: usize,
    /// Relative tolerance on the critical parameter (default 1e-12; must lie in `[1e-15, 1e-3]`).
    pub rel_tol: f64,
    /// An eigenvalue counts as complex when `Im λ > imag_tol · max(1, max|λ|)` (default 1e-8).
    pub imag_tol: f64,
    /// Scaling of the critical right eigenvector (default [`Normalization::UnitNorm`]).
    pub normalization: Normalization,
}

impl HopfSearch {
    /// Search in `[mu_min, mu_max]` with the default settings.
    pub fn new(mu_min: f64, mu_max: f64) -> Self {
        Self {
            mu_min,
            mu_max,
            n_grid: 64,
            rel_tol: 1e-12,
            imag_tol: 1e-8,
            normalization: Normalization::UnitNorm,
        }
    }

    /// Sets the number of grid points.
    #[must_use]
    pub fn grid(mut self, n_grid: usize) -> Self {
        self.n_grid = n_grid;
        self
    }

    /// Sets the eigenvector normalisation.
    #[must_use]
    pub fn normalization(mut self, normalization: Normalization) -> Self {
        self.normalization = normalization;
        self
    }

    fn validate(&self) -> Result<()> {
        ensure(
            self.mu_min.is_finite(),
            "HopfSearch.mu_min",
            self.mu_min,
            "finite",
        )?;
        ensure(
            self.mu_max.is_finite() && self.mu_max > self.mu_min,
            "HopfSearch.mu_max",
            self.mu_max,
            "finite and > mu_min",
        )?;
        ensure(
            self.n_grid >= 2,
            "HopfSearch.n_grid",
            self.n_grid as f64,
            ">= 2",
        )?;
        ensure(
            self.rel_tol >= 1e-15 && self.rel_tol <= 1e-3,
            "HopfSearch.rel_tol",
            self.rel_tol,
            "[1e-15, 1e-3]",
        )?;
        ensure(
            self.imag_tol > 0.0 && self.imag_tol < 1.0,
            "HopfSearch.imag_tol",
            self.imag_tol,
            "(0, 1)",
        )?;
        Ok(())
    }
}

/// Direction in which the critical pair crosses the imaginary axis as μ increases.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Crossing {
    /// From the left to the right half-plane (loss of stability, flutter onset).
    Destabilising,
    /// From the right to the left half-plane (re-stabilisation).
    Restabilising,
}

/// A Hopf point: the parameter where a complex pair `±iω` of `A(μ)` sits on the imaginary axis,
/// with the critical right and left eigenvectors.
///
/// Conventions (used by every formula in the crate): time dependence `e^{+iωt}`, `ω > 0`,
/// `A p = iω p`, `Aᵀ q = iω q`, `qᵀ p = 1` (Eq. 2.145 and the text after Eq. 2.149). The linear
/// solution near onset is `y ≈ η p e^{iωt} + c.c.` (Eq. 2.144).
#[derive(Debug, Clone, PartialEq)]
pub struct HopfPoint {
    /// Critical parameter μ_c.
    pub mu: f64,
    /// Crossing frequency ω > 0 (rad per unit time of the model).
    pub omega: f64,
    /// Critical eigenvalue as computed (real part zero up to the tolerance of the search).
    pub eigenvalue: C64,
    /// `A(μ_c)`.
    pub a: DMatrix<f64>,
    /// Right eigenvector for `+iω`, scaled by `normalization`.
    pub p: DVector<C64>,
    /// Left eigenvector, `qᵀ p = 1`.
    pub q: DVector<C64>,
    /// The scaling rule applied to `p`.
    pub normalization: Normalization,
}

impl HopfPoint {
    /// Builds the Hopf point from a matrix already at criticality.
    ///
    /// `critical_tol`: the selected eigenvalue must satisfy `|Re λ| ≤ critical_tol · |λ|`
    /// (e.g. 1e-6; `f64::INFINITY` disables the check).
    ///
    /// # Errors
    /// `NotSquare`, `NonFinite`, `EigenFailed`, `NoComplexPair`, `NotCritical`, `Singular`
    /// (defective eigenvalue, `qᵀp ≈ 0`, or a normalisation that vanishes).
    pub fn from_matrix(
        a: DMatrix<f64>,
        mu: f64,
        selection: PairSelection,
        normalization: Normalization,
        critical_tol: f64,
    ) -> Result<Self> {
        check_matrix(&a, &format!("A(mu = {mu})"), None)?;
        let pairs = eigenpairs(&a)?;
        let eigs: Vec<C64> = pairs.iter().map(|e| e.value).collect();
        let target = match selection {
            PairSelection::LargestRealPart => {
                critical_eigenvalue(&eigs, 1e-8).ok_or(NormalFormError::NoComplexPair { mu })?
            }
            PairSelection::Nearest(z) => {
                let z = C64::new(z.re, z.im.abs());
                eigs.iter()
                    .copied()
                    .filter(|e| e.im > 0.0)
                    .min_by(|x, y| (x - z).norm().total_cmp(&(y - z).norm()))
                    .ok_or(NormalFormError::NoComplexPair { mu })?
            }
        };
        let (lambda, mut p) = crate::eigen::right_eigenvector(&a, target)?;
        if !(lambda.re.abs() <= critical_tol * lambda.norm()) {
            return Err(NormalFormError::NotCritical {
                re: lambda.re,
                im: lambda.im,
                tol: critical_tol,
            });
        }
        normalization.apply(&mut p)?;
        let mut q = left_eigenvector(&a, lambda)?;
        let qp = dot_t(&q, &p);
        if !(qp.norm() > 1e-10 * q.norm() * p.norm()) {
            return Err(NormalFormError::Singular {
                what: "q^T p = 0: the critical eigenvalue is defective (Jordan block)".to_string(),
            });
        }
        for z in q.iter_mut() {
            *z /= qp;
        }
        Ok(Self {
            mu,
            omega: lambda.im,
            eigenvalue: lambda,
            a,
            p,
            q,
            normalization,
        })
    }

    /// `β = qᵀ B p` for a perturbation `B` of the Jacobian: the linear coefficient of the normal
    /// form `D₂η = β η + …` per unit detuning when `A = A(μ_c) + ε² σ B` (Eqs. 2.142, 2.150).
    /// For `B = ∂A/∂μ`, β is `dλ/dμ` at `μ_c` and `Re β` is the transversality coefficient.
    ///
    /// # Errors
    /// `DimensionMismatch`, `NotSquare`, `NonFinite`.
    pub fn beta(&self, b: &DMatrix<f64>) -> Result<C64> {
        check_matrix(b, "detuning matrix B", Some(self.p.len()))?;
        Ok(crate::eigen::bilinear_real(&self.q, b, &self.p))
    }

    /// Dimension of the state.
    pub fn dim(&self) -> usize {
        self.p.len()
    }
}

/// Largest real part of a complex pair of `A(μ)`.
fn g_of<P: ParametricMatrix + ?Sized>(
    family: &P,
    mu: f64,
    n: Option<usize>,
    imag_tol: f64,
) -> Result<(Option<f64>, usize)> {
    let a = family.matrix(mu)?;
    check_matrix(&a, &format!("A(mu = {mu})"), n)?;
    let eigs = eigenvalues(&a)?;
    Ok((
        critical_eigenvalue(&eigs, imag_tol).map(|z| z.re),
        a.nrows(),
    ))
}

/// Finds the first parameter in `[mu_min, mu_max]` where the largest real part of a complex
/// eigenvalue pair of `A(μ)` changes sign, refined by Brent's method to `rel_tol`, and returns the
/// Hopf point with its eigenvectors and the direction of the crossing.
///
/// The function bracketed is `g(μ) = max{Re λ : λ ∈ spec A(μ), Im λ > 0}`, which is continuous
/// and follows the critical pair by continuity as long as no other pair overtakes it inside the
/// bracket. Real eigenvalues (divergence) are ignored.
///
/// # Errors
/// `InvalidParameter` (settings), family errors, `NonFinite`, `NotSquare`, `DimensionMismatch`,
/// `EigenFailed`, `NoCrossing` (no sign change on the grid), `Singular` (defective pair).
pub fn find_hopf<P: ParametricMatrix + ?Sized>(
    family: &P,
    search: &HopfSearch,
) -> Result<(HopfPoint, Crossing)> {
    search.validate()?;
    let n_grid = search.n_grid;
    let h = (search.mu_max - search.mu_min) / (n_grid - 1) as f64;
    let mut n = None;
    let mut prev: Option<(f64, f64)> = None;
    let mut first_g = None;
    let mut last_g = None;
    let mut bracket = None;
    for i in 0..n_grid {
        let mu = if i + 1 == n_grid {
            search.mu_max
        } else {
            search.mu_min + h * i as f64
        };
        let (g, dim) = g_of(family, mu, n, search.imag_tol)?;
        n = Some(dim);
        if i == 0 {
            first_g = g;
        }
        last_g = g;
        if let Some(g) = g {
            if let Some((mu0, g0)) = prev
                && ((g0 <= 0.0 && g > 0.0) || (g0 > 0.0 && g <= 0.0))
            {
                bracket = Some((mu0, g0, mu, g));
                break;
            }
            prev = Some((mu, g));
        } else {
            prev = None;
        }
    }
    let Some((a0, g0, b0, gb)) = bracket else {
        return Err(NormalFormError::NoCrossing {
            mu_min: search.mu_min,
            mu_max: search.mu_max,
            re_at_min: first_g.unwrap_or(f64::NAN),
            re_at_max: last_g.unwrap_or(f64::NAN),
            n_grid,
        });
    };
    let crossing = if g0 <= 0.0 {
        Crossing::Destabilising
    } else {
        Crossing::Restabilising
    };
    let f = |mu: f64| -> Result<f64> {
        let (g, _) = g_of(family, mu, n, search.imag_tol)?;
        g.ok_or(NormalFormError::NoComplexPair { mu })
    };
    let mu_c = optim_core::roots::brent(f, (a0, g0), (b0, gb), search.rel_tol)?;
    let a = family.matrix(mu_c)?;
    let point = HopfPoint::from_matrix(
        a,
        mu_c,
        PairSelection::LargestRealPart,
        search.normalization.clone(),
        f64::INFINITY,
    )?;
    Ok((point, crossing))
}
