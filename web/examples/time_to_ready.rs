//! The playground's time to ready, cold: for each backend, RUNS fresh headless
//! Chromium browsers (a new profile each) load the defaults once, and the page's
//! own clock (`#timings[data-ready-ms]`, from navigation start to the first
//! settled render) is printed for each, with the median.
//!
//!     cargo run -p specgen-web --example time_to_ready -- [RUNS] [DIST...]
//!
//! Without DIST the site is built into web/dist (as `cargo xtask web` builds
//! it) and served; with several DIST folders (built sites, another version's
//! say) each is served and the loads alternate between them, so that a
//! machine's changing load weighs on each alike. Chromium is found as the
//! browser tests find it.

use std::path::PathBuf;
use std::time::Duration;
use xtask::browser::{Browser, Gpu, find_chromium};
use xtask::serve::Server;
use xtask::site::{self, Tools};

fn main() -> Result<(), String> {
    let runs: usize = match std::env::args().nth(1) {
        Some(n) => n
            .parse()
            .map_err(|_| format!("RUNS must be a count, not '{n}'"))?,
        None => 5,
    };
    let mut dists: Vec<PathBuf> = std::env::args().skip(2).map(PathBuf::from).collect();
    if dists.is_empty() {
        dists.push(site::build(Tools::Require).map_err(|e| e.to_string())?);
    }
    let chromium = find_chromium().ok_or("no Chromium on the PATH")?;
    let servers = dists
        .iter()
        .map(|d| Server::start(d, 0).map_err(|e| format!("{}: {e}", d.display())))
        .collect::<Result<Vec<_>, _>>()?;
    for gpu in [Gpu::WebGpu, Gpu::WebGl2] {
        let backend = gpu.name();
        let mut times = vec![Vec::new(); servers.len()];
        for _ in 0..runs {
            for (server, times) in servers.iter().zip(&mut times) {
                let mut b = Browser::launch(&chromium, gpu, (1400, 1000))?;
                b.navigate(&format!("{}?backend={backend}", server.url()))?;
                let status = b.wait_ready(Duration::from_secs(120))?;
                if !status["error"].is_null() || !status["gpu"].is_null() {
                    return Err(format!("{backend}: not drawn on the GPU: {status}"));
                }
                let ms = b
                    .eval("Number(document.getElementById('timings').dataset.readyMs)")?
                    .as_f64()
                    .ok_or("no ready time")?;
                times.push(ms);
            }
        }
        for (dist, times) in dists.iter().zip(&mut times) {
            times.sort_by(f64::total_cmp);
            let all: Vec<String> = times.iter().map(|t| format!("{t:.0}")).collect();
            println!(
                "{backend} {}: median {:.0} ms over {runs} cold loads ({} ms)",
                dist.display(),
                times[times.len() / 2],
                all.join(", ")
            );
        }
    }
    Ok(())
}
