//! Planforms, camber lines and the undeformed ring lattice (Section 5.1, Figure 5.1).
//!
//! Frame: `x` from the leading edge to the trailing edge (downstream), `y` along the right
//! span, `z` up; the root leading edge is at the origin.

use crate::error::{Uvlm3dError, count, finite, positive};

/// One spanwise section of a half planform: leading-edge position and chord at `y ≥ 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    /// Spanwise station (length, ≥ 0, strictly increasing from the root).
    pub y: f64,
    /// Leading-edge `x` (length; positive = swept back).
    pub x_le: f64,
    /// Chord (length, > 0).
    pub chord: f64,
}

/// A half planform given by spanwise sections (linear interpolation between them); the full
/// wing is its mirror image about `y = 0`.
#[derive(Debug, Clone, PartialEq)]
pub struct Planform {
    sections: Vec<Section>,
}

impl Planform {
    /// Planform through `sections` (at least two, first at `y = 0`, strictly increasing `y`,
    /// positive chords).
    pub fn new(sections: Vec<Section>) -> Result<Self, Uvlm3dError> {
        count("sections.len()", sections.len(), 2)?;
        if sections[0].y != 0.0 {
            return Err(Uvlm3dError::OutOfRange {
                field: "sections[0].y",
                value: sections[0].y,
                range: "0 (the root)",
            });
        }
        for (i, s) in sections.iter().enumerate() {
            finite("section.x_le", s.x_le)?;
            positive("section.chord", s.chord)?;
            finite("section.y", s.y)?;
            if i > 0 && s.y <= sections[i - 1].y {
                return Err(Uvlm3dError::SectionsOutOfOrder {
                    index: i,
                    y: s.y,
                    prev: sections[i - 1].y,
                });
            }
        }
        Ok(Self { sections })
    }

    /// Rectangular half wing of chord `chord` and semi-span `semi_span` (both > 0).
    pub fn rectangular(chord: f64, semi_span: f64) -> Result<Self, Uvlm3dError> {
        positive("chord", chord)?;
        positive("semi_span", semi_span)?;
        Self::new(vec![
            Section {
                y: 0.0,
                x_le: 0.0,
                chord,
            },
            Section {
                y: semi_span,
                x_le: 0.0,
                chord,
            },
        ])
    }

    /// Straight-tapered, swept half wing: root and tip chords, semi-span, leading-edge sweep
    /// angle (rad, |Λ| < 80°).
    pub fn swept_tapered(
        root_chord: f64,
        tip_chord: f64,
        semi_span: f64,
        sweep_le: f64,
    ) -> Result<Self, Uvlm3dError> {
        positive("semi_span", semi_span)?;
        if !(sweep_le.is_finite() && sweep_le.abs() < 80f64.to_radians()) {
            return Err(Uvlm3dError::OutOfRange {
                field: "sweep_le",
                value: sweep_le,
                range: "(−80°, 80°) in rad",
            });
        }
        Self::new(vec![
            Section {
                y: 0.0,
                x_le: 0.0,
                chord: root_chord,
            },
            Section {
                y: semi_span,
                x_le: semi_span * sweep_le.tan(),
                chord: tip_chord,
            },
        ])
    }

    /// Sections.
    pub fn sections(&self) -> &[Section] {
        &self.sections
    }

    /// Semi-span (tip `y`).
    pub fn semi_span(&self) -> f64 {
        self.sections[self.sections.len() - 1].y
    }

    /// Area of the half planform (trapezoidal rule between sections, exact for linear ones).
    pub fn half_area(&self) -> f64 {
        self.sections
            .windows(2)
            .map(|w| 0.5 * (w[0].chord + w[1].chord) * (w[1].y - w[0].y))
            .sum()
    }

    /// `(x_le, chord)` at `y ∈ [0, semi_span]`.
    pub fn at(&self, y: f64) -> (f64, f64) {
        let s = &self.sections;
        let mut k = 0;
        while k + 2 < s.len() && y > s[k + 1].y {
            k += 1;
        }
        let t = ((y - s[k].y) / (s[k + 1].y - s[k].y)).clamp(0.0, 1.0);
        (
            s[k].x_le + t * (s[k + 1].x_le - s[k].x_le),
            s[k].chord + t * (s[k + 1].chord - s[k].chord),
        )
    }
}

/// Camber line of the sections (thickness is not modelled: "XX" in NACA 83XX).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Camber {
    /// Flat plate (NACA 00XX).
    Flat,
    /// NACA 4-digit mean line with maximum camber `m` (fraction of chord) at `p` (fraction of
    /// chord). NACA 83XX: `m = 0.08`, `p = 0.3` (NOTES.md, Chapter 5).
    Naca4 {
        /// Maximum camber / chord (0 ≤ m < 0.2).
        m: f64,
        /// Chordwise position of maximum camber / chord (0 < p < 1).
        p: f64,
    },
}

impl Camber {
    /// NACA 4-digit from its first two digits, e.g. `naca4(8, 3)` for NACA 83XX.
    pub fn naca4(first: u8, second: u8) -> Result<Self, Uvlm3dError> {
        if first == 0 {
            return Ok(Camber::Flat);
        }
        if first > 9 || second == 0 || second > 9 {
            return Err(Uvlm3dError::OutOfRange {
                field: "NACA digits",
                value: (first as f64) * 10.0 + second as f64,
                range: "first 0–9, second 1–9",
            });
        }
        Ok(Camber::Naca4 {
            m: first as f64 / 100.0,
            p: second as f64 / 10.0,
        })
    }

    /// Mean-line height `z_c/c` at `ξ = x/c ∈ [0, 1]`; beyond the trailing edge it continues
    /// along the trailing-edge tangent (used for the ring row shifted behind the TE).
    pub fn z(&self, xi: f64) -> f64 {
        match *self {
            Camber::Flat => 0.0,
            Camber::Naca4 { m, p } => {
                if xi > 1.0 {
                    return self.z(1.0) + (xi - 1.0) * self.slope(1.0);
                }
                let xi = xi.max(0.0);
                if xi < p {
                    m / (p * p) * (2.0 * p * xi - xi * xi)
                } else {
                    m / ((1.0 - p) * (1.0 - p)) * (1.0 - 2.0 * p + 2.0 * p * xi - xi * xi)
                }
            }
        }
    }

    /// `dz_c/dx` at `ξ ∈ [0, 1]`.
    pub fn slope(&self, xi: f64) -> f64 {
        match *self {
            Camber::Flat => 0.0,
            Camber::Naca4 { m, p } => {
                let xi = xi.clamp(0.0, 1.0);
                if xi < p {
                    2.0 * m / (p * p) * (p - xi)
                } else {
                    2.0 * m / ((1.0 - p) * (1.0 - p)) * (p - xi)
                }
            }
        }
    }
}

/// Whether the solver models half the wing with its mirror image in the root plane, or both.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Symmetry {
    /// Right half wing; the left half is the image about `y = 0` (symmetric flow, half the
    /// unknowns).
    HalfWithImage,
    /// Both halves discretised explicitly.
    Full,
}

/// Panel spacing.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Spacing {
    /// Equal panels.
    Uniform,
    /// Cosine spacing, finer at the tip(s).
    Cosine,
}

/// Where the no-penetration condition (Eq. 5.7) is imposed and with which normal.
///
/// The two rules coincide on a flat wing with uniform chordwise panels; on a cambered wing they
/// converge to the same solution, [`Collocation::RingCentroid`] faster (measured,
/// docs/chapter5-uvlm3d.md: the steady camber lift of an AR 6 83XX wing has errors of 0.033 /
/// 0.011 / 0.004 at 6 / 12 / 24 chordwise panels with it, 0.077 / 0.037 / 0.018 with the
/// panel rule).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Collocation {
    /// Section 5.1 and Figure 5.1: the centroid of the vortex ring (the intersection of its
    /// diagonals, near the panel's three-quarter chord) moved onto the mean line, normal and
    /// tangent of Eqs. 5.1–5.2 from the ring's corners. The ring's diagonal spans a quarter of
    /// this panel and three quarters of the next, so its slope is the camber slope at the
    /// control point to second order.
    #[default]
    RingCentroid,
    /// PteraSoftware 5.1's rule: the point three quarters along the flat panel between its
    /// corners on the mean line (spanwise centre), normal from the panel's own diagonals. The
    /// panel's slope is the camber slope at its mid-chord, not at the collocation point:
    /// first order in the chordwise panel size on a cambered wing. For peer comparisons.
    PanelThreeQuarter,
}

/// Discretisation of a half wing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LatticeSpec {
    /// Chordwise panels (≥ 1).
    pub chordwise: usize,
    /// Spanwise panels per half wing (≥ 1).
    pub spanwise: usize,
    /// Spanwise spacing.
    pub spacing: Spacing,
    /// Chordwise spacing ([`Spacing::Cosine`]: `x/c = (1 − cos(πi/n))/2`, finer at both edges).
    pub chordwise_spacing: Spacing,
    /// Half wing with image, or full wing.
    pub symmetry: Symmetry,
    /// Collocation rule (default [`Collocation::RingCentroid`], the dissertation's).
    pub collocation: Collocation,
}

/// The undeformed wing: panel corners on the camber surface and the Katz & Plotkin ring
/// lattice shifted a quarter panel downstream, with its control points.
///
/// Ring `(i, j)` (`i` chordwise, `j` spanwise) has corners `P₁ = N(i, j)`, `P₂ = N(i, j+1)`,
/// `P₃ = N(i+1, j+1)`, `P₄ = N(i+1, j)` of the node grid `N` (`(chordwise+1) × (nspan+1)`,
/// row-major by chordwise row). Its leading segment `P₁P₂` lies on the panel's quarter chord, its
/// control point (the ring centroid, Figure 5.1) near the panel's three-quarter chord; the last
/// ring row ends a quarter panel behind the trailing edge. Positive Γ runs `P₁ → P₂` (along
/// `+y` on the right wing) and produces lift in a `+x` free stream.
#[derive(Debug, Clone)]
pub struct WingGeometry {
    /// Chordwise panels.
    pub nc: usize,
    /// Spanwise panels in the discretised part (`spanwise` or `2·spanwise`).
    pub ns: usize,
    /// Symmetry.
    pub symmetry: Symmetry,
    /// Ring nodes of the undeformed wing, `(nc+1)·(ns+1)` points.
    pub nodes: Vec<[f64; 3]>,
    /// Control points of the undeformed wing, `nc·ns` points (ring centroids).
    pub control_points: Vec<[f64; 3]>,
    /// Panel corners on the camber surface (same grid layout as `nodes`; its last row is the
    /// trailing edge, [`WingGeometry::trailing_edge`]); the normals come from them under
    /// [`Collocation::PanelThreeQuarter`].
    pub panel_nodes: Vec<[f64; 3]>,
    /// Collocation rule of the control points and panel frames.
    pub collocation: Collocation,
    /// Full-wing planform area `S` (both halves).
    pub area: f64,
    /// Full span.
    pub span: f64,
    /// Root chord.
    pub root_chord: f64,
}

impl WingGeometry {
    /// Builds the lattice of `planform` with `camber` and `spec`.
    pub fn new(
        planform: &Planform,
        camber: Camber,
        spec: LatticeSpec,
    ) -> Result<Self, Uvlm3dError> {
        let nc = count("lattice.chordwise", spec.chordwise, 1)?;
        let nsh = count("lattice.spanwise", spec.spanwise, 1)?;
        if let Camber::Naca4 { m, p } = camber
            && !(m.is_finite() && (0.0..0.2).contains(&m) && p.is_finite() && p > 0.0 && p < 1.0)
        {
            return Err(Uvlm3dError::OutOfRange {
                field: "camber (m, p)",
                value: m,
                range: "0 ≤ m < 0.2, 0 < p < 1",
            });
        }
        let b2 = planform.semi_span();
        // spanwise stations of the half wing, root to tip
        let half: Vec<f64> = (0..=nsh)
            .map(|j| {
                let e = j as f64 / nsh as f64;
                match spec.spacing {
                    Spacing::Uniform => e * b2,
                    Spacing::Cosine => b2 * (0.5 * std::f64::consts::PI * e).sin(),
                }
            })
            .collect();
        let ys: Vec<f64> = match spec.symmetry {
            Symmetry::HalfWithImage => half,
            Symmetry::Full => {
                let mut v: Vec<f64> = half.iter().rev().map(|y| -y).collect();
                v.pop();
                v.extend(half.iter().copied());
                v
            }
        };
        let ns = ys.len() - 1;
        // panel corner grid on the camber surface, then the quarter-panel shift
        let corner = |i: usize, y: f64| -> [f64; 3] {
            let (xle, c) = planform.at(y.abs());
            let e = i as f64 / nc as f64;
            let xi = match spec.chordwise_spacing {
                Spacing::Uniform => e,
                Spacing::Cosine => 0.5 * (1.0 - (std::f64::consts::PI * e).cos()),
            };
            [xle + xi * c, y, c * camber.z(xi)]
        };
        let mut nodes = Vec::with_capacity((nc + 1) * (ns + 1));
        for i in 0..=nc {
            for &y in &ys {
                let p = corner(i, y);
                let q = if i < nc {
                    corner(i + 1, y)
                } else {
                    // a quarter of the last panel beyond the trailing edge
                    let r = corner(nc - 1, y);
                    [2.0 * p[0] - r[0], y, 2.0 * p[2] - r[2]]
                };
                nodes.push([
                    p[0] + 0.25 * (q[0] - p[0]),
                    p[1],
                    p[2] + 0.25 * (q[2] - p[2]),
                ]);
            }
        }
        let mut panel_nodes = Vec::with_capacity((nc + 1) * (ns + 1));
        for i in 0..=nc {
            panel_nodes.extend(ys.iter().map(|&y| corner(i, y)));
        }
        let idx = |i: usize, j: usize| i * (ns + 1) + j;
        let mut control_points = Vec::with_capacity(nc * ns);
        for i in 0..nc {
            for j in 0..ns {
                let p = match spec.collocation {
                    Collocation::RingCentroid => {
                        // Centroid of the ring; for the camber surface, projected back onto the
                        // mean line at the centroid's chord fraction so that it lies on the wing.
                        let c = [idx(i, j), idx(i, j + 1), idx(i + 1, j + 1), idx(i + 1, j)];
                        let x = c.iter().map(|&k| 0.25 * nodes[k][0]).sum::<f64>();
                        let y = c.iter().map(|&k| 0.25 * nodes[k][1]).sum::<f64>();
                        let (xle, ch) = planform.at(y.abs());
                        [x, y, ch * camber.z((x - xle) / ch)]
                    }
                    Collocation::PanelThreeQuarter => {
                        // three quarters along the flat panel, at its spanwise centre
                        let (a, b) = (panel_nodes[idx(i, j)], panel_nodes[idx(i + 1, j)]);
                        let (a2, b2) = (panel_nodes[idx(i, j + 1)], panel_nodes[idx(i + 1, j + 1)]);
                        std::array::from_fn(|d| {
                            0.5 * (a[d] + a2[d] + 0.75 * (b[d] - a[d] + b2[d] - a2[d]))
                        })
                    }
                };
                control_points.push(p);
            }
        }
        let root_chord = planform.at(0.0).1;
        Ok(Self {
            nc,
            ns,
            symmetry: spec.symmetry,
            nodes,
            control_points,
            panel_nodes,
            collocation: spec.collocation,
            area: 2.0 * planform.half_area(),
            span: 2.0 * b2,
            root_chord,
        })
    }

    /// Number of rings (unknowns).
    pub fn rings(&self) -> usize {
        self.nc * self.ns
    }

    /// Index of node `(i, j)`.
    #[inline]
    pub fn node(&self, i: usize, j: usize) -> usize {
        i * (self.ns + 1) + j
    }

    /// Node indices of the corners of ring (or panel) `(i, j)`, `i < nc`, `j < ns`, in the
    /// order of [`crate::PanelFrame::new`]: `(i, j)`, `(i, j + 1)`, `(i + 1, j + 1)`,
    /// `(i + 1, j)`.
    #[inline]
    pub fn corners(&self, i: usize, j: usize) -> [usize; 4] {
        [
            self.node(i, j),
            self.node(i, j + 1),
            self.node(i + 1, j + 1),
            self.node(i + 1, j),
        ]
    }

    /// Trailing-edge points of the undeformed wing (`ns + 1`, the panel corners at `x/c = 1`).
    /// The solver places the last ring row's trailing segment behind them
    /// ([`crate::TrailingEdgeRow`]).
    pub fn trailing_edge(&self) -> &[[f64; 3]] {
        &self.panel_nodes[self.nc * (self.ns + 1)..]
    }

    /// The undeformed grid whose quadrilaterals give the panel frames (normal, tangent, area;
    /// Eqs. 5.1–5.2): the ring nodes, or the panel corners under
    /// [`Collocation::PanelThreeQuarter`]. Same layout as `nodes`.
    pub fn frame_nodes(&self) -> &[[f64; 3]] {
        match self.collocation {
            Collocation::RingCentroid => &self.nodes,
            Collocation::PanelThreeQuarter => &self.panel_nodes,
        }
    }
}
