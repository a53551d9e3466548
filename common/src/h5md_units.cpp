#include "granvdw/h5md_units.hpp"

#include <cctype>
#include <cstdlib>
#include <map>

#include "granvdw/error.hpp"

namespace granvdw {
namespace {

struct Symbol {
  double factor;
  int length, time;
};

// Both micro signs (U+00B5, U+03BC) and both angstrom signs (U+00C5,
// U+212B) occur in files; "A" is the angstrom of MD programs, not the ampere.
const std::map<std::string, Symbol>& symbols() {
  static const std::map<std::string, Symbol> table = {
      {"m", {1, 1, 0}},          {"meter", {1, 1, 0}},       {"metre", {1, 1, 0}},
      {"cm", {1e-2, 1, 0}},      {"mm", {1e-3, 1, 0}},       {"um", {1e-6, 1, 0}},
      {"\u00b5m", {1e-6, 1, 0}}, {"\u03bcm", {1e-6, 1, 0}},  {"micrometer", {1e-6, 1, 0}},
      {"micrometre", {1e-6, 1, 0}}, {"micron", {1e-6, 1, 0}}, {"nm", {1e-9, 1, 0}},
      {"nanometer", {1e-9, 1, 0}}, {"nanometre", {1e-9, 1, 0}}, {"angstrom", {1e-10, 1, 0}},
      {"Angstrom", {1e-10, 1, 0}}, {"\u00c5", {1e-10, 1, 0}}, {"\u212b", {1e-10, 1, 0}},
      {"A", {1e-10, 1, 0}},
      {"s", {1, 0, 1}},          {"ms", {1e-3, 0, 1}},       {"us", {1e-6, 0, 1}},
      {"\u00b5s", {1e-6, 0, 1}}, {"\u03bcs", {1e-6, 0, 1}},  {"ns", {1e-9, 0, 1}},
      {"ps", {1e-12, 0, 1}},     {"fs", {1e-15, 0, 1}},
  };
  return table;
}

bool exponent_char(char c) { return c == '^' || c == '-' || c == '+' || std::isdigit(static_cast<unsigned char>(c)); }

}  // namespace

const char* const kLengthUnits = "m, cm, mm, um (\u00b5m), nm, Angstrom (\u00c5, A)";
const char* const kTimeUnits = "s, ms, us (\u00b5s), ns, ps, fs";
const char* const kVelocityUnits =
    "a length over a time, e.g. m s-1, m/s, mm s-1, um s-1, nm ps-1, Angstrom fs-1 (lengths m, cm, mm, um, nm, "
    "Angstrom; times s, ms, us, ns, ps, fs)";

Unit parse_unit(const std::string& text, const std::string& what) {
  const auto bad = [&](const std::string& why) -> Unit {
    fail(what, "unit '" + text + "' is not supported (" + why + ")");
  };
  Unit u;
  const std::size_t first = text.find_first_not_of(' ');
  if (first == std::string::npos || text.substr(first, text.find_last_not_of(' ') + 1 - first) == "1") return u;
  std::size_t i = first;
  int sign = 1;  // -1 after the '/'
  bool any = false, below = false;  // a symbol at all; one after the '/'
  while (i < text.size()) {
    const char c = text[i];
    if (c == ' ' || c == '*' || c == '.') {
      ++i;
      continue;
    }
    if (c == '/') {
      if (sign < 0 || !any) return bad("one '/' between symbols");
      sign = -1;
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && !exponent_char(text[j]) && text[j] != ' ' && text[j] != '/' && text[j] != '*' &&
           text[j] != '.')
      ++j;
    const std::string name = text.substr(i, j - i);
    if (name.empty()) return bad("a number without a symbol");
    const auto it = symbols().find(name);
    if (it == symbols().end()) return bad("unknown symbol '" + name + "'");
    int power = 1;
    if (j < text.size() && exponent_char(text[j])) {
      const std::size_t k = j + (text[j] == '^' ? 1 : 0);
      const char* begin = text.c_str() + k;
      char* end = nullptr;
      const long p = std::strtol(begin, &end, 10);
      if (end == begin || p == 0 || p < -9 || p > 9) return bad("bad exponent");
      power = static_cast<int>(p);
      j = static_cast<std::size_t>(end - text.c_str());
    }
    power *= sign;
    for (int k = 0; k < std::abs(power); ++k)
      u.factor = power > 0 ? u.factor * it->second.factor : u.factor / it->second.factor;
    u.length += it->second.length * power;
    u.time += it->second.time * power;
    any = true;
    below = sign < 0;
    i = j;
  }
  if (sign < 0 && !below) return bad("nothing after '/'");
  return u;
}

double unit_factor(const std::string& unit, int length, int time, const std::string& where,
                   const std::string& object) {
  const char* accepted = length == 1 && time == 0    ? kLengthUnits
                         : length == 1 && time == -1 ? kVelocityUnits
                                                     : kTimeUnits;
  Unit u;
  bool known = true;
  try {
    u = parse_unit(unit, where);
  } catch (const Error&) {
    known = false;
  }
  if (!known || u.length != length || u.time != time)
    fail(where, "unit '" + unit + "'" + (object.empty() ? "" : " of " + object) + " is not supported; use one of " +
                    accepted);
  return u.factor;
}

double unit_scale(const std::string& unit, const std::string& where) { return unit_factor(unit, 1, 0, where, ""); }

}  // namespace granvdw
