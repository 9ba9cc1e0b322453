#include "scene/scene_loader.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <set>

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "scene/gltf_attributes.hpp"
#include "scene/gltf_json_bounds.hpp"
#include "scene/gltf_materials.hpp"
#include "scene/gltf_schema_check.hpp"
#include "scene/input_error.hpp"
#include "scene/mesh_validation.hpp"
#include "scene/normal_generation.hpp"
#include "scene/primitive_assembly.hpp"
#include "scene/texture_decode.hpp"

namespace fcomb::render {
namespace {

constexpr const char* kLightsExtension = "KHR_lights_punctual";
constexpr int kMaxNodeDepth = 256;  // deeper hierarchies are treated as malformed (and would blow the stack)

// tinygltf reports several problems as a multi-line string; the CLI contract is one line.
std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

// The scene file's bytes, read once: the bounds and schema checks and tinygltf all see these same bytes (a file
// changed between a check and tinygltf's own read could otherwise slip past the check). The size is bounded before
// reading: a .gltf is all JSON text (kMaxJsonBytes); a .glb's JSON chunk is bounded by its header, and the whole
// .glb by the 32-bit length tinygltf takes.
struct SceneBytes {
  std::vector<unsigned char> data;
  bool binary = false;
};

SceneBytes read_scene_bytes(const std::filesystem::path& path) {
  const std::string what = path.string();
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!in || ec) throw InputError(fmt::format("cannot read scene {}: {}", what, ec ? ec.message() : "open failed"));
  std::array<unsigned char, 20> header{};
  in.read(reinterpret_cast<char*>(header.data()), header.size());
  const auto got = static_cast<std::size_t>(in.gcount());
  SceneBytes out;
  out.binary = got >= 4 && std::memcmp(header.data(), "glTF", 4) == 0;
  if (out.binary) {
    // tinygltf does not check the container version; the binary layout read here is version 2's.
    uint32_t version = 0;
    if (got >= 8) std::memcpy(&version, header.data() + 4, 4);
    if (got >= 8 && version != 2) {
      throw InputError(fmt::format("malformed glTF {}: .glb container version {}, not 2", what, version));
    }
    if (size > std::numeric_limits<uint32_t>::max()) {
      throw InputError(fmt::format("malformed glTF {}: a .glb is at most 4 GiB (its length field is 32-bit)", what));
    }
    if (got == header.size()) {
      uint32_t json_length = 0;
      std::memcpy(&json_length, header.data() + 12, 4);
      check_json_size(json_length, what);
    }
    // glb header, "length": the total length of the Binary glTF, header and chunks (specification 4.4.2), so the
    // file holds nothing else; and the chunks tile that length exactly (4.4.3). Both are checked on the chunk
    // headers before the file is read, so trailing gigabytes are refused, not read.
    if (got >= 12) {
      uint32_t length = 0;
      std::memcpy(&length, header.data() + 8, 4);
      if (length != size) {
        throw InputError(fmt::format("malformed glTF {}: the .glb header's length is {} bytes, the file has {} ({})",
                                     what, length, size, length < size ? "trailing data" : "truncated"));
      }
      uint64_t at = 12;
      for (int chunk = 0; at < size; ++chunk) {
        std::array<unsigned char, 8> c{};
        in.seekg(static_cast<std::streamoff>(at));
        in.read(reinterpret_cast<char*>(c.data()), 8);
        if (chunk >= 64 || in.gcount() != 8) {
          throw InputError(fmt::format("malformed glTF {}: .glb chunk {} at byte {}: {}", what, chunk, at,
                                       chunk >= 64 ? "more than 64 chunks" : "truncated chunk header"));
        }
        uint32_t chunk_length = 0;
        std::memcpy(&chunk_length, c.data(), 4);
        at += 8 + uint64_t{chunk_length};
        if (at > size) {
          throw InputError(fmt::format("malformed glTF {}: .glb chunk {} ({} bytes) runs past the file's {} bytes",
                                       what, chunk, chunk_length, size));
        }
      }
    }
  } else {
    check_json_size(size, what);
  }
  out.data.resize(static_cast<std::size_t>(size));
  in.clear();  // a file shorter than the header set eof
  in.seekg(0);
  in.read(reinterpret_cast<char*>(out.data.data()), static_cast<std::streamsize>(out.data.size()));
  if (static_cast<std::uintmax_t>(in.gcount()) != size) {
    throw InputError(fmt::format("cannot read scene {}: it changed size while being read", what));
  }
  return out;
}

// Everything decided on the raw JSON before tinygltf walks it: size and nesting depth (tinygltf and nlohmann's
// conversion recurse once per level), then the schema's rules, on an nlohmann parse of the bounded text.
nlohmann::json check_raw_json(const SceneBytes& bytes, const std::string& what) {
  const std::string_view text =
      bytes.binary ? glb_json_chunk(bytes.data.data(), bytes.data.size(), what)
                   : std::string_view(reinterpret_cast<const char*>(bytes.data.data()), bytes.data.size());
  check_json_bounds(text, what);
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("malformed glTF {}: JSON: {}", what, e.what()));
  }
  try {
    check_gltf_schema(doc);
  } catch (const InputError& e) {
    throw InputError(fmt::format("malformed glTF {}: {}", what, e.what()));
  }
  return doc;
}

// External files (buffers, images) are read only if they are regular files inside the scene's folder: the URI,
// percent-decoded by tinygltf and joined to the folder, must stay inside it lexically (no "..", absolute path or
// other folder), and it is then opened once, component by component from the folder's own descriptor with
// O_NOFOLLOW (openat), so no symbolic link is followed -- a link is refused wherever it points, and swapping a
// file for a link after any check cannot redirect the read. The bytes come from that one descriptor, after fstat
// says it is a regular file whose size is what the scene declares (an external buffer: exactly its byteLength,
// checked before reading; an image: a PNG or JPEG whose container ends where the file does). tinygltf also looks
// relative to the working directory; the same rule applies there.
struct FolderJail {
  std::filesystem::path root;                          // canonical folder of the scene (opened as the jail)
  std::filesystem::path base;                          // the same folder as tinygltf joins URIs to (absolute)
  std::filesystem::path scene;                         // canonical scene file
  std::map<std::filesystem::path, uint64_t> declared;  // external buffer (lexical path under base) -> byteLength
  std::vector<std::filesystem::path> read{};  // every file tinygltf read (the run's inputs: no output may replace one)
};

class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }
  void reset(int fd) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = fd;
  }

 private:
  int fd_;
};

bool file_exists_any(const std::string& path, void*) {
  std::error_code ec;
  return std::filesystem::exists(path, ec);  // existing but refused files fail in read_inside, with a reason
}

bool pread_all(int fd, unsigned char* out, std::size_t n, uint64_t offset) {
  while (n > 0) {
    const ssize_t got = ::pread(fd, out, n, static_cast<off_t>(offset));
    if (got <= 0) return false;
    out += got;
    n -= static_cast<std::size_t>(got);
    offset += static_cast<uint64_t>(got);
  }
  return true;
}

// An image file's container must end where the file does (texture_decode.hpp checks the rest once it is read): a
// PNG's chunk headers are walked to IEND, a JPEG must end with its EOI marker. Decided before reading, so a 1x1
// PNG followed by a gigabyte of zeros costs a few reads, not a gigabyte.
std::string image_file_problem(int fd, uint64_t size) {
  std::array<unsigned char, 8> head{};
  if (size < 8 || !pread_all(fd, head.data(), 8, 0)) return {};
  static const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (std::memcmp(head.data(), png, 8) == 0) {
    uint64_t at = 8;
    for (uint64_t chunks = 0; at + 12 <= size && chunks < (1u << 20); ++chunks) {
      std::array<unsigned char, 8> c{};
      if (!pread_all(fd, c.data(), 8, at)) return "unreadable";
      const uint64_t length = (uint64_t{c[0]} << 24) | (uint64_t{c[1]} << 16) | (uint64_t{c[2]} << 8) | c[3];
      at += 12 + length;
      if (std::memcmp(c.data() + 4, "IEND", 4) == 0) {
        return at < size ? fmt::format("{} bytes after the PNG's IEND chunk (trailing data)", size - at) : "";
      }
    }
    return {};  // truncated or odd: the decoder's check names it
  }
  if (head[0] == 0xff && head[1] == 0xd8 && head[2] == 0xff) {
    std::array<unsigned char, 2> tail{};
    if (!pread_all(fd, tail.data(), 2, size - 2)) return "unreadable";
    if (tail[0] != 0xff || tail[1] != 0xd9)
      return "a JPEG that does not end with its end-of-image marker "
             "(truncated, or trailing data)";
  }
  return {};
}

bool read_inside(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  auto& jail = *static_cast<FolderJail*>(user);
  auto refuse = [&](const std::string& why) {
    if (err) *err += why;
    return false;
  };
  std::error_code ec;
  const std::filesystem::path full = std::filesystem::absolute(path, ec).lexically_normal();
  if (ec) return refuse("cannot resolve the path");
  const std::filesystem::path rel = full.lexically_relative(jail.base);
  if (rel.empty() || rel.is_absolute() || *rel.begin() == ".." || rel == ".") {
    return refuse("refused: outside the scene's folder " + jail.root.string());
  }
  Fd fd(::open(jail.root.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (fd.get() < 0) return refuse(fmt::format("cannot open the scene's folder: {}", std::strerror(errno)));
  for (auto it = rel.begin(); it != rel.end(); ++it) {
    const bool last = std::next(it) == rel.end();
    const int flags = O_NOFOLLOW | O_CLOEXEC | (last ? O_RDONLY | O_NONBLOCK : O_PATH | O_DIRECTORY);
    const int next = ::openat(fd.get(), it->c_str(), flags);
    if (next < 0) {
      const int error = errno;
      struct stat link {};
      if (error == ELOOP ||
          (::fstatat(fd.get(), it->c_str(), &link, AT_SYMLINK_NOFOLLOW) == 0 && S_ISLNK(link.st_mode))) {
        return refuse(
            fmt::format("refused: '{}' is a symbolic link (links are not followed: they could lead "
                        "outside the scene's folder)",
                        it->string()));
      }
      return refuse(fmt::format("cannot open: {}", std::strerror(error)));
    }
    fd.reset(next);
  }
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) return refuse(fmt::format("cannot stat: {}", std::strerror(errno)));
  if (!S_ISREG(st.st_mode)) return refuse("refused: not a regular file");
  const auto size = static_cast<uint64_t>(st.st_size);
  if (const auto d = jail.declared.find(full); d != jail.declared.end()) {
    // A larger file is refused, as a shorter one: the validator's BUFFER_BYTE_LENGTH_MISMATCH, and tinygltf's own
    // check after reading -- here before, so a gigabyte .bin declared as 140 bytes is not read.
    if (size != d->second) {
      return refuse(
          fmt::format("file size mismatch: the file has {} bytes, its buffer's byteLength is {}", size, d->second));
    }
  } else if (const std::string problem = image_file_problem(fd.get(), size); !problem.empty()) {
    return refuse(problem);
  }
  if (size > std::numeric_limits<std::size_t>::max() / 2) return refuse("too large");
  out->resize(static_cast<std::size_t>(size));
  if (!pread_all(fd.get(), out->data(), out->size(), 0)) return refuse("read failed or the file changed size");
  jail.read.push_back(jail.root / rel);
  return true;
}

// The external buffer files the JSON declares, as read_inside will be asked for them (tinygltf percent-decodes
// the URI and joins it to the folder), with their byteLength.
std::map<std::filesystem::path, uint64_t> declared_buffers(const nlohmann::json& doc,
                                                           const std::filesystem::path& base) {
  std::map<std::filesystem::path, uint64_t> out;
  const auto it = doc.find("buffers");
  if (it == doc.end() || !it->is_array()) return out;
  for (const auto& b : *it) {
    const auto uri = b.find("uri");
    const auto length = b.find("byteLength");
    if (uri == b.end() || !uri->is_string() || length == b.end() || !length->is_number()) continue;
    const std::string& u = uri->get_ref<const std::string&>();
    if (u.rfind("data:", 0) == 0) continue;
    std::string decoded;
    for (std::size_t i = 0; i < u.size(); ++i) {
      if (u[i] == '%' && i + 2 < u.size() && std::isxdigit(static_cast<unsigned char>(u[i + 1])) &&
          std::isxdigit(static_cast<unsigned char>(u[i + 2]))) {
        decoded += static_cast<char>(std::stoi(u.substr(i + 1, 2), nullptr, 16));
        i += 2;
      } else {
        decoded += u[i];
      }
    }
    const auto key = (base / decoded).lexically_normal();
    const auto bytes = static_cast<uint64_t>(std::max(0.0, length->get<double>()));
    // Two buffers naming one file with different lengths: no single size fits, tinygltf's check decides.
    if (const auto [pos, fresh] = out.emplace(key, bytes); !fresh && pos->second != bytes) pos->second = UINT64_MAX;
  }
  for (auto i = out.begin(); i != out.end();) i = i->second == UINT64_MAX ? out.erase(i) : std::next(i);
  return out;
}

tinygltf::Model parse_file(const std::filesystem::path& path, std::vector<std::filesystem::path>& files_read) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(fmt::format("cannot read scene {}: {}", path.string(),
                                 std::filesystem::exists(path, ec) ? "not a regular file" : "no such file"));
  }
  tinygltf::TinyGLTF loader;
  ImageDecodeContext images;  // images are decoded as tinygltf meets them (texture_decode.hpp)
  loader.SetImageLoader(decode_gltf_image, &images);
  FolderJail jail;
  jail.scene = std::filesystem::weakly_canonical(path, ec);
  if (!ec) jail.root = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec).parent_path(), ec);
  if (!ec) jail.base = std::filesystem::absolute(path, ec).parent_path().lexically_normal();
  if (!ec) jail.root = std::filesystem::weakly_canonical(jail.base, ec);  // the folder tinygltf resolves against
  if (ec) throw InputError(fmt::format("cannot read scene {}: {}", path.string(), ec.message()));
  loader.SetFsCallbacks({file_exists_any, tinygltf::ExpandFilePath, read_inside, tinygltf::WriteWholeFile, &jail});
  const SceneBytes bytes = read_scene_bytes(path);
  jail.declared = declared_buffers(check_raw_json(bytes, path.string()), jail.base);
  tinygltf::Model model;
  images.model = &model;
  std::string err;
  std::string warn;
  // The folder tinygltf resolves relative URIs against, as its LoadASCIIFromFile would derive it from the name.
  const std::string base_dir = path.parent_path().string();
  const auto size = static_cast<unsigned int>(bytes.data.size());  // < 4 GiB: read_scene_bytes bounds it
  const bool ok = bytes.binary
                      ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data.data(), size, base_dir)
                      : loader.LoadASCIIFromString(&model, &err, &warn,
                                                   reinterpret_cast<const char*>(bytes.data.data()), size, base_dir);
  if (!ok) {
    throw InputError(fmt::format("malformed glTF {}: {}", path.string(),
                                 one_line(err.empty() ? "tinygltf could not parse it" : err)));
  }
  // One rule for every image the file lists, used by a texture or not: it must be read and decoded (tinygltf
  // decodes them all as it parses, so a corrupt one is refused wherever it sits; a missing, unreadable or refused
  // file -- which tinygltf only warns about -- is refused the same way).
  for (std::size_t i = 0; i < model.images.size(); ++i) {
    const tinygltf::Image& image = model.images[i];
    if (image.image.empty()) {
      std::string name = fmt::format("image {}", i);
      if (!image.uri.empty() && image.uri.rfind("data:", 0) != 0) name += " '" + image.uri + "'";
      std::string why = one_line(warn);
      if (why.size() > 300) why = why.substr(0, 297) + "...";
      throw InputError(
          fmt::format("malformed glTF {}: {} could not be read (missing file, unreadable, or outside "
                      "the scene's folder){}",
                      path.string(), name, why.empty() ? "" : ": " + why));
    }
  }
  files_read = jail.read;
  files_read.push_back(jail.scene);
  return model;
}

std::string mesh_name(const tinygltf::Model& model, std::size_t mesh, std::size_t primitive) {
  const std::string& n = model.meshes[mesh].name;
  return fmt::format("mesh {}{}{} primitive {}", mesh, n.empty() ? "" : " '", n.empty() ? "" : n + "'", primitive);
}

bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

glm::dmat4 local_matrix(const tinygltf::Node& node, std::size_t index) {
  const std::string what = fmt::format("node {}", index);
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16 || !all_finite(node.matrix)) {
      throw InputError(what + ": matrix must be 16 finite numbers");
    }
    return glm::make_mat4(node.matrix.data());  // glTF matrices are column-major, as glm's
  }
  glm::dmat4 m(1.0);
  if (!node.translation.empty()) {
    if (node.translation.size() != 3 || !all_finite(node.translation)) {
      throw InputError(what + ": translation must be 3 finite numbers");
    }
    m = glm::translate(m, glm::make_vec3(node.translation.data()));
  }
  if (!node.rotation.empty()) {
    if (node.rotation.size() != 4 || !all_finite(node.rotation)) {
      throw InputError(what + ": rotation must be 4 finite numbers");
    }
    // glTF stores x, y, z, w; glm's constructor takes w first.
    glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    const double len = glm::length(q);
    if (len < 1e-12) throw InputError(what + ": rotation quaternion has zero length");
    m = m * glm::mat4_cast(q / len);
  }
  if (!node.scale.empty()) {
    if (node.scale.size() != 3 || !all_finite(node.scale)) {
      throw InputError(what + ": scale must be 3 finite numbers");
    }
    m = glm::scale(m, glm::make_vec3(node.scale.data()));
  }
  return m;
}

double number_or(const tinygltf::Value& object, const char* key, double fallback) {
  if (!object.IsObject() || !object.Has(key)) return fallback;
  const tinygltf::Value& v = object.Get(key);
  if (!v.IsNumber()) throw InputError(fmt::format("'{}' must be a number", key));
  return v.GetNumberAsDouble();
}

Material read_material(const tinygltf::Material& m, std::size_t index) {
  const std::string what = fmt::format("material {}{}", index, m.name.empty() ? "" : " '" + m.name + "'");
  Material out;
  out.name = m.name.empty() ? fmt::format("material{}", index) : m.name;
  const auto& pbr = m.pbrMetallicRoughness;
  if (pbr.baseColorFactor.size() != 4 || !all_finite(pbr.baseColorFactor)) {
    throw InputError(what + ": baseColorFactor must be 4 finite numbers");
  }
  for (int k = 0; k < 3; ++k) {
    // Already within [0, 1] (check_gltf_schema); the clamp keeps this function safe on its own.
    out.base_color[k] = static_cast<float>(std::clamp(pbr.baseColorFactor[static_cast<std::size_t>(k)], 0.0, 1.0));
  }
  if (!std::isfinite(pbr.roughnessFactor)) throw InputError(what + ": roughnessFactor is not finite");
  out.roughness = std::clamp(pbr.roughnessFactor, 0.0, 1.0);
  if (!std::isfinite(pbr.metallicFactor)) throw InputError(what + ": metallicFactor is not finite");
  out.metallic = std::clamp(pbr.metallicFactor, 0.0, 1.0);
  if (m.extras.IsObject() && m.extras.Has("fcomb")) {
    const tinygltf::Value& f = m.extras.Get("fcomb");
    if (!f.IsObject()) throw InputError(what + ": extras.fcomb must be an object");
    try {
      if (f.Has("shininess")) out.shininess = number_or(f, "shininess", 0.0);
    } catch (const InputError& e) {
      throw InputError(what + ": extras.fcomb." + e.what());
    }
    if (f.Has("model")) {
      if (!f.Get("model").IsString()) throw InputError(what + ": extras.fcomb.model must be a string");
      out.model = f.Get("model").Get<std::string>();
    }
  }
  return out;
}

Light read_light(const tinygltf::Light& l, std::size_t index, const glm::dmat4& world) {
  const std::string what = fmt::format("light {}{}", index, l.name.empty() ? "" : " '" + l.name + "'");
  Light out;
  out.name = l.name.empty() ? fmt::format("light{}", index) : l.name;
  if (l.type == "directional") {
    out.type = LightType::directional;
  } else if (l.type == "point") {
    out.type = LightType::point;
  } else if (l.type == "spot") {
    out.type = LightType::spot;
    out.inner_cone = l.spot.innerConeAngle;
    out.outer_cone = l.spot.outerConeAngle;
    if (!std::isfinite(out.inner_cone) || !std::isfinite(out.outer_cone) || out.inner_cone < 0.0 ||
        out.outer_cone <= out.inner_cone || out.outer_cone > 1.5707963267948966) {
      throw InputError(what + ": spot cone angles must satisfy 0 <= inner < outer <= pi/2");
    }
  } else {
    throw InputError(fmt::format("{}: unknown type '{}'", what, l.type));
  }
  if (!l.color.empty()) {
    if (l.color.size() != 3 || !all_finite(l.color)) throw InputError(what + ": color must be 3 finite numbers");
    out.color = glm::clamp(glm::make_vec3(l.color.data()), 0.0, 1.0);
  }
  if (!std::isfinite(l.intensity) || l.intensity < 0.0) throw InputError(what + ": intensity must be finite and >= 0");
  out.intensity = l.intensity;
  if (!std::isfinite(l.range) || l.range < 0.0) throw InputError(what + ": range must be finite and >= 0");
  out.range = l.range;
  out.position = glm::dvec3(world[3]);
  const glm::dvec3 dir = glm::dmat3(world) * glm::dvec3(0.0, 0.0, -1.0);
  if (!(glm::length(dir) > 1e-12)) throw InputError(what + ": its node's transform collapses the direction");
  out.direction = glm::normalize(dir);
  return out;
}

std::optional<Camera> read_camera(const tinygltf::Camera& c, std::size_t index, const glm::dmat4& world) {
  if (c.type != "perspective") return std::nullopt;  // orthographic cameras are skipped, not an error
  const std::string what = fmt::format("camera {}", index);
  const auto& p = c.perspective;
  if (!std::isfinite(p.yfov) || p.yfov <= 0.0 || p.yfov >= 3.14159) {
    throw InputError(what + ": yfov must be in (0, pi)");
  }
  if (!std::isfinite(p.znear) || p.znear <= 0.0) throw InputError(what + ": znear must be > 0");
  if (!std::isfinite(p.zfar) || p.zfar < 0.0 || (p.zfar > 0.0 && p.zfar <= p.znear)) {
    throw InputError(what + ": zfar must be > znear (or absent)");
  }
  Camera out;
  out.name = c.name.empty() ? fmt::format("camera{}", index) : c.name;
  out.eye = glm::dvec3(world[3]);
  const glm::dmat3 r(world);
  const glm::dvec3 forward = r * glm::dvec3(0.0, 0.0, -1.0);
  glm::dvec3 up = r * glm::dvec3(0.0, 1.0, 0.0);
  if (!(glm::length(forward) > 1e-12)) throw InputError(what + ": its node's transform collapses the view direction");
  out.forward = glm::normalize(forward);
  up -= glm::dot(up, out.forward) * out.forward;  // Gram-Schmidt: tolerate skewed node transforms
  out.up = glm::length(up) > 1e-12 ? glm::normalize(up) : glm::dvec3(0.0, 1.0, 0.0);
  out.yfov = p.yfov;
  out.znear = p.znear;
  if (p.zfar > 0.0) out.zfar = p.zfar;
  return out;
}

class Builder {
 public:
  Builder(const tinygltf::Model& model, Scene& scene) : model_(model), scene_(scene), textures_(model, scene) {}

  void add_node(int index, const glm::dmat4& parent, int depth, std::set<int>& path) {
    if (index < 0 || static_cast<std::size_t>(index) >= model_.nodes.size()) {
      throw InputError(fmt::format("node {} does not exist ({} nodes)", index, model_.nodes.size()));
    }
    if (depth > kMaxNodeDepth) throw InputError(fmt::format("node hierarchy deeper than {}", kMaxNodeDepth));
    if (!path.insert(index).second) throw InputError(fmt::format("node {} is its own ancestor (cycle)", index));
    // glTF nodes form disjoint strict trees. A node reached twice (two parents, or listed twice) would be drawn
    // once per path, and a chain of nodes that each list the next one twice has 2^depth paths.
    if (!visited_.insert(index).second) {
      throw InputError(fmt::format("node {} has more than one parent (glTF nodes must form strict trees)", index));
    }
    const auto i = static_cast<std::size_t>(index);
    const tinygltf::Node& node = model_.nodes[i];
    const glm::dmat4 world = parent * local_matrix(node, i);

    if (node.mesh >= 0) add_mesh(node, i, world);
    if (node.mesh < -1 || node.mesh >= static_cast<int>(model_.meshes.size())) {
      throw InputError(fmt::format("node {}: mesh {} does not exist", index, node.mesh));
    }
    if (node.camera >= 0 && !scene_.camera) {
      if (static_cast<std::size_t>(node.camera) >= model_.cameras.size()) {
        throw InputError(fmt::format("node {}: camera {} does not exist", index, node.camera));
      }
      scene_.camera = read_camera(model_.cameras[static_cast<std::size_t>(node.camera)],
                                  static_cast<std::size_t>(node.camera), world);
    }
    if (auto ext = node.extensions.find(kLightsExtension); ext != node.extensions.end()) {
      const tinygltf::Value& v = ext->second;
      if (!v.IsObject() || !v.Has("light") || !v.Get("light").IsInt()) {
        throw InputError(fmt::format("node {}: {} must hold an integer 'light'", index, kLightsExtension));
      }
      const int light = v.Get("light").GetNumberAsInt();
      if (light < 0 || static_cast<std::size_t>(light) >= model_.lights.size()) {
        throw InputError(
            fmt::format("node {}: light {} does not exist ({} lights)", index, light, model_.lights.size()));
      }
      scene_.lights.push_back(
          read_light(model_.lights[static_cast<std::size_t>(light)], static_cast<std::size_t>(light), world));
    }
    for (int child : node.children) add_node(child, world, depth + 1, path);
    path.erase(index);
  }

 private:
  void add_mesh(const tinygltf::Node& node, std::size_t node_index, const glm::dmat4& world) {
    const auto mesh = static_cast<std::size_t>(node.mesh);
    if (mesh >= model_.meshes.size()) return;  // reported by the caller
    for (double v : {world[0][0], world[1][1], world[2][2], world[3][0], world[3][1], world[3][2]}) {
      if (!std::isfinite(v)) throw InputError(fmt::format("node {}: world transform is not finite", node_index));
    }
    const double det = glm::determinant(glm::dmat3(world));
    if (!std::isfinite(det)) throw InputError(fmt::format("node {}: world transform is not finite", node_index));
    if (std::abs(det) < 1e-300) {
      // A zero scale hides a node in many files; there is nothing to draw and no normal matrix.
      scene_.warnings.push_back(fmt::format("node {} has a singular transform: skipped", node_index));
      return;
    }
    const auto& prims = model_.meshes[mesh].primitives;
    for (std::size_t p = 0; p < prims.size(); ++p) {
      const std::optional<uint32_t> drawn = primitive(mesh, p);
      if (!drawn) {  // points or lines: read and checked, not drawn
        require_material(prims[p].material, mesh, p);
        continue;
      }
      DrawInstance d;
      d.primitive = *drawn;
      d.material = material(prims[p].material, mesh, p);
      d.world = world;
      scene_.instances.push_back(d);
      const Bounds& b = scene_.primitives[d.primitive].bounds;
      for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 c((corner & 1) ? b.max.x : b.min.x, (corner & 2) ? b.max.y : b.min.y,
                           (corner & 4) ? b.max.z : b.min.z);
        scene_.bounds.extend(glm::dvec3(world * glm::dvec4(c, 1.0)));
      }
    }
  }

  // The scene's primitive for mesh `mesh` primitive `p`, or none when its mode draws no triangles.
  std::optional<uint32_t> primitive(std::size_t mesh, std::size_t p) {
    const auto key = std::make_pair(mesh, p);
    if (auto it = primitive_index_.find(key); it != primitive_index_.end()) return it->second;
    const tinygltf::Primitive& prim = model_.meshes[mesh].primitives[p];
    const std::string what = mesh_name(model_, mesh, p);
    const auto pos = prim.attributes.find("POSITION");
    if (pos == prim.attributes.end()) {
      // "When positions are not specified, client implementations SHOULD skip primitive's rendering" (spec
      // §3.7.2.1). Its indices, if any, are still read, so a broken accessor is refused as for a drawn primitive.
      if (prim.indices >= 0) read_index_accessor(model_, prim.indices, what + " indices");
      return skip(key, what, "no POSITION attribute", mode_name(prim.mode));
    }
    MeshPrimitive out;
    out.name = what;
    out.positions = read_vec3_accessor(model_, pos->second, what + " POSITION");
    require_finite(out.positions, what + " POSITION");
    std::vector<uint32_t> vertices;  // in the order the mode assembles them
    if (prim.indices >= 0) {
      vertices = read_index_accessor(model_, prim.indices, what + " indices");
    } else {
      if (out.positions.size() > std::numeric_limits<uint32_t>::max()) throw InputError(what + ": too many vertices");
      vertices.resize(out.positions.size());
      for (std::size_t i = 0; i < vertices.size(); ++i) vertices[i] = static_cast<uint32_t>(i);
    }
    require_indices_below(vertices, out.positions.size(), what);
    if (const auto nrm = prim.attributes.find("NORMAL"); nrm != prim.attributes.end()) {
      out.normals = read_vec3_accessor(model_, nrm->second, what + " NORMAL");
      if (out.normals.size() != out.positions.size()) {
        throw InputError(
            fmt::format("{}: NORMAL has {} elements, POSITION {}", what, out.normals.size(), out.positions.size()));
      }
      if (!normalize_normals(out.normals)) {
        scene_.warnings.push_back(what + ": NORMAL has non-finite or non-unit values, regenerated");
        out.normals.clear();
      }
    }
    if (!mode_has_triangles(prim.mode)) {
      // Checked like a drawn primitive above (a broken file is refused whatever its mode), then left out.
      return skip(key, what, mode_name(prim.mode) + " is not drawn (no surface to shade)", mode_name(prim.mode));
    }
    out.indices = triangle_list(prim.mode, vertices, what);
    if (out.normals.empty()) {
      out.normals = smooth_normals(out.positions, out.indices);
      out.generated_normals = true;
    }
    read_optional_attributes(model_, prim, out, scene_.warnings);
    for (const glm::vec3& v : out.positions) out.bounds.extend(glm::dvec3(v));
    const auto index = static_cast<uint32_t>(scene_.primitives.size());
    scene_.primitives.push_back(std::move(out));
    primitive_index_[key] = index;
    return index;
  }

  std::optional<uint32_t> skip(const std::pair<std::size_t, std::size_t>& key, const std::string& what,
                               const std::string& why, const std::string& mode) {
    scene_.warnings.push_back(fmt::format("{}: {}: skipped", what, why));
    scene_.skipped_primitives.push_back({key.first, key.second, mode, why});
    primitive_index_[key] = std::nullopt;
    return std::nullopt;
  }

  void require_material(int index, std::size_t mesh, std::size_t p) const {
    if (index < -1 || index >= static_cast<int>(model_.materials.size())) {
      throw InputError(fmt::format("{}: material {} does not exist", mesh_name(model_, mesh, p), index));
    }
  }

  uint32_t material(int index, std::size_t mesh, std::size_t p) {
    require_material(index, mesh, p);
    if (auto it = material_index_.find(index); it != material_index_.end()) return it->second;
    Material m;
    if (index >= 0) {
      const tinygltf::Material& g = model_.materials[static_cast<std::size_t>(index)];
      m = read_material(g, static_cast<std::size_t>(index));
      textures_.read(g, fmt::format("material {}{}", index, g.name.empty() ? "" : " '" + g.name + "'"), m);
    } else {
      m.name = "default";  // the glTF default material: white, roughness 1
    }
    const auto out = static_cast<uint32_t>(scene_.materials.size());
    scene_.materials.push_back(std::move(m));
    material_index_[index] = out;
    return out;
  }

  const tinygltf::Model& model_;
  Scene& scene_;
  std::map<std::pair<std::size_t, std::size_t>, std::optional<uint32_t>> primitive_index_;
  std::map<int, uint32_t> material_index_;
  std::set<int> visited_;
  MaterialTextureReader textures_;
};

std::vector<int> root_nodes(const tinygltf::Model& model) {
  if (!model.scenes.empty()) {
    int s = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (s >= static_cast<int>(model.scenes.size())) {
      throw InputError(fmt::format("default scene {} does not exist ({} scenes)", s, model.scenes.size()));
    }
    return model.scenes[static_cast<std::size_t>(s)].nodes;
  }
  // No scenes: every node that is nobody's child, as viewers do.
  std::vector<bool> is_child(model.nodes.size(), false);
  for (const auto& n : model.nodes) {
    for (int c : n.children) {
      if (c >= 0 && static_cast<std::size_t>(c) < is_child.size()) is_child[static_cast<std::size_t>(c)] = true;
    }
  }
  std::vector<int> roots;
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    if (!is_child[i]) roots.push_back(static_cast<int>(i));
  }
  return roots;
}

}  // namespace

Scene load_scene(const std::filesystem::path& path) {
  std::vector<std::filesystem::path> files_read;
  const tinygltf::Model model = parse_file(path, files_read);
  Scene scene;
  scene.name = path.stem().string();
  scene.input_files = std::move(files_read);
  for (const std::string& name : model.extensionsUsed) {
    if (std::find(std::begin(kImplementedExtensions), std::end(kImplementedExtensions), name) ==
            std::end(kImplementedExtensions) &&
        std::find(scene.ignored_extensions.begin(), scene.ignored_extensions.end(), name) ==
            scene.ignored_extensions.end()) {
      scene.ignored_extensions.push_back(name);
      scene.warnings.push_back(fmt::format("extension {} is not implemented: ignored", name));
    }
  }
  try {
    Builder builder(model, scene);
    std::set<int> ancestors;
    for (int root : root_nodes(model)) builder.add_node(root, glm::dmat4(1.0), 0, ancestors);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", path.string(), e.what()));
  }
  if (scene.instances.empty()) {
    std::set<std::string> reasons;
    for (const SkippedPrimitive& p : scene.skipped_primitives) reasons.insert(p.reason);
    std::string why;
    for (const std::string& r : reasons) why += (why.empty() ? "" : "; ") + r;
    throw InputError(fmt::format("{}: the scene has no triangles to draw{}", path.string(),
                                 why.empty() ? "" : fmt::format(" (every primitive is skipped: {})", why)));
  }
  return scene;
}

}  // namespace fcomb::render
