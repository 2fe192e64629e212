//! Invariants of the pedestrian samplers and of the cell road, for arbitrary inputs.

use goalcom::road::cells::{CellField, LazyCells};
use goalcom::road::chain::{Chain, Initial};
use goalcom::road::config::RoadConfig;
use goalcom::road::env::LineEnv;
use proptest::prelude::*;
use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Looking twice at the same cell at the same time gives the same answer.
    #[test]
    fn a_look_does_not_change_the_world(pe in 0.0f64..=1.0, px in 0.0f64..=1.0, seed: u64, times in prop::collection::vec(0u32..50, 1..40)) {
        let chain = Chain::new(pe, px, Initial::Stationary).unwrap();
        let mut rng = Pcg64Mcg::seed_from_u64(seed);
        let mut f = LazyCells::new();
        f.reset(chain, 8, &mut rng);
        let mut t = 0;
        for dt in times {
            t += dt;
            let c = t % 8;
            let a = f.occupied(c, t, &mut rng);
            prop_assert_eq!(a, f.occupied(c, t, &mut rng));
        }
    }

    /// With P_enter = 0 an empty road stays empty; with P_exit = 0 a pedestrian never leaves.
    #[test]
    fn absorbing_states_absorb(p in 0.0f64..=1.0, seed: u64, gaps in prop::collection::vec(1u32..1000, 1..30)) {
        let mut rng = Pcg64Mcg::seed_from_u64(seed);
        let mut f = LazyCells::new();
        f.reset(Chain::new(0.0, p, Initial::Empty).unwrap(), 1, &mut rng);
        let mut t = 0;
        for &g in &gaps { t += g; prop_assert!(!f.occupied(0, t, &mut rng)); }
        let mut f = LazyCells::new();
        f.reset(Chain::new(p.max(1e-3), 0.0, Initial::Empty).unwrap(), 1, &mut rng);
        let mut t = 0;
        let mut was = false;
        for &g in &gaps {
            t += g;
            let now = f.occupied(0, t, &mut rng);
            prop_assert!(now || !was, "a pedestrian left with P_exit = 0");
            was = now;
        }
    }

    /// The EV never leaves the road and never moves backwards, whatever it is told to do.
    #[test]
    fn the_ev_stays_on_the_road(pe in 0.0f64..=0.5, px in 0.0f64..=0.5, seed: u64, speeds in prop::collection::vec(0u32..7, 1..400)) {
        let cfg = RoadConfig { cells: 100, city_first: 20, city_last: 70, ..RoadConfig::default() };
        let mut env = LineEnv::new(&cfg, LazyCells::new());
        env.reset(pe, px, seed).unwrap();
        for v in speeds {
            let before = env.pos;
            let out = env.step(v, None, true);
            prop_assert!(env.pos >= before && env.pos < cfg.cells);
            prop_assert_eq!(out.moved, env.pos - before);
            if out.terminated { break; }
        }
    }
}
