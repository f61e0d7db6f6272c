//! Flexible hub torques by Asada's scheme (MODEL.md §7–§8): one pass turns a
//! root-moment history M_b(t) into the beam's motion and the flexible torque
//! corrections; more passes feed tau2_flex back as the next M_b.

use super::beam::{BeamModel, Oscillator, MAX_BASIS};
use crate::params::{Initial, Method};

/// The per-sample quantities of the rigid solution that a pass needs, one
/// slice per series, all of the same length.
pub struct PassInputs<'a> {
    /// Time step, s.
    pub h: f64,
    /// Link 1 length, m.
    pub l1: f64,
    /// g, m/s².
    pub gravity: f64,
    /// Modal damping ratio ζ.
    pub zeta: f64,
    /// Initial state of the beam.
    pub initial: Initial,
    /// θ1', rad/s.
    pub dtheta1: &'a [f64],
    /// θ1'', rad/s².
    pub ddtheta1: &'a [f64],
    /// θ2, rad.
    pub theta2: &'a [f64],
    /// θ2', rad/s.
    pub dtheta2: &'a [f64],
    /// θ2'', rad/s².
    pub ddtheta2: &'a [f64],
    /// sin(θ2 − θ1).
    pub sin_d: &'a [f64],
    /// cos(θ2 − θ1).
    pub cos_d: &'a [f64],
    /// sin θ2.
    pub sin2: &'a [f64],
    /// Distributed load over ρ2, `f/ρ2 = −[g c2 + l1(θ1'' cos D + θ1'² sin D)]`, m/s².
    pub load: &'a [f64],
}

/// Buffers of one pass, reused between passes and solves.
#[derive(Debug, Default, Clone)]
pub struct PassBuffers {
    mb_d: Vec<f64>,
    mb_dd: Vec<f64>,
    forcing: Vec<f64>,
    q: Vec<f64>,
    v: Vec<f64>,
}

/// The torque corrections of one pass, N·m: `tau1_flex = tau1_rigid + d_tau1`.
#[derive(Debug, Default, Clone)]
pub struct Corrections {
    /// Added to tau1_rigid, N·m.
    pub d_tau1: Vec<f64>,
    /// Added to tau2_rigid, N·m.
    pub d_tau2: Vec<f64>,
}

/// First and second time derivatives of a sampled series with step `h`:
/// central differences inside, second-order one-sided ones at the ends
/// (MODEL.md §7; the stencil matters where contact switches).
pub fn differentiate(m: &[f64], h: f64, d1: &mut Vec<f64>, d2: &mut Vec<f64>) {
    let n = m.len();
    d1.clear();
    d2.clear();
    d1.resize(n, 0.0);
    d2.resize(n, 0.0);
    if n < 4 {
        return;
    }
    let (h2, hh) = (2.0 * h, h * h);
    for i in 1..n - 1 {
        d1[i] = (m[i + 1] - m[i - 1]) / h2;
        d2[i] = (m[i + 1] - 2.0 * m[i] + m[i - 1]) / hh;
    }
    let k = n - 1;
    d1[0] = (-3.0 * m[0] + 4.0 * m[1] - m[2]) / h2;
    d2[0] = (2.0 * m[0] - 5.0 * m[1] + 4.0 * m[2] - m[3]) / hh;
    d1[k] = (3.0 * m[k] - 4.0 * m[k - 1] + m[k - 2]) / h2;
    d2[k] = (2.0 * m[k] - 5.0 * m[k - 1] + 4.0 * m[k - 2] - m[k - 3]) / hh;
}

// Index loops run over several parallel series at once.
#[allow(clippy::needless_range_loop)]
/// Run one pass with root moment `mb` (N·m per sample). Fills `out` with the
/// torque corrections and `coeffs` (samples × basis_len, row per sample) with
/// the deflection's basis coefficients.
pub fn pass(
    beam: &BeamModel,
    oscillators: &[Oscillator],
    inp: &PassInputs<'_>,
    mb: &[f64],
    buf: &mut PassBuffers,
    out: &mut Corrections,
    coeffs: &mut Vec<f64>,
) {
    let s = mb.len();
    let nm = beam.modes;
    let shifting = beam.method == Method::Shifting;
    if shifting {
        differentiate(mb, inp.h, &mut buf.mb_d, &mut buf.mb_dd);
    }
    for b in [&mut buf.forcing, &mut buf.q, &mut buf.v] {
        b.clear();
        b.resize(nm * s, 0.0);
    }
    let (ei, len) = (beam.ei, beam.len);
    // The shifting method's boundary shape a(x) carries θ2 measured from its
    // start: only θ2'' loads the beam, so the offset is exact, and it keeps
    // the truncated modes' residual of a(x)·θ2 from growing with the
    // absolute angle (a rotated start must change nothing).
    let theta2_0 = inp.theta2.first().copied().unwrap_or(0.0);

    // Modal forcing and the exact recursion, one mode at a time.
    for n in 0..nm {
        let w = beam.omega[n];
        let (p, x, h, g, gs) = (beam.p[n], beam.x[n], beam.h[n], beam.g[n], beam.gs[n]);
        let (ca, cb) = (beam.couple_a[n], beam.couple_b[n]);
        let f = &mut buf.forcing[n * s..(n + 1) * s];
        let damp = 2.0 * inp.zeta * w;
        if shifting {
            for i in 0..s {
                // N_n minus the damping of the known part of e_n'
                f[i] = inp.load[i] * p - len * inp.ddtheta2[i] * g + buf.mb_dd[i] * h / ei
                    - ei * len * gs * (inp.theta2[i] - theta2_0)
                    - damp * (ca * inp.dtheta2[i] + cb * buf.mb_d[i]);
            }
        } else {
            let d0 = beam.dphi0[n];
            for i in 0..s {
                f[i] = inp.load[i] * p - inp.ddtheta2[i] * x + mb[i] * d0;
            }
        }
        let (q0, v0) = match (beam.method, inp.initial) {
            (Method::AssumedModes, Initial::Static) => (f[0] / (w * w), 0.0),
            (Method::AssumedModes, Initial::Rest) => (0.0, 0.0),
            (Method::Shifting, init) => {
                let v0 = h * buf.mb_d[0] / ei - ca * inp.dtheta2[0];
                let q0 = match init {
                    Initial::Static => (inp.load[0] * p - x * inp.ddtheta2[0]) / (w * w),
                    Initial::Rest => h * mb[0] / ei,
                };
                (q0, v0)
            }
        };
        oscillators[n].run(
            q0,
            v0,
            f,
            &mut buf.q[n * s..(n + 1) * s],
            &mut buf.v[n * s..(n + 1) * s],
        );
    }

    // Torque corrections sample by sample, from the basis integrals.
    out.d_tau1.clear();
    out.d_tau2.clear();
    out.d_tau1.resize(s, 0.0);
    out.d_tau2.resize(s, 0.0);
    let k_len = beam.basis_len();
    coeffs.clear();
    coeffs.resize(s * k_len, 0.0);
    let mut c = [0.0; MAX_BASIS];
    let mut cd = [0.0; MAX_BASIS];
    let mut cdd = [0.0; MAX_BASIS];
    let [gaa, gab, gbb] = beam.gram_ab;
    for i in 0..s {
        for n in 0..nm {
            let (q, v) = (buf.q[n * s + i], buf.v[n * s + i]);
            let w = beam.omega[n];
            c[n] = q;
            cd[n] = v;
            cdd[n] = buf.forcing[n * s + i] - 2.0 * inp.zeta * w * v - w * w * q;
        }
        let (mut i0, mut i0t, mut i0tt, mut ixtt) = (0.0, 0.0, 0.0, 0.0);
        let (mut i2, mut i2t) = (0.0, 0.0);
        for n in 0..nm {
            i0 += beam.mass[n] * c[n];
            i0t += beam.mass[n] * cd[n];
            i0tt += beam.mass[n] * cdd[n];
            ixtt += beam.moment[n] * cdd[n];
            i2 += c[n] * c[n];
            i2t += c[n] * cd[n];
        }
        if shifting {
            let (ta, tad, tadd) = (inp.theta2[i] - theta2_0, inp.dtheta2[i], inp.ddtheta2[i]);
            let (m, md, mdd) = (mb[i], buf.mb_d[i], buf.mb_dd[i]);
            c[nm] = ta;
            c[nm + 1] = m;
            let (ma, mbb) = (beam.mass[nm], beam.mass[nm + 1]);
            let (xa, xb) = (beam.moment[nm], beam.moment[nm + 1]);
            i0 += ma * ta + mbb * m;
            i0t += ma * tad + mbb * md;
            i0tt += ma * tadd + mbb * mdd;
            ixtt += xa * tadd + xb * mdd;
            // Gram matrix: identity on modes, couplings to a and b, and the a/b block.
            let (mut cross, mut cross_t) = (0.0, 0.0);
            for n in 0..nm {
                let u = beam.couple_a[n] * ta + beam.couple_b[n] * m;
                let ut = beam.couple_a[n] * tad + beam.couple_b[n] * md;
                cross += c[n] * u;
                cross_t += c[n] * ut + cd[n] * u;
            }
            i2 += 2.0 * cross + gaa * ta * ta + 2.0 * gab * ta * m + gbb * m * m;
            i2t += cross_t + gaa * ta * tad + gab * (ta * md + tad * m) + gbb * m * md;
        }
        let (d1, dd1, d2, dd2) = (
            inp.dtheta1[i],
            inp.ddtheta1[i],
            inp.dtheta2[i],
            inp.ddtheta2[i],
        );
        let (sd, cdv) = (inp.sin_d[i], inp.cos_d[i]);
        let de1 = inp.l1 * ((i0tt - i0 * d2 * d2) * cdv - (i0 * dd2 + 2.0 * i0t * d2) * sd);
        let de2 = i2 * dd2 + 2.0 * i2t * d2 + ixtt + inp.l1 * i0 * (d1 * d1 * cdv - dd1 * sd)
            - inp.gravity * i0 * inp.sin2[i];
        out.d_tau1[i] = de1 + de2;
        out.d_tau2[i] = de2;
        coeffs[i * k_len..(i + 1) * k_len].copy_from_slice(&c[..k_len]);
    }
}
