#!/usr/bin/env python3
"""Reproduces what tests/fuzz/fuzz_proto counts as "liveness connections
dropped at once": a client sends the header of a request whose length
field promises 65535 words, sends 100 bytes of it and closes; the next
client to connect is closed by the server before its setup reply, and the
one after it is served. Seen on the stock Xvfb and on Xtitan alike (the
xorg-server's os layer), intermittently (about one run in two), so
fuzz_proto's liveness check tries again.

    dropconn.py DISPLAY_NUMBER     exit 0: the next client was served;
                                   1: it was dropped; 2: no server
"""
import socket
import struct
import sys
import time


def connect(n):
    s = socket.socket(socket.AF_UNIX)
    s.settimeout(10)
    s.connect("/tmp/.X11-unix/X%d" % n)
    s.sendall(b"l\0" + struct.pack("<HHHH", 11, 0, 0, 0) + b"\0\0")
    head = s.recv(8)
    return s, head


def main():
    if len(sys.argv) != 2 or not sys.argv[1].lstrip(":").isdigit():
        raise SystemExit("usage: dropconn.py DISPLAY_NUMBER")
    n = int(sys.argv[1].lstrip(":"))
    try:
        s, head = connect(n)
    except OSError as e:
        print("dropconn: cannot connect to :%d: %s" % (n, e))
        return 2
    if head[:1] != b"\x01":
        print("dropconn: :%d refused the first connection" % n)
        return 2
    time.sleep(0.2)
    s.recv(1 << 16)  # the rest of the setup reply
    s.sendall(bytes([127, 0, 0xff, 0xff]) + b"\0" * 100)  # NoOperation, 65535 words
    time.sleep(0.2)
    s.close()
    try:
        s2, head2 = connect(n)
        s2.close()
    except OSError as e:
        head2 = str(e).encode()
    if head2[:1] == b"\x01":
        print("dropconn: the next client was served")
        return 0
    print("dropconn: the next client was closed before its setup reply "
          "(%r)" % head2)
    return 1


if __name__ == "__main__":
    sys.exit(main())
