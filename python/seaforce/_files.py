"""Reading a data file (a trace, a sweep table) as text without hanging or running out of memory
on the wrong path, the Python twin of read_csv_data_file() in include/seaforce/config/
config_file.hpp: only a regular file is read (a FIFO is opened without blocking and refused by
its kind, /dev/zero is refused as a device), one larger than the memory the process can get is
refused with both sizes, and a binary file or text that is not UTF-8 is refused with the offset
of the first bad byte. Every refusal is a ValueError naming the file. Pure Python, so that
plot.py, run as a script, can use it.
"""

from __future__ import annotations

import os
import stat
from typing import Optional

_KINDS = [(stat.S_ISDIR, "a directory"), (stat.S_ISFIFO, "a FIFO (named pipe)"),
          (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
          (stat.S_ISSOCK, "a socket")]


def _kind(mode: int) -> str:
    for test, name in _KINDS:
        if test(mode):
            return name
    return "not a regular file"


def _size_text(size: int) -> str:
    for unit, shift in (("GiB", 30), ("MiB", 20), ("KiB", 10)):
        if size >= 1 << shift:
            return f"{size >> shift} {unit}"
    return f"{size} bytes"


def available_memory_bytes() -> Optional[int]:
    """MemAvailable, no more than what the address-space limit (``ulimit -v``) leaves beside what
    the process maps already; None when neither can be read."""
    available = None
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    available = int(line.split()[1]) * 1024
    except OSError:
        pass
    try:
        import resource  # noqa: PLC0415  (POSIX only)
        limit = resource.getrlimit(resource.RLIMIT_AS)[0]
        if limit != resource.RLIM_INFINITY:
            with open("/proc/self/statm") as f:
                mapped = int(f.read().split()[0]) * os.sysconf("SC_PAGE_SIZE")
            headroom = max(limit - mapped, 0)
            available = headroom if available is None else min(available, headroom)
    except (OSError, ValueError, ImportError):
        pass
    return available


def _fail(path: str, what: str, why: str):
    raise ValueError(f"{path}: cannot read {what}: {why}")


def open_regular(path: str, what: str):
    """The file opened for binary reading, refused (ValueError "<path>: cannot read <what>:
    <why>") when it cannot be opened, is not a regular file or is larger than the memory
    available."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    except OSError as error:
        _fail(path, what, error.strerror)
    f = os.fdopen(fd, "rb")
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            _fail(path, what, f"it is {_kind(info.st_mode)}, not a regular file")
        available = available_memory_bytes()
        if available is not None and info.st_size > available:
            _fail(path, what, f"it is {_size_text(info.st_size)}, more than the "
                  f"{_size_text(available)} of memory available")
    except BaseException:
        f.close()
        raise
    return f


def decode_text(data: bytes, path: str, what: str) -> str:
    """data decoded as UTF-8 text; a NUL byte or a byte that is not UTF-8 is refused with its
    offset (a binary file, or text in another encoding)."""
    nul = data.find(b"\0")
    if nul >= 0:
        _fail(path, what, f"a NUL byte at offset {nul}: this is a binary file, not CSV text")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as error:
        _fail(path, what, f"the byte 0x{data[error.start]:02x} at offset {error.start} is not "
              "UTF-8: a binary file, or text in another encoding")


def read_text(path: str, what: str) -> str:
    """The whole of a regular file as UTF-8 text (open_regular(), decode_text())."""
    with open_regular(path, what) as f:
        return decode_text(f.read(), path, what)
