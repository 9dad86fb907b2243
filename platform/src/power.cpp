#include "power.h"

namespace svp {
// PLACEHOLDER (clearly labelled in the report): the paper's measured board
// figures, not a model. The activity-based model replaces this.
nlohmann::json power_report(const Soc&, const Resources&, double) {
    return {{"pl", 0.72}, {"ps", 1.68}, {"total", 2.4}, {"model", "placeholder: paper's measured figures, not computed"}};
}
}  // namespace svp
