//! `cargo xtask web [--serve] [--port PORT]`: build the playground into
//! `web/dist/` (installing the wasm32 target and a wasm-bindgen-cli matching
//! Cargo.lock when missing), and with `--serve` serve it on 127.0.0.1.
//!
//! `cargo xtask js`: build the `specgen` JavaScript package
//! (`packages/specgen/wasm/`). `cargo xtask three [--port PORT]`: that, plus
//! `npm ci` for specgen-three's pinned three.js, then serve the three.js
//! example page. `cargo xtask babylon [--port PORT]`: the same for
//! specgen-babylon's pinned Babylon.js and its example page.

use std::process::ExitCode;
use xtask::packages;
use xtask::serve::Server;
use xtask::site::{self, Tools};

const USAGE: &str = "usage: cargo xtask web [--serve] [--port PORT] | js | three [--port PORT] | babylon [--port PORT]";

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
    let task = args.next().unwrap_or_default();
    if !["web", "js", "three", "babylon"].contains(&task.as_str()) {
        return Err(USAGE.into());
    }
    let (mut serve, mut port) = (task == "three" || task == "babylon", 8000u16);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--serve" if task == "web" => serve = true,
            "--port" if task != "js" => {
                port = args
                    .next()
                    .and_then(|p| p.parse().ok())
                    .ok_or_else(|| format!("--port takes a port number; {USAGE}"))?;
            }
            other => return Err(format!("unexpected argument '{other}'; {USAGE}")),
        }
    }
    if task != "web" {
        let package = packages::build_js(Tools::Install).map_err(|e| e.to_string())?;
        println!("built {}", package.display());
        if serve {
            let (engine, folder) = if task == "three" {
                packages::THREE
                    .ensure(Tools::Install)
                    .map_err(|e| e.to_string())?;
                ("three.js", "specgen-three")
            } else {
                packages::BABYLON
                    .ensure(Tools::Install)
                    .map_err(|e| e.to_string())?;
                ("Babylon.js", "specgen-babylon")
            };
            let server =
                Server::start_with(&packages::dir(), port, packages::CONTENT_SECURITY_POLICY)
                    .map_err(|e| format!("cannot listen on 127.0.0.1:{port}: {e}"))?;
            println!(
                "the {engine} example: {}{folder}/example/ (Ctrl-C stops)",
                server.url()
            );
            loop {
                std::thread::park();
            }
        }
        return Ok(());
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
