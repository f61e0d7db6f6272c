use flexarm::{engine, presets};
fn main() {
    for m in ["assumed-modes","shifting"] { for z in ["0.02","0.7"] { for e in ["100","1000","10000"] {
        let mut p = presets::load_embedded("gentle-contact").unwrap();
        for a in ["flex.iterations=6"] { p.apply_assignment(a).unwrap(); }
        p.apply_assignment(&format!("flex.method={m}")).unwrap();
        p.apply_assignment(&format!("flex.damping_ratio={z}")).unwrap(); p.apply_assignment(&format!("arm.ei2={e}")).unwrap();
        let s = engine::solve(&p); println!("{m} z {z} ei {e}: {:?} {}", s.summary.iteration_changes, s.summary.passes_diverged);
    }}}
}
