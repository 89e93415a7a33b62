// --merge=DIR,...: join the folders of a sweep's shards into one. The
// merged folder, a pure function of complete shards, is written through
// OutputFolder (all or nothing).
#include <glob.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "ifd/app/run_common.h"
#include "ifd/io/files.h"
#include "ifd/io/yaml_reader.h"
#include "ifd/report/report.h"
#include "ifd/study/sweep_folder.h"
#include "ifd/study/sweep_output.h"
#include "ifd/study/sweep_spec.h"

namespace ifd {
namespace {

namespace fs = std::filesystem;

// The folders of --merge: comma-separated, each a folder or a glob pattern.
bool MergeFolders(const std::string& merge, std::vector<std::string>* dirs,
                  std::string* error) {
  size_t begin = 0;
  while (begin <= merge.size()) {
    const size_t comma = merge.find(',', begin);
    const std::string item = merge.substr(begin, comma - begin);
    begin = comma == std::string::npos ? merge.size() + 1 : comma + 1;
    if (item.empty()) continue;
    if (item.find_first_of("*?[") == std::string::npos) {
      dirs->push_back(item);
      continue;
    }
    glob_t matches;
    const int code = ::glob(item.c_str(), GLOB_ONLYDIR, nullptr, &matches);
    if (code == 0) {
      for (size_t i = 0; i < matches.gl_pathc; ++i) {
        dirs->push_back(matches.gl_pathv[i]);
      }
    }
    ::globfree(&matches);
    if (code != 0) {
      *error =
          "--merge=" + merge + ": the pattern " + item + " matches no folder";
      return false;
    }
  }
  if (dirs->empty()) {
    *error = "--merge=" + merge + ": no folders";
    return false;
  }
  return true;
}

// "K/N" of shard K of N, for messages.
std::string ShardName(int k, int n) {
  return std::to_string(k) + "/" + std::to_string(n);
}

// The shards of a merge, from their sweep.json files.
struct Shards {
  Json first;                       // the first folder's sweep.json
  std::map<int, std::string> dirs;  // the folder of each shard
  int n = 0;                        // the number of shards
};

// Every shard complete, of one sweep, each once, none missing; false with
// *error naming the folder otherwise.
bool ReadShards(const std::string& merge, const std::vector<std::string>& dirs,
                Shards* shards, std::string* error) {
  Json& first = shards->first;
  std::map<int, std::string>& shard_dirs = shards->dirs;
  int& n = shards->n;
  for (const std::string& dir : dirs) {
    Json sweep;
    if (!ReadSweepJson((fs::path(dir) / "sweep.json").string(), &sweep,
                       error)) {
      *error = "--merge: " + dir + ": " + *error;
      return false;
    }
    const int k = sweep["shard"].value("k", -1);
    const int shard_n = sweep["shard"].value("n", 0);
    if (sweep["complete"] != true) {
      *error = "--merge: " + dir + ": shard " + ShardName(k, shard_n) +
               " is incomplete (run it again with --resume)";
      return false;
    }
    if (first.is_null()) {
      first = sweep;
      n = shard_n;
    } else if (sweep["description"] != first["description"]) {
      *error = "--merge: " + dir + ": another sweep than " + dirs[0] +
               " (their sweep.json descriptions differ)";
      return false;
    }
    if (shard_n != n || k < 0 || k >= n) {
      *error = "--merge: " + dir + ": shard " + ShardName(k, shard_n) +
               ", not of " + std::to_string(n) + " shards as " + dirs[0];
      return false;
    }
    if (!shard_dirs.emplace(k, dir).second) {
      *error = "--merge: shard " + ShardName(k, n) +
               " is given twice: " + shard_dirs[k] + " and " + dir;
      return false;
    }
  }
  for (int k = 0; k < n; ++k) {
    if (shard_dirs.count(k) == 0) {
      *error = "--merge: shard " + ShardName(k, n) +
               " is missing (no folder of --merge=" + merge + " holds it)";
      return false;
    }
  }
  return true;
}

// The rows of every shard's cases.csv into *merged: each shard's file holds
// exactly the cases of its shard, with the same columns.
bool MergeCases(const Shards& shards, const std::vector<SweepCase>& cases,
                CasesTable* merged, std::string* error) {
  const int n = shards.n;
  for (const auto& [k, dir] : shards.dirs) {
    const std::string path = (fs::path(dir) / "cases.csv").string();
    std::string text;
    CasesTable table;
    bool partial = false;
    if (!ReadTextFile(path, "cases file", &text, error) ||
        !ParseCasesCsv(text, path, &table, &partial, error)) {
      *error = "--merge: " + *error;
      return false;
    }
    if (merged->columns.empty()) merged->columns = table.columns;
    if (table.columns != merged->columns) {
      *error = "--merge: " + path + ": other columns";
      return false;
    }
    for (const SweepCase& c : cases) {
      if (InShard(c, k, n) && table.rows.count(c.index) == 0) {
        *error = "--merge: " + path + ": case " + std::to_string(c.index) +
                 " of shard " + ShardName(k, n) + " is missing";
        return false;
      }
    }
    for (const auto& [index, fields] : table.rows) {
      if (index >= static_cast<int>(cases.size()) ||
          !InShard(cases[index], k, n)) {
        *error = "--merge: " + path + ": case " + std::to_string(index) +
                 " is not of shard " + ShardName(k, n);
        return false;
      }
      merged->rows.emplace(index, fields);
    }
  }
  return true;
}

// The merged folder, all or nothing: cases.csv, the map and sweep.json (of
// one shard of one, naming the folders merged); the line on stdout.
int WriteMerged(const RunOptions& options, const std::vector<std::string>& dirs,
                const Shards& shards, const SweepSpec& spec,
                const CasesTable& merged) {
  std::string error;
  OutputFolder folder;
  std::vector<std::string> inputs;
  for (const std::string& dir : dirs) inputs.push_back(dir + "/sweep.json");
  if (!folder.Open(options.output_dir, options.overwrite, inputs, &error)) {
    return Fail(kExitBadInput, error);
  }
  if (!folder.Write({{"cases.csv", CasesCsvText(merged)}}, &error)) {
    return Fail(kExitFailure, error);
  }
  Json map = Json::object();
  std::string plot_warning;
  if (!WriteFeasibility(folder.staging(), spec, merged, options.plots, &map,
                        &plot_warning, &error)) {
    return Fail(kExitFailure, error);
  }
  if (!plot_warning.empty()) Warn(plot_warning);
  Json first = shards.first;  // operator[] as on a read sweep.json
  Json summary = SweepSummaryJson(merged, 0, 0);
  Json from = Json::array();
  for (const auto& [k, dir] : shards.dirs) from.push_back(dir);
  Json sweep = {{"ifd_sweep", 1},
                {"complete", true},
                {"shard", Json{{"k", 0}, {"n", 1}}},
                {"merged_from", from},
                {"sweep_file", first["sweep_file"]},
                {"aircraft_file", first["aircraft_file"]},
                {"maneuver_file", first.value("maneuver_file", "")},
                {"summary", summary},
                {"map", map},
                {"description", first["description"]}};
  if (!folder.Write({{"sweep.json", sweep.dump(2) + "\n"}}, &error) ||
      !folder.Commit(&error)) {
    return Fail(kExitFailure, error);
  }
  if (!options.quiet) {
    std::printf("merged %d shards: %d cases into %s/cases.csv%s\n", shards.n,
                static_cast<int>(merged.rows.size()),
                options.output_dir.c_str(),
                map["png"].is_string() ? ", feasibility.png" : "");
  }
  return kExitOk;
}

}  // namespace

int RunMerge(const RunOptions& options) {
  std::string error;
  if (options.output_dir.empty()) {
    return Fail(kExitBadInput, "--output_dir is required with --merge");
  }
  std::vector<std::string> dirs;
  Shards shards;
  if (!MergeFolders(options.merge, &dirs, &error) ||
      !ReadShards(options.merge, dirs, &shards, &error)) {
    return Fail(kExitBadInput, error);
  }
  const Json& description = shards.first["description"];
  SweepSpec spec;
  if (!ParseSweep(description["sweep_text"].get<std::string>(),
                  shards.first["sweep_file"].get<std::string>(), &spec,
                  &error)) {
    return Fail(kExitBadInput, error);
  }
  CasesTable merged;
  if (!MergeCases(shards, MakeSweepCases(spec), &merged, &error)) {
    return Fail(kExitBadInput, error);
  }
  return WriteMerged(options, dirs, shards, spec, merged);
}

}  // namespace ifd
