// The fragment measurements' stand-in for executables built without the renderer (fcomb-core).
#include <stdexcept>

#include "bench/fragment.hpp"

namespace fcomb::bench {

bool fragment_available() { return false; }

std::vector<FragmentResult> measure_fragment(const vk::Device&, const FragmentScene&, const FragmentOptions&) {
  throw std::logic_error("measure_fragment called in a build without the renderer (check fragment_available)");
}

std::vector<FragmentPart> measure_fragment_breakdown(const vk::Device&, const FragmentScene&, const FragmentOptions&) {
  throw std::logic_error(
      "measure_fragment_breakdown called in a build without the renderer (check fragment_available)");
}

}  // namespace fcomb::bench
