#include "ifd/study/key_path.h"

#include <cmath>
#include <vector>

#include "ifd/core/text.h"
#include "ifd/io/yaml_reader.h"
#include "ifd/study/sweep_spec.h"

namespace ifd {
namespace {

// One step of a key path: a key of a mapping, or (index >= 0) an item of a
// list.
struct KeyStep {
  std::string key;
  int index = -1;
};

// The steps of `key_path`; false with *error if it is not a key path.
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

// What a node is, for messages: a mapping, a list of n items, 'text'.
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

}  // namespace ifd
