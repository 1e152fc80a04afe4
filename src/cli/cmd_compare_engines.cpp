// traction compare-engines: the same trials on every built engine, side by side.
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/model_options.hpp"
#include "report/trial_output.hpp"
#include "traction/parse/model_io.hpp"
#include "traction/sim/engine_comparison.hpp"
#include "traction/sim/engine_convergence.hpp"
#include "traction/sweep/sweep.hpp"

namespace traction::cli {

namespace {

/// --accuracy, --ref-accuracy: Simbody accepts (0, 0.1]; below 1e-12 its
/// error control would take effectively forever (and cannot resolve it in double).
constexpr double kMinAccuracy = 1e-12, kMaxAccuracy = 0.1;

struct CompareOptions {
  std::vector<std::string> models{"model1", "model2"}, devices{"sitting", "inclined"}, engines;
  std::vector<double> angles{10, 20, 30, 40}, forces{148};
  std::string protocol = "ch45", start_at_rest = "auto";
  double abs_um = 5, rel = 0.01, rest_mm_s = kEndRestSpeed * 1e3;
  bool json = false;
  double accuracy = 0.0;  ///< error-controlled engines (simbody); 0 = the engine's default
  /// Convergence mode: each other engine at 1/steps_per_s against this engine at ref_accuracy.
  std::string reference;
  double ref_accuracy = 1e-8;
  std::vector<int> steps_per_s{360, 720, 1440};
};

/// Every configuration of the options' grid (models x devices x angles x
/// forces), in that order, as a trial of the options' protocol: the sweep
/// layer's grid expansion, engine left to the comparison.
template <class F>
void for_each_configuration(const CompareOptions& o, F&& fn) {
  SweepGrid g;
  g.models = o.models;
  g.devices = o.devices;
  g.angles_deg = o.angles;
  g.forces_N = o.forces;
  g.protocols = {protocol_by_name(o.protocol)};
  g.protocols[0].start_at_rest = start_at_rest_from_name(o.start_at_rest);
  g.engines = {""};                             // each configuration runs on every compared engine
  g.series_stride = TrialSpec{}.series_stride;  // the series agreement needs the series
  for (auto& t : expand_grid(g)) fn(t.spec);
}

/// --reference: every configuration's fixed-step engines at each dt against
/// the reference engine (engine_convergence.hpp).
int convergence(const CompareOptions& o, const std::vector<std::string>& all) {
  std::vector<std::string> engines;
  for (const auto& e : all)
    if (e != o.reference) engines.push_back(e);
  if (engines.empty()) throw std::runtime_error("compare-engines --reference needs another engine");
  std::vector<double> dts;
  for (int n : o.steps_per_s) dts.push_back(1.0 / n);
  AgreementTolerance tol;
  tol.rest_speed = o.rest_mm_s * 1e-3;
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  if (!o.json)
    std::printf(
        "%-34s %-8s %s  orders  (error against %s at accuracy %g, um; mutual = between the others at "
        "1/%d s)\n",
        "configuration", "engine", "errors at dt", o.reference.c_str(), o.ref_accuracy, o.steps_per_s[0]);
  int not_rest = 0;
  for_each_configuration(o, [&](TrialSpec& t) {
    const ConvergenceReport r =
        convergence_against_reference(t, engines, o.reference, o.ref_accuracy, dts, tol);
    const bool ref_rest =
        r.reference_result.settled && r.reference_result.max_body_speed_end <= tol.rest_speed;
    not_rest += ref_rest ? 0 : 1;
    nlohmann::ordered_json je = nlohmann::ordered_json::array();
    for (const auto& e : r.engines) {
      nlohmann::ordered_json pts = nlohmann::ordered_json::array();
      std::string errs, ords;
      for (const auto& p : e.points) {
        not_rest += p.at_rest ? 0 : 1;
        pts.push_back({{"dt", p.dt},
                       {"max_err_um", p.max_err_m * 1e6},
                       {"where", p.worst},
                       {"series_rel", p.series_rel},
                       {"at_rest", p.at_rest},
                       {"wall_s", p.wall_s}});
        char b[48];
        std::snprintf(b, sizeof b, "%s%.4f%s", errs.empty() ? "" : " / ", p.max_err_m * 1e6,
                      p.at_rest ? "" : "!");
        errs += b;
      }
      for (double q : e.orders) {
        char b[24];
        std::snprintf(b, sizeof b, "%s%.2f", ords.empty() ? "" : " ", q);
        ords += b;
      }
      je.push_back({{"engine", e.engine}, {"points", pts}, {"orders", e.orders}});
      if (!o.json)
        std::printf("%-34s %-8s %s  %s\n", r.label.c_str(), e.engine.c_str(), errs.c_str(), ords.c_str());
    }
    if (o.json) {
      out.push_back({{"configuration", r.label},
                     {"reference", r.reference},
                     {"reference_accuracy", r.reference_accuracy},
                     {"reference_at_rest", ref_rest},
                     {"reference_wall_s", r.reference_result.wall_time_s},
                     {"mutual_um", r.mutual_m * 1e6},
                     {"mutual_where", r.mutual_worst},
                     {"engines", je}});
    } else {
      std::printf("%-34s %-8s %.4f um at %s; %s %.1f s wall%s\n", r.label.c_str(), "mutual", r.mutual_m * 1e6,
                  r.mutual_worst.c_str(), r.reference.c_str(), r.reference_result.wall_time_s,
                  ref_rest ? "" : " NOT AT REST");
      std::fflush(stdout);
    }
  });
  if (o.json) std::cout << out.dump(2) << "\n";
  return not_rest == 0 ? 0 : 2;
}

int compare(const CompareOptions& o) {
  // By default the fixed-step engines: an error-controlled reference (Simbody)
  // costs minutes per trial (BackendTraits, docs/engines.md); name it to include it.
  const std::vector<std::string> engines = o.engines.empty() ? fixed_step_backends() : o.engines;
  if (engines.size() < 2)
    throw std::runtime_error("compare-engines needs two engines; this build has " +
                             std::to_string(engines.size()));
  if (!o.reference.empty()) return convergence(o, engines);
  AgreementTolerance tol;
  tol.abs_m = o.abs_um * 1e-6;
  tol.rel = o.rel;
  tol.rest_speed = o.rest_mm_s * 1e-3;
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  int failures = 0, n = 0;
  const int total = int(o.models.size() * o.devices.size() * o.angles.size() * o.forces.size());
  if (!o.json)
    std::printf("%-34s %10s %8s %-18s %9s  %-23s %-23s %-23s %s\n", "configuration", "max diff", "rel",
                "where", "series", "settled s", "end speed mm/s", "wall s", "ok");
  for_each_configuration(o, [&](TrialSpec& t) {
    t.accuracy = o.accuracy;
    ProgressLine progress("compare-engines " + std::to_string(++n) + "/" + std::to_string(total));
    const auto c = compare_engines(t, engines, tol, [&](double fr, double ts) { progress(fr, ts); });
    failures += c.ok() ? 0 : 1;
    std::string settles, speeds, walls;
    nlohmann::ordered_json runs = nlohmann::ordered_json::array();
    for (const auto& r : c.runs) {
      char b[64];
      // '!' marks a settle that reached settle_max_s without coming to rest.
      std::snprintf(b, sizeof b, "%s%s %.2f%s", settles.empty() ? "" : ", ", r.engine.c_str(),
                    r.result.settle_time_s, r.result.settled ? "" : "!");
      settles += b;
      std::snprintf(b, sizeof b, "%s%s %.3g", speeds.empty() ? "" : ", ", r.engine.c_str(),
                    r.result.max_body_speed_end * 1e3);
      speeds += b;
      std::snprintf(b, sizeof b, "%s%s %.2f", walls.empty() ? "" : ", ", r.engine.c_str(),
                    r.result.wall_time_s);
      walls += b;
      runs.push_back(report::summary_json(r.result));
    }
    nlohmann::ordered_json pairs = nlohmann::ordered_json::array();
    std::string pair_text;
    for (const auto& p : c.pairs) {
      pairs.push_back({{"a", p.a}, {"b", p.b}, {"max_diff_um", p.max_diff_m * 1e6}, {"where", p.worst}});
      char b[96];
      std::snprintf(b, sizeof b, "%s%s-%s %.4f um", pair_text.empty() ? "" : ", ", p.a.c_str(), p.b.c_str(),
                    p.max_diff_m * 1e6);
      pair_text += b;
    }
    if (o.json) {
      out.push_back({{"configuration", c.label},
                     {"max_diff_um", c.max_diff_m * 1e6},
                     {"max_rel", c.max_rel},
                     {"where", c.worst},
                     {"series_max_rel", c.series_max_rel},
                     {"within_tolerance", c.within_tolerance},
                     {"at_rest", c.at_rest},
                     {"pairs", pairs},
                     {"runs", runs}});
    } else {
      std::printf("%-34s %7.2f um %8.4f %-18s %9.4f  %-23s %-23s %-23s %s\n", c.label.c_str(),
                  c.max_diff_m * 1e6, c.max_rel, c.worst.c_str(), c.series_max_rel, settles.c_str(),
                  speeds.c_str(), walls.c_str(),
                  c.ok() ? "yes" : (c.within_tolerance ? "NOT AT REST" : "NO"));
      if (c.pairs.size() > 1) std::printf("%-34s pairs: %s\n", "", pair_text.c_str());
      std::fflush(stdout);
    }
  });
  if (o.json)
    std::cout << out.dump(2) << "\n";
  else
    std::printf(
        "%d of %d configurations within %.1f um or %.1f%% and at rest (< %.3g mm/s over the last second)\n",
        total - failures, total, o.abs_um, o.rel * 100, o.rest_mm_s);
  return failures == 0 ? 0 : 2;
}

}  // namespace

void add_compare_engines_command(CLI::App& app, int& rc) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* c = app.add_subcommand("compare-engines", "run configurations on every built engine and compare");
  c->add_option("--models", o->models, "models")->capture_default_str();
  c->add_option("--devices", o->devices, "devices")->capture_default_str();
  c->add_option("--angles", o->angles, "traction angles, deg")
      ->capture_default_str()
      ->check(angle_deg_number("--angles"));
  c->add_option("--forces", o->forces, "traction forces, N")
      ->capture_default_str()
      ->check(force_n_number("--forces"));
  c->add_option(
       "--engines", o->engines,
       "engines, comma- or space-separated (default: every built fixed-step engine, i.e. not simbody)")
      ->delimiter(',');
  c->add_option("--protocol", o->protocol, "protocol")->capture_default_str();
  c->add_option("--start-at-rest", o->start_at_rest,
                "start at the static equilibrium: auto, frictionless, on, off (traction run --help)")
      ->capture_default_str()
      ->check(CLI::IsMember(start_at_rest_names()));
  c->add_option("--tol-um", o->abs_um, "absolute tolerance, um")
      ->capture_default_str()
      ->check(decimal_number("--tol-um", 0, 1e6, "um"));
  c->add_option("--tol-rel", o->rel, "relative tolerance")
      ->capture_default_str()
      ->check(decimal_number("--tol-rel", 0, 1));
  c->add_option("--rest-mm-s", o->rest_mm_s,
                "largest body speed over the last second that counts as rest, mm/s")
      ->capture_default_str()
      ->check(decimal_number("--rest-mm-s", 1e3 * plausible_range(Quantity::rest_speed).min,
                             1e3 * plausible_range(Quantity::rest_speed).max, "mm/s"));
  c->add_option("--accuracy", o->accuracy,
                "accuracy of error-controlled engines (simbody; default: TRACTION_SIMBODY_ACCURACY or 1e-6)")
      ->check(decimal_number("--accuracy", kMinAccuracy, kMaxAccuracy));
  c->add_option(
      "--reference", o->reference,
      "convergence mode: the other engines at each --steps-per-s against this engine (e.g. simbody)");
  c->add_option("--ref-accuracy", o->ref_accuracy, "the reference engine's accuracy")
      ->capture_default_str()
      ->check(decimal_number("--ref-accuracy", kMinAccuracy, kMaxAccuracy));
  // 1/steps is a time step: its plausible range [1e-6, 0.1] s.
  c->add_option("--steps-per-s", o->steps_per_s,
                "convergence mode: trial steps per second of the other engines")
      ->capture_default_str()
      ->check(whole_number("--steps-per-s", 10, 1000000));
  c->add_flag("--json", o->json, "print JSON");
  c->callback([o, &rc] { rc = compare(*o); });
}

}  // namespace traction::cli
