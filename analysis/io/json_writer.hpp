#pragma once
// A small streaming JSON emitter for the --json summary: nested objects and
// arrays, two-space indentation, non-finite numbers as null (JSON has no NaN).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace granvdw::io {

class JsonWriter {
 public:
  void begin_object();
  void end_object();
  // A compact array keeps its (scalar) elements on one line.
  void begin_array(bool compact = false);
  void end_array();
  void key(std::string_view name);  // inside an object, before each value

  void value(double v);
  void value(std::int64_t v);
  void value(std::string_view v);
  void value(bool v);
  void null();

  // The document; every object and array must be closed.
  const std::string& str() const;

 private:
  void before_value();
  void quote(std::string_view v);
  void open(char bracket, bool compact);
  void close(char bracket);
  void newline();

  std::string out_;
  struct Level {
    char bracket;
    bool compact;
    bool empty = true;
  };
  std::vector<Level> stack_;
  bool after_key_ = false;
};

}  // namespace granvdw::io
