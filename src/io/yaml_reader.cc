#include "ifd/io/yaml_reader.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <utility>

#include "ifd/core/text.h"

namespace ifd {
namespace {

// At most this many problems are listed; the rest are counted, so that a
// file with thousands of bad keys gives a message of bounded size.
constexpr int kMaxErrors = 20;

const char* NodeKind(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Scalar:
      return "a scalar";
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Undefined:
      break;
  }
  return "an undefined node";
}

}  // namespace

std::string JoinKeyPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string ParseYamlDouble(const std::string& text, double* value) {
  static const char* const kSpecial[] = {".inf", ".Inf", ".INF",
                                         ".nan", ".NaN", ".NAN"};
  const bool has_sign = !text.empty() && (text[0] == '+' || text[0] == '-');
  const std::string unsigned_text = has_sign ? text.substr(1) : text;
  for (const char* special : kSpecial) {
    if (unsigned_text == special) return "non-finite value '" + text + "'";
  }
  // std::from_chars takes a leading '-' but no '+'.
  if (!unsigned_text.empty() &&
      (unsigned_text[0] == '+' || unsigned_text[0] == '-')) {
    return "value '" + text + "' is not a number";
  }
  const std::string digits =
      (has_sign && text[0] == '+') ? unsigned_text : text;
  const char* const end = digits.data() + digits.size();
  double parsed = 0.0;
  const std::from_chars_result result =
      std::from_chars(digits.data(), end, parsed, std::chars_format::general);
  if (result.ec == std::errc::result_out_of_range) {
    return "value '" + text + "' is out of the range of a double";
  }
  if (result.ec != std::errc() || result.ptr != end) {
    return "value '" + text + "' is not a number";
  }
  if (!std::isfinite(parsed)) return "non-finite value '" + text + "'";
  *value = parsed;
  return "";
}

bool ReadTextFile(const std::string& path, const std::string& what,
                  std::string* text, std::string* error) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (ec && status.type() != std::filesystem::file_type::not_found) {
    *error = path + ": cannot open the " + what + ": " + ec.message();
    return false;
  }
  if (!std::filesystem::exists(status)) {
    *error = path + ": cannot open the " + what + ": no such file";
    return false;
  }
  if (!std::filesystem::is_regular_file(status)) {
    *error = path + ": cannot open the " + what + ": not a regular file";
    return false;
  }
  std::ifstream file(path, std::ios::in | std::ios::binary);
  if (!file) {
    *error = path + ": cannot open the " + what + ": " + std::strerror(errno);
    return false;
  }
  std::ostringstream contents;
  contents << file.rdbuf();
  if (file.bad()) {
    *error = path + ": cannot read the " + what;
    return false;
  }
  *text = contents.str();
  if (text->find_first_not_of(" \t\r\n") == std::string::npos) {
    *error = path + ": the " + what + " is empty";
    return false;
  }
  return true;
}

bool ParseYamlText(const std::string& text, const std::string& source,
                   YAML::Node* document, std::string* error) {
  try {
    *document = YAML::Load(text);
    return true;
  } catch (const YAML::ParserException& e) {
    std::string message = source;
    if (!e.mark.is_null()) {
      message += ":" + std::to_string(e.mark.line + 1) + ":" +
                 std::to_string(e.mark.column + 1);
    }
    *error = message + ": YAML syntax error: " + e.msg;
  } catch (const std::exception& e) {
    *error = source + ": cannot read the YAML text: " + e.what();
  }
  return false;
}

std::string YamlReader::ErrorText() const {
  std::string text;
  for (const std::string& line : errors_) {
    if (!text.empty()) text += "\n";
    text += line;
  }
  if (suppressed_ > 0) {
    text += "\n" + source_ + ": ... and " + std::to_string(suppressed_) +
            " more problems";
  }
  return text;
}

void YamlReader::Fail(const YAML::Mark& mark, const std::string& path,
                      const std::string& problem) {
  if (static_cast<int>(errors_.size()) >= kMaxErrors) {
    ++suppressed_;
    return;
  }
  std::string message = source_;
  if (!mark.is_null()) message += ":" + std::to_string(mark.line + 1);
  message += ": ";
  if (!path.empty()) message += path + ": ";
  message += problem;
  errors_.push_back(std::move(message));
}

bool YamlReader::ReadMap(const YAML::Node& node, const YAML::Mark& mark,
                         const std::string& path,
                         const std::vector<std::string>& allowed,
                         YamlEntries* entries) {
  if (!node.IsMap()) {
    Fail(mark, path,
         std::string(path.empty() ? "the document" : "the value") +
             " must be a mapping of keys, got " + NodeKind(node));
    return false;
  }
  for (YAML::const_iterator it = node.begin(); it != node.end(); ++it) {
    // *it is a temporary (key, value) pair: keep copies (cheap handles),
    // never references into it.
    const YAML::Node key_node = it->first;
    const YAML::Node value_node = it->second;
    if (!key_node.IsScalar()) {
      Fail(
          key_node.Mark(), path,
          std::string("a key must be a plain name, got ") + NodeKind(key_node));
      continue;
    }
    const std::string key = key_node.Scalar();
    const std::string key_path = JoinKeyPath(path, key);
    bool known = false;
    for (const std::string& name : allowed) known = known || name == key;
    if (!known) {
      Fail(key_node.Mark(), key_path,
           "unknown key (expected one of: " + Join(allowed) + ")");
      continue;
    }
    if (!entries->emplace(key, YamlEntry{key_node.Mark(), value_node}).second) {
      Fail(key_node.Mark(), key_path, "duplicate key");
    }
  }
  return true;
}

bool YamlReader::Find(const YamlEntries& entries, const YAML::Mark& map_mark,
                      const std::string& path, const std::string& key,
                      YAML::Node* node, YAML::Mark* key_mark) {
  const auto it = entries.find(key);
  if (it == entries.end()) {
    Fail(map_mark, JoinKeyPath(path, key), "missing key");
    return false;
  }
  *node = it->second.value;
  if (key_mark != nullptr) *key_mark = it->second.key_mark;
  return true;
}

bool YamlReader::ReadNumber(const YamlEntries& entries,
                            const YAML::Mark& map_mark, const std::string& path,
                            const std::string& key, double* value,
                            YAML::Mark* value_mark) {
  YAML::Node node;
  if (!Find(entries, map_mark, path, key, &node)) return false;
  const std::string key_path = JoinKeyPath(path, key);
  *value_mark = node.Mark();
  if (node.IsNull()) {
    Fail(node.Mark(), key_path, "has no value (a number is required)");
    return false;
  }
  if (!node.IsScalar()) {
    Fail(node.Mark(), key_path,
         std::string("must be a number, got ") + NodeKind(node));
    return false;
  }
  // "?" is a plain scalar; "!" a quoted one. Explicit numeric tags are
  // accepted, anything else (e.g. a quoted "7973.26") is an error.
  const std::string& tag = node.Tag();
  if (tag != "?" && tag != "tag:yaml.org,2002:float" &&
      tag != "tag:yaml.org,2002:int") {
    Fail(node.Mark(), key_path,
         "must be a plain number, got the " +
             std::string(tag == "!" ? "quoted string" : "tagged scalar") +
             " '" + node.Scalar() + "'");
    return false;
  }
  const std::string problem = ParseYamlDouble(node.Scalar(), value);
  if (!problem.empty()) {
    Fail(node.Mark(), key_path, problem + " (a finite number is required)");
    return false;
  }
  return true;
}

void YamlReader::ReadBounded(const YamlEntries& entries,
                             const YAML::Mark& map_mark,
                             const std::string& path, const std::string& key,
                             double lower, bool strict, double* value,
                             double upper) {
  YAML::Mark mark;
  double read = 0.0;
  if (!ReadNumber(entries, map_mark, path, key, &read, &mark)) return;
  const bool ok = strict ? read > lower : read >= lower;
  if (!ok) {
    Fail(mark, JoinKeyPath(path, key),
         std::string(strict ? "must be > " : "must be >= ") +
             FormatNumber(lower, 10) + ", got " + FormatNumber(read, 10));
    return;
  }
  if (!(read <= upper)) {
    Fail(mark, JoinKeyPath(path, key),
         "must be <= " + FormatNumber(upper, 10) + ", got " +
             FormatNumber(read, 10));
    return;
  }
  *value = read;
}

bool YamlReader::ReadString(const YamlEntries& entries,
                            const YAML::Mark& map_mark, const std::string& path,
                            const std::string& key, std::string* value) {
  YAML::Node node;
  if (!Find(entries, map_mark, path, key, &node)) return false;
  if (!node.IsScalar() || node.Scalar().empty()) {
    Fail(node.Mark(), JoinKeyPath(path, key), "must be a non-empty string");
    return false;
  }
  *value = node.Scalar();
  return true;
}

bool YamlReader::ReadSection(const YamlEntries& parent,
                             const YAML::Mark& parent_mark,
                             const std::string& parent_path,
                             const std::string& key,
                             const std::vector<std::string>& allowed,
                             YamlEntries* entries, YAML::Mark* mark) {
  // Problems of the section as a whole are reported at its key's line.
  YAML::Node node;
  if (!Find(parent, parent_mark, parent_path, key, &node, mark)) return false;
  // An empty section ("thrust:" and nothing under it) has all keys missing.
  if (node.IsNull()) return true;
  return ReadMap(node, *mark, JoinKeyPath(parent_path, key), allowed, entries);
}

}  // namespace ifd
