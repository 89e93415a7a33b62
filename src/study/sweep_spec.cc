#include "ifd/study/sweep_spec.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <utility>
#include <vector>

#include "ifd/core/text.h"
#include "ifd/io/yaml_reader.h"

namespace ifd {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A finite plain number at `node` (the checks of YamlReader::ReadNumber,
// for nodes that are not values of a fixed key: list items, open keys).
bool NumberAt(const YAML::Node& node, const std::string& path,
              YamlReader* reader, double* value) {
  if (!node.IsScalar() ||
      (node.Tag() != "?" && node.Tag() != "tag:yaml.org,2002:float" &&
       node.Tag() != "tag:yaml.org,2002:int")) {
    reader->Fail(node.Mark(), path, "must be a plain number");
    return false;
  }
  const std::string problem = ParseYamlDouble(node.Scalar(), value);
  if (!problem.empty() || !std::isfinite(*value)) {
    reader->Fail(node.Mark(), path,
                 (problem.empty() ? std::string("not finite") : problem) +
                     " (a finite number is required)");
    return false;
  }
  return true;
}

// The values of a list [a, b, ...] at `node`.
bool ReadList(const YAML::Node& node, const std::string& path,
              YamlReader* reader, std::vector<double>* values) {
  if (node.size() == 0) {
    reader->Fail(node.Mark(), path, "the list of values is empty");
    return false;
  }
  bool ok = true;
  for (size_t i = 0; i < node.size(); ++i) {
    double v = 0;
    ok = NumberAt(node[i], path + "[" + std::to_string(i) + "]", reader, &v) &&
         ok;
    values->push_back(v);
  }
  return ok;
}

// The values of {from, to, step}: from + k step up to `to`, which is
// included when it is on the grid within 1e-9 of a step.
bool ReadStepValues(const YAML::Node& node, const std::string& path,
                    const YamlEntries& entries, double from, double to,
                    YamlReader* reader, std::vector<double>* values) {
  double step = 0;
  YAML::Mark mark;
  if (!reader->ReadNumber(entries, node.Mark(), path, "step", &step, &mark)) {
    return false;
  }
  if (!(step != 0) || (to - from) * step < 0) {
    reader->Fail(mark, JoinKeyPath(path, "step"),
                 "must be non-zero with the sign of to - from, got " +
                     SweepNumber(step));
    return false;
  }
  const double steps = std::floor((to - from) / step + 1e-9);
  if (!(steps < kMaxSweepCases)) {
    reader->Fail(
        mark, JoinKeyPath(path, "step"),
        "gives more than " + std::to_string(kMaxSweepCases) + " values");
    return false;
  }
  for (int k = 0; k <= static_cast<int>(steps); ++k) {
    values->push_back(from + k * step);
  }
  return true;
}

// The values of {from, to, count}: count evenly spaced values, ends
// included.
bool ReadCountValues(const YAML::Node& node, const std::string& path,
                     const YamlEntries& entries, double from, double to,
                     YamlReader* reader, std::vector<double>* values) {
  double count = 0;
  YAML::Mark mark;
  if (!reader->ReadNumber(entries, node.Mark(), path, "count", &count, &mark)) {
    return false;
  }
  if (!(count >= 1 && count <= kMaxSweepCases && count == std::floor(count)) ||
      (count == 1 && from != to)) {
    reader->Fail(mark, JoinKeyPath(path, "count"),
                 "must be an integer in [1, " + std::to_string(kMaxSweepCases) +
                     "] (1 only when from = to), got " + SweepNumber(count));
    return false;
  }
  const int n = static_cast<int>(count);
  for (int k = 0; k < n; ++k) {
    values->push_back(n == 1 ? from : from + (to - from) * k / (n - 1));
  }
  return true;
}

// The values of a range at `node`: its ends, then exactly one of step and
// count.
bool ReadRange(const YAML::Node& node, const std::string& path,
               YamlReader* reader, std::vector<double>* values) {
  YamlEntries entries;
  if (!reader->ReadMap(node, node.Mark(), path, {"from", "to", "step", "count"},
                       &entries)) {
    return false;
  }
  double from = 0, to = 0;
  YAML::Mark mark;
  const bool has_ends =
      reader->ReadNumber(entries, node.Mark(), path, "from", &from, &mark) &&
      reader->ReadNumber(entries, node.Mark(), path, "to", &to, &mark);
  const bool has_step = entries.count("step") > 0;
  const bool has_count = entries.count("count") > 0;
  if (has_step == has_count) {
    reader->Fail(node.Mark(), path,
                 "a range needs exactly one of step and count");
    return false;
  }
  if (!has_ends) return false;
  return has_step
             ? ReadStepValues(node, path, entries, from, to, reader, values)
             : ReadCountValues(node, path, entries, from, to, reader, values);
}

// The values of a list, a single value or a range at `node`.
bool ReadValues(const YAML::Node& node, const std::string& path,
                YamlReader* reader, std::vector<double>* values) {
  values->clear();
  if (node.IsSequence()) return ReadList(node, path, reader, values);
  if (node.IsScalar()) {  // a single value
    double v = 0;
    if (!NumberAt(node, path, reader, &v)) return false;
    values->push_back(v);
    return true;
  }
  return ReadRange(node, path, reader, values);
}

// The parameter named `name`, added to spec->parameters if new; -1 (with
// the problem reported) if the name is not a parameter.
int ParameterIndex(const std::string& name, const YAML::Mark& mark,
                   const std::string& path, YamlReader* reader,
                   SweepSpec* spec) {
  for (size_t i = 0; i < spec->parameters.size(); ++i) {
    if (spec->parameters[i].name == name) return static_cast<int>(i);
  }
  SweepParameter p;
  p.name = name;
  p.line = mark.line + 1;
  p.path = path;
  const std::string aircraft = "aircraft.", maneuver = "maneuver.";
  const auto starts = [&](const std::string& prefix) {
    return name.compare(0, prefix.size(), prefix) == 0;
  };
  if (name == "period") {
    p.kind = SweepParameterKind::kPeriod;
  } else if (name == "elements") {
    p.kind = SweepParameterKind::kElements;
  } else if (starts(aircraft) || starts(maneuver)) {
    const bool is_aircraft = starts(aircraft);
    p.kind = is_aircraft ? SweepParameterKind::kAircraftKey
                         : SweepParameterKind::kManeuverKey;
    p.key = name.substr((is_aircraft ? aircraft : maneuver).size());
    std::string problem;
    if (!CheckKeyPath(p.key, &problem)) {
      reader->Fail(mark, path, problem);
      return -1;
    }
  } else {
    reader->Fail(mark, path,
                 "unknown parameter (use period, elements, aircraft.<key> "
                 "for a numeric key of the aircraft file or maneuver.<key> "
                 "for one of the maneuver file)");
    return -1;
  }
  spec->parameters.push_back(p);
  return static_cast<int>(spec->parameters.size()) - 1;
}

// limits:, the reference limits of the controls in display units.
void ReadLimits(const YAML::Node& node, const std::string& path,
                YamlReader* reader, SweepSpec* spec) {
  if (!node.IsMap()) {
    reader->Fail(node.Mark(), path, "must be a mapping of control names");
    return;
  }
  for (auto it = node.begin(); it != node.end(); ++it) {
    const YAML::Node key = it->first, value = it->second;
    const std::string key_path = JoinKeyPath(path, key.Scalar());
    ControlLimit limit;
    limit.control = key.Scalar();
    for (const ControlLimit& l : spec->limits) {
      if (l.control == limit.control) {
        reader->Fail(key.Mark(), key_path, "duplicate key");
      }
    }
    if (value.IsSequence() && value.size() == 2) {
      if (!NumberAt(value[0], key_path + "[0]", reader, &limit.lower) ||
          !NumberAt(value[1], key_path + "[1]", reader, &limit.upper)) {
        continue;
      }
    } else {
      double magnitude = 0;
      if (!NumberAt(value, key_path, reader, &magnitude)) continue;
      limit.lower = -magnitude;
      limit.upper = magnitude;
    }
    if (!(limit.lower <= 0 && limit.upper >= 0 && limit.lower < limit.upper)) {
      reader->Fail(value.Mark(), key_path,
                   "a limit must be a positive number L (for +-L) or a range "
                   "[lower, upper] with lower <= 0 <= upper, lower < upper");
      continue;
    }
    spec->limits.push_back(limit);
  }
}

}  // namespace

bool ParseSweepValues(const std::string& yaml_text, const std::string& source,
                      std::vector<double>* values, std::string* error) {
  YAML::Node document;
  if (!ParseYamlText(yaml_text, source, &document, error)) return false;
  YamlReader reader(source);
  if (!ReadValues(document, "values", &reader, values) || !reader.ok()) {
    *error = reader.ErrorText();
    return false;
  }
  return true;
}

double ControlUse(const ControlLimit& limit, double min, double max) {
  const double range = limit.upper - limit.lower;
  auto beyond = [&](double value, double bound) {
    // value on the far side of a bound of 0
    return value * (bound == limit.upper ? 1 : -1) > 0
               ? 1 + std::fabs(value) / range
               : 0.0;
  };
  double use = 0;
  for (const double value : {min, max}) {
    if (value > 0) {
      use = std::max(use, limit.upper > 0 ? value / limit.upper
                                          : beyond(value, limit.upper));
    } else if (value < 0) {
      use = std::max(use, limit.lower < 0 ? value / limit.lower
                                          : beyond(value, limit.lower));
    }
  }
  return use;
}

int SweepSpec::ProductSize() const {
  if (axes.empty()) return 0;
  long size = 1;
  for (const SweepAxis& axis : axes) {
    size *= static_cast<long>(axis.values.size());
    if (size > kMaxSweepCases) return kMaxSweepCases + 1;
  }
  return static_cast<int>(size);
}

namespace {

// A path of the sweep file, resolved from the sweep file's folder.
std::string FromSweepFolder(const std::string& source,
                            const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  return p.is_absolute() ? path : (fs::path(source).parent_path() / p).string();
}

// maneuver: or maneuver_file:, exactly one.
void ReadManeuver(const YamlEntries& top, const YAML::Mark& top_mark,
                  YamlReader* reader, SweepSpec* spec) {
  if (top.count("maneuver") == top.count("maneuver_file")) {
    reader->Fail(top.count("maneuver_file") ? top.at("maneuver_file").key_mark
                                            : top_mark,
                 "maneuver",
                 "give exactly one of maneuver: (a registered maneuver or a "
                 "shipped maneuver file's name) and maneuver_file: (a "
                 "maneuver file)");
  } else if (top.count("maneuver")) {
    spec->maneuver.line = top.at("maneuver").key_mark.line + 1;
    reader->ReadString(top, top_mark, "", "maneuver", &spec->maneuver.name);
  } else {
    spec->maneuver.line = top.at("maneuver_file").key_mark.line + 1;
    std::string file;
    if (reader->ReadString(top, top_mark, "", "maneuver_file", &file)) {
      // A plain name (no folder, no extension) is a shipped file's.
      spec->maneuver.file = file.find_first_of("/\\.") == std::string::npos
                                ? file
                                : FromSweepFolder(spec->source, file);
    }
  }
}

// aircraft:, period: and elements:, the values every case shares.
void ReadFixedValues(const YamlEntries& top, const YAML::Mark& top_mark,
                     YamlReader* reader, SweepSpec* spec) {
  if (top.count("aircraft")) {
    std::string path;
    if (reader->ReadString(top, top_mark, "", "aircraft", &path)) {
      spec->aircraft = FromSweepFolder(spec->source, path);
    }
  }
  YAML::Mark mark;
  if (top.count("period")) {
    reader->ReadNumber(top, top_mark, "", "period", &spec->period, &mark);
  }
  if (top.count("elements")) {
    double elements = 0;
    if (reader->ReadNumber(top, top_mark, "", "elements", &elements, &mark)) {
      if (elements != std::floor(elements) || elements < 0 || elements > 1e7) {
        reader->Fail(mark, "elements", "must be a non-negative integer");
      } else {
        spec->elements = static_cast<int>(elements);
      }
    }
  }
}

// vary:, the axes of the product in file order.
void ReadVary(const YAML::Node& vary, YamlReader* reader, SweepSpec* spec) {
  if (!vary.IsMap()) {
    reader->Fail(vary.Mark(), "vary",
                 "must be a mapping of parameters to values");
    return;
  }
  // In file order: the order of the product.
  for (auto it = vary.begin(); it != vary.end(); ++it) {
    const YAML::Node key = it->first, value = it->second;
    const std::string path = JoinKeyPath("vary", key.Scalar());
    const int p = ParameterIndex(key.Scalar(), key.Mark(), path, reader, spec);
    if (p < 0) continue;
    for (const SweepAxis& axis : spec->axes) {
      if (axis.parameter == p) reader->Fail(key.Mark(), path, "duplicate");
    }
    SweepAxis axis;
    axis.parameter = p;
    if (ReadValues(value, path, reader, &axis.values)) {
      spec->axes.push_back(axis);
    }
  }
}

// One explicit case at `path`: its (parameter, value) pairs, the
// parameters added to spec->parameters; false if it is not a mapping.
bool ReadCase(const YAML::Node& c, const std::string& path, YamlReader* reader,
              SweepSpec* spec, std::vector<std::pair<int, double>>* values) {
  if (!c.IsMap() || c.size() == 0) {
    reader->Fail(c.Mark(), path,
                 "must be a non-empty mapping of parameters to values");
    return false;
  }
  for (auto it = c.begin(); it != c.end(); ++it) {
    const YAML::Node key = it->first, value = it->second;
    const std::string key_path = JoinKeyPath(path, key.Scalar());
    const int p =
        ParameterIndex(key.Scalar(), key.Mark(), key_path, reader, spec);
    double v = 0;
    if (p < 0 || !NumberAt(value, key_path, reader, &v)) continue;
    for (const auto& [q, unused] : *values) {
      if (q == p) reader->Fail(key.Mark(), key_path, "duplicate key");
    }
    values->emplace_back(p, v);
  }
  return true;
}

// cases:, the explicit cases, each a row over all the parameters (read
// after all of them are known).
void ReadCases(const YAML::Node& cases, YamlReader* reader, SweepSpec* spec) {
  if (!cases.IsSequence()) {
    reader->Fail(cases.Mark(), "cases", "must be a list of mappings");
    return;
  }
  std::vector<std::vector<std::pair<int, double>>> read;
  for (size_t i = 0; i < cases.size(); ++i) {
    std::vector<std::pair<int, double>> values;
    if (ReadCase(cases[i], "cases[" + std::to_string(i) + "]", reader, spec,
                 &values)) {
      read.push_back(values);
    }
  }
  for (const auto& values : read) {
    std::vector<double> row(spec->parameters.size(), kNaN);
    for (const auto& [p, v] : values) row[p] = v;
    spec->explicit_cases.push_back(row);
  }
}

// The period and n given twice: by the sweep and by the maneuver file's
// key.
void CheckGivenTwice(const SweepSpec& spec, YamlReader* reader) {
  for (const SweepParameter& p : spec.parameters) {
    if (p.kind != SweepParameterKind::kManeuverKey ||
        (p.key != "period_s" && p.key != "elements")) {
      continue;
    }
    const std::string sweep_key = p.key == "period_s" ? "period" : "elements";
    bool given = sweep_key == "period" ? spec.period != 0 : spec.elements != 0;
    for (const SweepParameter& q : spec.parameters) {
      given = given || q.name == sweep_key;
    }
    if (given) {
      YAML::Mark where;
      where.line = p.line - 1;
      reader->Fail(where, p.path,
                   "the sweep also gives " + sweep_key + ": give either " +
                       sweep_key + " or " + p.name + ", not both");
    }
  }
}

// At least one case, at most kMaxSweepCases.
void CheckNumCases(const SweepSpec& spec, const YAML::Mark& top_mark,
                   YamlReader* reader) {
  if (reader->ok() && spec.NumCases() == 0) {
    reader->Fail(top_mark, "", "no cases: give vary: or cases:");
  }
  if (reader->ok() && spec.NumCases() > kMaxSweepCases) {
    reader->Fail(top_mark, "vary",
                 "more than " + std::to_string(kMaxSweepCases) + " cases");
  }
}

}  // namespace

bool ParseSweep(const std::string& text, const std::string& source,
                SweepSpec* spec, std::string* error) {
  *spec = SweepSpec();
  spec->source = source;
  spec->text = text;
  YAML::Node document;
  if (!ParseYamlText(text, source, &document, error)) return false;
  YamlReader reader(source);
  YamlEntries top;
  if (!reader.ReadMap(document, document.Mark(), "",
                      {"name", "maneuver", "maneuver_file", "aircraft",
                       "elements", "period", "vary", "cases", "limits"},
                      &top)) {
    *error = reader.ErrorText();
    return false;
  }
  const YAML::Mark top_mark = document.Mark();
  if (top.count("name")) {
    reader.ReadString(top, top_mark, "", "name", &spec->name);
  }
  ReadManeuver(top, top_mark, &reader, spec);
  ReadFixedValues(top, top_mark, &reader, spec);
  if (top.count("vary")) ReadVary(top.at("vary").value, &reader, spec);
  if (top.count("cases")) ReadCases(top.at("cases").value, &reader, spec);
  if (top.count("limits")) {
    ReadLimits(top.at("limits").value, "limits", &reader, spec);
  }
  CheckGivenTwice(*spec, &reader);
  CheckNumCases(*spec, top_mark, &reader);
  if (!reader.ok()) {
    *error = reader.ErrorText();
    return false;
  }
  return true;
}

bool ReadSweepFile(const std::string& path, SweepSpec* spec,
                   std::string* error) {
  std::string text;
  if (!ReadTextFile(path, "sweep file", &text, error)) return false;
  return ParseSweep(text, path, spec, error);
}

std::vector<SweepCase> MakeSweepCases(const SweepSpec& spec) {
  std::vector<SweepCase> cases;
  const int product = spec.ProductSize();
  const int num_parameters = static_cast<int>(spec.parameters.size());
  const int line =
      spec.axes.empty() ? 1 : static_cast<int>(spec.axes.back().values.size());
  // A line along the last axis in `pieces` chains of even length.
  const int pieces = (line + kMaxChainLength - 1) / kMaxChainLength;
  int chain = -1;
  for (int index = 0; index < product; ++index) {
    SweepCase c;
    c.index = index;
    c.values.assign(num_parameters, kNaN);
    int rest = index;
    for (int a = static_cast<int>(spec.axes.size()) - 1; a >= 0; --a) {
      const int size = static_cast<int>(spec.axes[a].values.size());
      c.values[spec.axes[a].parameter] = spec.axes[a].values[rest % size];
      rest /= size;
    }
    const int position = index % line;
    const int piece = position * pieces / line;
    c.chain_start = position == 0 || (position - 1) * pieces / line != piece;
    if (c.chain_start) ++chain;
    c.chain = chain;
    cases.push_back(c);
  }
  for (const std::vector<double>& values : spec.explicit_cases) {
    SweepCase c;
    c.index = static_cast<int>(cases.size());
    c.values = values;
    c.values.resize(num_parameters, kNaN);
    c.chain = ++chain;
    c.chain_start = true;
    cases.push_back(c);
  }
  return cases;
}

int NumChains(const std::vector<SweepCase>& cases) {
  return cases.empty() ? 0 : cases.back().chain + 1;
}

bool ParseShard(const std::string& text, int* k, int* n, std::string* error) {
  int read_k = 0, read_n = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &read_k, &read_n, &extra) != 2 ||
      read_n < 1 || read_k < 0 || read_k >= read_n ||
      text.find_first_not_of("0123456789/") != std::string::npos) {
    *error = "--shard=" + text +
             ": must be K/N with integers 0 <= K < N (e.g. "
             "--shard=$SLURM_ARRAY_TASK_ID/4)";
    return false;
  }
  *k = read_k;
  *n = read_n;
  return true;
}

bool InShard(const SweepCase& c, int k, int n) { return c.chain % n == k; }

std::string SweepNumber(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.12g", value);
  return buffer;
}

}  // namespace ifd
