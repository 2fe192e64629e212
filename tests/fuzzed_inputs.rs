//! Fuzzed inputs (proptest; a bounded number of cases, so this runs in seconds in CI): every
//! file goalcom reads itself — a plan (TOML), a line or grid config (TOML), a `policy.json`, a
//! `.sumocfg`, route files (the EV's definition, `--demand`) and a fleet's route file — given
//! arbitrary text and valid files mutated byte by byte, never panics, and when it refuses the
//! input the error is one line that names the input.

mod common;

use goalcom::batch::Plan;
use goalcom::grid::config::GridConfig;
use goalcom::policy::PolicyFile;
use goalcom::road::config::LineConfig;
use proptest::prelude::*;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// Cases per property: enough to find the easy panics, few enough for CI.
const CASES: u32 = 128;

/// A valid file mutated: each edit (position as a fraction of the length, what to do) deletes
/// a few bytes, inserts a random snippet, or cuts the file there.
fn mutated(valid: String) -> impl Strategy<Value = String> {
    let snippet = prop_oneof![
        Just("\"".to_string()),
        Just("<".to_string()),
        Just(">".to_string()),
        Just("=".to_string()),
        Just("[".to_string()),
        Just("{".to_string()),
        Just("\n".to_string()),
        Just("\u{0}".to_string()),
        Just("é".to_string()),
        Just("-1e309".to_string()),
        Just("NaN".to_string()),
        Just("99999999999".to_string()),
        Just("4294967296".to_string()),
        "[ -~]{0,8}",
    ];
    let edit = (0.0..1.0f64, 0..3u8, snippet);
    prop::collection::vec(edit, 1..6).prop_map(move |edits| {
        let mut text = valid.clone();
        for (at, what, snippet) in edits {
            let mut i = (at * text.len() as f64) as usize;
            while !text.is_char_boundary(i) {
                i -= 1;
            }
            match what {
                0 => {
                    let mut j = (i + 4).min(text.len());
                    while !text.is_char_boundary(j) {
                        j += 1;
                    }
                    text.replace_range(i..j, "");
                }
                1 => text.insert_str(i, &snippet),
                _ => text.truncate(i),
            }
        }
        text
    })
}

/// Arbitrary text or a mutation of `valid`.
fn inputs(valid: String) -> impl Strategy<Value = String> {
    prop_oneof![1 => any::<String>(), 3 => mutated(valid)]
}

/// `Err(e)` must be one line naming `name`.
fn one_line_naming<T>(result: goalcom::error::Result<T>, name: &str) -> Result<(), TestCaseError> {
    if let Err(e) = result {
        let text = e.to_string();
        prop_assert!(!text.contains('\n'), "not one line: {text:?}");
        prop_assert!(text.contains(name), "{text:?} does not name {name:?}");
    }
    Ok(())
}

/// Writes `text` to `dir/name`; its path.
fn file(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

/// A policy file trained once for this test binary (a short grid training).
fn policy_text() -> &'static str {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    static TEXT: OnceLock<String> = OnceLock::new();
    TEXT.get_or_init(|| {
        let dir = common::train_once(&DIR, &["grid", "--runs", "30", "--seed", "1"]);
        std::fs::read_to_string(dir.join("policy.json")).unwrap()
    })
}

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: std::env::var("GOALCOM_FUZZ_CASES")
            .ok()
            .and_then(|c| c.parse().ok())
            .unwrap_or(CASES),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// A plan over the default scenarios, as `plans/selftest.toml` but with absolute paths.
fn valid_plan() -> String {
    let sumo = common::project().join("sumo/default");
    format!(
        "world = \"sumo\"\nconfigs = [{:?}, {:?}]\ndemands = [\"\", {:?}]\nseeds = \"1..3\"\npolicies = [\"optimal\", \"silent\"]\nsumo_options = [[], [\"--step-length\", \"0.5\"]]\nlosses = [0.0, 0.3]\n",
        sumo.join("normal.sumocfg").display().to_string(),
        sumo.join("dense.sumocfg").display().to_string(),
        sumo.join("demand_sparse.rou.xml").display().to_string(),
    )
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn plan_toml(text in inputs(valid_plan())) {
        let d = tempfile::tempdir().unwrap();
        let path = file(d.path(), "plan.toml", &text);
        one_line_naming(Plan::load(&path), &path.display().to_string())?;
    }

    #[test]
    fn grid_config_toml(text in inputs(GridConfig::default().to_toml())) {
        one_line_naming(GridConfig::from_toml(&text, "grid.toml"), "grid.toml")?;
    }

    #[test]
    fn line_config_toml(text in inputs(LineConfig::default().to_toml())) {
        one_line_naming(LineConfig::from_toml(&text, "line.toml"), "line.toml")?;
    }

    #[test]
    fn policy_json(text in inputs(policy_text().to_string())) {
        let d = tempfile::tempdir().unwrap();
        let path = file(d.path(), "policy.json", &text);
        let name = path.display().to_string();
        one_line_naming(PolicyFile::load_pair::<GridConfig>(&path).map(drop), &name)?;
    }

    #[test]
    fn route_files_and_sumocfg(
        routes in inputs(std::fs::read_to_string(
            common::project().join("sumo/default/demand_normal.rou.xml")).unwrap()),
        demand in inputs(std::fs::read_to_string(
            common::project().join("sumo/default/demand_sparse.rou.xml")).unwrap()),
        cfg in inputs(std::fs::read_to_string(
            common::project().join("sumo/default/normal.sumocfg")).unwrap()),
    ) {
        let d = tempfile::tempdir().unwrap();
        let dir = d.path();
        // The config names demand_normal.rou.xml beside it (unless the mutation broke that).
        file(dir, "demand_normal.rou.xml", &routes);
        let config = file(dir, "normal.sumocfg", &cfg);
        let demand = file(dir, "demand.rou.xml", &demand);
        let scratch = tempfile::tempdir().unwrap();
        let _ = goalcom::sumo::demand::config_option(&config, "route-files");
        for given in [vec![], vec![demand.clone()]] {
            let own = goalcom::sumo::demand::config_route_files(&config);
            let r = goalcom::sumo::demand::route_files(&own, &given, "ev", scratch.path());
            if let Err(e) = &r {
                let text = e.to_string();
                prop_assert!(!text.contains('\n'), "not one line: {text:?}");
                // It names the route file it could not read, or the EV no file defines.
                prop_assert!(
                    text.contains(&dir.display().to_string()) || text.contains("--ev ev"),
                    "{text:?} names no input"
                );
            }
        }
    }

    #[test]
    fn fleet_route_file(
        routes in inputs(std::fs::read_to_string(
            common::project().join("sumo/default/fleet.rou.xml")).unwrap()),
    ) {
        let d = tempfile::tempdir().unwrap();
        let path = file(d.path(), "fleet.rou.xml", &routes);
        let order = goalcom::cmd::sweep_fleet::fleet_order(&path, "fleetType");
        one_line_naming(order, &path.display().to_string())?;
    }
}
