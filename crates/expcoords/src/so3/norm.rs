//! The Euclidean norm of a 3-vector without overflow or underflow of |v|².

use crate::Real;

/// |v| by a scaled sum of squares: exact power-of-two scaling when a component is above
/// [`Real::BIG`] or below [`Real::SMALL`], so |v|² never overflows (|v| up to √3·MAX) nor
/// underflows (subnormal v keeps full relative precision). NaN propagates; ±∞ gives +∞.
#[inline]
pub(crate) fn norm3<T: Real>(v: &[T; 3]) -> T {
    let m = v[0].abs().max(v[1].abs()).max(v[2].abs());
    let (s, back) = if m > T::BIG {
        (T::SCALE_DOWN, T::SCALE_UP)
    } else if m < T::SMALL {
        (T::SCALE_UP, T::SCALE_DOWN)
    } else {
        return (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    };
    let (a, b, c) = (v[0] * s, v[1] * s, v[2] * s);
    (a * a + b * b + c * c).sqrt() * back
}

#[cfg(test)]
mod tests {
    use super::norm3;

    #[test]
    fn no_overflow_no_underflow() {
        assert_eq!(norm3(&[3.0f64, 4.0, 0.0]), 5.0);
        let b = 2f64.powi(660);
        assert_eq!(norm3(&[3.0 * b, 4.0 * b, 0.0]), 5.0 * b);
        let t = 2f64.powi(-1040); // subnormal
        assert_eq!(norm3(&[3.0 * t, 4.0 * t, 0.0]), 5.0 * t);
        assert_eq!(norm3(&[5e-324f64, 0.0, 0.0]), 5e-324);
        let b = 2f32.powi(100);
        assert_eq!(norm3(&[3.0 * b, 4.0 * b, 0.0]), 5.0 * b);
        let t = 2f32.powi(-140);
        assert_eq!(norm3(&[3.0 * t, 4.0 * t, 0.0]), 5.0 * t);
        assert!(norm3(&[f64::MAX, f64::MAX, f64::MAX]).is_infinite());
        assert!(norm3(&[f64::NAN, 1.0, 0.0]).is_nan());
        assert!(norm3(&[f64::NAN, 1e300, 0.0]).is_nan());
        assert!(norm3(&[f64::NAN, 1e-300, 0.0]).is_nan());
    }
}
