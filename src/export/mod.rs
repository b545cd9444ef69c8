//! Generic, domain-free exporters: LS-DYNA keyword decks, legacy VTK grids, SVG drawings and
//! charts, CSV tables. Other modules build their files with these; nothing here knows boosters.
pub mod csv;
pub mod keyword;
pub mod plot;
pub mod svg;
pub mod vtk;
