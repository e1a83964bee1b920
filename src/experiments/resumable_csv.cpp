#include "experiments/resumable_csv.hpp"

#include <atomic>
#include <chrono>
#include <exception>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include <mpi.h>

#include <fmt/format.h>

#include "experiments/mpi_world.hpp"
#include "util/errors.hpp"
#include "util/files.hpp"
#include "util/progress.hpp"

namespace agvroute::experiments {

namespace {

std::string join(const CsvRow& row) {
  std::string line;
  for (std::size_t k = 0; k < row.size(); ++k) line += (k ? "," : "") + row[k];
  return line;
}

CsvRow split(const std::string& line) {
  CsvRow row;
  std::string item;
  std::istringstream in(line);
  while (std::getline(in, item, ',')) row.push_back(item);
  if (!line.empty() && line.back() == ',') row.emplace_back();
  return row;
}

constexpr int kRowTag = 1;

// A finished row sent to rank 0: "<job>\n<row>".
void send_row(int job, const CsvRow& row) {
  const std::string message = std::to_string(job) + "\n" + join(row);
  MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, kRowTag, MPI_COMM_WORLD);
}

std::pair<int, CsvRow> receive_row() {
  MPI_Status status;
  MPI_Probe(MPI_ANY_SOURCE, kRowTag, MPI_COMM_WORLD, &status);
  int length = 0;
  MPI_Get_count(&status, MPI_CHAR, &length);
  std::string message(static_cast<std::size_t>(length), '\0');
  MPI_Recv(message.data(), length, MPI_CHAR, status.MPI_SOURCE, kRowTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  const auto newline = message.find('\n');
  return {std::stoi(message.substr(0, newline)), split(message.substr(newline + 1))};
}

// Under mpirun a failed job ends every rank: the others would wait for its rows for ever.
[[noreturn]] void abort_world(const std::exception_ptr& failure) {
  try {
    std::rethrow_exception(failure);
  } catch (const std::exception& e) {
    fmt::print(stderr, "agvroute: error: {}\n", e.what());
  } catch (...) {
    fmt::print(stderr, "agvroute: error: an experiment job failed\n");
  }
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, 2);
  std::abort();
}

std::vector<CsvRow> read_rows(const CsvSpec& spec, bool may_repair);

}  // namespace

std::string cell(double value) { return fmt::format("{}", value); }
std::string cell(long long value) { return std::to_string(value); }

std::vector<CsvRow> read_csv_rows(const CsvSpec& spec) { return read_rows(spec, true); }

namespace {

std::vector<CsvRow> read_rows(const CsvSpec& spec, bool may_repair) {
  const std::string where = spec.path.string();
  if (!std::filesystem::exists(spec.path)) return {};
  std::string text = read_text_file(spec.path);
  if (!text.empty() && text.back() != '\n') {
    // A kill while a row was being written: that row is not done.
    text.erase(text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1);
    if (may_repair) write_text_file_atomically(spec.path, text);
  }
  std::vector<CsvRow> rows;
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    CsvRow row = split(line);
    if (line_number == 1) {
      if (row != spec.columns)
        fail_input(where, fmt::format("header \"{}\" differs from this experiment's columns \"{}\" (written by another "
                                      "version? use another --out or delete the file)",
                                      line, join(spec.columns)));
      continue;
    }
    if (row.size() != spec.columns.size())
      fail_input(where, fmt::format("line {}: expected {} values, got {}", line_number, spec.columns.size(), row.size()));
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

JobRunStats run_csv_jobs(const CsvSpec& spec, const std::vector<CsvRow>& job_inputs, int threads,
                         const std::string& label, int units_per_job,
                         const std::function<CsvRow(int job, const JobTick& tick)>& run_job) {
  const auto started = std::chrono::steady_clock::now();
  const std::string where = spec.path.string();
  // Under mpirun every rank reads and checks the file, and only rank 0 writes it, after all
  // have read it.
  const MpiWorld& world = mpi_world();
  const std::vector<CsvRow> existing = read_rows(spec, world.root());
  if (world.active()) MPI_Barrier(MPI_COMM_WORLD);
  if (existing.size() > job_inputs.size())
    fail_input(where, fmt::format("holds {} rows, this run has only {} jobs: it was written with other settings (use "
                                  "another --out or delete the file)",
                                  existing.size(), job_inputs.size()));
  for (std::size_t k = 0; k < existing.size(); ++k) {
    const CsvRow inputs(existing[k].begin(), existing[k].begin() + spec.input_columns);
    if (inputs != job_inputs[k])
      fail_input(where, fmt::format("line {} (\"{}\") was written with other settings than this run's job \"{}\" (use "
                                    "another --out or delete the file)",
                                    k + 2, join(inputs), join(job_inputs[k])));
  }

  JobRunStats stats;
  stats.jobs = static_cast<int>(job_inputs.size());
  stats.already_done = static_cast<int>(existing.size());
  const int first = stats.already_done;
  const int total = stats.jobs;
  // Job k belongs to rank (k - first) mod size.
  auto owner = [&](int job) { return (job - first) % world.size; };
  if (!world.root()) {
    std::vector<int> mine;
    for (int job = first; job < total; ++job)
      if (owner(job) == world.rank) mine.push_back(job);
    std::atomic<std::size_t> next{0};
    std::mutex mutex;  // guards MPI, failure
    std::exception_ptr failure;
    auto worker = [&] {
      for (std::size_t n; (n = next++) < mine.size();) {
        try {
          CsvRow row = job_inputs[mine[n]];
          const CsvRow outputs = run_job(mine[n], [](int) {});
          row.insert(row.end(), outputs.begin(), outputs.end());
          std::lock_guard lock(mutex);
          send_row(mine[n], row);
          ++stats.ran;
        } catch (...) {
          std::lock_guard lock(mutex);
          if (!failure) failure = std::current_exception();
          next = mine.size();
        }
      }
    };
    std::vector<std::thread> pool;
    for (int k = 1; k < std::max(1, std::min<int>(threads, static_cast<int>(mine.size()))); ++k) pool.emplace_back(worker);
    worker();
    for (auto& thread : pool) thread.join();
    if (failure) abort_world(failure);
    MPI_Barrier(MPI_COMM_WORLD);  // rank 0 has written every row
    stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return stats;
  }
  if (!std::filesystem::exists(spec.path)) {
    if (!spec.path.parent_path().empty()) std::filesystem::create_directories(spec.path.parent_path());
    write_text_file_atomically(spec.path, join(spec.columns) + "\n");
  }
  std::ofstream out(spec.path, std::ios::app);
  if (!out) fail_input(where, "cannot open for appending");

  std::vector<std::optional<CsvRow>> finished(total);
  int next_to_write = first;
  std::vector<int> mine;
  for (int job = first; job < total; ++job)
    if (owner(job) == 0) mine.push_back(job);
  std::atomic<std::size_t> next_mine{0};
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  std::mutex mutex;  // guards finished, next_to_write, the file, the bar, failure
  ProgressBar bar(label, total * units_per_job);
  const bool log_lines = !ProgressBar::stderr_is_terminal();
  long long units_done = static_cast<long long>(first) * units_per_job;
  bar.update(static_cast<int>(units_done), fmt::format("({} of {} rows done)", first, total));

  // Appends a finished row and every row after it that is ready (under the mutex).
  auto write_ready = [&](int job, CsvRow row) {
    finished[job] = std::move(row);
    while (next_to_write < total && finished[next_to_write]) {
      out << join(*finished[next_to_write]) << '\n';
      out.flush();
      finished[next_to_write].reset();
      ++next_to_write;
      ++stats.ran;
      if (log_lines) {
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        fmt::print("{}: row {}/{} written ({:.0f} s)\n", label, next_to_write, total, elapsed);
        std::fflush(stdout);
      }
    }
  };
  auto worker = [&] {
    while (!stop) {
      const std::size_t n = next_mine++;
      if (n >= mine.size()) return;
      const int job = mine[n];
      try {
        const JobTick tick = [&](int units) {
          std::lock_guard lock(mutex);
          units_done += units;
          bar.update(static_cast<int>(units_done));
        };
        CsvRow outputs = run_job(job, tick);
        CsvRow row = job_inputs[job];
        row.insert(row.end(), outputs.begin(), outputs.end());
        if (row.size() != spec.columns.size())
          throw std::logic_error(fmt::format("{}: job {} produced {} columns, expected {}", where, job, row.size(),
                                             spec.columns.size()));
        std::lock_guard lock(mutex);
        write_ready(job, std::move(row));
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        stop = true;
        return;
      }
    }
  };
  // Rank 0 under mpirun: one more thread takes the other ranks' rows as they come.
  const int remote = total - first - static_cast<int>(mine.size());
  std::thread collector;
  if (world.active())
    collector = std::thread([&] {
      for (int k = 0; k < remote; ++k) {
        auto [job, row] = receive_row();
        std::lock_guard lock(mutex);
        units_done += units_per_job;
        bar.update(static_cast<int>(units_done));
        if (job < first || job >= total || row.size() != spec.columns.size()) {
          if (!failure) failure = std::make_exception_ptr(std::logic_error(where + ": a malformed row from another rank"));
          continue;
        }
        write_ready(job, std::move(row));
      }
    });
  const int workers = std::max(1, std::min(threads, static_cast<int>(mine.size())));
  std::vector<std::thread> pool;
  for (int k = 1; k < workers; ++k) pool.emplace_back(worker);
  worker();
  for (auto& thread : pool) thread.join();
  if (world.active()) {
    if (failure) abort_world(failure);
    collector.join();
    if (failure) abort_world(failure);
    MPI_Barrier(MPI_COMM_WORLD);
  }
  bar.update(static_cast<int>(units_done));
  bar.finish();
  if (failure) std::rethrow_exception(failure);
  stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return stats;
}

}  // namespace agvroute::experiments
