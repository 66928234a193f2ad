/*
 * SPDX-License-Identifier: BSD-3-Clause
 *
 * Readers and writers of the files the tools read and write, through the library's own
 * readers (loadMesh, readLabels, the tools' cloud reader) and writers; every file is written whole (pcl::decomp::OutputFile).
 */
#include "arrays.h"
#include "library_call.h"

#include "cloud_file.h"   // apps/: the tools' cloud reader
#include "cloud_output.h" // apps/: what the cloud tools write

#include <pcl/decomp/label_io.h>
#include <pcl/decomp/output_file.h>
#include <pcl/decomp/part_colors.h>
#include <pcl/mesh_decomp/mesh_io.h>

#include <pcl/common/io.h>
#include <pcl/conversions.h>

#include <pybind11/stl.h>

#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>

namespace pcl_shape_decomp
{
namespace
{
namespace fs = std::filesystem;

// os.fspath: str or a path-like object.
std::string
pathText (const py::handle& path)
{
  return py::str (py::module_::import ("os").attr ("fspath") (path)).cast<std::string> ();
}

void
requireFile (const std::string& path)
{
  std::error_code ec;
  if (!fs::exists (path, ec))
  {
    PyErr_Format (PyExc_FileNotFoundError, "No such file: '%s'", path.c_str ());
    throw py::error_already_set ();
  }
}

// One numeric field of every point, as double (any datatype, count 1).
bool
fieldValues (const pcl::PCLPointCloud2& blob, const std::string& name, std::vector<double>& out)
{
  const int index = pcl::getFieldIndex (blob, name);
  if (index < 0)
    return false;
  const auto& f = blob.fields[index];
  const std::size_t n = static_cast<std::size_t> (blob.width) * blob.height;
  out.resize (n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::uint8_t* p = &blob.data[i * blob.point_step + f.offset];
    double v = 0.0;
    switch (f.datatype)
    {
    case pcl::PCLPointField::INT8: { std::int8_t x; std::memcpy (&x, p, 1); v = x; break; }
    case pcl::PCLPointField::UINT8: { std::uint8_t x; std::memcpy (&x, p, 1); v = x; break; }
    case pcl::PCLPointField::INT16: { std::int16_t x; std::memcpy (&x, p, 2); v = x; break; }
    case pcl::PCLPointField::UINT16: { std::uint16_t x; std::memcpy (&x, p, 2); v = x; break; }
    case pcl::PCLPointField::INT32: { std::int32_t x; std::memcpy (&x, p, 4); v = x; break; }
    case pcl::PCLPointField::UINT32: { std::uint32_t x; std::memcpy (&x, p, 4); v = x; break; }
    case pcl::PCLPointField::FLOAT32: { float x; std::memcpy (&x, p, 4); v = x; break; }
    case pcl::PCLPointField::FLOAT64: { double x; std::memcpy (&x, p, 8); v = x; break; }
    default: return false;
    }
    out[i] = v;
  }
  return true;
}

py::tuple
readMesh (const py::handle& path_object, bool return_face_polygons)
{
  const std::string path = pathText (path_object);
  requireFile (path);
  pcl::mesh_decomp::TriangleMesh mesh;
  pcl::mesh_decomp::MeshReadReport report;
  callLibrary ("read_mesh", [&] () -> std::string {
    std::string error;
    return pcl::mesh_decomp::loadMesh (path, mesh, error, &report) ? "" : error;
  });
  py::array_t<std::int32_t> faces ({static_cast<py::ssize_t> (mesh.numFaces ()), py::ssize_t (3)});
  auto f = faces.mutable_unchecked<2> ();
  for (std::size_t i = 0; i < mesh.numFaces (); ++i)
    for (int c = 0; c < 3; ++c)
      f (static_cast<py::ssize_t> (i), c) = mesh.faces[i][c];
  if (!return_face_polygons)
    return py::make_tuple (rowsToArray (mesh.vertices), faces);
  std::vector<pcl::index_t> polygon = report.face_to_polygon;
  if (polygon.size () != mesh.numFaces ())
  {
    polygon.resize (mesh.numFaces ());
    for (std::size_t i = 0; i < polygon.size (); ++i)
      polygon[i] = static_cast<pcl::index_t> (i);
  }
  return py::make_tuple (rowsToArray (mesh.vertices), faces, toArrayAs<std::int32_t> (polygon));
}

void
writeOff (const py::handle& path_object, const py::handle& vertices, const py::handle& faces)
{
  const std::string path = pathText (path_object);
  const auto mesh = meshFromArrays (vertices, faces);
  callLibrary ("write_off", [&] () -> std::string {
    std::string error;
    pcl::mesh_decomp::writeOff (path, *mesh, error); // written whole
    return error;
  });
}

void
writeLabeledMeshPly (const py::handle& path_object, const py::handle& vertices, const py::handle& faces,
                     const py::handle& labels_object)
{
  const std::string path = pathText (path_object);
  const auto mesh = meshFromArrays (vertices, faces);
  const std::vector<int> labels = labelsFromArray (labels_object, "labels");
  if (labels.size () != mesh->numFaces ())
    throw py::value_error ("labels must hold one label per face: " + std::to_string (labels.size ()) +
                           " labels for " + std::to_string (mesh->numFaces ()) + " faces");
  callLibrary ("write_labeled_mesh_ply", [&] () -> std::string {
    std::string error;
    pcl::mesh_decomp::writePartColoredPly (path, *mesh, labels, error); // what --ply writes, whole
    return error;
  });
}

py::array
readLabels (const py::handle& path_object, long expected_count)
{
  const std::string path = pathText (path_object);
  requireFile (path);
  std::vector<int> labels;
  callLibrary ("read_labels", [&] () -> std::string {
    std::string error;
    return pcl::decomp::readLabels (path, labels, error, expected_count) ? "" : error;
  });
  return toArrayAs<std::int32_t> (labels);
}

void
writeLabels (const py::handle& path_object, const py::handle& labels_object)
{
  const std::string path = pathText (path_object);
  const std::vector<int> labels = labelsFromArray (labels_object, "labels");
  callLibrary ("write_labels", [&] () -> std::string {
    std::string error;
    pcl::decomp::writeLabels (path, labels, error); // written whole
    return error;
  });
}

py::dict
readCloud (const py::handle& path_object)
{
  const std::string path = pathText (path_object);
  requireFile (path);
  pcl::PCLPointCloud2 blob;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  std::vector<double> nx, ny, nz, label;
  bool has_normals = false, has_labels = false;
  callLibrary ("read_cloud", [&] () -> std::string {
    std::string error;
    CloudFile file;
    if (!readCloudFile (path, file, error))
      return error;
    blob = file.blob;
    cloud = *file.cloud;
    has_normals = fieldValues (blob, "normal_x", nx) && fieldValues (blob, "normal_y", ny) &&
                  fieldValues (blob, "normal_z", nz);
    has_labels = fieldValues (blob, "label", label);
    return "";
  });
  py::dict out;
  py::array_t<float> points ({static_cast<py::ssize_t> (cloud.size ()), py::ssize_t (3)});
  auto p = points.mutable_unchecked<2> ();
  for (std::size_t i = 0; i < cloud.size (); ++i)
  {
    p (i, 0) = cloud[i].x;
    p (i, 1) = cloud[i].y;
    p (i, 2) = cloud[i].z;
  }
  out["points"] = points;
  if (has_normals)
  {
    py::array_t<float> normals ({static_cast<py::ssize_t> (nx.size ()), py::ssize_t (3)});
    auto n = normals.mutable_unchecked<2> ();
    for (std::size_t i = 0; i < nx.size (); ++i)
    {
      n (i, 0) = static_cast<float> (nx[i]);
      n (i, 1) = static_cast<float> (ny[i]);
      n (i, 2) = static_cast<float> (nz[i]);
    }
    out["normals"] = normals;
  }
  if (has_labels)
  {
    // The tools store "no label" (-1) as 4294967295 in an unsigned field.
    py::array_t<std::int32_t> labels (static_cast<py::ssize_t> (label.size ()));
    std::int32_t* l = labels.mutable_data ();
    for (std::size_t i = 0; i < label.size (); ++i)
      l[i] = label[i] == double (std::numeric_limits<std::uint32_t>::max ()) ? -1 : static_cast<std::int32_t> (label[i]);
    out["labels"] = labels;
  }
  py::list fields;
  for (const auto& f : blob.fields)
    fields.append (f.name);
  out["fields"] = fields;
  return out;
}

void
writeLabeledCloud (const py::handle& path_object, const py::handle& points_object,
                   const py::handle& labels_object, const py::handle& normals_object)
{
  const std::string path = pathText (path_object);
  const auto cloud = cloudFromArray (points_object, "points");
  const std::vector<int> labels = labelsFromArray (labels_object, "labels");
  if (labels.size () != cloud->size ())
    throw py::value_error ("labels must hold one label per point: " + std::to_string (labels.size ()) +
                           " labels for " + std::to_string (cloud->size ()) + " points");
  // A packed float blob (x y z [normal_x normal_y normal_z]), as a PCD file of such a cloud
  // reads; the label is added as the tool adds it, so the files are the tool's byte for byte.
  pcl::PointCloud<pcl::Normal>::Ptr normals;
  if (!normals_object.is_none ())
  {
    normals = normalsFromArray (normals_object, "normals");
    if (normals->size () != cloud->size ())
      throw py::value_error ("normals must hold one normal per point: " + std::to_string (normals->size ()) +
                             " normals for " + std::to_string (cloud->size ()) + " points");
  }
  pcl::PCLPointCloud2 blob;
  const std::vector<std::string> names = normals ? std::vector<std::string>{"x", "y", "z", "normal_x", "normal_y", "normal_z"}
                                                 : std::vector<std::string>{"x", "y", "z"};
  for (std::size_t i = 0; i < names.size (); ++i)
  {
    pcl::PCLPointField f;
    f.name = names[i];
    f.offset = static_cast<std::uint32_t> (4 * i);
    f.datatype = pcl::PCLPointField::FLOAT32;
    f.count = 1;
    blob.fields.push_back (f);
  }
  blob.width = static_cast<std::uint32_t> (cloud->size ());
  blob.height = 1;
  blob.point_step = static_cast<std::uint32_t> (4 * names.size ());
  blob.row_step = blob.point_step * blob.width;
  blob.is_dense = false;
  blob.data.resize (static_cast<std::size_t> (blob.row_step));
  for (std::size_t i = 0; i < cloud->size (); ++i)
  {
    float v[6] = {(*cloud)[i].x, (*cloud)[i].y, (*cloud)[i].z, 0, 0, 0};
    if (normals)
    {
      v[3] = (*normals)[i].normal_x;
      v[4] = (*normals)[i].normal_y;
      v[5] = (*normals)[i].normal_z;
    }
    std::memcpy (&blob.data[i * blob.point_step], v, blob.point_step);
  }
  pcl::PCLPointCloud2 labelled;
  std::string label_error;
  if (!labelledCloud (blob, labels, labelled, label_error))
    throw LibraryError ("write_labeled_cloud(): " + label_error);
  callLibrary ("write_labeled_cloud", [&] () -> std::string {
    std::string error;
    pcl::decomp::writeFileAtomically (path, [&] (std::ostream& out, std::string&) {
      writePcdBinary (out, labelled);
      return true;
    }, error);
    return error;
  });
}

void
writeColoredCloud (const py::handle& path_object, const py::handle& points_object,
                   const py::handle& labels_object)
{
  const std::string path = pathText (path_object);
  const auto cloud = cloudFromArray (points_object, "points");
  const std::vector<int> labels = labelsFromArray (labels_object, "labels");
  if (labels.size () != cloud->size ())
    throw py::value_error ("labels must hold one label per point: " + std::to_string (labels.size ()) +
                           " labels for " + std::to_string (cloud->size ()) + " points");
  std::vector<float> xyz;
  xyz.reserve (3 * cloud->size ());
  for (const auto& p : *cloud)
    xyz.insert (xyz.end (), {p.x, p.y, p.z});
  callLibrary ("write_colored_cloud", [&] () -> std::string {
    std::string error;
    pcl::decomp::writeFileAtomically (path, [&] (std::ostream& out, std::string&) {
      writeLabelledPointsPly (out, xyz, labels);
      return true;
    }, error);
    return error;
  });
}
} // namespace

void
bindIo (py::module_& m)
{
  m.def ("read_mesh", &readMesh, py::arg ("path"), py::arg ("return_face_polygons"));
  m.def ("write_off", &writeOff, py::arg ("path"), py::arg ("V"), py::arg ("F"));
  m.def ("write_labeled_mesh_ply", &writeLabeledMeshPly, py::arg ("path"), py::arg ("V"), py::arg ("F"),
         py::arg ("labels"));
  m.def ("read_labels", &readLabels, py::arg ("path"), py::arg ("expected_count"));
  m.def ("write_labels", &writeLabels, py::arg ("path"), py::arg ("labels"));
  m.def ("read_cloud", &readCloud, py::arg ("path"));
  m.def ("write_labeled_cloud", &writeLabeledCloud, py::arg ("path"), py::arg ("points"),
         py::arg ("labels"), py::arg ("normals"));
  m.def ("write_colored_cloud", &writeColoredCloud, py::arg ("path"), py::arg ("points"),
         py::arg ("labels"));
}

} // namespace pcl_shape_decomp
