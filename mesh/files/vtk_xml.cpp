#include "files/vtk_xml.h"

#include "files/atomic_file.h"

namespace hs {

namespace {

std::string xml_attribute(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += ch;
    }
  }
  return out;
}

}  // namespace

VtkXmlWriter::VtkXmlWriter(const std::string& type, const std::string& piece_attributes)
    : type_(type), piece_attributes_(piece_attributes) {}

void VtkXmlWriter::field_number(const std::string& name, double value) {
  std::ostringstream v;
  v.precision(17);
  v << value;
  field_data_ << "      <DataArray type=\"Float64\" Name=\"" << xml_attribute(name)
              << "\" NumberOfTuples=\"1\" format=\"ascii\">" << v.str() << "</DataArray>\n";
}

void VtkXmlWriter::field_vector(const std::string& name, const glm::dvec4& value) {
  std::ostringstream v;
  v.precision(17);
  v << value.x << ' ' << value.y << ' ' << value.z << ' ' << value.w;
  field_data_ << "      <DataArray type=\"Float64\" Name=\"" << xml_attribute(name)
              << "\" NumberOfComponents=\"4\" NumberOfTuples=\"1\" format=\"ascii\">" << v.str() << "</DataArray>\n";
}

void VtkXmlWriter::field_string(const std::string& name, const std::string& value) {
  // VTK's ASCII string arrays: each byte as a decimal code, each string ended by 0.
  field_data_ << "      <DataArray type=\"String\" Name=\"" << xml_attribute(name)
              << "\" NumberOfTuples=\"1\" format=\"ascii\">";
  for (unsigned char ch : value) field_data_ << static_cast<int>(ch) << ' ';
  field_data_ << "0</DataArray>\n";
}

void VtkXmlWriter::open(const std::string& element, const std::string& attributes) {
  xml_ << std::string(2 * depth_, ' ') << '<' << element << (attributes.empty() ? "" : " " + attributes) << ">\n";
  ++depth_;
}

void VtkXmlWriter::close(const std::string& element) {
  --depth_;
  xml_ << std::string(2 * depth_, ' ') << "</" << element << ">\n";
}

void VtkXmlWriter::array(const char* type, const std::string& name, int components, const void* data,
                         std::uint64_t bytes) {
  xml_ << std::string(2 * depth_, ' ') << "<DataArray type=\"" << type << "\""
       << (name.empty() ? "" : " Name=\"" + name + "\"") << " NumberOfComponents=\"" << components
       << "\" format=\"appended\" offset=\"";
  before_offset_.push_back(xml_.str());
  xml_.str("");
  xml_ << "\"/>\n";
  blocks_.push_back({data, bytes});
}

void VtkXmlWriter::write(const std::string& path, OutputSet* set) const {
  write_output(path, [&](std::ostream& f) {
    f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"" << type_ << "\" version=\"1.0\" "
      << "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <" << type_ << ">\n";
    if (!field_data_.str().empty()) f << "    <FieldData>\n" << field_data_.str() << "    </FieldData>\n";
    // The blocks follow in the reverse order of their arrays in the XML (the last array's
    // block first). VTK reads a block wherever its offset points; meshio, converting the raw
    // blocks in their order, looks each offset up in the XML after rewriting the ones before,
    // and in declaration order a rewritten offset can equal a later raw one (seen: a .vtu's
    // `param` and `tet` swapped). In reverse order the array it looks for comes first.
    std::vector<std::uint64_t> offset(blocks_.size(), 0);
    std::uint64_t at = 0;
    for (std::size_t k = blocks_.size(); k-- > 0;) offset[k] = at, at += 8 + blocks_[k].bytes;
    f << "    <Piece " << piece_attributes_ << ">\n";
    for (std::size_t k = 0; k < blocks_.size(); ++k) f << before_offset_[k] << offset[k];
    f << xml_.str() << "    </Piece>\n  </" << type_ << ">\n  <AppendedData encoding=\"raw\">\n   _";
    for (std::size_t k = blocks_.size(); k-- > 0;) {
      const Block& b = blocks_[k];
      f.write(reinterpret_cast<const char*>(&b.bytes), 8);
      f.write(static_cast<const char*>(b.data), static_cast<std::streamsize>(b.bytes));
    }
    f << "\n  </AppendedData>\n</VTKFile>\n";
  }, set);
}

}  // namespace hs
