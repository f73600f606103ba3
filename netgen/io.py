"""Crash-safe file writing: a reader never sees a half-written file, and a command writes only over
an output of its own kind, never over one of its inputs or a user's file."""

from __future__ import annotations

import os
import re
import shutil
import socket
import tempfile
from collections.abc import Callable, Collection, Iterable, Iterator
from contextlib import contextmanager, suppress
from dataclasses import dataclass
from pathlib import Path

from netgen.errors import InputError
from netgen.safe_read import load_json


def plain_permissions(path: Path, mode: int) -> None:
    """Give a mkstemp file (mode 0o666) or mkdtemp folder (0o777) the permissions a plain open() or
    mkdir() would: `mode` less the umask."""
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(path, mode & ~umask)


@contextmanager
def atomic_path(path: Path):
    """Yield a temporary path beside `path`; it replaces `path` only if the block succeeds."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    try:
        yield Path(tmp)
        plain_permissions(Path(tmp), 0o666)  # mkstemp makes 0600 files
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def atomic_write_text(path: Path, text: str) -> None:
    with atomic_path(path) as tmp:
        tmp.write_text(text)


@contextmanager
def output_dir(out_dir: Path) -> Iterator[Path]:
    """Yield out_dir, created if needed (InputError if it cannot be); what it created goes again if the block fails."""
    out_dir = Path(out_dir)
    if out_dir.exists() and not out_dir.is_dir():
        raise InputError(f"{out_dir}: exists and is not a folder")
    created = [d for d in [out_dir, *out_dir.parents] if not d.exists()]  # deepest first
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"{out_dir}: cannot create the folder ({exc.strerror})") from None
    try:
        yield out_dir
    except BaseException:
        for d in created:
            if d.is_dir() and not any(d.iterdir()):
                d.rmdir()
        raise


@dataclass(frozen=True)
class OutputKind:
    """A kind of output file: which names it may have and how one this project wrote is recognised."""

    what: str                         # in messages, e.g. "ONNX model of intent export"
    is_ours: Callable[[Path], bool]   # whether an existing file is one of ours, which may be replaced
    suffixes: Callable[[], Collection[str]] | None = None  # allowed lower-case suffixes ("" = none); None: any


def same_path(a: Path, b: Path) -> bool:
    """Whether two paths name the same file or folder, links followed (also where one does not exist yet)."""
    try:
        return os.path.samefile(a, b)
    except OSError:
        return os.path.realpath(a) == os.path.realpath(b)


def is_within(path: Path, folder: Path) -> bool:
    """Whether `path` is `folder` or lies below it, links followed."""
    path, folder = os.path.realpath(path), os.path.realpath(folder)
    return path == folder or path.startswith(folder.rstrip(os.sep) + os.sep)


def check_output_file(path: Path, kind: OutputKind, inputs: Iterable[Path | None] = (),
                      option: str = "--out") -> Path:
    """InputError unless `path` may be written: a name of the kind, not a folder, none of `inputs`, where
    nothing is or over a file of ours of the same kind, below a folder that exists or can be made."""
    path = Path(path)
    where = f"{option} {path}"
    if path.is_dir():
        raise InputError(f"{where}: is a folder, not a file")
    existing = next(p for p in (path.absolute().parent, *path.absolute().parents) if p.exists())
    if not existing.is_dir():
        raise InputError(f"{where}: {existing} is a file, not a folder")
    if not os.access(existing, os.W_OK | os.X_OK):
        raise InputError(f"{where}: cannot write in {existing}")
    if kind.suffixes is not None:
        allowed = kind.suffixes()
        if path.suffix.lower() not in allowed:
            named = ", ".join(sorted(s for s in allowed if s))
            raise InputError(f"{where}: a {kind.what} is not written as {path.suffix or 'a name without suffix'} "
                             f"(use {named})")
    for source in inputs:
        if source is not None and same_path(path, source):
            raise InputError(f"{where}: is one of the command's inputs ({source}); nothing written")
    if (path.exists() or path.is_symlink()) and not kind.is_ours(path):
        raise InputError(f"{where}: exists and is not a {kind.what}; nothing written (choose another {option})")
    return path


def check_output_folder(path: Path, is_ours: Callable[[Path], bool], what: str, inputs: Iterable[Path | None] = (),
                        option: str = "--out") -> bool:
    """holds_output (ours, empty or absent), and neither one of `inputs`, inside one, nor holding one."""
    path = Path(path)
    for source in inputs:
        if source is not None and (is_within(path, source) or is_within(source, path)):
            raise InputError(f"{option} {path}: overlaps the command's input {source}; nothing written "
                             f"(choose another {option})")
    return holds_output(path, is_ours, what)


def json_written_by(path: Path, generator: str, legacy: Callable[[dict], bool] | None = None) -> bool:
    """Whether `path` is a JSON object whose "generator" is `generator`, or (written before that marker)
    one that `legacy` recognises."""
    try:
        data = load_json(Path(path))  # bounded, UTF-8, nesting checked
    except InputError:
        return False
    if not isinstance(data, dict):
        return False
    return data.get("generator") == generator or legacy is not None and legacy(data)


def json_result(generator: str, legacy: Callable[[dict], bool] | None = None) -> OutputKind:
    """The kind of a command's JSON result: {"generator": generator, ...}, or what `legacy` recognises."""
    return OutputKind(f"JSON result of {generator}", lambda p: json_written_by(p, generator, legacy))


def has_keys(*keys: str) -> Callable[[dict], bool]:
    """A `legacy` test of json_result: the object holds every one of `keys`."""
    return lambda data: all(k in data for k in keys)


_FIGURE_MAGIC = {  # first bytes of each format matplotlib writes
    "png": (b"\x89PNG\r\n\x1a\n",), "pdf": (b"%PDF-",), "eps": (b"%!PS",), "ps": (b"%!PS",),
    "jpeg": (b"\xff\xd8\xff",), "jpg": (b"\xff\xd8\xff",), "tif": (b"II*\x00", b"MM\x00*"),
    "tiff": (b"II*\x00", b"MM\x00*"), "gif": (b"GIF8",), "svgz": (b"\x1f\x8b",), "pgf": (b"%% Creator: Matplotlib",),
}


def figure_suffixes() -> set[str]:
    """The image suffixes matplotlib can write here, and "" (a name without one is written as PNG); not
    raw and rgba, bare pixels without a header by which a rerun would know its own file."""
    from matplotlib.backend_bases import FigureCanvasBase

    return {"", *(f".{s}" for s in FigureCanvasBase.get_supported_filetypes() if s not in ("raw", "rgba"))}


def is_figure(path: Path) -> bool:
    """Whether a file starts as an image matplotlib writes (PNG, PDF, SVG, PostScript, JPEG, TIFF, ...)."""
    try:
        with open(path, "rb") as f:
            head = f.read(1024)
    except OSError:
        return False
    if any(head.startswith(m) for magics in _FIGURE_MAGIC.values() for m in magics):
        return True
    if head[:4] == b"RIFF" and head[8:12] == b"WEBP" or head[4:12] in (b"ftypavif", b"ftypavis"):
        return True
    return head.lstrip().startswith((b"<?xml", b"<svg")) and b"<svg" in head


FIGURE = OutputKind("figure (an image file)", is_figure, figure_suffixes)


def holds_output(path: Path, is_ours: Callable[[Path], bool], what: str) -> bool:
    """Whether `path` holds one of our outputs (`what`, e.g. "dataset"); InputError for anything else
    there but an empty folder, so that no command writes into (or replaces) what is not its own."""
    path = Path(path)
    if not path.exists():
        return False
    if not path.is_dir():
        raise InputError(f"{path}: exists and is not a folder")
    if is_ours(path):
        return True
    if any(path.iterdir()):
        raise InputError(f"{path}: not empty and holds no {what}; nothing written (choose another --out)")
    return False


@contextmanager
def replaced_folder(target: Path, owned: Collection[str]) -> Iterator[Path]:
    """Yield an empty hidden folder beside `target`; if the block succeeds it becomes `target`.

    Entries of the old target not named in `owned` are carried over into the new one; the old
    folder is deleted only after the swap. On any failure (or interrupt) the old target is as it
    was and the staging folder is gone. What a killed earlier run of it left is removed first
    (remove_stale_stages).
    """
    target = Path(target).resolve()  # a link is followed: the folder it names is replaced, not the link
    with output_dir(target.parent) as parent:
        remove_stale_stages(target)
        stage = Path(tempfile.mkdtemp(prefix=_stage_prefix(target, "new"), dir=parent))
        try:
            yield stage
            _swap(stage, target, owned)
        finally:
            shutil.rmtree(stage, ignore_errors=True)


def _host() -> str:
    return re.sub(r"[^A-Za-z0-9_.]", "_", socket.gethostname()) or "host"


def _stage_prefix(target: Path, role: str) -> str:
    """`.<target>.<role>-<host>-<pid>-`: whose staging (role new) or trash (role old) folder it is."""
    return f".{target.name}.{role}-{_host()}-{os.getpid()}-"


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:  # EPERM: alive, another user's
        return True
    return True


def remove_stale_stages(target: Path) -> list[Path]:
    """Remove the staging and trash folders of `target` that a killed replaced_folder left; returns them.

    Only folders of this target's name and pattern made on this host by a process that is gone are
    touched (a live concurrent run's are its own). A staging folder is removed where its run was killed
    before the swap (no trash folder of that run): it holds nothing but the unfinished new output. A
    trash folder is removed where the target is there: it holds the old output a finished swap replaced.
    Where both are left (killed within the swap's few renames), the staging folder may hold entries
    carried over from the old target: both are left as they are.
    """
    target = Path(target)
    pattern = re.compile(rf"\.{re.escape(target.name)}\.(new|old)-{re.escape(_host())}-(\d+)-[^/]+")
    stale: list[tuple[str, int, Path]] = []
    with suppress(OSError):
        for entry in sorted(target.parent.iterdir()):
            m = pattern.fullmatch(entry.name)
            if m and entry.is_dir() and not entry.is_symlink() and not _alive(int(m.group(2))):
                stale.append((m.group(1), int(m.group(2)), entry))
    runs = {(role, pid) for role, pid, _ in stale}
    removed = []
    for role, pid, entry in stale:
        mid_swap = ("new" if role == "old" else "old", pid) in runs
        if mid_swap or role == "old" and not target.exists():
            continue
        shutil.rmtree(entry, ignore_errors=True)
        removed.append(entry)
    return removed


def _swap(stage: Path, target: Path, owned: Collection[str]) -> None:
    plain_permissions(stage, 0o777)  # mkdtemp folders are private; the output is not
    if not target.exists():
        os.replace(stage, target)
        return
    carried: list[str] = []
    trash = Path(tempfile.mkdtemp(prefix=_stage_prefix(target, "old"), dir=target.parent))
    try:
        for entry in sorted(target.iterdir()):
            if entry.name not in owned and not (stage / entry.name).exists():
                os.replace(entry, stage / entry.name)
                carried.append(entry.name)
        os.replace(target, trash)  # onto the empty trash folder: Linux renames a folder over an empty one
        try:
            os.replace(stage, target)
        except BaseException:
            os.replace(trash, target)
            raise
    except BaseException:
        for name in carried:
            os.replace(stage / name, target / name)
        with suppress(OSError):
            trash.rmdir()  # only while empty: it may hold the old output if putting that back failed
        raise
    shutil.rmtree(trash, ignore_errors=True)


@contextmanager
def writer_lock(lock_path: Path, what: str, output: Path | None = None) -> Iterator[None]:
    """Hold an exclusive flock on `lock_path` (created, holding our pid) for the block; InputError naming
    `output` (default: the lock's folder) if another process (`what`) holds it. The kernel drops the lock
    when its holder dies; a lock file left by a killed holder is locked again as if new."""
    import fcntl

    lock_path = Path(lock_path)
    while True:
        fd = os.open(lock_path, os.O_RDWR | os.O_CREAT, 0o666)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = os.pread(fd, 32, 0).decode(errors="replace").strip()
            os.close(fd)
            by = f" (process {holder})" if holder.isdigit() else ""
            raise InputError(f"{output or lock_path.parent}: another {what} is writing there now{by}; wait for it "
                             "to end or choose another --out") from None
        try:  # the holder before us may have removed the file after we opened it: lock the file that is there
            same = os.stat(lock_path).st_ino == os.fstat(fd).st_ino
        except FileNotFoundError:
            same = False
        if same:
            break
        os.close(fd)
    try:
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)
        yield
    finally:
        with suppress(FileNotFoundError):
            lock_path.unlink()  # before the unlock, so that no one locks a file about to go
        os.close(fd)
