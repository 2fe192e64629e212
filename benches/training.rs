//! Training throughput, measured by criterion (`cargo bench --bench training`): the cell road
//! with the exact lazy pedestrian sampler and with the dense reference sampler, and the
//! semantic grid. The same protocol as `goalcom bench line|grid`, over fewer runs and with
//! criterion's statistics; the tests measure nothing.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use goalcom::grid::config::GridConfig;
use goalcom::protocol::{train, train_in};
use goalcom::road::cells::{DenseCells, LazyCells};
use goalcom::road::config::LineConfig;
use goalcom::road::env::LineEnv;
use goalcom::road::world::LineWorld;
use std::hint::black_box;

/// A config of `runs` training runs.
fn line(runs: u32) -> LineConfig {
    let mut cfg = LineConfig::default();
    cfg.training.runs = runs;
    cfg
}

fn cell_road(c: &mut Criterion) {
    let mut g = c.benchmark_group("line training");
    g.sample_size(10);
    for (name, runs) in [("lazy", 20), ("dense", 1)] {
        let cfg = line(runs);
        let train = || match name {
            "lazy" => train_in(
                &cfg,
                1,
                &mut LineWorld::new(LineEnv::new(&cfg.road, LazyCells::new()), false),
            ),
            _ => train_in(
                &cfg,
                1,
                &mut LineWorld::new(LineEnv::new(&cfg.road, DenseCells::new()), false),
            ),
        };
        // Throughput in steps: the same seed takes the same steps every time.
        let steps = train().expect("the default config trains").steps;
        g.throughput(Throughput::Elements(steps));
        g.bench_function(format!("{name} sampler, {runs} runs"), |b| {
            b.iter(|| black_box(train().is_ok()))
        });
    }
    g.finish();
}

fn grid(c: &mut Criterion) {
    let mut cfg = GridConfig::default();
    cfg.training.runs = 200;
    let mut g = c.benchmark_group("grid training");
    g.sample_size(10);
    let trained = train(&cfg, 1).expect("the default config trains");
    g.throughput(Throughput::Elements(trained.steps));
    g.bench_function("200 runs", |b| b.iter(|| black_box(train(&cfg, 1).is_ok())));
    g.finish();
}

criterion_group!(benches, cell_road, grid);
criterion_main!(benches);
