"""Output files that are checked before any work starts and never left half written.

Every command that writes files (`simulate --report/--html/--plots`, `ground --graph`,
`train --out`, `evaluate --out`) checks each output path first with `check_output_file` or
`check_output_dir` (the folder exists, it is a folder, a file can be created in it, the path is not
a directory and not one of the inputs), so a bad path costs nothing. Files are then written to a
temporary file in the same folder and renamed into place (`os.replace`, atomic on POSIX), so a
failed run or a full disk leaves an existing output as it was, byte for byte. `StagedOutputs` holds
the several outputs of one run back until all of them are written; `replace_directory` replaces a
whole directory (a trained model) or nothing.

All problems found before the work are raised as `OutputError` (a ValueError) with one line naming
the path. A write that fails later (a full disk: a stream's `write` names no file) is re-raised as an
OSError whose `filename` is the output it stopped, so the command's message can name it.
"""

from __future__ import annotations

import contextlib
import errno
import os
import shutil
import stat
import tempfile
from collections.abc import Callable, Iterable
from pathlib import Path


class OutputError(ValueError):
    """An output path that cannot be written; the message names the flag and the path."""


def _default_mode(directory: bool = False) -> int:
    """The permission bits a new file (or directory) gets under the current umask."""
    umask = os.umask(0)
    os.umask(umask)
    return (0o777 if directory else 0o666) & ~umask


def _same_file(a: Path, b: Path) -> bool:
    try:
        return a.exists() and b.exists() and os.path.samefile(a, b)
    except OSError:
        return False


def _probe_folder(folder: Path, label: str) -> None:
    """Creates and removes a temporary file in `folder` (os.access is no test: root passes it)."""
    try:
        descriptor, name = tempfile.mkstemp(dir=folder, prefix=".dgg-drake-probe.", suffix=".tmp")
    except OSError as error:
        raise OutputError(f"{label}: cannot write in the folder {folder}: {error.strerror}") from None
    os.close(descriptor)
    os.unlink(name)


def check_output_file(path: str | Path, flag: str, inputs: Iterable[str | Path] = ()) -> Path:
    """Checks that `path` can be written as a file, before any work is done.

    Args:
        path: The output file.
        flag: The option that named it (for the message), e.g. "--report".
        inputs: Input files of the same command; the output may not be one of them.

    Returns:
        The path as a Path.

    Raises:
        OutputError: one line naming the flag, the path and the problem.
    """
    text = str(path)
    label = f"{flag} {text}"
    if not text.strip():
        raise OutputError(f"{flag}: the file name is empty")
    path = Path(path)
    if path.is_dir():
        raise OutputError(f"{label}: is a directory; give a file name")
    if path.exists() and not path.is_file():
        raise OutputError(f"{label}: exists and is not a regular file")
    parent = path.resolve().parent
    if not parent.exists():
        raise OutputError(f"{label}: the folder {parent} does not exist")
    if not parent.is_dir():
        raise OutputError(f"{label}: {parent} is not a folder")
    for source in inputs:
        if _same_file(path, Path(source)) or path.resolve() == Path(source).resolve():
            raise OutputError(f"{label}: is an input of this command; writing it would destroy the input")
    _probe_folder(parent, label)
    return path


def check_output_dir(path: str | Path, flag: str, inputs: Iterable[str | Path] = ()) -> Path:
    """Checks that `path` is a folder that can be written, or can be created; see check_output_file."""
    text = str(path)
    label = f"{flag} {text}"
    if not text.strip():
        raise OutputError(f"{flag}: the folder name is empty")
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise OutputError(f"{label}: exists and is not a folder")
    for source in inputs:
        if _same_file(path, Path(source)):
            raise OutputError(f"{label}: is an input of this command; writing it would destroy the input")
    if path.is_dir():
        _probe_folder(path, label)
        return path
    parent = path.resolve().parent
    if not parent.exists():
        raise OutputError(f"{label}: the folder {parent} does not exist")
    if not parent.is_dir():
        raise OutputError(f"{label}: {parent} is not a folder")
    _probe_folder(parent, label)
    return path


WRITE_ERRORS = frozenset({errno.ENOSPC, errno.EDQUOT, errno.EFBIG, errno.EIO, errno.EROFS})
"""The errors of writing to a file (a full disk, a quota, a file too large, a failing or read-only
device): a stream's `write` raises them without the file's name, which these helpers add back."""


def _raise_naming(error: BaseException, path: Path | None) -> None:
    """Raises `error` again with `path` as its file name if it is a write error that names no file
    (so the command's one-line message can say which output failed); returns otherwise."""
    if path is not None and isinstance(error, OSError) and error.filename is None and error.errno in WRITE_ERRORS:
        raise OSError(error.errno, error.strerror, str(path)) from error


def _temporary_sibling(path: Path) -> Path:
    """A new empty file beside `path` whose name keeps `path`'s suffix (writers pick formats by it)."""
    descriptor, name = tempfile.mkstemp(dir=path.resolve().parent, prefix=f".{path.stem}.", suffix=f".tmp{path.suffix}")
    os.close(descriptor)
    return Path(name)


def _move_into_place(temporary: Path, path: Path) -> None:
    mode = stat.S_IMODE(path.stat().st_mode) if path.is_file() else _default_mode()
    os.chmod(temporary, mode)
    os.replace(temporary, path)


@contextlib.contextmanager
def atomic_path(path: str | Path):
    """Yields a temporary path beside `path`; on success it replaces `path`, on error it is removed.

    The temporary file keeps `path`'s suffix, so `fig.savefig(tmp)` picks the right format.
    """
    path = Path(path)
    temporary = _temporary_sibling(path)
    try:
        yield temporary
        _move_into_place(temporary, path)
    except BaseException as error:
        temporary.unlink(missing_ok=True)
        _raise_naming(error, path)
        raise


def write_text_atomic(path: str | Path, text: str) -> None:
    """Writes `text` (UTF-8) to `path` through a temporary file in the same folder."""
    with atomic_path(path) as temporary:
        with open(temporary, "w", encoding="utf-8") as stream:
            stream.write(text)
            stream.flush()
            os.fsync(stream.fileno())


class StagedOutputs:
    """The outputs of one run, written to temporary places and moved into place together.

    Use as a context manager: `file(path)` and `directory(path)` return where to write instead;
    when the block ends normally every output is moved into place, when it raises every temporary
    is removed and no existing output is touched.
    """

    def __init__(self):
        self._files: list[tuple[Path, Path]] = []  # (final, temporary)
        self._directories: list[tuple[Path, Path]] = []

    def file(self, path: str | Path) -> Path:
        """Where to write the output file `path` (a temporary file in the same folder)."""
        path = Path(path)
        temporary = _temporary_sibling(path)
        self._files.append((path, temporary))
        return temporary

    def directory(self, path: str | Path) -> Path:
        """Where to write the files that go into the folder `path` (a temporary folder beside it)."""
        path = Path(path)
        temporary = Path(tempfile.mkdtemp(dir=path.resolve().parent, prefix=f".{path.name}.", suffix=".tmp"))
        self._directories.append((path, temporary))
        return temporary

    def commit(self) -> None:
        for path, temporary in self._files:
            _move_into_place(temporary, path)
        for path, temporary in self._directories:
            path.mkdir(exist_ok=True)
            for child in sorted(temporary.iterdir()):
                _move_into_place(child, path / child.name)
            temporary.rmdir()
        self._files, self._directories = [], []

    def discard(self) -> None:
        for _, temporary in self._files:
            temporary.unlink(missing_ok=True)
        for _, temporary in self._directories:
            shutil.rmtree(temporary, ignore_errors=True)
        self._files, self._directories = [], []

    def __enter__(self) -> StagedOutputs:
        return self

    def _last_written(self) -> Path | None:
        """The output whose temporary was written last (the one a full disk stopped), if any."""
        written = []
        for path, temporary in self._files:
            if temporary.exists():
                written.append((temporary.stat().st_mtime_ns, path))
        for path, temporary in self._directories:
            times = [p.stat().st_mtime_ns for p in (temporary, *temporary.iterdir())] if temporary.exists() else []
            written += [(max(times), path)] if times else []
        return max(written, key=lambda pair: pair[0])[1] if written else None

    def __exit__(self, kind, value, tb) -> None:
        if kind is None:
            try:
                self.commit()
            finally:
                self.discard()
            return
        last = self._last_written() if isinstance(value, OSError) else None
        self.discard()
        _raise_naming(value, last)


def replace_directory(path: str | Path, fill: Callable[[Path], None]) -> None:
    """Replaces the directory `path` whole, or not at all.

    `fill(folder)` writes the new contents into a temporary folder beside `path`; only when it
    returns is the old directory renamed aside, the new one renamed into place and the old one
    removed. If `fill` raises, `path` is untouched. (Two renames: were the process killed between
    them, the old directory would be left beside the new place, named `.NAME.*.old`.)
    """
    path = Path(path)
    parent = path.resolve().parent
    staging = Path(tempfile.mkdtemp(dir=parent, prefix=f".{path.name}.", suffix=".tmp"))
    try:
        try:
            fill(staging)
        except OSError as error:
            _raise_naming(error, path)
            raise
        os.chmod(staging, _default_mode(directory=True))
        if path.exists():
            old = Path(tempfile.mkdtemp(dir=parent, prefix=f".{path.name}.", suffix=".old"))
            os.rename(path, old / path.name)
            try:
                os.rename(staging, path)
            except OSError:
                os.rename(old / path.name, path)
                raise
            shutil.rmtree(old)
        else:
            os.rename(staging, path)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
