// The mission's Discovery Mode (PAPER.md step 3): the other motes told to SLEEP, the target's descriptor
// blocks requested and, once the transfer ends, decoded into the cloud the recogniser looks for.
#include <string>
#include <vector>

#include "core/robot/mission.hpp"
#include "core/robot/mission_target.hpp"
#include "core/vision/cloud_block.hpp"

namespace smartobj::core::robot {

// Discovery Mode (PAPER.md step 3): quiet the other motes, ask the target for its appearance.
void Mission::enter_discovery_mode() {
  command(0, 0);
  Target& t = *target_;
  if (t.recogniser) {  // the cloud came with an earlier viewpoint
    start_scan();
    return;
  }
  // The other motes are quieted for the transfer only: with every block in hand from an earlier search there
  // is none, and a SLEEP would only keep the next target deaf for sleep.
  int slept = 0;
  if (!explorer_.discovery().holds_all_blocks(t.id))
    for (const auto& [id, m] : explorer_.discovery().motes())
      if (id != t.id) {
        explorer_.discovery().send_sleep(id, config_.sleep);
        ++slept;
      }
  set_phase(MissionPhase::kTransfer);
  emit(Event::kDiscoveryMode, t.id, "SLEEP to " + std::to_string(slept) + " motes, DESCRIPTOR_REQUEST");
  if (!explorer_.discovery().request_descriptors(t.id)) give_up("descriptor request refused (unknown block count)");
}

void Mission::on_transfer(const TransferStatus& s) {
  if (phase_ != MissionPhase::kTransfer || !target_ || s.mote_id != target_->id || !s.finished) return;
  std::vector<vision::Block> blocks;
  if (const auto* got = explorer_.discovery().blocks(s.mote_id))
    for (const auto& [sid, bytes] : *got) blocks.push_back({sid, bytes});
  vision::CloudDecode decoded = vision::cloud_from_blocks(blocks);
  emit(Event::kDescriptors, s.mote_id,
       std::to_string(s.blocks_received) + "/" + std::to_string(s.block_count) + " blocks in " +
           std::to_string(s.rounds) + " requests, " + std::to_string(decoded.rejected.size()) + " rejected");
  if (decoded.cloud.size() < config_.min_blocks) {
    give_up_for_now(GiveUpKind::kTransfer, blocks.empty() ? "mote silent: no descriptor arrived" : "too few valid descriptors");
    return;
  }
  if (decoded.cloud.method != config_.method) {
    const std::string theirs(vision::method_name(decoded.cloud.method)), ours(vision::method_name(config_.method));
    emit(Event::kDescriptorMethod, s.mote_id,
         "a " + theirs + " cloud: this target's frames are described with " + theirs + " instead of " + ours);
    target_->extractor = frame_extractor(decoded.cloud.method, config_.frame_max_features);
  }
  target_->cloud_size = decoded.cloud.size();
  target_->cloud = std::move(decoded.cloud);
  target_->recogniser = std::make_unique<vision::Recogniser>(target_->cloud, config_.recogniser);
  start_scan();
}

}  // namespace smartobj::core::robot
