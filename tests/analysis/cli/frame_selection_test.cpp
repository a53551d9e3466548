#include "frame_selection.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <string>
#include <vector>

#include "granvdw/error.hpp"

namespace granvdw {
namespace {

using Frames = std::vector<std::size_t>;

// Expected values are Python's: list(range(n))[spec].
TEST(FrameSelection, IndicesCountFromEitherEnd) {
  EXPECT_EQ(select_frames("5", 10), Frames{5});
  EXPECT_EQ(select_frames("0", 10), Frames{0});
  EXPECT_EQ(select_frames("-1", 10), Frames{9});
  EXPECT_EQ(select_frames("-10", 10), Frames{0});
  EXPECT_EQ(select_frames("+3", 10), Frames{3});
}

TEST(FrameSelection, SlicesFollowPython) {
  EXPECT_EQ(select_frames("-3:", 10), (Frames{7, 8, 9}));
  EXPECT_EQ(select_frames("-20:", 10), (Frames{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));  // clamped
  EXPECT_EQ(select_frames(":", 4), (Frames{0, 1, 2, 3}));
  EXPECT_EQ(select_frames("::", 3), (Frames{0, 1, 2}));
  EXPECT_EQ(select_frames("0:100:10", 35), (Frames{0, 10, 20, 30}));
  EXPECT_EQ(select_frames("2:5", 10), (Frames{2, 3, 4}));
  EXPECT_EQ(select_frames(":-7", 10), (Frames{0, 1, 2}));
  EXPECT_EQ(select_frames("1::3", 10), (Frames{1, 4, 7}));
  EXPECT_EQ(select_frames("::-1", 4), (Frames{3, 2, 1, 0}));
  EXPECT_EQ(select_frames("8:2:-3", 10), (Frames{8, 5}));
  EXPECT_EQ(select_frames("-1:-4:-1", 10), (Frames{9, 8, 7}));
  EXPECT_EQ(select_frames("100::-4", 10), (Frames{9, 5, 1}));
  EXPECT_EQ(select_frames(" -2 : ", 10), (Frames{8, 9}));
}

void expect_error(const std::string& spec, std::size_t n, const std::string& part) {
  try {
    select_frames(spec, n);
    ADD_FAILURE() << spec << " was accepted";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--frames " + spec), std::string::npos) << what;
    EXPECT_NE(what.find(part), std::string::npos) << what;
  }
}

TEST(FrameSelection, RejectsEmptyMissingAndMalformed) {
  expect_error("10", 10, "does not exist");
  expect_error("-11", 10, "does not exist");
  expect_error("10:", 10, "selects no frames");
  expect_error("5:2", 10, "selects no frames");
  expect_error("-1", 0, "does not exist");
  expect_error(":", 0, "selects no frames");
  expect_error("::0", 10, "step must not be zero");
  expect_error("a:", 10, "not an integer");
  expect_error("1.5", 10, "not an integer");
  expect_error("1:2:3:4", 10, "at most three parts");
  expect_error("", 10, "empty");
}

}  // namespace
}  // namespace granvdw
