// Tests of the aircraft data file loader (src/model/aircraft.h) on the A-4D
// file and on malformed variants of its text.
#include "ifd/model/aircraft.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "ifd/core/atmosphere.h"

namespace ifd {
namespace aircraft_test {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string kA4dPath =
    std::string(IFD_SOURCE_DIR) + "/data/aircraft/a4d.yaml";

std::string ReadText(const std::string& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// The text of the A-4D file.
const std::string& A4dText() {
  static const std::string* text = new std::string(ReadText(kA4dPath));
  return *text;
}

// The A-4D text with the (unique) line holding `key:` replaced by
// `replacement` (removed if empty). Fails the test if the key is not found
// exactly once.
std::string WithLine(const std::string& key, const std::string& replacement) {
  const std::regex line("(^|\n)( *)" + key + ":[^\n]*");
  const std::string& text = A4dText();
  const auto begin = std::sregex_iterator(text.begin(), text.end(), line);
  EXPECT_EQ(std::distance(begin, std::sregex_iterator()), 1) << key;
  if (begin == std::sregex_iterator()) return text;
  const std::smatch& match = *begin;
  std::string result = text.substr(0, match.position(0));
  result += match[1].str();
  if (!replacement.empty()) result += match[2].str() + replacement;
  result += text.substr(match.position(0) + match.length(0));
  return result;
}

// Sets the value of `key` (its line keeps its indentation).
std::string WithValue(const std::string& key, const std::string& value) {
  return WithLine(key, key + ": " + value);
}

std::string WithoutKey(const std::string& key) { return WithLine(key, ""); }

// Parses `text`; expects failure and returns the message.
std::string ParseError(const std::string& text) {
  AircraftData aircraft;
  std::string error;
  EXPECT_FALSE(ParseAircraft(text, "test.yaml", &aircraft, &error));
  EXPECT_FALSE(error.empty());
  return error;
}

// Every number of the file, with its full key path and documented value
// (docs/aircraft.md).
struct Leaf {
  const char* section;  // "" for the top level
  const char* key;
  double value;
};

constexpr Leaf kLeaves[] = {
    {"", "mass_kg", 7973.26},
    {"inertia_kg_m2", "Ixx", 10968.57},
    {"inertia_kg_m2", "Iyy", 35115.68},
    {"inertia_kg_m2", "Izz", 39589.88},
    {"inertia_kg_m2", "Ixz", 1762.56},
    {"geometry", "wing_area_m2", 24.15479},
    {"geometry", "span_m", 8.382},
    {"geometry", "chord_m", 3.29184},
    {"thrust", "max_thrust_N", 34251.3},
    {"flight_condition", "altitude_m", 4572.0},
    {"flight_condition", "airspeed_m_s", 193.2432},
    {"flight_condition", "density_kg_m3", 0.770816},
    {"coefficients", "CL0", 0.008},
    {"coefficients", "CLa", 3.50},
    {"coefficients", "CLde", 0.377},
    {"coefficients", "CD0", 0.0185},
    {"coefficients", "K", 0.150},
    {"coefficients", "CYb", -0.984},
    {"coefficients", "CYda", -0.023},
    {"coefficients", "CYdr", 0.174},
    {"coefficients", "Clb", -0.147},
    {"coefficients", "Clp", -0.271},
    {"coefficients", "Clr", 0.149},
    {"coefficients", "Clda", 0.0795},
    {"coefficients", "Cldr", 0.0392},
    {"coefficients", "Cm0", 0.014},
    {"coefficients", "Cma", -0.399},
    {"coefficients", "Cmq", -3.71},
    {"coefficients", "Cmad", -1.10},
    {"coefficients", "Cmde", -0.534},
    {"coefficients", "Cnb", 0.253},
    {"coefficients", "Cnp", 0.028},
    {"coefficients", "Cnr", -0.348},
    {"coefficients", "Cnda", 0.0107},
    {"coefficients", "Cndr", -0.11},
};

std::string FullKey(const Leaf& leaf) {
  return std::string(leaf.section).empty()
             ? std::string(leaf.key)
             : std::string(leaf.section) + "." + leaf.key;
}

TEST(AircraftTest, LoadsTheA4dFileWithTheDocumentedValues) {
  AircraftData a;
  std::string error;
  ASSERT_TRUE(LoadAircraft(kA4dPath, &a, &error)) << error;
  EXPECT_EQ(a.name, "A-4D");
  EXPECT_DOUBLE_EQ(a.mass, 7973.26);
  Eigen::Matrix3d inertia;
  inertia << 10968.57, 0.0, -1762.56,  //
      0.0, 35115.68, 0.0,              //
      -1762.56, 0.0, 39589.88;
  EXPECT_EQ(a.inertia, inertia);
  EXPECT_DOUBLE_EQ(a.wing_area, 24.15479);
  EXPECT_DOUBLE_EQ(a.span, 8.382);
  EXPECT_DOUBLE_EQ(a.chord, 3.29184);
  EXPECT_DOUBLE_EQ(a.max_thrust, 34251.3);
  EXPECT_DOUBLE_EQ(a.altitude, 4572.0);
  EXPECT_DOUBLE_EQ(a.airspeed, 193.2432);
  EXPECT_DOUBLE_EQ(a.density, 0.770816);
  const LinearAeroCoefficients& c = a.coefficients;
  EXPECT_DOUBLE_EQ(c.CL0, 0.008);
  EXPECT_DOUBLE_EQ(c.CLa, 3.50);
  EXPECT_DOUBLE_EQ(c.CLde, 0.377);
  EXPECT_DOUBLE_EQ(c.CD0, 0.0185);
  EXPECT_DOUBLE_EQ(c.K, 0.150);
  EXPECT_DOUBLE_EQ(c.CYb, -0.984);
  EXPECT_DOUBLE_EQ(c.CYda, -0.023);
  EXPECT_DOUBLE_EQ(c.CYdr, 0.174);
  EXPECT_DOUBLE_EQ(c.Clb, -0.147);
  EXPECT_DOUBLE_EQ(c.Clp, -0.271);
  EXPECT_DOUBLE_EQ(c.Clr, 0.149);
  EXPECT_DOUBLE_EQ(c.Clda, 0.0795);
  EXPECT_DOUBLE_EQ(c.Cldr, 0.0392);
  EXPECT_DOUBLE_EQ(c.Cm0, 0.014);
  EXPECT_DOUBLE_EQ(c.Cma, -0.399);
  EXPECT_DOUBLE_EQ(c.Cmq, -3.71);
  EXPECT_DOUBLE_EQ(c.Cmad, -1.10);
  EXPECT_DOUBLE_EQ(c.Cmde, -0.534);
  EXPECT_DOUBLE_EQ(c.Cnb, 0.253);
  EXPECT_DOUBLE_EQ(c.Cnp, 0.028);
  EXPECT_DOUBLE_EQ(c.Cnr, -0.348);
  EXPECT_DOUBLE_EQ(c.Cnda, 0.0107);
  EXPECT_DOUBLE_EQ(c.Cndr, -0.11);  // our corrected estimate, not -0.0105
}

TEST(AircraftTest, LoadAndParseAgree) {
  AircraftData loaded, parsed;
  std::string error;
  ASSERT_TRUE(LoadAircraft(kA4dPath, &loaded, &error)) << error;
  ASSERT_TRUE(ParseAircraft(A4dText(), "a4d", &parsed, &error)) << error;
  EXPECT_EQ(loaded.name, parsed.name);
  EXPECT_EQ(loaded.mass, parsed.mass);
  EXPECT_EQ(loaded.inertia, parsed.inertia);
  EXPECT_EQ(loaded.coefficients.Cndr, parsed.coefficients.Cndr);
}

// The file's density is ISA at its altitude (docs/aircraft.md: held constant at
// the flight condition).
TEST(AircraftTest, DensityIsIsaAtTheFileAltitude) {
  AircraftData a;
  std::string error;
  ASSERT_TRUE(LoadAircraft(kA4dPath, &a, &error)) << error;
  AtmosphereState isa;
  ASSERT_TRUE(IsaAtmosphere(a.altitude, &isa));
  EXPECT_NEAR(isa.density / a.density, 1.0, 1e-4);
  // And the airspeed is M 0.60 there.
  EXPECT_NEAR(a.airspeed / isa.speed_of_sound, 0.60, 0.005);
}

TEST(AircraftTest, EveryKeyIsRequired) {
  for (const Leaf& leaf : kLeaves) {
    const std::string key = FullKey(leaf);
    SCOPED_TRACE(key);
    EXPECT_THAT(
        ParseError(WithoutKey(leaf.key)),
        AllOf(HasSubstr("test.yaml"), HasSubstr(key + ": missing key")));
  }
  EXPECT_THAT(ParseError(WithoutKey("name")), HasSubstr("name: missing key"));
}

TEST(AircraftTest, MissingSectionIsReported) {
  // Remove the geometry section header and its three lines.
  std::string text = WithoutKey("geometry");
  text = std::regex_replace(
      text, std::regex("\n  (wing_area_m2|span_m|chord_m):[^\n]*"), "");
  EXPECT_THAT(ParseError(text), HasSubstr("geometry: missing key"));
}

TEST(AircraftTest, EveryNumberMustBeFinite) {
  for (const Leaf& leaf : kLeaves) {
    const std::string key = FullKey(leaf);
    SCOPED_TRACE(key);
    for (const char* bad : {".nan", ".inf", "-.inf", "nan", "inf", "1e999"}) {
      SCOPED_TRACE(bad);
      const std::string error = ParseError(WithValue(leaf.key, bad));
      EXPECT_THAT(error, HasSubstr(key + ": "));
      EXPECT_THAT(error, HasSubstr(std::string("'") + bad + "'"));
      EXPECT_THAT(error, HasSubstr("a finite number is required"));
    }
  }
  EXPECT_THAT(ParseError(WithValue("Cmq", ".nan")),
              HasSubstr("coefficients.Cmq: non-finite value '.nan'"));
  EXPECT_THAT(ParseError(WithValue("Cmq", "nan")),
              HasSubstr("coefficients.Cmq: non-finite value 'nan'"));
  EXPECT_THAT(ParseError(WithValue("Cmq", "1e999")),
              HasSubstr("coefficients.Cmq: value '1e999' is out of the range"));
}

TEST(AircraftTest, NotANumber) {
  EXPECT_THAT(ParseError(WithValue("Cmq", "abc")),
              HasSubstr("coefficients.Cmq: value 'abc' is not a number"));
  EXPECT_THAT(ParseError(WithValue("Cmq", "1.2.3")),
              HasSubstr("coefficients.Cmq: value '1.2.3' is not a number"));
  EXPECT_THAT(ParseError(WithValue("Cmq", "0x10")),
              HasSubstr("coefficients.Cmq: value '0x10' is not a number"));
  EXPECT_THAT(ParseError(WithValue("Cmq", "+-1")),
              HasSubstr("coefficients.Cmq: value '+-1' is not a number"));
  EXPECT_THAT(ParseError(WithValue("Cmq", "\"-3.71\"")),
              HasSubstr("coefficients.Cmq: must be a plain number, got the "
                        "quoted string '-3.71'"));
  EXPECT_THAT(ParseError(WithValue("Cmq", "[1, 2]")),
              HasSubstr("coefficients.Cmq: must be a number, got a sequence"));
  EXPECT_THAT(ParseError(WithValue("Cmq", "")),
              HasSubstr("coefficients.Cmq: has no value"));
}

TEST(AircraftTest, AcceptsOtherSpellingsOfNumbers) {
  AircraftData a;
  std::string error;
  ASSERT_TRUE(ParseAircraft(WithValue("Cmq", "-371e-2"), "t", &a, &error))
      << error;
  EXPECT_DOUBLE_EQ(a.coefficients.Cmq, -3.71);
  ASSERT_TRUE(ParseAircraft(WithValue("CL0", "+.008"), "t", &a, &error))
      << error;
  EXPECT_DOUBLE_EQ(a.coefficients.CL0, 0.008);
  ASSERT_TRUE(ParseAircraft(WithValue("Cmq", "!!float -3.71"), "t", &a, &error))
      << error;
  EXPECT_DOUBLE_EQ(a.coefficients.Cmq, -3.71);
}

TEST(AircraftTest, UnknownKeysAtEveryLevel) {
  EXPECT_THAT(ParseError(WithLine("mass_kg", "mass_kg: 7973.26\ncolor: red")),
              AllOf(HasSubstr("test.yaml:"), HasSubstr("color: unknown key"),
                    HasSubstr("expected one of: name, mass_kg")));
  EXPECT_THAT(ParseError(WithLine("Ixz", "Ixz: 1762.56\n  Iyz: 0")),
              HasSubstr("inertia_kg_m2.Iyz: unknown key"));
  EXPECT_THAT(ParseError(WithLine("span_m", "span_m: 8.382\n  sweep_deg: 0")),
              HasSubstr("geometry.sweep_deg: unknown key"));
  EXPECT_THAT(ParseError(WithLine("max_thrust_N",
                                  "max_thrust_N: 1\n  min_thrust_N: 0")),
              HasSubstr("thrust.min_thrust_N: unknown key"));
  EXPECT_THAT(
      ParseError(WithLine("altitude_m", "altitude_m: 4572\n  mach: 0.6")),
      HasSubstr("flight_condition.mach: unknown key"));
  // A typo is both an unknown key and a missing one.
  const std::string typo = ParseError(WithLine("Cmq", "Cmqq: -3.71"));
  EXPECT_THAT(typo, HasSubstr("coefficients.Cmqq: unknown key"));
  EXPECT_THAT(typo, HasSubstr("coefficients.Cmq: missing key"));
}

TEST(AircraftTest, KeyMustBeAName) {
  EXPECT_THAT(
      ParseError(WithLine("span_m", "span_m: 8.382\n  [a, b]: 1")),
      HasSubstr("geometry: a key must be a plain name, got a sequence"));
}

TEST(AircraftTest, DuplicateKey) {
  EXPECT_THAT(ParseError(WithLine("Cmq", "Cmq: -3.71\n  Cmq: -3.0")),
              HasSubstr("coefficients.Cmq: duplicate key"));
}

TEST(AircraftTest, SectionMustBeAMapping) {
  const std::string text = std::regex_replace(
      A4dText(), std::regex("\nthrust:\n  max_thrust_N:"), "\nthrust:");
  ASSERT_NE(text, A4dText());
  EXPECT_THAT(ParseError(text),
              HasSubstr("thrust: the value must be a mapping of keys, got a "
                        "scalar"));
  EXPECT_THAT(ParseError(WithValue("Cmq", "{a: 1}")),
              HasSubstr("coefficients.Cmq: must be a number, got a mapping"));
}

TEST(AircraftTest, NonPositiveQuantities) {
  struct Case {
    const char* key;
    const char* full_key;
    const char* value;
    const char* problem;
  };
  const Case kCases[] = {
      {"mass_kg", "mass_kg", "-1", "must be >= 0.001, got -1"},
      {"mass_kg", "mass_kg", "0", "must be >= 0.001, got 0"},
      {"wing_area_m2", "geometry.wing_area_m2", "0", "must be >= 1e-06, got 0"},
      {"span_m", "geometry.span_m", "-8.382", "must be >= 0.001, got -8.382"},
      {"chord_m", "geometry.chord_m", "0", "must be >= 0.001, got 0"},
      {"airspeed_m_s", "flight_condition.airspeed_m_s", "0",
       "must be >= 0.01, got 0"},
      {"density_kg_m3", "flight_condition.density_kg_m3", "0",
       "must be >= 1e-06, got 0"},
      {"density_kg_m3", "flight_condition.density_kg_m3", "-0.77",
       "must be >= 1e-06, got -0.77"},
      {"max_thrust_N", "thrust.max_thrust_N", "-1", "must be >= 0, got -1"},
      // Positive but too small or too large for the computation to mean
      // anything (the residual scales under- or overflow).
      {"mass_kg", "mass_kg", "1e-200", "must be >= 0.001, got 1e-200"},
      {"chord_m", "geometry.chord_m", "1e-200", "must be >= 0.001, got 1e-200"},
      {"airspeed_m_s", "flight_condition.airspeed_m_s", "1e-300",
       "must be >= 0.01, got 1e-300"},
      {"mass_kg", "mass_kg", "1e30", "must be <= 1000000000, got 1e+30"},
      {"max_thrust_N", "thrust.max_thrust_N", "1e300",
       "must be <= 1e+12, got 1e+300"},
  };
  for (const Case& c : kCases) {
    SCOPED_TRACE(std::string(c.full_key) + " = " + c.value);
    EXPECT_THAT(ParseError(WithValue(c.key, c.value)),
                HasSubstr(std::string(c.full_key) + ": " + c.problem));
  }
  // Zero thrust (a glider) is allowed.
  AircraftData a;
  std::string error;
  EXPECT_TRUE(ParseAircraft(WithValue("max_thrust_N", "0"), "t", &a, &error))
      << error;
}

TEST(AircraftTest, InertiaMustBePositiveDefinite) {
  // sqrt(Ixx Izz) = 20838.6 kg m^2.
  const std::string large_ixz = ParseError(WithValue("Ixz", "25000"));
  EXPECT_THAT(large_ixz, HasSubstr("inertia_kg_m2: the inertia matrix"));
  EXPECT_THAT(large_ixz, HasSubstr("is not positive definite"));
  EXPECT_THAT(ParseError(WithValue("Iyy", "0")),
              HasSubstr("inertia_kg_m2: the inertia matrix J_bar"));
  EXPECT_THAT(ParseError(WithValue("Ixx", "-10968.57")),
              HasSubstr("is not positive definite"));
  // Just below the limit is accepted.
  AircraftData a;
  std::string error;
  EXPECT_TRUE(ParseAircraft(WithValue("Ixz", "20838"), "t", &a, &error))
      << error;
}

TEST(AircraftTest, AltitudeMustBeInTheIsaTroposphere) {
  for (const char* bad : {"-10", "11000.5", "15000"}) {
    SCOPED_TRACE(bad);
    EXPECT_THAT(ParseError(WithValue("altitude_m", bad)),
                AllOf(HasSubstr("flight_condition.altitude_m: must be within "
                                "0..11000 m"),
                      HasSubstr(std::string("got ") + bad)));
  }
  AircraftData a;
  std::string error;
  EXPECT_TRUE(ParseAircraft(WithValue("altitude_m", "0"), "t", &a, &error));
  EXPECT_TRUE(ParseAircraft(WithValue("altitude_m", "11000"), "t", &a, &error));
}

TEST(AircraftTest, MessagesGiveTheLine) {
  // Cmq is on line `line` of the file (1-based).
  const std::string& text = A4dText();
  const size_t position = text.find("\n  Cmq:");
  ASSERT_NE(position, std::string::npos);
  const int line = 2 + std::count(text.begin(), text.begin() + position, '\n');
  EXPECT_THAT(
      ParseError(WithValue("Cmq", ".nan")),
      HasSubstr("test.yaml:" + std::to_string(line) + ": coefficients.Cmq: "));
}

TEST(AircraftTest, ReportsEveryProblemAtOnce) {
  std::string text = WithValue("mass_kg", "-1");
  text = std::regex_replace(text, std::regex("\n  Cmq:[^\n]*"), "");
  text = std::regex_replace(text, std::regex("density_kg_m3: [^\n]*"),
                            "density_kg_m3: .nan");
  const std::string error = ParseError(text);
  EXPECT_THAT(error, HasSubstr("mass_kg: must be >= 0.001"));
  EXPECT_THAT(error, HasSubstr("coefficients.Cmq: missing key"));
  EXPECT_THAT(error, HasSubstr("flight_condition.density_kg_m3: non-finite"));
  EXPECT_EQ(std::count(error.begin(), error.end(), '\n'), 2) << error;
}

TEST(AircraftTest, YamlSyntaxError) {
  const std::string error = ParseError(WithLine("CL0", "CL0: [0.008, 1"));
  EXPECT_THAT(error, HasSubstr("test.yaml:"));
  EXPECT_THAT(error, HasSubstr("YAML syntax error"));
  // An unbalanced flow sequence is reported where the parser stops; a
  // badly indented key on its own line is reported on that line.
  const std::string& text = A4dText();
  const size_t position = text.find("\n  CLa:");
  ASSERT_NE(position, std::string::npos);
  const int line = 2 + std::count(text.begin(), text.begin() + position, '\n');
  EXPECT_THAT(ParseError(WithLine("CLa", " CLa: 3.50")),
              AllOf(HasSubstr("test.yaml:" + std::to_string(line) + ":"),
                    HasSubstr("YAML syntax error")));
}

TEST(AircraftTest, EmptyOrNonMappingDocument) {
  EXPECT_THAT(ParseError(""),
              HasSubstr("test.yaml: the document must be a mapping of keys, "
                        "got nothing"));
  EXPECT_THAT(ParseError("- 1\n- 2\n"),
              HasSubstr("the document must be a mapping of keys, got a "
                        "sequence"));
  EXPECT_THAT(ParseError("just text"),
              HasSubstr("must be a mapping of keys, got a scalar"));
}

TEST(AircraftTest, EmptyName) {
  EXPECT_THAT(ParseError(WithValue("name", "\"\"")),
              HasSubstr("name: must be a non-empty string"));
}

TEST(AircraftTest, MissingFile) {
  AircraftData a;
  std::string error;
  const std::string path =
      std::string(IFD_SOURCE_DIR) + "/data/aircraft/none.yaml";
  EXPECT_FALSE(LoadAircraft(path, &a, &error));
  EXPECT_THAT(error, AllOf(HasSubstr(path), HasSubstr("no such file")));
  EXPECT_FALSE(LoadAircraft(std::string(IFD_SOURCE_DIR) + "/data", &a, &error));
  EXPECT_THAT(error, HasSubstr("not a regular file"));
}

TEST(AircraftTest, FailureLeavesTheOutputUntouched) {
  AircraftData a;
  a.name = "untouched";
  a.mass = 1.0;
  std::string error;
  EXPECT_FALSE(ParseAircraft(WithValue("Cmq", ".nan"), "t", &a, &error));
  EXPECT_EQ(a.name, "untouched");
  EXPECT_EQ(a.mass, 1.0);
  EXPECT_EQ(a.coefficients.Cmq, 0.0);
}

}  // namespace
}  // namespace aircraft_test
}  // namespace ifd
