//! The flexible torques converge as the sampling is refined (docs/model.md
//! (7.11)): the peak flexible correction and the peak flexible torques at
//! two refinements, each four times finer, are within 0.5 % of their values
//! at the first, for the shifting method, assumed modes and the hub on the
//! root slope, and for the shifting method with surface damping.
//!
//! The shifting method takes the rates of `M_b`, and a stencil straddling a
//! contact transition would grow like 1/h, its spike showing where the
//! transition falls between two samples: fig4d's correction would go
//! 9.24 → 11.5 → 34.7 N·m at 64 001, 256 001 and 10⁶ samples, fig3b's and
//! gentle-contact's would jump only at 10⁶. Its cases are refined to 10⁶
//! samples; assumed modes and the hub on the root slope take no such rates
//! and are refined from 16 001 to 256 001.

mod common;
use common::preset;
use flexarm::engine::Summary;

/// The sample counts compared for the shifting method; the first is the
/// reference. 1 000 000 is the field's largest.
const SAMPLES: [usize; 3] = [64_001, 256_001, 1_000_000];
/// The sample counts compared for the methods without rates of `M_b`.
const SAMPLES_WITHOUT_RATES: [usize; 3] = [16_001, 64_001, 256_001];
/// The largest relative change allowed from the reference.
const TOLERANCE: f64 = 5e-3;

/// The three figures compared: the peak flexible correction and the peak
/// |τ1_flex|, |τ2_flex|, N·m.
fn figures(s: &Summary) -> [f64; 3] {
    [
        s.max_flex_correction,
        s.peak_tau1_flex.value,
        s.peak_tau2_flex.value,
    ]
}

const NAMES: [&str; 3] = ["max_flex_correction", "peak_tau1_flex", "peak_tau2_flex"];

/// The figures of preset `id` with override `variant` at `samples`, from
/// the summary alone (the summary path gives the full solve's summary:
/// tests/summary_path.rs).
fn solve_at(id: &str, variant: &str, samples: usize) -> [f64; 3] {
    let n = format!("trajectory.samples={samples}");
    let p = preset(id, &[variant, &n]).check().expect("checked");
    let summary = flexarm::engine::summarise_only(&p, &mut flexarm::engine::Workspace::default())
        .expect("solved");
    figures(&summary)
}

#[test]
fn the_flexible_torques_converge_as_the_sampling_is_refined() {
    let mut variants: Vec<(&str, &str)> = ["fig4d", "fig3b", "fig5d", "gentle-contact"]
        .into_iter()
        .flat_map(|id| {
            [
                "flex.method=shifting",
                "flex.method=assumed-modes",
                "flex.hub=root",
            ]
            .map(|v| (id, v))
        })
        .collect();
    // with surface damping the force also ends where k d + c d' reaches 0,
    // inside the contact (the runs of (7.11) end there too)
    variants.push(("fig4d", "surface.damping=5"));
    let counts = |v: &str| match v {
        "flex.method=assumed-modes" | "flex.hub=root" => SAMPLES_WITHOUT_RATES,
        _ => SAMPLES,
    };
    let cases: Vec<(&str, &str, usize)> = variants
        .into_iter()
        .flat_map(|(id, v)| counts(v).map(|n| (id, v, n)))
        .collect();
    // the solves share out over the cores (a 10⁶-sample solve takes seconds
    // in the debug profile)
    let threads = std::thread::available_parallelism().map_or(2, |n| n.get().min(4));
    let next = std::sync::atomic::AtomicUsize::new(0);
    let results = std::sync::Mutex::new(vec![[f64::NAN; 3]; cases.len()]);
    std::thread::scope(|scope| {
        for _ in 0..threads {
            scope.spawn(|| loop {
                let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                let Some(&(id, variant, n)) = cases.get(k) else {
                    break;
                };
                let got = solve_at(id, variant, n);
                results.lock().expect("no solve panics")[k] = got;
            });
        }
    });
    let results = results.into_inner().expect("no solve panics");
    let mut failures = Vec::new();
    for (case, got) in cases
        .chunks(SAMPLES.len())
        .zip(results.chunks(SAMPLES.len()))
    {
        let (id, variant, first) = case[0];
        let reference = got[0];
        for (&(_, _, n), figures) in case.iter().zip(got).skip(1) {
            for ((name, r), v) in NAMES.iter().zip(reference).zip(figures) {
                let change = (v - r).abs() / r.abs();
                // a change that is not finite fails too
                if change.is_nan() || change > TOLERANCE {
                    failures.push(format!(
                        "{id} {variant} {name}: {r} at {first} samples, {v} at {n} ({:+.2} %)",
                        100.0 * (v - r) / r
                    ));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
