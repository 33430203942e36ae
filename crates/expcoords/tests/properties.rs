//! Property tests of the SO(3) core, with generators biased toward the hard regions: tiny angles
//! (down to subnormal), near and exactly π, near 2π, huge vectors; plus raw bit patterns for
//! the no-panic guarantee. Seeds are fixed so CI is deterministic.

use expcoords::so3::{self, Check, Mat3, Vec3, batch};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use std::f64::consts::PI;

fn config() -> Config {
    Config {
        cases: 2000,
        rng_seed: RngSeed::Fixed(0x5eed_2026),
        failure_persistence: None,
        ..Config::default()
    }
}

/// A unit axis: random, a coordinate axis, or one with a zero component.
fn axis() -> impl Strategy<Value = Vec3<f64>> {
    let random = (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0)
        .prop_filter("nonzero", |(x, y, z)| x * x + y * y + z * z > 1e-6)
        .prop_map(|(x, y, z)| {
            let n = (x * x + y * y + z * z).sqrt();
            [x / n, y / n, z / n]
        });
    prop_oneof![
        4 => random,
        1 => (0usize..3, prop::bool::ANY).prop_map(|(i, neg)| {
            let mut a = [0.0; 3];
            a[i] = if neg { -1.0 } else { 1.0 };
            a
        }),
        1 => (0usize..3, 0.0f64..(2.0 * PI)).prop_map(|(i, t)| {
            let mut a = [t.cos(), t.sin(), 0.0];
            a.rotate_right(i);
            a
        }),
    ]
}

/// An angle in one of the regimes.
fn angle() -> impl Strategy<Value = f64> {
    prop_oneof![
        2 => (-320.0f64..-3.0).prop_map(|e| 10f64.powf(e)),
        2 => (-16.0f64..-1.0).prop_map(|e| PI - 10f64.powf(e)),
        1 => Just(PI),
        1 => 0.0f64..PI,
        1 => (-16.0f64..-1.0).prop_map(|e| 2.0 * PI + 10f64.powf(e) * if e > -8.0 { 1.0 } else { -1.0 }),
        1 => (1.0f64..300.0).prop_map(|e| 10f64.powf(e)),
    ]
}

fn rotvec() -> impl Strategy<Value = Vec3<f64>> {
    (axis(), angle()).prop_map(|(a, t)| [a[0] * t, a[1] * t, a[2] * t])
}

fn norm(v: &Vec3<f64>) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

fn defect(r: &Mat3<f64>) -> f64 {
    so3::diagnostics(r).defect
}

fn max_diff(a: &Mat3<f64>, b: &Mat3<f64>) -> f64 {
    let mut m: f64 = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            m = m.max((a[i][j] - b[i][j]).abs());
        }
    }
    m
}

const EPS: f64 = f64::EPSILON;

proptest! {
    #![proptest_config(config())]

    /// Prop. 2.4: exp(w) is orthogonal with det 1, for any finite w.
    #[test]
    fn exp_is_a_rotation(w in rotvec()) {
        let r = so3::exp(&w);
        let d = so3::diagnostics(&r);
        prop_assert!(d.defect <= 8.0 * EPS, "defect {:e} at {:?}", d.defect, w);
        prop_assert!((d.det - 1.0).abs() <= 8.0 * EPS);
    }

    /// exp(−w) = exp(w)ᵀ, bitwise.
    #[test]
    fn exp_transpose_symmetry(w in rotvec()) {
        let a = so3::exp(&w);
        let b = so3::exp(&[-w[0], -w[1], -w[2]]);
        for i in 0..3 {
            for j in 0..3 {
                prop_assert_eq!(a[i][j].to_bits(), b[j][i].to_bits());
            }
        }
    }

    /// Prop. 2.5: log inverts exp on the open principal ball.
    #[test]
    fn log_inverts_exp(a in axis(), t in prop_oneof![
        (-320.0f64..-3.0).prop_map(|e| 10f64.powf(e)),
        0.0f64..(PI - 1e-6),
        (-6.0f64..-1.0).prop_map(|e| PI - 10f64.powf(e)),
    ]) {
        let w = [a[0] * t, a[1] * t, a[2] * t];
        let back = so3::log(&so3::exp(&w));
        let err = norm(&[back[0] - w[0], back[1] - w[1], back[2] - w[2]]);
        prop_assert!(err <= 4.0 * EPS * norm(&w), "{:e} eps at {:?}", err / EPS / norm(&w), w);
    }

    /// exp∘log is the identity on rotations, in every regime, and log lands in the closed ball.
    #[test]
    fn exp_log_round_trip(w in rotvec()) {
        let r = so3::exp(&w);
        let v = so3::log(&r);
        prop_assert!(norm(&v) <= PI * (1.0 + 2.0 * EPS));
        prop_assert!(max_diff(&so3::exp(&v), &r) <= 8.0 * EPS, "{:?}", w);
    }

    /// Non-uniqueness: θ + 2πk along the axis, and −axis with 2π − θ, give the same R.
    #[test]
    fn non_uniqueness(a in axis(), t in 0.0f64..PI, k in -3i32..=3) {
        let r = so3::exp(&[a[0] * t, a[1] * t, a[2] * t]);
        let tk = t + 2.0 * PI * f64::from(k);
        let rk = so3::exp(&[a[0] * tk, a[1] * tk, a[2] * tk]);
        prop_assert!(max_diff(&r, &rk) <= 4.0 * EPS * (1.0 + tk.abs()));
        let s = 2.0 * PI - t;
        let rs = so3::exp(&[-a[0] * s, -a[1] * s, -a[2] * s]);
        prop_assert!(max_diff(&r, &rs) <= 4.0 * EPS * (1.0 + s));
    }

    /// Euler's theorem: a unit axis and an angle in [0, π] that rebuild R.
    #[test]
    fn axis_angle_rebuilds(w in rotvec()) {
        let r = so3::exp(&w);
        let (u, t) = so3::axis_angle(&r);
        prop_assert!((norm(&u) - 1.0).abs() <= 2.0 * EPS);
        prop_assert!((0.0..=PI).contains(&t));
        let back = so3::from_axis_angle(&u, t).unwrap();
        prop_assert!(max_diff(&back, &r) <= 8.0 * EPS);
    }

    /// Rotations are fixed points of the projection; projection of a noisy rotation is a rotation.
    #[test]
    fn nearest_rotation_projects(w in rotvec(), noise in prop::array::uniform9(-1e-6f64..1e-6)) {
        let r = so3::exp(&w);
        prop_assert!(max_diff(&so3::nearest_rotation(&r), &r) <= 4.0 * EPS);
        let mut m = r;
        for (k, e) in noise.iter().enumerate() {
            m[k / 3][k % 3] += e;
        }
        let q = so3::nearest_rotation(&m);
        prop_assert!(defect(&q) <= 8.0 * EPS);
        prop_assert!(max_diff(&q, &r) <= 1e-5);
    }

    /// Batch forms equal the single-element functions bitwise.
    #[test]
    fn batch_equals_scalar(ws in prop::collection::vec(rotvec(), 0..20)) {
        let mut rs = vec![[[0.0; 3]; 3]; ws.len()];
        batch::exp(&ws, &mut rs).unwrap();
        let mut back = vec![[0.0; 3]; ws.len()];
        batch::log(&rs, &mut back, Check::Raise { tol: 1e-5 }).unwrap();
        for i in 0..ws.len() {
            prop_assert_eq!(rs[i], so3::exp(&ws[i]));
            prop_assert_eq!(back[i], so3::log(&rs[i]));
        }
    }

    /// float32 mirror: exp is a rotation to 8 eps32, log inverts it to a few eps32.
    #[test]
    fn float32_round_trip(a in axis(), t in angle()) {
        let t = t.min(1e30);
        let w = [(a[0] * t) as f32, (a[1] * t) as f32, (a[2] * t) as f32];
        let r = so3::exp(&w);
        let d = so3::diagnostics(&r);
        prop_assert!(d.defect <= 8.0 * f32::EPSILON && (d.det - 1.0).abs() <= 8.0 * f32::EPSILON);
        let n = (w.iter().map(|x| f64::from(*x).powi(2)).sum::<f64>()).sqrt();
        if n < 3.1 {
            let v = so3::log(&r);
            let err = (0..3).map(|i| f64::from(v[i] - w[i]).powi(2)).sum::<f64>().sqrt();
            prop_assert!(err <= 6.0 * f64::from(f32::EPSILON) * n, "{:?}", w);
        }
    }

    /// No input panics; finite input gives finite output where documented; NaN gives NaN.
    #[test]
    fn arbitrary_bits_never_panic(bits in prop::array::uniform9(any::<u64>())) {
        let m: Mat3<f64> = core::array::from_fn(|i| core::array::from_fn(|j| f64::from_bits(bits[3 * i + j])));
        let w: Vec3<f64> = [m[0][0], m[0][1], m[0][2]];
        let finite_w = w.iter().all(|x| x.is_finite());
        let finite_m = m.iter().flatten().all(|x| x.is_finite());
        let r = so3::exp(&w);
        prop_assert_eq!(r.iter().flatten().all(|x| x.is_finite()), finite_w);
        let l = so3::log(&m);
        prop_assert_eq!(l.iter().all(|x| x.is_finite()), finite_m);
        let q = so3::nearest_rotation(&m);
        prop_assert_eq!(q.iter().flatten().all(|x| x.is_finite()), finite_m);
        if finite_m {
            prop_assert!(defect(&q) <= 16.0 * EPS, "{:?}", m);
        }
        let _ = so3::axis_angle(&m);
        let _ = so3::log_checked(&m, 1e-5);
        let _ = so3::vee_checked(&m, 1e-8);
        let _ = so3::from_axis_angle(&w, m[1][1]);
        let _ = so3::is_rotation(&m, 1e-5);
    }
}
