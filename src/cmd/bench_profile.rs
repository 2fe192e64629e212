//! `goalcom bench sumo --profile`: one co-simulation run in this process with the profiler on
//! (`crate::sumo::profile`), its wall time split into SUMO's own `simulationStep`, SUMO's
//! start and close, the bridge's other libsumo calls, the bridge's own Python, the Python ↔
//! Rust crossings and goalcom's Rust, each also per SUMO step, per controlled vehicle's step
//! and per camera and step (docs/performance.md).

use crate::error::Result;
use crate::request::RunRequest;
use crate::sumo::profile;
use std::fmt;
use std::time::Instant;

/// One part of the run's wall time.
pub struct Part {
    /// What it is.
    pub name: String,
    /// How often it ran.
    pub calls: u64,
    /// Its exclusive seconds.
    pub seconds: f64,
}

/// A group of parts (the rows of the table).
pub struct Group {
    /// What they are.
    pub name: &'static str,
    /// Its parts, the costliest first.
    pub parts: Vec<Part>,
    /// The group's seconds (the parts' sum, less the profiler's own timers for the bridge).
    pub seconds: f64,
}

/// Where one run's time went.
pub struct Profiled {
    /// The run, as `goalcom sumo` would be given it.
    pub command: String,
    /// The whole run's wall time in this process (s), less the profiler's collection of the
    /// Python side's totals at the end.
    pub wall: f64,
    /// SUMO steps.
    pub steps: u64,
    /// Controlled vehicles' steps (one per vehicle per SUMO step it drove).
    pub vehicle_steps: u64,
    /// Controlled vehicles.
    pub vehicles: u64,
    /// Camera POIs.
    pub cameras: u64,
    /// The groups, in the table's order.
    pub groups: Vec<Group>,
}

/// Runs `request` once in this process with the profiler on.
pub fn profile_run(request: &RunRequest) -> Result<Profiled> {
    profile::enable();
    let t = Instant::now();
    super::sumo::run_cli(request.clone())?;
    let wall = t.elapsed().as_secs_f64()
        - profile::rust_totals()
            .iter()
            .find(|t| t.0 == "profiler.collect")
            .map_or(0.0, |t| t.2);
    let command = format!("goalcom sumo {}", request.to_args().join(" "));
    Ok(split(
        command,
        wall,
        profile::rust_totals(),
        profile::python_totals(),
    ))
}

/// Calls and seconds of `name` in `totals` (0 if absent).
fn get(totals: &[(String, u64, f64)], name: &str) -> (u64, f64) {
    totals
        .iter()
        .find(|t| t.0 == name)
        .map_or((0, 0.0), |t| (t.1, t.2))
}

/// The parts of `totals` whose names start with `prefix` (the prefix cut off), costliest first.
fn parts(totals: &[(String, u64, f64)], prefix: &str) -> Vec<Part> {
    let mut out: Vec<Part> = totals
        .iter()
        .filter_map(|(name, calls, seconds)| {
            name.strip_prefix(prefix).map(|n| Part {
                name: n.to_string(),
                calls: *calls,
                seconds: *seconds,
            })
        })
        .collect();
    out.sort_by(|a, b| b.seconds.total_cmp(&a.seconds));
    out
}

/// A group of `parts` whose seconds are their sum less `less`.
fn group(name: &'static str, parts: Vec<Part>, less: f64) -> Group {
    let seconds = parts.iter().map(|p| p.seconds).sum::<f64>() - less;
    Group {
        name,
        parts,
        seconds,
    }
}

/// The run's wall time split into the table's groups.
fn split(
    command: String,
    wall: f64,
    rust: Vec<(String, u64, f64)>,
    py: Vec<(String, u64, f64)>,
) -> Profiled {
    let one = |name: &str| {
        let (calls, seconds) = get(&py, name);
        Part {
            name: name.to_string(),
            calls,
            seconds,
        }
    };
    let step = one("sumo.simulationStep");
    let steps = step.calls;
    let (start, close) = (one("sumo.start"), one("sumo.close"));
    let libsumo = parts(&py, "libsumo.");
    let bridge = parts(&py, "bridge.");
    // The profiler's own timers, which the bridge's sections (their callers) also count.
    let leaf_calls: u64 = libsumo.iter().map(|p| p.calls).sum();
    let section_calls: u64 = bridge.iter().map(|p| p.calls).sum();
    let timers = leaf_calls as f64 * get(&py, "overhead.leaf").1
        + section_calls as f64 * get(&py, "overhead.section").1;
    let (crossings, rust_side) = get(&rust, "crossing.rust");
    let crossing = Part {
        name: "Rust → Python → Rust, less the Python side".into(),
        calls: crossings,
        seconds: (rust_side - get(&py, "crossing.python").1).max(0.0),
    };
    let rust_parts = parts(&rust, "rust.");
    let start_parts = parts(&rust, "start.");
    let vehicle_steps = get(&rust, "rust.step").0;
    let vehicles = get(&rust, "rust.take").0;
    let mut groups = vec![
        group(
            "start-up: the venv, Python, importing libsumo, bridge.py",
            start_parts,
            0.0,
        ),
        group("SUMO's own simulationStep", vec![step], 0.0),
        group("SUMO's start and close", vec![start, close], 0.0),
        group("the bridge's other libsumo calls", libsumo, 0.0),
        group("the bridge's own Python", bridge, timers),
        group("Python ↔ Rust crossings", vec![crossing], 0.0),
        group("goalcom's Rust", rust_parts, 0.0),
    ];
    let measured: f64 = groups.iter().map(|g| g.seconds).sum::<f64>() + timers;
    groups.push(Group {
        name: "the rest (the inputs' checks, output files)",
        parts: Vec::new(),
        seconds: (wall - measured).max(0.0),
    });
    groups.push(Group {
        name: "the profiler's own timers (calibrated)",
        parts: Vec::new(),
        seconds: timers,
    });
    Profiled {
        command,
        wall,
        steps,
        vehicle_steps,
        vehicles,
        cameras: get(&py, "count.cameras").0,
        groups,
    }
}

impl Profiled {
    /// Writes one row: seconds, share, per step (ms), per vehicle step and per camera step (µs).
    fn row(
        &self,
        f: &mut fmt::Formatter<'_>,
        name: &str,
        calls: Option<u64>,
        s: f64,
    ) -> fmt::Result {
        let per = |n: u64| if n == 0 { f64::NAN } else { s / n as f64 };
        let calls = calls.map_or(String::new(), |c| c.to_string());
        writeln!(
            f,
            "| {name} | {calls} | {s:.3} | {:.1} % | {:.3} | {:.1} | {:.1} |",
            100.0 * s / self.wall,
            per(self.steps) * 1e3,
            per(self.vehicle_steps) * 1e6,
            per(self.steps * self.cameras) * 1e6,
        )
    }
}

impl fmt::Display for Profiled {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "{}", self.command)?;
        writeln!(
            f,
            "profiled, in one process: {:.3} s wall, {} SUMO steps, {} controlled vehicle(s), \
             {} vehicle steps, {} camera(s)",
            self.wall, self.steps, self.vehicles, self.vehicle_steps, self.cameras
        )?;
        writeln!(f)?;
        writeln!(
            f,
            "| part | calls | s | share | ms/step | µs/vehicle step | µs/camera step |"
        )?;
        writeln!(f, "|---|---|---|---|---|---|---|")?;
        for g in &self.groups {
            self.row(f, &format!("**{}**", g.name), None, g.seconds)?;
            for p in g.parts.iter().filter(|p| p.seconds >= 0.0005 * self.wall) {
                self.row(f, &format!("  {}", p.name), Some(p.calls), p.seconds)?;
            }
        }
        Ok(())
    }
}
