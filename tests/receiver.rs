//! The tracking receiver and the age of information end to end: on the grid (memoryless and
//! tracking, perfect and lossy channels) and through the real binary on real SUMO.

mod common;

use common::{ok, project, rows};
use goalcom::grid::config::GridConfig;
use goalcom::metrics::PolicyKind;
use goalcom::pipeline::Totals;
use goalcom::protocol::{pair_of, run_one, Density, Learnable, RunKey};
use goalcom::receiver::AoiStep;

/// The optimal pair's runs on seeds 1–10 at P_enter 0.45: totals and every step's AoI.
fn optimal_runs(cfg: &GridConfig) -> (Vec<Totals>, Vec<AoiStep>) {
    let rules = cfg.rules();
    let (mut vehicle, mut city) = pair_of(PolicyKind::Optimal, &rules, None, None).unwrap();
    let (mut totals, mut steps) = (Vec::new(), Vec::new());
    for seed in 1..=10 {
        let key = RunKey {
            policy: PolicyKind::Optimal,
            density: Density {
                p_enter: 0.45,
                p_exit: None,
            },
            seed,
        };
        let (t, trace) = run_one(cfg, &rules, &key, &mut vehicle, city.as_mut()).unwrap();
        steps.extend(
            trace
                .iter()
                .map(|s| s.judgement.aoi.expect("a frame world")),
        );
        totals.push(t);
    }
    (totals, steps)
}

fn fold(steps: &[AoiStep]) -> AoiStep {
    let mut all = AoiStep::default();
    steps.iter().for_each(|s| all.add(s));
    all
}

#[test]
fn a_memoryless_receiver_on_a_perfect_channel_knows_only_fresh_reports() {
    let (_, steps) = optimal_runs(&GridConfig::default());
    let all = fold(&steps);
    assert!(all.known > 100, "only {} known hazard samples", all.known);
    assert!(all.unknown > 0, "the optimal city sends only the nearest");
    assert_eq!(
        all.sum, 0.0,
        "every report is delivered in the step it is measured"
    );
    assert_eq!(all.peak(), Some(0.0));
}

#[test]
fn tracking_keeps_what_a_lossy_channel_lost_and_ages_it() {
    let lossy = || {
        let mut cfg = GridConfig::default();
        cfg.channel.loss = 0.5;
        cfg
    };
    let off = fold(&optimal_runs(&lossy()).1);
    let mut cfg = lossy();
    cfg.receiver.tracking = true;
    cfg.receiver.max_age_s = 3.0;
    let (totals, steps) = optimal_runs(&cfg);
    let on = fold(&steps);
    // Off: the vehicle knows a hazard only in a step its report arrived (age 0 here).
    assert_eq!(off.sum, 0.0);
    // On: lost steps are bridged by tracks, which age in whole grid steps up to max_age.
    let (share_off, share_on) = (off.unknown_share().unwrap(), on.unknown_share().unwrap());
    assert!(share_on < share_off, "unknown {share_on} vs {share_off}");
    assert!(on.mean().unwrap() > 0.0);
    let peak = on.peak().unwrap();
    assert!(peak > 0.0 && peak <= 3.0, "peak {peak}");
    for s in &steps {
        assert!(s.sum <= 3.0 * s.known as f64 + 1e-9, "{s:?}");
    }
    // The summary row carries them.
    let row = goalcom::metrics::SummaryRow::of_run(PolicyKind::Optimal, 1, None, &totals[0], 1.0);
    assert!(row.aoi_mean.is_some() && row.aoi_unknown.is_some());
}

#[test]
fn a_tracking_sumo_run_reports_aoi_within_the_max_age() {
    let d = tempfile::tempdir().unwrap();
    let cfg = project().join("sumo/default/dense.sumocfg");
    let out = |name: &str| d.path().join(name);
    let run = |name: &str, extra: &[&str]| {
        let o = out(name);
        let mut args = vec!["sumo", "-c", cfg.to_str().unwrap(), "--policy", "cpm"];
        args.extend(["--out", o.to_str().unwrap()]);
        args.extend(extra);
        args.extend(["--", "--step-length", "0.1"]);
        ok(d.path(), &args);
        rows(&o.join("summary.csv")).remove(0)
    };
    let off = run("off", &[]);
    let on = run("on", &["--tracking"]);
    let num = |r: &std::collections::HashMap<String, String>, k: &str| -> f64 {
        r[k].parse().unwrap_or_else(|_| panic!("{k} = {:?}", r[k]))
    };
    assert_ne!(
        off["trace"], on["trace"],
        "--tracking is part of the run's key"
    );
    for r in [&off, &on] {
        assert_eq!(r["arrived"], "true");
        let peak = num(r, "aoi_peak");
        // cpm re-sends persons every 0.5 s (5 steps of 0.1 s); the default max age is 1 s.
        assert!((0.0..=1.0 + 1e-9).contains(&peak), "peak {peak}");
    }
    // Tracks fill the steps between cpm's reports.
    assert!(
        num(&on, "aoi_unknown") < num(&off, "aoi_unknown"),
        "{} vs {}",
        on["aoi_unknown"],
        off["aoi_unknown"]
    );
}

#[test]
fn config_show_grid_lists_the_receiver_and_it_turns_tracking_on() {
    let d = tempfile::tempdir().unwrap();
    let toml = ok(d.path(), &["config", "show", "grid"]);
    assert!(toml.contains("[receiver]\ntracking = false\n"), "{toml}");
    let on = toml.replace("tracking = false", "tracking = true");
    let cfg = GridConfig::from_toml(&on, "on.toml").unwrap();
    assert!(cfg.receiver.tracking);
    assert_eq!(cfg.receiver.max_age_s, 1.0);
}
