// What travels between the ranks (not installed): trial results bit for bit
// (doubles as their 8 bytes), sweep outcomes and summaries. Both ends are the
// same program on the same kind of machine, so the layout is the host's.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "traction/sim/batch.hpp"
#include "traction/sweep/sweep.hpp"

namespace traction::mpi_detail {

class Writer {
 public:
  void f64(double v);
  void i64(std::int64_t v);
  void str(const std::string& s);
  std::string bytes;
};

class Reader {
 public:
  explicit Reader(const std::string& b) : b_(b) {}
  double f64();
  std::int64_t i64();
  std::string str();
  bool at_end() const { return at_ == b_.size(); }

 private:
  void need(std::size_t n) const;
  const std::string& b_;
  std::size_t at_ = 0;
};

/// Every field of a TrialResult except the scene, which the receiver rebuilds
/// with place() from the trial (it depends only on the model, device and angle).
void put(Writer& w, const TrialResult& r);
TrialResult get_result(Reader& r, const TrialSpec& spec);

void put(Writer& w, const BatchItem& item);
BatchItem get_item(Reader& r, const TrialSpec& spec);

void put(Writer& w, const SweepTrialOutcome& o);
SweepTrialOutcome get_outcome(Reader& r);

/// The counts and flags of a summary (not its records).
void put(Writer& w, const SweepSummary& s);
SweepSummary get_summary(Reader& r);

}  // namespace traction::mpi_detail
