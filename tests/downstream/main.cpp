// Uses the installed headers and libraries: a tetrahedron's edges through pcl_mesh_decomp, and
// a skeleton's line set through pcl_sdau (public API only).
#include <pcl/mesh_decomp/mesh_topology.h>
#include <pcl/segmentation/sdau/skeleton.h>

#include <iostream>

int
main ()
{
  pcl::mesh_decomp::TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const pcl::mesh_decomp::MeshTopology topology (mesh);
  // A core point O and one marker, 2 apart: one branch.
  using Skeleton = pcl::sdau::Skeleton;
  Skeleton skeleton;
  const int core = skeleton.addNode (Eigen::Vector3f (0.f, 0.f, 0.f), -1, 0, 0, Skeleton::CORE);
  skeleton.addNode (Eigen::Vector3f (0.f, 0.f, 2.f), core, 1, 0, Skeleton::MARKER);
  const pcl::decomp::LineSet lines = skeleton.toLineSet ();
  std::cout << "edges " << topology.numEdges () << ", skeleton edges " << lines.edges.size () << '\n';
  return topology.numEdges () == 6 && skeleton.root () == core && lines.edges.size () == 1 ? 0 : 1;
}
