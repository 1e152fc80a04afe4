// The sweep's engine room: scan the result directory, run what is missing on
// a pool of threads, write each result atomically as it finishes.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "sweep_internal.hpp"
#include "traction/model/durable_file.hpp"
#include "traction/sweep/sweep.hpp"

namespace traction {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void sys_fail(const std::string& what, const std::string& path) {
  throw std::runtime_error(what + " '" + path + "': " + std::strerror(errno));
}

/// An exclusive lock on DIR/.lock for the sweep's lifetime. The kernel drops
/// it when the process dies, however it dies.
class DirLock {
 public:
  explicit DirLock(const std::string& dir) {
    const std::string path = dir + "/.lock";
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) sys_fail("cannot open", path);
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw std::runtime_error("another sweep is running in '" + dir + "' (it holds " + path + ")");
    }
  }
  ~DirLock() { ::close(fd_); }
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

 private:
  int fd_ = -1;
};

/// The library's durable writer (durable_file.hpp) for a file of `dir`.
void write_durable(const std::string& dir, const std::string& name, const std::string& content) {
  write_file_durable(dir + "/" + name, content);
}

/// One line appended with a single write(2) (O_APPEND): lines of concurrent
/// writers do not interleave; a crash can at worst cut the last one.
void append_line(const std::string& path, const std::string& header, const std::string& line) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) sys_fail("cannot open", path);
  std::string text = line;
  const off_t end = ::lseek(fd, 0, SEEK_END);
  char last = '\n';
  if (end == 0)
    text = header + text;
  else if (end > 0 && ::pread(fd, &last, 1, end - 1) == 1 && last != '\n')
    text = "\n" + text;  // a line torn by a crash ends here; the new one starts on its own line
  const ssize_t n = ::write(fd, text.data(), text.size());
  ::close(fd);
  if (n != static_cast<ssize_t>(text.size())) sys_fail("cannot append to", path);
}

/// Removes temporary files left by a process that died mid-write.
void remove_stale_temporaries(const std::string& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) fs::remove(e.path());
}

struct Cancelled {};

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Relative cost of a trial, for the schedule and the remaining-time estimate.
double cost(const TrialSpec& t) {
  return (t.protocol.settle_s + t.protocol.profile.duration()) / t.protocol.dt;
}

std::string label(const TrialSpec& t) {
  char b[64];
  std::snprintf(b, sizeof b, " %g deg %g N ", rad2deg(t.angle), t.force);
  return (t.model ? t.model->name() : "?") + " " + t.device.name + b + t.protocol.name + " " + t.engine;
}

/// Runs one trial and writes its file; `key` and `inputs` are the trial's.
SweepTrialOutcome run_one(const SweepTrial& t, const std::string& key,
                          const std::vector<std::pair<std::string, std::string>>& inputs,
                          const std::string& tdir, const std::function<bool()>& cancelled) {
  TrialSpec spec = t.spec;
  spec.series_stride = 0;  // not kept in the result file
  SweepRecord rec;
  rec.key = key;
  rec.inputs = inputs;
  SweepTrialOutcome out;
  const double w0 = now_s();
  try {
    rec.result = run_trial(spec, [&](double, double) {
      if (cancelled && cancelled()) throw Cancelled{};
    });
    rec.ok = true;
  } catch (const Cancelled&) {
    out.end = SweepTrialEnd::cancelled;
    return out;
  } catch (const DivergenceError& e) {
    rec.error = e.what();
  } catch (const std::invalid_argument& e) {
    rec.error = e.what();
  } catch (const std::exception& e) {
    out.end = SweepTrialEnd::not_run;
    out.message = "trial " + key + " (" + label(spec) + ") could not be run: " + e.what();
    return out;
  }
  out.wall_s = now_s() - w0;
  try {
    write_durable(tdir, key + ".json", format_sweep_record(rec));
  } catch (const std::exception& e) {
    out.end = SweepTrialEnd::fatal;
    out.message = e.what();
    return out;
  }
  out.end = rec.ok ? SweepTrialEnd::ok : SweepTrialEnd::failed;
  return out;
}

/// The default executor: `jobs` threads of this process.
void local_executor(const std::vector<int>& pending, const std::vector<std::string>&, int jobs,
                    const std::function<SweepTrialOutcome(int)>& run,
                    const std::function<void(int, const SweepTrialOutcome&)>& done,
                    const std::function<bool()>& stop) {
  const int n = static_cast<int>(pending.size());
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int w = next++; w < n && !stop(); w = next++) {
      const SweepTrialOutcome o = run(pending[w]);
      if (o.end == SweepTrialEnd::cancelled) return;
      done(pending[w], o);
    }
  };
  if (jobs <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < jobs; ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
}

SweepRunner& sweep_runner() {
  static SweepRunner r;
  return r;
}

/// The sweep's directory, made and locked: a finished sweep on read-only
/// media can still be read (no lock, no clean-up, and an error only if
/// something would have to be run or written).
struct SweepDir {
  explicit SweepDir(const std::string& out_dir) : dir(out_dir), tdir(out_dir + "/trials") {
    fs::create_directories(tdir);
    writable = ::access(dir.c_str(), W_OK) == 0 && ::access(tdir.c_str(), W_OK) == 0;
    if (writable) {
      lock.emplace(dir);
      remove_stale_temporaries(tdir);
      remove_stale_temporaries(dir);
    }
  }
  std::string dir, tdir;
  bool writable = false;
  std::optional<DirLock> lock;
};

/// Each trial's key and inputs, and the distinct keys in the order of first appearance.
struct TrialKeys {
  explicit TrialKeys(const std::vector<SweepTrial>& trials) : keys(trials.size()), inputs(trials.size()) {
    for (std::size_t i = 0; i < trials.size(); ++i) {
      inputs[i] = sweep_inputs(trials[i]);
      keys[i] = sweep_key(trials[i]);
      if (first.emplace(keys[i], static_cast<int>(i)).second) unique.push_back(static_cast<int>(i));
    }
  }
  std::vector<std::string> keys;
  std::vector<std::vector<std::pair<std::string, std::string>>> inputs;
  std::map<std::string, int> first;  ///< key -> index of its first trial
  std::vector<int> unique;           ///< the first trial of each key
};

using Log = std::function<void(const std::string&)>;

/// The distinct trials without a valid result on disk, longest first; counts
/// the others in `sum` (skipped, failed) and the invalid files (corrupted).
std::vector<int> pending_trials(const std::vector<SweepTrial>& trials, const TrialKeys& k, const SweepDir& d,
                                SweepSummary& sum, const Log& log) {
  std::vector<int> pending;
  for (const int i : k.unique) {
    SweepRecord r;
    std::string why;
    const bool exists = fs::exists(d.tdir + "/" + k.keys[i] + ".json");
    if (read_sweep_record(d.dir, k.keys[i], r, &why) && r.inputs == k.inputs[i]) {
      ++sum.skipped;
      if (!r.ok) ++sum.failed;
      continue;
    }
    if (exists) {
      ++sum.corrupted;
      log("recomputing " + k.keys[i] + " (" + label(trials[i].spec) +
          "): its result file is invalid: " + (why.empty() ? std::string("inputs differ") : why));
    }
    pending.push_back(i);
  }
  if (!pending.empty() && !d.writable)
    throw std::runtime_error("sweep directory '" + d.dir + "' is read-only and " +
                             std::to_string(pending.size()) + " trial(s) of the grid have no result in it");
  // Longest first: the last trials to finish are short, so workers end together.
  std::stable_sort(pending.begin(), pending.end(),
                   [&](int a, int b) { return cost(trials[a].spec) > cost(trials[b].spec); });
  return pending;
}

/// Runs the pending trials through `executor`, reporting progress and
/// appending each written result's wall time to timing.csv; throws the first
/// fatal error (a result or timing file that cannot be written).
void run_pending(const std::vector<SweepTrial>& trials, const TrialKeys& k, const std::vector<int>& pending,
                 const SweepDir& d, const SweepOptions& opt, const SweepExecutor& executor, double t0,
                 SweepSummary& sum, const Log& log) {
  double cost_total = 0, cost_done = 0;
  for (const int i : pending) cost_total += cost(trials[i].spec);
  std::mutex mu;
  SweepProgress prog;
  prog.total = sum.total;
  prog.done = prog.skipped = sum.skipped;
  prog.failed = sum.failed;
  auto report = [&] {
    prog.elapsed_s = now_s() - t0;
    prog.remaining_s = cost_done > 0 ? prog.elapsed_s * (cost_total - cost_done) / cost_done : -1.0;
    if (pending.empty()) prog.remaining_s = 0;
    if (opt.progress) opt.progress(prog);
  };
  report();

  const int n = static_cast<int>(pending.size());
  int jobs = opt.jobs > 0 ? opt.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  jobs = std::max(1, std::min(jobs, n));
  std::atomic<bool> stop{false};
  std::string fatal;
  auto cancelled = [&] { return stop.load() || (opt.cancel && opt.cancel->load()); };
  const std::function<bool()> is_cancelled = cancelled;
  auto run_i = [&](int i) { return run_one(trials[i], k.keys[i], k.inputs[i], d.tdir, is_cancelled); };
  auto done = [&](int i, const SweepTrialOutcome& o) {
    std::lock_guard<std::mutex> g(mu);
    if (o.end == SweepTrialEnd::cancelled) return;
    if (o.end == SweepTrialEnd::fatal) {
      if (fatal.empty()) fatal = o.message;
      stop = true;
      return;
    }
    const TrialSpec& spec = trials[i].spec;
    const bool written = o.end == SweepTrialEnd::ok || o.end == SweepTrialEnd::failed;
    if (written) {
      char line[512];
      std::snprintf(line, sizeof line, "%s,%s,%.6f,%d\n", k.keys[i].c_str(), label(spec).c_str(), o.wall_s,
                    jobs);
      try {
        append_line(d.dir + "/timing.csv", "key,trial,wall_time_s,jobs\n", line);
      } catch (const std::exception& e) {
        if (fatal.empty()) fatal = e.what();
        stop = true;
        return;
      }
    } else {
      ++sum.not_run;
      log(o.message);
    }
    cost_done += cost(spec);
    if (written) {
      ++sum.computed;
      ++prog.done;
      if (o.end == SweepTrialEnd::failed) ++sum.failed, ++prog.failed;
    }
    prog.last = label(spec);
    report();
  };
  executor(pending, k.keys, jobs, run_i, done, is_cancelled);
  if (!fatal.empty()) throw std::runtime_error(fatal);
}

/// The records as they are on disk, in the input order; a distinct trial
/// without one counts as not run (unless the sweep was cancelled).
void collect_records(const TrialKeys& k, const SweepDir& d, SweepSummary& sum) {
  sum.records.resize(k.keys.size());
  int missing = 0;
  for (std::size_t i = 0; i < k.keys.size(); ++i) {
    SweepRecord r;
    if (read_sweep_record(d.dir, k.keys[i], r) && r.inputs == k.inputs[i])
      sum.records[i] = std::move(r);
    else if (k.first.at(k.keys[i]) == static_cast<int>(i))
      ++missing;
  }
  if (!sum.cancelled && missing > sum.not_run) sum.not_run = missing;
}

/// results.csv of a complete sweep (checked, not written, on read-only media);
/// an incomplete run removes an earlier one, which would be taken for its own.
void update_results_csv(const SweepDir& d, const SweepOptions& opt, SweepSummary& sum, const Log& log) {
  const std::string csv = d.dir + "/results.csv";
  if (sum.complete() && opt.write_csv) {
    const std::string text = sweep_results_csv(sum.records);
    if (d.writable) {
      write_durable(d.dir, "results.csv", text);
      sum.csv_path = csv;
    } else {
      std::ifstream in(csv, std::ios::binary);
      const std::string old((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      if (old == text)
        sum.csv_path = csv;
      else
        log("results.csv is missing or out of date and '" + d.dir + "' is read-only: not written");
    }
  } else if (d.writable && fs::exists(csv)) {
    fs::remove(csv);
    fsync_directory(d.dir);
    log("removed the previous results.csv: this run is incomplete (it is written when every trial has a "
        "result)");
  }
}

}  // namespace

SweepTrialOutcome run_sweep_trial(const SweepTrial& t, const std::string& out_dir,
                                  const std::atomic<bool>* cancel) {
  return run_one(t, sweep_key(t), sweep_inputs(t), out_dir + "/trials",
                 [cancel] { return cancel && cancel->load(); });
}

void set_sweep_runner(SweepRunner runner) { sweep_runner() = std::move(runner); }

SweepSummary run_sweep(const std::vector<SweepTrial>& trials, const SweepOptions& opt) {
  if (sweep_runner()) return sweep_runner()(trials, opt);
  return run_sweep(trials, opt, local_executor);
}

SweepSummary run_sweep(const std::vector<SweepTrial>& trials, const SweepOptions& opt,
                       const SweepExecutor& executor) {
  if (opt.out_dir.empty()) throw std::invalid_argument("run_sweep: no output directory");
  const double t0 = now_s();
  const SweepDir d(opt.out_dir);
  const Log log = [&](const std::string& m) {
    if (opt.log) opt.log(m);
  };
  const TrialKeys k(trials);
  SweepSummary sum;
  sum.total = static_cast<int>(k.unique.size());
  const std::vector<int> pending = pending_trials(trials, k, d, sum, log);
  run_pending(trials, k, pending, d, opt, executor, t0, sum, log);
  sum.cancelled = opt.cancel && opt.cancel->load();
  collect_records(k, d, sum);
  update_results_csv(d, opt, sum, log);
  sum.elapsed_s = now_s() - t0;
  return sum;
}

}  // namespace traction
