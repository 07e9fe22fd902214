//! Variable tables as static data: concatenation of shared rows and the fingerprint GUID, both
//! at compile time, so no table allocates (nothing is left behind when the library unloads).

use crate::variables::*;

/// The number of rows in `parts`, for [`table`].
pub const fn table_len<S>(parts: &[&[Variable<S>]]) -> usize {
    let mut n = 0;
    let mut i = 0;
    while i < parts.len() {
        n += parts[i].len();
        i += 1;
    }
    n
}

/// The concatenation of `parts` as one array, at compile time, so a table made of shared rows is
/// static data: `static TABLE: [Variable<S>; table_len(PARTS)] = table(PARTS);`.
///
/// # Panics
/// At compile time, if `N` is not [`table_len`]`(parts)` or `parts` is empty.
pub const fn table<S, const N: usize>(parts: &[&[Variable<S>]]) -> [Variable<S>; N] {
    assert!(table_len(parts) == N, "N must be table_len(parts)");
    let mut k = 0;
    while parts[k].is_empty() {
        k += 1;
    }
    let mut out = [parts[k][0]; N];
    let mut n = 0;
    let mut i = 0;
    while i < parts.len() {
        let mut j = 0;
        while j < parts[i].len() {
            out[n] = parts[i][j];
            n += 1;
            j += 1;
        }
        i += 1;
    }
    out
}

const FNV128_OFFSET: u128 = 0x6c62_272e_07bb_0142_62b8_2175_6295_c58d;
const FNV128_PRIME: u128 = 0x0000_0000_0100_0000_0000_0000_0000_013b;

const fn fnv(mut h: u128, bytes: &[u8]) -> u128 {
    let mut i = 0;
    while i < bytes.len() {
        h ^= bytes[i] as u128;
        h = h.wrapping_mul(FNV128_PRIME);
        i += 1;
    }
    // A separator, so that ("ab", "c") and ("a", "bc") differ.
    h ^= 0xff;
    h.wrapping_mul(FNV128_PRIME)
}

const fn fnv_opt_str(h: u128, s: Option<&str>) -> u128 {
    match s {
        Some(s) => fnv(fnv(h, &[1]), s.as_bytes()),
        None => fnv(h, &[0]),
    }
}

const fn fnv_opt_f64(h: u128, x: Option<f64>) -> u128 {
    match x {
        Some(x) => fnv(fnv(h, &[1]), &x.to_bits().to_le_bytes()),
        None => fnv(h, &[0]),
    }
}

/// A GUID that fingerprints the interface: FNV-1a 128 over the model identifier and every row's
/// value reference, name, type, causality, variability, unit, bounds, element index,
/// dependencies and enumeration, written as `{xxxxxxxx-xxxx-8xxx-yxxx-xxxxxxxxxxxx}` (an RFC 9562
/// version 8 UUID). Any change of the table changes it. Start values are not in it: they are read from
/// `Slave::new()`, which no const fn can call (a changed default does not move a value
/// reference).
pub const fn fingerprint<S>(model_identifier: &str, vars: &[Variable<S>]) -> [u8; 38] {
    let mut h = fnv(FNV128_OFFSET, model_identifier.as_bytes());
    let mut vr = 0;
    while vr < vars.len() {
        let v = &vars[vr];
        h = fnv(h, &(vr as u64).to_le_bytes());
        h = fnv(h, v.name.as_bytes());
        h = fnv(h, v.access.type_name().as_bytes());
        h = fnv(h, &[v.access.has_setter() as u8]);
        h = fnv(h, v.causality.as_str().as_bytes());
        h = fnv(h, v.variability.as_str().as_bytes());
        h = fnv_opt_str(h, v.unit);
        h = fnv_opt_f64(h, v.min);
        h = fnv_opt_f64(h, v.max);
        h = fnv(h, &(v.index as u64).to_le_bytes());
        h = match v.dependencies {
            Dependencies::All => fnv(h, b"all"),
            Dependencies::None => fnv(h, b"none"),
            Dependencies::On(names) => {
                let mut h = fnv(h, b"on");
                let mut i = 0;
                while i < names.len() {
                    h = fnv(h, names[i].as_bytes());
                    i += 1;
                }
                h
            }
        };
        if let Some(state) = v.derivative {
            h = fnv(fnv(h, b"derivative"), state.as_bytes());
        }
        if let Some(e) = v.enumeration {
            h = fnv(fnv(h, b"enumeration"), e.name.as_bytes());
            let mut i = 0;
            while i < e.items.len() {
                h = fnv(h, e.items[i].name.as_bytes());
                h = fnv(h, &e.items[i].value.to_le_bytes());
                i += 1;
            }
        }
        vr += 1;
    }
    // Version 8 (custom) and the RFC variant bits.
    h = (h & !(0xf << 76)) | (0x8 << 76);
    h = (h & !(0x3 << 62)) | (0x2 << 62);
    const HEX: &[u8; 16] = b"0123456789abcdef";
    let mut out = [0u8; 38];
    out[0] = b'{';
    out[37] = b'}';
    let mut pos = 1;
    let mut nibble = 0;
    while nibble < 32 {
        if matches!(nibble, 8 | 12 | 16 | 20) {
            out[pos] = b'-';
            pos += 1;
        }
        out[pos] = HEX[((h >> (124 - 4 * nibble)) & 0xf) as usize];
        pos += 1;
        nibble += 1;
    }
    out
}

/// The text of a [`fingerprint`] (ASCII by construction).
pub const fn guid_str(bytes: &'static [u8; 38]) -> &'static str {
    match std::str::from_utf8(bytes) {
        Ok(s) => s,
        Err(_) => panic!("a fingerprint is ASCII"),
    }
}

/// `fmi2::guid!(MODEL_IDENTIFIER, TABLE)`: the [`fingerprint`] GUID of a static table, as a
/// `&'static str` constant (for `Slave::GUID`).
#[macro_export]
macro_rules! guid {
    ($id:expr, $table:expr) => {{
        const BYTES: [u8; 38] = $crate::table::fingerprint($id, &$table);
        $crate::table::guid_str(&BYTES)
    }};
}
