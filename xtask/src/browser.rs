//! Headless Chromium driven over the DevTools protocol: one page, every wait
//! bounded, a fresh profile per browser, and what the page said on its
//! console kept for the caller to judge.

use serde_json::{Value, json};
use std::io::{BufRead, BufReader, ErrorKind, Read, Write};
use std::net::TcpStream;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};
use tungstenite::{Message, WebSocket};

/// Which graphics interface the browser is started for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Gpu {
    /// WebGPU on SwiftShader's Vulkan (no GPU needed).
    WebGpu,
    /// WebGL2 (SwiftShader through ANGLE in headless mode).
    WebGl2,
}

impl Gpu {
    /// The name the page's `backend` setting takes.
    pub fn name(self) -> &'static str {
        match self {
            Gpu::WebGpu => "webgpu",
            Gpu::WebGl2 => "webgl2",
        }
    }

    fn flags(self) -> &'static [&'static str] {
        match self {
            Gpu::WebGpu => &[
                "--enable-unsafe-webgpu",
                "--use-webgpu-adapter=swiftshader",
                "--enable-features=Vulkan",
                "--use-vulkan=swiftshader",
            ],
            // Headless Chromium has no GPU here: WebGL2 runs on SwiftShader,
            // which it asks to be allowed explicitly.
            Gpu::WebGl2 => &["--enable-unsafe-swiftshader"],
        }
    }
}

/// The Chromium to run: `$SPECGEN_CHROMIUM`, else the first of the usual
/// names on the `PATH`.
pub fn find_chromium() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("SPECGEN_CHROMIUM") {
        return Some(PathBuf::from(p));
    }
    let path = std::env::var_os("PATH")?;
    [
        "chromium",
        "chromium-browser",
        "google-chrome",
        "google-chrome-stable",
    ]
    .iter()
    .flat_map(|name| std::env::split_paths(&path).map(move |dir| dir.join(name)))
    .find(|p| p.is_file())
}

/// A running browser with one page open.
pub struct Browser {
    child: Child,
    profile: PathBuf,
    socket: WebSocket<TcpStream>,
    next_id: u64,
    /// Errors the page reported: exceptions, console errors, log errors.
    pub errors: Vec<String>,
    /// Console warnings, kept apart.
    pub warnings: Vec<String>,
}

const START_TIMEOUT: Duration = Duration::from_secs(30);
const CALL_TIMEOUT: Duration = Duration::from_secs(60);

fn profile_dir() -> PathBuf {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static COUNT: AtomicUsize = AtomicUsize::new(0);
    let stamp = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos());
    std::env::temp_dir().join(format!(
        "specgen-chromium-{}-{}-{stamp}",
        std::process::id(),
        COUNT.fetch_add(1, Ordering::Relaxed)
    ))
}

/// One HTTP request to the DevTools endpoint, its body.
fn http(port: u16, method: &str, path: &str) -> Result<String, String> {
    let mut s = TcpStream::connect(("127.0.0.1", port)).map_err(|e| e.to_string())?;
    s.set_read_timeout(Some(Duration::from_secs(10)))
        .map_err(|e| e.to_string())?;
    write!(
        s,
        "{method} {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nConnection: close\r\n\r\n"
    )
    .map_err(|e| e.to_string())?;
    // Read the headers, then Content-Length bytes: the endpoint may keep the
    // connection open.
    let mut buf = Vec::new();
    let mut chunk = [0u8; 4096];
    loop {
        let text = String::from_utf8_lossy(&buf).to_string();
        if let Some((head, body)) = text.split_once("\r\n\r\n") {
            let length = head.lines().find_map(|l| {
                let (k, v) = l.split_once(':')?;
                k.eq_ignore_ascii_case("content-length")
                    .then(|| v.trim().parse::<usize>().ok())?
            });
            if length.is_some_and(|n| body.len() >= n) {
                return Ok(body.to_string());
            }
        }
        match s.read(&mut chunk) {
            Ok(0) => {
                return text
                    .split_once("\r\n\r\n")
                    .map(|(_, body)| body.to_string())
                    .ok_or_else(|| format!("no HTTP body from DevTools: {text}"));
            }
            Ok(n) => buf.extend_from_slice(&chunk[..n]),
            Err(e) => return Err(format!("reading DevTools' answer: {e}")),
        }
    }
}

impl Browser {
    /// Start `exe` headless for `gpu`, with a window of `size` CSS pixels.
    pub fn launch(exe: &Path, gpu: Gpu, size: (u32, u32)) -> Result<Browser, String> {
        let profile = profile_dir();
        std::fs::create_dir_all(&profile).map_err(|e| e.to_string())?;
        let mut child = Command::new(exe)
            .args([
                "--headless",
                "--no-sandbox",
                "--no-first-run",
                "--no-default-browser-check",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
                "--disable-dev-shm-usage",
                "--remote-debugging-address=127.0.0.1",
                "--remote-debugging-port=0",
                "--hide-scrollbars",
            ])
            .arg(format!("--window-size={},{}", size.0, size.1))
            .arg(format!("--user-data-dir={}", profile.display()))
            .args(gpu.flags())
            .arg("about:blank")
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .map_err(|e| format!("cannot start {}: {e}", exe.display()))?;
        let stderr = child.stderr.take().expect("piped");
        let (tx, rx) = mpsc::channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stderr).lines().map_while(Result::ok) {
                if let Some(url) = line.strip_prefix("DevTools listening on ") {
                    let _ = tx.send(url.trim().to_string());
                }
            }
        });
        let fail = |child: &mut Child, why: String| {
            let _ = child.kill();
            let _ = child.wait();
            let _ = std::fs::remove_dir_all(&profile);
            why
        };
        let url = match rx.recv_timeout(START_TIMEOUT) {
            Ok(url) => url,
            Err(_) => {
                return Err(fail(
                    &mut child,
                    "Chromium did not open DevTools in 30 s".into(),
                ));
            }
        };
        let port: u16 = url
            .strip_prefix("ws://127.0.0.1:")
            .and_then(|rest| rest.split('/').next())
            .and_then(|p| p.parse().ok())
            .ok_or_else(|| format!("unexpected DevTools address {url}"))?;
        let page = http(port, "PUT", "/json/new?about:blank")
            .and_then(|body| serde_json::from_str::<Value>(&body).map_err(|e| e.to_string()))
            .map_err(|e| format!("cannot open a page: {e}"));
        let page = match page {
            Ok(p) => p,
            Err(e) => return Err(fail(&mut child, e)),
        };
        let ws_url = page["webSocketDebuggerUrl"]
            .as_str()
            .unwrap_or("")
            .to_string();
        let stream = TcpStream::connect(("127.0.0.1", port)).map_err(|e| e.to_string())?;
        // The handshake waits as long as Chromium needs on a busy machine; once
        // it is done, reads time out quickly so events can be polled.
        stream
            .set_read_timeout(Some(Duration::from_secs(60)))
            .map_err(|e| e.to_string())?;
        let socket = match tungstenite::client(ws_url.as_str(), stream) {
            Ok((socket, _)) => socket,
            Err(e) => return Err(fail(&mut child, format!("DevTools handshake failed: {e}"))),
        };
        socket
            .get_ref()
            .set_read_timeout(Some(Duration::from_millis(200)))
            .map_err(|e| e.to_string())?;
        let mut browser = Browser {
            child,
            profile,
            socket,
            next_id: 0,
            errors: Vec::new(),
            warnings: Vec::new(),
        };
        for domain in ["Runtime.enable", "Log.enable", "Page.enable"] {
            browser.call(domain, json!({}))?;
        }
        Ok(browser)
    }

    fn note(&mut self, event: &Value) {
        let params = &event["params"];
        match event["method"].as_str() {
            Some("Runtime.exceptionThrown") => {
                let d = &params["exceptionDetails"];
                let text = d["exception"]["description"]
                    .as_str()
                    .or(d["text"].as_str())
                    .unwrap_or("exception");
                self.errors.push(format!("exception: {text}"));
            }
            Some("Runtime.consoleAPICalled") => {
                let text: Vec<String> = params["args"]
                    .as_array()
                    .map(|a| {
                        a.iter()
                            .map(|v| {
                                v["value"]
                                    .as_str()
                                    .map(str::to_string)
                                    .or(v["description"].as_str().map(str::to_string))
                                    .unwrap_or_else(|| v["value"].to_string())
                            })
                            .collect()
                    })
                    .unwrap_or_default();
                let line = format!(
                    "console.{}: {}",
                    params["type"].as_str().unwrap_or("?"),
                    text.join(" ")
                );
                match params["type"].as_str() {
                    Some("error" | "assert") => self.errors.push(line),
                    Some("warning") => self.warnings.push(line),
                    _ => {}
                }
            }
            Some("Log.entryAdded") => {
                let e = &params["entry"];
                let line = format!(
                    "log ({}): {} {}",
                    e["source"].as_str().unwrap_or("?"),
                    e["text"].as_str().unwrap_or(""),
                    e["url"].as_str().unwrap_or("")
                );
                match e["level"].as_str() {
                    Some("error") => self.errors.push(line),
                    Some("warning") => self.warnings.push(line),
                    _ => {}
                }
            }
            _ => {}
        }
    }

    /// Send one DevTools command and wait (at most a minute) for its answer.
    pub fn call(&mut self, method: &str, params: Value) -> Result<Value, String> {
        self.next_id += 1;
        let id = self.next_id;
        let message = json!({"id": id, "method": method, "params": params}).to_string();
        self.socket
            .send(Message::text(message))
            .map_err(|e| format!("{method}: {e}"))?;
        let deadline = Instant::now() + CALL_TIMEOUT;
        while Instant::now() < deadline {
            match self.socket.read() {
                Ok(Message::Text(text)) => {
                    let v: Value =
                        serde_json::from_str(text.as_str()).map_err(|e| e.to_string())?;
                    if v["id"].as_u64() == Some(id) {
                        if let Some(err) = v.get("error") {
                            return Err(format!("{method}: {err}"));
                        }
                        return Ok(v["result"].clone());
                    }
                    self.note(&v);
                }
                Ok(_) => {}
                Err(tungstenite::Error::Io(e))
                    if matches!(e.kind(), ErrorKind::WouldBlock | ErrorKind::TimedOut) => {}
                Err(e) => return Err(format!("{method}: {e}")),
            }
        }
        Err(format!(
            "{method}: no answer in {} s",
            CALL_TIMEOUT.as_secs()
        ))
    }

    /// Open `url` in the page.
    pub fn navigate(&mut self, url: &str) -> Result<(), String> {
        self.call("Page.navigate", json!({"url": url})).map(|_| ())
    }

    /// The value of a JavaScript expression (promises awaited).
    pub fn eval(&mut self, expression: &str) -> Result<Value, String> {
        let r = self.call(
            "Runtime.evaluate",
            json!({"expression": expression, "returnByValue": true, "awaitPromise": true}),
        )?;
        if let Some(e) = r.get("exceptionDetails") {
            return Err(format!("{expression}: {e}"));
        }
        Ok(r["result"]["value"].clone())
    }

    /// The text of the element with `id`, if there is one.
    pub fn text_of(&mut self, id: &str) -> Result<Option<String>, String> {
        let v = self.eval(&format!(
            "(() => {{ const e = document.getElementById({}); return e ? e.textContent : null; }})()",
            Value::from(id)
        ))?;
        Ok(v.as_str().map(str::to_string))
    }

    /// Poll `#status` every 50 ms until it says `ready`, for at most `timeout`.
    pub fn wait_ready(&mut self, timeout: Duration) -> Result<Value, String> {
        let deadline = Instant::now() + timeout;
        let mut last = None;
        while Instant::now() < deadline {
            if let Some(text) = self.text_of("status")? {
                if let Ok(v) = serde_json::from_str::<Value>(&text) {
                    if v["ready"] == true {
                        return Ok(v);
                    }
                }
                last = Some(text);
            }
            std::thread::sleep(Duration::from_millis(50));
        }
        Err(format!(
            "#status not ready after {} s; last: {}",
            timeout.as_secs(),
            last.unwrap_or_else(|| "no #status".into())
        ))
    }

    /// A PNG of the page, `width` CSS pixels wide and as tall as its content.
    pub fn screenshot(&mut self, width: u32) -> Result<Vec<u8>, String> {
        let height = self
            .eval("document.documentElement.scrollHeight")?
            .as_u64()
            .unwrap_or(1200)
            .min(4000);
        self.call(
            "Emulation.setDeviceMetricsOverride",
            json!({"width": width, "height": height, "deviceScaleFactor": 1, "mobile": false}),
        )?;
        let r = self.call(
            "Page.captureScreenshot",
            json!({"format": "png", "captureBeyondViewport": true}),
        )?;
        decode_base64(r["data"].as_str().unwrap_or(""))
    }
}

impl Drop for Browser {
    fn drop(&mut self) {
        let _ = self.socket.close(None);
        let _ = self.child.kill();
        let _ = self.child.wait();
        let _ = std::fs::remove_dir_all(&self.profile);
    }
}

fn decode_base64(s: &str) -> Result<Vec<u8>, String> {
    let value = |c: u8| -> Option<u32> {
        Some(match c {
            b'A'..=b'Z' => c - b'A',
            b'a'..=b'z' => c - b'a' + 26,
            b'0'..=b'9' => c - b'0' + 52,
            b'+' => 62,
            b'/' => 63,
            _ => return None,
        } as u32)
    };
    let bytes: Vec<u8> = s
        .bytes()
        .filter(|&c| c != b'=' && !c.is_ascii_whitespace())
        .collect();
    let mut out = Vec::with_capacity(bytes.len() * 3 / 4);
    for chunk in bytes.chunks(4) {
        let mut acc = 0u32;
        for (i, &c) in chunk.iter().enumerate() {
            acc |= value(c).ok_or("bad base64")? << (18 - 6 * i);
        }
        let n = chunk.len() * 6 / 8;
        out.extend(&acc.to_be_bytes()[1..1 + n]);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::decode_base64;

    #[test]
    fn base64_decodes() {
        assert_eq!(decode_base64("aGVsbG8=").unwrap(), b"hello");
        assert_eq!(decode_base64("aGVsbG8h").unwrap(), b"hello!");
        assert_eq!(decode_base64("aGk=").unwrap(), b"hi");
        assert!(decode_base64("a$==").is_err());
    }
}
