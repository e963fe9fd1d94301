// VTK XML files with raw appended binary data (UInt64 headers, little-endian): the one writer
// behind the complex's .vtu export and the section's .vtp.
#pragma once

#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "files/atomic_file.h"

namespace hs {

class VtkXmlWriter {
 public:
  // type: "UnstructuredGrid" or "PolyData"; piece_attributes: the Piece element's attributes,
  // e.g. NumberOfPoints="8" NumberOfCells="1".
  // zlib: the appended arrays compressed as VTK's vtkZLibDataCompressor writes them (blocks of
  // 32 KiB, each deflated in zlib's format, a UInt64 header of the block count, sizes and
  // compressed sizes), as ParaView saves; every reader of VTK's XML formats reads it.
  VtkXmlWriter(const std::string& type, const std::string& piece_attributes, bool zlib = false);
  // Opens and closes an element inside the piece ("PointData", "Points", ...), with optional
  // attributes (Normals="Normals").
  void open(const std::string& element, const std::string& attributes = "");
  void close(const std::string& element);
  // Field data of the whole dataset (what ParaView shows as the dataset's "Field Data"): one
  // number, or one string, under a name.
  void field_number(const std::string& name, double value);
  // One tuple of four numbers (Float64, 17 digits).
  void field_vector(const std::string& name, const glm::dvec4& value);
  void field_string(const std::string& name, const std::string& value);
  // A data array of `components` values per tuple, `bytes` long, appended after the XML. The
  // data must stay alive until write(). type: "Float32", "Int32", "Int64", "UInt8". An empty
  // name writes no Name attribute.
  void array(const char* type, const std::string& name, int components, const void* data, std::uint64_t bytes);
  // Writes the whole file by the rules of files/atomic_file.h (into `set` when given).
  // Throws FileError.
  void write(const std::string& path, OutputSet* set = nullptr) const;

 private:
  struct Block {
    const void* data;
    std::uint64_t bytes;
  };
  std::string type_, piece_attributes_;
  bool zlib_ = false;
  std::ostringstream field_data_, xml_;
  std::vector<Block> blocks_;
  // The piece's XML up to each array's offset value (xml_ holds what follows the last): the
  // offsets are known only at write(), since the blocks are appended in reverse order.
  std::vector<std::string> before_offset_;
  int depth_ = 3;
};

}  // namespace hs
