"""Hostile JSON structure and the glTF 2.0 schema's rules (issue 15), as malformed-scene corpus cases.

Called by make_corpus.py. Every rule host/scene/gltf_schema_check.cpp enforces has a bad case here whose pattern
names the property; "(was accepted)" in a description marks the ones fcomb rendered before that check existed
(tinygltf coerced, dropped or defaulted the value). The odd-but-valid cases sit exactly on a bound the schema
allows, so a check that is off by one (> for >=) fails them.
"""
import math
import struct

DEPTH_LIMIT = 64  # kMaxJsonDepth in host/scene/gltf_json_bounds.hpp
SIZE_LIMIT = 64 << 20  # kMaxJsonBytes
VALUE_LIMIT = 4000000  # kMaxJsonValues


def hostile_and_schema_cases(c, case, good, set_, gltf_bytes, base):
    nesting_cases(c, gltf_bytes, base)
    schema_cases(case, good, set_)


def pop_(path):
    def fn(d):
        o = d
        for k in path[:-1]:
            o = o[k]
        o.pop(path[-1])
    return fn


def both(*fns):
    def fn(d):
        for f in fns:
            f(d)
    return fn


def with_light(light, **node_ext):
    """A second node carrying light 0 (and any extra node fields), beside the mesh node."""
    def fn(d):
        d["extensionsUsed"] = ["KHR_lights_punctual"]
        d["extensions"] = {"KHR_lights_punctual": {"lights": [light]}}
        d["nodes"].append(dict({"translation": [0, 0, 5], "extensions": {"KHR_lights_punctual": {"light": 0}}},
                               **node_ext))
        d["scenes"][0]["nodes"].append(len(d["nodes"]) - 1)
    return fn


def with_camera(camera):
    def fn(d):
        d["cameras"] = [camera]
        d["nodes"].append({"camera": 0, "translation": [0, 0, 5]})
        d["scenes"][0]["nodes"].append(len(d["nodes"]) - 1)
    return fn


def perspective(**p):
    return {"type": "perspective", "perspective": dict({"yfov": 0.8, "znear": 0.1}, **p)}


def orthographic(**p):
    return {"type": "orthographic", "orthographic": dict({"xmag": 1, "ymag": 1, "znear": 0.1, "zfar": 10}, **p)}


def second_node(**fields):
    """A second root node with the given fields beside the mesh node (so the scene still has something to draw)."""
    def fn(d):
        d["nodes"].append(fields)
        d["scenes"][0]["nodes"].append(len(d["nodes"]) - 1)
    return fn


def nesting_cases(c, gltf_bytes, base):
    doc, data = base()
    text = gltf_bytes(doc, data)
    anchor = b'"asset": {'
    assert text.count(anchor) == 1

    def in_extras(value):  # value: raw JSON text, spliced into asset.extras (Python's json would recurse on it)
        return text.replace(anchor, anchor + b'"extras": ' + value + b", ")

    def arrays(n):
        return b"[" * n + b"]" * n

    # root { asset { extras [ ... : n arrays in asset.extras nest 2 + n deep.
    c.bad("deep_nesting_extras.gltf", in_extras(arrays(100000)), r"nests .* deeper than .* limit of 64",
          "100000 nested arrays in asset.extras (was a segmentation fault: tinygltf recursed once per level)")
    c.bad("deep_nesting_60kb.gltf", in_extras(arrays(30000)), r"nests .* deeper than .* limit of 64",
          "30000 nested arrays (under the fuzzer's 64 KiB max_len, so it is a whole seed there; was a crash)")
    c.bad("deep_nesting_objects.gltf", in_extras(b'{"a": ' * 50000 + b"0" + b"}" * 50000),
          r"nests .* deeper than .* limit of 64", "50000 nested objects in asset.extras (was a crash)")
    c.bad("nesting_one_over.gltf", in_extras(arrays(DEPTH_LIMIT - 1)), r"nests .* deeper than .* limit of 64",
          "nesting depth 65, one over the limit (was accepted)")
    c.good("nesting_at_limit.gltf", in_extras(arrays(DEPTH_LIMIT - 2)), "nesting depth exactly 64: accepted")
    tricky = b'"\\\\\\"' + b"[{" * 5000 + b'\\"\\\\"'  # "\\\"[{[{...\"\\": escaped backslashes and quotes
    c.good("brackets_in_strings.gltf", in_extras(b'{"s": ' + tricky + b', ' + tricky + b': 1}'),
           "10000 brackets inside strings with escaped quotes and backslashes (not nesting)")
    unbalanced = in_extras(b"]]]]" + arrays(3))
    c.bad("unbalanced_closers.gltf", unbalanced, r"malformed glTF .*JSON", "stray closing brackets: a JSON error")

    c.bad("json_too_many_values.gltf", in_extras(b"[" + b"0," * VALUE_LIMIT + b"0]"),
          r"more than fcomb's limit of 4000000 values",
          "4 000 001 numbers in asset.extras, 8 MB (was accepted: 0.9 GB resident and 8 s for 4 Mi of them)")

    # The .glb's JSON chunk is what is scanned (the BIN chunk may hold any bytes, brackets included).
    json_text = in_extras(arrays(50000))
    j = json_text + b" " * (-len(json_text) % 4)
    d = data + b"\0" * (-len(data) % 4)
    body = struct.pack("<II", len(j), 0x4E4F534A) + j + struct.pack("<II", len(d), 0x004E4942) + d
    c.bad("deep_nesting.glb", b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body,
          r"nests .* deeper than .* limit of 64", "50000 nested arrays in a .glb's JSON chunk (was a crash)")

    # Size: refused from the file's size (or the .glb header) before anything is read. Sparse files: no disk used.
    c.add("json_over_size_limit.gltf", text, 2, r"over fcomb's limit of 64 MiB",
          "a 64 MiB + 1 byte .gltf: valid JSON, then zeros (was accepted)", size=SIZE_LIMIT + 1)
    glb_len = SIZE_LIMIT + 4
    c.add("json_chunk_over_size_limit.glb", b"glTF" + struct.pack("<IIII", 2, 20 + glb_len, glb_len, 0x4E4F534A), 2,
          r"over fcomb's limit of 64 MiB", ".glb whose JSON chunk is 64 MiB + 4 bytes", size=20 + glb_len)


def schema_cases(case, good, set_):
    acc0, bv0, prim, mat = ["accessors", 0], ["bufferViews", 0], ["meshes", 0, "primitives", 0], ["materials", 0]
    pbr = mat + ["pbrMetallicRoughness"]
    sparse = {"count": 1, "indices": {"bufferView": 1, "componentType": 5123}, "values": {"bufferView": 0}}
    W = " (was accepted)"

    # ---- asset.schema.json; specification 3.2 "Asset" -----------------------------------------------------------
    case("asset_version_1.gltf", set_(["asset", "version"], "1.0"), r"asset\.version .*glTF 2\.x", "version 1.0" + W)
    case("asset_version_3.gltf", set_(["asset", "version"], "3.0"), r"asset\.version .*glTF 2\.x", "version 3.0" + W)
    case("asset_version_no_minor.gltf", set_(["asset", "version"], "2"), r"asset\.version .*MAJOR\.MINOR",
         "version '2' breaks the pattern ^[0-9]+\\.[0-9]+$" + W)
    case("asset_version_number.gltf", set_(["asset", "version"], 2.0), r"asset\.version .*MAJOR\.MINOR",
         "version as the number 2.0")
    case("asset_version_missing.gltf", set_(["asset"], {"generator": "x"}), r"asset\.version is required",
         "asset without version")
    case("asset_min_version_2_1.gltf", set_(["asset"], {"version": "2.1", "minVersion": "2.1"}),
         r"asset\.minVersion .*2\.0", "minVersion 2.1: needs a newer loader than glTF 2.0" + W)
    case("asset_min_version_malformed.gltf", set_(["asset"], {"version": "2.0", "minVersion": "2.0.1"}),
         r"asset\.minVersion .*MAJOR\.MINOR", "minVersion '2.0.1' breaks the pattern" + W)
    good("asset_version_2_1.gltf", set_(["asset", "version"], "2.1"), "version 2.1 without minVersion (a 2.x file)")
    good("asset_min_version_2_0.gltf", set_(["asset", "minVersion"], "2.0"), "minVersion 2.0")

    # ---- glTF.schema.json; specification 3.12 "Specifying Extensions" -----------------------------------------
    draco = "KHR_draco_mesh_compression"
    case("extension_required_unknown.gltf", lambda d: d.update({"extensionsUsed": [draco],
                                                                 "extensionsRequired": [draco]}),
         r"extensionsRequired\[0\] .*KHR_draco_mesh_compression.* not implement",
         "extensionsRequired names an extension fcomb does not implement" + W)
    case("extension_required_empty.gltf", set_(["extensionsRequired"], []), r"extensionsRequired .*non-empty",
         "extensionsRequired []" + W)
    case("extension_required_repeated.gltf", both(
        with_light({"type": "point"}),
        set_(["extensionsRequired"], ["KHR_lights_punctual", "KHR_lights_punctual"])),
        r"extensionsRequired\[1\] repeats", "the same name twice (uniqueItems)" + W)
    case("extension_required_not_used.gltf", both(with_light({"type": "point"}), pop_(["extensionsUsed"]),
                                                  set_(["extensionsRequired"], ["KHR_lights_punctual"])),
         r"extensionsRequired\[0\] .*extensionsUsed does not list", "a required extension not in extensionsUsed" + W)
    case("extension_required_other_used.gltf", both(with_light({"type": "point"}),
                                                    set_(["extensionsUsed"], ["KHR_materials_unlit"]),
                                                    set_(["extensionsRequired"], ["KHR_lights_punctual"])),
         r"extensionsRequired\[0\] .*extensionsUsed does not list",
         "extensionsUsed lists another extension than the required one" + W)
    case("extensions_used_empty.gltf", set_(["extensionsUsed"], []), r"extensionsUsed .*non-empty",
         "extensionsUsed []" + W)
    case("extensions_used_repeated.gltf", set_(["extensionsUsed"], ["KHR_lights_punctual", "KHR_lights_punctual"]),
         r"extensionsUsed\[1\] repeats", "extensionsUsed names one twice (uniqueItems)" + W)
    good("extension_used_not_required.gltf", set_(["extensionsUsed"], ["KHR_materials_unlit"]),
         "extensionsUsed names an extension fcomb does not implement, not required (ignored, as the spec allows)")
    good("extension_required_lights.gltf", both(with_light({"type": "point", "intensity": 5}),
                                                set_(["extensionsRequired"], ["KHR_lights_punctual"])),
         "extensionsRequired KHR_lights_punctual, which fcomb implements")
    case("scene_negative.gltf", set_(["scene"], -1), r"scene is -1; must be >= 0", "scene -1" + W)
    case("scene_without_scenes.gltf", pop_(["scenes"]), r"scene needs scenes", "scene 0 but no scenes array" + W)
    for key in ["scenes", "nodes", "meshes", "accessors", "bufferViews", "buffers", "materials", "cameras"]:
        unused = key in ("scenes", "cameras", "materials")  # nothing else refers to them: these rendered before
        case("%s_empty_array.gltf" % key.lower(),
             both(set_([key], []), pop_(prim + ["material"]) if key == "materials" else lambda d: None),
             r"%s must be a non-empty array" % key, "%s: [] (minItems 1)" % key + (W if unused else ""))
    case("node_not_object.gltf", set_(["nodes"], [{"mesh": 0}, 5]), r"nodes\[1\] must be an object",
         "a node that is the number 5")

    # ---- scene.schema.json, node.schema.json, node.KHR_lights_punctual.schema.json ------------------------------
    case("scene_nodes_empty.gltf", set_(["scenes", 0, "nodes"], []), r"scenes\[0\]\.nodes must be a non-empty",
         "scene.nodes [] (minItems 1)")
    case("scene_node_negative.gltf", set_(["scenes", 0, "nodes"], [0, -1]), r"scenes\[0\]\.nodes\[1\] is -1",
         "scene.nodes [0, -1]")
    identity = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
    for trs, value in [("translation", [1, 2, 3]), ("rotation", [0, 0, 0, 1]), ("scale", [2, 2, 2])]:
        case("node_matrix_and_%s.gltf" % trs, set_(["nodes", 0], {"mesh": 0, "matrix": identity, trs: value}),
             r"nodes\[0\] has both matrix and %s" % trs, "a node with matrix and %s" % trs + W)
    case("node_mesh_negative.gltf", second_node(mesh=-1), r"nodes\[1\]\.mesh is -1",
         "a second node with mesh -1 (tinygltf: no mesh)" + W)
    case("node_camera_negative.gltf", second_node(camera=-1), r"nodes\[1\]\.camera is -1",
         "a node with camera -1" + W)
    case("node_children_empty.gltf", set_(["nodes", 0, "children"], []), r"nodes\[0\]\.children must be a non-empty",
         "children [] (minItems 1)" + W)
    case("node_child_fraction.gltf", second_node(children=[0.5]), r"nodes\[1\]\.children\[0\] is 0\.5",
         "children [0.5]" + W)
    case("node_rotation_above_1.gltf", set_(["nodes", 0, "rotation"], [0, 0, 0, 2]),
         r"nodes\[0\]\.rotation\[3\] is 2; must be in \[-1, 1\]", "rotation component 2 (items in [-1, 1])" + W)
    case("node_scale_string.gltf", set_(["nodes", 0, "scale"], "big"), r"nodes\[0\]\.scale must be an array of 3",
         "scale 'big' (tinygltf dropped it)" + W)
    case("node_translation_4.gltf", set_(["nodes", 0, "translation"], [0, 0, 0, 1]),
         r"nodes\[0\]\.translation must be an array of 3", "translation of 4 numbers")
    case("node_light_negative.gltf", with_light({"type": "point"}, extensions={"KHR_lights_punctual": {"light": -1}}),
         r"KHR_lights_punctual\.light is -1", "node light -1")
    case("node_light_missing.gltf", with_light({"type": "point"}, extensions={"KHR_lights_punctual": {}}),
         r"KHR_lights_punctual\.light is required", "node KHR_lights_punctual without light")

    # ---- mesh.schema.json, mesh.primitive.schema.json ----------------------------------------------------------
    case("mesh_primitives_missing.gltf", set_(["meshes", 0], {}), r"meshes\[0\]\.primitives is required",
         "mesh without primitives")
    case("primitive_attributes_empty.gltf", set_(prim + ["attributes"], {}), r"attributes must be a non-empty object",
         "attributes {} (minProperties 1)")
    case("primitive_attribute_negative.gltf", set_(prim + ["attributes", "NORMAL"], -1), r"attributes\.NORMAL is -1",
         "NORMAL accessor -1")
    case("primitive_material_negative.gltf", set_(prim + ["material"], -1), r"primitives\[0\]\.material is -1",
         "material -1 (tinygltf: the default material)" + W)
    case("primitive_indices_negative.gltf", set_(prim + ["indices"], -1), r"primitives\[0\]\.indices is -1",
         "indices -1 (tinygltf: not indexed)")
    case("primitive_mode_string.gltf", set_(prim + ["mode"], "4"), r"mode must be an integer",
         "mode '4' (tinygltf: default mode)" + W)
    case("primitive_mode_7.gltf", set_(prim + ["mode"], 7), r"mode is 7; must be one of 0, 1, 2, 3, 4, 5, 6",
         "mode 7")

    # ---- accessor.schema.json, accessor.sparse*.schema.json ----------------------------------------------------
    case("accessor_negative_byte_offset.gltf", set_(acc0 + ["byteOffset"], -4),
         r"accessors\[0\]\.byteOffset is -4; must be >= 0", "accessor byteOffset -4 (tinygltf: size_t)" + W)
    case("accessor_byte_offset_misaligned.gltf", lambda d: (d["accessors"][0].update({"byteOffset": 2}),
                                                            d["bufferViews"][0].update({"byteLength": 48})),
         r"byteOffset is 2; must be a multiple of the component size, 4", "FLOAT accessor at byteOffset 2")
    case("accessor_byte_offset_no_view.gltf", lambda d: (d["accessors"][0].pop("bufferView"),
                                                         d["accessors"][0].update({"byteOffset": 0})),
         r"byteOffset needs a bufferView", "byteOffset without bufferView (dependencies)")
    case("accessor_component_type_missing.gltf", pop_(acc0 + ["componentType"]),
         r"accessors\[0\]\.componentType is required", "accessor without componentType")
    case("accessor_type_missing.gltf", pop_(acc0 + ["type"]), r"accessors\[0\]\.type is required",
         "accessor without type")
    case("accessor_count_missing.gltf", pop_(acc0 + ["count"]), r"accessors\[0\]\.count is required",
         "accessor without count")
    case("accessor_count_fraction.gltf", set_(acc0 + ["count"], 3.5), r"accessors\[0\]\.count must be an integer",
         "count 3.5")
    case("accessor_normalized_string.gltf", set_(acc0 + ["normalized"], "yes"), r"normalized must be true or false",
         "normalized 'yes'" + W)
    case("accessor_min_length.gltf", set_(acc0 + ["min"], [-1, -1]), r"accessors\[0\]\.min must be an array of 3",
         "VEC3 min of 2 numbers" + W)
    case("accessor_max_string.gltf", set_(acc0 + ["max"], [1, "1", 0]), r"accessors\[0\]\.max\[1\] must be a number",
         "max with a string item" + W)
    case("position_min_missing.gltf", pop_(acc0 + ["min"]), r"accessors\[0\]\.min is required.*POSITION",
         "POSITION accessor without min" + W)
    case("position_max_missing.gltf", pop_(acc0 + ["max"]), r"accessors\[0\]\.max is required.*POSITION",
         "POSITION accessor without max" + W)
    case("sparse_count_zero.gltf", set_(acc0 + ["sparse"], dict(sparse, count=0)), r"sparse\.count is 0",
         "sparse count 0")
    case("sparse_indices_float.gltf", set_(acc0 + ["sparse"], dict(sparse, indices={"bufferView": 1,
                                                                                   "componentType": 5126})),
         r"sparse\.indices\.componentType is 5126", "sparse indices FLOAT")
    case("sparse_values_missing.gltf", set_(acc0 + ["sparse"], {k: v for k, v in sparse.items() if k != "values"}),
         r"sparse\.values is required", "sparse without values")
    case("sparse_negative_offset.gltf", set_(acc0 + ["sparse"], dict(sparse, values={"bufferView": 0,
                                                                                    "byteOffset": -12})),
         r"sparse\.values\.byteOffset is -12", "sparse values byteOffset -12")

    # ---- bufferView.schema.json, buffer.schema.json ------------------------------------------------------------
    case("bufferview_negative_byte_offset.gltf", set_(bv0 + ["byteOffset"], -4),
         r"bufferViews\[0\]\.byteOffset is -4; must be >= 0", "bufferView byteOffset -4 (tinygltf: size_t)" + W)
    case("bufferview_negative_offset.glb", set_(bv0 + ["byteOffset"], -4),
         r"bufferViews\[0\]\.byteOffset is -4", "the same in a .glb's JSON chunk" + W, glb=True)
    case("bufferview_byte_length_zero.gltf", set_(bv0 + ["byteLength"], 0), r"bufferViews\[0\]\.byteLength is 0",
         "bufferView byteLength 0")
    case("bufferview_byte_length_missing.gltf", pop_(bv0 + ["byteLength"]), r"byteLength is required",
         "bufferView without byteLength")
    case("bufferview_buffer_negative.gltf", set_(bv0 + ["buffer"], -1), r"bufferViews\[0\]\.buffer is -1",
         "bufferView buffer -1")
    case("bufferview_stride_256.gltf", set_(bv0 + ["byteStride"], 256), r"byteStride is 256; must be in \[4, 252\]",
         "byteStride 256")
    case("bufferview_stride_2.gltf", set_(bv0 + ["byteStride"], 2), r"byteStride is 2; must be in \[4, 252\]",
         "byteStride 2")
    case("bufferview_target_invalid.gltf", set_(bv0 + ["target"], 1234), r"target is 1234; must be one of",
         "target 1234" + W)
    case("buffer_byte_length_zero.gltf", set_(["buffers", 0, "byteLength"], 0), r"buffers\[0\]\.byteLength is 0",
         "buffer byteLength 0")
    case("buffer_byte_length_missing.gltf", pop_(["buffers", 0, "byteLength"]), r"buffers\[0\]\.byteLength is required",
         "buffer without byteLength")
    case("buffer_uri_number.gltf", set_(["buffers", 0, "uri"], 42), r"buffers\[0\]\.uri must be a string",
         "buffer uri 42")

    # ---- material.schema.json, material.pbrMetallicRoughness.schema.json ----------------------------------------
    case("base_color_out_of_range.gltf", set_(pbr + ["baseColorFactor"], [7, -3, 0.5, 1]),
         r"baseColorFactor\[0\] is 7; must be in \[0, 1\]", "baseColorFactor [7, -3, 0.5, 1] (was clamped)" + W)
    case("base_color_3_numbers.gltf", set_(pbr + ["baseColorFactor"], [1, 1, 1]),
         r"baseColorFactor must be an array of 4", "baseColorFactor of 3 numbers (tinygltf substituted white)" + W)
    case("base_color_string.gltf", set_(pbr + ["baseColorFactor"], "red"), r"baseColorFactor must be an array of 4",
         "baseColorFactor 'red' (tinygltf substituted white)" + W)
    case("metallic_above_1.gltf", set_(pbr + ["metallicFactor"], 2), r"metallicFactor is 2; must be in \[0, 1\]",
         "metallicFactor 2" + W)
    case("roughness_negative.gltf", set_(pbr + ["roughnessFactor"], -0.5), r"roughnessFactor is -0\.5",
         "roughnessFactor -0.5 (was clamped)" + W)
    case("pbr_not_object.gltf", set_(pbr, 5), r"pbrMetallicRoughness must be an object", "pbrMetallicRoughness 5" + W)
    case("emissive_above_1.gltf", set_(mat + ["emissiveFactor"], [2, 0, 0]), r"emissiveFactor\[0\] is 2",
         "emissiveFactor [2, 0, 0]" + W)
    case("emissive_2_numbers.gltf", set_(mat + ["emissiveFactor"], [0, 0]), r"emissiveFactor must be an array of 3",
         "emissiveFactor of 2 numbers")
    case("alpha_mode_invalid.gltf", set_(mat + ["alphaMode"], "TRANSLUCENT"), r"alphaMode is \"TRANSLUCENT\"",
         "alphaMode TRANSLUCENT" + W)
    case("alpha_cutoff_negative.gltf", lambda d: d["materials"][0].update({"alphaMode": "MASK", "alphaCutoff": -0.1}),
         r"alphaCutoff is -0\.1; must be >= 0", "alphaCutoff -0.1" + W)
    case("alpha_cutoff_without_mode.gltf", set_(mat + ["alphaCutoff"], 0.5),
         r"materials\[0\]\.alphaCutoff is defined without alphaMode", "alphaCutoff without alphaMode" + W)
    good("alpha_cutoff_opaque.gltf", lambda d: d["materials"][0].update({"alphaMode": "OPAQUE", "alphaCutoff": 0.3}),
         "alphaCutoff beside OPAQUE (valid; the spec says it is ignored there)")
    good("alpha_cutoff_blend.gltf", lambda d: d["materials"][0].update({"alphaMode": "BLEND", "alphaCutoff": 0.3}),
         "alphaCutoff beside BLEND (valid, ignored)")
    case("double_sided_string.gltf", set_(mat + ["doubleSided"], "yes"), r"doubleSided must be true or false",
         "doubleSided 'yes'" + W)
    good("material_on_bounds.gltf", set_(mat, {"pbrMetallicRoughness": {"baseColorFactor": [0, 0, 1, 1],
                                                                         "metallicFactor": 0, "roughnessFactor": 1},
                                               "emissiveFactor": [1, 1, 1], "alphaMode": "MASK", "alphaCutoff": 0,
                                               "doubleSided": True}),
         "every material factor on a bound the schema allows (0 and 1), alphaCutoff 0")

    # ---- camera.schema.json, camera.perspective.schema.json, camera.orthographic.schema.json --------------------
    case("camera_type_missing.gltf", with_camera({"perspective": {"yfov": 0.8, "znear": 0.1}}),
         r"cameras\[0\]\.type is required", "camera without type")
    case("camera_type_invalid.gltf", with_camera({"type": "fisheye", "perspective": {"yfov": 0.8, "znear": 0.1}}),
         r"cameras\[0\]\.type is \"fisheye\"", "camera type fisheye")
    case("camera_both_projections.gltf", with_camera(dict(perspective(), orthographic=orthographic()["orthographic"])),
         r"has both perspective and orthographic", "camera with both projections" + W)
    case("camera_projection_missing.gltf", with_camera({"type": "perspective"}),
         r"cameras\[0\]\.perspective is required",
         "type perspective without the perspective object")
    case("camera_aspect_zero.gltf", with_camera(perspective(aspectRatio=0)), r"aspectRatio is 0; must be > 0",
         "aspectRatio 0" + W)
    case("camera_yfov_missing.gltf", with_camera({"type": "perspective", "perspective": {"znear": 0.1}}),
         r"yfov is required", "perspective without yfov")
    case("camera_znear_zero.gltf", with_camera(perspective(znear=0)), r"znear is 0; must be > 0", "znear 0")
    case("camera_zfar_below_znear.gltf", with_camera(perspective(zfar=0.05)), r"zfar is 0\.05; must be > znear",
         "zfar 0.05 < znear 0.1")
    case("ortho_xmag_zero.gltf", with_camera(orthographic(xmag=0)), r"xmag must not be zero",
         "orthographic xmag 0 (orthographic cameras are otherwise skipped)" + W)
    case("ortho_znear_negative.gltf", with_camera(orthographic(znear=-1)), r"orthographic\.znear is -1",
         "orthographic znear -1" + W)
    case("ortho_zfar_missing.gltf", with_camera({"type": "orthographic", "orthographic": {"xmag": 1, "ymag": 1,
                                                                                         "znear": 0}}),
         r"orthographic\.zfar is required", "orthographic without zfar")
    case("ortho_zfar_not_beyond_znear.gltf", with_camera(orthographic(znear=10, zfar=10)),
         r"zfar is 10; must be > znear", "orthographic zfar == znear" + W)
    good("ortho_znear_zero.gltf", with_camera(orthographic(znear=0)), "orthographic znear 0 (minimum 0, inclusive)")

    # ---- KHR_lights_punctual: glTF.KHR_lights_punctual, light, light.spot schemas -------------------------------
    case("light_range_zero.gltf", with_light({"type": "point", "range": 0}), r"range is 0; must be > 0",
         "light range 0 (tinygltf: 'no range')" + W)
    case("light_range_negative.gltf", with_light({"type": "point", "range": -2}), r"range is -2; must be > 0",
         "light range -2")
    case("light_type_missing.gltf", with_light({"intensity": 1}), r"lights\[0\]\.type is required",
         "light without type")
    case("light_type_invalid.gltf", with_light({"type": "area"}), r"lights\[0\]\.type is \"area\"", "light type area")
    case("light_color_above_1.gltf", with_light({"type": "point", "color": [1, 2, 1]}),
         r"color\[1\] is 2; must be in \[0, 1\]", "light color [1, 2, 1] (was clamped)" + W)
    case("light_color_2.gltf", with_light({"type": "point", "color": [1, 1]}), r"color must be an array of 3",
         "light color of 2 numbers")
    case("light_intensity_string.gltf", with_light({"type": "point", "intensity": "bright"}),
         r"intensity must be a number", "light intensity 'bright'" + W)
    half_pi = math.pi / 2
    case("spot_inner_negative.gltf", with_light({"type": "spot", "spot": {"innerConeAngle": -0.1}}),
         r"innerConeAngle is -0\.1", "spot innerConeAngle -0.1")
    case("spot_inner_half_pi.gltf", with_light({"type": "spot", "spot": {"innerConeAngle": half_pi,
                                                                         "outerConeAngle": half_pi}}),
         r"innerConeAngle is 1\.57.*must be in \[0, 1\.57.*\)", "spot innerConeAngle pi/2 (exclusive maximum)")
    case("spot_outer_zero.gltf", with_light({"type": "spot", "spot": {"outerConeAngle": 0}}),
         r"outerConeAngle is 0; must be in \(0", "spot outerConeAngle 0 (exclusive minimum)")
    case("spot_outer_above_half_pi.gltf", with_light({"type": "spot", "spot": {"outerConeAngle": 2}}),
         r"outerConeAngle is 2", "spot outerConeAngle 2")
    good("spot_outer_half_pi.gltf", with_light({"type": "spot", "intensity": 5,
                                                "spot": {"innerConeAngle": 0, "outerConeAngle": half_pi}}),
         "spot cone [0, pi/2]: both on a bound the schema allows")
    good("light_range_small.gltf", with_light({"type": "point", "intensity": 5, "range": 1e-3}), "light range 0.001")
    case("lights_empty.gltf", both(with_light({"type": "point"}), set_(["extensions", "KHR_lights_punctual", "lights"],
                                                                         [])),
         r"KHR_lights_punctual\.lights must be a non-empty array", "lights [] (minItems 1)")
    case("lights_missing.gltf", both(with_light({"type": "point"}), set_(["extensions", "KHR_lights_punctual"], {})),
         r"KHR_lights_punctual\.lights is required", "KHR_lights_punctual without lights")
