//! Single-thread ns per rotation of the batch kernels versus a plain loop of the scalar functions.
//! `cargo run --release -p expcoords --example kernel_timing`
use expcoords::so3::{self, Check, batch};
use std::time::Instant;

fn time<F: FnMut()>(mut f: F, n: usize) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..7 {
        let t = Instant::now();
        f();
        best = best.min(t.elapsed().as_secs_f64());
    }
    best / n as f64 * 1e9
}

fn main() {
    let n = 1 << 16;
    let w: Vec<[f64; 3]> = (0..n)
        .map(|i| {
            let t = i as f64 * 0.618;
            [t.sin() * 1.7, (t * 1.3).cos() * 1.1, (t * 0.7).sin() * 0.9]
        })
        .collect();
    let mut r = vec![[[0.0; 3]; 3]; n];
    let mut back = vec![[0.0; 3]; n];
    let scalar_exp = time(
        || {
            for (o, x) in r.iter_mut().zip(&w) {
                *o = so3::exp(x)
            }
        },
        n,
    );
    let batch_exp = time(|| batch::exp(&w, &mut r).unwrap(), n);
    let scalar_log = time(
        || {
            for (o, x) in back.iter_mut().zip(&r) {
                *o = so3::log(x)
            }
        },
        n,
    );
    let batch_log = time(|| batch::log(&r, &mut back, Check::Unchecked).unwrap(), n);
    let batch_log_checked = time(
        || batch::log(&r, &mut back, Check::Raise { tol: 1e-5 }).unwrap(),
        n,
    );
    let w32: Vec<[f32; 3]> = w.iter().map(|v| v.map(|x| x as f32)).collect();
    let mut r32 = vec![[[0.0f32; 3]; 3]; n];
    let mut b32 = vec![[0.0f32; 3]; n];
    let batch_exp32 = time(|| batch::exp(&w32, &mut r32).unwrap(), n);
    let batch_log32 = time(
        || batch::log(&r32, &mut b32, Check::Raise { tol: 1e-4 }).unwrap(),
        n,
    );
    println!("f64 exp: scalar loop {scalar_exp:.1} ns, batch {batch_exp:.1} ns");
    println!(
        "f64 log: scalar loop {scalar_log:.1} ns, batch {batch_log:.1} ns, checked {batch_log_checked:.1} ns"
    );
    println!("f32 exp batch {batch_exp32:.1} ns, log checked batch {batch_log32:.1} ns");
}
