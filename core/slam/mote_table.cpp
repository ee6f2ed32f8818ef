#include "core/slam/mote_table.hpp"

#include "core/common/config_text.hpp"

namespace smartobj::core::slam {

std::string motes_csv(const std::vector<MoteEstimate>& motes) {
  using config::shortest;
  std::string out = "id,initialised,init_time_s,x_m,y_m,cov_xx,cov_xy,cov_yy,observations,rejected,reinitialisations\n";
  for (const auto& m : motes) {
    out += std::to_string(m.id) + "," + (m.initialised ? "1" : "0") + "," +
           (m.init_time ? shortest(m.init_time->seconds()) : "") + "," + shortest(m.mean.x()) + "," +
           shortest(m.mean.y()) + "," + shortest(m.cov(0, 0)) + "," + shortest(m.cov(0, 1)) + "," + shortest(m.cov(1, 1)) +
           "," + std::to_string(m.observations) + "," + std::to_string(m.rejected) + "," +
           std::to_string(m.reinitialisations) + "\n";
  }
  return out;
}

}  // namespace smartobj::core::slam
