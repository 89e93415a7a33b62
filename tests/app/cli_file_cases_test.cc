// The command-line robustness rows (tests/app/cli_robustness.h) of the files
// a run reads besides the aircraft: maneuver files (--maneuver_file) and
// recorded trajectories (--trajectory). Each bad file is refused (exit 2)
// with the file, line and key before any solve and without touching the
// output folder; the valid ones solve and write their run.
#include <map>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "tests/app/cli_robustness.h"

namespace ifd_cli_test {
namespace {

// A valid maneuver file (a wings-level 100 m climb, the loader tests'
// popup), and the rows of --maneuver_file: each edits it into one bad
// specification, which the loader refuses (exit 2) with the file, line and
// key before any solve and without touching the output folder.
const char kManeuver[] =
    "name: popup_cli\n"                                                   // 1
    "period_s: 20\n"                                                      // 2
    "elements: 31\n"                                                      // 3
    "speed_m_s: aircraft\n"                                               // 4
    "offset_m: [3864.864, 0, -100]\n"                                     // 5
    "motion:\n"                                                           // 6
    "  position:\n"                                                       // 7
    "    - line: {velocity_m_s: [193.2432, 0, 0]}\n"                      // 8
    "    - quintic: {axis: z, amplitude: -100, start_s: 2, end_s: 18}\n"  // 9
    "  roll_deg:\n"                                                       // 10
    "    - polynomial: {coefficients: [0]}\n"                             // 11
    "constraints:\n"                                                      // 12
    "  - type: path\n"                                                    // 13
    "  - type: roll_angle\n";                                             // 14

std::string EditedManeuver(const std::string& from, const std::string& to) {
  std::string text = kManeuver;
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

Case ManeuverFile(const std::string& name, const std::string& yaml,
                  const std::vector<std::string>& messages,
                  const std::vector<std::string>& extra = {},
                  std::map<std::string, std::string> files = {}) {
  std::vector<std::string> args = {"--maneuver_file={dir}/m.yaml", kFast,
                                   kNoValidate, kOut};
  args.insert(args.end(), extra.begin(), extra.end());
  files.emplace("m.yaml", yaml);  // unless the row makes it a folder
  return {name, args, 2, messages, files};
}

// Files that cannot be read or parsed, unknown keys and constraint types.
std::vector<Case> ManeuverFileReadCases() {
  return {
      ManeuverFile("mfile_missing", kManeuver,
                   {"{dir}/missing.yaml: cannot open the maneuver file"},
                   {"--maneuver_file={dir}/missing.yaml"}),
      ManeuverFile("mfile_folder", kManeuver,
                   {"{dir}/m.yaml: cannot open the maneuver file",
                    "not a "
                    "regular file"},
                   {"--maneuver_file={dir}/m.yaml"}, {{"m.yaml", "<dir>"}}),
      ManeuverFile("mfile_syntax", "name: [popup\n",
                   {"m.yaml:", "YAML syntax error"}),
      ManeuverFile(
          "mfile_unknown_key",
          EditedManeuver("elements: 31\n", "elements: 31\nperiod: 3\n"),
          {"m.yaml:4: period: unknown key (expected one of: name,"}),
      ManeuverFile("mfile_unknown_motion_key",
                   EditedManeuver("  roll_deg:", "  roll:"),
                   {"m.yaml:10: motion.roll: unknown key"}),
      ManeuverFile("mfile_unknown_constraint",
                   EditedManeuver("type: path", "type: trajectory"),
                   {"m.yaml:13: constraints[0].type: unknown constraint type "
                    "'trajectory' (known: roll_angle, wing_axis,",
                    "airspeed, flight_path_angle, sideslip, phase)"}),
      ManeuverFile("mfile_constraint_parameter",
                   EditedManeuver("  - type: path\n",
                                  "  - {type: path, speed_m_s: 190}\n"),
                   {"m.yaml:13: constraints[0].speed_m_s: is not a parameter "
                    "of path (it has none)"}),
  };
}

// Constraints that do not give one equation per control.
std::vector<Case> ManeuverFileEquationCases() {
  return {
      ManeuverFile("mfile_count_too_many",
                   EditedManeuver("  - type: roll_angle\n",
                                  "  - type: roll_angle\n"
                                  "  - type: element_velocity\n"),
                   {"m.yaml:12: constraints: the constraints give path 3 + "
                    "roll_angle 1 + element_velocity 3 = 7 equations per "
                    "element and node; a periodic problem needs 4, one per "
                    "control (aileron, elevator, rudder, throttle)"}),
      ManeuverFile("mfile_count_too_few",
                   EditedManeuver("  - type: path\n", ""),
                   {"the constraints give roll_angle 1 = 1 equations per "
                    "element and node; a periodic problem needs 4"}),
      ManeuverFile("mfile_phase_with_given_period",
                   EditedManeuver("  - type: roll_angle\n",
                                  "  - type: roll_angle\n  - type: phase\n"),
                   {"m.yaml:12: constraints: the constraints give phase 1 = 1 "
                    "equations in all besides those per element and node"}),
  };
}

// Laws that are not periodic or do not parse, tables that are bad or
// missing.
std::vector<Case> ManeuverFileLawCases() {
  return {
      ManeuverFile("mfile_roll_not_periodic",
                   EditedManeuver("coefficients: [0]}",
                                  "coefficients: [0]}\n"
                                  "    - ramp: {change: 90}"),
                   {"m.yaml:10: motion.roll_deg: changes by 90 deg over the "
                    "period, not a multiple of 360 deg"}),
      ManeuverFile("mfile_airspeed_not_periodic",
                   EditedManeuver("  - type: path\n",
                                  "  - type: path\n  - {type: airspeed, "
                                  "speed_m_s: [{ramp: {change: 10}}, "
                                  "{polynomial: {coefficients: [190]}}]}\n"),
                   {"m.yaml:14: constraints[1].speed_m_s: the airspeed law is "
                    "not periodic: 190 m/s at 0, 200 m/s at T = 20 s"}),
      ManeuverFile("mfile_expression_syntax",
                   EditedManeuver("- polynomial: {coefficients: [0]}",
                                  "- expression: {value: \"2*q\"}"),
                   {"m.yaml:11: motion.roll_deg[0].expression.value: position "
                    "3 of the expression '2*q': Unexpected token \"q\""}),
      ManeuverFile("mfile_table_times_not_increasing",
                   EditedManeuver("- polynomial: {coefficients: [0]}",
                                  "- table: {file: bank.csv}"),
                   {"m.yaml:11: motion.roll_deg[0].table.file: ",
                    "bank.csv:4: t: the times must increase, got 5 after 5"},
                   {}, {{"bank.csv", "t,value\n0,0\n5,30\n5,40\n20,0\n"}}),
      ManeuverFile("mfile_table_missing",
                   EditedManeuver("- polynomial: {coefficients: [0]}",
                                  "- table: {file: nope.csv}"),
                   {"m.yaml:11: motion.roll_deg[0].table.file: ", "nope.csv"}),
  };
}

// The grid of the file and of the flags; the baselines, which take no
// file; the unedited file, which solves.
std::vector<Case> ManeuverFileGridCases() {
  return {
      ManeuverFile("mfile_elements_even",
                   EditedManeuver("elements: 31", "elements: 30"),
                   {"m.yaml:3: elements: must be an odd whole number in [3, ",
                    "got 30"}),
      ManeuverFile("mfile_elements_flag_even", kManeuver, {"--elements=30"},
                   {"--elements=30"}),
      ManeuverFile("mfile_period_zero",
                   EditedManeuver("period_s: 20", "period_s: 0"),
                   {"m.yaml:2: period_s: must be >= 0.1"}),
      ManeuverFile("mfile_period_negative",
                   EditedManeuver("period_s: 20", "period_s: -20"),
                   {"m.yaml:2: period_s: must be >= 0.1"}),
      ManeuverFile("mfile_period_flag_negative", kManeuver, {"--period=-6"},
                   {"--period=-6"}),
      ManeuverFile("mfile_with_compare", kManeuver,
                   {"--maneuver_file", "marching baselines"}, {"--compare"}),
      // The unedited file solves and writes its run.
      {"mfile_valid",
       {"--maneuver_file={dir}/m.yaml", kFast, kNoValidate, "--quiet", kOut},
       0,
       {},
       {{"m.yaml", kManeuver}},
       {"out/summary.json", "out/path.csv", "out/nodes.csv"}},
  };
}

// The rows of --maneuver_file, every class above in order.
std::vector<Case> ManeuverFileCases() {
  return Concatenated({ManeuverFileReadCases(), ManeuverFileEquationCases(),
                       ManeuverFileLawCases(), ManeuverFileGridCases()});
}

// A recorded trajectory (--trajectory): level flight at 193.24 m/s, 8 rows
// over 7 s (7 elements by default).
std::string LevelRecord(int rows = 8) {
  std::string text = "t,x,y,z,roll\n";
  for (int i = 0; i < rows; ++i) {
    text +=
        std::to_string(i) + "," + std::to_string(193.24 * i) + ",0,-1000,0\n";
  }
  return text;
}

Case Record(const std::string& name, const std::string& csv,
            const std::vector<std::string>& messages,
            const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"--trajectory={dir}/r.csv", kFast,
                                   kNoValidate, kOut};
  args.insert(args.end(), extra.begin(), extra.end());
  return {name, args, 2, messages, {{"r.csv", csv}}};
}

std::vector<Case> RecordCases() {
  std::string backwards = LevelRecord();
  backwards.replace(backwards.find("\n3,"), 3, "\n1,");
  return {
      Record("traj_missing", LevelRecord(),
             {"{dir}/missing.csv: cannot read the trajectory file"},
             {"--trajectory={dir}/missing.csv"}),
      Record("traj_missing_column", "t,x,y,roll\n0,0,0,0\n1,1,0,0\n",
             {"r.csv: line 1: missing column(s) z"}),
      Record("traj_unknown_column", "t,x,y,z,roll,alpha\n0,0,0,0,0,0\n",
             {"r.csv: line 1: unknown column 'alpha'"}),
      Record("traj_times_not_increasing", backwards,
             {"r.csv: line 5: t = 1 s does not increase"}),
      Record("traj_too_few_rows", LevelRecord(),
             {"r.csv: 8 data rows are too few for a grid of 31 elements"},
             {"--elements=31"}),
      Record("traj_even_elements", LevelRecord(), {"--elements=6"},
             {"--elements=6"}),
      Record("traj_with_maneuver", LevelRecord(),
             {"--trajectory", "no --maneuver or --maneuver_file"},
             {"--maneuver=straight_roll"}),
      Record("traj_with_period", LevelRecord(), {"--period"}, {"--period=6"}),
      Record("traj_regularization_nominal", LevelRecord(),
             {"--regularization", "soft form only"},
             {"--form=nominal", "--regularization=1"}),
      Record("traj_regularization_negative", LevelRecord(),
             {"--regularization_rate=-1"}, {"--regularization_rate=-1"}),
      Record("traj_with_compare", LevelRecord(),
             {"--trajectory", "marching baselines"}, {"--compare"}),
      // The record solves (soft form) and writes its run.
      {"traj_valid",
       {"--trajectory={dir}/r.csv", kFast, kNoValidate, "--quiet", kOut},
       0,
       {},
       {{"r.csv", LevelRecord()}},
       {"out/summary.json", "out/outputs.csv", "out/path.csv"}},
  };
}

}  // namespace

INSTANTIATE_TEST_SUITE_P(ManeuverFile, CliRobustnessTest,
                         ::testing::ValuesIn(ManeuverFileCases()), CaseName);

INSTANTIATE_TEST_SUITE_P(Record, CliRobustnessTest,
                         ::testing::ValuesIn(RecordCases()), CaseName);

}  // namespace ifd_cli_test
