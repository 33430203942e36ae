//! Davenport angles: the rotation exp(θ₁n₁)·exp(θ₂n₂)·exp(θ₃n₃) about three unit axes, the
//! middle one orthogonal to the other two (Davenport 1973; Euler angles are the special case of
//! coordinate axes, see [`super::EulerSeq`]).
//!
//! One algorithm serves Euler and Davenport angles: the direct quaternion method of Bernardes &
//! Viollet (PLoS ONE 17(11), 2022), which is also scipy's, with two deliberate differences:
//! * **No threshold around the gimbal lock.** The split of θ₁ and θ₃ is a convention only at
//!   the lock itself (the quaternion components that fix it are exactly zero); everywhere else
//!   both are computed, so `from_davenport(to_davenport(R))` reproduces R to a few eps at every
//!   distance from the lock (scipy treats every matrix within 1e-7 rad of the lock as locked,
//!   which moves it by up to ~1e-7, 3e8 eps).
//! * **Angles in (−π, π]**: a half turn is +π, never −π.
//!
//! The middle angle lies in [−λ, π − λ] where λ ∈ [0, π] is the angle from n₁ to n₃ about n₂
//! (for λ < 0 in that sense the axis n₂ is reversed internally and the middle angle negated,
//! as scipy does): [0, π] for proper Euler sequences (n₃ = n₁), [−π/2, π/2] for Tait–Bryan.

use super::norm::{norm3, unit3};
use super::quaternion::{Quat, qmul, to_quat};
use super::{Mat3, Vec3, quat_matrix};
use crate::Real;
use crate::linalg::{cross, dot, finite};
use crate::poly;
use core::fmt;

/// Why three axes cannot define Davenport angles.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AxesError<T> {
    /// Axis `index` (0, 1 or 2) has zero length or a non-finite component.
    Degenerate {
        /// Which axis.
        index: usize,
    },
    /// The middle axis is not orthogonal to axis `index` (0 or 2) within the tolerance.
    NotOrthogonal {
        /// The axis that is not orthogonal to the middle one.
        index: usize,
        /// |n_index · n₂| of the normalised axes.
        dot: T,
        /// The tolerance exceeded ([`Davenport::ORTHOGONALITY_TOL`]).
        tol: T,
    },
}

impl<T: fmt::Display> fmt::Display for AxesError<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AxesError::Degenerate { index } => {
                write!(f, "axis {index} has zero length or is not finite")
            }
            AxesError::NotOrthogonal { index, dot, tol } => write!(
                f,
                "consecutive axes must be orthogonal: |n{index} . n1| = {dot} (tolerance {tol})"
            ),
        }
    }
}

impl<T: fmt::Debug + fmt::Display> core::error::Error for AxesError<T> {}

/// Three validated axes and an order: the frame in which Davenport angles are computed.
///
/// Built once per axis triple ([`Davenport::new`]) and reused for any number of rotations.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Davenport<T> {
    /// The normalised axes in the order the angles are given.
    axes: [Vec3<T>; 3],
    /// Fixed (extrinsic) axes: R = exp(θ₃n₃)·exp(θ₂n₂)·exp(θ₁n₁); else moving (intrinsic):
    /// R = exp(θ₁n₁)·exp(θ₂n₂)·exp(θ₃n₃).
    extrinsic: bool,
    /// The decomposition runs on the intrinsic product exp(α₁m₁)·exp(α₂m₂)·exp(α₃m₃):
    /// m = n (intrinsic) or m = (n₃, n₂, n₁) (extrinsic). `m1`, `m2` (reversed when λ < 0) and
    /// `mc` = m₁ × m₂.
    m1: Vec3<T>,
    m2: Vec3<T>,
    mc: Vec3<T>,
    /// (cos(λ/2), sin(λ/2)) up to a positive factor, λ ∈ [0, π].
    half: [T; 2],
    /// λ itself.
    lambda: T,
    /// Whether m₂ was reversed (the middle angle is then negated).
    flipped: bool,
}

impl<T: Real> Davenport<T> {
    /// Largest |n₁·n₂| and |n₂·n₃| accepted: 1e-7 (f64, scipy's tolerance) and 1e-6 (f32,
    /// ~8 eps32, which axes normalised in float32 meet). The decomposition assumes exact
    /// orthogonality, so `from_davenport(to_davenport(R))` is off by about this dot product.
    pub const ORTHOGONALITY_TOL: f64 = 1e-7;

    fn tol() -> T {
        if T::EPS < T::from_f64(1e-10) {
            T::from_f64(Self::ORTHOGONALITY_TOL)
        } else {
            T::from_f64(1e-6)
        }
    }

    /// The frame of the axes `axes` (any non-zero length; normalised here) in the order given
    /// by `extrinsic`. Errors: a zero or non-finite axis, or a middle axis not orthogonal to the
    /// first or the third within [`Davenport::ORTHOGONALITY_TOL`].
    ///
    /// ```
    /// use expcoords::so3::{AxesError, Davenport};
    /// let d = Davenport::new(&[[0.0f64, 0.0, 2.0], [0.0, 1.0, 0.0], [1.0, 0.0, 1.0]], false);
    /// assert!(d.is_ok()); // z, y, then an axis 45° from z about y
    /// let bad = Davenport::new(&[[1.0f64, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 0.0, 1.0]], false);
    /// assert!(matches!(bad, Err(AxesError::NotOrthogonal { index: 0, .. })));
    /// ```
    pub fn new(axes: &[Vec3<T>; 3], extrinsic: bool) -> Result<Self, AxesError<T>> {
        let mut n = [[T::ZERO; 3]; 3];
        for (index, (u, a)) in n.iter_mut().zip(axes).enumerate() {
            let ok = a.iter().all(|x| x.is_finite()) && a.iter().any(|&x| x != T::ZERO);
            if !ok {
                return Err(AxesError::Degenerate { index });
            }
            *u = unit3(a);
        }
        let tol = Self::tol();
        for index in [0, 2] {
            let dot = dot(&n[index], &n[1]).abs();
            if dot > tol {
                return Err(AxesError::NotOrthogonal { index, dot, tol });
            }
        }
        Ok(Self::from_unit(n, extrinsic))
    }

    /// The frame of unit axes whose middle one is orthogonal to the others (not checked).
    pub(crate) fn from_unit(n: [Vec3<T>; 3], extrinsic: bool) -> Self {
        let (m1, mut m2, m3) = if extrinsic {
            (n[2], n[1], n[0])
        } else {
            (n[0], n[1], n[2])
        };
        let mut mc = cross(&m1, &m2);
        // m₃ = Rot(m₂, λ)·m₁ = cos λ·m₁ + sin λ·(m₂ × m₁), so sin λ = m₁·(m₃ × m₂) (this form,
        // and λ < 0 for atan2(−0, c < 0) = −π, reproduce scipy's choice at ties such as
        // m₃ = −m₁).
        let (c, mut s) = (dot(&m3, &m1), dot(&m1, &cross(&m3, &m2)));
        let flipped = s < T::ZERO || (s == T::ZERO && s.is_sign_negative() && c < T::ZERO);
        if flipped {
            m2 = neg(&m2);
            mc = neg(&mc);
            s = T::ZERO - s;
        }
        // (1 + cos λ, sin λ) = 2cos(λ/2)·(cos(λ/2), sin(λ/2)); (sin λ, 1 − cos λ) = 2 sin(λ/2)·(…):
        // the form without cancellation.
        let half = if c >= T::ZERO {
            [T::ONE + c, s]
        } else {
            [s, T::ONE - c]
        };
        Davenport {
            axes: n,
            extrinsic,
            m1,
            m2,
            mc,
            half,
            lambda: if s == T::ZERO && c > T::ZERO {
                T::ZERO // the proper Euler sequences, without a call to atan2
            } else if c == T::ZERO {
                T::PI * T::HALF // Tait–Bryan (s = 1 after the flip); atan2(1, 0) rounds to it
            } else {
                s.atan2(c)
            },
            flipped,
        }
    }

    /// The normalised axes, in the order the angles are given.
    pub fn axes(&self) -> &[Vec3<T>; 3] {
        &self.axes
    }

    /// True for fixed (extrinsic) axes.
    pub fn extrinsic(&self) -> bool {
        self.extrinsic
    }

    /// The quaternion (w, x, y, z) of the angles, unnormalised only by rounding, from
    /// (sin, cos) of each half angle by `sincos`.
    #[inline(always)]
    fn quat_with(&self, angles: &Vec3<T>, sincos: impl Fn(T) -> (T, T)) -> Quat<T> {
        let elem = |k: usize| {
            let (s, c) = sincos(angles[k] * T::HALF);
            let n = &self.axes[k];
            [c, s * n[0], s * n[1], s * n[2]]
        };
        let (q0, q1, q2) = (elem(0), elem(1), elem(2));
        if self.extrinsic {
            qmul(&qmul(&q2, &q1), &q0)
        } else {
            qmul(&qmul(&q0, &q1), &q2)
        }
    }

    /// [`Self::quat_with`] libm's sin/cos: any finite angles.
    #[inline]
    pub(crate) fn quat(&self, angles: &Vec3<T>) -> Quat<T> {
        self.quat_with(angles, |h| h.sin_cos())
    }
}

/// [`from_davenport`]'s fast path, branch-free for the batch kernel: the compensated
/// polynomial sin/cos ([`poly::sincos_fine_any`], within 1 eps of libm) of the half angles
/// (the entries' worst error against the oracle unchanged, 2.31 eps); applies where every
/// |θₖ/2| ≤ [`SINCOS_MAX`](crate::real::Internal::SINCOS_MAX) (2^19 f64, 2^11 f32; false
/// for NaN and ±∞). Returns (R, applies).
#[inline(always)]
pub(crate) fn from_davenport_fast<T: Real>(
    frame: &Davenport<T>,
    angles: &Vec3<T>,
) -> (Mat3<T>, bool) {
    let q = frame.quat_with(angles, poly::sincos_fine_any);
    let ok = angles
        .iter()
        .fold(true, |ok, &a| ok & ((a * T::HALF).abs() <= T::SINCOS_MAX));
    (quat_matrix::matrix(q[0], q[1], q[2], q[3]), ok)
}

#[inline(always)]
fn neg<T: Real>(a: &Vec3<T>) -> Vec3<T> {
    [-a[0], -a[1], -a[2]]
}

/// x reduced to (−π, π] by an exact subtraction of 2π (rounded), for x ∈ [−2π, 2π]
/// (Sterbenz: x − 2π is exact for x ∈ [π, 4π]).
#[inline(always)]
pub(crate) fn wrap<T: Real>(x: T) -> T {
    let two_pi = T::PI + T::PI;
    if x > T::PI {
        x - two_pi
    } else if x <= -T::PI {
        x + two_pi
    } else {
        x
    }
}

/// The rotation of Davenport angles (radians): the product of the elementary quaternions
/// (cos(θₖ/2), sin(θₖ/2)·nₖ) in the order of the frame, `q₁ ⊗ q₂ ⊗ q₃` (intrinsic) or
/// `q₃ ⊗ q₂ ⊗ q₁` (extrinsic) (Solà et al. eq. 12), then its matrix (eq. 115). Any finite angles;
/// orthogonal to a few eps. Non-finite angles give NaN.
///
/// ```
/// use expcoords::so3::{exp, from_davenport, Davenport};
/// let d = Davenport::new(&[[1.0f64, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]], false).unwrap();
/// let r = from_davenport(&d, &[0.25, 0.0, 0.5]); // two turns about x add up
/// let e = exp(&[0.75, 0.0, 0.0]);
/// assert!((0..3).all(|i| (0..3).all(|j| (r[i][j] - e[i][j]).abs() < 4e-16)));
/// ```
#[inline]
pub fn from_davenport<T: Real>(frame: &Davenport<T>, angles: &Vec3<T>) -> Mat3<T> {
    let (r, fast) = from_davenport_fast(frame, angles);
    if fast {
        r
    } else {
        from_davenport_slow(frame, angles)
    }
}

/// [`from_davenport`] beyond the polynomials' range: libm's sin/cos; NaN for non-finite angles.
#[cold]
pub(crate) fn from_davenport_slow<T: Real>(frame: &Davenport<T>, angles: &Vec3<T>) -> Mat3<T> {
    if !angles.iter().all(|a| a.is_finite()) {
        return [[T::NAN; 3]; 3];
    }
    let q = frame.quat(angles);
    quat_matrix::matrix(q[0], q[1], q[2], q[3])
}

/// The Davenport angles (radians) of `r` in the frame `frame`, and whether `r` is exactly at
/// the gimbal lock.
///
/// Method (Bernardes & Viollet 2022, derived here for the intrinsic product
/// exp(α₁m₁)·exp(α₂m₂)·exp(α₃m₃) with m₃ = Rot(m₂, λ)·m₁): q = [`to_quat`]`(r)`, and
/// q' = q ⊗ (cos(λ/2), sin(λ/2)·m₂) is the quaternion of a proper sequence (m₁, m₂, m₁) with
/// middle angle φ = α₂ + λ, whose components are
///
/// ```text
///   (q'_w, q'·m₁, q'·m₂, q'·(m₁×m₂)) = (cos(φ/2)cos σ, cos(φ/2)sin σ, sin(φ/2)cos δ, sin(φ/2)sin δ)
/// ```
///
/// with σ = (α₁ + α₃)/2, δ = (α₁ − α₃)/2. Hence φ = 2·atan2(|(c, d)|, |(a, b)|) ∈ [0, π] with
/// scaled norms, σ = atan2(b, a), δ = atan2(d, c): no square root of a difference, no `acos`.
/// Each step is backward stable, so the angles reproduce `r` to a few eps at every distance
/// from the lock (the individually ill-determined σ or δ near the lock enters R multiplied by
/// the small sin(φ/2) or cos(φ/2) that makes it so).
///
/// **Gimbal lock.** Only when (c, d) is exactly zero (φ = 0) is δ undefined, and only when
/// (a, b) is exactly zero (φ = π) is σ undefined. Then the third angle in the order of the
/// frame is set to 0 and the first carries the rest (scipy's convention), and the flag is true.
/// Angles are in (−π, π]; the middle one in [−λ, π − λ] (see the module docs). Non-finite
/// input gives NaN and `false`. No validation of `r`.
///
/// Computation: away from the locks, half turns and non-finite input (`to_davenport_fast`,
/// what the batch kernel runs) the atan2 are the polynomial `atan2_pos_fine` (≤ 1 eps
/// relative) on the branch-free Shepperd quaternion; elsewhere `to_quat`, scaled norms and
/// libm's atan2.
///
/// ```
/// use expcoords::so3::{from_davenport, to_davenport_locked, Davenport};
/// let d = Davenport::new(&[[0.0f64, 0.0, 1.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], false).unwrap();
/// let (a, locked) = to_davenport_locked(&from_davenport(&d, &[0.3, 1e-200, -0.7]), &d);
/// assert!(!locked && (a[0] - 0.3).abs() < 1e-15 && (a[2] + 0.7).abs() < 1e-15);
/// let (a, locked) = to_davenport_locked(&from_davenport(&d, &[0.3, 0.0, -0.7]), &d);
/// assert!(locked && a[2] == 0.0 && (a[0] + 0.4).abs() < 1e-15);
/// ```
#[inline]
pub fn to_davenport_locked<T: Real>(r: &Mat3<T>, frame: &Davenport<T>) -> (Vec3<T>, bool) {
    let (a, fast) = to_davenport_fast(r, frame);
    if fast {
        return (a, false);
    }
    to_davenport_slow(r, frame)
}

/// atan2(y, x) ∈ (−π, π] for finite (y, x) ≠ (0, 0), neither −0: [`poly::atan2_pos_fine`] of
/// (|y|, |x|) (≤ 1 eps relative; it takes x = 0 < y), reflected to π − ψ (π as hi + lo) for
/// x < 0 and negated for y < 0, as libm's quadrants. Branch-free.
#[inline(always)]
fn atan2_any<T: Real>(y: T, x: T) -> T {
    let psi = poly::atan2_pos_fine(y.abs(), x.abs());
    let (hi, lo) = (T::TWO * T::PIO2_HILO[0], T::TWO * T::PIO2_HILO[1]);
    let t = if x < T::ZERO { (hi - psi) + lo } else { psi };
    if y < T::ZERO { -t } else { t }
}

/// q ⊗ (h0, h1·m₂) for the unit quaternion (w, v), projected on (1, m₁, m₂, m₁×m₂) using
/// m₂ × (m₁ × m₂) = m₁: the (a, b, c, d) of both paths of [`to_davenport_locked`]. `+ 0` turns
/// −0 into +0, so that atan2 never sees a signed zero.
#[inline(always)]
fn projected<T: Real>(w: T, v: &Vec3<T>, frame: &Davenport<T>) -> [T; 4] {
    let (va, vb, vc) = (dot(v, &frame.m1), dot(v, &frame.m2), dot(v, &frame.mc));
    let [h0, h1] = frame.half;
    [
        (h0 * w - h1 * vb) + T::ZERO,
        (h0 * va - h1 * vc) + T::ZERO,
        (h0 * vb + h1 * w) + T::ZERO,
        (h0 * vc + h1 * va) + T::ZERO,
    ]
}

/// The user's angles from the intrinsic (α₁, α₃) and φ: the middle angle φ − λ (negated for a
/// flipped frame), the order reversed when extrinsic. Before `wrap`.
#[inline(always)]
fn in_order<T: Real>(frame: &Davenport<T>, a1: T, a3: T, phi: T) -> Vec3<T> {
    let mid = phi - frame.lambda;
    let mid = if frame.flipped { -mid } else { mid };
    if frame.extrinsic {
        [a3, mid, a1]
    } else {
        [a1, mid, a3]
    }
}

/// [`to_davenport_locked`]'s fast path, branch-free for the batch kernel: the same method on
/// Shepperd's quaternion by selects (`quat_matrix::shepperd_fast`, normalised unscaled, as
/// `to_quat` where it scales nothing), the three atan2 by [`atan2_any`] / `atan2_pos_fine`
/// (≤ 1 eps relative; libm's ≤ 0.5 ulp) and the norms of (a, b), (c, d) unscaled. Applies where
/// every entry is finite, q_w > 0 (the canonical sign needs no tie rule), the quaternion's
/// largest component and those of (a, b) and (c, d) lie in [`SMALL`, `BIG`] (no scaling, and
/// never a lock: a lock is an exact zero pair). Returns (angles, applies).
#[inline(always)]
pub(crate) fn to_davenport_fast<T: Real>(r: &Mat3<T>, frame: &Davenport<T>) -> (Vec3<T>, bool) {
    let q = quat_matrix::shepperd_fast(r);
    let n = (((q[0] * q[0] + q[1] * q[1]) + q[2] * q[2]) + q[3] * q[3]).sqrt();
    let (w, v) = (q[0] / n, [q[1] / n, q[2] / n, q[3] / n]);
    let [a, b, c, d] = projected(w, &v, frame);
    let (sigma, delta) = (atan2_any(b, a), atan2_any(d, c));
    // norm3 of (c, d, 0) and (a, b, 0), summed as it sums them.
    let ncd = (c * c + d * d + T::ZERO * T::ZERO).sqrt();
    let nab = (a * a + b * b + T::ZERO * T::ZERO).sqrt();
    let phi = T::TWO * poly::atan2_pos_fine(ncd, nab);
    let out = in_order(frame, sigma + delta, sigma - delta, phi);
    let big = |x: T, y: T| x.abs().max(y.abs());
    let in_range = |m: T| (m >= T::SMALL) & (m <= T::BIG);
    let qm = big(q[0], q[1]).max(big(q[2], q[3]));
    let finite = r.iter().flatten().fold(true, |f, x| f & x.is_finite());
    let ok = finite & (q[0] > T::ZERO) & in_range(qm) & in_range(big(c, d)) & in_range(big(a, b));
    (out.map(wrap), ok)
}

/// [`to_davenport_locked`] outside the fast path (non-finite, half turns, the locks and their
/// tiny neighbourhoods where the norms scale): `to_quat`, scaled norms and libm's atan2.
#[cold]
pub(crate) fn to_davenport_slow<T: Real>(r: &Mat3<T>, frame: &Davenport<T>) -> (Vec3<T>, bool) {
    if !finite(r) {
        return ([T::NAN; 3], false);
    }
    let q = to_quat(r, true);
    let (w, v) = (q[0], [q[1], q[2], q[3]]);
    let [a, b, c, d] = projected(w, &v, frame);
    let sigma = b.atan2(a);
    let delta = d.atan2(c);
    let phi = T::TWO * norm3(&[c, d, T::ZERO]).atan2(norm3(&[a, b, T::ZERO]));
    let lock0 = c == T::ZERO && d == T::ZERO;
    let lock_pi = a == T::ZERO && b == T::ZERO;
    // Angles (α₁, α₃) of the intrinsic product; the user's order is reversed when extrinsic.
    let (a1, a3) = if lock0 || lock_pi {
        // The user's third angle is 0: α₃ (intrinsic) or α₁ (extrinsic).
        match (lock0, frame.extrinsic) {
            (true, false) => (T::TWO * sigma, T::ZERO),
            (true, true) => (T::ZERO, T::TWO * sigma),
            (false, false) => (T::TWO * delta, T::ZERO),
            (false, true) => (T::ZERO, -(T::TWO * delta)),
        }
    } else {
        (sigma + delta, sigma - delta)
    };
    (in_order(frame, a1, a3, phi).map(wrap), lock0 || lock_pi)
}

/// The Davenport angles of `r`: [`to_davenport_locked`] without the flag.
///
/// ```
/// use expcoords::so3::{from_davenport, to_davenport, Davenport};
/// let s = 0.5f64.sqrt();
/// let d = Davenport::new(&[[s, s, 0.0], [0.0, 0.0, 1.0], [s, -s, 0.0]], true).unwrap();
/// let a = to_davenport(&from_davenport(&d, &[0.1, -0.2, 0.3]), &d);
/// assert!((a[0] - 0.1).abs() < 1e-15 && (a[1] + 0.2).abs() < 1e-15 && (a[2] - 0.3).abs() < 1e-15);
/// ```
#[inline]
pub fn to_davenport<T: Real>(r: &Mat3<T>, frame: &Davenport<T>) -> Vec3<T> {
    to_davenport_locked(r, frame).0
}

#[cfg(test)]
mod tests {
    use super::*;

    fn max_diff(a: &Mat3<f64>, b: &Mat3<f64>) -> f64 {
        (0..9).fold(0.0, |m, k| m.max((a[k / 3][k % 3] - b[k / 3][k % 3]).abs()))
    }

    /// Axes (e₁, e₂, Rot(e₂, λ)·e₁) for λ across [0, π], both orders, middle angles across the
    /// range and at both locks: the matrix round trip holds to a few eps.
    #[test]
    fn round_trip_for_every_lambda() {
        let mut worst = 0.0f64;
        for k in 0..=16 {
            let lam = std::f64::consts::PI * k as f64 / 16.0;
            let e3 = [lam.cos(), 0.0, -lam.sin()];
            for extrinsic in [false, true] {
                let ax = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], e3];
                let ax = if extrinsic { [ax[2], ax[1], ax[0]] } else { ax };
                let d = Davenport::new(&ax, extrinsic).unwrap();
                for mid in [0.0, 1e-300, 1e-9, 0.4, 1.5, 3.0, std::f64::consts::PI] {
                    let ang = [0.7, mid - lam, -2.1];
                    let r = from_davenport(&d, &ang);
                    let back = from_davenport(&d, &to_davenport(&r, &d));
                    worst = worst.max(max_diff(&r, &back) / f64::EPSILON);
                }
            }
        }
        assert!(worst <= 4.0, "{worst}");
    }

    #[test]
    fn angle_ranges_and_half_turns() {
        let d = Davenport::new(
            &[[0.0f64, 0.0, 1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]],
            false,
        )
        .unwrap();
        // A half turn about z: +π, never −π.
        let r = [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]];
        assert_eq!(to_davenport(&r, &d), [std::f64::consts::PI, 0.0, 0.0]);
        assert_eq!(wrap(-std::f64::consts::PI), std::f64::consts::PI);
        assert_eq!(wrap(2.0 * std::f64::consts::PI), 0.0);
    }

    /// n₃ = −n₁ (λ = π): scipy's choice of angle set, values from scipy 1.17's as_davenport of
    /// exp([0.3, −0.5, 0.9]).
    #[test]
    fn antiparallel_first_and_third_axes_pick_scipys_set() {
        let r = super::super::exp(&[0.3f64, -0.5, 0.9]);
        // Written without negative zeros, as the arrays given to scipy (its choice at this tie
        // follows the sign of a zero dot product, and so does this one).
        let (x, y, z) = ([1.0f64, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
        let (mx, my, mz) = ([-1.0f64, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]);
        let cases = [
            ([x, y, mx], false, [-0.8989586, -1.02525124, -1.22843704]),
            ([z, my, mz], false, [1.00305668, 0.56295864, 0.07778232]),
            ([x, y, mx], true, [1.22843704, -1.02525124, 0.8989586]),
            ([z, my, mz], true, [3.06381033, -0.56295864, 2.13853598]),
        ];
        for (ax, extrinsic, want) in cases {
            let got = to_davenport(&r, &Davenport::new(&ax, extrinsic).unwrap());
            assert!(
                (0..3).all(|k| (got[k] - want[k]).abs() < 1e-8),
                "{ax:?} {got:?}"
            );
        }
    }

    #[test]
    fn invalid_axes_and_non_finite_input() {
        let z = [0.0f64, 0.0, 1.0];
        for (ax, want) in [
            ([[0.0; 3], z, z], AxesError::Degenerate { index: 0 }),
            (
                [z, [f64::NAN, 0.0, 0.0], z],
                AxesError::Degenerate { index: 1 },
            ),
        ] {
            assert_eq!(Davenport::new(&ax, true), Err(want));
        }
        let e = Davenport::new(&[z, [0.0, 1.0, 0.0], [0.0, 1.0, 1e-3]], true).unwrap_err();
        assert!(matches!(e, AxesError::NotOrthogonal { index: 2, .. }));
        assert!(e.to_string().contains("orthogonal"));
        let d = Davenport::new(&[z, [0.0, 1.0, 0.0], z], true).unwrap();
        let (a, locked) = to_davenport_locked(&[[f64::NAN; 3]; 3], &d);
        assert!(a.iter().all(|x| x.is_nan()) && !locked);
        assert!(from_davenport(&d, &[f64::INFINITY, 0.0, 0.0])[0][0].is_nan());
    }
}
