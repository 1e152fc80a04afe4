// The hidden-effect benchmark of the discrepancy workflow (not run by ctest):
// effects x noncentrality lambda x noise resamples, plus null runs, on the ODE
// engine; writes a confusion matrix and the recovery / false-name rates.
//
//   traction_discovery_grid [--reps N] [--lambdas 20,40] [--noise-mm SD]
//        [--protocol quick|ch45] [--angles 10,40] [--effects a,b,...] [--out DIR]
//
// Effect size: the value v with lambda = |(I - H) dy(v)|^2 / sigma^2 (H: the
// base's free parameters; none here), found from the signature and corrected
// once by a real simulation at v.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "atomic_file.hpp"
#include "traction/backend.hpp"
#include "traction/discrepancy.hpp"

using namespace traction;

namespace {
std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string x; std::getline(ss, x, ',');) out.push_back(x);
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  int reps = 5;
  double noise = 0.1;
  std::string protocol = "quick", out = "results/discovery_grid", base_name = "model1-ch5";
  std::vector<double> lambdas{20, 40}, angles{10, 40};
  std::vector<std::string> effects = effect_registry().names();
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--reps") reps = std::atoi(v.c_str());
    else if (a == "--noise-mm") noise = std::atof(v.c_str());
    else if (a == "--protocol") protocol = v;
    else if (a == "--out") out = v;
    else if (a == "--base") base_name = v;
    else if (a == "--effects") effects = split(v);
    else if (a == "--lambdas") { lambdas.clear(); for (auto& x : split(v)) lambdas.push_back(std::atof(x.c_str())); }
    else if (a == "--angles") { angles.clear(); for (auto& x : split(v)) angles.push_back(std::atof(x.c_str())); }
    else { std::fprintf(stderr, "unknown option %s\n", a.c_str()); return 2; }
  }
  register_builtin_backends();
  PredictOptions po;
  po.engine = "ode";
  po.protocol = discovery_protocol(protocol);
  po.jobs = 2;
  const ModelSpec base = load_model_spec(base_name);
  auto cache = std::make_shared<EvaluationCache>();
  SynthOptions so;
  so.angles_deg = angles;
  so.predict = po;
  const auto pts0 = fit_points(synthesize(base, so));
  const auto y0 = predict(base, pts0, po);
  const double sigma = noise * 1e-3;
  auto lambda_of = [&](const ModelSpec& s) {
    const auto y = predict(s, pts0, po);
    double l = 0;
    for (std::size_t i = 0; i < y.size(); ++i) l += std::pow((y[i] - y0[i]) / sigma, 2);
    return l;
  };
  DiscoveryOptions dopt;
  dopt.predict = po;
  dopt.noise_mm = noise;
  dopt.bootstrap = 50;
  dopt.max_effects = 2;
  dopt.cache = cache;
  std::map<std::string, std::map<std::string, int>> confusion;  // truth -> named
  std::map<std::string, int> runs;
  std::ostringstream log;
  log << "truth,lambda_target,lambda_actual,value,rep,named,value_fit\n";
  std::uint64_t seed = 1000;
  auto run = [&](const std::string& truth, const ModelSpec& s, double lt, double la, double v, const std::string& key) {
    for (int k = 0; k < reps; ++k) {
      SynthOptions o = so;
      o.noise_mm = noise;
      o.seed = seed++;
      const auto r = discover(base, fit_points(synthesize(s, o)), dopt);
      std::string named = r.named.empty() ? (r.ambiguous.empty() ? "none" : "ambiguous") : r.named[0].effect;
      confusion[key][named]++;
      runs[key]++;
      log << truth << "," << lt << "," << la << "," << v << "," << k << "," << named << ","
          << (r.named.empty() ? NAN : r.named[0].values[0]) << "\n";
      std::fprintf(stderr, "%s lambda %.0f rep %d -> %s\n", truth.c_str(), lt, k, named.c_str());
    }
  };
  run("none", base, 0, 0, 0, "none");
  for (const auto& en : effects) {
    const auto e = effect_registry().get(en);
    const auto p = e->parameters()[0];
    ModelSpec sp = base;
    apply_effect(sp, *e, {p.neutral + p.step});
    const double l1 = lambda_of(sp);  // lambda per step^2
    for (double lt : lambdas) {
      double v = p.neutral + p.step * std::sqrt(lt / std::max(l1, 1e-12));
      v = std::clamp(v, p.lower, p.upper);
      ModelSpec s = base;
      apply_effect(s, *e, {v});
      double la = lambda_of(s);
      v = std::clamp(p.neutral + (v - p.neutral) * std::sqrt(lt / std::max(la, 1e-12)), p.lower, p.upper);  // one secant correction
      s = base;
      apply_effect(s, *e, {v});
      la = lambda_of(s);
      run(en, s, lt, la, v, en + "@" + std::to_string(int(lt)));
    }
  }
  std::ostringstream md, csv;
  md << "# Discovery benchmark: confusion matrix\n\nBase `" << base_name << "`, protocol `" << protocol << "`, angles";
  for (double a : angles) md << " " << a;
  md << ", noise " << noise << " mm, " << reps << " resamples per cell.\n\n| truth @ λ | runs | correct | named (count) |\n|---|---|---|---|\n";
  csv << "truth,runs,named,count\n";
  double null_false = 0;
  std::map<int, std::pair<int, int>> by_lambda;
  for (const auto& [key, row] : confusion) {
    const std::string truth = key.substr(0, key.find('@'));
    const int correct = row.count(truth) ? row.at(truth) : 0;
    md << "| " << key << " | " << runs[key] << " | " << correct << " | ";
    for (const auto& [n, c] : row) md << n << " " << c << "; ", csv << key << "," << runs[key] << "," << n << "," << c << "\n";
    md << " |\n";
    if (key == "none") {
      for (const auto& [n, c] : row)
        if (n != "none" && n != "ambiguous") null_false += c;
    } else {
      const int l = std::atoi(key.substr(key.find('@') + 1).c_str());
      by_lambda[l].first += correct;
      by_lambda[l].second += runs[key];
    }
  }
  md << "\n";
  for (const auto& [l, v] : by_lambda)
    md << "- λ = " << l << ": correct name in " << v.first << " / " << v.second << " = "
       << (100.0 * v.first / std::max(1, v.second)) << "%\n";
  md << "- no effect: false name in " << null_false << " / " << runs["none"] << "\n";
  report::write_file_atomic(out + "/confusion.md", md.str());
  report::write_file_atomic(out + "/confusion.csv", csv.str());
  report::write_file_atomic(out + "/runs.csv", log.str());
  std::printf("%s", md.str().c_str());
  return 0;
}
