#include "core/slam/mote_table.hpp"

#include "core/common/config_text.hpp"

namespace smartobj::core::slam {

std::string motes_csv(const std::vector<MoteEstimate>& motes) {
  using config::shortest;
  std::string out =
      "id,status,init_time_s,x_m,y_m,cov_xx,cov_xy,cov_yy,guess_x_m,guess_y_m,observations,rejected,reinitialisations\n";
  for (const auto& m : motes) {
    const std::string xy = shortest(m.mean.x()) + "," + shortest(m.mean.y());
    out += std::to_string(m.id) + "," + (m.initialised ? "mapped" : "initialising") + "," +
           (m.init_time ? shortest(m.init_time->seconds()) : "") + "," +
           (m.initialised ? xy + "," + shortest(m.cov(0, 0)) + "," + shortest(m.cov(0, 1)) + "," + shortest(m.cov(1, 1)) + ",,"
                          : std::string(",,,,,") + xy) +
           "," + std::to_string(m.observations) + "," + std::to_string(m.rejected) + "," +
           std::to_string(m.reinitialisations) + "\n";
  }
  return out;
}

}  // namespace smartobj::core::slam
