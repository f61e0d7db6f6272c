use flexarm::{engine, presets};
fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    for id in presets::names() {
        let mut p = presets::load_embedded(id).unwrap();
        for a in &args {
            p.apply_assignment(a).unwrap();
        }
        let t0 = std::time::Instant::now();
        let s = engine::solve(&p);
        let dt = t0.elapsed();
        let m = &s.summary;
        println!("{id:16} F {:8.2}@{:.3} t1r {:7.3} t2r {:7.3} t1f {:7.3} t2f {:7.3} corr {:8.4} W/l2 {:8.4} iv {:?} f0 {:.3} {:?} chg {:?}",
            m.peak_force.value, m.peak_force.t, m.peak_tau1_rigid.value, m.peak_tau2_rigid.value, m.peak_tau1_flex.value, m.peak_tau2_flex.value,
            m.max_flex_correction, m.max_w_over_l2, m.contact_intervals.iter().map(|(a,b)| (format!("{a:.4}"), format!("{b:.4}"))).collect::<Vec<_>>(), s.series.force_n[0], dt, m.iteration_changes);
    }
}
