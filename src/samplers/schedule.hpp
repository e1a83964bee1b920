#pragma once
// Anneal schedules in D-Wave's vocabulary: a list of [t_us, s] points joined piecewise-
// linearly (Ocean's `anneal_schedule`), and the QPU's annealing functions A(s), B(s).
//
// How to call:
//   AnnealSchedule fwd = AnnealSchedule::forward();           // [[0,0],[20,1]]
//   AnnealSchedule rev = AnnealSchedule::reverse(0.45, 10);   // [[0,1],[1.65,.55],[11.65,.55],[13.3,1]]
//   AnnealSchedule any = AnnealSchedule::from_json(json::parse("[[0,1],[2,0.6],[4,1]]"), "--anneal-schedule");
//   any.validate(ScheduleKind::reverse, "--anneal-schedule");  // InputError with a clear message
//   double s = rev.s_at(5.0);  double total = rev.total_us();
//   const AnnealingFunctions& f = AnnealingFunctions::advantage_system4_1();  f.A(0.5), f.B(0.5) (GHz)
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace agvroute {

enum class ScheduleKind {
  forward,  // starts at s = 0 (from the uniform superposition / hot), ends at s = 1
  reverse,  // starts and ends at s = 1 (from an initial state)
  any,      // only the shape rules: t from 0 strictly increasing, s in [0, 1], ends at s = 1
};

// Limits validate() checks: a schedule of at most kMaxSchedulePoints points ending by
// kMaxScheduleUs microseconds (the longest anneal a D-Wave Advantage QPU accepts).
inline constexpr std::size_t kMaxSchedulePoints = 1000;
inline constexpr double kMaxScheduleUs = 2000;

struct SchedulePoint {
  double t_us = 0;
  double s = 0;
};

class AnnealSchedule {
 public:
  AnnealSchedule() = default;
  // Does not validate; call validate() (the samplers do) before use.
  explicit AnnealSchedule(std::vector<SchedulePoint> points) : points_(std::move(points)) {}

  // D-Wave's default forward anneal: [[0,0],[anneal_time_us,1]].
  static AnnealSchedule forward(double anneal_time_us = 20);
  // The paper's reverse anneal: s goes 1 -> 1-r in ramp_us, pauses pause_us, returns to 1 in
  // ramp_us: [[0,1],[ramp,1-r],[ramp+pause,1-r],[2 ramp+pause,1]]. The defaults are the
  // paper's: r = 0.45, 10 us pause, 13.3 us in all. pause_us = 0 drops the pause point.
  static AnnealSchedule reverse(double reversal_distance = 0.45, double pause_us = 10, double ramp_us = 1.65);

  // [[t_us, s], ...] as Ocean writes it. Shape errors -> InputError naming `where` and the item.
  static AnnealSchedule from_json(const nlohmann::json& doc, const std::string& where);
  nlohmann::json to_json() const;

  // Throws InputError("where: anneal_schedule point k: ...") unless: at least two points,
  // t_0 = 0, times strictly increasing, every s in [0, 1], the last s = 1, and for `forward`
  // the first s = 0, for `reverse` the first s = 1; and the limits above.
  void validate(ScheduleKind kind, const std::string& where) const;

  const std::vector<SchedulePoint>& points() const { return points_; }
  double total_us() const { return points_.empty() ? 0 : points_.back().t_us; }
  // s at time t (clamped to the schedule's ends), by linear interpolation.
  double s_at(double t_us) const;
  // The smallest s reached (1 - reversal distance for a reverse schedule).
  double s_min() const;
  bool starts_at_one() const { return !points_.empty() && points_.front().s == 1.0; }

 private:
  std::vector<SchedulePoint> points_;
};

// A(s), B(s) in GHz (D-Wave's convention: H = -A(s)/2 sum sx + B(s)/2 (sum h sz + sum J sz sz)),
// linearly interpolated in a published table.
class AnnealingFunctions {
 public:
  // D-Wave Advantage_system4.1, standard schedule (data/advantage_system4.1_standard_schedule.csv).
  static const AnnealingFunctions& advantage_system4_1();
  // Parses "s,A,B[,...]" CSV text with one header line; `where` names it in errors.
  static AnnealingFunctions from_csv(std::string_view text, const std::string& where);
  double A(double s) const { return interpolate(a_, s); }
  double B(double s) const { return interpolate(b_, s); }

 private:
  double interpolate(const std::vector<double>& values, double s) const;
  std::vector<double> s_, a_, b_;
};

}  // namespace agvroute
