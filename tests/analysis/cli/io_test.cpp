#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "granvdw/error.hpp"
#include "io/extended_xyz.hpp"
#include "io/json_writer.hpp"
#include "io/table.hpp"
#include "io/text_writer.hpp"

namespace granvdw::io {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          (name + "." + std::to_string(::testing::UnitTest::GetInstance()->random_seed())))
      .string();
}

TEST(Json, NestsAndWritesNonFiniteAsNull) {
  JsonWriter j;
  j.begin_object();
  j.key("name");
  j.value(std::string_view("a \"b\"\n"));
  j.key("n");
  j.value(std::int64_t{3});
  j.key("x");
  j.begin_array(true);
  j.value(0.1);
  j.value(std::numeric_limits<double>::quiet_NaN());
  j.end_array();
  j.key("empty");
  j.begin_object();
  j.end_object();
  j.key("ok");
  j.value(true);
  j.end_object();
  EXPECT_EQ(j.str(),
            "{\n  \"name\": \"a \\\"b\\\"\\n\",\n  \"n\": 3,\n  \"x\": [0.1, null],\n  \"empty\": {},\n"
            "  \"ok\": true\n}");
}

TEST(Json, RejectsMisuse) {
  JsonWriter j;
  j.begin_object();
  EXPECT_THROW(j.value(1.0), Error);  // no key
  EXPECT_THROW(j.str(), Error);       // unclosed
  EXPECT_THROW(j.end_array(), Error);
}

// Shortest round-trip text: every double reads back exactly.
TEST(Csv, TablesRoundTripExactly) {
  Table a, b;
  a.add("step", "1", "", true).values = {0, 5000};
  b.add("v", "m3", "").values = {1.0 / 3, 8.273758947420406e-13};
  b.add("p", "1", "").values = {std::nan(""), -0.0};
  const std::string path = temp_path("granvdw_table.csv");
  write_csv(path, {&a, &b});
  // A missing value is an empty field, as in every CSV of the project.
  EXPECT_EQ(slurp(path), "step,v,p\n0,0.3333333333333333,\n5000,8.273758947420406e-13,-0\n");
  EXPECT_EQ(std::stod("0.3333333333333333"), 1.0 / 3);
  std::filesystem::remove(path);
}

TEST(Csv, RowsMustMatchTheHeader) {
  const std::string path = temp_path("granvdw_rows.csv");
  TextWriter w(path, ',');
  w.set_columns(2);
  w.integer(1);
  EXPECT_THROW(w.end_row(), Error);
  std::filesystem::remove(path);
  EXPECT_THROW(TextWriter("/nonexistent/dir/x.csv", ','), Error);
}

TEST(ExtendedXyz, CommentNamesBoxAndColumns) {
  const Box box{2e-4, 1e-4, -1e-5, 1.29e-3};
  EXPECT_EQ(extended_xyz_comment(box, {{"species", 'S'}, {"pos", 'R', 3}, {"Z", 'I'}}, {{"step", "5000"}}),
            "Lattice=\"2e-04 0 0 0 1e-04 0 0 0 0.0013\" Origin=\"0 0 -1e-05\" "
            "Properties=species:S:1:pos:R:3:Z:I:1 pbc=\"T T F\" step=5000");
}

}  // namespace
}  // namespace granvdw::io
