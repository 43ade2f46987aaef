#include "io/xdmf.hpp"

#include <fmt/format.h>

namespace sphlua {
namespace {

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&apos;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string component_suffix(int c, int comps, int dim) {
  static const char* const ax[3] = {"x", "y", "z"};
  if (comps == dim) return ax[c];
  if (comps == dim * dim) return std::string(ax[c / dim]) + ax[c % dim];
  return std::to_string(c);
}

void add_field(std::string& o, const std::string& ref, const XdmfField& f, long n, int dim) {
  const std::string name = xml_escape(f.name);
  const char* type = nullptr;
  if (f.components == 1) type = "Scalar";
  if (dim == 3 && f.components == 3) type = "Vector";
  if (dim == 3 && f.components == 9) type = "Tensor";
  if (type) {
    const std::string dims = f.components == 1 ? std::to_string(n) : fmt::format("{} {}", n, f.components);
    o += fmt::format(
        "        <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Node\">\n"
        "          <DataItem Dimensions=\"{}\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">{}</DataItem>\n"
        "        </Attribute>\n",
        name, type, dims, ref);
    return;
  }
  for (int c = 0; c < f.components; ++c) {
    // HyperSlab: rows are start, stride, count over the [n, components] dataset.
    o += fmt::format(
        "        <Attribute Name=\"{}_{}\" AttributeType=\"Scalar\" Center=\"Node\">\n"
        "          <DataItem ItemType=\"HyperSlab\" Dimensions=\"{} 1\" Type=\"HyperSlab\">\n"
        "            <DataItem Dimensions=\"3 2\" NumberType=\"Int\" Format=\"XML\">0 {} 1 1 {} 1</DataItem>\n"
        "            <DataItem Dimensions=\"{} {}\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">{}</DataItem>\n"
        "          </DataItem>\n"
        "        </Attribute>\n",
        name, component_suffix(c, f.components, dim), n, c, n, n, f.components, ref);
  }
}

}  // namespace

std::string xdmf_document(const std::string& h5_file, const std::string& title, int dim,
                          const std::vector<XdmfSnapshot>& snapshots) {
  const std::string file = xml_escape(h5_file);
  std::string o =
      "<?xml version=\"1.0\" ?>\n"
      "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      "<Xdmf Version=\"3.0\">\n"
      "  <Domain>\n";
  o += fmt::format("    <Grid Name=\"{}\" GridType=\"Collection\" CollectionType=\"Temporal\">\n", xml_escape(title));
  for (const auto& s : snapshots) {
    const std::string base = fmt::format("{}:/snapshots/{}/", file, s.group);
    o += fmt::format(
        "      <Grid Name=\"{0}\" GridType=\"Uniform\">\n"
        "        <Time Value=\"{1:.17g}\"/>\n"
        "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{2}\" NodesPerElement=\"1\"/>\n"
        "        <Geometry GeometryType=\"XYZ\">\n"
        "          <DataItem Dimensions=\"{2} 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">{3}position3</DataItem>\n"
        "        </Geometry>\n",
        s.group, s.time, s.particles, base);
    for (const auto& f : s.fields) add_field(o, base + xml_escape(f.name), f, s.particles, dim);
    o += "      </Grid>\n";
  }
  o += "    </Grid>\n  </Domain>\n</Xdmf>\n";
  return o;
}

}  // namespace sphlua
