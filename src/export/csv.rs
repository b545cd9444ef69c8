//! Tiny RFC 4180 CSV writer (quoting as needed, LF line ends) and its reader
//! ([`read_records`], for tables this writer wrote). A full `csv` crate is not needed for
//! plain tables.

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

/// Splits RFC 4180 text (as [`CsvWriter`] writes it) into records, each with the line it
/// starts on; `Err` is the line of a quoted field left open.
pub fn read_records(text: &str) -> Result<Vec<(usize, Vec<String>)>, usize> {
    let mut out = Vec::new();
    let (mut rec, mut field) = (Vec::new(), String::new());
    let (mut quoted, mut line, mut start) = (false, 1usize, 1usize);
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        match (quoted, c) {
            (true, '"') if chars.peek() == Some(&'"') => {
                chars.next();
                field.push('"');
            }
            (true, '"') => quoted = false,
            (true, c) => {
                if c == '\n' {
                    line += 1;
                }
                field.push(c);
            }
            (false, '"') if field.is_empty() => quoted = true,
            (false, ',') => rec.push(std::mem::take(&mut field)),
            (false, '\r') => {}
            (false, '\n') => {
                rec.push(std::mem::take(&mut field));
                out.push((start, std::mem::take(&mut rec)));
                line += 1;
                start = line;
            }
            (false, c) => field.push(c),
        }
    }
    if quoted {
        return Err(start);
    }
    if !field.is_empty() || !rec.is_empty() {
        rec.push(field);
        out.push((start, rec));
    }
    Ok(out)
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

    #[test]
    fn the_reader_gives_back_what_the_writer_wrote_with_each_record_s_line() {
        let rows = [
            ["a,b", "1.5"],
            ["say \"hi\"", ""],
            ["two\nlines", " x"],
            ["z", "3"],
        ];
        let mut w = CsvWriter::new(&["name", "value_mm"]);
        for r in &rows {
            w.row(r).unwrap();
        }
        let got = read_records(&w.finish()).unwrap();
        let lines: Vec<usize> = got.iter().map(|(l, _)| *l).collect();
        assert_eq!(lines, [1, 2, 3, 4, 6]);
        assert_eq!(got[0].1, ["name", "value_mm"]);
        for (r, (_, g)) in rows.iter().zip(&got[1..]) {
            assert_eq!(g, r);
        }
        assert_eq!(read_records("a,\"open\nb\n"), Err(1));
    }
}
