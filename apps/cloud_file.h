/*
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * The one cloud-loading path of every cloud tool and viewer (pcl_sdau_segment,
 * pcl_sdau_skeleton, sdau_viewer, cloud_peer_segment, cloud_seg_eval): extension dispatch,
 * the read guard (pcl/decomp/read_guard.h) before any reader runs, coordinates of any
 * numeric type, organized clouds kept as they are, non-finite points listed apart.
 */
#pragma once

#include <pcl/PCLPointCloud2.h>
#include <pcl/pcl_base.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <iosfwd>
#include <string>
#include <vector>

/** \brief A cloud file as the tools take it. */
struct CloudFile
{
  /** Every field of the file, in its own type; width x height as in the file (an organized
    * 640 x 480 cloud stays so). Outputs carry these fields on. */
  pcl::PCLPointCloud2 blob;
  /** x, y, z of every point as float, from fields of any numeric type (float, double,
    * integers), with the blob's width and height; non-finite points are kept in place. */
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud;
  /** The points with finite coordinates, in order: what the methods are given (the others
    * are left out and labelled -1, unlabelled). */
  pcl::IndicesPtr finite;
};

/** \brief Read the blob of a .pcd or .ply file (extension in any case), all fields kept.
  *
  * PCD: pcl::decomp::readPcdFile (the header checked by checkPcdFile first, then ascii,
  * binary or binary_compressed data, laid out as PCL's reader lays them out). PLY: pcl::decomp::readPly (PCL's PLY reader aborts on
  * a header declaring 2e9 vertices); vertex properties become fields of their own type,
  * `nx ny nz` are called `normal_x ...` and `red green blue [alpha]` are packed into `rgb`
  * (`rgba`), as PCL names them. The blob's layout is then checked (data against width,
  * height, point step).
  * \return false with error ("cannot read FILE: reason") */
bool
readCloudBlob (const std::string& path, pcl::PCLPointCloud2& blob, std::string& error);

/** \brief readCloudBlob from a stream; `extension` ".pcd" or ".ply". A PCD stream is copied
  * to a temporary file first (readPcdFile takes a path). For the fuzz targets. */
bool
readCloudBlob (std::istream& in, const std::string& name, const std::string& extension,
               pcl::PCLPointCloud2& blob, std::string& error);

/** \brief Read a cloud file holding x, y and z fields: the blob, the coordinates and the
  * finite points. A cloud whose points are all non-finite is read (finite is empty): the
  * tools report "the input has no points".
  * \return false with error ("cannot read ..." or "... has no x, y and z fields") */
bool
readCloudFile (const std::string& path, CloudFile& file, std::string& error);

/** \brief The same from a blob already read (`name` for messages). */
bool
cloudFromBlob (const std::string& name, CloudFile& file, std::string& error);

/** \brief One label per point from the blob's `label` field of any integer type (or a
  * float holding integers); 2^32 - 1 in an unsigned 32-bit field (PCL's unlabelled) and
  * negative values become -1; values above INT_MAX are errors.
  * \return false with error when there is no such field or a value is not a label */
bool
readLabelField (const pcl::PCLPointCloud2& blob, const std::string& name, std::vector<int>& labels,
                std::string& error);
