//! The studio's HTTP server: requests checked ([`super::guard`]), then routed to the page's
//! files or to the API ([`super::api`]). Each request is served on a thread of its own, at most
//! [`MAX_ACTIVE`] at once; every answer is a complete response, never a dropped connection,
//! and nothing a request carries can stop the loop.

use std::io::Read as _;
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

use serde_json::{json, Value};
use tiny_http::{Header, Method, Request, Response, Server};

use super::api;
use super::guard::{self, WriteHeaders, MAX_BODY_BYTES};

/// Requests served at once; more are answered 503 at once.
pub const MAX_ACTIVE: usize = 8;

/// The page, its script and its styles, embedded in the binary.
const INDEX_HTML: &str = include_str!("page/index.html");
const STUDIO_JS: &str = include_str!("page/studio.js");
const STUDIO_CSS: &str = include_str!("page/studio.css");

/// What every request may read: the binary to run, the port, the keys given on the command line.
pub struct Shared {
    /// This binary (`shapeblend`), run for every API request.
    pub exe: PathBuf,
    /// The port the server listens on (its `Host` must say so).
    pub port: u16,
    /// `GET /api/session`'s answer: the keys given on the command line, the limits.
    pub session: Value,
}

/// An answer: status, content type, body.
struct Answer {
    status: u16,
    mime: &'static str,
    body: Vec<u8>,
}

fn json_answer(status: u16, value: &Value) -> Answer {
    Answer {
        status,
        mime: "application/json",
        body: value.to_string().into_bytes(),
    }
}

fn error_answer(status: u16, message: &str) -> Answer {
    json_answer(status, &json!({ "error": message }))
}

fn header(name: &str, value: &str) -> Option<Header> {
    Header::from_bytes(name.as_bytes(), value.as_bytes()).ok()
}

/// The value of header `name` of `req`, if it has one.
fn header_of<'a>(req: &'a Request, name: &str) -> Option<&'a str> {
    req.headers()
        .iter()
        .find(|h| h.field.as_str().as_str().eq_ignore_ascii_case(name))
        .map(|h| h.value.as_str())
}

fn respond(req: Request, a: Answer) {
    // Always a Content-Length, never chunks: plain for every client.
    let mut response = Response::from_data(a.body)
        .with_status_code(a.status)
        .with_chunked_threshold(usize::MAX);
    let headers = [
        ("Content-Type", a.mime),
        ("Cache-Control", "no-store"),
        ("X-Content-Type-Options", "nosniff"),
        ("Referrer-Policy", "no-referrer"),
        (
            "Content-Security-Policy",
            "default-src 'self'; img-src 'self' data: blob:; style-src 'self'; script-src 'self'; connect-src 'self'; frame-ancestors 'none'",
        ),
    ];
    for (name, value) in headers {
        if let Some(h) = header(name, value) {
            response.add_header(h);
        }
    }
    // A client that went away is not the server's failure.
    let _ = req.respond(response);
}

/// Reads the body of `req`, at most [`MAX_BODY_BYTES`].
fn body_of(req: &mut Request) -> Result<Vec<u8>, guard::Refusal> {
    guard::check_body_size(req.body_length())?;
    let mut body = Vec::new();
    let limit = MAX_BODY_BYTES as u64 + 1;
    if req.as_reader().take(limit).read_to_end(&mut body).is_err() {
        return Err(guard::Refusal {
            status: 400,
            message: "the request body could not be read".into(),
        });
    }
    if body.len() > MAX_BODY_BYTES {
        return Err(guard::too_large());
    }
    Ok(body)
}

/// The answer to `req` (whose body is read here, for the writes).
fn answer(req: &mut Request, shared: &Shared) -> Answer {
    if let Err(r) = guard::check_host(header_of(req, "Host"), shared.port) {
        return error_answer(r.status, &r.message);
    }
    let path = req.url().split('?').next().unwrap_or("").to_string();
    match (req.method(), path.as_str()) {
        (Method::Get, "/" | "/index.html") => Answer {
            status: 200,
            mime: "text/html; charset=utf-8",
            body: INDEX_HTML.as_bytes().to_vec(),
        },
        (Method::Get, "/studio.js") => Answer {
            status: 200,
            mime: "text/javascript; charset=utf-8",
            body: STUDIO_JS.as_bytes().to_vec(),
        },
        (Method::Get, "/studio.css") => Answer {
            status: 200,
            mime: "text/css; charset=utf-8",
            body: STUDIO_CSS.as_bytes().to_vec(),
        },
        (Method::Get, "/api/session") => json_answer(200, &shared.session),
        (Method::Post, "/api/run") => {
            let headers = WriteHeaders {
                origin: header_of(req, "Origin"),
                fetch_site: header_of(req, "Sec-Fetch-Site"),
                content_type: header_of(req, "Content-Type"),
            };
            if let Err(r) = guard::check_write(&headers, shared.port) {
                return error_answer(r.status, &r.message);
            }
            let body = match body_of(req) {
                Ok(b) => b,
                Err(r) => return error_answer(r.status, &r.message),
            };
            match api::run(&shared.exe, &body) {
                Ok(v) => json_answer(200, &v),
                Err(e) => error_answer(e.status, &e.message),
            }
        }
        (_, "/" | "/index.html" | "/studio.js" | "/studio.css" | "/api/session" | "/api/run") => {
            error_answer(405, "method not allowed")
        }
        _ => error_answer(
            404,
            &format!(
                "no such page: {}",
                path.chars().take(200).collect::<String>()
            ),
        ),
    }
}

/// Serves `server` until the process ends.
pub fn serve(server: Server, shared: Shared) {
    let shared = Arc::new(shared);
    let active = Arc::new(AtomicUsize::new(0));
    for req in server.incoming_requests() {
        if active.fetch_add(1, Ordering::SeqCst) >= MAX_ACTIVE {
            active.fetch_sub(1, Ordering::SeqCst);
            respond(req, error_answer(503, "the studio is busy; try again"));
            continue;
        }
        let (shared, done) = (Arc::clone(&shared), Arc::clone(&active));
        let spawned = std::thread::Builder::new()
            .name("studio-request".into())
            .spawn(move || {
                let mut req = req;
                let a = answer(&mut req, &shared);
                respond(req, a);
                done.fetch_sub(1, Ordering::SeqCst);
            });
        if spawned.is_err() {
            // The request went down with the thread that could not start; count it out.
            active.fetch_sub(1, Ordering::SeqCst);
        }
    }
}
