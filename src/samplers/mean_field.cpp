// Naive mean-field and TAP equations on the QUBO's Ising form, solved by deterministic
// annealing (Thouless, Anderson & Palmer 1977; Plefka 1982). See mean_field.hpp.
#include "samplers/mean_field.hpp"

#include <algorithm>
#include <cmath>

#include "samplers/sparse_model.hpp"
#include "util/errors.hpp"
#include "util/rng.hpp"

namespace agvroute {

MeanFieldResult solve_mean_field(const Qubo& qubo, const MeanFieldRequest& request) {
  if (request.beta_steps < 2) fail_input("mean-field", "beta_steps: must be at least 2");
  if (request.sweeps_per_beta < 1) fail_input("mean-field", "sweeps_per_beta: must be at least 1");
  if (!(request.damping >= 0 && request.damping < 1)) fail_input("mean-field", "damping: must be in [0, 1)");
  const SparseIsing model(to_ising(qubo));
  const int n = model.num_vars();
  double scale = 0;
  for (int i = 0; i < n; ++i) {
    double row = std::abs(model.h[i]);
    for (int e = model.row_begin[i]; e < model.row_begin[i + 1]; ++e) row += std::abs(model.coupling[e]);
    scale = std::max(scale, row);
  }
  if (!(scale > 0)) scale = 1;

  MeanFieldResult result;
  std::vector<double>& m = result.magnetization;
  m.resize(n);
  Rng rng(request.seed);
  for (double& v : m) v = (rng() >> 63) ? 0.01 : -0.01;
  const double beta_low = 0.1 / scale, beta_high = 10 / scale;
  for (int step = 0; step < request.beta_steps; ++step) {
    const double beta = beta_low * std::pow(beta_high / beta_low, static_cast<double>(step) / (request.beta_steps - 1));
    for (int sweep = 0; sweep < request.sweeps_per_beta; ++sweep)
      for (int i = 0; i < n; ++i) {
        double field = model.h[i], reaction = 0;
        for (int e = model.row_begin[i]; e < model.row_begin[i + 1]; ++e) {
          const double mj = m[model.neighbor[e]];
          field += model.coupling[e] * mj;
          if (request.tap) reaction += model.coupling[e] * model.coupling[e] * (1 - mj * mj);
        }
        const double target = std::tanh(-beta * field - beta * beta * m[i] * reaction);
        m[i] = request.damping * m[i] + (1 - request.damping) * target;
      }
  }
  result.x.resize(n);
  for (int i = 0; i < n; ++i) result.x[i] = m[i] > 0;
  result.energy = qubo.energy(result.x);
  return result;
}

}  // namespace agvroute
