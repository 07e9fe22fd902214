//! Tests of the paper's 18-coordinate model (`srspm::paper`) against independent expectations.

use nalgebra::{Matrix3, SMatrix, Vector3, Vector6};
use srspm::kinematics::{self, l_index, leg_direction, phi_index, psi_index, top_point, Vector18};
use srspm::paper::{self, Matrix12x18, Matrix18, Matrix3x18, Vector12};
use srspm::params::{MassData, Mechanism};
use srspm::rotation::{omega_map, omega_map_rate};

mod common;
use common::{eq16, Rng};

/// A random pose near the paper's start, with a random rate.
fn random_pose(rng: &mut Rng) -> (Vector6<f64>, Vector6<f64>) {
    (kinematics::paper_start() + rng.v6(0.05), rng.v6(0.5))
}

/// A random consistent state, and an off-manifold one (q perturbed by 1e-3, q̇ arbitrary).
fn states(rng: &mut Rng) -> Vec<(Vector18, Vector18)> {
    let m = Mechanism::default();
    let mut out = Vec::new();
    for _ in 0..4 {
        let (x, xd) = random_pose(rng);
        let (q, qd) = paper::state_of_pose(&m, &x, &xd);
        out.push((q, qd));
        out.push((q + rng.v18(1e-3), qd + rng.v18(0.3)));
    }
    out
}

fn rel(a: &[f64], b: &[f64]) -> f64 {
    let d = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).powi(2))
        .sum::<f64>()
        .sqrt();
    let n = b.iter().map(|y| y * y).sum::<f64>().sqrt().max(1e-300);
    d / n
}

const H: f64 = 1e-6;

/// ∂f/∂q by central differences, as columns.
fn fd_jac<const R: usize>(
    f: impl Fn(&Vector18) -> SMatrix<f64, R, 1>,
    q: &Vector18,
) -> SMatrix<f64, R, 18> {
    let mut out = SMatrix::<f64, R, 18>::zeros();
    for k in 0..18 {
        let mut qp = *q;
        let mut qm = *q;
        qp[k] += H;
        qm[k] -= H;
        out.set_column(k, &((f(&qp) - f(&qm)) / (2.0 * H)));
    }
    out
}

/// d/dt of g(q) along q̇ by central differences.
fn fd_along<const R: usize, const C: usize>(
    g: impl Fn(&Vector18) -> SMatrix<f64, R, C>,
    q: &Vector18,
    qd: &Vector18,
) -> SMatrix<f64, R, C> {
    (g(&(q + H * qd)) - g(&(q - H * qd))) / (2.0 * H)
}

fn vee(s: &Matrix3<f64>) -> Vector3<f64> {
    Vector3::new(s[(2, 1)], s[(0, 2)], s[(1, 0)])
}

fn leg_rotation(phi: f64, psi: f64) -> Matrix3<f64> {
    let (sf, cf) = phi.sin_cos();
    let (ss, cs) = psi.sin_cos();
    let ry = Matrix3::new(cf, 0.0, sf, 0.0, 1.0, 0.0, -sf, 0.0, cf);
    let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, cs, -ss, 0.0, ss, cs);
    ry * rx
}

fn centroid(m: &Mechanism, q: &Vector18) -> Vector3<f64> {
    (0..6).map(|i| top_point(m, q, i)).sum::<Vector3<f64>>() / 6.0
}

fn check(name: &str, a: &Matrix3x18, b: &Matrix3x18, worst: &mut f64) {
    let e = (a - b).amax();
    *worst = worst.max(e);
    assert!(e < 1e-7, "{name}: {e:e}");
}

#[test]
fn jacobians_match_finite_differences() {
    let m = Mechanism::default();
    let (da, db) = (m.mass.lower.com, m.mass.upper.com);
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let mut worst = 0.0f64;
    for (q, qd) in states(&mut rng) {
        let j = paper::jacobians(&m, &q, &qd);
        check(
            "J_pq",
            &j.j_pq,
            &fd_jac(|q| centroid(&m, q), &q),
            &mut worst,
        );
        let rot = paper::platform_rotation(&m, &q);
        let mut jw = Matrix3x18::zeros();
        for k in 0..18 {
            let mut qp = q;
            let mut qm = q;
            qp[k] += H;
            qm[k] -= H;
            let dr =
                (paper::platform_rotation(&m, &qp) - paper::platform_rotation(&m, &qm)) / (2.0 * H);
            jw.set_column(k, &vee(&(dr * rot.transpose())));
        }
        check("J_ωq", &j.j_omega_q, &jw, &mut worst);
        let jac = |q: &Vector18| paper::jacobians(&m, q, &qd);
        check(
            "J̇_pq",
            &j.j_pq_dot,
            &fd_along(|q| jac(q).j_pq, &q, &qd),
            &mut worst,
        );
        check(
            "J̇_ωq",
            &j.j_omega_q_dot,
            &fd_along(|q| jac(q).j_omega_q, &q, &qd),
            &mut worst,
        );
        for i in 0..6 {
            let u = |q: &Vector18| leg_direction(q[phi_index(i)], q[psi_index(i)]);
            let pa = |q: &Vector18| m.b()[i] + da * u(q);
            let pb = |q: &Vector18| m.b()[i] + (q[l_index(i)] - db) * u(q);
            check("J_paq", &j.j_paq[i], &fd_jac(pa, &q), &mut worst);
            check("J_pbq", &j.j_pbq[i], &fd_jac(pb, &q), &mut worst);
            let rl = |q: &Vector18| leg_rotation(q[phi_index(i)], q[psi_index(i)]);
            let mut jl = Matrix3x18::zeros();
            for k in 0..18 {
                let mut qp = q;
                let mut qm = q;
                qp[k] += H;
                qm[k] -= H;
                let dr = (rl(&qp) - rl(&qm)) / (2.0 * H);
                jl.set_column(k, &vee(&(rl(&q).transpose() * dr))); // eq 8
            }
            check("J_ωlq", &j.j_omega_lq[i], &jl, &mut worst);
            check(
                "J̇_paq",
                &j.j_paq_dot[i],
                &fd_along(|q| jac(q).j_paq[i], &q, &qd),
                &mut worst,
            );
            check(
                "J̇_pbq",
                &j.j_pbq_dot[i],
                &fd_along(|q| jac(q).j_pbq[i], &q, &qd),
                &mut worst,
            );
            check(
                "J̇_ωlq",
                &j.j_omega_lq_dot[i],
                &fd_along(|q| jac(q).j_omega_lq[i], &q, &qd),
                &mut worst,
            );
        }
    }
    println!("jacobians: worst abs error vs central differences {worst:e}");
}

/// `terms().j_eta` and `constraint_jacobian()` come from the same `closure()`, so their agreement is
/// structural and not tested; each is checked against central differences of η here.
#[test]
fn constraint_jacobian_and_its_rate_match_finite_differences() {
    let m = Mechanism::default();
    let mut rng = Rng(12345);
    let mut worst = (0.0f64, 0.0f64);
    for (q, qd) in states(&mut rng) {
        let t = paper::terms(&m, &q, &qd);
        let fd: Matrix12x18 = fd_jac(|q| paper::constraints(&m, q), &q);
        let e = (t.j_eta - fd).amax();
        assert!(e < 1e-8, "J_η {e:e}");
        let e1 = (paper::constraint_jacobian(&m, &q) - fd).amax();
        assert!(e1 < 1e-8, "constraint_jacobian {e1:e}");
        let fd_dot: Vector12 = fd_along(|q| paper::constraint_jacobian(&m, q) * qd, &q, &qd);
        let e2 = (t.j_eta_dot_q_dot - fd_dot).amax();
        assert!(e2 < 1e-7, "J̇_η q̇ {e2:e}");
        worst = (worst.0.max(e), worst.1.max(e2));
    }
    println!("J_η, J̇_η q̇: worst abs error {:e}, {:e}", worst.0, worst.1);
}

#[test]
fn constraints_vanish_on_the_manifold_and_have_full_rank() {
    let m = Mechanism::default();
    let mut rng = Rng(777);
    let mut min_sv = f64::INFINITY;
    for _ in 0..10 {
        let (x, xd) = random_pose(&mut rng);
        let (q, qd) = paper::state_of_pose(&m, &x, &xd);
        let t = paper::terms(&m, &q, &qd);
        let eta = paper::constraints(&m, &q);
        assert!(eta.amax() < 1e-14, "η {:e}", eta.amax());
        assert!(
            (t.j_eta * qd).amax() < 1e-13,
            "J_η q̇ {:e}",
            (t.j_eta * qd).amax()
        );
        let sv = t.j_eta.svd(false, false).singular_values;
        min_sv = min_sv.min(sv.min());
        assert!(sv.min() > 0.05, "σ_min(J_η) {}", sv.min());
        // N spans null(J_η).
        assert!((t.j_eta * t.null).amax() < 1e-13);
        assert!(t.null.svd(false, false).singular_values.min() > 1e-3);
    }
    // Off the manifold η is not zero.
    let (q, _) = paper::state_of_pose(&m, &kinematics::paper_start(), &Vector6::zeros());
    let mut q2 = q;
    q2[l_index(3)] += 1e-3;
    assert!(paper::constraints(&m, &q2).amax() > 1e-4);
    println!("σ_min(J_η) over the sample: {min_sv}");
}

/// The pose acceleration implied by (q, q̇, q̈), mapped back to q̈ through `kinematics::legs`.
fn kinematic_q_ddot(
    m: &Mechanism,
    x: &Vector6<f64>,
    xd: &Vector6<f64>,
    q: &Vector18,
    qd: &Vector18,
    qdd: &Vector18,
) -> Vector18 {
    let j = paper::jacobians(m, q, qd);
    let p_ddot = j.j_pq * qdd + j.j_pq_dot * qd;
    let w_dot = j.j_omega_q * qdd + j.j_omega_q_dot * qd;
    let c: Vector3<f64> = x.fixed_rows::<3>(3).into();
    let cd: Vector3<f64> = xd.fixed_rows::<3>(3).into();
    let c_ddot = omega_map(&c).try_inverse().unwrap() * (w_dot - omega_map_rate(&c, &cd) * cd);
    let xdd = Vector6::new(p_ddot.x, p_ddot.y, p_ddot.z, c_ddot.x, c_ddot.y, c_ddot.z);
    kinematics::joint_coordinates(&kinematics::legs(m, x, xd, &xdd)).2
}

#[test]
fn forward_dynamics_is_consistent_with_constraints_kinematics_and_eq16() {
    let m = Mechanism::default();
    let mut rng = Rng(4242);
    let mut worst = [0.0f64; 3];
    for _ in 0..8 {
        let (x, xd) = random_pose(&mut rng);
        let (q, qd) = paper::state_of_pose(&m, &x, &xd);
        let t = paper::terms(&m, &q, &qd);
        let f = rng.v18(300.0);
        let qdd = paper::forward_dynamics(&t, &f);
        let res = t.j_eta * qdd + t.j_eta_dot_q_dot;
        let e0 = res.norm() / (t.j_eta * qdd).norm();
        assert!(e0 < 1e-10, "J_η q̈ + J̇_η q̇: {e0:e}");
        let e1 = rel(
            kinematic_q_ddot(&m, &x, &xd, &q, &qd, &qdd).as_slice(),
            qdd.as_slice(),
        );
        assert!(e1 < 1e-9, "vs kinematics {e1:e}");
        let e2 = rel(eq16(&t, &f).as_slice(), qdd.as_slice());
        assert!(e2 < 1e-9, "vs eq 16 {e2:e}");
        for (w, e) in worst.iter_mut().zip([e0, e1, e2]) {
            *w = w.max(e);
        }
    }
    println!(
        "forward dynamics: constraint {:e}, kinematics {:e}, eq 16 {:e}",
        worst[0], worst[1], worst[2]
    );
}

#[test]
fn controls_reproduce_a_consistent_commanded_acceleration() {
    let m = Mechanism::default();
    let mut rng = Rng(99);
    let mut worst = (0.0f64, 0.0f64);
    for _ in 0..8 {
        let (x, xd) = random_pose(&mut rng);
        let xdd = rng.v6(2.0);
        let (q, qd, qdd_cmd) = kinematics::joint_coordinates(&kinematics::legs(&m, &x, &xd, &xdd));
        let t = paper::terms(&m, &q, &qd);
        let f = paper::control_min_norm(&t, &qdd_cmd);
        let e1 = rel(
            paper::forward_dynamics(&t, &f).as_slice(),
            qdd_cmd.as_slice(),
        );
        assert!(e1 < 1e-9, "min-norm {e1:e}");
        let tau = paper::control_actuated(&t, &qdd_cmd);
        let fa = paper::leg_forces(&tau);
        for i in 0..6 {
            assert_eq!(fa[phi_index(i)], 0.0);
            assert_eq!(fa[psi_index(i)], 0.0);
            assert_eq!(fa[l_index(i)], tau[i]);
        }
        let e2 = rel(
            paper::forward_dynamics(&t, &fa).as_slice(),
            qdd_cmd.as_slice(),
        );
        assert!(e2 < 1e-9, "actuated {e2:e}");
        // Both forces differ by a constraint force J_ηᵀ λ': the same B F.
        let b = paper::b_matrix(&t);
        assert!(rel((b * f).as_slice(), (b * fa).as_slice()) < 1e-9);
        worst = (worst.0.max(e1), worst.1.max(e2));
    }
    println!(
        "control round trip: min-norm {:e}, actuated {:e}",
        worst.0, worst.1
    );
}

#[test]
fn min_norm_force_loads_the_passive_joints_at_the_paper_start() {
    let m = Mechanism::default();
    let (q, qd) = paper::state_of_pose(&m, &kinematics::paper_start(), &Vector6::zeros());
    let t = paper::terms(&m, &q, &qd);
    let f = paper::control_min_norm(&t, &Vector18::zeros());
    let passive: f64 = (0..6)
        .map(|i| f[phi_index(i)].powi(2) + f[psi_index(i)].powi(2))
        .sum::<f64>()
        .sqrt();
    println!(
        "min-norm F at rest: |F| = {}, passive part {passive}",
        f.norm()
    );
    assert!(passive > 1e-2 * f.norm(), "passive {passive}");
    // It lies in null(J_η), the row space of B; the actuated force differs from it by a constraint force
    // J_ηᵀ λ' (zero work on null(J_η)), and is longer.
    assert!((t.j_eta * f).norm() < 1e-12 * f.norm());
    let fa = paper::leg_forces(&paper::control_actuated(&t, &Vector18::zeros()));
    assert!((t.null.transpose() * (fa - f)).norm() < 1e-12 * fa.norm());
    assert!(f.norm() < fa.norm());
}

#[test]
fn b_has_rank_six_and_its_pseudo_inverse_matches_svd() {
    let m = Mechanism::default();
    let mut rng = Rng(31337);
    let mut worst = 0.0f64;
    for _ in 0..4 {
        let (x, xd) = random_pose(&mut rng);
        let (q, qd) = paper::state_of_pose(&m, &x, &xd);
        let t = paper::terms(&m, &q, &qd);
        let b = paper::b_matrix(&t);
        // eq 17: B = I − J_ηᵀ A⁻¹ J_η M⁻¹.
        let m_inv = t.mass.try_inverse().unwrap();
        let a = t.j_eta * m_inv * t.j_eta.transpose();
        let b17 =
            Matrix18::identity() - t.j_eta.transpose() * a.try_inverse().unwrap() * t.j_eta * m_inv;
        assert!(
            (b - b17).amax() < 1e-9 * b17.amax(),
            "{:e}",
            (b - b17).amax()
        );
        let sv = b.svd(false, false).singular_values;
        let mut s: Vec<f64> = sv.iter().copied().collect();
        s.sort_by(|a, b| b.partial_cmp(a).unwrap());
        assert!(s[5] > 1e-6 * s[0] && s[6] < 1e-12 * s[0], "{s:?}");
        let pinv = b.pseudo_inverse(1e-10 * s[0]).unwrap();
        for _ in 0..4 {
            let y = rng.v18(10.0);
            let e = rel(paper::b_pinv(&t, &y).as_slice(), (pinv * y).as_slice());
            assert!(e < 1e-9, "B^# {e:e}");
            worst = worst.max(e);
        }
    }
    println!("B^# vs SVD: worst rel {worst:e}");
}

#[test]
fn coriolis_matches_the_lagrangian_form() {
    let m = Mechanism::default();
    let mut rng = Rng(2718);
    let mut worst = [0.0f64; 3];
    for (q, qd) in states(&mut rng) {
        let t = paper::terms(&m, &q, &qd);
        let mass = |q: &Vector18| paper::terms(&m, q, &qd).mass;
        let m_dot_qd = fd_along(mass, &q, &qd) * qd;
        let quad = |q: &Vector18| SMatrix::<f64, 1, 1>::new((qd.transpose() * mass(q) * qd)[0]);
        let grad = fd_jac(quad, &q).transpose();
        let c_lag = m_dot_qd - 0.5 * grad;
        let e = rel(t.coriolis.as_slice(), c_lag.as_slice());
        assert!(e < 1e-6, "C q̇ {e:e}");
        // T = ½ q̇ᵀ M q̇ from the body velocities, and G = ∂V/∂q.
        let (ke, _) = paper::energy(&m, &q, &qd);
        let e2 = (ke - 0.5 * (qd.transpose() * t.mass * qd)[0]).abs() / ke;
        assert!(e2 < 1e-13, "T {e2:e}");
        let v = |q: &Vector18| SMatrix::<f64, 1, 1>::new(paper::energy(&m, q, &qd).1);
        let e3 = rel(t.gravity.as_slice(), fd_jac(v, &q).transpose().as_slice());
        assert!(e3 < 1e-7, "G {e3:e}");
        for (w, x) in worst.iter_mut().zip([e, e2, e3]) {
            *w = w.max(x);
        }
    }
    println!(
        "C q̇ vs Lagrangian {:e}, T {:e}, G {:e}",
        worst[0], worst[1], worst[2]
    );
}

fn rk4(m: &Mechanism, q: &Vector18, qd: &Vector18, f: &Vector18, h: f64) -> (Vector18, Vector18) {
    let acc = |q: &Vector18, qd: &Vector18| paper::forward_dynamics(&paper::terms(m, q, qd), f);
    let (k1q, k1v) = (*qd, acc(q, qd));
    let (k2q, k2v) = (
        qd + 0.5 * h * k1v,
        acc(&(q + 0.5 * h * k1q), &(qd + 0.5 * h * k1v)),
    );
    let (k3q, k3v) = (
        qd + 0.5 * h * k2v,
        acc(&(q + 0.5 * h * k2q), &(qd + 0.5 * h * k2v)),
    );
    let (k4q, k4v) = (qd + h * k3v, acc(&(q + h * k3q), &(qd + h * k3v)));
    (
        q + h / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q),
        qd + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v),
    )
}

#[test]
fn power_balance_along_forward_dynamics() {
    let m = Mechanism::default();
    let mut rng = Rng(161803);
    let mut worst = 0.0f64;
    for _ in 0..4 {
        let (x, xd) = random_pose(&mut rng);
        let (q, qd) = paper::state_of_pose(&m, &x, &xd);
        let f = rng.v18(200.0);
        let h = 2e-5;
        let e = |(q, qd): (Vector18, Vector18)| {
            let (t, v) = paper::energy(&m, &q, &qd);
            t + v
        };
        let de = (e(rk4(&m, &q, &qd, &f, h)) - e(rk4(&m, &q, &qd, &f, -h))) / (2.0 * h);
        let power = qd.dot(&f);
        let err = (de - power).abs() / power.abs();
        assert!(err < 1e-6, "d(T+V)/dt {de} vs q̇ᵀF {power}: {err:e}");
        worst = worst.max(err);
    }
    println!("power balance: worst rel {worst:e}");
}

#[test]
fn statics_with_massless_legs() {
    let m = Mechanism::new(Default::default(), MassData::default().massless_legs());
    let x = kinematics::paper_start();
    let (q, qd) = paper::state_of_pose(&m, &x, &Vector6::zeros());
    let t = paper::terms(&m, &q, &qd);
    let tau = paper::control_actuated(&t, &Vector18::zeros());
    let wrench = kinematics::leg_jacobian(&m, &x).transpose() * tau;
    let expected = Vector6::new(
        0.0,
        0.0,
        m.mass.platform.mass * m.mass.gravity,
        0.0,
        0.0,
        0.0,
    );
    let e = (wrench - expected).norm() / expected.norm();
    println!("statics: τ = {tau:?}, rel error {e:e}");
    assert!(e < 1e-10, "{e:e}");
    // At rest under τ the platform stays at rest.
    let qdd = paper::forward_dynamics(&t, &paper::leg_forces(&tau));
    assert!(qdd.amax() < 1e-9, "{:e}", qdd.amax());
}

#[test]
fn projection_returns_to_the_manifold() {
    let m = Mechanism::default();
    let mut rng = Rng(5);
    for _ in 0..6 {
        let (x, xd) = random_pose(&mut rng);
        let (q0, qd0) = paper::state_of_pose(&m, &x, &xd);
        let mut q = q0 + rng.v18(1e-3);
        let mut qd = qd0 + rng.v18(1e-2);
        paper::project(&m, &mut q, &mut qd);
        let eta = paper::constraints(&m, &q).norm();
        let vel = (paper::constraint_jacobian(&m, &q) * qd).norm();
        assert!(eta <= 1e-13 && vel <= 1e-13, "|η| {eta:e}, |J_η q̇| {vel:e}");
        assert!((q - q0).amax() < 1e-2);
    }
}

#[test]
#[ignore = "timing; run with --release --ignored --nocapture"]
fn cost_of_terms_and_forward_dynamics() {
    let m = Mechanism::default();
    let mut rng = Rng(1);
    let (x, xd) = random_pose(&mut rng);
    let (q, qd) = paper::state_of_pose(&m, &x, &xd);
    let f = rng.v18(100.0);
    let mut samples = Vec::new();
    let mut sink = 0.0;
    for _ in 0..200 {
        let start = std::time::Instant::now();
        for _ in 0..50 {
            let t = paper::terms(&m, &std::hint::black_box(q), &qd);
            sink += paper::forward_dynamics(&t, &f)[0];
        }
        samples.push(start.elapsed().as_secs_f64() / 50.0);
    }
    samples.sort_by(|a, b| a.partial_cmp(b).unwrap());
    println!(
        "terms + forward_dynamics: median {:.2} µs (min {:.2}) [{sink:e}]",
        samples[100] * 1e6,
        samples[0] * 1e6
    );
    let t = paper::terms(&m, &q, &qd);
    let mut s2 = Vec::new();
    for _ in 0..200 {
        let start = std::time::Instant::now();
        for _ in 0..50 {
            sink += paper::control_actuated(&t, &std::hint::black_box(f))[0];
            sink += paper::control_min_norm(&t, &std::hint::black_box(f))[0];
        }
        s2.push(start.elapsed().as_secs_f64() / 50.0);
    }
    s2.sort_by(|a, b| a.partial_cmp(b).unwrap());
    println!(
        "control_actuated + control_min_norm: median {:.2} µs [{sink:e}]",
        s2[100] * 1e6
    );
}

#[test]
fn near_the_paper_path_singularity_only_the_actuated_forces_blow_up() {
    let m = Mechanism::default();
    let (x0, x1) = (kinematics::paper_start(), kinematics::paper_end());
    let det = |s: f64| kinematics::leg_jacobian(&m, &(x0 + s * (x1 - x0))).determinant();
    let (mut lo, mut hi) = (0.5, 1.0);
    assert!(det(lo) * det(hi) < 0.0, "det J keeps its sign");
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if det(lo) * det(mid) <= 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let statics = |s: f64| {
        let (q, qd) = paper::state_of_pose(&m, &(x0 + s * (x1 - x0)), &Vector6::zeros());
        let t = paper::terms(&m, &q, &qd);
        let zero = Vector18::zeros();
        (
            paper::control_actuated(&t, &zero).norm(),
            paper::control_min_norm(&t, &zero).norm(),
        )
    };
    let (tau0, f0) = statics(0.0);
    let (tau1, f1) = statics(lo - 1e-6);
    println!(
        "singularity at s = {lo:.6}: |τ| {tau0:.1} → {tau1:.3e}, |F_min-norm| {f0:.1} → {f1:.1}"
    );
    assert!(tau1 > 1e3 * tau0);
    assert!(f1 < 3.0 * f0);
}
