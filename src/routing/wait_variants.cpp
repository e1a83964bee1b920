#include "routing/wait_variants.hpp"

namespace agvroute {

namespace {

struct Enumerator {
  const std::vector<int>& path;
  int horizon, waits_wanted;
  const std::function<bool(int)>& may_wait;
  std::vector<std::vector<int>>& out;
  std::vector<int> steps;  // the sequence so far (start first)

  // At path index i, `waits` waits used; the last step taken was a move when `moved`.
  void extend(std::size_t i, int waits, bool moved) {
    if (static_cast<int>(out.size()) >= kMaxWaitVariants) return;
    if (moved && waits == waits_wanted) out.push_back(steps);
    if (static_cast<int>(steps.size()) - 1 == horizon) return;
    if (i + 1 < path.size()) {  // move on (tried first: later waits come first)
      steps.push_back(path[i + 1]);
      extend(i + 1, waits, true);
      steps.pop_back();
    }
    if (waits < waits_wanted && i + 1 < path.size() && may_wait(path[i])) {
      steps.push_back(path[i]);
      extend(i, waits + 1, false);
      steps.pop_back();
    }
  }
};

}  // namespace

std::vector<std::vector<int>> wait_variants(const std::vector<int>& path, int horizon, int max_waits,
                                            const std::function<bool(int)>& may_wait) {
  std::vector<std::vector<int>> out;
  if (path.size() < 2) return out;
  for (int w = 1; w <= max_waits && w < horizon; ++w) {
    Enumerator e{path, horizon, w, may_wait, out, {path.front()}};
    e.extend(0, 0, false);
  }
  return out;
}

}  // namespace agvroute
