// The report's JSON (summary.json, src/report/report.h): strict JSON as
// other tools read it.
#include <limits>
#include <string>

#include "gtest/gtest.h"
#include "ifd/report/report.h"
#include "tests/testing/files.h"

namespace ifd {
namespace summary_json_test {
namespace {

using test::ValidJson;

// The report's JSON: non-finite numbers become null (strict JSON has no NaN),
// strings are escaped, the output parses back with the same values.
TEST(SummaryJsonTest, StrictJsonWithNullForNonFinite) {
  const Json summary = {
      {"problem", "direct"},
      {"n", 61},
      {"residual", 1.25e-13},
      {"not_finite", std::numeric_limits<double>::quiet_NaN()},
      {"quoted", "say \"hi\"\\ then\nnew line\x01"},
      {"history", Json::array({{{"it", 0}}, {{"it", 1}}})}};
  const std::string text = summary.dump(1);
  ASSERT_TRUE(ValidJson(text)) << text;
  const nlohmann::json back = nlohmann::json::parse(text);
  EXPECT_TRUE(back["not_finite"].is_null());
  EXPECT_EQ(back["residual"].get<double>(), 1.25e-13);
  EXPECT_EQ(back["quoted"].get<std::string>(),
            "say \"hi\"\\ then\nnew line\x01");
  EXPECT_EQ(back["history"][1]["it"].get<int>(), 1);
}

}  // namespace
}  // namespace summary_json_test
}  // namespace ifd
