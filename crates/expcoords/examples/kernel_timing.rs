//! Single-thread ns per element of the batch kernels, each against a plain loop of its scalar
//! function and as a ratio to the batch exp of the same run (rows interleaved, best of 7).
//! `cargo run --release -p expcoords --example kernel_timing [-- N [NAME-PART]]`
use expcoords::so3::{self, Check, Mat3, Vec3, batch};
use expcoords::{Real, se2, se3, so2};
use std::hint::black_box;
use std::time::Instant;

/// Best time of `f` over `rounds`, in ns per element.
fn time(f: &mut dyn FnMut(), n: usize) -> f64 {
    let t = Instant::now();
    f();
    t.elapsed().as_secs_f64() / n as f64 * 1e9
}

struct Data<T> {
    w: Vec<Vec3<T>>,
    v: Vec<Vec3<T>>,
    r: Vec<Mat3<T>>,
    r2: Vec<Mat3<T>>,
    t: Vec<T>,
    xi: Vec<se3::Twist<T>>,
    g: Vec<se3::Mat4<T>>,
    q: Vec<so3::Quat<T>>,
    r2d: Vec<so2::Mat2<T>>,
    g2: Vec<Mat3<T>>,
    x2: Vec<[T; 2]>,
}

fn data<T: Real>(n: usize) -> Data<T> {
    let f = |i: usize, k: f64| T::from_f64((i as f64 * 0.618 * k).sin());
    let w: Vec<Vec3<T>> = (0..n)
        .map(|i| [f(i, 1.0) * T::from_f64(1.7), f(i, 1.3), f(i, 0.7)])
        .collect();
    let v: Vec<Vec3<T>> = (0..n).map(|i| [f(i, 2.1), f(i, 0.3), f(i, 1.9)]).collect();
    let r: Vec<Mat3<T>> = w.iter().map(so3::exp).collect();
    let r2: Vec<Mat3<T>> = v.iter().map(so3::exp).collect();
    let t = (0..n).map(|i| f(i, 0.9)).collect();
    let xi: Vec<se3::Twist<T>> = (0..n)
        .map(|i| [v[i][0], v[i][1], v[i][2], w[i][0], w[i][1], w[i][2]])
        .collect();
    let g = xi.iter().map(se3::exp).collect();
    let q = r.iter().map(|m| so3::to_quat(m, true)).collect();
    let r2d = t_angles(&w).iter().map(|&x| so2::exp(x)).collect();
    let g2 = w.iter().map(se2::exp).collect();
    let x2 = v.iter().map(|x| [x[0], x[1]]).collect();
    Data {
        x2,
        q,
        r2d,
        g2,
        w,
        v,
        r,
        r2,
        t,
        xi,
        g,
    }
}

fn t_angles<T: Real>(w: &[Vec3<T>]) -> Vec<T> {
    w.iter().map(|v| v[2] * T::from_f64(3.0)).collect()
}

/// (name, batch, scalar loop) per row.
type Row<'a> = (&'static str, Box<dyn FnMut() + 'a>, Box<dyn FnMut() + 'a>);

fn rows<'a, T: Real>(d: &'a Data<T>, n: usize) -> Vec<Row<'a>> {
    let z3 = [T::ZERO; 3];
    let z9 = [z3; 3];
    let z16 = [[T::ZERO; 4]; 4];
    macro_rules! row {
        ($name:expr, $zero:expr, |$o:ident| $batch:expr, $scalar:expr) => {{
            let mut a = vec![$zero; n];
            let mut b = vec![$zero; n];
            let scalar = $scalar;
            let batch: Box<dyn FnMut() + 'a> = Box::new(move || {
                let $o = &mut a[..];
                $batch.unwrap();
                black_box(&$o);
            });
            let scalar: Box<dyn FnMut() + 'a> = Box::new(move || {
                for (i, o) in b.iter_mut().enumerate() {
                    *o = scalar(i);
                }
                black_box(&b);
            });
            ($name, batch, scalar)
        }};
    }
    vec![
        row!("so3.exp", z9, |o| batch::exp(&d.w, o), |i| so3::exp(
            &d.w[i]
        )),
        row!(
            "so3.log",
            z3,
            |o| batch::log(&d.r, o, Check::Unchecked),
            |i| { so3::log(&d.r[i]) }
        ),
        row!(
            "so3.log checked",
            z3,
            |o| batch::log(&d.r, o, Check::default()),
            |i| { so3::log_checked(&d.r[i], T::ROTATION_TOL).unwrap() }
        ),
        row!("so3.compose", z9, |o| batch::compose(&d.r, &d.r2, o), |i| {
            so3::compose(&d.r[i], &d.r2[i])
        }),
        row!("so3.inverse", z9, |o| batch::inverse(&d.r, o), |i| {
            so3::inverse(&d.r[i])
        }),
        row!("so3.act", z3, |o| batch::act(&d.r, &d.v, o), |i| so3::act(
            &d.r[i], &d.v[i]
        )),
        row!("so3.plus", z9, |o| batch::plus(&d.r, &d.v, o), |i| {
            so3::plus(&d.r[i], &d.v[i])
        }),
        row!(
            "so3.minus",
            z3,
            |o| batch::minus(&d.r, &d.r2, o, Check::Unchecked),
            |i| { so3::minus(&d.r[i], &d.r2[i]) }
        ),
        row!(
            "so3.minus checked",
            z3,
            |o| batch::minus(&d.r, &d.r2, o, Check::default()),
            |i| {
                let c = Check::default();
                so3::minus(
                    &so3::validated(&d.r[i], c).unwrap(),
                    &so3::validated(&d.r2[i], c).unwrap(),
                )
            }
        ),
        row!(
            "so3.slerp",
            z9,
            |o| batch::slerp(&d.r, &d.r2, &d.t, o, Check::Unchecked),
            |i| { so3::slerp(&d.r[i], &d.r2[i], d.t[i]) }
        ),
        row!(
            "so3.distance",
            T::ZERO,
            |o| batch::distance(&d.r, &d.r2, o, Check::Unchecked),
            |i| { so3::distance(&d.r[i], &d.r2[i]) }
        ),
        row!(
            "so3.approx_equal",
            false,
            |o| batch::approx_equal(&d.r, &d.r2, o, None, Check::Unchecked),
            |i| { so3::approx_equal(&d.r[i], &d.r2[i], None) }
        ),
        row!(
            "so3.equivalent",
            false,
            |o| batch::equivalent(&d.w, &d.v, o, None),
            |i| { so3::equivalent(&d.w[i], &d.v[i], None) }
        ),
        row!(
            "so3.from_euler",
            z9,
            |o| batch::from_euler(so3::EulerSeq::parse("ZYX").unwrap(), &d.w, o),
            |i| { so3::from_euler(so3::EulerSeq::parse("ZYX").unwrap(), &d.w[i]) }
        ),
        row!(
            "so3.to_euler",
            z3,
            |o| batch::to_euler(
                &d.r,
                so3::EulerSeq::parse("ZYX").unwrap(),
                o,
                Check::Unchecked
            ),
            |i| { so3::to_euler(&d.r[i], so3::EulerSeq::parse("ZYX").unwrap()) }
        ),
        row!(
            "se3.compose",
            z16,
            |o| se3::batch::compose(&d.g, &d.g, o),
            |i| { se3::compose(&d.g[i], &d.g[i]) }
        ),
        row!(
            "so3.left_jacobian",
            z9,
            |o| batch::left_jacobian(&d.w, o),
            |i| { so3::left_jacobian(&d.w[i]) }
        ),
        row!(
            "so3.left_jac_inv",
            z9,
            |o| batch::left_jacobian_inv(&d.w, o),
            |i| { so3::left_jacobian_inv(&d.w[i]) }
        ),
        row!(
            "so3.right_jac_apply",
            z3,
            |o| batch::right_jacobian_apply(&d.w, &d.v, o),
            |i| { so3::right_jacobian_apply(&d.w[i], &d.v[i]) }
        ),
        row!(
            "so3.left_inv_apply",
            z3,
            |o| batch::left_jacobian_inv_apply(&d.w, &d.v, o),
            |i| { so3::left_jacobian_inv_apply(&d.w[i], &d.v[i]) }
        ),
        row!(
            "so3.exp_derivative",
            [z9; 3],
            |o| batch::exp_derivative(&d.w, o),
            |i| { so3::exp_derivative(&d.w[i]) }
        ),
        row!(
            "so3.to_quat",
            [T::ZERO; 4],
            |o| batch::to_quat(&d.r, o, true, Check::Unchecked),
            |i| { so3::to_quat(&d.r[i], true) }
        ),
        row!("so3.from_quat", z9, |o| batch::from_quat(&d.q, o), |i| {
            so3::from_quat(&d.q[i]).unwrap()
        }),
        row!(
            "so3.quat_from_rotvec",
            [T::ZERO; 4],
            |o| batch::quat_from_rotvec(&d.w, o),
            |i| { so3::quat_from_rotvec(&d.w[i]) }
        ),
        row!(
            "so3.to_mrp",
            z3,
            |o| batch::to_mrp(&d.r, o, Check::Unchecked),
            |i| { so3::to_mrp(&d.r[i]) }
        ),
        row!("so3.from_mrp", z9, |o| batch::from_mrp(&d.v, o), |i| {
            so3::from_mrp(&d.v[i])
        }),
        row!(
            "so3.to_gibbs",
            z3,
            |o| batch::to_gibbs(&d.r, o, Check::Unchecked),
            |i| { so3::to_gibbs(&d.r[i]) }
        ),
        row!("so3.from_gibbs", z9, |o| batch::from_gibbs(&d.v, o), |i| {
            so3::from_gibbs(&d.v[i])
        }),
        row!(
            "so2.exp",
            [[T::ZERO; 2]; 2],
            |o| so2::batch::exp(&d.t, o),
            |i| so2::exp(d.t[i])
        ),
        row!(
            "so2.compose",
            [[T::ZERO; 2]; 2],
            |o| so2::batch::compose(&d.r2d, &d.r2d, o),
            |i| { so2::compose(&d.r2d[i], &d.r2d[i]) }
        ),
        row!(
            "so2.inverse",
            [[T::ZERO; 2]; 2],
            |o| so2::batch::inverse(&d.r2d, o),
            |i| { so2::inverse(&d.r2d[i]) }
        ),
        row!(
            "so2.act",
            [T::ZERO; 2],
            |o| so2::batch::act(&d.r2d, &d.x2, o),
            |i| { so2::act(&d.r2d[i], &d.x2[i]) }
        ),
        row!("se2.inverse", z9, |o| se2::batch::inverse(&d.g2, o), |i| {
            se2::inverse(&d.g2[i])
        }),
        row!(
            "se2.act",
            [T::ZERO; 2],
            |o| se2::batch::act(&d.g2, &d.x2, o),
            |i| { se2::act(&d.g2[i], &d.x2[i]) }
        ),
        row!("se2.exp", z9, |o| se2::batch::exp(&d.w, o), |i| se2::exp(
            &d.w[i]
        )),
        row!(
            "se2.compose",
            z9,
            |o| se2::batch::compose(&d.g2, &d.g2, o),
            |i| { se2::compose(&d.g2[i], &d.g2[i]) }
        ),
        row!("se3.exp", z16, |o| se3::batch::exp(&d.xi, o), |i| se3::exp(
            &d.xi[i]
        )),
        row!(
            "se3.log checked",
            [T::ZERO; 6],
            |o| se3::batch::log(&d.g, o, Check::default()),
            |i| { se3::log_checked(&d.g[i], T::ROTATION_TOL).unwrap() }
        ),
        row!(
            "se3.log",
            [T::ZERO; 6],
            |o| se3::batch::log(&d.g, o, Check::Unchecked),
            |i| { se3::log(&d.g[i]) }
        ),
        row!("se3.inverse", z16, |o| se3::batch::inverse(&d.g, o), |i| {
            se3::inverse(&d.g[i])
        }),
        row!("se3.act", z3, |o| se3::batch::act(&d.g, &d.v, o), |i| {
            se3::act(&d.g[i], &d.v[i])
        }),
        row!(
            "se3.adjoint",
            [[T::ZERO; 6]; 6],
            |o| se3::batch::adjoint(&d.g, o),
            |i| { se3::adjoint(&d.g[i]) }
        ),
    ]
}

fn report<T: Real>(label: &str, n: usize, only: &str) {
    let d = data::<T>(n);
    let mut rows = rows(&d, n);
    // so3.exp (the reference) and the rows whose name contains `only`.
    let mut k = 0;
    rows.retain(|r| {
        k += 1;
        k == 1 || r.0.contains(only)
    });
    let mut best = vec![(f64::INFINITY, f64::INFINITY); rows.len()];
    for _ in 0..7 {
        for (k, (_, batch, scalar)) in rows.iter_mut().enumerate() {
            best[k].0 = best[k].0.min(time(batch.as_mut(), n));
            best[k].1 = best[k].1.min(time(scalar.as_mut(), n));
        }
    }
    let exp = best[0].0;
    println!("{label}: ns per element (batch, scalar loop), batch / batch so3.exp");
    for ((name, _, _), (b, s)) in rows.iter().zip(&best) {
        println!("  {name:18} {b:7.1} {s:7.1}   {:5.2}x", b / exp);
    }
}

fn main() {
    let n = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(1 << 14);
    let only = std::env::args().nth(2).unwrap_or_default();
    report::<f64>("f64", n, &only);
    report::<f32>("f32", n, &only);
}
