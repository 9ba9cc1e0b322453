"""Textures, samplers, images and the memory a scene may claim (issue 25), as malformed-scene corpus cases.

Called by make_corpus.py. Standard library only: PNGs are written here with zlib, the one JPEG is a 16x16 grey
checker embedded below (oiiotool's output) and cut or patched for the bad cases. Every case that would have cost a
gigabyte is a sparse file (truncate: no disk, reads as zeros) or a small file whose header claims the size, so the
test stays cheap; each fails on the code before issue 25 (it rendered, or read the gigabyte first).
"""
import base64
import copy
import os
import struct
import zlib

# 16x16 grey baseline JPEG: SOI, APP0, APP1, DQT, SOF0 (16x16, 1 component), DHT, SOS, scan data, EOI.
JPEG = base64.b64decode(
    "/9j/4AAQSkZJRgABAQAAAQABAAD/4QAWRXhpZgAASUkqAAgAAAAAAAAAAAD/2wBDAAEBAQEBAQEBAQEBAQEBAQIBAQEBAQIBAQECAgICAgIC"
    "AgIDAwQDAwMDAwICAwQDAwQEBAQEAgMFBQQEBQQEBAT/wAALCAAQABABAREA/8QAHwAAAQUBAQEBAQEAAAAAAAAAAAECAwQFBgcICQoL/8QA"
    "tRAAAgEDAwIEAwUFBAQAAAF9AQIDAAQRBRIhMUEGE1FhByJxFDKBkaEII0KxwRVS0fAkM2JyggkKFhcYGRolJicoKSo0NTY3ODk6Q0RFRkdI"
    "SUpTVFVWV1hZWmNkZWZnaGlqc3R1dnd4eXqDhIWGh4iJipKTlJWWl5iZmqKjpKWmp6ipqrKztLW2t7i5usLDxMXGx8jJytLT1NXW19jZ2uHi"
    "4+Tl5ufo6erx8vP09fb3+Pn6/9oACAEBAAA/AI/+VLn/AKyTf8PJv+7Ov+FMf8Kd/wDCq/tf+1/+Fp/9OH2P+wv+Xr7V/o5/ypc/9ZJv+Hk3"
    "/dnX/CmP+FO/+FV/a/8Aa/8AwtP/AKcPsf8AYX/L19q/0c/5Uuf+sk3/AA8m/wC7Ov8AhTH/AAp3/wAKr+1/7X/4Wn/04fY/7C/5evtX+jn/"
    "ACpc/wDWSb/h5N/3Z1/wpj/hTv8A4VX9r/2v/wALT/6cPsf9hf8AL19q/wBH/9k=")
GIB = 1 << 30


def png_chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def png(w, h, colour=6, depth=8, rows=None, plte=None, idat=None):
    """A PNG: rows (bytes, filter byte included) default to zeros; idat overrides the compressed data."""
    channels = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[colour]
    if rows is None:
        rows = b"".join(b"\0" + b"\x80" * ((w * channels * depth + 7) // 8) for _ in range(h))
    out = b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, depth, colour, 0, 0, 0))
    if plte is not None:
        out += png_chunk(b"PLTE", plte)
    out += png_chunk(b"IDAT", zlib.compress(rows, 9) if idat is None else idat)
    return out + png_chunk(b"IEND", b"")


def uri_of(data, mime):
    return "data:%s;base64,%s" % (mime, base64.b64encode(data).decode("ascii"))


def textured(image, sampler=None, info=None, material=None):
    """A mutation: one baseColor texture over `image` (an images[] entry), optional sampler and textureInfo fields."""
    def fn(d):
        d["images"] = [image]
        d["textures"] = [dict({"source": 0}, **({"sampler": 0} if sampler is not None else {}))]
        if sampler is not None:
            d["samplers"] = [sampler]
        info_ = dict({"index": 0}, **(info or {}))
        d["materials"] = [material or {"pbrMetallicRoughness": {"baseColorTexture": info_}}]
    return fn


def image_cases(c, case, good, base, gltf_bytes, glb_bytes):
    small = {"uri": uri_of(png(4, 4), "image/png")}
    good("texture_png_data_uri.gltf", textured(small), "a 4x4 PNG texture in a data URI (the control)")
    good("texture_jpeg_data_uri.gltf", textured({"uri": uri_of(JPEG, "image/jpeg")}),
         "a 16x16 JPEG texture in a data URI (the control)")

    # ---- schema: textureInfo, textures, samplers, images (was accepted) ---------------------------------------
    case("texture_index_negative.gltf", textured(small, info={"index": -1}), r"baseColorTexture\.index.*>= 0",
         "baseColorTexture.index -1 (was accepted: rendered untextured)")
    case("texture_index_2e40.gltf", textured(small, info={"index": 1 << 40}), r"baseColorTexture\.index.*2\^31",
         "baseColorTexture.index 2^40 (was accepted: rendered as texture 0)")
    case("texture_index_missing.gltf",
         textured(small, material={"pbrMetallicRoughness": {"baseColorTexture": {"texCoord": 0}}}),
         r"baseColorTexture\.index is required",
         "a textureInfo without index")
    case("texture_texcoord_negative.gltf", textured(small, info={"texCoord": -1}), r"texCoord.*>= 0",
         "textureInfo.texCoord -1")
    case("texture_source_negative.gltf", both(textured(small), lambda d: d["textures"][0].update({"source": -2})),
         r"textures\[0\]\.source.*>= 0", "texture source -2")
    for name, sampler, pattern in [
            ("sampler_wrap_12345", {"wrapS": 12345}, r"wrapS is 12345"),
            ("sampler_wrap_string", {"wrapS": "REPEAT"}, r"wrapS must be an integer"),
            ("sampler_wrap_fraction", {"wrapT": 10497.5}, r"wrapT must be an integer"),
            ("sampler_mag_mipmap", {"magFilter": 9984}, r"magFilter is 9984"),
            ("sampler_min_1", {"minFilter": 1}, r"minFilter is 1")]:
        case(name + ".gltf", textured(small, sampler=sampler), r"samplers\[0\]\." + pattern,
             "sampler %s (was accepted)" % sampler)
    case("occlusion_strength_2.gltf", textured(small, material={"occlusionTexture": {"index": 0, "strength": 2}}),
         r"occlusionTexture\.strength is 2; must be in \[0, 1\]", "occlusionTexture.strength 2 (was clamped)")
    def view_image(mime):
        def fn(d):
            doc, data = base()
            image = png(4, 4)
            d["bufferViews"].append({"buffer": 0, "byteOffset": len(data), "byteLength": len(image)})
            d["buffers"][0]["byteLength"] = len(data) + len(image)
            textured(dict({"bufferView": 2}, **({"mimeType": mime} if mime else {})))(d)
            return data + image
        return fn
    good("image_bufferview.gltf", view_image("image/png"), "a PNG in a bufferView, with its mimeType (the control)")
    case("image_bufferview_no_mime.gltf", view_image(None), r"images\[0\]\.mimeType is required",
         "a bufferView image without mimeType (was accepted)")
    case("image_mime_gif.gltf", textured({"uri": small["uri"], "mimeType": "image/gif"}),
         r"mimeType is \"image/gif\"", "mimeType image/gif")
    case("image_uri_and_view.gltf", textured({"uri": small["uri"], "bufferView": 0, "mimeType": "image/png"}),
         r"both uri and bufferView", "an image with both uri and bufferView")
    case("image_neither.gltf", textured({"name": "nothing"}), r"neither uri nor bufferView", "an image with no data")
    case("texture_transform_not_object.gltf",
         textured(small, info={"extensions": {"KHR_texture_transform": 5}}),
         r"KHR_texture_transform must be an object", "KHR_texture_transform: 5 (was accepted)")

    # ---- bad numbers up front (was: rendered, then 'non-finite values', exit 1) ---------------------------------
    for name, t, pattern in [
            ("transform_scale_1e308", {"scale": [1e308, 1]}, r"scale\[0\] is 1e\+?308"),
            ("transform_offset_1e7", {"offset": [0, 1e7]}, r"offset\[1\] is 1e\+?07|offset\[1\] is 10000000"),
            ("transform_rotation_1e300", {"rotation": 1e300}, r"rotation is 1e\+?300"),
            ("transform_scale_string", {"scale": ["1", 1]}, r"scale\[0\] must be a number")]:
        case(name + ".gltf", textured(small, info={"extensions": {"KHR_texture_transform": t}}),
             r"KHR_texture_transform\." + pattern, "KHR_texture_transform %s" % t)

    # ---- data URIs that are not all base64 ---------------------------------------------------------------------
    doc, data = base()
    d = copy.deepcopy(doc)
    d["buffers"][0]["uri"] = uri_of(data, "application/octet-stream") + "!!!!"
    c.bad("data_uri_trailing_garbage.gltf", gltf_bytes(d, None, embed=False), r"buffers\[0\]\.uri.*not base64",
          "a buffer data URI: its bytes in base64, then '!!!!' (was accepted: decoding stopped there)")
    d["buffers"][0]["uri"] = uri_of(data, "application/octet-stream")[:-4] + "A*AA"
    c.bad("data_uri_inner_garbage.gltf", gltf_bytes(d, None, embed=False), r"buffers\[0\]\.uri.*not base64",
          "a '*' inside a buffer's base64")
    case("image_data_uri_garbage.gltf", textured({"uri": small["uri"] + "@@@@"}), r"images\[0\]\.uri.*not base64",
         "an image data URI with '@@@@' after its base64 (was accepted)")

    # ---- images: truncated, trailing data, headers that lie ------------------------------------------------------
    sos = JPEG.index(b"\xff\xda")
    cut = JPEG[: sos + (len(JPEG) - sos) // 2]
    case("jpeg_truncated_scan.gltf", textured({"uri": uri_of(cut, "image/jpeg")}), r"image 0: truncated JPEG",
         "a JPEG cut halfway through its scan data (was accepted: rendered wrong pixels, exit 0)")
    sof = JPEG.index(b"\xff\xc0")
    lie = JPEG[: sof + 5] + struct.pack(">HH", 8192, 16384) + JPEG[sof + 9:]
    case("jpeg_sof_16384x8192.gltf", textured({"uri": uri_of(lie, "image/jpeg")}),
         r"image 0: JPEG header claims 16384x8192, but [0-9]+ bytes of scan data",
         "a JPEG whose SOF claims 16384x8192 over 533 bytes (was decoded: 2.8 GB resident, 8.7 s)")
    case("jpeg_trailing_data.gltf", textured({"uri": uri_of(JPEG + b"\0" * 64, "image/jpeg")}),
         r"image 0: 64 bytes after the JPEG's end-of-image", "64 bytes after a JPEG's EOI")
    arith = JPEG[:sof + 1] + b"\xc9" + JPEG[sof + 2:]
    case("jpeg_arithmetic.gltf", textured({"uri": uri_of(arith, "image/jpeg")}), r"arithmetic-coded JPEG",
         "an arithmetic-coded frame (SOF9)")
    case("png_trailing_data.gltf", textured({"uri": uri_of(png(4, 4) + b"\0" * 64, "image/png")}),
         r"image 0: 64 bytes after the PNG's IEND", "64 bytes after a PNG's IEND")
    case("png_no_iend.gltf", textured({"uri": uri_of(png(4, 4)[:-12], "image/png")}), r"image 0: truncated PNG",
         "a PNG without IEND")
    bomb = png(16384, 8192, colour=0, idat=zlib.compress(b"\0" * 4096))
    case("png_ihdr_lies.gltf", textured({"uri": uri_of(bomb, "image/png")}),
         r"image 0: PNG header claims 16384x8192, but [0-9]+ bytes of IDAT cannot hold",
         "IHDR claims 16384x8192 grey over 30 bytes of IDAT (deflate expands at most 1032:1)")

    rows = b"".join(b"\0" + bytes([0, 1, 1, 0]) for _ in range(4))
    good("png_palette.gltf", textured({"uri": uri_of(png(4, 4, colour=3, rows=rows, plte=b"\xff\0\0\0\xff\0"),
                                                     "image/png")}), "a palette PNG of 2 entries (the control)")
    rows = b"".join(b"\0" + bytes([0, 1, 5 if y == 2 else 1, 0]) for y in range(4))
    case("png_palette_index_5.gltf", textured({"uri": uri_of(png(4, 4, colour=3, rows=rows, plte=b"\xff\0\0\0\xff\0"),
                                                           "image/png")}),
         r"image 0: PNG palette index 5 past its 2 palette entries",
         "a palette PNG of 2 entries using index 5 (was accepted: rendered)")

    # External files: sparse, so 8 GiB costs nothing on disk; refused from a few header reads.
    with open(os.path.join(c.scenes, "trailing8g.png"), "wb") as f:
        f.write(png(1, 1))
        f.truncate(8 * GIB)
    case("png_file_8gib_trailing.gltf", textured({"uri": "trailing8g.png"}),
         r"image 0 'trailing8g.png' could not be read.*bytes after the PNG's IEND",
         "a 1x1 PNG followed by 8 GiB of zeros (sparse; was read whole: 1.18 GB resident for 1 GiB)")
    with open(os.path.join(c.scenes, "cut.jpg"), "wb") as f:
        f.write(cut)
    case("jpeg_file_truncated.gltf", textured({"uri": "cut.jpg"}),
         r"image 0 'cut.jpg' could not be read.*end-of-image", "an external JPEG cut in its scan data")
    with open(os.path.join(c.scenes, "big8g.bin"), "wb") as f:
        f.write(data)
        f.truncate(8 * GIB)
    d = copy.deepcopy(doc)
    d["buffers"][0]["uri"] = "big8g.bin"
    c.bad("buffer_file_8gib.gltf", gltf_bytes(d, None, embed=False),
          r"the file has 8589934592 bytes, its buffer's byteLength is [0-9]+",
          "an 8 GiB .bin (sparse) declared as %d bytes: refused from its size, before reading (was read whole: "
          "1.17 GB for 1 GiB)" % len(data))
    glb = glb_bytes(doc, data)
    c.add("glb_trailing_3gib.glb", glb, 2, r"the \.glb header's length is [0-9]+ bytes, the file has 3221225472",
          "a .glb followed by 3 GiB of zeros (sparse; was rendered, 2.2 GB resident for 2 GiB)", size=3 * GIB)
    glb_long = glb_bytes(doc, data, total=len(glb) + 4)
    c.bad("glb_chunks_short.glb", glb_long + b"\0" * 4, r"\.glb chunk 2 at byte [0-9]+: truncated chunk header",
          "header length = file length, but the chunks do not tile it (4 bytes after the BIN chunk)")
    glb_many = glb_bytes(doc, data, total=len(glb) + 8 * 80)
    c.bad("glb_80_empty_chunks.glb", glb_many + b"\0" * 8 * 80, r"\.glb chunk 64 .*more than 64 chunks",
          "80 empty chunks after the BIN chunk (fcomb walks at most 64)")

    # ---- one rule for images nobody uses: every listed image must be read and decode --------------------------
    for name, uri, what in [("unused_image_missing.gltf", "missing.png", "a missing file"),
                            ("unused_image_outside.gltf", "../secret.bin", "a file outside the folder"),
                            ("unused_image_link.gltf", "escape_link.bin", "a symlink out of the folder")]:
        case(name, lambda d, u=uri: d.update({"images": [{"uri": u}]}), r"image 0 .* could not be read",
             "an unused image: %s (was ignored, while an unused corrupt one was refused)" % what)
    case("unused_image_corrupt.gltf", lambda d: d.update({"images": [{"uri": "data:image/png;base64,AAAA"}]}),
         r"image 0: not a PNG or JPEG", "an unused image that is not a PNG (refused, as before)")


def both(*fns):
    def fn(d):
        for f in fns:
            f(d)
    return fn
