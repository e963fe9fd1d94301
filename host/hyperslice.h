// hyperslice: the library API in one header.
//
//   #include "hyperslice.h"
//   hs::TetComplex c = hs::load_complex("torus3.hsc");              // or hs::mesh_model(...)
//   auto engine = hs::make_engine(c, {hs::Backend::OpenCL});       // uploads once
//   hs::Surface s;
//   engine->slice(hs::Hyperplane::make({0, 0, 0, 1}, 2.9), s);     // any number of times
//   // s.position, s.normal (w: orientation angle), s.rgba, s.triangles
//   hs::write_surface(s, "plate4.ply");
//
// Link the CMake targets hyperslice_engine, hyperslice_io and (for meshing) hyperslice_meshing.
// Errors are exceptions: hs::FileError for files, std::invalid_argument for bad input,
// std::runtime_error for OpenCL or meshing failures.
#pragma once

#include "complex/complex.h"       // TetComplex
#include "complex/cell_tuple.h"    // CellTuple, tnext
#include "complex/complex_file.h"  // load_complex, save_complex, FileError
#include "complex/validate.h"      // validate
#include "complex/vtu_export.h"    // write_vtu
#include "engine/engine.h"         // make_engine, Engine, EngineOptions, Backend, HueMode
#include "engine/hyperplane.h"     // Hyperplane
#include "engine/surface.h"        // Surface, analyze
#include "io/surface_writers.h"    // write_ply, write_obj, write_vtp, write_surface
#include "meshing/mesher.h"        // mesh_model
#include "meshing/model.h"         // make_torus3, make_model
#include "meshing/sphere3.h"       // make_sphere3
