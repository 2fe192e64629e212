//! SUMO from Python: one episode is one `goalcom sumo` run of a [`RunRequest`] (the CLI's code:
//! `cmd::sumo::run_report_with`), in the host interpreter's libsumo, with the agents Python
//! plays in place of the tables; `out` writes the CLI's `summary.csv` and trace.

use super::remote::{Link, Outcome, RemoteCity, RemoteVehicle, CITY};
use super::Agents;
use crate::cmd::sumo::{grid_config_of, run_report_with, DrivenPair, Face};
use crate::error::{Error, Result};
use crate::pipeline::Rules;
use crate::request::RunRequest;
use crate::sumo::{Runtime, Source, Venv};
use std::path::{Path, PathBuf};

/// A SUMO environment as asked.
pub struct SumoSpec {
    /// The run as asked (its seed is each episode's).
    pub request: RunRequest,
    /// The rules of its grid config.
    pub rules: Rules,
    /// Which agents Python plays.
    pub agents: Agents,
    /// Write the CLI's files into the request's `out`.
    write: bool,
    /// Broadcast delivery in a fleet: one city decides for every vehicle (a single EV's
    /// messages are its own whatever the delivery).
    broadcast: bool,
    /// The host interpreter's site-packages with libsumo.
    site: PathBuf,
    /// Where a run writes when nothing is to be kept.
    _scratch: Option<tempfile::TempDir>,
}

/// A request from the JSON object `fields` (the request's serialised field names; anything not
/// given at `goalcom sumo`'s default). `out` absent or null: nothing is written.
pub fn request_of(fields: &str) -> Result<(RunRequest, bool)> {
    let given: serde_json::Map<String, serde_json::Value> =
        serde_json::from_str(fields).map_err(|e| Error::input("request", e.to_string()))?;
    let plain = RunRequest::plain(PathBuf::new(), "optimal".into(), 1, PathBuf::new());
    let serde_json::Value::Object(mut all) =
        serde_json::to_value(&plain).map_err(|e| Error::input("request", e.to_string()))?
    else {
        return Err(Error::input("request", "does not serialise to an object"));
    };
    all.insert("config".into(), serde_json::Value::Null);
    let write = given.get("out").is_some_and(|v| !v.is_null());
    for (k, v) in given {
        if !all.contains_key(&k) {
            let known: Vec<&str> = all.keys().map(String::as_str).collect();
            return Err(Error::input(
                k,
                format!("no such field ({})", known.join(", ")),
            ));
        }
        if !v.is_null() || k != "out" {
            all.insert(k, v);
        }
    }
    let request: RunRequest = serde_json::from_value(serde_json::Value::Object(all))
        .map_err(|e| Error::input("request", e.to_string()))?;
    if request.config.is_none() && request.net_file.is_none() {
        return Err(Error::input(
            "config",
            "give config (a .sumocfg) or net_file",
        ));
    }
    Ok((request, write))
}

impl SumoSpec {
    /// The environment of `request` (`write`: into its `out`), SUMO from the host's `site`.
    pub fn new(request: RunRequest, write: bool, agents: Agents, site: &Path) -> Result<SumoSpec> {
        let mut request = request;
        // As `goalcom sumo` resolves it: with `ev_type` alone, `ev` only where one is defined.
        if request.ev.is_none() && request.ev_type.is_some() {
            let ev = crate::cmd::fleet::default_ev(&request.scenario(), &request.demand, true)?;
            request.ev = Some(ev);
        }
        let typed = request.ev_type.is_some();
        if agents.vehicle && typed && request.fleet_size.is_none() {
            return Err(Error::input(
                "ev_type",
                "Python plays at most fleet_size vehicles of a vType: give fleet_size=N \
                 (they are vehicle_0 … vehicle_N-1 in order of departure)",
            ));
        }
        let cfg = grid_config_of(&request)?;
        let mut agents = agents;
        agents.extras.step_seconds = cfg.road.step_seconds;
        let scratch = match write {
            true => None,
            false => {
                let dir = tempfile::tempdir()
                    .map_err(|e| Error::input("temporary folder", e.to_string()))?;
                request.out = dir.path().to_path_buf();
                Some(dir)
            }
        };
        let broadcast = crate::cmd::sumo::is_fleet(&request)
            && cfg.city.delivery == crate::grid::config::Delivery::Broadcast;
        Ok(SumoSpec {
            broadcast,
            rules: Rules::from(&cfg),
            request,
            agents,
            write,
            site: site.to_path_buf(),
            _scratch: scratch,
        })
    }

    /// The vehicle agent's name: the EV's SUMO id (a fleet's: its ids, comma-separated).
    pub fn vehicle(&self) -> String {
        self.request.ev().to_string()
    }

    /// The vehicle agents' names: the ids of `ev`; with `ev_type`, `vehicle_0` …
    /// `vehicle_{N-1}` (N = `fleet_size`) in order of departure.
    pub fn vehicles(&self) -> Vec<String> {
        if let (Some(_), Some(n)) = (&self.request.ev_type, self.request.fleet_size) {
            return (0..n).map(|k| format!("vehicle_{k}")).collect();
        }
        let ev = self.request.ev();
        ev.split(',')
            .filter(|s| !s.is_empty())
            .map(String::from)
            .collect()
    }

    /// The host's libsumo as a runtime: its site-packages is `<root>/<platlib>`.
    fn runtime(&self) -> Result<Runtime> {
        let platlib = Path::new(crate::sumo::venv::PLATLIB);
        let site = self.site.to_string_lossy();
        let root = site
            .strip_suffix(&*platlib.to_string_lossy())
            .map(PathBuf::from)
            .ok_or_else(|| {
                Error::input(
                    format!("libsumo at {site}"),
                    format!("not in a {} of this interpreter", platlib.display()),
                )
            })?;
        Runtime::open(Venv {
            root,
            source: Source::VirtualEnv,
        })
    }

    /// One run at `seed`, its decisions asked over `link`.
    pub fn episode(&self, seed: u64, link: &Link) -> Result<Outcome> {
        let mut a = self.request.clone();
        a.seed = seed;
        let runtime = self.runtime()?;
        let agents = self.agents;
        let by_order = self.request.ev_type.is_some();
        let broadcast = self.broadcast;
        let mut names: Vec<(String, String)> = Vec::new(); // SUMO id, agent name
        let mut swap = |id: &str, (vehicle, city): DrivenPair| -> Result<DrivenPair> {
            let vehicle: Box<dyn crate::agent::learning::Policy + Send> = match agents.vehicle {
                // (an empty id: the broadcast's one city, whose vehicle never drives)
                true if !id.is_empty() => {
                    let name = match by_order {
                        true => format!("vehicle_{}", names.len()),
                        false => id.to_string(),
                    };
                    names.push((id.to_string(), name.clone()));
                    Box::new(RemoteVehicle::new(&name, link.clone(), agents.extras))
                }
                _ => vehicle,
            };
            // With broadcast the one city (the empty id's) decides, learns and records for
            // every vehicle (`sumo::fleet`): the vehicles' own cities stay the core's, unused.
            let played = agents.city && (!broadcast || id.is_empty());
            let city: Box<dyn crate::pipeline::CityPolicy + Send> = match played {
                true => Box::new(RemoteCity::new(link.clone(), agents.extras)),
                false => city,
            };
            Ok((vehicle, city))
        };
        let mut face = Face {
            runtime: &runtime,
            swap: &mut swap,
            write: self.write,
            last: Vec::new(),
        };
        let (row, _) = run_report_with(&a, Some(&mut face))?;
        let last = std::mem::take(&mut face.last);
        drop(face);
        let mut outcome = Outcome {
            row: serde_json::to_value(&row).map_err(|e| Error::input("summary", e.to_string()))?,
            last: Vec::new(),
        };
        for (id, last, arrived) in last {
            let name = names.iter().find(|(i, _)| *i == id).map(|(_, n)| n.clone());
            if let (Some(r), Some(name)) = (last.filter(|_| !arrived), name) {
                outcome.last.push((name, r.reward_vehicle));
            }
        }
        if !row.arrived {
            outcome.last.push((CITY.to_string(), 0.0));
        }
        Ok(outcome)
    }
}
