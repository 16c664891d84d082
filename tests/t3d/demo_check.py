"""What the demo screenshot checkers (check_demos.py,
check_multipass_demos.py) share: PASS/FAIL lines with a count of the
failures, a pixel of an image pngread.load returned, and a colour
component in 8 bits as the demos' colours round."""
import math

failures = 0


def result(ok, text):
    global failures
    print(("PASS " if ok else "FAIL ") + text)
    failures += 0 if ok else 1


def px(img, x, y):
    r = img[2][y]
    return r[3 * x], r[3 * x + 1], r[3 * x + 2]


def c8(v):
    return int(math.floor(v * 255 + 0.5))
