#include "io/json_writer.hpp"

#include <cmath>
#include <cstdio>

#include "granvdw/error.hpp"
#include "io/number_format.hpp"

namespace granvdw::io {

void JsonWriter::newline() {
  out_ += '\n';
  out_.append(2 * stack_.size(), ' ');
}

void JsonWriter::before_value() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (stack_.empty()) {
    if (!out_.empty()) fail("JSON", "a second top-level value");
    return;
  }
  if (stack_.back().bracket == '{') fail("JSON", "a value in an object needs a key");
  Level& level = stack_.back();
  if (!level.empty) out_ += level.compact ? ", " : ",";
  if (!level.compact) newline();
  level.empty = false;
}

void JsonWriter::key(std::string_view name) {
  if (stack_.empty() || stack_.back().bracket != '{' || after_key_) fail("JSON", "a key outside an object");
  if (!stack_.back().empty) out_ += ',';
  stack_.back().empty = false;
  newline();
  quote(name);
  out_ += ": ";
  after_key_ = true;
}

void JsonWriter::open(char bracket, bool compact) {
  before_value();
  if (!stack_.empty() && stack_.back().compact) fail("JSON", "a compact array holds scalars only");
  out_ += bracket;
  stack_.push_back({bracket, compact});
}

void JsonWriter::close(char bracket) {
  if (stack_.empty() || stack_.back().bracket != bracket || after_key_) fail("JSON", "unbalanced brackets");
  const Level level = stack_.back();
  stack_.pop_back();
  if (!level.empty && !level.compact) newline();
  out_ += bracket == '{' ? '}' : ']';
}

void JsonWriter::begin_object() { open('{', false); }
void JsonWriter::end_object() { close('{'); }
void JsonWriter::begin_array(bool compact) { open('[', compact); }
void JsonWriter::end_array() { close('['); }

void JsonWriter::value(double v) {
  if (!std::isfinite(v)) return null();
  before_value();
  append_real(out_, v);
}

void JsonWriter::value(std::int64_t v) {
  before_value();
  append_integer(out_, v);
}

void JsonWriter::value(bool v) {
  before_value();
  out_ += v ? "true" : "false";
}

void JsonWriter::null() {
  before_value();
  out_ += "null";
}

void JsonWriter::value(std::string_view v) {
  before_value();
  quote(v);
}

void JsonWriter::quote(std::string_view v) {
  out_ += '"';
  for (const char c : v) {
    switch (c) {
      case '"':
        out_ += "\\\"";
        break;
      case '\\':
        out_ += "\\\\";
        break;
      case '\n':
        out_ += "\\n";
        break;
      case '\t':
        out_ += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out_ += buf;
        } else {
          out_ += c;
        }
    }
  }
  out_ += '"';
}

const std::string& JsonWriter::str() const {
  if (!stack_.empty() || after_key_) fail("JSON", "unclosed object or array");
  return out_;
}

}  // namespace granvdw::io
