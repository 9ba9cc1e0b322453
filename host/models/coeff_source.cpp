#include "coeff_source.hpp"

namespace fcomb {

std::string_view to_string(CoeffSource s) {
  switch (s) {
    case CoeffSource::exact: return "exact";
    case CoeffSource::paper_closed_form: return "paper_closed_form";
    case CoeffSource::paper_fit: return "paper_fit";
    case CoeffSource::per_pixel_fit: return "per_pixel_fit";
  }
  return "?";
}

std::string_view to_string(ConnectSource s) {
  switch (s) {
    case ConnectSource::exact: return "exact";
    case ConnectSource::paper_precise: return "paper_precise";
    case ConnectSource::paper_simplified: return "paper_simplified";
  }
  return "?";
}

std::optional<CoeffSource> parse_coeff_source(std::string_view s) {
  for (auto v :
       {CoeffSource::exact, CoeffSource::paper_closed_form, CoeffSource::paper_fit, CoeffSource::per_pixel_fit}) {
    if (s == to_string(v)) return v;
  }
  return std::nullopt;
}

std::optional<ConnectSource> parse_connect_source(std::string_view s) {
  for (auto v : {ConnectSource::exact, ConnectSource::paper_precise, ConnectSource::paper_simplified}) {
    if (s == to_string(v)) return v;
  }
  return std::nullopt;
}

ConnectSource default_connect_source(CoeffSource s) {
  switch (s) {
    case CoeffSource::exact: return ConnectSource::exact;
    case CoeffSource::paper_closed_form: return ConnectSource::paper_precise;
    case CoeffSource::paper_fit: return ConnectSource::paper_simplified;
    case CoeffSource::per_pixel_fit: return ConnectSource::exact;  // no F_COMB junction of its own
  }
  return ConnectSource::exact;
}

}  // namespace fcomb
