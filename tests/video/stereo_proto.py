#!/usr/bin/env python3
"""tests/video: TITAN-STEREO on the wire (proto/titanstereoproto.h), from
raw-socket clients of both byte orders: QueryVersion's reply fields, a
window's eye buffer created, filled with PolyFillRectangle and read back
with GetImage, DestroyEyeBuffer,
and the errors for wrong lengths, an unknown minor opcode, no window, a
freed buffer; then a few hundred random TITAN-STEREO requests (any
minor opcode, lengths and fields, windows created, resized and destroyed
among them); the server keeps serving after each.

    stereo_proto.py DISPLAY_NUMBER

Prints PASS/FAIL lines and "N passed, N failed"."""
import random
import socket
import struct
import sys

X_ERROR, X_REPLY = 0, 1
BAD_REQUEST, BAD_WINDOW, BAD_DRAWABLE, BAD_LENGTH = 1, 3, 9, 16
passed = failed = 0


def check(cond, what):
    global passed, failed
    print(("PASS " if cond else "FAIL ") + what)
    passed += bool(cond)
    failed += not cond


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
        setup = self.recv(extra * 4)
        self.rid = struct.unpack(self.e + 'I', setup[4:8])[0]
        vlen, nformats = struct.unpack(self.e + 'H', setup[16:18])[0], \
            setup[21]
        at = 32 + (vlen + 3) // 4 * 4 + 8 * nformats
        self.root = struct.unpack(self.e + 'I', setup[at:at + 4])[0]
        # image data comes in the server's image byte order
        self.img = '<' if setup[22] == 0 else '>'
        self.next_id = 1
        self.seq = 0

    def new_id(self):
        self.next_id += 1
        return self.rid | self.next_id

    def recv(self, n):
        b = b''
        while len(b) < n:
            chunk = self.s.recv(n - len(b))
            if not chunk:
                raise RuntimeError('server closed the connection')
            b += chunk
        return b

    def request(self, major, minor, body, length=None):
        """Sends one request; a length given (in 4-byte units) is what
        the header says, and that many bytes are sent."""
        words = (4 + len(body) + 3) // 4 if length is None else length
        data = struct.pack(self.e + 'BBH', major, minor, words) + body
        self.s.sendall(data + b'\0' * (words * 4 - len(data)))
        self.seq += 1

    def reply(self):
        head = self.recv(32)
        if head[0] == X_ERROR:
            return 'error', head, b''
        if head[0] != X_REPLY:
            return self.reply()  # an event: skip it
        n = struct.unpack(self.e + 'I', head[4:8])[0]
        return 'reply', head, self.recv(n * 4)

    def u16(self, b, off):
        return struct.unpack(self.e + 'H', b[off:off + 2])[0]

    def sync_error(self):
        """The error code the requests before drew, or None."""
        self.request(43, 0, b'')  # GetInputFocus
        err = None
        while True:
            kind, head, _ = self.reply()
            if kind == 'reply':
                if self.u16(head, 2) == self.seq & 0xffff:
                    return err
                continue  # a reply to a request before it
            err = head[1] if err is None else err


def run(display, order):
    c = Conn(display, order)
    tag = 'byte order %s' % order
    name = b'TITAN-STEREO'
    c.request(98, 0, struct.pack(c.e + 'Hxx', len(name)) + name)
    kind, head, _ = c.reply()
    check(kind == 'reply' and head[8] == 1, '%s: TITAN-STEREO present' % tag)
    major = head[9]

    c.request(major, 0, struct.pack(c.e + 'HH', 1, 0))
    kind, head, _ = c.reply()
    check(kind == 'reply' and c.u16(head, 8) == 1 and c.u16(head, 10) == 0
          and head[12] == 1 and head[13] == 2,
          '%s: QueryVersion 1.0, stereo mode, view both' % tag)
    for minor, body, length, code, what in [
            (0, struct.pack(c.e + 'HH', 1, 0), 3, BAD_LENGTH,
             'QueryVersion long'),
            (1, struct.pack(c.e + 'I', 0), None, BAD_LENGTH,
             'CreateEyeBuffer short'),
            (2, struct.pack(c.e + 'II', 0, 0), None, BAD_LENGTH,
             'DestroyEyeBuffer long'),
            (3, b'', None, BAD_REQUEST, 'minor opcode 3')]:
        c.request(major, minor, body, length)
        err = c.sync_error()
        check(err == code, '%s: %s -> error %d (got %s)' %
              (tag, what, code, err))

    win, gc, eye = c.new_id(), c.new_id(), c.new_id()
    # CreateWindow 64x32 InputOutput, back pixel 0, override-redirect
    c.request(1, 0, struct.pack(c.e + 'IIhhHHHHII', win, c.root, 600, 10,
                                64, 32, 0, 1, 0, 0x2 | 0x200) +
              struct.pack(c.e + 'II', 0, 1))
    c.request(8, 0, struct.pack(c.e + 'I', win))  # MapWindow
    c.request(major, 1, struct.pack(c.e + 'II', 0x1fffffff, eye))
    err = c.sync_error()
    check(err == BAD_WINDOW, '%s: CreateEyeBuffer on no window -> '
          'BadWindow (got %s)' % (tag, err))
    c.request(major, 1, struct.pack(c.e + 'II', win, eye))
    err = c.sync_error()
    check(err is None, '%s: CreateEyeBuffer (error %s)' % (tag, err))
    # CreateGC on the eye buffer, foreground 0x123456; PolyFillRectangle
    c.request(55, 0, struct.pack(c.e + 'III', gc, eye, 0x4) +
              struct.pack(c.e + 'I', 0x123456))
    c.request(70, 0, struct.pack(c.e + 'IIhhHH', eye, gc, 4, 4, 8, 8))
    # GetImage ZPixmap of pixel 5,5 of the eye buffer and of the window
    for d, want, what in [(eye, 0x123456, 'eye buffer'),
                          (win, 0, 'window (left eye)')]:
        c.request(73, 2, struct.pack(c.e + 'IhhHHI', d, 5, 5, 1, 1,
                                     0xffffffff))
        kind, head, data = c.reply()
        px = struct.unpack(c.img + 'I', data[:4])[0] & 0xffffff \
            if kind == 'reply' and len(data) >= 4 else None
        check(px == want, '%s: GetImage of the %s: 0x%06x (got %s)' %
              (tag, what, want, None if px is None else hex(px)))
    c.request(major, 2, struct.pack(c.e + 'I', eye))
    err = c.sync_error()
    check(err is None, '%s: DestroyEyeBuffer (error %s)' % (tag, err))
    c.request(major, 2, struct.pack(c.e + 'I', eye))
    err = c.sync_error()
    check(err == BAD_DRAWABLE, '%s: DestroyEyeBuffer again -> BadDrawable '
          '(got %s)' % (tag, err))
    c.request(70, 0, struct.pack(c.e + 'IIhhHH', eye, gc, 0, 0, 1, 1))
    err = c.sync_error()
    check(err == BAD_DRAWABLE, '%s: drawing into the freed buffer -> '
          'BadDrawable (got %s)' % (tag, err))
    c.request(4, 0, struct.pack(c.e + 'I', win))  # DestroyWindow
    check(c.sync_error() is None, '%s: the server still serves' % tag)
    random_requests(c, major, tag)


def random_requests(c, major, tag, n=600):
    rng = random.Random(11 if c.e == '<' else 12)
    wins, eyes = [], []
    for k in range(n):
        pick = rng.randrange(10)
        if pick == 0 or not wins:
            w = c.new_id()
            c.request(1, 0, struct.pack(c.e + 'IIhhHHHHII', w, c.root,
                                        rng.randrange(-50, 900),
                                        rng.randrange(-50, 700),
                                        rng.randrange(1, 300),
                                        rng.randrange(1, 200),
                                        rng.randrange(3), 1, 0, 0x202) +
                      struct.pack(c.e + 'II', rng.randrange(1 << 24), 1))
            c.request(8, 0, struct.pack(c.e + 'I', w))
            wins.append(w)
        elif pick == 1:
            c.request(4, 0, struct.pack(c.e + 'I', rng.choice(wins)))
        elif pick == 2:  # ConfigureWindow: x, y, width, height
            c.request(12, 0, struct.pack(c.e + 'IHxxiiII', rng.choice(wins),
                                         0xf, rng.randrange(-100, 900),
                                         rng.randrange(-100, 700),
                                         rng.randrange(1, 400),
                                         rng.randrange(1, 300)))
        else:
            minor = rng.randrange(5)
            vals = [rng.choice(wins), rng.choice(eyes) if eyes else 0,
                    c.root, rng.getrandbits(32), 0, 0xffffffff]
            words = [rng.choice(vals) for _ in range(rng.randrange(4))]
            if minor == 1 and rng.randrange(2):
                e = c.new_id()
                eyes.append(e)
                words = [rng.choice(wins), e]
            body = b''.join(struct.pack(c.e + 'I', v & 0xffffffff)
                            for v in words)
            c.request(major, minor, body)
        if k % 50 == 49:
            c.sync_error()
    c.sync_error()
    c.request(major, 0, struct.pack(c.e + 'HH', 1, 0))
    kind = None
    while kind != 'reply':
        kind, head, _ = c.reply()
    check(c.u16(head, 8) == 1, '%s: %d random requests, the server still '
          'serves' % (tag, n))


if __name__ == '__main__':
    number = int(sys.argv[1].lstrip(':'))
    for order in ('l', 'B'):
        try:
            run(number, order)
        except (OSError, RuntimeError, struct.error) as exc:
            check(False, 'byte order %s: %s' % (order, exc))
    print('%d passed, %d failed' % (passed, failed))
    sys.exit(1 if failed else 0)
