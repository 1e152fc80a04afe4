// The backend registry: names, stubs, and the traits callers choose engines by.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "fixtures/test_engines.hpp"
#include "traction/sim/backend.hpp"

using namespace traction;

namespace {

bool has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

TEST(BackendRegistry, TraitsDecideTheFixedStepSet) {
  register_builtin_backends();
  // The built-in fixed-step engines are in the default set, an error-controlled one is not.
  for (const auto& e : available_backends())
    EXPECT_EQ(has(fixed_step_backends(), e), backend_traits(e).fixed_step) << e;
  EXPECT_EQ(test::fixed_step_engines(), fixed_step_backends());
  if (has(available_backends(), "simbody")) {
    EXPECT_FALSE(backend_traits("simbody").fixed_step);
  }
  for (const char* e : {"bullet", "ode"})
    if (has(available_backends(), e)) {
      EXPECT_TRUE(has(fixed_step_backends(), e)) << e;
    }

  // A user's engine: left out of the fixed-step set by its traits, not its name.
  register_backend(
      "test_reference", [] { return std::unique_ptr<Backend>(); },
      BackendTraits{.fixed_step = false, .module = {}});
  EXPECT_TRUE(has(available_backends(), "test_reference"));
  EXPECT_FALSE(has(fixed_step_backends(), "test_reference"));
  register_backend("test_fixed", [] { return std::unique_ptr<Backend>(); });
  EXPECT_TRUE(has(fixed_step_backends(), "test_fixed"));
  EXPECT_TRUE(backend_traits("test_fixed").fixed_step);
  EXPECT_THROW(backend_traits("no_such_engine"), std::runtime_error);
  // Stubs are never in either set (and leave the other tests of this program alone).
  register_unavailable_backend("test_reference", "gone");
  register_unavailable_backend("test_fixed", "gone");
  EXPECT_FALSE(has(available_backends(), "test_reference"));
  EXPECT_FALSE(has(fixed_step_backends(), "test_fixed"));
}

}  // namespace
