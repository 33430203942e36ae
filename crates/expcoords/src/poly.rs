//! Branch-free sin/cos and atan by polynomials, for the vectorised kernels (internal).
//!
//! Also the tables of the SO(3) Jacobians' coefficients C and D (fits of the same kind on
//! θ ≤ 2 and θ ≤ π; evaluated in `so3/jacobian_coefficients.rs`), with [`estrin`].
//!
//! Coefficients: near-minimax Chebyshev fits at 50 digits by `tools/coefficients.py`, in u = x²;
//! the fits' errors (2e-17 for sin's 6 terms, 1.3e-18 for cos's 6, 1.2e-18 for atan's 12 in f64;
//! 3e-11, 2e-12, 5e-10 in f32) contribute at most 0.07 ulp (f64 sin at |x| = π/4; the 7th term
//! it drops cost 3% of the exp kernel's time), so what is left is the rounding of the
//! evaluation: within 2 ulp of the correctly rounded value (tested against libm below and, end
//! to end, against the mpmath oracle by the Python suite). sin and cos are evaluated by
//! Estrin's scheme, atan by Horner's (see each).

use crate::Real;

/// Per-type coefficient tables (the `Real` impls point their hidden constants here).
pub(crate) mod f64c {

    pub(crate) const SIN: &[f64] = &[
        1.5918129294866608e-10,
        -2.5051131845003624e-08,
        2.755731610255244e-06,
        -0.00019841269836758574,
        0.008333333333330948,
        -0.16666666666666666,
    ];
    pub(crate) const COS: &[f64] = &[
        -1.1382632425521717e-11,
        2.08761462684032e-09,
        -2.7557317271729793e-07,
        2.480158729876569e-05,
        -0.0013888888888887398,
        0.041666666666666664,
    ];
    pub(crate) const ATAN: &[f64] = &[
        0.016285756855221028,
        -0.034570561981427744,
        0.04551593220626549,
        -0.05230454270650244,
        0.05878928997834775,
        -0.06666424885738255,
        0.07692296375032143,
        -0.09090908753500877,
        0.11111111105155447,
        -0.14285714285659828,
        0.19999999999999804,
        -0.3333333333333333,
    ];
    pub(crate) const JAC_C: &[f64] = &[
        7.875536227809838e-18,
        -2.808886700541814e-15,
        7.647060115184714e-13,
        -1.6059041399145683e-10,
        2.5052108351729964e-08,
        -2.755731922372389e-06,
        0.00019841269841268822,
        -0.008333333333333331,
        0.16666666666666666,
    ];
    pub(crate) const JAC_D: &[f64] = &[
        1.8155460077324026e-23,
        -6.271552299860246e-22,
        2.000623394250606e-20,
        -9.654499082448338e-20,
        7.796503395052527e-18,
        2.0193494216175814e-16,
        8.661364295559119e-15,
        3.3870845660550444e-13,
        1.3383164807589782e-11,
        5.284179761513462e-10,
        2.0876758102256323e-08,
        8.267195760011922e-07,
        3.306878306902492e-05,
        0.0013888888888888568,
        0.08333333333333333,
    ];
    pub(crate) const PIO2: [f64; 3] = [
        1.5707963267341256,
        6.077100506303966e-11,
        2.0222662487959506e-21,
    ];
    pub(crate) const PIO4: [f64; 2] = [core::f64::consts::FRAC_PI_4, 3.061616997868383e-17];
    pub(crate) const PIO2_HILO: [f64; 2] = [core::f64::consts::FRAC_PI_2, 6.123233995736766e-17];
    pub(crate) const TAN_PI_8: f64 = 0.41421356237309503;
    pub(crate) const ATAN_HALF: [f64; 2] = [0.4636476090008061, 2.2698777452961687e-17];
    pub(crate) const ATAN_MID: f64 = 0.6875;
    pub(crate) const FRAC_2_PI: f64 = core::f64::consts::FRAC_2_PI;
    pub(crate) const SINCOS_MAX: f64 = 524288.0;
}

/// f32 coefficient tables.
pub(crate) mod f32c {

    pub(crate) const SIN: &[f32] = &[2.7249926e-06, -0.00019840087, 0.008333332, -0.16666667];
    pub(crate) const COS: &[f32] = &[-2.730096e-07, 2.48006e-05, -0.0013888888, 0.041666668];
    pub(crate) const ATAN: &[f32] = &[
        0.050481386,
        -0.08624676,
        0.11071365,
        -0.14284152,
        0.19999978,
        -0.33333334,
    ];
    pub(crate) const JAC_C: &[f32] = &[
        -1.5166246e-10,
        2.5012291e-08,
        -2.7556496e-06,
        0.00019841263,
        -0.008333334,
        0.16666667,
    ];
    pub(crate) const JAC_D: &[f32] = &[
        1.0279075e-12,
        7.9417555e-16,
        6.5095496e-10,
        2.0279103e-08,
        8.282703e-07,
        3.3066834e-05,
        0.0013888899,
        0.083333336,
    ];
    pub(crate) const PIO2: [f32; 3] = [1.5708008, -4.4535846e-06, -8.705516e-10];
    pub(crate) const PIO4: [f32; 2] = [core::f32::consts::FRAC_PI_4, -2.1855694e-08];
    pub(crate) const PIO2_HILO: [f32; 2] = [core::f32::consts::FRAC_PI_2, -4.371139e-08];
    pub(crate) const TAN_PI_8: f32 = 0.41421357;
    pub(crate) const ATAN_HALF: [f32; 2] = [0.4636476, 5.0121587e-09];
    pub(crate) const ATAN_MID: f32 = 0.6875;
    pub(crate) const FRAC_2_PI: f32 = core::f32::consts::FRAC_2_PI;
    pub(crate) const SINCOS_MAX: f32 = 2048.0;
}

/// Σ c[n−1−k]·uᵏ (coefficients highest degree first) by Estrin's scheme: pairs c·u + c', then
/// pairs of those with u², u⁴, …, so the dependency chain is ⌈log₂ n⌉ + 1 multiply-adds deep
/// instead of Horner's n − 1 (the vectorised exp loop is latency-bound on it: 4% faster).
#[inline(always)]
pub(crate) fn estrin<T: Real>(u: T, c: &[T]) -> T {
    let mut t = [T::ZERO; 16]; // lowest degree first
    let (mut m, mut i) = (0, c.len());
    while i >= 2 {
        t[m] = c[i - 2] * u + c[i - 1];
        m += 1;
        i -= 2;
    }
    if i == 1 {
        t[m] = c[0];
        m += 1;
    }
    let mut x = u * u;
    while m > 1 {
        let (mut k, mut j) = (0, 0);
        while j + 1 < m {
            t[k] = t[j + 1] * x + t[j];
            k += 1;
            j += 2;
        }
        if j < m {
            t[k] = t[j];
            k += 1;
        }
        m = k;
        x = x * x;
    }
    t[0]
}

/// The polynomial with coefficients `c` (highest degree first) at `u`, by Horner's rule: the
/// library's one Horner loop (the atan below: Estrin's scheme with 12 terms measured 4× slower
/// in the log kernel, its temporaries no longer kept in registers; the Jacobians' series via
/// [`series`]).
#[inline(always)]
pub(crate) fn horner<T: Real>(u: T, c: impl IntoIterator<Item = T>) -> T {
    let mut c = c.into_iter();
    let mut acc = c.next().unwrap_or(T::ZERO);
    for k in c {
        acc = acc * u + k;
    }
    acc
}

/// Σₖ c[k]·xᵏ over the first `terms` coefficients of `c` (lowest degree first, as f64
/// literals): a truncated Taylor series of the Jacobians' coefficients, by [`horner`]. For
/// finite x this is bitwise the loop that starts from 0 (0·x + c = c).
#[inline(always)]
pub(crate) fn series<T: Real>(x: T, c: &[f64], terms: usize) -> T {
    horner(x, c[..terms].iter().rev().map(|&k| T::from_f64(k)))
}

/// (sin h, cos h) for 0 ≤ h ≤ [`SINCOS_MAX`](crate::real::Internal::SINCOS_MAX) (the caller checks the range).
///
/// k = ⌊2h/π + 1/2⌋, r = h − k·π/2 by Cody–Waite (exact), then the quadrant of k picks ±sin r,
/// ±cos r. Branch-free (the `if`s are selects), so a loop of it vectorises.
#[inline(always)]
pub(crate) fn sincos<T: Real>(h: T) -> (T, T) {
    let (one, half, two) = (T::ONE, T::HALF, T::TWO);
    let k = (h * T::FRAC_2_PI + half).floor();
    let r = ((h - k * T::PIO2[0]) - k * T::PIO2[1]) - k * T::PIO2[2];
    let u = r * r;
    let s = r + r * u * estrin(u, T::SIN);
    let c = (one - half * u) + u * u * estrin(u, T::COS);
    // Quadrant q = k mod 4 ∈ {0, 1, 2, 3}: sin h = (s, c, −s, −c)[q], cos h = (c, −s, −c, s)[q].
    let q = k - (two + two) * (k * (half * half)).floor();
    let odd = q - two * (q * half).floor(); // 0 or 1
    let (sin_r, cos_r) = if odd == one { (c, s) } else { (s, c) };
    let neg_sin = if q < two { one } else { -one }; // − for q ∈ {2, 3}
    let d = q - (one + half); // − for q ∈ {1, 2}, i.e. (q − 3/2)² < 1
    let neg_cos = if d * d < one { -one } else { one };
    (sin_r * neg_sin, cos_r * neg_cos)
}

/// (sin x, cos x) for |x| ≤ [`SINCOS_MAX`](crate::real::Internal::SINCOS_MAX), either sign:
/// [`sincos`] of |x| with sin's sign restored (odd; −0 stays −0, as libm gives). Branch-free.
#[inline(always)]
pub(crate) fn sincos_any<T: Real>(x: T) -> (T, T) {
    let (s, c) = sincos(x.abs());
    (if x.is_sign_negative() { -s } else { s }, c)
}

/// [`sincos_any`] with the largest roundings compensated, for the Euler angles (three sin/cos
/// per rotation, whose errors add up in the product): the reduced argument kept as r + rl
/// (the rounding of the second Cody–Waite step by Fast2Sum, then the third term), 1 − r²/2 as
/// hi + lo (Fast2Sum: 1 − hi is exact, r²/2 ≤ 0.31 < 1), the rounding of u = r² (Dekker's
/// product) and −rl·sin r added to lo; the rest as [`sincos`]. Within 1 eps relative of libm
/// (f64 and f32, tested below; [`sincos`]: 2). Branch-free; |x| ≤
/// [`SINCOS_MAX`](crate::real::Internal::SINCOS_MAX).
#[inline(always)]
pub(crate) fn sincos_fine_any<T: Real>(x: T) -> (T, T) {
    let (one, half, two) = (T::ONE, T::HALF, T::TWO);
    let h = x.abs();
    let k = (h * T::FRAC_2_PI + half).floor();
    // r = h − k·π/2 as r + rl: the rounding of the second Cody–Waite step kept (Fast2Sum).
    let t = h - k * T::PIO2[0];
    let r = t - k * T::PIO2[1];
    let rl = ((t - r) - k * T::PIO2[1]) - k * T::PIO2[2];
    let (u, ul) = two_product(r, r);
    let s = r + (rl + r * u * estrin(u, T::SIN));
    let hu = half * u; // exact
    let hi = one - hu;
    let lo = (one - hi) - hu; // exact: the rounding error of 1 − u/2
    // cos(r + rl) = cos r − rl·sin r + …, sin r ≈ r at this order.
    let c = hi + (((lo - half * ul) - r * rl) + u * u * estrin(u, T::COS));
    let q = k - (two + two) * (k * (half * half)).floor();
    let odd = q - two * (q * half).floor();
    let (sin_r, cos_r) = if odd == one { (c, s) } else { (s, c) };
    let neg_sin = if q < two { one } else { -one };
    let d = q - (one + half);
    let neg_cos = if d * d < one { -one } else { one };
    let sn = sin_r * neg_sin;
    (if x.is_sign_negative() { -sn } else { sn }, cos_r * neg_cos)
}

/// atan(y/x) ∈ [0, π/2] for 0 ≤ y, 0 < x, all finite (the caller checks).
///
/// With a = min/max ∈ [0, 1]: above tan(π/8), atan a = π/4 + atan((a − 1)/(a + 1)); then the
/// polynomial; then π/2 − · when y > x. The π/4 and π/2 constants are added as hi + lo.
/// Branch-free. Within 2 ulp; up to ~1.3 eps relative just above tan(π/8) (atan of the reduced
/// argument is as large as the result there), which the logarithms absorb; [`atan2_pos_fine`]
/// avoids it.
#[inline(always)]
pub(crate) fn atan2_pos<T: Real>(y: T, x: T) -> T {
    atan2_reduced::<T, false>(y, x)
}

/// [`atan2_pos`] with one more reduction, atan a = atan(1/2) + atan((2a − 1)/(2 + a)) for
/// a ∈ (tan(π/8), 11/16] (fdlibm's breakpoints): the reduced argument's atan is then at most
/// 0.3 of the result, and 2a − 1 (like a − 1 above 11/16) is exact; below tan(π/8) the rounding
/// of a = y/x is corrected. Within 1 eps relative (for SO(2)'s log, whose bound that is; in f32
/// two roundings of the last steps still reach 1.12 eps32, so f32 callers evaluate it in f64).
#[inline(always)]
pub(crate) fn atan2_pos_fine<T: Real>(y: T, x: T) -> T {
    atan2_reduced::<T, true>(y, x)
}

/// a·b = hi + lo exactly (Dekker's product without FMA: Veltkamp's split by 2^27 + 1, f32
/// 2^12 + 1; no overflow for the arguments here, |a| ≤ 1 and b finite below 2^996).
#[inline(always)]
fn two_product<T: Real>(a: T, b: T) -> (T, T) {
    let c = T::from_f64(if T::IS_F64 { 134217729.0 } else { 4097.0 });
    let split = |x: T| {
        let t = c * x;
        let hi = t - (t - x);
        (hi, x - hi)
    };
    let ((ah, al), (bh, bl)) = (split(a), split(b));
    let hi = a * b;
    let lo = ((ah * bh - hi) + ah * bl + al * bh) + al * bl;
    (hi, lo)
}

/// [`atan2_pos`] (FINE = false: bitwise the same operations as before the finer reduction
/// existed) or [`atan2_pos_fine`].
#[inline(always)]
fn atan2_reduced<T: Real, const FINE: bool>(y: T, x: T) -> T {
    let swap = x < y;
    let (num, den) = if swap { (x, y) } else { (y, x) };
    let a = num / den;
    let big = T::TAN_PI_8 < a;
    let half = FINE && big && a <= T::ATAN_MID;
    // (a − 1)/(a + 1) = (num − den)/(num + den): one division, and no rounding of a in it.
    let b = if half {
        (T::TWO * num - den) / (T::TWO * den + num)
    } else if big {
        (num - den) / (num + den)
    } else {
        a
    };
    let u = b * b;
    let tail = b * u * horner(u, T::ATAN.iter().copied());
    let p = if FINE {
        // Unreduced, a's rounding is the largest error left: add back (num − a·den)/den
        // (atan(a + δ) ≈ atan a + δ/(1 + a²); num − a·den is exact by Dekker's product).
        let (hi, lo) = two_product(a, den);
        let delta = ((num - hi) - lo) / den;
        let corr = if big { T::ZERO } else { delta / (T::ONE + u) };
        b + (tail + corr)
    } else {
        b + tail
    };
    let psi = if half {
        T::ATAN_HALF[0] + (p + T::ATAN_HALF[1])
    } else if big {
        T::PIO4[0] + (p + T::PIO4[1])
    } else {
        p
    };
    if swap {
        (T::PIO2_HILO[0] - psi) + T::PIO2_HILO[1]
    } else {
        psi
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::real::Internal;

    fn ulps(a: f64, b: f64) -> f64 {
        (a - b).abs() / (b.abs().max(f64::MIN_POSITIVE) * f64::EPSILON)
    }

    #[test]
    fn sincos_f64_within_two_ulp_of_libm() {
        let mut worst: f64 = 0.0;
        let mut h = 1e-3f64;
        while h < f64::SINCOS_MAX {
            for k in 0..64 {
                let x = h * (1.0 + k as f64 / 64.0);
                let (s, c) = sincos::<f64>(x);
                // Compare in absolute terms near zeros of sin/cos (|value| < 1e-3: 2 ulp of 1).
                let (ls, lc) = x.sin_cos();
                let es = if ls.abs() < 1e-3 {
                    (s - ls).abs() / f64::EPSILON
                } else {
                    ulps(s, ls)
                };
                let ec = if lc.abs() < 1e-3 {
                    (c - lc).abs() / f64::EPSILON
                } else {
                    ulps(c, lc)
                };
                worst = worst.max(es).max(ec);
            }
            h *= 1.37;
        }
        assert!(worst <= 2.0, "{worst}");
    }

    #[test]
    fn fine_sincos_within_one_ulp_of_libm() {
        // Relative to max(|value|, 1e-3) as above; libm is within 0.5 ulp itself.
        let (mut worst, mut worst32): (f64, f64) = (0.0, 0.0);
        for i in -40000..=40000 {
            let x = f64::from(i) * 1e-4 * 1.37;
            let (s, c) = sincos_fine_any::<f64>(x);
            let (ls, lc) = x.sin_cos();
            let e = |a: f64, b: f64| (a - b).abs() / (b.abs().max(1e-3) * f64::EPSILON);
            worst = worst.max(e(s, ls)).max(e(c, lc));
            let x32 = x as f32;
            let (s, c) = sincos_fine_any::<f32>(x32);
            let (ls, lc) = f64::from(x32).sin_cos();
            let e = |a: f32, b: f64| {
                (f64::from(a) - b).abs() / (b.abs().max(1e-3) * f64::from(f32::EPSILON))
            };
            worst32 = worst32.max(e(s, ls)).max(e(c, lc));
        }
        // Measured 1.00 (f64) and 0.60 (f32); `sincos` reaches 2.
        assert!(worst <= 1.0 && worst32 <= 1.0, "{worst} {worst32}");
    }

    #[test]
    fn sincos_f32_within_two_ulp() {
        let mut worst: f64 = 0.0;
        for i in 0..200_000 {
            let x = (i as f32) * 0.01;
            if x > f32::SINCOS_MAX {
                break;
            }
            let (s, c) = sincos::<f32>(x);
            let (ls, lc) = f64::from(x).sin_cos();
            let es = (f64::from(s) - ls).abs() / (ls.abs().max(1e-3) * f64::from(f32::EPSILON));
            let ec = (f64::from(c) - lc).abs() / (lc.abs().max(1e-3) * f64::from(f32::EPSILON));
            worst = worst.max(es).max(ec);
        }
        assert!(worst <= 2.0, "{worst}");
    }

    #[test]
    fn atan2_within_two_ulp() {
        let (mut worst, mut f32_worst): (f64, f64) = (0.0, 0.0);
        for i in 0..=4000 {
            let t = f64::from(i) / 4000.0 * core::f64::consts::FRAC_PI_2;
            for (y, x) in [
                (t.sin(), t.cos()),
                (t.sin() * 3e-5, t.cos() * 3e-5),
                (t, 1.0),
            ] {
                if x <= 0.0 {
                    continue;
                }
                let a = atan2_pos::<f64>(y, x);
                let e = y.atan2(x);
                worst = worst.max((a - e).abs() / (e.abs().max(f64::MIN_POSITIVE) * f64::EPSILON));
                let a32 = atan2_pos::<f32>(y as f32, x as f32);
                let e32 = (y as f32 as f64).atan2(x as f32 as f64);
                let r =
                    (f64::from(a32) - e32).abs() / (e32.abs().max(1e-30) * f64::from(f32::EPSILON));
                f32_worst = f32_worst.max(r);
            }
        }
        assert!(worst <= 2.0, "{worst}");
        // f32 includes the final rounding to f32 and the π/4 cancellation just above tan(π/8).
        assert!(f32_worst <= 2.0, "{f32_worst}");
    }

    #[test]
    fn fine_atan2_within_one_eps_relative() {
        // Against libm's atan2 (≤ 0.5 ulp itself), so the bound leaves room for both. (f32
        // callers evaluate it in f64: its f32 evaluation reaches 1.12 eps32 near y/x = 1.57.)
        let mut worst: f64 = 0.0;
        for i in 1..=20000 {
            let t = f64::from(i) / 20000.0 * core::f64::consts::FRAC_PI_2;
            for (y, x) in [
                (t.sin(), t.cos()),
                (t.sin() * 3e-5, t.cos() * 3e-5),
                (t, 1.0),
            ] {
                if x > 0.0 {
                    let e = y.atan2(x);
                    worst = worst.max((atan2_pos_fine::<f64>(y, x) - e).abs() / (e * f64::EPSILON));
                }
            }
        }
        assert!(worst <= 1.0, "{worst}");
    }
}
