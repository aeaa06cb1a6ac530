// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Entry point of fuzz_mesh_<format>: compiled once per format with BOF_FUZZ_MESH_FORMAT set to
// "off", "ply", "obj" or "stl" (the extension of the scratch file, hence the reader CGAL picks).
// The work is in fuzz_mesh.cpp.
#include <cstddef>
#include <cstdint>

#ifndef BOF_FUZZ_MESH_FORMAT
#error "define BOF_FUZZ_MESH_FORMAT (off, ply, obj or stl)"
#endif

void bof_fuzz_mesh_initialize();
int bof_fuzz_mesh(const std::uint8_t* data, std::size_t size, const char* extension);

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  bof_fuzz_mesh_initialize();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  return bof_fuzz_mesh(data, size, BOF_FUZZ_MESH_FORMAT);
}
