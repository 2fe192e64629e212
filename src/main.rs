fn main() {
    let mut cfg = goalcom::road::config::LineConfig::default();
    if let Ok(v) = std::env::var("IQ") { cfg.learning.initial_q = v.parse().unwrap(); }
    if let Ok(v) = std::env::var("CAP") { cfg.road.step_cap = v.parse().unwrap(); }
    if let Ok(v) = std::env::var("OUT") { cfg.city.may_send_outside_range = v == "1"; }
    if let Ok(v) = std::env::var("G") { cfg.learning.discount = v.parse().unwrap(); }
    let seed: u64 = std::env::args().nth(1).map(|s| s.parse().unwrap()).unwrap_or(1);
    let t0 = std::time::Instant::now();
    let tr = goalcom::road::train::train(&cfg, seed).unwrap();
    let dt = t0.elapsed().as_secs_f64();
    println!("steps {} in {:.2}s = {:.1} M/s", tr.steps, dt, tr.steps as f64 / dt / 1e6);
    println!("vehicle greedy {:?}", tr.vehicle.greedy_table());
    println!("vehicle q {:?}", tr.vehicle.q);
    let names = goalcom::agent::city::CityStates::new(vec![1.0,2.0,5.0]).names();
    let g = tr.city.greedy_table();
    for (i,n) in names.iter().enumerate() { println!("{n}: {} q={:?} visits={:?}", g.0[i], &tr.city.q[i*3..i*3+3], &tr.city.visits[i*3..i*3+3]); }
    println!("truncated {}", tr.rows.iter().filter(|r| r.truncated).count());
}
