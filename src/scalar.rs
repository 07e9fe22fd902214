//! The scalar the reduced formulation's right-hand side is written in: `f64` for the integrator, and
//! `Dual64` (a forward-mode dual number, value and one directional derivative) for the exact
//! directional derivatives a Model Exchange importer asks for. One copy of the equations serves both.

use nalgebra::{RealField, SMatrix};
pub use num_dual::Dual64;
use std::ops::{Add, Div, Mul, Sub};

/// A real scalar that mixes with `f64` constants (the mechanism's data stay `f64`).
pub trait Real:
    RealField
    + Copy
    + From<f64>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
{
    /// The value, without any derivative part.
    fn value(self) -> f64;
}

impl Real for f64 {
    #[inline(always)]
    fn value(self) -> f64 {
        self
    }
}

impl Real for Dual64 {
    #[inline(always)]
    fn value(self) -> f64 {
        self.re
    }
}

/// A matrix of `f64` data in the scalar `T`.
#[inline(always)]
pub fn lift<T: Real, const R: usize, const C: usize>(a: &SMatrix<f64, R, C>) -> SMatrix<T, R, C> {
    a.map(T::from)
}

/// The values of a matrix of `T`.
#[inline(always)]
pub fn values<T: Real, const R: usize, const C: usize>(a: &SMatrix<T, R, C>) -> SMatrix<f64, R, C> {
    a.map(T::value)
}

/// The derivative parts of a matrix of duals.
pub fn derivatives<const R: usize, const C: usize>(
    a: &SMatrix<Dual64, R, C>,
) -> SMatrix<f64, R, C> {
    a.map(|v| v.eps)
}

/// The duals of value `a` and derivative part `da`.
pub fn duals<const R: usize, const C: usize>(
    a: &SMatrix<f64, R, C>,
    da: &SMatrix<f64, R, C>,
) -> SMatrix<Dual64, R, C> {
    a.zip_map(da, Dual64::new)
}
