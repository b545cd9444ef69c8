//! `dag`: a content-hashed data-flow DAG for parametric child booster seat crash studies.
//!
//! Layers (see `DESIGN.md`): `engine` is generic and never imports a domain module; the
//! domain modules (`study`, `booster`, `occupant`, `sim`, `export`) never know about
//! caching; `stages` joins the two; `cli` is the command line.
pub mod booster;
pub mod cli;
pub mod engine;
pub mod export;
pub mod geom;
pub mod occupant;
pub mod rng;
pub mod sim;
pub mod stages;
pub mod study;
