#include "torch_comparison.h"

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <tuple>

namespace bench {
namespace {

constexpr int kRounds = 5;
constexpr int kWarmup = 20;
constexpr int kIterations = 60;  // even: half the TD3 updates carry the actor step
constexpr int kThreadCounts[] = {1, 2};
constexpr LearnerUpdate kUpdates[] = {LearnerUpdate::kTd3, LearnerUpdate::kTlaStep};

const char* script_name(LearnerUpdate update) { return update == LearnerUpdate::kTd3 ? "td3" : "tla"; }

// One run of the script for one shape, with `threads` OpenBLAS threads: its time for each update
// (ms), empty if it failed. `header` receives its description line.
std::map<LearnerUpdate, double> torch_ms(const std::string& script, const Shape& shape, int threads,
                                         std::string& header) {
  const std::string command = "python3 '" + script + "' --repetitions 1 --warmup " + std::to_string(kWarmup) +
                              " --iterations " + std::to_string(kIterations) + " --threads " +
                              std::to_string(threads) + " --shapes " + shape.name;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return {};
  std::map<LearnerUpdate, double> result;
  char line[512];
  while (std::fgets(line, sizeof line, pipe) != nullptr) {
    char update[16];
    char name[32];
    double ms = 0.0;
    if (std::sscanf(line, "torch_update update=%15s shape=%31s ms=%lf", update, name, &ms) == 3) {
      for (const LearnerUpdate u : kUpdates) {
        if (std::string(update) == script_name(u)) result[u] = ms;
      }
    } else if (std::string(line).rfind("torch_reference ", 0) == 0) {
      // Without its thread count: the table below has a column for it.
      std::istringstream fields(std::string(line).substr(std::string("torch_reference ").size()));
      header.clear();
      for (std::string field; fields >> field;) {
        if (field.rfind("threads=", 0) != 0) header += (header.empty() ? "" : " ") + field;
      }
    }
  }
  const int status = pclose(pipe);
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0 || result.size() != std::size(kUpdates)) {
    return {};
  }
  return result;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

void print_ratio(const std::vector<double>& ratios) {
  std::printf(" %13.2f %10.2f-%.2f\n", median(ratios), *std::min_element(ratios.begin(), ratios.end()),
              *std::max_element(ratios.begin(), ratios.end()));
}

bool torch_importable() {
  // Looked up without importing it (an import takes seconds), so a missing torch gives one line
  // here instead of the script's failure.
  return std::system(
             "python3 -c 'import importlib.util, sys; sys.exit(importlib.util.find_spec(\"torch\") is None)' "
             ">/dev/null 2>&1") == 0;
}

}  // namespace

// The VM's speed drifts by up to 2x within an hour, so ours and PyTorch's are timed in
// alternation, shape by shape, for several rounds, and a ratio is the median of the rounds'.
// Each side runs on one thread and on two, in its own way: ours on the learner's two-thread
// schedule (one BLAS thread each), PyTorch with two OpenBLAS threads inside each product.
void compare_with_torch(const std::vector<Shape>& shapes) {
  if (shapes.empty()) return;
  const std::string script = TLA_TORCH_REFERENCE;
  if (!std::filesystem::exists(script)) {
    std::printf("\nPyTorch reference skipped: %s not found\n", script.c_str());
    return;
  }
  if (!torch_importable()) {
    std::printf("\nPyTorch reference skipped: the python3 on PATH cannot import torch; install python3-torch "
                "(scripts/install.sh) and put /usr/bin first on PATH\n");
    return;
  }
  std::printf("\nPyTorch reference (%s): %d rounds per shape of ours, then PyTorch's, each on 1 and 2 threads; "
              "about 7 minutes\n",
              script.c_str(), kRounds);
  std::fflush(stdout);  // the script's errors reach stderr while this output is still buffered
  using Key = std::tuple<std::string, LearnerUpdate, int>;  // shape, update, threads
  std::map<Key, std::vector<double>> ours, theirs;
  std::string header;
  for (int round = 0; round < kRounds; ++round) {
    for (const Shape& s : shapes) {
      for (const LearnerUpdate update : kUpdates) {
        for (const int threads : kThreadCounts) {
          LearnerWorkload workload(s, update, threads == 2);
          workload.warm_up(kWarmup);
          ours[{s.name, update, threads}].push_back(workload.mean_step_ms(kIterations));
        }
      }
      for (const int threads : kThreadCounts) {
        const std::map<LearnerUpdate, double> torch = torch_ms(script, s, threads, header);
        if (torch.empty()) {
          std::printf("PyTorch reference failed for %s on %d threads; no comparison\n", s.name, threads);
          return;
        }
        for (const auto& [update, ms] : torch) theirs[{s.name, update, threads}].push_back(ms);
      }
    }
  }
  std::printf("%s\n%-10s %-11s %7s %9s %11s %13s %16s\n", header.c_str(), "shape", "update", "threads", "ours ms",
              "PyTorch ms", "PyTorch/ours", "rounds' range");
  for (const Shape& s : shapes) {
    for (const LearnerUpdate update : kUpdates) {
      for (const int threads : kThreadCounts) {
        const Key key{s.name, update, threads};
        std::vector<double> ratios;
        for (int r = 0; r < kRounds; ++r) ratios.push_back(theirs[key][r] / ours[key][r]);
        std::printf("%-10s %-11s %7d %9.2f %11.2f", s.name, to_string(update), threads, median(ours[key]),
                    median(theirs[key]));
        print_ratio(ratios);
      }
    }
  }
  std::printf("Each side on its faster thread count, round by round:\n");
  for (const Shape& s : shapes) {
    for (const LearnerUpdate update : kUpdates) {
      std::vector<double> ratios;
      for (int r = 0; r < kRounds; ++r) {
        const double mine = std::min(ours[{s.name, update, 1}][r], ours[{s.name, update, 2}][r]);
        const double torch = std::min(theirs[{s.name, update, 1}][r], theirs[{s.name, update, 2}][r]);
        ratios.push_back(torch / mine);
      }
      std::printf("%-10s %-11s %7s %9s %11s", s.name, to_string(update), "best", "", "");
      print_ratio(ratios);
    }
  }
  std::printf(
      "(ms: medians over the rounds; a ratio is the median of the rounds' ratios. threads 2: ours on the learner's\n"
      "two-thread schedule, one BLAS thread each; PyTorch's products on two OpenBLAS threads, its own loops on one)\n");
}

}  // namespace bench
