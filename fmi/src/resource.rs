//! `fmuResourceLocation` (a file URI, RFC 8089) as a path, on Windows and on Unix alike.
//!
//! The URI forms masters send: `file:///C:/a%20b/resources`, `file:/C:/…`,
//! `file://localhost/…` and, on Windows, a UNC share `file://server/share/…`. The
//! percent-decoding is `percent-encoding`'s (the `url` project's); the rest is [`decode`],
//! a pure function tested for both platforms on any host.

use std::path::PathBuf;

use percent_encoding::percent_decode_str;

/// The path a file URI names, spelled for Windows (`windows = true`: drive letters,
/// backslashes, UNC shares) or for Unix (bytes as decoded, absolute paths only).
pub fn decode(uri: &str, windows: bool) -> Result<Vec<u8>, String> {
    let scheme = uri.get(..5).filter(|s| s.eq_ignore_ascii_case("file:"));
    let rest = scheme
        .map(|s| &uri[s.len()..])
        .ok_or_else(|| format!("fmuResourceLocation {uri:?} is not a file: URI"))?;
    let rest = rest.split(['?', '#']).next().unwrap_or_default();
    let (host, path) = match rest.strip_prefix("//") {
        Some(auth_path) => {
            let slash = auth_path.find('/').unwrap_or(auth_path.len());
            let (host, path) = auth_path.split_at(slash);
            let local = host.is_empty() || host.eq_ignore_ascii_case("localhost");
            (if local { None } else { Some(host) }, path)
        }
        None => (None, rest),
    };
    let absolute = path.starts_with('/') || (windows && host.is_none() && drive(path));
    if !absolute {
        return Err(format!("fmuResourceLocation {uri:?} has no absolute path"));
    }
    // `percent_decode_str` keeps a malformed escape as it is; RFC 3986 makes it an error.
    let b = path.as_bytes();
    let malformed = b.iter().enumerate().any(|(i, &c)| {
        c == b'%' && !(b.get(i + 1..i + 3)).is_some_and(|h| h.iter().all(u8::is_ascii_hexdigit))
    });
    if malformed {
        return Err(format!("fmuResourceLocation {uri:?}: bad %-escape"));
    }
    let decoded: Vec<u8> = percent_decode_str(path).collect();
    if decoded.contains(&0) {
        return Err(format!("fmuResourceLocation {uri:?} holds a NUL byte"));
    }
    if !windows {
        return match host {
            None => Ok(decoded),
            Some(h) => Err(format!(
                "fmuResourceLocation {uri:?} names a remote host {h:?}"
            )),
        };
    }
    let text = String::from_utf8(decoded)
        .map_err(|_| format!("fmuResourceLocation {uri:?} is not UTF-8 once decoded"))?;
    let mut out = String::new();
    match host {
        // file://server/share/p → \\server\share\p
        Some(h) => {
            out.push_str("\\\\");
            out.push_str(h);
            out.push_str(&text);
        }
        // file:///C:/p → C:\p (also the `C|` spelling of old URIs)
        None => {
            let body = text.strip_prefix('/').filter(|t| drive(t)).unwrap_or(&text);
            if drive(body) {
                out.push_str(&body[..1]);
                out.push(':');
                out.push_str(&body[2..]);
            } else {
                out.push_str(body);
            }
        }
    }
    Ok(out.replace('/', "\\").into_bytes())
}

/// `s` starts with a drive letter: `C:` or `C|`, then the end or a slash.
fn drive(s: &str) -> bool {
    let b = s.as_bytes();
    b.len() >= 2
        && b[0].is_ascii_alphabetic()
        && matches!(b[1], b':' | b'|')
        && (b.len() == 2 || b[2] == b'/')
}

/// [`decode`] for the platform this library runs on.
pub fn resource_path(uri: &str) -> Result<PathBuf, String> {
    let bytes = decode(uri, cfg!(windows))?;
    #[cfg(unix)]
    {
        use std::os::unix::ffi::OsStringExt;
        Ok(PathBuf::from(std::ffi::OsString::from_vec(bytes)))
    }
    #[cfg(not(unix))]
    {
        // Windows spellings are UTF-8 by construction (checked in `decode`).
        String::from_utf8(bytes)
            .map(PathBuf::from)
            .map_err(|_| format!("fmuResourceLocation {uri:?} is not UTF-8 once decoded"))
    }
}

#[cfg(test)]
mod tests {
    use super::decode;

    fn win(uri: &str) -> String {
        String::from_utf8(decode(uri, true).unwrap()).unwrap()
    }
    fn unix(uri: &str) -> Vec<u8> {
        decode(uri, false).unwrap()
    }

    #[test]
    fn windows_drive_letters_in_every_spelling() {
        assert_eq!(win("file:///C:/a%20b/resources"), r"C:\a b\resources");
        assert_eq!(win("file:/C:/a%20b/resources"), r"C:\a b\resources");
        assert_eq!(win("file://localhost/C:/x/resources/"), r"C:\x\resources\");
        assert_eq!(win("FILE://LOCALHOST/d:/x"), r"d:\x");
        assert_eq!(win("file:///C|/x"), r"C:\x");
        assert_eq!(win("file:C:/x"), r"C:\x");
    }

    #[test]
    fn windows_unc_shares() {
        assert_eq!(
            win("file://server/share/some%20dir/resources"),
            r"\\server\share\some dir\resources"
        );
    }

    #[test]
    fn unix_paths_are_decoded_bytes() {
        assert_eq!(unix("file:///tmp/a%20b/resources"), b"/tmp/a b/resources");
        assert_eq!(unix("file:/tmp/r"), b"/tmp/r");
        assert_eq!(unix("file://localhost/tmp/r"), b"/tmp/r");
        // Not UTF-8 once decoded: still a valid Unix path.
        assert_eq!(unix("file:///tmp/%FF"), b"/tmp/\xff");
        // Query and fragment are not part of the path.
        assert_eq!(unix("file:///tmp/r?x#y"), b"/tmp/r");
    }

    #[test]
    fn unusable_locations_are_refused_with_the_reason() {
        let e = |uri: &str, windows| decode(uri, windows).unwrap_err();
        assert!(e("http://x/r", false).contains("not a file: URI"));
        assert!(e("file://remote/r", false).contains("remote host \"remote\""));
        assert!(e("file:relative/r", false).contains("no absolute path"));
        assert!(e("file:relative/r", true).contains("no absolute path"));
        assert!(e("file:///tmp/%00", false).contains("NUL"));
        assert!(e("file:///C:/%FF", true).contains("not UTF-8"));
        assert!(e("", false).contains("not a file: URI"));
        assert!(e("file:///tmp/bad%zzescape", false).contains("bad %-escape"));
        assert!(e("file:///tmp/bad%2", true).contains("bad %-escape"));
    }
}
