#include <gtest/gtest.h>

#include <string>

#include "granvdw/error.hpp"
#include "granvdw/h5md_units.hpp"

namespace granvdw {
namespace {

double length(const std::string& u) { return unit_factor(u, 1, 0, "f.h5", "/x"); }
double velocity(const std::string& u) { return unit_factor(u, 1, -1, "f.h5", "/v"); }
double time(const std::string& u) { return unit_factor(u, 0, 1, "f.h5", "/t"); }

TEST(H5mdUnits, EveryLengthSpelling) {
  EXPECT_EQ(length("m"), 1);
  EXPECT_DOUBLE_EQ(length("cm"), 1e-2);
  EXPECT_DOUBLE_EQ(length("mm"), 1e-3);
  for (const char* u : {"um", "\u00b5m", "\u03bcm", "micrometer", "micron"}) EXPECT_DOUBLE_EQ(length(u), 1e-6) << u;
  EXPECT_DOUBLE_EQ(length("nm"), 1e-9);
  for (const char* u : {"angstrom", "Angstrom", "\u00c5", "\u212b", "A"}) EXPECT_DOUBLE_EQ(length(u), 1e-10) << u;
  EXPECT_DOUBLE_EQ(length(" nm "), 1e-9);
}

TEST(H5mdUnits, VelocitiesAreALengthOverATime) {
  EXPECT_EQ(velocity("m s-1"), 1);
  EXPECT_EQ(velocity("m/s"), 1);
  EXPECT_EQ(velocity("m s^-1"), 1);
  EXPECT_DOUBLE_EQ(velocity("mm s-1"), 1e-3);
  EXPECT_DOUBLE_EQ(velocity("nm ps-1"), 1e3);
  EXPECT_DOUBLE_EQ(velocity("nm/ps"), 1e3);
  EXPECT_DOUBLE_EQ(velocity("um ms-1"), 1e-3);
  EXPECT_DOUBLE_EQ(velocity("Angstrom fs-1"), 1e5);
  EXPECT_DOUBLE_EQ(velocity("\u00c5/fs"), 1e5);
  EXPECT_DOUBLE_EQ(velocity("nm ns-1"), 1);
  EXPECT_DOUBLE_EQ(velocity("um/us"), 1);
}

TEST(H5mdUnits, Times) {
  EXPECT_EQ(time("s"), 1);
  EXPECT_DOUBLE_EQ(time("ps"), 1e-12);
  EXPECT_DOUBLE_EQ(time("fs"), 1e-15);
  EXPECT_DOUBLE_EQ(time("\u00b5s"), 1e-6);
}

TEST(H5mdUnits, DimensionlessIsEmptyOrOne) {
  EXPECT_TRUE(parse_unit("", "f").dimensionless());
  EXPECT_TRUE(parse_unit("1", "f").dimensionless());
  EXPECT_FALSE(parse_unit("m", "f").dimensionless());
  EXPECT_FALSE(parse_unit("m m-1 A", "f").dimensionless());
}

TEST(H5mdUnits, OtherUnitsAreRefusedByName) {
  try {
    length("furlong");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), std::string("f.h5: unit 'furlong' of /x is not supported; use one of ") +
                                         kLengthUnits);
  }
  for (const char* u : {"m s-1", "s", "m2", "1", "", "kg", "m/", "/s", "m s-", "m s-1/s", "m^", "3 m"})
    EXPECT_THROW(length(u), Error) << u;
  for (const char* u : {"m", "m s-2", "m/s/s", "furlong/fortnight", "m s"}) EXPECT_THROW(velocity(u), Error) << u;
  for (const char* u : {"min", "m", "h"}) EXPECT_THROW(time(u), Error) << u;
  EXPECT_DOUBLE_EQ(unit_scale("um", "--diameter"), 1e-6);
  EXPECT_THROW(unit_scale("m/s", "--diameter"), Error);
}

}  // namespace
}  // namespace granvdw
