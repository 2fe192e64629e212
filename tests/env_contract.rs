//! One step contract for every learning world, through the crate's own [`World`] trait and
//! pipeline: arrival terminates and the step cap truncates (never both), positions never leave
//! the road or move backwards, the grid's frames are in road coordinates with no object off the
//! road, and determinism (same seed, same trace; another seed, another trace).

use goalcom::agent::learning::{Policy, TablePolicy};
use goalcom::domain::CityAction;
use goalcom::frame::Sensor;
use goalcom::grid::config::GridConfig;
use goalcom::pipeline::{run_episode, StepRecord, Totals};
use goalcom::protocol::{Density, Learnable, Resettable, RunSeeds};
use goalcom::road::config::LineConfig;

/// A vehicle that cycles through a fixed pattern of action indices.
struct Pattern(Vec<usize>, usize);

impl Policy for Pattern {
    fn act(&mut self, _state: usize) -> usize {
        self.1 += 1;
        self.0[(self.1 - 1) % self.0.len()]
    }
}

/// Drives world `C` with `pattern` and a silent city; `check` sees every step's world.
fn drive<C: Learnable>(
    cfg: &C,
    density: Density,
    seed: u64,
    pattern: &[usize],
    mut check: impl FnMut(&StepRecord, &C::World),
) -> (Vec<StepRecord>, Totals) {
    let mut world = cfg.world(true);
    let seeds = RunSeeds {
        world: seed,
        channel: seed,
    };
    world.reset(density, seeds).unwrap();
    let rules = cfg.rules();
    let mut city = TablePolicy(vec![CityAction::None.index(); rules.city_states.len()]);
    let mut vehicle = Pattern(pattern.to_vec(), 0);
    let mut trace = Vec::new();
    let totals = run_episode(&mut world, &rules, &mut city, &mut vehicle, |r, w| {
        check(r, w);
        trace.push(*r)
    })
    .unwrap();
    (trace, totals)
}

fn line(step_cap: u32) -> LineConfig {
    let mut c = LineConfig::default();
    c.road.cells = 300;
    c.road.city_first = 60;
    c.road.city_last = 180;
    c.road.step_cap = step_cap;
    c
}

fn grid(step_cap: u32) -> GridConfig {
    let mut c = GridConfig::default();
    c.road.step_cap = step_cap;
    c
}

const LINE: Density = Density {
    p_enter: 0.3,
    p_exit: Some(0.5),
};
const GRID: Density = Density {
    p_enter: 0.45,
    p_exit: None,
};

/// The end of a run: where the EV got to, and how the run ended.
fn ending(trace: &[StepRecord], t: &Totals) -> (f64, bool, bool) {
    let last = trace.last().unwrap();
    assert!(
        !(t.arrived && t.truncated),
        "terminated and truncated at once"
    );
    assert_eq!(t.steps as usize, trace.len());
    (last.position + last.speed, t.arrived, t.truncated)
}

#[test]
fn arrival_terminates_and_the_step_cap_truncates() {
    let (tr, t) = drive(&line(10_000), LINE, 1, &[2, 1, 0], |_, _| {});
    assert_eq!(ending(&tr, &t), (299.0, true, false), "line");
    let (tr, t) = drive(&grid(10_000), GRID, 1, &[2, 1, 0], |_, _| {});
    let length = grid(1).road.length;
    assert_eq!(ending(&tr, &t), (length, true, false), "grid");
    let (tr, t) = drive(&line(7), LINE, 1, &[1], |_, _| {});
    assert_eq!(ending(&tr, &t), (7.0, false, true), "line");
    let (tr, t) = drive(&grid(7), GRID, 1, &[1], |_, _| {});
    assert_eq!(ending(&tr, &t), (7.0, false, true), "grid");
}

/// Positions never move backwards and stay on the road.
fn on_the_road(trace: &[StepRecord], length: f64, name: &str) {
    let mut last = 0.0;
    for r in trace {
        assert!(r.position >= last, "{name}: the EV moved backwards");
        assert!((0.0..=length).contains(&(r.position + r.speed)), "{name}");
        last = r.position;
    }
}

#[test]
fn positions_and_frames_stay_on_the_road() {
    for seed in 1..=5 {
        let (tr, _) = drive(&line(10_000), LINE, seed, &[0, 1, 2, 1], |_, _| {});
        on_the_road(&tr, 299.0, "line");
        let cfg = grid(10_000);
        let length = cfg.road.length;
        let (onboard, (a, b)) = (cfg.road.onboard_range, cfg.road.city_range());
        let mut objects = 0;
        let (tr, _) = drive(&cfg, GRID, seed, &[0, 1, 2, 1], |r, w| {
            let (f, half) = (&w.frames, w.env.half_width());
            assert_eq!(f.onboard.ev.s, r.position);
            for o in f
                .onboard
                .objects
                .iter()
                .chain(&f.city.objects)
                .chain(&f.truth.objects)
            {
                objects += 1;
                assert!(
                    (0.0..=length).contains(&o.s) && o.d.abs() <= half,
                    "grid: object at ({}, {}) is off the road",
                    o.s,
                    o.d
                );
                match o.sensor {
                    Sensor::Onboard => assert!(o.s > r.position && o.s - r.position <= onboard),
                    Sensor::Camera(_) => assert!((a..=b).contains(&o.s), "camera sees {}", o.s),
                    _ => {}
                }
            }
        });
        on_the_road(&tr, length, "grid");
        assert!(objects > 0, "seed {seed}: no pedestrian was checked");
    }
}

#[test]
fn same_seed_same_trace() {
    let pattern = [1, 2, 0];
    let run_line = |seed| drive(&line(10_000), LINE, seed, &pattern, |_, _| {}).0;
    assert_eq!(run_line(42), run_line(42), "line");
    assert_ne!(
        run_line(42),
        run_line(43),
        "line: seeds 42 and 43 give the same trace"
    );
    let run_grid = |seed| drive(&grid(10_000), GRID, seed, &pattern, |_, _| {}).0;
    assert_eq!(run_grid(42), run_grid(42), "grid");
    assert_ne!(
        run_grid(42),
        run_grid(43),
        "grid: seeds 42 and 43 give the same trace"
    );
}
