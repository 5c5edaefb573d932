//! The diagnostics of a run at every output: named columns, one row per output, written to
//! `diagnostics.csv` and read back when a run is restarted.

use std::fs;
use std::path::Path;

/// Diagnostics rows under named columns; the first column is the time `t`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct History {
    columns: Vec<String>,
    rows: Vec<Vec<f64>>,
}

impl History {
    /// An empty history with these columns after `t`.
    pub fn new<S: Into<String>>(columns: impl IntoIterator<Item = S>) -> Self {
        let columns = std::iter::once("t".to_string()).chain(columns.into_iter().map(Into::into)).collect();
        History { columns, rows: Vec::new() }
    }

    /// The column names, `t` first.
    pub fn columns(&self) -> &[String] {
        &self.columns
    }

    /// Appends a row: the time and one value per column after it.
    ///
    /// # Panics
    /// When the row has another number of values than there are columns: a bug of the case.
    pub fn push(&mut self, t: f64, values: &[f64]) {
        assert_eq!(values.len() + 1, self.columns.len(), "one value per column of {:?}", self.columns);
        self.rows.push(std::iter::once(t).chain(values.iter().copied()).collect());
    }

    /// The number of rows.
    pub fn len(&self) -> usize {
        self.rows.len()
    }

    /// True without rows.
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// The rows, each starting with `t`.
    pub fn rows(&self) -> &[Vec<f64>] {
        &self.rows
    }

    /// The index of a column.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|c| c == name)
    }

    /// One column, over every row; empty when there is no such column.
    pub fn column(&self, name: &str) -> Vec<f64> {
        self.index(name).map(|k| self.rows.iter().map(|r| r[k]).collect()).unwrap_or_default()
    }

    /// The times of the rows.
    pub fn times(&self) -> Vec<f64> {
        self.column("t")
    }

    /// The value of `name` in the last row.
    pub fn last(&self, name: &str) -> Option<f64> {
        Some(self.rows.last()?[self.index(name)?])
    }

    /// The history as CSV, a header line and one line per row.
    pub fn to_csv(&self) -> String {
        let mut text = self.columns.join(",") + "\n";
        for row in &self.rows {
            let cells: Vec<String> = row.iter().map(|v| format!("{v:e}")).collect();
            text += &cells.join(",");
            text.push('\n');
        }
        text
    }

    /// Writes [`History::to_csv`] to `path`.
    pub fn write(&self, path: &Path) -> Result<(), String> {
        fs::write(path, self.to_csv())
            .map_err(|e| format!("cannot write {}: {}", path.display(), sph_runtime::io::write_failure(&e)))
    }

    /// The rows of the CSV file at `path` up to time `t`, when its header is this history's:
    /// the diagnostics of the run a restart continues. `None` when there is no such file or
    /// it holds other columns.
    pub fn read_until(&self, path: &Path, t: f64) -> Option<History> {
        let mut history = History::read(path)?;
        if history.columns != self.columns {
            return None;
        }
        history.rows.retain(|row| row[0] <= t * (1.0 + 1e-12));
        Some(history)
    }

    /// The history a `diagnostics.csv` at `path` holds, whatever its columns; `None` when
    /// there is no such file or a cell is not a number. A row of another length (the last
    /// line of a run killed while writing it) is left out.
    pub fn read(path: &Path) -> Option<History> {
        let text = fs::read_to_string(path).ok()?;
        let mut lines = text.lines();
        let columns: Vec<String> = lines.next()?.split(',').map(str::to_owned).collect();
        let mut rows = Vec::new();
        for line in lines {
            let row: Vec<f64> = line.split(',').map(|c| c.trim().parse().ok()).collect::<Option<_>>()?;
            if row.len() == columns.len() {
                rows.push(row);
            }
        }
        Some(History { columns, rows })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_rows_and_csv_round_trip() {
        let mut history = History::new(["kinetic_energy", "max_velocity"]);
        history.push(0.0, &[0.25, 1.0]);
        history.push(0.5, &[0.125, 0.7]);
        assert_eq!(history.column("max_velocity"), [1.0, 0.7]);
        assert_eq!(history.last("kinetic_energy"), Some(0.125));
        assert!(history.column("nothing").is_empty());
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("diagnostics.csv");
        history.write(&file).unwrap();
        assert_eq!(std::fs::read_to_string(&file).unwrap().lines().next(), Some("t,kinetic_energy,max_velocity"));
        let read = history.read_until(&file, 0.25).unwrap();
        assert_eq!(read.rows(), &history.rows()[..1]);
        assert!(History::new(["other"]).read_until(&file, 1.0).is_none());
        assert_eq!(History::read(&file).unwrap(), history);
    }
}
