//! The sweep's reductions of sampled outputs, computed as the samples arrive, to the bits of the
//! numpy expressions in `worker.reduce` (python/srspm/sweep): NaN propagates through max, min and
//! max-abs; among equal values the later one wins (numpy's reduction keeps the later of a tie, which
//! decides only the sign of a zero); time-of-max is the first time of the largest row maximum, or
//! of the first row holding a NaN (numpy's argmax).

/// One reduction, by its code in the C ABI (the order of `worker.REDUCTIONS`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reduction {
    Max,
    Min,
    Final,
    MaxAbs,
    TimeOfMax,
}

impl Reduction {
    pub fn from_code(code: i32) -> Option<Self> {
        Some(match code {
            0 => Self::Max,
            1 => Self::Min,
            2 => Self::Final,
            3 => Self::MaxAbs,
            4 => Self::TimeOfMax,
            _ => return None,
        })
    }
}

/// The running state of one metric over the samples seen so far.
#[derive(Clone, Copy, Debug)]
pub struct Reducer {
    reduction: Reduction,
    value: f64,
    time: f64,
    nan: bool,
    seen: bool,
}

/// `b` if it is not less than `a` (numpy's max keeps the later of equal values).
fn later_max(a: f64, b: f64) -> f64 {
    if b >= a {
        b
    } else {
        a
    }
}

fn later_min(a: f64, b: f64) -> f64 {
    if b <= a {
        b
    } else {
        a
    }
}

impl Reducer {
    pub fn new(reduction: Reduction) -> Self {
        Self {
            reduction,
            value: f64::NAN,
            time: f64::NAN,
            nan: false,
            seen: false,
        }
    }

    /// One sample at time `t`: the metric's outputs, in the metric's order.
    pub fn observe(&mut self, t: f64, values: impl Iterator<Item = f64>) {
        match self.reduction {
            Reduction::Max | Reduction::Min | Reduction::MaxAbs => {
                for x in values {
                    let x = if self.reduction == Reduction::MaxAbs {
                        x.abs()
                    } else {
                        x
                    };
                    if x.is_nan() {
                        self.nan = true;
                    } else if !self.seen {
                        self.value = x;
                        self.seen = true;
                    } else if self.reduction == Reduction::Min {
                        self.value = later_min(self.value, x);
                    } else {
                        self.value = later_max(self.value, x);
                    }
                }
            }
            Reduction::Final => {
                let mut values = values;
                self.value = values.next().unwrap_or(f64::NAN);
                self.seen = true;
            }
            Reduction::TimeOfMax => {
                let mut row = f64::NAN;
                let mut row_nan = false;
                for x in values {
                    if x.is_nan() {
                        row_nan = true;
                    } else if row.is_nan() {
                        row = x;
                    } else {
                        row = later_max(row, x);
                    }
                }
                if self.nan {
                    return; // argmax: the first NaN row, already found
                }
                if row_nan {
                    self.nan = true;
                    self.time = t;
                } else if !self.seen || row > self.value {
                    self.value = row;
                    self.time = t;
                }
                self.seen = true;
            }
        }
    }

    /// The metric; NaN for a run with no sample (refused at initialization).
    pub fn result(&self) -> f64 {
        match self.reduction {
            _ if !self.seen && !self.nan => f64::NAN,
            Reduction::Max | Reduction::Min | Reduction::MaxAbs if self.nan => f64::NAN,
            Reduction::TimeOfMax => self.time,
            _ => self.value,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reduce(r: Reduction, times: &[f64], rows: &[&[f64]]) -> f64 {
        let mut m = Reducer::new(r);
        for (t, row) in times.iter().zip(rows) {
            m.observe(*t, row.iter().copied());
        }
        m.result()
    }

    #[test]
    fn each_reduction_of_a_small_table() {
        let t = [0.0, 0.1, 0.2];
        let rows: [&[f64]; 3] = [&[1.0, -5.0], &[3.0, 2.0], &[3.0, 0.5]];
        assert_eq!(reduce(Reduction::Max, &t, &rows), 3.0);
        assert_eq!(reduce(Reduction::Min, &t, &rows), -5.0);
        assert_eq!(reduce(Reduction::MaxAbs, &t, &rows), 5.0);
        assert_eq!(reduce(Reduction::Final, &t, &rows), 3.0);
        // The first time the row maximum is largest: 0.1, not the tie at 0.2.
        assert_eq!(reduce(Reduction::TimeOfMax, &t, &rows), 0.1);
    }

    #[test]
    fn nan_propagates_and_time_of_max_finds_the_first_nan_row() {
        let t = [0.0, 0.1, 0.2, 0.3];
        let rows: [&[f64]; 4] = [&[1.0], &[f64::NAN], &[9.0], &[f64::NAN]];
        assert!(reduce(Reduction::Max, &t, &rows).is_nan());
        assert!(reduce(Reduction::Min, &t, &rows).is_nan());
        assert!(reduce(Reduction::MaxAbs, &t, &rows).is_nan());
        assert!(reduce(Reduction::Final, &t, &rows).is_nan());
        assert_eq!(reduce(Reduction::TimeOfMax, &t, &rows), 0.1);
    }

    #[test]
    fn ties_of_signed_zeros_keep_the_later_one_and_no_sample_is_nan() {
        let t = [0.0, 0.1];
        let rows: [&[f64]; 2] = [&[0.0], &[-0.0]];
        assert!(reduce(Reduction::Max, &t, &rows).is_sign_negative());
        assert!(reduce(Reduction::Min, &t, &rows).is_sign_negative());
        let rows: [&[f64]; 2] = [&[-0.0], &[0.0]];
        assert!(reduce(Reduction::Max, &t, &rows).is_sign_positive());
        for r in [
            Reduction::Max,
            Reduction::Min,
            Reduction::Final,
            Reduction::MaxAbs,
            Reduction::TimeOfMax,
        ] {
            assert!(reduce(r, &[], &[]).is_nan(), "{r:?}");
        }
    }
}
