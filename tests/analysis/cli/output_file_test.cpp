#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "granvdw/error.hpp"
#include "granvdw/output_file.hpp"
#include "io/results_file.hpp"
#include "io/text_writer.hpp"

namespace granvdw::io {
namespace {

namespace fs = std::filesystem;

class OutputFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("granvdw-output-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::size_t files() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }
  static std::string slurp(const std::string& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static void put(const std::string& p, const std::string& text) { std::ofstream(p) << text; }
  fs::path dir_;
};

TEST_F(OutputFileTest, AnUnclosedWriterLeavesThePreviousOutput) {
  const std::string out = path("p.csv");
  put(out, "previous\n");
  {
    TextWriter w(out, ',');
    w.line("half of a new output");
    EXPECT_EQ(files(), 2u);  // the target and the temporary file beside it
  }
  EXPECT_EQ(slurp(out), "previous\n");
  EXPECT_EQ(files(), 1u);
}

TEST_F(OutputFileTest, CloseReplacesTheOutputWhole) {
  const std::string out = path("p.csv");
  put(out, "previous\n");
  TextWriter w(out, ',');
  w.line("new");
  EXPECT_EQ(slurp(out), "previous\n");
  w.close();
  EXPECT_EQ(slurp(out), "new\n");
  EXPECT_EQ(files(), 1u);
}

TEST_F(OutputFileTest, AnUnclosedResultsFileLeavesNothing) {
  const std::string out = path("o.h5");
  {
    ResultsFile r(out);
    r.write_scalar("x", 1.0, "1", "a number");
  }
  EXPECT_EQ(files(), 0u);
  ResultsFile r(out);
  r.write_scalar("x", 1.0, "1", "a number");
  r.close();
  EXPECT_TRUE(fs::exists(out));
  EXPECT_EQ(files(), 1u);
}

TEST_F(OutputFileTest, AnInputIsNeverAnOutput) {
  const std::string in = path("run.h5");
  put(in, "trajectory");
  protect_input(in);
  fs::create_symlink(in, path("link.h5"));
  for (const std::string& out : {in, path("link.h5"), (dir_ / "." / "run.h5").string()}) {
    try {
      TextWriter w(out, ',');
      FAIL() << out;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("is the input " + in), std::string::npos) << e.what();
    }
    EXPECT_THROW(ResultsFile{out}, Error);
  }
  EXPECT_EQ(slurp(in), "trajectory");
  EXPECT_EQ(files(), 2u);
}

TEST_F(OutputFileTest, ADeviceIsWrittenInPlace) {
  TextWriter w("/dev/null", ',');
  w.line("gone");
  w.close();
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  for (const auto& e : fs::directory_iterator("/dev"))
    EXPECT_EQ(e.path().filename().string().rfind(".null.tmp-", 0), std::string::npos) << e.path();
}

TEST_F(OutputFileTest, ALinkKeepsPointingAtTheNewOutput) {
  put(path("real.csv"), "old\n");
  fs::create_symlink(path("real.csv"), path("link.csv"));
  TextWriter w(path("link.csv"), ',');
  w.line("new");
  w.close();
  EXPECT_TRUE(fs::is_symlink(path("link.csv")));
  EXPECT_EQ(slurp(path("real.csv")), "new\n");
}

TEST_F(OutputFileTest, ReasonsNameTheCause) {
  try {
    ResultsFile r(path("missing/o.h5"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no directory"), std::string::npos) << e.what();
  }
  try {
    TextWriter w(dir_.string(), ',');
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace granvdw::io
