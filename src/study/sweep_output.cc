#include "ifd/study/sweep_output.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "ifd/core/name_table.h"
#include "ifd/core/notation.h"

namespace ifd {
namespace {

std::string ControlColumn(const ControlInfo& control, const char* what) {
  return control.name + "_" + what +
         (control.display_unit.empty() ? "" : "_" + control.display_unit);
}

const ControlLimit* LimitOf(const std::vector<ControlLimit>& limits,
                            const std::string& control) {
  for (const ControlLimit& limit : limits) {
    if (limit.control == control) return &limit;
  }
  return nullptr;
}

std::string Field(double value) {
  return std::isfinite(value) ? SweepNumber(value) : "";
}

}  // namespace

bool ResolveLimits(const SweepSpec& spec,
                   const std::vector<ControlInfo>& controls,
                   std::vector<ControlLimit>* limits, std::string* error) {
  limits->clear();
  for (const ControlLimit& limit : spec.limits) {
    bool known = false;
    for (const ControlInfo& control : controls) {
      known = known || control.name == limit.control;
    }
    if (!known) {
      *error = spec.source + ": limits." + limit.control +
               ": the aircraft has no such control (its controls: " +
               NamesOf(controls) + ")";
      return false;
    }
  }
  for (const ControlInfo& control : controls) {
    if (const ControlLimit* given = LimitOf(spec.limits, control.name)) {
      limits->push_back(*given);
    } else if (control.unit == "-") {
      limits->push_back(ControlLimit{control.name, 0, 1});
    }
  }
  return true;
}

std::vector<std::string> CasesColumns(const SweepSpec& spec,
                                      const std::vector<ControlInfo>& controls,
                                      const std::vector<ControlLimit>& limits) {
  std::vector<std::string> columns = {"case", "chain"};
  for (const SweepParameter& p : spec.parameters) columns.push_back(p.name);
  for (const char* name : {"converged", "iterations", "final_residual", "start",
                           "start_residual"}) {
    columns.push_back(name);
  }
  for (const ControlInfo& control : controls) {
    columns.push_back(ControlColumn(control, "min"));
    columns.push_back(ControlColumn(control, "max"));
  }
  for (const ControlInfo& control : controls) {
    if (LimitOf(limits, control.name)) columns.push_back(control.name + "_use");
  }
  for (const char* name : {"peak_use", "peak_control", "deviation_m",
                           "deviation_deg", "seconds", "failure"}) {
    columns.push_back(name);
  }
  return columns;
}

std::vector<std::string> CasesCsvFields(
    const CaseResult& r, const std::vector<ControlInfo>& controls,
    const std::vector<ControlLimit>& limits) {
  // A case that failed before its solve has no controls.
  const bool has_controls = r.extremes.min[0] <= r.extremes.max[0];
  std::vector<std::string> fields = {std::to_string(r.index),
                                     std::to_string(r.chain)};
  for (const double v : r.values) fields.push_back(Field(v));
  const bool solved = has_controls;
  fields.push_back(r.converged ? "1" : "0");
  fields.push_back(solved ? std::to_string(r.iterations) : "");
  fields.push_back(solved ? Field(r.final_residual) : "");
  fields.push_back(solved ? r.start : "");
  fields.push_back(solved ? Field(r.start_residual) : "");
  for (int k = 0; k < static_cast<int>(controls.size()); ++k) {
    const double scale = controls[k].display_scale;
    fields.push_back(has_controls ? Field(r.extremes.min[k] / scale) : "");
    fields.push_back(has_controls ? Field(r.extremes.max[k] / scale) : "");
  }
  double peak = -1;
  std::string peak_control;
  for (int k = 0; k < static_cast<int>(controls.size()); ++k) {
    const ControlLimit* limit = LimitOf(limits, controls[k].name);
    if (limit == nullptr) continue;
    if (!has_controls) {
      fields.push_back("");
      continue;
    }
    const double scale = controls[k].display_scale;
    const double use = ControlUse(*limit, r.extremes.min[k] / scale,
                                  r.extremes.max[k] / scale);
    fields.push_back(Field(use));
    if (use > peak) {
      peak = use;
      peak_control = controls[k].name;
    }
  }
  fields.push_back(peak >= 0 ? Field(peak) : "");
  fields.push_back(peak_control);
  fields.push_back(r.validated ? Field(r.deviation_position) : "");
  fields.push_back(r.validated ? Field(r.deviation_attitude / kDegree) : "");
  char seconds[32];
  std::snprintf(seconds, sizeof(seconds), "%.4f", r.seconds);
  fields.push_back(seconds);
  std::string failure = r.failure;
  std::replace(failure.begin(), failure.end(), '\n', ';');
  fields.push_back(failure);
  return fields;
}

int CasesTable::Column(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return static_cast<int>(i);
  }
  return -1;
}

bool ParseCasesCsv(const std::string& text, const std::string& source,
                   CasesTable* table, bool* dropped_partial,
                   std::string* error) {
  *table = CasesTable();
  *dropped_partial = false;
  std::vector<std::string> lines;
  size_t begin = 0;
  while (begin < text.size()) {
    const size_t end = text.find('\n', begin);
    if (end == std::string::npos) {
      *dropped_partial = true;  // a row cut short
      break;
    }
    lines.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  if (lines.empty()) {
    *error = source + ": no header line";
    return false;
  }
  if (!SplitCsvLine(lines[0], &table->columns) || table->Column("case") != 0) {
    *error = source +
             ":1: not a cases.csv header (the first column must be "
             "case)";
    return false;
  }
  for (size_t i = 1; i < lines.size(); ++i) {
    std::vector<std::string> fields;
    const std::string where = source + ":" + std::to_string(i + 1);
    if (!SplitCsvLine(lines[i], &fields) ||
        fields.size() != table->columns.size()) {
      *error = where + ": expected " + std::to_string(table->columns.size()) +
               " fields";
      return false;
    }
    char* end = nullptr;
    const long index = std::strtol(fields[0].c_str(), &end, 10);
    if (fields[0].empty() || *end != '\0' || index < 0 ||
        index > kMaxSweepCases) {
      *error = where + ": case: not a case index: '" + fields[0] + "'";
      return false;
    }
    if (!table->rows.emplace(static_cast<int>(index), fields).second) {
      *error = where + ": case " + fields[0] + " appears twice";
      return false;
    }
  }
  return true;
}

std::string CasesCsvText(const CasesTable& table) {
  std::string text = JoinCsvLine(table.columns) + "\n";
  for (const auto& [index, fields] : table.rows) {
    text += JoinCsvLine(fields) + "\n";
  }
  return text;
}

namespace {

double NumberField(const CasesTable& table,
                   const std::vector<std::string>& fields,
                   const std::string& column) {
  const int c = table.Column(column);
  if (c < 0 || fields[c].empty()) return std::nan("");
  return std::strtod(fields[c].c_str(), nullptr);
}

// The controls with a use column, from the table's header.
std::vector<std::string> UseControls(const CasesTable& table) {
  std::vector<std::string> controls;
  const std::string suffix = "_use";
  for (const std::string& c : table.columns) {
    if (c != "peak_use" && c.size() > suffix.size() &&
        c.compare(c.size() - suffix.size(), suffix.size(), suffix) == 0) {
      controls.push_back(c.substr(0, c.size() - suffix.size()));
    }
  }
  return controls;
}

std::string Quoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s)
    out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace

namespace {

const char* const kColours[] = {"#1f77b4", "#2ca02c", "#9467bd",
                                "#ff7f0e", "#8c564b", "#e377c2"};

// The map's axes (the first one or two of the product) and the controls
// with a use column.
struct FeasibilityGrid {
  std::string x_name, y_name;
  bool two = false;
  int nx = 0, ny = 1;
  std::vector<std::string> controls;
};

// What the data hold: which use columns (peak first) have values on both
// sides of 1, i.e. a contour at 1, and whether any case failed (gnuplot
// warns of the curves it would draw from nothing).
struct FeasibilityContent {
  std::vector<bool> below, above;
  bool any_failed = false;
};

// feasibility.dat: x y peak_use <control>_use... failed, blocks by x.
std::string FeasibilityData(const SweepSpec& spec, const CasesTable& table,
                            const FeasibilityGrid& grid,
                            FeasibilityContent* content) {
  const std::vector<std::string>& controls = grid.controls;
  content->below.assign(controls.size() + 1, false);
  content->above.assign(controls.size() + 1, false);
  std::ostringstream dat;
  dat << "# " << grid.x_name << (grid.two ? " " + grid.y_name : "")
      << " peak_use";
  for (const std::string& c : controls) dat << " " << c << "_use";
  dat << " failed\n";
  for (int i = 0; i < grid.nx; ++i) {
    for (int j = 0; j < grid.ny; ++j) {
      const int index = i * grid.ny + j;
      const auto row = table.rows.find(index);
      dat << SweepNumber(spec.axes[0].values[i]);
      if (grid.two) dat << " " << SweepNumber(spec.axes[1].values[j]);
      const std::vector<std::string>* fields =
          row == table.rows.end() ? nullptr : &row->second;
      auto value = [&](const std::string& column, size_t k) {
        const double v = fields == nullptr
                             ? std::nan("")
                             : NumberField(table, *fields, column);
        if (std::isfinite(v)) {
          content->below[k] = content->below[k] || v < 1;
          content->above[k] = content->above[k] || v > 1;
        }
        return std::isfinite(v) ? SweepNumber(v) : std::string("nan");
      };
      dat << " " << value("peak_use", 0);
      for (size_t k = 0; k < controls.size(); ++k) {
        dat << " " << value(controls[k] + "_use", k + 1);
      }
      const bool failed =
          fields == nullptr || !(*fields)[table.Column("failure")].empty();
      content->any_failed = content->any_failed || failed;
      dat << " " << (failed ? 1 : 0) << "\n";
    }
    if (grid.two) dat << "\n";
  }
  return dat.str();
}

// The 1-based column of feasibility.dat's failed flag.
int FailedColumn(const FeasibilityGrid& grid) {
  return (grid.two ? 3 : 2) + 1 + static_cast<int>(grid.controls.size());
}

// Two axes: a colour map of peak_use, the contours at 1 of the peak and of
// each control that crosses 1, failed cases crossed.
void MapScript(const SweepSpec& spec, const FeasibilityGrid& grid,
               const FeasibilityContent& content, std::ostringstream* gp) {
  const std::vector<std::string>& controls = grid.controls;
  *gp << "set ylabel " << Quoted(grid.y_name) << "\n"
      << "set cblabel 'peak use (> 1: beyond a reference limit)'\n"
      << "set cbrange [0:2]\n"
      << "set palette defined (0 '#1a9850', 0.5 '#a6d96a', 0.95 '#ffffbf', "
         "1.0 '#f46d43', 1.5 '#d73027', 2 '#67001f')\n"
      << "set contour base\nunset surface\nset view map\n"
      << "set cntrparam levels discrete 1\n";
  std::vector<std::string> curves = {
      "'feasibility.dat' using 1:2:($3 > 2 ? 2 : $3) with image notitle"};
  for (size_t k = 0; k <= controls.size(); ++k) {
    if (!content.below[k] || !content.above[k]) continue;  // no contour at 1
    const std::string name = k == 0 ? "peak" : controls[k - 1];
    const std::string file = "feasibility_contour_" + name + ".dat";
    *gp << "set table '" << file << "'\n"
        << "splot 'feasibility.dat' using 1:2:" << 3 + k << " with lines\n";
    curves.push_back(
        "'" + file + "' with lines " +
        (k == 0 ? std::string("lw 3 lc rgb 'black' title 'peak use = 1'")
                : "lw 2 dt 2 lc rgb '" + std::string(kColours[(k - 1) % 6]) +
                      "' title " + Quoted(name + " use = 1")));
  }
  if (content.any_failed) {
    curves.push_back("'feasibility.dat' using 1:(column(" +
                     std::to_string(FailedColumn(grid)) +
                     ") > 0 ? $2 : NaN) with points pt 2 ps 1.5 lc rgb "
                     "'black' title 'failed'");
  }
  *gp << "unset table\nunset contour\n"
      << "set output 'feasibility.png'\n"
      << "set key outside right top box opaque\n"
      << "set xrange [" << SweepNumber(spec.axes[0].values.front()) << ":"
      << SweepNumber(spec.axes[0].values.back()) << "]\n"
      << "set yrange [" << SweepNumber(spec.axes[1].values.front()) << ":"
      << SweepNumber(spec.axes[1].values.back()) << "]\n"
      << "plot ";
  for (size_t k = 0; k < curves.size(); ++k) {
    *gp << (k ? ", \\\n  " : "") << curves[k];
  }
  *gp << "\n";
}

// One axis: each control's use against the parameter, the region above 1
// shaded, failed cases crossed.
void LineScript(const FeasibilityGrid& grid, const FeasibilityContent& content,
                std::ostringstream* gp) {
  const std::vector<std::string>& controls = grid.controls;
  *gp << "set ylabel 'use (|control| / reference limit)'\n"
      << "set output 'feasibility.png'\n"
      << "set key outside right top box\n"
      << "set object 1 rect from graph 0, first 1 to graph 1, graph 1 "
         "behind fc rgb '#fde0dd' fs solid noborder\n"
      << "set yrange [0:*]\n"
      << "plot 1 with lines lw 2 lc rgb 'black' title 'limit'";
  for (size_t k = 0; k < controls.size(); ++k) {
    *gp << ", \\\n  'feasibility.dat' using 1:" << 3 + k
        << " with linespoints lw 2 lc rgb '" << kColours[k % 6] << "' title "
        << Quoted(controls[k]);
  }
  if (content.any_failed) {
    *gp << ", \\\n  'feasibility.dat' using 1:(column(" << FailedColumn(grid)
        << ") > 0 ? 0 : NaN) with points pt 2 ps 1.5 lc rgb 'black' "
           "title 'failed'";
  }
  *gp << "\n";
}

// feasibility.gp: the terminal, the title and the x label, then the map or
// the lines.
std::string FeasibilityScript(const SweepSpec& spec,
                              const FeasibilityGrid& grid,
                              const FeasibilityContent& content) {
  std::ostringstream gp;
  const std::string title =
      (!spec.name.empty() ? spec.name
       : !spec.maneuver.name.empty()
           ? spec.maneuver.name
           : std::filesystem::path(spec.maneuver.file).stem().string()) +
      ": peak control use (|control| / reference limit)";
  gp << "set terminal pngcairo size 900,650 font 'Sans,11' noenhanced\n"
     << "set datafile missing 'nan'\n"
     << "set title " << Quoted(title) << "\n"
     << "set xlabel " << Quoted(grid.x_name) << "\n";
  if (grid.two) {
    MapScript(spec, grid, content, &gp);
  } else {
    LineScript(grid, content, &gp);
  }
  gp << "unset output\n";
  return gp.str();
}

}  // namespace

std::map<std::string, std::string> FeasibilityFiles(const SweepSpec& spec,
                                                    const CasesTable& table,
                                                    std::string* why) {
  std::map<std::string, std::string> files;
  if (spec.axes.empty() || spec.axes.size() > 2) {
    *why = spec.axes.empty() ? "no vary: axes" : "more than two vary: axes";
    return files;
  }
  FeasibilityGrid grid;
  grid.controls = UseControls(table);
  if (grid.controls.empty()) {
    *why = "no control has a reference limit";
    return files;
  }
  grid.x_name = spec.parameters[spec.axes[0].parameter].name;
  grid.two = spec.axes.size() == 2;
  grid.y_name = grid.two ? spec.parameters[spec.axes[1].parameter].name : "";
  grid.nx = static_cast<int>(spec.axes[0].values.size());
  grid.ny = grid.two ? static_cast<int>(spec.axes[1].values.size()) : 1;
  FeasibilityContent content;
  files["feasibility.dat"] = FeasibilityData(spec, table, grid, &content);
  files["feasibility.gp"] = FeasibilityScript(spec, grid, content);
  return files;
}

std::string DescribeFeasibility(const SweepSpec& spec,
                                const CasesTable& table) {
  if (spec.axes.empty() || spec.axes.size() > 2) return "";
  const bool two = spec.axes.size() == 2;
  const int nx = static_cast<int>(spec.axes[0].values.size());
  const int ny = two ? static_cast<int>(spec.axes[1].values.size()) : 1;
  const std::string x_name = spec.parameters[spec.axes[0].parameter].name;
  const std::string y_name =
      two ? spec.parameters[spec.axes[1].parameter].name : "";
  std::ostringstream out;
  for (const std::string& control : UseControls(table)) {
    std::ostringstream lines;
    int exceeded = 0;
    for (int i = 0; i < nx; ++i) {
      std::vector<double> over;
      for (int j = 0; j < ny; ++j) {
        const auto row = table.rows.find(i * ny + j);
        if (row == table.rows.end()) continue;
        const double use = NumberField(table, row->second, control + "_use");
        if (use > 1) over.push_back(two ? spec.axes[1].values[j] : 1);
      }
      if (over.empty()) continue;
      exceeded += static_cast<int>(over.size());
      lines << "  " << x_name << " = " << SweepNumber(spec.axes[0].values[i]);
      if (two) {
        lines << ": " << y_name << " in";
        // Runs of consecutive grid values.
        for (size_t a = 0; a < over.size();) {
          size_t b = a;
          while (b + 1 < over.size()) {
            const auto& v = spec.axes[1].values;
            const auto ia = std::find(v.begin(), v.end(), over[b]) - v.begin();
            if (ia + 1 < static_cast<long>(v.size()) &&
                v[ia + 1] == over[b + 1]) {
              ++b;
            } else {
              break;
            }
          }
          lines << (a == 0 ? " " : ", ") << SweepNumber(over[a]);
          if (b > a) lines << "-" << SweepNumber(over[b]);
          a = b + 1;
        }
      }
      lines << "\n";
    }
    out << control << ": " << exceeded << " of " << nx * ny
        << " cases beyond the reference limit\n"
        << lines.str();
  }
  return out.str();
}

}  // namespace ifd
