#include "core/ranging/path_loss.hpp"

#include <cassert>
#include <cmath>
#include <numbers>

namespace smartobj::core::ranging {

double PathLossModel::range_from_dbm(double p_dbm) const {
  assert(n_p > 0.0 && d0_m > 0.0);
  return d0_m * std::pow(10.0, (a_dbm - p_dbm) / (10.0 * n_p));
}

}  // namespace smartobj::core::ranging
