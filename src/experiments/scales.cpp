// The sizes of each experiment at each scale. `full` keeps the paper's problem sizes and run
// counts; its read counts are scaled down from the paper's so that the whole reproduction
// fits about two hours on the 2-core VM it was measured on (docs/experiments.md gives the
// measured cost per read behind these numbers). --reads restores any count, e.g. the
// paper's 1000 per period.
#include "experiments/experiments.hpp"

namespace agvroute::experiments {

TableConfig table_config(Scale scale, std::optional<int> reads) {
  TableConfig config;
  switch (scale) {
    case Scale::smoke:
      config.agvs = 8, config.periods = 8, config.runs = 2, config.reads = 8, config.reverse_starts = {"tap"};
      break;
    case Scale::quick:
      config.periods = 60, config.runs = 2, config.reads = 16, config.reverse_starts = {"forward-best", "mean-field"};
      break;
    case Scale::full:
      config.reads = 20;  // the paper: 1000
      break;
  }
  if (reads) config.reads = *reads;
  return config;
}

namespace {

ProblemSetConfig problem_set(Scale scale) {
  ProblemSetConfig set;
  switch (scale) {
    case Scale::smoke:
      set.fleet_sizes = {3, 8}, set.per_size = 2, set.warmup = 4, set.spacing = 2;
      break;
    case Scale::quick:
      set.fleet_sizes = {2, 6, 12, 20, 30, 40}, set.per_size = 3;
      break;
    case Scale::full:
      break;
  }
  return set;
}

}  // namespace

TtsConfig tts_config(Scale scale, std::optional<int> reads) {
  TtsConfig config;
  config.problems = problem_set(scale);
  switch (scale) {
    case Scale::smoke:
      config.sqa_reads = 16, config.sa_reads = 16;
      break;
    case Scale::quick:
      config.sqa_reads = 300, config.sa_reads = 100;
      break;
    case Scale::full:
      config.sqa_reads = 1000, config.sa_reads = 300;  // the paper: 10,000 (sqa-reverse)
      break;
  }
  if (reads) config.sqa_reads = config.sa_reads = *reads;
  return config;
}

ResidualConfig residual_config(Scale scale, std::optional<int> reads) {
  ResidualConfig config;
  config.problems = problem_set(scale);
  switch (scale) {
    case Scale::smoke: config.reads = 16; break;
    case Scale::quick: config.reads = 300; break;
    case Scale::full: config.reads = 500; break;  // the paper: 10,000
  }
  if (reads) config.reads = *reads;
  return config;
}

CalibrateConfig calibrate_config(Scale scale, std::optional<int> reads) {
  CalibrateConfig config;
  switch (scale) {
    case Scale::smoke:
      config.problems = 2, config.reads = 16, config.max_periods = 80, config.r_values = {0.25, 0.45, 0.65};
      break;
    case Scale::quick:
      config.problems = 4, config.reads = 100, config.max_periods = 200;
      config.r_values = {0.05, 0.15, 0.25, 0.35, 0.45, 0.55, 0.65, 0.75, 0.85, 0.95};
      break;
    case Scale::full:
      config.reads = 500;  // the paper: 10 problems, 1000 reads, r = 0.05 .. 0.95
      break;
  }
  if (reads) config.reads = *reads;
  return config;
}

FreezeOutConfig freeze_out_config(Scale scale, std::optional<int> reads) {
  FreezeOutConfig config;
  CalibrateConfig& cal = config.calibration;
  switch (scale) {
    case Scale::smoke:
      cal.problems = 1, cal.reads = 8, cal.max_periods = 80, cal.r_values = {0.25, 0.65};
      config.kappas = {0.1, 10}, config.sweeps_per_us = {5};
      break;
    case Scale::quick:
      cal.problems = 2, cal.reads = 20, cal.max_periods = 200, cal.r_values = {0.15, 0.45, 0.75};
      config.kappas = {0.01, 1, 100}, config.sweeps_per_us = {5};
      break;
    case Scale::full:
      // r = 0.05, 0.15, ..., 0.95; 7 kappas x 3 sweep rates (about 3 min on 2 cores)
      cal.problems = 3, cal.reads = 50;
      config.kappas = {1e-3, 1e-2, 0.1, 1, 10, 100, 1e3}, config.sweeps_per_us = {2, 5, 12};
      break;
  }
  if (reads) cal.reads = *reads;
  return config;
}

InitialStatesConfig initial_states_config(Scale scale, std::optional<int> reads) {
  InitialStatesConfig config;
  ProblemSetConfig& set = config.problems;
  switch (scale) {
    case Scale::smoke:
      set.fleet_sizes = {3, 8}, set.per_size = 1, set.warmup = 4, set.spacing = 2;
      config.reads = 8, config.start_reads = 8;
      break;
    case Scale::quick:
      set.fleet_sizes = {4, 12, 25}, set.per_size = 2;
      config.reads = 30, config.start_reads = 30;
      break;
    case Scale::full:
      set.fleet_sizes = {4, 12, 25, 40, 60, 80}, set.per_size = 5;  // up to about 430 variables
      config.reads = 200, config.start_reads = 100;
      break;
  }
  if (reads) config.reads = *reads;
  return config;
}

}  // namespace agvroute::experiments
