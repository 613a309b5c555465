#pragma once
// The continuity report as a JSON object (to_json), for reports that add keys of their own.
#include <nlohmann/json.hpp>

#include "meshspline/continuity.hpp"

namespace meshspline::analysis {

nlohmann::ordered_json continuity_json(const ContinuityReport& report);

}  // namespace meshspline::analysis
