// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef CGAL_POLYCUBE_CROSS_PARAM_HAUSDORFF_DISTANCE_H
#define CGAL_POLYCUBE_CROSS_PARAM_HAUSDORFF_DISTANCE_H

/*!
\file Hausdorff_distance.h
\brief The two-sided Hausdorff distance of a mesh (e.g. a compatible remesh) to a reference mesh
(its original), in % of the reference's bounding-box diagonal.

`Polygon_mesh_processing::approximate_Hausdorff_distance()` is one-sided: it samples the first
mesh only, so a part of the reference that the first mesh lost (a leg collapsed to a curve) goes
unseen. Both directions are measured here and the larger one is the distance.
*/

#include <CGAL/Polycube_cross_param/Cross_parameterization_error.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Random.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace CGAL {
namespace Polycube_cross_param {

/// The two one-sided distances, the Hausdorff distance and its value relative to the reference's
/// size.
struct Hausdorff_distance
{
  double mesh_to_reference = 0; ///< max over samples of the mesh of the distance to the reference
  double reference_to_mesh = 0; ///< max over samples of the reference of the distance to the mesh
  double distance = 0;          ///< the larger of the two: the two-sided Hausdorff distance
  double diagonal = 0;          ///< the bounding-box diagonal of the reference
  double percent = 0;           ///< `100 * distance / diagonal`
};

/*!
\brief estimates the two-sided Hausdorff distance between a mesh and a reference mesh.

Each side samples its mesh (vertices and `samples_per_face` random points per face on
average, with a fixed seed so the result is reproducible; edges are not sampled, since CGAL
5.5 samples them with an unseeded generator) and takes the largest distance of a
sample to the other mesh (exact point-triangle distances through an AABB tree).
\tparam TriangleMesh a model of `FaceListGraph` with an internal vertex point map
\param mesh the mesh, e.g. a compatible remesh
\param reference the reference, e.g. the original surface
\param samples_per_face the average number of random samples per face (default 4)
\return the distances; `percent` is relative to the reference's bounding-box diagonal
\throws Cross_parameterization_error with code `empty_mesh` when a mesh has no face or the
        reference has a zero diagonal
\note CGAL 5.5 draws the points inside the faces from `CGAL::get_default_random()`: it is
      reseeded before each side, and restored to its state at the call before returning.
*/
template <class TriangleMesh>
Hausdorff_distance two_sided_Hausdorff_distance(const TriangleMesh& mesh,
                                                const TriangleMesh& reference,
                                                double samples_per_face = 4)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  if(faces(mesh).empty() || faces(reference).empty())
    throw Cross_parameterization_error(Cross_parameterization_error_code::empty_mesh,
                                       "Hausdorff distance");
  const CGAL::Bbox_3 b = PMP::bbox(reference);
  Hausdorff_distance h;
  h.diagonal = std::sqrt((b.xmax() - b.xmin()) * (b.xmax() - b.xmin()) +
                         (b.ymax() - b.ymin()) * (b.ymax() - b.ymin()) +
                         (b.zmax() - b.zmin()) * (b.zmax() - b.zmin()));
  if(!(h.diagonal > 0))
    throw Cross_parameterization_error(Cross_parameterization_error_code::empty_mesh,
                                       "the reference is a point");
  auto np = [&](const TriangleMesh& m) {
    const std::size_t n = static_cast<std::size_t>(
        std::ceil(std::max(1.0, samples_per_face) *
                  static_cast<double>(std::distance(faces(m).begin(), faces(m).end()))));
    return CGAL::parameters::number_of_points_on_faces(n)
        .random_seed(12345u)
        .do_sample_vertices(true)
        // CGAL 5.5's edge sampler ignores random_seed (it draws from the time-seeded default
        // generator), which made the distance differ from run to run: edges are not sampled.
        .do_sample_edges(false);
  };
  // CGAL 5.5's face sampler uses random_seed only to pick the faces: the point inside each
  // face comes from CGAL::get_default_random(), which is seeded with the time. Each side runs
  // with that generator reseeded, and the caller's generator is given back afterwards.
  const CGAL::Random callers_generator = CGAL::get_default_random();
  CGAL::get_default_random() = CGAL::Random(12345u);
  h.mesh_to_reference =
      PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(mesh, reference, np(mesh));
  CGAL::get_default_random() = CGAL::Random(12345u);
  h.reference_to_mesh =
      PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(reference, mesh, np(reference));
  CGAL::get_default_random() = callers_generator;
  h.distance = std::max(h.mesh_to_reference, h.reference_to_mesh);
  h.percent = 100 * h.distance / h.diagonal;
  return h;
}

} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_HAUSDORFF_DISTANCE_H
