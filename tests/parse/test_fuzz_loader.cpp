// Damaged copies of shipped model files fed to the loader: truncated, bytes
// flipped, lines dropped. Each must end in diagnostics or a valid model, never
// a crash or an unexpected exception. Deterministic (fixed seed), a few
// hundred variants, well under a second or two.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "traction/parse/model_io.hpp"

using namespace traction;
namespace fs = std::filesystem;

namespace {

std::string read_text(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Reads, validates and (if clean) compiles one damaged file. Only ModelError
/// may come out of compile; the reader and validator must not throw at all.
void load_variant(const fs::path& p, const std::string& bytes, const std::string& what) {
  { std::ofstream(p, std::ios::binary) << bytes; }
  Diagnostics d;
  ModelSpec spec;
  ASSERT_NO_THROW(spec = read_model_file(p.string(), d)) << what;
  ASSERT_NO_THROW(Model::validate(spec, d)) << what;
  for (const auto& item : d.items()) ASSERT_FALSE(item.str().empty()) << what;
  if (d.has_errors()) return;
  try {
    Model::compile(spec);
  } catch (const ModelError&) {
    // fine: an error, reported
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": compile threw a non-ModelError: " << e.what();
  }
}

class FuzzLoader : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(FuzzLoader, DamagedCopiesGiveErrorsNotCrashes) {
  const std::string name = GetParam();
  const std::string original = read_text(std::string(TRACTION_SOURCE_MODELS_DIR) + "/" + name);
  ASSERT_GT(original.size(), 1000u);
  const fs::path dir = fs::path(TRACTION_TEST_BINARY_DIR) / "fuzz_tmp";
  fs::create_directories(dir);
  const fs::path p = dir / ("fuzz-" + name);
  std::mt19937 rng(20240601u);  // fixed: the same variants every run
  std::uniform_int_distribution<std::size_t> pos(0, original.size() - 1);
  std::uniform_int_distribution<int> byte(0, 255);
  const std::string interesting = "<>/\"=-. 0123456789eE\n";
  std::uniform_int_distribution<std::size_t> pick(0, interesting.size() - 1);

  for (int i = 0; i < 60; ++i) {  // truncated
    const std::size_t n = pos(rng);
    load_variant(p, original.substr(0, n), "truncated at " + std::to_string(n));
  }
  for (int i = 0; i < 100; ++i) {  // one to four random bytes
    std::string s = original;
    const int flips = 1 + i % 4;
    std::string what = "bytes";
    for (int k = 0; k < flips; ++k) {
      const std::size_t at = pos(rng);
      s[at] = static_cast<char>(byte(rng));
      what.append(" ").append(std::to_string(at));
    }
    load_variant(p, s, what);
  }
  for (int i = 0; i < 60; ++i) {  // a syntax-relevant character: quotes, brackets, signs, digits
    std::string s = original;
    const std::size_t at = pos(rng);
    s[at] = interesting[pick(rng)];
    load_variant(p, s, "char at " + std::to_string(at));
  }
  for (int i = 0; i < 20; ++i) {  // a line dropped
    std::string s = original;
    const std::size_t at = s.find('\n', pos(rng));
    if (at == std::string::npos) continue;
    const std::size_t end = s.find('\n', at + 1);
    s.erase(at, end == std::string::npos ? std::string::npos : end - at);
    load_variant(p, s, "line dropped at " + std::to_string(at));
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedModels, FuzzLoader,
                         ::testing::Values("model1.urdf", "model2.urdf", "model1-modified.xml"),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });
