//! The preview's costly part, the spectral truth, in pixel·wavelengths per second:
//! `cargo bench --bench preview`.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use specgen::judge::Observer;
use specgen::judge::medium_offsets;
use specgen::judge::preview::{self, Picture};
use std::hint::black_box;
use std::time::Duration;

fn truth(c: &mut Criterion) {
    let observer = Observer::default();
    let medium = specgen::Material::find("N-BK7").expect("N-BK7 is catalogued");
    let u = medium_offsets(medium, &specgen::ReferenceLine::SodiumD.lines());
    let mut group = c.benchmark_group("truth");
    group
        .sample_size(20)
        .measurement_time(Duration::from_secs(8));
    let (w, h) = preview::DEFAULT_SIZE;
    for spread in [8.0, preview::DEFAULT_SPREAD_PX] {
        let picture = Picture::glass(w, h, spread);
        group.throughput(Throughput::Elements(
            (w * h * observer.weights.len()) as u64,
        ));
        group.bench_function(format!("glass {w}x{h}, spread 0-{spread} px"), |b| {
            b.iter(|| preview::truth(black_box(&picture), &observer, &u, &|_| {}))
        });
    }
    group.finish();
}

criterion_group!(benches, truth);
criterion_main!(benches);
