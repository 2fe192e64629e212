//! One step contract for every environment (the cell road and the semantic grid): reset, step,
//! terminated (arrived) vs truncated (step cap), positions never leave the road, frames in road
//! coordinates with no object off the road, and determinism (same seed, same trace).
//!
//! The cell road keeps its own fast observation (it must stay above 5 M training steps/s); the
//! adapter below turns it into a frame (EV and the nearest pedestrians it can see) for this
//! test only.

use goalcom::frame::{Detection, EgoState, ObjectClass, SemanticFrame, Sensor};
use goalcom::grid::config::GridConfig;
use goalcom::grid::env::GridEnv;
use goalcom::road::cells::LazyCells;
use goalcom::road::config::LineConfig;
use goalcom::road::env::LineEnv;

/// What every environment offers the loop.
trait Contract {
    /// Road length (last position).
    fn length(&self) -> f64;
    /// Half width of the road (0 for the cell road).
    fn half_width(&self) -> f64;
    fn reset(&mut self, seed: u64);
    /// Everything the environment reports now, as frames.
    fn frames(&mut self) -> Vec<SemanticFrame>;
    /// One step at action index `a` (0 idle, 1 slow, 2 fast): (terminated, truncated).
    fn step(&mut self, a: usize) -> (bool, bool);
}

struct Line(LineEnv<LazyCells>);
struct Grid(GridEnv);

fn ped(s: f64, sensor: Sensor) -> Detection {
    Detection {
        id: s as u64,
        class: ObjectClass::Pedestrian,
        s,
        d: 0.0,
        v_s: 0.0,
        v_d: 0.0,
        sensor,
    }
}

impl Contract for Line {
    fn length(&self) -> f64 {
        (self.0.config().cells - 1) as f64
    }
    fn half_width(&self) -> f64 {
        0.0
    }
    fn reset(&mut self, seed: u64) {
        self.0.reset(0.3, 0.5, seed).unwrap();
    }
    fn frames(&mut self) -> Vec<SemanticFrame> {
        let pos = self.0.pos as f64;
        let ev = EgoState {
            s: pos,
            ..Default::default()
        };
        let mut objects = Vec::new();
        if let Some(d) = self.0.onboard_nearest() {
            objects.push(ped(pos + d as f64, Sensor::Onboard));
        }
        if let Some(d) = self.0.city_nearest() {
            objects.push(ped(pos + d as f64, Sensor::Camera(0)));
        }
        vec![SemanticFrame {
            time: self.0.t as f64,
            ev,
            objects,
        }]
    }
    fn step(&mut self, a: usize) -> (bool, bool) {
        let o = self.0.step([0, 1, 5][a], None, true);
        (o.terminated, o.truncated)
    }
}

impl Contract for Grid {
    fn length(&self) -> f64 {
        self.0.config().length
    }
    fn half_width(&self) -> f64 {
        self.0.half_width()
    }
    fn reset(&mut self, seed: u64) {
        self.0.reset(0.45, seed).unwrap();
    }
    fn frames(&mut self) -> Vec<SemanticFrame> {
        let (mut a, mut b, mut c) = Default::default();
        self.0.observe(&mut a, &mut b, &mut c);
        vec![a, b, c]
    }
    fn step(&mut self, a: usize) -> (bool, bool) {
        let o = self.0.step([0.0, 1.0, 5.0][a]);
        (o.terminated, o.truncated)
    }
}

fn envs(step_cap: u32) -> Vec<(&'static str, Box<dyn Contract>)> {
    let mut line = LineConfig::default();
    line.road.cells = 300;
    line.road.city_first = 60;
    line.road.city_last = 180;
    line.road.step_cap = step_cap;
    let mut grid = GridConfig::default();
    grid.road.step_cap = step_cap;
    vec![
        (
            "line",
            Box::new(Line(LineEnv::new(&line.road, LazyCells::new()))),
        ),
        ("grid", Box::new(Grid(GridEnv::new(&grid.road)))),
    ]
}

/// Drives an environment with a fixed action pattern; returns the frames and how it ended.
fn drive(env: &mut dyn Contract, seed: u64, pattern: &[usize]) -> (Vec<SemanticFrame>, bool, bool) {
    env.reset(seed);
    let mut all = Vec::new();
    for i in 0.. {
        let frames = env.frames();
        all.extend(frames);
        let (term, trunc) = env.step(pattern[i % pattern.len()]);
        assert!(!(term && trunc), "terminated and truncated at once");
        if term || trunc {
            all.extend(env.frames());
            return (all, term, trunc);
        }
    }
    unreachable!()
}

#[test]
fn arrival_terminates_and_the_step_cap_truncates() {
    for (name, mut env) in envs(10_000) {
        let (frames, term, trunc) = drive(env.as_mut(), 1, &[2, 1, 0]);
        assert!(term && !trunc, "{name}");
        assert_eq!(frames.last().unwrap().ev.s, env.length(), "{name}");
    }
    for (name, mut env) in envs(7) {
        let (frames, term, trunc) = drive(env.as_mut(), 1, &[1]);
        assert!(!term && trunc, "{name}");
        assert_eq!(frames.last().unwrap().ev.s, 7.0, "{name}");
    }
}

#[test]
fn frames_are_in_road_coordinates_and_never_leave_the_road() {
    for (name, mut env) in envs(10_000) {
        for seed in 1..=5 {
            let (frames, _, _) = drive(env.as_mut(), seed, &[0, 1, 2, 1]);
            let mut last_s = 0.0;
            for f in &frames {
                assert!(f.ev.s >= last_s, "{name}: the EV moved backwards");
                assert!(
                    (0.0..=env.length()).contains(&f.ev.s),
                    "{name}: EV at {}",
                    f.ev.s
                );
                last_s = f.ev.s;
                for o in &f.objects {
                    assert!(
                        (0.0..=env.length()).contains(&o.s) && o.d.abs() <= env.half_width(),
                        "{name}: object at ({}, {}) is off the road",
                        o.s,
                        o.d
                    );
                    if o.sensor == Sensor::Onboard {
                        assert!(
                            o.s > f.ev.s && o.s - f.ev.s <= 2.0,
                            "{name}: onboard at {}",
                            o.s
                        );
                    }
                    if let Sensor::Camera(_) = o.sensor {
                        assert!((60.0..=180.0).contains(&o.s), "{name}: camera sees {}", o.s);
                    }
                }
            }
        }
    }
}

#[test]
fn same_seed_same_trace() {
    for (name, mut env) in envs(10_000) {
        let a = drive(env.as_mut(), 42, &[1, 2, 0]);
        let b = drive(env.as_mut(), 42, &[1, 2, 0]);
        assert!(a == b, "{name}: two runs with seed 42 differ");
        let c = drive(env.as_mut(), 43, &[1, 2, 0]);
        assert!(a.0 != c.0, "{name}: seeds 42 and 43 give the same trace");
    }
}
