//! The table files an instance has read, kept across re-initializations and fmi2Reset: a design
//! study resets one instance for thousands of runs, and each initialization reads its cycle or
//! maps again (parsing the NEDC was most of what an fmi2ExitInitializationMode cost).
//!
//! A file is read again when its length or modification time changed, so a user who edits a
//! cycle between runs gets the new one. The cache is the instance's own (no global state) and
//! bounded: at most `ENTRIES` files, each at most `MAX_CACHED_BYTES` long; larger files are read
//! every time.

use crate::numerics::table::Csv;
use std::cell::RefCell;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::SystemTime;

/// Files kept: every file a car reads in one initialization (a cycle, two maps, a gearbox
/// table) several times over.
pub const ENTRIES: usize = 16;
/// Larger files are not kept (16 of them would hold 64 MiB); the shipped ones are below 100 kB.
pub const MAX_CACHED_BYTES: u64 = 4 << 20;

struct Entry {
    path: PathBuf,
    len: u64,
    modified: SystemTime,
    table: Arc<Csv>,
}

#[derive(Default)]
pub struct Tables {
    /// Least recently read first.
    entries: RefCell<Vec<Entry>>,
}

impl Tables {
    /// The table in `path`, parsed once for as long as the file stays the same.
    pub fn read(&self, path: &Path) -> Result<Arc<Csv>, String> {
        let key = std::fs::metadata(path)
            .ok()
            .filter(|m| m.is_file() && m.len() <= MAX_CACHED_BYTES)
            .and_then(|m| Some((m.len(), m.modified().ok()?)));
        let Some((len, modified)) = key else {
            // not a cacheable file: the reader says why, or reads it
            return Csv::read(path).map(Arc::new);
        };
        let mut entries = self.entries.borrow_mut();
        if let Some(k) = entries.iter().position(|e| e.path == path) {
            let e = entries.remove(k);
            if e.len == len && e.modified == modified {
                let table = e.table.clone();
                entries.push(e);
                return Ok(table);
            }
        }
        // Stamped before reading: a file changed meanwhile is read again next time.
        let table = Arc::new(Csv::read(path)?);
        if entries.len() >= ENTRIES {
            entries.remove(0);
        }
        entries.push(Entry { path: path.to_path_buf(), len, modified, table: table.clone() });
        Ok(table)
    }

    /// How many files are kept (for tests).
    pub fn len(&self) -> usize {
        self.entries.borrow().len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::test_support::ScratchDir;

    fn write(path: &Path, text: &str) {
        std::fs::write(path, text).unwrap();
    }

    #[test]
    fn a_file_is_parsed_once_while_it_stays_the_same() {
        let dir = ScratchDir::new("tables_once");
        let f = dir.file("a.csv", "x,y\n0,1\n1,2\n");
        let tables = Tables::default();
        let a = tables.read(&f).unwrap();
        let b = tables.read(&f).unwrap();
        assert!(Arc::ptr_eq(&a, &b), "the second read must be the kept table");
        assert_eq!(tables.len(), 1);
        assert!(!tables.is_empty());
    }

    #[test]
    fn a_changed_file_is_read_again() {
        let dir = ScratchDir::new("tables_changed");
        let f = dir.file("a.csv", "x,y\n0,1\n");
        let tables = Tables::default();
        assert_eq!(tables.read(&f).unwrap().rows.len(), 1);
        // another length
        write(&f, "x,y\n0,1\n1,2\n");
        assert_eq!(tables.read(&f).unwrap().rows.len(), 2);
        // the same length, another modification time
        write(&f, "x,y\n0,7\n1,2\n");
        let later = SystemTime::now() + std::time::Duration::from_secs(5);
        std::fs::File::options().write(true).open(&f).unwrap().set_modified(later).unwrap();
        assert_eq!(tables.read(&f).unwrap().rows[0].1, vec![0.0, 7.0]);
        assert_eq!(tables.len(), 1);
    }

    #[test]
    fn errors_are_not_kept_and_the_cache_is_bounded() {
        let dir = ScratchDir::new("tables_bounded");
        let tables = Tables::default();
        let bad = dir.path().join("bad.csv");
        write(&bad, "x,y\n0,nan\n");
        let e = tables.read(&bad).unwrap_err();
        assert!(e.contains("bad.csv, line 2") && e.contains("nan"), "{e}");
        assert!(tables.read(&dir.path().join("none.csv")).unwrap_err().contains("cannot be read"));
        assert!(tables.is_empty());
        write(&bad, "x,y\n0,1\n");
        assert_eq!(tables.read(&bad).unwrap().rows.len(), 1, "a mended file is read");
        for k in 0..ENTRIES + 3 {
            let f = dir.path().join(format!("{k}.csv"));
            write(&f, "x\n1\n");
            tables.read(&f).unwrap();
        }
        assert_eq!(tables.len(), ENTRIES);
        // the most recently read are kept
        let last = dir.path().join(format!("{}.csv", ENTRIES + 2));
        let again = tables.read(&last).unwrap();
        assert!(Arc::ptr_eq(&again, &tables.read(&last).unwrap()));
    }

    #[test]
    fn a_file_above_the_size_limit_is_read_every_time_and_not_kept() {
        let dir = ScratchDir::new("tables_large");
        let rows = (MAX_CACHED_BYTES / 8) as usize; // "1234567\n" per row: just past the limit
        let mut text = String::with_capacity(rows * 8 + 2);
        text.push_str("x\n");
        for _ in 0..rows {
            text.push_str("1234567\n");
        }
        let f = dir.file("large.csv", &text);
        assert!(std::fs::metadata(&f).unwrap().len() > MAX_CACHED_BYTES);
        let tables = Tables::default();
        let a = tables.read(&f).unwrap();
        assert_eq!(a.rows.len(), rows);
        assert!(tables.is_empty(), "a file above {MAX_CACHED_BYTES} bytes is not kept");
        assert!(!Arc::ptr_eq(&a, &tables.read(&f).unwrap()), "and parsed again");
    }
}
