//! The branch structure of exponential coordinates: every logarithm, the one nearest a
//! reference, and unwrapping sequences (equivalence of rotation vectors: `equivalence.rs`).
//!
//! exp is not injective (MLS §2.2, after Prop. 2.5): with R = exp(θ·u), θ ∈ [0, π], |u| = 1,
//! the logarithms of R are exactly the vectors (θ + 2πk)·u, k ∈ ℤ — negative k point along
//! −u, and k = −1 is the pair (−u, 2π − θ) of the proof of MLS Prop. 2.5. Two singular cases:
//! * θ = 0 (R = I): the axis is arbitrary, every 2πm·v with |v| = 1 is a log (spheres of radius
//!   2πm); the member functions use the documented axis (1, 0, 0) of [`super::axis_angle`].
//! * θ = π exactly: ±u give the same family; (π + 2πk)·u for k < 0 is −(π + 2π(−1 − k))·u,
//!   and it is computed that way, so `log_branch(R, −1) == −log(R)` bitwise at a half turn.
//!
//! θ + 2πk is formed without loss: 2π is not representable, so it is split into
//! hi = fl(2π) and lo = fl(2π − hi) (a Cody–Waite-style two-term split), k·hi is formed
//! exactly as a Dekker product (Veltkamp split, no FMA needed), θ is added with Knuth's
//! TwoSum and the small terms are summed last. The angle is correctly rounded but for a
//! negligible term (≤ 0.5 ulp + |k|·ulp(lo)); each component then carries one more rounding.

use super::log::scaled_unit_parts;
use super::norm::{norm3, unit3};
use super::{Mat3, Vec3, log};
use crate::Real;

/// 2π = hi + lo: hi = fl(2π), lo = fl(2π − hi), in `T`.
#[inline(always)]
fn two_pi<T: Real>() -> (T, T) {
    // 2π = 6.283185307179586 + 2.4492935982947064e-16 (f64, error ~1e-32).
    const HI64: f64 = core::f64::consts::TAU;
    const LO64: f64 = 2.449_293_598_294_706_4e-16;
    if T::IS_F64 {
        (T::from_f64(HI64), T::from_f64(LO64))
    } else {
        // fl32(2π) = 6.2831855; HI64 − fl32(2π) is exact in f64 (Sterbenz), then LO64 is added.
        let hi = HI64 as f32 as f64;
        (T::from_f64(hi), T::from_f64((HI64 - hi) + LO64))
    }
}

/// Knuth's TwoSum: s + e == a + b exactly, s = fl(a + b).
#[inline(always)]
fn two_sum<T: Real>(a: T, b: T) -> (T, T) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// Veltkamp's split: a == hi + lo, each with at most half the significand bits.
#[inline(always)]
fn split<T: Real>(a: T) -> (T, T) {
    let c = if T::IS_F64 {
        T::from_f64(134_217_729.0) // 2^27 + 1
    } else {
        T::from_f64(4097.0) // 2^12 + 1
    };
    let t = c * a;
    let hi = t - (t - a);
    (hi, a - hi)
}

/// Dekker's product: p + e == a·b exactly (no overflow or underflow), p = fl(a·b).
#[inline(always)]
fn two_prod<T: Real>(a: T, b: T) -> (T, T) {
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    (p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
}

/// θ + 2π·k for an integer-valued `k` (in `T`), to ≤ 0.5 ulp + a negligible term.
///
/// For |k| ≥ 1/eps (2^52, 2^23) the spacing of the result exceeds θ: then fl(k·hi + k·lo).
#[inline]
pub(crate) fn branch_angle<T: Real>(theta: T, k: T) -> T {
    if k == T::ZERO {
        return theta;
    }
    let (hi, lo) = two_pi::<T>();
    if k.abs() < T::ONE / T::EPS {
        let (p, e) = two_prod(k, hi);
        let (s, f) = two_sum(p, theta);
        s + (f + (e + k * lo))
    } else {
        k * hi + (theta + k * lo)
    }
}

/// Round to the nearest integer (ties to even), for finite `x`.
#[inline(always)]
fn round<T: Real>(x: T) -> T {
    let m = T::ONE / T::EPS; // 2^52 or 2^23: the spacing of floats there is 1
    if x.abs() >= m {
        x
    } else if x >= T::ZERO {
        (x + m) - m
    } else {
        (x - m) + m
    }
}

/// The one-parameter family of logarithms of one rotation: (θ + 2πk)·u.
struct Family<T> {
    /// The k = 0 member, returned bitwise.
    base: Vec3<T>,
    /// θ ≥ 0 (not necessarily ≤ π for families of a rotation vector).
    theta: T,
    /// The unit axis; (1, 0, 0) when θ = 0.
    u: Vec3<T>,
    /// Exact half turn: negative k mirror the positive ones, k ↦ −(−1 − k).
    mirror: bool,
}

impl<T: Real> Family<T> {
    /// The family of logs of `r`: θ, u from Shepperd's quaternion, base = [`log`]; `None` for
    /// non-finite input.
    fn of_rotation(r: &Mat3<T>) -> Option<Self> {
        // Scaled like log's slow path: huge (non-rotation) entries must not overflow to a NaN
        // axis (found by fuzzing).
        let (v, n, qw) = scaled_unit_parts(r)?;
        let base = log(r);
        if n == T::ZERO {
            return Some(Self {
                base,
                theta: T::ZERO,
                u: [T::ONE, T::ZERO, T::ZERO],
                mirror: false,
            });
        }
        Some(Self {
            base,
            theta: T::TWO * n.atan2(qw),
            u: unit3(&v),
            mirror: qw == T::ZERO,
        })
    }

    /// The family of the rotation vector `w`: θ = |w|, u = w/θ, base = w; `None` when not
    /// finite (or when |w| overflows).
    fn of_vector(w: &Vec3<T>) -> Option<Self> {
        let theta = norm3(w);
        if !theta.is_finite() {
            return None;
        }
        if theta == T::ZERO {
            return Some(Self {
                base: *w,
                theta,
                u: [T::ONE, T::ZERO, T::ZERO],
                mirror: false,
            });
        }
        Some(Self {
            base: *w,
            theta,
            u: unit3(w),
            mirror: false,
        })
    }

    /// The signed angle along u of member k.
    fn angle(&self, k: T) -> T {
        if self.mirror && k < T::ZERO {
            -branch_angle(self.theta, -T::ONE - k)
        } else {
            branch_angle(self.theta, k)
        }
    }

    /// Member k: (θ + 2πk)·u; k = 0 is `base` bitwise; a mirrored half turn gives −member(−1 − k).
    fn member(&self, k: T) -> Vec3<T> {
        if k == T::ZERO {
            return self.base;
        }
        if self.mirror && k < T::ZERO {
            let m = self.member(-T::ONE - k);
            return [-m[0], -m[1], -m[2]];
        }
        let a = branch_angle(self.theta, k);
        [a * self.u[0], a * self.u[1], a * self.u[2]]
    }

    /// The member nearest (Euclidean) to `reference`.
    ///
    /// |(θ + 2πk)u − r|² = (θ + 2πk − u·r)² + |r|² − (u·r)², so the best k puts the angle
    /// nearest to s = u·r: k₀ = round((s − θ)/2π), then k₀ − 1, k₀, k₀ + 1 are compared by the
    /// accurate angles; ties go to the smaller |k|. At θ = 0 (the spheres 2πm·v) the nearest
    /// point is 2πm·r/|r| with m the nearest to |r|/2π (ties to the smaller m), and r = 0 gives
    /// `base`. A non-finite reference gives NaN.
    fn nearest(&self, r: &Vec3<T>) -> Vec3<T> {
        if !(r[0].is_finite() && r[1].is_finite() && r[2].is_finite()) {
            return [T::NAN; 3];
        }
        let (hi, _) = two_pi::<T>();
        if self.theta == T::ZERO {
            let rn = norm3(r);
            if rn == T::ZERO || !rn.is_finite() {
                return if rn == T::ZERO {
                    self.base
                } else {
                    [T::NAN; 3]
                };
            }
            let m = self.best(rn, round(rn / hi), true);
            if m == T::ZERO {
                return self.base;
            }
            let a = branch_angle(T::ZERO, m);
            return [a * (r[0] / rn), a * (r[1] / rn), a * (r[2] / rn)];
        }
        let dot = |c: T| self.u[0] * (r[0] * c) + self.u[1] * (r[1] * c) + self.u[2] * (r[2] * c);
        let s = dot(T::ONE);
        // s carries a rounding error of a few eps·|r|. Once that exceeds the 2π steps (|r| ≳
        // 2π/eps), s − θ within it means member 0 is as near as any: keep `base` bitwise (the
        // candidates around k₀ would else pick a member one rounding away from `base`, so that
        // nearest_equivalent(w, w) ≠ w for |w| ≳ 1e16). Below that scale this cannot change k.
        // Near T::MAX the test runs on exactly scaled values (s itself may overflow).
        let big = self.theta > T::BIG || r.iter().any(|x| x.abs() > T::BIG);
        let (ss, ts) = if big {
            (dot(T::SCALE_DOWN), self.theta * T::SCALE_DOWN)
        } else {
            (s, self.theta)
        };
        if (ss - ts).abs() <= T::from_f64(8.0) * T::EPS * ss.abs().max(ts) {
            return self.base;
        }
        if !s.is_finite() {
            return [T::NAN; 3];
        }
        let k = self.best(s, round((s - self.theta) / hi), false);
        // A tie within rounding (a half turn whose two members are equally far from the
        // reference up to a few ulps): keep member 0, `base`, bitwise. Otherwise the rounding
        // of the member chosen decides the next call, and unwrap(unwrap(w)) flips the sign of
        // such a half turn back (found by test_unwrap_properties).
        let tie = T::from_f64(8.0) * T::EPS * (s.abs() + self.theta);
        if k != T::ZERO && (self.angle(T::ZERO) - s).abs() - (self.angle(k) - s).abs() <= tie {
            return self.base;
        }
        self.member(k)
    }

    /// The integer among k0 − 1, k0, k0 + 1 whose angle is nearest `s`; ties to smaller |k|.
    fn best(&self, s: T, k0: T, nonneg: bool) -> T {
        let mut best = k0;
        let mut dist = (self.angle(k0) - s).abs();
        for k in [k0 - T::ONE, k0 + T::ONE] {
            if nonneg && k < T::ZERO {
                continue;
            }
            let d = (self.angle(k) - s).abs();
            if d < dist || (d == dist && k.abs() < best.abs()) {
                best = k;
                dist = d;
            }
        }
        if nonneg && best < T::ZERO {
            T::ZERO
        } else {
            best
        }
    }
}

/// The k-th exponential coordinates of `r`: (θ + 2πk)·u, where θ ∈ [0, π] and u are the angle
/// and axis of [`log`] (MLS Prop. 2.5: "θ' = θ ± 2πk"; Solà et al. §4.1).
///
/// * k = 0 is [`log`] bitwise; k = −1 is the (2π − θ) solution along −u (MLS §2.2, after
///   Prop. 2.5).
/// * θ = 0 (R = I, axis arbitrary): 2πk·(1, 0, 0), the documented axis of
///   [`super::axis_angle`].
/// * θ = π exactly (q_w = 0): u follows [`log`]'s sign rule and negative k are computed as
///   −(π + 2π(−1 − k))·u, so `log_branch(r, -1) == −log(r)` bitwise.
///
/// θ + 2πk uses a two-term split of 2π, a Dekker product and TwoSum (no precision is lost
/// to the non-representable 2π): ≤ 1.5 eps relative to |w| against a 50-digit oracle, for
/// |k| up to 2^52 (f64) and 2^23 (f32) and beyond (k is converted to `T` first, exactly below
/// 2^53 and 2^24).
/// Non-finite input gives NaN; the input is not validated (see [`super::log_checked`]).
///
/// ```
/// use expcoords::so3::{exp, log, log_branch};
/// let r = exp(&[0.0f64, 0.0, 0.5]);
/// assert_eq!(log_branch(&r, 0), log(&r));
/// let w = log_branch(&r, -1); // (0.5 − 2π) along z
/// assert!((w[2] - (0.5 - 2.0 * std::f64::consts::PI)).abs() < 1e-15);
/// let i = [[1.0f64, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
/// assert_eq!(log_branch(&i, 1), [2.0 * std::f64::consts::PI, 0.0, 0.0]);
/// ```
pub fn log_branch<T: Real>(r: &Mat3<T>, k: i64) -> Vec3<T> {
    match Family::of_rotation(r) {
        Some(f) => f.member(T::from_f64(k as f64)),
        None => [T::NAN; 3],
    }
}

/// The exponential coordinates of `r` nearest (Euclidean) to `reference`, among all
/// branches (θ + 2πk)·u, k ∈ ℤ.
///
/// |(θ + 2πk)u − ref|² = (θ + 2πk − u·ref)² + |ref|² − (u·ref)²: the best k puts θ + 2πk
/// nearest to u·ref (negative k cover −u, so both signs of a half turn are considered);
/// candidates around round((u·ref − θ)/2π) are compared with the accurate angles, and ties go
/// to the smaller |k| (so a tie at θ = π returns [`log`]).
/// At θ = 0 every 2πm·v (|v| = 1) is a log: the nearest is 2πm·ref/|ref| with the best m, and
/// ref = 0 gives [`log`]. When the best k is 0 the result is [`log`] bitwise.
/// Non-finite `r` or `reference` gives NaN. This is what a continuous trajectory of exponential
/// coordinates needs: pass the previous value as `reference`.
///
/// ```
/// use expcoords::so3::{exp, log_near};
/// let pi = std::f64::consts::PI;
/// let r = exp(&[0.0f64, 0.0, 3.0]);
/// let w = log_near(&r, &[0.0, 0.0, 7.0]); // 3 + 2π is nearer to 7 than 3 is
/// assert!((w[2] - (3.0 + 2.0 * pi)).abs() < 1e-14);
/// let half = [[1.0f64, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]];
/// assert_eq!(log_near(&half, &[-3.0, 0.0, 0.0]), [-pi, 0.0, 0.0]);
/// ```
pub fn log_near<T: Real>(r: &Mat3<T>, reference: &Vec3<T>) -> Vec3<T> {
    match Family::of_rotation(r) {
        Some(f) => f.nearest(reference),
        None => [T::NAN; 3],
    }
}

/// The rotation vector equivalent to `w` (same rotation exp(w)) nearest to `reference`:
/// (|w| + 2πk)·w/|w| with the best k, `w` itself bitwise when that is k = 0.
///
/// The vector form of [`log_near`], without a round trip through the matrix: the family is
/// that of w itself (θ = |w| may exceed π). w = 0 uses the spheres 2πm·ref/|ref| as in
/// [`log_near`]. Where the rounding of w exceeds the 2π steps (|w| ≳ 2π/eps, and always when
/// |w| overflows) a member within rounding of w is w itself. Non-finite `w` or `reference`
/// gives NaN.
///
/// ```
/// use expcoords::so3::nearest_equivalent;
/// let w = [0.0f64, -3.0, 0.0];
/// assert_eq!(nearest_equivalent(&w, &[0.0, -2.0, 0.0]), w);
/// let v = nearest_equivalent(&w, &[0.0, 3.0, 0.0]);
/// assert!((v[1] - (2.0 * std::f64::consts::PI - 3.0)).abs() < 1e-15);
/// ```
pub fn nearest_equivalent<T: Real>(w: &Vec3<T>, reference: &Vec3<T>) -> Vec3<T> {
    let finite = |v: &Vec3<T>| v.iter().all(|x| x.is_finite());
    if finite(w) && finite(reference) && !norm3(w).is_finite() {
        // |w| > T::MAX: the 2π steps are far below the rounding of w, which stands for its
        // whole family (found by fuzzing: this was NaN for finite w).
        return *w;
    }
    match Family::of_vector(w) {
        Some(f) => f.nearest(reference),
        None => [T::NAN; 3],
    }
}

/// Unwraps a sequence of rotation vectors in place, like `numpy.unwrap` for angles: element 0
/// is kept, each later element is replaced by its equivalent ([`nearest_equivalent`]) nearest
/// the previous finite (already unwrapped) element, so the sequence is continuous wherever
/// the rotations are (a true continuous trajectory moves less than π per step and is then
/// recovered up to rounding). An element already nearest is kept bitwise; a non-finite element
/// becomes NaN and is skipped as a reference.
///
/// ```
/// use expcoords::so3::{exp, log, unwrap};
/// // A spin about z through two turns, sampled every 0.5 rad: the principal logs wrap at π.
/// let mut w: Vec<[f64; 3]> = (0..26).map(|i| log(&exp(&[0.0, 0.0, 0.5 * i as f64]))).collect();
/// assert!(w.iter().all(|v| v[2].abs() <= std::f64::consts::PI));
/// unwrap(&mut w);
/// assert!((0..26).all(|i| (w[i][2] - 0.5 * i as f64).abs() < 1e-13));
/// ```
pub fn unwrap<T: Real>(seq: &mut [Vec3<T>]) {
    let mut prev: Option<Vec3<T>> = None;
    for w in seq.iter_mut() {
        let finite = w.iter().all(|x| x.is_finite());
        if !finite {
            *w = [T::NAN; 3];
            continue;
        }
        if let Some(p) = prev {
            *w = nearest_equivalent(w, &p);
        }
        if w.iter().all(|x| x.is_finite()) {
            prev = Some(*w);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::exp;
    use super::*;

    const PI: f64 = std::f64::consts::PI;

    #[test]
    fn two_pi_split_is_exact_enough() {
        let (hi, lo) = two_pi::<f64>();
        assert_eq!(hi, 2.0 * PI);
        assert!(lo > 0.0 && lo < 2.5e-16);
        let (h32, l32) = two_pi::<f32>();
        assert_eq!(h32, 2.0 * std::f32::consts::PI);
        // hi32 + lo32 is 2π to |lo32|·2^-24 ≈ 1e-14, i.e. 2e-8 f32 ulps of 2π.
        assert!(((h32 as f64 + l32 as f64) - 2.0 * PI).abs() < 1.1e-14);
    }

    #[test]
    fn dekker_and_two_sum_are_exact() {
        let (p, e) = two_prod(3.0f64, 2.0 * PI);
        // 3·fl(2π) with the error term recovers the product exactly: check through scaling.
        assert_eq!(p, 3.0 * (2.0 * PI));
        assert_eq!(p - 3.0 * (2.0 * PI) + e, e);
        let (s, f) = two_sum(1.0f64, 1e-30);
        assert_eq!((s, f), (1.0, 1e-30));
    }

    #[test]
    fn branch_angle_known_values() {
        // 2π·1 rounds to fl(2π); 0.5 + 2π·(−1) to fl(0.5 − 2π) computed in higher precision.
        assert_eq!(branch_angle(0.0f64, 1.0), 2.0 * PI);
        assert_eq!(branch_angle(0.0f64, -3.0), -18.849_555_921_538_76);
        assert_eq!(branch_angle(1.5f64, 0.0), 1.5);
        // fl(π) − 2π is −3.14159265358979356… (1 ulp beyond −fl(π)).
        assert_eq!(branch_angle(PI, -1.0), -PI.next_up());
    }

    #[test]
    fn round_ties_and_large() {
        assert_eq!(round(2.4f64), 2.0);
        assert_eq!(round(-2.6f64), -3.0);
        assert_eq!(round(1e300f64), 1e300);
        assert_eq!(round(-0.3f32), 0.0);
    }

    #[test]
    fn log_branch_identity_and_half_turn() {
        let i = [[1.0f64, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        assert_eq!(log_branch(&i, 0), [0.0; 3]);
        assert_eq!(log_branch(&i, -2), [branch_angle(0.0, -2.0), 0.0, 0.0]);
        let h = [[1.0f64, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]];
        assert_eq!(log_branch(&h, 0), [PI, 0.0, 0.0]);
        assert_eq!(log_branch(&h, -1), [-PI, -0.0, -0.0]);
        assert_eq!(log_branch(&h, -2), [-(branch_angle(PI, 1.0)), -0.0, -0.0]);
        assert!(
            log_branch(&[[f64::NAN; 3]; 3], 1)
                .iter()
                .all(|x| x.is_nan())
        );
    }

    #[test]
    fn log_branch_round_trips() {
        for w in [[0.1f64, -0.2, 0.3], [1e-9, 0.0, 2e-9], [0.0, 3.0, 0.1]] {
            let r = exp(&w);
            for k in -3..=3 {
                let b = log_branch(&r, k);
                let back = exp(&b);
                for i in 0..3 {
                    for j in 0..3 {
                        assert!(
                            (back[i][j] - r[i][j]).abs() < 24.0 * f64::EPSILON,
                            "{w:?} {k}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn log_near_cases() {
        let r = exp(&[0.0f64, 0.0, 3.0]);
        assert_eq!(log_near(&r, &[0.0, 0.0, 0.0]), log(&r));
        let w = log_near(&r, &[0.0, 0.0, -4.0]);
        assert!((w[2] - (3.0 - 2.0 * PI)).abs() < 1e-15);
        // Identity: the sphere point along the reference.
        let i = [[1.0f64, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        assert_eq!(log_near(&i, &[0.0, 0.0, 0.0]), [0.0; 3]);
        assert_eq!(log_near(&i, &[0.0, 3.0, 0.0]), [0.0; 3]);
        assert_eq!(log_near(&i, &[0.0, 4.0, 0.0]), [0.0, 2.0 * PI, 0.0]);
        assert_eq!(
            log_near(&i, &[0.0, 0.0, -13.0]),
            [0.0, 0.0, -2.0 * (2.0 * PI)]
        );
        // Half turn, both signs, and the tie at reference 0.
        let h = [[-1.0f64, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]];
        assert_eq!(log_near(&h, &[0.0, -1.0, 0.0]), [-0.0, -PI, -0.0]);
        assert_eq!(log_near(&h, &[0.0, 1.0, 0.0]), [0.0, PI, 0.0]);
        assert_eq!(log_near(&h, &[5.0, 0.0, 0.0]), [0.0, PI, 0.0]);
        assert!(
            log_near(&h, &[f64::NAN, 0.0, 0.0])
                .iter()
                .all(|x| x.is_nan())
        );
        assert!(
            log_near(&h, &[f64::INFINITY, 0.0, 0.0])
                .iter()
                .all(|x| x.is_nan())
        );
        let big = log_near(&r, &[0.0, 0.0, 1e300]);
        assert!(big[2].is_finite() && (big[2] - 1e300).abs() < 1e285);
    }

    #[test]
    fn unwrap_spin_and_nan() {
        let mut w: Vec<[f64; 3]> = (0..40)
            .map(|i| log(&exp(&[0.0, -0.4 * i as f64, 0.0])))
            .collect();
        w[5] = [f64::NAN, 0.0, 0.0];
        unwrap(&mut w);
        for (i, v) in w.iter().enumerate() {
            if i == 5 {
                assert!(v.iter().all(|x| x.is_nan()));
            } else {
                assert!((v[1] + 0.4 * i as f64).abs() < 1e-13, "{i} {v:?}");
            }
        }
        // Already continuous: unchanged bitwise.
        let orig: Vec<[f32; 3]> = (0..30).map(|i| [0.3 * i as f32, 0.1, 0.0]).collect();
        let mut c = orig.clone();
        unwrap(&mut c);
        assert_eq!(c, orig);
    }

    /// Fuzz regressions: for huge |w| the rounding of u·w exceeds the 2π steps, and the
    /// candidates around k₀ picked a member one rounding away from w; |w| > MAX gave NaN.
    #[test]
    fn nearest_equivalent_of_itself_at_huge_norms() {
        for w in [
            [-1.5786285861583495e275f64, 1.9103227929888364e267, 0.0],
            [
                -1.5786285861583495e275,
                1.2519491456131638e272,
                -7.626226832124062e-181,
            ],
            [3e16, -4e16, 1.0],
            [0.0, f64::MAX, f64::MAX],
            [9.999999999444974e299, 1.0000000000000003e300, f64::MAX],
        ] {
            assert_eq!(nearest_equivalent(&w, &w), w, "{w:?}");
        }
        let w = [0.0f32, f32::MAX, -f32::MAX];
        assert_eq!(nearest_equivalent(&w, &w), w);
        let mut seq = [[1e300f64, 2e299, -3e298]; 3];
        let before = seq;
        unwrap(&mut seq);
        assert_eq!(seq, before);
        // Moderate sizes are unchanged: the guard only acts where 2π is below the rounding.
        let m = f64::MAX;
        let r = [[0.5, 5.4e-323, -m], [2.0, 3e-151, 3.0], [m, 0.1, 1e-4]];
        assert!(log_branch(&r, i64::MIN).iter().all(|x| x.is_finite()));
        let v = nearest_equivalent(&[0.0f64, -3.0, 0.0], &[0.0, 3.0, 0.0]);
        assert!((v[1] - (2.0 * PI - 3.0)).abs() < 1e-15);
    }
}
