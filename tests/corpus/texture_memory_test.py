#!/usr/bin/env python3
"""What the texture pixel budget costs in resident memory (issue 25): the real figure, stated and tested.

    texture_memory_test.py FCOMB [--side N]

Renders the corpus's one-quad scene twice, without a texture and with one N x N grey PNG (default 4096: 16 Mi
pixels, a 17 KB file), each in its own process, and reads each one's peak resident set from os.wait4. The
difference per texture pixel is what a budget pixel (kMaxTexturePixels, host/scene/texture_decode.hpp) really
costs: the decoded RGBA8 image, its mip chain, the staging buffer and lavapipe's image (device memory is host
memory there). It must stay within BYTES_PER_PIXEL, the figure docs/rendering.md states; the full budget's cost
is printed beside it. Without ASan (it reserves memory of its own); skipped (77) under it.
"""
import base64
import json
import os
import struct
import subprocess
import sys
import tempfile
import zlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from corpus_images import png, uri_of, textured  # noqa: E402
from make_corpus import base, gltf_bytes  # noqa: E402

BYTES_PER_PIXEL = 16  # docs/rendering.md: "about 15 bytes per budget pixel" (17.8 here before issue 25)
BUDGET = 1 << 27


def peak_rss_kib(cmd):
    pid = os.spawnvp(os.P_NOWAIT, cmd[0], cmd)
    _, status, usage = os.wait4(pid, 0)
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit("texture_memory: %s exited %d" % (" ".join(cmd), os.waitstatus_to_exitcode(status)))
    return usage.ru_maxrss


def main():
    fcomb = sys.argv[1]
    side = int(sys.argv[sys.argv.index("--side") + 1]) if "--side" in sys.argv else 4096
    if os.environ.get("ASAN_OPTIONS") is not None or "asan" in fcomb:
        print("texture_memory: skipped under ASan")
        return 77
    with tempfile.TemporaryDirectory() as tmp:
        doc, data = base()
        plain = os.path.join(tmp, "plain.gltf")
        with open(plain, "wb") as f:
            f.write(gltf_bytes(doc, data))
        tex = os.path.join(tmp, "textured.gltf")
        textured({"uri": uri_of(png(side, side, colour=0), "image/png")})(doc)
        with open(tex, "wb") as f:
            f.write(gltf_bytes(doc, data))
        args = ["render", "--width", "64", "--height", "64"]
        a = peak_rss_kib([fcomb] + args[:1] + [plain, "--out", os.path.join(tmp, "a.png")] + args[1:])
        b = peak_rss_kib([fcomb] + args[:1] + [tex, "--out", os.path.join(tmp, "b.png")] + args[1:])
    per_pixel = (b - a) * 1024 / (side * side)
    print("texture_memory: untextured %d KiB, one %dx%d texture %d KiB: %.1f bytes per texture pixel "
          "(limit %d); the full budget of 2^27 pixels would be %.2f GiB" %
          (a, side, side, b, per_pixel, BYTES_PER_PIXEL, per_pixel * BUDGET / (1 << 30)))
    return 0 if per_pixel <= BYTES_PER_PIXEL else 1


if __name__ == "__main__":
    sys.exit(main())
