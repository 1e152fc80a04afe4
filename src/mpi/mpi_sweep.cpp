// run_sweep over the ranks. Rank 0 runs run_sweep itself (lock, scan,
// timing.csv, results.csv) with an executor that hands the pending trials out;
// the other ranks run the trials they are given with run_sweep_trial, which
// writes the result file into the shared output directory, and send back how
// it ended. At the end rank 0 sends the summary (or its error) to every rank,
// so that every rank returns the same (without the records: rank 0 has them).
#include <exception>
#include <stdexcept>
#include <thread>

#include "mpi_codec.hpp"
#include "mpi_runners.hpp"
#include "mpi_scheduler.hpp"

namespace traction::mpi_detail {

SweepSummary run_sweep_mpi(const std::vector<SweepTrial>& trials, const SweepOptions& opt) {
  if (world_rank() == 0) {
    bool served = false;
    auto executor = [&](const std::vector<int>& pending, const std::vector<std::string>& keys, int jobs,
                        const std::function<SweepTrialOutcome(int)>& run,
                        const std::function<void(int, const SweepTrialOutcome&)>& done,
                        const std::function<bool()>& stop) {
      served = true;
      serve(
          pending, jobs,
          [&](int i) {
            const SweepTrialOutcome o = run(i);
            if (o.end != SweepTrialEnd::cancelled) done(i, o);
          },
          [&](int i, const std::string& bytes) {
            Reader r(bytes);
            const SweepTrialOutcome o = get_outcome(r);
            if (o.end != SweepTrialEnd::cancelled) done(i, o);
          },
          stop, [&](int i) { return keys[static_cast<std::size_t>(i)]; });
    };
    SweepSummary sum;
    std::string error;
    try {
      sum = run_sweep(trials, opt, executor);
    } catch (const std::exception& e) {
      error = e.what();
    }
    if (!served)  // failed before handing out anything: release the other ranks
      serve(
          {}, 1, [](int) {}, [](int, const std::string&) {}, [] { return true; }, [](int) { return ""; });
    Writer w;
    w.str(error);
    put(w, sum);
    broadcast(w.bytes);
    if (!error.empty()) throw std::runtime_error(error);
    return sum;
  }
  const int jobs =
      opt.jobs > 0 ? opt.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int n = static_cast<int>(trials.size());
  work(jobs, [&](int i, const std::string& key) {
    SweepTrialOutcome o;
    if (i >= n || sweep_key(trials[static_cast<std::size_t>(i)]) != key) {
      o.end = SweepTrialEnd::not_run;
      o.message = "MPI rank " + std::to_string(world_rank()) + " has a different trial " + std::to_string(i) +
                  " from rank 0's (key " + key + "): do all ranks read the same grid and model files?";
    } else {
      o = run_sweep_trial(trials[static_cast<std::size_t>(i)], opt.out_dir, opt.cancel);
    }
    Writer w;
    put(w, o);
    return std::make_pair(std::move(w.bytes), o.end != SweepTrialEnd::cancelled);
  });
  std::string status;
  broadcast(status);
  Reader r(status);
  const std::string error = r.str();
  SweepSummary sum = get_summary(r);
  if (!error.empty()) throw std::runtime_error(error);
  return sum;
}

}  // namespace traction::mpi_detail
