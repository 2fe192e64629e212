//! `goalcom config show <env>`: prints the full default config as TOML.

use crate::road::config::LineConfig;

/// The default config of the cell road, as TOML.
pub fn show_line() -> String {
    format!(
        "# goalcom cell-road config (paper §3 defaults). Unknown keys are errors.\n{}",
        LineConfig::default().to_toml()
    )
}
