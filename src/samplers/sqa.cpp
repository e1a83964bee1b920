// Simulated quantum annealing by path-integral Monte Carlo of the transverse-field Ising model
// (Suzuki, Prog. Theor. Phys. 1976; Martonak, Santoro & Tosatti, PRB 66, 094203, 2002), with
// D-Wave's annealing functions and auto-scaling. See sqa.hpp for the model and the rules.
#include "samplers/sqa.hpp"

#include <algorithm>
#include <cmath>

#include "samplers/sparse_model.hpp"
#include "util/errors.hpp"

namespace agvroute {

namespace {
constexpr double kRejectAbove = 44.4;  // exp(-x) < 2^-64

// What one sweep needs from the schedule.
struct SweepCoefficients {
  double classical;   // beta B(s) / P: weight of a slice's classical energy change
  double j_perp;      // coupling between neighbouring slices
  double worldline;   // probability of attempting each worldline flip this sweep
};

class PathIntegral {
 public:
  PathIntegral(const SparseIsing& model, int slices) : m_(model), p_(slices), n_(model.num_vars()),
      spin_(static_cast<std::size_t>(slices) * n_), field_(spin_.size()) {}

  void set_all_slices(const std::uint8_t* x) {
    for (int k = 0; k < p_; ++k)
      for (int i = 0; i < n_; ++i) spin_[index(k, i)] = x[i] ? 1 : -1;
    refresh_fields();
  }
  void randomize(Rng& rng) {
    for (auto& s : spin_) s = (rng() >> 63) ? 1 : -1;
    refresh_fields();
  }
  void measure(std::uint8_t* x) const {
    for (int i = 0; i < n_; ++i) x[i] = spin_[index(0, i)] > 0;
  }

  void local_sweep(const SweepCoefficients& c, Rng& rng) {
    const int* row_begin = m_.row_begin.data();
    const int* neighbor = m_.neighbor.data();
    const double* coupling = m_.coupling.data();
    const double two_j = 2 * c.j_perp;
    for (int k = 0; k < p_; ++k) {
      std::int8_t* spin = spin_.data() + index(k, 0);
      double* field = field_.data() + index(k, 0);
      const std::int8_t* up = spin_.data() + index(k + 1 == p_ ? 0 : k + 1, 0);
      const std::int8_t* down = spin_.data() + index(k == 0 ? p_ - 1 : k - 1, 0);
      for (int i = 0; i < n_; ++i) {
        const double sigma = spin[i];
        const double cost = sigma * (two_j * (up[i] + down[i]) - c.classical * field[i]);
        if (cost > 0) {
          if (cost > kRejectAbove) continue;
          if (rng.uniform() >= std::exp(-cost)) continue;
        }
        spin[i] = static_cast<std::int8_t>(-spin[i]);
        const double change = -2 * sigma;
        for (int e = row_begin[i]; e < row_begin[i + 1]; ++e) field[neighbor[e]] += change * coupling[e];
      }
    }
  }

  // Flips spin i in every slice at once: the kinetic term is unchanged.
  void worldline_sweep(const SweepCoefficients& c, Rng& rng) {
    for (int i = 0; i < n_; ++i) {
      if (c.worldline < 1 && rng.uniform() >= c.worldline) continue;
      double sum = 0;
      for (int k = 0; k < p_; ++k) sum += spin_[index(k, i)] * field_[index(k, i)];
      const double cost = -c.classical * sum;
      if (cost > 0) {
        if (cost > kRejectAbove) continue;
        if (rng.uniform() >= std::exp(-cost)) continue;
      }
      for (int k = 0; k < p_; ++k) {
        std::int8_t& s = spin_[index(k, i)];
        const double change = -2.0 * s;
        s = static_cast<std::int8_t>(-s);
        double* field = field_.data() + index(k, 0);
        for (int e = m_.row_begin[i]; e < m_.row_begin[i + 1]; ++e) field[m_.neighbor[e]] += change * m_.coupling[e];
      }
    }
  }

  // For tests: the cached fields against a recomputation.
  double max_field_error() const {
    PathIntegral copy = *this;
    copy.refresh_fields();
    double worst = 0;
    for (std::size_t a = 0; a < field_.size(); ++a) worst = std::max(worst, std::abs(copy.field_[a] - field_[a]));
    return worst;
  }

 private:
  std::size_t index(int k, int i) const { return static_cast<std::size_t>(k) * n_ + i; }
  void refresh_fields() {
    for (int k = 0; k < p_; ++k)
      for (int i = 0; i < n_; ++i) {
        double f = m_.h[i];
        for (int e = m_.row_begin[i]; e < m_.row_begin[i + 1]; ++e) f += m_.coupling[e] * spin_[index(k, m_.neighbor[e])];
        field_[index(k, i)] = f;
      }
  }

  const SparseIsing& m_;
  int p_, n_;
  std::vector<std::int8_t> spin_;
  std::vector<double> field_;
};

Ising scaled_ising(const Qubo& qubo, bool auto_scale, double& factor) {
  Ising ising = to_ising(qubo);
  factor = auto_scale ? auto_scale_factor(ising) : 1.0;
  for (double& h : ising.h) h /= factor;
  for (auto& t : ising.J) t.bias /= factor;
  ising.offset /= factor;
  return ising;
}

}  // namespace

double auto_scale_factor(const Ising& ising) {
  double max_h = 0, max_j = 0;
  for (double h : ising.h) max_h = std::max(max_h, std::abs(h));
  for (const auto& t : ising.J) max_j = std::max(max_j, std::abs(t.bias));
  const double factor = std::max(max_h / 4.0, max_j / 1.0);
  return factor > 0 ? factor : 1.0;
}

SampleSet sample_sqa(const Qubo& qubo, const SqaRequest& request) {
  const std::string where = "sqa";
  const auto initial = check_request(request, qubo.num_vars(), where);
  const AnnealSchedule schedule = effective_schedule(request, where);
  if (request.trotter_slices < 2) fail_input(where, "trotter_slices: must be at least 2");
  if (!(request.temperature_mk > 0)) fail_input(where, "temperature_mk: must be positive");
  if (!(request.sweeps_per_us > 0)) fail_input(where, "sweeps_per_us: must be positive");
  if (!(request.worldline_kappa >= 0) || !std::isfinite(request.worldline_kappa))
    fail_input(where, "worldline_kappa: must be a finite number >= 0");
  const AnnealingFunctions& functions =
      request.functions ? *request.functions : AnnealingFunctions::advantage_system4_1();

  double scale = 1;
  const SparseIsing model(scaled_ising(qubo, request.auto_scale, scale));
  const SparseQubo qubo_model(qubo);
  const int slices = request.trotter_slices;
  const double beta = 1.0 / (kBoltzmannGhzPerKelvin * request.temperature_mk * 1e-3);  // 1/GHz
  const int sweeps = std::max(1, static_cast<int>(std::lround(schedule.total_us() * request.sweeps_per_us)));
  std::vector<SweepCoefficients> coefficients;
  for (double s : sweep_s_values(schedule, sweeps)) {
    const double a = std::max(functions.A(s), 1e-300);
    const double tunnelling = beta * a / 2;  // beta Gamma, Gamma = A/2
    coefficients.push_back({beta * functions.B(s) / slices, -0.5 * std::log(std::tanh(beta * a / (2.0 * slices))),
                            std::min(1.0, request.worldline_kappa * tunnelling * tunnelling)});
  }

  const int n = qubo.num_vars();
  const bool chain = initial && !request.reinitialize_state;
  const bool worldlines = request.worldline_moves && request.worldline_kappa > 0;
  const int threads = read_threads(request);
  ReadRows rows(n, request.num_reads);
  std::vector<PathIntegral> systems(threads, PathIntegral(model, slices));
  std::vector<std::uint8_t> carried = initial ? *initial : std::vector<std::uint8_t>();
  const double wall = wall_time_us([&] {
    run_reads(request.num_reads, threads, request.seed, [&](int read, Rng& rng, int worker) {
      PathIntegral& system = systems[worker];
      if (initial)
        system.set_all_slices(request.reinitialize_state ? initial->data() : carried.data());
      else
        system.randomize(rng);
      for (const auto& c : coefficients) {
        system.local_sweep(c, rng);
        if (worldlines) system.worldline_sweep(c, rng);
      }
      std::uint8_t* x = rows.row(read);
      system.measure(x);
      rows.energies[read] = qubo_model.energy(x);
      if (chain) carried.assign(x, x + n);
    });
  });
  nlohmann::json info = request_info(request, schedule);
  info["sampler"] = "sqa";
  info["trotter_slices"] = slices;
  info["temperature_mk"] = request.temperature_mk;
  info["sweeps_per_us"] = request.sweeps_per_us;
  info["num_sweeps"] = sweeps;
  info["worldline_moves"] = worldlines;
  info["worldline_kappa"] = request.worldline_kappa;
  info["scale_factor"] = scale;
  return finish_sample_set(std::move(rows), wall, schedule.total_us(), std::move(info));
}

BookkeepingError sqa_self_check(const Qubo& qubo, std::uint64_t seed, int sweeps, int slices) {
  double scale = 1;
  const SparseIsing model(scaled_ising(qubo, true, scale));
  PathIntegral system(model, slices);
  Rng rng(seed);
  system.randomize(rng);
  BookkeepingError error;
  for (int k = 0; k < sweeps; ++k) {
    // From strong to weak coupling between slices, so that both kinds of move get accepted.
    const double t = static_cast<double>(k) / sweeps;
    const SweepCoefficients c{0.2 + 2 * t, 0.05 + 3 * t, 1.0};
    system.local_sweep(c, rng);
    error.field = std::max(error.field, system.max_field_error());
    system.worldline_sweep(c, rng);
    error.field = std::max(error.field, system.max_field_error());
  }
  return error;
}

}  // namespace agvroute
