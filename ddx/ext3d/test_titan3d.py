#!/usr/bin/env python3
"""TITAN-3D protocol test: starts Xtitan on a free display and talks raw X11
to it in both byte orders (a little-endian and a byte-swapped client), to
check every request's reply layout, the BadLength / BadValue / BadRequest
errors for malformed requests, and that the server keeps serving afterwards.

usage: test_titan3d.py path/to/Xtitan
"""
import os
import socket
import struct
import subprocess
import sys
import time

X_REPLY, X_ERROR = 1, 0
BAD_REQUEST, BAD_VALUE, BAD_LENGTH = 1, 2, 16
STAT_COUNT, OP_COUNT, PCE_COUNT, IPES, IOPS = 10, 20, 18, 20, 4

failures = []


def check(cond, what):
    print(("PASS " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


class Conn:
    def __init__(self, display, order):
        self.e = '<' if order == 'l' else '>'
        self.s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        self.s.connect('/tmp/.X11-unix/X%d' % display)
        self.s.settimeout(10)
        self.s.sendall(order.encode() + b'\0' +
                       struct.pack(self.e + 'HHHHxx', 11, 0, 0, 0))
        head = self.recv(8)
        if head[0] != 1:
            raise RuntimeError('connection refused: %r' % head)
        extra = struct.unpack(self.e + 'H', head[6:8])[0]
        self.setup = self.recv(extra * 4)
        self.seq = 0

    def recv(self, n):
        b = b''
        while len(b) < n:
            chunk = self.s.recv(n - len(b))
            if not chunk:
                raise RuntimeError('server closed the connection')
            b += chunk
        return b

    def request(self, major, minor, body, length=None):
        """Sends one request; length in 4-byte units overrides the true one."""
        words = (4 + len(body) + 3) // 4
        data = struct.pack(self.e + 'BBH', major, minor,
                           words if length is None else length) + body
        data += b'\0' * (words * 4 - len(data))
        self.seq += 1
        self.s.sendall(data)

    def reply(self):
        """(kind, header bytes, extra data) of the next reply or error."""
        head = self.recv(32)
        if head[0] == X_ERROR:
            return 'error', head, b''
        if head[0] != X_REPLY:
            raise RuntimeError('unexpected event %d' % head[0])
        n = struct.unpack(self.e + 'I', head[4:8])[0]
        return 'reply', head, self.recv(n * 4)

    def u16(self, b, off):
        return struct.unpack(self.e + 'H', b[off:off + 2])[0]

    def u32(self, b, off):
        return struct.unpack(self.e + 'I', b[off:off + 4])[0]

    def query_extension(self, name):
        nb = name.encode()
        self.request(98, 0, struct.pack(self.e + 'Hxx', len(nb)) + nb)
        kind, head, _ = self.reply()
        return head[8], head[9]  # present, major opcode

    def sync(self):
        self.request(43, 0, b'')  # GetInputFocus
        return self.reply()


def stats(c, major):
    c.request(major, 1, struct.pack(c.e + 'Hxx', 0))
    kind, head, data = c.reply()
    n = c.u32(head, 4) // 2
    return kind, head, data, [(c.u32(data, 8 * k) << 32) |
                              c.u32(data, 8 * k + 4) for k in range(n)]


def wait_refreshes(c, major, count):
    """The monitor shows the last refreshed frame: wait for count more."""
    start = stats(c, major)[3][6]
    for _ in range(400):
        if stats(c, major)[3][6] >= start + count:
            return True
        time.sleep(0.005)
    return False


def run_client(display, order, fresh):
    c = Conn(display, order)
    tag = 'byte-swapped' if (order == 'B') == (sys.byteorder == 'little') \
        else 'native'
    tag += ' (%s)' % order
    present, major = c.query_extension('TITAN-3D')
    check(present == 1, '%s: TITAN-3D listed' % tag)
    e = c.e

    c.request(major, 0, struct.pack(e + 'HH', 0, 1))
    kind, head, _ = c.reply()
    check(kind == 'reply' and c.u16(head, 8) == 0 and c.u16(head, 10) == 1,
          '%s: QueryVersion reply 0.1' % tag)

    kind, head, data, vals = stats(c, major)
    n = STAT_COUNT + OP_COUNT + PCE_COUNT + 2 * IPES + IOPS
    ok = kind == 'reply' and c.u32(head, 4) == 2 * n and \
        c.u16(head, 8) == STAT_COUNT and c.u16(head, 10) == OP_COUNT and \
        c.u16(head, 12) == PCE_COUNT and c.u16(head, 14) == IPES and \
        c.u16(head, 16) == IOPS and head[18] == 5 and head[19] == 4
    check(ok, '%s: GetStatistics layout (%d counters, 5x4 IPEs)' % (tag, n))
    if ok:
        if fresh:
            check(vals[0] > 0, '%s: packets counted (%d)' % (tag, vals[0]))
        check(vals[7] == 0, '%s: fallbacks %d' % (tag, vals[7]))

    check(wait_refreshes(c, major, 2), '%s: video refresh events' % tag)

    c.request(major, 3, struct.pack(e + 'HHHxx', 0, 10, 4))
    kind, head, data = c.reply()
    ok = kind == 'reply' and c.u16(head, 8) == 640 and \
        c.u16(head, 10) == 480 and c.u16(head, 12) == 10 and \
        c.u16(head, 14) == 4 and len(data) == 640 * 4 * 4
    check(ok, '%s: GetMonitorImage 4 rows of 640x480' % tag)
    if ok:
        px = set(c.u32(data, 4 * k) for k in range(640 * 4))
        check(px == {0xffffff}, '%s: rows of the white root (-wr) are '
              '0x00ffffff, got %s' % (tag, sorted(hex(p) for p in px)[:4]))

    c.request(major, 2, struct.pack(e + 'Hxx', 0))
    c.request(major, 1, struct.pack(e + 'Hxx', 0))
    kind, head, data = c.reply()
    check(kind == 'reply' and
          ((c.u32(data, 0) << 32) | c.u32(data, 4)) < 100,
          '%s: ResetStatistics zeroes the packet count' % tag)

    # malformed requests: each must get its error, the connection survives
    cases = [
        (0, struct.pack(e + 'HHI', 0, 1, 0), None, BAD_LENGTH,
         'QueryVersion one word too long'),
        (1, b'', None, BAD_LENGTH, 'GetStatistics without its screen'),
        (2, struct.pack(e + 'HxxI', 0, 0), None, BAD_LENGTH,
         'ResetStatistics too long'),
        (3, struct.pack(e + 'HH', 0, 0), None, BAD_LENGTH,
         'GetMonitorImage short'),
        (1, struct.pack(e + 'Hxx', 7), None, BAD_VALUE,
         'GetStatistics screen 7'),
        (3, struct.pack(e + 'HHHxx', 0, 0, 0), None, BAD_VALUE,
         'GetMonitorImage 0 rows'),
        (3, struct.pack(e + 'HHHxx', 0, 0, 65), None, BAD_VALUE,
         'GetMonitorImage 65 rows'),
        (3, struct.pack(e + 'HHHxx', 0, 478, 3), None, BAD_VALUE,
         'GetMonitorImage past the last row'),
        (3, struct.pack(e + 'HHHxx', 0, 65535, 1), None, BAD_VALUE,
         'GetMonitorImage row 65535'),
        (9, b'', None, BAD_REQUEST, 'minor opcode 9'),
    ]
    for minor, body, length, code, what in cases:
        c.request(major, minor, body, length)
        kind, head, _ = c.reply()
        check(kind == 'error' and head[1] == code and head[10] == major,
              '%s: %s -> error %d (got %s %d)' %
              (tag, what, code, kind, head[1]))
    kind, head, _ = c.sync()
    check(kind == 'reply', '%s: connection alive after the bad requests' %
          tag)
    c.s.close()


def free_display():
    for d in range(40, 100):
        if not os.path.exists('/tmp/.X11-unix/X%d' % d) and \
           not os.path.exists('/tmp/.X%d-lock' % d):
            return d
    raise RuntimeError('no free display number in :40-:99')


def main():
    xtitan = sys.argv[1]
    display = free_display()
    rfd, wfd = os.pipe()
    srv = subprocess.Popen([xtitan, ':%d' % display, '-ac', '-noreset',
                            '-nolisten', 'tcp', '-displayfd', str(wfd),
                            '-wr', '-screen', '0', '640x480x24'],
                           pass_fds=[wfd], stdout=subprocess.DEVNULL,
                           stderr=subprocess.PIPE)
    os.close(wfd)
    try:
        ready = os.read(rfd, 16)
        check(ready.strip() == str(display).encode(),
              'Xtitan :%d started' % display)
        run_client(display, 'l', True)
        run_client(display, 'B', False)
        check(srv.poll() is None, 'server still running')
    finally:
        srv.terminate()
        try:
            srv.wait(10)
        except subprocess.TimeoutExpired:
            srv.kill()
    print('%d failed' % len(failures))
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
