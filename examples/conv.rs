use flexarm::{engine, presets};
fn md(a:&[f64],b:&[f64])->f64{a.iter().zip(b).map(|(x,y)|(x-y).abs()).fold(0.0,f64::max)}
fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    for id in presets::names() {
        let run = |extra: &[&str]| { let mut p = presets::load_embedded(id).unwrap(); for a in &args { p.apply_assignment(a).unwrap(); } for a in extra { p.apply_assignment(a).unwrap(); } engine::solve(&p).series };
        let s3 = run(&[]); let s24 = run(&["flex.modes=24"]);
        let c1 = md(&s24.tau1_flex,&s24.tau1_rigid); let c2 = md(&s24.tau2_flex,&s24.tau2_rigid);
        println!("{id:16} corr1 {c1:.4e} corr2 {c2:.4e}  rel1 {:.3e} rel2 {:.3e} relmax {:.3e}", md(&s3.tau1_flex,&s24.tau1_flex)/c1, md(&s3.tau2_flex,&s24.tau2_flex)/c2, md(&s3.tau1_flex,&s24.tau1_flex).max(md(&s3.tau2_flex,&s24.tau2_flex))/c1.max(c2));
    }
}
