//! The studio's JSON API: one request runs this binary's own `blend` (or `report`) command on
//! the keys it carries, in a temporary folder of its own, and answers with what the command
//! wrote.
//!
//! `POST /api/run` takes
//!
//! ```text
//! {"keys": [{"name": "walk.svg", "text": "<svg …>"}, …],
//!  "options": [["--correspond", "turning"], ["--keep-area"], …],
//!  "output": "frames"}
//! ```
//!
//! * `keys`: 2 to [`MAX_KEYS`] keys in time order, each an SVG or JSON key file's name and
//!   text. They are written into the request's folder under their own names, so that the
//!   command's messages name them as the user does.
//! * `options`: flags of `shapeblend blend`, each `[flag]` or `[flag, value]`, from the list
//!   [`FLAGS`]: those that open or write no file. A value is passed glued to its flag
//!   (`--correspond=turning`), so that no value can become a file argument.
//! * `output`: [`Output`], what to run and what to answer.
//!
//! It answers `{"command": "shapeblend blend walk.svg run.svg … -o shapeblend.gif", "warnings":
//! […], "result": …}` or `{…, "file": {"name", "mime", "base64"}}`, and a usage error or bad
//! input with a 4xx status and `{"error": "…"}`, the command's own message.
//!
//! Running the binary (not calling its functions) keeps the studio's frames, messages and files
//! those of the command line by construction, and keeps a command that fails — even one that
//! crashed — from taking the server with it.

use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use base64::Engine as _;
use serde::Deserialize;
use serde_json::{json, Value};

/// The most keys one request may carry.
pub const MAX_KEYS: usize = 8;

/// How long one command may run before it is stopped.
pub const TIME_LIMIT: Duration = Duration::from_secs(120);

/// A flag of `shapeblend blend` the studio passes on, and whether it takes a value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Arity {
    /// A switch (`--keep-area`).
    Switch,
    /// A flag with a value (`--correspond turning`).
    Value,
    /// A flag whose value may be left out (`--sheet`, `--paths`).
    OptionalValue,
}

/// The flags the studio passes on: every flag of `shapeblend blend` that opens or writes no
/// file (`-o`, `--export-matched`, `--show-correspondence`, `--anchor-path` and `--format` are
/// the studio's to set or are not offered).
pub const FLAGS: &[(&str, Arity)] = &[
    ("--key-times", Arity::Value),
    ("--t", Arity::Value),
    ("--frames", Arity::Value),
    ("--extrapolate", Arity::Switch),
    ("--ease", Arity::Value),
    ("--duration", Arity::Value),
    ("--method", Arity::Value),
    ("--closure", Arity::Value),
    ("--bend-weight", Arity::Value),
    ("--rotation-window", Arity::Value),
    ("--keep-area", Arity::Switch),
    ("--distance", Arity::Value),
    ("--anchor", Arity::Value),
    ("--angle-line", Arity::Value),
    ("--turns", Arity::Value),
    ("--correspond", Arity::Value),
    ("--pin", Arity::Value),
    ("--pair-by", Arity::Value),
    ("--work", Arity::Value),
    ("--simplify", Arity::Value),
    ("--keyframe-tolerance", Arity::Value),
    ("--tolerance", Arity::Value),
    ("--resolve-crossings", Arity::Switch),
    ("--keep-crossings", Arity::Switch),
    ("--sheet", Arity::OptionalValue),
    ("--columns", Arity::Value),
    ("--size", Arity::Value),
    ("--fps", Arity::Value),
    ("--background", Arity::Value),
    ("--compare", Arity::Value),
    ("--paths", Arity::OptionalValue),
    ("--show-keys", Arity::Switch),
];

/// The flags of [`FLAGS`] that `shapeblend report` takes too; the others are left out of a
/// report's command.
const REPORT_FLAGS: &[&str] = &[
    "--frames",
    "--method",
    "--closure",
    "--bend-weight",
    "--rotation-window",
    "--keep-area",
    "--distance",
    "--anchor",
    "--angle-line",
    "--turns",
    "--correspond",
    "--pin",
    "--pair-by",
    "--work",
    "--simplify",
];

/// The flags that are about time or pictures, left out when only the matching is asked for.
const MATCHING_FLAGS: &[&str] = &[
    "--correspond",
    "--pin",
    "--pair-by",
    "--work",
    "--simplify",
    "--tolerance",
    "--resolve-crossings",
    "--keep-crossings",
];

/// What a request asks for.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum Output {
    /// The in-betweens as JSON frames (`-o frames.json`), answered as `result`.
    Frames,
    /// The matching of two keys (`--export-matched`), answered as `result`: `{"a", "b",
    /// "pairs"}`, the folder's `a.json`, `b.json` and `pairs.json`.
    Matched,
    /// `shapeblend report` of two keys, answered as `result`: `{"json", "svg"}`.
    Report,
    /// An animated GIF file.
    Gif,
    /// An animated SVG file.
    Svg,
    /// An animated PNG file.
    Apng,
    /// One PNG per frame, in a zip file.
    PngFrames,
    /// The JSON frames as a file.
    Json,
    /// A Lottie animation file.
    Lottie,
    /// A PNG sheet of all frames.
    Sheet,
    /// The matched keys (`--export-matched`: `a.json`, `b.json`, `a.svg`, `b.svg`,
    /// `pairs.json`) in a zip file.
    MatchedKeys,
}

impl Output {
    /// The file the command writes (in the request's `out/` folder), its type, and the name
    /// the user's command line gives it. `None` for the answers read as JSON.
    fn file(self) -> Option<(&'static str, &'static str)> {
        Some(match self {
            Output::Gif => ("shapeblend.gif", "image/gif"),
            Output::Svg => ("shapeblend.svg", "image/svg+xml"),
            Output::Apng => ("shapeblend.png", "image/apng"),
            Output::PngFrames => ("frames/", "application/zip"),
            Output::Json => ("shapeblend.json", "application/json"),
            Output::Lottie => ("shapeblend.lottie.json", "application/json"),
            Output::Sheet => ("shapeblend-sheet.png", "image/png"),
            Output::MatchedKeys => ("matched/", "application/zip"),
            Output::Frames | Output::Matched | Output::Report => return None,
        })
    }
}

/// A key as the page sends it.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Upload {
    /// The file's name (`walk.svg`): its extension tells the format.
    pub name: String,
    /// The file's text.
    pub text: String,
}

/// A request of `POST /api/run` (see the module docs).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunRequest {
    /// The keys, in time order.
    pub keys: Vec<Upload>,
    /// Flags of [`FLAGS`], `[flag]` or `[flag, value]`.
    #[serde(default)]
    pub options: Vec<Vec<String>>,
    /// What to run and answer.
    pub output: Output,
}

/// A request that cannot be served: its status and the one line said.
#[derive(Debug, PartialEq, Eq)]
pub struct ApiError {
    /// HTTP status: 400 for bad usage or input (the command's exit codes 2 and 1), 422 for a
    /// command that ran out of time, 500 for one that crashed.
    pub status: u16,
    /// The message (the command's own, for its failures).
    pub message: String,
}

fn bad(message: impl Into<String>) -> ApiError {
    ApiError {
        status: 400,
        message: message.into(),
    }
}

/// One flag as passed on (`--flag` or `--flag=value`) and as shown (`--flag value`).
#[derive(Debug, PartialEq, Eq)]
struct Flag {
    name: &'static str,
    arg: String,
    shown: String,
}

/// The options checked against [`FLAGS`].
fn checked_options(options: &[Vec<String>]) -> Result<Vec<Flag>, ApiError> {
    options
        .iter()
        .map(|entry| {
            let (flag, value) = match entry.as_slice() {
                [flag] => (flag, None),
                [flag, value] => (flag, Some(value)),
                _ => return Err(bad("an option is [flag] or [flag, value]")),
            };
            let Some(&(name, arity)) = FLAGS.iter().find(|(f, _)| f == flag) else {
                return Err(bad(format!("the studio does not pass on {flag}")));
            };
            match (arity, value) {
                (Arity::Switch, Some(_)) => Err(bad(format!("{name} takes no value"))),
                (Arity::Value, None) => Err(bad(format!("{name} needs a value"))),
                (_, Some(v)) if v.contains('\0') => Err(bad(format!("{name}: a value with NUL"))),
                (_, None) => Ok(Flag {
                    name,
                    arg: name.to_string(),
                    shown: name.to_string(),
                }),
                (_, Some(v)) => Ok(Flag {
                    name,
                    arg: format!("{name}={v}"),
                    shown: format!("{name} {}", shell_word(v)),
                }),
            }
        })
        .collect()
}

/// `name` reduced to a plain file name: its last path component, characters outside
/// `[A-Za-z0-9._-]` replaced by `_`, ending in `.svg` or `.json`.
fn file_name(name: &str) -> Result<String, ApiError> {
    let base = name.rsplit(['/', '\\']).next().unwrap_or(name);
    let clean: String = base
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "._-".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect();
    let lower = clean.to_ascii_lowercase();
    let stem = lower
        .strip_suffix(".svg")
        .or_else(|| lower.strip_suffix(".json"));
    match stem {
        Some(stem) if !stem.trim_matches('.').is_empty() => Ok(clean),
        _ => Err(bad(format!(
            "{clean}: a key is an .svg or .json file (fonts and other files: use the command line)"
        ))),
    }
}

/// A word for the shown command line, quoted for a POSIX shell when it needs to be.
fn shell_word(s: &str) -> String {
    let plain = !s.is_empty()
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || "._-:,/=@+%".contains(c));
    if plain {
        s.to_string()
    } else {
        format!("'{}'", s.replace('\'', r"'\''"))
    }
}

/// One command to run: its arguments and the command line shown for it.
struct Run {
    args: Vec<OsString>,
    shown: String,
}

/// The request's folder: `k0/`, `k1/`, … hold the keys under their names, `out/` what the
/// command writes.
struct Folder {
    dir: tempfile::TempDir,
    keys: Vec<(PathBuf, String)>,
}

impl Folder {
    fn new(keys: &[Upload]) -> Result<Folder, ApiError> {
        let dir = tempfile::tempdir().map_err(|e| internal(format!("no temporary folder: {e}")))?;
        let mut written = Vec::with_capacity(keys.len());
        for (k, key) in keys.iter().enumerate() {
            let name = file_name(&key.name)?;
            let sub = dir.path().join(format!("k{k}"));
            std::fs::create_dir(&sub).map_err(|e| internal(e.to_string()))?;
            let path = sub.join(&name);
            std::fs::write(&path, key.text.as_bytes()).map_err(|e| internal(e.to_string()))?;
            written.push((path, name));
        }
        std::fs::create_dir(dir.path().join("out")).map_err(|e| internal(e.to_string()))?;
        Ok(Folder { dir, keys: written })
    }

    fn out(&self, name: &str) -> PathBuf {
        self.dir.path().join("out").join(name)
    }

    /// `line` with the folder's paths replaced by the names the user knows.
    fn unfold(&self, line: &str) -> String {
        let mut s = line.to_string();
        let out = format!("{}/", self.dir.path().join("out").display());
        s = s.replace(&out, "");
        for (path, name) in &self.keys {
            s = s.replace(&path.display().to_string(), name);
        }
        s
    }

    /// The command `shapeblend SUB KEYS FLAGS EXTRA`, `extra` being the studio's own
    /// arguments, each `(passed, shown)`.
    fn command(&self, sub: &str, flags: &[&Flag], extra: &[(OsString, String)]) -> Run {
        let mut args: Vec<OsString> = vec![sub.into()];
        let mut shown = format!("shapeblend {sub}");
        for (path, name) in &self.keys {
            args.push(path.into());
            shown.push(' ');
            shown.push_str(&shell_word(name));
        }
        for f in flags {
            args.push(f.arg.clone().into());
            shown.push(' ');
            shown.push_str(&f.shown);
        }
        for (arg, show) in extra {
            args.push(arg.clone());
            if !show.is_empty() {
                shown.push(' ');
                shown.push_str(show);
            }
        }
        Run { args, shown }
    }
}

fn internal(message: impl Into<String>) -> ApiError {
    ApiError {
        status: 500,
        message: message.into(),
    }
}

/// Runs `run` with the binary `exe` in `folder`; the warnings it printed, one line each.
fn execute(exe: &Path, folder: &Folder, run: &Run) -> Result<Vec<String>, ApiError> {
    let stderr_path = folder.dir.path().join("stderr.txt");
    let stderr = std::fs::File::create(&stderr_path).map_err(|e| internal(e.to_string()))?;
    let mut child = Command::new(exe)
        .args(&run.args)
        .current_dir(folder.dir.path())
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(stderr)
        .spawn()
        .map_err(|e| internal(format!("cannot run {}: {e}", exe.display())))?;
    let start = Instant::now();
    let status = loop {
        match child.try_wait() {
            Ok(Some(status)) => break status,
            Ok(None) if start.elapsed() > TIME_LIMIT => {
                let _ = child.kill();
                let _ = child.wait();
                return Err(ApiError {
                    status: 422,
                    message: format!(
                        "the command took longer than the studio's limit of {} s; ask for fewer frames or a smaller size",
                        TIME_LIMIT.as_secs()
                    ),
                });
            }
            Ok(None) => std::thread::sleep(Duration::from_millis(5)),
            Err(e) => return Err(internal(e.to_string())),
        }
    };
    let text = std::fs::read_to_string(&stderr_path).unwrap_or_default();
    let lines: Vec<String> = text
        .lines()
        .map(|l| folder.unfold(l.strip_prefix("shapeblend: ").unwrap_or(l)))
        .filter(|l| !l.trim().is_empty())
        .collect();
    match status.code() {
        Some(0) => Ok(lines),
        Some(1 | 2) => {
            // The command's one line; for clap's usage errors, the line after `error: `.
            let line = lines
                .iter()
                .find_map(|l| l.strip_prefix("error: "))
                .or(lines.first().map(String::as_str))
                .unwrap_or("the command failed");
            Err(bad(line.to_string()))
        }
        _ => Err(internal(format!(
            "the command stopped unexpectedly ({status}): {}",
            lines.last().map(String::as_str).unwrap_or("")
        ))),
    }
}

fn read_json(path: &Path) -> Result<Value, ApiError> {
    let text = std::fs::read_to_string(path).map_err(|e| internal(e.to_string()))?;
    serde_json::from_str(&text).map_err(|e| internal(e.to_string()))
}

/// The files of `dir` (not its sub-folders), sorted by name, in a zip file without
/// compression (PNGs are compressed already).
fn zip_folder(dir: &Path) -> Result<Vec<u8>, ApiError> {
    let mut names: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| internal(e.to_string()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file())
        .collect();
    names.sort();
    let mut zip = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let options =
        zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
    for path in names {
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let data = std::fs::read(&path).map_err(|e| internal(e.to_string()))?;
        zip.start_file(name, options)
            .map_err(|e| internal(e.to_string()))?;
        std::io::Write::write_all(&mut zip, &data).map_err(|e| internal(e.to_string()))?;
    }
    let cursor = zip.finish().map_err(|e| internal(e.to_string()))?;
    Ok(cursor.into_inner())
}

/// Serves one `POST /api/run` body with the binary `exe`.
pub fn run(exe: &Path, body: &[u8]) -> Result<Value, ApiError> {
    let req: RunRequest =
        serde_json::from_slice(body).map_err(|e| bad(format!("not a studio request: {e}")))?;
    let two_only = matches!(
        req.output,
        Output::Matched | Output::Report | Output::MatchedKeys
    );
    match req.keys.len() {
        n if n < 2 => return Err(bad("give at least two keys")),
        n if n > MAX_KEYS => return Err(bad(format!("the studio takes up to {MAX_KEYS} keys"))),
        n if n > 2 && two_only => {
            return Err(bad("the matching and the report are of two keys"));
        }
        _ => {}
    }
    let flags = checked_options(&req.options)?;
    let folder = Folder::new(&req.keys)?;
    let all: Vec<&Flag> = flags.iter().collect();
    let only = |names: &[&str]| -> Vec<&Flag> {
        flags.iter().filter(|f| names.contains(&f.name)).collect()
    };
    let output = |name: &str| -> (OsString, String) {
        (
            format!("--output={}", folder.out(name).display()).into(),
            format!("-o {name}"),
        )
    };
    match req.output {
        Output::Frames => {
            let run = folder.command("blend", &all, &[output("frames.json")]);
            let warnings = execute(exe, &folder, &run)?;
            let frames = read_json(&folder.out("frames.json"))?;
            Ok(json!({"command": run.shown, "warnings": warnings, "result": frames}))
        }
        Output::Matched => {
            let dir = folder.out("matched");
            let extra = [
                ("--t=0".into(), "--t 0".into()),
                (
                    format!("--export-matched={}", dir.display()).into(),
                    "--export-matched matched".into(),
                ),
                output("t0.json"),
            ];
            let run = folder.command("blend", &only(MATCHING_FLAGS), &extra);
            let warnings = execute(exe, &folder, &run)?;
            let result = json!({
                "a": read_json(&dir.join("a.json"))?,
                "b": read_json(&dir.join("b.json"))?,
                "pairs": read_json(&dir.join("pairs.json"))?,
            });
            Ok(json!({"command": run.shown, "warnings": warnings, "result": result}))
        }
        Output::Report => {
            let flags = only(REPORT_FLAGS);
            let as_json = folder.command(
                "report",
                &flags,
                &[
                    ("--format=json".into(), "--format json".into()),
                    output("report.json"),
                ],
            );
            let warnings = execute(exe, &folder, &as_json)?;
            let as_svg = folder.command(
                "report",
                &flags,
                &[("--format=svg".into(), String::new()), output("report.svg")],
            );
            execute(exe, &folder, &as_svg)?;
            let svg = std::fs::read_to_string(folder.out("report.svg"))
                .map_err(|e| internal(e.to_string()))?;
            let result = json!({"json": read_json(&folder.out("report.json"))?, "svg": svg});
            Ok(json!({"command": as_json.shown, "warnings": warnings, "result": result}))
        }
        kind => {
            let Some((name, mime)) = kind.file() else {
                return Err(internal("no file for this output"));
            };
            let mut extra = Vec::new();
            let flags: Vec<&Flag> = if kind == Output::MatchedKeys {
                let dir = folder.out("matched");
                extra.push(("--t=0".into(), "--t 0".into()));
                extra.push((
                    format!("--export-matched={}", dir.display()).into(),
                    "--export-matched matched".into(),
                ));
                extra.push(output("t0.json"));
                only(MATCHING_FLAGS)
            } else {
                if kind == Output::Sheet && !flags.iter().any(|f| f.name == "--sheet") {
                    extra.push(("--sheet".into(), "--sheet".into()));
                }
                extra.push(output(name));
                all
            };
            let run = folder.command("blend", &flags, &extra);
            let warnings = execute(exe, &folder, &run)?;
            let (data, file) = if let Some(dir) = name.strip_suffix('/') {
                (zip_folder(&folder.out(dir))?, format!("{dir}.zip"))
            } else {
                let data = std::fs::read(folder.out(name)).map_err(|e| internal(e.to_string()))?;
                (data, name.to_string())
            };
            let base64 = base64::engine::general_purpose::STANDARD.encode(data);
            Ok(json!({
                "command": run.shown,
                "warnings": warnings,
                "file": {"name": file, "mime": mime, "base64": base64},
            }))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn opts(v: &[&[&str]]) -> Vec<Vec<String>> {
        v.iter()
            .map(|e| e.iter().map(|s| s.to_string()).collect())
            .collect()
    }

    #[test]
    fn values_are_glued_to_their_flags() {
        let f = checked_options(&opts(&[
            &["--correspond", "turning"],
            &["--keep-area"],
            &["--sheet"],
            &["--sheet", "grid"],
            &["--ease", "cubic-bezier(0.4, 0, 1, 1)"],
        ]))
        .unwrap();
        let args: Vec<&str> = f.iter().map(|f| f.arg.as_str()).collect();
        assert_eq!(
            args,
            [
                "--correspond=turning",
                "--keep-area",
                "--sheet",
                "--sheet=grid",
                "--ease=cubic-bezier(0.4, 0, 1, 1)"
            ]
        );
        assert_eq!(f[4].shown, "--ease 'cubic-bezier(0.4, 0, 1, 1)'");
    }

    #[test]
    fn flags_that_touch_files_and_malformed_options_are_refused() {
        for bad in [
            opts(&[&["-o", "x.gif"]]),
            opts(&[&["--output", "/tmp/x.gif"]]),
            opts(&[&["--export-matched", "/tmp"]]),
            opts(&[&["--show-correspondence", "x.svg"]]),
            opts(&[&["--anchor-path", "/etc/passwd"]]),
            opts(&[&["/etc/passwd"]]),
            opts(&[&["--keep-area", "/etc/passwd"]]),
            opts(&[&["--correspond"]]),
            opts(&[&["--correspond", "a", "b"]]),
            opts(&[&[]]),
            opts(&[&["--correspond=turning"]]),
        ] {
            let e = checked_options(&bad).expect_err(&format!("{bad:?}"));
            assert_eq!(e.status, 400);
        }
    }

    #[test]
    fn key_names_become_plain_file_names() {
        assert_eq!(file_name("walk.svg").unwrap(), "walk.svg");
        assert_eq!(file_name("../../etc/x.svg").unwrap(), "x.svg");
        assert_eq!(file_name("C:\\Users\\me\\a b.JSON").unwrap(), "a_b.JSON");
        assert_eq!(file_name("ünï.svg").unwrap(), "_n_.svg");
        for bad in ["font.ttf", "x.svg.exe", ".svg", "", "/"] {
            assert!(file_name(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn shown_words_are_quoted_for_a_shell() {
        assert_eq!(shell_word("walk.svg"), "walk.svg");
        assert_eq!(shell_word("0:3:5"), "0:3:5");
        assert_eq!(shell_word("a b"), "'a b'");
        assert_eq!(shell_word("it's"), r"'it'\''s'");
        assert_eq!(shell_word(""), "''");
    }

    #[test]
    fn requests_are_read_strictly() {
        let exe = Path::new("/nonexistent/shapeblend");
        let refused = |body: &str| run(exe, body.as_bytes()).expect_err(body).status;
        assert_eq!(refused("not json"), 400);
        assert_eq!(refused(r#"{"keys": [], "output": "frames"}"#), 400);
        assert_eq!(
            refused(r#"{"keys": [{"name": "a.svg", "text": ""}], "output": "frames"}"#),
            400
        );
        assert_eq!(refused(r#"{"keys": [], "output": "exe"}"#), 400);
        assert_eq!(
            refused(r#"{"keys": [], "output": "frames", "path": "/etc"}"#),
            400
        );
        let three = r#"{"keys": [{"name": "a.svg", "text": ""}, {"name": "b.svg", "text": ""}, {"name": "c.svg", "text": ""}], "output": "report"}"#;
        assert_eq!(refused(three), 400);
    }
}
