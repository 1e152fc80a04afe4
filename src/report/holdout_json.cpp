#include "report/holdout_json.hpp"

#include "traction/model/units.hpp"

namespace traction::report {

nlohmann::ordered_json holdout_summary_json(const HoldoutSummary& h) {
  auto mm_or_null = [](double v) { return v >= 0 ? nlohmann::ordered_json(v * kMmPerM) : nullptr; };
  auto or_null = [](double v) { return v >= 0 ? nlohmann::ordered_json(v) : nullptr; };
  nlohmann::ordered_json j;
  j["model"] = h.model;
  nlohmann::ordered_json p = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < h.parameters.size() && i < h.values.size(); ++i)
    p[h.parameters[i]] = h.values[i];
  j["fitted"] = p;
  j["rmse_in_sample_mm"] = h.rmse_in_sample * kMmPerM;
  j["chi2_in_sample"] = h.chi2_in_sample;
  j["rmse_leave_one_angle_out_mm"] = mm_or_null(h.rmse_angle);
  j["rmse_leave_one_angle_out_in_sample_mm"] =
      h.rmse_angle >= 0 ? mm_or_null(h.rmse_angle_in_sample) : nullptr;
  j["rmse_cross_device_mm"] = mm_or_null(h.rmse_device);
  j["rmse_cross_device_in_sample_mm"] = h.rmse_device >= 0 ? mm_or_null(h.rmse_device_in_sample) : nullptr;
  j["chi2_leave_one_angle_out"] = or_null(h.chi2_angle);
  j["chi2_cross_device"] = or_null(h.chi2_device);
  auto fs = nlohmann::ordered_json::array();
  for (const auto& f : h.folds)
    fs.push_back({{"scheme", f.scheme},
                  {"held_out", f.name},
                  {"n_train", f.n_train},
                  {"n_test", f.n_test},
                  {"values", f.values},
                  {"rmse_train_mm", f.rmse_train * kMmPerM},
                  {"rmse_test_mm", f.rmse_test * kMmPerM},
                  {"rmse_test_in_sample_mm", f.rmse_test_in_sample * kMmPerM},
                  {"chi2_test", f.chi2_test}});
  j["folds"] = fs;
  j["evaluations"] = h.evaluations;
  return j;
}

}  // namespace traction::report
