// The paper's greedy, as literally as its text allows (see greedy_paper.hpp).
#include "solvers/greedy_paper.hpp"

#include "solvers/greedy.hpp"

namespace agvroute {

Assignment greedy_paper_plan(const RoutingProblem& problem) {
  return greedy_plan(problem, GreedyTieBreak::higher_index_yields, GreedyRouteOrder::candidate_order);
}

}  // namespace agvroute
