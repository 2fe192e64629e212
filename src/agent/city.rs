//! The city's states and transmit actions.
//!
//! State = where the EV is relative to the city's sensors (before, in, after) × a bucket of the
//! distance from the EV to the nearest pedestrian the city sees ahead of it ("none" or up to
//! each configured threshold, or beyond the last). Actions: send nothing, send the nearest
//! pedestrian ahead, or send every pedestrian seen ahead.
//!
//! The extended state (`[city] state = "stale"`, not the paper's) doubles it: each paper state
//! is `fresh` or `stale`, stale when the vehicle's picture (the city's exact model of its
//! receiver, [`crate::agent::standard::ReceiverModel`]) would, with nothing sent, give a Table 1
//! state other than the truth's, now or one check period later. Its names end in `:fresh` or `:stale`.

use crate::domain::{CityAction, Zone};

/// The city's state space for a list of distance thresholds.
#[derive(Clone, Debug)]
pub struct CityStates {
    buckets: Vec<f64>,
    /// The extended state (× fresh/stale): how far ahead (s) the picture must still be right.
    stale: Option<f64>,
}

impl CityStates {
    /// The paper's states over the given increasing thresholds.
    pub fn new(buckets: Vec<f64>) -> Self {
        CityStates {
            buckets,
            stale: None,
        }
    }

    /// The extended states (× fresh/stale) over the given thresholds, a picture being stale
    /// when it is wrong now or `ahead_s` seconds later.
    pub fn with_staleness(buckets: Vec<f64>, ahead_s: f64) -> Self {
        CityStates {
            buckets,
            stale: Some(ahead_s),
        }
    }

    /// The look-ahead (s) of the staleness in the states (None: the paper's states).
    pub fn staleness(&self) -> Option<f64> {
        self.stale
    }

    /// The paper's states per staleness (all of them without it).
    fn paper_len(&self) -> usize {
        Zone::COUNT * self.per_zone()
    }

    /// Buckets per zone: "none", one per threshold, and "beyond the last".
    pub fn per_zone(&self) -> usize {
        self.buckets.len() + 2
    }

    /// Number of states.
    pub fn len(&self) -> usize {
        self.paper_len() * (1 + self.stale.is_some() as usize)
    }

    /// Always false: there is at least one state.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The state index for a zone and the nearest seen pedestrian ahead.
    #[inline]
    pub fn index(&self, zone: Zone, nearest_seen: Option<f64>) -> usize {
        let bucket = match nearest_seen {
            None => 0,
            Some(d) => 1 + self.buckets.iter().take_while(|&&b| d > b).count(),
        };
        zone.index() * self.per_zone() + bucket
    }

    /// The extended state of paper state `paper` (an [`CityStates::index`]) when the
    /// vehicle's picture is `stale`; the paper state itself without staleness.
    #[inline]
    pub fn with_stale(&self, paper: usize, stale: bool) -> usize {
        paper + (self.stale.is_some() && stale) as usize * self.paper_len()
    }

    /// The zone of a state index.
    pub fn zone_of(&self, state: usize) -> Option<Zone> {
        if state >= self.len() {
            return None;
        }
        Zone::from_index(state % self.paper_len() / self.per_zone())
    }

    /// Human-readable state names, e.g. `in:d<=5`, `in:d>5`, `before:none`.
    pub fn names(&self) -> Vec<String> {
        let fmt = |x: f64| format!("{x}");
        let mut names = Vec::with_capacity(self.len());
        for zone in Zone::ALL {
            names.push(format!("{zone}:none"));
            for b in &self.buckets {
                names.push(format!("{zone}:d<={}", fmt(*b)));
            }
            match self.buckets.last() {
                Some(last) => names.push(format!("{zone}:d>{}", fmt(*last))),
                None => names.push(format!("{zone}:d>0")),
            }
        }
        if self.stale.is_some() {
            let fresh = names.iter().map(|n| format!("{n}:fresh"));
            let stale = names.iter().map(|n| format!("{n}:stale"));
            names = fresh.chain(stale).collect();
        }
        names
    }

    /// A baseline city: `action` while the EV is in range, nothing otherwise.
    pub fn in_range_rule(&self, action: CityAction) -> Vec<usize> {
        (0..self.len())
            .map(|s| {
                if self.zone_of(s) == Some(Zone::In) {
                    action.index()
                } else {
                    CityAction::None.index()
                }
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn indices_and_names_agree() {
        let s = CityStates::new(vec![1.0, 2.0, 5.0]);
        assert_eq!(s.len(), 15);
        let names = s.names();
        assert_eq!(names[s.index(Zone::In, None)], "in:none");
        assert_eq!(names[s.index(Zone::In, Some(1.0))], "in:d<=1");
        assert_eq!(names[s.index(Zone::In, Some(2.0))], "in:d<=2");
        assert_eq!(names[s.index(Zone::In, Some(3.0))], "in:d<=5");
        assert_eq!(names[s.index(Zone::Before, Some(6.0))], "before:d>5");
        assert_eq!(names[s.index(Zone::After, Some(600.0))], "after:d>5");
        assert_eq!(s.staleness(), None);
        assert_eq!(
            s.with_stale(4, true),
            4,
            "the paper's states have no staleness"
        );
    }

    #[test]
    fn the_stale_states_double_the_papers() {
        let s = CityStates::with_staleness(vec![2.0, 4.0, 8.0], 0.1);
        assert_eq!(s.len(), 30);
        let names = s.names();
        let i = s.index(Zone::In, Some(3.0));
        assert_eq!(names[s.with_stale(i, false)], "in:d<=4:fresh");
        assert_eq!(names[s.with_stale(i, true)], "in:d<=4:stale");
        assert_eq!(s.zone_of(s.with_stale(i, true)), Some(Zone::In));
        assert_eq!(s.zone_of(30), None);
        let rule = s.in_range_rule(CityAction::Nearest);
        assert_eq!(rule[s.with_stale(i, true)], CityAction::Nearest.index());
        let before = s.index(Zone::Before, None);
        assert_eq!(rule[s.with_stale(before, true)], CityAction::None.index());
    }
}
