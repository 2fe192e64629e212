//! The route files of a run and where its EV is defined, checked before SUMO starts.
//!
//! `--demand` replaces the config's route files. A demand without the EV (say, pedestrians
//! from SUMO's `randomTrips.py --pedestrians`) keeps the EV of the config's own route files:
//! its `<vehicle>` (or `<trip>`), its `<vType>` (unless the demand defines that type) and its
//! named `<route>` are copied into one small route file added to the demand. An EV that no
//! route file defines is refused with one line.

use crate::error::{Error, Result};
use std::path::{Path, PathBuf};

/// A route file's text, parsed (roxmltree); an error names the file.
fn read(path: &Path) -> Result<String> {
    std::fs::read_to_string(path)
        .map_err(|e| Error::input(path.display().to_string(), e.to_string()))
}

fn parse<'a>(text: &'a str, path: &Path) -> Result<roxmltree::Document<'a>> {
    roxmltree::Document::parse(text).map_err(|e| {
        Error::input(
            format!("route file {}", path.display()),
            format!(
                "is not well-formed XML ({})",
                crate::error::printable(&e.to_string())
            ),
        )
    })
}

/// The element `<tag …>` among `tags` whose `id` is `id`, as it stands in `text`.
fn element<'a>(
    doc: &roxmltree::Document<'a>,
    text: &'a str,
    tags: &[&str],
    id: &str,
) -> Option<&'a str> {
    doc.descendants()
        .find(|n| {
            n.is_element() && tags.contains(&n.tag_name().name()) && n.attribute("id") == Some(id)
        })
        .map(|n| &text[n.range()])
}

/// The `value` of option `<name value="…"/>` in a `.sumocfg` (None: the file does not set it,
/// or SUMO will refuse the file itself).
pub fn config_option(config: &Path, name: &str) -> Option<String> {
    let text = std::fs::read_to_string(config).ok()?;
    let doc = roxmltree::Document::parse(&text).ok()?;
    doc.descendants()
        .find(|n| n.has_tag_name(name))
        .and_then(|n| n.attribute("value"))
        .map(String::from)
}

/// The `value` of a `.sumocfg`'s `<route-files>`.
pub fn config_route_value(config: &Path) -> Option<String> {
    config_option(config, "route-files")
}

/// The route files of a `.sumocfg` (`<route-files value="a,b"/>`), relative to its folder.
pub fn config_route_files(config: &Path) -> Vec<PathBuf> {
    let dir = config.parent().unwrap_or(Path::new("."));
    config_route_value(config)
        .map(|v| v.split(',').map(|f| dir.join(f.trim())).collect())
        .unwrap_or_default()
}

/// Where the EV is defined: its file, its element's text, and its `type` and `route`.
struct EvDefinition {
    file: PathBuf,
    element: String,
    vtype: Option<String>,
    route: Option<String>,
}

/// Whether one of `files` defines vehicle `id` (a `<vehicle>` or `<trip>`).
pub fn defines_vehicle(files: &[PathBuf], id: &str) -> Result<bool> {
    Ok(find_ev(files, id)?.is_some())
}

/// The EV's definition in `files` (its `<vehicle>` or `<trip>`).
fn find_ev(files: &[PathBuf], ev: &str) -> Result<Option<EvDefinition>> {
    for f in files {
        let text = read(f)?;
        let doc = parse(&text, f)?;
        let found = doc.descendants().find(|n| {
            n.is_element()
                && ["vehicle", "trip"].contains(&n.tag_name().name())
                && n.attribute("id") == Some(ev)
        });
        if let Some(n) = found {
            return Ok(Some(EvDefinition {
                file: f.clone(),
                element: text[n.range()].to_string(),
                vtype: n.attribute("type").map(String::from),
                route: n.attribute("route").map(String::from),
            }));
        }
    }
    Ok(None)
}

/// A route file holding the EV (its element, its vType unless `demand` defines it, and its
/// named route), from the file that defines it.
fn ev_file(ev: &EvDefinition, demand: &[PathBuf]) -> Result<String> {
    let text = read(&ev.file)?;
    let doc = parse(&text, &ev.file)?;
    let mut out = String::from("<routes>\n");
    if let Some(t) = &ev.vtype {
        let mut defined = false;
        for d in demand {
            let x = read(d)?;
            defined |= element(&parse(&x, d)?, &x, &["vType"], t).is_some();
        }
        if let (false, Some(el)) = (defined, element(&doc, &text, &["vType"], t)) {
            out.push_str(el);
            out.push('\n');
        }
    }
    if let Some(el) = ev
        .route
        .as_deref()
        .and_then(|r| element(&doc, &text, &["route"], r))
    {
        out.push_str(el);
        out.push('\n');
    }
    out.push_str(&ev.element);
    out.push_str("\n</routes>\n");
    Ok(out)
}

/// The route files of a run: `demand` (none: the scenario's `own`) plus, when the demand lacks
/// the EV, a file in `scratch` with the scenario's EV. Errors name `--ev` when no file defines
/// it.
pub fn route_files(
    own: &[PathBuf],
    demand: &[PathBuf],
    ev: &str,
    scratch: &Path,
) -> Result<Vec<PathBuf>> {
    let own = own.to_vec();
    if demand.is_empty() {
        if !own.is_empty() && find_ev(&own, ev)?.is_none() {
            return Err(not_defined(ev, &own));
        }
        return Ok(own);
    }
    if find_ev(demand, ev)?.is_some() {
        return Ok(demand.to_vec());
    }
    let Some(definition) = find_ev(&own, ev)? else {
        let all: Vec<PathBuf> = demand.iter().chain(&own).cloned().collect();
        return Err(not_defined(ev, &all));
    };
    let file = scratch.join("goalcom_ev.rou.xml");
    std::fs::write(&file, ev_file(&definition, demand)?)
        .map_err(|e| Error::input(file.display().to_string(), e.to_string()))?;
    Ok(demand.iter().cloned().chain([file]).collect())
}

fn not_defined(ev: &str, files: &[PathBuf]) -> Error {
    let names: Vec<String> = files.iter().map(|f| f.display().to_string()).collect();
    Error::input(
        format!("--ev {ev}"),
        format!(
            "no <vehicle> or <trip> with this id in the route files ({})",
            names.join(", ")
        ),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    const ROUTES: &str = r#"<routes>
    <vType id="pedType" vClass="pedestrian"/>
    <vType id="evType" vClass="passenger" length="4.5"/>
    <route id="main" edges="a b"/>
    <vehicle id="ev2" type="evType" route="main" depart="3"/>
    <vehicle id="ev" type="evType" depart="30">
        <route edges="a b c"/>
    </vehicle>
</routes>"#;

    #[test]
    fn elements_are_found_by_id_whole() {
        let doc = roxmltree::Document::parse(ROUTES).unwrap();
        let ev = element(&doc, ROUTES, &["vehicle", "trip"], "ev").unwrap();
        assert!(
            ev.starts_with("<vehicle id=\"ev\"") && ev.ends_with("</vehicle>"),
            "{ev}"
        );
        let ev2 = element(&doc, ROUTES, &["vehicle"], "ev2").unwrap();
        assert!(ev2.ends_with("/>"));
        assert_eq!(element(&doc, ROUTES, &["vehicle"], "e"), None);
    }

    #[test]
    fn a_malformed_route_file_is_named() {
        let d = tempfile::tempdir().unwrap();
        let bad = d.path().join("bad.rou.xml");
        std::fs::write(&bad, "<routes><vehicle id=\"ev\"></routes>").unwrap();
        let e = find_ev(&[bad], "ev").err().unwrap().to_string();
        assert!(
            e.contains("bad.rou.xml") && e.contains("not well-formed XML"),
            "{e}"
        );
    }

    #[test]
    fn a_demand_without_the_ev_keeps_the_configs_ev() {
        let d = tempfile::tempdir().unwrap();
        let own = d.path().join("own.rou.xml");
        std::fs::write(&own, ROUTES).unwrap();
        let cfg = d.path().join("a.sumocfg");
        std::fs::write(
            &cfg,
            "<configuration><input><route-files value=\"own.rou.xml\"/></input></configuration>",
        )
        .unwrap();
        let peds = d.path().join("peds.rou.xml");
        std::fs::write(
            &peds,
            "<routes><vType id=\"evType\"/><person id=\"p\"/></routes>",
        )
        .unwrap();
        let own = config_route_files(&cfg);
        let files = route_files(&own, std::slice::from_ref(&peds), "ev2", d.path()).unwrap();
        assert_eq!(files.len(), 2);
        let made = std::fs::read_to_string(&files[1]).unwrap();
        assert!(made.contains("<route id=\"main\""), "{made}");
        assert!(
            !made.contains("<vType"),
            "the demand defines evType: {made}"
        );
        assert_eq!(route_files(&own, &own, "ev", d.path()).unwrap(), own);
        let e = route_files(&own, &[peds], "nobody", d.path()).unwrap_err();
        assert!(e.to_string().contains("--ev nobody"), "{e}");
        assert!(route_files(&own, &[], "nobody", d.path()).is_err());
    }
}
