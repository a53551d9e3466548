// Opening a trajectory that turns out bad must not leak its file: a Python
// session or a sweep opens thousands, and the fuzzer found the LAMMPS reader
// running out of descriptors (its constructor threw after gzopen).
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "granvdw/error.hpp"
#include "granvdw/trajectory_reader.hpp"

namespace granvdw {
namespace {

namespace fs = std::filesystem;

std::size_t open_descriptors() {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator("/proc/self/fd")) ++n;
  return n;
}

// Opens `path` many times; every open must fail with granvdw::Error and none
// may leave a descriptor behind.
void expect_no_leak(const std::string& path) {
  ReaderOptions options;
  options.diameter = 70e-6;
  const std::size_t before = open_descriptors();
  for (int k = 0; k < 50; ++k) EXPECT_THROW(open_trajectory(path, options), Error) << path;
  EXPECT_EQ(open_descriptors(), before) << path;
}

class ReaderFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("granvdw-reader-files-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name, const std::string& text) const {
    const auto p = (dir_ / name).string();
    std::ofstream(p) << text;
    return p;
  }
  fs::path dir_;
};

TEST_F(ReaderFiles, BadLammpsDumpsCloseTheirFile) {
  expect_no_leak(file("header-only.dump", "ITEM: TIMESTEP\n"));
  expect_no_leak(file("bad-step.dump", "ITEM: TIMESTEP\nten\nITEM: NUMBER OF ATOMS\n1\n"));
  expect_no_leak(file("cut.dump",
                      "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp ff\n0 10\n0 10\n0 10\n"
                      "ITEM: ATOMS id x y z\n1 1 1 1\n"));
}

TEST_F(ReaderFiles, BadH5mdFilesCloseTheirFile) {
  const auto path = (dir_ / "empty.h5").string();
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  H5Fclose(f);
  expect_no_leak(path);
  expect_no_leak(file("text.h5", "neither HDF5 nor a dump\n"));
}

}  // namespace
}  // namespace granvdw
