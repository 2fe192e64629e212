//! The vehicle's states (paper Table 1) and speed actions.

/// State names, by index.
pub const STATES: [&str; 4] = ["S0", "S1", "S2", "S3"];
/// Action names, by index.
pub const ACTIONS: [&str; 3] = ["idle", "slow", "fast"];
/// Index of the action "idle".
pub const IDLE: usize = 0;
/// Index of the action "slow".
pub const SLOW: usize = 1;
/// Index of the action "fast".
pub const FAST: usize = 2;

/// Table 1 over the nearest known pedestrian ahead: S0 none known, S1 within `near`,
/// S2 within `far`, S3 beyond `far`. Distances use the environment's unit (cells or metres).
#[inline]
pub fn state(nearest_known: Option<f64>, near: f64, far: f64) -> usize {
    match nearest_known {
        None => 0,
        Some(d) if d <= near => 1,
        Some(d) if d <= far => 2,
        Some(_) => 3,
    }
}

/// The paper's expected actions of Table 1: S0 slow, S1 idle, S2 slow, S3 fast.
pub fn table1() -> Vec<usize> {
    vec![SLOW, IDLE, SLOW, FAST]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table1_thresholds() {
        assert_eq!(state(None, 1.0, 5.0), 0);
        assert_eq!(state(Some(1.0), 1.0, 5.0), 1);
        assert_eq!(state(Some(2.0), 1.0, 5.0), 2);
        assert_eq!(state(Some(5.0), 1.0, 5.0), 2);
        assert_eq!(state(Some(6.0), 1.0, 5.0), 3);
    }
}
