//! Free-space reports ("road clear until s"): a city that sees nobody ahead can tell the EV so,
//! and the Table 1 vehicle, which otherwise stays slow with nobody reported, drives fast
//! through the covered stretch, at the cost of the reports' bytes.

use goalcom::grid::config::GridConfig;
use goalcom::metrics::{aggregate, PolicyKind};
use goalcom::protocol::{evaluate, Density};

#[test]
fn free_space_reports_speed_up_the_table1_vehicle_on_a_sparse_road() {
    let seeds: Vec<u64> = (1..=5).collect();
    let mut results = Vec::new();
    for on in [false, true] {
        let mut cfg = GridConfig::default();
        cfg.city.free_space_reports = on;
        let dir = tempfile::tempdir().unwrap();
        let rows = evaluate(
            &cfg,
            None,
            &[PolicyKind::Optimal],
            &[Density {
                p_enter: 0.05,
                p_exit: None,
            }],
            &seeds,
            dir.path(),
        )
        .unwrap();
        assert!(
            rows.iter().all(|r| r.arrived),
            "free space {on}: an EV did not arrive"
        );
        assert_eq!(rows.iter().map(|r| r.observed_violations).sum::<u32>(), 0);
        let reports: u64 = rows.iter().filter_map(|r| r.free_space_reports).sum();
        assert_eq!(reports > 0, on, "free-space reports sent: {reports}");
        let bytes: u64 = rows.iter().map(|r| r.tx_bytes).sum();
        let travel = aggregate(&rows)[0].travel_time.unwrap();
        results.push((travel, bytes));
    }
    let ((t_off, b_off), (t_on, b_on)) = (results[0], results[1]);
    assert!(
        t_on < 0.9 * t_off,
        "travel time {t_on} with free space vs {t_off} without"
    );
    assert!(
        b_on > b_off,
        "bytes {b_on} with free space vs {b_off} without"
    );
}
