//! Gap and force of the compliant surface (docs/model.md §5, (5.1)–(5.5)).

use crate::params::{GapKind, Surface};

/// The surface line, precomputed for repeated gap and force evaluations.
#[derive(Debug, Clone, Copy)]
pub struct SurfaceModel {
    rx: f64,
    /// cot(alpha), exactly 0 at alpha = 90°.
    cot: f64,
    /// Factor from horizontal gap to the gap in use (1 or sin alpha).
    gap_scale: f64,
    /// Unit normal out of the material, (sin alpha, −cos alpha) (5.5).
    normal: [f64; 2],
    stiffness: f64,
    damping: f64,
}

/// The contact state at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactState {
    /// Gap d in use, m (positive: penetration, in contact).
    pub gap: f64,
    /// Its time derivative, m/s.
    pub gap_rate: f64,
    /// True while d > 0.
    pub in_contact: bool,
    /// Normal force magnitude, N (never negative).
    pub force_n: f64,
    /// Force on the tip, N.
    pub force: [f64; 2],
}

impl SurfaceModel {
    /// Precompute the line's trigonometry. alpha = 90° is exact: cot = 0,
    /// normal = (1, 0), with no `tan(pi/2)` anywhere.
    pub fn new(s: &Surface) -> Self {
        let (sin_a, cos_a) = if s.alpha_deg == 90.0 {
            (1.0, 0.0)
        } else {
            s.alpha_deg.to_radians().sin_cos()
        };
        SurfaceModel {
            rx: s.rx,
            cot: cos_a / sin_a,
            gap_scale: match s.gap {
                GapKind::Horizontal => 1.0,
                GapKind::Normal => sin_a,
            },
            normal: [sin_a, -cos_a],
            stiffness: s.stiffness,
            damping: s.damping,
        }
    }

    /// The unit normal out of the material.
    pub fn normal(&self) -> [f64; 2] {
        self.normal
    }

    /// Gap, rate and force for a tip at `p` (m) moving at `v` (m/s): the
    /// horizontal gap `d_h = rx + p_y cot α − p_x` (5.1), or the normal gap
    /// `d_n = d_h sin α` (5.2), its rate (5.3), the normal force
    /// `F_n = max(0, k d + c d')` while `d > 0` (5.4) and `F = F_n ν` (5.5).
    pub fn evaluate(&self, p: [f64; 2], v: [f64; 2]) -> ContactState {
        let gap = self.gap_scale * (self.rx + p[1] * self.cot - p[0]);
        let gap_rate = self.gap_scale * (v[1] * self.cot - v[0]);
        let in_contact = gap > 0.0;
        let force_n = if in_contact {
            (self.stiffness * gap + self.damping * gap_rate).max(0.0)
        } else {
            0.0
        };
        ContactState {
            gap,
            gap_rate,
            in_contact,
            force_n,
            force: [force_n * self.normal[0], force_n * self.normal[1]],
        }
    }
}
