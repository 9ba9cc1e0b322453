// The CPU this process runs on, as a CPU Vulkan driver's JIT sees it. lavapipe's LLVM compiles for the host CPU's
// features, so its timings and code belong to a CPU kind: on x86-64, AVX-512 (F + VL: EVEX code with 32 vector
// registers, still 256-bit vectors in llvmpipe) or AVX2 (16). Recorded in every benchmark file, so readers compare
// runs of the same kind only (tools/lavapipe_jit.py reads it the same way).
#pragma once

#include <string>

namespace fcomb::bench {

struct HostCpu {
  std::string model;         // /proc/cpuinfo's "model name" ("unknown" where absent)
  std::string isa;           // "AVX-512", "AVX2", "AVX", or the machine's architecture
  int vector_registers = 0;  // 32, 16; 0 where not known
};

// From /proc/cpuinfo's first processor (`cpuinfo` names another file, for tests).
HostCpu host_cpu(const std::string& cpuinfo = "/proc/cpuinfo");

}  // namespace fcomb::bench
