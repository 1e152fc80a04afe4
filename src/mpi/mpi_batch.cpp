// run_trials over the ranks: every rank calls it with the same trials (the
// program is the same on every rank); rank 0 hands them out, collects the
// results and sends them all to every rank, bit for bit.
#include <algorithm>
#include <exception>
#include <map>
#include <mutex>
#include <numeric>
#include <thread>

#include "mpi_codec.hpp"
#include "mpi_runners.hpp"
#include "mpi_scheduler.hpp"
#include "traction/sweep/sweep.hpp"

namespace traction::mpi_detail {

namespace {

BatchItem run_item(const TrialSpec& t) {
  BatchItem item;
  try {
    item.result = run_trial(t);
  } catch (const std::exception& e) {
    item.error = e.what();
  }
  return item;
}

/// What item i is, to check that a rank means the same trial as rank 0.
/// `prints` caches the models' fingerprints (the trials of a batch share few models).
std::string describe(const std::vector<TrialSpec>& trials, int i,
                     std::map<const Model*, std::string>& prints) {
  const TrialSpec& t = trials[static_cast<std::size_t>(i)];
  Writer w;
  w.i64(i);
  if (t.model) {
    auto it = prints.find(t.model.get());
    if (it == prints.end()) it = prints.emplace(t.model.get(), model_fingerprint(*t.model)).first;
    w.str(t.model->name() + ":" + it->second);
  }
  w.str(t.device.name);
  w.f64(t.angle), w.f64(t.force), w.f64(t.protocol.dt);
  w.str(t.engine);
  return w.bytes;
}

}  // namespace

std::vector<BatchItem> run_trials_mpi(const std::vector<TrialSpec>& trials, const BatchOptions& opt) {
  const int n = static_cast<int>(trials.size());
  int jobs = opt.jobs > 0 ? opt.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<BatchItem> out(trials.size());
  // Each trial's check, made once per batch (a fingerprint samples every force law).
  std::vector<std::string> tags(trials.size());
  std::vector<bool> tagged(trials.size(), false);
  std::map<const Model*, std::string> prints;
  std::mutex tag_mu;
  auto tag = [&](int i) {
    std::lock_guard<std::mutex> g(tag_mu);
    if (!tagged[i]) tags[i] = describe(trials, i, prints), tagged[i] = true;
    return tags[i];
  };
  if (world_rank() == 0) {
    std::vector<int> order(trials.size());
    std::iota(order.begin(), order.end(), 0);
    std::mutex mu;
    int done = 0;
    auto finished = [&] {
      std::lock_guard<std::mutex> g(mu);
      ++done;
      if (opt.progress) opt.progress(done, n);
    };
    serve(
        order, std::min(jobs, std::max(1, n)),
        [&](int i) {
          out[i] = run_item(trials[i]);
          finished();
        },
        [&](int i, const std::string& bytes) {
          Reader r(bytes);
          out[i] = get_item(r, trials[i]);
          finished();
        },
        [] { return false; }, tag);
    Writer all;
    for (const auto& item : out) put(all, item);
    broadcast(all.bytes);
  } else {
    work(jobs, [&](int i, const std::string& t) {
      Writer w;
      if (i >= n || tag(i) != t) {
        BatchItem bad;
        bad.error = "MPI rank " + std::to_string(world_rank()) + " has a different trial " +
                    std::to_string(i) + " from rank 0's (do all ranks read the same files and options?)";
        put(w, bad);
      } else {
        put(w, run_item(trials[i]));
      }
      return std::make_pair(std::move(w.bytes), true);
    });
    std::string all;
    broadcast(all);
    Reader r(all);
    for (int i = 0; i < n; ++i) out[i] = get_item(r, trials[i]);
  }
  return out;
}

}  // namespace traction::mpi_detail
