#!/usr/bin/env python3
"""Writes fcomb's malformed-scene corpus (and the odd-but-valid scenes beside it) into a folder.

    make_corpus.py OUT_DIR

Standard library only, deterministic: the same bytes on every run. Layout:

    OUT_DIR/manifest.tsv      one line per scene: file <TAB> expected exit code <TAB> regex the one-line error must
                              match (case-insensitive; "-" for exit 0) <TAB> what the case is
    OUT_DIR/scenes/*.gltf|glb the scenes; scenes/quad.bin and scenes/sub/quad.bin are legitimate external buffers
    OUT_DIR/secret.bin        a well-formed buffer OUTSIDE the scenes' folder: scenes that reach it must be refused
                              even though its bytes would make a valid mesh

Policy decided here (README "Rendering" and the loader's header say the same): a scene with nothing to draw
(no scenes' nodes, only mesh-less nodes, an empty node list) is an error, exit 2 -- there is no image to make
that the user could want, and silently writing a background-only image hides a broken export.
"""
import base64
import copy
import json
import math
import os
import struct
import sys

FLOAT, UBYTE, USHORT, UINT, BYTE, SHORT = 5126, 5121, 5123, 5125, 5120, 5122

QUAD_POS = [(-1.0, -1.0, 0.0), (1.0, -1.0, 0.0), (1.0, 1.0, 0.0), (-1.0, 1.0, 0.0)]
QUAD_IDX = [0, 1, 2, 0, 2, 3]


def pack_positions(pos):
    return b"".join(struct.pack("<3f", *p) for p in pos)


def pad4(b, fill=b"\0"):
    return b + fill * (-len(b) % 4)


def base(pos=QUAD_POS, idx=QUAD_IDX, index_type=USHORT):
    """A one-quad scene: node 0 -> mesh 0 (POSITION accessor 0, indices accessor 1), material 0, buffer 0."""
    p = pack_positions(pos)
    fmt = {UBYTE: "B", USHORT: "H", UINT: "I"}[index_type]
    i = pad4(struct.pack("<%d%s" % (len(idx), fmt), *idx))
    data = p + i
    # min/max as the validator checks them (the non-finite cases are refused before they matter)
    finite = [c for c in pos if all(math.isfinite(x) for x in c)] or [(0.0, 0.0, 0.0)]
    doc = {
        "asset": {"version": "2.0", "generator": "fcomb tests/corpus/make_corpus.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.3, 0.2, 1.0], "roughnessFactor": 0.4}}],
        "accessors": [
            {"bufferView": 0, "componentType": FLOAT, "count": len(pos), "type": "VEC3",
             "min": [min(c[k] for c in finite) for k in range(3)],
             "max": [max(c[k] for c in finite) for k in range(3)]},
            {"bufferView": 1, "componentType": index_type, "count": len(idx), "type": "SCALAR"},
        ],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": len(p)},
            {"buffer": 0, "byteOffset": len(p), "byteLength": len(i)},
        ],
        "buffers": [{"byteLength": len(data)}],
    }
    return doc, data


def data_uri(data):
    return "data:application/octet-stream;base64," + base64.b64encode(data).decode("ascii")


def gltf_bytes(doc, data, embed=True):
    doc = copy.deepcopy(doc)
    if embed and data is not None and doc.get("buffers") and "uri" not in doc["buffers"][0]:
        doc["buffers"][0]["uri"] = data_uri(data)
    # sort_keys: deterministic; allow_nan stays on so the NaN cases can be written (as the JSON extension NaN).
    return json.dumps(doc, sort_keys=True, indent=1).encode("utf-8")


def glb_bytes(doc, data, json_type=0x4E4F534A, bin_type=0x004E4942, version=2, total=None, json_len=None,
              bin_len=None, magic=b"glTF"):
    j = pad4(json.dumps(doc, sort_keys=True).encode("utf-8"), b" ")
    chunks = struct.pack("<II", len(j) if json_len is None else json_len, json_type) + j
    if data is not None:
        d = pad4(data)
        chunks += struct.pack("<II", len(d) if bin_len is None else bin_len, bin_type) + d
    length = 12 + len(chunks) if total is None else total
    return magic + struct.pack("<II", version, length) + chunks


class Corpus:
    def __init__(self, out):
        self.out = out
        self.scenes = os.path.join(out, "scenes")
        os.makedirs(os.path.join(self.scenes, "sub"), exist_ok=True)
        self.rows = []
        self.names = set()

    def add(self, name, content, expect, pattern, what, size=None):
        """size: extend the file to this many bytes with a hole (sparse: costs no disk, reads as zeros)."""
        assert name not in self.names, name
        assert "\t" not in pattern + what
        self.names.add(name)
        with open(os.path.join(self.scenes, name), "wb") as f:
            f.write(content)
            if size is not None:
                f.truncate(size)
        self.rows.append((name, str(expect), pattern or "-", what))  # "-": no pattern (a tab pair would collapse)

    def bad(self, name, content, pattern, what):
        self.add(name, content, 2, pattern, what)

    def good(self, name, content, what):
        self.add(name, content, 0, "", what)

    def write_manifest(self):
        with open(os.path.join(self.out, "manifest.tsv"), "w", encoding="utf-8") as f:
            f.write("# file\texpect\terror regex\twhat\n")
            for r in self.rows:
                f.write("\t".join(r) + "\n")


def mutate(fn, **base_args):
    doc, data = base(**base_args)
    r = fn(doc)
    if isinstance(r, bytes):  # the mutation returned new buffer bytes
        data = r
    return doc, data


from corpus_schema import hostile_and_schema_cases  # noqa: E402  (the cases added for issue 15)
from corpus_geometry import geometry_cases  # noqa: E402  (sparse accessors and primitive modes, issue 13)
from corpus_images import image_cases  # noqa: E402  (textures, images and memory bounds, issue 25)


def main():
    if len(sys.argv) != 2:
        print("usage: make_corpus.py OUT_DIR", file=sys.stderr)
        return 2
    c = Corpus(sys.argv[1])
    valid_doc, valid_data = base()
    valid_gltf = gltf_bytes(valid_doc, valid_data)
    valid_glb = glb_bytes(valid_doc, valid_data)

    # ---- container and JSON level -------------------------------------------------------------------------------
    c.bad("empty_file.gltf", b"", r"malformed glTF|parse|JSON", "0-byte file")
    c.bad("truncated_json.gltf", valid_gltf[: len(valid_gltf) // 2], r"malformed glTF|JSON|parse",
          "valid .gltf cut in half")
    c.bad("truncated_json_1byte.gltf", valid_gltf[:1], r"malformed glTF|JSON|parse", "just '{'")
    c.bad("not_json.gltf", bytes(range(256)) * 4, r"malformed glTF|JSON|parse", "binary garbage, no magic")
    c.bad("json_array.gltf", b"[1, 2, 3]", r"malformed glTF|object|asset|parse", "JSON that is not an object")
    c.bad("no_asset.gltf", gltf_bytes({k: v for k, v in valid_doc.items() if k != "asset"}, valid_data),
          r"asset|malformed", "required 'asset' missing")
    c.bad("truncated.glb", valid_glb[: len(valid_glb) - 20], r"malformed glTF|length|size|binary|invalid",
          ".glb cut inside its BIN chunk")
    c.bad("truncated_header.glb", valid_glb[:10], r"malformed glTF|length|size|short|binary|invalid",
          ".glb with only 10 bytes of header")
    c.bad("truncated_json_chunk.glb", valid_glb[:40], r"malformed glTF|length|size|binary|invalid|JSON",
          ".glb cut inside its JSON chunk")
    bad_magic = b"glTX" + valid_glb[4:]
    c.bad("bad_magic.glb", bad_magic, r"malformed glTF|JSON|parse", "magic 'glTX': read as text, not JSON")
    c.bad("bad_version.glb", glb_bytes(valid_doc, valid_data, version=1), r"container version 1",
          ".glb header version 1")
    c.bad("bad_total_length.glb", glb_bytes(valid_doc, valid_data, total=1 << 31), r"malformed glTF|length|size|invalid",
          "header claims 2 GiB total length")
    c.bad("bad_json_chunk_length.glb", glb_bytes(valid_doc, valid_data, json_len=0x7FFFFFF0),
          r"malformed glTF|length|size|invalid|chunk", "JSON chunk length past the file")
    c.bad("zero_json_chunk_length.glb", glb_bytes(valid_doc, valid_data, json_len=0),
          r"malformed glTF|length|size|invalid|chunk|JSON", "JSON chunk length 0")
    c.bad("bad_bin_chunk_length.glb", glb_bytes(valid_doc, valid_data, bin_len=1 << 30),
          r"malformed glTF|length|size|invalid|chunk|binary", "BIN chunk length 1 GiB in a small file")
    c.bad("bad_json_chunk_type.glb", glb_bytes(valid_doc, valid_data, json_type=0x12345678),
          r"malformed glTF|chunk|JSON|invalid", "first chunk not of type JSON")
    glb_2g_doc = copy.deepcopy(valid_doc)
    glb_2g_doc["buffers"][0]["byteLength"] = 1 << 31
    c.bad("buffer_2gb.glb", glb_bytes(glb_2g_doc, valid_data), r"malformed glTF|buffer|binary|size|length|invalid",
          "buffer byteLength 2^31 in a .glb with a 64-byte BIN chunk")
    c.bad("buffer_2gb.gltf", gltf_bytes(glb_2g_doc, valid_data), r"malformed glTF|buffer|size|length|mismatch",
          "buffer byteLength 2^31 with a 64-byte data URI")
    big = copy.deepcopy(valid_doc)
    big["buffers"][0]["byteLength"] = 1 << 62
    c.bad("buffer_2e62.gltf", gltf_bytes(big, valid_data), r"malformed glTF|buffer|size|length|mismatch",
          "buffer byteLength 2^62")

    # ---- buffers and URIs ---------------------------------------------------------------------------------------
    def with_uri(uri, length=None):
        d = copy.deepcopy(valid_doc)
        d["buffers"][0]["uri"] = uri
        if length is not None:
            d["buffers"][0]["byteLength"] = length
        return gltf_bytes(d, None, embed=False)

    with open(os.path.join(c.out, "secret.bin"), "wb") as f:
        f.write(valid_data)  # outside scenes/: a perfectly good buffer the loader must still not read
    with open(os.path.join(c.scenes, "quad.bin"), "wb") as f:
        f.write(valid_data)
    with open(os.path.join(c.scenes, "sub", "quad.bin"), "wb") as f:
        f.write(valid_data)
    link = os.path.join(c.scenes, "escape_link.bin")
    if os.path.lexists(link):
        os.remove(link)
    os.symlink(os.path.join("..", "secret.bin"), link)
    for name, target in [("inside_link.bin", "quad.bin"), ("sub_link", "sub")]:  # links that stay inside
        if os.path.lexists(os.path.join(c.scenes, name)):
            os.remove(os.path.join(c.scenes, name))
        os.symlink(target, os.path.join(c.scenes, name))
    n = len(valid_data)
    c.bad("uri_parent_dir.gltf", with_uri("../secret.bin", n), r"outside the scene's folder",
          "buffer URI ../secret.bin: valid bytes, outside the scene's folder")
    c.bad("uri_percent_parent_dir.gltf", with_uri("%2e%2e/secret.bin", n), r"outside the scene's folder",
          "percent-encoded ../secret.bin")
    c.bad("uri_subdir_parent.gltf", with_uri("sub/../../secret.bin", n), r"outside the scene's folder",
          "sub/../../secret.bin")
    c.bad("uri_etc_passwd.gltf", with_uri("../../../../../../../../../../etc/passwd", n),
          r"outside the scene's folder", "../../etc/passwd")
    c.bad("uri_absolute.gltf", with_uri("/etc/passwd", n), r"outside|folder|directory|not found|absolute",
          "absolute /etc/passwd")
    c.bad("uri_symlink_outside.gltf", with_uri("escape_link.bin", n), r"symbolic link",
          "a symlink in the folder that points outside it")
    c.bad("uri_symlink_inside.gltf", with_uri("inside_link.bin", n), r"'inside_link\.bin' is a symbolic link",
          "a symlink to quad.bin beside it: no link is followed, wherever it points (the jail opens each component "
          "with O_NOFOLLOW, so a file swapped for a link between a check and the read cannot escape)")
    c.bad("uri_symlink_folder.gltf", with_uri("sub_link/quad.bin", n), r"'sub_link' is a symbolic link",
          "a path through a symlinked folder inside the scene's folder")
    c.bad("uri_dev_zero.gltf", with_uri("/dev/zero", n), r"outside|folder|directory|not found|absolute|regular",
          "a device file")
    c.bad("uri_missing_file.gltf", with_uri("missing.bin", n), r"not found|missing|buffer",
          "external buffer that does not exist")
    c.bad("uri_wrong_size.gltf", with_uri("quad.bin", n + 4), r"size|mismatch|length",
          "external buffer shorter than its byteLength")
    c.bad("data_uri_not_base64.gltf",
          with_uri("data:application/octet-stream;base64,!!!!not*base64@@@@" + "%" * 60, n),
          r"data|uri|base64|decode|buffer|size", "data URI whose payload is not base64")
    c.bad("data_uri_truncated.gltf", with_uri(data_uri(valid_data)[:-16], n), r"data|uri|size|mismatch|buffer",
          "data URI with its last 12 bytes missing")
    c.bad("data_uri_bad_mime.gltf", with_uri("data:;base64," + base64.b64encode(valid_data).decode(), n),
          r"data|uri|buffer|not found|mime", "data URI without a MIME type")
    c.bad("buffer_no_uri.gltf", gltf_bytes(valid_doc, None, embed=False),
          r"buffer|uri|binary|size|empty|not found", ".gltf buffer without uri (only legal in .glb)")

    # ---- accessors and buffer views -----------------------------------------------------------------------------
    def case(name, fn, pattern, what, expect=2, glb=False, **base_args):
        doc, data = mutate(fn, **base_args)
        content = glb_bytes(doc, data) if glb else gltf_bytes(doc, data)
        c.add(name, content, expect, pattern if expect else "", what)

    def set_(path, value):
        def fn(d):
            o = d
            for k in path[:-1]:
                o = o[k]
            o[path[-1]] = value
        return fn

    case("accessor_offset_out_of_range.gltf", set_(["accessors", 0, "byteOffset"], 4096),
         r"accessor 0.*(range|offset)|byteOffset|accessor", "POSITION byteOffset past its bufferView")
    case("accessor_missing.gltf", set_(["meshes", 0, "primitives", 0, "attributes", "POSITION"], 7),
         r"accessor|POSITION", "POSITION names accessor 7 of 2")
    case("accessor_negative_index.gltf", set_(["meshes", 0, "primitives", 0, "indices"], -5),
         r"accessor|indices|index", "indices = -5")
    case("bufferview_out_of_range.gltf", set_(["bufferViews", 0, "byteLength"], 4096),
         r"bufferView|buffer|range|length", "bufferView longer than its buffer")
    case("bufferview_offset_past_buffer.gltf", set_(["bufferViews", 1, "byteOffset"], 1 << 40),
         r"bufferView|buffer|range|offset", "bufferView byteOffset 2^40")
    case("bufferview_missing.gltf", set_(["accessors", 0, "bufferView"], 9),
         r"bufferView|accessor", "accessor names bufferView 9 of 2")
    case("bufferview_bad_buffer.gltf", set_(["bufferViews", 0, "buffer"], 3),
         r"buffer", "bufferView names buffer 3 of 1")
    case("count_stride_beyond.gltf", set_(["bufferViews", 0, "byteStride"], 40),
         r"range|stride|accessor", "count 4 x byteStride 40 runs past a 48-byte view")
    case("stride_smaller_than_element.gltf", set_(["bufferViews", 0, "byteStride"], 4),
         r"stride|element|accessor", "byteStride 4 for a 12-byte VEC3")
    case("stride_not_multiple_of_4.gltf", set_(["bufferViews", 0, "byteStride"], 13),
         r"stride|malformed|accessor|range", "byteStride 13")
    case("huge_count.gltf", set_(["accessors", 0, "count"], (1 << 62) + 1),
         r"range|count|accessor|malformed", "POSITION count 2^62 + 1")
    case("huge_index_count.gltf", set_(["accessors", 1, "count"], 0xFFFFFFFF),
         r"range|count|accessor|malformed", "indices count 2^32 - 1")
    case("negative_count.gltf", set_(["accessors", 0, "count"], -3),
         r"range|count|accessor|malformed|negative", "POSITION count -3")
    case("zero_vertex.gltf", set_(["accessors", 0, "count"], 0),
         r"count 0|count|vertex|accessor|malformed", "POSITION count 0 (zero-vertex mesh)")
    case("zero_indices.gltf", set_(["accessors", 1, "count"], 0),
         r"count 0|count|indices|accessor|malformed", "index count 0")

    # ---- types ------------------------------------------------------------------------------------------------
    case("position_ubyte.gltf", set_(["accessors", 0, "componentType"], UBYTE),
         r"FLOAT VEC3|componentType|POSITION", "POSITION as UNSIGNED_BYTE")
    case("position_vec2.gltf", set_(["accessors", 0, "type"], "VEC2"),
         r"FLOAT VEC3|type|POSITION", "POSITION as VEC2")
    case("position_bad_component_type.gltf", set_(["accessors", 0, "componentType"], 9999),
         r"componentType|malformed|POSITION|accessor", "componentType 9999")
    case("position_bad_type_string.gltf", set_(["accessors", 0, "type"], "VEC7"),
         r"type|malformed|POSITION|accessor", "type 'VEC7'")
    case("indices_float.gltf", set_(["accessors", 1, "componentType"], FLOAT),
         r"unsigned SCALAR|componentType|index", "indices as FLOAT")
    case("indices_signed_short.gltf", set_(["accessors", 1, "componentType"], SHORT),
         r"unsigned SCALAR|componentType|index", "indices as SHORT")
    case("indices_vec3.gltf", set_(["accessors", 1, "type"], "VEC3"),
         r"unsigned SCALAR|type|index", "indices as VEC3")
    case("normal_vec4.gltf", lambda d: d["meshes"][0]["primitives"][0]["attributes"].update({"NORMAL": 1}),
         r"FLOAT VEC3|NORMAL", "NORMAL pointing at the uint16 index accessor")

    # ---- index values and topology ----------------------------------------------------------------------------
    case("index_past_vertex_count.gltf", lambda d: None, r"past the vertex count|index",
         "index 4 with 4 vertices", idx=[0, 1, 2, 0, 2, 4])
    case("index_0xffffffff.gltf", lambda d: None, r"past the vertex count|index",
         "uint32 index 2^32 - 1", idx=[0, 1, 2, 0, 2, 0xFFFFFFFF], index_type=UINT)
    case("index_count_not_multiple_of_3.gltf", lambda d: None, r"multiple of 3|indices",
         "5 indices", idx=[0, 1, 2, 0, 2])
    case("non_indexed_not_multiple_of_3.gltf", lambda d: d["meshes"][0]["primitives"][0].pop("indices"),
         r"multiple of 3|indices", "4 vertices, no indices")
    case("mode_invalid.gltf", set_(["meshes", 0, "primitives", 0, "mode"], 77), r"mode|triangles|malformed",
         "mode 77")
    case("missing_position.gltf", set_(["meshes", 0, "primitives", 0, "attributes"], {"NORMAL": 0}),
         r"POSITION", "primitive without POSITION")
    case("mesh_missing.gltf", set_(["nodes", 0, "mesh"], 5), r"mesh 5|mesh", "node names mesh 5 of 1")
    case("mesh_no_primitives.gltf", set_(["meshes", 0, "primitives"], []),
         r"primitive|no triangles|mesh|malformed", "mesh with no primitives, the only mesh")
    case("material_missing.gltf", set_(["meshes", 0, "primitives", 0, "material"], 4), r"material 4|material",
         "primitive names material 4 of 1")

    # ---- values -----------------------------------------------------------------------------------------------
    nan, inf = float("nan"), float("inf")
    case("nan_position.gltf", lambda d: None, r"not finite|POSITION", "NaN in a position",
         pos=[(-1, -1, 0), (1, nan, 0), (1, 1, 0), (-1, 1, 0)])
    case("inf_position.gltf", lambda d: None, r"not finite|POSITION", "+inf in a position",
         pos=[(-1, -1, 0), (1, -1, 0), (inf, 1, 0), (-1, 1, 0)])
    case("neg_inf_position.glb", lambda d: None, r"not finite|POSITION", "-inf in a position (.glb)", glb=True,
         pos=[(-1, -1, -inf), (1, -1, 0), (1, 1, 0), (-1, 1, 0)])
    case("nan_base_color.gltf", set_(["materials", 0, "pbrMetallicRoughness", "baseColorFactor"], [nan, 0.3, 0.2, 1]),
         r"baseColorFactor|malformed|JSON|parse", "NaN baseColorFactor (written as the non-JSON literal NaN)")
    case("inf_base_color.gltf",
         set_(["materials", 0, "pbrMetallicRoughness", "baseColorFactor"], [0.8, inf, 0.2, 1]),
         r"baseColorFactor|malformed|JSON|parse", "baseColorFactor with Infinity (non-JSON literal)")
    overflow = gltf_bytes(valid_doc, valid_data).replace(b'"roughnessFactor": 0.4', b'"roughnessFactor": 1e999')
    assert b"1e999" in overflow
    c.bad("overflow_roughness.gltf", overflow, r"roughnessFactor|malformed|number|JSON",
          "roughnessFactor 1e999 (valid JSON, overflows double to inf)")
    overflow = gltf_bytes(valid_doc, valid_data).replace(b"0.8,", b"-1e999,", 1)
    assert b"-1e999" in overflow
    c.bad("overflow_base_color.gltf", overflow, r"baseColorFactor|malformed|number|JSON",
          "baseColorFactor -1e999 (valid JSON, -inf)")
    case("nan_roughness.gltf", set_(["materials", 0, "pbrMetallicRoughness", "roughnessFactor"], nan),
         r"roughnessFactor|malformed|JSON|parse", "roughnessFactor NaN literal")
    case("shininess_string.gltf", set_(["materials", 0, "extras"], {"fcomb": {"shininess": "high"}}),
         r"shininess", "extras.fcomb.shininess as a string")
    case("shininess_zero.gltf", set_(["materials", 0, "extras"], {"fcomb": {"shininess": 0}}),
         r"shininess|n must|domain|\[1, 10000\]|range", "extras.fcomb.shininess 0")
    case("shininess_negative.gltf", set_(["materials", 0, "extras"], {"fcomb": {"shininess": -40}}),
         r"shininess|n must|domain|\[1, 10000\]|range", "extras.fcomb.shininess -40")
    case("model_unknown.gltf", set_(["materials", 0, "extras"], {"fcomb": {"model": "f_cube"}}),
         r"model|f_cube", "extras.fcomb.model unknown")
    tr = gltf_bytes(*mutate(set_(["nodes", 0, "translation"], [0, 0, 12345]))).replace(b"12345", b"1e999")
    c.bad("translation_overflow.gltf", tr, r"translation|finite", "node translation 1e999 (inf)")
    case("matrix_15.gltf", set_(["nodes", 0, "matrix"], [1.0] * 15), r"matrix|malformed", "node matrix of 15 numbers")
    case("rotation_zero.gltf", set_(["nodes", 0, "rotation"], [0, 0, 0, 0]), r"rotation|quaternion",
         "zero quaternion")
    case("scale_overflow_product.gltf", lambda d: d.update({"nodes": [
        {"children": [1], "scale": [1e200, 1e200, 1e200]}, {"mesh": 0, "scale": [1e200, 1e200, 1e200]}]}),
        r"transform|finite|scale", "parent and child scale 1e200: the world transform overflows to inf")

    # ---- hierarchy and scenes ---------------------------------------------------------------------------------
    case("cyclic_nodes.gltf", lambda d: d.update({"nodes": [{"mesh": 0, "children": [1]}, {"children": [0]}]}),
         r"cycle|ancestor", "node 0 -> 1 -> 0")
    case("self_child.gltf", set_(["nodes", 0, "children"], [0]), r"cycle|ancestor", "node 0 is its own child")
    case("cycle_no_scenes.gltf", lambda d: (d.pop("scenes"), d.pop("scene"),
                                            d.update({"nodes": [{"mesh": 0, "children": [1]}, {"children": [0]}]})),
         r"cycle|ancestor|no triangles|nothing", "a cycle with no scenes: every node is someone's child")
    case("deep_hierarchy.gltf", lambda d: d.update(
        {"nodes": [{"children": [k + 1]} for k in range(2000)] + [{"mesh": 0}]}),
         r"deeper|depth|hierarchy", "a 2001-node chain (stack depth)")
    case("dag_explosion.gltf", lambda d: d.update(
        {"nodes": [{"children": [k + 1, k + 1]} for k in range(40)] + [{"mesh": 0}]}),
         r"more than one parent", "40 nodes that each list the next twice: 2^40 paths (was a hang)")
    case("shared_child.gltf", lambda d: d.update({"nodes": [{"children": [2]}, {"children": [2]}, {"mesh": 0}],
                                                  "scenes": [{"nodes": [0, 1]}]}),
         r"more than one parent", "node 2 has two parents")
    case("root_listed_twice.gltf", set_(["scenes", 0, "nodes"], [0, 0]), r"more than one parent",
         "the scene lists node 0 twice")
    case("child_missing.gltf", set_(["nodes", 0, "children"], [42]), r"node 42|node|malformed",
         "child node 42 of 1")
    case("scene_node_missing.gltf", set_(["scenes", 0, "nodes"], [3]), r"node 3|node|malformed",
         "scene names node 3 of 1")
    case("default_scene_missing.gltf", set_(["scene"], 7), r"scene 7|scene|malformed", "default scene 7 of 1")
    case("empty_scene.gltf", lambda d: d["scenes"][0].pop("nodes"), r"no triangles|nothing to draw",
         "the scene has no nodes (policy: an error)")
    case("only_meshless_nodes.gltf", lambda d: d.update({"nodes": [{"name": "empty"}]}),
         r"no triangles|nothing to draw", "one node without a mesh and nothing else (policy: an error)")
    case("singular_only.gltf", set_(["nodes", 0, "scale"], [0, 0, 0]), r"no triangles|nothing to draw",
         "the only mesh node has scale 0 (skipped with a warning, then nothing to draw)")
    case("camera_yfov_zero.gltf", lambda d: (d["nodes"].append({"camera": 0, "translation": [0, 0, 5]}),
                                             d["scenes"][0]["nodes"].append(1),
                                             d.update({"cameras": [{"type": "perspective", "perspective": {
                                                 "yfov": 0.0, "znear": 0.1}}]})),
         r"yfov|camera", "camera yfov 0")
    case("light_negative_intensity.gltf", lambda d: (
        d.update({"extensionsUsed": ["KHR_lights_punctual"],
                  "extensions": {"KHR_lights_punctual": {"lights": [{"type": "directional", "intensity": -1}]}}}),
        d["nodes"][0].update({"extensions": {"KHR_lights_punctual": {"light": 0}}})),
        r"intensity|light", "light intensity -1")
    case("light_missing.gltf", lambda d: (
        d.update({"extensionsUsed": ["KHR_lights_punctual"]}),
        d["nodes"][0].update({"extensions": {"KHR_lights_punctual": {"light": 3}}})),
        r"light 3|light", "node names light 3 of 0")

    # ---- odd but valid: must render (exit 0) ----------------------------------------------------------------
    def good(name, fn, what, glb=False, **base_args):
        case(name, fn, "", what, expect=0, glb=glb, **base_args)

    good("valid_quad.gltf", lambda d: None, "the base scene every malformed case mutates")
    c.good("valid_quad.glb", valid_glb, "the base scene as .glb")
    good("no_material.gltf", lambda d: d["meshes"][0]["primitives"][0].pop("material"),
         "primitive without material (glTF default material)")
    good("no_materials_array.gltf", lambda d: (d.pop("materials"), d["meshes"][0]["primitives"][0].pop("material")),
         "no materials array at all")
    good("no_scenes.gltf", lambda d: (d.pop("scenes"), d.pop("scene")), "no scenes: every root node is drawn")
    good("node_without_mesh.gltf", lambda d: d.update({"nodes": [{"children": [1, 2]}, {"name": "empty"},
                                                                 {"mesh": 0}]}),
         "a mesh-less parent and sibling beside the mesh node")
    good("degenerate_triangles.gltf", lambda d: None, "every triangle has zero area (collinear and repeated)",
         pos=[(0, 0, 0), (1, 1, 1), (2, 2, 2), (0, 0, 0)], idx=[0, 1, 2, 3, 3, 3])
    good("some_degenerate.gltf", lambda d: None, "one real triangle and one collapsed to a point",
         idx=[0, 1, 2, 3, 3, 3])
    good("non_indexed.gltf", lambda d: (d["meshes"][0]["primitives"][0].pop("indices"),
                                        d["accessors"][0].update({"count": 3})),
         "no indices: vertices 0..2 taken in order")
    good("ubyte_indices.gltf", lambda d: None, "UNSIGNED_BYTE indices", index_type=UBYTE)
    good("uint_indices.glb", lambda d: None, "UNSIGNED_INT indices (.glb)", index_type=UINT, glb=True)
    # Positions interleaved with a 4-byte pad (stride 16): the last element ends exactly at the view's end.
    inter = b"".join(struct.pack("<3f", *p) + b"\xAA\xAA\xAA\xAA" for p in QUAD_POS)[:-4]
    idx_bytes = pad4(struct.pack("<6H", *QUAD_IDX))
    d_inter = copy.deepcopy(valid_doc)
    d_inter["bufferViews"] = [{"buffer": 0, "byteOffset": 0, "byteLength": len(inter), "byteStride": 16},
                              {"buffer": 0, "byteOffset": 60, "byteLength": len(idx_bytes)}]
    data_inter = inter + b"\0" * (60 - len(inter)) + idx_bytes
    d_inter["buffers"] = [{"byteLength": len(data_inter)}]
    c.good("interleaved_stride.gltf", gltf_bytes(d_inter, data_inter),
           "byteStride 16, last element ends exactly at the view's end (44 bytes)")
    good("zero_scale_sibling.gltf", lambda d: d.update({"nodes": [{"children": [1, 2]}, {"mesh": 0, "scale": [0, 0, 0]},
                                                                  {"mesh": 0}]}),
         "one instance with scale 0 (skipped, warned) beside a normal one")
    d_n, data_n = base()
    normals = pack_positions([(0, 0, 5)] * 4)  # length 5: not unit, regenerated with a warning
    d_n["accessors"].append({"bufferView": 2, "componentType": FLOAT, "count": 4, "type": "VEC3"})
    d_n["bufferViews"].append({"buffer": 0, "byteOffset": len(data_n), "byteLength": len(normals)})
    d_n["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 2
    d_n["buffers"][0]["byteLength"] = len(data_n) + len(normals)
    c.good("bad_normals_regenerated.gltf", gltf_bytes(d_n, data_n + normals),
           "NORMAL of length 5 (warned, regenerated)")
    good("orthographic_camera.gltf", lambda d: (d["nodes"].append({"camera": 0, "translation": [0, 0, 5]}),
                                                d["scenes"][0]["nodes"].append(1),
                                                d.update({"cameras": [{"type": "orthographic", "orthographic": {
                                                    "xmag": 1, "ymag": 1, "znear": 0.1, "zfar": 10}}]})),
         "an orthographic camera (skipped: auto-framed)")
    good("perspective_camera_and_light.gltf", lambda d: (
        d["nodes"].append({"camera": 0, "translation": [0, 0, 5],
                           "extensions": {"KHR_lights_punctual": {"light": 0}}}),
        d["scenes"][0]["nodes"].append(1),
        d.update({"cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1}}],
                  "extensionsUsed": ["KHR_lights_punctual"],
                  "extensions": {"KHR_lights_punctual": {"lights": [{"type": "point", "intensity": 20}]}}})),
        "file camera and a point light on the same node")
    good("default_scene_1.gltf", lambda d: d.update({"scene": 1, "scenes": [{}, {"nodes": [0]}]}),
         "two scenes, the default one (1) has the mesh")
    good("unused_broken_accessor.gltf", lambda d: d["accessors"].append(
        {"bufferView": 1, "componentType": FLOAT, "count": 1000, "type": "MAT4"}),
         "an accessor nobody uses is out of range (not read, so not an error)")
    good("tiny_coordinates.gltf", lambda d: None, "a quad 1e-20 across",
         pos=[(x * 1e-20, y * 1e-20, z) for x, y, z in QUAD_POS])
    good("large_coordinates.gltf", lambda d: None, "a quad 1e6 across, float32-safe",
         pos=[(x * 1e6, y * 1e6, z) for x, y, z in QUAD_POS])
    good("external_buffer.gltf", lambda d: d["buffers"][0].update({"uri": "quad.bin"}),
         "buffer in a file beside the scene")
    good("external_buffer_subdir.gltf", lambda d: d["buffers"][0].update({"uri": "sub/quad.bin"}),
         "buffer in a subfolder of the scene's folder")
    good("external_buffer_dot_segments.gltf", lambda d: d["buffers"][0].update({"uri": "./sub/../quad.bin"}),
         "'./sub/../quad.bin' stays inside the folder")
    good("shininess_extras.gltf", set_(["materials", 0, "extras"], {"fcomb": {"shininess": 200, "model": "f_kub"}}),
         "extras.fcomb.shininess and model")
    case("broken_texture_image.gltf", lambda d: d.update({
        "images": [{"uri": "data:image/png;base64,AAAA"}], "textures": [{"source": 0}],
        "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]}),
         "image 0: not a PNG or JPEG", "a texture whose image is not a PNG or JPEG (images are decoded)")
    good("huge_position.gltf", lambda d: None,
         "positions of +-3e38: finite float32, so valid glTF; the GPU overflows to an empty image, never NaN pixels",
         pos=[(-3e38, -3e38, 0), (3e38, -3e38, 0), (3e38, 3e38, 0), (-3e38, 3e38, 0)])
    hostile_and_schema_cases(c, case, good, set_, gltf_bytes=gltf_bytes, base=base)
    geometry_cases(c, base, gltf_bytes, pack_positions)
    image_cases(c, case, good, base, gltf_bytes, glb_bytes)
    c.write_manifest()
    bad = sum(1 for r in c.rows if r[1] == "2")
    print("make_corpus: %d scenes (%d malformed, %d valid) in %s" % (len(c.rows), bad, len(c.rows) - bad, c.out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
