//! One kernel text for one element and for a block of elements (internal).
//!
//! The vectorised batch kernels and the single-element functions must give bitwise the same
//! results, whichever ran. So each kernel is written once, generic over [`Lanes`]: instantiated
//! with `T` it is the single-element function; with [`Pack`] (a fixed block of `LANES` values,
//! every operation a loop the compiler turns into SIMD instructions) it is the batch kernel.
//! Rust never contracts `a * b + c` into an FMA, so both instantiations round identically on
//! every instruction set.

use crate::Real;
use core::ops::{Add, Div, Mul, Neg, Sub};

/// Elements per block: 8 (two AVX2 registers of f64, one of f32).
pub(crate) const LANES: usize = 8;

/// Arithmetic on one value or on a block of values, lane by lane.
pub(crate) trait Lanes<T: Real>:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// Every lane `x`.
    fn splat(x: T) -> Self;
    /// Square root.
    fn sqrt_l(self) -> Self;
    /// Round toward −∞.
    fn floor_l(self) -> Self;
    /// |x|.
    fn abs_l(self) -> Self;
    /// `if self < other { a } else { b }`, lane by lane.
    fn lt_select(self, other: Self, a: Self, b: Self) -> Self;
    /// `if self == other { a } else { b }`, lane by lane.
    fn eq_select(self, other: Self, a: Self, b: Self) -> Self;
}

/// max(a, b) for finite values (the larger; `b` on ties), lane by lane.
#[inline(always)]
pub(crate) fn max<T: Real, V: Lanes<T>>(a: V, b: V) -> V {
    a.lt_select(b, b, a)
}

/// Lane `i` of a 3×3 block of packs.
#[inline(always)]
pub(crate) fn lane<T: Real>(m: &[[Pack<T>; 3]; 3], i: usize) -> [[T; 3]; 3] {
    core::array::from_fn(|r| core::array::from_fn(|c| m[r][c].0[i]))
}

impl<T: Real> Lanes<T> for T {
    #[inline(always)]
    fn splat(x: T) -> Self {
        x
    }
    #[inline(always)]
    fn sqrt_l(self) -> Self {
        Real::sqrt(self)
    }
    #[inline(always)]
    fn floor_l(self) -> Self {
        Real::floor(self)
    }
    #[inline(always)]
    fn abs_l(self) -> Self {
        Real::abs(self)
    }
    #[inline(always)]
    fn lt_select(self, other: Self, a: Self, b: Self) -> Self {
        if self < other { a } else { b }
    }
    #[inline(always)]
    fn eq_select(self, other: Self, a: Self, b: Self) -> Self {
        if self == other { a } else { b }
    }
}

/// A block of `LANES` values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Pack<T>(pub [T; LANES]);

macro_rules! lanewise {
    ($tr:ident, $f:ident, $op:tt) => {
        impl<T: Real> $tr for Pack<T> {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: Self) -> Self {
                Pack(core::array::from_fn(|i| self.0[i] $op o.0[i]))
            }
        }
    };
}
lanewise!(Add, add, +);
lanewise!(Sub, sub, -);
lanewise!(Mul, mul, *);
lanewise!(Div, div, /);

impl<T: Real> Neg for Pack<T> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Pack(self.0.map(|x| -x))
    }
}

impl<T: Real> Lanes<T> for Pack<T> {
    #[inline(always)]
    fn splat(x: T) -> Self {
        Pack([x; LANES])
    }
    #[inline(always)]
    fn sqrt_l(self) -> Self {
        Pack(self.0.map(Real::sqrt))
    }
    #[inline(always)]
    fn floor_l(self) -> Self {
        Pack(self.0.map(Real::floor))
    }
    #[inline(always)]
    fn abs_l(self) -> Self {
        Pack(self.0.map(Real::abs))
    }
    #[inline(always)]
    fn lt_select(self, other: Self, a: Self, b: Self) -> Self {
        Pack(core::array::from_fn(|i| {
            if self.0[i] < other.0[i] {
                a.0[i]
            } else {
                b.0[i]
            }
        }))
    }
    #[inline(always)]
    fn eq_select(self, other: Self, a: Self, b: Self) -> Self {
        Pack(core::array::from_fn(|i| {
            if self.0[i] == other.0[i] {
                a.0[i]
            } else {
                b.0[i]
            }
        }))
    }
}
