// Step 6's backward check: after adding an effect, drop an earlier one whose
// removal (the others refitted linearly) no longer fails the LRT.
#include "discovery_steps.hpp"

namespace traction::discovery {

std::string backward_check(Evaluator& ev, State& s, const Candidate& win, const std::string& added,
                           double phi, const DiscoveryOptions& o) {
  const Mat& J = win.fit.J;
  const int n = int(J.rows());
  int off = 0;
  for (std::size_t ti = 0; ti < s.cur.size(); ++ti) {
    const Term* t = s.cur[ti];
    const int k = t->size();
    if (t->effect && t->label != added) {
      Vec xd = s.x;
      for (int j = 0; j < k; ++j) xd[off + j] = t->neutral[j];
      const Vec rd0 = ev.r(s.cur, xd);
      std::vector<int> others;
      for (int a = 0; a < int(s.x.size()); ++a)
        if (a < off || a >= off + k) others.push_back(a);
      Mat Jo(n, others.size());
      Vec lo_o(others.size()), hi_o(others.size()), x_o(others.size());
      const Vec lo_all = concat_vec(s.cur, &Term::lo), hi_all = concat_vec(s.cur, &Term::hi);
      for (std::size_t a = 0; a < others.size(); ++a)
        Jo.col(a) = J.col(others[a]), lo_o[a] = lo_all[others[a]], hi_o[a] = hi_all[others[a]],
        x_o[a] = xd[others[a]];
      const Vec d = bounded_ls(Jo, rd0, x_o, lo_o, hi_o);
      const double c_drop = (rd0 - Jo * d).squaredNorm();
      const double p = lrt_p_value((c_drop - s.r.squaredNorm()) / phi, k, t->on_bound_null);
      if (p > o.alpha) {
        if (o.log) o.log("  backward check drops " + t->label);
        const std::string label = t->label;
        s.included.erase(label);
        Vec xn(s.x.size() - k);
        for (std::size_t a = 0; a < others.size(); ++a) xn[a] = x_o[a] + d[a];
        s.cur.erase(s.cur.begin() + ti);
        s.x = xn;
        s.r = ev.r(s.cur, s.x);
        return label;  // one drop per round
      }
    }
    off += k;
  }
  return {};
}

}  // namespace traction::discovery
