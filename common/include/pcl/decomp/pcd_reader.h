/*
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * The PCD reader of the cloud tools: PCL's format (ascii, binary, binary_compressed) into a
 * PCLPointCloud2, without libpcl_io, whose VTK dependencies cost a tool more start-up time
 * than segmenting a 10k-point cloud.
 */
#pragma once

#include <pcl/PCLPointCloud2.h>

#include <string>

namespace pcl
{
namespace decomp
{

/** \brief Read a PCD file into a blob laid out as pcl::io::loadPCDFile lays it out.
  *
  * The header is checked first (checkPcdFile: keywords, counts that agree, sizes the file
  * holds, the memory budget). Fields are packed in header order (offset = sum of the sizes
  * times counts before), row_step = point_step x width; TYPE and SIZE must name one of
  * PCL's datatypes (I or U of 1, 2, 4 or 8 bytes, F of 4 or 8). ascii values are read in the
  * C locale ("nan" and "inf" allowed, padding fields "_" read as 0), one point per non-empty
  * line; a value that is not a number of its field's type, a missing value or a missing
  * line is an error. binary_compressed data (LZF, then field by field) must expand to
  * exactly the declared size. is_dense is false when a floating-point value is not finite.
  * \param[in] path the .pcd file
  * \param[out] cloud the points; empty on failure
  * \param[out] error on failure, a message naming the file and the problem
  * \return false on any failure
  */
bool
readPcdFile (const std::string& path, pcl::PCLPointCloud2& cloud, std::string& error);

/** \brief Decompress one LZF block (the compression of PCL's binary_compressed data).
  * \return false when the block is corrupt or does not expand to exactly out_size bytes */
bool
lzfDecompress (const std::uint8_t* in, std::size_t in_size, std::uint8_t* out, std::size_t out_size);

} // namespace decomp
} // namespace pcl
