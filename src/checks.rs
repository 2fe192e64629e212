//! The checks every world's config shares (the cell road's and the grid's validators call
//! them); each error names the config key.

use crate::error::{check_probability, Error, Result};

/// The error for a bad value of config key `key`.
pub fn bad(key: &str, problem: impl Into<String>) -> Error {
    Error::input(format!("config key {key}"), problem)
}

/// A positive finite number.
pub fn positive(key: &str, x: f64) -> Result<()> {
    if !(x.is_finite() && x > 0.0) {
        return Err(bad(key, format!("{x} is not a positive number")));
    }
    Ok(())
}

/// A finite number ≥ 0.
pub fn non_negative(key: &str, x: f64) -> Result<()> {
    if !(x.is_finite() && x >= 0.0) {
        return Err(bad(key, format!("{x} is not a number ≥ 0")));
    }
    Ok(())
}

/// Every reward a finite number.
pub fn finite(key: &str, values: &[f64]) -> Result<()> {
    if values.iter().any(|x| !x.is_finite()) {
        return Err(bad(key, "every reward must be a finite number"));
    }
    Ok(())
}

/// `road.step_cap`: at least one step, and below the counter's end.
pub fn step_cap(cap: u32) -> Result<()> {
    if cap == 0 || cap == u32::MAX {
        return Err(bad(
            "road.step_cap",
            format!("{cap} is not a usable step cap"),
        ));
    }
    Ok(())
}

/// `0 < lo < hi` for a pair of keys such as `vehicle.slow_speed/fast_speed`; `names` are the
/// words of the message (`slow`, `fast`).
pub fn ordered(key: &str, names: [&str; 2], lo: f64, hi: f64) -> Result<()> {
    if !(lo > 0.0 && hi.is_finite() && hi > lo) {
        let [a, b] = names;
        return Err(bad(key, format!("need 0 < {a} ({lo}) < {b} ({hi})")));
    }
    Ok(())
}

/// `city.buckets`: a strictly increasing list of positive distances; `shown` is the list as
/// the user wrote it.
pub fn buckets(values: &[f64], shown: &str) -> Result<()> {
    if values.is_empty()
        || values.iter().any(|b| !(b.is_finite() && *b > 0.0))
        || values.windows(2).any(|w| w[0] >= w[1])
    {
        return Err(bad(
            "city.buckets",
            format!("{shown} is not a strictly increasing list of positive distances"),
        ));
    }
    Ok(())
}

/// The rewards of both agents: vehicle `[collision, idle, slow, fast]`, city `[collision,
/// no_transmission, per_object, vehicle_progress_weight]`.
pub fn rewards(vehicle: [f64; 4], city: [f64; 4]) -> Result<()> {
    finite("vehicle.rewards", &vehicle)?;
    finite("city.rewards", &city)
}

/// `training.runs` and a training interval of probabilities (`probability_key` names the key
/// in the probability check's own message).
pub fn training(runs: u32, intervals: &[(&str, &str, [f64; 2])]) -> Result<()> {
    if runs == 0 {
        return Err(bad("training.runs", "0 runs: need at least 1"));
    }
    for &(probability_key, key, [lo, hi]) in intervals {
        check_probability(probability_key, lo)?;
        check_probability(probability_key, hi)?;
        if lo > hi {
            return Err(bad(key, format!("[{lo}, {hi}] is not an interval")));
        }
    }
    Ok(())
}
