#include "ifd/study/sweep_spec.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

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

// The values of a list or a range at `node`.
bool ReadValues(const YAML::Node& node, const std::string& path,
                YamlReader* reader, std::vector<double>* values) {
  values->clear();
  if (node.IsSequence()) {
    if (node.size() == 0) {
      reader->Fail(node.Mark(), path, "the list of values is empty");
      return false;
    }
    bool ok = true;
    for (size_t i = 0; i < node.size(); ++i) {
      double v = 0;
      ok =
          NumberAt(node[i], path + "[" + std::to_string(i) + "]", reader, &v) &&
          ok;
      values->push_back(v);
    }
    return ok;
  }
  if (node.IsScalar()) {  // a single value
    double v = 0;
    if (!NumberAt(node, path, reader, &v)) return false;
    values->push_back(v);
    return true;
  }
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
  if (has_step) {
    double step = 0;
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
  double count = 0;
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
  namespace fs = std::filesystem;
  const auto resolve = [&](const std::string& path) {
    const fs::path p(path);
    return p.is_absolute() ? path
                           : (fs::path(source).parent_path() / p).string();
  };
  if (top.count("maneuver") == top.count("maneuver_file")) {
    reader.Fail(top.count("maneuver_file") ? top.at("maneuver_file").key_mark
                                           : top_mark,
                "maneuver",
                "give exactly one of maneuver: (a registered maneuver or a "
                "shipped maneuver file's name) and maneuver_file: (a "
                "maneuver file)");
  } else if (top.count("maneuver")) {
    spec->maneuver.line = top.at("maneuver").key_mark.line + 1;
    reader.ReadString(top, top_mark, "", "maneuver", &spec->maneuver.name);
  } else {
    spec->maneuver.line = top.at("maneuver_file").key_mark.line + 1;
    std::string file;
    if (reader.ReadString(top, top_mark, "", "maneuver_file", &file)) {
      // A plain name (no folder, no extension) is a shipped file's.
      spec->maneuver.file = file.find_first_of("/\\.") == std::string::npos
                                ? file
                                : resolve(file);
    }
  }
  if (top.count("aircraft")) {
    std::string path;
    if (reader.ReadString(top, top_mark, "", "aircraft", &path)) {
      spec->aircraft = resolve(path);
    }
  }
  YAML::Mark mark;
  if (top.count("period")) {
    reader.ReadNumber(top, top_mark, "", "period", &spec->period, &mark);
  }
  if (top.count("elements")) {
    double elements = 0;
    if (reader.ReadNumber(top, top_mark, "", "elements", &elements, &mark)) {
      if (elements != std::floor(elements) || elements < 0 || elements > 1e7) {
        reader.Fail(mark, "elements", "must be a non-negative integer");
      } else {
        spec->elements = static_cast<int>(elements);
      }
    }
  }
  if (top.count("vary")) {
    const YAML::Node vary = top.at("vary").value;
    if (!vary.IsMap()) {
      reader.Fail(vary.Mark(), "vary",
                  "must be a mapping of parameters to values");
    } else {
      // In file order: the order of the product.
      for (auto it = vary.begin(); it != vary.end(); ++it) {
        const YAML::Node key = it->first, value = it->second;
        const std::string path = JoinKeyPath("vary", key.Scalar());
        const int p =
            ParameterIndex(key.Scalar(), key.Mark(), path, &reader, spec);
        if (p < 0) continue;
        for (const SweepAxis& axis : spec->axes) {
          if (axis.parameter == p) reader.Fail(key.Mark(), path, "duplicate");
        }
        SweepAxis axis;
        axis.parameter = p;
        if (ReadValues(value, path, &reader, &axis.values)) {
          spec->axes.push_back(axis);
        }
      }
    }
  }
  if (top.count("cases")) {
    const YAML::Node cases = top.at("cases").value;
    if (!cases.IsSequence()) {
      reader.Fail(cases.Mark(), "cases", "must be a list of mappings");
    } else {
      std::vector<std::vector<std::pair<int, double>>> read;
      for (size_t i = 0; i < cases.size(); ++i) {
        const std::string path = "cases[" + std::to_string(i) + "]";
        const YAML::Node c = cases[i];
        if (!c.IsMap() || c.size() == 0) {
          reader.Fail(c.Mark(), path,
                      "must be a non-empty mapping of parameters to values");
          continue;
        }
        std::vector<std::pair<int, double>> values;
        for (auto it = c.begin(); it != c.end(); ++it) {
          const YAML::Node key = it->first, value = it->second;
          const std::string key_path = JoinKeyPath(path, key.Scalar());
          const int p =
              ParameterIndex(key.Scalar(), key.Mark(), key_path, &reader, spec);
          double v = 0;
          if (p < 0 || !NumberAt(value, key_path, &reader, &v)) continue;
          for (const auto& [q, unused] : values) {
            if (q == p) reader.Fail(key.Mark(), key_path, "duplicate key");
          }
          values.emplace_back(p, v);
        }
        read.push_back(values);
      }
      for (const auto& values : read) {
        std::vector<double> row(spec->parameters.size(), kNaN);
        for (const auto& [p, v] : values) row[p] = v;
        spec->explicit_cases.push_back(row);
      }
    }
  }
  if (top.count("limits")) {
    ReadLimits(top.at("limits").value, "limits", &reader, spec);
  }
  // The period and n given twice: by the sweep and by the maneuver file's
  // key.
  for (const SweepParameter& p : spec->parameters) {
    if (p.kind != SweepParameterKind::kManeuverKey ||
        (p.key != "period_s" && p.key != "elements")) {
      continue;
    }
    const std::string sweep_key = p.key == "period_s" ? "period" : "elements";
    bool given =
        sweep_key == "period" ? spec->period != 0 : spec->elements != 0;
    for (const SweepParameter& q : spec->parameters) {
      given = given || q.name == sweep_key;
    }
    if (given) {
      YAML::Mark where;
      where.line = p.line - 1;
      reader.Fail(where, p.path,
                  "the sweep also gives " + sweep_key + ": give either " +
                      sweep_key + " or " + p.name + ", not both");
    }
  }
  if (reader.ok() && spec->NumCases() == 0) {
    reader.Fail(top_mark, "", "no cases: give vary: or cases:");
  }
  if (reader.ok() && spec->NumCases() > kMaxSweepCases) {
    reader.Fail(top_mark, "vary",
                "more than " + std::to_string(kMaxSweepCases) + " cases");
  }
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

namespace {

// One step of a key path: a key of a mapping, or (index >= 0) an item of a
// list.
struct KeyStep {
  std::string key;
  int index = -1;
};

bool SplitKeyPath(const std::string& key_path, std::vector<KeyStep>* steps,
                  std::string* error) {
  steps->clear();
  const auto bad = [&](const std::string& why) {
    *error = "'" + key_path + "' is not a key path (" + why +
             "; keys are joined by dots, list items written [k], e.g. "
             "motion.position[1].cosine_bump.amplitude)";
    return false;
  };
  size_t i = 0;
  while (true) {
    // A key, then its items.
    const size_t end = key_path.find_first_of(".[]", i);
    const std::string key = key_path.substr(i, end - i);
    if (key.empty()) return bad("an empty key");
    steps->push_back(KeyStep{key, -1});
    i = end;
    while (i < key_path.size() && key_path[i] == '[') {
      const size_t close = key_path.find(']', i);
      const std::string digits = close == std::string::npos
                                     ? ""
                                     : key_path.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.size() > 6 ||
          digits.find_first_not_of("0123456789") != std::string::npos) {
        return bad("an item must be [k] with k a whole number from 0");
      }
      steps->push_back(KeyStep{"", std::stoi(digits)});
      i = close + 1;
    }
    if (i >= key_path.size()) return true;
    if (key_path[i] != '.') return bad("']' or '[' out of place");
    ++i;
  }
}

// The path of the first `count` steps, as written.
std::string StepsPath(const std::vector<KeyStep>& steps, size_t count) {
  std::string path;
  for (size_t k = 0; k < count; ++k) {
    if (steps[k].index >= 0) {
      path += "[" + std::to_string(steps[k].index) + "]";
    } else {
      path += (path.empty() ? "" : ".") + steps[k].key;
    }
  }
  return path;
}

std::string NodeKind(const YAML::Node& node) {
  if (node.IsMap()) return "a mapping";
  if (node.IsSequence()) {
    return "a list of " + std::to_string(node.size()) + " items";
  }
  if (node.IsScalar()) {
    return (node.Tag() == "!" ? "the quoted text '" : "'") + node.Scalar() +
           "'";
  }
  return "empty";
}

// The node at `key_path` of `document`, which must be a plain number; false
// with *error saying what is there instead.
bool FindNumberNode(const YAML::Node& document, const std::string& key_path,
                    const std::string& what, YAML::Node* node,
                    std::string* error) {
  std::vector<KeyStep> steps;
  if (!SplitKeyPath(key_path, &steps, error)) return false;
  YAML::Node current = document;
  for (size_t k = 0; k < steps.size(); ++k) {
    const KeyStep& step = steps[k];
    const std::string parent = k == 0 ? "the top level" : StepsPath(steps, k);
    YAML::Node next;
    bool found = false;
    if (step.index >= 0) {
      if (current.IsSequence() &&
          step.index < static_cast<int>(current.size())) {
        next.reset(current[step.index]);
        found = true;
      }
    } else if (current.IsMap()) {
      for (auto it = current.begin(); it != current.end() && !found; ++it) {
        if (it->first.IsScalar() && it->first.Scalar() == step.key) {
          next.reset(it->second);
          found = true;
        }
      }
    }
    if (!found) {
      std::string there = NodeKind(current);
      if (current.IsMap()) {
        std::vector<std::string> keys;
        for (auto it = current.begin(); it != current.end(); ++it) {
          keys.push_back(it->first.Scalar());
        }
        there = "a mapping of " + Join(keys);
      }
      *error = "the " + what + " has no key " + key_path + " (" + parent +
               " is " + there + ")";
      return false;
    }
    current.reset(next);  // (operator= would assign through)
  }
  double value = 0;
  if (!current.IsScalar() || current.Tag() != "?" ||
      !ParseYamlDouble(current.Scalar(), &value).empty() ||
      !std::isfinite(value)) {
    *error = "the " + what + "'s " + key_path +
             " is not a plain number (it is " + NodeKind(current) + ")";
    return false;
  }
  node->reset(current);
  return true;
}

}  // namespace

bool CheckKeyPath(const std::string& key_path, std::string* error) {
  std::vector<KeyStep> steps;
  return SplitKeyPath(key_path, &steps, error);
}

bool ReadYamlNumber(const std::string& text, const std::string& key_path,
                    double* value, std::string* error,
                    const std::string& what) {
  YAML::Node document, node;
  if (!ParseYamlText(text, what, &document, error) ||
      !FindNumberNode(document, key_path, what, &node, error)) {
    return false;
  }
  ParseYamlDouble(node.Scalar(), value);
  return true;
}

bool PatchYamlNumber(const std::string& text, const std::string& key_path,
                     double value, std::string* patched, std::string* error,
                     const std::string& what) {
  YAML::Node document, node;
  if (!ParseYamlText(text, what, &document, error) ||
      !FindNumberNode(document, key_path, what, &node, error)) {
    return false;
  }
  const size_t pos = static_cast<size_t>(node.Mark().pos);
  const std::string& scalar = node.Scalar();
  if (text.compare(pos, scalar.size(), scalar) != 0) {
    *error = "the " + what + "'s " + key_path +
             " is not written as a plain number on one line";
    return false;
  }
  *patched = text.substr(0, pos) + SweepNumber(value) +
             text.substr(pos + scalar.size());
  return true;
}

std::string SweepNumber(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.12g", value);
  return buffer;
}

}  // namespace ifd
