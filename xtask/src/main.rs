//! `cargo xtask web [--serve] [--port PORT]`: build the playground into
//! `web/dist/` (installing the wasm32 target and a wasm-bindgen-cli matching
//! Cargo.lock when missing), and with `--serve` serve it on 127.0.0.1.

use std::process::ExitCode;
use xtask::serve::Server;
use xtask::site::{self, Tools};

const USAGE: &str = "usage: cargo xtask web [--serve] [--port PORT]";

fn main() -> ExitCode {
    match run(std::env::args().skip(1).collect()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("xtask: {message}");
            ExitCode::from(2)
        }
    }
}

fn run(args: Vec<String>) -> Result<(), String> {
    let mut args = args.into_iter();
    match args.next().as_deref() {
        Some("web") => {}
        _ => return Err(USAGE.into()),
    }
    let (mut serve, mut port) = (false, 8000u16);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--serve" => serve = true,
            "--port" => {
                port = args
                    .next()
                    .and_then(|p| p.parse().ok())
                    .ok_or_else(|| format!("--port takes a port number; {USAGE}"))?;
            }
            other => return Err(format!("unexpected argument '{other}'; {USAGE}")),
        }
    }
    let dist = site::build(Tools::Install).map_err(|e| e.to_string())?;
    println!("built {}", dist.display());
    if serve {
        let server = Server::start(&dist, port)
            .map_err(|e| format!("cannot listen on 127.0.0.1:{port}: {e}"))?;
        println!("serving on {} (Ctrl-C stops)", server.url());
        loop {
            std::thread::park();
        }
    }
    Ok(())
}
