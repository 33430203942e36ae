//! `binding!`: a compiled entry point from its signature, its docstring and one expression that
//! names the core function (ARCHITECTURE.md, "How a binding is made").
//!
//! ```text
//! binding! {
//!     /// Geodesic distance ``|log(R1^T @ R2)|`` ... (the numpydoc docstring)
//!     fn distance(R1: Mat3<T>, R2: Mat3<T>; check: &str = "raise" => Mode) -> Result<T> {
//!         so3::distance(&so3::validated(R1, check.get())?, &so3::validated(R2, check.get()).at("R2")?)
//!     }
//! }
//! ```
//!
//! * Array arguments come first, each with its core element type (`Vec3<T>`, `Mat3<T>`, `T`,
//!   ...), which fixes its trailing shape. They are converted to one dtype by
//!   [`crate::dtype::promote`] (`T` is `f64` or `f32` in the body), read in place, their batch
//!   shapes broadcast; in the body each names one element (`&Mat3<T>`).
//! * Options follow the `;`: `name: pyo3 type`, `= default` if it has one, and `=> Parser` to
//!   parse it once per call (`Mode` for `check=`, `Order`, `Seq`, `Method`); the body sees the
//!   parsed value.
//! * `-> E` is the element type of the result (a tuple `(A, B)` returns a tuple of arrays);
//!   `-> Result<E>` when the body can fail: `?` on a core error raises a `ValueError` naming
//!   the first argument and the index, `.at("R2")?` names another argument.
//! * `, out` after the result type adds the `out=` parameter; `slices |inp, out| kernel`
//!   instead of a body maps a core slice kernel (the vectorised `so3::batch::exp`, `log`).
//!
//! The few entry points that fit none of this (an option before the arrays, integer arrays,
//! reductions, a sequence axis) are written out with the same pieces: [`crate::dtype`],
//! [`crate::map::Arg`], [`crate::map::Batch`].

/// See the module docs.
macro_rules! binding {
    // A slice kernel, with out=.
    (
        $(#[$doc:meta])*
        fn $name:ident($a:ident: $at:ty $(; $($o:ident: $ot:ty $(= $od:tt)? $(=> $oc:ty)?),+)?)
            -> $rt:ty, out, slices |$i:ident, $ov:ident| $body:expr
    ) => {
        $(#[$doc])*
        #[pyo3::pyfunction]
        #[pyo3(signature = ($a $($(, $o $(= $od)?)+)?, out = None))]
        #[allow(non_snake_case)]
        fn $name<'py>(
            py: pyo3::Python<'py>,
            $a: &pyo3::Bound<'py, pyo3::PyAny>,
            $($($o: $ot,)+)?
            out: Option<&pyo3::Bound<'py, pyo3::PyAny>>,
        ) -> pyo3::PyResult<pyo3::Bound<'py, pyo3::PyAny>> {
            $($($(let $o = <$oc>::parse($o)?;)?)+)?
            if out.is_none() {
                binding!(@fast_slices py, $a: $at, $rt, |$i, $ov| $body, f64);
                binding!(@fast_slices py, $a: $at, $rt, |$i, $ov| $body, f32);
            }
            match $crate::dtype::promote([(&$a, stringify!($a))])? {
                $crate::dtype::Floats::F64([$a]) => {
                    #[allow(dead_code)]
                    type T = f64;
                    let $a = $crate::map::Arg::new(&$a, stringify!($a));
                    $crate::map::slices::<$at, $rt, _, _>(py, &$a, out, |$i, $ov| $body)
                }
                $crate::dtype::Floats::F32([$a]) => {
                    #[allow(dead_code)]
                    type T = f32;
                    let $a = $crate::map::Arg::new(&$a, stringify!($a));
                    $crate::map::slices::<$at, $rt, _, _>(py, &$a, out, |$i, $ov| $body)
                }
            }
        }
    };
    // An element function that can fail, with out=.
    (
        $(#[$doc:meta])*
        fn $name:ident($($a:ident: $at:ty),+ $(; $($o:ident: $ot:ty $(= $od:tt)? $(=> $oc:ty)?),+)?)
            -> Result<$rt:ty>, out $body:block
            $(kernel |$($k:ident),+| $kb:expr)?
    ) => {
        binding!(@fn [$(#[$doc])*] $name [$($a: $at),+] [$($($o: $ot $(= $od)? $(=> $oc)?),+)?]
            [out] $rt, $crate::map::Bad<T>, $body [$(|$($k),+| $kb)?]);
    };
    // An element function that can fail.
    (
        $(#[$doc:meta])*
        fn $name:ident($($a:ident: $at:ty),+ $(; $($o:ident: $ot:ty $(= $od:tt)? $(=> $oc:ty)?),+)?)
            -> Result<$rt:ty> $body:block
            $(kernel |$($k:ident),+| $kb:expr)?
    ) => {
        binding!(@fn [$(#[$doc])*] $name [$($a: $at),+] [$($($o: $ot $(= $od)? $(=> $oc)?),+)?]
            [] $rt, $crate::map::Bad<T>, $body [$(|$($k),+| $kb)?]);
    };
    // An element function, with out=.
    (
        $(#[$doc:meta])*
        fn $name:ident($($a:ident: $at:ty),+ $(; $($o:ident: $ot:ty $(= $od:tt)? $(=> $oc:ty)?),+)?)
            -> $rt:ty, out $body:block
            $(kernel |$($k:ident),+| $kb:expr)?
    ) => {
        binding!(@fn [$(#[$doc])*] $name [$($a: $at),+] [$($($o: $ot $(= $od)? $(=> $oc)?),+)?]
            [out] $rt, core::convert::Infallible, $body [$(|$($k),+| $kb)?]);
    };
    // An element function.
    (
        $(#[$doc:meta])*
        fn $name:ident($($a:ident: $at:ty),+ $(; $($o:ident: $ot:ty $(= $od:tt)? $(=> $oc:ty)?),+)?)
            -> $rt:ty $body:block
            $(kernel |$($k:ident),+| $kb:expr)?
    ) => {
        binding!(@fn [$(#[$doc])*] $name [$($a: $at),+] [$($($o: $ot $(= $od)? $(=> $oc)?),+)?]
            [] $rt, core::convert::Infallible, $body [$(|$($k),+| $kb)?]);
    };
    (@fn [$(#[$doc:meta])*] $name:ident [$($a:ident: $at:ty),+]
        [$($o:ident: $ot:ty $(= $od:tt)? $(=> $oc:ty)?),*] [$($out:ident)?] $rt:ty, $err:ty, $body:block
        [$($kernel:tt)*]
    ) => {
        $(#[$doc])*
        #[pyo3::pyfunction]
        #[pyo3(signature = ($($a),+ $(, $o $(= $od)?)* $(, $out = None)?))]
        // One parameter per Python argument (se3.approx_equal has seven and `py`).
        #[allow(non_snake_case, clippy::too_many_arguments)]
        fn $name<'py>(
            py: pyo3::Python<'py>,
            $($a: &pyo3::Bound<'py, pyo3::PyAny>,)+
            $($o: $ot,)*
            $($out: Option<&pyo3::Bound<'py, pyo3::PyAny>>,)?
        ) -> pyo3::PyResult<pyo3::Bound<'py, pyo3::PyAny>> {
            $($(let $o = <$oc>::parse($o)?;)?)*
            let out: Option<&pyo3::Bound<'py, pyo3::PyAny>> = None $(.or($out))?;
            if out.is_none() {
                binding!(@fast py, [$($a: $at),+], $rt, $err, $body, f64);
                binding!(@fast py, [$($a: $at),+], $rt, $err, $body, f32);
            }
            match $crate::dtype::promote([$((&$a, stringify!($a))),+])? {
                $crate::dtype::Floats::F64([$($a),+]) => {
                    #[allow(dead_code)]
                    type T = f64;
                    binding!(@map py, out, [$($a: $at),+], $rt, $err, $body [$($kernel)*])
                }
                $crate::dtype::Floats::F32([$($a),+]) => {
                    #[allow(dead_code)]
                    type T = f32;
                    binding!(@map py, out, [$($a: $at),+], $rt, $err, $body [$($kernel)*])
                }
            }
        }
    };
    // The single-call fast path (`fast.rs`) in dtype `$t`: returns when every argument is one
    // element of exactly that dtype and the body succeeds; else the general path follows.
    (@fast $py:ident, [$($a:ident: $at:ty),+], $rt:ty, $err:ty, $body:block, $t:ty) => {{
        #[allow(dead_code)]
        type T = $t;
        if let ($(Some($a),)+) = ($($crate::fast::element::<$at>($a),)+) {
            $(let $a: &$at = &$a;)+
            let value = $crate::map::call(
                #[inline(always)]
                || -> Result<$rt, $err> { Ok($body) },
            );
            if let Some(r) = $crate::fast::finish($py, value) {
                return r;
            }
        }
    }};
    (@fast_slices $py:ident, $a:ident: $at:ty, $rt:ty, |$i:ident, $ov:ident| $body:expr, $t:ty) => {{
        #[allow(dead_code)]
        type T = $t;
        if let Some(x) = $crate::fast::element::<$at>($a) {
            let mut o = [<$rt as Default>::default()];
            let ($i, $ov) = (&[x][..], &mut o[..]);
            if $body.is_ok() {
                return $crate::fast::result::<$rt>($py, o[0]);
            }
        }
    }};
    (@map $py:ident, $out:ident, [$($a:ident: $at:ty),+], $rt:ty, $err:ty, $body:block
        [$($kernel:tt)*]
    ) => {{
        $(let $a = $crate::map::Arg::new(&$a, stringify!($a));)+
        let batch = $crate::map::Batch::of([
            $(($a.shape(), $a.name(), &<$at as $crate::elem::Elem>::shape()[..])),+
        ])?;
        $(let $a = $a.elems::<$at>();)+
        // The element function, inlined into both loops of `Batch::run` (a call per element
        // costs more than most element functions). Each argument's element is copied out first:
        // reading the arrays through references measured slower (10 -> 14 ns for compose).
        batch.run::<$rt, $err, _, _>(
            $py,
            $out,
            #[inline(always)]
            |ix| {
                binding!(@elements ix, 0, $($a: $at),+);
                Ok($body)
            },
            |start, o| binding!(@kernel start, o, [$($a: $at),+], $err, $body [$($kernel)*]),
        )
    }};
    // Without a kernel: the element function over the chunk.
    (@kernel $start:ident, $o:ident, [$($a:ident: $at:ty),+], $err:ty, $body:block []) => {
        binding!(@chunk $start, $o, [$($a: $at),+], $err, $body)
    };
    // With one: the core's slice kernel over the chunk's slices of every argument (bitwise the
    // element function, tested in the core), unless it declines (`None`: an option it does not
    // cover); then the element function.
    (@kernel $start:ident, $o:ident, [$($a:ident: $at:ty),+], $err:ty, $body:block
        [|$($k:ident),+| $kb:expr]
    ) => {{
        let done = {
            binding!(@slices $start, $o, [$($a),+], [$($k),+]);
            $crate::map::Kernel::<$err>::outcome($kb)
        };
        match done {
            Some(r) => r.map_err(|(k, e)| ($start + k, e)),
            None => binding!(@chunk $start, $o, [$($a: $at),+], $err, $body),
        }
    }};
    // `let k0 = &a0[start..start + o.len()]; ...; let k_out = &mut *o;`: the kernel's names.
    (@slices $start:ident, $o:ident, [$a:ident $(, $ar:ident)*], [$k:ident $(, $kr:ident)+]) => {
        let $k = &$a[$start..$start + $o.len()];
        binding!(@slices $start, $o, [$($ar),*], [$($kr),+]);
    };
    (@slices $start:ident, $o:ident, [], [$k:ident]) => {
        let $k = &mut *$o;
    };
    // Elements `start..start + o.len()` of every argument into `o`. One argument: the zip of its
    // elements and `o` in `map::zip_chunk`, which takes both as parameters, so the compiler
    // knows they do not alias (measured: the element functions then inline and keep their
    // values in registers). Several: indexed, in one closure, so `?` in the body leaves it and
    // `k` says where.
    (@chunk $start:ident, $o:ident, [$a0:ident: $at0:ty], $err:ty, $body:block) => {
        $crate::map::zip_chunk(
            $start,
            &$a0[$start..$start + $o.len()],
            $o,
            #[inline(always)]
            |$a0: &$at0| -> Result<_, $err> {
                let $a0: &$at0 = &{ *$a0 };
                Ok($body)
            },
        )
    };
    (@chunk $start:ident, $o:ident, [$($a:ident: $at:ty),+], $err:ty, $body:block) => {{
        $(let $a = &$a[$start..$start + $o.len()];)+
        let mut k = 0;
        $crate::map::call(
            #[inline(always)]
            || -> Result<(), $err> {
                for (i, slot) in $o.iter_mut().enumerate() {
                    k = i;
                    $(let $a: &$at = &{ $a[i] };)+
                    *slot = $body;
                }
                Ok(())
            },
        )
        .map_err(|e| ($start + k, e))
    }};
    // `let a: &A = &a[ix[0]]; let b: &B = &b[ix[1]]; ...`: each argument's element.
    (@elements $ix:ident, $k:expr, $a:ident: $at:ty $(, $rest:ident: $rt:ty)*) => {
        let $a: &$at = &{ $a[$ix[$k]] };
        binding!(@elements $ix, $k + 1, $($rest: $rt),*);
    };
    (@elements $ix:ident, $k:expr,) => {};
}

/// Adds the `#[pyfunction]`s `$f` to the module `$m`.
macro_rules! add_functions {
    ($m:expr, $($f:ident),+ $(,)?) => {{
        $($m.add_function(pyo3::wrap_pyfunction!($f, $m)?)?;)+
    }};
}
