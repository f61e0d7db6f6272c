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
    /// The basis integrals' sums over the modes, a row per sample.
    sums: Vec<f64>,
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
    let (inv_h2, inv_hh) = (1.0 / h2, 1.0 / hh);
    for (i, w) in m.windows(3).enumerate() {
        d1[i + 1] = (w[2] - w[0]) * inv_h2;
        d2[i + 1] = (w[2] - 2.0 * w[1] + w[0]) * inv_hh;
    }
    let k = n - 1;
    d1[0] = (-3.0 * m[0] + 4.0 * m[1] - m[2]) / h2;
    d2[0] = (2.0 * m[0] - 5.0 * m[1] + 4.0 * m[2] - m[3]) / hh;
    d1[k] = (3.0 * m[k] - 4.0 * m[k - 1] + m[k - 2]) / h2;
    d2[k] = (2.0 * m[k] - 5.0 * m[k - 1] + 4.0 * m[k - 2] - m[k - 3]) / hh;
}

/// Sums of the basis integrals kept per sample (see step 2 of `sweep`).
const SUMS: usize = 10;

/// The constants of one mode in a pass: its forcing as a combination of the
/// per-sample inputs, and its weights in the torque integrals.
#[derive(Debug, Clone, Copy, Default)]
struct ModeTerms {
    /// Forcing coefficients of `[load, θ2'', θ2 − θ2(0), θ2', M_b'', M_b']`
    /// (shifting) or of `[load, θ2'', M_b]` (assumed modes).
    f: [f64; 6],
    /// 2ζω, 1/s.
    damp: f64,
    /// ω², 1/s².
    w2: f64,
    /// ∫ρφ_n.
    mass: f64,
    /// ∫ρφ_n x.
    moment: f64,
    /// Gram couplings to the boundary shapes a and b.
    ca: f64,
    cb: f64,
}

/// Run one pass with root moment `mb` (N·m per sample). Fills `out` with the
/// torque corrections and `coeffs` (samples × basis_len, row per sample) with
/// the deflection's basis coefficients.
///
/// One sweep over the samples: at each one every mode's forcing is formed,
/// its oscillator advanced by the exact recursion, and the torque integrals
/// summed, so nothing per mode and sample is stored but the coefficients.
pub fn pass(
    beam: &BeamModel,
    oscillators: &[Oscillator],
    inp: &PassInputs<'_>,
    mb: &[f64],
    buf: &mut PassBuffers,
    out: &mut Corrections,
    coeffs: &mut Vec<f64>,
) {
    match beam.method {
        Method::Shifting => sweep::<true>(beam, oscillators, inp, mb, buf, out, coeffs),
        Method::AssumedModes => sweep::<false>(beam, oscillators, inp, mb, buf, out, coeffs),
    }
}

// Index loops run over several parallel series at once.
#[allow(clippy::needless_range_loop)]
fn sweep<const SHIFTING: bool>(
    beam: &BeamModel,
    oscillators: &[Oscillator],
    inp: &PassInputs<'_>,
    mb: &[f64],
    buf: &mut PassBuffers,
    out: &mut Corrections,
    coeffs: &mut Vec<f64>,
) {
    let s = mb.len();
    let nm = beam.modes.min(oscillators.len()).min(MAX_BASIS - 2);
    if SHIFTING {
        differentiate(mb, inp.h, &mut buf.mb_d, &mut buf.mb_dd);
    }
    let (ei, len) = (beam.ei, beam.len);
    // The shifting method's boundary shape a(x) carries θ2 measured from its
    // start: only θ2'' loads the beam, so the offset is exact, and it keeps
    // the truncated modes' residual of a(x)·θ2 from growing with the
    // absolute angle (a rotated start must change nothing).
    let theta2_0 = inp.theta2.first().copied().unwrap_or(0.0);

    let mut terms = [ModeTerms::default(); MAX_BASIS];
    for n in 0..nm {
        let w = beam.omega[n];
        let damp = 2.0 * inp.zeta * w;
        let (ca, cb) = (beam.couple_a[n], beam.couple_b[n]);
        let f = if SHIFTING {
            // N_n minus the damping of the known part of e_n'
            [
                beam.p[n],
                -len * beam.g[n],
                -ei * len * beam.gs[n],
                -damp * ca,
                beam.h[n] / ei,
                -damp * cb,
            ]
        } else {
            [beam.p[n], -beam.x[n], beam.dphi0[n], 0.0, 0.0, 0.0]
        };
        terms[n] = ModeTerms {
            f,
            damp,
            w2: w * w,
            mass: beam.mass[n],
            moment: beam.moment[n],
            ca,
            cb,
        };
    }
    let terms = &terms[..nm];

    // every element is written below: no need to clear first
    out.d_tau1.resize(s, 0.0);
    out.d_tau2.resize(s, 0.0);
    let k_len = beam.basis_len();
    coeffs.resize(s * k_len, 0.0);
    let (load, dd2s, th2, d2s) = (
        &inp.load[..s],
        &inp.ddtheta2[..s],
        &inp.theta2[..s],
        &inp.dtheta2[..s],
    );
    let (d1s, dd1s, sds, cds, s2s) = (
        &inp.dtheta1[..s],
        &inp.ddtheta1[..s],
        &inp.sin_d[..s],
        &inp.cos_d[..s],
        &inp.sin2[..s],
    );
    let (mb_d, mb_dd) = if SHIFTING {
        (&buf.mb_d[..s], &buf.mb_dd[..s])
    } else {
        (&[][..], &[][..])
    };
    let (ma, mbb, xa, xb) = if SHIFTING {
        (
            beam.mass[nm],
            beam.mass[nm + 1],
            beam.moment[nm],
            beam.moment[nm + 1],
        )
    } else {
        (0.0, 0.0, 0.0, 0.0)
    };
    let [gaa, gab, gbb] = beam.gram_ab;

    // 2. The exact recursion, a group of modes at a time over all samples (the
    // state stays in registers and the lanes' chains overlap). The modal
    // coordinate goes into the coefficient rows, and each group adds its
    // modes' share of the basis integrals to a row of sums per sample:
    // Σ mass·q, Σ mass·q', Σ mass·q'', Σ moment·q'', Σ q², Σ q·q', and for
    // the Gram cross terms Σ ca·q, Σ cb·q, Σ ca·q', Σ cb·q'.
    buf.sums.resize(SUMS * s, 0.0);
    if nm == 0 {
        buf.sums.fill(0.0);
    }
    // the per-sample inputs of the modal forcing (see ModeTerms::f)
    let inputs = |i: usize| -> [f64; 6] {
        if SHIFTING {
            [
                load[i],
                dd2s[i],
                th2[i] - theta2_0,
                d2s[i],
                mb_dd[i],
                mb_d[i],
            ]
        } else {
            [load[i], dd2s[i], mb[i], 0.0, 0.0, 0.0]
        }
    };
    // modes side by side in groups of 3 or 4, whichever leaves fewer
    // lanes idle (ties to 4)
    let lanes = if nm.div_ceil(3) * 3 - nm < nm.div_ceil(4) * 4 - nm {
        3
    } else {
        4
    };
    for g0 in (0..nm).step_by(lanes) {
        let n = (nm - g0).min(lanes);
        let sums = &mut buf.sums[..];
        // the same call for either group width
        macro_rules! group_of {
            ($width:literal) => {
                group::<SHIFTING, $width>(
                    g0,
                    n,
                    beam,
                    oscillators,
                    inp,
                    terms,
                    mb,
                    mb_d,
                    inputs,
                    coeffs,
                    k_len,
                    sums,
                    s,
                )
            };
        }
        if lanes == 3 {
            group_of!(3);
        } else {
            group_of!(4);
        }
    }

    // 3. The torque corrections sample by sample, from the basis integrals.
    let (d_tau1, d_tau2) = (&mut out.d_tau1[..s], &mut out.d_tau2[..s]);
    let (l1, g) = (inp.l1, inp.gravity);
    for (i, sums) in buf.sums.chunks_exact(SUMS).enumerate().take(s) {
        let (ta, tad, tadd) = (th2[i] - theta2_0, d2s[i], dd2s[i]);
        let [mut j0, mut j0t, mut j0tt, mut jxtt, mut j2, mut j2t, sa, sb, sat, sbt] = [
            sums[0], sums[1], sums[2], sums[3], sums[4], sums[5], sums[6], sums[7], sums[8],
            sums[9],
        ];
        if SHIFTING {
            let (m, md, mdd) = (mb[i], mb_d[i], mb_dd[i]);
            j0 += ma * ta + mbb * m;
            j0t += ma * tad + mbb * md;
            j0tt += ma * tadd + mbb * mdd;
            jxtt += xa * tadd + xb * mdd;
            // Gram matrix: identity on modes, couplings to a and b, and the a/b block.
            let cross = ta * sa + m * sb;
            let cross_t = tad * sa + md * sb + ta * sat + m * sbt;
            j2 += 2.0 * cross + gaa * ta * ta + 2.0 * gab * ta * m + gbb * m * m;
            j2t += cross_t + gaa * ta * tad + gab * (ta * md + tad * m) + gbb * m * md;
        }
        let (d1, dd1, d2, dd2) = (d1s[i], dd1s[i], tad, tadd);
        let (sd, cdv) = (sds[i], cds[i]);
        let de1 = l1 * ((j0tt - j0 * d2 * d2) * cdv - (j0 * dd2 + 2.0 * j0t * d2) * sd);
        let de2 = j2 * dd2 + 2.0 * j2t * d2 + jxtt + l1 * j0 * (d1 * d1 * cdv - dd1 * sd)
            - g * j0 * s2s[i];
        d_tau1[i] = de1 + de2;
        d_tau2[i] = de2;
    }
    if SHIFTING {
        // the boundary shapes' coefficients: θ2 − θ2(0) and M_b
        for (row, (&t2, &m)) in coeffs.chunks_exact_mut(k_len).zip(th2.iter().zip(mb)) {
            row[nm] = t2 - theta2_0;
            row[nm + 1] = m;
        }
    }
}

/// One group of up to L modes from mode `g0` through all samples of step 2
/// of [`sweep`]: the exact recursion with the state in registers, the
/// forcing formed from the per-sample `inputs`, the coefficient rows, and
/// the group's share of the basis integrals added to the rows of sums.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn group<const SHIFTING: bool, const L: usize>(
    g0: usize,
    lanes: usize,
    beam: &BeamModel,
    oscillators: &[Oscillator],
    inp: &PassInputs<'_>,
    terms: &[ModeTerms],
    mb: &[f64],
    mb_d: &[f64],
    inputs: impl Fn(usize) -> [f64; 6],
    coeffs: &mut [f64],
    k_len: usize,
    sums_buf: &mut [f64],
    s: usize,
) {
    let mut map = [[0.0; L]; 8];
    let mut weights = [[0.0; L]; 6];
    let mut coef = [[0.0; L]; 6];
    // lanes past the last mode keep zero coefficients and stay zero
    let (mut q, mut v) = ([0.0; L], [0.0; L]);
    for l in 0..lanes {
        let n = g0 + l;
        let m = oscillators[n].map();
        for (row, &x) in map.iter_mut().zip(&m) {
            row[l] = x;
        }
        let t = &terms[n];
        for (row, x) in weights
            .iter_mut()
            .zip([t.damp, t.w2, t.mass, t.moment, t.ca, t.cb])
        {
            row[l] = x;
        }
        for (row, &x) in coef.iter_mut().zip(&t.f) {
            row[l] = x;
        }
    }
    let forcing = |u: [f64; 6]| {
        let mut f = [0.0; L];
        for l in 0..L {
            f[l] = if SHIFTING {
                coef[0][l] * u[0]
                    + coef[1][l] * u[1]
                    + coef[2][l] * u[2]
                    + coef[3][l] * u[3]
                    + coef[4][l] * u[4]
                    + coef[5][l] * u[5]
            } else {
                coef[0][l] * u[0] + coef[1][l] * u[1] + coef[2][l] * u[2]
            };
        }
        f
    };
    let mut fp = forcing(inputs(0));
    for l in 0..lanes {
        (q[l], v[l]) = initial_state::<SHIFTING>(beam, inp, g0 + l, fp[l], mb, mb_d);
    }
    let [f11, f12, f21, f22, gx0, gx1, gv0, gv1] = map;
    let [damp, w2, mass, moment, ca, cb] = weights;
    let rows = coeffs
        .chunks_exact_mut(k_len)
        .zip(sums_buf.chunks_exact_mut(SUMS))
        .take(s);
    for (i, (row, sums)) in rows.enumerate() {
        let f = forcing(inputs(i));
        // the first sample is the initial state
        if i > 0 {
            for l in 0..L {
                let (x, u) = (q[l], v[l]);
                q[l] = f11[l] * x + f12[l] * u + (gx0[l] * fp[l] + gx1[l] * f[l]);
                v[l] = f21[l] * x + f22[l] * u + (gv0[l] * fp[l] + gv1[l] * f[l]);
            }
        }
        fp = f;
        let mut acc = [0.0; SUMS];
        for l in 0..L {
            let a = f[l] - damp[l] * v[l] - w2[l] * q[l];
            acc[0] += mass[l] * q[l];
            acc[1] += mass[l] * v[l];
            acc[2] += mass[l] * a;
            acc[3] += moment[l] * a;
            acc[4] += q[l] * q[l];
            acc[5] += q[l] * v[l];
            if SHIFTING {
                acc[6] += ca[l] * q[l];
                acc[7] += cb[l] * q[l];
                acc[8] += ca[l] * v[l];
                acc[9] += cb[l] * v[l];
            }
        }
        if g0 == 0 {
            sums.copy_from_slice(&acc);
        } else {
            for (sum, a) in sums.iter_mut().zip(&acc) {
                *sum += a;
            }
        }
        // element by element: a copy of `lanes` values would be a call
        for (l, &ql) in q.iter().enumerate() {
            if l < lanes {
                row[g0 + l] = ql;
            }
        }
    }
}

/// Mode `n`'s state at the first sample, where its forcing is `f0`.
fn initial_state<const SHIFTING: bool>(
    beam: &BeamModel,
    inp: &PassInputs<'_>,
    n: usize,
    f0: f64,
    mb: &[f64],
    mb_d: &[f64],
) -> (f64, f64) {
    let w2 = beam.omega[n] * beam.omega[n];
    if SHIFTING {
        let (h, ei) = (beam.h[n], beam.ei);
        let v0 = h * mb_d[0] / ei - beam.couple_a[n] * inp.dtheta2[0];
        let q0 = match inp.initial {
            Initial::Static => (inp.load[0] * beam.p[n] - beam.x[n] * inp.ddtheta2[0]) / w2,
            Initial::Rest => h * mb[0] / ei,
        };
        (q0, v0)
    } else {
        match inp.initial {
            Initial::Static => (f0 / w2, 0.0),
            Initial::Rest => (0.0, 0.0),
        }
    }
}
