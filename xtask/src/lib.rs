//! Project tasks, and what the playground's browser tests share with them:
//! building the site ([`site`]), serving it on the loopback interface
//! ([`serve`]) and driving headless Chromium over the DevTools protocol
//! ([`browser`]).

pub mod browser;
pub mod serve;
pub mod site;
