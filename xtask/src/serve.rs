//! A static file server on 127.0.0.1, enough for the playground: GET and HEAD
//! of files under one folder, with the MIME types a browser needs to run ES
//! modules and WebAssembly, and the headers a hardened page wants: its
//! Content-Security-Policy (with `frame-ancestors`, which a `<meta>` cannot
//! carry), `X-Content-Type-Options: nosniff`, the gzip copy the site build
//! writes beside a file when the browser takes gzip, and caching with
//! revalidation (`Cache-Control: no-cache` and an `ETag`, answered with 304
//! while the file is unchanged).

use std::io::{BufRead, BufReader, Write};
use std::net::{SocketAddr, TcpListener, TcpStream};
use std::path::{Component, Path, PathBuf};
use std::time::Duration;

/// The page's policy: what index.html's `<meta>` says, plus `frame-ancestors`.
/// Style attributes are allowed (`style-src-attr`) for the element plotters
/// measures the plot's labels on; style sheets and elements stay `'self'`.
pub const CONTENT_SECURITY_POLICY: &str = "default-src 'none'; script-src 'self' 'wasm-unsafe-eval'; \
    connect-src 'self'; style-src 'self'; style-src-attr 'unsafe-inline'; \
    img-src 'self' data: blob:; object-src 'none'; \
    base-uri 'none'; form-action 'none'; frame-ancestors 'none'";

/// A server running on a thread; it stops with the process.
pub struct Server {
    /// Where it listens.
    pub addr: SocketAddr,
}

impl Server {
    /// Serve `dir` on 127.0.0.1:`port` (0: any free port) under the
    /// playground's [`CONTENT_SECURITY_POLICY`].
    pub fn start(dir: &Path, port: u16) -> std::io::Result<Server> {
        Server::start_with(dir, port, CONTENT_SECURITY_POLICY)
    }

    /// [`Server::start`] with another Content-Security-Policy.
    pub fn start_with(dir: &Path, port: u16, policy: &'static str) -> std::io::Result<Server> {
        let listener = TcpListener::bind(("127.0.0.1", port))?;
        let addr = listener.local_addr()?;
        let dir = dir.to_path_buf();
        std::thread::spawn(move || {
            for stream in listener.incoming().flatten() {
                let dir = dir.clone();
                std::thread::spawn(move || {
                    let _ = answer(stream, &dir, policy);
                });
            }
        });
        Ok(Server { addr })
    }

    /// The address of the page.
    pub fn url(&self) -> String {
        format!("http://{}/", self.addr)
    }
}

fn mime(path: &Path) -> &'static str {
    match path.extension().and_then(|e| e.to_str()) {
        Some("html") => "text/html; charset=utf-8",
        // PlayCanvas ships its ES module as .mjs.
        Some("js" | "mjs") => "text/javascript; charset=utf-8",
        Some("css") => "text/css; charset=utf-8",
        Some("wasm") => "application/wasm",
        Some("svg") => "image/svg+xml",
        Some("png") => "image/png",
        Some("json") => "application/json",
        // The docs the page links to are shown as text.
        Some("md" | "txt") => "text/plain; charset=utf-8",
        _ => "application/octet-stream",
    }
}

/// The file a request path names under `dir`, if it stays inside it.
fn resolve(dir: &Path, target: &str) -> Option<PathBuf> {
    let path = target.split(['?', '#']).next().unwrap_or("/");
    let mut out = dir.to_path_buf();
    for part in Path::new(path.trim_start_matches('/')).components() {
        match part {
            Component::Normal(p) => out.push(p),
            Component::CurDir => {}
            _ => return None,
        }
    }
    if out.is_dir() {
        out.push("index.html");
    }
    Some(out)
}

/// The request headers the answer depends on.
#[derive(Debug, Default, PartialEq)]
struct Wants {
    gzip: bool,
    if_none_match: Option<String>,
    close: bool,
}

fn read_headers(reader: &mut impl BufRead) -> std::io::Result<Wants> {
    let mut wants = Wants::default();
    loop {
        let mut header = String::new();
        if reader.read_line(&mut header)? == 0 || header.trim().is_empty() {
            return Ok(wants);
        }
        let Some((name, value)) = header.split_once(':') else {
            continue;
        };
        let value = value.trim();
        if name.eq_ignore_ascii_case("accept-encoding") {
            wants.gzip = value.split(',').any(|coding| {
                let mut parts = coding.split(';');
                let name = parts.next().unwrap_or("").trim();
                let refused =
                    parts.any(|p| matches!(p.trim(), "q=0" | "q=0.0" | "q=0.00" | "q=0.000"));
                name.eq_ignore_ascii_case("gzip") && !refused
            });
        } else if name.eq_ignore_ascii_case("if-none-match") {
            wants.if_none_match = Some(value.to_string());
        } else if name.eq_ignore_ascii_case("connection") {
            wants.close = value.eq_ignore_ascii_case("close");
        }
    }
}

/// A strong validator of a body: its length and FNV-1a hash.
fn etag(body: &[u8]) -> String {
    let hash = body.iter().fold(0xcbf2_9ce4_8422_2325_u64, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    });
    format!("\"{:x}-{hash:016x}\"", body.len())
}

/// Whether an `If-None-Match` value names `tag` (or is `*`).
fn matches_tag(if_none_match: &str, tag: &str) -> bool {
    if_none_match
        .split(',')
        .map(|t| t.trim().trim_start_matches("W/"))
        .any(|t| t == "*" || t == tag)
}

/// The gzip copy beside `path`, when it is at least as new as the file.
fn gzip_copy(path: &Path) -> Option<Vec<u8>> {
    let mut name = path.file_name()?.to_os_string();
    name.push(".gz");
    let gz = path.with_file_name(name);
    let fresh = |p: &Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    match (fresh(path), fresh(&gz)) {
        (Some(file), Some(copy)) if copy >= file => std::fs::read(gz).ok(),
        _ => None,
    }
}

fn answer(mut stream: TcpStream, dir: &Path, policy: &str) -> std::io::Result<()> {
    stream.set_read_timeout(Some(Duration::from_secs(10)))?;
    let mut reader = BufReader::new(stream.try_clone()?);
    loop {
        let mut request = String::new();
        if reader.read_line(&mut request)? == 0 {
            return Ok(());
        }
        let wants = read_headers(&mut reader)?;
        let mut words = request.split_whitespace();
        let (method, target) = (words.next().unwrap_or(""), words.next().unwrap_or("/"));
        let file = resolve(dir, target).filter(|p| p.is_file());
        let common = format!(
            "X-Content-Type-Options: nosniff\r\nContent-Security-Policy: {policy}\r\nReferrer-Policy: no-referrer\r\n"
        );
        match (method, file) {
            ("GET" | "HEAD", Some(path)) => {
                let plain = std::fs::read(&path)?;
                let tag = etag(&plain);
                let gzip = if wants.gzip { gzip_copy(&path) } else { None };
                // The validator names the representation: the gzip copy has its own.
                let tag = match gzip {
                    Some(_) => format!("{}-gzip\"", tag.trim_end_matches('"')),
                    None => tag,
                };
                let head = format!(
                    "Content-Type: {}\r\nCache-Control: no-cache\r\nETag: {tag}\r\nVary: Accept-Encoding\r\n{common}",
                    mime(&path)
                );
                if wants
                    .if_none_match
                    .as_deref()
                    .is_some_and(|v| matches_tag(v, &tag))
                {
                    write!(stream, "HTTP/1.1 304 Not Modified\r\n{head}\r\n")?;
                } else {
                    let (body, encoding) = match &gzip {
                        Some(gz) => (gz.as_slice(), "Content-Encoding: gzip\r\n"),
                        None => (plain.as_slice(), ""),
                    };
                    write!(
                        stream,
                        "HTTP/1.1 200 OK\r\n{head}{encoding}Content-Length: {}\r\n\r\n",
                        body.len()
                    )?;
                    if method == "GET" {
                        stream.write_all(body)?;
                    }
                }
            }
            ("GET" | "HEAD", None) => {
                write!(
                    stream,
                    "HTTP/1.1 404 Not Found\r\nContent-Type: text/plain; charset=utf-8\r\n{common}Content-Length: 10\r\n\r\nnot found\n"
                )?;
            }
            _ => {
                write!(
                    stream,
                    "HTTP/1.1 405 Method Not Allowed\r\n{common}Content-Length: 0\r\nConnection: close\r\n\r\n"
                )?;
                return Ok(());
            }
        }
        stream.flush()?;
        if wants.close {
            return Ok(());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Read;

    #[test]
    fn requests_stay_inside_the_folder() {
        let dir = Path::new("/srv/site");
        assert_eq!(resolve(dir, "/app.js?x=1").unwrap(), dir.join("app.js"));
        assert_eq!(resolve(dir, "/a/./b.css").unwrap(), dir.join("a/b.css"));
        assert!(resolve(dir, "/../etc/passwd").is_none());
    }

    #[test]
    fn headers_say_gzip_and_the_validator() {
        let read = |text: &str| read_headers(&mut text.as_bytes()).unwrap();
        let w = read("Accept-Encoding: br, gzip, deflate\r\nIf-None-Match: \"a\"\r\n\r\n");
        assert_eq!(
            w,
            Wants {
                gzip: true,
                if_none_match: Some("\"a\"".into()),
                close: false,
            }
        );
        assert!(!read("accept-encoding: gzip;q=0, br\r\n\r\n").gzip);
        assert!(!read("Accept-Encoding: identity\r\n\r\n").gzip);
        assert!(matches_tag("W/\"x\", \"y\"", "\"x\""));
        assert!(!matches_tag("\"x\"", "\"y\""));
        assert_ne!(etag(b"a"), etag(b"b"));
        assert_eq!(etag(b""), etag(b""));
    }

    /// One raw HTTP exchange with the server: status line, headers, body.
    fn exchange(server: &Server, request: &str) -> (String, String, Vec<u8>) {
        let mut s = TcpStream::connect(server.addr).unwrap();
        s.write_all(request.as_bytes()).unwrap();
        let mut raw = Vec::new();
        s.read_to_end(&mut raw).unwrap();
        let split = raw.windows(4).position(|w| w == b"\r\n\r\n").unwrap();
        let head = String::from_utf8(raw[..split].to_vec()).unwrap();
        let (status, headers) = head.split_once("\r\n").unwrap();
        (
            status.to_string(),
            headers.to_string(),
            raw[split + 4..].to_vec(),
        )
    }

    #[test]
    fn files_are_served_hardened_compressed_and_revalidated() {
        let dir = std::env::temp_dir().join(format!("specgen-serve-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let body = "x".repeat(1000);
        std::fs::write(dir.join("app.js"), &body).unwrap();
        std::fs::write(dir.join("app.js.gz"), b"not really gzip").unwrap();
        let server = Server::start(&dir, 0).unwrap();
        let close = "Connection: close\r\n";

        let (status, headers, got) =
            exchange(&server, &format!("GET /app.js HTTP/1.1\r\n{close}\r\n"));
        assert_eq!(status, "HTTP/1.1 200 OK");
        assert_eq!(got, body.as_bytes());
        assert!(
            headers.contains("X-Content-Type-Options: nosniff"),
            "{headers}"
        );
        assert!(headers.contains("Cache-Control: no-cache"), "{headers}");
        assert!(headers.contains("frame-ancestors 'none'"), "{headers}");
        assert!(
            headers.contains("Content-Type: text/javascript"),
            "{headers}"
        );
        assert!(!headers.contains("Content-Encoding"), "{headers}");
        let tag = headers
            .lines()
            .find_map(|l| l.strip_prefix("ETag: "))
            .unwrap()
            .to_string();

        let (status, headers, got) = exchange(
            &server,
            &format!("GET /app.js HTTP/1.1\r\nAccept-Encoding: gzip\r\n{close}\r\n"),
        );
        assert_eq!(status, "HTTP/1.1 200 OK");
        assert!(headers.contains("Content-Encoding: gzip"), "{headers}");
        assert_eq!(got, b"not really gzip");

        let (status, _, got) = exchange(
            &server,
            &format!("GET /app.js HTTP/1.1\r\nIf-None-Match: {tag}\r\n{close}\r\n"),
        );
        assert_eq!(status, "HTTP/1.1 304 Not Modified");
        assert!(got.is_empty());

        std::fs::write(dir.join("app.js"), "changed").unwrap();
        let (status, _, got) = exchange(
            &server,
            &format!(
                "GET /app.js HTTP/1.1\r\nIf-None-Match: {tag}\r\nAccept-Encoding: gzip\r\n{close}\r\n"
            ),
        );
        assert_eq!(status, "HTTP/1.1 200 OK", "a changed file is sent again");
        assert_eq!(got, b"changed", "and a stale gzip copy is not used");

        let (status, headers, _) =
            exchange(&server, &format!("GET /nothing HTTP/1.1\r\n{close}\r\n"));
        assert_eq!(status, "HTTP/1.1 404 Not Found");
        assert!(headers.contains("nosniff"));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
