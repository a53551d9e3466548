#pragma once
// Minimal stderr logging; quiet() silences info(), never warnings or errors.
// A program that has no stderr to speak of (the Python module: a notebook
// shows only Python warnings) collects the warnings instead and re-issues
// them its own way.
#include <string>
#include <vector>

namespace granvdw::log {

void set_quiet(bool quiet);
bool quiet();
void info(const std::string& msg);
void warn(const std::string& msg);

// From now on warn() keeps its messages (thread-safe) instead of printing them.
void collect_warnings();
// The messages kept since the last call, oldest first.
std::vector<std::string> take_warnings();

}  // namespace granvdw::log
