#include "complex/vtk_xml.h"

#include "complex/atomic_file.h"

namespace hs {

VtkXmlWriter::VtkXmlWriter(const std::string& type, const std::string& piece_attributes) : type_(type) {
  xml_ << "<?xml version=\"1.0\"?>\n<VTKFile type=\"" << type << "\" version=\"1.0\" "
       << "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <" << type << ">\n    <Piece "
       << piece_attributes << ">\n";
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
       << "\" format=\"appended\" offset=\"" << offset_ << "\"/>\n";
  blocks_.push_back({data, bytes});
  offset_ += 8 + bytes;
}

void VtkXmlWriter::write(const std::string& path, OutputSet* set) const {
  write_output(path, [&](std::ostream& f) {
    f << xml_.str() << "    </Piece>\n  </" << type_ << ">\n  <AppendedData encoding=\"raw\">\n   _";
    for (const Block& b : blocks_) {
      f.write(reinterpret_cast<const char*>(&b.bytes), 8);
      f.write(static_cast<const char*>(b.data), static_cast<std::streamsize>(b.bytes));
    }
    f << "\n  </AppendedData>\n</VTKFile>\n";
  }, set);
}

}  // namespace hs
