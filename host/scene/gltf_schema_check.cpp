#include "scene/gltf_schema_check.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "scene/input_error.hpp"

// Each rule names its source: a schema file of the glTF 2.0 specification (KhronosGroup/glTF,
// specification/2.0/schema/, and extensions/2.0/Khronos/KHR_lights_punctual/schema/ for the lights), or a section
// of the specification's text where the rule is stated there rather than in a schema.
namespace fcomb::render {
namespace {

using json = nlohmann::json;
constexpr double kHalfPi = 1.5707963267948966;

// Where a value sits in the document, and the source of the rules being checked (cited in every message).
struct At {
  std::string path;
  const char* source;
  At operator/(std::string_view key) const {
    return {path.empty() ? std::string(key) : path + "." + std::string(key), source};
  }
  At operator[](std::size_t i) const { return {fmt::format("{}[{}]", path, i), source}; }
  At cite(const char* other) const { return {path, other}; }
};

[[noreturn]] void fail(const At& at, const std::string& problem) {
  throw InputError(fmt::format("{} {} (glTF 2.0 {})", at.path, problem, at.source));
}

// A value for a message: ASCII only (invalid UTF-8 from the file is replaced), and short.
std::string shown(const json& v) {
  std::string s = v.dump(-1, ' ', true, json::error_handler_t::replace);
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return s;
}

const json* member(const json& o, std::string_view key) {
  const auto it = o.find(key);
  return it == o.end() ? nullptr : &*it;
}

const json& object(const json& v, const At& at) {
  if (!v.is_object()) fail(at, "must be an object, not " + shown(v));
  return v;
}

struct Range {
  std::optional<double> min{};
  bool min_exclusive = false;
  std::optional<double> max{};
  bool max_exclusive = false;
};
constexpr Range at_least(double m) { return {m, false, std::nullopt, false}; }
constexpr Range above(double m) { return {m, true, std::nullopt, false}; }
constexpr Range unit_interval() { return {0.0, false, 1.0, false}; }

bool inside(double x, const Range& r) {
  if (r.min && (r.min_exclusive ? !(x > *r.min) : !(x >= *r.min))) return false;
  if (r.max && (r.max_exclusive ? !(x < *r.max) : !(x <= *r.max))) return false;
  return true;
}

std::string range_text(const Range& r) {
  if (r.min && r.max) {
    return fmt::format("in {}{}, {}{}", r.min_exclusive ? "(" : "[", *r.min, *r.max, r.max_exclusive ? ")" : "]");
  }
  if (r.min) return fmt::format("{} {}", r.min_exclusive ? ">" : ">=", *r.min);
  return fmt::format("{} {}", r.max_exclusive ? "<" : "<=", *r.max);
}

// JSON Schema's "integer": a number without a fractional part (1.0 counts).
bool integral(const json& v) {
  return v.is_number_integer() || (v.is_number_float() && std::floor(v.get<double>()) == v.get<double>());
}

const json* present(const json& o, std::string_view key, const At& here, bool required) {
  const json* v = member(o, key);
  if (!v && required) fail(here, "is required");
  return v;
}

std::optional<double> number(const json& o, std::string_view key, const At& at, Range r = {}, bool required = false) {
  const At here = at / key;
  const json* v = present(o, key, here, required);
  if (!v) return std::nullopt;
  if (!v->is_number()) fail(here, "must be a number, not " + shown(*v));
  if (!inside(v->get<double>(), r)) fail(here, fmt::format("is {}; must be {}", shown(*v), range_text(r)));
  return v->get<double>();
}

std::optional<double> integer(const json& o, std::string_view key, const At& at, Range r = {}, bool required = false) {
  const At here = at / key;
  const json* v = present(o, key, here, required);
  if (!v) return std::nullopt;
  if (!integral(*v)) fail(here, "must be an integer, not " + shown(*v));
  if (!inside(v->get<double>(), r)) fail(here, fmt::format("is {}; must be {}", shown(*v), range_text(r)));
  return v->get<double>();
}

// glTFid.schema.json: an index is an integer >= 0 (tinygltf reads an explicit -1 as "absent"). tinygltf holds
// indices in an int, so one above 2^31 - 1 would wrap (2^40 became 0) before the loader could say it is missing.
std::optional<double> id(const json& o, std::string_view key, const At& at, bool required = false) {
  const auto v = integer(o, key, at.cite("glTFid.schema.json"), at_least(0), required);
  if (v && *v > 2147483647.0) {
    throw InputError(fmt::format("{} is {}; fcomb's limit for an index is 2^31 - 1", (at / key).path, *v));
  }
  return v;
}

void boolean(const json& o, std::string_view key, const At& at) {
  const json* v = member(o, key);
  if (v && !v->is_boolean()) fail(at / key, "must be true or false, not " + shown(*v));
}

void string_enum(const json& o, std::string_view key, const At& at, std::initializer_list<std::string_view> allowed,
                 bool required = false) {
  const At here = at / key;
  const json* v = present(o, key, here, required);
  if (!v) return;
  if (!v->is_string()) fail(here, "must be a string, not " + shown(*v));
  if (std::find(allowed.begin(), allowed.end(), v->get_ref<const std::string&>()) == allowed.end()) {
    fail(here, fmt::format("is {}; must be one of {}", shown(*v), fmt::join(allowed, ", ")));
  }
}

std::optional<double> int_enum(const json& o, std::string_view key, const At& at, std::initializer_list<int> allowed,
                               bool required = false) {
  const std::optional<double> x = integer(o, key, at, {}, required);
  if (x && std::find(allowed.begin(), allowed.end(), *x) == allowed.end()) {
    fail(at / key, fmt::format("is {}; must be one of {}", *x, fmt::join(allowed, ", ")));
  }
  return x;
}

// An array of exactly n numbers (every such property has minItems == maxItems), each within r.
void number_array(const json& o, std::string_view key, const At& at, std::size_t n, Range r = {}) {
  const At here = at / key;
  const json* v = member(o, key);
  if (!v) return;
  if (!v->is_array() || v->size() != n) fail(here, fmt::format("must be an array of {} numbers, not {}", n, shown(*v)));
  for (std::size_t i = 0; i < n; ++i) {
    const json& x = (*v)[i];
    if (!x.is_number()) fail(here[i], "must be a number, not " + shown(x));
    if (!inside(x.get<double>(), r)) fail(here[i], fmt::format("is {}; must be {}", shown(x), range_text(r)));
  }
}

// A non-empty array of indices (children, scene.nodes). Their uniqueness is the builder's "more than one parent".
void id_array(const json& o, std::string_view key, const At& at) {
  const At here = at / key;
  const json* v = member(o, key);
  if (!v) return;
  if (!v->is_array() || v->empty()) fail(here, "must be a non-empty array of indices, not " + shown(*v));
  for (std::size_t i = 0; i < v->size(); ++i) {
    const json& x = (*v)[i];
    if (!integral(x) || x.get<double>() < 0)
      fail(here[i].cite("glTFid.schema.json"), "is " + shown(x) + "; must be >= 0");
  }
}

// A top-level (or extension-level) array of objects; glTF.schema.json gives every one minItems 1.
const json* object_array(const json& o, std::string_view key, const At& at, bool required = false) {
  const At here = at / key;
  const json* v = present(o, key, here, required);
  if (!v) return nullptr;
  if (!v->is_array() || v->empty()) fail(here, "must be a non-empty array, not " + shown(*v));
  for (std::size_t i = 0; i < v->size(); ++i) object((*v)[i], here[i]);
  return v;
}

// "X.Y" (asset.schema.json: pattern ^[0-9]+\.[0-9]+$), each part saturated at 10^9.
std::optional<std::pair<long, long>> parse_version(const std::string& s) {
  const std::size_t dot = s.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == s.size()) return std::nullopt;
  auto part = [&](std::size_t from, std::size_t to) -> std::optional<long> {
    long x = 0;
    for (std::size_t i = from; i < to; ++i) {
      if (s[i] < '0' || s[i] > '9') return std::nullopt;
      x = std::min(x * 10 + (s[i] - '0'), 1000000000L);
    }
    return x;
  };
  const auto major = part(0, dot);
  const auto minor = part(dot + 1, s.size());
  if (!major || !minor) return std::nullopt;
  return std::make_pair(*major, *minor);
}

std::pair<long, long> version(const json& asset, std::string_view key, const At& at, bool required) {
  const At here = at / key;
  const json* v = present(asset, key, here, required);
  if (!v) return {0, 0};
  const auto parsed = v->is_string() ? parse_version(v->get_ref<const std::string&>()) : std::nullopt;
  if (!parsed) fail(here, "is " + shown(*v) + R"(; must be a string "MAJOR.MINOR")");
  return *parsed;
}

void check_asset(const json& doc) {
  const At at{"asset", "asset.schema.json"};
  const json* asset = member(doc, "asset");
  if (!asset) fail(at.cite("glTF.schema.json"), "is required");
  object(*asset, at);
  const auto ver = version(*asset, "version", at, true);
  // Specification 3.2 "Asset": a client checks that it supports the major version (minVersion, when present: both
  // major and minor). fcomb implements 2.0. (minVersion must not be above version either; with version 2.x and
  // minVersion at most 2.0 that cannot happen, so it needs no check of its own.)
  const At spec = at.cite("specification, 3.2 Asset");
  if (ver.first != 2)
    fail(spec / "version", fmt::format("is \"{}.{}\"; fcomb reads glTF 2.x only", ver.first, ver.second));
  if (member(*asset, "minVersion")) {
    const auto min = version(*asset, "minVersion", at, false);
    if (min > std::make_pair(2L, 0L)) {
      fail(spec / "minVersion", fmt::format("is \"{}.{}\"; fcomb implements glTF 2.0", min.first, min.second));
    }
  }
}

// extensionsUsed / extensionsRequired (glTF.schema.json): a non-empty array of unique strings, or absent.
const json* extension_names(const json& doc, const char* key) {
  const At at{key, "glTF.schema.json"};
  const json* v = member(doc, key);
  if (!v) return nullptr;
  if (!v->is_array() || v->empty()) fail(at, "must be a non-empty array of names, not " + shown(*v));
  for (std::size_t i = 0; i < v->size(); ++i) {
    const json& name = (*v)[i];
    if (!name.is_string()) fail(at[i], "must be a string, not " + shown(name));
    for (std::size_t j = 0; j < i; ++j) {
      if ((*v)[j] == name) fail(at[i], "repeats " + shown(name) + " (uniqueItems)");
    }
  }
  return v;
}

void check_extensions_required(const json& doc) {
  const json* used = extension_names(doc, "extensionsUsed");
  const json* v = extension_names(doc, "extensionsRequired");
  if (!v) return;
  const At at{"extensionsRequired", "glTF.schema.json"};
  for (std::size_t i = 0; i < v->size(); ++i) {
    const json& name = (*v)[i];
    // Specification 3.12 "Specifying Extensions": every extension an asset uses MUST be listed in extensionsUsed,
    // and a required one is used ("extensionsRequired" lists those of extensionsUsed the asset cannot load without).
    if (!used || std::find(used->begin(), used->end(), name) == used->end()) {
      fail(at[i].cite("specification, 3.12 Specifying Extensions"),
           fmt::format("is {}, which extensionsUsed does not list (every required extension is a used one)",
                       shown(name)));
    }
    // Specification 3.12 "Specifying Extensions": a loader that does not support a required extension must not
    // load the asset.
    if (std::find(std::begin(kImplementedExtensions), std::end(kImplementedExtensions),
                  name.get_ref<const std::string&>()) == std::end(kImplementedExtensions)) {
      fail(at[i].cite("specification, 3.12 Specifying Extensions"),
           fmt::format("is {}, which fcomb does not implement (it implements {})", shown(name),
                       fmt::join(kImplementedExtensions, ", ")));
    }
  }
}

void check_node(const json& node, const At& at) {
  id(node, "camera", at);
  id(node, "mesh", at);
  id_array(node, "children", at);
  number_array(node, "matrix", at, 16);
  number_array(node, "rotation", at, 4, {-1.0, false, 1.0, false});
  number_array(node, "scale", at, 3);
  number_array(node, "translation", at, 3);
  // node.schema.json "not": matrix excludes translation, rotation and scale.
  if (member(node, "matrix")) {
    for (const char* trs : {"translation", "rotation", "scale"}) {
      if (member(node, trs)) fail(at, fmt::format("has both matrix and {} (a node has one or the other)", trs));
    }
  }
  if (const json* ext = member(node, "extensions"); ext && ext->is_object()) {
    if (const json* l = member(*ext, "KHR_lights_punctual")) {
      const At lat = (at / "extensions.KHR_lights_punctual").cite("node.KHR_lights_punctual.schema.json");
      id(object(*l, lat), "light", lat, true);
    }
  }
}

void check_primitive(const json& p, const At& at) {
  const At attributes = at / "attributes";
  const json* a = present(p, "attributes", attributes, true);
  if (!a->is_object() || a->empty()) fail(attributes, "must be a non-empty object, not " + shown(*a));
  for (auto it = a->begin(); it != a->end(); ++it) id(*a, it.key(), attributes);
  id(p, "indices", at);
  id(p, "material", at);
  int_enum(p, "mode", at, {0, 1, 2, 3, 4, 5, 6});  // POINTS ... TRIANGLE_FAN
}

void check_mesh(const json& mesh, const At& at) {
  const json* prims = object_array(mesh, "primitives", at, true);
  for (std::size_t i = 0; i < prims->size(); ++i) {
    check_primitive((*prims)[i], (at / "primitives")[i].cite("mesh.primitive.schema.json"));
  }
}

std::size_t component_bytes(double type) { return type < 5122 ? 1 : type < 5124 ? 2 : 4; }  // 5120..5126

std::size_t component_count(const std::string& type) {
  for (const auto& [name, n] :
       {std::pair{"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4}, {"MAT2", 4}, {"MAT3", 9}, {"MAT4", 16}}) {
    if (type == name) return static_cast<std::size_t>(n);
  }
  return 0;
}

// tinygltf 2.7 holds sparse counts and offsets in 32-bit ints: a larger value would wrap before fcomb sees it.
void within_int32(const std::optional<double>& v, const At& at) {
  if (v && *v > 2147483647.0) throw InputError(fmt::format("{} is {}; fcomb's limit is 2^31 - 1", at.path, *v));
}

void check_sparse(const json& s, const At& at, double accessor_count) {
  const auto count = integer(s, "count", at, at_least(1), true);
  // "The number of elements ... MUST be less than or equal to the accessor's count" (accessor.sparse.count).
  if (count && *count > accessor_count)
    fail(at / "count", fmt::format("is {}, above the accessor's count {}", *count, accessor_count));
  within_int32(count, at / "count");
  const At iat = (at / "indices").cite("accessor.sparse.indices.schema.json");
  const json& indices = object(*present(s, "indices", iat, true), iat);
  id(indices, "bufferView", iat, true);
  within_int32(integer(indices, "byteOffset", iat, at_least(0)), iat / "byteOffset");
  int_enum(indices, "componentType", iat, {5121, 5123, 5125}, true);
  const At vat = (at / "values").cite("accessor.sparse.values.schema.json");
  const json& values = object(*present(s, "values", vat, true), vat);
  id(values, "bufferView", vat, true);
  within_int32(integer(values, "byteOffset", vat, at_least(0)), vat / "byteOffset");
}

void check_accessor(const json& a, const At& at) {
  id(a, "bufferView", at);
  const auto offset = integer(a, "byteOffset", at, at_least(0));
  if (offset && !member(a, "bufferView")) fail(at / "byteOffset", "needs a bufferView (dependencies)");
  const auto component = int_enum(a, "componentType", at, {5120, 5121, 5122, 5123, 5125, 5126}, true);
  if (offset && std::fmod(*offset, static_cast<double>(component_bytes(*component))) != 0) {
    fail(at / "byteOffset", fmt::format("is {}; must be a multiple of the component size, {} bytes", *offset,
                                        component_bytes(*component)));
  }
  boolean(a, "normalized", at);
  const auto count = integer(a, "count", at, at_least(1), true);
  string_enum(a, "type", at, {"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4"}, true);
  const std::size_t n = component_count(a.at("type").get<std::string>());
  number_array(a, "min", at, n);  // "The length is determined by the value of the type property"
  number_array(a, "max", at, n);
  if (const json* s = member(a, "sparse"))
    check_sparse(object(*s, at / "sparse"), (at / "sparse").cite("accessor.sparse.schema.json"), *count);
}

// A data URI's payload must be base64 (RFC 4648 alphabet, '=' padding only at the end): tinygltf's decoder stops at
// the first other character and nothing checks the rest, so "AAAA!!!!" read as the bytes of "AAAA".
void check_data_uri(const json& o, const At& at) {
  const json* uri = member(o, "uri");
  if (!uri || !uri->is_string()) return;
  const std::string& s = uri->get_ref<const std::string&>();
  if (s.rfind("data:", 0) != 0) return;
  const std::size_t comma = s.find(',');
  const At here = (at / "uri").cite("specification, 3.6.1.2 URIs; RFC 2397, RFC 4648");
  if (comma == std::string::npos || comma < 12 || s.compare(comma - 7, 7, ";base64") != 0) {
    fail(here, "is a data URI that is not base64 (\"data:<type>;base64,<payload>\")");
  }
  std::size_t n = s.size() - comma - 1;
  std::size_t pad = 0;
  while (pad < 2 && n > 0 && s[comma + n] == '=') {
    --n;
    ++pad;
  }
  for (std::size_t i = comma + 1; i <= comma + n; ++i) {
    const char c = s[i];
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '+' || c == '/';
    if (!ok) {
      fail(here, fmt::format("has a character that is not base64 at offset {} of its payload ({})", i - comma - 1,
                             shown(json(std::string(1, c)))));
    }
  }
  if ((n + pad) % 4 == 1 || (pad > 0 && (n + pad) % 4 != 0)) {
    fail(here, fmt::format("has a base64 payload of {} characters, not a whole number of bytes", n + pad));
  }
}

void check_buffer_view(const json& v, const At& at) {
  id(v, "buffer", at, true);
  integer(v, "byteOffset", at, at_least(0));
  integer(v, "byteLength", at, at_least(1), true);
  if (const auto stride = integer(v, "byteStride", at, {4.0, false, 252.0, false})) {
    if (std::fmod(*stride, 4.0) != 0) fail(at / "byteStride", fmt::format("is {}; must be a multiple of 4", *stride));
  }
  int_enum(v, "target", at, {34962, 34963});  // ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER
}

void check_buffer(const json& b, const At& at) {
  integer(b, "byteLength", at, at_least(1), true);
  if (const json* uri = member(b, "uri"); uri && !uri->is_string()) fail(at / "uri", "must be a string");
  check_data_uri(b, at);
}

// fcomb's bound on KHR_texture_transform's numbers: the composed 2x3 matrix is float32 on the GPU, and a UV moved
// or repeated more than a million times is no texture anyone draws (1e308 would overflow to inf there).
constexpr double kMaxTransform = 1e6;

// KHR_texture_transform (textureInfo.KHR_texture_transform.schema.json): offset and scale 2 numbers, rotation a
// number, texCoord a glTFid-like integer >= 0.
void check_texture_transform(const json& ext, const At& at) {
  const json& t = object(ext, at);
  const Range bound{-kMaxTransform, false, kMaxTransform, false};
  const At lim = at.cite("KHR_texture_transform; the bound is fcomb's, the matrix is float32");
  number_array(t, "offset", at, 2);
  number_array(t, "offset", lim, 2, bound);
  number_array(t, "scale", at, 2);
  number_array(t, "scale", lim, 2, bound);
  number(t, "rotation", at);
  number(t, "rotation", lim, bound);
  integer(t, "texCoord", at, at_least(0));
}

// textureInfo.schema.json (and its normal / occlusion refinements): index required, texCoord >= 0, occlusion
// strength in [0, 1], normal scale a number.
void check_texture_info(const json& m, std::string_view key, const At& at, const char* source) {
  const json* v = member(m, key);
  if (!v) return;
  const At here = (at / key).cite(source);
  object(*v, here);
  id(*v, "index", here, true);
  integer(*v, "texCoord", here, at_least(0));
  if (key == "occlusionTexture") number(*v, "strength", here, unit_interval());
  if (key == "normalTexture") number(*v, "scale", here);
  if (const json* ext = member(*v, "extensions")) {
    object(*ext, here / "extensions");
    if (const json* t = member(*ext, "KHR_texture_transform")) {
      check_texture_transform(*t,
                              (here / "extensions.KHR_texture_transform").cite("KHR_texture_transform.schema.json"));
    }
  }
}

void check_material(const json& m, const At& at) {
  if (const json* pbr = member(m, "pbrMetallicRoughness")) {
    const At pat = (at / "pbrMetallicRoughness").cite("material.pbrMetallicRoughness.schema.json");
    object(*pbr, pat);
    number_array(*pbr, "baseColorFactor", pat, 4, unit_interval());
    number(*pbr, "metallicFactor", pat, unit_interval());
    number(*pbr, "roughnessFactor", pat, unit_interval());
    check_texture_info(*pbr, "baseColorTexture", pat, "textureInfo.schema.json");
    check_texture_info(*pbr, "metallicRoughnessTexture", pat, "textureInfo.schema.json");
  }
  check_texture_info(m, "normalTexture", at, "material.normalTextureInfo.schema.json");
  check_texture_info(m, "occlusionTexture", at, "material.occlusionTextureInfo.schema.json");
  check_texture_info(m, "emissiveTexture", at, "textureInfo.schema.json");
  number_array(m, "emissiveFactor", at, 3, unit_interval());
  string_enum(m, "alphaMode", at, {"OPAQUE", "MASK", "BLEND"});
  // material.schema.json, alphaCutoff: "This value MUST be ignored for other alpha modes. When alphaMode is not
  // defined, this value MUST NOT be defined." So a cutoff beside OPAQUE or BLEND is valid (and ignored; fcomb
  // does not use it); a cutoff without any alphaMode is not.
  if (number(m, "alphaCutoff", at, at_least(0)) && !member(m, "alphaMode")) {
    fail(at / "alphaCutoff", "is defined without alphaMode (it must not be; it is MASK mode's threshold)");
  }
  boolean(m, "doubleSided", at);
}

void check_texture(const json& t, const At& at) {
  id(t, "sampler", at);
  id(t, "source", at);
}

void check_sampler(const json& s, const At& at) {
  int_enum(s, "magFilter", at, {9728, 9729});                          // NEAREST, LINEAR
  int_enum(s, "minFilter", at, {9728, 9729, 9984, 9985, 9986, 9987});  // and the four mipmap modes
  int_enum(s, "wrapS", at, {33071, 33648, 10497});                     // CLAMP_TO_EDGE, MIRRORED_REPEAT, REPEAT
  int_enum(s, "wrapT", at, {33071, 33648, 10497});
}

void check_image(const json& image, const At& at) {
  const json* uri = member(image, "uri");
  if (uri && !uri->is_string()) fail(at / "uri", "must be a string, not " + shown(*uri));
  string_enum(image, "mimeType", at, {"image/jpeg", "image/png"});
  const bool view = id(image, "bufferView", at).has_value();
  // image.schema.json: "oneOf" uri or bufferView; "dependencies": bufferView needs mimeType.
  if (view && uri) fail(at, "has both uri and bufferView (it has one or the other)");
  if (!view && !uri) fail(at, "has neither uri nor bufferView (it needs one)");
  if (view && !member(image, "mimeType")) fail(at / "mimeType", "is required when bufferView is defined");
  check_data_uri(image, at);
}

// zfar must be greater than znear (camera.perspective / camera.orthographic: the zfar description).
void far_beyond_near(std::optional<double> znear, std::optional<double> zfar, const At& at) {
  if (znear && zfar && !(*zfar > *znear)) fail(at / "zfar", fmt::format("is {}; must be > znear ({})", *zfar, *znear));
}

void check_camera(const json& c, const At& at) {
  string_enum(c, "type", at, {"perspective", "orthographic"}, true);
  if (member(c, "perspective") && member(c, "orthographic")) fail(at, "has both perspective and orthographic");
  const std::string& type = c.at("type").get_ref<const std::string&>();
  // camera.schema.json, type: "Based on this, either the camera's perspective or orthographic property will be
  // defined."
  if (!member(c, type)) fail(at / type, fmt::format("is required for a camera of type \"{}\"", type));
  const At cat =
      (at / type).cite(type == "perspective" ? "camera.perspective.schema.json" : "camera.orthographic.schema.json");
  const json& p = object(c.at(type), cat);
  if (type == "perspective") {
    number(p, "aspectRatio", cat, above(0));
    number(p, "yfov", cat, above(0), true);
    far_beyond_near(number(p, "znear", cat, above(0), true), number(p, "zfar", cat, above(0)), cat);
  } else {
    for (const char* mag : {"xmag", "ymag"}) {
      if (number(p, mag, cat, {}, true) == 0.0) fail(cat / mag, "must not be zero");
    }
    const auto zfar = number(p, "zfar", cat, above(0), true);
    far_beyond_near(number(p, "znear", cat, at_least(0), true), zfar, cat);
  }
}

void check_light(const json& l, const At& at) {
  string_enum(l, "type", at, {"directional", "point", "spot"}, true);
  number_array(l, "color", at, 3, unit_interval());
  number(l, "intensity", at, at_least(0));
  number(l, "range", at, above(0));  // tinygltf stores an absent range as 0, so a written 0 needs this check
  if (const json* spot = member(l, "spot")) {
    const At sat = (at / "spot").cite("light.spot.schema.json");
    object(*spot, sat);
    number(*spot, "innerConeAngle", sat, {0.0, false, kHalfPi, true});
    number(*spot, "outerConeAngle", sat, {0.0, true, kHalfPi, false});
  }
}

template <typename Check>
void each(const json& doc, const char* key, const char* source, Check check) {
  const At at{key, source};
  if (const json* items = object_array(doc, key, {"", "glTF.schema.json"})) {
    for (std::size_t i = 0; i < items->size(); ++i) check((*items)[i], at[i]);
  }
}

// Specification 3.7.2.1 (Meshes, Overview): the POSITION accessor MUST have min and max defined. A cross-reference,
// so checked after every accessor and mesh has passed its own schema; an index out of range is the loader's to
// report (with the accessor count), so it is skipped here.
void check_position_bounds(const json& doc) {
  const json* meshes = member(doc, "meshes");
  const json* accessors = member(doc, "accessors");
  if (!meshes || !accessors || !accessors->is_array()) return;
  for (std::size_t m = 0; m < meshes->size(); ++m) {
    const json& prims = (*meshes)[m].at("primitives");
    for (std::size_t p = 0; p < prims.size(); ++p) {
      const json* pos = member(prims[p].at("attributes"), "POSITION");
      if (!pos) continue;
      const auto index = pos->get<double>();
      if (index >= static_cast<double>(accessors->size())) continue;
      const json& a = (*accessors)[static_cast<std::size_t>(index)];
      for (const char* bound : {"min", "max"}) {
        if (!member(a, bound)) {
          fail(At{fmt::format("accessors[{}]", static_cast<std::size_t>(index)), "specification, 3.7.2.1 Overview"} /
                   bound,
               fmt::format("is required: the accessor is the POSITION of meshes[{}].primitives[{}]", m, p));
        }
      }
    }
  }
}

}  // namespace

void check_gltf_schema(const nlohmann::json& doc) {
  if (!doc.is_object()) fail({"the document", "glTF.schema.json"}, "must be a JSON object, not " + shown(doc));
  check_asset(doc);
  check_extensions_required(doc);
  const At root{"", "glTF.schema.json"};
  if (id(doc, "scene", root) && !member(doc, "scenes")) fail(root / "scene", "needs scenes (dependencies)");
  each(doc, "scenes", "scene.schema.json", [](const json& s, const At& at) { id_array(s, "nodes", at); });
  each(doc, "nodes", "node.schema.json", check_node);
  each(doc, "meshes", "mesh.schema.json", check_mesh);
  each(doc, "accessors", "accessor.schema.json", check_accessor);
  each(doc, "bufferViews", "bufferView.schema.json", check_buffer_view);
  each(doc, "buffers", "buffer.schema.json", check_buffer);
  each(doc, "materials", "material.schema.json", check_material);
  each(doc, "textures", "texture.schema.json", check_texture);
  each(doc, "samplers", "sampler.schema.json", check_sampler);
  each(doc, "images", "image.schema.json", check_image);
  each(doc, "cameras", "camera.schema.json", check_camera);
  check_position_bounds(doc);
  if (const json* ext = member(doc, "extensions"); ext && ext->is_object()) {
    if (const json* lights = member(*ext, "KHR_lights_punctual")) {
      const At at{"extensions.KHR_lights_punctual", "glTF.KHR_lights_punctual.schema.json"};
      const json* items = object_array(object(*lights, at), "lights", at, true);
      for (std::size_t i = 0; i < items->size(); ++i) {
        check_light((*items)[i], (at / "lights")[i].cite("light.schema.json"));
      }
    }
  }
}

}  // namespace fcomb::render
