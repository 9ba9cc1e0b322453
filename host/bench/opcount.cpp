#include "bench/opcount.hpp"

#include <cstring>
#include <stdexcept>

#include <spirv/unified1/GLSL.std.450.h>
#include <spirv/unified1/spirv.hpp>

namespace fcomb::bench {

OpCounts count_ops(std::span<const uint32_t> words) {
  if (words.size() < 5 || words[0] != spv::MagicNumber) throw std::invalid_argument("not a SPIR-V module");
  OpCounts c;
  uint32_t glsl_set = 0;
  for (std::size_t i = 5; i < words.size();) {
    const uint32_t count = words[i] >> 16, op = words[i] & 0xffffu;
    if (count == 0 || i + count > words.size()) throw std::invalid_argument("truncated SPIR-V instruction");
    const auto* operands = &words[i + 1];
    switch (static_cast<spv::Op>(op)) {
      case spv::OpExtInstImport:
        if (std::strncmp(reinterpret_cast<const char*>(operands + 1), "GLSL.std.450", 12) == 0) glsl_set = operands[0];
        break;
      case spv::OpExtInst:
        if (operands[2] == glsl_set) {
          switch (operands[3]) {
            case GLSLstd450Fma: ++c.fma; break;
            case GLSLstd450FMin:
            case GLSLstd450FMax:
            case GLSLstd450FClamp:
            case GLSLstd450NMin:
            case GLSLstd450NMax:
            case GLSLstd450NClamp:
            case GLSLstd450FAbs:
            case GLSLstd450SClamp:
            case GLSLstd450SMin:
            case GLSLstd450SMax:
            case GLSLstd450UClamp:
            case GLSLstd450UMin:
            case GLSLstd450UMax: ++c.min_max_clamp; break;
            case GLSLstd450Pow:
            case GLSLstd450Exp:
            case GLSLstd450Exp2:
            case GLSLstd450Log:
            case GLSLstd450Log2:
            case GLSLstd450Sqrt:
            case GLSLstd450InverseSqrt:
            case GLSLstd450Sin:
            case GLSLstd450Cos: ++c.transcendental; break;
            default: break;
          }
        }
        break;
      case spv::OpFAdd:
      case spv::OpFSub:
      case spv::OpFMul:
      case spv::OpFNegate:
      case spv::OpVectorTimesScalar: ++c.add_mul; break;
      case spv::OpFDiv: ++c.div; break;
      case spv::OpSelect: ++c.select; break;
      case spv::OpBranchConditional:
      case spv::OpSwitch: ++c.branch; break;
      case spv::OpFConvert:
      case spv::OpConvertFToS:
      case spv::OpConvertSToF:
      case spv::OpConvertFToU:
      case spv::OpConvertUToF: ++c.convert; break;
      default:
        if (op >= spv::OpFOrdEqual && op <= spv::OpFUnordGreaterThanEqual) ++c.compare;
        break;
    }
    i += count;
  }
  return c;
}

}  // namespace fcomb::bench
