//! The playground's time to ready, cold: for each backend, RUNS fresh headless
//! Chromium browsers (a new profile each) load the defaults once, and the page's
//! own clock (`#timings[data-ready-ms]`, from navigation start to the first
//! settled render) is printed for each, with the median.
//!
//!     cargo xtask web && cargo run --example time_to_ready -- [RUNS]
//!
//! The site must be built (`cargo xtask web`); Chromium is found as the browser
//! tests find it.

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
    let chromium = find_chromium().ok_or("no Chromium on the PATH")?;
    let dist = site::build(Tools::Require).map_err(|e| e.to_string())?;
    let server = Server::start(&dist, 0).map_err(|e| e.to_string())?;
    for gpu in [Gpu::WebGpu, Gpu::WebGl2] {
        let backend = gpu.name();
        let mut times = Vec::new();
        for _ in 0..runs {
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
            println!("{backend}: {ms:.0} ms");
            times.push(ms);
        }
        times.sort_by(f64::total_cmp);
        println!(
            "{backend}: median {:.0} ms, range {:.0}-{:.0} ms over {runs} cold loads",
            times[times.len() / 2],
            times[0],
            times[times.len() - 1]
        );
    }
    Ok(())
}
