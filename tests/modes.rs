//! Control modes 2 (eq 17 as printed) and 3 (the minimum-norm F) against each other's defining property,
//! eq 18 written out with M⁻¹, and the dependence of mode 2 on how the pose is extended off the
//! constraint manifold (docs/model.md, "Control modes").

use nalgebra::{Matrix3, SMatrix, Vector3};
use srspm::control::passive_effort;
use srspm::kinematics::{
    self, joint_coordinates, legs, paper_end, paper_start, top_point, Vector18,
};
use srspm::linalg::procrustes;
use srspm::paper::{self, Matrix18, Terms};
use srspm::params::{Body, MassData, Mechanism};
use srspm::trajectory::Trajectory;

mod common;
use common::{eq16, Rng};

fn rel(a: &Vector18, b: &Vector18) -> f64 {
    (a - b).norm() / b.norm()
}

/// Eq 18 written out: B F − (M q̈ + J_ηᵀ A⁻¹ J̇_η q̇ + B (C q̇ + G)), B = I − J_ηᵀ A⁻¹ J_η M⁻¹,
/// A = J_η M⁻¹ J_ηᵀ.
fn eq18_residual(t: &Terms, f: &Vector18, q_ddot: &Vector18) -> Vector18 {
    let m_inv = t.mass.try_inverse().unwrap();
    let a_inv = (t.j_eta * m_inv * t.j_eta.transpose())
        .try_inverse()
        .unwrap();
    let b = Matrix18::identity() - t.j_eta.transpose() * a_inv * t.j_eta * m_inv;
    let rhs = t.mass * q_ddot
        + t.j_eta.transpose() * a_inv * t.j_eta_dot_q_dot
        + b * (t.coriolis + t.gravity);
    b * f - rhs
}

#[test]
fn modes_2_and_3_have_their_defining_properties() {
    let m = Mechanism::default();
    let mut rng = Rng(0x5EED);
    let mut worst = [0.0f64; 3];
    for _ in 0..20 {
        let x = paper_start() + rng.v6(0.05);
        let (x_dot, x_ddot) = (rng.v6(0.5), rng.v6(2.0));
        let (q, q_dot, q_ddot) = joint_coordinates(&legs(&m, &x, &x_dot, &x_ddot));
        let t = paper::terms(&m, &q, &q_dot);
        let b = t.coriolis + t.gravity;
        let f2 = paper::control_eq17(&t, &q_ddot);
        let f3 = paper::control_min_norm(&t, &q_ddot);
        // Both satisfy eq 18 and give the commanded motion.
        for f in [&f2, &f3] {
            let scale = (t.mass * q_ddot).norm() + b.norm();
            worst[0] = worst[0].max(eq18_residual(&t, f, &q_ddot).norm() / scale);
            worst[1] = worst[1].max(rel(&eq16(&t, f), &q_ddot));
        }
        // They are different choices: each is the better one by its own measure.
        assert!(f3.norm() < f2.norm() && (f2 - b).norm() < (f3 - b).norm());
        // Any F + J_ηᵀ λ gives the same motion; it is longer than F3, and further from C q̇ + G than F2.
        for _ in 0..5 {
            let c = t.j_eta.transpose() * rng.v12(1.0);
            let c = c * (1e-3 * f3.norm() / c.norm());
            for f in [f2 + c, f3 + c] {
                worst[2] = worst[2].max(rel(&eq16(&t, &f), &q_ddot));
            }
            assert!((f3 + c).norm() > f3.norm(), "mode 3 is not the shortest");
            assert!(
                (f2 + c - b).norm() > (f2 - b).norm(),
                "mode 2 is not the closest to C q̇ + G"
            );
        }
    }
    println!(
        "eq 18 residual {:e}, motion of modes 2 and 3 {:e}, perturbed {:e}",
        worst[0], worst[1], worst[2]
    );
    assert!(worst.iter().all(|w| *w < 1e-9), "{worst:?}");
}

/// The platform's pose as a function of q, off the manifold too: R the Procrustes fit of the a_i to the
/// top joints in `r_set`, p the centroid of those in `p_set` less R times the centroid of their a_i. The
/// code's extension is both sets all six (p the centroid, eq 3).
fn pose_of(
    m: &Mechanism,
    (p_set, r_set): (&[usize], &[usize]),
    q: &Vector18,
) -> (Vector3<f64>, Matrix3<f64>) {
    let a = m.a();
    let centroids = |set: &[usize]| {
        let n = set.len() as f64;
        (
            set.iter()
                .map(|&i| top_point(m, q, i))
                .sum::<Vector3<f64>>()
                / n,
            set.iter().map(|&i| a[i]).sum::<Vector3<f64>>() / n,
        )
    };
    let (top_r, a_r) = centroids(r_set);
    let h = r_set
        .iter()
        .map(|&i| (top_point(m, q, i) - top_r) * (a[i] - a_r).transpose())
        .sum::<Matrix3<f64>>();
    let rot = procrustes(&h).unwrap();
    let (top_p, a_p) = centroids(p_set);
    (top_p - rot * a_p, rot)
}

fn vee(s: &Matrix3<f64>) -> Vector3<f64> {
    Vector3::new(s[(2, 1)], s[(0, 2)], s[(1, 0)])
}

/// The platform's part of C q̇ + G under the extension `set`, by central differences of its pose along
/// the straight line q + s q̇ (q̈ = 0): J_pᵀ m (J̇_p q̇ + g e_z) + J_ωᵀ (I J̇_ω q̇ + ω × I ω).
fn platform_bias(
    m: &Mechanism,
    set: (&[usize], &[usize]),
    q: &Vector18,
    q_dot: &Vector18,
) -> Vector18 {
    let pose = |q: &Vector18| pose_of(m, set, q);
    let h = 1e-6;
    let omega = |q: &Vector18, v: &Vector18| {
        let (rp, rm) = (pose(&(q + h * v)).1, pose(&(q - h * v)).1);
        vee(&((rp - rm) / (2.0 * h) * pose(q).1.transpose()))
    };
    let mut j_p = SMatrix::<f64, 3, 18>::zeros();
    let mut j_w = SMatrix::<f64, 3, 18>::zeros();
    for k in 0..18 {
        let e = Vector18::ith(k, 1.0);
        j_p.set_column(
            k,
            &((pose(&(q + h * e)).0 - pose(&(q - h * e)).0) / (2.0 * h)),
        );
        j_w.set_column(k, &omega(q, &e));
    }
    let s = 1e-4;
    let (p0, rot) = pose(q);
    let p_acc = (pose(&(q + s * q_dot)).0 - 2.0 * p0 + pose(&(q - s * q_dot)).0) / (s * s);
    let w = omega(q, q_dot);
    let w_dot = (omega(&(q + s * q_dot), q_dot) - omega(&(q - s * q_dot), q_dot)) / (2.0 * s);
    let md = &m.mass;
    let i_w = rot * Matrix3::from_diagonal(&md.platform.inertia) * rot.transpose();
    let g = Vector3::new(0.0, 0.0, md.gravity);
    j_p.transpose() * (md.platform.mass * (p_acc + g))
        + j_w.transpose() * (i_w * w_dot + w.cross(&(i_w * w)))
}

/// The joint state and commanded acceleration of the reference motion at t.
fn reference(m: &Mechanism, path: &Trajectory, t: f64) -> (Vector18, Vector18, Vector18) {
    let r = path.at(t);
    joint_coordinates(&kinematics::legs(m, &r.x, &r.x_dot, &r.x_ddot))
}

/// Mode 2 depends on C q̇ + G, and so on how the pose is extended off the manifold; mode 3 does not.
/// The platform's part of the code's C q̇ + G against central differences, then mode 2's forces along
/// the paper's fast path under two other extensions (the pose from top joints 1-3, and from 1, 3, 5).
#[test]
fn mode_2_under_another_extension_of_the_pose() {
    let m = Mechanism::default();
    let no_platform = Mechanism::new(
        m.geometry,
        MassData {
            platform: Body {
                mass: 0.0,
                inertia: Vector3::zeros(),
            },
            ..m.mass
        },
    );
    let path = Trajectory {
        start: paper_start(),
        end: paper_end(),
        duration: 1.0,
        target: None,
    };
    let all: &[usize] = &[0, 1, 2, 3, 4, 5];
    let (s123, s135): (&[usize], &[usize]) = (&[0, 1, 2], &[0, 2, 4]);
    // (p from eq 3, R from joints 1-3), (eq 3, R from 1, 3, 5), and the whole pose from joints 1-3.
    let others = [(all, s123), (all, s135), (s123, s123)];
    let mut check = 0.0f64;
    let (mut legs_diff, mut passive_diff) = ([0.0f64; 3], [0.0f64; 3]);
    for k in 0..100 {
        let t = 0.005 + 0.01 * f64::from(k);
        let (q, q_dot, q_ddot) = reference(&m, &path, t);
        let terms = paper::terms(&m, &q, &q_dot);
        let b = terms.coriolis + terms.gravity;
        let t0 = paper::terms(&no_platform, &q, &q_dot);
        let b_legs = t0.coriolis + t0.gravity;
        check = check.max(rel(
            &(b_legs + platform_bias(&m, (all, all), &q, &q_dot)),
            &b,
        ));
        // Mode 2 is argmin |F − C q̇ − G| over the same set {F : Nᵀ F = Nᵀ F2}: it moves by the part of
        // the change in C q̇ + G normal to null(J_η).
        let f2 = paper::control_eq17(&terms, &q_ddot);
        let n = terms.null;
        let proj = n * (n.transpose() * n).try_inverse().unwrap() * n.transpose();
        for (k, set) in others.iter().enumerate() {
            let b_alt = b_legs + platform_bias(&m, *set, &q, &q_dot);
            let df = (Matrix18::identity() - proj) * (b_alt - b);
            let f_alt = f2 + df;
            legs_diff[k] = legs_diff[k].max(df.fixed_rows::<6>(0).amax());
            passive_diff[k] =
                passive_diff[k].max((passive_effort(&f_alt) - passive_effort(&f2)).abs());
        }
    }
    println!(
        "platform C q̇ + G vs differences {check:e}; mode 2 under other extensions, max change in the leg \
         forces (N) / in effort.passive: p eq 3, R from joints 1-3: {:.3} / {:.3}; p eq 3, R from 1, 3, 5: \
         {:.3} / {:.3}; the pose from joints 1-3: {:.1} / {:.1}",
        legs_diff[0], passive_diff[0], legs_diff[1], passive_diff[1], legs_diff[2], passive_diff[2]
    );
    assert!(check < 1e-6, "C q̇ + G vs central differences {check:e}");
    // With p from eq 3, as the paper defines it, only the orientation's extension is free.
    assert!(legs_diff[0].max(legs_diff[1]) < 1.0, "{legs_diff:?} N");
}

/// Modes 2 and 3 along the paper's fast path (reference motion, t < t_f): leg by leg, how much lower
/// mode 2's leg force is (range over the motion), and the peak passive effort of each.
#[test]
fn modes_2_and_3_along_the_fast_path() {
    let m = Mechanism::default();
    let path = Trajectory {
        start: paper_start(),
        end: paper_end(),
        duration: 1.0,
        target: None,
    };
    let mut lower = [(f64::INFINITY, f64::NEG_INFINITY); 6];
    let (mut passive2, mut passive3) = (0.0f64, 0.0f64);
    let mut differ = 0.0f64;
    for k in 0..1000 {
        let (q, q_dot, q_ddot) = reference(&m, &path, f64::from(k) * 1e-3);
        let t = paper::terms(&m, &q, &q_dot);
        let (f2, f3) = (
            paper::control_eq17(&t, &q_ddot),
            paper::control_min_norm(&t, &q_ddot),
        );
        for (i, range) in lower.iter_mut().enumerate() {
            let r = 100.0 * (1.0 - f2[i].abs() / f3[i].abs());
            *range = (range.0.min(r), range.1.max(r));
        }
        differ = differ.max((f2 - f3).amax() / f3.amax());
        passive2 = passive2.max(passive_effort(&f2));
        passive3 = passive3.max(passive_effort(&f3));
    }
    let lower: Vec<String> = lower
        .iter()
        .map(|(lo, hi)| format!("{lo:.1}..{hi:.1}"))
        .collect();
    println!(
        "mode 2's leg forces lower than mode 3's by (%, legs 1-6): {}; peak effort.passive {passive2:.1} \
         and {passive3:.1} (+{:.1} %)",
        lower.join(", "),
        100.0 * (passive2 / passive3 - 1.0)
    );
    // The two laws differ by C q̇ + G's part normal to null(J_η), which the weight alone makes large.
    assert!(differ > 0.05, "modes 2 and 3 differ by {differ:e}");
}
