// The conformance report as a terminal table and as JSON.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "conform/harness.hpp"

namespace fcomb::conform {

std::string summary_table(const ConformReport& r);
std::string approximation_table(const ConformReport& r);
std::string worst_offenders(const ConformReport& r);
nlohmann::json to_json(const ConformReport& r);

}  // namespace fcomb::conform
