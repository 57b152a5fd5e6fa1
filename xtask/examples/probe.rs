use std::time::Duration;
use xtask::browser::{Browser, Gpu, find_chromium};
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let server = xtask::serve::Server::start(&xtask::site::dist(), 0).unwrap();
    let gpu = if args[1] == "webgpu" { Gpu::WebGpu } else { Gpu::WebGl2 };
    let mut b = Browser::launch(&find_chromium().unwrap(), gpu, (1400, 1000)).unwrap();
    b.navigate(&format!("{}{}", server.url(), args[2])).unwrap();
    println!("{:?}", b.wait_ready(Duration::from_secs(60)));
    if args.len() > 3 { println!("{:?}", b.eval(&args[3])); }
    println!("errors {:#?}\nwarnings {:#?}", b.errors, b.warnings);
}
