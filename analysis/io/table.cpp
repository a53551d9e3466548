#include "io/table.hpp"

#include <cstdint>

#include "granvdw/error.hpp"
#include "io/text_writer.hpp"

namespace granvdw::io {

Column& Table::add(std::string name, std::string unit, std::string description, bool integer) {
  columns_.push_back({std::move(name), std::move(unit), std::move(description), integer, {}});
  return columns_.back();
}

Column& Table::operator[](std::string_view name) {
  for (Column& c : columns_)
    if (c.name == name) return c;
  fail("table", "no column " + std::string(name));
}

const Column& Table::operator[](std::string_view name) const { return const_cast<Table&>(*this)[name]; }

void write_csv(const std::string& path, const std::vector<const Table*>& tables) {
  std::vector<const Column*> columns;
  for (const Table* t : tables)
    for (const Column& c : t->columns()) {
      if (!columns.empty() && c.values.size() != columns.front()->values.size())
        fail(path, "column " + c.name + " has a different length");
      columns.push_back(&c);
    }
  TextWriter out(path, ',');
  std::string header;
  for (const Column* c : columns) header += (header.empty() ? "" : ",") + c->name;
  out.line(header);
  out.set_columns(columns.size());
  const std::size_t rows = columns.empty() ? 0 : columns.front()->values.size();
  for (std::size_t r = 0; r < rows; ++r) {
    for (const Column* c : columns) out.number(c->values[r], c->integer);
    out.end_row();
  }
  out.close();
}

}  // namespace granvdw::io
