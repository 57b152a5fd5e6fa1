//! Project tasks, and what the playground's browser tests share with them:
//! building the site ([`site`]), serving it on the loopback interface
//! ([`serve`]) and driving headless Chromium over the DevTools protocol
//! ([`browser`]); the JavaScript packages and their example ([`packages`]),
//! and the Vite project that bundles them as a user's would ([`bundle`]); the
//! `specgen` binary those tests compare with ([`binary`]).

pub mod binary;
pub mod browser;
pub mod bundle;
pub mod packages;
pub mod serve;
pub mod site;
