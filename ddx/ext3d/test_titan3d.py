#!/usr/bin/env python3
"""TITAN-3D protocol test: starts Xtitan on a free display and talks raw X11
to it in both byte orders (a little-endian and a byte-swapped client), to
check every request's reply layout, the BadLength / BadValue / BadRequest
errors for malformed requests, and that the server keeps serving afterwards;
then the 3D contexts of version 1.0: packets drawn in a window's
coordinates land inside it and nowhere else, bad packets get BadPacket with
their offset and a message, fences, read-back, per-context statistics, and
a context that goes with its window.

usage: test_titan3d.py path/to/Xtitan
"""
import os
import re
import socket
import struct
import subprocess
import sys
import time

X_REPLY, X_ERROR = 1, 0
BAD_REQUEST, BAD_VALUE, BAD_MATCH, BAD_LENGTH = 1, 2, 8, 16
HERE = os.path.dirname(os.path.abspath(__file__))
TITAN_H = os.path.join(HERE, '..', '..', 'hwemu', 'include', 'titan')


def enum_count(header, enum, last):
    """Entries of a C enum before its COUNT member: the layout the server
    must report, read from the board's own headers."""
    text = open(os.path.join(TITAN_H, header)).read()
    body = text[text.index('enum %s {' % enum):]
    body = body[:body.index('};')]
    names = re.findall(r'^\s*(TB_[A-Z0-9_]+)', body, re.M)
    return names.index(last)


STAT_COUNT, IPES, IOPS = 16, 20, 4
OP_COUNT = enum_count('isa.h', 'tb_opcode', 'TB_OP_COUNT')
PCE_COUNT = enum_count('board.h', 'tb_pce', 'TB_PCE_COUNT')
NUM_REQUESTS = 13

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
        self.first_error = head[11]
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


def request_stats(c, major):
    """GetRequestStatistics (1.1): (reply ok, row names, reason texts); every
    length inside the reply checked against the reply's own."""
    c.request(major, 12, struct.pack(c.e + 'Hxx', 0))
    kind, head, data = c.reply()
    if kind != 'reply' or c.u16(head, 10) != 4 or \
            len(data) != 4 * c.u32(head, 4):
        return False, [], []
    at, names, texts = 0, [], []
    try:
        for _ in range(c.u16(head, 8)):
            n = c.u16(data, at + 4)
            names.append(data[at + 40:at + 40 + n].decode())
            at += 40 + (n + 3) // 4 * 4
        for _ in range(c.u16(head, 12)):
            n = c.u16(data, at + 4)
            texts.append(data[at + 16:at + 16 + n].decode())
            at += 16 + (n + 3) // 4 * 4
    except (struct.error, UnicodeDecodeError):
        return False, names, texts
    return at == len(data), names, texts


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
    check(kind == 'reply' and c.u16(head, 8) == 1 and c.u16(head, 10) == 1,
          '%s: QueryVersion reply 1.1' % tag)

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

    ok, names, _ = request_stats(c, major)
    check(ok and (not fresh or '(server, no request)' in names),
          '%s: GetRequestStatistics layout (%s)' % (tag, ', '.join(names)))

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
    ok, names, texts = request_stats(c, major)
    check(ok and set(names) <= {'(server, no request)'} and not texts,
          '%s: ResetStatistics zeroes the request counts (%s)' %
          (tag, ', '.join(names)))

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
        (12, b'', None, BAD_LENGTH, 'GetRequestStatistics without its screen'),
        (12, struct.pack(e + 'HxxI', 0, 0), None, BAD_LENGTH,
         'GetRequestStatistics too long'),
        (12, struct.pack(e + 'Hxx', 7), None, BAD_VALUE,
         'GetRequestStatistics screen 7'),
        (3, struct.pack(e + 'HHHxx', 0, 0, 0), None, BAD_VALUE,
         'GetMonitorImage 0 rows'),
        (3, struct.pack(e + 'HHHxx', 0, 0, 65), None, BAD_VALUE,
         'GetMonitorImage 65 rows'),
        (3, struct.pack(e + 'HHHxx', 0, 478, 3), None, BAD_VALUE,
         'GetMonitorImage past the last row'),
        (3, struct.pack(e + 'HHHxx', 0, 65535, 1), None, BAD_VALUE,
         'GetMonitorImage row 65535'),
        (NUM_REQUESTS, b'', None, BAD_REQUEST,
         'minor opcode %d' % NUM_REQUESTS),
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
    contexts(c, major, tag)
    c.s.close()


# ---- 3D contexts ----
OP_LOAD_REG, OP_FILL_RECT, OP_TRIANGLE, OP_FENCE, OP_VIDEO = 1, 2, 5, 12, 13
REG_FG, REG_CLIP_MODE, REG_WRITE_EN, REG_DST_QUAD = 0, 5, 8, 9
WIN_X, WIN_Y, WIN_W, WIN_H = 50, 40, 100, 80
BLUE, RED, GREEN = 0x0000ff, 0xff0000, 0x00ff00


def hdr(op, flags, n):
    return op | flags << 8 | n << 16


def linfn(a, b, c):
    return [v & 0xffffffff for x in (a, b, c) for v in (x, x >> 32)]


def root_of(c):
    vendor = c.u16(c.setup, 16)
    nformats = c.setup[21]
    off = 32 + (vendor + 3) // 4 * 4 + 8 * nformats
    return c.u32(c.setup, off)


def contexts(c, major, tag):
    e = c.e
    bad_packet = c.first_error + 1
    bad_context = c.first_error + 0
    base = c.u32(c.setup, 4)
    win, ctx, ctx2 = base + 0x100, base + 0x101, base + 0x102
    root = root_of(c)
    # CreateWindow depth 24 (CopyFromParent) with a blue background, map it
    c.request(1, 0, struct.pack(e + 'IIhhHHHHIII', win, root, WIN_X, WIN_Y,
                                WIN_W, WIN_H, 0, 1, 0, 0x2, BLUE))
    c.request(8, 0, struct.pack(e + 'I', win))
    kind, head, _ = c.sync()
    check(kind == 'reply', '%s: a window to draw 3D in' % tag)

    def submit(context, words, data=b'', claim=None):
        body = struct.pack(e + 'III', context,
                           len(words) if claim is None else claim, len(data))
        body += struct.pack(e + '%dI' % len(words), *words)
        body += data + b'\0' * (-len(data) % 4)
        c.request(major, 6, body)

    def read(buf, x, y, w, h):
        c.request(major, 9, struct.pack(e + 'IHxxhhHH', ctx, buf, x, y, w, h))
        kind, head, data = c.reply()
        if kind != 'reply':
            return None
        return [c.u32(data, 4 * k) for k in range(w * h)]

    def next_error():
        kind, head, _ = c.sync()
        if kind == 'error':
            err = (head[1], c.u32(head, 4))
            c.reply()  # the GetInputFocus reply after it
            return err
        return None

    c.request(major, 4, struct.pack(e + 'III', ctx, win, 0x2))  # Z buffer
    check(next_error() is None, '%s: CreateContext with a Z buffer' % tag)

    # a red rectangle partly outside the window: clipped to it
    submit(ctx, [hdr(OP_LOAD_REG, 0, 3), REG_FG, RED,
                 hdr(OP_FILL_RECT, 0, 5), 0xffffffe2, 0xffffffe2, 60, 60])
    check(next_error() is None, '%s: Submit a FILL_RECT' % tag)
    px = read(0, 0, 0, WIN_W, WIN_H)
    ok = px is not None and px[0] & 0xffffff == RED and \
        px[29 * WIN_W + 29] & 0xffffff == RED and \
        px[30 * WIN_W + 30] & 0xffffff == BLUE
    check(ok, '%s: the rectangle in window coordinates, clipped at the '
          'window corner (ReadPixels)' % tag)
    # core GetImage of the root around the window: nothing drawn outside
    c.request(73, 2, struct.pack(e + 'IhhHHI', root, WIN_X - 10, WIN_Y - 10,
                                 10, 10, 0xffffffff))
    kind, head, data = c.reply()
    order = '<' if c.setup[22] == 0 else '>'  # the image byte order
    outside = set(struct.unpack(order + 'I', data[4 * k:4 * k + 4])[0] &
                  0xffffff for k in range(100)) if kind == 'reply' else None
    check(outside == {0xffffff}, '%s: no pixel outside the window '
          '(root stays white: %s)' % (tag, outside))

    # a triangle: x >= 10, y >= 10, x + y <= 60 in window coordinates
    tri = [hdr(OP_TRIANGLE, 0x7, 47), 0, 0, WIN_W, WIN_H] + \
        linfn(1, 0, -10) + linfn(0, 1, -10) + linfn(-1, -1, 60) + \
        linfn(0, 0, 0) + linfn(0, 0, 255 << 16) + linfn(0, 0, 0) + \
        linfn(0, 0, 0)
    submit(ctx, tri + [hdr(OP_FENCE, 0, 2), 42])
    check(next_error() is None, '%s: Submit a TRIANGLE and a FENCE' % tag)
    px = read(0, 0, 0, WIN_W, WIN_H)
    ok = px is not None and px[20 * WIN_W + 20] & 0xffffff == GREEN and \
        px[10 * WIN_W + 50] & 0xffffff == GREEN and \
        px[50 * WIN_W + 50] & 0xffffff == BLUE and \
        px[9 * WIN_W + 40] & 0xffffff == BLUE
    check(ok, '%s: the triangle\'s edge functions moved to the window' % tag)
    c.request(major, 8, struct.pack(e + 'I', ctx))
    kind, head, _ = c.reply()
    check(kind == 'reply' and c.u32(head, 8) == 42,
          '%s: QueryFence returns the FENCE value 42' % tag)
    z = read(1, 0, 0, 4, 4)
    check(z is not None and len(z) == 16, '%s: ReadPixels of the Z buffer' %
          tag)

    # refused packets: BadPacket with the packet's byte offset
    for words, off, what in [
            ([hdr(OP_FILL_RECT, 0, 5), 0, 0, 1, 1,
              hdr(OP_VIDEO, 0, 5), 0, 0, 0, 0], 20, 'a VIDEO packet'),
            ([hdr(OP_LOAD_REG, 0, 3), REG_CLIP_MODE, 0], 0,
             'loading CLIP_MODE'),
            ([hdr(OP_LOAD_REG, 0, 3), REG_WRITE_EN, 2], 0,
             'enabling tag writes'),
            ([hdr(OP_LOAD_REG, 0, 3), REG_DST_QUAD, 2], 0,
             'a buffer the context lacks'),
            ([hdr(OP_FILL_RECT, 0, 4), 0, 0, 1], 0, 'a short FILL_RECT'),
            ([hdr(OP_FILL_RECT, 0, 9), 0, 0, 1, 1], 0,
             'a length past the buffer'),
            ([hdr(0x2a, 0, 1)], 0, 'opcode 0x2a')]:
        submit(ctx, words)
        err = next_error()
        check(err == (bad_packet, off), '%s: %s -> BadPacket at offset %d '
              '(got %s)' % (tag, what, off, err))
    c.request(major, 10, struct.pack(e + 'I', ctx))
    kind, head, data = c.reply()
    ok = kind == 'reply' and c.u16(head, 8) == 8
    if ok:
        counters = [(c.u32(data, 8 * k) << 32) | c.u32(data, 8 * k + 4)
                    for k in range(8)]
        msg = data[64:64 + c.u16(head, 10)].decode(errors='replace')
        ok = counters[0] == 9 and counters[3] == 7 and counters[2] > 0 and \
            counters[4] > 0 and 'opcode 0x2a' in msg
    check(ok, '%s: GetContextStatistics: 9 submits, 7 refused, pixels, '
          'the last message' % tag)

    # request-level errors
    submit(ctx, [hdr(OP_FILL_RECT, 0, 5), 0, 0, 1, 1], claim=10)
    err = next_error()
    check(err is not None and err[0] == BAD_LENGTH,
          '%s: Submit whose counts disagree with its length -> BadLength' %
          tag)
    submit(base + 0x1ff, [hdr(OP_FILL_RECT, 0, 5), 0, 0, 1, 1])
    check(next_error() == (bad_context, base + 0x1ff),
          '%s: Submit to no context -> BadContext' % tag)
    c.request(major, 4, struct.pack(e + 'III', ctx2, root + 0x7777, 0))
    err = next_error()
    check(err is not None and err[0] == 3, '%s: CreateContext on no window '
          '-> BadWindow' % tag)
    c.request(major, 4, struct.pack(e + 'III', ctx2, win, 0x80))
    err = next_error()
    check(err is not None and err[0] == BAD_VALUE, '%s: CreateContext with '
          'unknown buffers -> BadValue' % tag)
    c.request(major, 9, struct.pack(e + 'IHxxhhHH', ctx, 0, 90, 0, 20, 1))
    err = next_error()
    check(err is not None and err[0] == BAD_MATCH, '%s: ReadPixels past the '
          'window -> BadMatch' % tag)

    # PseudoColorWindow (1.1): the window's 12-bit pseudo-colour table
    for body, code, what in [
            (struct.pack(e + 'I', ctx), BAD_LENGTH, 'short'),
            (struct.pack(e + 'IBBxxI', ctx, 1, 0, 0), BAD_LENGTH, 'long'),
            (struct.pack(e + 'IBBxx', ctx, 2, 0), BAD_VALUE, 'enable 2'),
            (struct.pack(e + 'IBBxx', ctx, 1, 16), BAD_VALUE, 'table 16'),
            (struct.pack(e + 'IBBxx', ctx, 0, 5), BAD_VALUE,
             'off with table 5'),
            (struct.pack(e + 'IBBxx', base + 0x1ff, 1, 0), bad_context,
             'no context')]:
        c.request(major, 11, body)
        err = next_error()
        check(err is not None and err[0] == code, '%s: PseudoColorWindow '
              '%s -> error %d (got %s)' % (tag, what, code, err))
    # a PSEUDO_WID triangle (mode PSEUDO | bit 16) with the mode off, then
    # on with a table the context never loaded: refused, named
    ptri = [hdr(OP_TRIANGLE, 0x87, 54), 0, 0, WIN_W, WIN_H, 0x10001] + \
        linfn(1, 0, -10) + linfn(0, 1, -10) + linfn(-1, -1, 60) + \
        linfn(0, 0, 0) * 5
    for enable, table, want in [(0, 0, 'pseudo colour off'),
                                (1, 3, 'pseudo-colour table 3')]:
        c.request(major, 11, struct.pack(e + 'IBBxx', ctx, enable, table))
        check(next_error() is None, '%s: PseudoColorWindow %d, table %d' %
              (tag, enable, table))
        submit(ctx, ptri)
        err = next_error()
        c.request(major, 10, struct.pack(e + 'I', ctx))
        kind, head, data = c.reply()
        msg = data[64:64 + c.u16(head, 10)].decode(errors='replace') \
            if kind == 'reply' else ''
        check(err == (bad_packet, 0) and want in msg, '%s: a PSEUDO_WID '
              'triangle -> BadPacket naming "%s" (got %s, %r)' %
              (tag, want, err, msg))
    c.request(major, 11, struct.pack(e + 'IBBxx', ctx, 0, 0))
    check(next_error() is None, '%s: PseudoColorWindow off' % tag)

    # tables: a pattern array in the context's TABLE buffer, tiled in
    # window coordinates; a second context on a second window loads another
    # pattern into the same slot; the first one's must come back
    win2, ctx3 = base + 0x103, base + 0x104
    c.request(1, 0, struct.pack(e + 'IIhhHHHHIII', win2, root, 300, 200,
                                64, 64, 0, 1, 0, 0x2, BLUE))
    c.request(8, 0, struct.pack(e + 'I', win2))
    c.request(major, 4, struct.pack(e + 'III', ctx2, win, 0x8))  # TABLE
    c.request(major, 4, struct.pack(e + 'III', ctx3, win2, 0x8))
    check(next_error() is None, '%s: contexts with TABLE buffers' % tag)

    def pattern(ctxid, base_value):
        entries = [base_value + (r << 8) + col for r in range(32)
                   for col in range(32)]
        data = struct.pack(e + '1024I', *entries)
        submit(ctxid, [hdr(14, 8, 6), 0, 3, 0, 0, 0,       # TABLE_LOAD
                       hdr(18, 0, 8), 0, 0, 64, 48, 0, 0,  # PATTERN, tiled
                       32 | 32 << 16], data)

    pattern(ctx2, 0x100000)
    pattern(ctx3, 0x200000)
    check(next_error() is None, '%s: TABLE_LOAD and PATTERN from two '
          'contexts' % tag)
    submit(ctx2, [hdr(18, 0, 8), 0, 0, 64, 48, 0, 0, 32 | 32 << 16])
    check(next_error() is None, '%s: the first context tiles again' % tag)

    def read_ctx(cid, x, y):
        c.request(major, 9, struct.pack(e + 'IHxxhhHH', cid, 0, x, y, 1, 1))
        kind, head, data = c.reply()
        return c.u32(data, 0) & 0xffffff if kind == 'reply' else None

    got = (read_ctx(ctx2, 5, 7), read_ctx(ctx2, 37, 40), read_ctx(ctx3, 5, 7))
    check(got == (0x100705, 0x100805, 0x200705), '%s: each context tiles '
          'its own pattern, anchored to its window (the directory reloaded '
          'for the first): %s' % (tag, [hex(v) for v in got if v is not None]))
    c.request(major, 5, struct.pack(e + 'I', ctx3))
    c.request(4, 0, struct.pack(e + 'I', win2))

    # more buffers than the board has free physical quadrants: paged to
    # system memory and back (§6), every buffer keeps what was drawn in it,
    # and the page-ins show in the context's statistics
    ctx5 = base + 0x107
    c.request(major, 4, struct.pack(e + 'III', ctx5, win, 0x7c))
    check(next_error() is None, '%s: a context with five quadrants of its '
          'own' % tag)
    for rnd in range(2):
        for b in (2, 3, 4, 5, 6):
            submit(ctx5, [hdr(OP_LOAD_REG, 0, 5), REG_DST_QUAD, b, REG_FG,
                          0x010101 * (b + 16 * rnd),
                          hdr(OP_FILL_RECT, 0, 5), 0, 0, 8, 8])
    check(next_error() is None, '%s: drawing into each in turn' % tag)
    got = []
    for b in (2, 3, 4, 5, 6):
        c.request(major, 9, struct.pack(e + 'IHxxhhHH', ctx5, b, 3, 3, 1, 1))
        kind, head, data = c.reply()
        got.append(c.u32(data, 0) & 0xffffff if kind == 'reply' else None)
    check(got == [0x010101 * (b + 16) for b in (2, 3, 4, 5, 6)],
          '%s: each buffer read back with its own pixels after paging: %s' %
          (tag, [hex(v) if v is not None else v for v in got]))
    c.request(major, 10, struct.pack(e + 'I', ctx5))
    kind, head, data = c.reply()
    ins = (c.u32(data, 48) << 32) | c.u32(data, 52) if kind == 'reply' else 0
    check(ins > 0, '%s: page-ins in the context statistics (%d)' % (tag, ins))
    # Z_QUAD may be a buildup buffer of the context's own (a second depth,
    # CSG's stage depth of §4.10), even without a Z buffer; not a table
    reg_z_quad, reg_clear_z, op_clear = 11, 13, 11
    submit(ctx5, [hdr(OP_LOAD_REG, 0, 3), reg_z_quad, 3])
    check(next_error() == (bad_packet, 0), '%s: Z_QUAD naming the TABLE '
          'buffer -> BadPacket' % tag)
    submit(ctx5, [hdr(OP_LOAD_REG, 0, 7), REG_DST_QUAD, 2, reg_z_quad, 5,
                  reg_clear_z, 0x12345678, hdr(op_clear, 2, 5), 0, 0, 8, 8])
    check(next_error() is None, '%s: Z_QUAD = BUILDUP2 and a depth CLEAR '
          'into it' % tag)
    c.request(major, 9, struct.pack(e + 'IHxxhhHH', ctx5, 5, 3, 3, 1, 1))
    kind, head, data = c.reply()
    check(kind == 'reply' and c.u32(data, 0) == 0x12345678,
          '%s: the depth read back from BUILDUP2' % tag)
    c.request(major, 5, struct.pack(e + 'I', ctx5))

    # a window Composite redirected to a pixmap is not in pixel memory
    present, comp = c.query_extension('Composite')
    c.first_error = bad_context  # query_extension overwrote it
    if present:
        win3, ctx4 = base + 0x105, base + 0x106
        c.request(1, 0, struct.pack(e + 'IIhhHHHHIII', win3, root, 400, 10,
                                    40, 40, 0, 1, 0, 0x2, BLUE))
        c.request(comp, 0, struct.pack(e + 'II', 0, 4))  # QueryVersion
        c.reply()
        c.request(comp, 1, struct.pack(e + 'IBxxx', win3, 1))  # Manual
        c.request(8, 0, struct.pack(e + 'I', win3))
        c.request(major, 4, struct.pack(e + 'III', ctx4, win3, 0))
        check(next_error() is None, '%s: a context on a redirected window'
              % tag)
        submit(ctx4, [hdr(OP_FILL_RECT, 0, 5), 0, 0, 4, 4])
        err = next_error()
        check(err is not None and err[0] == BAD_MATCH, '%s: Submit to a '
              'redirected window -> BadMatch (got %s)' % (tag, err))
        c.request(4, 0, struct.pack(e + 'I', win3))
    else:
        check(False, '%s: the Composite extension is there' % tag)

    # the context goes with its window
    c.request(4, 0, struct.pack(e + 'I', win))  # DestroyWindow
    submit(ctx, [hdr(OP_FILL_RECT, 0, 5), 0, 0, 1, 1])
    check(next_error() == (bad_context, ctx), '%s: the context is gone with '
          'its window' % tag)
    submit(ctx2, [hdr(OP_FILL_RECT, 0, 5), 0, 0, 1, 1])
    check(next_error() == (bad_context, ctx2), '%s: every context of the '
          'window goes with it' % tag)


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
