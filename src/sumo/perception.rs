//! What a sensor can see, as pure geometry in SUMO's world coordinates (metres; angles in
//! degrees, SUMO's convention: 0 = north, clockwise):
//!
//! - [`Sector`]: a camera's field of view, a disc sector of `fov` degrees centred on
//!   `heading` (a full disc when `fov` is 360, the default);
//! - [`Footprint`]: a vehicle's body as SUMO places it (position = the centre of the front
//!   bumper, heading `angle`, `length` back from it, `width` across);
//! - [`occluder`]: the first footprint the line of sight from a sensor to a point passes
//!   through (a person behind a car is not seen).

/// How the co-simulation's sensors see (flags of `goalcom sumo`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Perception {
    /// Vehicles other than the EV hide the persons behind them from the cameras and from the
    /// EV's onboard sensor (default on; it changes nothing where there is no other traffic).
    pub occlusion: bool,
    /// Every sensor's detection model (default: perfect).
    pub detector: Detector,
}

impl Default for Perception {
    fn default() -> Self {
        Perception {
            occlusion: true,
            detector: Detector::default(),
        }
    }
}

/// An imperfect sensor: it detects an object in its view with a probability falling linearly
/// from `p_near` at 0 m to `p_far` at its range, and reports it with Gaussian noise on the
/// position (`pos_sigma`, m, on `s` and `d`) and the velocity (`vel_sigma`, m/s, on both
/// components); the detection's confidence is that probability. The draws come from the
/// run's perception stream ([`PERCEPTION_STREAM`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Detector {
    /// Detection probability at 0 m.
    pub p_near: f64,
    /// Detection probability at the sensor's range.
    pub p_far: f64,
    /// Standard deviation of the position noise (m).
    pub pos_sigma: f64,
    /// Standard deviation of the velocity noise (m/s).
    pub vel_sigma: f64,
}

/// The seed stream of the sensors' draws below a run's seed (`crate::seed::derive`).
pub const PERCEPTION_STREAM: u64 = 0x5E45;

impl Default for Detector {
    fn default() -> Self {
        Detector {
            p_near: 1.0,
            p_far: 1.0,
            pos_sigma: 0.0,
            vel_sigma: 0.0,
        }
    }
}

impl Detector {
    /// A perfect sensor draws nothing (the outputs of perfect runs never depend on the stream).
    pub fn is_perfect(&self) -> bool {
        *self == Detector::default()
    }

    /// The detection probability at `dist` m of a sensor with `range` m.
    pub fn probability(&self, dist: f64, range: f64) -> f64 {
        let t = if range > 0.0 {
            (dist / range).clamp(0.0, 1.0)
        } else {
            1.0
        };
        self.p_near + (self.p_far - self.p_near) * t
    }

    /// Checks the values (`flag` names them in the error).
    pub fn check(&self, detect_flag: &str, noise_flag: &str) -> crate::error::Result<()> {
        let p_ok = |p: f64| (0.0..=1.0).contains(&p);
        if !(p_ok(self.p_near) && p_ok(self.p_far)) {
            return Err(crate::error::Error::input(
                detect_flag,
                format!(
                    "{},{} are not two probabilities in [0, 1]",
                    self.p_near, self.p_far
                ),
            ));
        }
        let s_ok = |s: f64| s.is_finite() && s >= 0.0;
        if !(s_ok(self.pos_sigma) && s_ok(self.vel_sigma)) {
            return Err(crate::error::Error::input(
                noise_flag,
                format!(
                    "{},{} are not two standard deviations >= 0 (m, m/s)",
                    self.pos_sigma, self.vel_sigma
                ),
            ));
        }
        Ok(())
    }
}

/// A standard normal draw (Box–Muller).
pub fn gaussian(rng: &mut impl rand::Rng) -> f64 {
    let u: f64 = 1.0 - rng.random::<f64>(); // (0, 1]
    let v: f64 = rng.random();
    (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
}

/// A hazard a sensor did not detect, and why (`misses_<policy>_<seed>.csv`).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Miss {
    /// SUMO time label of the step (as the trace's `time`).
    pub time: f64,
    /// SUMO person id.
    pub person: String,
    /// `onboard`, or `camera:<POI id>`.
    pub sensor: String,
    /// Why: `occluded` (a vehicle hid it) or `not_detected` (the detection draw failed).
    pub reason: &'static str,
    /// The vehicle whose body the line of sight passes through (empty for `not_detected`).
    pub by: String,
}

/// A camera's field of view around its position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sector {
    /// Where the sector is centred (degrees, clockwise from north).
    pub heading: f64,
    /// Its opening angle (degrees, 0 < fov ≤ 360; 360 is the full disc).
    pub fov: f64,
}

impl Default for Sector {
    fn default() -> Self {
        Sector {
            heading: 0.0,
            fov: 360.0,
        }
    }
}

impl Sector {
    /// Is the point `(dx, dy)` (relative to the sensor) inside the sector's angle? The
    /// sensor's own position is.
    pub fn contains(&self, (dx, dy): (f64, f64)) -> bool {
        if self.fov >= 360.0 || (dx == 0.0 && dy == 0.0) {
            return true;
        }
        let bearing = dx.atan2(dy).to_degrees(); // clockwise from north
        let off = (bearing - self.heading + 540.0).rem_euclid(360.0) - 180.0;
        off.abs() <= self.fov / 2.0
    }
}

/// A vehicle's body in world coordinates (as the bridge reports it, one dict key per field).
#[derive(Clone, Debug, PartialEq, pyo3::FromPyObject)]
#[pyo3(from_item_all)]
pub struct Footprint {
    /// SUMO vehicle id.
    pub id: String,
    /// Centre of the front bumper (m).
    pub x: f64,
    /// Centre of the front bumper (m).
    pub y: f64,
    /// Heading (degrees, clockwise from north).
    pub angle: f64,
    /// Length (m), back from the front.
    pub length: f64,
    /// Width (m).
    pub width: f64,
}

impl Footprint {
    /// The point `(x, y)` in the body's frame: (along the heading from the front, to the left).
    fn local(&self, (x, y): (f64, f64)) -> (f64, f64) {
        let a = self.angle.to_radians();
        let (ux, uy) = (a.sin(), a.cos());
        let (rx, ry) = (x - self.x, y - self.y);
        (rx * ux + ry * uy, ux * ry - uy * rx)
    }

    /// Does the segment `a`–`b` pass through the body (its closed rectangle)?
    pub fn blocks(&self, a: (f64, f64), b: (f64, f64)) -> bool {
        let (p, q) = (self.local(a), self.local(b));
        let half = self.width / 2.0;
        // Liang–Barsky: clip t ∈ [0, 1] against -length ≤ u ≤ 0 and -half ≤ v ≤ half.
        let (du, dv) = (q.0 - p.0, q.1 - p.1);
        let mut lo: f64 = 0.0;
        let mut hi: f64 = 1.0;
        for (step, room) in [
            (-du, p.0 + self.length),
            (du, -p.0),
            (-dv, p.1 + half),
            (dv, half - p.1),
        ] {
            if step == 0.0 {
                if room < 0.0 {
                    return false;
                }
            } else {
                let t = room / step;
                if step < 0.0 {
                    lo = lo.max(t);
                } else {
                    hi = hi.min(t);
                }
            }
        }
        lo <= hi
    }
}

/// The first of `vehicles` (in order) whose body the line of sight from `sensor` to `target`
/// passes through, if any.
pub fn occluder(
    sensor: (f64, f64),
    target: (f64, f64),
    vehicles: &[Footprint],
) -> Option<&Footprint> {
    vehicles.iter().find(|v| v.blocks(sensor, target))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn car(x: f64, y: f64, angle: f64) -> Footprint {
        Footprint {
            id: "car".into(),
            x,
            y,
            angle,
            length: 4.0,
            width: 2.0,
        }
    }

    #[test]
    fn detection_falls_linearly_and_noise_is_standard() {
        let d = Detector {
            p_near: 0.9,
            p_far: 0.5,
            pos_sigma: 0.3,
            vel_sigma: 0.1,
        };
        assert!((d.probability(0.0, 30.0) - 0.9).abs() < 1e-12);
        assert!((d.probability(15.0, 30.0) - 0.7).abs() < 1e-12);
        assert!((d.probability(60.0, 30.0) - 0.5).abs() < 1e-12);
        assert!(d.check("--detect", "--noise").is_ok() && !d.is_perfect());
        assert!(Detector::default().is_perfect());
        let bad = Detector { p_far: 1.5, ..d };
        assert!(bad
            .check("--detect", "--noise")
            .unwrap_err()
            .to_string()
            .contains("--detect"));
        let bad = Detector {
            vel_sigma: -1.0,
            ..d
        };
        assert!(bad
            .check("--detect", "--noise")
            .unwrap_err()
            .to_string()
            .contains("--noise"));
        use rand::SeedableRng;
        let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(7);
        let xs: Vec<f64> = (0..20_000).map(|_| gaussian(&mut rng)).collect();
        let mean = xs.iter().sum::<f64>() / xs.len() as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / xs.len() as f64;
        // 20,000 draws: the standard error of the mean is 0.007, of the variance 0.01.
        assert!(
            mean.abs() < 0.03 && (var - 1.0).abs() < 0.05,
            "{mean} {var}"
        );
    }

    #[test]
    fn a_sector_is_its_angle_only() {
        let east = Sector {
            heading: 90.0,
            fov: 90.0,
        };
        assert!(east.contains((10.0, 0.0)));
        assert!(east.contains((10.0, 9.9)) && east.contains((10.0, -9.9)));
        assert!(!east.contains((10.0, 10.5)) && !east.contains((10.0, -10.5)));
        assert!(!east.contains((-10.0, 0.0)) && !east.contains((0.0, 10.0)));
        assert!(east.contains((0.0, 0.0)));
        // Across north: heading 350, fov 40 covers 330..10.
        let north = Sector {
            heading: 350.0,
            fov: 40.0,
        };
        assert!(north.contains((0.1, 10.0)) && north.contains((-3.0, 10.0)));
        assert!(!north.contains((3.0, 10.0)) && !north.contains((0.0, -10.0)));
        let disc = Sector::default();
        assert!([(1.0, 0.0), (-1.0, 0.0), (0.0, -1.0)]
            .iter()
            .all(|&p| disc.contains(p)));
    }

    #[test]
    fn a_car_hides_what_is_behind_it() {
        // A car heading east with its front at (10, 0): body from x = 6 to 10, y = -1..1.
        let c = car(10.0, 0.0, 90.0);
        assert!(c.blocks((0.0, 0.0), (20.0, 0.0)));
        assert!(c.blocks((8.0, -5.0), (8.0, 5.0)));
        assert!(c.blocks((0.0, -3.0), (20.0, 3.0))); // diagonal through it
        assert!(!c.blocks((0.0, 1.5), (20.0, 1.5))); // passes beside it
        assert!(!c.blocks((0.0, 0.0), (5.0, 0.0))); // ends before it
        assert!(!c.blocks((11.0, -5.0), (11.0, 5.0))); // in front of the bumper
        assert!(c.blocks((7.0, 0.5), (7.5, 0.5))); // wholly inside
                                                   // The same car heading north, front at (0, 10): body y = 6..10, x = -1..1.
        let n = car(0.0, 10.0, 0.0);
        assert!(n.blocks((0.0, 0.0), (0.0, 20.0)));
        assert!(!n.blocks((-5.0, 5.0), (5.0, 5.0)));
        assert!(n.blocks((-5.0, 7.0), (5.0, 7.0)));
        let cars = [car(100.0, 100.0, 0.0), c.clone()];
        assert_eq!(occluder((0.0, 0.0), (20.0, 0.0), &cars), Some(&cars[1]));
        assert_eq!(occluder((0.0, 5.0), (20.0, 5.0), &cars), None);
    }

    #[test]
    fn a_rotated_car_hides_the_same() {
        // Rotating the world by 30° (SUMO angles clockwise) rotates nothing of the answer.
        let rot = |(x, y): (f64, f64)| {
            let a = 30f64.to_radians();
            (x * a.cos() + y * a.sin(), -x * a.sin() + y * a.cos())
        };
        let c = car(10.0, 0.0, 90.0);
        let (fx, fy) = rot((10.0, 0.0));
        let r = car(fx, fy, 120.0);
        for (a, b) in [
            ((0.0, 0.0), (20.0, 0.0)),
            ((0.0, 1.5), (20.0, 1.5)),
            ((8.0, -5.0), (8.0, 5.0)),
            ((11.0, -5.0), (11.0, 5.0)),
            ((0.0, 0.9), (20.0, 0.9)),
        ] {
            assert_eq!(c.blocks(a, b), r.blocks(rot(a), rot(b)), "{a:?} {b:?}");
        }
    }
}
