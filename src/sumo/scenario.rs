//! What SUMO runs: a `.sumocfg` (`-c`), or a network with route and additional files given
//! the way `sumo` itself takes them (`-n NET -r ROUTES -a ADDITIONALS`). Both are checked
//! before SUMO starts: a file given to `-c` that is a network (or a route or additional file)
//! is named for what it is, with the command that runs it.

use crate::error::{Error, Result};
use std::path::{Path, PathBuf};

/// The scenario of a run.
#[derive(Clone, Debug, PartialEq)]
pub enum Scenario {
    /// A `.sumocfg` (`-c`).
    Config(PathBuf),
    /// A network, its route files and its additional files (`-n`, `-r`, `-a`).
    Files {
        /// The `.net.xml`.
        net: PathBuf,
        /// The route files, in order.
        routes: Vec<PathBuf>,
        /// The additional files (camera POIs, vTypes, …), in order.
        additionals: Vec<PathBuf>,
    },
}

/// A comma list of paths, as SUMO takes them.
fn list(paths: &[PathBuf]) -> String {
    let names: Vec<String> = paths
        .iter()
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    names.join(",")
}

/// The name of the first element of an XML file (None: unreadable or no element), read from
/// its first 64 KiB only: networks can be large.
fn root_element(path: &Path) -> Option<String> {
    use std::io::Read;
    let mut head = Vec::new();
    std::fs::File::open(path)
        .ok()?
        .take(64 * 1024)
        .read_to_end(&mut head)
        .ok()?;
    let text = String::from_utf8_lossy(&head);
    let mut rest: &str = &text;
    loop {
        let at = rest.find('<')?;
        rest = &rest[at + 1..];
        // The XML declaration, a comment (netconvert writes its options into one) or a DOCTYPE.
        let skip = [("?", "?>"), ("!--", "-->"), ("!", ">")]
            .into_iter()
            .find(|(open, _)| rest.starts_with(open));
        if let Some((_, close)) = skip {
            rest = &rest[rest.find(close)? + close.len()..];
            continue;
        }
        let end = rest.find(|c: char| c.is_whitespace() || c == '>' || c == '/')?;
        return Some(rest[..end].to_string());
    }
}

impl Scenario {
    /// The file that names the scenario in outputs: the config, or the network.
    pub fn path(&self) -> &Path {
        match self {
            Scenario::Config(c) => c,
            Scenario::Files { net, .. } => net,
        }
    }

    /// SUMO's options that load the scenario but its route files ([`Self::routes_for_sumo`]).
    pub fn sumo_args(&self) -> Vec<String> {
        match self {
            Scenario::Config(c) => vec!["-c".to_string(), c.to_string_lossy().into_owned()],
            Scenario::Files {
                net, additionals, ..
            } => {
                let mut args = vec!["-n".to_string(), net.to_string_lossy().into_owned()];
                if !additionals.is_empty() {
                    args.extend(["-a".to_string(), list(additionals)]);
                }
                args
            }
        }
    }

    /// The route files to give SUMO with `--route-files`: `demand` when not empty, else a
    /// network's own (a config names its own), as a comma list (None: nothing to give).
    pub fn routes_for_sumo(&self, demand: &[PathBuf]) -> Option<String> {
        let routes = match self {
            _ if !demand.is_empty() => demand,
            Scenario::Config(_) => &[][..],
            Scenario::Files { routes, .. } => routes,
        };
        (!routes.is_empty()).then(|| list(routes))
    }

    /// Its own route files (a config's relative to its folder).
    pub fn route_files(&self) -> Vec<PathBuf> {
        match self {
            Scenario::Config(c) => super::demand::config_route_files(c),
            Scenario::Files { routes, .. } => routes.clone(),
        }
    }

    /// Its own route files as written (a config's `<route-files value>`), for the summary's
    /// `demand` column.
    pub fn route_value(&self) -> Option<String> {
        match self {
            Scenario::Config(c) => super::demand::config_route_value(c),
            Scenario::Files { routes, .. } => Some(list(routes)),
        }
    }

    /// What tells this scenario apart in a run's key: its config, or its network and
    /// additional files (the route files are the key's `demand`).
    pub fn key(&self) -> String {
        match self {
            Scenario::Config(c) => format!("scenario={}", c.to_string_lossy()),
            Scenario::Files {
                net, additionals, ..
            } => {
                let mut key = format!("scenario={}", net.to_string_lossy());
                if !additionals.is_empty() {
                    key.push_str(&format!("\nadditional={}", list(additionals)));
                }
                key
            }
        }
    }

    /// Every file exists, and each is what its flag takes: a `.sumocfg` for `-c`, a network
    /// for `-n`. The error is one line naming the flag and the file.
    pub fn check(&self) -> Result<()> {
        match self {
            Scenario::Config(c) => {
                must_exist("-c", c)?;
                match root_element(c).as_deref() {
                    Some("configuration" | "sumoConfiguration") => Ok(()),
                    Some("net") => Err(Error::input(
                        format!("-c {}", c.display()),
                        format!(
                            "is a SUMO network, not a .sumocfg; run a network as sumo does: \
                             goalcom sumo -n {} -r ROUTES.rou.xml [-a CAMERAS.add.xml]",
                            c.display()
                        ),
                    )),
                    Some(other @ ("routes" | "additional")) => Err(Error::input(
                        format!("-c {}", c.display()),
                        format!(
                            "is a SUMO {} file (<{other}>), not a .sumocfg; give it to \
                             {} beside -n NET.net.xml",
                            if other == "routes" {
                                "route"
                            } else {
                                "additional"
                            },
                            if other == "routes" { "-r" } else { "-a" }
                        ),
                    )),
                    Some(other) => Err(Error::input(
                        format!("-c {}", c.display()),
                        format!("is not a .sumocfg (its root element is <{other}>)"),
                    )),
                    None => Err(Error::input(
                        format!("-c {}", c.display()),
                        "is not a .sumocfg (no XML element in it)",
                    )),
                }
            }
            Scenario::Files {
                net,
                routes,
                additionals,
            } => {
                must_exist("-n", net)?;
                if root_element(net).as_deref() != Some("net") {
                    return Err(Error::input(
                        format!("-n {}", net.display()),
                        "is not a SUMO network (no <net> element; netconvert or netgenerate write one)",
                    ));
                }
                for r in routes {
                    must_exist("-r", r)?;
                }
                for a in additionals {
                    must_exist("-a", a)?;
                }
                Ok(())
            }
        }
    }
}

/// A file the user named must exist.
pub fn must_exist(flag: &str, path: &Path) -> Result<()> {
    if path.is_dir() {
        return Err(Error::input(
            format!("{flag} {}", path.display()),
            "is a folder, not a file",
        ));
    }
    if !path.is_file() {
        return Err(Error::input(
            format!("{flag} {}", path.display()),
            "no such file",
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(dir: &Path, name: &str, text: &str) -> PathBuf {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p
    }

    #[test]
    fn a_network_given_as_a_config_is_named_with_the_n_form() {
        let d = tempfile::tempdir().unwrap();
        let net = file(
            d.path(),
            "road.net.xml",
            "<?xml version=\"1.0\"?>\n<!-- made by netconvert\n<configuration>\n</configuration>\n-->\n<net version=\"1.20\"/>",
        );
        let e = Scenario::Config(net.clone())
            .check()
            .unwrap_err()
            .to_string();
        assert!(e.contains("-c ") && e.contains("is a SUMO network"), "{e}");
        assert!(
            e.contains(&format!("goalcom sumo -n {}", net.display())),
            "{e}"
        );
        assert!(!e.contains('\n'), "{e}");
        let routes = file(d.path(), "r.rou.xml", "<routes/>");
        let e = Scenario::Config(routes).check().unwrap_err().to_string();
        assert!(e.contains("route file") && e.contains("-r"), "{e}");
        let cfg = file(d.path(), "a.sumocfg", "<configuration/>");
        Scenario::Config(cfg.clone()).check().unwrap();
        let e = Scenario::Files {
            net: cfg,
            routes: vec![],
            additionals: vec![],
        }
        .check()
        .unwrap_err()
        .to_string();
        assert!(e.contains("-n ") && e.contains("not a SUMO network"), "{e}");
        let e = Scenario::Config(d.path().to_path_buf())
            .check()
            .unwrap_err();
        assert!(e.to_string().contains("is a folder"), "{e}");
    }

    #[test]
    fn files_are_loaded_as_sumo_takes_them() {
        let s = Scenario::Files {
            net: "n.net.xml".into(),
            routes: vec!["a.rou.xml".into(), "b.rou.xml".into()],
            additionals: vec!["c.add.xml".into()],
        };
        assert_eq!(s.sumo_args(), ["-n", "n.net.xml", "-a", "c.add.xml"]);
        assert_eq!(s.routes_for_sumo(&[]).unwrap(), "a.rou.xml,b.rou.xml");
        assert_eq!(
            s.routes_for_sumo(&["d.rou.xml".into()]).unwrap(),
            "d.rou.xml"
        );
        assert_eq!(s.key(), "scenario=n.net.xml\nadditional=c.add.xml");
        assert_eq!(s.route_value().unwrap(), "a.rou.xml,b.rou.xml");
        let c = Scenario::Config("x.sumocfg".into());
        assert_eq!(c.sumo_args(), ["-c", "x.sumocfg"]);
        assert_eq!(c.routes_for_sumo(&[]), None);
        assert_eq!(c.key(), "scenario=x.sumocfg");
    }
}
