/*
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * libFuzzer target: the PCD reader as the tools use it (readPcdFile: checkPcdFile, then the data,
 * then the blob's layout check, the coordinates of any type and the label field).
 */
#include "cloud_file.h"
#include "fuzz_mesh_reader.h"

extern "C" int
LLVMFuzzerInitialize (int*, char***)
{
  fuzz::setFuzzLimits ();
  return 0;
}

extern "C" int
LLVMFuzzerTestOneInput (const std::uint8_t* data, std::size_t size)
{
  std::istringstream in (std::string (reinterpret_cast<const char*> (data), size));
  CloudFile file;
  std::string error;
  if (!readCloudBlob (in, "fuzz.pcd", ".pcd", file.blob, error))
  {
    if (error.empty ())
      __builtin_trap (); // a failure explains itself
    return 0;
  }
  if (!cloudFromBlob ("fuzz.pcd", file, error))
    return error.empty () ? __builtin_trap (), 0 : 0;
  if (file.cloud->size () != std::size_t (file.blob.width) * file.blob.height)
    __builtin_trap ();
  for (const auto i : *file.finite)
    if (!std::isfinite ((*file.cloud)[i].x))
      __builtin_trap ();
  std::vector<int> labels;
  if (readLabelField (file.blob, "fuzz.pcd", labels, error) && labels.size () != file.cloud->size ())
    __builtin_trap ();
  return 0;
}
