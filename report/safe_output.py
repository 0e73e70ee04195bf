"""The report folder, replaced whole or not at all (docs/outputs.md); standard library only.

The same rules as the C++ commands' output folders (outputs/staged_folder.hpp): every check that
can be made before the work is made first (the folder is ours or empty, writable, not immutable,
not a mount point, its parent a writable folder); the report is written into a staging folder
OUT.partial-PID beside OUT, in the same parent and so on the same filesystem, and swapped in with
one rename (renameat2 RENAME_EXCHANGE when OUT exists); the staging folder is removed on every exit
path (SIGINT, SIGTERM, SIGHUP included), and one left by a killed process is removed by the next
run once that process is provably dead (PID, start time, boot id, PID namespace).
"""

from __future__ import annotations

import ctypes
import errno
import fcntl
import os
import shutil
import signal
import struct
from pathlib import Path

STAGING_MARKER = ".coulomb2d-staging"  # the same marker as outputs/staged_folder.hpp

_FS_IOC_GETFLAGS = 0x80086601
_FS_IMMUTABLE_FL = 0x00000010
_FS_APPEND_FL = 0x00000020
_AT_FDCWD = -100
_RENAME_EXCHANGE = 2


class DestinationError(Exception):
    """The output folder cannot be written; the message names it and what is wrong."""


# ---- process identity (outputs/src/process_identity.cpp)


def _first_line(path: str) -> str:
    try:
        with open(path, encoding="ascii", errors="replace") as f:
            return f.readline().strip()
    except OSError:
        return ""


def _start_time(pid: int) -> int | None:
    try:
        with open(f"/proc/{pid}/stat", encoding="ascii", errors="replace") as f:
            text = f.read()
    except OSError:
        return None
    rest = text[text.rfind(")") + 1:].split()
    try:
        return int(rest[19])  # field 22 of the line, the 20th after COMM
    except (IndexError, ValueError):
        return None


def _identity() -> dict:
    try:
        ns = os.readlink("/proc/self/ns/pid")
    except OSError:
        ns = ""
    return {"pid": str(os.getpid()), "start": str(_start_time(os.getpid()) or 0),
            "boot": _first_line("/proc/sys/kernel/random/boot_id"), "ns": ns}


def _identity_text(ident: dict) -> str:
    return "".join(f"{k} {ident[k]}\n" for k in ("pid", "start", "boot", "ns"))


def _provably_dead(ident: dict) -> bool:
    me = _identity()
    if not me["boot"] or not ident.get("boot"):
        return False
    if ident["boot"] != me["boot"]:
        return True
    if not me["ns"] or ident.get("ns") != me["ns"]:
        return False
    try:
        pid, start = int(ident["pid"]), int(ident["start"])
    except (KeyError, ValueError):
        return False
    now = _start_time(pid)
    return now is None or now != start


# ---- checks


def _protected(path: Path) -> str:
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_NOFOLLOW)
    except OSError:
        return ""
    try:
        buf = fcntl.ioctl(fd, _FS_IOC_GETFLAGS, struct.pack("l", 0))
        flags = struct.unpack("l", buf)[0]
    except OSError:
        return ""
    finally:
        os.close(fd)
    if flags & _FS_IMMUTABLE_FL:
        return "immutable (chattr +i)"
    if flags & _FS_APPEND_FL:
        return "append-only (chattr +a)"
    return ""


def _not_writable(path: Path) -> str:
    f = _protected(path)
    if f:
        return f"is {f}"
    if os.access(path, os.W_OK | os.X_OK):
        return ""
    try:  # why: a read-only filesystem, or permissions
        if os.statvfs(path).f_flag & os.ST_RDONLY:
            return "is on a read-only filesystem"
    except OSError:
        pass
    return "is not writable (permission denied)"


def files_under(root: Path, skip: tuple[str, ...] = ()) -> list[str]:
    """Every file under root, relative POSIX paths, sorted (empty folders with a trailing '/')."""
    out = []
    for dirpath, dirnames, filenames in os.walk(root):
        rel = Path(dirpath).relative_to(root)
        for name in filenames:
            p = (rel / name).as_posix()
            if p not in skip and p != STAGING_MARKER:
                out.append(p)
        if not dirnames and not filenames and rel != Path("."):
            out.append(rel.as_posix() + "/")
    return sorted(out)


def resolve(out: Path) -> Path:
    """The absolute destination, symbolic links of its existing part resolved."""
    return Path(os.path.realpath(os.path.abspath(out)))


def check_destination(given: Path, marker: str) -> Path:
    """The resolved destination, or DestinationError saying why it cannot be replaced.

    `marker` is the file that marks a folder as an earlier report; its lines after the first
    list the files it wrote (an older marker without the list stands for every file in it)."""
    if str(given) == "":
        raise DestinationError("--out is empty: give the report folder")
    out = resolve(given)
    if out == Path(out.anchor) or out.name in ("", ".", ".."):
        raise DestinationError(f"--out {given}: names no folder inside a parent")
    parent = out.parent
    if not parent.exists():
        raise DestinationError(f"--out {given}: the parent folder {parent} does not exist")
    if not parent.is_dir():
        raise DestinationError(f"--out {given}: {parent} is not a folder")
    why = _not_writable(parent)
    if why:
        raise DestinationError(f"--out {given}: the parent folder {parent} {why}")
    if not os.path.lexists(out):
        return out
    if out.is_symlink() or not out.is_dir():
        raise DestinationError(f"--out {given}: exists and is not a folder")
    if os.stat(out).st_dev != os.stat(parent).st_dev:
        raise DestinationError(
            f"--out {given}: is a mount point (another filesystem than its parent {parent}), which "
            f"no rename can replace; give a folder inside it, e.g. {Path(given) / 'report'}")
    why = _not_writable(out)
    if why:
        raise DestinationError(f"--out {given} {why}")
    present = files_under(out, skip=(marker,))
    if present or (out / marker).exists():
        try:
            lines = (out / marker).read_text(encoding="utf-8", errors="replace").splitlines()
        except OSError:
            raise DestinationError(
                f"--out {given}: is not empty and was not written by make_report.py (no {marker} "
                f"in it); refusing to replace it: choose a new or empty folder") from None
        listed = set(lines[1:])
        if len(lines) > 1:  # a marker that lists its files: nothing else may be in the folder
            foreign = [f for f in present if f not in listed]
            if foreign:
                raise DestinationError(
                    f"--out {given}: holds {foreign[0]}, which make_report.py did not write (it is "
                    f"not in {marker}); refusing to replace the folder: move that file away or "
                    f"choose another folder")
        for dirpath, dirnames, filenames in os.walk(out):
            for d in dirnames:
                w = _not_writable(Path(dirpath) / d)
                if w:
                    raise DestinationError(f"--out {given}: its earlier report cannot be removed: "
                                           f"{Path(dirpath) / d} {w}")
            for f in filenames:
                p = _protected(Path(dirpath) / f)
                if p:
                    raise DestinationError(f"--out {given}: its earlier report cannot be removed: "
                                           f"{Path(dirpath) / f} is {p}")
    return out


def stale_staging_folders(out: Path) -> list[Path]:
    """Staging folders beside `out` whose process is provably dead."""
    prefix = out.name + ".partial-"
    stale = []
    try:
        entries = list(out.parent.iterdir())
    except OSError:
        return []
    for p in entries:
        if not p.name.startswith(prefix) or not p.name[len(prefix):].isdigit():
            continue
        if p.is_symlink() or not p.is_dir():
            continue
        try:
            text = (p / STAGING_MARKER).read_text(encoding="ascii", errors="replace")
        except OSError:
            continue
        ident = dict(line.split(" ", 1) for line in text.splitlines() if " " in line)
        if ident.get("pid") == p.name[len(prefix):] and _provably_dead(ident):
            stale.append(p)
    return stale


def _exchange(a: Path, b: Path) -> bool:
    """renameat2(a, b, RENAME_EXCHANGE); False when this system or filesystem cannot."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        fn = libc.renameat2
    except (OSError, AttributeError):
        return False
    fn.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint]
    if fn(_AT_FDCWD, os.fsencode(a), _AT_FDCWD, os.fsencode(b), _RENAME_EXCHANGE) == 0:
        return True
    e = ctypes.get_errno()
    if e in (errno.EINVAL, errno.ENOSYS):
        return False
    raise OSError(e, os.strerror(e), str(b))


class _Interrupted(BaseException):
    """Raised by the SIGTERM/SIGHUP handler so that every `finally` runs."""

    def __init__(self, sig: int):
        super().__init__(sig)
        self.sig = sig


class StagedFolder:
    """with StagedFolder(out, marker) as s: write into s.path, then s.commit()."""

    def __init__(self, out: Path, marker: str, writer: str = "make_report.py"):
        self.out, self.marker, self.writer = out, marker, writer
        self.path = out.parent / f"{out.name}.partial-{os.getpid()}"
        self.committed = False
        self._old_handlers: dict[int, object] = {}

    def __enter__(self) -> "StagedFolder":
        for p in stale_staging_folders(self.out):
            shutil.rmtree(p, ignore_errors=True)
        for sig in (signal.SIGTERM, signal.SIGHUP):
            old = signal.getsignal(sig)
            if old is signal.SIG_IGN:
                continue
            self._old_handlers[sig] = old
            signal.signal(sig, self._on_signal)
        try:
            os.mkdir(self.path)
            (self.path / STAGING_MARKER).write_text(_identity_text(_identity()), encoding="ascii")
        except OSError as e:
            self._cleanup()
            raise DestinationError(f"--out {self.out}: cannot create the staging folder "
                                   f"{self.path}: {e.strerror}") from None
        return self

    def _on_signal(self, sig, _frame):
        raise _Interrupted(sig)

    def _cleanup(self):
        if not self.committed:
            shutil.rmtree(self.path, ignore_errors=True)
        for sig, old in self._old_handlers.items():
            signal.signal(sig, old)
        self._old_handlers = {}

    def __exit__(self, exc_type, exc, tb):
        self._cleanup()
        if isinstance(exc, _Interrupted):  # end as the signal would have
            signal.signal(exc.sig, signal.SIG_DFL)
            os.kill(os.getpid(), exc.sig)
        return False

    def commit(self):
        """Writes the marker (listing every file), then swaps the staging folder in for OUT."""
        files = files_under(self.path, skip=(self.marker,))
        (self.path / self.marker).write_text(
            f"written by {self.writer}; safe to delete\n" + "".join(f + "\n" for f in files),
            encoding="utf-8", errors="surrogateescape")
        old = None
        try:
            os.rename(self.path, self.out)  # a new folder, or an empty one
        except OSError as e:
            if e.errno not in (errno.EEXIST, errno.ENOTEMPTY):
                raise
            check_destination(self.out, self.marker)  # still an earlier report (or empty)?
            if _exchange(self.path, self.out):
                old = self.path
            else:  # two renames: OUT briefly absent, never mixed
                old = self.out.parent / f"{self.out.name}.old-{os.getpid()}"
                os.rename(self.out, old)
                try:
                    os.rename(self.path, self.out)
                except OSError:
                    os.rename(old, self.out)
                    raise
        self.committed = True
        try:
            os.unlink(self.out / STAGING_MARKER)
        except OSError:
            pass
        if old is not None:
            shutil.rmtree(old)
