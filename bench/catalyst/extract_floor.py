# script-version: 2
# bench/catalyst: the least a VTP extract can cost in situ here. pipelines/catalyst/extract_vtp.py
# with its write_vtp replaced by writing a new file of the same size from bytes made beforehand:
# Catalyst's call, the channels built, the file system; no serialization, no VTK call.
import os

_here = os.path.dirname(os.path.abspath(__file__))
exec(open(os.path.join(_here, "..", "..", "pipelines", "catalyst", "extract_vtp.py")).read())
_real_write_vtp = write_vtp
_contents = {}  # bytes of the first extract of each channel


def write_vtp(path, data):  # noqa: F811
    channel = os.path.basename(path).split("_")[0]
    if channel not in _contents:
        _real_write_vtp(path, data)
        with open(path, "rb") as f:
            _contents[channel] = f.read()
        return
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
    try:
        os.write(fd, _contents[channel])
    finally:
        os.close(fd)
