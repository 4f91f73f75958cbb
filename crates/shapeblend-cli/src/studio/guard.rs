//! What the studio refuses before it looks at a request: the checks of a server that only its
//! own page, in a browser on the same machine, may use.
//!
//! * **Host** (DNS rebinding): a page on another site may resolve its own name to 127.0.0.1 and
//!   so reach a loopback port; its requests then carry *its* name in `Host`. Only
//!   `127.0.0.1:PORT` and `localhost:PORT`, the server's own address and port, are answered.
//! * **Cross-origin writes** (CSRF): a page elsewhere may post to the port blindly. A write
//!   must not come from another origin: its `Origin`, when given, is the server's own, its
//!   `Sec-Fetch-Site`, when given, is `same-origin` or `none`, and its body is declared
//!   `application/json`, which no form can send without a preflight (which is never granted:
//!   the server sends no CORS headers).
//! * **Size**: a body larger than [`MAX_BODY_BYTES`] is refused unread.

/// The largest request body the studio reads: 16 MiB (keys are sent as text).
pub const MAX_BODY_BYTES: usize = 16 * 1024 * 1024;

/// A refused request: its status and the one line said.
#[derive(Debug, PartialEq, Eq)]
pub struct Refusal {
    /// HTTP status (403, 413 or 415).
    pub status: u16,
    /// Why, one line.
    pub message: String,
}

fn refuse(status: u16, message: impl Into<String>) -> Refusal {
    Refusal {
        status,
        message: message.into(),
    }
}

/// The two names of the server's own origin on `port`.
fn own_hosts(port: u16) -> [String; 2] {
    [format!("127.0.0.1:{port}"), format!("localhost:{port}")]
}

/// The `Host` header must name the server itself: `127.0.0.1:PORT` or `localhost:PORT`.
pub fn check_host(host: Option<&str>, port: u16) -> Result<(), Refusal> {
    let host = host.unwrap_or("").trim();
    if own_hosts(port).iter().any(|h| h.eq_ignore_ascii_case(host)) {
        Ok(())
    } else {
        Err(refuse(
            403,
            format!("refused: the Host header must be 127.0.0.1:{port} (this server answers its own loopback address only)"),
        ))
    }
}

/// The headers of a write (`POST`) that [`check_write`] reads.
#[derive(Clone, Copy, Debug, Default)]
pub struct WriteHeaders<'a> {
    /// `Origin`.
    pub origin: Option<&'a str>,
    /// `Sec-Fetch-Site`.
    pub fetch_site: Option<&'a str>,
    /// `Content-Type`.
    pub content_type: Option<&'a str>,
}

/// A write must come from the server's own page (or from no page at all, as `curl` sends it):
/// see the module docs.
pub fn check_write(h: &WriteHeaders<'_>, port: u16) -> Result<(), Refusal> {
    if let Some(origin) = h.origin {
        let own = own_hosts(port).map(|host| format!("http://{host}"));
        if !own.iter().any(|o| o.eq_ignore_ascii_case(origin.trim())) {
            return Err(refuse(
                403,
                format!("refused: a write from another origin ({origin})"),
            ));
        }
    }
    if let Some(site) = h.fetch_site {
        let site = site.trim();
        if !(site.eq_ignore_ascii_case("same-origin") || site.eq_ignore_ascii_case("none")) {
            return Err(refuse(403, format!("refused: a write from a {site} page")));
        }
    }
    let json = h.content_type.is_some_and(|c| {
        c.split(';')
            .next()
            .is_some_and(|m| m.trim().eq_ignore_ascii_case("application/json"))
    });
    if !json {
        return Err(refuse(415, "refused: the body must be application/json"));
    }
    Ok(())
}

/// A body of `declared` bytes (its `Content-Length`, when given) may be read.
pub fn check_body_size(declared: Option<usize>) -> Result<(), Refusal> {
    match declared {
        Some(n) if n > MAX_BODY_BYTES => Err(too_large()),
        _ => Ok(()),
    }
}

/// The refusal of a body over [`MAX_BODY_BYTES`].
pub fn too_large() -> Refusal {
    refuse(
        413,
        format!(
            "refused: the request body is larger than the studio's limit of {} MiB",
            MAX_BODY_BYTES / (1024 * 1024)
        ),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_own_host_and_port_are_answered() {
        assert!(check_host(Some("127.0.0.1:8123"), 8123).is_ok());
        assert!(check_host(Some("LOCALHOST:8123"), 8123).is_ok());
        for bad in [
            None,
            Some(""),
            Some("127.0.0.1"),
            Some("127.0.0.1:8124"),
            Some("evil.example:8123"),
            Some("127.0.0.1.evil.example:8123"),
            Some("[::1]:8123"),
        ] {
            assert_eq!(
                check_host(bad, 8123).map_err(|r| r.status),
                Err(403),
                "{bad:?}"
            );
        }
    }

    #[test]
    fn writes_come_from_the_own_page_as_json() {
        let json = Some("application/json; charset=utf-8");
        let ok = |origin, fetch_site| WriteHeaders {
            origin,
            fetch_site,
            content_type: json,
        };
        assert!(check_write(&ok(None, None), 80).is_ok());
        assert!(check_write(&ok(Some("http://127.0.0.1:80"), Some("same-origin")), 80).is_ok());
        assert!(check_write(&ok(Some("http://localhost:80"), None), 80).is_ok());
        for (origin, site) in [
            (Some("http://evil.example"), None),
            (Some("null"), None),
            (Some("http://127.0.0.1:81"), None),
            (Some("https://127.0.0.1:80"), None),
            (None, Some("cross-site")),
            (None, Some("same-site")),
        ] {
            let r = check_write(&ok(origin, site), 80);
            assert_eq!(r.map_err(|r| r.status), Err(403), "{origin:?} {site:?}");
        }
        for ct in [
            None,
            Some("text/plain"),
            Some("application/x-www-form-urlencoded"),
        ] {
            let h = WriteHeaders {
                content_type: ct,
                ..WriteHeaders::default()
            };
            assert_eq!(
                check_write(&h, 80).map_err(|r| r.status),
                Err(415),
                "{ct:?}"
            );
        }
    }

    #[test]
    fn bodies_over_the_limit_are_refused_unread() {
        assert!(check_body_size(None).is_ok());
        assert!(check_body_size(Some(MAX_BODY_BYTES)).is_ok());
        assert_eq!(check_body_size(Some(MAX_BODY_BYTES + 1)), Err(too_large()));
        assert!(too_large().message.contains("16 MiB"));
    }
}
