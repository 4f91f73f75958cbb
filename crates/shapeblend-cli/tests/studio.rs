//! `shapeblend studio`: the API gives what the command line gives, and the server refuses
//! what its own page would not send and survives what it cannot parse.

mod common;

use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::process::{Child, Stdio};
use std::time::Duration;

use common::{bin, run, stderr, write};
use serde_json::{json, Value};

/// MDI `walk` and `run` (Apache-2.0), as in the core's test data.
fn icon(name: &str) -> String {
    let path = format!(
        "{}/../shapeblend/tests/data/{name}",
        env!("CARGO_MANIFEST_DIR")
    );
    std::fs::read_to_string(path).expect("test icon")
}

/// A studio on a free port, stopped when dropped.
struct Studio {
    child: Child,
    port: u16,
}

impl Studio {
    fn start(keys: &[&std::path::Path]) -> Studio {
        let mut child = bin()
            .args(["studio", "--port", "0"])
            .args(keys)
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .expect("spawn the studio");
        let mut line = String::new();
        BufReader::new(child.stdout.take().expect("stdout"))
            .read_line(&mut line)
            .expect("the studio's address");
        let port = line
            .trim()
            .strip_prefix("shapeblend studio: http://127.0.0.1:")
            .and_then(|s| s.strip_suffix('/'))
            .and_then(|s| s.parse().ok())
            .unwrap_or_else(|| panic!("not an address line: {line:?}"));
        Studio { child, port }
    }

    fn host(&self) -> String {
        format!("127.0.0.1:{}", self.port)
    }

    /// Sends `raw` on a new connection; the response's status, headers and body (`None`
    /// when the server closed the connection without an answer).
    fn raw(&self, raw: &[u8]) -> Option<(u16, String, Vec<u8>)> {
        let mut s = TcpStream::connect(("127.0.0.1", self.port)).expect("connect");
        s.set_read_timeout(Some(Duration::from_secs(60))).unwrap();
        let _ = s.write_all(raw);
        // All is sent: a request that declared more body than it has ends here.
        let _ = s.shutdown(std::net::Shutdown::Write);
        let mut all = Vec::new();
        let _ = s.read_to_end(&mut all);
        let split = all.windows(4).position(|w| w == b"\r\n\r\n")?;
        let head = String::from_utf8_lossy(&all[..split]).into_owned();
        let status = head.split_whitespace().nth(1)?.parse().ok()?;
        Some((status, head, all[split + 4..].to_vec()))
    }

    /// A request with the given extra header lines and body; status, headers, body.
    fn request(
        &self,
        method: &str,
        path: &str,
        headers: &[&str],
        body: &[u8],
    ) -> (u16, String, Vec<u8>) {
        let mut raw = format!(
            "{method} {path} HTTP/1.1\r\nConnection: close\r\nContent-Length: {}\r\n",
            body.len()
        );
        for h in headers {
            raw.push_str(h);
            raw.push_str("\r\n");
        }
        raw.push_str("\r\n");
        let mut bytes = raw.into_bytes();
        bytes.extend_from_slice(body);
        self.raw(&bytes).expect("an answer")
    }

    /// `POST /api/run` as the page sends it: status and JSON.
    fn api(&self, body: &Value) -> (u16, Value) {
        let host = format!("Host: {}", self.host());
        let origin = format!("Origin: http://{}", self.host());
        let (status, _, body) = self.request(
            "POST",
            "/api/run",
            &[
                &host,
                &origin,
                "Content-Type: application/json",
                "Sec-Fetch-Site: same-origin",
            ],
            body.to_string().as_bytes(),
        );
        (
            status,
            serde_json::from_slice(&body).expect("a JSON answer"),
        )
    }
}

impl Drop for Studio {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn keys() -> Value {
    json!([
        {"name": "walk.svg", "text": icon("walk.svg")},
        {"name": "run.svg", "text": icon("run.svg")},
    ])
}

#[test]
fn the_page_and_the_session_are_served_with_a_strict_policy() {
    let d = tempfile::tempdir().unwrap();
    let walk = write(d.path(), "walk.svg", &icon("walk.svg"));
    let studio = Studio::start(&[&walk]);
    let host = format!("Host: {}", studio.host());
    for (path, mime) in [
        ("/", "text/html"),
        ("/studio.js", "text/javascript"),
        ("/studio.css", "text/css"),
    ] {
        let (status, head, body) = studio.request("GET", path, &[&host], b"");
        assert_eq!(status, 200, "{path}");
        assert!(head.contains(&format!("Content-Type: {mime}")), "{head}");
        assert!(
            head.contains("Content-Security-Policy: default-src 'self'"),
            "{head}"
        );
        assert!(!body.is_empty());
    }
    let (status, _, body) = studio.request("GET", "/api/session", &[&host], b"");
    assert_eq!(status, 200);
    let session: Value = serde_json::from_slice(&body).unwrap();
    assert_eq!(session["keys"][0]["name"], "walk.svg");
    assert_eq!(session["keys"][0]["text"], icon("walk.svg"));
    assert_eq!(session["limits"]["body_bytes"], 16 * 1024 * 1024);
}

#[test]
fn the_api_gives_the_command_lines_frames_and_messages() {
    let studio = Studio::start(&[]);
    let opts = json!([["--frames", "9"], ["--correspond", "turning"]]);
    let (status, v) = studio.api(&json!({"keys": keys(), "options": opts, "output": "frames"}));
    assert_eq!(status, 200, "{v}");
    assert_eq!(
        v["command"],
        "shapeblend blend walk.svg run.svg --frames 9 --correspond turning -o frames.json"
    );
    // The same command run by hand writes the same frames.
    let d = tempfile::tempdir().unwrap();
    write(d.path(), "walk.svg", &icon("walk.svg"));
    write(d.path(), "run.svg", &icon("run.svg"));
    let args = [
        "blend",
        "walk.svg",
        "run.svg",
        "--frames",
        "9",
        "--correspond",
        "turning",
        "-o",
        "f.json",
    ];
    let o = run(d.path(), &args);
    assert!(o.status.success(), "{}", stderr(&o));
    let by_hand: Value =
        serde_json::from_slice(&std::fs::read(d.path().join("f.json")).unwrap()).unwrap();
    assert_eq!(v["result"], by_hand);
    // Bad input: a 4xx and the command's own line, with the user's file names.
    let empty = r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10"></svg>"#;
    write(d.path(), "empty.svg", empty);
    let o = run(d.path(), &["blend", "walk.svg", "empty.svg"]);
    assert_eq!(o.status.code(), Some(1));
    let line = stderr(&o)
        .trim()
        .strip_prefix("shapeblend: ")
        .unwrap()
        .to_string();
    let bad_keys = json!([
        {"name": "walk.svg", "text": icon("walk.svg")},
        {"name": "empty.svg", "text": empty},
    ]);
    let (status, v) = studio.api(&json!({"keys": bad_keys, "output": "frames"}));
    assert_eq!(status, 400);
    assert_eq!(v["error"], line.as_str());
    // A usage error: clap's line.
    let (status, v) = studio
        .api(&json!({"keys": keys(), "options": [["--correspond", "x"]], "output": "frames"}));
    assert_eq!(status, 400);
    assert!(
        v["error"]
            .as_str()
            .unwrap()
            .starts_with("invalid value 'x' for '--correspond"),
        "{v}"
    );
}

#[test]
fn every_export_is_a_file_of_its_format() {
    use base64::Engine as _;
    let studio = Studio::start(&[]);
    let decode = |v: &Value| {
        base64::engine::general_purpose::STANDARD
            .decode(v["file"]["base64"].as_str().expect("a file"))
            .expect("base64")
    };
    for (output, name, magic) in [
        ("gif", "shapeblend.gif", &b"GIF89a"[..]),
        ("apng", "shapeblend.png", &b"\x89PNG"[..]),
        ("sheet", "shapeblend-sheet.png", &b"\x89PNG"[..]),
        ("svg", "shapeblend.svg", &b"<svg"[..]),
        ("json", "shapeblend.json", &b"{"[..]),
        ("lottie", "shapeblend.lottie.json", &b"{"[..]),
        ("png-frames", "frames.zip", &b"PK\x03\x04"[..]),
        ("matched-keys", "matched.zip", &b"PK\x03\x04"[..]),
    ] {
        let (status, v) = studio.api(&json!({"keys": keys(), "options": [["--frames", "4"], ["--size", "64"]], "output": output}));
        assert_eq!(status, 200, "{output}: {v}");
        assert_eq!(v["file"]["name"], name);
        let data = decode(&v);
        assert!(
            data.starts_with(magic),
            "{output}: {:?}",
            &data[..8.min(data.len())]
        );
    }
    let (status, v) = studio.api(&json!({"keys": keys(), "output": "matched"}));
    assert_eq!(status, 200, "{v}");
    let (a, b) = (&v["result"]["a"]["contours"], &v["result"]["b"]["contours"]);
    assert_eq!(a.as_array().unwrap().len(), b.as_array().unwrap().len());
    assert!(v["result"]["pairs"]["keys"]["a"].is_array());
    let (status, v) = studio.api(&json!({"keys": keys(), "output": "report"}));
    assert_eq!(status, 200, "{v}");
    assert!(v["result"]["svg"].as_str().unwrap().contains("<svg"));
    assert!(v["result"]["json"]["methods"].is_object());
}

#[test]
fn what_the_page_would_not_send_is_refused() {
    let studio = Studio::start(&[]);
    let body = json!({"keys": keys(), "output": "frames"}).to_string();
    let host = format!("Host: {}", studio.host());
    let own = format!("Origin: http://{}", studio.host());
    let json_type = "Content-Type: application/json";
    let refused =
        |headers: &[&str], body: &[u8]| studio.request("POST", "/api/run", headers, body).0;
    // DNS rebinding: another name, or this name with another port.
    assert_eq!(
        refused(&["Host: evil.example", json_type], body.as_bytes()),
        403
    );
    let other_port = format!("Host: 127.0.0.1:{}", studio.port.wrapping_add(1));
    assert_eq!(refused(&[&other_port, json_type], body.as_bytes()), 403);
    assert_eq!(refused(&[json_type], body.as_bytes()), 403, "no Host");
    // Cross-origin writes.
    assert_eq!(
        refused(
            &[&host, "Origin: http://evil.example", json_type],
            body.as_bytes()
        ),
        403
    );
    assert_eq!(
        refused(
            &[&host, "Sec-Fetch-Site: cross-site", json_type],
            body.as_bytes()
        ),
        403
    );
    assert_eq!(
        refused(&[&host, &own, "Content-Type: text/plain"], body.as_bytes()),
        415
    );
    // A body over the limit is refused unread.
    let raw = format!(
        "POST /api/run HTTP/1.1\r\n{host}\r\n{json_type}\r\nConnection: close\r\nContent-Length: {}\r\n\r\n",
        16 * 1024 * 1024 + 1
    );
    assert_eq!(studio.raw(raw.as_bytes()).map(|r| r.0), Some(413));
    // Flags that would read or write files, and values that would become file arguments.
    for options in [
        json!([["-o", "/tmp/x.gif"]]),
        json!([["--export-matched", "/tmp"]]),
        json!([["--anchor-path", "/etc/passwd"]]),
        json!([["--keep-area", "/etc/passwd"]]),
        json!([["/etc/passwd"]]),
    ] {
        let (status, v) =
            studio.api(&json!({"keys": keys(), "options": options, "output": "frames"}));
        assert_eq!(status, 400, "{options}: {v}");
    }
    let not_a_key =
        json!([{"name": "a.svg", "text": icon("walk.svg")}, {"name": "/etc/passwd", "text": ""}]);
    let (status, _) = studio.api(&json!({"keys": not_a_key, "output": "frames"}));
    assert_eq!(status, 400);
    // The GET side: no other paths, no writes by GET.
    assert_eq!(
        studio.request("GET", "/../../etc/passwd", &[&host], b"").0,
        404
    );
    assert_eq!(studio.request("GET", "/api/run", &[&host], b"").0, 405);
}

#[test]
fn the_server_survives_a_thousand_bad_requests_in_a_row() {
    let studio = Studio::start(&[]);
    let host = format!("Host: {}", studio.host());
    let json_type = "Content-Type: application/json";
    let mut answered = 0;
    for k in 0..1000 {
        let answer = match k % 10 {
            0 => studio.raw(b"\x00\xff\xfe garbage \r\n\r\n"),
            1 => studio.raw(b"GET / HTTP/9.9\r\n\r\n"),
            2 => Some(studio.request("POST", "/api/run", &[&host, json_type], b"{not json")),
            3 => Some(studio.request("POST", "/api/run", &[&host, json_type], b"{\"keys\": 7}")),
            4 => Some(studio.request("DELETE", "/", &[&host], b"")),
            5 => Some(studio.request("GET", "/nope", &[&host], b"")),
            6 => Some(studio.request("POST", "/api/run", &["Host: x", json_type], b"{}")),
            7 => {
                // Declares a body and sends half of it, then closes.
                let raw = format!("POST /api/run HTTP/1.1\r\n{host}\r\n{json_type}\r\nContent-Length: 100\r\n\r\n{{\"keys\"");
                studio.raw(raw.as_bytes())
            }
            8 => Some(studio.request(
                "POST",
                "/api/run",
                &[&host, json_type],
                json!({"keys": [{"name": "a.svg", "text": "<svg"}, {"name": "b.svg", "text": "no"}], "output": "frames"}).to_string().as_bytes(),
            )),
            _ => studio.raw(b"POST /api/run HTTP/1.1\r\nContent-Length: -5\r\n\r\n"),
        };
        if let Some((status, _, _)) = answer {
            assert!((400..500).contains(&status), "request {k}: {status}");
            answered += 1;
        }
    }
    assert!(answered >= 800, "{answered} of 1000 bad requests answered");
    let (status, v) =
        studio.api(&json!({"keys": keys(), "options": [["--frames", "3"]], "output": "frames"}));
    assert_eq!(status, 200, "{v}");
    assert_eq!(v["result"]["frames"].as_array().unwrap().len(), 3);
}
