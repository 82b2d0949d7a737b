#pragma once
// `steadymap evaluate`: the trajectory metrics (formats/core/trajectory_metrics.h) as JSON or text.
#include <string>

#include "steadymap/formats/core/trajectory_metrics.h"

namespace steadymap {

std::string evaluation_to_json(const EvaluationResult& result);
std::string evaluation_to_text(const EvaluationResult& result);

}  // namespace steadymap
