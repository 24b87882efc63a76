//! The service driven over HTTP: one test binary, one real server per test.

mod helpers;

mod identifications;
mod identify;

mod auth;
mod browser;
mod detection;
mod detections;
mod errors;
mod hostile;
mod inventory_seed;
mod labels;
mod module_types;
mod modules;
mod openapi;
mod robots;
mod scenes;
mod views;
