#include "mpi_codec.hpp"

#include <cstring>
#include <stdexcept>

#include "traction/model/device.hpp"

namespace traction::mpi_detail {

void Writer::f64(double v) { bytes.append(reinterpret_cast<const char*>(&v), sizeof v); }
void Writer::i64(std::int64_t v) { bytes.append(reinterpret_cast<const char*>(&v), sizeof v); }
void Writer::str(const std::string& s) {
  i64(static_cast<std::int64_t>(s.size()));
  bytes += s;
}

void Reader::need(std::size_t n) const {
  if (b_.size() - at_ < n) throw std::runtime_error("MPI runner: a message is shorter than its content");
}
double Reader::f64() {
  need(8);
  double v;
  std::memcpy(&v, b_.data() + at_, 8);
  at_ += 8;
  return v;
}
std::int64_t Reader::i64() {
  need(8);
  std::int64_t v;
  std::memcpy(&v, b_.data() + at_, 8);
  at_ += 8;
  return v;
}
std::string Reader::str() {
  const auto n = static_cast<std::size_t>(i64());
  need(n);
  std::string s = b_.substr(at_, n);
  at_ += n;
  return s;
}

namespace {

void put(Writer& w, const SidePair& p) {
  w.f64(p.anterior);
  w.f64(p.posterior);
}
SidePair get_pair(Reader& r) {
  SidePair p;
  p.anterior = r.f64();
  p.posterior = r.f64();
  return p;
}
void put(Writer& w, const std::vector<SidePair>& v) {
  w.i64(static_cast<std::int64_t>(v.size()));
  for (const auto& p : v) put(w, p);
}
std::vector<SidePair> get_pairs(Reader& r) {
  std::vector<SidePair> v(static_cast<std::size_t>(r.i64()));
  for (auto& p : v) p = get_pair(r);
  return v;
}
void put(Writer& w, const std::vector<std::string>& v) {
  w.i64(static_cast<std::int64_t>(v.size()));
  for (const auto& s : v) w.str(s);
}
std::vector<std::string> get_strings(Reader& r) {
  std::vector<std::string> v(static_cast<std::size_t>(r.i64()));
  for (auto& s : v) s = r.str();
  return v;
}
void put(Writer& w, const std::vector<Pose2>& v) {
  w.i64(static_cast<std::int64_t>(v.size()));
  for (const auto& p : v) {
    w.f64(p.p.x());
    w.f64(p.p.y());
    w.f64(p.theta);
  }
}
std::vector<Pose2> get_poses(Reader& r) {
  std::vector<Pose2> v(static_cast<std::size_t>(r.i64()));
  for (auto& p : v) {
    p.p.x() = r.f64();
    p.p.y() = r.f64();
    p.theta = r.f64();
  }
  return v;
}

}  // namespace

void put(Writer& w, const TrialResult& r) {
  w.str(r.engine), w.str(r.model), w.str(r.device), w.str(r.protocol);
  w.f64(r.angle), w.f64(r.force), w.f64(r.dt);
  w.i64(r.substeps);
  put(w, r.changes.names);
  put(w, r.changes.segments);
  put(w, r.changes.c2c7), put(w, r.changes.upper), put(w, r.changes.lower);
  put(w, r.baseline);
  w.f64(r.movement.head_displacement), w.f64(r.movement.c2_displacement), w.f64(r.movement.c2_rotation);
  w.f64(r.movement.trunk_lean);
  w.i64(r.movement.left_backrest);
  w.f64(r.max_body_speed_end);
  w.str(r.fastest_body_end);
  w.f64(r.settle_time_s), w.f64(r.max_body_speed_settle);
  w.str(r.fastest_body_settle);
  w.i64(r.settled);
  w.f64(r.wall_time_s);
  w.i64(static_cast<std::int64_t>(r.series.size()));
  for (const auto& s : r.series) {
    w.f64(s.t), w.f64(s.force);
    put(w, s.change);
    w.f64(s.hip_angle);
  }
  put(w, r.poses_baseline);
  put(w, r.poses_traction);
  put(w, r.warnings);
}

TrialResult get_result(Reader& rd, const TrialSpec& spec) {
  TrialResult r;
  r.engine = rd.str(), r.model = rd.str(), r.device = rd.str(), r.protocol = rd.str();
  r.angle = rd.f64(), r.force = rd.f64(), r.dt = rd.f64();
  r.substeps = static_cast<int>(rd.i64());
  r.changes.names = get_strings(rd);
  r.changes.segments = get_pairs(rd);
  r.changes.c2c7 = get_pair(rd), r.changes.upper = get_pair(rd), r.changes.lower = get_pair(rd);
  r.baseline = get_pairs(rd);
  r.movement.head_displacement = rd.f64(), r.movement.c2_displacement = rd.f64();
  r.movement.c2_rotation = rd.f64(), r.movement.trunk_lean = rd.f64();
  r.movement.left_backrest = rd.i64() != 0;
  r.max_body_speed_end = rd.f64();
  r.fastest_body_end = rd.str();
  r.settle_time_s = rd.f64(), r.max_body_speed_settle = rd.f64();
  r.fastest_body_settle = rd.str();
  r.settled = rd.i64() != 0;
  r.wall_time_s = rd.f64();
  r.series.resize(static_cast<std::size_t>(rd.i64()));
  for (auto& s : r.series) {
    s.t = rd.f64(), s.force = rd.f64();
    s.change = get_pairs(rd);
    s.hip_angle = rd.f64();
  }
  r.poses_baseline = get_poses(rd);
  r.poses_traction = get_poses(rd);
  r.warnings = get_strings(rd);
  r.scene = place(*spec.model, spec.device, spec.angle);
  return r;
}

void put(Writer& w, const BatchItem& item) {
  w.str(item.error);
  if (item.ok()) put(w, item.result);
}

BatchItem get_item(Reader& r, const TrialSpec& spec) {
  BatchItem item;
  item.error = r.str();
  if (item.ok()) item.result = get_result(r, spec);
  return item;
}

void put(Writer& w, const SweepTrialOutcome& o) {
  w.i64(static_cast<std::int64_t>(o.end));
  w.f64(o.wall_s);
  w.str(o.message);
}

SweepTrialOutcome get_outcome(Reader& r) {
  SweepTrialOutcome o;
  o.end = static_cast<SweepTrialEnd>(r.i64());
  o.wall_s = r.f64();
  o.message = r.str();
  return o;
}

void put(Writer& w, const SweepSummary& s) {
  for (int v : {s.total, s.skipped, s.computed, s.failed, s.corrupted, s.not_run}) w.i64(v);
  w.i64(s.cancelled);
  w.f64(s.elapsed_s);
  w.str(s.csv_path);
}

SweepSummary get_summary(Reader& r) {
  SweepSummary s;
  for (int* v : {&s.total, &s.skipped, &s.computed, &s.failed, &s.corrupted, &s.not_run})
    *v = static_cast<int>(r.i64());
  s.cancelled = r.i64() != 0;
  s.elapsed_s = r.f64();
  s.csv_path = r.str();
  return s;
}

}  // namespace traction::mpi_detail
