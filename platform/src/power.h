#pragma once
// Power of a run (SPEC 9): placeholder until the activity-based model lands.
#include <nlohmann/json.hpp>
#include "resources.h"
#include "soc.h"

namespace svp {
nlohmann::json power_report(const Soc& soc, const Resources& res, double fps);
}
