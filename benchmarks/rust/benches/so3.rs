//! ns per rotation of the batch kernels and the single-element functions, one thread.
use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};
use expcoords::so3::{self, Check, batch};
use std::hint::black_box;

const N: usize = 1 << 16;

fn vectors<T: From<f32> + Copy>() -> Vec<[T; 3]> {
    (0..N)
        .map(|i| {
            let t = i as f32 * 0.618;
            [T::from(t.sin() * 1.7), T::from((t * 1.3).cos() * 1.1), T::from((t * 0.7).sin() * 0.9)]
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let w: Vec<[f64; 3]> = vectors();
    let mut r = vec![[[0.0; 3]; 3]; N];
    batch::exp(&w, &mut r).unwrap();
    let mut out_w = vec![[0.0; 3]; N];
    let mut out_r = vec![[[0.0; 3]; 3]; N];
    let w32: Vec<[f32; 3]> = vectors();
    let mut r32 = vec![[[0.0f32; 3]; 3]; N];
    batch::exp(&w32, &mut r32).unwrap();
    let mut out_w32 = vec![[0.0f32; 3]; N];
    let mut out_r32 = vec![[[0.0f32; 3]; 3]; N];

    let mut g = c.benchmark_group("batch, 65536 rotations, one thread");
    g.throughput(Throughput::Elements(N as u64));
    g.bench_function("exp f64", |b| b.iter(|| batch::exp(black_box(&w), &mut out_r)));
    g.bench_function("log f64 (checked)", |b| {
        b.iter(|| batch::log(black_box(&r), &mut out_w, Check::Raise { tol: 1e-5 }))
    });
    g.bench_function("log f64 (unchecked)", |b| {
        b.iter(|| batch::log(black_box(&r), &mut out_w, Check::Unchecked))
    });
    g.bench_function("exp f32", |b| b.iter(|| batch::exp(black_box(&w32), &mut out_r32)));
    g.bench_function("log f32 (checked)", |b| {
        b.iter(|| batch::log(black_box(&r32), &mut out_w32, Check::Raise { tol: 1e-4 }))
    });
    g.bench_function("left_jacobian f64", |b| {
        b.iter(|| batch::left_jacobian(black_box(&w), &mut out_r))
    });
    g.bench_function("compose f64", |b| {
        b.iter(|| batch::compose(black_box(&r), black_box(&r), &mut out_r))
    });
    g.finish();

    let mut g = c.benchmark_group("single element");
    g.bench_function("exp f64", |b| b.iter(|| so3::exp(black_box(&w[7]))));
    g.bench_function("log f64", |b| b.iter(|| so3::log(black_box(&r[7]))));
    g.bench_function("left_jacobian f64", |b| b.iter(|| so3::left_jacobian(black_box(&w[7]))));
    let _ = BatchSize::SmallInput;
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
