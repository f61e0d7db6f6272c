use flexarm::{engine, presets};
fn md(a:&[f64],b:&[f64])->f64{a.iter().zip(b).map(|(x,y)|(x-y).abs()).fold(0.0,f64::max)}
fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let id = &args[0];
    let run = |extra: &[String]| { let mut p = presets::load_embedded(id).unwrap(); for a in &args[1..] { p.apply_assignment(a).unwrap(); } for a in extra { p.apply_assignment(a).unwrap(); } engine::solve(&p).series };
    for n in [1,2,3,4,6,8,12,16,24,32] {
        let a = run(&[format!("flex.modes={n}")]);
        let b = run(&[format!("flex.modes={n}"), "flex.method=assumed-modes".into()]);
        println!("N={n:2} rel diff {:.3e}", md(&a.tau2_flex,&b.tau2_flex)/md(&a.tau2_flex,&a.tau2_rigid));
    }
}
