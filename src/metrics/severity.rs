//! How severe an encounter between the EV's body and a person is: surrogate safety measures in
//! the sense of the FHWA Surrogate Safety Assessment Model (Gettman & Head, "Surrogate Safety
//! Measures from Traffic Simulation Models", FHWA-RD-03-050, 2003; Laureshyn et al., "Review
//! of current study methods for VRU safety", InDeV D2.1, 2016, for person–vehicle encounters).
//!
//! Everything here is relative to the EV's front bumper in road coordinates: a person at
//! `r = (s − s_EV, d − d_EV)` moving at `u = v_person − v_EV` (metres and metres per step). The
//! EV's body is the rectangle `s ∈ [−length, 0]`, `d ∈ [−width/2, width/2]` ([`Body`]).
//!
//! - [`closest_approach`]: the smallest body-to-person distance while both move at constant
//!   velocity for one step (exact: the distance to a box along a straight line is piecewise the
//!   root of a quadratic). A *close pass* is a step in which it falls below a threshold (1 m).
//! - [`time_to_collision`]: SSAM's TTC, the time until the person would touch the body if both
//!   kept their velocities (constant-velocity extrapolation); None if their courses never meet;
//!   0 if the person is already inside the body. A *conflict* is an encounter with one person
//!   whose TTC falls below a threshold (SSAM's default 1.5 s); it is counted once, when it
//!   starts, however many steps it lasts.

/// The EV's body (metres): a point when both are 0.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Body {
    /// Length along the path, behind the front bumper.
    pub length: f64,
    /// Width, centred on the EV's lateral position.
    pub width: f64,
}

impl Body {
    /// The body's extent along `s` and `d`, relative to the front bumper.
    #[inline]
    fn slabs(&self) -> [(f64, f64); 2] {
        let half = self.width / 2.0;
        [(-self.length, 0.0), (-half, half)]
    }
}

/// Distance from `x` to the interval `[lo, hi]` (0 inside).
#[inline]
fn gap(x: f64, (lo, hi): (f64, f64)) -> f64 {
    if x < lo {
        lo - x
    } else if x > hi {
        x - hi
    } else {
        0.0
    }
}

/// Distance from a person at `r` (relative to the front bumper) to the body.
#[inline]
pub fn body_distance(body: &Body, r: (f64, f64)) -> f64 {
    let [s, d] = body.slabs();
    gap(r.0, s).hypot(gap(r.1, d))
}

/// The smallest body-to-person distance while the person moves from `r` by `u` (relative
/// displacement over the step, `t ∈ [0, 1]`).
pub fn closest_approach(body: &Body, r: (f64, f64), u: (f64, f64)) -> f64 {
    let slabs = body.slabs();
    let axes = [(r.0, u.0), (r.1, u.1)];
    // Where the person crosses a side of the body: the gaps are linear between these times.
    let mut times = [0.0; 6];
    let mut n = 0;
    for ((x, v), (lo, hi)) in axes.iter().zip(slabs) {
        for edge in [lo, hi] {
            if *v != 0.0 {
                let t = (edge - x) / v;
                if t > 0.0 && t < 1.0 {
                    times[n] = t;
                    n += 1;
                }
            }
        }
    }
    times[n] = 1.0;
    n += 1;
    times[..n].sort_by(f64::total_cmp);
    let at = |t: f64| body_distance(body, (r.0 + u.0 * t, r.1 + u.1 * t));
    let mut best = at(0.0);
    let mut start = 0.0;
    for &end in &times[..n] {
        // On (start, end) each gap is 0 or `c + k t`: the squared distance is a quadratic.
        let mid = (start + end) / 2.0;
        let (mut ck, mut kk) = (0.0, 0.0);
        for ((x, v), slab) in axes.iter().zip(slabs) {
            let pos = x + v * mid;
            let sign = if pos < slab.0 {
                -1.0
            } else if pos > slab.1 {
                1.0
            } else {
                continue;
            };
            let edge = if sign < 0.0 { slab.0 } else { slab.1 };
            let c = sign * (x - edge);
            let k = sign * v;
            ck += c * k;
            kk += k * k;
        }
        let t = if kk > 0.0 {
            (-ck / kk).clamp(start, end)
        } else {
            start
        };
        best = best.min(at(t)).min(at(end));
        start = end;
    }
    best
}

/// SSAM's time-to-collision in steps: the first `t ≥ 0` at which a person at `r` moving at `u`
/// (relative velocity, metres per step) is inside the body; None if never.
pub fn time_to_collision(body: &Body, r: (f64, f64), u: (f64, f64)) -> Option<f64> {
    let (mut enter, mut exit) = (0.0f64, f64::INFINITY);
    for ((x, v), (lo, hi)) in [(r.0, u.0), (r.1, u.1)].into_iter().zip(body.slabs()) {
        if v == 0.0 {
            if x < lo || x > hi {
                return None;
            }
            continue;
        }
        let (a, b) = ((lo - x) / v, (hi - x) / v);
        enter = enter.max(a.min(b));
        exit = exit.min(a.max(b));
    }
    (enter <= exit).then_some(enter)
}

#[cfg(test)]
mod tests {
    use super::*;

    const CAR: Body = Body {
        length: 5.0,
        width: 2.0,
    };

    #[test]
    fn body_distance_is_zero_inside_and_euclidean_outside() {
        assert_eq!(body_distance(&CAR, (-2.0, 0.5)), 0.0);
        assert_eq!(body_distance(&CAR, (3.0, 0.0)), 3.0);
        assert_eq!(body_distance(&CAR, (3.0, 5.0)), 5.0); // 3 ahead, 4 beside the side
        assert_eq!(body_distance(&Body::default(), (3.0, 4.0)), 5.0);
    }

    #[test]
    fn head_on_closes_at_the_sum_of_speeds() {
        // A person 10 m ahead on the centre line walking at 1 m/step towards an EV at 4 m/step.
        let (r, u) = ((10.0, 0.0), (-5.0, 0.0));
        assert_eq!(time_to_collision(&CAR, r, u), Some(2.0));
        assert_eq!(closest_approach(&CAR, r, u), 5.0); // one step: 10 − 5
        assert_eq!(closest_approach(&CAR, (4.0, 0.0), u), 0.0); // reached within the step
        assert_eq!(time_to_collision(&CAR, (-1.0, 0.0), u), Some(0.0)); // already touching
    }

    #[test]
    fn crossing_meets_the_body_only_if_the_timing_overlaps() {
        // EV at 2 m/step; a person 4 m ahead, 3 m to the left, crossing at 1 m/step.
        let u = (-2.0, -1.0);
        // Lateral contact (|d| ≤ 1) during t ∈ [2, 4]; along s the person is at 4 − 2t: within
        // [−5, 0] for t ∈ [2, 4.5]. Contact from t = 2.
        assert_eq!(time_to_collision(&CAR, (4.0, 3.0), u), Some(2.0));
        // 12 m ahead: along s in the body for t ∈ [6, 8.5], laterally only until 4: no contact.
        assert_eq!(time_to_collision(&CAR, (12.0, 3.0), u), None);
        // Over one step the crossing person passes 2 m ahead of the front corner's side: the
        // closest point is at t = 1, position (2, 2): 2 ahead, 1 beside, √5.
        let c = closest_approach(&CAR, (4.0, 3.0), u);
        assert!((c - 5f64.sqrt()).abs() < 1e-12, "{c}");
    }

    #[test]
    fn diverging_courses_have_no_ttc_and_their_closest_point_is_now() {
        // A person beside the EV walking away from it while the EV drives on.
        let (r, u) = ((-2.0, 2.0), (-3.0, 1.0));
        assert_eq!(time_to_collision(&CAR, r, u), None);
        assert_eq!(closest_approach(&CAR, r, u), 1.0);
        // Parallel, standing still beside the path: never meets, always 1.5 m from the side.
        assert_eq!(time_to_collision(&CAR, (6.0, 2.5), (-1.0, 0.0)), None);
        assert_eq!(closest_approach(&CAR, (1.0, 2.5), (-5.0, 0.0)), 1.5);
    }

    #[test]
    fn closest_approach_is_the_minimum_over_the_step() {
        // Against a brute-force sampling of the step, on random encounters.
        let mut x = 0.123_f64;
        let mut next = || {
            x = (x * 9301.0 + 49297.0) % 233280.0;
            x / 233280.0 * 20.0 - 10.0
        };
        for _ in 0..500 {
            let (r, u) = ((next(), next()), (next(), next()));
            let exact = closest_approach(&CAR, r, u);
            let sampled = (0..=10_000)
                .map(|i| {
                    let t = i as f64 / 10_000.0;
                    body_distance(&CAR, (r.0 + u.0 * t, r.1 + u.1 * t))
                })
                .fold(f64::INFINITY, f64::min);
            assert!(
                exact <= sampled + 1e-12 && sampled - exact < 1e-2,
                "{r:?} {u:?}"
            );
        }
    }
}
