//! Every file the packager writes goes through here, one way:
//!
//! - into folders of its own under the output folder (`--out DIR`, or the default): each folder
//!   below it (fmu/, fmu3/scalars/, ssp/) is a directory, never a symbolic link, and is created
//!   here when missing;
//! - as a regular file of its own: what is at a name it writes, or reads back (an FMU it would
//!   replace), is inspected with `symlink_metadata` first and opened only if it is a regular
//!   file, without following a link or waiting on a FIFO; a link, FIFO, device, socket or
//!   directory in the way is refused, named, with the fix;
//! - through a temporary file in the same folder, `.<name>.<pid>-<nonce>.partial`, created with
//!   `create_new` (so never through a name that exists), synced, and renamed over the name: a run
//!   that fails or is killed leaves every earlier file whole, and two runs at once each see the
//!   old file or a new one, never part of one. A killed run's temporary files are removed by the
//!   next run that writes into the folder (that pattern only, regular files only, and only once
//!   the process named in them is gone).
//!
//! A set of files that a later run may no longer write (a loop's archives, one per parameter
//! set) is recorded in `.<set>.written` with each file's digest; a later run removes only what
//! that record lists, and only if it still holds those bytes: never a file by its name alone.

use sha2::{Digest, Sha256};
use std::fs::{File, Metadata, OpenOptions};
use std::hash::BuildHasher;
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// How every refusal of something in the way ends.
const FIX: &str = "remove it, or give another folder with --out DIR";

/// What `metadata` (of `path`, not followed) is, for a message.
fn kind(path: &Path, metadata: &Metadata) -> String {
    let t = metadata.file_type();
    if t.is_symlink() {
        return match std::fs::read_link(path) {
            Ok(target) => format!("a symbolic link (to {})", target.display()),
            Err(_) => "a symbolic link".into(),
        };
    }
    if t.is_dir() {
        return "a directory".into();
    }
    if t.is_file() {
        return "a regular file".into();
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return "a FIFO".into();
        }
        if t.is_char_device() || t.is_block_device() {
            return "a device".into();
        }
        if t.is_socket() {
            return "a socket".into();
        }
    }
    "neither a file nor a folder".into()
}

fn file_in_the_way(path: &Path, metadata: &Metadata) -> String {
    format!(
        "{} is {} where the packager writes a file of its own (it writes regular files only, never through a link \
         or into a FIFO or device): {FIX}",
        path.display(),
        kind(path, metadata)
    )
}

fn folder_in_the_way(path: &Path, metadata: &Metadata) -> String {
    format!(
        "{} is {} where the packager keeps a folder of its own (it writes only into directories under the output \
         folder, never through a link): {FIX}",
        path.display(),
        kind(path, metadata)
    )
}

/// `O_NOFOLLOW | O_NONBLOCK` of the target's <fcntl.h>: opening a link fails instead of following
/// it, and opening a FIFO returns at once instead of waiting for a writer. std names neither, and
/// a libc dependency would change the FMU library's bytes (its crate hash covers the package's
/// dependencies); the tests below check both flags where they run. 0 where not listed: the type
/// is then checked before and after the open only.
const NO_FOLLOW_NO_BLOCK: i32 = if cfg!(all(
    target_os = "linux",
    any(
        target_arch = "x86_64",
        target_arch = "x86",
        target_arch = "riscv64",
        target_arch = "s390x",
        target_arch = "loongarch64"
    )
)) {
    0o400000 | 0o4000
} else if cfg!(all(
    target_os = "linux",
    any(target_arch = "aarch64", target_arch = "arm", target_arch = "powerpc64", target_arch = "powerpc")
)) {
    0o100000 | 0o4000
} else if cfg!(any(
    target_os = "macos",
    target_os = "ios",
    target_os = "freebsd",
    target_os = "netbsd",
    target_os = "openbsd",
    target_os = "dragonfly"
)) {
    0x0100 | 0x0004
} else {
    0
};

fn read_only() -> OpenOptions {
    let mut options = OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    std::os::unix::fs::OpenOptionsExt::custom_flags(&mut options, NO_FOLLOW_NO_BLOCK);
    options
}

/// Whether `a` and `b` describe the same file (so that what was inspected is what is removed).
fn same_file(a: &Metadata, b: &Metadata) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        a.dev() == b.dev() && a.ino() == b.ino()
    }
    #[cfg(not(unix))]
    {
        a.len() == b.len() && a.modified().ok() == b.modified().ok()
    }
}

/// The output folder, checked: a directory (or a symbolic link to one, the user's to give), or a
/// path where one is created when the run first writes.
pub struct Out {
    root: PathBuf,
}

impl Out {
    pub fn new(root: PathBuf) -> Result<Out, String> {
        let shown = root.display();
        let refuse = |what: String| {
            Err(format!(
                "the output folder {shown} is {what}: give a folder with --out DIR (one that is missing is created)"
            ))
        };
        match std::fs::symlink_metadata(&root) {
            Ok(m) if m.is_dir() => {}
            Ok(m) if m.file_type().is_symlink() => {
                let target = std::fs::read_link(&root).map(|t| t.display().to_string()).unwrap_or_default();
                match std::fs::metadata(&root) {
                    Ok(t) if t.is_dir() => {}
                    Ok(t) => {
                        return refuse(format!(
                            "a symbolic link to {target}, which is {}, not a folder",
                            kind(&root, &t)
                        ))
                    }
                    Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                        return Err(format!(
                            "the output folder {shown} is a symbolic link to {target}, which does not exist: create \
                             {target}, or give another folder with --out DIR"
                        ))
                    }
                    Err(e) => return refuse(format!("a symbolic link to {target}, which cannot be read ({e})")),
                }
            }
            Ok(m) => return refuse(format!("{}, not a folder", kind(&root, &m))),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
            Err(e) => {
                let blocking = root.ancestors().skip(1).find_map(|a| {
                    let m = std::fs::metadata(a).ok()?;
                    (!m.is_dir()).then(|| format!("inside {}, which is {}", a.display(), kind(a, &m)))
                });
                return refuse(blocking.unwrap_or_else(|| format!("a path that cannot be used ({e})")));
            }
        }
        Ok(Out { root })
    }

    /// The folder `relative` (`fmu`, `fmu3/scalars`, `ssp`) as it is now, creating nothing: each
    /// part of it below the output folder is a directory, or missing.
    pub fn folder(&self, relative: &str) -> Result<Folder, String> {
        self.walk(relative, false)
    }

    /// The folder `relative`, made where it is missing (every part a directory of its own), with
    /// the leftovers of interrupted runs removed, and tried: a folder the packager may not write
    /// into fails the run here, before anything is built.
    pub fn make(&self, relative: &str) -> Result<Folder, String> {
        let folder = self.walk(relative, true)?;
        folder.remove_leftovers();
        drop(folder.temporary("probe")?);
        Ok(folder)
    }

    fn walk(&self, relative: &str, make: bool) -> Result<Folder, String> {
        let cannot = |path: &Path, e: std::io::Error| {
            format!("cannot create the folder {}: {e}: give a folder you may write to with --out DIR", path.display())
        };
        let mut exists = self.root.is_dir();
        if make && !exists {
            std::fs::create_dir_all(&self.root).map_err(|e| cannot(&self.root, e))?;
            exists = true;
        }
        let mut path = self.root.clone();
        for part in relative.split('/').filter(|p| !p.is_empty()) {
            path.push(part);
            while exists {
                match std::fs::symlink_metadata(&path) {
                    Ok(m) if m.is_dir() => break,
                    Ok(m) => return Err(folder_in_the_way(&path, &m)),
                    Err(e) if e.kind() == std::io::ErrorKind::NotFound && !make => exists = false,
                    Err(e) if e.kind() == std::io::ErrorKind::NotFound => match std::fs::create_dir(&path) {
                        Ok(()) => break,
                        // Made by another run at the same moment: looked at again.
                        Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {}
                        Err(e) => return Err(cannot(&path, e)),
                    },
                    Err(e) => return Err(format!("cannot inspect {}: {e}", path.display())),
                }
            }
        }
        Ok(Folder { path, exists })
    }
}

/// A folder the packager writes into (from [`Out`]).
pub struct Folder {
    path: PathBuf,
    /// Whether it is there: a folder looked at by [`Out::folder`] may not be yet.
    exists: bool,
}

impl Folder {
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Refuses anything at `name` but a regular file, which the packager may replace.
    pub fn check(&self, name: &str) -> Result<(), String> {
        let path = self.path.join(name);
        match std::fs::symlink_metadata(&path) {
            Ok(m) if m.is_file() => Ok(()),
            Ok(m) => Err(file_in_the_way(&path, &m)),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound || !self.exists => Ok(()),
            Err(e) => Err(format!("cannot inspect {}: {e}", path.display())),
        }
    }

    /// The regular file at `name`, opened to be read (`None` when there is none); anything else
    /// there is refused as [`Folder::check`] refuses it, and never opened.
    pub fn open(&self, name: &str) -> Result<Option<File>, String> {
        if !self.exists {
            return Ok(None);
        }
        self.check(name)?;
        let path = self.path.join(name);
        let file = match read_only().open(&path) {
            Ok(file) => file,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(e) => return Err(format!("cannot open {}: {e}", path.display())),
        };
        // What was opened, which may not be what was inspected.
        let m = file.metadata().map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        if !m.is_file() {
            return Err(file_in_the_way(&path, &m));
        }
        Ok(Some(file))
    }

    /// A new temporary file for `name`, of this process and no other name.
    fn temporary(&self, name: &str) -> Result<Temporary, String> {
        static COUNT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
        // Within the 255 bytes a file name may have wherever `name` itself fits.
        let stem: String = name.chars().take(200).collect();
        let mut last = None;
        for _ in 0..16 {
            let count = COUNT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            let nonce = std::collections::hash_map::RandomState::new().hash_one(count);
            let path = self.path.join(format!(".{stem}.{}-{nonce:016x}.partial", std::process::id()));
            match OpenOptions::new().write(true).create_new(true).open(&path) {
                Ok(file) => return Ok(Temporary { path, file: Some(file), renamed: false }),
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => last = Some(e),
                Err(e) => {
                    return Err(format!(
                        "cannot write into the folder {}: {e}: give a folder you may write to with --out DIR",
                        self.path.display()
                    ))
                }
            }
        }
        Err(format!("cannot find a free temporary name in {}: {}", self.path.display(), last.unwrap()))
    }

    /// `bytes` as the file `name`, written to a temporary file of its own and synced, ready to
    /// take the name ([`Staged::commit`]); dropped uncommitted, it leaves nothing.
    pub fn stage(&self, name: &str, bytes: &[u8]) -> Result<Staged, String> {
        self.check(name)?;
        let mut temporary = self.temporary(name)?;
        let target = self.path.join(name);
        let file = temporary.file.take().expect("a new temporary file is open");
        if let Err(e) = (&file).write_all(bytes).and_then(|()| file.sync_all()) {
            return Err(format!(
                "cannot write {} (to become {}): {e}: {} is left as it was (free some space, or give another folder with --out DIR)",
                temporary.path.display(),
                target.display(),
                target.display()
            ));
        }
        Ok(Staged { temporary, target, name: name.to_string(), digest: Sha256::digest(bytes).into() })
    }

    /// Commits `staged`, the files of `set` this run writes here, then the record of them
    /// (`.<set>.written`), then removes each file the record of an earlier run names that this
    /// run did not write, if it is still a regular file holding the bytes recorded for it.
    /// Returns the paths written.
    pub fn replace_set(&self, set: &str, staged: Vec<Staged>) -> Result<Vec<PathBuf>, String> {
        let record = record_name(set);
        let earlier = self.recorded(&record);
        let mut text = String::from(RECORD_HEADER);
        for s in &staged {
            text.push_str(&format!("{} {}\n", hex(&s.digest), s.name));
        }
        let names: Vec<String> = staged.iter().map(|s| s.name.clone()).collect();
        let mut written = Vec::new();
        for s in staged {
            written.push(s.commit()?);
        }
        self.stage(&record, text.as_bytes())?.commit()?;
        for (name, digest) in earlier.iter().filter(|(name, _)| !names.contains(name)) {
            if self.remove_if_holds(name, digest) {
                println!(
                    "removed {} (an archive an earlier run wrote, which this one does not)",
                    self.path.join(name).display()
                );
            }
        }
        Ok(written)
    }

    /// The files the record `record` lists, with their digests; nothing if there is no record
    /// or it cannot be read. Only plain names of files in this folder count.
    fn recorded(&self, record: &str) -> Vec<(String, [u8; 32])> {
        let Ok(Some(file)) = self.open(record) else { return Vec::new() };
        let mut text = String::new();
        if std::io::Read::read_to_string(&mut std::io::Read::take(file, 1 << 20), &mut text).is_err() {
            return Vec::new();
        }
        text.lines()
            .filter_map(|line| {
                let (digest, name) = line.split_once(' ')?;
                let plain = Path::new(name).file_name().is_some_and(|n| n == name) && !name.starts_with('.');
                Some((name.to_string(), unhex(digest)?)).filter(|_| plain)
            })
            .collect()
    }

    /// Removes the regular file `name` if it holds exactly the bytes of `digest`.
    fn remove_if_holds(&self, name: &str, digest: &[u8; 32]) -> bool {
        let Ok(Some(mut file)) = self.open(name) else { return false };
        let mut hasher = Sha256::new();
        let (Ok(_), Ok(opened)) = (std::io::copy(&mut file, &mut hasher), file.metadata()) else { return false };
        let path = self.path.join(name);
        let holds = hasher.finalize().as_slice() == digest;
        holds
            && std::fs::symlink_metadata(&path).is_ok_and(|now| same_file(&now, &opened))
            && std::fs::remove_file(&path).is_ok()
    }

    /// Removes the temporary files of runs that were killed: this module's pattern, regular files
    /// only, of processes that are gone.
    fn remove_leftovers(&self) {
        let Ok(entries) = std::fs::read_dir(&self.path) else { return };
        for entry in entries.flatten() {
            let name = entry.file_name();
            let Some(pid) = name.to_str().and_then(temporary_pid) else { continue };
            let path = entry.path();
            let Ok(m) = std::fs::symlink_metadata(&path) else { continue };
            if m.is_file() && pid != std::process::id() && gone(pid, &m) {
                match std::fs::remove_file(&path) {
                    Ok(()) => println!("removed {} (left by an interrupted run)", path.display()),
                    Err(e) => eprintln!("package: cannot remove {} (left by an interrupted run): {e}", path.display()),
                }
            }
        }
    }
}

/// The process id in a name of the temporary pattern `.<name>.<pid>-<16 hex digits>.partial`.
fn temporary_pid(file: &str) -> Option<u32> {
    let inner = file.strip_prefix('.')?.strip_suffix(".partial")?;
    let (name, tag) = inner.rsplit_once('.')?;
    let (pid, nonce) = tag.split_once('-')?;
    let digits = |s: &str, radix| !s.is_empty() && s.chars().all(|c| c.is_digit(radix));
    (!name.is_empty() && nonce.len() == 16 && digits(nonce, 16) && digits(pid, 10)).then(|| pid.parse().ok())?
}

/// Whether the process `pid`, which wrote a temporary file last changed as `m` says, is gone:
/// where /proc lists processes, it is not there; elsewhere, the file is a day old.
fn gone(pid: u32, m: &Metadata) -> bool {
    if Path::new("/proc/self").exists() {
        return !Path::new(&format!("/proc/{pid}")).exists();
    }
    m.modified().ok().and_then(|t| t.elapsed().ok()).is_some_and(|age| age.as_secs() > 24 * 3600)
}

const RECORD_HEADER: &str =
    "# The files the packager wrote last for this set, with their SHA-256. A later run removes \
                             those it no longer writes, and only while they hold these bytes.\n";

/// The record of the set of files `set` (see [`Folder::replace_set`]).
pub fn record_name(set: &str) -> String {
    format!(".{set}.written")
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

fn unhex(text: &str) -> Option<[u8; 32]> {
    let mut bytes = [0; 32];
    if text.len() != 64 {
        return None;
    }
    for (i, b) in bytes.iter_mut().enumerate() {
        *b = u8::from_str_radix(text.get(2 * i..2 * i + 2)?, 16).ok()?;
    }
    Some(bytes)
}

/// A temporary file of this run, removed when dropped unless it was renamed.
struct Temporary {
    path: PathBuf,
    file: Option<File>,
    renamed: bool,
}

impl Drop for Temporary {
    fn drop(&mut self) {
        drop(self.file.take());
        if !self.renamed {
            let _ = std::fs::remove_file(&self.path);
        }
    }
}

/// A file written to its temporary name, waiting to take its own ([`Staged::commit`]).
pub struct Staged {
    temporary: Temporary,
    target: PathBuf,
    name: String,
    digest: [u8; 32],
}

impl Staged {
    /// Renames the temporary file over the name, which still holds nothing but a regular file
    /// (the rename replaces the name itself, never what a link there points to). Returns the path.
    pub fn commit(mut self) -> Result<PathBuf, String> {
        match std::fs::symlink_metadata(&self.target) {
            Ok(m) if !m.is_file() => return Err(file_in_the_way(&self.target, &m)),
            _ => {}
        }
        std::fs::rename(&self.temporary.path, &self.target).map_err(|e| {
            format!(
                "cannot rename {} to {}: {e}: {} is left as it was",
                self.temporary.path.display(),
                self.target.display(),
                self.target.display()
            )
        })?;
        self.temporary.renamed = true;
        Ok(std::mem::take(&mut self.target))
    }
}

#[cfg(all(test, unix))]
mod tests {
    use super::*;
    use std::os::unix::fs::symlink;

    /// An empty folder of its own under the system's temporary directory.
    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("ftc_output_{}_{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    fn names(dir: &Path) -> Vec<String> {
        let mut names: Vec<String> =
            std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().into_string().unwrap()).collect();
        names.sort();
        names
    }

    fn mkfifo(path: &Path) {
        assert!(std::process::Command::new("mkfifo").arg(path).status().unwrap().success());
    }

    /// Runs `f` on a thread of its own and fails if it has not returned within 10 s.
    fn soon<T: Send + 'static>(f: impl FnOnce() -> T + Send + 'static) -> T {
        let (done, result) = std::sync::mpsc::channel();
        std::thread::spawn(move || done.send(f()));
        result.recv_timeout(std::time::Duration::from_secs(10)).expect("returns at once, without waiting")
    }

    #[test]
    fn the_open_neither_follows_a_link_nor_waits_for_a_fifo_writer() {
        assert_ne!(NO_FOLLOW_NO_BLOCK, 0, "the flags are known on the platforms the project builds on");
        let dir = scratch("flags");
        std::fs::write(dir.join("file"), b"bytes").unwrap();
        symlink(dir.join("file"), dir.join("link")).unwrap();
        assert!(read_only().open(dir.join("file")).is_ok());
        assert!(read_only().open(dir.join("link")).is_err(), "a link is not followed");
        mkfifo(&dir.join("fifo"));
        let fifo = dir.join("fifo");
        assert!(soon(move || read_only().open(fifo).is_ok()), "a FIFO opens without a writer");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_staged_file_takes_its_name_whole_or_leaves_the_earlier_one() {
        let dir = scratch("stage");
        let folder = Out::new(dir.clone()).unwrap().make("fmu").unwrap();
        let target = dir.join("fmu/A.fmu");
        std::fs::write(&target, b"earlier").unwrap();
        let staged = folder.stage("A.fmu", b"new").unwrap();
        assert_eq!(std::fs::read(&target).unwrap(), b"earlier", "the name holds the earlier file until the commit");
        assert_eq!(names(&dir.join("fmu")).len(), 2, "and the new one is in a temporary file beside it");
        assert_eq!(staged.commit().unwrap(), target);
        assert_eq!(std::fs::read(&target).unwrap(), b"new");
        assert_eq!(names(&dir.join("fmu")), ["A.fmu"], "no temporary file is left");
        drop(folder.stage("A.fmu", b"dropped").unwrap());
        assert_eq!(std::fs::read(&target).unwrap(), b"new", "a run that stops before the commit replaces nothing");
        assert_eq!(names(&dir.join("fmu")), ["A.fmu"]);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn anything_but_a_regular_file_at_a_name_is_refused_and_left_as_it_is() {
        let dir = scratch("in_the_way");
        let folder = Out::new(dir.clone()).unwrap().make("ssp").unwrap();
        let ssp = dir.join("ssp");
        symlink(dir.join("missing"), ssp.join("dangling.ssp")).unwrap();
        std::fs::write(dir.join("theirs"), b"the user's").unwrap();
        symlink(dir.join("theirs"), ssp.join("linked.ssp")).unwrap();
        std::fs::create_dir(ssp.join("folder.ssp")).unwrap();
        mkfifo(&ssp.join("fifo.ssp"));
        for (name, kind) in [
            ("dangling.ssp", "a symbolic link (to "),
            ("linked.ssp", "a symbolic link (to "),
            ("folder.ssp", "a directory"),
            ("fifo.ssp", "a FIFO"),
        ] {
            let path = ssp.join(name).display().to_string();
            for refusal in [
                folder.check(name).unwrap_err(),
                folder.stage(name, b"new").map(|_| ()).unwrap_err(),
                soon({
                    let folder = Folder { path: ssp.clone(), exists: true };
                    move || folder.open(name).map(|_| ()).unwrap_err()
                }),
            ] {
                assert!(refusal.starts_with(&format!("{path} is {kind}")) && refusal.contains(FIX), "{refusal}");
            }
        }
        assert!(!dir.join("missing").exists());
        assert_eq!(std::fs::read(dir.join("theirs")).unwrap(), b"the user's");
        assert_eq!(names(&ssp), ["dangling.ssp", "fifo.ssp", "folder.ssp", "linked.ssp"], "no temporary file is left");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn folders_are_made_part_by_part_and_a_link_or_file_on_the_way_is_refused() {
        let dir = scratch("folders");
        let out = Out::new(dir.join("out")).unwrap();
        let missing = out.folder("fmu3/scalars").unwrap();
        assert!(missing.check("A.fmu").is_ok() && missing.open("A.fmu").unwrap().is_none());
        assert!(!dir.join("out").exists(), "looking makes nothing");
        out.make("fmu3/scalars").unwrap();
        assert!(dir.join("out/fmu3/scalars").is_dir());
        std::fs::create_dir(dir.join("elsewhere")).unwrap();
        symlink(dir.join("elsewhere"), dir.join("out/fmu")).unwrap();
        std::fs::write(dir.join("out/ssp"), b"notes").unwrap();
        for (relative, at, kind) in [
            ("fmu", "fmu", "a symbolic link (to "),
            ("fmu/bench", "fmu", "a symbolic link"),
            ("ssp", "ssp", "a regular file"),
        ] {
            for refusal in [out.folder(relative).map(|_| ()).unwrap_err(), out.make(relative).map(|_| ()).unwrap_err()]
            {
                let path = dir.join("out").join(at).display().to_string();
                assert!(
                    refusal.starts_with(&format!("{path} is {kind}")) && refusal.contains("--out DIR"),
                    "{refusal}"
                );
            }
        }
        assert!(names(&dir.join("elsewhere")).is_empty(), "nothing is made through the link");
        // The output folder itself may be the user's link to a folder.
        symlink(dir.join("elsewhere"), dir.join("linked-out")).unwrap();
        Out::new(dir.join("linked-out")).unwrap().make("ssp").unwrap();
        assert!(dir.join("elsewhere/ssp").is_dir());
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn temporary_names_are_recognised_by_their_pattern_alone() {
        let dir = scratch("names");
        let folder = Out::new(dir.clone()).unwrap().make("fmu").unwrap();
        let temporary = folder.temporary("A.fmu").unwrap();
        let name = temporary.path.file_name().unwrap().to_str().unwrap().to_string();
        assert_eq!(temporary_pid(&name), Some(std::process::id()), "{name}");
        for other in [
            "A.fmu",
            ".A.fmu.partial",
            ".ArmLoop.ssp.partial",
            ".A.fmu.12-0123456789abcde.partial",
            ".A.fmu.12-0123456789abcdefg.partial",
            ".A.fmu.x12-0123456789abcdef.partial",
            "..12-0123456789abcdef.partial",
            ".A.fmu.12-0123456789abcdef.partial.bak",
        ] {
            assert_eq!(temporary_pid(other), None, "{other}");
        }
        assert_eq!(temporary_pid(".A.fmu.12-0123456789abcdef.partial"), Some(12));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn only_the_leftovers_of_processes_that_are_gone_are_removed() {
        let dir = scratch("leftovers");
        let fmu = dir.join("fmu");
        std::fs::create_dir(&fmu).unwrap();
        // 4194305 is above Linux's largest process id: no process has it.
        let gone = ".A.fmu.4194305-0123456789abcdef.partial";
        let running = format!(".A.fmu.{}-0123456789abcdef.partial", std::os::unix::process::parent_id());
        let ours = format!(".B.fmu.{}-0123456789abcdef.partial", std::process::id());
        for name in [gone, &running, &ours, ".notes.partial"] {
            std::fs::write(fmu.join(name), b"x").unwrap();
        }
        symlink(dir.join("target"), fmu.join(".C.fmu.4194305-0123456789abcdef.partial")).unwrap();
        Out::new(dir.clone()).unwrap().make("fmu").unwrap();
        let mut kept = vec![running, ours, ".C.fmu.4194305-0123456789abcdef.partial".into(), ".notes.partial".into()];
        kept.sort();
        assert_eq!(names(&fmu), kept);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_set_removes_only_the_files_its_record_shows_an_earlier_run_wrote() {
        let dir = scratch("sets");
        let ssp = Out::new(dir.clone()).unwrap().make("ssp").unwrap();
        let replace = |files: &[(&str, &[u8])]| {
            let staged = files.iter().map(|(name, bytes)| ssp.stage(name, bytes).unwrap()).collect();
            ssp.replace_set("L", staged).unwrap()
        };
        let written = replace(&[("L_a.ssp", b"a"), ("L_b.ssp", b"b"), ("L_c.ssp", b"c"), ("L.ssp", b"l")]);
        assert_eq!(written.len(), 4);
        assert_eq!(names(&dir.join("ssp")), [".L.written", "L.ssp", "L_a.ssp", "L_b.ssp", "L_c.ssp"]);
        // A file of the user's that begins alike, and one of the set the user changed since.
        std::fs::write(dir.join("ssp/L_mine.ssp"), b"mine").unwrap();
        std::fs::write(dir.join("ssp/L_c.ssp"), b"changed").unwrap();
        replace(&[("L_a.ssp", b"a2"), ("L.ssp", b"l2")]);
        assert_eq!(names(&dir.join("ssp")), [".L.written", "L.ssp", "L_a.ssp", "L_c.ssp", "L_mine.ssp"]);
        assert_eq!(std::fs::read(dir.join("ssp/L_a.ssp")).unwrap(), b"a2");
        // A record naming files outside the folder, or by a path, removes nothing.
        std::fs::write(dir.join("outside.ssp"), b"out").unwrap();
        let digest = hex(&Sha256::digest(b"out"));
        std::fs::write(dir.join("ssp/.L.written"), format!("{digest} ../outside.ssp\n{digest} /outside.ssp\n"))
            .unwrap();
        replace(&[("L.ssp", b"l3")]);
        assert_eq!(std::fs::read(dir.join("outside.ssp")).unwrap(), b"out");
        assert_eq!(names(&dir.join("ssp")), [".L.written", "L.ssp", "L_a.ssp", "L_c.ssp", "L_mine.ssp"]);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
