#pragma once
// A buffered text file of delimited rows: the base of the CSV tables and the
// extended XYZ export. Field counts are checked per row, so a writer cannot
// silently shift its columns.
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "granvdw/output_file.hpp"

namespace granvdw::io {

class TextWriter {
 public:
  // Writes to a temporary file beside `path` (see OutputFile); throws
  // granvdw::Error naming `path` on failure.
  TextWriter(const std::string& path, char separator);
  TextWriter(const TextWriter&) = delete;
  TextWriter& operator=(const TextWriter&) = delete;
  ~TextWriter();  // without close(): discards the output, `path` stays as it was

  const std::string& path() const { return path_; }
  // Every following row must have `n` fields; 0 lifts the check.
  void set_columns(std::size_t n) { columns_ = n; }

  void line(std::string_view text);  // a whole line as it is (header, XYZ comment)
  void real(double v);
  void integer(std::int64_t v);
  void number(double v, bool as_integer);  // integer(v) or real(v)
  void text(std::string_view v);
  void end_row();

  // Flushes, closes and renames over `path`; throws granvdw::Error when the
  // data did not reach the file.
  void close();

 private:
  void separate();
  void flush_if_full();

  std::string path_;
  char separator_;
  OutputFile output_;
  std::FILE* file_ = nullptr;
  std::string buffer_;
  std::size_t columns_ = 0, fields_ = 0;
};

}  // namespace granvdw::io
