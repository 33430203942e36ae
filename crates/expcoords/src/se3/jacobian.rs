//! The Jacobians of SE(3) (Barfoot, *State Estimation for Robotics*, §7.1.5; Solà et al.,
//! "A micro Lie theory", arXiv:1812.01537, eqs. 179–180), in the (v, ω) order:
//!
//! ```text
//!   J_l(ξ) = [[J_l(ω), Q(v, ω)], [0, J_l(ω)]]        J_r(ξ) = J_l(−ξ)
//!   J_l⁻¹(ξ) = [[J_l⁻¹(ω), −J_l⁻¹(ω)·Q·J_l⁻¹(ω)], [0, J_l⁻¹(ω)]]
//! ```
//!
//! so that `exp(ξ + δ) ≈ exp(J_l(ξ)·δ)·exp(ξ)` and `exp(ξ + δ) ≈ exp(ξ)·exp(J_r(ξ)·δ)`. The
//! SO(3) blocks are [`so3::left_jacobian`] / [`so3::left_jacobian_inv`] (their thresholded
//! series). The coupling block is J_l's defining series `Σ (ad_ξ)ⁿ/(n+1)!` restricted to its top
//! right block, with V = hat(v), W = hat(ω), θ = |ω|:
//!
//! ```text
//!   Q = ½V + c₁(WV + VW + WVW) + c₂(W²V + VW² − 3WVW) + c₃(WVW² + W²VW)
//!   c₁ = (θ − sin θ)/θ³   c₂ = (θ²/2 + cos θ − 1)/θ⁴   c₃ = (2θ − 3 sin θ + θ cos θ)/(2θ⁵)
//! ```
//!
//! The closed forms cancel catastrophically for small θ (c₃ loses 120/θ⁴ ulps: Sophus' Q is
//! 1.3e-4 off at θ = 1e-6), so each coefficient has a Taylor series below a switch point chosen
//! from measured errors of both sides (50-digit reference, θ swept in ±3 % windows):
//! * c₁ = C of the SO(3) Jacobians (`so3/jacobian_coefficients.rs`): a fitted polynomial in
//!   θ² below θ = 2, (θ − sin θ)/θ³ above.
//! * c₂ = Σ (−1)ⁿ θ²ⁿ/(2n+4)! and c₃ = Σ (−1)ⁿ (n+1) θ²ⁿ/(2n+5)! below θ = 2.5 (both types;
//!   f64 14 terms, truncation < 1e-19 relative at 2.5; f32 8 terms, < 1e-9), where the Horner
//!   sums are within 0.9 eps (1.1 eps32) relative; above 2.5 the direct closed forms are within
//!   1.3 eps (c₂) and 2.4 eps (c₃) relative. (The closed form of c₃ is still 75 eps off at θ = 1
//!   and 18 eps off at θ = 2, which is why the switch is not at 1.)
//! * For θ ≥ 2.5 the products use the unit axis u = ω/θ and the scaled coefficients c₁θ, c₁θ²,
//!   c₂θ², c₃θ³ (each written without θ², e.g. c₂θ² = ½ + (cos θ − 1)/θ/θ), so that nothing
//!   overflows for huge ω.
//! * sin θ and cos θ: where θ is in SO(3)'s fast range (1e-4 ≤ θ ≤ 2·SINCOS_MAX, f32 from
//!   1e-2; see `so3/exp.rs`), sin θ = 2·sin(θ/2)·cos(θ/2) and cos θ − 1 = −2·sin²(θ/2) from the
//!   vectorised polynomial sin/cos of θ/2 (`poly.rs`, within 2 ulp), as the SO(3) Jacobians'
//!   own fast path (so c₁ is their C bitwise); libm elsewhere. Measured against the oracle
//!   (tests/test_se3_jacobian.py, test_se3_coupling.py), this and the product-free form of Q
//!   (see `products`) left every worst error within ±0.5 eps of the libm and matrix-product
//!   version or lower (Q ≤ 0.75 eps f64, ≤ 0.57 eps32), under the unchanged bounds.
//!
//! Each Jacobian runs that fast path (`matrix_fast`, branch-free: both coefficient forms are
//! computed and one selected) and the general route only for the elements it rejects (tiny,
//! huge or non-finite ω, non-finite v, an overflowed block), so the batch kernels
//! (`se3/kernels_jacobian.rs`) are bitwise the single-element functions.
//!
//! The ends of the finite range (|ω| > MAX, |v| near MAX, θ²|v| > MAX in −J_l⁻¹QJ_l⁻¹, and
//! θ ≥ 1/eps for the inverses) are handled in `se3/overflow.rs` by exact power-of-two rescaling
//! and, for the inverse's block, a closed form without θ² intermediates: any finite ξ gives a
//! result without NaN, ±∞ only in entries whose true value overflows (the inverses' growth
//! ~θ|v|, their poles, |v| near MAX). Q is bounded by about 3|v| at every angle, so J_l and
//! J_r are finite whenever |v| is below MAX/8.
//!
//! Non-finite input gives an all-NaN matrix.

use super::{Mat6, Twist, overflow};
use crate::linalg::{finite, matmul};
use crate::simd::all_finite;
use crate::so3::jacobian::Which;
use crate::so3::jacobian_coefficients::{self, Fast};
use crate::so3::{self, Mat3, Vec3, norm3};
use crate::{Real, poly};

/// The series/closed-form switch of c₂ and c₃ (both types), and where the unit-axis form starts.
const C23_SERIES_MAX: f64 = 2.5;

/// (−1)ⁿ/(2n+4)!: c₂ = (θ²/2 + cos θ − 1)/θ⁴ in θ².
const C2_TAYLOR: [f64; 14] = [
    0.041666666666666664,
    -0.001388888888888889,
    2.48015873015873e-05,
    -2.755731922398589e-07,
    2.08767569878681e-09,
    -1.1470745597729725e-11,
    4.779477332387385e-14,
    -1.5619206968586225e-16,
    4.110317623312165e-19,
    -8.896791392450574e-22,
    1.6117375710961184e-24,
    -2.4795962632247976e-27,
    3.279889237069838e-30,
    -3.7699876288159054e-33,
];
/// (−1)ⁿ(n+1)/(2n+5)!: c₃ = (2θ − 3 sin θ + θ cos θ)/(2θ⁵) in θ².
const C3_TAYLOR: [f64; 14] = [
    0.008333333333333333,
    -0.0003968253968253968,
    8.267195767195768e-06,
    -1.0020843354176688e-07,
    8.029521918410807e-10,
    -4.58829823909189e-12,
    1.9680200780418645e-14,
    -6.576508197299464e-17,
    1.7615646957052136e-19,
    -3.868170170630684e-22,
    7.091645312822921e-25,
    -1.1020427836554655e-27,
    1.4702951752382032e-30,
    -1.7025750581749252e-33,
];
const C23_TERMS_F32: usize = 8;

/// The coupling block Q(v, ω) of the SE(3) left Jacobian (Barfoot eq. 7.86; Solà et al.
/// eq. 180), computed as described at the top of `src/se3/jacobian.rs`.
///
/// Accuracy against a 50-digit oracle (the top-right block of `Σ (ad_ξ)ⁿ/(n+1)!`), normwise
/// max|ΔQ|/max(1, max|Q|): see the tests; Q(v, 0) = hat(v)/2 exactly. Any finite ξ gives no
/// NaN (|ω| beyond MAX included); entries are at most about 3|v|, ±∞ only beyond that.
///
/// ```
/// use expcoords::se3::coupling;
/// let q = coupling(&[1.0f64, 2.0, 3.0, 0.0, 0.0, 0.0]);
/// assert_eq!(q, [[0.0, -1.5, 1.0], [1.5, 0.0, -0.5], [-1.0, 0.5, 0.0]]);
/// ```
pub fn coupling<T: Real>(xi: &Twist<T>) -> Mat3<T> {
    if !finite(xi) {
        return [[T::NAN; 3]; 3];
    }
    let v = [xi[0], xi[1], xi[2]];
    let c = coefficients(&[xi[3], xi[4], xi[5]]);
    let q = products(&c, &v);
    if finite(&q) {
        return q;
    }
    // |v| near MAX: an intermediate product overflowed. Q is linear in v, so the entries that
    // did are redone on v·2⁻¹⁶ and scaled back exactly (±∞ only where Q itself overflows).
    overflow::merge_rescaled(q, &v, |vs| products(&c, vs))
}

/// The axis matrix U and the coefficients (a₁, a₂, b, d) of [`products`]: U = hat(ω) below
/// θ = 2.5, the unit axis above. Finite for every finite ω, |ω| > MAX included. In SO(3)'s
/// fast range (θ from 1e-4, f32 1e-2, to 2·SINCOS_MAX) these are [`coefficients_fast`]'s.
#[inline(always)]
fn coefficients<T: Real>(w: &Vec3<T>) -> (Vec3<T>, T, T, T, T) {
    let (f, fast) = jacobian_coefficients::fast(w);
    if fast {
        return coefficients_fast(w, &f);
    }
    let t = norm3(w);
    if !t.is_finite() {
        return overflow::coefficients_beyond_max(w);
    }
    if t >= T::from_f64(C23_SERIES_MAX) {
        let (s, c) = t.sin_cos();
        unit_axis(w, t, s, c, c - T::ONE)
    } else {
        let x = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
        let c1 = so3::jacobian_coefficients::c_coefficient(t, x, t.sin_cos().0);
        let (c2, c3) = series23(x);
        (*w, c1, c1, c2, c3)
    }
}

/// [`coefficients`] where θ is in SO(3)'s fast range (`f` from its fast geometry: sin θ =
/// 2·sin(θ/2)·cos(θ/2) and cos θ − 1 = −2·sin²(θ/2) from the polynomial sin/cos of θ/2, as
/// the SO(3) Jacobians' own fast path; c₁ is their C, bitwise). Branch-free: both forms are
/// computed and one is selected, so the batch kernels' loop over it vectorises.
#[inline(always)]
pub(crate) fn coefficients_fast<T: Real>(w: &Vec3<T>, f: &Fast<T>) -> (Vec3<T>, T, T, T, T) {
    let (t, x) = (f.t, f.n2);
    let c1 = f.c();
    let (c2, c3) = series23(x);
    let s = T::TWO * f.sh * f.ch;
    let cm1 = -(T::TWO * (f.sh * f.sh));
    let (u, c1t, c1t2, c2t2, c3t3) = unit_axis(w, t, s, T::ONE + cm1, cm1);
    let big = t >= T::from_f64(C23_SERIES_MAX);
    let pick = |a: T, b: T| if big { a } else { b };
    (
        [pick(u[0], w[0]), pick(u[1], w[1]), pick(u[2], w[2])],
        pick(c1t, c1),
        pick(c1t2, c1),
        pick(c2t2, c2),
        pick(c3t3, c3),
    )
}

/// c₂ and c₃ by their Taylor series in x = θ² (below θ = 2.5).
#[inline(always)]
fn series23<T: Real>(x: T) -> (T, T) {
    let n = if T::IS_F64 {
        C2_TAYLOR.len()
    } else {
        C23_TERMS_F32
    };
    (
        poly::series(x, &C2_TAYLOR, n),
        poly::series(x, &C3_TAYLOR, n),
    )
}

/// The unit-axis form for θ ≥ 2.5 from θ = `t` (finite), `s` = sin θ, `c` = cos θ and
/// `cm1` = cos θ − 1:
/// u = ω/θ and the scaled coefficients c₁θ, c₁θ², c₂θ², c₃θ³, each written without θ².
#[inline(always)]
fn unit_axis<T: Real>(w: &Vec3<T>, t: T, s: T, c: T, cm1: T) -> (Vec3<T>, T, T, T, T) {
    let a = s / t;
    let u = [w[0] / t, w[1] / t, w[2] / t];
    let c1t = (T::ONE - a) / t; // c₁θ
    let c1t2 = T::ONE - a; // c₁θ²
    let c2t2 = T::HALF + cm1 / t / t; // c₂θ²
    // c₃θ³; 2θ overflows above MAX/2, where (…/θ)/2 is the same number (or its subnormal)
    let x = T::TWO + c - T::from_f64(3.0) * a;
    let two_t = T::TWO * t;
    let c3t3 = if two_t.is_finite() {
        x / two_t
    } else {
        x / t * T::HALF
    };
    (u, c1t, c1t2, c2t2, c3t3)
}

/// Q = ½V + a₁(UV + VU) + (a₂ − 3b)·UVU + b(U²V + VU²) + d(UVU² + U²VU) (the module docs'
/// form with −3c₂ folded into the UVU coefficient), without matrix products: with p = u·v,
/// n = |u|² and the identities (for skew U = hat(u), V = hat(v); Barfoot §7.1.3)
///
/// ```text
///   UV + VU = uvᵀ + vuᵀ − 2pI     UVU = −pU     U²V + VU² = −nV − pU     UVU² + U²VU = −2pU²
///   Q = (½ − bn)·V + a₁(uvᵀ + vuᵀ − 2pI) − (a₂ − 2b)p·U − 2dp·(uuᵀ − nI)
/// ```
///
/// The diagonal's uᵢvᵢ − p and uᵢ² − n are summed from the other two components (no
/// cancellation). About 60 operations instead of seven 3×3 products (the f64 batch kernel,
/// one thread: 29.5 → 21.9 ns per element); the oracle tests' bounds hold unchanged.
#[inline(always)]
fn products<T: Real>(c: &(Vec3<T>, T, T, T, T), v: &Vec3<T>) -> Mat3<T> {
    let (u, a1, a2, b, d) = *c;
    let n = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
    let p = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    let hv = T::HALF - b * n; // the V coefficient
    let g = (a2 - T::TWO * b) * p; // the U coefficient, negated
    let e = T::TWO * (d * p); // the U² coefficient, negated
    let two_a1 = T::TWO * a1;
    let diag =
        |j: usize, k: usize| e * (u[j] * u[j] + u[k] * u[k]) - two_a1 * (u[j] * v[j] + u[k] * v[k]);
    // Entry (i, j), i ≠ j, with V_ij = s·v_l and U_ij = s·u_l (l the third index, s = ±1).
    let off = |i: usize, j: usize, vl: T, ul: T| {
        hv * vl + a1 * (u[i] * v[j] + v[i] * u[j]) - g * ul - e * (u[i] * u[j])
    };
    [
        [diag(1, 2), off(0, 1, -v[2], -u[2]), off(0, 2, v[1], u[1])],
        [off(1, 0, v[2], u[2]), diag(0, 2), off(1, 2, -v[0], -u[0])],
        [off(2, 0, -v[1], -u[1]), off(2, 1, v[0], u[0]), diag(0, 1)],
    ]
}

#[inline(always)]
fn block<T: Real>(a: &Mat3<T>, q: &Mat3<T>) -> Mat6<T> {
    let mut m = [[T::ZERO; 6]; 6];
    for i in 0..3 {
        for j in 0..3 {
            m[i][j] = a[i][j];
            m[i + 3][j + 3] = a[i][j];
            m[i][j + 3] = q[i][j];
        }
    }
    m
}

#[inline(always)]
fn neg<T: Real>(xi: &Twist<T>) -> Twist<T> {
    [-xi[0], -xi[1], -xi[2], -xi[3], -xi[4], -xi[5]]
}

/// −J·Q·J, the top-right block of the inverses (J = J_l⁻¹(ω)), multiplied out.
#[inline(always)]
fn neg_product<T: Real>(ji: &Mat3<T>, q: &Mat3<T>) -> Mat3<T> {
    matmul(&matmul(ji, q), ji).map(|r| r.map(|x| -x))
}

/// The SE(3) Jacobian `which` of ξ on the fast path (the batch kernels' lane function), and
/// whether that applies: ω in SO(3)'s fast range (the diagonal blocks are the SO(3) Jacobians'
/// fast path, Q's coefficients [`coefficients_fast`]) and a finite top-right block, which a
/// non-finite v, |v| near MAX or θ²|v| above MAX cannot give. Branch-free. There θ < 1/eps,
/// so the inverses' block is the product (see [`left_jacobian_inv`]).
#[inline(always)]
pub(crate) fn matrix_fast<T: Real>(xi: &Twist<T>, which: Which) -> (Mat6<T>, bool) {
    // J_r(ξ) = J_l(−ξ), J_r⁻¹(ξ) = J_l⁻¹(−ξ).
    let xi = match which {
        Which::Left | Which::LeftInv => *xi,
        Which::Right | Which::RightInv => neg(xi),
    };
    let (v, w) = ([xi[0], xi[1], xi[2]], [xi[3], xi[4], xi[5]]);
    let (f, good) = jacobian_coefficients::fast(&w);
    let q = products(&coefficients_fast(&w, &f), &v);
    let good = good & all_finite(q.as_flattened());
    match which {
        Which::Left | Which::Right => {
            let j = so3::jacobian::matrix_of(&f, &w, Which::Left);
            (block(&j, &q), good)
        }
        Which::LeftInv | Which::RightInv => {
            let ji = so3::jacobian::matrix_of(&f, &w, Which::LeftInv);
            let p = neg_product(&ji, &q);
            (block(&ji, &p), good & all_finite(p.as_flattened()))
        }
    }
}

/// The SE(3) Jacobian `which` of ξ off the fast path (the batch kernels' fix-up): tiny, huge
/// or non-finite ω, a non-finite v, and blocks that overflowed.
#[cold]
pub(crate) fn matrix_slow<T: Real>(xi: &Twist<T>, which: Which) -> Mat6<T> {
    match which {
        Which::Left => left_general(xi),
        Which::Right => left_general(&neg(xi)),
        Which::LeftInv => left_inv_general(xi),
        Which::RightInv => left_inv_general(&neg(xi)),
    }
}

#[inline(always)]
fn matrix<T: Real>(xi: &Twist<T>, which: Which) -> Mat6<T> {
    let (m, good) = matrix_fast(xi, which);
    if good { m } else { matrix_slow(xi, which) }
}

/// J_l by its blocks (bitwise [`matrix_fast`] where that applies: the blocks run their own
/// fast paths first).
fn left_general<T: Real>(xi: &Twist<T>) -> Mat6<T> {
    if !finite(xi) {
        return [[T::NAN; 6]; 6];
    }
    block(&so3::left_jacobian(&[xi[3], xi[4], xi[5]]), &coupling(xi))
}

/// J_l⁻¹ by its blocks, with the closed form and the overflow handling of `overflow.rs`.
fn left_inv_general<T: Real>(xi: &Twist<T>) -> Mat6<T> {
    if !finite(xi) {
        return [[T::NAN; 6]; 6];
    }
    let w = [xi[3], xi[4], xi[5]];
    let ji = so3::left_jacobian_inv(&w);
    if norm3(&w) >= T::ONE / T::EPS {
        // The product's O(θ²|v|) intermediates leave it ≈ 0.2·θ·eps relative error: from
        // θ = 1/eps on not one digit, so the closed form (no θ² intermediates) instead.
        return block(&ji, &overflow::inverse_block_closed(xi));
    }
    let p = neg_product(&ji, &coupling(xi));
    if finite(&p) {
        return block(&ji, &p);
    }
    // |v| near MAX, or θ²|v| above MAX, overflowed in the product: from the rescaled product
    // or the closed form (module docs).
    block(&ji, &overflow::inverse_block(p, xi, &ji, coupling))
}

/// The left Jacobian of SE(3), `[[J_l(ω), Q(v, ω)], [0, J_l(ω)]]` in the (v, ω) order, so that
/// `exp(ξ + δ) ≈ exp(J_l(ξ)·δ)·exp(ξ)` (Solà et al. eq. 179; Barfoot eq. 7.85).
///
/// The diagonal blocks are [`so3::left_jacobian`]; Q is [`coupling`]. J_l(0) = I exactly.
/// Non-finite input gives all NaN.
///
/// ```
/// use expcoords::se3::left_jacobian;
/// let j = left_jacobian(&[0.0f64; 6]);
/// assert!((0..6).all(|i| (0..6).all(|k| j[i][k] == if i == k { 1.0 } else { 0.0 })));
/// ```
pub fn left_jacobian<T: Real>(xi: &Twist<T>) -> Mat6<T> {
    matrix(xi, Which::Left)
}

/// The right Jacobian of SE(3), `J_r(ξ) = J_l(−ξ)`, so that `exp(ξ + δ) ≈ exp(ξ)·exp(J_r(ξ)·δ)`.
///
/// ```
/// use expcoords::se3::{left_jacobian, right_jacobian};
/// let xi = [0.1f64, 0.2, 0.3, -0.4, 0.5, 0.6];
/// assert_eq!(right_jacobian(&xi), left_jacobian(&xi.map(|x| -x)));
/// ```
pub fn right_jacobian<T: Real>(xi: &Twist<T>) -> Mat6<T> {
    left_jacobian(&neg(xi))
}

/// The inverse of the left Jacobian, `[[J_l⁻¹(ω), −J_l⁻¹ Q J_l⁻¹], [0, J_l⁻¹(ω)]]`
/// (Barfoot eq. 7.95): `log(exp(δ)·g) ≈ log g + J_l⁻¹(log g)·δ`.
///
/// The diagonal blocks are [`so3::left_jacobian_inv`] (genuine poles at θ = 2πk, k ≥ 1: huge
/// but finite entries, no panic). The top-right block is the product as written below
/// θ = 1/eps (2⁵², f32 2²³; its error grows like 0.2·θ·eps, the order of θ's conditioning),
/// and the closed form −½V + Dθ(UV + VU) + θ²D′(u·v)U² (u = ω/θ, U = hat(u)) from there, or
/// where the product overflows (see the module docs); ±∞ only where an entry's true value
/// overflows. Non-finite input gives all NaN.
///
/// ```
/// use expcoords::se3::{left_jacobian, left_jacobian_inv};
/// let xi = [0.3f64, -1.0, 0.2, 0.5, 0.1, -0.7];
/// let (j, ji) = (left_jacobian(&xi), left_jacobian_inv(&xi));
/// let e: f64 = (0..6).map(|k| j[0][k] * ji[k][0]).sum();
/// assert!((e - 1.0).abs() < 1e-15);
/// ```
pub fn left_jacobian_inv<T: Real>(xi: &Twist<T>) -> Mat6<T> {
    matrix(xi, Which::LeftInv)
}

/// The inverse of the right Jacobian, `J_r⁻¹(ξ) = J_l⁻¹(−ξ)`:
/// `log(g·exp(δ)) ≈ log g + J_r⁻¹(log g)·δ`.
///
/// ```
/// use expcoords::se3::{left_jacobian_inv, right_jacobian_inv};
/// let xi = [0.1f64, 0.2, 0.3, -0.4, 0.5, 0.6];
/// assert_eq!(right_jacobian_inv(&xi), left_jacobian_inv(&xi.map(|x| -x)));
/// ```
pub fn right_jacobian_inv<T: Real>(xi: &Twist<T>) -> Mat6<T> {
    left_jacobian_inv(&neg(xi))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The closed form of the inverse's block agrees with the multiplied-out −J⁻¹QJ⁻¹ where the
    /// latter is accurate.
    #[test]
    fn frechet_form_matches_the_product() {
        for xi in [
            [1.0f64, -2.0, 0.5, 3.0, 2.0, -1.0],
            [0.3, 0.1, -0.7, 10.0, 1.0, 2.0],
            [1.0, 1.0, 1.0, 0.0, 0.0, 6.2],
            [-2.0, 0.5, 0.25, 40.0, -30.0, 1.0],
        ] {
            let w = [xi[3], xi[4], xi[5]];
            let ji = so3::left_jacobian_inv(&w);
            let p = matmul(&matmul(&ji, &coupling(&xi)), &ji);
            let f = overflow::frechet(&[xi[0], xi[1], xi[2]], &w);
            let scale = p.iter().flatten().fold(1.0f64, |m, x| m.max(x.abs()));
            let theta = norm3(&w);
            for i in 0..3 {
                for j in 0..3 {
                    // the product loses ~θ·eps relative to its largest entry
                    let tol = 64.0 * f64::EPSILON * theta * scale;
                    assert!((p[i][j] + f[i][j]).abs() <= tol, "{xi:?} {i}{j}");
                }
            }
        }
    }

    #[test]
    fn coefficients_match_their_defining_sums() {
        let f = |n: usize, k: usize| (1..=n + k).map(|i| i as f64).product::<f64>();
        for n in 0..14 {
            let s = if n % 2 == 0 { 1.0 } else { -1.0 };
            let c2 = s / f(2 * n + 4, 0);
            let c3 = s * (n as f64 + 1.0) / f(2 * n + 5, 0);
            assert!((C2_TAYLOR[n] - c2).abs() <= 1e-14 * c2.abs(), "{n}");
            assert!((C3_TAYLOR[n] - c3).abs() <= 1e-14 * c3.abs(), "{n}");
        }
    }

    #[test]
    fn pure_translation_and_continuity_at_switch() {
        let q = coupling(&[1.0f64, -2.0, 0.5, 0.0, 0.0, 0.0]);
        assert_eq!(q, [[0.0, -0.25, -1.0], [0.25, 0.0, -0.5], [1.0, 0.5, 0.0]]);
        let t = C23_SERIES_MAX;
        let lo = coupling(&[1.0f64, 2.0, 3.0, t.next_down(), 0.0, 0.0]);
        let hi = coupling(&[1.0f64, 2.0, 3.0, t, 0.0, 0.0]);
        for i in 0..3 {
            for j in 0..3 {
                assert!((lo[i][j] - hi[i][j]).abs() < 1e-14, "{i}{j}");
            }
        }
        let huge = coupling(&[1.0f64, 2.0, 3.0, 1e300, -1e300, 1e300]);
        assert!(huge.iter().flatten().all(|x| x.is_finite()));
    }
}
