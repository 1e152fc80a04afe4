#include "traction/sim/batch.hpp"

#include <atomic>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>

namespace traction {

namespace {
BatchRunner& batch_runner() {
  static BatchRunner r;
  return r;
}
}  // namespace

void set_batch_runner(BatchRunner runner) { batch_runner() = std::move(runner); }

std::vector<BatchItem> run_trials(const std::vector<TrialSpec>& trials, const BatchOptions& opt) {
  if (batch_runner()) return batch_runner()(trials, opt);
  return run_trials_local(trials, opt);
}

std::vector<BatchItem> run_trials_local(const std::vector<TrialSpec>& trials, const BatchOptions& opt) {
  std::vector<BatchItem> out(trials.size());
  const int n = static_cast<int>(trials.size());
  int jobs = opt.jobs > 0 ? opt.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  jobs = std::min(jobs, std::max(1, n));
  std::atomic<int> next{0};
  std::mutex progress_mutex;
  int done = 0;
  auto worker = [&] {
    for (int i = next++; i < n; i = next++) {
      try {
        out[i].result = run_trial(trials[i]);
      } catch (const std::exception& e) {
        out[i].error = e.what();
      }
      std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      if (opt.progress) opt.progress(done, n);
    }
  };
  if (jobs == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < jobs; ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  return out;
}

std::vector<TrialResult> run_trials_or_throw(const std::vector<TrialSpec>& trials, const BatchOptions& opt) {
  auto items = run_trials(trials, opt);
  std::vector<TrialResult> r;
  r.reserve(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (!items[i].ok())
      throw std::runtime_error("trial " + std::to_string(i) + " (" + trials[i].model->name() + ", " +
                               trials[i].device.name + ", " + std::to_string(rad2deg(trials[i].angle)) +
                               " deg) failed: " + items[i].error);
    r.push_back(std::move(items[i].result));
  }
  return r;
}

}  // namespace traction
