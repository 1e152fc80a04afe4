// Uses the installed headers and traction::core: a disc spring of 1 N/mm with
// 10 N.s/m damping, 2 mm stretched and opening at 0.1 m/s.
#include <cstdio>

#include "traction/traction.hpp"

int main() {
  const traction::LinearLaw law(1000.0, 10.0, 0.0);
  const traction::LawEval e = law.evaluate(0.002, 0.1);
  std::printf("%s\n", law.describe(false).c_str());
  std::printf("force %.6g N\n", e.force);  // -1000 * 0.002 - 10 * 0.1 = -3
  return e.force == -3.0 ? 0 : 1;
}
