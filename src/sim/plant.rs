//! The two formulations behind one trait: the state vector, the equations at a state, ẏ under given
//! generalized forces, and what the state implies (pose, legs, residual).

use crate::control::{Control, Forces};
use crate::kinematics::{forward, lengths_and_rates};
use crate::paper;
use crate::params::Mechanism;
use crate::reduced::Dynamics;
use crate::rotation::omega_map_inverse;
use crate::scalar::Real;
use crate::trajectory::Trajectory;
use nalgebra::{SVector, Vector3, Vector6};

/// One formulation's state vector y and its equations of motion.
pub trait Plant<const N: usize> {
    /// The equations at one state: what both the control law and ẏ need, computed once.
    type Equations;
    /// y at the pose x moving with ẋ.
    fn start(m: &Mechanism, x: &Vector6<f64>, x_dot: &Vector6<f64>) -> SVector<f64, N>;
    fn equations(m: &Mechanism, y: &SVector<f64, N>) -> Self::Equations;
    /// The control law's generalized forces at (t, y) (control.rs, in this plant's coordinates);
    /// `None` if they are not finite.
    fn control(
        m: &Mechanism,
        path: &Trajectory,
        control: &Control,
        t: f64,
        y: &SVector<f64, N>,
        e: &Self::Equations,
    ) -> Option<Forces>;
    /// ẏ under the generalized forces F.
    fn derivative(y: &SVector<f64, N>, e: &Self::Equations, f: &Forces) -> SVector<f64, N>;
    /// The pose x the state implies (all the step checks need); `None` if there is none.
    fn position(m: &Mechanism, y: &SVector<f64, N>) -> Option<Vector6<f64>>;
    /// The pose x and its rate ẋ.
    fn pose(m: &Mechanism, y: &SVector<f64, N>) -> Option<(Vector6<f64>, Vector6<f64>)>;
    /// Corrects constraint drift after an accepted step; true if y changed.
    fn project(m: &Mechanism, y: &mut SVector<f64, N>) -> bool;
    fn leg_lengths(m: &Mechanism, y: &SVector<f64, N>) -> Vector6<f64>;
    fn leg_rates(m: &Mechanism, y: &SVector<f64, N>) -> Vector6<f64>;
    /// |η(q)|.
    fn residual(m: &Mechanism, y: &SVector<f64, N>) -> f64;
}

pub(crate) fn halves<T: Real, const H: usize, const N: usize>(
    y: &SVector<T, N>,
) -> (SVector<T, H>, SVector<T, H>) {
    (y.fixed_rows::<H>(0).into(), y.fixed_rows::<H>(H).into())
}

fn join<T: Real, const H: usize, const N: usize>(
    a: &SVector<T, H>,
    b: &SVector<T, H>,
) -> SVector<T, N> {
    let mut y = SVector::<T, N>::zeros();
    y.fixed_rows_mut::<H>(0).copy_from(a);
    y.fixed_rows_mut::<H>(H).copy_from(b);
    y
}

/// ẏ = (ẋ, ẍ) of the reduced formulation under the generalized forces F, in any scalar (one copy
/// for the integrator and for exact derivatives).
pub(crate) fn reduced_derivative<T: Real>(
    y: &SVector<T, 12>,
    d: &Dynamics<T>,
    f: &Forces<T>,
) -> SVector<T, 12> {
    // The plant moves under the forces the controller computed, not under the wrench it wanted.
    let wrench = match f {
        Forces::Legs(f) => d.wrench_of_leg_forces(f),
        Forces::All(f) => d.wrench_of(f),
    };
    join(&y.fixed_rows::<6>(6).into(), &d.acceleration(&wrench))
}

/// y = (x, ẋ), the six pose coordinates: `reduced`.
pub struct ReducedPlant;

impl Plant<12> for ReducedPlant {
    type Equations = Dynamics;

    fn start(_: &Mechanism, x: &Vector6<f64>, x_dot: &Vector6<f64>) -> SVector<f64, 12> {
        join(x, x_dot)
    }

    fn equations(m: &Mechanism, y: &SVector<f64, 12>) -> Dynamics {
        let (x, x_dot) = halves(y);
        Dynamics::new(m, &x, &x_dot)
    }

    fn control(
        m: &Mechanism,
        path: &Trajectory,
        control: &Control,
        t: f64,
        y: &SVector<f64, 12>,
        d: &Dynamics,
    ) -> Option<Forces> {
        let (x, x_dot) = y.as_slice().split_at(6);
        control.pose_law(m, path, t, d, x.try_into().ok()?, x_dot.try_into().ok()?)
    }

    fn derivative(y: &SVector<f64, 12>, d: &Dynamics, f: &Forces) -> SVector<f64, 12> {
        reduced_derivative(y, d, f)
    }

    fn position(_: &Mechanism, y: &SVector<f64, 12>) -> Option<Vector6<f64>> {
        Some(y.fixed_rows::<6>(0).into())
    }

    fn pose(_: &Mechanism, y: &SVector<f64, 12>) -> Option<(Vector6<f64>, Vector6<f64>)> {
        Some(halves(y))
    }

    fn project(_: &Mechanism, _: &mut SVector<f64, 12>) -> bool {
        false
    }

    fn leg_lengths(m: &Mechanism, y: &SVector<f64, 12>) -> Vector6<f64> {
        let (x, _) = halves(y);
        lengths_and_rates(m, &x, &Vector6::zeros()).0
    }

    fn leg_rates(m: &Mechanism, y: &SVector<f64, 12>) -> Vector6<f64> {
        let (x, x_dot) = halves(y);
        lengths_and_rates(m, &x, &x_dot).1
    }

    fn residual(_: &Mechanism, _: &SVector<f64, 12>) -> f64 {
        0.0
    }
}

/// y = (q, q̇), the paper's 18 coordinates: `paper`. The PD acts on q (eq 21).
pub struct PaperPlant;

impl Plant<36> for PaperPlant {
    type Equations = paper::Equations;

    fn start(m: &Mechanism, x: &Vector6<f64>, x_dot: &Vector6<f64>) -> SVector<f64, 36> {
        let (q, q_dot) = paper::state_of_pose(m, x, x_dot);
        join(&q, &q_dot)
    }

    fn equations(m: &Mechanism, y: &SVector<f64, 36>) -> paper::Equations {
        let (q, q_dot) = halves(y);
        paper::equations(m, &q, &q_dot)
    }

    fn control(
        m: &Mechanism,
        path: &Trajectory,
        control: &Control,
        t: f64,
        y: &SVector<f64, 36>,
        terms: &paper::Equations,
    ) -> Option<Forces> {
        let (q, q_dot) = halves(y);
        control
            .joint_law(m, path, t, &q, &q_dot, terms)
            .map(Forces::All)
    }

    fn derivative(y: &SVector<f64, 36>, terms: &paper::Equations, f: &Forces) -> SVector<f64, 36> {
        join(
            &y.fixed_rows::<18>(18).into(),
            &paper::forward_dynamics(terms, &f.full()),
        ) // eq 16
    }

    fn position(m: &Mechanism, y: &SVector<f64, 36>) -> Option<Vector6<f64>> {
        forward(m, &y.fixed_rows::<18>(0).into())
    }

    fn pose(m: &Mechanism, y: &SVector<f64, 36>) -> Option<(Vector6<f64>, Vector6<f64>)> {
        let (q, q_dot) = halves::<f64, 18, 36>(y);
        let x = forward(m, &q)?;
        let (p_dot, omega) = paper::platform_velocity(m, &q, &q_dot);
        let c: Vector3<f64> = x.fixed_rows::<3>(3).into();
        Some((x, join(&p_dot, &(omega_map_inverse(&c) * omega))))
    }

    fn project(m: &Mechanism, y: &mut SVector<f64, 36>) -> bool {
        let (mut q, mut q_dot) = halves(y);
        paper::project(m, &mut q, &mut q_dot);
        *y = join(&q, &q_dot);
        true
    }

    fn leg_lengths(_: &Mechanism, y: &SVector<f64, 36>) -> Vector6<f64> {
        y.fixed_rows::<6>(0).into()
    }

    fn leg_rates(_: &Mechanism, y: &SVector<f64, 36>) -> Vector6<f64> {
        y.fixed_rows::<6>(18).into()
    }

    fn residual(m: &Mechanism, y: &SVector<f64, 36>) -> f64 {
        paper::constraints(m, &y.fixed_rows::<18>(0).into()).norm()
    }
}
