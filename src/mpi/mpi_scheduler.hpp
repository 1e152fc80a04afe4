// Dynamic scheduling over the ranks (not installed): rank 0 serves trial
// numbers to its own threads and to the other ranks' threads, which ask for
// the next one when they are free. All waiting polls with a short sleep, so an
// idle rank does not spin on a core that the computing threads need.
#pragma once
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace traction::mpi_detail {

int world_rank();
int world_size();

/// Rank 0. Hands out `order` (item numbers) in that order until it is used up
/// or `stop()` is true: to `jobs` local threads, which call `local(i)`, and to
/// the threads of the other ranks (work()), whose outcome bytes come back to
/// `remote(i, bytes)` (called on this thread). `tag(i)` travels with item i
/// so that the other rank can check it means the same item. Returns when
/// every item handed out has ended. Collective with work() on the others.
void serve(const std::vector<int>& order, int jobs, const std::function<void(int)>& local,
           const std::function<void(int, const std::string&)>& remote, const std::function<bool()>& stop,
           const std::function<std::string(int)>& tag);

/// Ranks > 0. `jobs` threads ask rank 0 for items and run `run(i, tag)`, which
/// returns the outcome's bytes and whether to ask for more (false: this thread
/// stops, e.g. when cancelled). Returns when rank 0 has no more for any of them.
void work(int jobs, const std::function<std::pair<std::string, bool>(int, const std::string&)>& run);

/// Sends `bytes` from rank 0 to every rank (collective).
void broadcast(std::string& bytes);

}  // namespace traction::mpi_detail
