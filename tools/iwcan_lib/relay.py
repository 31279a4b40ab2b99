# SPDX-License-Identifier: MIT
"""The boards' protocol (bridge/PROTOCOL.md) on a tty, without blocking: frames read as they come
and written as the tty drains. The gateway sits between iwbridge's pty (where it is the control
software) and a pty of its own (where it is the boards for the joystick firmware)."""
import errno
import os
import pty
import termios
import tty

import iwproto


class Link:
    def __init__(self, fd):
        self.fd = fd
        self.decoder = iwproto.Decoder()
        self.pending = bytearray()
        self.closed = False
        self.sent = 0

    def read(self):
        """The frames that came since the last call (none when nothing did); sets closed at EOF."""
        out = []
        while not self.closed:
            try:
                data = os.read(self.fd, 4096)
            except BlockingIOError:
                break
            except OSError as e:  # EIO: the other side of a pty closed
                if e.errno in (errno.EIO, errno.EBADF):
                    self.closed = True
                    break
                raise
            if not data:
                self.closed = True
                break
            out += self.decoder.feed(data)
        return out

    def send(self, message):
        self.pending += iwproto.encode(message)
        self.sent += 1
        self.flush()

    def flush(self):
        while self.pending and not self.closed:
            try:
                n = os.write(self.fd, self.pending)
            except BlockingIOError:
                return
            except OSError:
                self.closed = True
                return
            del self.pending[:n]


def raw(fd):
    tty.setraw(fd)
    attrs = termios.tcgetattr(fd)
    attrs[3] &= ~termios.ECHO
    termios.tcsetattr(fd, termios.TCSANOW, attrs)


def open_tty(path):
    fd = os.open(path, os.O_RDWR | os.O_NOCTTY | os.O_NONBLOCK)
    raw(fd)
    return Link(fd)


def new_pty(link_path):
    """A pty whose slave is reachable at link_path (a symlink); the master's Link and the slave fd
    (kept open so the master does not see a hang-up before the firmware opens it)."""
    master, slave = pty.openpty()
    raw(slave)
    os.set_blocking(master, False)
    if os.path.lexists(link_path):
        os.unlink(link_path)
    os.symlink(os.ttyname(slave), link_path)
    return Link(master), slave
