use flexarm::{engine, presets};
fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut p = presets::load_embedded("fig4d").unwrap();
    for a in &args {
        p.apply_assignment(a).unwrap();
    }
    let mut ws = engine::Workspace::default();
    let mut sol = engine::Solution::default();
    let t0 = std::time::Instant::now();
    for _ in 0..2000 {
        engine::solve_with(&p, &mut ws, &mut sol);
    }
    println!("reuse: {:?}/solve", t0.elapsed() / 2000);
    let t0 = std::time::Instant::now();
    for _ in 0..2000 {
        let s = engine::solve(&p);
        std::hint::black_box(&s);
    }
    println!("fresh: {:?}/solve", t0.elapsed() / 2000);
}
