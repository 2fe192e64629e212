//! The semantic grid environment (paper §4): one EV on a straight road with crossing
//! pedestrians, producing [`SemanticFrame`]s in road coordinates.
//!
//! Step order, for every step t (the cell road's, in 2D):
//! 1. observe: the onboard sensor sees every pedestrian with `0 < s − s_EV ≤ onboard_range`
//!    (across the carriageway); each city camera sees every pedestrian with `s` in its range;
//! 2. the city sends a subset of what it sees ahead of the EV (frame objects);
//! 3. the vehicle picks a speed from its Table 1 state over the known pedestrians (onboard ∪
//!    received), by the stand-still projected distance of [`crate::frame::standstill_distance`];
//! 4. the step is judged against the pedestrians of time t (the picture the agents acted on):
//!    a pedestrian ahead of the EV (`s_i > s_EV`) is a *violation* if its judged distance
//!    ([`crate::frame::judged_distance`]: eq. (4) with the chosen EV velocity, or the lateral
//!    gap if the EV drives past it) is below D_min. *Observed* violations count the pedestrians
//!    the EV knew of, *true* violations every pedestrian;
//! 5. the EV moves: `s' = min(s + speed, length)`;
//! 6. the pedestrians walk one step (those that pass the far kerb leave) and, with probability
//!    P_enter, one new pedestrian appears at a kerb: on a crosswalk (uniformly chosen) with
//!    probability P_xw, else at a uniform `s` on the road; it walks across at a speed from
//!    `walk_speed`. The road starts empty (paper Fig. 11);
//! 7. rewards are paid (true violations are what the collision terms punish).
//!
//! Step 4 is done by the run loop from frames ([`super::run`]); this module owns the world.
//! The pedestrian stream depends on the seed and P_enter only, never on the EV, so every policy
//! evaluated on a seed meets the same pedestrians.

use super::config::GridRoadConfig;
use crate::domain::Zone;
use crate::error::{check_probability, Result};
use crate::frame::{Detection, EgoState, ObjectClass, SemanticFrame, Sensor};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64Mcg;

/// One pedestrian on the carriageway.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pedestrian {
    /// Id, unique within a run.
    pub id: u64,
    /// Position along the road (m).
    pub s: f64,
    /// Lateral position (m), within the kerbs.
    pub d: f64,
    /// Lateral velocity (m/step).
    pub v_d: f64,
}

/// What one move did.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GridMove {
    /// Metres moved.
    pub moved: f64,
    /// The EV reached B.
    pub terminated: bool,
    /// The step cap was reached first.
    pub truncated: bool,
}

/// The road, its pedestrians and the EV.
pub struct GridEnv {
    cfg: GridRoadConfig,
    city: (f64, f64),
    half_width: f64,
    rng: Pcg64Mcg,
    p_enter: f64,
    peds: Vec<Pedestrian>,
    next_id: u64,
    /// The EV's position along the road (m).
    pub s: f64,
    /// The EV's speed of the last step (m/step).
    pub v: f64,
    /// Current step.
    pub t: u32,
}

impl GridEnv {
    /// An environment over a (validated) road config; call [`GridEnv::reset`] before use.
    pub fn new(cfg: &GridRoadConfig) -> Self {
        GridEnv {
            cfg: cfg.clone(),
            city: cfg.city_range(),
            half_width: cfg.road_width / 2.0,
            rng: Pcg64Mcg::seed_from_u64(0),
            p_enter: 0.0,
            peds: Vec::with_capacity(64),
            next_id: 0,
            s: 0.0,
            v: 0.0,
            t: 0,
        }
    }

    /// Starts a run: EV at A standing, empty road, pedestrians appearing with `p_enter`.
    pub fn reset(&mut self, p_enter: f64, seed: u64) -> Result<()> {
        check_probability("p_enter", p_enter)?;
        self.rng = Pcg64Mcg::seed_from_u64(seed);
        self.p_enter = p_enter;
        self.peds.clear();
        self.next_id = 0;
        self.s = 0.0;
        self.v = 0.0;
        self.t = 0;
        Ok(())
    }

    /// The road config.
    pub fn config(&self) -> &GridRoadConfig {
        &self.cfg
    }

    /// Half the carriageway width: the kerbs are at `d = ±half_width`.
    pub fn half_width(&self) -> f64 {
        self.half_width
    }

    /// Every pedestrian on the road now.
    pub fn pedestrians(&self) -> &[Pedestrian] {
        &self.peds
    }

    /// Where the EV is relative to the cameras' range.
    #[inline]
    pub fn zone(&self) -> Zone {
        if self.s < self.city.0 {
            Zone::Before
        } else if self.s <= self.city.1 {
            Zone::In
        } else {
            Zone::After
        }
    }

    /// The camera that sees position `s`, if any.
    #[inline]
    fn camera(&self, s: f64) -> Option<u32> {
        self.cfg
            .cameras
            .iter()
            .position(|c| c[0] <= s && s <= c[1])
            .map(|i| i as u32)
    }

    /// The EV as a frame sees it.
    #[inline]
    pub fn ego(&self) -> EgoState {
        EgoState {
            s: self.s,
            d: 0.0,
            v_s: self.v,
            v_d: 0.0,
            length: self.cfg.ev_length,
            width: self.cfg.ev_width,
        }
    }

    #[inline]
    fn detection(p: &Pedestrian, sensor: Sensor) -> Detection {
        Detection {
            id: p.id,
            class: ObjectClass::Pedestrian,
            s: p.s,
            d: p.d,
            v_s: 0.0,
            v_d: p.v_d,
            sensor,
            confidence: 1.0,
        }
    }

    /// Fills the frames of step 1: what the onboard sensor sees, what the city cameras see and
    /// the ground truth (every pedestrian; for the metrics). Buffers are reused.
    pub fn observe(
        &self,
        onboard: &mut SemanticFrame,
        city: &mut SemanticFrame,
        truth: &mut SemanticFrame,
    ) {
        let ev = self.ego();
        let time = self.t as f64 * self.cfg.step_seconds;
        for f in [&mut *onboard, &mut *city, &mut *truth] {
            f.time = time;
            f.ev = ev;
            f.objects.clear();
        }
        for p in &self.peds {
            let rel = p.s - self.s;
            if rel > 0.0 && rel <= self.cfg.onboard_range {
                onboard.objects.push(Self::detection(p, Sensor::Onboard));
            }
            if let Some(cam) = self.camera(p.s) {
                city.objects.push(Self::detection(p, Sensor::Camera(cam)));
            }
            truth.objects.push(Self::detection(p, Sensor::Truth));
        }
    }

    /// Number of pedestrians the cameras see now.
    pub fn pedestrians_in_range(&self) -> u32 {
        self.peds
            .iter()
            .filter(|p| self.city.0 <= p.s && p.s <= self.city.1)
            .count() as u32
    }

    /// Steps 5–6: moves the EV `speed` metres, then walks and spawns the pedestrians.
    pub fn step(&mut self, speed: f64) -> GridMove {
        let new_s = (self.s + speed).min(self.cfg.length);
        let moved = new_s - self.s;
        self.s = new_s;
        self.v = moved;
        let half = self.half_width;
        for p in &mut self.peds {
            p.d += p.v_d;
        }
        self.peds.retain(|p| p.d.abs() <= half);
        // Fixed draws per step, whatever the EV does: the stream depends on seed and P_enter.
        let spawn: f64 = self.rng.random();
        if spawn < self.p_enter {
            let r = &self.cfg;
            let on_crosswalk = self.rng.random::<f64>() < r.p_crosswalk;
            let s = if on_crosswalk && !r.crosswalks.is_empty() {
                r.crosswalks[self.rng.random_range(0..r.crosswalks.len())]
            } else {
                r.length * self.rng.random::<f64>()
            };
            let [lo, hi] = r.walk_speed;
            let speed = lo + (hi - lo) * self.rng.random::<f64>();
            let from_right = self.rng.random::<bool>();
            let (d, v_d) = if from_right {
                (-half, speed)
            } else {
                (half, -speed)
            };
            self.peds.push(Pedestrian {
                id: self.next_id,
                s,
                d,
                v_d,
            });
            self.next_id += 1;
        }
        self.t += 1;
        let terminated = self.s >= self.cfg.length;
        GridMove {
            moved,
            terminated,
            truncated: !terminated && self.t >= self.cfg.step_cap,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pedestrians_cross_from_kerb_to_kerb_and_leave() {
        let cfg = GridRoadConfig::default();
        let mut env = GridEnv::new(&cfg);
        env.reset(1.0, 3).unwrap();
        let mut seen_ids = std::collections::HashSet::new();
        for _ in 0..200 {
            env.step(0.0);
            for p in env.pedestrians() {
                assert!(p.d.abs() <= 3.5 && (0.5..=1.0).contains(&p.v_d.abs()));
                seen_ids.insert(p.id);
            }
        }
        // One new pedestrian per step; each stays 7 / v ≤ 14 steps.
        assert_eq!(seen_ids.len(), 200);
        assert!(env.pedestrians().len() <= 15, "{}", env.pedestrians().len());
    }

    #[test]
    fn sensors_see_what_the_docs_say() {
        let cfg = GridRoadConfig::default();
        let mut env = GridEnv::new(&cfg);
        env.reset(0.0, 1).unwrap();
        env.s = 100.0;
        env.peds = vec![
            Pedestrian {
                id: 0,
                s: 101.5,
                d: 3.0,
                v_d: -1.0,
            },
            Pedestrian {
                id: 1,
                s: 102.5,
                d: 0.0,
                v_d: -1.0,
            },
            Pedestrian {
                id: 2,
                s: 150.0,
                d: 0.0,
                v_d: 1.0,
            },
            Pedestrian {
                id: 3,
                s: 200.0,
                d: 0.0,
                v_d: 1.0,
            },
        ];
        let (mut a, mut b, mut c) = Default::default();
        env.observe(&mut a, &mut b, &mut c);
        let ids = |f: &SemanticFrame| f.objects.iter().map(|o| o.id).collect::<Vec<_>>();
        assert_eq!(ids(&a), vec![0]);
        assert_eq!(ids(&b), vec![0, 1, 2]);
        assert_eq!(b.objects[2].sensor, Sensor::Camera(1));
        assert_eq!(ids(&c), vec![0, 1, 2, 3]);
        assert_eq!(env.pedestrians_in_range(), 3);
    }
}
