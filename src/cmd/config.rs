//! `goalcom config show <env>`: prints the full default config as TOML.

use crate::road::config::LineConfig;

/// The default config of the cell road, as TOML.
pub fn show_line() -> String {
    format!(
        "# goalcom cell-road config (paper §3 defaults). Unknown keys are errors.\n{}",
        LineConfig::default().to_toml()
    )
}

/// The default config of the semantic grid, as TOML.
pub fn show_grid() -> String {
    format!(
        "# goalcom semantic-grid config (paper §4 defaults). Unknown keys are errors.\n{}",
        crate::grid::config::GridConfig::default().to_toml()
    )
}
