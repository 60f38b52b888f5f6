//! Output folders that appear whole or not at all, and never at the cost of a
//! user's files.
//!
//! The guarantees, in the order a run meets them (`docs/cli.md` states them
//! for users):
//!
//! 1. **One writer per folder.** [`OutputFolder::begin`] takes an exclusive
//!    lock on a sibling file `.NAME.lock` for the whole run. A second process
//!    writing the same folder fails at once with [`HarnessError::OutputBusy`]
//!    instead of racing the first to the final rename.
//! 2. **Only loft's own folders are replaced.** A finished folder holds
//!    [`MANIFEST_FILE`], the list of every file loft wrote with its size. An
//!    existing target is replaced only if it is empty, or if it holds exactly
//!    the files of its manifest (none added, none resized). Anything else
//!    (a user's folder, a loft folder the user added notes to, a symbolic
//!    link) is refused with [`HarnessError::OutputRefused`], naming a file
//!    that is not loft's, unless the caller passes [`Overwrite::Force`].
//!    A plain file at the target is never replaced.
//! 3. **Whole or nothing.** Files are written into a hidden sibling staging
//!    folder `.NAME.partial-PID`; [`OutputFolder::commit`] re-checks the
//!    target and renames the staging folder into place. An error or a panic
//!    removes the staging folder (on drop); so does SIGINT, SIGTERM or SIGHUP
//!    once [`install_interrupt_cleanup`] has been called (the `loft` binary
//!    does). A process killed outright (SIGKILL, abort) leaves its staging
//!    folder behind: the next run in the same parent folder removes it, since
//!    a staging folder whose lock nobody holds belongs to a dead process.
//!
//! Folder names that come from files or flags (a scenario's `name`,
//! `loft compare --name`) are checked by [`check_folder_name`] before they
//! become a path, so a name cannot point outside `out/` or at `out/` itself.

use std::collections::BTreeMap;
use std::fs::{self, File, OpenOptions};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use serde::{Deserialize, Serialize};

use crate::error::{HarnessError, Result};

/// The manifest every finished output folder holds: its files and their sizes.
pub const MANIFEST_FILE: &str = "loft-manifest.json";

/// What [`OutputFolder::begin`] may do with an existing target folder.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Overwrite {
    /// Replace an empty folder or an unmodified loft output folder; refuse
    /// anything else (the default).
    #[default]
    LoftOnly,
    /// Replace any existing folder (or symbolic link), whatever it holds.
    /// A plain file at the target is still refused.
    Force,
}

/// What was at the target when the folder was committed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Replaced {
    /// Nothing, or an empty folder.
    Nothing,
    /// An earlier loft output folder.
    LoftOutput,
    /// A folder (or link) loft did not write, replaced under [`Overwrite::Force`].
    Forced,
}

/// The manifest of a finished folder ([`MANIFEST_FILE`]).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
struct Manifest {
    /// Always `"loft"`.
    written_by: String,
    /// The loft version that wrote the folder.
    version: String,
    /// Every file but the manifest: relative path (`/`-separated) to size in bytes.
    files: BTreeMap<String, u64>,
}

const WRITTEN_BY: &str = "loft";

/// A folder being written; see the module docs.
#[derive(Debug)]
pub struct OutputFolder {
    target: PathBuf,
    staging: PathBuf,
    overwrite: Overwrite,
    lock: Option<FolderLock>,
    committed: bool,
}

fn io_error(path: &Path, error: impl Into<crate::error::BoxedError>) -> HarnessError {
    HarnessError::Output {
        path: path.display().to_string(),
        source: error.into(),
    }
}

fn refused(path: &Path, reason: impl Into<String>) -> HarnessError {
    HarnessError::OutputRefused {
        path: path.display().to_string(),
        reason: reason.into(),
    }
}

/// Checks that `name` can name one output folder: not empty, one path
/// component (no `/` or `\`), not `.` or `..`, not hidden (a leading `.` is
/// reserved for staging folders), no control characters, at most 255 bytes.
///
/// `what` says where the name came from, for the message (e.g.
/// ``"--name"`` or ``"scenario field `name`"``).
///
/// # Errors
/// [`HarnessError::InvalidName`] naming `what`, the value and the rule broken.
///
/// ```
/// use loft_harness::check_folder_name;
/// assert!(check_folder_name("--name", "zdt-quick").is_ok());
/// for bad in ["", "..", "../escape", "/abs/path", "a/b", ".hidden"] {
///     assert!(check_folder_name("--name", bad).is_err(), "{bad:?}");
/// }
/// ```
pub fn check_folder_name(what: &str, name: &str) -> Result<()> {
    let reason = if name.is_empty() {
        Some("it is empty")
    } else if name == "." || name == ".." {
        Some("`.` and `..` are not folder names")
    } else if name.contains(['/', '\\']) {
        Some("it must be one folder name, without `/` or `\\`")
    } else if name.starts_with('.') {
        Some("it must not start with `.` (hidden names are loft's staging folders)")
    } else if name.chars().any(char::is_control) {
        Some("it contains a control character")
    } else if name.len() > 255 {
        Some("it is longer than 255 bytes")
    } else {
        None
    };
    match reason {
        None => Ok(()),
        Some(reason) => Err(HarnessError::InvalidName {
            what: what.to_string(),
            value: name.escape_default().to_string(),
            reason: reason.to_string(),
        }),
    }
}

/// The default output folder `out/<name>` of an experiment whose name came
/// from `what` (a file field or a flag), checked by [`check_folder_name`].
///
/// # Errors
/// [`HarnessError::InvalidName`], suggesting `--out`.
pub fn default_folder(what: &str, name: &str) -> Result<PathBuf> {
    check_folder_name(what, name).map_err(|e| match e {
        HarnessError::InvalidName {
            what,
            value,
            reason,
        } => HarnessError::InvalidName {
            what,
            value,
            reason: format!("{reason} (or give --out DIR)"),
        },
        other => other,
    })?;
    Ok(Path::new("out").join(name))
}

impl OutputFolder {
    /// Starts writing the folder `target` (its parent is created if needed):
    /// takes the folder's lock, removes staging folders left by dead
    /// processes, checks that an existing `target` may be replaced under
    /// `overwrite`, and creates the staging folder.
    ///
    /// # Errors
    /// [`HarnessError::OutputBusy`] if another process is writing `target`;
    /// [`HarnessError::OutputRefused`] if `target` is a file, or holds files
    /// loft did not write and `overwrite` is [`Overwrite::LoftOnly`];
    /// [`HarnessError::Output`] if the parent or the staging folder cannot
    /// be created (e.g. a read-only parent).
    ///
    /// ```
    /// use loft_harness::{OutputFolder, Overwrite};
    /// let dir = tempfile::tempdir()?;
    /// let users = dir.path().join("thesis");
    /// std::fs::create_dir(&users)?;
    /// std::fs::write(users.join("chapter1.tex"), "...")?;
    /// // A folder loft did not write is refused, and left as it was.
    /// assert!(OutputFolder::begin(&users, Overwrite::LoftOnly).is_err());
    /// assert!(users.join("chapter1.tex").exists());
    ///
    /// let out = dir.path().join("out").join("exp");
    /// let folder = OutputFolder::begin(&out, Overwrite::LoftOnly)?;
    /// folder.write("a.txt", "one")?;
    /// folder.commit()?;
    /// // loft's own folder may be replaced by the next run.
    /// let again = OutputFolder::begin(&out, Overwrite::LoftOnly)?;
    /// again.write("b.txt", "two")?;
    /// again.commit()?;
    /// assert!(out.join("b.txt").exists() && !out.join("a.txt").exists());
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn begin(target: &Path, overwrite: Overwrite) -> Result<Self> {
        let name = target
            .file_name()
            .ok_or_else(|| refused(target, "the output folder needs a name"))?
            .to_string_lossy()
            .into_owned();
        let parent = match target.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        if let Ok(meta) = fs::metadata(&parent) {
            if !meta.is_dir() {
                return Err(io_error(
                    target,
                    format!("its parent `{}` is not a folder", parent.display()),
                ));
            }
        }
        fs::create_dir_all(&parent).map_err(|e| io_error(&parent, e))?;
        let lock = FolderLock::acquire(&parent, &name, target)?;
        remove_stale_staging(&parent, &name);
        check_replaceable(target, overwrite)?;
        let staging = parent.join(format!(".{name}.partial-{}", std::process::id()));
        if fs::symlink_metadata(&staging).is_ok() {
            fs::remove_dir_all(&staging).map_err(|e| io_error(&staging, e))?;
        }
        fs::create_dir(&staging).map_err(|e| io_error(target, e))?;
        register_staging(&staging, lock.path());
        Ok(Self {
            target: target.to_path_buf(),
            staging,
            overwrite,
            lock: Some(lock),
            committed: false,
        })
    }

    /// Where files are written now (the staging folder).
    pub fn path(&self) -> &Path {
        &self.staging
    }

    /// The final folder.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// Path of `relative` inside the staging folder, creating its parent folders.
    ///
    /// # Errors
    /// [`HarnessError::Output`].
    pub fn file(&self, relative: &str) -> Result<PathBuf> {
        let path = self.staging.join(relative);
        if let Some(parent) = path.parent() {
            fs::create_dir_all(parent).map_err(|e| io_error(parent, e))?;
        }
        Ok(path)
    }

    /// Writes `contents` to `relative`.
    ///
    /// # Errors
    /// [`HarnessError::Output`] naming the final path.
    pub fn write(&self, relative: &str, contents: impl AsRef<[u8]>) -> Result<()> {
        let path = self.file(relative)?;
        fs::write(&path, contents).map_err(|e| io_error(&self.target.join(relative), e))
    }

    /// Writes the manifest and moves the finished folder to its final name,
    /// replacing what [`OutputFolder::begin`] allowed (checked again now: the
    /// target may have changed during the run). Returns the final path and
    /// what was replaced.
    ///
    /// # Errors
    /// [`HarnessError::OutputRefused`] if the target now holds files loft did
    /// not write; [`HarnessError::Output`] if a rename fails (e.g. another
    /// program created the target meanwhile). The staging folder is removed
    /// and the target left as it is.
    pub fn commit(mut self) -> Result<(PathBuf, Replaced)> {
        let manifest = Manifest {
            written_by: WRITTEN_BY.into(),
            version: env!("CARGO_PKG_VERSION").into(),
            files: list_files(&self.staging).map_err(|e| io_error(&self.staging, e))?,
        };
        let json =
            serde_json::to_string_pretty(&manifest).map_err(|e| io_error(&self.target, e))?;
        self.write(MANIFEST_FILE, json + "\n")?;
        let replaced = check_replaceable(&self.target, self.overwrite)?;
        if replaced == Replaced::Nothing && !is_empty_dir(&self.target) {
            // Nothing there: a rename cannot clobber anything, and fails if
            // another program created the target in the meantime.
            fs::rename(&self.staging, &self.target).map_err(|e| io_error(&self.target, e))?;
        } else {
            let aside =
                self.staging
                    .with_file_name(format!(".{}.old-{}", self.name(), std::process::id()));
            fs::rename(&self.target, &aside).map_err(|e| io_error(&self.target, e))?;
            if let Err(e) = fs::rename(&self.staging, &self.target) {
                // Put the old folder back rather than lose it.
                let _ = fs::rename(&aside, &self.target);
                return Err(io_error(&self.target, e));
            }
            remove_path(&aside).map_err(|e| io_error(&aside, e))?;
        }
        self.committed = true;
        unregister_staging(&self.staging);
        if let Some(lock) = self.lock.take() {
            lock.release();
        }
        Ok((self.target.clone(), replaced))
    }

    fn name(&self) -> String {
        self.target
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default()
    }
}

impl Drop for OutputFolder {
    fn drop(&mut self) {
        if !self.committed {
            // Best effort: an abandoned staging folder is garbage.
            let _ = fs::remove_dir_all(&self.staging);
            unregister_staging(&self.staging);
        }
        if let Some(lock) = self.lock.take() {
            lock.release();
        }
    }
}

/// What the `Wrote …` line of a command says about the replaced folder.
pub(crate) fn replaced_note(replaced: Replaced) -> &'static str {
    match replaced {
        Replaced::Nothing => "",
        Replaced::LoftOutput => " (replaced the previous loft output there)",
        Replaced::Forced => " (replaced what was there: --force)",
    }
}

/// Classifies an existing `target` and applies `overwrite`.
fn check_replaceable(target: &Path, overwrite: Overwrite) -> Result<Replaced> {
    let meta = match fs::symlink_metadata(target) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Replaced::Nothing),
        Err(e) => return Err(io_error(target, e)),
        Ok(meta) => meta,
    };
    if meta.file_type().is_symlink() {
        return match overwrite {
            Overwrite::Force => Ok(Replaced::Forced),
            Overwrite::LoftOnly => Err(refused(
                target,
                "it is a symbolic link; choose another --out, or pass --force to replace the link",
            )),
        };
    }
    if !meta.is_dir() {
        return Err(refused(
            target,
            "a file of that name exists; loft replaces folders only, remove the file or choose another --out",
        ));
    }
    if is_empty_dir(target) {
        return Ok(Replaced::Nothing);
    }
    match foreign_entry(target) {
        None => Ok(Replaced::LoftOutput),
        Some(_) if overwrite == Overwrite::Force => Ok(Replaced::Forced),
        Some(entry) => Err(refused(
            target,
            format!(
                "{entry}; choose another --out, or pass --force to replace the folder and everything in it"
            ),
        )),
    }
}

fn is_empty_dir(path: &Path) -> bool {
    fs::read_dir(path).is_ok_and(|mut d| d.next().is_none())
}

/// Why `folder` is not an unmodified loft output folder (a clause for the
/// message, naming the first entry its manifest does not account for), or
/// `None` if it is one.
fn foreign_entry(folder: &Path) -> Option<String> {
    let manifest: Option<Manifest> = fs::read_to_string(folder.join(MANIFEST_FILE))
        .ok()
        .and_then(|text| serde_json::from_str(&text).ok())
        .filter(|m: &Manifest| m.written_by == WRITTEN_BY);
    let Some(manifest) = manifest else {
        let first = fs::read_dir(folder)
            .ok()
            .and_then(|mut d| d.next())
            .and_then(|e| e.ok())
            .map(|e| format!("`{}`", e.file_name().to_string_lossy()))
            .unwrap_or_else(|| "files".into());
        return Some(format!(
            "it is not a loft output folder (it holds {first} and no {MANIFEST_FILE})"
        ));
    };
    let found = match list_files(folder) {
        Ok(found) => found,
        Err(e) => return Some(format!("it holds entries loft cannot read ({e})")),
    };
    for (file, size) in &found {
        if file == MANIFEST_FILE {
            continue;
        }
        match manifest.files.get(file) {
            None => return Some(format!("it holds `{file}`, which loft did not write")),
            Some(listed) if listed != size => {
                return Some(format!("`{file}` was changed since loft wrote it"))
            }
            Some(_) => {}
        }
    }
    None
}

/// Every file below `root` (not following links; a link counts as a file of
/// size 0 so that it is never taken for one of loft's files), by relative
/// `/`-separated path.
fn list_files(root: &Path) -> std::io::Result<BTreeMap<String, u64>> {
    fn walk(dir: &Path, prefix: &str, out: &mut BTreeMap<String, u64>) -> std::io::Result<()> {
        for entry in fs::read_dir(dir)? {
            let entry = entry?;
            let name = entry.file_name().to_string_lossy().into_owned();
            let relative = if prefix.is_empty() {
                name
            } else {
                format!("{prefix}/{name}")
            };
            let kind = entry.file_type()?;
            if kind.is_dir() {
                walk(&entry.path(), &relative, out)?;
            } else if kind.is_symlink() {
                out.insert(relative, u64::MAX);
            } else {
                out.insert(relative, entry.metadata()?.len());
            }
        }
        Ok(())
    }
    let mut out = BTreeMap::new();
    walk(root, "", &mut out)?;
    Ok(out)
}

/// Removes a folder, or a symbolic link without following it.
fn remove_path(path: &Path) -> std::io::Result<()> {
    let meta = fs::symlink_metadata(path)?;
    if meta.is_dir() {
        fs::remove_dir_all(path)
    } else {
        fs::remove_file(path)
    }
}

/// Removes the staging (`.NAME.partial-PID`) and aside (`.NAME.old-PID`)
/// folders in `parent` whose lock nobody holds: their writer is dead. The
/// caller holds the lock of `own` (the folder it is about to write), so every
/// staged `own` folder is stale. Best effort; a folder that cannot be removed
/// is left for the next run.
fn remove_stale_staging(parent: &Path, own: &str) {
    let Ok(entries) = fs::read_dir(parent) else {
        return;
    };
    for entry in entries.flatten() {
        let file_name = entry.file_name().to_string_lossy().into_owned();
        let Some(name) = staged_name(&file_name) else {
            continue;
        };
        if is_registered(&entry.path()) {
            continue;
        }
        if name == own {
            let _ = remove_path(&entry.path());
            continue;
        }
        let target = parent.join(name);
        if let Ok(lock) = FolderLock::acquire(parent, name, &target) {
            let _ = remove_path(&entry.path());
            lock.release();
        }
    }
}

/// `NAME` of a staging or aside folder name `.NAME.partial-PID` / `.NAME.old-PID`.
fn staged_name(file_name: &str) -> Option<&str> {
    let rest = file_name.strip_prefix('.')?;
    let (head, pid) = rest.rsplit_once('-')?;
    if pid.is_empty() || !pid.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    let name = head
        .strip_suffix(".partial")
        .or_else(|| head.strip_suffix(".old"))?;
    (!name.is_empty()).then_some(name)
}

/// An exclusive advisory lock on `PARENT/.NAME.lock`, held while a folder is
/// written. The lock file is removed on release; an acquirer checks that the
/// file it locked is still the one at the path (someone may have released
/// and removed it in between) and retries otherwise.
#[derive(Debug)]
struct FolderLock {
    file: File,
    path: PathBuf,
}

impl FolderLock {
    fn acquire(parent: &Path, name: &str, target: &Path) -> Result<Self> {
        let path = parent.join(format!(".{name}.lock"));
        loop {
            let file = OpenOptions::new()
                .create(true)
                .truncate(false)
                .write(true)
                .open(&path)
                .map_err(|e| io_error(&path, e))?;
            match file.try_lock() {
                Ok(()) => {}
                Err(fs::TryLockError::WouldBlock) => {
                    return Err(HarnessError::OutputBusy {
                        path: target.display().to_string(),
                    })
                }
                Err(fs::TryLockError::Error(e)) => return Err(io_error(&path, e)),
            }
            if same_file(&file, &path) {
                return Ok(Self { file, path });
            }
        }
    }

    fn path(&self) -> &Path {
        &self.path
    }

    fn release(self) {
        drop(self);
    }
}

impl Drop for FolderLock {
    fn drop(&mut self) {
        // Removed while still locked, so that a process waiting on this inode
        // sees it is stale; the lock itself goes with the file handle.
        if cfg!(unix) {
            let _ = fs::remove_file(&self.path);
        }
        let _ = self.file.unlock();
    }
}

#[cfg(unix)]
fn same_file(file: &File, path: &Path) -> bool {
    use std::os::unix::fs::MetadataExt;
    match (file.metadata(), fs::metadata(path)) {
        (Ok(a), Ok(b)) => a.dev() == b.dev() && a.ino() == b.ino(),
        _ => false,
    }
}

#[cfg(not(unix))]
fn same_file(_file: &File, _path: &Path) -> bool {
    // Lock files are never removed off unix, so the path cannot change.
    true
}

/// Staging folders (and their lock files) of this process, removed by the
/// interrupt handler.
static ACTIVE: Mutex<Vec<(PathBuf, PathBuf)>> = Mutex::new(Vec::new());

fn register_staging(staging: &Path, lock: &Path) {
    if let Ok(mut active) = ACTIVE.lock() {
        active.push((staging.to_path_buf(), lock.to_path_buf()));
    }
}

fn unregister_staging(staging: &Path) {
    if let Ok(mut active) = ACTIVE.lock() {
        active.retain(|(s, _)| s != staging);
    }
}

fn is_registered(path: &Path) -> bool {
    ACTIVE
        .lock()
        .map(|active| active.iter().any(|(s, _)| s == path))
        .unwrap_or(false)
}

/// Removes the staging folders of this process now (they are incomplete).
/// The interrupt handler calls it; a program with its own signal handling
/// can call it before it exits.
pub fn remove_active_staging() {
    remove_active_staging_below(Path::new(""));
}

/// [`remove_active_staging`] for the staging folders below `root` only (all
/// of them for an empty `root`); tests use it so as not to touch the folders
/// of tests running beside them.
fn remove_active_staging_below(root: &Path) {
    let below = match ACTIVE.lock() {
        Ok(mut active) => {
            let (below, others) = std::mem::take(&mut *active)
                .into_iter()
                .partition(|(staging, _): &(PathBuf, PathBuf)| staging.starts_with(root));
            *active = others;
            below
        }
        Err(_) => return,
    };
    for (staging, lock) in below {
        let _ = fs::remove_dir_all(&staging);
        let _ = fs::remove_file(&lock);
    }
}

/// Installs handlers for SIGINT, SIGTERM and SIGHUP that remove this
/// process's staging folders and then end the process as the signal would
/// have. Call it once, from a binary (a library should not take over its
/// host's signals); later calls do nothing. A no-op off unix.
///
/// # Errors
/// [`HarnessError::Output`] if the handlers cannot be installed.
pub fn install_interrupt_cleanup() -> Result<()> {
    static INSTALLED: std::sync::Once = std::sync::Once::new();
    let mut result = Ok(());
    INSTALLED.call_once(|| result = signals::install());
    result
}

#[cfg(unix)]
mod signals {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
    use signal_hook::iterator::Signals;

    use crate::error::{HarnessError, Result};

    pub(super) fn install() -> Result<()> {
        let mut signals =
            Signals::new([SIGINT, SIGTERM, SIGHUP]).map_err(|e| HarnessError::Output {
                path: "signal handlers".into(),
                source: e.into(),
            })?;
        std::thread::Builder::new()
            .name("loft-signals".into())
            .spawn(move || {
                if let Some(signal) = signals.forever().next() {
                    super::remove_active_staging();
                    // Ends the process with the signal's own status (128 + n).
                    let _ = signal_hook::low_level::emulate_default_handler(signal);
                    std::process::exit(128 + signal);
                }
            })
            .map_err(|e| HarnessError::Output {
                path: "signal handlers".into(),
                source: e.into(),
            })?;
        Ok(())
    }
}

#[cfg(not(unix))]
mod signals {
    pub(super) fn install() -> crate::error::Result<()> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn commit_replaces_a_loft_folder_and_abandon_leaves_nothing() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("out").join("exp");
        let folder = OutputFolder::begin(&target, Overwrite::LoftOnly).unwrap();
        folder.write("a.txt", "one").unwrap();
        folder.write("flights/b.csv", "two").unwrap();
        assert!(!target.exists(), "nothing visible before commit");
        assert_eq!(folder.commit().unwrap().1, Replaced::Nothing);
        assert_eq!(fs::read_to_string(target.join("a.txt")).unwrap(), "one");
        assert_eq!(names(&target), ["a.txt", "flights", MANIFEST_FILE]);

        let again = OutputFolder::begin(&target, Overwrite::LoftOnly).unwrap();
        again.write("c.txt", "three").unwrap();
        assert_eq!(again.commit().unwrap().1, Replaced::LoftOutput);
        assert!(!target.join("a.txt").exists());
        assert!(target.join("c.txt").exists());

        let abandoned = OutputFolder::begin(&target, Overwrite::LoftOnly).unwrap();
        abandoned.write("d.txt", "four").unwrap();
        drop(abandoned);
        assert!(target.join("c.txt").exists());
        assert_eq!(
            names(&dir.path().join("out")),
            ["exp"],
            "no staging, no lock"
        );
    }

    #[test]
    fn a_users_folder_is_refused_and_kept_unless_forced() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("d");
        fs::create_dir_all(target.join("sub")).unwrap();
        fs::write(target.join("thesis.txt"), "x").unwrap();
        fs::write(target.join("sub/data.csv"), "y").unwrap();
        let e = OutputFolder::begin(&target, Overwrite::LoftOnly).unwrap_err();
        assert!(matches!(e, HarnessError::OutputRefused { .. }), "{e}");
        assert!(e.to_string().contains("not a loft output folder"), "{e}");
        assert!(e.to_string().contains("--force"), "{e}");
        assert_eq!(fs::read_to_string(target.join("thesis.txt")).unwrap(), "x");
        assert_eq!(
            fs::read_to_string(target.join("sub/data.csv")).unwrap(),
            "y"
        );
        assert_eq!(names(dir.path()), ["d"]);

        let forced = OutputFolder::begin(&target, Overwrite::Force).unwrap();
        forced.write("r.txt", "r").unwrap();
        assert_eq!(forced.commit().unwrap().1, Replaced::Forced);
        assert_eq!(names(&target), [MANIFEST_FILE, "r.txt"]);
    }

    #[test]
    fn a_loft_folder_with_a_users_file_added_or_changed_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("exp");
        let folder = OutputFolder::begin(&target, Overwrite::LoftOnly).unwrap();
        folder.write("summary.md", "loft").unwrap();
        folder.commit().unwrap();

        fs::write(target.join("notes.txt"), "mine").unwrap();
        let e = OutputFolder::begin(&target, Overwrite::LoftOnly).unwrap_err();
        assert!(e.to_string().contains("notes.txt"), "{e}");
        fs::remove_file(target.join("notes.txt")).unwrap();

        fs::write(target.join("summary.md"), "loft, and my comments").unwrap();
        let e = OutputFolder::begin(&target, Overwrite::LoftOnly).unwrap_err();
        assert!(e.to_string().contains("`summary.md` was changed"), "{e}");
        assert!(target.join("summary.md").exists());
    }

    #[test]
    fn the_target_is_checked_again_at_commit() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("exp");
        let folder = OutputFolder::begin(&target, Overwrite::LoftOnly).unwrap();
        folder.write("a.txt", "one").unwrap();
        // The user creates the folder with their own file during the run.
        fs::create_dir(&target).unwrap();
        fs::write(target.join("mine.txt"), "precious").unwrap();
        let e = folder.commit().unwrap_err();
        assert!(matches!(e, HarnessError::OutputRefused { .. }), "{e}");
        assert_eq!(
            fs::read_to_string(target.join("mine.txt")).unwrap(),
            "precious"
        );
        assert_eq!(names(dir.path()), ["exp"], "staging removed, lock released");
    }

    #[test]
    fn an_empty_folder_is_used() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("empty");
        fs::create_dir(&target).unwrap();
        let folder = OutputFolder::begin(&target, Overwrite::LoftOnly).unwrap();
        folder.write("a.txt", "one").unwrap();
        assert_eq!(folder.commit().unwrap().1, Replaced::Nothing);
        assert!(target.join("a.txt").exists());
    }

    #[test]
    fn a_second_writer_of_the_same_folder_is_refused_while_the_first_runs() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("same");
        let first = OutputFolder::begin(&target, Overwrite::LoftOnly).unwrap();
        let e = OutputFolder::begin(&target, Overwrite::Force).unwrap_err();
        assert!(matches!(e, HarnessError::OutputBusy { .. }), "{e}");
        // Another spelling of the same folder is the same lock.
        let spelled = dir.path().join(".").join("same");
        assert!(OutputFolder::begin(&spelled, Overwrite::LoftOnly).is_err());
        first.write("a.txt", "one").unwrap();
        first.commit().unwrap();
        let next = OutputFolder::begin(&target, Overwrite::LoftOnly).unwrap();
        drop(next);
    }

    #[test]
    fn stale_staging_folders_of_dead_writers_are_removed() {
        let dir = tempfile::tempdir().unwrap();
        for stale in [".exp.partial-999999", ".other.partial-12", ".exp.old-5"] {
            fs::create_dir(dir.path().join(stale)).unwrap();
            fs::write(dir.path().join(stale).join("flight.csv"), "truncated").unwrap();
        }
        // Not staging folders: kept.
        fs::create_dir(dir.path().join(".cache")).unwrap();
        fs::create_dir(dir.path().join(".x.partial-abc")).unwrap();
        // A staging folder of a live writer (it holds the lock): kept.
        let live = OutputFolder::begin(&dir.path().join("live"), Overwrite::LoftOnly).unwrap();
        let folder = OutputFolder::begin(&dir.path().join("exp"), Overwrite::LoftOnly).unwrap();
        folder.commit().unwrap();
        let left = names(dir.path());
        assert!(left.contains(&".cache".to_string()), "{left:?}");
        assert!(left.contains(&".x.partial-abc".to_string()), "{left:?}");
        assert!(
            left.iter().any(|n| n.starts_with(".live.partial-")),
            "{left:?}"
        );
        assert!(
            !left
                .iter()
                .any(|n| n.starts_with(".exp.") || n.starts_with(".other.")),
            "{left:?}"
        );
        drop(live);
    }

    #[test]
    fn removing_active_staging_removes_this_process_folders() {
        let dir = tempfile::tempdir().unwrap();
        let folder = OutputFolder::begin(&dir.path().join("exp"), Overwrite::LoftOnly).unwrap();
        folder.write("flight.csv", "half").unwrap();
        remove_active_staging_below(dir.path());
        assert!(!folder.path().exists());
        drop(folder);
        assert!(names(dir.path()).is_empty());
    }

    #[test]
    fn a_file_in_the_way_is_refused_even_when_forced() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("exp");
        fs::write(&target, "x").unwrap();
        for overwrite in [Overwrite::LoftOnly, Overwrite::Force] {
            let e = OutputFolder::begin(&target, overwrite).unwrap_err();
            assert!(e.to_string().contains("a file of that name exists"), "{e}");
        }
        assert_eq!(fs::read_to_string(&target).unwrap(), "x");
        let below_a_file = target.join("sub");
        assert!(OutputFolder::begin(&below_a_file, Overwrite::Force).is_err());
    }

    #[cfg(unix)]
    #[test]
    fn a_symbolic_link_is_refused_unless_forced_and_its_target_survives() {
        let dir = tempfile::tempdir().unwrap();
        let real = dir.path().join("real");
        fs::create_dir(&real).unwrap();
        fs::write(real.join("keep.txt"), "k").unwrap();
        let link = dir.path().join("link");
        std::os::unix::fs::symlink(&real, &link).unwrap();
        assert!(OutputFolder::begin(&link, Overwrite::LoftOnly).is_err());
        let forced = OutputFolder::begin(&link, Overwrite::Force).unwrap();
        forced.commit().unwrap();
        assert!(link.is_dir() && !fs::symlink_metadata(&link).unwrap().is_symlink());
        assert_eq!(fs::read_to_string(real.join("keep.txt")).unwrap(), "k");
    }

    #[test]
    fn staged_names_are_recognised_exactly() {
        assert_eq!(staged_name(".exp.partial-12"), Some("exp"));
        assert_eq!(staged_name(".a.b.old-3"), Some("a.b"));
        assert_eq!(staged_name(".exp.partial-"), None);
        assert_eq!(staged_name(".exp.partial-1x"), None);
        assert_eq!(staged_name("exp.partial-1"), None);
        assert_eq!(staged_name("..partial-1"), None);
        assert_eq!(staged_name(".exp.lock"), None);
    }

    #[test]
    fn folder_names_from_files_and_flags_are_checked() {
        for good in ["paper", "zdt1-quick", "run 2", "été"] {
            check_folder_name("--name", good).unwrap();
        }
        for bad in [
            "",
            ".",
            "..",
            "../escape",
            "/abs/path",
            "a/b",
            "a\\b",
            ".hidden",
            "a\u{1b}b",
        ] {
            let e = check_folder_name("scenario field `name`", bad).unwrap_err();
            assert!(
                e.to_string().starts_with("invalid scenario field `name`"),
                "{e}"
            );
        }
        assert!(check_folder_name("--name", &"x".repeat(256)).is_err());
    }
}
