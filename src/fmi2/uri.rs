//! fmuResourceLocation: a `file:` URI (RFC 3986 and RFC 8089) turned into a path.

use std::ffi::OsString;
use std::os::unix::ffi::OsStringExt;
use std::path::PathBuf;

/// Accepts `file:///abs`, `file:/abs`, `file://localhost/abs`, percent-encoded characters, with
/// or without a trailing slash. A query or fragment is not part of the path and is dropped.
pub fn file_uri_to_path(uri: &str) -> Result<PathBuf, String> {
    let (scheme, rest) = uri.split_once(':').ok_or_else(|| format!("'{uri}' is not a URI (no scheme)"))?;
    if !scheme.eq_ignore_ascii_case("file") {
        return Err(format!("'{uri}': only file: URIs can be read, not '{scheme}:'"));
    }
    let rest = rest.split(['?', '#']).next().unwrap_or("");
    let path = if let Some(after) = rest.strip_prefix("//") {
        let (host, path) = match after.find('/') {
            Some(i) => after.split_at(i),
            None => return Err(format!("'{uri}' has no path after the host")),
        };
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(format!("'{uri}' names the remote host '{host}'; only local files can be read"));
        }
        path
    } else if rest.starts_with('/') {
        rest
    } else {
        return Err(format!("'{uri}' has a relative path; a file URI must hold an absolute path"));
    };
    let bytes = percent_decode(path).map_err(|e| format!("'{uri}': {e}"))?;
    Ok(PathBuf::from(OsString::from_vec(bytes)))
}

fn percent_decode(s: &str) -> Result<Vec<u8>, String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = b.get(i + 1..i + 3).and_then(|h| std::str::from_utf8(h).ok());
            let byte = hex
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("bad percent-encoding at character {i}"))?;
            if byte == 0 {
                return Err("a percent-encoded NUL cannot be part of a path".into());
            }
            out.push(byte);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_legal_form() {
        for u in [
            "file:///tmp/a b/res",
            "file:/tmp/a%20b/res",
            "file://localhost/tmp/a%20b/res",
            "FILE:///tmp/a%20b/res",
        ] {
            assert_eq!(file_uri_to_path(u).unwrap(), PathBuf::from("/tmp/a b/res"), "{u}");
        }
        assert_eq!(file_uri_to_path("file:///tmp/r/").unwrap(), PathBuf::from("/tmp/r/"));
        assert_eq!(file_uri_to_path("file:///tmp/%C3%A9t%C3%A9").unwrap(), PathBuf::from("/tmp/été"));
        assert_eq!(file_uri_to_path("file:///tmp/x?q=1#f").unwrap(), PathBuf::from("/tmp/x"));
    }

    #[test]
    fn bad_forms_are_errors() {
        for u in [
            "",
            "/tmp/x",
            "http://h/x",
            "file:relative/x",
            "file://server/x",
            "file:///a%2",
            "file:///a%zz",
            "file:///a%00b",
            "file://localhost",
        ] {
            assert!(file_uri_to_path(u).is_err(), "{u}");
        }
    }
}
