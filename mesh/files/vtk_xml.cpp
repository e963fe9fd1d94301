#include "files/vtk_xml.h"

#include <zlib.h>

#include <stdexcept>

#include "files/atomic_file.h"
#include "files/threads.h"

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

// vtkZLibDataCompressor's block size.
constexpr std::uint64_t kZlibBlock = 32768;

// One appended array as VTK's zlib compressor writes it: UInt64 [blocks, block size, size of
// the last block when partial (else 0), each block's compressed size], then the blocks, each
// deflated by zlib at level 1 (a third of the raw size on sections, a tenth of level 6's time:
// the whole `slice -o` is what the user waits for). The blocks are compressed on every thread.
std::string zlib_block(const void* data, std::uint64_t bytes) {
  const std::uint64_t blocks = (bytes + kZlibBlock - 1) / kZlibBlock;
  std::vector<std::string> packed(blocks);
  std::vector<int> failed(blocks, 0);
  const unsigned threads = static_cast<unsigned>(std::min<std::uint64_t>(hardware_threads(), std::max<std::uint64_t>(1, blocks / 8)));
  on_threads(threads, [&](unsigned t) {
    for (std::uint64_t b = t; b < blocks; b += threads) {
      const std::uint64_t n = std::min(kZlibBlock, bytes - b * kZlibBlock);
      uLongf size = compressBound(static_cast<uLong>(n));
      packed[b].resize(size);
      failed[b] = compress2(reinterpret_cast<Bytef*>(packed[b].data()), &size,
                            static_cast<const Bytef*>(data) + b * kZlibBlock, static_cast<uLong>(n), 1) != Z_OK;
      packed[b].resize(size);
    }
  });
  for (const int f : failed)
    if (f) throw std::runtime_error("zlib could not compress an array");
  std::vector<std::uint64_t> header = {blocks, kZlibBlock, bytes % kZlibBlock};
  for (const std::string& p : packed) header.push_back(p.size());
  std::string out(reinterpret_cast<const char*>(header.data()), 8 * header.size());
  for (const std::string& p : packed) out += p;
  return out;
}

}  // namespace

VtkXmlWriter::VtkXmlWriter(const std::string& type, const std::string& piece_attributes, bool zlib)
    : type_(type), piece_attributes_(piece_attributes), zlib_(zlib) {}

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
  // Compressed before the file is opened: the offsets are the compressed blocks'.
  std::vector<std::string> packed(zlib_ ? blocks_.size() : 0);
  for (std::size_t k = 0; k < packed.size(); ++k) packed[k] = zlib_block(blocks_[k].data, blocks_[k].bytes);
  auto stored = [&](std::size_t k) { return zlib_ ? packed[k].size() : 8 + blocks_[k].bytes; };
  write_output(path, [&](std::ostream& f) {
    f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"" << type_ << "\" version=\"1.0\" "
      << "byte_order=\"LittleEndian\" header_type=\"UInt64\""
      << (zlib_ ? " compressor=\"vtkZLibDataCompressor\"" : "") << ">\n  <" << type_ << ">\n";
    if (!field_data_.str().empty()) f << "    <FieldData>\n" << field_data_.str() << "    </FieldData>\n";
    // The blocks follow in the reverse order of their arrays in the XML (the last array's
    // block first). VTK reads a block wherever its offset points; meshio, converting the raw
    // blocks in their order, looks each offset up in the XML after rewriting the ones before,
    // and in declaration order a rewritten offset can equal a later raw one (seen: a .vtu's
    // `param` and `tet` swapped). In reverse order the array it looks for comes first.
    std::vector<std::uint64_t> offset(blocks_.size(), 0);
    std::uint64_t at = 0;
    for (std::size_t k = blocks_.size(); k-- > 0;) offset[k] = at, at += stored(k);
    f << "    <Piece " << piece_attributes_ << ">\n";
    for (std::size_t k = 0; k < blocks_.size(); ++k) f << before_offset_[k] << offset[k];
    f << xml_.str() << "    </Piece>\n  </" << type_ << ">\n  <AppendedData encoding=\"raw\">\n   _";
    for (std::size_t k = blocks_.size(); k-- > 0;) {
      if (zlib_) {
        f.write(packed[k].data(), static_cast<std::streamsize>(packed[k].size()));
        continue;
      }
      const Block& b = blocks_[k];
      f.write(reinterpret_cast<const char*>(&b.bytes), 8);
      f.write(static_cast<const char*>(b.data), static_cast<std::streamsize>(b.bytes));
    }
    f << "\n  </AppendedData>\n</VTKFile>\n";
  }, set);
}

}  // namespace hs
