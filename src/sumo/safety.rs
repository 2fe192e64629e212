//! The co-simulation's perception and safety model, in road coordinates of the EV's path
//! (pure functions, no SUMO call): which persons are hazards, and the distances between the
//! EV's body and a person's disc.
//!
//! **Hazards.** A person is a hazard for the EV if, over the next grid step, its influence
//! region (eq. 4: the segment from where it is to where it will be, widened by its own radius)
//! reaches the EV's *swept corridor*: the band of the EV's body width along the lanes the EV
//! will drive, from its rear bumper on ([`Corridor::reaches`]). A person standing or walking
//! on a walking area or sidewalk whose next edge is a crossing that SUMO puts in conflict with
//! one of the EV's lanes is a hazard too, unless that crossing is red (its own link, whichever
//! end the person waits at) and its signal does not switch within the step ([`Kerb`]): it may
//! step out within the step; so is every person on such a crossing. A person on a crossing of
//! lanes the EV will not use is a hazard only if its predicted position enters the corridor.
//!
//! **Distances.** The EV's body is the rectangle of its length and width behind its front
//! bumper (SUMO's position); a person is a disc of its own width. A move of `m` metres is
//! judged by the gap between the rectangle the body sweeps, `s ∈ [s_front − L, s_front + m]`,
//! and the person's predicted disc ([`swept_gap`]). For the policies' states (Table 1) a
//! person is presented at its *body image* ([`body_image`]): the point whose distance from the
//! EV's front equals the gap between the body and the person's disc, so the frame functions'
//! point distances become body distances, and persons beside the body count as ahead.

use crate::geometry::RoadPoint;
use crate::record::Unavoidable;

/// The EV's body: length and half-width (m), behind its front bumper.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Body {
    /// Length (m).
    pub length: f64,
    /// Half of the width (m).
    pub half_width: f64,
}

/// Gap between the rectangle `s ∈ [s0, s1]`, `d ∈ [d − w, d + w]` and the point `p`, as a
/// vector from the rectangle to the point (zero inside).
fn rect_gap(s0: f64, s1: f64, d: f64, w: f64, p: RoadPoint) -> (f64, f64) {
    let gs = if p.s > s1 {
        p.s - s1
    } else if p.s < s0 {
        p.s - s0
    } else {
        0.0
    };
    let off = p.d - d;
    let gd = off.signum() * (off.abs() - w).max(0.0);
    (gs, gd)
}

/// The gap (m, ≥ 0) between the region the body sweeps while its front moves from `front.s`
/// to `front.s + moved` (at lateral offset `front.d`) and a disc of `radius` around `p`.
pub fn swept_gap(body: Body, front: RoadPoint, moved: f64, p: RoadPoint, radius: f64) -> f64 {
    let s1 = front.s + moved.max(0.0);
    band_gap(front.s - body.length, s1, front, body, p, radius)
}

/// The gap (m, ≥ 0) between the band `s ∈ [s0, s1]` of the body's width at `front.d` and a
/// disc of `radius` around `p`.
fn band_gap(s0: f64, s1: f64, front: RoadPoint, body: Body, p: RoadPoint, radius: f64) -> f64 {
    let (gs, gd) = rect_gap(s0, s1, front.d, body.half_width, p);
    (gs.hypot(gd) - radius).max(0.0)
}

/// The gap (m, ≥ 0) between the region only the move adds to the body, the band its front
/// sweeps from `front.s` to `front.s + moved`, and a disc of `radius` around `p`: a person
/// beside the body, whom a forward move does not bring nearer, is judged by where the front
/// goes, not by the side it already touches.
pub fn advance_gap(body: Body, front: RoadPoint, moved: f64, p: RoadPoint, radius: f64) -> f64 {
    band_gap(front.s, front.s + moved.max(0.0), front, body, p, radius)
}

/// Is `p` (with `radius`) behind the body's rear, where a forward move cannot reach it?
pub fn behind(body: Body, front: RoadPoint, p: RoadPoint, radius: f64) -> bool {
    p.s + radius < front.s - body.length
}

/// The point whose distance from the EV's front `front` is the gap between the body (at
/// rest) and the disc of `radius` around `p`, in the direction of that gap. A person beside
/// the body (its gap points sideways) is put just ahead of the front, so it counts as ahead;
/// one behind the rear stays behind.
pub fn body_image(body: Body, front: RoadPoint, p: RoadPoint, radius: f64) -> RoadPoint {
    let (gs, gd) = rect_gap(front.s - body.length, front.s, front.d, body.half_width, p);
    let n = gs.hypot(gd);
    let k = if n > 0.0 {
        (n - radius).max(0.0) / n
    } else {
        0.0
    };
    let s = if gs < 0.0 {
        front.s + gs * k
    } else {
        // Ahead or beside: strictly ahead of the front.
        front.s + (gs * k).max(1e-6)
    };
    RoadPoint {
        s,
        d: front.d + gd * k,
    }
}

/// How far inside a boundary a person must be to count as inside (m). SUMO's coordinates are
/// stored to 0.01 m (0.000001 m in `sumo/rotated`), so on a network drawn with round numbers a
/// person can sit exactly on a boundary, where rounding alone would decide; with this margin a
/// rotated or offset copy of a network decides every such tie the same way.
pub const TIE: f64 = 1e-4;

/// The band the EV's body sweeps along its path: `|d − d_ev| ≤ half_width`, from the rear
/// bumper (`s ≥ rear`) to the end of the path.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Corridor {
    /// Rear bumper's `s` (m).
    pub rear: f64,
    /// The EV's lateral offset (m).
    pub d: f64,
    /// Half of the body's width (m).
    pub half_width: f64,
    /// End of the path (m).
    pub end: f64,
}

impl Corridor {
    /// Does the disc of `radius` moving from `p` to `q` (one grid step) touch the corridor?
    pub fn reaches(&self, p: RoadPoint, q: RoadPoint, radius: f64) -> bool {
        let (a, b) = (p.d - self.d, q.d - self.d);
        // The point of the segment nearest to the corridor's centre line.
        let t = if a.signum() != b.signum() && a != b {
            a / (a - b)
        } else if a.abs() <= b.abs() {
            0.0
        } else {
            1.0
        };
        let lateral = (a + (b - a) * t).abs();
        let s = p.s + (q.s - p.s) * t;
        let s_max = p.s.max(q.s);
        lateral + TIE <= self.half_width + radius
            && s_max + radius >= self.rear + TIE
            && s - radius + TIE <= self.end
    }
}

/// What a person at the kerb of a crossing in conflict with the EV's path is doing, from the
/// crossing's own link (SUMO's link into the crossing, stored at the walking area where it
/// starts; a person at either end walks on its state).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kerb {
    /// Not about to enter such a crossing, nor on one.
    None,
    /// On such a crossing.
    OnCrossing,
    /// The crossing is red for it (link state `r`/`R`) and its signal does not switch within
    /// the step: it waits.
    Red,
    /// Any other state (green, priority, minor, a red about to switch `r+`, unknown): it may
    /// step out.
    MayEnter,
}

impl Kerb {
    /// From the link state the bridge reports ("" when the person is not at such a kerb).
    pub fn from_link_state(state: &str) -> Kerb {
        match state {
            "" => Kerb::None,
            "on" => Kerb::OnCrossing,
            "r" | "R" => Kerb::Red,
            _ => Kerb::MayEnter,
        }
    }
}

/// The hazard rule (module docs): `now` and `next` are the person's position now and one grid
/// step ahead, `radius` its disc, `kerb` what SUMO says of its next crossing.
pub fn is_hazard(
    corridor: &Corridor,
    now: RoadPoint,
    next: RoadPoint,
    radius: f64,
    kerb: Kerb,
) -> bool {
    matches!(kerb, Kerb::MayEnter | Kerb::OnCrossing) || corridor.reaches(now, next, radius)
}

/// The vehicle's rules (`goalcom sumo --vehicle-model`): the paper's Table 1 (the default), or
/// Table 1 extended by a look-ahead over the persons' velocities and by hazards at the body
/// (docs/model.md, "An extended vehicle").
#[derive(
    Clone,
    Copy,
    Debug,
    Default,
    PartialEq,
    Eq,
    serde::Serialize,
    serde::Deserialize,
    clap::ValueEnum,
)]
#[serde(rename_all = "lowercase")]
pub enum VehicleModel {
    /// Table 1 over the nearest known hazard ahead of the front.
    #[default]
    Table1,
    /// Table 1, S1 also when its move would enter a keep-clear block that a known person
    /// will come within D_min of before the body has cleared it ([`Clearing`]), and persons
    /// at the body's rear corners count as ahead ([`body_image_at`]).
    Extended,
}

/// [`body_image`] for the extended vehicle: a person beside or at the rear of the body that a
/// forward move can still reach (not [`behind`] now or one grid step on, `next`) is put ahead
/// of the front at its gap, so Table 1 sees it; only one behind the rear stays behind.
pub fn body_image_at(
    body: Body,
    front: RoadPoint,
    (p, next): (RoadPoint, RoadPoint),
    radius: f64,
) -> RoadPoint {
    let img = body_image(body, front, p, radius);
    if img.s > front.s || (behind(body, front, p, radius) && behind(body, front, next, radius)) {
        return img;
    }
    let gap = (img.s - front.s).hypot(img.d - front.d);
    RoadPoint {
        s: front.s + gap.max(1e-6),
        d: front.d,
    }
}

/// Merges keep-clear ranges (sorted by start or not) into blocks the body cannot stand
/// between: ranges whose gap is shorter than the body's length are one block.
pub fn blocks(ranges: &[(f64, f64)], length: f64) -> Vec<(f64, f64)> {
    let mut sorted = ranges.to_vec();
    sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out: Vec<(f64, f64)> = Vec::new();
    for (a, b) in sorted {
        match out.last_mut() {
            Some(last) if a - last.1 < length => last.1 = last.1.max(b),
            _ => out.push((a, b)),
        }
    }
    out
}

/// The EV's passage over a keep-clear block it is about to enter (it may not stand on one):
/// its front moves from `front` by `moved` within the coming grid step, then on at `slow`
/// metres per grid step until its rear has passed the block's end. A person *threatens* the
/// passage if, at constant velocity, at some time of it the person's predicted disc one grid
/// step on comes within `d_min` of the rectangle the body sweeps in that step, while the
/// person is on course into the body's band or at one of the block's crossings (where SUMO's
/// pedestrians wait for a vehicle on their crossing).
#[derive(Clone, Debug, PartialEq)]
pub struct Clearing {
    /// The body.
    pub body: Body,
    /// The front now.
    pub front: RoadPoint,
    /// The move of the coming grid step (m).
    pub moved: f64,
    /// The clearing speed (m per grid step, > 0).
    pub slow: f64,
    /// The block's end (`s`, m).
    pub end: f64,
    /// The block's crossings (ranges of `s`).
    pub crossings: Vec<(f64, f64)>,
    /// D_min (m).
    pub d_min: f64,
}

/// How far beyond a crossing's range of `s` a person counts as at it (m): SUMO's walking
/// areas at the kerb.
const AT_CROSSING: f64 = 1.5;

/// A person slower than this (m per grid step) stands.
const STANDING: f64 = 0.1;

/// Time resolution of [`Clearing::threatens`] (grid steps).
const DT: f64 = 0.1;

impl Clearing {
    /// The grid steps until the rear has passed the block's end, plus the judge's one-step
    /// prediction.
    pub fn horizon(&self) -> f64 {
        let left = self.end + self.body.length - (self.front.s + self.moved);
        2.0 + left.max(0.0) / self.slow
    }

    /// The front at time `t` (grid steps from now).
    fn front_at(&self, t: f64) -> f64 {
        self.front.s + self.moved * t.min(1.0) + self.slow * (t - 1.0).max(0.0)
    }

    /// Is a person at `q` with velocity `v` at one of the block's crossings (within
    /// [`AT_CROSSING`] of its range of `s`) and not walking away from it: standing (it may step
    /// out) or heading for the crossing's point on the EV's path?
    fn bound_for_crossing(&self, q: RoadPoint, v: (f64, f64)) -> bool {
        self.crossings.iter().any(|&(a, b)| {
            let (mid, d) = ((a + b) / 2.0 - q.s, self.front.d - q.d);
            let standing = v.0.hypot(v.1) < STANDING;
            q.s >= a - AT_CROSSING
                && q.s <= b + AT_CROSSING
                && (standing || mid * v.0 + d * v.1 > 0.0)
        })
    }

    /// Does a person at `p` with velocity `v` (m per grid step) and `radius` threaten it?
    pub fn threatens(&self, p: RoadPoint, v: (f64, f64), radius: f64) -> bool {
        let at = |t: f64| RoadPoint {
            s: p.s + v.0 * t,
            d: p.d + v.1 * t,
        };
        let steps = (self.horizon() / DT).ceil() as usize;
        (0..=steps).any(|k| {
            let t = k as f64 * DT;
            let f = self.front_at(t);
            let (q, q1) = (at(t), at(t + 1.0));
            let f_pt = RoadPoint {
                s: f,
                d: self.front.d,
            };
            let step = if t < 1.0 { self.moved } else { self.slow };
            let near = swept_gap(self.body, f_pt, step, q1, radius) < self.d_min
                && !behind(self.body, f_pt, q1, radius);
            let band = Corridor {
                rear: f - self.body.length,
                d: self.front.d,
                half_width: self.body.half_width,
                // (to the path's end, as the judge's: `near` bounds it)
                end: f64::INFINITY,
            };
            near && (self.bound_for_crossing(q, v) || band.reaches(q, q1, radius))
        })
    }
}

/// What the judge knows of the person of a moving EV's true violation
/// ([`classify_violation`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Violator {
    /// A sensor (a camera or the onboard sensor) saw it in the step.
    pub seen: bool,
    /// The keep-clear block the body is on at the step's start (it may not stand there).
    pub on_block: Option<usize>,
    /// The block the body last entered, and whether this person's course threatened its
    /// passage then ([`Clearing::threatens`]).
    pub entered: Option<(usize, bool)>,
}

/// The judge's class of a moving EV's true violation: [`Unavoidable::Unseen`] when no sensor
/// saw the person; [`Unavoidable::Unforeseen`] when the EV is on a block it entered while the
/// person's course did not threaten the passage; otherwise avoidable ([`Unavoidable::No`]):
/// off a block the EV could have stood (standing is safe), and on one it could have waited
/// before entering. (A standing EV's violation is SUMO's collision,
/// [`Unavoidable::StandingHit`].)
pub fn classify_violation(v: Violator) -> Unavoidable {
    match v {
        Violator { seen: false, .. } => Unavoidable::Unseen,
        Violator {
            on_block: Some(b),
            entered: Some((k, false)),
            ..
        } if b == k => Unavoidable::Unforeseen,
        _ => Unavoidable::No,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const BODY: Body = Body {
        length: 4.5,
        half_width: 0.9,
    };

    fn rp(s: f64, d: f64) -> RoadPoint {
        RoadPoint { s, d }
    }

    fn corridor(front: f64) -> Corridor {
        Corridor {
            rear: front - BODY.length,
            d: 0.0,
            half_width: BODY.half_width,
            end: 300.0,
        }
    }

    #[test]
    fn the_advance_band_leaves_out_the_side_the_body_already_touches() {
        let front = rp(100.0, 0.0);
        // A person touching the body's side 2 m behind the front: the swept body touches it,
        // the band the front sweeps over 1 m does not.
        let side = rp(98.0, 0.9 + 0.25);
        assert_eq!(swept_gap(BODY, front, 1.0, side, 0.25), 0.0);
        let gap = advance_gap(BODY, front, 1.0, side, 0.25);
        assert!((gap - (2.0f64.hypot(0.25) - 0.25)).abs() < 1e-12, "{gap}");
        // One ahead within the move is touched by both.
        let ahead = rp(100.8, 0.3);
        assert_eq!(advance_gap(BODY, front, 1.0, ahead, 0.25), 0.0);
        // One at the front corner, 0.1 m behind the front and 0.1 m off the side: 0.14 m
        // from the band's rear corner, less its radius.
        let corner = rp(99.9, 0.9 + 0.1);
        let g = advance_gap(BODY, front, 1.0, corner, 0.1);
        assert!((g - (0.1f64.hypot(0.1) - 0.1)).abs() < 1e-12, "{g}");
    }

    #[test]
    fn gaps_are_between_the_body_and_the_disc() {
        let front = rp(100.0, 0.0);
        // Ahead on the centre line: front to disc.
        assert!((swept_gap(BODY, front, 0.0, rp(103.0, 0.0), 0.25) - 2.75).abs() < 1e-12);
        // Beside the body, 0.06 m from its side (the issue's case): counted, not ignored.
        let beside = rp(98.0, 0.9 + 0.25 + 0.06);
        assert!((swept_gap(BODY, front, 0.0, beside, 0.25) - 0.06).abs() < 1e-12);
        // The kerb case of the issue: 2.2 m ahead, 1.9 m to the side.
        let kerb = rp(102.2, 1.9);
        let g = swept_gap(BODY, front, 0.0, kerb, 0.25);
        assert!((g - (2.2f64.hypot(1.0) - 0.25)).abs() < 1e-12, "{g}");
        // A move sweeps the body forward: driving 5 m past the kerb person leaves its lateral gap.
        assert!((swept_gap(BODY, front, 5.0, kerb, 0.25) - 0.75).abs() < 1e-12);
        assert!(behind(BODY, front, rp(95.0, 0.0), 0.25));
        assert!(!behind(BODY, front, rp(96.0, 0.0), 0.25));
    }

    #[test]
    fn body_images_keep_the_gap_and_put_the_side_ahead() {
        let front = rp(100.0, 0.5);
        for p in [
            rp(104.0, 0.5),
            rp(103.0, 3.0),
            rp(98.0, -2.0),
            rp(90.0, 0.0),
        ] {
            let img = body_image(BODY, front, p, 0.25);
            let point = (img.s - front.s).hypot(img.d - front.d);
            let gap = swept_gap(BODY, front, 0.0, p, 0.25);
            assert!((point - gap).abs() < 1e-5, "{p:?}: {point} vs {gap}");
        }
        assert!(body_image(BODY, front, rp(98.0, -2.0), 0.25).s > front.s);
        assert!(body_image(BODY, front, rp(90.0, 0.0), 0.25).s < front.s);
    }

    #[test]
    fn a_person_waiting_at_the_kerb_of_our_crossing_is_a_hazard_before_it_steps_out() {
        let c = corridor(100.0);
        let kerb = rp(102.2, 1.9);
        // Standing (no velocity): its influence region does not reach the corridor ...
        assert!(!c.reaches(kerb, kerb, 0.25));
        // ... but SUMO says its next edge is a crossing of the EV's lanes, not red for it.
        assert!(is_hazard(&c, kerb, kerb, 0.25, Kerb::from_link_state("m")));
        assert!(is_hazard(&c, kerb, kerb, 0.25, Kerb::from_link_state("G")));
        // Waiting at a red crossing, it is not; unless the signal switches within the step.
        assert!(!is_hazard(&c, kerb, kerb, 0.25, Kerb::from_link_state("r")));
        assert!(is_hazard(&c, kerb, kerb, 0.25, Kerb::from_link_state("r+")));
        // On the crossing it is one, wherever it stands on it.
        assert!(is_hazard(&c, kerb, kerb, 0.25, Kerb::from_link_state("on")));
        // Once it steps out, its eq. (4) region reaches the corridor on its own.
        assert!(c.reaches(rp(102.2, 1.2), rp(102.2, 0.0), 0.25));
    }

    #[test]
    fn crossings_of_other_roads_are_not_hazards_unless_they_enter_the_corridor() {
        let c = corridor(100.0);
        // On a crossing of the opposite carriageway, 13 m to the side, walking along d.
        assert!(!is_hazard(
            &c,
            rp(102.0, 13.0),
            rp(102.0, 11.8),
            0.25,
            Kerb::None
        ));
        // Walking straight at the corridor from 1.6 m out: it reaches it within the step.
        assert!(c.reaches(rp(102.0, 1.6), rp(102.0, 0.4), 0.25));
        // Behind the rear bumper: out of the corridor.
        assert!(!c.reaches(rp(90.0, 0.0), rp(90.5, 0.0), 0.25));
        // Beside the body, on it: in.
        assert!(c.reaches(rp(97.0, 1.0), rp(97.0, 1.0), 0.25));
        // Crossing the centre line between the two positions.
        assert!(c.reaches(rp(110.0, 3.0), rp(110.0, -3.0), 0.25));
    }
    #[test]
    fn the_extended_body_image_puts_a_person_at_the_rear_corner_ahead_at_its_gap() {
        let front = rp(100.0, 0.0);
        // Issue 24's seed 2, t = 193 s: 0.1 m behind the rear bumper, beside it.
        let corner = rp(95.4, 1.2);
        let paper = body_image(BODY, front, corner, 0.25);
        assert!(paper.s < front.s, "Table 1 does not see it: {paper:?}");
        let img = body_image_at(BODY, front, (corner, rp(95.4, 0.6)), 0.25);
        assert!(img.s > front.s, "{img:?}");
        let gap = swept_gap(BODY, front, 0.0, corner, 0.25);
        assert!(((img.s - front.s) - gap).abs() < 1e-6, "{img:?} vs {gap}");
        // Beside or ahead: as the paper's image.
        let ahead = rp(104.0, 1.0);
        assert_eq!(
            body_image_at(BODY, front, (ahead, ahead), 0.25),
            body_image(BODY, front, ahead, 0.25)
        );
        // Behind the rear, now and one step on: it stays behind.
        let back = rp(90.0, 0.0);
        assert!(body_image_at(BODY, front, (back, rp(90.5, 0.0)), 0.25).s < front.s);
        // Behind now but within reach one step on: ahead.
        assert!(body_image_at(BODY, front, (back, rp(95.4, 0.0)), 0.25).s > front.s);
    }

    #[test]
    fn keep_clear_ranges_closer_than_the_body_are_one_block() {
        let b = blocks(
            &[(120.0, 124.0), (88.0, 92.0), (92.0, 94.0), (98.0, 99.0)],
            4.5,
        );
        assert_eq!(b, vec![(88.0, 99.0), (120.0, 124.0)]);
        assert!(blocks(&[], 4.5).is_empty());
    }

    /// The zebra at 90 m ([88, 92]), the EV's front at 87 m about to move fast onto it.
    fn zebra(moved: f64) -> Clearing {
        Clearing {
            body: BODY,
            front: rp(87.0, 0.0),
            moved,
            slow: 1.0,
            end: 92.0,
            crossings: vec![(88.0, 92.0)],
            d_min: 3.0,
        }
    }

    #[test]
    fn a_person_walking_up_to_the_crossing_threatens_the_passage() {
        let c = zebra(5.0);
        // Rear past 92 at the slow speed: 4.5 m after the move, plus the move and the
        // judge's one-step prediction.
        assert!((c.horizon() - 6.5).abs() < 1e-12);
        // Issue 24's t = 109 s: zebra090_ns.12, 2 m east of the crossing on the sidewalk,
        // walking west to it at 0.66 m/s.
        assert!(c.threatens(rp(94.0, 1.9), (-0.66, 0.0), 0.25));
        // Standing at the kerb: it may step out.
        assert!(c.threatens(rp(91.0, 1.9), (0.0, 0.0), 0.25));
        // Walking away from the crossing, having crossed: no threat.
        assert!(!c.threatens(rp(93.0, -1.9), (0.8, 0.0), 0.25));
        // Far up the sidewalk: it cannot arrive before the body has cleared.
        assert!(!c.threatens(rp(110.0, 1.9), (-0.66, 0.0), 0.25));
        // A jaywalker 20 m on, walking into the corridor: it reaches the body's band, but
        // beyond D_min of where the body is while clearing.
        assert!(!c.threatens(rp(110.0, 3.0), (0.0, -1.0), 0.25));
        // One walking into the corridor right ahead of the body: a threat.
        assert!(c.threatens(rp(97.0, 3.0), (0.0, -1.0), 0.25));
    }

    #[test]
    fn violations_are_unavoidable_only_when_unseen_or_unforeseen_on_the_block_entered() {
        let v = |seen, on_block, entered| {
            classify_violation(Violator {
                seen,
                on_block,
                entered,
            })
        };
        assert_eq!(v(false, None, None), Unavoidable::Unseen);
        assert_eq!(v(false, Some(1), Some((1, true))), Unavoidable::Unseen);
        // Off a block the EV could have stood.
        assert_eq!(v(true, None, Some((1, false))), Unavoidable::No);
        // On the block it entered: unforeseen unless the person threatened the passage then.
        assert_eq!(v(true, Some(1), Some((1, false))), Unavoidable::Unforeseen);
        assert_eq!(v(true, Some(1), Some((1, true))), Unavoidable::No);
        // On a block whose entry was not noted (another one's was): avoidable.
        assert_eq!(v(true, Some(2), Some((1, false))), Unavoidable::No);
        assert_eq!(v(true, Some(2), None), Unavoidable::No);
        assert_eq!(Unavoidable::Unforeseen.name(), "unforeseen");
        assert_eq!(Unavoidable::No.name(), "");
    }
}
