#include "io/text_writer.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>

#include "granvdw/error.hpp"
#include "io/number_format.hpp"

namespace granvdw::io {
namespace {
constexpr std::size_t kBufferSize = 1 << 20;
}

TextWriter::TextWriter(const std::string& path, char separator)
    : path_(path), separator_(separator), output_(path), file_(output_.open_stream()) {
  buffer_.reserve(kBufferSize + 4096);
}

TextWriter::~TextWriter() {
  if (file_) std::fclose(file_);
}

void TextWriter::separate() {
  if (fields_++ > 0) buffer_ += separator_;
}

void TextWriter::flush_if_full() {
  if (buffer_.size() < kBufferSize) return;
  if (std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size())
    fail(path_, std::string("write failed: ") + std::strerror(errno));
  buffer_.clear();
}

void TextWriter::line(std::string_view text) {
  if (fields_ != 0) fail(path_, "line() inside a row");
  buffer_ += text;
  buffer_ += '\n';
  flush_if_full();
}

void TextWriter::real(double v) {
  separate();
  // A missing number is an empty field in every CSV (docs/analysis.md, the
  // phase table and the sweep's rows alike); whitespace-separated files
  // (extended XYZ) cannot hold an empty field and keep "nan".
  if (std::isnan(v) && separator_ == ',') return;
  append_real(buffer_, v);
}

void TextWriter::integer(std::int64_t v) {
  separate();
  append_integer(buffer_, v);
}

void TextWriter::number(double v, bool as_integer) {
  if (as_integer) integer(static_cast<std::int64_t>(v));
  else real(v);
}

void TextWriter::text(std::string_view v) {
  separate();
  buffer_ += v;
}

void TextWriter::end_row() {
  if (columns_ != 0 && fields_ != columns_)
    fail(path_, "row of " + std::to_string(fields_) + " fields, expected " + std::to_string(columns_));
  buffer_ += '\n';
  fields_ = 0;
  flush_if_full();
}

void TextWriter::close() {
  if (!file_) return;
  const bool written = std::fwrite(buffer_.data(), 1, buffer_.size(), file_) == buffer_.size();
  buffer_.clear();
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!written || !closed) fail(path_, std::string("write failed: ") + std::strerror(errno));
  output_.commit();
}

}  // namespace granvdw::io
