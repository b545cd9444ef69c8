//! Tiny RFC 4180 CSV writer (quoting as needed, LF line ends). A full `csv` crate is not
//! needed for writing plain tables; reading CSV is not done here.

/// Why a row was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CsvError {
    /// A row with a different number of fields than the header.
    #[error("row {row} has {given} fields, the header has {expected}")]
    WrongWidth {
        row: usize,
        given: usize,
        expected: usize,
    },
}

/// A CSV table under construction: a header, then rows of the same width.
#[derive(Debug, Clone)]
pub struct CsvWriter {
    out: String,
    columns: usize,
    rows: usize,
}

impl CsvWriter {
    /// A table with these column names.
    pub fn new<S: AsRef<str>>(header: &[S]) -> CsvWriter {
        let mut w = CsvWriter {
            out: String::new(),
            columns: header.len(),
            rows: 0,
        };
        w.push(header);
        w
    }

    /// One row of already formatted fields (see [`fmt_f64`] for numbers).
    pub fn row<S: AsRef<str>>(&mut self, fields: &[S]) -> Result<(), CsvError> {
        if fields.len() != self.columns {
            return Err(CsvError::WrongWidth {
                row: self.rows + 1,
                given: fields.len(),
                expected: self.columns,
            });
        }
        self.push(fields);
        self.rows += 1;
        Ok(())
    }

    fn push<S: AsRef<str>>(&mut self, fields: &[S]) {
        for (i, f) in fields.iter().enumerate() {
            if i > 0 {
                self.out.push(',');
            }
            self.out.push_str(&quote(f.as_ref()));
        }
        self.out.push('\n');
    }

    /// Number of data rows written.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// The table text.
    pub fn finish(self) -> String {
        self.out
    }
}

/// A field quoted if it holds a comma, quote, CR/LF or leading/trailing space (quotes doubled).
pub fn quote(f: &str) -> std::borrow::Cow<'_, str> {
    let needs = f.contains([',', '"', '\n', '\r']) || f.starts_with(' ') || f.ends_with(' ');
    if needs {
        format!("\"{}\"", f.replace('"', "\"\"")).into()
    } else {
        f.into()
    }
}

/// A number as the shortest text that reads back to the same f64 (`NaN`, `inf` as such).
pub fn fmt_f64(v: f64) -> String {
    format!("{v}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quoting_follows_rfc4180() {
        let mut w = CsvWriter::new(&["name", "value_mm"]);
        w.row(&["a,b", "1.5"]).unwrap();
        w.row(&["say \"hi\"", "2"]).unwrap();
        w.row(&["two\nlines", " x"]).unwrap();
        assert!(w.row(&["only one"]).is_err());
        assert_eq!(
            w.finish(),
            "name,value_mm\n\"a,b\",1.5\n\"say \"\"hi\"\"\",2\n\"two\nlines\",\" x\"\n"
        );
    }
}
