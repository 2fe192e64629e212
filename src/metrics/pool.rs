//! One set of runs as one row: the summary rows of a policy over seeds and densities (a
//! sweep's point or cell) pooled into totals, a mean travel time over the runs that arrived,
//! and rates per step over all the runs' steps (total objects / total steps, not a mean of
//! per-run rates).

use super::SummaryRow;

/// The pooled totals of a set of summary rows (see the module doc).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Pooled {
    /// Runs pooled.
    pub runs: u64,
    /// Runs in which the EV arrived.
    pub arrived: u64,
    /// Mean travel time (s) of the runs that arrived; `None` if none did.
    pub travel_time: Option<f64>,
    /// Steps, summed.
    pub steps: u64,
    /// Objects the city sent, summed.
    pub tx_objects: u64,
    /// Objects full transmission would have sent, summed.
    pub full_objects: u64,
    /// Bytes the city sent, summed.
    pub tx_bytes: u64,
    /// Bytes full transmission would have sent, summed.
    pub full_bytes: u64,
    /// Objects the channel delivered, summed; `None` if a row has no such count (cell road).
    pub rx_objects: Option<u64>,
    /// Steps with an observed D_min violation, summed.
    pub observed_violations: u64,
    /// Steps with a true D_min violation, summed.
    pub true_violations: u64,
    /// Observed violations in the city's range, summed; `None` if a row has no such count.
    pub observed_violations_in_range: Option<u64>,
}

impl Pooled {
    /// `count` per step over the pooled steps (0 without steps).
    pub fn per_step(&self, count: u64) -> f64 {
        count as f64 / self.steps.max(1) as f64
    }
}

/// Pools `rows` (see the module doc).
pub fn pool(rows: &[&SummaryRow]) -> Pooled {
    let times: Vec<f64> = rows.iter().filter_map(|r| r.travel_time).collect();
    let sum = |f: fn(&SummaryRow) -> u64| rows.iter().map(|r| f(r)).sum::<u64>();
    Pooled {
        runs: rows.len() as u64,
        arrived: times.len() as u64,
        travel_time: (!times.is_empty()).then(|| times.iter().sum::<f64>() / times.len() as f64),
        steps: sum(|r| r.steps.into()),
        tx_objects: sum(|r| r.tx_objects),
        full_objects: sum(|r| r.full_objects),
        tx_bytes: sum(|r| r.tx_bytes),
        full_bytes: sum(|r| r.full_bytes),
        rx_objects: rows.iter().map(|r| r.rx_objects).sum(),
        observed_violations: sum(|r| r.observed_violations.into()),
        true_violations: sum(|r| r.true_violations.into()),
        observed_violations_in_range: rows
            .iter()
            .map(|r| r.observed_violations_in_range.map(u64::from))
            .sum(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(steps: u32, travel_time: Option<f64>, tx: u64, in_range: Option<u32>) -> SummaryRow {
        SummaryRow {
            steps,
            travel_time,
            arrived: travel_time.is_some(),
            tx_objects: tx,
            observed_violations_in_range: in_range,
            rx_objects: in_range.map(|_| tx / 2),
            ..SummaryRow::default()
        }
    }

    #[test]
    fn totals_means_and_pooled_rates() {
        let rows = [
            row(10, Some(5.0), 4, Some(1)),
            row(30, None, 2, Some(2)),
            row(20, Some(8.0), 0, Some(0)),
        ];
        let refs: Vec<&SummaryRow> = rows.iter().collect();
        let p = pool(&refs);
        let steps: u64 = rows.iter().map(|r| r.steps as u64).sum();
        let tx: u64 = rows.iter().map(|r| r.tx_objects).sum();
        assert_eq!(
            (p.runs, p.arrived, p.steps, p.tx_objects),
            (3, 2, steps, tx)
        );
        assert_eq!(p.travel_time, Some((5.0 + 8.0) / 2.0));
        assert_eq!(p.per_step(p.tx_objects), tx as f64 / steps as f64);
        assert_eq!(p.observed_violations_in_range, Some(3));
        assert_eq!(
            p.rx_objects,
            Some(rows.iter().map(|r| r.tx_objects / 2).sum())
        );
    }

    #[test]
    fn counts_a_world_lacks_stay_empty() {
        let rows = [row(10, None, 1, None), row(10, None, 1, Some(1))];
        let p = pool(&rows.iter().collect::<Vec<_>>());
        assert_eq!(p.observed_violations_in_range, None);
        assert_eq!(p.rx_objects, None);
        assert_eq!(p.travel_time, None);
        let empty = pool(&[]);
        assert_eq!((empty.runs, empty.per_step(0)), (0, 0.0));
    }
}
