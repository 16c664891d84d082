#!/usr/bin/env python3
"""Malformed core requests and a client that dies mid-request: each must get
its X error (or just be dropped), and the server must go on serving.
Usage: badreq.py :N   (speaks raw X11 over the unix socket, no auth: -ac)."""
import socket
import struct
import sys

failures = 0
passes = 0


def check(cond, what):
    global failures, passes
    print(('PASS ' if cond else 'FAIL ') + what)
    if cond:
        passes += 1
    else:
        failures += 1


class Conn:
    def __init__(self, display):
        self.s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        self.s.settimeout(10)
        self.s.connect(f'/tmp/.X11-unix/X{display.lstrip(":").split(".")[0]}')
        self.s.sendall(struct.pack('<BxHHHHxx', ord('l'), 11, 0, 0, 0))
        head = self.recv(8)
        if head[0] != 1:
            sys.exit('connection refused by the server')
        rest = self.recv(struct.unpack('<H', head[6:8])[0] * 4)
        self.rid_base, = struct.unpack('<I', rest[4:8])
        vendor_len, = struct.unpack('<H', rest[16:18])
        nformats = rest[21]
        screen = 32 + ((vendor_len + 3) & ~3) + 8 * nformats
        self.root, = struct.unpack('<I', rest[screen:screen + 4])
        self.seq = 0

    def recv(self, n):
        out = b''
        while len(out) < n:
            chunk = self.s.recv(n - len(out))
            if not chunk:
                raise ConnectionError('server closed the connection')
            out += chunk
        return out

    def send(self, data):
        self.s.sendall(data)
        self.seq += 1

    def next_event(self):
        """The next error or reply (32 bytes plus any reply tail)."""
        pkt = self.recv(32)
        if pkt[0] == 1:
            pkt += self.recv(struct.unpack('<I', pkt[4:8])[0] * 4)
        return pkt

    def round_trip(self):
        """GetInputFocus; returns the errors that arrived before its reply."""
        self.send(struct.pack('<BxH', 43, 1))
        errors = []
        while True:
            pkt = self.next_event()
            if pkt[0] == 0:
                errors.append(pkt[1])
            elif pkt[0] == 1:
                return errors


def main():
    display = sys.argv[1]
    c = Conn(display)
    gc = c.rid_base + 1
    c.send(struct.pack('<BxHII I', 55, 4, gc, c.root, 0))  # CreateGC, no values
    check(c.round_trip() == [], 'CreateGC on the root window succeeds')

    # PolyFillRectangle with half a rectangle: BadLength (16)
    c.send(struct.pack('<BxHIIhh', 70, 4, c.root, gc, 0, 0))
    check(c.round_trip() == [16], 'PolyFillRectangle with a partial rectangle: BadLength')
    # PolyLine shorter than its fixed part
    c.send(struct.pack('<BxHI', 65, 2, c.root))
    check(c.round_trip() == [16], 'PolyLine shorter than its header: BadLength')
    # unassigned major opcode: BadRequest (1)
    c.send(struct.pack('<BxH', 126, 1))
    check(c.round_trip() == [1], 'unassigned opcode 126: BadRequest')
    # PutImage whose data is shorter than width x height: BadLength
    c.send(struct.pack('<BBHIIHHhhBBxx', 72, 2, 7, c.root, gc, 64, 64, 0, 0, 0, 24) + b'\0' * 4)
    check(c.round_trip() == [16], 'PutImage with too little data: BadLength')
    # a drawing request on a nonexistent drawable: BadDrawable (9)
    c.send(struct.pack('<BxHIIhhHH', 70, 5, 0x7ffffff0, gc, 0, 0, 10, 10))
    check(c.round_trip() == [9], 'PolyFillRectangle on a bad drawable: BadDrawable')
    # the same connection still draws
    c.send(struct.pack('<BxHIIhhHH', 70, 5, c.root, gc, 0, 0, 10, 10))
    check(c.round_trip() == [], 'the connection still draws after its errors')

    # a client that dies in the middle of a large PutImage
    d = Conn(display)
    dgc = d.rid_base + 1
    d.send(struct.pack('<BxHII I', 55, 4, dgc, d.root, 0))
    d.s.sendall(struct.pack('<BBHIIHHhhBBxx', 72, 2, 6 + 100 * 100, d.root, dgc, 100, 100, 5, 5, 0, 24)
                + b'\x55' * 4 * 100 * 50)  # half of the image, then gone
    d.s.close()
    check(c.round_trip() == [], 'server serves others after a client died mid-request')

    e = Conn(display)
    check(e.round_trip() == [], 'a new client connects and gets replies')
    print(f'{passes} passed, {failures} failed')
    sys.exit(1 if failures else 0)


main()
