//! SE(3)/SE(2) Jacobians at the ends of the finite range, and a regression pin of the
//! ordinary range.
//!
//! The near-MAX fix (|ω| within a factor ~4 of `MAX`, huge |v|, θ² or θ²|v| overflowing)
//! only takes over where the previous code produced ±∞ or NaN, so every result that was finite
//! before must be bitwise what it was: `ordinary_range_is_bitwise_unchanged` hashes the
//! outputs over a grid of ordinary inputs and compares with the hashes the code produced before
//! the fix (recorded by running the old code). Re-pinned once since, deliberately: when the SO(3)
//! Jacobians' coefficients moved to the vectorised kernels' polynomials (#18; values changed by
//! rounding, within the oracle bounds of the Python suite, and no result became non-finite). The other tests assert properties at |ω| = MAX,
//! MAX/2, MAX/4, 1e300, 1e200 (f32: MAX, MAX/2, MAX/4, 1e38, 1e30) with |v| ∈ {0, 1, 1e300}
//! (f32: 1e38): no NaN from finite input, and the values agree with independent forms.

// Fixed-size block loops read clearer with indices.
#![allow(clippy::needless_range_loop)]

use expcoords::{Real, se2, se3};

/// FNV-1a over the bits of every entry.
#[derive(Clone, Copy)]
struct Fnv(u64);

impl Fnv {
    fn new() -> Self {
        Fnv(0xcbf2_9ce4_8422_2325)
    }
    fn eat(&mut self, bits: u64) {
        for b in bits.to_le_bytes() {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x0100_0000_01b3);
        }
    }
}

trait Bits: Real {
    fn bits(self) -> u64;
}
impl Bits for f64 {
    fn bits(self) -> u64 {
        self.to_bits()
    }
}
impl Bits for f32 {
    fn bits(self) -> u64 {
        u64::from(self.to_bits())
    }
}

/// The ordinary grid: angles from 0 through the series switches (±1 ulp), the poles 2π, 4π,
/// up to `t_max`; directions axis-aligned and general; |v| from 0 to 1e100 (f32: 1e15).
/// Everything here was finite before the fix.
fn grid<T: Bits>(t_max: f64) -> Vec<[T; 6]> {
    let f64t = T::EPS.to_f64() < 1e-10;
    let thetas: Vec<f64> = [
        0.0,
        1e-300,
        1e-30,
        1e-10,
        1e-4,
        1e-3,
        0.3,
        1.0,
        2.0,
        2.5,
        3.0,
        std::f64::consts::PI,
        4.0,
        std::f64::consts::TAU,
        10.0,
        12.566370614359172,
        100.0,
        1e5,
        1e6,
        1e10,
        1e15,
        1e20,
        1e50,
        1e100,
    ]
    .into_iter()
    .filter(|&t| t <= t_max)
    .collect();
    let dirs: [[f64; 3]; 5] = [
        [1.0, 0.0, 0.0],
        [0.0, 0.0, -1.0],
        [0.6, -0.8, 0.0],
        [0.2672612419124244, 0.5345224838248488, 0.8017837257372732],
        [-0.3, 0.5, 0.812403840463596],
    ];
    let vs: [[f64; 3]; 4] = [
        [0.0, 0.0, 0.0],
        [1.0, -2.0, 0.5],
        [1e-300, 3e-301, -2e-300],
        [3e5, 1e5, -2e5],
    ];
    let vbig = if f64t { 1e100 } else { 1e15 };
    let mut out = Vec::new();
    for &t0 in &thetas {
        let t = T::from_f64(t0);
        let mut ts = vec![t];
        if t0 > 0.0 && t0 < 20.0 {
            // ±1 ulp (f32 steps taken in f32)
            let up = if f64t {
                t0.next_up()
            } else {
                f64::from((t0 as f32).next_up())
            };
            let dn = if f64t {
                t0.next_down()
            } else {
                f64::from((t0 as f32).next_down())
            };
            ts.extend([T::from_f64(up), T::from_f64(dn)]);
        }
        for &t in &ts {
            for d in &dirs {
                for v in vs.iter().chain([&[vbig, -vbig, 0.5 * vbig]]) {
                    let w = d.map(|c| T::from_f64(c) * t);
                    let v = v.map(T::from_f64);
                    out.push([v[0], v[1], v[2], w[0], w[1], w[2]]);
                }
            }
        }
    }
    out
}

/// The widest angle of the grid per function group: Q, J_l, J_r and SE(2) up to 1e100 (f32:
/// 1e15); the SE(3) inverses only below 1/eps, where their block −J⁻¹QJ⁻¹ is still formed
/// by the product (above it the closed form takes over, see `se3/overflow.rs`).
fn t_max<T: Bits>(inverses: bool) -> f64 {
    match (T::EPS.to_f64() < 1e-10, inverses) {
        (true, false) => 1e100,
        (false, false) => 1e15,
        (true, true) => 1e15,
        (false, true) => 1e6,
    }
}

fn eat<T: Bits, const N: usize>(h: &mut Fnv, m: &[[T; N]; N]) {
    for x in m.iter().flatten() {
        h.eat(x.bits());
    }
}

/// One hash per function over the grid: coupling, J_l, J_r of SE(3) and the four SE(2)
/// Jacobians of (v₀, v₁, ω₂) and of (v₀, v₁, |ω|) on the wide grid; J_l⁻¹, J_r⁻¹ of SE(3) on
/// the narrow one.
fn hashes<T: Bits>() -> [u64; 9] {
    let mut h = [Fnv::new(); 9];
    for xi in grid::<T>(t_max::<T>(false)) {
        let q = se3::coupling(&xi);
        for x in q.iter().flatten() {
            h[0].eat(x.bits());
        }
        eat(&mut h[1], &se3::left_jacobian(&xi));
        eat(&mut h[2], &se3::right_jacobian(&xi));
        let t = (xi[3] * xi[3] + xi[4] * xi[4] + xi[5] * xi[5]).sqrt();
        for t2 in [[xi[0], xi[1], xi[5]], [xi[0], xi[1], t]] {
            eat(&mut h[3], &se2::left_jacobian(&t2));
            eat(&mut h[4], &se2::right_jacobian(&t2));
            eat(&mut h[5], &se2::left_jacobian_inv(&t2));
            eat(&mut h[6], &se2::right_jacobian_inv(&t2));
        }
    }
    for xi in grid::<T>(t_max::<T>(true)) {
        eat(&mut h[7], &se3::left_jacobian_inv(&xi));
        eat(&mut h[8], &se3::right_jacobian_inv(&xi));
    }
    h.map(|f| f.0)
}

/// Inputs whose top-right blocks are also pinned entry by entry (bits of the old code).
const PINNED: [[f64; 6]; 3] = [
    [1.0, -2.0, 0.5, 0.3, -0.4, 1.2],
    [0.25, 3.0, -1.5, 2.5, 0.5, -0.125],
    [-7.0, 0.5, 2.0, 6.0, -2.0, 1.0],
];

/// The bits of Q (= J_l's top-right block) and of J_l⁻¹'s top-right block at [`PINNED`],
/// row-major, as the code before the near-MAX fix computed them (re-pinned with #18's
/// polynomial coefficients).
#[allow(clippy::type_complexity)]
const PINNED_BITS: [([u64; 9], [u64; 9]); 3] = [
    (
        [
            0xbfd8c4281354bf94,
            0xbfcb85f132863043,
            0xbfe3cea2233a7cd1,
            0xbfb5c10f5691ea50,
            0xbfce2a433b95dd96,
            0xbfe8fef424f69bba,
            0x3ff037d295b6d27d,
            0x3f8444cc8c934116,
            0xbfd524c0f1c77562,
        ],
        [
            0xbfcfcb1ddf5a4a29,
            0x3fc4f1065c98a055,
            0x3ff1e1e2bf0a26fb,
            0xbfd5877cd1b3afd0,
            0xbfc4c48afb311d2c,
            0x3fd1919e37163de6,
            0xbfec3c3a81ebb20a,
            0xbfe73730e474e10c,
            0xbfc851cafebd86ca,
        ],
    ),
    (
        [
            0xbfd97564dbe77993,
            0x3ff496c6cc572163,
            0x3fd58f6adc0dd199,
            0x3fde57c789cb7d5d,
            0xbf939c4cb6642cb0,
            0x3fba23a7d41f8202,
            0xbff3a35f9ba76f80,
            0xbfd799cf1b4c707a,
            0xbfd4fa1238bf7fca,
        ],
        [
            0xbfd4787f95f406ce,
            0xbf9601f7716d1260,
            0xbffdbc605d4649a6,
            0x3ff7a7f8223a4bb7,
            0xbfcad01d171ed510,
            0x3f93105fb44e6d3c,
            0x3ff2439fa2b9b658,
            0xbfcd9df40976325c,
            0xbfdd581cfd42ceda,
        ],
    ),
    (
        [
            0xbfd9fc1165c4de0c,
            0xbfdbd194f56dcdb9,
            0x3fe2c2291fac7ed1,
            0xbfde1eeeb737cea5,
            0xbfe7891923859bc8,
            0xbfbda40ed15163c3,
            0x3fe067e42f0b9414,
            0xbfd5a63591b56a3a,
            0xbfe9d101744dd2b4,
        ],
        [
            0x40764cdd52fae6d9,
            0x4089ec13474e2423,
            0xc07afbb9c5ea7b16,
            0x4089dc13474e2423,
            0x40a3aebd6c8dc933,
            0x4061d55a0ea0db74,
            0xc07af3b9c5ea7b16,
            0x4062b55a0ea0db7b,
            0x40a5488730bc94b5,
        ],
    ),
];

/// [`hashes`] as the code before the near-MAX fix computed them (`print_hashes` on that code),
/// re-pinned with the polynomial coefficients of #18, and again when the SE(3) Jacobians'
/// fast path took sin/cos of θ/2 from the polynomials (rounding-level; the oracle tests'
/// bounds unchanged and met).
const HASHES_F64: [u64; 9] = [
    0xacdb1609fc50b0b2,
    0x86ba91760ddd905a,
    0x0ee31333bf3b168a,
    0xdfb6962f31b7edd5,
    0x1b0b340707082385,
    0xc4ab7b984ceb81fd,
    0x3ebba0772b89c05d,
    0x07a6ce40c989bb06,
    0xcbaaa95d3dc90c52,
];
const HASHES_F32: [u64; 9] = [
    0xb9579c2142f0c372,
    0x99db5173ca837862,
    0x2462f4d69caa06fa,
    0x66eb90ce64723038,
    0x0de40764200547bd,
    0x359b47edc6dbfc7a,
    0x93230c673635816f,
    0x6cca1743107cd276,
    0xa9b6f238cd28377f,
];

// The hashes were recorded with std's sin/cos/atan2; `libm`'s differ in last bits.
#[test]
#[cfg_attr(
    not(feature = "std"),
    ignore = "pins results of std's float functions (the libm build rounds differently)"
)]
fn ordinary_range_is_bitwise_unchanged() {
    let got = (hashes::<f64>(), hashes::<f32>());
    let names = [
        "Q",
        "J_l",
        "J_r",
        "se2 J_l",
        "se2 J_r",
        "se2 J_l^-1",
        "se2 J_r^-1",
        "J_l^-1",
        "J_r^-1",
    ];
    for k in 0..9 {
        assert_eq!(
            got.0[k], HASHES_F64[k],
            "f64 {}: {:#018x}",
            names[k], got.0[k]
        );
        assert_eq!(
            got.1[k], HASHES_F32[k],
            "f32 {}: {:#018x}",
            names[k], got.1[k]
        );
    }
    for (xi, (q, p)) in PINNED.iter().zip(&PINNED_BITS) {
        let (jl, ji) = (se3::left_jacobian(xi), se3::left_jacobian_inv(xi));
        for k in 0..9 {
            let (i, j) = (k / 3, k % 3 + 3);
            assert_eq!(jl[i][j].to_bits(), q[k], "Q {xi:?} {k}");
            assert_eq!(ji[i][j].to_bits(), p[k], "J_l^-1 {xi:?} {k}");
        }
    }
}

fn nonfinite<T: Bits>(xi: &[T; 6]) -> bool {
    let m = [
        se3::left_jacobian(xi),
        se3::right_jacobian(xi),
        se3::left_jacobian_inv(xi),
        se3::right_jacobian_inv(xi),
    ];
    let t2 = [xi[0], xi[1], xi[5]];
    let m2 = [se2::left_jacobian_inv(&t2), se2::right_jacobian_inv(&t2)];
    !(m.iter().flatten().flatten().all(|x| x.is_finite())
        && m2.iter().flatten().flatten().all(|x| x.is_finite()))
}

#[test]
#[ignore = "prints the hashes to pin (run on the code whose results are to be kept)"]
fn print_hashes() {
    println!("f64: {:#018x?}", hashes::<f64>());
    println!("f32: {:#018x?}", hashes::<f32>());
    for xi in grid::<f64>(1e100).iter().filter(|x| nonfinite(x)) {
        println!("non-finite f64 {xi:?}");
    }
    for xi in grid::<f32>(1e15).iter().filter(|x| nonfinite(x)) {
        println!("non-finite f32 {xi:?}");
    }
    for xi in &PINNED {
        let (q, p) = (se3::left_jacobian(xi), se3::left_jacobian_inv(xi));
        let qb: Vec<u64> = (0..3)
            .flat_map(|i| (3..6).map(move |j| (i, j)))
            .map(|(i, j)| q[i][j].to_bits())
            .collect();
        let pb: Vec<u64> = (0..3)
            .flat_map(|i| (3..6).map(move |j| (i, j)))
            .map(|(i, j)| p[i][j].to_bits())
            .collect();
        println!("pin {xi:?}\n Q {qb:#018x?}\n P {pb:#018x?}");
    }
}

// ---------------------------------------------------------------- the ends of the range

/// |ω| values of the regression set and the |v| values mixed with them, per type.
fn near_max<T: Max>() -> (Vec<T>, Vec<T>) {
    let m = T::MAX_VALUE;
    if T::EPS.to_f64() < 1e-10 {
        let t = [
            m,
            m * T::HALF,
            m * T::from_f64(0.25),
            T::from_f64(1e300),
            T::from_f64(1e200),
        ];
        (t.to_vec(), [0.0, 1.0, 1e300].map(T::from_f64).to_vec())
    } else {
        let t = [
            m,
            m * T::HALF,
            m * T::from_f64(0.25),
            T::from_f64(1e38),
            T::from_f64(1e30),
        ];
        (t.to_vec(), [0.0, 1.0, 1e38].map(T::from_f64).to_vec())
    }
}

/// Twists ω = θ·d (d a coordinate axis, (3, 4, 0)/5 or (1, 1, 1)/√3), ω = (θ, θ, θ)
/// (|ω| = √3·θ, beyond MAX for θ = MAX), with v = |v|·d' for d' ∈ {(1, −2, ½)/2, e₃}.
fn extreme_twists<T: Max>() -> Vec<[T; 6]> {
    let (ts, vs) = near_max::<T>();
    let r3 = 1.0 / 3f64.sqrt();
    let dirs = [
        [0.0, 0.0, 1.0],
        [-1.0, 0.0, 0.0],
        [0.6, 0.8, 0.0],
        [r3, -r3, r3],
    ];
    let vdirs = [[0.5, -1.0, 0.25], [0.0, 0.0, 1.0]];
    let mut out = Vec::new();
    for &t in &ts {
        for &vn in &vs {
            for vd in &vdirs {
                let v = vd.map(|c| T::from_f64(c) * vn);
                for d in &dirs {
                    let w = d.map(|c| T::from_f64(c) * t);
                    out.push([v[0], v[1], v[2], w[0], w[1], w[2]]);
                }
                out.push([v[0], v[1], v[2], t, t, -t]);
            }
        }
    }
    out
}

trait Max: Bits {
    const MAX_VALUE: Self;
}
impl Max for f64 {
    const MAX_VALUE: Self = f64::MAX;
}
impl Max for f32 {
    const MAX_VALUE: Self = f32::MAX;
}

fn no_nan<T: Real, const N: usize>(m: &[[T; N]; N]) -> bool {
    m.iter().flatten().all(|x| !x.is_nan())
}
fn all_finite<T: Real, const N: usize>(m: &[[T; N]; N]) -> bool {
    m.iter().flatten().all(|x| x.is_finite())
}

fn no_nan_anywhere<T: Max>() {
    for xi in extreme_twists::<T>() {
        let (jl, jr) = (se3::left_jacobian(&xi), se3::right_jacobian(&xi));
        let (jli, jri) = (se3::left_jacobian_inv(&xi), se3::right_jacobian_inv(&xi));
        // Q is O(|v|) at every angle: J_l and J_r are finite for |v| up to 1e300 (f32: 1e38).
        assert!(all_finite(&jl) && all_finite(&jr), "J_l/J_r {xi:?}");
        assert!(all_finite(&se3::coupling(&xi)), "Q {xi:?}");
        assert!(no_nan(&jli) && no_nan(&jri), "J_l^-1/J_r^-1 {xi:?}");
        for t2 in [[xi[0], xi[1], xi[5]], [xi[0], xi[1], xi[3]]] {
            assert!(
                all_finite(&se2::left_jacobian(&t2)) && all_finite(&se2::right_jacobian(&t2)),
                "se2 J {t2:?}"
            );
            assert!(
                no_nan(&se2::left_jacobian_inv(&t2)) && no_nan(&se2::right_jacobian_inv(&t2)),
                "se2 J^-1 {t2:?}"
            );
        }
    }
}

#[test]
fn no_nan_near_max_f64() {
    no_nan_anywhere::<f64>();
}

#[test]
fn no_nan_near_max_f32() {
    no_nan_anywhere::<f32>();
}

/// Q → 0 like |v|/θ as θ → ∞ (every coefficient of its derivative form B·V + Cθ(UV + VU) +
/// B′θ(u·v)U + C′θ²(u·v)U² decays like 1/θ): at these angles Q is |v| times rounding. This
/// pins the coefficients used beyond |ω| = MAX (c₂θ² = ½ exactly there, etc.).
fn coupling_vanishes<T: Max>() {
    let eps = T::EPS.to_f64();
    for xi in extreme_twists::<T>() {
        let vmax = xi[..3].iter().fold(0.0f64, |m, c| m.max(c.abs().to_f64()));
        let q = se3::coupling(&xi);
        for x in q.iter().flatten() {
            assert!(x.abs().to_f64() <= 8.0 * eps * vmax, "{xi:?}: {q:?}");
        }
    }
}

#[test]
fn coupling_vanishes_at_huge_angles() {
    coupling_vanishes::<f64>();
    coupling_vanishes::<f32>();
}

/// The top-right blocks are linear in v: scaling v by an exact power of two scales the block
/// exactly, and an entry is ±∞ exactly where the scaled-down block says the true entry exceeds
/// MAX (with that sign). Checks the honest-overflow rule (no ∞ where the value is finite).
fn overflow_is_honest<T: Max>() {
    let (k, tiny) = if T::EPS.to_f64() < 1e-10 {
        (900, 1e-290)
    } else {
        (60, 1e-30)
    };
    let down = T::from_f64(2f64.powi(-k));
    let m = T::MAX_VALUE.to_f64();
    let (mut overflowed, mut compared) = (0, 0);
    for xi in extreme_twists::<T>() {
        let small = [
            xi[0] * down,
            xi[1] * down,
            xi[2] * down,
            xi[3],
            xi[4],
            xi[5],
        ];
        if small[..3]
            .iter()
            .any(|c| c.abs().to_f64() < tiny && *c != T::ZERO)
        {
            continue; // would lose digits to the subnormal range
        }
        for f in [se3::left_jacobian_inv::<T>, se3::right_jacobian_inv::<T>] {
            let (big, lo) = (f(&xi), f(&small));
            for i in 0..3 {
                for j in 3..6 {
                    let want = lo[i][j].to_f64() * 2f64.powi(k);
                    let got = big[i][j].to_f64();
                    if want.abs() / (1.0 + 4.0 * T::EPS.to_f64()) > m {
                        assert!(got.is_infinite() && got.signum() == want.signum(), "{xi:?}");
                        overflowed += 1;
                    } else if want.abs() < m * (1.0 - 4.0 * T::EPS.to_f64()) {
                        let tol = 8.0 * T::EPS.to_f64() * want.abs().max(1e-300);
                        assert!((got - want).abs() <= tol, "{xi:?} {i}{j}: {got} vs {want}");
                        compared += 1;
                    }
                }
            }
        }
    }
    eprintln!("{overflowed} {compared}");
    assert!(overflowed > 50 && compared > 500, "{overflowed} {compared}");
}

#[test]
fn overflow_only_where_the_value_overflows() {
    overflow_is_honest::<f64>();
    overflow_is_honest::<f32>();
}

/// SE(2): the third column of J_l at ρ = e₁ is (c, −d) with c = (θ − sin θ)/θ² ≈ 1/θ (it was
/// 2¹²⁰⁰ times too large above 2⁵⁰⁰ before, f32: 2¹⁴⁰ above 2⁶⁰), continuous across 2⁵⁰⁰.
#[test]
fn se2_translation_column_at_huge_angles() {
    for t in [1e160f64, 1e200, 1e300, f64::MAX / 4.0, f64::MAX] {
        let j = se2::left_jacobian(&[1.0, 0.0, t]);
        let want = (1.0 - t.sin() / t) / t;
        assert!((j[0][2] - want).abs() <= 2.0 * f64::EPSILON * want, "{t}");
    }
    for t in [1e20f32, 1e30, f32::MAX] {
        let j = se2::left_jacobian(&[1.0, 0.0, t]);
        let want = (1.0 - f64::from(t).sin() / f64::from(t)) / f64::from(t);
        assert!((f64::from(j[0][2]) - want).abs() <= 2e-7 * want, "{t}");
    }
    let big = 2f64.powi(500); // where the scaled coefficients take over (crate-private BIG)
    let (a, b) = (
        se2::left_jacobian(&[1.0, 0.0, big])[0][2],
        se2::left_jacobian(&[1.0, 0.0, big.next_up()])[0][2],
    );
    assert!((a - b).abs() <= 4.0 * f64::EPSILON * a, "{a} {b}");
}

/// SE(2): J·J⁻¹ = I at huge angles, where α = θ/2·cot(θ/2) ~ θ meets a translation column of
/// size |ρ|/θ (the closed-form column of J⁻¹ shares nothing with J's coefficients).
#[test]
fn se2_inverses_invert_at_huge_angles() {
    for t in [1e20f64, 1e160, 1e200, 1e300] {
        for rho in [[1.0, -2.0], [1e300, 3e299], [0.0, 1e-300]] {
            for left in [true, false] {
                let xi = [rho[0], rho[1], t];
                let (j, k) = if left {
                    (se2::left_jacobian(&xi), se2::left_jacobian_inv(&xi))
                } else {
                    (se2::right_jacobian(&xi), se2::right_jacobian_inv(&xi))
                };
                for r in 0..2 {
                    for c in 0..3 {
                        let terms: Vec<f64> = (0..3).map(|m| j[r][m] * k[m][c]).collect();
                        let s: f64 = terms.iter().sum();
                        let a: f64 = terms.iter().map(|x| x.abs()).sum();
                        let want = if r == c { 1.0 } else { 0.0 };
                        assert!((s - want).abs() <= 8.0 * f64::EPSILON * a, "{xi:?} {left}");
                    }
                }
            }
        }
    }
}
