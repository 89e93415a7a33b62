#include "ifd/study/sweep_folder.h"

#include <algorithm>
#include <cstdlib>

#include "ifd/io/files.h"
#include "ifd/io/yaml_reader.h"
#include "ifd/report/plots.h"

namespace ifd {

bool IsSweepOutputName(const std::string& name) {
  return name == "cases.csv" || name == "sweep.json" ||
         name.compare(0, 11, "feasibility") == 0 ||
         name.compare(0, 5, "case_") == 0;
}

bool ReadSweepJson(const std::string& path, Json* json, std::string* error) {
  std::string text;
  if (!ReadTextFile(path, "sweep description", &text, error)) {
    return false;
  }
  *json = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (json->is_discarded() || !json->is_object() ||
      !json->contains("description") || !json->contains("complete")) {
    *error = path + ": not a sweep.json written by ifd --sweep";
    return false;
  }
  return true;
}

bool WriteFeasibility(const std::string& dir, const SweepSpec& spec,
                      const CasesTable& table, bool plots, Json* map,
                      std::string* plot_warning, std::string* error) {
  plot_warning->clear();
  std::string why;
  const OutputFiles files = FeasibilityFiles(spec, table, &why);
  if (files.empty()) {
    (*map)["png"] = nullptr;
    (*map)["why_not"] = why;
    return true;
  }
  if (!WriteFiles(dir, files, error)) return false;
  (*map)["data"] = "feasibility.dat";
  (*map)["script"] = "feasibility.gp";
  (*map)["png"] = nullptr;
  if (plots) {
    std::string plot_error;
    if (RunGnuplot(dir, "feasibility.gp", &plot_error)) {
      (*map)["png"] = "feasibility.png";
    } else {
      *plot_warning = plot_error;
    }
  }
  (*map)["boundary"] = DescribeFeasibility(spec, table);
  return true;
}

Json SweepSummaryJson(const CasesTable& table, double seconds, int run) {
  int converged = 0, failed = 0, infeasible = 0, warm = 0;
  long iterations = 0, warm_iterations = 0;
  const int c_converged = table.Column("converged");
  const int c_iterations = table.Column("iterations");
  const int c_start = table.Column("start");
  const int c_peak = table.Column("peak_use");
  for (const auto& [index, f] : table.rows) {
    if (f[c_converged] == "1") {
      ++converged;
      const int it = std::atoi(f[c_iterations].c_str());
      iterations += it;
      if (f[c_start] != "trims") {
        ++warm;
        warm_iterations += it;
      }
      if (c_peak >= 0 && std::strtod(f[c_peak].c_str(), nullptr) > 1) {
        ++infeasible;
      }
    } else {
      ++failed;
    }
  }
  return Json{
      {"cases", table.rows.size()},
      {"converged", converged},
      {"failed", failed},
      {"beyond_a_limit", infeasible},
      {"newton_iterations", iterations},
      {"continued_cases", warm},
      {"continued_iterations", warm_iterations},
      {"cases_run_now", run},
      {"seconds_now", seconds},
      {"cases_per_second_now", run / std::max(seconds, 1e-9)},
  };
}

}  // namespace ifd
