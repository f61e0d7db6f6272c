//! Solve fig4d repeatedly (for a profiler): `cargo run --release --example
//! profile_solve [rigid] [summary] [COUNT]` (`summary`: the summary alone,
//! `engine::summarise_only`).
fn main() {
    let p = flexarm::presets::load_embedded("fig4d").expect("embedded preset");
    let (mut ws, mut sol) = (
        flexarm::engine::Workspace::default(),
        flexarm::engine::Solution::default(),
    );
    let p = if std::env::args().any(|a| a == "rigid") {
        let mut q = p;
        q.flex.enabled = false;
        q
    } else {
        p
    };
    // the number of solves: the first number among the arguments, else 3000
    let count = std::env::args()
        .filter_map(|a| a.parse().ok())
        .next()
        .unwrap_or(3000);
    let p = match p.check() {
        Ok(p) => p,
        Err(e) => return eprintln!("{e}"),
    };
    let summary_only = std::env::args().any(|a| a == "summary");
    for _ in 0..count {
        let done = match summary_only {
            true => flexarm::engine::summarise_only(&p, &mut ws).map(|s| sol.summary = s),
            false => flexarm::engine::solve_with(&p, &mut ws, &mut sol),
        };
        if let Err(e) = done {
            return eprintln!("{e}");
        }
    }
    println!("{}", sol.summary.max_flex_correction);
}
