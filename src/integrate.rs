//! An embedded Runge-Kutta 5(4) (Dormand-Prince) with error control, on fixed-size vectors.
//!
//! Written by hand: the Rust ODE crates allocate per step or lack fixed-size states, and the whole
//! integrator state must be a few plain numbers so that an FMU state can be copied and serialized.

use nalgebra::SVector;

/// Step-size control: the local error of each component is kept below `abs + rel·|y|`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerance {
    pub rel: f64,
    pub abs: f64,
}

/// Work done so far.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    pub evaluations: u64,
    pub accepted: u64,
    pub rejected: u64,
}

/// Why an integration stopped before its end time.
#[derive(Clone, Debug, PartialEq)]
pub enum Failure<E> {
    /// The right-hand side or the step check refused, and smaller steps did not help.
    Model { time: f64, error: E },
    /// The step size fell below `h_min` (the problem is too stiff or singular).
    StepSize { time: f64, h: f64 },
    /// One call took more than `max_steps` steps: the interval is far longer than the dynamics allow.
    TooManySteps { time: f64, steps: u64 },
}

/// The integrator's whole state: the next step size and the work counters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dopri5 {
    pub tolerance: Tolerance,
    /// The step size to try next; 0 = choose one.
    pub h: f64,
    pub h_min: f64,
    /// Trial steps allowed in one `integrate` call.
    pub max_steps: u64,
    pub stats: Stats,
}

const C: [f64; 6] = [0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 6] = [
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// The 5th-order weights minus the embedded 4th-order ones.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// The first step size tried (s), then adapted.
pub const INITIAL_STEP: f64 = 1e-3;

impl Dopri5 {
    pub fn new(tolerance: Tolerance) -> Self {
        Self {
            tolerance,
            h: 0.0,
            h_min: 1e-12,
            max_steps: 100_000,
            stats: Stats::default(),
        }
    }

    /// Advances y from t0 to t1. After each accepted step, `accept(t, y)` may correct y (a projection,
    /// answering `Ok(true)`) or refuse the step's end state; a refusal ends the integration there.
    pub fn integrate<const N: usize, Err>(
        &mut self,
        mut f: impl FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, Err>,
        mut accept: impl FnMut(f64, &mut SVector<f64, N>) -> Result<bool, Err>,
        t0: f64,
        y: &mut SVector<f64, N>,
        t1: f64,
    ) -> Result<(), Failure<Err>> {
        self.integrate_fsal(
            &mut (),
            |_, t, y, _| f(t, y),
            |_, t, y| accept(t, y),
            t0,
            y,
            t1,
            &mut None,
        )
    }

    /// `integrate`, taking ẏ(t0) from `fsal` if it holds it, and leaving ẏ(t1) there (first same as
    /// last across calls) unless `accept` corrected the end state. `f(t, y, end)` is told whether y
    /// is a trial step's end state (the last stage), which `accept` then sees if the step is taken.
    /// Both are lent `context`, state they share (cheaper than a `RefCell` both closures borrow).
    #[allow(clippy::too_many_arguments)]
    pub fn integrate_fsal<const N: usize, Err, Ctx>(
        &mut self,
        context: &mut Ctx,
        mut f: impl FnMut(&mut Ctx, f64, &SVector<f64, N>, bool) -> Result<SVector<f64, N>, Err>,
        mut accept: impl FnMut(&mut Ctx, f64, &mut SVector<f64, N>) -> Result<bool, Err>,
        t0: f64,
        y: &mut SVector<f64, N>,
        t1: f64,
        fsal: &mut Option<SVector<f64, N>>,
    ) -> Result<(), Failure<Err>> {
        let span = t1 - t0;
        if span <= 0.0 {
            return Ok(());
        }
        let mut t = t0;
        // The first guess is not clamped to the span: a short last step (below) is cut to fit and
        // leaves `h` as it was, so a tiny first interval cannot carry a tiny step into the next one.
        if !(self.h > 0.0 && self.h.is_finite()) {
            self.h = INITIAL_STEP;
        }
        let mut k1 = match fsal.take() {
            Some(k) => k,
            None => {
                self.stats.evaluations += 1;
                match f(context, t, y, false) {
                    Ok(k) => k,
                    Err(error) => return Err(Failure::Model { time: t, error }),
                }
            }
        };
        let end_slack = 1e-12 * t1.abs().max(span);
        let mut steps = 0u64;
        loop {
            steps += 1;
            if steps > self.max_steps {
                return Err(Failure::TooManySteps {
                    time: t,
                    steps: self.max_steps,
                });
            }
            let last = t + self.h >= t1 - end_slack;
            let h = if last { t1 - t } else { self.h };
            match self.step(&mut |t, y, end| f(context, t, y, end), t, y, &k1, h) {
                Ok((mut y_new, k7, err)) if err <= 1.0 => {
                    let t_new = if last { t1 } else { t + h };
                    let corrected = match accept(context, t_new, &mut y_new) {
                        Ok(corrected) => corrected,
                        Err(error) => return Err(Failure::Model { time: t_new, error }),
                    };
                    self.stats.accepted += 1;
                    *y = y_new;
                    t = t_new;
                    // A last step cut short of `h` keeps it: no powf then (a 1 ms master step).
                    if !last || h >= self.h {
                        self.h = h * (0.9 * err.max(1e-10).powf(-0.2)).clamp(0.2, 5.0);
                    }
                    if last {
                        *fsal = (!corrected).then_some(k7);
                        return Ok(());
                    }
                    k1 = if corrected {
                        match f(context, t, y, false) {
                            Ok(k) => k,
                            Err(error) => return Err(Failure::Model { time: t, error }),
                        }
                    } else {
                        k7
                    };
                }
                Ok((_, _, err)) => {
                    self.stats.rejected += 1;
                    let shrink = if err.is_finite() {
                        (0.9 * err.powf(-0.2)).clamp(0.2, 1.0)
                    } else {
                        0.25
                    };
                    self.h = h * shrink;
                }
                Err(error) => {
                    self.stats.rejected += 1;
                    self.h = 0.25 * h;
                    if self.h < self.h_min {
                        return Err(Failure::Model { time: t, error });
                    }
                }
            }
            if self.h < self.h_min {
                return Err(Failure::StepSize { time: t, h: self.h });
            }
        }
    }

    /// One trial step: the 5th-order solution, its last stage (FSAL) and the scaled error norm.
    #[allow(clippy::type_complexity)]
    fn step<const N: usize, Err>(
        &mut self,
        f: &mut impl FnMut(f64, &SVector<f64, N>, bool) -> Result<SVector<f64, N>, Err>,
        t: f64,
        y: &SVector<f64, N>,
        k1: &SVector<f64, N>,
        h: f64,
    ) -> Result<(SVector<f64, N>, SVector<f64, N>, f64), Err> {
        // On plain arrays (nalgebra's `y += c * k` built a temporary per term). k: k_2 … k_7, k_1
        // being k1; filled with copies of it, cheaper than a memset of zeros.
        let (y, k1) = (&y.data.0[0], &k1.data.0[0]);
        let mut k = [*k1; 6];
        let mut y_new = *y;
        for s in 0..6 {
            y_new = stage(y, k1, &k, s, h);
            self.stats.evaluations += 1;
            k[s] = f(t + C[s] * h, &SVector::from(y_new), s == 5)?.data.0[0];
        }
        // The error estimate h Σ_j E[j] k_j, summed in place.
        let mut err = [0.0; N];
        for j in 0..7 {
            let (c, kj) = (h * E[j], if j == 0 { k1 } else { &k[j - 1] });
            for (e, kj) in err.iter_mut().zip(kj) {
                *e += c * kj;
            }
        }
        let tol = self.tolerance;
        let mut sum = 0.0;
        let mut finite = true;
        for i in 0..N {
            let scale = tol.abs + tol.rel * y[i].abs().max(y_new[i].abs());
            sum += (err[i] / scale).powi(2);
            finite &= y_new[i].is_finite();
        }
        let norm = if finite {
            (sum / N as f64).sqrt()
        } else {
            f64::INFINITY
        };
        Ok((SVector::from(y_new), SVector::from(k[5]), norm))
    }
}

/// Stage s's state y + h Σ_j A[s][j] k_j (k_1, then `k`), summed in place in j's order. A loop
/// over s, not unrolled: unrolled stage sums for both formulations' states cost 4.8 kB of the
/// FMUs' 1 MiB budget. The loop over all six j (zeros skipped), not j ≤ s, is unrolled: with s's
/// bound it stayed a scalar loop, dearer than nalgebra's sums.
fn stage<const N: usize>(
    y: &[f64; N],
    k1: &[f64; N],
    k: &[[f64; N]; 6],
    s: usize,
    h: f64,
) -> [f64; N] {
    let mut y_new = *y;
    for j in 0..6 {
        if A[s][j] != 0.0 {
            let (c, kj) = (h * A[s][j], if j == 0 { k1 } else { &k[j - 1] });
            for (v, kj) in y_new.iter_mut().zip(kj) {
                *v += c * kj;
            }
        }
    }
    y_new
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    fn oscillator(_t: f64, y: &Vector2<f64>) -> Result<Vector2<f64>, &'static str> {
        Ok(Vector2::new(y[1], -y[0]))
    }

    #[test]
    fn harmonic_oscillator_error_follows_the_tolerance() {
        for tol in [1e-6, 1e-9, 1e-12] {
            let mut ode = Dopri5::new(Tolerance { rel: tol, abs: tol });
            let mut y = Vector2::new(1.0, 0.0);
            let t_end = 20.0;
            ode.integrate(oscillator, |_, _| Ok(false), 0.0, &mut y, t_end)
                .unwrap();
            let exact = Vector2::new(t_end.cos(), -t_end.sin());
            let err = (y - exact).amax();
            assert!(err < 200.0 * tol, "tol {tol}: error {err}");
            assert!(
                err > 1e-3 * tol,
                "tol {tol}: error {err} suspiciously small"
            );
        }
    }

    #[test]
    fn splitting_the_interval_lands_on_each_end_time() {
        let mut ode = Dopri5::new(Tolerance {
            rel: 1e-10,
            abs: 1e-10,
        });
        let mut y = Vector2::new(1.0, 0.0);
        for n in 1..=100 {
            let t0 = f64::from(n - 1) * 0.01;
            ode.integrate(
                oscillator,
                |_, _| Ok(false),
                t0,
                &mut y,
                f64::from(n) * 0.01,
            )
            .unwrap();
        }
        assert!((y[0] - 1f64.cos()).abs() < 1e-9);
    }

    /// A tiny first interval must not leave a tiny step for the next one (DoStep(0, 1e-14) then
    /// DoStep(1e-14, 1e-3) was refused with "the step fell to 2.5e-13 s").
    #[test]
    fn a_tiny_first_interval_leaves_a_usable_step() {
        let mut ode = Dopri5::new(Tolerance {
            rel: 1e-10,
            abs: 1e-10,
        });
        let mut y = Vector2::new(1.0, 0.0);
        ode.integrate(oscillator, |_, _| Ok(false), 0.0, &mut y, 1e-14)
            .unwrap();
        assert!(ode.h >= ode.h_min, "{}", ode.h);
        ode.integrate(oscillator, |_, _| Ok(false), 1e-14, &mut y, 1e-3)
            .unwrap();
        assert!((y[0] - 1e-3f64.cos()).abs() < 1e-12);
    }

    #[test]
    fn an_overlong_interval_is_refused_in_bounded_time() {
        let mut ode = Dopri5::new(Tolerance {
            rel: 1e-10,
            abs: 1e-10,
        });
        let mut y = Vector2::new(1.0, 0.0);
        let r = ode.integrate(oscillator, |_, _| Ok(false), 0.0, &mut y, 1e300);
        assert!(
            matches!(r, Err(Failure::TooManySteps { steps: 100_000, .. })),
            "{r:?}"
        );
    }

    #[test]
    fn a_refusing_model_fails_with_its_error_and_time() {
        let mut ode = Dopri5::new(Tolerance {
            rel: 1e-8,
            abs: 1e-8,
        });
        let mut y = Vector2::new(1.0, 0.0);
        let r = ode.integrate(
            |t, y: &Vector2<f64>| {
                if t < 0.5 {
                    oscillator(t, y)
                } else {
                    Err("beyond")
                }
            },
            |_, _| Ok(false),
            0.0,
            &mut y,
            1.0,
        );
        match r {
            Err(Failure::Model { time, error }) => {
                assert_eq!(error, "beyond");
                assert!((0.49..0.5).contains(&time), "{time}");
            }
            other => panic!("{other:?}"),
        }
    }
}
