"""Sparse accessors, accessors without a bufferView and primitive modes (issue 13), as malformed-scene corpus cases.

Called by make_corpus.py. The valid cases are written to pass the Khronos glTF-Validator too (min/max match the
values the sparse substitution gives), so the validator oracle (validator_oracle.sh) holds them to "renders".
Shapes follow the Khronos samples SimpleSparseAccessor (a base plus displaced vertices) and
TriangleWithoutIndices (no indices accessor); the files are written here.
"""
import copy
import struct

FLOAT, UBYTE, USHORT, UINT = 5126, 5121, 5123, 5125
ZERO_ACCESSOR_LIMIT = 1 << 20  # kMaxZeroAccessorElements in host/scene/gltf_accessor.hpp


def geometry_cases(c, base, gltf_bytes, pack_positions):
    def add(name, fn, expect, pattern, what, **base_args):
        doc, data = base(**base_args)
        data = fn(doc, data) or data
        c.add(name, gltf_bytes(doc, data), expect, pattern if expect else "", what)

    def view(doc, data, blob, **extra):
        """Appends `blob` as a new 4-byte aligned bufferView; returns (its index, the new buffer bytes)."""
        data = data + b"\0" * (-len(data) % 4)
        doc["bufferViews"].append(dict({"buffer": 0, "byteOffset": len(data), "byteLength": len(blob)}, **extra))
        data += blob
        doc["buffers"][0]["byteLength"] = len(data)
        return len(doc["bufferViews"]) - 1, data

    def sparse(indices, values, index_type=USHORT, index_view=None, value_view=None, count=None, no_base=False):
        """POSITION (accessor 0) gets sparse `indices` / `values` (lists of vec3); view extras per dict."""
        def fn(doc, data):
            fmt = {UBYTE: "B", USHORT: "H", UINT: "I"}[index_type]
            iv, data = view(doc, data, struct.pack("<%d%s" % (len(indices), fmt), *indices), **(index_view or {}))
            vv, data = view(doc, data, pack_positions(values), **(value_view or {}))
            acc = doc["accessors"][0]
            acc["sparse"] = {"count": len(indices) if count is None else count,
                             "indices": {"bufferView": iv, "componentType": index_type},
                             "values": {"bufferView": vv}}
            if no_base:
                acc.pop("bufferView")
            return data
        return fn

    inside = [(0.5, -1.0, 0.0), (-1.0, 0.5, 0.0)]  # inside the quad's min/max, so those stay right
    add("sparse_accessor.gltf", sparse([1, 3], inside), 0, "", "sparse POSITION over a base (SimpleSparseAccessor)")
    add("sparse_ubyte_indices.gltf", sparse([0, 2], inside, UBYTE), 0, "", "sparse indices UNSIGNED_BYTE")
    add("sparse_uint_indices.gltf", sparse([0, 1], inside, UINT), 0, "", "sparse indices UNSIGNED_INT")
    quad = [(-1.0, -1.0, 0.0), (1.0, -1.0, 0.0), (1.0, 1.0, 0.0), (-1.0, 1.0, 0.0)]
    add("sparse_no_base.gltf", sparse([0, 1, 2, 3], quad, no_base=True), 0, "",
        "sparse POSITION without a bufferView: every vertex from the sparse values")

    def sparse_indices(doc, data):  # the index accessor's last triangle rewritten by a sparse part
        iv, data = view(doc, data, struct.pack("<3B", 3, 4, 5))
        vv, data = view(doc, data, struct.pack("<3H", 3, 2, 0))
        doc["accessors"][1]["sparse"] = {"count": 3, "indices": {"bufferView": iv, "componentType": UBYTE},
                                         "values": {"bufferView": vv}}
        return data
    add("sparse_index_accessor.gltf", sparse_indices, 0, "", "sparse over the indices accessor")

    def no_view(doc, data):
        doc["accessors"][0].pop("bufferView")
        doc["accessors"][0].update({"min": [0.0, 0.0, 0.0], "max": [0.0, 0.0, 0.0]})
    add("accessor_no_bufferview.gltf", no_view, 0, "", "POSITION without bufferView: all zeros (degenerate)")

    def zero_limit(doc, data):
        no_view(doc, data)
        doc["accessors"][0]["count"] = ZERO_ACCESSOR_LIMIT + 1
    add("accessor_no_bufferview_over_limit.gltf", zero_limit, 2, r"limit for zero-filled accessors is 1048576",
        "POSITION without bufferView, 2^20 + 1 elements (fcomb's limit)")

    add("sparse_indices_not_increasing.gltf", sparse([3, 1], inside), 2, r"sparse indices.*must strictly increase",
        "sparse indices 3, 1")
    add("sparse_indices_repeated.gltf", sparse([1, 1], inside), 2, r"sparse indices.*must strictly increase",
        "sparse indices 1, 1")
    add("sparse_index_past_count.gltf", sparse([1, 4], inside), 2, r"sparse indices: index 4.*count 4",
        "sparse index 4 of a 4-element accessor")
    add("sparse_count_past_count.gltf", sparse([0, 1, 2, 3, 3], inside * 2 + [inside[0]]), 2,
        r"sparse\.count is 5, above the accessor's count 4", "sparse count 5 > count 4")
    add("sparse_count_past_indices_view.gltf", sparse([1, 3], inside, count=3), 2,
        r"sparse indices \(offset 0, 3 elements.*out of range", "sparse count 3, indices view of 2")
    add("sparse_values_view_short.gltf", sparse([1, 3], inside[:1]), 2,
        r"sparse values \(offset 0, 2 elements.*out of range", "2 sparse values in a 12-byte view")
    add("sparse_indices_view_stride.gltf", sparse([1, 3], inside, index_view={"byteStride": 4}), 2,
        r"defines byteStride or target", "sparse indices bufferView with byteStride")
    add("sparse_values_view_target.gltf", sparse([1, 3], inside, value_view={"target": 34962}), 2,
        r"defines byteStride or target", "sparse values bufferView with target ARRAY_BUFFER")

    def sparse_offset(doc, data):
        data = sparse([1, 3], inside)(doc, data)
        doc["accessors"][0]["sparse"]["values"]["byteOffset"] = 1 << 31
        return data
    add("sparse_values_offset_2e31.gltf", sparse_offset, 2, r"byteOffset is 2147483648; fcomb's limit is 2\^31 - 1",
        "sparse values byteOffset 2^31 (tinygltf holds it in an int)")

    # ---- primitive modes (§3.7.2.1) ---------------------------------------------------------------------------
    def mode(m, indexed=True):
        def fn(doc, data):
            doc["meshes"][0]["primitives"][0]["mode"] = m
            if not indexed:
                doc["meshes"][0]["primitives"][0].pop("indices")
        return fn
    strip = [(-1.0, -1.0, 0.0), (1.0, -1.0, 0.0), (-1.0, 1.0, 0.0), (1.0, 1.0, 0.0)]  # zigzag order
    add("mode_triangle_strip.gltf", mode(5), 0, "", "TRIANGLE_STRIP, indexed", idx=[0, 1, 3, 2])
    add("mode_triangle_strip_no_indices.gltf", mode(5, False), 0, "", "TRIANGLE_STRIP without indices",
        pos=strip)
    add("mode_triangle_fan.gltf", mode(6), 0, "", "TRIANGLE_FAN, indexed", idx=[0, 1, 2, 3])
    add("mode_triangle_fan_no_indices.gltf", mode(6, False), 0, "", "TRIANGLE_FAN without indices")
    add("mode_strip_two_vertices.gltf", mode(5), 2, r"TRIANGLE_STRIP of 2 vertices has no triangle",
        "TRIANGLE_STRIP of 2 indices", idx=[0, 1])
    for m, name in [(0, "points"), (1, "lines"), (2, "line_loop"), (3, "line_strip")]:
        add("mode_%s.gltf" % name, mode(m), 2, r"no triangles to draw \(every primitive is skipped: %s is not drawn"
            % name.upper(),
            "only a %s primitive: nothing to draw" % name.upper())

        def beside(doc, data, m=m):
            prim = copy.deepcopy(doc["meshes"][0]["primitives"][0])
            prim["mode"] = m
            doc["meshes"][0]["primitives"].append(prim)
        add("mode_%s_beside_triangles.gltf" % name, beside, 0, "",
            "a %s primitive beside a triangle one (skipped, warned)" % name.upper())

    def no_position_beside(doc, data):  # the spec: a primitive without POSITION SHOULD be skipped
        nv, data = view(doc, data, pack_positions([(0.0, 0.0, 1.0)] * 4))
        doc["accessors"].append({"bufferView": nv, "componentType": FLOAT, "count": 4, "type": "VEC3"})
        doc["meshes"][0]["primitives"].append({"attributes": {"NORMAL": len(doc["accessors"]) - 1}, "indices": 1})
        return data
    add("position_missing_beside_triangles.gltf", no_position_beside, 0, "",
        "a primitive with NORMAL but no POSITION beside a triangle one (skipped, warned)")
