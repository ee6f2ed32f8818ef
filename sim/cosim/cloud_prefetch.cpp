#include "sim/cosim/cloud_prefetch.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <stdexcept>
#include <thread>

#include "sim/cosim/descriptor_store.hpp"

namespace smartobj::sim::cosim {

namespace {

struct Job {
  std::string key;
  std::string object;                  // the first object with this key (named in progress and errors)
  const camera::Solid* solid = nullptr;
  scenario::DescriptorConfig settings;
  StoredBlocks result;
  std::exception_ptr error;
};

}  // namespace

CloudsByObject fetch_clouds(const scenario::Scenario& s, const camera::Scene& scene, const camera::CameraConfig& camera,
                            const std::optional<std::filesystem::path>& cache_dir, CloudProgress& progress,
                            unsigned threads) {
  if (!s.mission) return {};
  std::vector<Job> jobs;
  std::map<std::string, std::size_t> job_of_object;
  for (const auto& o : s.objects) {
    if (!o.is_smart()) continue;
    const auto solid = std::find_if(scene.objects.begin(), scene.objects.end(), [&](const camera::Solid& x) { return x.name == o.name; });
    if (solid == scene.objects.end()) throw std::logic_error("no scene solid for object " + o.name);
    scenario::DescriptorConfig own = s.mission->descriptors;
    if (o.descriptor_method) own.method = *o.descriptor_method;
    const std::string key = descriptor_key(*solid, camera, own);
    const auto same = std::find_if(jobs.begin(), jobs.end(), [&](const Job& j) { return j.key == key; });
    if (same != jobs.end()) {
      job_of_object[o.name] = static_cast<std::size_t>(same - jobs.begin());
      continue;
    }
    job_of_object[o.name] = jobs.size();
    jobs.push_back({key, o.name, &*solid, own, {}, nullptr});
  }

  progress.set_clouds(jobs.size());
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < jobs.size();) {
      Job& j = jobs[i];
      try {
        j.result = progress.fetch(j.object, [&] { return descriptor_blocks(*j.solid, camera, j.settings, cache_dir); });
      } catch (...) {
        j.error = std::current_exception();
      }
    }
  };
  const unsigned cores = threads ? threads : std::max(1u, std::thread::hardware_concurrency());
  const auto helpers = static_cast<std::size_t>(std::min<std::size_t>(cores, jobs.size())) - (jobs.empty() ? 0 : 1);
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < helpers; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();

  for (const Job& j : jobs)
    if (j.error) std::rethrow_exception(j.error);
  CloudsByObject out;
  for (const auto& [object, job] : job_of_object) out[object] = jobs[job].result.blocks;
  return out;
}

}  // namespace smartobj::sim::cosim
