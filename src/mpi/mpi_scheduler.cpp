// Dynamic scheduling over the ranks: rank 0 serves, the others ask.
//
// A request (rank > 0 -> 0, kTagRequest): int32 the item just finished (-1:
// none), int32 1 to ask for another (0: this thread stops), then the finished
// item's outcome bytes. The answer (0 -> rank, kTagAnswer): int32 the next
// item (-1: none), then its tag. A rank's threads take turns (one request in
// flight per rank), so an answer always belongs to the request before it.
#include "mpi_scheduler.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "traction/mpi/mpi.hpp"

namespace traction::mpi_detail {

namespace {

constexpr int kTagRequest = 7101, kTagAnswer = 7102;

std::mutex g_stats_mu;
mpi::SchedulerStats g_stats;

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Sleeps between polls: 20 us at first, doubling to 0.5 ms. The cap bounds
/// the latency of an answer; the sleeps keep an idle rank off the cores.
class Backoff {
 public:
  void wait() {
    std::this_thread::sleep_for(std::chrono::microseconds(us_));
    us_ = std::min(us_ * 2, 500);
  }
  void reset() { us_ = 20; }

 private:
  int us_ = 20;
};

void wait_request(MPI_Request& r) {
  Backoff b;
  for (int flag = 0;;) {
    MPI_Test(&r, &flag, MPI_STATUS_IGNORE);
    if (flag) return;
    b.wait();
  }
}

void put_i32(std::string& b, std::int32_t v) { b.append(reinterpret_cast<const char*>(&v), sizeof v); }
std::int32_t get_i32(const std::string& b, std::size_t at) {
  if (b.size() < at + sizeof(std::int32_t)) throw std::runtime_error("MPI scheduler: short message");
  std::int32_t v;
  std::memcpy(&v, b.data() + at, sizeof v);
  return v;
}

/// Receives the next message with `tag` from `source` (or any), polling.
std::string receive(int source, int tag, int* from) {
  Backoff b;
  MPI_Status st;
  for (int flag = 0;;) {
    MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &st);
    if (flag) break;
    b.wait();
  }
  int count = 0;
  MPI_Get_count(&st, MPI_BYTE, &count);
  std::string m(static_cast<std::size_t>(count), '\0');
  MPI_Recv(m.data(), count, MPI_BYTE, st.MPI_SOURCE, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  if (from) *from = st.MPI_SOURCE;
  return m;
}

/// Every rank's thread count on rank 0 (non-blocking gather, polled).
std::vector<int> gather_jobs(int jobs) {
  std::vector<int> all(static_cast<std::size_t>(world_size()), 0);
  MPI_Request r;
  MPI_Igather(&jobs, 1, MPI_INT, all.data(), 1, MPI_INT, 0, MPI_COMM_WORLD, &r);
  wait_request(r);
  return all;
}

}  // namespace

int world_rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int world_size() {
  int s = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &s);
  return s;
}

void serve(const std::vector<int>& order, int jobs, const std::function<void(int)>& local,
           const std::function<void(int, const std::string&)>& remote, const std::function<bool()>& stop,
           const std::function<std::string(int)>& tag) {
  const std::vector<int> counts = gather_jobs(0);
  int active = 0;  // threads of the other ranks not yet told "no more"
  for (int c : counts) active += c;
  std::mutex mu;
  std::size_t next = 0;
  auto take = [&]() -> int {
    std::lock_guard<std::mutex> g(mu);
    if (next >= order.size() || stop()) return -1;
    return order[next++];
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, jobs); ++t)
    pool.emplace_back([&] {
      for (int i = take(); i >= 0; i = take()) local(i);
    });
  long handouts = 0;
  double handout_s = 0;
  while (active > 0) {
    int from = 0;
    const std::string req = receive(MPI_ANY_SOURCE, kTagRequest, &from);
    const double h0 = now_s();
    const int done = get_i32(req, 0);
    const bool more = get_i32(req, 4) != 0;
    if (done >= 0) remote(done, req.substr(8));
    const int i = more ? take() : -1;
    std::string ans;
    put_i32(ans, i);
    if (i >= 0) ans += tag(i);
    if (i < 0) --active;
    MPI_Send(ans.data(), static_cast<int>(ans.size()), MPI_BYTE, from, kTagAnswer, MPI_COMM_WORLD);
    ++handouts;
    handout_s += now_s() - h0;
  }
  for (auto& t : pool) t.join();
  std::lock_guard<std::mutex> g(g_stats_mu);
  g_stats.handouts += handouts;
  g_stats.handout_s += handout_s;
}

void work(int jobs, const std::function<std::pair<std::string, bool>(int, const std::string&)>& run) {
  gather_jobs(std::max(1, jobs));
  std::mutex comm;  // one request in flight per rank
  auto thread = [&] {
    int done = -1;
    bool more = true;
    std::string outcome;
    long requests = 0;
    double wait_s = 0, first_wait_s = 0;
    for (;;) {
      std::string req;
      put_i32(req, done);
      put_i32(req, more ? 1 : 0);
      req += outcome;
      std::string ans;
      {
        std::lock_guard<std::mutex> g(comm);
        const double w0 = now_s();
        MPI_Send(req.data(), static_cast<int>(req.size()), MPI_BYTE, 0, kTagRequest, MPI_COMM_WORLD);
        ans = receive(0, kTagAnswer, nullptr);
        (requests ? wait_s : first_wait_s) += now_s() - w0;
        ++requests;
      }
      const int i = get_i32(ans, 0);
      if (i < 0) break;
      auto [bytes, again] = run(i, ans.substr(4));
      done = i;
      outcome = std::move(bytes);
      more = again;
    }
    std::lock_guard<std::mutex> g(g_stats_mu);
    g_stats.requests += requests;
    g_stats.wait_s += wait_s;
    g_stats.first_requests += requests > 0;
    g_stats.first_wait_s += first_wait_s;
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, jobs); ++t) pool.emplace_back(thread);
  for (auto& t : pool) t.join();
}

void broadcast(std::string& bytes) {
  std::uint64_t n = bytes.size();
  MPI_Request r;
  MPI_Ibcast(&n, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD, &r);
  wait_request(r);
  bytes.resize(n);
  // In pieces below 2^31 bytes (MPI counts are int).
  for (std::uint64_t at = 0; at < n;) {
    const int piece = static_cast<int>(std::min<std::uint64_t>(n - at, 1u << 30));
    MPI_Ibcast(bytes.data() + at, piece, MPI_BYTE, 0, MPI_COMM_WORLD, &r);
    wait_request(r);
    at += static_cast<std::uint64_t>(piece);
  }
}

}  // namespace traction::mpi_detail

namespace traction::mpi {

SchedulerStats scheduler_stats() {
  std::lock_guard<std::mutex> g(mpi_detail::g_stats_mu);
  return mpi_detail::g_stats;
}

}  // namespace traction::mpi
