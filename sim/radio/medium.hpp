#pragma once
// The shared 2.4 GHz channel: owns every radio node, evaluates the channel for each transmission at each
// node, and decides each reception from the SINR over its duration.
//
// Reception model (documented choice): a receiver synchronises on the first frame whose power reaches the
// sensitivity while it is listening, and stays locked on it (CC2420 has no capture of a later, stronger
// frame). Interference is the sum of every other concurrent transmission's power at the receiver, tracked
// as a step function over the frame; the frame's error-sensitive bits (PHR + PSDU) are spread uniformly over
// its airtime, and P(success) = prod_segments (1 - BER(SINR_seg))^bits_seg with the 802.15.4 O-QPSK BER. One
// uniform draw decides; if the frame would have failed with noise alone the loss is "bit errors", otherwise
// "collision". Fast fading is drawn once per frame and link (block fading over a frame of ~1.5 ms).
// RSSI = the CC2420 register of signal + interference + noise averaged over the 8 symbols after the SFD.
// CCA (energy detection) compares the total power at the node at the end of its 8-symbol window.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "core/common/rng.hpp"
#include "sim/kernel/random_streams.hpp"
#include "sim/kernel/simulator.hpp"
#include "sim/radio/channel.hpp"
#include "sim/radio/radio_config.hpp"
#include "sim/radio/radio_events.hpp"
#include "sim/radio/radio_node.hpp"
#include "sim/radio/ranging_radio.hpp"
#include "sim/radio/wall_map.hpp"

namespace smartobj::sim::radio {

class Medium {
 public:
  // Invalid config: std::invalid_argument listing the problems (validate()).
  Medium(kernel::Simulator& sim, RadioConfig config, const kernel::RandomStreams& streams,
         std::vector<RadioWall> walls = {});
  Medium(const Medium&) = delete;
  Medium& operator=(const Medium&) = delete;
  ~Medium();

  // Address 0xFFFF or a duplicate: std::invalid_argument. The node starts powered on, listening.
  RadioNode& add_node(std::uint16_t address, PositionProvider position);
  RadioNode* node(std::uint16_t address);
  std::size_t node_count() const { return nodes_.size(); }

  void set_event_callback(std::function<void(const RadioEvent&)> callback) { on_event_ = std::move(callback); }
  // Losses a fault injects (sim/faults): asked, after the frame's own reception draw, of each frame a node
  // would receive; true loses it as LossReason::kInterference. Unset: never asked, so a run without faults
  // draws exactly what it drew before.
  using InjectedLoss = std::function<bool(std::uint16_t receiver, core::common::Point2D at)>;
  void set_injected_loss(InjectedLoss loss) { injected_loss_ = std::move(loss); }
  bool has_injected_loss() const { return static_cast<bool>(injected_loss_); }
  const RadioStats& stats() const { return stats_; }
  std::vector<NodeEnergy> energy() const;  // every node, up to now, in order of creation

  const RadioConfig& config() const { return config_; }
  Channel& channel() { return channel_; }
  // The ranging radio (RangingConfig), nullptr when the nodes have none.
  const RangingRadio* ranging() const { return ranging_ ? &*ranging_ : nullptr; }
  // A node's transmit-power and antenna-gain offset (ChannelConfig::device_gain_sigma_db; 0 without spread).
  double device_gain_db(std::uint16_t address) const;
  kernel::Simulator& simulator() { return sim_; }

 private:
  friend class RadioNode;
  struct Transmission {
    std::uint64_t id;
    std::uint32_t sender;
    core::ports::RadioFrame frame;
    double tx_power_dbm;
    Time start, end;
    std::vector<double> rx_mw;  // power at each node (index), 0 for the sender
  };
  struct Reception {
    std::uint64_t tx_id;
    bool addressed;  // the frame is for this node (or broadcast): only then are outcomes reported
    double signal_mw;
    double signal_dbm;
    Time start, end;
    std::vector<std::pair<Time, double>> interference;  // (from, mW) steps
  };
  struct PhyState {
    double incoming_mw = 0;  // sum over transmissions on the air of their power here
    std::optional<Reception> rx;
  };

  // Called by nodes.
  double channel_power_dbm(std::uint32_t index) const;  // total incoming + noise, for CCA
  void begin_transmission(RadioNode& sender, const core::ports::RadioFrame& frame);
  void abort_reception(std::uint32_t index, LossReason reason);
  void report_channel_access_failure(const RadioNode& sender, const core::ports::RadioFrame& frame);

  void end_transmission(std::uint64_t tx_id);
  void finish_reception(std::uint32_t index, const Transmission& tx);
  void emit(const RadioEvent& e) {
    if (on_event_) on_event_(e);
  }
  void report_loss(const Transmission& tx, std::uint32_t receiver, double power_dbm, double sinr_db, LossReason r);
  // The fields every event about `tx` shares; `receiver` is a node address.
  RadioEvent event_about(RadioEventKind kind, const Transmission& tx, std::uint16_t receiver) const;
  bool addressed_to(const core::ports::RadioFrame& f, std::uint32_t index) const;

  kernel::Simulator& sim_;
  RadioConfig config_;
  std::uint64_t master_seed_;
  WallMap walls_;
  Channel channel_;
  core::common::Rng fading_rng_;
  core::common::Rng reception_rng_;
  double noise_mw_;
  std::vector<std::unique_ptr<RadioNode>> nodes_;
  std::vector<double> device_gain_db_;  // by node index
  std::optional<RangingRadio> ranging_;
  std::vector<PhyState> phy_;
  std::map<std::uint16_t, std::uint32_t> by_address_;
  std::vector<Transmission> on_air_;
  std::uint64_t next_tx_id_ = 1;
  RadioStats stats_;
  std::function<void(const RadioEvent&)> on_event_;
  InjectedLoss injected_loss_;
};

}  // namespace smartobj::sim::radio
