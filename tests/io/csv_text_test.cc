// The CSV readers from text (ParseCsv, ParseControls, ParseInitialNode; the
// file readers are these plus reading the file) on malformed inputs
// accepted or mishandled: a byte-order mark, gaps and overlaps at large
// absolute times, a quaternion far from unit norm, out-of-range states, a
// folder given as a file.
#include <filesystem>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "ifd/core/notation.h"
#include "ifd/core/rigid_body.h"
#include "ifd/io/csv.h"
#include "ifd/report/trajectory_files.h"

namespace ifd {
namespace csv_text_test {
namespace {

using ::testing::HasSubstr;

const char kHeader[] = "element,t0,t1,aileron,elevator,rudder,throttle\n";

std::string ControlsError(const std::string& text) {
  std::vector<double> t;
  std::vector<Eigen::Vector4d> controls;
  std::string error;
  if (ParseControls(text, "c.csv", &t, &controls, &error)) return "";
  return error;
}

RigidBody Body() {
  RigidBody body;
  body.mass = 7973.26;
  body.inertia << 10968.57, 0, -1762.56, 0, 35115.68, 0, -1762.56, 0, 39589.88;
  return body;
}

std::string NodeError(const std::string& row) {
  NodeState node;
  double t0 = 0;
  std::string error;
  if (ParseInitialNode(std::string(kNodesHeader) + "\n" + row + "\n", "n.csv",
                       Body(), &node, &t0, &error)) {
    return "";
  }
  return error;
}

TEST(ParseCsvTest, ByteOrderMarkBeforeTheHeaderIsAccepted) {
  CsvTable table;
  std::string error;
  ASSERT_TRUE(ParseCsv("\xEF\xBB\xBFt0,t1\n0,1\n", "b.csv", &table, &error))
      << error;
  EXPECT_EQ(table.Column("t0"), 0);
  EXPECT_EQ(table.rows.size(), 1u);
}

TEST(ParseCsvTest, DuplicateColumnsAndEmbeddedNulAreRefused) {
  CsvTable table;
  std::string error;
  EXPECT_FALSE(ParseCsv("t0,t0\n0,1\n", "d.csv", &table, &error));
  EXPECT_THAT(error, HasSubstr("duplicate column 't0'"));
  EXPECT_FALSE(
      ParseCsv(std::string("a,b\n1,2\0x\n", 11), "nul.csv", &table, &error));
  EXPECT_THAT(error, HasSubstr("nul.csv:2: column b"));
}

TEST(ParseCsvTest, LongBadFieldIsQuotedBounded) {
  CsvTable table;
  std::string error;
  EXPECT_FALSE(ParseCsv("a\n" + std::string(100000, 'x') + "\n", "l.csv",
                        &table, &error));
  EXPECT_LT(error.size(), 200u) << error;
}

TEST(ParseControlsTest, ContiguityIsRelativeToTheElementLength) {
  // At t = 1e6 s a gap of half an element passed the old test, relative to
  // the time value (1e-9 (1 + |t|) = 1e-3 s).
  const std::string gap = std::string(kHeader) +
                          "1,1000000,1000000.01,0,0,0,0.3\n"
                          "2,1000000.0105,1000000.02,0,0,0,0.3\n";
  EXPECT_THAT(ControlsError(gap), HasSubstr("contiguous"));
  const std::string overlap = std::string(kHeader) +
                              "1,1000000,1000000.01,0,0,0,0.3\n"
                              "2,1000000.0095,1000000.02,0,0,0,0.3\n";
  EXPECT_THAT(ControlsError(overlap), HasSubstr("contiguous"));
  const std::string exact = std::string(kHeader) +
                            "1,1000000,1000000.01,0,0,0,0.3\n"
                            "2,1000000.01,1000000.02,0,0,0,0.3\n";
  EXPECT_EQ(ControlsError(exact), "");
}

TEST(ParseControlsTest, RangesOfTimesStepsAndControls) {
  EXPECT_THAT(ControlsError(std::string(kHeader) + "1,0,1e-300,0,0,0,0.3\n"),
              HasSubstr("element length"));
  EXPECT_THAT(ControlsError(std::string(kHeader) + "1,0,1e6,0,0,0,0.3\n"),
              HasSubstr("element length"));
  EXPECT_THAT(ControlsError(std::string(kHeader) + "1,1e300,2e300,0,0,0,0.3\n"),
              HasSubstr("times must lie within"));
  EXPECT_THAT(ControlsError(std::string(kHeader) + "1,0,1,1e200,0,0,0.3\n"),
              HasSubstr("a control is beyond"));
}

TEST(ParseInitialNodeTest, QuaternionMustHaveUnitNorm) {
  EXPECT_THAT(NodeError("1,0,0,0,0,1.2,0,0,0,0,0,0,190,0,10,0,0,0"),
              HasSubstr("not a unit quaternion"));
  EXPECT_THAT(NodeError("1,0,0,0,0,0.6,0,0,0,0,0,0,190,0,10,0,0,0"),
              HasSubstr("not a unit quaternion"));
  EXPECT_EQ(NodeError("1,0,0,0,0,1.0000000001,0,0,0,0,0,0,190,0,10,0,0,0"), "");
}

TEST(ParseInitialNodeTest, StateRanges) {
  EXPECT_THAT(NodeError("1,0,0,0,0,1,0,0,0,0,0,0,0,0,0,0,0,0"),
              HasSubstr("airspeed"));
  EXPECT_THAT(NodeError("1,0,0,0,0,1,0,0,0,0,0,0,1e300,0,0,0,0,0"),
              HasSubstr("airspeed"));
  EXPECT_THAT(NodeError("1,0,1e300,0,0,1,0,0,0,0,0,0,190,0,10,0,0,0"),
              HasSubstr("position"));
  EXPECT_THAT(NodeError("1,0,0,0,0,1,0,0,0,0,0,0,190,0,10,1e9,0,0"),
              HasSubstr("body rate"));
  EXPECT_THAT(NodeError("1,1e300,0,0,0,1,0,0,0,0,0,0,190,0,10,0,0,0"),
              HasSubstr("t = "));
}

TEST(ReadCsvTest, AFolderIsNotAFile) {
  CsvTable table;
  std::string error;
  const std::string dir = std::filesystem::temp_directory_path().string();
  EXPECT_FALSE(ReadCsv(dir, &table, &error));
  EXPECT_THAT(error, HasSubstr("not a regular file"));
}

}  // namespace
}  // namespace csv_text_test
}  // namespace ifd
