use flexarm::{engine, presets};
fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let id = &args[0];
    let run = |extra: &[&str]| { let mut p = presets::load_embedded(id).unwrap(); for a in &args[1..] { p.apply_assignment(a).unwrap(); } for a in extra { p.apply_assignment(a).unwrap(); } engine::solve(&p).series };
    let r = run(&["flex.modes=32"]);
    let c2 = r.tau2_flex.iter().zip(&r.tau2_rigid).map(|(a,b)|(a-b).abs()).fold(0.0,f64::max);
    for e in [vec!["flex.modes=3"], vec!["flex.modes=6"], vec!["flex.modes=12"], vec!["flex.modes=24"], vec!["flex.method=assumed-modes","flex.modes=32"]] {
        let s = run(&e);
        let (mut w, mut wi) = (0.0, 0);
        for i in 0..s.len() { let d = (s.tau2_flex[i]-r.tau2_flex[i]).abs(); if d > w { w = d; wi = i; } }
        println!("{:?}: max diff tau2 {:.3e} rel {:.3e} at t={}", e, w, w/c2, s.t[wi]);
    }
}
