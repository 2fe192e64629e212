//! The City → EV channel: what happens to the city's message between the city and the vehicle.
//! It sits between [`crate::frame::city_message`] and the vehicle's state, the same way on the
//! grid ([`crate::grid::run`]) and in SUMO ([`crate::sumo::cosim`]).
//!
//! Each step the loop calls [`Channel::send`] with the city's message, then
//! [`Channel::deliver`] for what reaches the EV this step:
//!
//! 1. **Bandwidth.** With `bandwidth_bytes_per_step = N`, one transmission carries as many
//!    reports as fit in N bytes (sizes from [`crate::message::MessageConfig`]). The rest are
//!    dropped (`on_overflow = "drop"`) or queued for later steps (`"queue"`: oldest first; a
//!    newer report of an object replaces its queued one, and a queued report that grows older
//!    than `max_age_s` is dropped).
//! 2. **Loss.** Each non-empty transmission is lost whole with probability `loss`: one
//!    Bernoulli draw per transmission from the channel's own random stream (seeded from the
//!    user's seed through [`crate::seed::derive`]), so it is deterministic and leaves the
//!    pedestrian stream alone.
//! 3. **Latency.** A transmission reaches the EV `latency_s + latency_steps · step_seconds`
//!    seconds after it was sent: at the first step whose time is at least that.
//! 4. **Ageing.** A delivered report is aged by `age = now − time it was measured`: its
//!    position is extrapolated along its velocity (`s += v_s · age / step_seconds`, the same for
//!    `d`; frame velocities are metres per step), and a report older than `max_age_s` is
//!    dropped.
//!
//! The vehicle acts on the reports delivered this step (it keeps no memory of earlier ones, as
//! without a channel), unless its receiver tracks them ([`crate::receiver`]). The default config is a perfect channel: every report is delivered in
//! the step it is sent, unchanged, so runs are bit for bit those without a channel.
//!
//! Counts per step: `rx_objects` (reports delivered to the EV) and `lost_objects` (reports
//! that will never reach it: lost transmissions, overflow drops, replaced or stale reports).
//! Over a run, `tx = rx + lost + (still queued or in flight at the end)`.

use crate::error::{check_probability, Error, Result};
use crate::frame::Detection;
use crate::message::MessageConfig;
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64Mcg;
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

/// Slack (s) for comparing times computed as sums of floats.
const TIME_EPS: f64 = 1e-9;

/// What happens to the reports that do not fit the bandwidth cap.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Overflow {
    /// They are dropped (counted as lost).
    #[default]
    Drop,
    /// They wait for later steps, ageing meanwhile.
    Queue,
}

/// The channel's parameters (`[channel]` in a grid config). The default is a perfect channel.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ChannelConfig {
    /// Probability that a transmission is lost, whole (default 0).
    pub loss: f64,
    /// Delay from sending to delivery, in seconds (default 0).
    pub latency_s: f64,
    /// Further delay in steps, added to `latency_s` (default 0).
    pub latency_steps: u32,
    /// Bytes one step's transmission may carry (default: no cap). Must fit a one-object
    /// message.
    pub bandwidth_bytes_per_step: Option<u32>,
    /// What happens to reports over the cap: "drop" (default) or "queue".
    pub on_overflow: Overflow,
    /// Reports older than this many seconds when they would be used are dropped (default 2).
    pub max_age_s: f64,
}

impl Default for ChannelConfig {
    fn default() -> Self {
        ChannelConfig {
            loss: 0.0,
            latency_s: 0.0,
            latency_steps: 0,
            bandwidth_bytes_per_step: None,
            on_overflow: Overflow::Drop,
            max_age_s: 2.0,
        }
    }
}

fn bad(key: &str, problem: impl Into<String>) -> Error {
    Error::input(format!("config key {key}"), problem)
}

impl ChannelConfig {
    /// Checks every value against the message sizes; the error names the key.
    pub fn validate(&self, message: &MessageConfig) -> Result<()> {
        check_probability("config key channel.loss", self.loss)?;
        if !(self.latency_s.is_finite() && self.latency_s >= 0.0) {
            return Err(bad(
                "channel.latency_s",
                format!("{} is not a delay of 0 s or more", self.latency_s),
            ));
        }
        if !(self.max_age_s.is_finite() && self.max_age_s >= 0.0) {
            return Err(bad(
                "channel.max_age_s",
                format!("{} is not an age of 0 s or more", self.max_age_s),
            ));
        }
        if let Some(cap) = self.bandwidth_bytes_per_step {
            if cap < message.bytes(1) {
                return Err(bad(
                    "channel.bandwidth_bytes_per_step",
                    format!(
                        "{cap} bytes cannot carry even one report ({} bytes)",
                        message.bytes(1)
                    ),
                ));
            }
        }
        Ok(())
    }

    /// The delay from sending to delivery, in seconds.
    pub fn latency(&self, step_seconds: f64) -> f64 {
        self.latency_s + self.latency_steps as f64 * step_seconds
    }
}

/// A report on its way, with the time it was measured.
#[derive(Clone, Copy, Debug)]
struct Report {
    measured_s: f64,
    det: Detection,
}

/// What the channel did in one step.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct LinkStep {
    /// Reports delivered to the EV.
    pub rx_objects: u32,
    /// Reports that will never reach the EV, found this step.
    pub lost_objects: u32,
}

/// The channel's state over one run (see the module docs).
#[derive(Clone, Debug)]
pub struct Channel {
    cfg: ChannelConfig,
    step_seconds: f64,
    rng: Pcg64Mcg,
    /// Reports waiting for bandwidth (on_overflow = queue), oldest first.
    queue: VecDeque<Report>,
    /// Transmitted reports with their delivery times, in delivery order.
    flight: VecDeque<(f64, Report)>,
    lost: u32,
    /// The ages (s) of the reports the last [`Channel::deliver`] wrote, in its order.
    ages: Vec<f64>,
    /// What the last [`Channel::send`] did: reports transmitted, their bytes, and reports of
    /// its message the cap kept off the air (dropped, or left queued).
    sent: Sent,
}

/// What one [`Channel::send`] put on the air.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Sent {
    /// Reports transmitted (a lost transmission included: it took its airtime).
    pub reports: u32,
    /// Their bytes (one message: header and reports).
    pub bytes: u32,
    /// Reports of this step's message the bandwidth cap kept off the air this step.
    pub capped: u32,
}

impl Channel {
    /// A channel with `cfg` on a world of `step_seconds` per step (frame velocities are metres
    /// per step), its random stream seeded by `seed`.
    pub fn new(cfg: &ChannelConfig, step_seconds: f64, seed: u64) -> Self {
        Channel {
            cfg: cfg.clone(),
            step_seconds,
            rng: Pcg64Mcg::seed_from_u64(seed),
            queue: VecDeque::new(),
            flight: VecDeque::new(),
            lost: 0,
            ages: Vec::new(),
            sent: Sent::default(),
        }
    }

    /// Empties the channel and reseeds its random stream for a new run.
    pub fn reset(&mut self, seed: u64) {
        self.rng = Pcg64Mcg::seed_from_u64(seed);
        self.queue.clear();
        self.flight.clear();
        self.lost = 0;
        self.ages.clear();
        self.sent = Sent::default();
    }

    /// Sets the bytes one step's transmission may carry from now on (None: no cap): a fleet's
    /// city shares its cap among its vehicles' channels ([`crate::sumo::fleet`]).
    pub fn set_bandwidth(&mut self, cap: Option<u32>) {
        self.cfg.bandwidth_bytes_per_step = cap;
    }

    /// Reports in the channel not yet delivered: queued for bandwidth or in flight.
    pub fn backlog(&self) -> u32 {
        (self.queue.len() + self.flight.len()) as u32
    }

    /// What the last [`Channel::send`] put on the air.
    pub fn sent(&self) -> Sent {
        self.sent
    }

    /// How many reports one transmission may carry.
    fn capacity(&self, sizes: &MessageConfig) -> usize {
        match self.cfg.bandwidth_bytes_per_step {
            None => usize::MAX,
            Some(cap) => {
                let bits = cap as u64 * 8;
                let (h, o) = (sizes.header_bits as u64, sizes.object_bits.max(1) as u64);
                (bits.saturating_sub(h) / o) as usize
            }
        }
    }

    /// The city sends `message` at time `now_s` (seconds): bandwidth, loss and latency are
    /// applied; what survives is delivered by [`Channel::deliver`].
    pub fn send(&mut self, now_s: f64, message: &[Detection], sizes: &MessageConfig) {
        let cap = self.capacity(sizes);
        let mut batch: Vec<Report> = Vec::new();
        let capped;
        match self.cfg.on_overflow {
            Overflow::Queue if self.cfg.bandwidth_bytes_per_step.is_some() => {
                let max_age = self.cfg.max_age_s;
                // Stale queued reports, and queued reports a newer one replaces, are lost.
                let before = self.queue.len();
                self.queue
                    .retain(|r| now_s - r.measured_s <= max_age + TIME_EPS);
                self.lost += (before - self.queue.len()) as u32;
                for det in message {
                    let n = self.queue.len();
                    self.queue.retain(|r| r.det.id != det.id);
                    self.lost += (n - self.queue.len()) as u32;
                    self.queue.push_back(Report {
                        measured_s: now_s,
                        det: *det,
                    });
                }
                let k = cap.min(self.queue.len());
                batch.extend(self.queue.drain(..k));
                capped = self.queue.iter().filter(|r| r.measured_s == now_s).count();
            }
            _ => {
                let k = cap.min(message.len());
                capped = message.len() - k;
                self.lost += (message.len() - k) as u32;
                batch.extend(message[..k].iter().map(|&det| Report {
                    measured_s: now_s,
                    det,
                }));
            }
        }
        self.sent = Sent {
            reports: batch.len() as u32,
            bytes: sizes.bytes(batch.len() as u32),
            capped: capped as u32,
        };
        if batch.is_empty() {
            return;
        }
        // One draw per transmission, whatever the loss, so the stream is the same at every
        // loss level.
        let lost = self.rng.random::<f64>() < self.cfg.loss;
        if lost {
            self.lost += batch.len() as u32;
            return;
        }
        let due = now_s + self.cfg.latency(self.step_seconds);
        self.flight.extend(batch.into_iter().map(|r| (due, r)));
    }

    /// Writes into `out` (cleared first) the reports that reach the EV at `now_s`, aged, and
    /// returns the step's counts (losses since the previous call included).
    pub fn deliver(&mut self, now_s: f64, out: &mut Vec<Detection>) -> LinkStep {
        out.clear();
        self.ages.clear();
        while let Some(&(due, r)) = self.flight.front() {
            if due > now_s + TIME_EPS {
                break;
            }
            self.flight.pop_front();
            let age = now_s - r.measured_s;
            if age > self.cfg.max_age_s + TIME_EPS {
                self.lost += 1;
                continue;
            }
            out.push(aged(r.det, age, self.step_seconds));
            self.ages.push(age.max(0.0));
        }
        let step = LinkStep {
            rx_objects: out.len() as u32,
            lost_objects: self.lost,
        };
        self.lost = 0;
        step
    }

    /// The ages (seconds since they were measured) of the reports the last
    /// [`Channel::deliver`] wrote, in its order: the vehicle's age of information.
    pub fn ages(&self) -> &[f64] {
        &self.ages
    }
}

/// `det` as it is expected to be `age` seconds after it was measured: moved along its
/// velocity (metres per step of `step_seconds`). A fresh report is returned unchanged.
#[inline]
pub fn aged(det: Detection, age: f64, step_seconds: f64) -> Detection {
    if age <= 0.0 {
        return det;
    }
    let steps = age / step_seconds;
    Detection {
        s: det.s + det.v_s * steps,
        d: det.d + det.v_d * steps,
        ..det
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frame::{ObjectClass, Sensor};

    fn det(id: u64, s: f64, d: f64, v_s: f64, v_d: f64) -> Detection {
        Detection {
            id,
            class: ObjectClass::Pedestrian,
            s,
            d,
            v_s,
            v_d,
            sensor: Sensor::Camera(0),
            confidence: 1.0,
        }
    }

    fn channel(cfg: ChannelConfig) -> Channel {
        cfg.validate(&MessageConfig::default()).unwrap();
        Channel::new(&cfg, 1.0, 7)
    }

    fn bits(d: &Detection) -> [u64; 5] {
        [
            d.id,
            d.s.to_bits(),
            d.d.to_bits(),
            d.v_s.to_bits(),
            d.v_d.to_bits(),
        ]
    }

    #[test]
    fn perfect_channel_is_a_pass_through() {
        let sizes = MessageConfig::default();
        let mut ch = channel(ChannelConfig::default());
        let mut out = Vec::new();
        let mut rng = Pcg64Mcg::seed_from_u64(3);
        for step in 0..500u32 {
            let n = rng.random_range(0..6);
            let msg: Vec<Detection> = (0..n)
                .map(|i| {
                    det(
                        i,
                        rng.random::<f64>() * 250.0 - 0.0,
                        rng.random::<f64>() * 8.0 - 4.0,
                        -0.0,
                        rng.random::<f64>() - 0.5,
                    )
                })
                .collect();
            ch.send(step as f64, &msg, &sizes);
            let link = ch.deliver(step as f64, &mut out);
            assert_eq!(out.len(), msg.len());
            for (a, b) in out.iter().zip(&msg) {
                assert_eq!(bits(a), bits(b));
                assert_eq!(a, b);
            }
            assert_eq!(
                link,
                LinkStep {
                    rx_objects: n as u32,
                    lost_objects: 0
                }
            );
        }
    }

    #[test]
    fn loss_frequency_matches_the_probability() {
        let sizes = MessageConfig::default();
        for p in [0.1, 0.3, 0.5, 0.9] {
            let mut ch = channel(ChannelConfig {
                loss: p,
                ..ChannelConfig::default()
            });
            let n = 20_000;
            let mut out = Vec::new();
            let mut lost = 0u32;
            for step in 0..n {
                ch.send(step as f64, &[det(1, 10.0, 0.0, 0.0, 0.0)], &sizes);
                let link = ch.deliver(step as f64, &mut out);
                assert_eq!(link.rx_objects + link.lost_objects, 1);
                lost += link.lost_objects;
            }
            let sigma = (n as f64 * p * (1.0 - p)).sqrt();
            let dev = (lost as f64 - n as f64 * p).abs();
            assert!(dev < 5.0 * sigma, "p = {p}: {lost} of {n} lost");
        }
    }

    #[test]
    fn a_lost_message_loses_every_report_in_it() {
        let sizes = MessageConfig::default();
        let mut ch = channel(ChannelConfig {
            loss: 1.0,
            ..ChannelConfig::default()
        });
        let mut out = Vec::new();
        ch.send(
            0.0,
            &[det(1, 10.0, 0.0, 0.0, 0.0), det(2, 12.0, 0.0, 0.0, 0.0)],
            &sizes,
        );
        assert_eq!(
            ch.deliver(0.0, &mut out),
            LinkStep {
                rx_objects: 0,
                lost_objects: 2
            }
        );
        assert!(out.is_empty());
    }

    #[test]
    fn the_same_seed_loses_the_same_messages() {
        let sizes = MessageConfig::default();
        let cfg = ChannelConfig {
            loss: 0.5,
            ..ChannelConfig::default()
        };
        let run = |seed| {
            let mut ch = Channel::new(&cfg, 1.0, seed);
            let mut out = Vec::new();
            (0..200)
                .map(|t| {
                    ch.send(t as f64, &[det(1, 10.0, 0.0, 0.0, 0.0)], &sizes);
                    ch.deliver(t as f64, &mut out).rx_objects
                })
                .collect::<Vec<_>>()
        };
        assert_eq!(run(1), run(1));
        assert_ne!(run(1), run(2));
    }

    #[test]
    fn latency_delays_delivery_by_whole_steps() {
        let sizes = MessageConfig::default();
        for (latency_s, latency_steps, delay) in [(2.0, 0, 2), (0.0, 3, 3), (0.5, 1, 2)] {
            let mut ch = channel(ChannelConfig {
                latency_s,
                latency_steps,
                max_age_s: 10.0,
                ..ChannelConfig::default()
            });
            let mut out = Vec::new();
            let mut got = Vec::new();
            for step in 0..8u32 {
                let msg = if step == 1 {
                    vec![det(5, 20.0, 0.0, 0.0, 0.0)]
                } else {
                    vec![]
                };
                ch.send(step as f64, &msg, &sizes);
                if ch.deliver(step as f64, &mut out).rx_objects > 0 {
                    got.push(step);
                }
            }
            assert_eq!(
                got,
                vec![1 + delay],
                "{latency_s} s + {latency_steps} steps"
            );
        }
    }

    #[test]
    fn ageing_extrapolates_and_drops_stale_reports() {
        let sizes = MessageConfig::default();
        // Steps of 0.5 s: velocities are metres per step, so 1 s of age is two steps' motion.
        let cfg = ChannelConfig {
            latency_s: 1.0,
            max_age_s: 1.5,
            ..ChannelConfig::default()
        };
        let mut ch = Channel::new(&cfg, 0.5, 1);
        let mut out = Vec::new();
        ch.send(0.0, &[det(1, 30.0, 3.0, 0.25, -0.5)], &sizes);
        ch.deliver(0.0, &mut out);
        assert!(out.is_empty());
        ch.deliver(1.0, &mut out);
        assert_eq!(out, vec![det(1, 30.5, 2.0, 0.25, -0.5)]);
        // Latency beyond the age bound: delivered too late, dropped and counted.
        let cfg = ChannelConfig {
            latency_s: 2.0,
            max_age_s: 1.5,
            ..ChannelConfig::default()
        };
        let mut ch = Channel::new(&cfg, 1.0, 1);
        ch.send(0.0, &[det(1, 30.0, 3.0, 0.0, -0.5)], &sizes);
        assert_eq!(ch.deliver(1.0, &mut out).rx_objects, 0);
        let link = ch.deliver(2.0, &mut out);
        assert_eq!((link.rx_objects, link.lost_objects), (0, 1));
        assert_eq!(
            aged(det(1, 1.0, 2.0, 3.0, 4.0), 0.0, 1.0),
            det(1, 1.0, 2.0, 3.0, 4.0)
        );
    }

    #[test]
    fn bandwidth_cap_drops_what_does_not_fit() {
        let sizes = MessageConfig::default();
        // 2 reports = (241 + 310) / 8 → 69 bytes; 3 = 88 bytes.
        let mut ch = channel(ChannelConfig {
            bandwidth_bytes_per_step: Some(80),
            ..ChannelConfig::default()
        });
        let msg: Vec<Detection> = (0..5)
            .map(|i| det(i, 10.0 + i as f64, 0.0, 0.0, 0.0))
            .collect();
        let mut out = Vec::new();
        ch.send(0.0, &msg, &sizes);
        let link = ch.deliver(0.0, &mut out);
        assert_eq!((link.rx_objects, link.lost_objects), (2, 3));
        assert_eq!(out, msg[..2].to_vec());
        ch.send(1.0, &[], &sizes);
        assert_eq!(ch.deliver(1.0, &mut out).rx_objects, 0);
    }

    #[test]
    fn bandwidth_cap_queues_what_does_not_fit() {
        let sizes = MessageConfig::default();
        let mut ch = channel(ChannelConfig {
            bandwidth_bytes_per_step: Some(80),
            on_overflow: Overflow::Queue,
            max_age_s: 10.0,
            ..ChannelConfig::default()
        });
        let msg: Vec<Detection> = (0..5).map(|i| det(i, 10.0, 0.0, 0.0, 1.0)).collect();
        let mut out = Vec::new();
        ch.send(0.0, &msg, &sizes);
        let link = ch.deliver(0.0, &mut out);
        assert_eq!((link.rx_objects, link.lost_objects), (2, 0));
        ch.send(1.0, &[], &sizes);
        ch.deliver(1.0, &mut out);
        // Objects 2 and 3, queued one step: aged by 1 s (d moved by 1 m).
        assert_eq!(out.iter().map(|d| d.id).collect::<Vec<_>>(), vec![2, 3]);
        assert!(out.iter().all(|d| d.d == 1.0));
        // A newer report of object 4 replaces its queued one (counted lost).
        ch.send(2.0, &[det(4, 11.0, 0.0, 0.0, 1.0)], &sizes);
        let link = ch.deliver(2.0, &mut out);
        assert_eq!((link.rx_objects, link.lost_objects), (1, 1));
        assert_eq!(out, vec![det(4, 11.0, 0.0, 0.0, 1.0)]);
        // Queued reports that grow stale are dropped before they are sent.
        let mut ch = channel(ChannelConfig {
            bandwidth_bytes_per_step: Some(50),
            on_overflow: Overflow::Queue,
            max_age_s: 1.0,
            ..ChannelConfig::default()
        });
        ch.send(0.0, &msg, &sizes);
        assert_eq!(ch.deliver(0.0, &mut out).rx_objects, 1);
        ch.send(1.0, &[], &sizes);
        assert_eq!(ch.deliver(1.0, &mut out).rx_objects, 1);
        ch.send(2.0, &[], &sizes);
        let link = ch.deliver(2.0, &mut out);
        assert_eq!((link.rx_objects, link.lost_objects), (0, 3));
    }

    #[test]
    fn bad_values_name_their_key() {
        let sizes = MessageConfig::default();
        for (cfg, key) in [
            (
                ChannelConfig {
                    loss: f64::NAN,
                    ..ChannelConfig::default()
                },
                "channel.loss",
            ),
            (
                ChannelConfig {
                    loss: 1.5,
                    ..ChannelConfig::default()
                },
                "channel.loss",
            ),
            (
                ChannelConfig {
                    loss: -0.1,
                    ..ChannelConfig::default()
                },
                "channel.loss",
            ),
            (
                ChannelConfig {
                    latency_s: -1.0,
                    ..ChannelConfig::default()
                },
                "channel.latency_s",
            ),
            (
                ChannelConfig {
                    max_age_s: f64::INFINITY,
                    ..ChannelConfig::default()
                },
                "channel.max_age_s",
            ),
            (
                ChannelConfig {
                    bandwidth_bytes_per_step: Some(49),
                    ..ChannelConfig::default()
                },
                "channel.bandwidth_bytes_per_step",
            ),
        ] {
            let e = cfg.validate(&sizes).unwrap_err().to_string();
            assert!(e.contains(key), "{e}");
        }
        assert!(ChannelConfig::default().validate(&sizes).is_ok());
    }
}
