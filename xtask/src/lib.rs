//! Project tasks, and what the playground's browser tests share with them:
//! building the site ([`site`]), serving it on the loopback interface
//! ([`serve`]) and driving headless Chromium over the DevTools protocol
//! ([`browser`]); the JavaScript packages and their example ([`packages`]).

pub mod browser;
pub mod packages;
pub mod serve;
pub mod site;
