// tinygltf's implementation compiled into the fuzzer with the fuzzer's instrumentation, so libFuzzer sees coverage
// inside the glTF parser too (Debian's libtinygltf.so is not instrumented). The executable's definitions take
// precedence over the shared library's (ELF symbol interposition). Images are never decoded (the loader installs
// its own image callback), so stb_image is left out.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#include <tiny_gltf.h>
