#pragma once
// Strongly connected components of a directed graph (Tarjan, "Depth-first search and linear
// graph algorithms", SIAM J. Comput. 1972), iterative so that a long road does not overflow the
// call stack. One function for the plant import (keep the largest part), the generator (join
// the parts) and the fault traps (who can no longer reach the open plant).
//
//   std::vector<std::vector<int>> out(n);   // out[v]: the heads of v's arcs
//   StrongComponents c = strong_components(out);
//   c.of[v] is v's component, 0 .. c.count-1, numbered in the order Tarjan closes them
//   (a component is closed before any component that reaches it).
#include <vector>

namespace agvroute {

struct StrongComponents {
  std::vector<int> of;  // component of every node
  int count = 0;
};

StrongComponents strong_components(const std::vector<std::vector<int>>& out);

}  // namespace agvroute
