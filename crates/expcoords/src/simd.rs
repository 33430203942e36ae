//! The machinery every vectorised batch kernel shares (internal): the block loop over
//! structure-of-arrays lanes with fix-up lanes, and the three builds chosen at run time.
//!
//! A kernel is an element function split in two:
//! * `fast`: a branch-free path (its `if`s are selects) valid for the common inputs, returning
//!   the result and whether it applies; a loop over lanes of it is what the compiler turns into
//!   SIMD instructions;
//! * `slow`: the scalar function itself, for the lanes where `fast` does not apply (tiny, huge,
//!   non-finite, ties, failed checks). The scalar function runs `fast` first and `slow`'s own
//!   cases after it, so every batch result is bitwise the scalar function's.
//!
//! [`blocks`] runs `fast` over blocks of `L` elements laid out as structure of arrays, then
//! recomputes the lanes it rejected with `slow`; the `kernel!` macro compiles one generic block
//! loop three times — the portable baseline (SSE2 on x86-64, NEON on aarch64), AVX2, AVX-512F —
//! with per-build and per-type lane counts, and calls the best build this CPU has. All builds do
//! the same IEEE operations in the same order (Rust never contracts to FMA, and `sqrt`,
//! division and `floor` are correctly rounded in every instruction set), so they round
//! identically; `kernel!` also lists the builds for the tests, which compare each one bitwise
//! with the scalar functions.
//!
//! Inputs and outputs are slices of flat arrays (`[T; 9]` for a 3×3 matrix, see [`flat`]);
//! a kernel with fewer than three inputs passes [`none`] for the others.

use crate::Real;
use alloc::{vec, vec::Vec};

/// The elements a staged kernel passes from one stage to the next in a stack buffer (a
/// multiple of every lane count, so the stages see whole blocks).
pub(crate) const CHUNK: usize = 64;

/// The instruction sets this CPU has (std caches the detection; a check is a load). Without
/// the `std` feature there is no run-time detection: the ones the target enables at compile
/// time (`-C target-feature=+avx2`), else the portable build.
#[derive(Clone, Copy)]
pub(crate) enum Isa {
    /// The portable build.
    Baseline,
    /// AVX2 (x86-64).
    #[cfg(target_arch = "x86_64")]
    Avx2,
    /// AVX-512F (x86-64; implies AVX2).
    #[cfg(target_arch = "x86_64")]
    Avx512,
}

/// The best build this CPU runs.
#[inline]
pub(crate) fn isa() -> Isa {
    #[cfg(all(target_arch = "x86_64", feature = "std"))]
    {
        if std::is_x86_feature_detected!("avx512f") {
            return Isa::Avx512;
        }
        if std::is_x86_feature_detected!("avx2") {
            return Isa::Avx2;
        }
    }
    #[cfg(all(target_arch = "x86_64", not(feature = "std")))]
    {
        if cfg!(target_feature = "avx512f") {
            return Isa::Avx512;
        }
        if cfg!(target_feature = "avx2") {
            return Isa::Avx2;
        }
    }
    Isa::Baseline
}

/// `n` elements of width 0: the unused inputs of a kernel with fewer than three (no memory is
/// allocated for zero-sized elements, so leaking the vector leaks nothing).
#[inline(always)]
pub(crate) fn none<T: Real>(n: usize) -> &'static [[T; 0]] {
    Vec::leak(vec![[]; n])
}

/// Slices of nested fixed-size arrays viewed as slices of flat arrays (the same memory).
pub(crate) trait Flat<T> {
    /// `[[T; 3]; 3]` → `[T; 9]`, `[[T; 4]; 4]` → `[T; 16]`, `[T; K]` → itself, per element.
    fn flat<const K: usize>(&self) -> &[[T; K]];
    /// The mutable view.
    fn flat_mut<const K: usize>(&mut self) -> &mut [[T; K]];
}

impl<T, const N: usize> Flat<T> for [[T; N]] {
    #[inline(always)]
    fn flat<const K: usize>(&self) -> &[[T; K]] {
        let (c, rest) = self.as_flattened().as_chunks::<K>();
        debug_assert!(rest.is_empty());
        c
    }
    #[inline(always)]
    fn flat_mut<const K: usize>(&mut self) -> &mut [[T; K]] {
        self.as_flattened_mut().as_chunks_mut::<K>().0
    }
}

impl<T, const N: usize, const M: usize> Flat<T> for [[[T; N]; M]] {
    #[inline(always)]
    fn flat<const K: usize>(&self) -> &[[T; K]] {
        self.as_flattened().flat::<K>()
    }
    #[inline(always)]
    fn flat_mut<const K: usize>(&mut self) -> &mut [[T; K]] {
        self.as_flattened_mut().flat_mut::<K>()
    }
}

/// A row-major 3×3 matrix as 9 scalars.
#[inline(always)]
pub(crate) fn m9<T: Copy>(m: &[[T; 3]; 3]) -> [T; 9] {
    [
        m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2],
    ]
}

/// 9 scalars as a row-major 3×3 matrix.
#[inline(always)]
pub(crate) fn mat3<T: Copy>(m: &[T; 9]) -> [[T; 3]; 3] {
    [[m[0], m[1], m[2]], [m[3], m[4], m[5]], [m[6], m[7], m[8]]]
}

/// True when every value is finite, without branches (`&`, not `&&`).
#[inline(always)]
pub(crate) fn all_finite<T: Real>(x: &[T]) -> bool {
    x.iter().fold(true, |all, v| all & v.is_finite())
}

/// One kernel's element function of up to three inputs (flat arrays of `A`, `B`, `C` values;
/// an unused one has width 0) and `M` output values, in the two parts [`blocks`] runs.
///
/// Every impl marks `fast` `#[inline(always)]`: the block loop must see its body to vectorise
/// it (a closure here was not inlined, and ran as a scalar call compiled without the build's
/// instruction set).
pub(crate) trait Lane<T: Real, const A: usize, const B: usize, const C: usize, const M: usize> {
    /// Why `slow` rejects an element (`Infallible` for total functions).
    type Error;
    /// The branch-free path, and whether it applies to this element.
    fn fast(&self, a: &[T; A], b: &[T; B], c: &[T; C]) -> ([T; M], bool);
    /// A further test of the input that `fast` must pass (a validation), run in a lane loop of
    /// its own: a loop with fewer live values than one running both (the checked log: 25% faster).
    #[inline(always)]
    fn accept(&self, _a: &[T; A], _b: &[T; B], _c: &[T; C]) -> bool {
        true
    }
    /// The scalar function, for the elements `fast` does not apply to.
    fn slow(&self, a: &[T; A], b: &[T; B], c: &[T; C]) -> Result<[T; M], Self::Error>;
}

/// `out[i] = f(a[i], b[i], c[i])` over equal-length slices (the callers check), where the
/// element function `f` is `k.fast` where it applies and `k.slow` elsewhere; stops at the first
/// element `slow` rejects, with its index.
///
/// Blocks of `L` elements are transposed to structure of arrays, `fast` runs over the lanes (the
/// loop that vectorises) into a structure-of-arrays result, which is transposed back; only when
/// a lane was rejected are those lanes recomputed by `slow`. The remainder runs element by
/// element, the same way.
#[inline(always)]
pub(crate) fn blocks<
    T: Real,
    K: Lane<T, A, B, C, M>,
    const L: usize,
    const A: usize,
    const B: usize,
    const C: usize,
    const M: usize,
>(
    k: &K,
    a: &[[T; A]],
    b: &[[T; B]],
    c: &[[T; C]],
    out: &mut [[T; M]],
) -> Result<(), (usize, K::Error)> {
    let mut ac = a.chunks_exact(L);
    let mut bc = b.chunks_exact(L);
    let mut cc = c.chunks_exact(L);
    let mut oc = out.chunks_exact_mut(L);
    let mut base = 0;
    for (((ai, bi), ci), oi) in (&mut ac).zip(&mut bc).zip(&mut cc).zip(&mut oc) {
        // Structure of arrays: the loop over lanes below is what the compiler vectorises.
        let mut sa = [[T::ZERO; L]; A];
        let mut sb = [[T::ZERO; L]; B];
        let mut sc = [[T::ZERO; L]; C];
        for i in 0..L {
            for j in 0..A {
                sa[j][i] = ai[i][j];
            }
            for j in 0..B {
                sb[j][i] = bi[i][j];
            }
            for j in 0..C {
                sc[j][i] = ci[i][j];
            }
        }
        let mut so = [[T::ZERO; L]; M];
        let mut good = [false; L];
        for i in 0..L {
            let x: [T; A] = core::array::from_fn(|j| sa[j][i]);
            let y: [T; B] = core::array::from_fn(|j| sb[j][i]);
            let z: [T; C] = core::array::from_fn(|j| sc[j][i]);
            let (o, g) = k.fast(&x, &y, &z);
            for j in 0..M {
                so[j][i] = o[j];
            }
            good[i] = g;
        }
        for i in 0..L {
            let x: [T; A] = core::array::from_fn(|j| sa[j][i]);
            let y: [T; B] = core::array::from_fn(|j| sb[j][i]);
            let z: [T; C] = core::array::from_fn(|j| sc[j][i]);
            good[i] &= k.accept(&x, &y, &z);
        }
        for i in 0..L {
            oi[i] = core::array::from_fn(|j| so[j][i]);
        }
        if !good.iter().fold(true, |all, &g| all & g) {
            for i in 0..L {
                if !good[i] {
                    oi[i] = k.slow(&ai[i], &bi[i], &ci[i]).map_err(|e| (base + i, e))?;
                }
            }
        }
        base += L;
    }
    let rest = ac
        .remainder()
        .iter()
        .zip(bc.remainder())
        .zip(cc.remainder());
    for (j, (((x, y), z), o)) in rest.zip(oc.into_remainder()).enumerate() {
        let (v, g) = k.fast(x, y, z);
        *o = if g && k.accept(x, y, z) {
            v
        } else {
            k.slow(x, y, z).map_err(|e| (base + j, e))?
        };
    }
    Ok(())
}

/// [`blocks`] for an infallible kernel of one input.
#[inline(always)]
pub(crate) fn blocks1<T, K, const L: usize, const A: usize, const M: usize>(
    k: &K,
    a: &[[T; A]],
    out: &mut [[T; M]],
) where
    T: Real,
    K: Lane<T, A, 0, 0, M, Error = core::convert::Infallible>,
{
    let n = a.len();
    let _ = blocks::<T, K, L, A, 0, 0, M>(k, a, none(n), none(n), out);
}

/// [`blocks`] for an infallible kernel of two inputs.
#[inline(always)]
pub(crate) fn blocks2<T, K, const L: usize, const A: usize, const B: usize, const M: usize>(
    k: &K,
    a: &[[T; A]],
    b: &[[T; B]],
    out: &mut [[T; M]],
) where
    T: Real,
    K: Lane<T, A, B, 0, M, Error = core::convert::Infallible>,
{
    let _ = blocks::<T, K, L, A, B, 0, M>(k, a, b, none(a.len()), out);
}

/// Defines a kernel: the dispatching function `$name` (the best build for this CPU) over the
/// generic block loop `$body::<T, L>` compiled three times, with `L` lanes per build and type
/// (f32/f64); a lane count of 0 for AVX-512F means that build uses the AVX2 one for that type
/// (where the wider build measured slower: e.g. kernels with many outputs, whose transpose back
/// compiled to slow `vscatter` instructions there). `$builds::all::<T>()` lists the builds
/// this CPU runs, by name, for the tests.
macro_rules! kernel {
    (
        $(#[$attr:meta])*
        $vis:vis fn $name:ident<$T:ident>($($arg:ident: $ty:ty),* $(,)?) -> $ret:ty
        = $body:ident in $builds:ident,
        lanes f32/f64: baseline $b32:literal/$b64:literal,
        avx2 $a32:literal/$a64:literal, avx512 $x32:literal/$x64:literal $(,)?
    ) => {
        #[allow(non_snake_case, dead_code)]
        mod $builds {
            use super::*;

            #[inline(always)]
            fn pick<$T: $crate::Real, const F32: usize, const F64: usize>(
                $($arg: $ty),*
            ) -> $ret {
                if $T::IS_F64 {
                    super::$body::<$T, F64>($($arg),*)
                } else {
                    super::$body::<$T, F32>($($arg),*)
                }
            }

            pub(super) fn baseline<$T: $crate::Real>($($arg: $ty),*) -> $ret {
                pick::<$T, $b32, $b64>($($arg),*)
            }

            #[cfg(target_arch = "x86_64")]
            #[target_feature(enable = "avx2")]
            pub(super) fn avx2<$T: $crate::Real>($($arg: $ty),*) -> $ret {
                pick::<$T, $a32, $a64>($($arg),*)
            }

            #[cfg(target_arch = "x86_64")]
            #[target_feature(enable = "avx512f")]
            pub(super) fn avx512<$T: $crate::Real>($($arg: $ty),*) -> $ret {
                // A lane count of 0 is never run (the dispatch takes AVX2 instead).
                pick::<
                    $T,
                    { if $x32 == 0 { 1 } else { $x32 } },
                    { if $x64 == 0 { 1 } else { $x64 } },
                >($($arg),*)
            }

            /// Whether the AVX-512F build is used for `T`.
            #[cfg(target_arch = "x86_64")]
            #[inline(always)]
            pub(super) fn use_avx512<$T: $crate::Real>() -> bool {
                if $T::IS_F64 { $x64 != 0 } else { $x32 != 0 }
            }

            /// The builds this CPU runs, by name.
            #[cfg(test)]
            #[allow(unsafe_code)]
            pub(crate) fn all<$T: $crate::Real>() -> Vec<(&'static str, fn($($ty),*) -> $ret)> {
                let mut v: Vec<(&'static str, fn($($ty),*) -> $ret)> =
                    vec![("baseline", baseline::<$T>)];
                #[cfg(target_arch = "x86_64")]
                {
                    // SAFETY (both closures): pushed only when the CPU has the feature.
                    if std::is_x86_feature_detected!("avx2") {
                        v.push(("avx2", |$($arg),*| unsafe { avx2::<$T>($($arg),*) }));
                    }
                    if std::is_x86_feature_detected!("avx512f") && use_avx512::<$T>() {
                        v.push(("avx512", |$($arg),*| unsafe { avx512::<$T>($($arg),*) }));
                    }
                }
                v
            }
        }

        $(#[$attr])*
        #[allow(unsafe_code)]
        $vis fn $name<$T: $crate::Real>($($arg: $ty),*) -> $ret {
            match $crate::simd::isa() {
                $crate::simd::Isa::Baseline => $builds::baseline::<$T>($($arg),*),
                // SAFETY: AVX-512F (which implies AVX2) was detected on this CPU by `isa()`.
                #[cfg(target_arch = "x86_64")]
                $crate::simd::Isa::Avx512 if $builds::use_avx512::<$T>() => unsafe {
                    $builds::avx512::<$T>($($arg),*)
                },
                // SAFETY: AVX2 was detected on this CPU by `isa()`.
                #[cfg(target_arch = "x86_64")]
                $crate::simd::Isa::Avx2 | $crate::simd::Isa::Avx512 => unsafe {
                    $builds::avx2::<$T>($($arg),*)
                },
            }
        }
    };
}

pub(crate) use kernel;

#[cfg(test)]
pub(crate) mod testing {
    //! Helpers of the kernels' bitwise tests: deterministic inputs that send lanes down every
    //! slow path, and bit patterns to compare.
    use crate::Real;
    use crate::so3::{Mat3, Vec3};

    /// The lengths every kernel is tested at: every block size's whole blocks and remainders.
    pub(crate) fn lengths() -> impl Iterator<Item = usize> {
        (0..=70).chain([129, 257])
    }

    /// A linear congruential generator of floats in [−1, 1).
    pub(crate) fn uniform(seed: u64) -> impl FnMut() -> f64 {
        let mut s = seed;
        move || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        }
    }

    /// The bits of each value (f32 widened exactly), so that NaN == NaN and 0 != −0.
    pub(crate) fn bits<T: Real>(x: &[T]) -> Vec<u64> {
        x.iter().map(|v| v.to_f64().to_bits()).collect()
    }

    /// Asserts `got[i] == want(i)` bitwise for every element.
    pub(crate) fn assert_bitwise<T: Real, const M: usize>(
        got: &[[T; M]],
        want: impl Fn(usize) -> [T; M],
        what: &str,
    ) {
        for (i, g) in got.iter().enumerate() {
            assert_eq!(bits(&want(i)), bits(g), "{what} i={i}");
        }
    }

    /// A deterministic mix: ordinary rotation vectors, and every few elements one that leaves
    /// the fast path (zero, tiny, the series switch ± 1 ulp, huge, near and beyond SINCOS_MAX,
    /// non-finite).
    pub(crate) fn vectors<T: Real>(n: usize, seed: u64) -> Vec<Vec3<T>> {
        let mut next = uniform(seed);
        let special = |k: u64| -> f64 {
            match k % 9 {
                0 => 0.0,
                1 => 1e-30,
                2 => T::EXP_SERIES_MAX.to_f64(),
                3 => T::EXP_SERIES_MAX.to_f64() * (1.0 - 1e-7),
                4 => 2.0 * T::SINCOS_MAX.to_f64(),
                5 => 1e30,
                6 => f64::NAN,
                7 => f64::INFINITY,
                _ => core::f64::consts::PI,
            }
        };
        (0..n)
            .map(|i| {
                let v = [next() * 3.0, next() * 2.0, next()];
                if i % 5 == 3 {
                    let t = special(i as u64 / 5);
                    [T::from_f64(t), T::from_f64(v[1] * 1e-3 * t), T::ZERO]
                } else {
                    v.map(T::from_f64)
                }
            })
            .collect()
    }

    /// Angles: ordinary ones, and every few elements one that leaves the polynomials' range or
    /// is special (±0, ±π, subnormal, 2·SINCOS_MAX, huge, NaN, ±∞).
    pub(crate) fn angles<T: Real>(n: usize, seed: u64) -> Vec<T> {
        let mut next = uniform(seed);
        (0..n)
            .map(|i| {
                let x = next() * 7.0;
                let s = match (i % 7 == 4).then_some(i / 7 % 10) {
                    Some(0) => 0.0,
                    Some(1) => -0.0,
                    Some(2) => core::f64::consts::PI,
                    Some(3) => -core::f64::consts::PI,
                    Some(4) => 1e-310,
                    Some(5) => 2.0 * T::SINCOS_MAX.to_f64(),
                    Some(6) => -1e30,
                    Some(7) => f64::NAN,
                    Some(8) => f64::NEG_INFINITY,
                    Some(_) => T::SINCOS_MAX.to_f64(),
                    None => x,
                };
                T::from_f64(s)
            })
            .collect()
    }

    /// Rotations from `vectors` with exact half turns mixed in and, at every 11th element from
    /// the 7th, a matrix of the given `kind`: 0 scaled by 1.5 (defect), 1 a reflection (det),
    /// 2 a huge entry, 3 a NaN entry.
    pub(crate) fn matrices<T: Real>(n: usize, seed: u64, kind: Option<u8>) -> Vec<Mat3<T>> {
        let (one, zero) = (T::ONE, T::ZERO);
        let huge = T::from_f64(if T::IS_F64 { 1e200 } else { 1e30 });
        vectors::<T>(n, seed)
            .iter()
            .enumerate()
            .map(|(i, w)| {
                let r = crate::so3::exp(w);
                match (i % 7, i % 11, kind) {
                    (_, 6, Some(0)) => r.map(|row| row.map(|x| x * T::from_f64(1.5))),
                    (_, 6, Some(1)) => r.map(|row| row.map(|x| -x)),
                    (_, 6, Some(2)) => [[huge, zero, zero], [zero, one, zero], [zero, zero, one]],
                    (_, 6, Some(_)) => [[one, zero, zero], [zero, T::NAN, zero], [zero, zero, one]],
                    (2, _, _) => [[one, zero, zero], [zero, -one, zero], [zero, zero, -one]],
                    (_, 4, _) => [[-one, zero, zero], [zero, -one, zero], [zero, zero, one]],
                    _ => r,
                }
            })
            .collect()
    }
}
