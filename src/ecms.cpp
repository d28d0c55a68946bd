#include "ecms.hpp"

#include <algorithm>

namespace lab2road {

double equivalence_at_soc(const EcmsParams& ecms, double soc) {
  const double deviation = (soc - ecms.target_soc) / ecms.half_window;
  const double penalty = 1.0 - ecms.penalty_gain * deviation * deviation * deviation;
  return std::max(0.0, ecms.equivalence_factor * penalty);
}

}  // namespace lab2road
