#pragma once
// A run's descriptor clouds, got before their motes are made and on every core: building one takes seconds
// (rendering its reference views and describing them), clouds of different objects are independent, and a
// cloud's bytes do not depend on the thread that built it, so a run stays a pure function of its inputs.
// Objects whose clouds share a cache key (the same shape, texture and settings) are built once.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/mote/mote_config.hpp"
#include "sim/camera/camera_config.hpp"
#include "sim/camera/scene.hpp"
#include "sim/cosim/cloud_progress.hpp"
#include "sim/scenario/scenario.hpp"

namespace smartobj::sim::cosim {

using CloudsByObject = std::map<std::string, std::vector<core::mote::DescriptorBlock>>;

// The blocks of every smart object of `s` (by name), read from the cache under `cache_dir` or built (and
// stored there). `threads` 0: one per core. The first failure, in the scenario's object order, is rethrown.
CloudsByObject fetch_clouds(const scenario::Scenario& s, const camera::Scene& scene, const camera::CameraConfig& camera,
                            const std::optional<std::filesystem::path>& cache_dir, CloudProgress& progress,
                            unsigned threads = 0);

}  // namespace smartobj::sim::cosim
