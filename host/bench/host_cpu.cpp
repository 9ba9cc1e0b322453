#include "bench/host_cpu.hpp"

#include <fstream>
#include <set>
#include <sstream>
#include <sys/utsname.h>

namespace fcomb::bench {
namespace {

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

}  // namespace

HostCpu host_cpu(const std::string& cpuinfo) {
  HostCpu cpu;
  std::ifstream in(cpuinfo);
  std::set<std::string> flags;
  bool have_flags = false;
  for (std::string line; std::getline(in, line);) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    const std::string key = trimmed(line.substr(0, colon));
    const std::string value = trimmed(line.substr(colon + 1));
    if (key == "model name" && cpu.model.empty()) cpu.model = value;
    if (key == "flags" && !have_flags) {
      have_flags = true;
      std::istringstream words(value);
      for (std::string w; words >> w;) flags.insert(w);
    }
  }
  if (cpu.model.empty()) cpu.model = "unknown";
  if (flags.count("avx512f") && flags.count("avx512vl")) {
    cpu.isa = "AVX-512";
    cpu.vector_registers = 32;
  } else if (flags.count("avx2")) {
    cpu.isa = "AVX2";
    cpu.vector_registers = 16;
  } else if (flags.count("avx")) {
    cpu.isa = "AVX";
    cpu.vector_registers = 16;
  } else {
    utsname u{};
    cpu.isa = uname(&u) == 0 ? std::string(u.machine) : "unknown";
  }
  return cpu;
}

}  // namespace fcomb::bench
