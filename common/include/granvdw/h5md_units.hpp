#pragma once
// H5MD unit strings ("nm", "m s-1", "nm/ps", "Å fs^-1", ...) as a factor to SI
// and the powers of length and time they carry, for the reader to convert
// what other programs write (H5MD 1.1, section "units").
#include <string>

namespace granvdw {

struct Unit {
  double factor = 1;  // value * factor is in m^length s^time
  int length = 0, time = 0;
  bool dimensionless() const { return length == 0 && time == 0 && factor == 1; }
};

// "" and "1" are dimensionless. Throws granvdw::Error naming `what` and the
// unit for a symbol it does not know.
Unit parse_unit(const std::string& text, const std::string& what);

// The units a quantity accepts, for error messages.
extern const char* const kLengthUnits;
extern const char* const kVelocityUnits;
extern const char* const kTimeUnits;

// Factor to SI of `unit` for a quantity of the given length and time powers
// (1, 0 a length; 1, -1 a velocity; 0, 1 a time): throws "WHERE: unit
// 'furlong' of OBJECT is not supported; use one of ..." otherwise.
double unit_factor(const std::string& unit, int length, int time, const std::string& where,
                   const std::string& object);

// Factor to metres of a length unit ("70um" for --diameter).
double unit_scale(const std::string& unit, const std::string& where);

}  // namespace granvdw
