// Seeded mutations of the sample plants of every import format: each mutant converts or is
// refused with an InputError, never another exception, a crash or a hang.
#include <gtest/gtest.h>

#include "io/plant_formats.hpp"
#include "io/tests/io_test_support.hpp"
#include "testing/mutation_fuzz.hpp"

using namespace agvroute;

namespace {

void expect_clean(const fuzz::FuzzReport& report) {
  EXPECT_TRUE(report.failures.empty()) << report.failures.size() << " failures; the first:\n" << report.failures[0];
  EXPECT_GT(report.refused, 0);  // the mutations do reach the checks
}

TEST(IoPlantFuzz, MutatedSamplesConvertOrAreRefused) {
  const struct {
    const char* file;
    const char* format;
  } samples[] = {{"plants/samples/warehouse.map", "movingai"},
                 {"plants/samples/open.map", "movingai"},
                 {"plants/samples/kiva.map", "rhcr-map"},
                 {"plants/samples/sorting.grid", "rhcr-grid"},
                 {"plants/samples/opentcs-demo.xml", "opentcs"}};
  for (const auto& sample : samples) {
    const std::string text = read_text_file(io_test::source_path(sample.file));
    const std::string format = sample.format;
    const auto report = fuzz::fuzz_loader({text}, 2000, 0xf022 + text.size(), [&](const std::string& mutant) {
      const ImportedPlant imported = import_plant(mutant, format, "mutant");
      Plant::from_json(imported.plant, "mutant");
    });
    SCOPED_TRACE(sample.file);
    expect_clean(report);
    EXPECT_GT(report.accepted, 0);  // and some still convert, so the checks after parsing run too
  }
}

}  // namespace
