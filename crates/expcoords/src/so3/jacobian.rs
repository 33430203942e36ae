//! Calculus on SO(3): the left and right Jacobians, their inverses and the derivative of exp
//! (Solà et al., "A micro Lie theory", arXiv:1812.01537, §IV and eqs. 143–146; MLS §2.2).
//!
//! Notation: W = hat(w), θ = |w|, and the coefficients
//!
//! ```text
//!   B = (1 − cos θ)/θ²   C = (θ − sin θ)/θ³   D = (1 − (θ/2)·cot(θ/2))/θ²
//!   J_l(w)   = I + B·W + C·W²        J_r(w)   = J_l(−w) = J_l(w)ᵀ
//!   J_l⁻¹(w) = I − W/2 + D·W²        J_r⁻¹(w) = I + W/2 + D·W²        J_l = R·J_r
//! ```
//!
//! Which Jacobian is which (first order in a small δ ∈ ℝ³, R = exp(w)):
//! * left:  `exp(w + δ) ≈ exp(J_l(w)·δ)·exp(w)` — the perturbation appears on the left;
//! * right: `exp(w + δ) ≈ exp(w)·exp(J_r(w)·δ)` — on the right.
//!
//! The inverses are the derivatives of the logarithm: `log(R·exp(δ)) ≈ log R + J_r⁻¹(log R)·δ`
//! (d log on the right is J_r⁻¹ evaluated at log R) and `log(exp(δ)·R) ≈ log R + J_l⁻¹(log R)·δ`.
//!
//! J_l⁻¹ and J_r⁻¹ have genuine poles at θ = 2πk, k ≥ 1 (there exp is not a local
//! diffeomorphism): D ~ 1/(θ·(θ − 2πk)). 2πk is not representable, so the nearest floats give
//! huge but finite entries (about 1e16 for f64, 1e7 for f32 at k = 1) with condition number
//! ≈ θ/|θ − 2πk|; an entry is ±∞ (or NaN where ∞ meets a zero component) only if sin(θ/2)
//! rounds to 0. Nothing panics. Below the first pole (θ < 2π) the inverses are smooth.
//!
//! How the coefficients B, C, D are computed without cancellation in every regime, and the
//! fast path the batch kernels vectorise (polynomial sin/cos of θ/2, polynomial C below θ = 2
//! and D below π): see `so3/jacobian_coefficients.rs`. Each function runs that fast path where
//! θ is in [`exp`]'s fast range and the general route elsewhere (tiny, huge, non-finite), so
//! its batch form (`so3::batch`) is bitwise the same. Finite input gives finite output (away from the
//! poles of the inverses).
//!
//! Accuracy against a 50-digit oracle (entrywise, |error| / max(1, |entry|)): see the
//! functions' docs; non-finite input gives an all-NaN result.

use super::jacobian_coefficients::{self, Fast, Geo};
use super::{Mat3, Vec3, exp};
use crate::Real;
use crate::linalg::cross;
use crate::simd::all_finite;

/// `q·p`, but 0 when `p` is 0 and `q` infinite (an entry that overflows must not turn the
/// exactly-zero entries of an axis-aligned w into NaN).
#[inline(always)]
fn times<T: Real>(q: T, p: T) -> T {
    if q.is_finite() || p != T::ZERO {
        q * p
    } else {
        T::ZERO
    }
}

/// I + l·hat(x) + q·hat(y)², entrywise with hat(y)² = yyᵀ − |y|²I.
///
/// The products are ordered so that negating `l` transposes the result bitwise.
#[inline(always)]
fn assemble<T: Real>(l: T, x: &Vec3<T>, q: T, y: &Vec3<T>) -> Mat3<T> {
    let one = T::ONE;
    let (y01, y02, y12) = (y[0] * y[1], y[0] * y[2], y[1] * y[2]);
    let (y00, y11, y22) = (y[0] * y[0], y[1] * y[1], y[2] * y[2]);
    let (lx0, lx1, lx2) = (l * x[0], l * x[1], l * x[2]);
    let (q01, q02, q12) = (times(q, y01), times(q, y02), times(q, y12));
    [
        [one - times(q, y11 + y22), q01 - lx2, q02 + lx1],
        [q01 + lx2, one - times(q, y00 + y22), q12 - lx0],
        [q02 - lx1, q12 + lx0, one - times(q, y00 + y11)],
    ]
}

/// (I + l·hat(x) + q·hat(y)²)·v = v + (l·x) × v + q·(y × (y × v)); l·x first, so that the
/// intermediate products cannot overflow when the result does not.
#[inline(always)]
fn apply<T: Real>(l: T, x: &Vec3<T>, q: T, y: &Vec3<T>, v: &Vec3<T>) -> Vec3<T> {
    let out = apply_direct(l, x, q, y, v);
    if out.iter().all(|c| c.is_finite()) || !v.iter().chain(y).all(|c| c.is_finite()) {
        return out;
    }
    // y×(y×v) overflowed (|y|²|v| > MAX) though the result is bounded by ~|v|: the same
    // with the unit axis u = y/|y| and the coefficient q·|y|² (order 1).
    let ny = (y[0] * y[0] + y[1] * y[1] + y[2] * y[2]).sqrt();
    let u = [y[0] / ny, y[1] / ny, y[2] / ny];
    let q2 = q * (ny * ny);
    let a = cross(&[l * x[0], l * x[1], l * x[2]], v);
    let b = cross(&u, &cross(&u, v));
    [
        v[0] + a[0] + times(q2, b[0]),
        v[1] + a[1] + times(q2, b[1]),
        v[2] + a[2] + times(q2, b[2]),
    ]
}

/// [`apply`] without its overflow fallback (the fast path: finite coefficients, and a finite
/// result, which [`fast_apply`] checks).
#[inline(always)]
fn apply_direct<T: Real>(l: T, x: &Vec3<T>, q: T, y: &Vec3<T>, v: &Vec3<T>) -> Vec3<T> {
    let a = cross(&[l * x[0], l * x[1], l * x[2]], v);
    let yv = cross(y, v);
    let b = cross(y, &yv);
    [
        v[0] + a[0] + times(q, b[0]),
        v[1] + a[1] + times(q, b[1]),
        v[2] + a[2] + times(q, b[2]),
    ]
}

#[inline(always)]
fn nan_mat<T: Real>() -> Mat3<T> {
    [[T::NAN; 3]; 3]
}

/// Which of the four Jacobians, I + l·W + q·W²: J_l (l = B, q = C), J_r (−B, C), J_l⁻¹ (−½, D),
/// J_r⁻¹ (½, D).
#[derive(Clone, Copy)]
pub(crate) enum Which {
    /// J_l.
    Left,
    /// J_r.
    Right,
    /// J_l⁻¹.
    LeftInv,
    /// J_r⁻¹.
    RightInv,
}

impl Which {
    /// (l, q) on the fast path (the quadratic terms use w itself).
    #[inline(always)]
    fn fast<T: Real>(self, f: &Fast<T>) -> (T, T) {
        match self {
            Which::Left => (f.b(), f.c()),
            Which::Right => (-f.b(), f.c()),
            Which::LeftInv => (-T::HALF, f.d()),
            Which::RightInv => (T::HALF, f.d()),
        }
    }

    /// (l, x, q, y) off the fast path: the linear term is l·hat(x), the quadratic q·hat(y)²
    /// (y scaled for huge w).
    #[inline(always)]
    fn slow<T: Real>(self, g: &Geo<T>) -> (T, Vec3<T>, T, Vec3<T>) {
        match self {
            Which::Left => (g.b(), g.s, g.c(), g.s),
            Which::Right => (-g.b(), g.s, g.c(), g.s),
            Which::LeftInv => (-T::HALF, g.w, g.d(), g.s),
            Which::RightInv => (T::HALF, g.w, g.d(), g.s),
        }
    }
}

/// The Jacobian `which` of `w` on the fast path, and whether that applies (the batch kernels'
/// lane function).
#[inline(always)]
pub(crate) fn matrix_fast<T: Real>(w: &Vec3<T>, which: Which) -> (Mat3<T>, bool) {
    let (f, good) = jacobian_coefficients::fast(w);
    (matrix_of(&f, w, which), good)
}

/// [`matrix_fast`]'s matrix from the fast geometry `f` of `w` (shared with SE(3)'s Jacobians).
#[inline(always)]
pub(crate) fn matrix_of<T: Real>(f: &Fast<T>, w: &Vec3<T>, which: Which) -> Mat3<T> {
    let (l, q) = which.fast(f);
    assemble(l, w, q, w)
}

/// The Jacobian `which` of `w` off the fast path (the batch kernels' fix-up).
#[cold]
pub(crate) fn matrix_slow<T: Real>(w: &Vec3<T>, which: Which) -> Mat3<T> {
    match Geo::new(w) {
        Some(g) => {
            let (l, x, q, y) = which.slow(&g);
            assemble(l, &x, q, &y)
        }
        None => nan_mat(),
    }
}

#[inline(always)]
fn matrix<T: Real>(w: &Vec3<T>, which: Which) -> Mat3<T> {
    let (m, good) = matrix_fast(w, which);
    if good { m } else { matrix_slow(w, which) }
}

/// `which`(w)·v on the fast path, and whether that applies: w in the fast range and a finite
/// result (which a non-finite v cannot give).
#[inline(always)]
pub(crate) fn apply_fast<T: Real>(w: &Vec3<T>, v: &Vec3<T>, which: Which) -> (Vec3<T>, bool) {
    let (f, good) = jacobian_coefficients::fast(w);
    let (l, q) = which.fast(&f);
    let y = apply_direct(l, w, q, w, v);
    (y, good & all_finite(&y))
}

/// J_l⁻¹(w)·v on the fast path for θ < π, where D is its polynomial and sin/cos are not needed
/// (the logarithm's range: SE(3)'s log). Bitwise [`apply_fast`] for [`Which::LeftInv`] where
/// both apply; false for θ ≥ π.
#[inline(always)]
pub(crate) fn inv_apply_below_pi<T: Real>(w: &Vec3<T>, v: &Vec3<T>) -> (Vec3<T>, bool) {
    let n2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
    let h = n2.sqrt() * T::HALF;
    let d = jacobian_coefficients::d_polynomial(n2);
    let y = apply_direct(-T::HALF, w, d, w, v);
    let good = h >= T::HALF * T::EXP_SERIES_MAX && h < T::HALF * T::PI;
    (y, good & all_finite(&y))
}

/// `which`(w)·v off the fast path.
#[cold]
pub(crate) fn apply_slow<T: Real>(w: &Vec3<T>, v: &Vec3<T>, which: Which) -> Vec3<T> {
    match Geo::new(w) {
        Some(g) if v.iter().all(|x| x.is_finite()) => {
            let (l, x, q, y) = which.slow(&g);
            apply(l, &x, q, &y, v)
        }
        _ => [T::NAN; 3],
    }
}

#[inline(always)]
fn apply_which<T: Real>(w: &Vec3<T>, v: &Vec3<T>, which: Which) -> Vec3<T> {
    let (y, good) = apply_fast(w, v, which);
    if good { y } else { apply_slow(w, v, which) }
}

/// The left Jacobian of SO(3): J_l(w) = I + B·W + C·W², so that
/// `exp(w + δ) ≈ exp(J_l(w)·δ)·exp(w)` (Solà et al. eq. 144; MLS §2.2).
///
/// B = ½(sin(θ/2)/(θ/2))², C = (θ − sin θ)/θ³, computed as described in
/// `so3/jacobian_coefficients.rs` (a polynomial below θ = 2 for C, scaled vectors for huge θ).
/// J_l = R·J_r, J_l(w) = J_r(w)ᵀ = J_r(−w) (bitwise), J_l(0) = I bitwise. Accuracy (|error|/max(1, |entry|), vs a 50-digit oracle):
/// measured ≤ 2.1 eps (f64) and ≤ 1.8 eps32 (f32) at every θ, of which up to ~1.2 eps is the
/// rounding of θ = |w| itself; finite for every finite w; non-finite w gives NaN.
///
/// ```
/// use expcoords::so3::left_jacobian;
/// let j = left_jacobian(&[0.0f64, 0.0, std::f64::consts::FRAC_PI_2]);
/// // B = 2/π² ... J_l·e₁ = (sin θ/θ, (1 − cos θ)/θ, 0) for w along z.
/// assert!((j[0][0] - 2.0 / std::f64::consts::PI).abs() < 1e-15);
/// assert!((j[1][0] - 2.0 / std::f64::consts::PI).abs() < 1e-15);
/// assert_eq!(left_jacobian(&[0.0f32; 3]), [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
/// ```
#[inline]
pub fn left_jacobian<T: Real>(w: &Vec3<T>) -> Mat3<T> {
    matrix(w, Which::Left)
}

/// The right Jacobian of SO(3): J_r(w) = J_l(−w) = J_l(w)ᵀ = I − B·W + C·W², so that
/// `exp(w + δ) ≈ exp(w)·exp(J_r(w)·δ)` (Solà et al. eq. 143).
///
/// Same coefficients and accuracy as [`left_jacobian`] (measured ≤ 2.1 eps, ≤ 1.8 eps32); the
/// transpose of it bitwise. dR/dw_i = R·hat(J_r·eᵢ) (see [`exp_derivative`]).
///
/// ```
/// use expcoords::so3::{left_jacobian, right_jacobian};
/// let w = [0.3f64, -1.2, 2.0];
/// let (l, r) = (left_jacobian(&w), right_jacobian(&w));
/// assert_eq!(r[0][1], l[1][0]);
/// ```
#[inline]
pub fn right_jacobian<T: Real>(w: &Vec3<T>) -> Mat3<T> {
    matrix(w, Which::Right)
}

/// The inverse of the left Jacobian: J_l⁻¹(w) = I − W/2 + D·W², the derivative of log under a
/// perturbation on the left: `log(exp(δ)·R) ≈ log R + J_l⁻¹(log R)·δ` (Solà et al. eq. 146).
///
/// D = (1 − (θ/2)cot(θ/2))/θ² by a polynomial in θ² below θ = π (a fit of its Bernoulli
/// series 1/12 + θ²/720 + θ⁴/30240 + …), then 1/θ² − 1/(2θ·tan(θ/2)), without cancellation
/// there (never (1 + cos θ)/sin θ). Poles at θ = 2πk, k ≥ 1: huge
/// finite entries next to them, ±∞ only if sin(θ/2) rounds to 0 (see the notes at the top of `src/so3/jacobian.rs`).
/// Accuracy (|error|/max(1, |entry|)): ≤ 1.3 eps (f64), ≤ 1.3 eps32 (f32) for θ ≤ π; beyond, the
/// rounding of θ = |w| is amplified by the conditioning (≈ θ/|θ − 2πk| near a pole, ≈ θ for
/// large θ) and dominates; the rest stays ≤ 0.3 eps.
///
/// ```
/// use expcoords::so3::{left_jacobian, left_jacobian_inv};
/// let w = [0.5f64, -0.25, 1.5];
/// let (j, k) = (left_jacobian(&w), left_jacobian_inv(&w));
/// let p01: f64 = (0..3).map(|m| j[0][m] * k[m][1]).sum();
/// assert!(p01.abs() < 1e-15);
/// assert_eq!(left_jacobian_inv(&[0.0f64; 3])[2][2], 1.0);
/// ```
#[inline]
pub fn left_jacobian_inv<T: Real>(w: &Vec3<T>) -> Mat3<T> {
    matrix(w, Which::LeftInv)
}

/// The inverse of the right Jacobian: J_r⁻¹(w) = I + W/2 + D·W² = J_l⁻¹(w)ᵀ, the derivative
/// of log on the right: `log(R·exp(δ)) ≈ log R + J_r⁻¹(log R)·δ` (Solà et al. eq. 145).
///
/// Same coefficient, poles (θ = 2πk, k ≥ 1) and accuracy as [`left_jacobian_inv`]; its
/// transpose bitwise.
///
/// ```
/// use expcoords::so3::right_jacobian_inv;
/// let k = right_jacobian_inv(&[0.0f64, 0.0, 1e-3]);
/// assert_eq!(k[1][0], 5e-4); // I + W/2 + D·W²: the W/2 term, exact
/// ```
#[inline]
pub fn right_jacobian_inv<T: Real>(w: &Vec3<T>) -> Mat3<T> {
    matrix(w, Which::RightInv)
}

/// The derivative of exp: `[i]` is the matrix ∂exp(w)/∂wᵢ = R·hat(J_r(w)·eᵢ)
/// (Solà et al. eq. 143 applied to the coordinate directions; MLS §2.2).
///
/// R from [`exp`] and J_r from [`right_jacobian`]; each entry is a two-term dot product of
/// a row of R and a column of J_r. Accuracy (|error|/max(1, |entry|)): measured ≤ 4 eps (f64)
/// and ≤ 3.4 eps32 (f32) up to θ = 2π, most of it the rounding of θ = |w| and the error of
/// [`exp`] (≤ 0.8 eps beyond 2× the θ-conditioning); beyond θ ≈ 10 the rounding of θ
/// (≈ θ·eps/2) is the conditioning of R, as for [`exp`]. Non-finite w gives NaN.
///
/// ```
/// use expcoords::so3::{exp_derivative, hat};
/// // At w = 0: ∂R/∂wᵢ = hat(eᵢ).
/// let d = exp_derivative(&[0.0f64; 3]);
/// assert_eq!(d[2], hat(&[0.0, 0.0, 1.0]));
/// ```
#[inline]
pub fn exp_derivative<T: Real>(w: &Vec3<T>) -> [Mat3<T>; 3] {
    let (d, good) = exp_derivative_fast(w);
    if good { d } else { exp_derivative_slow(w) }
}

/// [`exp_derivative`] on the fast path (R and J_r by theirs), and whether that applies.
#[inline(always)]
pub(crate) fn exp_derivative_fast<T: Real>(w: &Vec3<T>) -> ([Mat3<T>; 3], bool) {
    let (r, t) = exp::fast(w[0], w[1], w[2]);
    let (j, good) = matrix_fast(w, Which::Right);
    (derivative(&r, &j), good & exp::in_fast_range(t))
}

/// [`exp_derivative`] off the fast path.
#[cold]
pub(crate) fn exp_derivative_slow<T: Real>(w: &Vec3<T>) -> [Mat3<T>; 3] {
    if Geo::new(w).is_none() {
        return [nan_mat(); 3];
    }
    derivative(&super::exp(w), &matrix_slow(w, Which::Right))
}

/// [R·hat(J_r·eᵢ)]ᵢ.
#[inline(always)]
fn derivative<T: Real>(r: &Mat3<T>, j: &Mat3<T>) -> [Mat3<T>; 3] {
    core::array::from_fn(|i| {
        // R·hat(v), v = J_r·eᵢ: column c of hat(v) is v × e_c; row a of R dotted with it.
        let v = [j[0][i], j[1][i], j[2][i]];
        core::array::from_fn(|a| {
            let ra = &r[a];
            [
                ra[1] * v[2] - ra[2] * v[1],
                ra[2] * v[0] - ra[0] * v[2],
                ra[0] * v[1] - ra[1] * v[0],
            ]
        })
    })
}

/// J_l(w)·v without forming the matrix: v + B·(w × v) + C·(w × (w × v)).
///
/// Same coefficients as [`left_jacobian`]; accuracy ≤ 3 eps (f64) per component relative to
/// Σⱼ max(1, |J_ij|)·|vⱼ|, ≤ 4 eps32. NaN or ±∞ in `w` or `v` gives NaN.
///
/// ```
/// use expcoords::so3::{left_jacobian, left_jacobian_apply};
/// let (w, v) = ([0.1f64, 0.2, -0.3], [1.0, 2.0, 3.0]);
/// let j = left_jacobian(&w);
/// let jv = left_jacobian_apply(&w, &v);
/// assert!((jv[0] - (j[0][0] + 2.0 * j[0][1] + 3.0 * j[0][2])).abs() < 1e-15);
/// ```
#[inline]
pub fn left_jacobian_apply<T: Real>(w: &Vec3<T>, v: &Vec3<T>) -> Vec3<T> {
    apply_which(w, v, Which::Left)
}

/// J_r(w)·v without forming the matrix: v − B·(w × v) + C·(w × (w × v)).
///
/// Same coefficients and accuracy as [`left_jacobian_apply`].
///
/// ```
/// use expcoords::so3::{left_jacobian_apply, right_jacobian_apply};
/// let (w, v) = ([0.1f64, 0.2, -0.3], [1.0, 2.0, 3.0]);
/// assert_eq!(right_jacobian_apply(&w, &v), left_jacobian_apply(&[-0.1, -0.2, 0.3], &v));
/// ```
#[inline]
pub fn right_jacobian_apply<T: Real>(w: &Vec3<T>, v: &Vec3<T>) -> Vec3<T> {
    apply_which(w, v, Which::Right)
}

/// J_l⁻¹(w)·v without forming the matrix: v − (w × v)/2 + D·(w × (w × v)).
///
/// Same coefficient and poles as [`left_jacobian_inv`]; accuracy as [`left_jacobian_apply`].
///
/// ```
/// use expcoords::so3::{left_jacobian_apply, left_jacobian_inv_apply};
/// let (w, v) = ([0.4f64, -0.2, 0.9], [1.0, -2.0, 0.5]);
/// let back = left_jacobian_apply(&w, &left_jacobian_inv_apply(&w, &v));
/// assert!((0..3).all(|i| (back[i] - v[i]).abs() < 1e-15));
/// ```
#[inline]
pub fn left_jacobian_inv_apply<T: Real>(w: &Vec3<T>, v: &Vec3<T>) -> Vec3<T> {
    apply_which(w, v, Which::LeftInv)
}

/// J_r⁻¹(w)·v without forming the matrix: v + (w × v)/2 + D·(w × (w × v)).
///
/// Same coefficient and poles as [`right_jacobian_inv`]; accuracy as [`left_jacobian_apply`].
///
/// ```
/// use expcoords::so3::{right_jacobian_apply, right_jacobian_inv_apply};
/// let (w, v) = ([0.4f64, -0.2, 0.9], [1.0, -2.0, 0.5]);
/// let back = right_jacobian_apply(&w, &right_jacobian_inv_apply(&w, &v));
/// assert!((0..3).all(|i| (back[i] - v[i]).abs() < 1e-15));
/// ```
#[inline]
pub fn right_jacobian_inv_apply<T: Real>(w: &Vec3<T>, v: &Vec3<T>) -> Vec3<T> {
    apply_which(w, v, Which::RightInv)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::real::Internal;

    #[test]
    fn identities_bitwise() {
        for w in [
            [1e-5f64, 2e-5, -3e-6],
            [0.3, -1.2, 2.9],
            [1e9, 2.0, 3.0],
            [1e300, -1e299, 5.0],
            [5e-324, 0.0, -5e-324],
        ] {
            let m = [-w[0], -w[1], -w[2]];
            let (l, r) = (left_jacobian(&w), right_jacobian(&w));
            let (li, ri) = (left_jacobian_inv(&w), right_jacobian_inv(&w));
            assert_eq!(r, left_jacobian(&m));
            assert_eq!(ri, left_jacobian_inv(&m));
            for i in 0..3 {
                for j in 0..3 {
                    assert_eq!(l[i][j].to_bits(), r[j][i].to_bits());
                    assert_eq!(li[i][j].to_bits(), ri[j][i].to_bits());
                }
            }
        }
        let i3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        assert_eq!(left_jacobian(&[0.0f64; 3]), i3);
        assert_eq!(right_jacobian_inv(&[-0.0f64; 3]), i3);
    }

    #[test]
    fn huge_and_non_finite() {
        for w in [
            [7.741e153f64; 3],
            [1e154; 3],
            [1e300, 0.0, 0.0],
            [f64::MAX; 3],
        ] {
            for m in [
                left_jacobian(&w),
                right_jacobian(&w),
                left_jacobian_inv(&w),
                right_jacobian_inv(&w),
            ] {
                assert!(m.iter().flatten().all(|x| x.is_finite()), "{w:?}");
            }
            assert!(
                exp_derivative(&w)
                    .iter()
                    .flatten()
                    .flatten()
                    .all(|x| x.is_finite())
            );
            assert!(
                left_jacobian_inv_apply(&w, &[1e-10, 2e-10, 3e-10])
                    .iter()
                    .all(|x| x.is_finite())
            );
        }
        let j = left_jacobian(&[f32::MAX; 3]);
        assert!(j.iter().flatten().all(|x| x.is_finite()));
        // For huge θ, J_l → uuᵀ.
        // Just below the scaling switch: θ³ must not overflow (it did once).
        let j = left_jacobian(&[f64::BIG, 0.0, 0.0]);
        assert_eq!(j[0][0], 1.0);
        assert!(j[1][1].abs() < 1e-150);
        let j = left_jacobian(&[1e300f64, 0.0, 0.0]);
        assert_eq!(j[0][0], 1.0);
        assert!(j[1][1].abs() < 1e-299 && j[1][2].abs() < 1e-299);
        for w in [[f64::NAN, 0.0, 0.0], [0.0, f64::INFINITY, 0.0]] {
            assert!(left_jacobian(&w).iter().flatten().all(|x| x.is_nan()));
            assert!(
                exp_derivative(&w)
                    .iter()
                    .flatten()
                    .flatten()
                    .all(|x| x.is_nan())
            );
            assert!(
                right_jacobian_apply(&w, &[1.0, 0.0, 0.0])
                    .iter()
                    .all(|x| x.is_nan())
            );
        }
        assert!(
            left_jacobian_apply(&[1.0f64, 0.0, 0.0], &[f64::NAN, 0.0, 0.0])
                .iter()
                .all(|x| x.is_nan())
        );
    }

    #[test]
    fn overflowing_inverse_entries_are_inf_not_nan() {
        // |h·cot h| > MAX here: the true entries (1,1), (2,2) overflow, the others are finite.
        let k = left_jacobian_inv(&[1.7e308f64, 0.0, 0.0]);
        assert_eq!(k[0][0], 1.0);
        assert!(k[1][1].is_infinite() && k[2][2].is_infinite());
        assert_eq!((k[0][1], k[1][0]), (0.0, 0.0));
        assert!(k.iter().flatten().all(|x| !x.is_nan()));
    }

    #[test]
    fn near_the_pole_huge_but_finite() {
        let two_pi = 2.0 * std::f64::consts::PI;
        for t in [
            two_pi,
            two_pi.next_up(),
            two_pi.next_down(),
            4.0 * std::f64::consts::PI,
        ] {
            let k = left_jacobian_inv(&[0.0, t, 0.0]);
            assert!(k.iter().flatten().all(|x| x.is_finite()));
            assert!(k[0][0].abs() > 1e14, "{t}: {k:?}");
        }
        let t = 2.0 * std::f32::consts::PI;
        let k = right_jacobian_inv(&[t, 0.0, 0.0]);
        assert!(k.iter().flatten().all(|x| x.is_finite()) && k[1][1].abs() > 1e6);
    }

    #[test]
    #[allow(clippy::needless_range_loop)]
    fn jacobian_times_inverse_and_apply_agree() {
        for w in [
            [0.1f64, -0.2, 0.3],
            [1.0, 2.0, -0.5],
            [3.0, 0.1, 0.0],
            [5.0, 1.0, 1.0],
        ] {
            let (j, k) = (left_jacobian(&w), left_jacobian_inv(&w));
            for a in 0..3 {
                for b in 0..3 {
                    let p: f64 = (0..3).map(|m| j[a][m] * k[m][b]).sum();
                    let e = if a == b { p - 1.0 } else { p };
                    assert!(e.abs() < 64.0 * f64::EPSILON, "{w:?} {a} {b} {e}");
                }
            }
            let v = [0.7, -1.1, 0.3];
            for (m, f) in [
                (
                    left_jacobian(&w),
                    left_jacobian_apply::<f64> as fn(&_, &_) -> _,
                ),
                (right_jacobian(&w), right_jacobian_apply),
                (left_jacobian_inv(&w), left_jacobian_inv_apply),
                (right_jacobian_inv(&w), right_jacobian_inv_apply),
            ] {
                let got = f(&w, &v);
                for a in 0..3 {
                    let want: f64 = (0..3).map(|b| m[a][b] * v[b]).sum();
                    assert!((got[a] - want).abs() < 32.0 * f64::EPSILON, "{w:?}");
                }
            }
        }
    }

    #[test]
    fn exp_derivative_matches_central_differences() {
        // Smoke test only (the oracle tests are in Python).
        let w = [0.4f64, -0.7, 1.1];
        let d = exp_derivative(&w);
        let h = 1e-6;
        for i in 0..3 {
            let (mut a, mut b) = (w, w);
            a[i] += h;
            b[i] -= h;
            let (ra, rb) = (exp(&a), exp(&b));
            for r in 0..3 {
                for c in 0..3 {
                    let fd = (ra[r][c] - rb[r][c]) / (2.0 * h);
                    assert!((fd - d[i][r][c]).abs() < 1e-8);
                }
            }
        }
    }
}
