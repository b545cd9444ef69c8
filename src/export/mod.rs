//! Generic, domain-free exporters: LS-DYNA keyword decks, legacy VTK grids, SVG drawings and
//! charts, CSV tables. Other modules build their files with these; nothing here knows boosters,
//! except [`settle`], [`route`] and [`belt_deck`]: the settling and routing steps' (pipeline
//! steps 4, 5) exports (settling deck and pictures; routing pictures; the routed belt's
//! LS-DYNA cards and VTK grid), built on the generic writers from the scene's results.
pub mod belt_deck;
pub mod csv;
pub mod keyword;
pub mod plot;
pub mod route;
pub mod settle;
pub mod svg;
pub mod vtk;
