//! The route files of a run and where its EV is defined, checked before SUMO starts.
//!
//! `--demand` replaces the config's route files. A demand without the EV (say, pedestrians
//! from SUMO's `randomTrips.py --pedestrians`) keeps the EV of the config's own route files:
//! its `<vehicle>` (or `<trip>`), its `<vType>` (unless the demand defines that type) and its
//! named `<route>` are copied into one small route file added to the demand. An EV that no
//! route file defines is refused with one line.

use crate::error::{Error, Result};
use std::path::{Path, PathBuf};

/// The value of attribute `name` in the element text `el` (`name="…"`).
fn attr<'a>(el: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let i = el.find(&key)? + key.len();
    Some(&el[i..i + el[i..].find('"')?])
}

/// The whole element `<tag …>…</tag>` or `<tag …/>` whose `id` is `id`, if `text` has one.
fn element<'a>(text: &'a str, tags: &[&str], id: &str) -> Option<&'a str> {
    let mut from = 0;
    while let Some(i) = text[from..].find('<').map(|i| i + from) {
        from = i + 1;
        let head_end = i + text[i..].find('>')?;
        let head = &text[i..=head_end];
        let Some(tag) = tags.iter().find(|t| {
            head[1..].starts_with(*t)
                && head[1 + t.len()..].starts_with(|c: char| c.is_whitespace() || c == '/')
        }) else {
            continue;
        };
        if attr(head, "id") != Some(id) {
            continue;
        }
        if head.ends_with("/>") {
            return Some(head);
        }
        let close = format!("</{tag}>");
        let end = head_end + text[head_end..].find(&close)? + close.len();
        return Some(&text[i..end]);
    }
    None
}

/// The route files of a `.sumocfg` (`<route-files value="a,b"/>`), relative to its folder.
pub fn config_route_files(config: &Path) -> Vec<PathBuf> {
    let Ok(text) = std::fs::read_to_string(config) else {
        return Vec::new();
    };
    let dir = config.parent().unwrap_or(Path::new("."));
    text.find("<route-files")
        .and_then(|i| attr(&text[i..], "value"))
        .map(|v| v.split(',').map(|f| dir.join(f.trim())).collect())
        .unwrap_or_default()
}

/// The EV's definition in `files`: (file, its `<vehicle>`/`<trip>` element).
fn find_ev(files: &[PathBuf], ev: &str) -> Result<Option<(PathBuf, String)>> {
    for f in files {
        let text = std::fs::read_to_string(f)
            .map_err(|e| Error::input(f.display().to_string(), e.to_string()))?;
        if let Some(el) = element(&text, &["vehicle", "trip"], ev) {
            return Ok(Some((f.clone(), el.to_string())));
        }
    }
    Ok(None)
}

/// A route file holding the EV of `source` (its element, vType unless `demand` defines it,
/// and its named route).
fn ev_file(source: &Path, vehicle: &str, demand: &[PathBuf]) -> Result<String> {
    let text = std::fs::read_to_string(source)
        .map_err(|e| Error::input(source.display().to_string(), e.to_string()))?;
    let mut out = String::from("<routes>\n");
    if let Some(t) = attr(vehicle, "type") {
        let defined = demand.iter().any(|d| {
            std::fs::read_to_string(d).is_ok_and(|x| element(&x, &["vType"], t).is_some())
        });
        if let (false, Some(el)) = (defined, element(&text, &["vType"], t)) {
            out.push_str(el);
            out.push('\n');
        }
    }
    if let Some(el) = attr(vehicle, "route").and_then(|r| element(&text, &["route"], r)) {
        out.push_str(el);
        out.push('\n');
    }
    out.push_str(vehicle);
    out.push_str("\n</routes>\n");
    Ok(out)
}

/// The route files of a run: `demand` (none: the config's) plus, when the demand lacks the EV,
/// a file in `scratch` with the config's EV. Errors name `--ev` when no file defines it.
pub fn route_files(
    config: &Path,
    demand: &[PathBuf],
    ev: &str,
    scratch: &Path,
) -> Result<Vec<PathBuf>> {
    let own = config_route_files(config);
    if demand.is_empty() {
        if !own.is_empty() && find_ev(&own, ev)?.is_none() {
            return Err(not_defined(ev, &own));
        }
        return Ok(own);
    }
    if find_ev(demand, ev)?.is_some() {
        return Ok(demand.to_vec());
    }
    let Some((source, vehicle)) = find_ev(&own, ev)? else {
        let all: Vec<PathBuf> = demand.iter().chain(&own).cloned().collect();
        return Err(not_defined(ev, &all));
    };
    let file = scratch.join("goalcom_ev.rou.xml");
    std::fs::write(&file, ev_file(&source, &vehicle, demand)?)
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
        let ev = element(ROUTES, &["vehicle", "trip"], "ev").unwrap();
        assert!(
            ev.starts_with("<vehicle id=\"ev\"") && ev.ends_with("</vehicle>"),
            "{ev}"
        );
        let ev2 = element(ROUTES, &["vehicle"], "ev2").unwrap();
        assert!(ev2.ends_with("/>"));
        assert_eq!(element(ROUTES, &["vehicle"], "e"), None);
        assert_eq!(attr(ev2, "route"), Some("main"));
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
        let files = route_files(&cfg, std::slice::from_ref(&peds), "ev2", d.path()).unwrap();
        assert_eq!(files.len(), 2);
        let made = std::fs::read_to_string(&files[1]).unwrap();
        assert!(made.contains("<route id=\"main\""), "{made}");
        assert!(
            !made.contains("<vType"),
            "the demand defines evType: {made}"
        );
        assert_eq!(
            route_files(&cfg, std::slice::from_ref(&own), "ev", d.path()).unwrap(),
            vec![own]
        );
        let e = route_files(&cfg, &[peds], "nobody", d.path()).unwrap_err();
        assert!(e.to_string().contains("--ev nobody"), "{e}");
        assert!(route_files(&cfg, &[], "nobody", d.path()).is_err());
    }
}
