"""An ``os`` module whose writes fail with ENOSPC, for the journal's and the recorder's
full-disk tests (``monkeypatch.setattr(module, "os", FullDisk())``)."""

import errno
import os


class FullDisk:
    """``os`` whose ``write`` fails with ENOSPC once ``room`` bytes are written."""

    def __init__(self, room: int = 0):
        self.room = room

    def __getattr__(self, name):
        return getattr(os, name)

    def write(self, fd, data):
        if self.room <= 0:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        n = os.write(fd, data[: self.room])
        self.room -= n
        return n
