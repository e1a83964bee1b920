#include "samplers/schedule.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "util/errors.hpp"
#include "util/json_number.hpp"

namespace agvroute {

namespace embedded {
extern const std::string_view advantage_system4_1_standard_schedule_csv;
}

AnnealSchedule AnnealSchedule::forward(double anneal_time_us) {
  return AnnealSchedule({{0, 0}, {anneal_time_us, 1}});
}

AnnealSchedule AnnealSchedule::reverse(double reversal_distance, double pause_us, double ramp_us) {
  const double s_low = 1 - reversal_distance;
  std::vector<SchedulePoint> points = {{0, 1}, {ramp_us, s_low}};
  if (ramp_us + pause_us > ramp_us) points.push_back({ramp_us + pause_us, s_low});  // no repeated time
  points.push_back({2 * ramp_us + pause_us, 1});
  return AnnealSchedule(std::move(points));
}

AnnealSchedule AnnealSchedule::from_json(const nlohmann::json& doc, const std::string& where) {
  if (!doc.is_array()) fail_input(where, "anneal_schedule: expected a list of [t_us, s] points");
  if (doc.size() > kMaxSchedulePoints)
    fail_input(where, fmt::format("anneal_schedule: {} points, more than the limit of {}", doc.size(), kMaxSchedulePoints));
  std::vector<SchedulePoint> points;
  for (std::size_t k = 0; k < doc.size(); ++k) {
    const auto& p = doc[k];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
      // A short flat list is shown as written; anything nested only by its size.
      const bool flat = p.is_array() && p.size() <= 4 &&
                        std::all_of(p.begin(), p.end(), [](const nlohmann::json& v) { return v.is_primitive(); });
      fail_input(where, fmt::format("anneal_schedule point {}: expected [t_us, s], got {}", k, flat ? p.dump() : json_shown(p)));
    }
    points.push_back({p[0].get<double>(), p[1].get<double>()});
  }
  return AnnealSchedule(std::move(points));
}

nlohmann::json AnnealSchedule::to_json() const {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : points_) out.push_back({p.t_us, p.s});
  return out;
}

void AnnealSchedule::validate(ScheduleKind kind, const std::string& where) const {
  auto fail = [&](std::size_t k, const std::string& what) {
    fail_input(where, fmt::format("anneal_schedule point {} {}: {}", k, nlohmann::json({points_[k].t_us, points_[k].s}).dump(), what));
  };
  if (points_.size() < 2) fail_input(where, "anneal_schedule: needs at least two [t_us, s] points");
  if (points_.size() > kMaxSchedulePoints)
    fail_input(where, fmt::format("anneal_schedule: {} points, more than the limit of {}", points_.size(), kMaxSchedulePoints));
  for (std::size_t k = 0; k < points_.size(); ++k) {
    const auto& p = points_[k];
    if (!std::isfinite(p.t_us) || !std::isfinite(p.s)) fail(k, "not a finite number");
    if (p.s < 0 || p.s > 1) fail(k, "s must be in [0, 1]");
    if (k == 0 && p.t_us != 0) fail(k, "the schedule must start at t = 0");
    if (k > 0 && p.t_us == points_[k - 1].t_us) fail(k, "repeats the time of the point before; times must be strictly increasing");
    if (k > 0 && p.t_us < points_[k - 1].t_us) fail(k, "times must be strictly increasing");
    if (p.t_us > kMaxScheduleUs) fail(k, fmt::format("t is beyond the limit of {} us (D-Wave's longest anneal)", kMaxScheduleUs));
  }
  if (points_.back().s != 1) fail(points_.size() - 1, "the schedule must end at s = 1");
  if (kind == ScheduleKind::forward && points_.front().s != 0)
    fail(0, "a forward anneal (no initial state) must start at s = 0");
  if (kind == ScheduleKind::reverse && points_.front().s != 1)
    fail(0, "a reverse anneal (with an initial state) must start and end at s = 1");
}

double AnnealSchedule::s_at(double t_us) const {
  if (points_.empty()) return 1;
  if (t_us <= points_.front().t_us) return points_.front().s;
  if (t_us >= points_.back().t_us) return points_.back().s;
  auto it = std::upper_bound(points_.begin(), points_.end(), t_us,
                             [](double t, const SchedulePoint& p) { return t < p.t_us; });
  const SchedulePoint& b = *it;
  const SchedulePoint& a = *(it - 1);
  return a.s + (b.s - a.s) * (t_us - a.t_us) / (b.t_us - a.t_us);
}

double AnnealSchedule::s_min() const {
  double low = 1;
  for (const auto& p : points_) low = std::min(low, p.s);
  return low;
}

AnnealingFunctions AnnealingFunctions::from_csv(std::string_view text, const std::string& where) {
  AnnealingFunctions f;
  std::istringstream in{std::string(text)};
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line_number == 1 || line.empty() || line == "\r") continue;
    double s = 0, a = 0, b = 0;
    char comma1 = 0, comma2 = 0;
    std::istringstream fields(line);
    if (!(fields >> s >> comma1 >> a >> comma2 >> b) || comma1 != ',' || comma2 != ',')
      fail_input(where, fmt::format("line {}: expected s,A(s),B(s)", line_number));
    if (!f.s_.empty() && s <= f.s_.back()) fail_input(where, fmt::format("line {}: s must increase", line_number));
    f.s_.push_back(s);
    f.a_.push_back(a);
    f.b_.push_back(b);
  }
  if (f.s_.size() < 2 || f.s_.front() != 0 || f.s_.back() != 1)
    fail_input(where, "the table must cover s from 0 to 1");
  return f;
}

const AnnealingFunctions& AnnealingFunctions::advantage_system4_1() {
  static const AnnealingFunctions table =
      from_csv(embedded::advantage_system4_1_standard_schedule_csv, "advantage_system4.1_standard_schedule.csv");
  return table;
}

double AnnealingFunctions::interpolate(const std::vector<double>& values, double s) const {
  if (s <= 0) return values.front();
  if (s >= 1) return values.back();
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin());
  const double w = (s - s_[k - 1]) / (s_[k] - s_[k - 1]);
  return values[k - 1] + w * (values[k] - values[k - 1]);
}

}  // namespace agvroute
