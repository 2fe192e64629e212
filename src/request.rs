//! [`RunRequest`]: one co-simulation run as a user asks for it, the one typed home of
//! `goalcom sumo`'s flags. The CLI parses it (clap `Args`), `batch` builds it for each run and
//! sends it to its workers serialised (serde), and the run itself reads it. Its key
//! ([`RunRequest::key_text`], which names the run's trace) is derived from its serialisation,
//! so a new flag is added in one place: a field of [`RunRequest`], or, for a flag that changes
//! how the vehicles are driven, of [`Driving`] (flattened here; `cosim::Setup` hands it to
//! the controller whole). A flag that does not change
//! the run (how SUMO is driven, where and what else is written) is also named in
//! [`NOT_IN_KEY`]; a flag at its default is never part of the key, so adding one changes no
//! existing run's key.

use crate::error::{check_probability, Error, Result};
use crate::grid::config::Delivery;
use crate::sumo::cosim::Driving;
use crate::sumo::scenario::Scenario;
use serde::{Deserialize, Serialize};
use std::hash::Hasher;
use std::path::{Path, PathBuf};

/// How SUMO is driven (`--backend`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum BackendArg {
    /// libsumo in this process.
    Libsumo,
    /// traci and a separate sumo process.
    Traci,
}

/// What a `python:MODULE:FUNCTION` policy observes (`--python-observation`), as the Python
/// environments' `observation=` (docs/python.md).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PythonObservation {
    /// Its agent's state index (the vehicle's Table 1 state, the city's state).
    #[default]
    Table1,
    /// Object slots, the EV's speed and the channel's load (a numpy array); the city acts
    /// with a send mask over its slots.
    Rich,
}

/// How the co-simulation's sensors see (`goalcom sumo` and `train sumo`).
#[derive(clap::Args, Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PerceptionFlags {
    /// Vehicles do not hide persons from the cameras and the onboard sensor (occlusion is on
    /// by default; it changes nothing where the EV is the only vehicle).
    #[arg(long)]
    pub no_occlusion: bool,
    /// Imperfect detection: the probability at 0 m and at the sensor's range, P0,PR
    /// (linear between; default 1,1: perfect).
    #[arg(long, value_delimiter = ',')]
    pub detect: Option<Vec<f64>>,
    /// Gaussian noise of every detection: position and velocity standard deviations,
    /// POS_M,VEL_MPS (default 0,0).
    #[arg(long, value_delimiter = ',')]
    pub noise: Option<Vec<f64>>,
}

impl PerceptionFlags {
    /// Were any of these flags given?
    pub fn given(&self) -> bool {
        self.no_occlusion || self.detect.is_some() || self.noise.is_some()
    }

    /// The perception they describe (checked: one line naming the flag).
    pub fn perception(&self) -> Result<crate::sumo::perception::Perception> {
        use crate::sumo::perception::{Detector, Perception};
        let pair = |flag: &str, v: &Option<Vec<f64>>, default: [f64; 2]| match v.as_deref() {
            None => Ok(default),
            Some(&[a, b]) => Ok([a, b]),
            Some(v) => Err(Error::input(flag, format!("{} values: give two", v.len()))),
        };
        let [p_near, p_far] = pair("--detect", &self.detect, [1.0, 1.0])?;
        let [pos_sigma, vel_sigma] = pair("--noise", &self.noise, [0.0, 0.0])?;
        let detector = Detector {
            p_near,
            p_far,
            pos_sigma,
            vel_sigma,
        };
        detector.check("--detect", "--noise")?;
        Ok(Perception {
            occlusion: !self.no_occlusion,
            detector,
        })
    }
}

/// A probability flag's value: a number in [0, 1].
pub fn probability(text: &str) -> Result<f64> {
    let p: f64 = text
        .trim()
        .parse()
        .map_err(|_| Error::input("probability", format!("{text:?} is not a number")))?;
    check_probability("probability", p)?;
    Ok(p)
}

/// A time flag's value: seconds, finite and at least 0.
pub fn seconds(text: &str) -> Result<f64> {
    match text.trim().parse::<f64>() {
        Ok(x) if x.is_finite() && x >= 0.0 => Ok(x),
        Ok(x) => Err(Error::input(
            "delay",
            format!("{x} is not a delay of 0 s or more"),
        )),
        Err(_) => Err(Error::input(
            "delay",
            format!("{text:?} is not a number of seconds"),
        )),
    }
}

/// One co-simulation run (`goalcom sumo`). The fields that change a run come first, in the
/// order of their lines in [`RunRequest::key_text`].
#[derive(clap::Args, Clone, Debug, PartialEq, Serialize, Deserialize)]
#[command(group(clap::ArgGroup::new("scenario").required(true).args(["config", "net_file"])))]
pub struct RunRequest {
    /// The .sumocfg to run (or give the network and routes as to sumo: -n, -r, -a).
    #[arg(short = 'c', long = "config")]
    pub config: Option<PathBuf>,
    /// Instead of -c: the network (.net.xml), as sumo's -n; needs -r.
    #[arg(
        short = 'n',
        long = "net-file",
        value_name = "NET",
        requires = "route_files",
        conflicts_with = "config"
    )]
    pub net_file: Option<PathBuf>,
    /// With -n: the route file(s), as sumo's -r (a comma list or the flag repeated).
    #[arg(
        short = 'r',
        long = "route-files",
        value_name = "ROUTES",
        value_delimiter = ',',
        requires = "net_file"
    )]
    pub route_files: Vec<PathBuf>,
    /// With -n: the additional file(s), as sumo's -a: camera POIs, vTypes, signals (a comma
    /// list or the flag repeated).
    #[arg(
        short = 'a',
        long = "additional-files",
        value_name = "ADDITIONALS",
        value_delimiter = ',',
        requires = "net_file"
    )]
    pub additional_files: Vec<PathBuf>,
    /// Route file(s) replacing the config's: a comma list or the flag repeated (shorthand for
    /// -- --route-files A,B). Without the EV in them, the EV of the config's route files drives.
    #[arg(long, value_delimiter = ',')]
    pub demand: Vec<PathBuf>,
    /// A grid policy.json, or one of optimal, full, silent (Table 1 vehicle), or one of the
    /// standard city baselines cpm, periodic, or effective (the goal-oriented city with a model
    /// of the vehicle's receiver; vehicle from --vehicle), or python:MODULE:FUNCTION (a Python
    /// callable as the city; see --python-observation).
    #[arg(long, default_value = "optimal")]
    pub policy: String,
    /// SUMO's --seed.
    #[arg(long, default_value_t = 1, value_parser = crate::seed::seed, allow_hyphen_values = true)]
    pub seed: u64,
    /// The ego vehicle's id (default: ev); a comma list controls a fleet of those vehicles
    /// (each taken when it departs; one summary row and one trace per vehicle, and a fleet
    /// row).
    #[arg(long)]
    pub ev: Option<String>,
    /// Control every vehicle of this vType whenever it departs (a fleet run), and the vehicles
    /// of --ev; without --ev, the vehicle ev too if the route files define one.
    #[arg(long, value_name = "TYPE")]
    pub ev_type: Option<String>,
    /// With --ev-type: control at most N vehicles, every one of --ev plus the first of the
    /// vType to depart; later ones stay uncontrolled SUMO traffic.
    #[arg(long, value_name = "N")]
    pub fleet_size: Option<usize>,
    /// How the city's messages reach a fleet: unicast (one per vehicle) or broadcast (one
    /// per step, priced once, for every vehicle in range); overrides city.delivery.
    #[arg(long, value_enum)]
    pub delivery: Option<Delivery>,
    /// With --policy cpm|periodic|effective: the grid policy.json whose vehicle drives (default: the
    /// Table 1 rule). With any --policy: python:MODULE:FUNCTION, a Python callable as the
    /// vehicle (see --python-observation).
    #[arg(long)]
    pub vehicle: Option<PathBuf>,
    /// What a python:MODULE:FUNCTION policy (--policy, --vehicle) is called with: table1 (its
    /// state index) or rich (a numpy array of object slots; the city then returns a send mask,
    /// one 0/1 per slot), as the Python environments' observation= (docs/python.md).
    #[arg(long, value_enum, value_name = "OBSERVATION", default_value_t = PythonObservation::Table1)]
    pub python_observation: PythonObservation,
    /// With --python-observation rich: the number of object slots K, 1 to 32 (default 8).
    #[arg(long, value_name = "K")]
    pub python_slots: Option<usize>,
    /// A grid config (TOML, see `goalcom config show grid`) for baseline runs: message
    /// sizes, channel, free-space reports, cpm/periodic parameters.
    #[arg(long)]
    pub grid_config: Option<PathBuf>,
    /// City → EV message loss probability (overrides the policy config's channel.loss).
    #[arg(long, value_parser = probability)]
    pub loss: Option<f64>,
    /// City → EV latency in seconds (overrides the policy config's channel.latency_s).
    #[arg(long, value_parser = seconds)]
    pub latency: Option<f64>,
    /// Bytes the city may send per step (overrides channel.bandwidth_bytes_per_step); in a
    /// fleet run every message of the step shares it (docs/fleets.md).
    #[arg(long, value_name = "BYTES")]
    pub bandwidth: Option<u32>,
    /// Let the city send free-space reports ("road clear until s") when it sees nobody
    /// ahead (overrides the policy config's city.free_space_reports).
    #[arg(long)]
    pub free_space: bool,
    /// The vehicle keeps a track per received object between steps, predicted along its
    /// velocity and dropped after receiver.max_age_s (overrides the config's
    /// receiver.tracking; default: the paper's memoryless receiver).
    #[arg(long)]
    pub tracking: bool,
    /// How the controller drives (its fields are flags of their own: `--signal-blind`,
    /// `--sumo-lane-changes`, ...; in the serialisation and the key they stand at this place
    /// as if they were fields of the request).
    #[command(flatten)]
    #[serde(flatten)]
    pub driving: Driving,
    /// How the sensors see.
    #[command(flatten)]
    pub perception: PerceptionFlags,
    /// libsumo (in process) or traci (a sumo process on a free loopback port).
    #[arg(long, value_enum, default_value_t = BackendArg::Libsumo)]
    pub backend: BackendArg,
    /// Watch in sumo-gui (needs a display; implies --backend traci).
    #[arg(long)]
    pub gui: bool,
    /// Output directory.
    #[arg(long, default_value = "out/sumo")]
    pub out: PathBuf,
    /// Also write the objects log, objects_<trace stem>.csv and .json, beside the trace
    /// (what the city saw, sent and the EV received, per step; see docs/outputs.md).
    #[arg(long)]
    pub objects: bool,
    /// Also write misses_<trace stem>.csv beside the trace: each step's persons a sensor did
    /// not detect, which sensor and why (the vehicle that hid it).
    #[arg(long)]
    pub misses: bool,
    /// With --gui: SUMO's own screenshot of the view (gui.screenshot) into this PNG at
    /// --screenshot-at.
    #[arg(long, requires_all = ["gui", "screenshot_at"])]
    pub screenshot: Option<PathBuf>,
    /// SUMO time (s) of --screenshot: the first step at or after it.
    #[arg(long, requires = "screenshot", value_name = "SECONDS", value_parser = seconds)]
    pub screenshot_at: Option<f64>,
    /// Options for SUMO, after `--`.
    #[arg(last = true)]
    pub sumo_options: Vec<String>,
}

/// The fields of [`RunRequest`] that are not part of its key: the scenario, demand, policy and
/// seed (the key and the trace name give them their own way), and those that do not change
/// the run (both backends and sumo-gui give the same run; where and what else is written).
pub const NOT_IN_KEY: [&str; 14] = [
    "config",
    "net_file",
    "route_files",
    "additional_files",
    "demand",
    "policy",
    "seed",
    "backend",
    "gui",
    "out",
    "objects",
    "misses",
    "screenshot",
    "screenshot_at",
];

/// The default EV's id.
pub const DEFAULT_EV: &str = "ev";

/// A command line parsed into a request: [`RunRequest::plain`] takes its defaults from here.
#[derive(clap::Parser)]
#[command(no_binary_name = true)]
struct Parse {
    #[command(flatten)]
    request: RunRequest,
}

impl RunRequest {
    /// One EV (`ev`) with `policy` on `config` and `seed` into `out`, libsumo, every other
    /// flag at its default (clap's: the defaults live in the attributes above only).
    pub fn plain(config: PathBuf, policy: String, seed: u64, out: PathBuf) -> RunRequest {
        use clap::Parser;
        let mut request = Parse::try_parse_from(["-c", "config"])
            .expect("the defaults parse")
            .request;
        request.config = Some(config);
        request.policy = policy;
        request.seed = seed;
        request.out = out;
        request
    }

    /// What SUMO runs: the config, or the network with its route and additional files.
    pub fn scenario(&self) -> Scenario {
        match (&self.config, &self.net_file) {
            (Some(config), _) => Scenario::Config(config.clone()),
            (None, net) => Scenario::Files {
                net: net.clone().unwrap_or_default(),
                routes: self.route_files.clone(),
                additionals: self.additional_files.clone(),
            },
        }
    }

    /// The controlled vehicles' ids as given (`--ev`, default [`DEFAULT_EV`]; empty when
    /// `--ev-type` alone found no vehicle `ev`: [`crate::cmd::fleet`]).
    pub fn ev(&self) -> &str {
        self.ev.as_deref().unwrap_or(DEFAULT_EV)
    }

    /// How SUMO is driven.
    pub fn backend(&self) -> crate::sumo::Backend {
        use crate::sumo::Backend;
        match (self.backend, self.gui) {
            (BackendArg::Libsumo, false) => Backend::Libsumo,
            (_, gui) => Backend::Traci { gui },
        }
    }

    /// sumo-gui's screenshot: the file and the SUMO time.
    pub fn screenshot(&self) -> Option<(PathBuf, f64)> {
        self.screenshot.clone().zip(self.screenshot_at)
    }

    /// What the run used as demand, for the summary and the key: `-- --route-files`, else
    /// `--demand` as given, else the scenario's own route files as written.
    pub fn demand_name(&self) -> String {
        self.demand_name_in(Path::new(""))
    }

    /// [`RunRequest::demand_name`] with the config read from `base` (its paths as written
    /// relative to `base`).
    fn demand_name_in(&self, base: &Path) -> String {
        if let Some(v) = option_value(&self.sumo_options, &["--route-files", "-r"]) {
            return v.to_string();
        }
        if !self.demand.is_empty() {
            let names: Vec<String> = self
                .demand
                .iter()
                .map(|d| d.to_string_lossy().into_owned())
                .collect();
            return names.join(",");
        }
        let own = match self.scenario() {
            Scenario::Config(c) => Scenario::Config(base.join(c)).route_value(),
            files => files.route_value(),
        };
        own.unwrap_or_default()
    }

    /// The one key of a co-simulation run: what tells runs apart beyond the seed (and the
    /// policy kind, which the policy as given implies), one `name=value` a line: the scenario,
    /// the demand, the policy as given, then every option that changes a run
    /// ([`RunRequest::option_lines`]: `--backend`/`--gui` do not, both backends give the same
    /// run). Its hash ([`RunRequest::key_hash`]) names the run's trace; `batch` and `sweep
    /// fleet` name their runs by it too, with the seed.
    pub fn key_text(&self) -> String {
        self.key_text_in(Path::new(""))
    }

    /// [`RunRequest::key_text`] of a request whose paths are written relative to `base` (a
    /// plan's folder): the key holds the paths as written, the config's own route files are
    /// read from `base`, so moving the folder changes no key.
    pub fn key_text_in(&self, base: &Path) -> String {
        let mut parts = vec![
            self.scenario().key(),
            format!("demand={}", self.demand_name_in(base)),
            format!("policy={}", self.policy),
        ];
        parts.extend(self.option_lines());
        parts.join("\n")
    }

    /// FNV-1a 64 of [`RunRequest::key_text`] (the `fnv` crate): the same on every machine and
    /// build. A trace name shows its top 32 bits.
    pub fn key_hash(&self) -> u64 {
        let mut h = fnv::FnvHasher::default();
        h.write(self.key_text().as_bytes());
        h.finish()
    }

    /// The lines of the run's key beyond its scenario, demand and policy: `name=value` for
    /// every field not in [`NOT_IN_KEY`] that is not at its default, in field order (a true
    /// flag is its name alone; a list of SUMO options is joined with U+001F).
    pub fn option_lines(&self) -> Vec<String> {
        // The defaults' serialisation, made once per process (every trace name asks).
        static DEFAULT: std::sync::OnceLock<serde_json::Map<String, serde_json::Value>> =
            std::sync::OnceLock::new();
        let default = DEFAULT.get_or_init(|| {
            json(&RunRequest::plain(
                PathBuf::new(),
                String::new(),
                0,
                PathBuf::new(),
            ))
        });
        let mine = json(self);
        let mut lines = Vec::new();
        for (name, value) in &mine {
            if NOT_IN_KEY.contains(&name.as_str()) || default.get(name) == Some(value) {
                continue;
            }
            let flag = name.replace('_', "-");
            match name.as_str() {
                "ev" if value.as_str() == Some(DEFAULT_EV) => {}
                "perception" => lines.extend(self.perception_lines()),
                "sumo_options" => lines.push(format!("sumo={}", self.sumo_options.join("\u{1f}"))),
                _ => lines.push(match value {
                    serde_json::Value::Bool(_) => flag,
                    other => format!("{flag}={}", scalar(other)),
                }),
            }
        }
        lines
    }

    /// The key lines of the sensors' flags: `no-occlusion`, and the detector when not perfect.
    fn perception_lines(&self) -> Vec<String> {
        let mut lines = Vec::new();
        if self.perception.no_occlusion {
            lines.push("no-occlusion".to_string());
        }
        if let Ok(p) = self.perception.perception() {
            let d = p.detector;
            if !d.is_perfect() {
                lines.push(format!(
                    "detect={},{} noise={},{}",
                    d.p_near, d.p_far, d.pos_sigma, d.vel_sigma
                ));
            }
        }
        lines
    }
}

/// The value of SUMO option `name` among `options` (`--name value` or `--name=value`).
pub fn option_value<'a>(options: &'a [String], names: &[&str]) -> Option<&'a str> {
    let mut it = options.iter();
    while let Some(o) = it.next() {
        for n in names {
            if o == n {
                return it.next().map(String::as_str);
            }
            if let Some(v) = o.strip_prefix(&format!("{n}=")) {
                return Some(v);
            }
        }
    }
    None
}

impl RunRequest {
    /// The command line that parses back to this request (`goalcom sumo`'s arguments after
    /// the subcommand), derived from its serialisation and clap's names of its flags:
    /// `--flag=value` for every field not at its default (a list: one per item, a true flag:
    /// its name alone; a flattened group's fields as its own), then `--` and the SUMO options.
    pub fn to_args(&self) -> Vec<String> {
        use clap::{CommandFactory, Parser};
        let command = Parse::command();
        let default = json(
            &Parse::try_parse_from(["-c", "config"])
                .expect("parses")
                .request,
        );
        let fields = |map: serde_json::Map<String, serde_json::Value>| {
            let mut flat = Vec::new();
            for (name, value) in map {
                match value {
                    serde_json::Value::Object(group) => flat.extend(group),
                    other => flat.push((name, other)),
                }
            }
            flat
        };
        let default: std::collections::HashMap<_, _> = fields(default).into_iter().collect();
        let (mut args, mut sumo) = (Vec::new(), Vec::new());
        for (name, value) in fields(json(self)) {
            let Some(arg) = command
                .get_arguments()
                .find(|a| a.get_id() == name.as_str())
            else {
                continue;
            };
            let at_default =
                !arg.get_default_values().is_empty() && default.get(&name) == Some(&value);
            let items = match value {
                serde_json::Value::Null | serde_json::Value::Bool(false) => continue,
                _ if at_default => continue,
                serde_json::Value::Array(items) => items,
                one => vec![one],
            };
            let Some(long) = arg.get_long() else {
                sumo.extend(items.iter().map(scalar)); // (the one field after `--`)
                continue;
            };
            for item in items {
                args.push(match item {
                    serde_json::Value::Bool(_) => format!("--{long}"),
                    other => format!("--{long}={}", scalar(&other)),
                });
            }
        }
        if !sumo.is_empty() {
            args.push("--".to_string());
            args.extend(sumo);
        }
        args
    }
}

/// The request's serialisation as a JSON object.
fn json(request: &RunRequest) -> serde_json::Map<String, serde_json::Value> {
    match serde_json::to_value(request) {
        Ok(serde_json::Value::Object(map)) => map,
        _ => serde_json::Map::new(),
    }
}

/// A key value as people write it: a number as Rust prints it (`1`, not `1.0`), a string
/// without quotes, a list comma-separated.
fn scalar(value: &serde_json::Value) -> String {
    use serde_json::Value;
    match value {
        Value::String(s) => s.clone(),
        Value::Number(n) => match (n.as_u64(), n.as_i64(), n.as_f64()) {
            (Some(u), ..) => u.to_string(),
            (None, Some(i), _) => i.to_string(),
            (.., Some(f)) => f.to_string(),
            _ => n.to_string(),
        },
        Value::Array(items) => items.iter().map(scalar).collect::<Vec<_>>().join(","),
        other => other.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(args: &[&str]) -> RunRequest {
        use clap::Parser;
        Parse::try_parse_from(args).unwrap().request
    }

    #[test]
    fn a_plain_request_is_the_cli_with_no_flag() {
        let cli = parse(&[
            "-c",
            "a.sumocfg",
            "--policy",
            "full",
            "--seed",
            "3",
            "--out",
            "o",
        ]);
        let plain = RunRequest::plain("a.sumocfg".into(), "full".into(), 3, "o".into());
        assert_eq!(cli, plain);
        assert!(plain.option_lines().is_empty());
    }

    #[test]
    fn key_lines_name_every_non_default_flag_as_before() {
        let r = parse(&[
            "-c",
            "a.sumocfg",
            "--ev",
            "a,b",
            "--ev-type",
            "T",
            "--fleet-size",
            "4",
            "--delivery",
            "broadcast",
            "--vehicle",
            "v.json",
            "--loss",
            "0.3",
            "--latency",
            "1",
            "--bandwidth",
            "500",
            "--free-space",
            "--tracking",
            "--signal-blind",
            "--no-occlusion",
            "--detect",
            "0.9,0.6",
            "--objects",
            "--backend",
            "traci",
            "--",
            "--step-length",
            "0.5",
        ]);
        assert_eq!(
            r.option_lines(),
            [
                "ev=a,b",
                "ev-type=T",
                "fleet-size=4",
                "delivery=broadcast",
                "vehicle=v.json",
                "loss=0.3",
                "latency=1",
                "bandwidth=500",
                "free-space",
                "tracking",
                "signal-blind",
                "no-occlusion",
                "detect=0.9,0.6 noise=0,0",
                "sumo=--step-length\u{1f}0.5",
            ]
        );
        // `--ev ev` is the default EV: no line.
        assert!(parse(&["-c", "a", "--ev", "ev"]).option_lines().is_empty());
    }

    #[test]
    fn a_request_survives_serialisation() {
        let r = parse(&[
            "-n",
            "n.net.xml",
            "-r",
            "a,b",
            "--demand",
            "d",
            "--",
            "--end",
            "9",
        ]);
        let text = serde_json::to_string(&r).unwrap();
        assert_eq!(serde_json::from_str::<RunRequest>(&text).unwrap(), r);
    }

    #[test]
    fn a_request_with_every_field_set_survives_its_command_line() {
        let common = [
            "--demand",
            "d1,d2",
            "--policy",
            "cpm",
            "--seed",
            "7",
            "--ev",
            "a,b",
            "--ev-type",
            "T",
            "--fleet-size",
            "4",
            "--delivery",
            "broadcast",
            "--vehicle",
            "v.json",
            "--python-observation",
            "rich",
            "--python-slots",
            "5",
            "--vehicle-model",
            "extended",
            "--grid-config",
            "g.toml",
            "--loss",
            "0.3",
            "--latency",
            "1.5",
            "--bandwidth",
            "500",
            "--free-space",
            "--tracking",
            "--signal-blind",
            "--sumo-lane-changes",
            "--no-occlusion",
            "--detect",
            "0.9,0.6",
            "--noise",
            "0.5,0.1",
            "--backend",
            "traci",
            "--gui",
            "--out",
            "o",
            "--objects",
            "--misses",
            "--screenshot",
            "s.png",
            "--screenshot-at",
            "12",
            "--",
            "--step-length",
            "0.5",
            "--end",
            "-1",
        ];
        let config = parse(&[&["-c", "a.sumocfg"][..], &common].concat());
        let files = parse(&[&["-n", "n.net.xml", "-r", "r1,r2", "-a", "a1"][..], &common].concat());
        // Every field is away from its default in one of the two.
        let default = json(&parse(&["-c", "config"]));
        for (name, value) in &default {
            let set = |r: &RunRequest| json(r).get(name) != Some(value);
            assert!(
                set(&config) || set(&files),
                "{name} is at its default in both"
            );
        }
        for r in [config, files] {
            let args = r.to_args();
            let refs: Vec<&str> = args.iter().map(String::as_str).collect();
            assert_eq!(parse(&refs), r, "{args:?}");
        }
        // Defaults are left out.
        let plain = RunRequest::plain("a b.sumocfg".into(), "optimal".into(), 1, "out/sumo".into());
        assert_eq!(plain.to_args(), ["--config=a b.sumocfg"]);
    }
}
