#include <gtest/gtest.h>

#include <limits>

#include "samplers/schedule.hpp"
#include "testing/mutation_fuzz.hpp"
#include "util/errors.hpp"

using namespace agvroute;
using nlohmann::json;

namespace {
std::string validation_error(const json& points, ScheduleKind kind) {
  try {
    AnnealSchedule::from_json(points, "--anneal-schedule").validate(kind, "--anneal-schedule");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(SamplersSchedule, DefaultsAreDWavesAndThePapers) {
  EXPECT_EQ(AnnealSchedule::forward().to_json(), json::parse("[[0,0],[20,1]]"));
  const AnnealSchedule reverse = AnnealSchedule::reverse();
  EXPECT_NEAR(reverse.total_us(), 13.3, 1e-12);
  EXPECT_NEAR(reverse.s_min(), 0.55, 1e-12);
  EXPECT_NEAR(reverse.s_at(1.65), 0.55, 1e-12);
  EXPECT_NEAR(reverse.s_at(6), 0.55, 1e-12);
  EXPECT_NEAR(reverse.s_at(0.825), 0.775, 1e-12);  // halfway down the first ramp
  EXPECT_NEAR(reverse.s_at(13.3), 1, 1e-12);
  EXPECT_NO_THROW(reverse.validate(ScheduleKind::reverse, "x"));
  EXPECT_NO_THROW(AnnealSchedule::forward().validate(ScheduleKind::forward, "x"));
  EXPECT_EQ(AnnealSchedule::reverse(0.3, 0).points().size(), 3u);
}

TEST(SamplersSchedule, BadSchedulesAreRejectedWithTheirPoint) {
  EXPECT_EQ(validation_error(json::parse("[[0,1],[5,0.5],[5,1]]"), ScheduleKind::reverse),
            "--anneal-schedule: anneal_schedule point 2 [5.0,1.0]: repeats the time of the point before; times must be "
            "strictly increasing");
  EXPECT_EQ(validation_error(json::parse("[[0,0],[5,1.2],[6,1]]"), ScheduleKind::forward),
            "--anneal-schedule: anneal_schedule point 1 [5.0,1.2]: s must be in [0, 1]");
  EXPECT_NE(validation_error(json::parse("[[0,0.5],[5,1]]"), ScheduleKind::reverse).find("must start and end at s = 1"),
            std::string::npos);
  EXPECT_NE(validation_error(json::parse("[[0,1],[5,0.5]]"), ScheduleKind::reverse).find("must end at s = 1"),
            std::string::npos);
  EXPECT_NE(validation_error(json::parse("[[1,0],[5,1]]"), ScheduleKind::forward).find("start at t = 0"),
            std::string::npos);
  EXPECT_NE(validation_error(json::parse("[[0,1],[5,1]]"), ScheduleKind::forward).find("must start at s = 0"),
            std::string::npos);
  EXPECT_NE(validation_error(json::parse("[[0,0]]"), ScheduleKind::forward).find("at least two"), std::string::npos);
  EXPECT_NE(validation_error(json::parse("[[0,0],[1]]"), ScheduleKind::forward).find("point 1: expected [t_us, s]"),
            std::string::npos);
  EXPECT_EQ(validation_error(json::parse("[[0,0],[2,0.5],[3,1]]"), ScheduleKind::forward), "");
}

TEST(SamplersSchedule, LimitsNonFiniteValuesAndRepeatedTimes) {
  EXPECT_EQ(validation_error(json::parse("[[0,0],[2001,1]]"), ScheduleKind::forward),
            "--anneal-schedule: anneal_schedule point 1 [2001.0,1.0]: t is beyond the limit of 2000 us (D-Wave's longest "
            "anneal)");
  EXPECT_EQ(validation_error(json::parse("[[0,0],[2000,1]]"), ScheduleKind::forward), "");
  EXPECT_EQ(validation_error(json::parse("[[0,1],[4,0.6],[3,0.6],[8,1]]"), ScheduleKind::reverse),
            "--anneal-schedule: anneal_schedule point 2 [3.0,0.6]: times must be strictly increasing");
  json many = json::array();
  for (int k = 0; k <= 1000; ++k) many.push_back({k, k == 0 ? 0.0 : 1.0});
  EXPECT_EQ(validation_error(many, ScheduleKind::forward),
            "--anneal-schedule: anneal_schedule: 1001 points, more than the limit of 1000");
  // Not a number, and an infinity, which JSON cannot spell but a caller can build.
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (const auto& points : {std::vector<SchedulePoint>{{0, 1}, {nan, 0.5}, {10, 1}},
                             std::vector<SchedulePoint>{{0, 1}, {5, nan}, {10, 1}},
                             std::vector<SchedulePoint>{{0, 1}, {5, 0.5}, {inf, 1}}})
    EXPECT_THROW(AnnealSchedule(points).validate(ScheduleKind::reverse, "x"), InputError);
  // A reverse schedule must start at s = 1, however it was built.
  EXPECT_THROW(AnnealSchedule({{0, 0.9}, {5, 0.5}, {10, 1}}).validate(ScheduleKind::reverse, "x"), InputError);
  // A pause too short to move the clock leaves no repeated time behind.
  const AnnealSchedule tiny = AnnealSchedule::reverse(0.45, 1e-30);
  EXPECT_EQ(tiny.points().size(), 3u);
  EXPECT_NO_THROW(tiny.validate(ScheduleKind::reverse, "x"));
}

TEST(SamplersScheduleFuzz, MutatedSchedulesAreAcceptedOrRefused) {
  const std::vector<std::string> seeds = {"[[0,1],[1.65,0.55],[11.65,0.55],[13.3,1]]", "[[0,0],[20,1]]",
                                          "[[0.0, 1.0], [2, 0.6], [4, 1]]"};
  for (const ScheduleKind kind : {ScheduleKind::forward, ScheduleKind::reverse, ScheduleKind::any}) {
    const auto report = fuzz::fuzz_loader(seeds, 700, 0x5c4ed + static_cast<int>(kind), [&](const std::string& mutant) {
      const json doc = json::parse(mutant, nullptr, false);
      if (doc.is_discarded()) throw InputError("not JSON");  // what --anneal-schedule reports
      const AnnealSchedule schedule = AnnealSchedule::from_json(doc, "--anneal-schedule");
      schedule.validate(kind, "--anneal-schedule");
      EXPECT_GE(schedule.total_us(), 0);
    });
    EXPECT_TRUE(report.failures.empty()) << report.failures.size() << " failures; the first:\n" << report.failures[0];
    EXPECT_GT(report.refused, 0);
  }
}

TEST(SamplersSchedule, DeeplyNestedPointsAreRefusedWithoutRecursingIntoThem) {
  const int depth = 200000;
  const json doc = json::parse("[[0,0]," + std::string(depth, '[') + std::string(depth, ']') + "]");
  EXPECT_EQ(validation_error(doc, ScheduleKind::forward),
            "--anneal-schedule: anneal_schedule point 1: expected [t_us, s], got an array of 1");
}
