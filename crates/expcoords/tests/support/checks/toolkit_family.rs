//! The toolkit family: group operations, quaternions, Euler angles, slerp, means, MRP, Gibbs.

use super::*;

pub fn toolkit_family(data: &[u8]) {
    run(data, toolkit_t::<f64>, toolkit_t::<f32>);
}

fn seq_of(b: u8) -> Option<EulerSeq> {
    let ax = [b'x', b'y', b'z'];
    let s = [
        ax[usize::from(b % 3)],
        ax[usize::from((b / 3) % 3)],
        ax[usize::from((b / 9) % 3)],
    ];
    let mut s = s.to_vec();
    if b & 0x80 != 0 {
        s.make_ascii_uppercase();
    }
    EulerSeq::parse(std::str::from_utf8(&s).ok()?)
}

fn toolkit_t<T: F>(rd: &mut Reader) {
    let mut a = Vec::new();
    let mut b = Vec::new();
    let mut rot = Vec::new();
    let mut vs = Vec::new();
    let mut qs = Vec::new();
    let mut ts = Vec::new();
    let seq_byte = rd.byte();
    let seq = seq_of(seq_byte);
    let _ = EulerSeq::parse(std::str::from_utf8(&[seq_byte, rd.byte(), rd.byte()]).unwrap_or(""));
    let seq = seq.unwrap_or(EulerSeq::parse("ZYX").unwrap());
    while !rd.is_empty() && a.len() < MAX_ELEMS {
        let (m1, r1) = rd.mat::<T>();
        let (m2, r2) = rd.mat::<T>();
        a.push(m1);
        b.push(m2);
        rot.push((r1, r2));
        vs.push(rd.v3::<T>());
        qs.push(rd.q4::<T>());
        ts.push(rd.val::<T>());
    }
    for i in 0..a.len() {
        let (x, y, v, q, t) = (&a[i], &b[i], &vs[i], &qs[i], ts[i]);
        let (fx, fy, fv, fq) = (finite(x), finite(y), finite(v), finite(q));
        let (rx, ry) = rot[i];
        // group
        let c = so3::compose(x, y);
        check!(fx && fy || all_nan(&c), "compose non-finite");
        let inv = so3::inverse(x);
        if fx {
            check!(same(&inv, &transpose(x)), "inverse != transpose");
            check!(same(&so3::adjoint(x), x), "adjoint != r");
        } else {
            check!(
                all_nan(&inv) && all_nan(&so3::adjoint(x)),
                "inverse/adjoint non-finite"
            );
        }
        let ac = so3::act(x, v);
        check!(fx && fv || all_nan(&ac), "act non-finite");
        let p = so3::plus(x, v);
        check!(fx && fv || all_nan(&p), "plus non-finite");
        let mi = so3::minus(x, y);
        let di = so3::distance(x, y);
        if fx && fy {
            if rx && ry {
                check!(
                    finite(&mi) && pi_ok::<T>(norm(&mi)),
                    "minus of rotations {mi:?}"
                );
                check!(pi_ok::<T>(di.to_f64()), "distance of rotations {di:?}");
            }
        } else {
            check!(all_nan(&mi) && di.is_nan(), "minus/distance non-finite");
        }
        // slerp endpoints
        let s0 = so3::slerp(x, y, T::ZERO);
        let s1 = so3::slerp(x, y, T::ONE);
        let st = so3::slerp(x, y, t);
        if fx && fy {
            check!(same(&s0, x), "slerp(t=0) != r1");
            check!(same(&s1, y), "slerp(t=1) != r2");
        } else {
            check!(
                all_nan(&s0) && all_nan(&s1) && all_nan(&st),
                "slerp non-finite"
            );
        }
        if !t.is_finite() {
            check!(all_nan(&st), "slerp non-finite t {t:?}");
        }
        // quaternions
        for canonical in [false, true] {
            let tq = so3::to_quat(x, canonical);
            if !fx {
                check!(all_nan(&tq), "to_quat non-finite");
            } else if rx {
                check!(finite(&tq), "to_quat of a rotation not finite {x:?}");
                let nq = tq.iter().map(|u| u.to_f64().powi(2)).sum::<f64>().sqrt();
                check!(
                    (nq - 1.0).abs() <= 8.0 * eps::<T>(),
                    "to_quat not unit {x:?} {tq:?}"
                );
                if canonical {
                    check!(tq[0] >= T::ZERO, "canonical to_quat w < 0");
                }
            }
        }
        let zero_q = q.iter().all(|u| *u == T::ZERO);
        match so3::from_quat(q) {
            Ok(r) => {
                check!(!zero_q, "from_quat accepted zero");
                check!(
                    if fq { is_rot(&r, 16.0) } else { all_nan(&r) },
                    "from_quat {q:?} -> {r:?}"
                );
            }
            Err(Invalid::ZeroQuaternion) => check!(zero_q, "from_quat ZeroQuaternion {q:?}"),
            Err(e) => panic!("from_quat {e:?}"),
        }
        match so3::rotvec_from_quat(q) {
            Ok(w) => {
                check!(!zero_q, "rotvec_from_quat accepted zero");
                if fq {
                    check!(
                        finite(&w) && pi_ok::<T>(norm(&w)),
                        "rotvec_from_quat {q:?} -> {w:?}"
                    );
                } else {
                    check!(all_nan(&w), "rotvec_from_quat non-finite {q:?}");
                }
            }
            Err(Invalid::ZeroQuaternion) => check!(zero_q, "rotvec_from_quat ZeroQuaternion {q:?}"),
            Err(e) => panic!("rotvec_from_quat {e:?}"),
        }
        let qv = so3::quat_from_rotvec(v);
        if fv {
            let nq = qv.iter().map(|u| u.to_f64().powi(2)).sum::<f64>().sqrt();
            check!(
                finite(&qv) && (nq - 1.0).abs() <= 8.0 * eps::<T>(),
                "quat_from_rotvec {v:?} -> {qv:?}"
            );
        } else {
            check!(all_nan(&qv), "quat_from_rotvec non-finite {v:?}");
        }
        // Euler
        let fe = so3::from_euler(seq, v);
        check!(
            if fv { is_rot(&fe, 16.0) } else { all_nan(&fe) },
            "from_euler {v:?} -> {fe:?}"
        );
        let te = so3::to_euler(x, seq);
        if !fx {
            check!(all_nan(&te), "to_euler non-finite");
        } else if rx {
            check!(finite(&te), "to_euler of a rotation {x:?} -> {te:?}");
        }
        // MRP / Gibbs
        let mrp = so3::to_mrp(x);
        if !fx {
            check!(all_nan(&mrp), "to_mrp non-finite");
        } else if rx {
            check!(
                finite(&mrp) && norm(&mrp) <= 1.0 + 4.0 * eps::<T>(),
                "to_mrp {x:?} -> {mrp:?}"
            );
        }
        let fm = so3::from_mrp(v);
        check!(
            if fv { is_rot(&fm, 16.0) } else { all_nan(&fm) },
            "from_mrp {v:?} -> {fm:?}"
        );
        let g = so3::to_gibbs(x);
        if !fx {
            check!(all_nan(&g), "to_gibbs non-finite");
        } else if rx {
            check!(
                flat(&g).iter().all(|u| !u.is_nan()),
                "to_gibbs NaN {x:?} -> {g:?}"
            );
        }
        let fg = so3::from_gibbs(v);
        if v.iter().any(|u| u.is_nan()) {
            check!(all_nan(&fg), "from_gibbs NaN {v:?}");
        } else {
            check!(is_rot(&fg, 16.0), "from_gibbs {v:?} -> {fg:?}");
        }
    }
    // mean: NaN rules, bounded steps
    let weights: Vec<T> = ts.clone();
    for method in [MeanMethod::Chordal, MeanMethod::Geodesic] {
        let (m, steps) = so3::mean(&a, None, method);
        check!(steps <= so3::MEAN_MAX_ITERATIONS, "mean steps {steps}");
        if a.is_empty() || a.iter().any(|x| !finite(x)) {
            check!(all_nan(&m), "mean non-finite / empty");
        }
        let (mw, _) = so3::mean(&a, Some(&weights), method);
        if weights.iter().any(|w| !w.is_finite() || *w < T::ZERO) || a.is_empty() {
            check!(all_nan(&mw), "mean bad weights");
        }
        let (ml, _) = so3::mean(
            &a,
            Some(&weights[..weights.len().saturating_sub(1)]),
            method,
        );
        check!(all_nan(&ml), "mean weights length");
    }
    // batch == scalar
    let n = a.len();
    let mut o9 = vec![[[T::ZERO; 3]; 3]; n];
    let mut o3 = vec![[T::ZERO; 3]; n];
    batch::compose(&a, &b, &mut o9).unwrap();
    check!(
        (0..n).all(|i| same(&o9[i], &so3::compose(&a[i], &b[i]))),
        "batch::compose"
    );
    batch::inverse(&a, &mut o9).unwrap();
    check!(
        (0..n).all(|i| same(&o9[i], &so3::inverse(&a[i]))),
        "batch::inverse"
    );
    batch::act(&a, &vs, &mut o3).unwrap();
    check!(
        (0..n).all(|i| same(&o3[i], &so3::act(&a[i], &vs[i]))),
        "batch::act"
    );
    batch::plus(&a, &vs, &mut o9).unwrap();
    check!(
        (0..n).all(|i| same(&o9[i], &so3::plus(&a[i], &vs[i]))),
        "batch::plus"
    );
    batch::minus(&a, &b, &mut o3, Check::Unchecked).unwrap();
    check!(
        (0..n).all(|i| same(&o3[i], &so3::minus(&a[i], &b[i]))),
        "batch::minus"
    );
    // check="raise": the first element where a[i] or then b[i] fails, values before it.
    let c = Check::default();
    let pair =
        |i: usize| so3::validated(&a[i], c).and_then(|x| so3::validated(&b[i], c).map(|y| (x, y)));
    let scalar: Vec<_> = (0..n)
        .map(|i| pair(i).map(|(x, y)| so3::minus(&x, &y)))
        .collect();
    let res = batch::minus(&a, &b, &mut o3, c);
    check!(
        same_err(&res, &first_err(&scalar)),
        "batch::minus checked error"
    );
    for (o, s) in o3.iter().zip(&scalar).take_while(|(_, s)| s.is_ok()) {
        check!(same(o, s.as_ref().unwrap()), "batch::minus checked value");
    }
    let scalar: Vec<_> = (0..n)
        .map(|i| so3::validated(&a[i], c).map(|x| so3::to_mrp(&x)))
        .collect();
    let res = batch::to_mrp(&a, &mut o3, c);
    check!(
        same_err(&res, &first_err(&scalar)),
        "batch::to_mrp checked error"
    );
    for (o, s) in o3.iter().zip(&scalar).take_while(|(_, s)| s.is_ok()) {
        check!(same(o, s.as_ref().unwrap()), "batch::to_mrp checked value");
    }
    let mut o1 = vec![T::ZERO; n];
    batch::distance(&a, &b, &mut o1, Check::Unchecked).unwrap();
    check!(
        (0..n).all(|i| same(&o1[i], &so3::distance(&a[i], &b[i]))),
        "batch::distance"
    );
    batch::slerp(&a, &b, &ts, &mut o9, Check::Unchecked).unwrap();
    check!(
        (0..n).all(|i| same(&o9[i], &so3::slerp(&a[i], &b[i], ts[i]))),
        "batch::slerp"
    );
    let mut o4 = vec![[T::ZERO; 4]; n];
    for canonical in [false, true] {
        batch::to_quat(&a, &mut o4, canonical, Check::Unchecked).unwrap();
        check!(
            (0..n).all(|i| same(&o4[i], &so3::to_quat(&a[i], canonical))),
            "batch::to_quat"
        );
    }
    let scalar: Vec<_> = qs.iter().map(so3::from_quat).collect();
    let res = batch::from_quat(&qs, &mut o9);
    check!(
        same_err(&res, &first_err(&scalar)),
        "batch::from_quat error"
    );
    for (o, s) in o9.iter().zip(&scalar).take_while(|(_, s)| s.is_ok()) {
        check!(same(o, s.as_ref().unwrap()), "batch::from_quat value");
    }
    batch::to_euler(&a, seq, &mut o3, Check::Unchecked).unwrap();
    check!(
        (0..n).all(|i| same(&o3[i], &so3::to_euler(&a[i], seq))),
        "batch::to_euler"
    );
    batch::from_euler(seq, &vs, &mut o9).unwrap();
    check!(
        (0..n).all(|i| same(&o9[i], &so3::from_euler(seq, &vs[i]))),
        "batch::from_euler"
    );
    batch::to_mrp(&a, &mut o3, Check::Unchecked).unwrap();
    check!(
        (0..n).all(|i| same(&o3[i], &so3::to_mrp(&a[i]))),
        "batch::to_mrp"
    );
    batch::from_mrp(&vs, &mut o9).unwrap();
    check!(
        (0..n).all(|i| same(&o9[i], &so3::from_mrp(&vs[i]))),
        "batch::from_mrp"
    );
    batch::to_gibbs(&a, &mut o3, Check::Unchecked).unwrap();
    check!(
        (0..n).all(|i| same(&o3[i], &so3::to_gibbs(&a[i]))),
        "batch::to_gibbs"
    );
    batch::from_gibbs(&vs, &mut o9).unwrap();
    check!(
        (0..n).all(|i| same(&o9[i], &so3::from_gibbs(&vs[i]))),
        "batch::from_gibbs"
    );
    if n > 0 {
        check!(
            batch::slerp(&a, &b, &ts[1..], &mut o9, Check::Unchecked).is_err(),
            "batch::slerp length"
        );
        check!(
            batch::compose(&a, &b[1..], &mut o9).is_err(),
            "batch::compose length"
        );
    }
}
