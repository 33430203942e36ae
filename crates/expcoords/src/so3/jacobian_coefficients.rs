//! The coefficients of the SO(3) Jacobians (internal; the notation of `jacobian.rs`):
//!
//! ```text
//!   B = (1 − cos θ)/θ²   C = (θ − sin θ)/θ³   D = (1 − (θ/2)·cot(θ/2))/θ²
//! ```
//!
//! How each is computed without cancellation, in every regime:
//! * B = ½·(sin(θ/2)/(θ/2))² (the half-angle form, never 1 − cos θ); below
//!   [`Real::EXP_SERIES_MAX`] (1e-4 f64, 1e-2 f32) B = 1/2 − θ²/24, truncation < eps/200.
//! * C by a polynomial in θ² below θ = 2 (a near-minimax fit, `tools/coefficients.py`: 9 terms
//!   f64, relative fit error 3e-19; 6 terms f32, 1e-11), (θ − sin θ)/θ³ above. The closed form
//!   amplifies the error of sin θ by sin θ/(θ − sin θ): 5.3× at θ = 1 (why the polynomial goes
//!   to 2), 0.83× at θ = 2 and falling; the polynomial's alternating sum is conditioned ≤ 1.5 on
//!   θ ≤ 2 (it would be 2.7 at π, why it stops at 2). C·θ² ≤ 1/6 below 1 and < 1 everywhere,
//!   so the Jacobians' entries see at most that share of C's relative error.
//! * D by a polynomial in θ² below θ = π (15 terms f64, relative fit error 1.1e-17; 8 terms
//!   f32, 1.1e-9; every term positive, so the sum is conditioned 1), above it
//!   1/θ² − 1/(2θ·tan(θ/2)) written as (1/h − cot h)/(4h), h = θ/2, which for h > π/2 is a sum
//!   of two positive terms (cot h < 0): no cancellation at all. Never (1 + cos θ)/sin θ.
//! * Huge θ (a component above [`BIG`](crate::real::Internal::BIG)): W² would overflow, so the
//!   quadratic terms use the exactly scaled vector s = w·2⁻⁶⁰⁰ and the coefficients
//!   C·2¹²⁰⁰ = (1 − sin θ/θ)/|s|², D·2¹²⁰⁰ = 1/|s|² − (h/|s|²)·cot h,
//!   B·2⁶⁰⁰ = (sin h/h)·(sin h/|s|); θ/2 is formed from |s| so it stays finite even for
//!   `[T::MAX; 3]`.
//!
//! The Jacobians run [`fast`] where it applies — θ in [`exp`](super::exp)'s fast range, where
//! sin and cos of θ/2 are the vectorised kernels' polynomials (`poly.rs`, within 2 ulp) — and
//! [`Geo`] (libm sin/cos, the scaled forms) elsewhere; both use the same polynomials for C and
//! D. On the fast path sin θ = 2·sin(θ/2)·cos(θ/2) (only C's closed form above θ = 2 needs it,
//! where its error is damped, see above).

use super::{Vec3, exp};
use crate::{Real, poly};

/// C uses its polynomial below this angle (both types).
pub(crate) const C_POLY_MAX: f64 = 2.0;

/// C = (θ − sin θ)/θ³ from θ, x = θ² and s = sin θ (θ finite and at most
/// [`BIG`](crate::real::Internal::BIG)): the polynomial below [`C_POLY_MAX`],
/// ((θ − sin θ)/θ)/θ² above (θ³ itself would overflow for θ above ~1e102). Branch-free (both
/// are formed, one is selected). The one evaluation of C: the Jacobians' and the SE(3)
/// coupling block's c₁.
#[inline(always)]
pub(crate) fn c_coefficient<T: Real>(t: T, x: T, s: T) -> T {
    let fit = poly::horner(x, T::JAC_C.iter().copied());
    let closed = (t - s) / t / x;
    if t < T::from_f64(C_POLY_MAX) {
        fit
    } else {
        closed
    }
}

/// D = (1 − h·cot h)/θ² from x = θ² and h = θ/2 with (sin h, cos h) = (`sh`, `ch`), for θ finite
/// and at most [`BIG`](crate::real::Internal::BIG): the polynomial below θ = π,
/// (1/h − cot h)/(4h) above. Branch-free.
#[inline(always)]
pub(crate) fn d_coefficient<T: Real>(x: T, h: T, sh: T, ch: T) -> T {
    let fit = d_polynomial(x);
    let closed = (T::ONE / h - ch / sh) / (T::from_f64(4.0) * h);
    // θ < π ⟺ h < π/2 (θ = 2h exactly).
    if h < T::HALF * T::PI { fit } else { closed }
}

/// D's polynomial in x = θ² (valid for θ below π), by Horner's rule (Estrin's scheme with 15
/// terms kept its temporaries in memory and the kernels from vectorising: 13 ns → 29 ns).
#[inline(always)]
pub(crate) fn d_polynomial<T: Real>(x: T) -> T {
    poly::horner(x, T::JAC_D.iter().copied())
}

/// The Jacobians' geometry and coefficients on the fast path: θ in exp's fast range, so no
/// scaling, and sin/cos of θ/2 by the polynomials. Branch-free.
#[derive(Clone, Copy)]
pub(crate) struct Fast<T> {
    /// |w|².
    pub(crate) n2: T,
    /// θ = |w|.
    pub(crate) t: T,
    /// θ/2.
    h: T,
    /// sin(θ/2).
    pub(crate) sh: T,
    /// cos(θ/2).
    pub(crate) ch: T,
}

/// The fast geometry of `w` and whether it applies (θ in [`exp::in_fast_range`]; false for
/// NaN and ±∞).
#[inline(always)]
pub(crate) fn fast<T: Real>(w: &Vec3<T>) -> (Fast<T>, bool) {
    let n2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
    let t = n2.sqrt();
    let h = t * T::HALF;
    let (sh, ch) = poly::sincos(h);
    (Fast { n2, t, h, sh, ch }, exp::in_fast_range(t))
}

impl<T: Real> Fast<T> {
    /// B.
    #[inline(always)]
    pub(crate) fn b(&self) -> T {
        let q = self.sh / self.h;
        T::HALF * (q * q)
    }

    /// C.
    #[inline(always)]
    pub(crate) fn c(&self) -> T {
        c_coefficient(self.t, self.n2, T::TWO * self.sh * self.ch)
    }

    /// D.
    #[inline(always)]
    pub(crate) fn d(&self) -> T {
        d_coefficient(self.n2, self.h, self.sh, self.ch)
    }
}

/// The geometry of one rotation vector shared by all the Jacobians, off the fast path (libm
/// sin/cos, the scaled forms for huge vectors).
#[derive(Clone, Copy)]
pub(crate) struct Geo<T> {
    /// The input.
    pub(crate) w: Vec3<T>,
    /// The vector the quadratic terms use: `w`, or `w·2⁻⁶⁰⁰` (f32: 2⁻⁷⁰) when huge.
    pub(crate) s: Vec3<T>,
    /// |s|² (underflows harmlessly to 0 for tiny w: only the series use it there).
    n2: T,
    /// |s|.
    t: T,
    /// θ/2, finite for every finite w.
    h: T,
    /// Whether `s` is scaled.
    pub(crate) huge: bool,
}

impl<T: Real> Geo<T> {
    /// `None` when a component is NaN or ±∞.
    #[inline(always)]
    pub(crate) fn new(w: &Vec3<T>) -> Option<Self> {
        let [x, y, z] = *w;
        if !(x.is_finite() && y.is_finite() && z.is_finite()) {
            return None;
        }
        let m = x.abs().max(y.abs()).max(z.abs());
        let huge = m > T::BIG;
        let (s, up) = if huge {
            (
                [x * T::SCALE_DOWN, y * T::SCALE_DOWN, z * T::SCALE_DOWN],
                T::SCALE_UP,
            )
        } else {
            (*w, T::ONE)
        };
        let n2 = s[0] * s[0] + s[1] * s[1] + s[2] * s[2];
        let t = n2.sqrt();
        Some(Geo {
            w: *w,
            s,
            n2,
            t,
            h: t * (up * T::HALF),
            huge,
        })
    }

    /// B scaled to multiply `s`: B·hat(w) = b·hat(s).
    #[inline(always)]
    pub(crate) fn b(&self) -> T {
        if self.huge {
            let sh = self.h.sin_cos().0;
            return (sh / self.h) * (sh / self.t);
        }
        if self.t < T::EXP_SERIES_MAX {
            return T::HALF - self.n2 / T::from_f64(24.0);
        }
        let q = self.h.sin_cos().0 / self.h;
        T::HALF * (q * q)
    }

    /// C scaled to multiply hat(s)²: C·W² = c·hat(s)².
    #[inline(always)]
    pub(crate) fn c(&self) -> T {
        if self.huge {
            let (sh, ch) = self.h.sin_cos();
            return (T::ONE - sh * ch / self.h) / self.n2;
        }
        c_coefficient(self.t, self.n2, self.t.sin_cos().0)
    }

    /// D scaled to multiply hat(s)²: D·W² = d·hat(s)².
    #[inline(always)]
    pub(crate) fn d(&self) -> T {
        let (sh, ch) = self.h.sin_cos();
        if self.huge {
            // (1 − h·cot h)/|s|², split so that h·cot h (up to ~θ) cannot overflow first.
            return T::ONE / self.n2 - (self.h / self.n2) * (ch / sh);
        }
        d_coefficient(self.n2, self.h, sh, ch)
    }
}

/// θ·C(θ) = (θ − sin θ)/θ² for a scalar angle (odd in θ), with this module's polynomial/closed
/// form switch; shared with the SE(2) Jacobians. NaN for a non-finite θ. Above
/// [`BIG`](crate::real::Internal::BIG) the scaled coefficient C·2¹²⁰⁰ (f32: 2¹⁴⁰) is brought
/// back as (θ·2⁻⁶⁰⁰)·(C·2¹²⁰⁰)·2⁻⁶⁰⁰, so that the result (≈ 1/θ) neither overflows nor keeps
/// the scale.
#[inline]
pub(crate) fn theta_c_coefficient<T: Real>(theta: T) -> T {
    Geo::new(&[T::ZERO, T::ZERO, theta]).map_or(T::NAN, |g| {
        if g.huge {
            theta * T::SCALE_DOWN * g.c() * T::SCALE_DOWN
        } else {
            theta * g.c()
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::real::Internal;

    /// Reference coefficients in f64 far from every switch point (tests only; the Python
    /// suite compares against a 50-digit mpmath oracle).
    fn c_ref(t: f64) -> f64 {
        (t - t.sin()) / (t * t * t)
    }

    fn d_ref(t: f64) -> f64 {
        (1.0 - (t / 2.0) / (t / 2.0).tan()) / (t * t)
    }

    fn g64(t: f64) -> Geo<f64> {
        Geo::new(&[t, 0.0, 0.0]).unwrap()
    }

    fn g32(t: f32) -> Geo<f32> {
        Geo::new(&[t, 0.0, 0.0]).unwrap()
    }

    fn f64_fast(t: f64) -> Fast<f64> {
        fast(&[0.0, t, 0.0]).0
    }

    #[test]
    fn both_sides_of_each_switch_agree() {
        // The polynomial just below and the closed form just above differ by rounding only.
        let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
        let (c0, d0) = (C_POLY_MAX, std::f64::consts::PI);
        for (lo, hi) in [(c0.next_down(), c0), (c0.next_down(), c0.next_up())] {
            assert!(rel(g64(lo).c(), g64(hi).c()) <= 3.0 * f64::EPSILON);
            assert!(rel(f64_fast(lo).c(), f64_fast(hi).c()) <= 3.0 * f64::EPSILON);
        }
        for (lo, hi) in [(d0.next_down(), d0), (d0, d0.next_up())] {
            assert!(rel(g64(lo).d(), g64(hi).d()) <= 4.0 * f64::EPSILON);
            assert!(rel(f64_fast(lo).d(), f64_fast(hi).d()) <= 4.0 * f64::EPSILON);
        }
        let rel = |a: f32, b: f32| ((a - b).abs() / b.abs()) as f64;
        let e = f32::EPSILON as f64;
        let (c0, d0) = (C_POLY_MAX as f32, std::f32::consts::PI);
        assert!(rel(g32(c0.next_down()).c(), g32(c0.next_up()).c()) <= 4.0 * e);
        assert!(rel(g32(d0.next_down()).d(), g32(d0.next_up()).d()) <= 4.0 * e);
    }

    #[test]
    fn polynomials_match_the_closed_forms_where_those_are_exact() {
        // Away from cancellation (θ ≥ 0.5 for C and D in f64, a loose check: the oracle
        // comparison is in Python) the fits agree with the closed forms to a few eps.
        for k in 1..=40 {
            let t = 0.025 * k as f64 * C_POLY_MAX;
            let c = poly::estrin(t * t, f64::JAC_C);
            let tol = if t > 0.5 { 8.0 } else { 64.0 / (t * t) };
            assert!((c - c_ref(t)).abs() <= tol * f64::EPSILON * c, "C {t}");
            let s = 0.025 * k as f64 * std::f64::consts::PI;
            let d = poly::estrin(s * s, f64::JAC_D);
            let tol = if s > 1.0 { 8.0 } else { 64.0 / (s * s) };
            assert!((d - d_ref(s)).abs() <= tol * f64::EPSILON * d, "D {s}");
        }
        assert_eq!(poly::estrin(0.0, f64::JAC_C), 1.0 / 6.0);
        assert_eq!(poly::estrin(0.0, f64::JAC_D), 1.0 / 12.0);
    }
}
