//! Where a co-simulation's wall time goes (`goalcom bench sumo --profile`, docs/performance.md).
//!
//! Off by default, and then free: every probe is one relaxed atomic load ([`on`]) and no clock
//! is read; `bridge.py` gets no timers at all (its `Session` wraps libsumo and its own methods
//! only when [`enable`] was called before SUMO starts).
//!
//! On, the Rust side times its sections ([`section`]) exclusively (a section's time excludes
//! the sections and crossings opened inside it) and every Rust → Python call
//! (`Simulation::call` and its kin) as a crossing; the Python side times each libsumo call,
//! `simulationStep` apart, and its own sections, also exclusively. A crossing's own cost is
//! the Rust-side time of the call less the Python-side time of the method it called.

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;
use std::time::Instant;

static ON: AtomicBool = AtomicBool::new(false);

/// The Rust side's totals and its stack of open sections.
#[derive(Default)]
struct State {
    /// Per name: calls and exclusive seconds.
    totals: BTreeMap<&'static str, (u64, f64)>,
    /// The open sections' time spent in sections opened inside them.
    stack: Vec<f64>,
    /// The Python side's totals (`Session.profile_totals` in `bridge.py`), per name.
    python: BTreeMap<String, (u64, f64)>,
}

static STATE: Mutex<Option<State>> = Mutex::new(None);

/// Is profiling on?
#[inline]
pub fn on() -> bool {
    ON.load(Ordering::Relaxed)
}

/// Turns profiling on for the rest of the process (and clears what was counted).
pub fn enable() {
    *lock() = Some(State::default());
    ON.store(true, Ordering::Relaxed);
}

fn lock() -> std::sync::MutexGuard<'static, Option<State>> {
    STATE.lock().unwrap_or_else(|e| e.into_inner())
}

/// A timed section of Rust code, closed when dropped (nothing when profiling is off).
#[must_use]
pub struct Section(Option<(&'static str, Instant)>);

/// Opens section `name`.
#[inline]
pub fn section(name: &'static str) -> Section {
    if !on() {
        return Section(None);
    }
    if let Some(s) = lock().as_mut() {
        s.stack.push(0.0);
    }
    Section(Some((name, Instant::now())))
}

impl Drop for Section {
    fn drop(&mut self) {
        let Some((name, start)) = self.0.take() else {
            return;
        };
        let elapsed = start.elapsed().as_secs_f64();
        if let Some(s) = lock().as_mut() {
            let inner = s.stack.pop().unwrap_or(0.0);
            let e = s.totals.entry(name).or_default();
            e.0 += 1;
            e.1 += (elapsed - inner).max(0.0);
            if let Some(outer) = s.stack.last_mut() {
                *outer += elapsed;
            }
        }
    }
}

/// Adds the Python side's totals of a closed session (name, calls, exclusive seconds).
pub(crate) fn add_python(totals: Vec<(String, u64, f64)>) {
    if let Some(s) = lock().as_mut() {
        for (name, n, t) in totals {
            let e = s.python.entry(name).or_default();
            e.0 += n;
            e.1 += t;
        }
    }
}

/// The Python side's totals so far (name, calls, exclusive seconds), by name.
pub fn python_totals() -> Vec<(String, u64, f64)> {
    lock()
        .as_ref()
        .map(|s| {
            s.python
                .iter()
                .map(|(k, (n, t))| (k.clone(), *n, *t))
                .collect()
        })
        .unwrap_or_default()
}

/// Every Rust section's (name, calls, exclusive seconds), by name.
pub fn rust_totals() -> Vec<(String, u64, f64)> {
    lock()
        .as_ref()
        .map(|s| {
            s.totals
                .iter()
                .map(|(k, (n, t))| (k.to_string(), *n, *t))
                .collect()
        })
        .unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sections_count_their_own_time_only() {
        enable();
        {
            let _outer = section("test.outer");
            std::thread::sleep(std::time::Duration::from_millis(20));
            let _inner = section("test.inner");
            std::thread::sleep(std::time::Duration::from_millis(60));
        }
        let t = rust_totals();
        let get = |n: &str| t.iter().find(|r| r.0 == n).map(|r| (r.1, r.2)).unwrap();
        let (outer, inner) = (get("test.outer"), get("test.inner"));
        assert_eq!((outer.0, inner.0), (1, 1));
        assert!(inner.1 >= 0.059, "{inner:?}");
        // (with the inner section's time the outer one would exceed it)
        assert!(outer.1 >= 0.019 && outer.1 < inner.1, "{outer:?} {inner:?}");
    }
}
