//! Road coordinates along a path: arc length `s` and signed lateral offset `d` (metres, `d > 0`
//! to the left of the direction of travel), for any polyline. SUMO lane shapes become a
//! [`Polyline`] along the EV's route; every world position is then expressed in (s, d).

use crate::error::{Error, Result};

/// A point or vector in world coordinates (metres).
pub type Xy = (f64, f64);

/// A point in road coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoadPoint {
    /// Arc length along the path from its start (metres). Points before the start or past the
    /// end are extrapolated along the first or last segment, so `s` may be < 0 or > length.
    pub s: f64,
    /// Signed lateral offset (metres), positive to the left.
    pub d: f64,
}

/// A path made of straight segments.
#[derive(Clone, Debug, PartialEq)]
pub struct Polyline {
    points: Vec<Xy>,
    /// Arc length at each point.
    cumulative: Vec<f64>,
}

impl Polyline {
    /// A polyline through `points`; consecutive duplicates are dropped. `what` names the source
    /// for the error if fewer than two distinct points remain.
    pub fn new(points: impl IntoIterator<Item = Xy>, what: &str) -> Result<Polyline> {
        let mut pts: Vec<Xy> = Vec::new();
        for p in points {
            if !(p.0.is_finite() && p.1.is_finite()) {
                return Err(Error::input(
                    what,
                    format!("point ({}, {}) is not finite", p.0, p.1),
                ));
            }
            if pts.last().is_none_or(|q| dist(*q, p) > 1e-9) {
                pts.push(p);
            }
        }
        if pts.len() < 2 {
            return Err(Error::input(
                what,
                "a path needs at least two distinct points",
            ));
        }
        let mut cumulative = Vec::with_capacity(pts.len());
        let mut acc = 0.0;
        cumulative.push(0.0);
        for w in pts.windows(2) {
            acc += dist(w[0], w[1]);
            cumulative.push(acc);
        }
        Ok(Polyline {
            points: pts,
            cumulative,
        })
    }

    /// A polyline through the points of `pieces` in order (e.g. the lane shapes of a route),
    /// and each piece's arc-length range `[first point, last point]` on it.
    pub fn from_pieces(pieces: &[Vec<Xy>], what: &str) -> Result<(Polyline, Vec<(f64, f64)>)> {
        let mut ranges = Vec::with_capacity(pieces.len());
        let mut last: Option<Xy> = None;
        let mut acc = 0.0;
        for piece in pieces {
            let mut first = None;
            for &p in piece {
                if let Some(q) = last {
                    if p.0.is_finite() && p.1.is_finite() {
                        acc += dist(q, p);
                    }
                }
                first.get_or_insert(acc);
                last = Some(p);
            }
            ranges.push((first.unwrap_or(acc), acc));
        }
        let line = Polyline::new(pieces.iter().flatten().copied(), what)?;
        Ok((line, ranges))
    }

    /// Total length (metres).
    pub fn length(&self) -> f64 {
        *self.cumulative.last().expect("two points")
    }

    /// Unit direction of segment `i`.
    fn direction(&self, i: usize) -> Xy {
        let (a, b) = (self.points[i], self.points[i + 1]);
        let l = dist(a, b);
        ((b.0 - a.0) / l, (b.1 - a.1) / l)
    }

    /// Index of the segment containing arc length `s` (clamped to the ends).
    fn segment_at(&self, s: f64) -> usize {
        let n = self.points.len() - 1;
        match self.cumulative.binary_search_by(|c| c.total_cmp(&s)) {
            Ok(i) => i.min(n - 1),
            Err(i) => i.saturating_sub(1).min(n - 1),
        }
    }

    /// The world point at road coordinates (s, d).
    pub fn point_at(&self, p: RoadPoint) -> Xy {
        let i = self.segment_at(p.s);
        let (ux, uy) = self.direction(i);
        let a = self.points[i];
        let t = p.s - self.cumulative[i];
        (a.0 + ux * t - uy * p.d, a.1 + uy * t + ux * p.d)
    }

    /// Projects a world point onto the path: the nearest point on any segment gives `s`, the
    /// signed distance to it gives `d`. Beyond either end, the end segment is extended.
    pub fn project(&self, q: Xy) -> RoadPoint {
        self.project_within(q, f64::NEG_INFINITY, f64::INFINITY)
    }

    /// [`Polyline::project`] onto the segments that overlap `s ∈ [lo, hi]` only (all if none
    /// does): a moving point's projection stays near where it was, even where the path passes
    /// close to itself.
    pub fn project_within(&self, q: Xy, lo: f64, hi: f64) -> RoadPoint {
        let n = self.points.len() - 1;
        let overlaps = |i: usize| self.cumulative[i + 1] >= lo && self.cumulative[i] <= hi;
        if !(0..n).any(overlaps) {
            return self.project_within(q, f64::NEG_INFINITY, f64::INFINITY);
        }
        let mut best = (f64::INFINITY, RoadPoint { s: 0.0, d: 0.0 });
        for i in (0..n).filter(|&i| overlaps(i)) {
            let a = self.points[i];
            let (ux, uy) = self.direction(i);
            let len = self.cumulative[i + 1] - self.cumulative[i];
            let (rx, ry) = (q.0 - a.0, q.1 - a.1);
            let along = rx * ux + ry * uy;
            let lo = if i == 0 { f64::NEG_INFINITY } else { 0.0 };
            let hi = if i == n - 1 { f64::INFINITY } else { len };
            let t = along.clamp(lo, hi);
            let (px, py) = (a.0 + ux * t, a.1 + uy * t);
            let gap = dist((px, py), q);
            if gap < best.0 {
                let side = ux * ry - uy * rx; // z of u × r: > 0 when q is left of the segment
                best = (
                    gap,
                    RoadPoint {
                        s: self.cumulative[i] + t,
                        d: if t == along {
                            side
                        } else {
                            side.signum() * gap
                        },
                    },
                );
            }
        }
        best.1
    }

    /// A world velocity expressed along (v_s) and across (v_d) the path at arc length `s`.
    pub fn velocity_at(&self, s: f64, v: Xy) -> Xy {
        let (ux, uy) = self.direction(self.segment_at(s));
        (v.0 * ux + v.1 * uy, -v.0 * uy + v.1 * ux)
    }
}

fn dist(a: Xy, b: Xy) -> f64 {
    ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-9
    }

    #[test]
    fn straight_road_along_x() {
        let p = Polyline::new([(0.0, 0.0), (250.0, 0.0)], "test").unwrap();
        assert!(close(p.length(), 250.0));
        let r = p.project((90.0, 3.0));
        assert!(close(r.s, 90.0) && close(r.d, 3.0), "{r:?}");
        let r = p.project((90.0, -2.0));
        assert!(close(r.d, -2.0));
        let r = p.project((-5.0, 1.0));
        assert!(
            close(r.s, -5.0) && close(r.d, 1.0),
            "extrapolated before the start: {r:?}"
        );
        assert_eq!(p.velocity_at(10.0, (5.0, 0.0)), (5.0, 0.0));
    }

    #[test]
    fn rotation_does_not_change_road_coordinates() {
        let (c, s) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
        let rot = |(x, y): Xy| (c * x - s * y, s * x + c * y);
        let straight = Polyline::new([(0.0, 0.0), (100.0, 0.0), (250.0, 0.0)], "a").unwrap();
        let rotated =
            Polyline::new([(0.0, 0.0), (100.0, 0.0), (250.0, 0.0)].map(rot), "b").unwrap();
        for q in [(10.0, 2.0), (150.0, -4.0), (249.0, 0.5)] {
            let a = straight.project(q);
            let b = rotated.project(rot(q));
            assert!(close(a.s, b.s) && close(a.d, b.d), "{a:?} vs {b:?}");
            let back = rotated.point_at(b);
            assert!(close(back.0, rot(q).0) && close(back.1, rot(q).1));
            let v = rotated.velocity_at(b.s, rot((0.0, 1.0)));
            assert!(close(v.0, 0.0) && close(v.1, 1.0), "{v:?}");
        }
    }

    #[test]
    fn bends_keep_arc_length() {
        let p = Polyline::new([(0.0, 0.0), (10.0, 0.0), (10.0, 10.0)], "L").unwrap();
        assert!(close(p.length(), 20.0));
        let r = p.project((11.0, 5.0));
        assert!(close(r.s, 15.0) && close(r.d, -1.0), "{r:?}");
        let q = p.point_at(RoadPoint { s: 15.0, d: -1.0 });
        assert!(close(q.0, 11.0) && close(q.1, 5.0));
    }

    #[test]
    fn pieces_keep_their_ranges_and_windows_keep_projections_local() {
        let (p, r) = Polyline::from_pieces(
            &[
                vec![(0.0, 0.0), (10.0, 0.0)],
                vec![(10.0, 0.0), (10.0, 1.0)],
                vec![(10.0, 3.0), (0.0, 3.0)],
            ],
            "U",
        )
        .unwrap();
        assert!(close(p.length(), 23.0));
        assert_eq!(r, vec![(0.0, 10.0), (10.0, 11.0), (13.0, 23.0)]);
        // (2, 1.4) is nearer the first leg than the return leg only by 0.2 m.
        assert!(close(p.project((2.0, 1.4)).s, 2.0));
        assert!(close(p.project_within((2.0, 1.4), 15.0, 23.0).s, 21.0));
    }

    #[test]
    fn degenerate_paths_are_errors() {
        assert!(Polyline::new([(1.0, 1.0), (1.0, 1.0)], "route").is_err());
        assert!(Polyline::new([(0.0, 0.0), (f64::NAN, 1.0)], "route").is_err());
    }
}
