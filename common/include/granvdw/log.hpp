#pragma once
// Minimal stderr logging; quiet() silences info(), never warnings or errors.
#include <string>

namespace granvdw::log {

void set_quiet(bool quiet);
bool quiet();
void info(const std::string& msg);
void warn(const std::string& msg);

}  // namespace granvdw::log
