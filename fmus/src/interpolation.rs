//! Inputs that follow the polynomial a master gives with fmi2SetRealInputDerivatives
//! (`canInterpolateInputs="true"`): u(t) = u + u̇ (t − t_c) + ü (t − t_c)² / 2, one anchor time t_c
//! for all elements of an [`Input`]. Setting a value or a derivative at time t first re-anchors the
//! polynomial at t (exact for a quadratic, so the other elements are unchanged), then replaces one
//! coefficient; a value set by fmi2SetReal resets its element's derivatives, so a master that never
//! sets derivatives gets the zero-order hold it had.

use nalgebra::SVector;
use srspm::sim::Input;

/// Highest input derivative order the FMUs honour (ü).
pub const MAX_ORDER: i32 = 2;

/// (u(t), u̇(t), ü) of `input`.
fn at<const D: usize>(input: &Input<D>, t: f64) -> [SVector<f64, D>; 3] {
    match &input.derivatives {
        None => [input.value, SVector::zeros(), SVector::zeros()],
        Some((t_c, rate, acceleration)) => {
            [input.at(t), rate + (t - t_c) * acceleration, *acceleration]
        }
    }
}

/// The `order`-th time derivative of `input` at `t` (order 0: the value).
pub fn derivative<const D: usize>(input: &Input<D>, t: f64, order: usize) -> SVector<f64, D> {
    at(input, t)[order]
}

/// Sets coefficient `order` (0 the value, 1 u̇, 2 ü) of element `i` at time `t`; a value resets
/// the element's derivatives. With no derivative left the input is a plain hold.
pub fn set<const D: usize>(input: &mut Input<D>, t: f64, i: usize, order: usize, v: f64) {
    let mut c = at(input, t);
    c[order][i] = v;
    if order == 0 {
        c[1][i] = 0.0;
        c[2][i] = 0.0;
    }
    let [value, rate, acceleration] = c;
    let held = rate.iter().chain(&acceleration).all(|x| *x == 0.0);
    *input = Input {
        value,
        derivatives: (!held).then_some((t, rate, acceleration)),
    };
}

/// 2 + 3 D numbers: a flag (1 if the input varies), t_c, u, u̇, ü.
pub fn save<const D: usize>(input: &Input<D>) -> Vec<f64> {
    let (flag, (t_c, rate, acceleration)) = match input.derivatives {
        Some(d) => (1.0, d),
        None => (0.0, (0.0, SVector::zeros(), SVector::zeros())),
    };
    let mut v = vec![flag, t_c];
    for part in [&input.value, &rate, &acceleration] {
        v.extend(part.iter());
    }
    v
}

/// The inverse of [`save`], from the records `next` gives (each already checked finite).
pub fn load<const D: usize>(
    mut next: impl FnMut(&str) -> Result<f64, String>,
) -> Result<Input<D>, String> {
    let flag = next("the inputs' interpolation flag")?;
    if flag != 0.0 && flag != 1.0 {
        return Err(format!(
            "the inputs' interpolation flag is {}, not 0 or 1",
            fmi2::Num(flag)
        ));
    }
    let t_c = next("the inputs' anchor time")?;
    let mut part = |what: &str| -> Result<SVector<f64, D>, String> {
        let mut v = SVector::<f64, D>::zeros();
        for x in v.iter_mut() {
            *x = next(what)?;
        }
        Ok(v)
    };
    let value = part("the inputs")?;
    let rate = part("the inputs' first derivatives")?;
    let acceleration = part("the inputs' second derivatives")?;
    let unused = t_c != 0.0 || rate.iter().chain(&acceleration).any(|x| *x != 0.0);
    if flag == 0.0 && unused {
        return Err("the inputs are held (flag 0) but the state gives them derivatives".into());
    }
    Ok(Input {
        value,
        derivatives: (flag == 1.0).then_some((t_c, rate, acceleration)),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    #[test]
    fn re_anchoring_keeps_the_other_elements_and_a_value_resets_its_own() {
        let mut u = Input::held(Vector2::new(1.0, 2.0));
        set(&mut u, 0.0, 0, 1, 3.0); // u0 = 1 + 3 t
        set(&mut u, 0.0, 1, 2, -4.0); // u1 = 2 - 2 t²
        set(&mut u, 0.5, 1, 1, 1.0); // u1 from 0.5: 1.5 + (t - 0.5) - 2 (t - 0.5)²
        let t = 0.75;
        assert!((u.at(t)[0] - (1.0 + 3.0 * t)).abs() < 1e-15);
        assert!((u.at(t)[1] - (1.5 + 0.25 - 2.0 * 0.0625)).abs() < 1e-15);
        assert!((derivative(&u, t, 1)[1] - (1.0 - 4.0 * 0.25)).abs() < 1e-15);
        set(&mut u, t, 0, 0, 7.0);
        assert_eq!(u.at(2.0)[0], 7.0);
        assert_eq!(derivative(&u, 2.0, 1)[0], 0.0);
        set(&mut u, 1.0, 1, 0, 0.0);
        assert_eq!(
            u,
            Input::held(Vector2::new(7.0, 0.0)),
            "no derivative left: a hold"
        );
        let mut records = save(&u).into_iter();
        let back = load::<2>(|_| Ok(records.next().unwrap())).unwrap();
        assert_eq!(back, u);
    }
}
