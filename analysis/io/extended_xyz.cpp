#include "io/extended_xyz.hpp"

#include "io/number_format.hpp"

namespace granvdw::io {

std::string xyz_name(const std::string& name) {
  if (name == "Z") return "coordination";
  if (name == "species" || name == "pos" || name == "charge" || name == "type" || name == "mass")
    return "granvdw_" + name;
  return name;
}

std::string extended_xyz_comment(const Box& box, const std::vector<XyzProperty>& properties,
                                 const std::vector<std::pair<std::string, std::string>>& info) {
  std::string s = "Lattice=\"";
  append_real(s, box.lx);
  s += " 0 0 0 ";
  append_real(s, box.ly);
  s += " 0 0 0 ";
  append_real(s, box.lz());
  s += "\" Origin=\"0 0 ";
  append_real(s, box.zlo);
  s += "\" Properties=";
  for (std::size_t k = 0; k < properties.size(); ++k) {
    if (k > 0) s += ':';
    s += properties[k].name + ':' + properties[k].type + ':' + std::to_string(properties[k].width);
  }
  s += " pbc=\"T T F\"";
  for (const auto& [key, value] : info) s += ' ' + key + '=' + value;
  return s;
}

}  // namespace granvdw::io
