//! What tests need and the FMUs never do: the repository's folder (for the shipped data) and a
//! scratch folder for tests that need files of their own (a malformed map, a user's cycle),
//! unique to the process and the test, removed when dropped, so tests run side by side. The
//! library's unit tests have it as `crate::test_support` (without the `tools` feature), the C-API
//! tests through `tests/common`, which includes this file.

use std::path::{Path, PathBuf};

/// The repository's folder (the crate's manifest directory).
pub fn repository_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

pub struct ScratchDir(PathBuf);

impl ScratchDir {
    pub fn new(name: &str) -> ScratchDir {
        let dir = std::env::temp_dir().join(format!("powertrain_{name}_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
        ScratchDir(dir)
    }

    /// Writes `text` to the file `name` in the folder and gives its path.
    pub fn file(&self, name: &str, text: &str) -> PathBuf {
        let path = self.0.join(name);
        std::fs::write(&path, text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        path
    }

    pub fn path(&self) -> &Path {
        &self.0
    }
}

impl Drop for ScratchDir {
    fn drop(&mut self) {
        std::fs::remove_dir_all(&self.0).ok();
    }
}
