//! Vectorised batch kernels with run-time CPU dispatch (internal).
//!
//! Each kernel runs the branch-free fast path of `exp.rs`/`log.rs`/`check.rs` in a loop over
//! blocks of 8 or 16 elements laid out as structure-of-arrays (the loop the compiler turns
//! into SIMD instructions), then recomputes with the scalar function the few lanes outside the
//! fast path (tiny, huge, non-finite, half-turn ties). The single-element functions run the
//! same fast path, so the results are bitwise those of the single-element functions. On x86-64 with AVX2 (detected at run time, so one
//! portable build is fast everywhere) the same code is compiled a second time for AVX2; Rust
//! never contracts to FMA, so both builds round identically.

#![allow(unsafe_code)]

use super::{Check, Invalid, Mat3, Vec3, check, exp, log};
use crate::Real;

/// Elements per block of the log kernel (measured: 8 for f64, 16 for f32; exp is fastest with 8
/// for both).
const fn lanes<T>() -> usize {
    if core::mem::size_of::<T>() == 4 {
        16
    } else {
        8
    }
}

#[inline(always)]
fn exp_blocks<T: Real, const LANES: usize>(w: &[Vec3<T>], out: &mut [Mat3<T>]) {
    let mut wc = w.chunks_exact(LANES);
    let mut oc = out.chunks_exact_mut(LANES);
    for (wi, oi) in (&mut wc).zip(&mut oc) {
        // Structure of arrays: the loop over lanes is what the compiler vectorises.
        let (mut x, mut y, mut z) = ([T::ZERO; LANES], [T::ZERO; LANES], [T::ZERO; LANES]);
        for i in 0..LANES {
            x[i] = wi[i][0];
            y[i] = wi[i][1];
            z[i] = wi[i][2];
        }
        let mut r = [[[T::ZERO; LANES]; 3]; 3];
        let mut t = [T::ZERO; LANES];
        for i in 0..LANES {
            let (m, ti) = exp::fast(x[i], y[i], z[i]);
            for a in 0..3 {
                for b in 0..3 {
                    r[a][b][i] = m[a][b];
                }
            }
            t[i] = ti;
        }
        for i in 0..LANES {
            oi[i] = if exp::in_fast_range(t[i]) {
                core::array::from_fn(|a| core::array::from_fn(|b| r[a][b][i]))
            } else {
                exp::slow(&wi[i])
            };
        }
    }
    for (wi, oi) in wc.remainder().iter().zip(oc.into_remainder()) {
        *oi = super::exp(wi);
    }
}

/// Outcome of one element of a checked log.
#[inline(always)]
fn log_element<T: Real>(
    r: &Mat3<T>,
    fast: Vec3<T>,
    ok: bool,
    check: Option<(T, T, T)>,
) -> Result<Vec3<T>, Invalid<T>> {
    if let Some((defect, det, tol)) = check {
        if !r.iter().flatten().all(|x| x.is_finite()) {
            return Ok([T::NAN; 3]);
        }
        if det <= T::ZERO || defect > tol {
            return Err(Invalid::NotRotation { det, defect, tol });
        }
    }
    Ok(if ok { fast } else { log::slow(r) })
}

#[inline(always)]
fn log_blocks<T: Real, const LANES: usize>(
    r: &[Mat3<T>],
    out: &mut [Vec3<T>],
    tol: Option<T>,
) -> Result<(), (usize, Invalid<T>)> {
    let mut rc = r.chunks_exact(LANES);
    let mut oc = out.chunks_exact_mut(LANES);
    let mut base = 0;
    for (ri, oi) in (&mut rc).zip(&mut oc) {
        // Structure of arrays: the loops over lanes are what the compiler vectorises.
        let mut m = [[[T::ZERO; LANES]; 3]; 3];
        for i in 0..LANES {
            for a in 0..3 {
                for b in 0..3 {
                    m[a][b][i] = ri[i][a][b];
                }
            }
        }
        let mut w = [[T::ZERO; LANES]; 3];
        let (mut qw, mut size) = ([T::ZERO; LANES], [T::ZERO; LANES]);
        for i in 0..LANES {
            let e: Mat3<T> = core::array::from_fn(|a| core::array::from_fn(|b| m[a][b][i]));
            let (wi, q, s) = log::fast(&e);
            for k in 0..3 {
                w[k][i] = wi[k];
            }
            qw[i] = q;
            size[i] = s;
        }
        let (mut defect, mut det) = ([T::ZERO; LANES], [T::ZERO; LANES]);
        if tol.is_some() {
            for i in 0..LANES {
                let e: Mat3<T> = core::array::from_fn(|a| core::array::from_fn(|b| m[a][b][i]));
                (defect[i], det[i]) = check::defect_det(&e);
            }
        }
        for i in 0..LANES {
            let fast = [w[0][i], w[1][i], w[2][i]];
            let ok = log::in_fast_range(qw[i], size[i]);
            let c = tol.map(|t| (defect[i], det[i], t));
            oi[i] = log_element(&ri[i], fast, ok, c).map_err(|e| (base + i, e))?;
        }
        base += LANES;
    }
    for (k, (ri, oi)) in rc.remainder().iter().zip(oc.into_remainder()).enumerate() {
        *oi = match tol {
            Some(t) => super::log_checked(ri, t).map_err(|e| (base + k, e))?,
            None => super::log(ri),
        };
    }
    Ok(())
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn exp_avx2<T: Real>(w: &[Vec3<T>], out: &mut [Mat3<T>]) {
    exp_blocks::<T, 8>(w, out)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn log_avx2<T: Real>(
    r: &[Mat3<T>],
    out: &mut [Vec3<T>],
    tol: Option<T>,
) -> Result<(), (usize, Invalid<T>)> {
    if lanes::<T>() == 16 {
        log_blocks::<T, 16>(r, out, tol)
    } else {
        log_blocks::<T, 8>(r, out, tol)
    }
}

#[inline]
fn has_avx2() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// `out[i] = exp(w[i])` for equal-length slices.
pub(crate) fn exp_slice<T: Real>(w: &[Vec3<T>], out: &mut [Mat3<T>]) {
    #[cfg(target_arch = "x86_64")]
    if has_avx2() {
        // SAFETY: AVX2 is available on this CPU (checked at run time just above).
        return unsafe { exp_avx2(w, out) };
    }
    exp_blocks::<T, 8>(w, out)
}

/// `out[i] = log(r[i])` (checked with `tol` when given; unchecked otherwise); the first invalid
/// element stops the loop.
pub(crate) fn log_slice<T: Real>(
    r: &[Mat3<T>],
    out: &mut [Vec3<T>],
    tol: Option<T>,
) -> Result<(), (usize, Invalid<T>)> {
    #[cfg(target_arch = "x86_64")]
    if has_avx2() {
        // SAFETY: AVX2 is available on this CPU (checked at run time just above).
        return unsafe { log_avx2(r, out, tol) };
    }
    if lanes::<T>() == 16 {
        log_blocks::<T, 16>(r, out, tol)
    } else {
        log_blocks::<T, 8>(r, out, tol)
    }
}

/// `log` under a [`Check`] mode, for slices.
pub(crate) fn log_checked_slice<T: Real>(
    r: &[Mat3<T>],
    out: &mut [Vec3<T>],
    check: Check<T>,
) -> Result<(), (usize, Invalid<T>)> {
    match check {
        Check::Raise { tol } => log_slice(r, out, Some(tol)),
        Check::Unchecked => log_slice(r, out, None),
        Check::Project => {
            for (o, m) in out.iter_mut().zip(r) {
                *o = super::log(&super::nearest_rotation(m));
            }
            Ok(())
        }
    }
}
