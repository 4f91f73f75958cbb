//! `shapeblend studio`: a page in the browser to load keys, scrub the in-betweens beside
//! straight-line ones, see and pin the correspondence, and export — served on loopback by this
//! binary.
//!
//! The page (`page/`: plain HTML, JavaScript and SVG, embedded in the binary, no build step)
//! sends the keys and the options to a JSON API ([`api`]); every request runs this binary's own
//! `blend` or `report` command in a temporary folder, so what the page shows and exports is
//! what the command line gives for the same keys and flags, and the page shows that command
//! line to copy. The server ([`server`]) binds 127.0.0.1 only and refuses what its own page
//! would not send ([`guard`]).

mod api;
mod guard;
mod server;

use std::io::Write as _;
use std::path::Path;

use clap::Args;
use serde_json::json;

use crate::fail::Failure;

/// The port `shapeblend studio` listens on unless told.
pub const DEFAULT_PORT: u16 = 7878;

/// `shapeblend studio [--port P] [keys…]`.
#[derive(Args, Debug)]
pub struct StudioCmd {
    /// Port on 127.0.0.1 (0: any free port); the page's address is printed on standard output
    #[arg(long, default_value_t = DEFAULT_PORT)]
    pub port: u16,
    /// Keys to open the page with (.svg or .json files, in time order)
    pub keys: Vec<String>,
}

/// The keys given on the command line, as the page loads them: `{"name", "text"}`.
fn preloaded(keys: &[String]) -> Result<Vec<serde_json::Value>, Failure> {
    let mut total = 0;
    keys.iter()
        .map(|spec| {
            let path = Path::new(spec);
            let name = path
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_else(|| spec.clone());
            let lower = name.to_ascii_lowercase();
            if !(lower.ends_with(".svg") || lower.ends_with(".json")) {
                return Err(Failure::usage(format!(
                    "{spec}: the studio opens .svg and .json keys (use `shapeblend blend` for fonts)"
                )));
            }
            let text = std::fs::read_to_string(path).map_err(|e| {
                let why = match e.kind() {
                    std::io::ErrorKind::NotFound => "no such file".to_string(),
                    std::io::ErrorKind::PermissionDenied => "permission denied".to_string(),
                    _ => e.to_string(),
                };
                Failure::input(format!("{spec}: {why}"))
            })?;
            total += text.len();
            if total > guard::MAX_BODY_BYTES {
                return Err(Failure::input(format!(
                    "{spec}: the keys are larger than the studio's limit of {} MiB",
                    guard::MAX_BODY_BYTES / (1024 * 1024)
                )));
            }
            Ok(json!({ "name": name, "text": text }))
        })
        .collect()
}

/// Runs the studio until the process is stopped.
pub fn run(cmd: &StudioCmd) -> Result<(), Failure> {
    let keys = preloaded(&cmd.keys)?;
    let exe = std::env::current_exe()
        .map_err(|e| Failure::input(format!("cannot find this program's own file: {e}")))?;
    let server = tiny_http::Server::http(("127.0.0.1", cmd.port))
        .map_err(|e| Failure::input(format!("cannot listen on 127.0.0.1:{}: {e}", cmd.port)))?;
    let port = server
        .server_addr()
        .to_ip()
        .map(|a| a.port())
        .ok_or_else(|| Failure::input("the server has no IP address"))?;
    let session = json!({
        "version": env!("CARGO_PKG_VERSION"),
        "keys": keys,
        "limits": {"body_bytes": guard::MAX_BODY_BYTES, "keys": api::MAX_KEYS},
    });
    let mut out = std::io::stdout();
    let _ = writeln!(out, "shapeblend studio: http://127.0.0.1:{port}/");
    let _ = out.flush();
    eprintln!("shapeblend: serving on 127.0.0.1 only; stop with Ctrl-C");
    server::serve(server, server::Shared { exe, port, session });
    Ok(())
}
