//! Legacy ASCII VTK writer (`# vtk DataFile Version 3.0`, UNSTRUCTURED_GRID), read by ParaView.
//!
//! The grid is kept consistent as it is built: cell node indices must name existing points,
//! every data array has one value per cell / point, and no cell or point may be added once a
//! data array exists (typed [`VtkError`] otherwise). So `to_string` cannot fail.

use std::collections::BTreeMap;
use std::fmt;

/// Why a grid operation was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum VtkError {
    /// A cell names a point index that does not exist.
    #[error("cell {cell} names point {point} but the grid has {points} points")]
    PointOutOfRange {
        cell: usize,
        point: u32,
        points: usize,
    },
    /// A data array whose length is not the number of cells / points.
    #[error("{kind} array '{name}' has {given} values, expected {expected}")]
    LengthMismatch {
        kind: &'static str,
        name: String,
        given: usize,
        expected: usize,
    },
    /// Cells or points added after a data array was attached.
    #[error("cannot add {what} after data arrays were attached")]
    GeometryAfterData { what: &'static str },
    /// Array name empty, with whitespace, or already used.
    #[error("bad or duplicate array name {name:?}")]
    BadName { name: String },
    /// NaN or infinity in points or data.
    #[error("non-finite value in {what} at index {index}")]
    NonFinite { what: String, index: usize },
    /// A polyline needs at least two points.
    #[error("a polyline needs at least 2 points, got {given}")]
    ShortPolyline { given: usize },
}

/// VTK cell type codes (VTK file formats, "Legacy" cell types).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CellType {
    Vertex = 1,
    Line = 3,
    Triangle = 5,
    PolyLine = 4,
    Quad = 9,
    Hexahedron = 12,
}

#[derive(Debug, Clone, PartialEq)]
enum CellArray {
    Int(Vec<i32>),
    Float(Vec<f64>),
}

#[derive(Debug, Clone, PartialEq)]
enum PointArray {
    Scalar(Vec<f64>),
    Vector(Vec<[f64; 3]>),
}

/// An unstructured grid: points (mm), cells, cell and point data arrays by name.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct VtkGrid {
    title: String,
    points: Vec<[f64; 3]>,
    cells: Vec<(CellType, Vec<u32>)>,
    cell_data: BTreeMap<String, CellArray>,
    point_data: BTreeMap<String, PointArray>,
}

impl VtkGrid {
    /// An empty grid; `title` becomes the header line (one line, 255 characters at most).
    pub fn new(title: &str) -> VtkGrid {
        let t: String = title
            .chars()
            .map(|c| if c.is_control() { ' ' } else { c })
            .take(255)
            .collect();
        VtkGrid {
            title: if t.trim().is_empty() { "dag".into() } else { t },
            ..VtkGrid::default()
        }
    }

    /// Number of points.
    pub fn n_points(&self) -> usize {
        self.points.len()
    }

    /// Number of cells.
    pub fn n_cells(&self) -> usize {
        self.cells.len()
    }

    /// Append points; returns the index of the first one (for cell connectivity).
    pub fn add_points(&mut self, pts: &[[f64; 3]]) -> Result<u32, VtkError> {
        if !self.point_data.is_empty() {
            return Err(VtkError::GeometryAfterData { what: "points" });
        }
        if let Some(i) = pts.iter().position(|p| p.iter().any(|v| !v.is_finite())) {
            return Err(VtkError::NonFinite {
                what: "points".into(),
                index: self.points.len() + i,
            });
        }
        let first = self.points.len() as u32;
        self.points.extend_from_slice(pts);
        Ok(first)
    }

    /// 8-node hexahedra (VTK node order = LS-DYNA solid order: bottom face, then top face).
    pub fn add_hexahedra(&mut self, cells: &[[u32; 8]]) -> Result<(), VtkError> {
        self.add_cells(CellType::Hexahedron, cells.iter().map(|c| c.as_slice()))
    }

    /// 4-node quadrilaterals.
    pub fn add_quads(&mut self, cells: &[[u32; 4]]) -> Result<(), VtkError> {
        self.add_cells(CellType::Quad, cells.iter().map(|c| c.as_slice()))
    }

    /// 3-node triangles.
    pub fn add_triangles(&mut self, cells: &[[u32; 3]]) -> Result<(), VtkError> {
        self.add_cells(CellType::Triangle, cells.iter().map(|c| c.as_slice()))
    }

    /// 2-node lines.
    pub fn add_lines(&mut self, cells: &[[u32; 2]]) -> Result<(), VtkError> {
        self.add_cells(CellType::Line, cells.iter().map(|c| c.as_slice()))
    }

    /// One polyline through the given points (a belt path, a trajectory).
    pub fn add_polyline(&mut self, points: &[u32]) -> Result<(), VtkError> {
        if points.len() < 2 {
            return Err(VtkError::ShortPolyline {
                given: points.len(),
            });
        }
        self.add_cells(CellType::PolyLine, std::iter::once(points))
    }

    /// Single-point vertex cells (landmarks).
    pub fn add_vertices(&mut self, points: &[u32]) -> Result<(), VtkError> {
        self.add_cells(CellType::Vertex, points.iter().map(std::slice::from_ref))
    }

    fn add_cells<'a>(
        &mut self,
        kind: CellType,
        cells: impl Iterator<Item = &'a [u32]>,
    ) -> Result<(), VtkError> {
        if !self.cell_data.is_empty() {
            return Err(VtkError::GeometryAfterData { what: "cells" });
        }
        let n = self.points.len();
        let mut new = Vec::new();
        for c in cells {
            if let Some(&p) = c.iter().find(|&&p| p as usize >= n) {
                return Err(VtkError::PointOutOfRange {
                    cell: self.cells.len() + new.len(),
                    point: p,
                    points: n,
                });
            }
            new.push((kind, c.to_vec()));
        }
        self.cells.extend(new);
        Ok(())
    }

    /// A float value per cell (stress, part id as float, ...).
    pub fn add_cell_scalar(&mut self, name: &str, values: &[f64]) -> Result<(), VtkError> {
        self.check_name(name)?;
        check_len("cell", name, values.len(), self.cells.len())?;
        check_finite(name, values.iter().copied())?;
        self.cell_data
            .insert(name.into(), CellArray::Float(values.to_vec()));
        Ok(())
    }

    /// An integer value per cell (part id, material id).
    pub fn add_cell_int(&mut self, name: &str, values: &[i32]) -> Result<(), VtkError> {
        self.check_name(name)?;
        check_len("cell", name, values.len(), self.cells.len())?;
        self.cell_data
            .insert(name.into(), CellArray::Int(values.to_vec()));
        Ok(())
    }

    /// A float value per point.
    pub fn add_point_scalar(&mut self, name: &str, values: &[f64]) -> Result<(), VtkError> {
        self.check_name(name)?;
        check_len("point", name, values.len(), self.points.len())?;
        check_finite(name, values.iter().copied())?;
        self.point_data
            .insert(name.into(), PointArray::Scalar(values.to_vec()));
        Ok(())
    }

    /// A 3-vector per point (displacement mm, velocity mm/ms, force kN).
    pub fn add_point_vector(&mut self, name: &str, values: &[[f64; 3]]) -> Result<(), VtkError> {
        self.check_name(name)?;
        check_len("point", name, values.len(), self.points.len())?;
        check_finite(name, values.iter().flatten().copied())?;
        self.point_data
            .insert(name.into(), PointArray::Vector(values.to_vec()));
        Ok(())
    }

    fn check_name(&self, name: &str) -> Result<(), VtkError> {
        let bad = name.is_empty()
            || name.chars().any(|c| c.is_whitespace() || c.is_control())
            || self.cell_data.contains_key(name)
            || self.point_data.contains_key(name);
        if bad {
            return Err(VtkError::BadName { name: name.into() });
        }
        Ok(())
    }
}

fn check_len(
    kind: &'static str,
    name: &str,
    given: usize,
    expected: usize,
) -> Result<(), VtkError> {
    if given != expected {
        return Err(VtkError::LengthMismatch {
            kind,
            name: name.into(),
            given,
            expected,
        });
    }
    Ok(())
}

fn check_finite(name: &str, mut values: impl Iterator<Item = f64>) -> Result<(), VtkError> {
    match values.position(|v| !v.is_finite()) {
        Some(index) => Err(VtkError::NonFinite {
            what: name.into(),
            index,
        }),
        None => Ok(()),
    }
}

impl fmt::Display for VtkGrid {
    /// The legacy ASCII file text.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "# vtk DataFile Version 3.0")?;
        writeln!(f, "{}", self.title)?;
        writeln!(f, "ASCII")?;
        writeln!(f, "DATASET UNSTRUCTURED_GRID")?;
        writeln!(f, "POINTS {} double", self.points.len())?;
        for p in &self.points {
            writeln!(f, "{} {} {}", p[0], p[1], p[2])?;
        }
        let size: usize = self.cells.iter().map(|(_, c)| c.len() + 1).sum();
        writeln!(f, "CELLS {} {}", self.cells.len(), size)?;
        for (_, c) in &self.cells {
            write!(f, "{}", c.len())?;
            for i in c {
                write!(f, " {i}")?;
            }
            writeln!(f)?;
        }
        writeln!(f, "CELL_TYPES {}", self.cells.len())?;
        for (t, _) in &self.cells {
            writeln!(f, "{}", *t as u8)?;
        }
        if !self.cell_data.is_empty() {
            writeln!(f, "CELL_DATA {}", self.cells.len())?;
            for (name, a) in &self.cell_data {
                match a {
                    CellArray::Int(v) => {
                        writeln!(f, "SCALARS {name} int 1\nLOOKUP_TABLE default")?;
                        v.iter().try_for_each(|x| writeln!(f, "{x}"))?;
                    }
                    CellArray::Float(v) => {
                        writeln!(f, "SCALARS {name} double 1\nLOOKUP_TABLE default")?;
                        v.iter().try_for_each(|x| writeln!(f, "{x}"))?;
                    }
                }
            }
        }
        if !self.point_data.is_empty() {
            writeln!(f, "POINT_DATA {}", self.points.len())?;
            for (name, a) in &self.point_data {
                match a {
                    PointArray::Scalar(v) => {
                        writeln!(f, "SCALARS {name} double 1\nLOOKUP_TABLE default")?;
                        v.iter().try_for_each(|x| writeln!(f, "{x}"))?;
                    }
                    PointArray::Vector(v) => {
                        writeln!(f, "VECTORS {name} double")?;
                        v.iter()
                            .try_for_each(|x| writeln!(f, "{} {} {}", x[0], x[1], x[2]))?;
                    }
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inconsistent_grids_are_refused() {
        let mut g = VtkGrid::new("t");
        g.add_points(&[[0.0; 3], [1.0, 0.0, 0.0]]).unwrap();
        assert!(matches!(
            g.add_lines(&[[0, 2]]),
            Err(VtkError::PointOutOfRange { point: 2, .. })
        ));
        g.add_lines(&[[0, 1]]).unwrap();
        assert!(matches!(
            g.add_cell_scalar("s", &[1.0, 2.0]),
            Err(VtkError::LengthMismatch {
                given: 2,
                expected: 1,
                ..
            })
        ));
        g.add_cell_int("pid", &[3]).unwrap();
        assert!(g.add_lines(&[[1, 0]]).is_err());
        assert!(g.add_cell_int("pid", &[3]).is_err());
        assert!(
            g.add_point_vector("v", &[[f64::NAN, 0.0, 0.0], [0.0; 3]])
                .is_err()
        );
    }
}
