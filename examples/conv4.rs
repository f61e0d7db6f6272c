use flexarm::{engine, presets};
fn main() {
    for id in presets::names() {
        let run = |extra: &[&str]| { let mut p = presets::load_embedded(id).unwrap(); for a in extra { p.apply_assignment(a).unwrap(); } engine::solve(&p).series };
        let s3 = run(&[]); let r = run(&["flex.modes=24"]);
        let c: f64 = (0..r.len()).map(|i| (r.tau2_flex[i]-r.tau2_rigid[i]).abs()).fold(0.0,f64::max);
        let after: f64 = (0..r.len()).filter(|&i| r.t[i] > 0.1).map(|i| (s3.tau2_flex[i]-r.tau2_flex[i]).abs()).fold(0.0,f64::max);
        println!("{id:16} after 0.1 s: {:.3e}", after / c);
    }
    for z in ["0.5","1","2","5"] { for e in ["1.831","50"] {
        let mut p = presets::load_embedded("gentle-contact").unwrap();
        for a in ["flex.iterations=6","flex.method=assumed-modes"] { p.apply_assignment(a).unwrap(); }
        p.apply_assignment(&format!("flex.damping_ratio={z}")).unwrap(); p.apply_assignment(&format!("arm.ei2={e}")).unwrap();
        let s = engine::solve(&p); println!("z {z} ei {e}: {:?} {}", s.summary.iteration_changes, s.summary.passes_diverged);
    }}
}
