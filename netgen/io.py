"""Crash-safe file writing: a reader never sees a half-written file."""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Callable, Collection, Iterator
from contextlib import contextmanager, suppress
from pathlib import Path

from netgen.errors import InputError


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
    was and the staging folder is gone.
    """
    target = Path(target).resolve()  # a link is followed: the folder it names is replaced, not the link
    with output_dir(target.parent) as parent:
        stage = Path(tempfile.mkdtemp(prefix=f".{target.name}.new-", dir=parent))
        try:
            yield stage
            _swap(stage, target, owned)
        finally:
            shutil.rmtree(stage, ignore_errors=True)


def _swap(stage: Path, target: Path, owned: Collection[str]) -> None:
    plain_permissions(stage, 0o777)  # mkdtemp folders are private; the output is not
    if not target.exists():
        os.replace(stage, target)
        return
    carried: list[str] = []
    trash = Path(tempfile.mkdtemp(prefix=f".{target.name}.old-", dir=target.parent))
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
