// Strict YAML reading shared by every data file of ifd (aircraft files and
// the force laws' own sections): mappings with a fixed set of keys, finite
// plain numbers, and messages that name the source, the line and the full key
// path:
//   <source>:<line>: <full.key.path>: <problem>
// All problems of a document are collected, so that one run reports them
// together. yaml-cpp exceptions never leave yaml_reader.cc.
#ifndef IFD_IO_YAML_READER_H_
#define IFD_IO_YAML_READER_H_

#include <map>
#include <string>
#include <vector>

#include "yaml-cpp/yaml.h"

namespace ifd {

// A mapping's entries by key: where the key is written and its value.
struct YamlEntry {
  YAML::Mark key_mark;
  YAML::Node value;
};
using YamlEntries = std::map<std::string, YamlEntry>;

// "parent.key" (or "key" at the top level).
std::string JoinKeyPath(const std::string& parent, const std::string& key);

// Parses a YAML plain scalar as a double, locale-independently. Accepts the
// decimal forms of the YAML 1.2 core schema with an optional sign; reports
// the special values (.inf, .nan and the C spellings nan, inf) as
// non-finite. Returns an empty string on success, otherwise the problem.
std::string ParseYamlDouble(const std::string& text, double* value);

// Reads the whole file `path` into *text; false with *error ("<path>: cannot
// open the <what>: ...", "... is empty") on failure.
bool ReadTextFile(const std::string& path, const std::string& what,
                  std::string* text, std::string* error);

// Parses YAML text; false with *error "<source>:<line>:<column>: YAML syntax
// error: ..." on failure.
bool ParseYamlText(const std::string& text, const std::string& source,
                   YAML::Node* document, std::string* error);

// Collects the problems of one document.
class YamlReader {
 public:
  explicit YamlReader(std::string source) : source_(std::move(source)) {}

  const std::string& source() const { return source_; }
  const std::vector<std::string>& errors() const { return errors_; }
  bool ok() const { return errors_.empty(); }
  // The problems, one per line.
  std::string ErrorText() const;

  void Fail(const YAML::Mark& mark, const std::string& path,
            const std::string& problem);

  // The entries of the mapping `node` (at `path`; empty for the top level),
  // by key. Reports a node that is not a mapping, keys that are not plain
  // names, duplicate keys and keys outside `allowed`. Returns false if
  // `node` is not a mapping.
  bool ReadMap(const YAML::Node& node, const YAML::Mark& mark,
               const std::string& path, const std::vector<std::string>& allowed,
               YamlEntries* entries);

  // Looks up `key` in `entries` of the mapping at `path` (written at
  // `map_mark`); reports it missing. Sets *key_mark, if given, to where the
  // key is written.
  bool Find(const YamlEntries& entries, const YAML::Mark& map_mark,
            const std::string& path, const std::string& key, YAML::Node* node,
            YAML::Mark* key_mark = nullptr);

  // Reads the finite plain number at `key` of the mapping at `path`.
  bool ReadNumber(const YamlEntries& entries, const YAML::Mark& map_mark,
                  const std::string& path, const std::string& key,
                  double* value, YAML::Mark* value_mark);

  // A number that must lie in (lower, upper] ... as stated by the flags:
  // lower bound strict (> lower) or not (>= lower), and <= upper.
  void ReadBounded(const YamlEntries& entries, const YAML::Mark& map_mark,
                   const std::string& path, const std::string& key,
                   double lower, bool strict, double* value,
                   double upper = 1e300);

  // A non-empty string at `key`.
  bool ReadString(const YamlEntries& entries, const YAML::Mark& map_mark,
                  const std::string& path, const std::string& key,
                  std::string* value);

  // Reads the nested mapping `key` of the mapping `parent` (at
  // `parent_path`), whose keys must be `allowed`. Sets *mark to where `key`
  // is written. An empty section has all its keys missing.
  bool ReadSection(const YamlEntries& parent, const YAML::Mark& parent_mark,
                   const std::string& parent_path, const std::string& key,
                   const std::vector<std::string>& allowed,
                   YamlEntries* entries, YAML::Mark* mark);

 private:
  std::string source_;
  std::vector<std::string> errors_;
  int suppressed_ = 0;  // problems beyond kMaxErrors, counted only
};

}  // namespace ifd

#endif  // IFD_IO_YAML_READER_H_
