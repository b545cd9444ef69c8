//! Generic, domain-free exporters: LS-DYNA keyword decks, legacy VTK grids, SVG drawings and
//! charts, CSV tables. Other modules build their files with these; nothing here knows boosters,
//! except [`settle`] and [`route`]: the settling and routing steps' (pipeline steps 4, 5)
//! exports, built on the generic writers from the scene's results.
pub mod csv;
pub mod keyword;
pub mod plot;
pub mod route;
pub mod settle;
pub mod svg;
pub mod vtk;
