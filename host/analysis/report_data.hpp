// Committed measurement data (report/data/) embedded at build time by cmake/EmbedText.cmake, so defaults that
// come from a measurement are read from the measurement itself and cannot drift from it.
#pragma once

#include <string_view>

namespace fcomb {

// The bytes of report/data/<name> as committed when fcomb was built (embedded: bench.json, conform.json). Throws
// std::out_of_range for a name that is not embedded.
std::string_view report_data(std::string_view name);

}  // namespace fcomb
