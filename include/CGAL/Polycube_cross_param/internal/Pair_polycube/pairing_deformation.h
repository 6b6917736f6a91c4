// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Machinery of Pair_polycube.h: a non-rigid deformation of the source onto the aligned target
// (non-rigid ICP with a Laplacian-regularised displacement field), so that thin parts (legs,
// ears, a head) lie on their partners before the chart ids are carried by nearest point.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PAIR_POLYCUBE_PAIRING_DEFORMATION_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PAIR_POLYCUBE_PAIRING_DEFORMATION_H

#include <CGAL/Polycube_cross_param/internal/Polycube_labeling/face_graph.h>

#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polycube_cross_param {
namespace internal {
namespace pair_polycube {

namespace il = ::CGAL::Polycube_cross_param::internal::labeling;

struct Deformation_parameters
{
  std::size_t iterations = 0;     // 0: no deformation
  double stiffness_start = 200;   // Laplacian weight of the first iteration (per unit data weight)
  double stiffness_end = 2;       // of the last iteration (geometric schedule in between)
  double min_normal_dot = 0.2;    // a correspondence needs its two normals at most ~78 degrees apart
  std::size_t neighbours = 8;     // nearest points examined for a compatible correspondence
};

using Point3 = std::array<double, 3>;

inline std::vector<Point3> vertex_normals(const il::Face_graph& g, const std::vector<Point3>& x)
{
  std::vector<Point3> n(x.size(), Point3{{0, 0, 0}});
  for(std::size_t f = 0; f < g.num_faces(); ++f) {
    const Point3& a = x[g.vertices[f][0]];
    const Point3& b = x[g.vertices[f][1]];
    const Point3& c = x[g.vertices[f][2]];
    const Point3 u{{b[0] - a[0], b[1] - a[1], b[2] - a[2]}}, v{{c[0] - a[0], c[1] - a[1], c[2] - a[2]}};
    const Point3 w{{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]}};
    for(std::size_t k : g.vertices[f])
      for(int i = 0; i < 3; ++i)
        n[k][std::size_t(i)] += w[std::size_t(i)];
  }
  for(Point3& v : n) {
    const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if(l > 0)
      for(double& c : v)
        c /= l;
  }
  return n;
}

// The k-nearest-neighbour search over indices into a point vector (the pairing's point queries).
struct Index_point_search
{
  using K = CGAL::Simple_cartesian<double>;
  using P = K::Point_3;
  using Pmap = CGAL::Pointer_property_map<P>::type;
  using Traits = CGAL::Search_traits_adapter<std::size_t, Pmap, CGAL::Search_traits_3<K>>;
  using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;
  using Tree = Search::Tree;
};

// Nearest-point queries with a normal test on a fixed point set.
class Normal_compatible_search
{
  using P = Index_point_search::P;
  using Pmap = Index_point_search::Pmap;
  using Traits = Index_point_search::Traits;
  using Search = Index_point_search::Search;
  using Tree = Index_point_search::Tree;

public:
  Normal_compatible_search(const std::vector<Point3>& x, const std::vector<Point3>& n)
      : normals_(n), pts_(x.size()), idx_(x.size())
  {
    for(std::size_t i = 0; i < x.size(); ++i) {
      pts_[i] = P(x[i][0], x[i][1], x[i][2]);
      idx_[i] = i;
    }
    pmap_ = CGAL::make_property_map(pts_);
    tree_.reset(new Tree(idx_.begin(), idx_.end(), Tree::Splitter(), Traits(pmap_)));
  }

  // The nearest of the k nearest points whose normal makes a dot product of at least `min_dot`
  // with `n`, or no_index (the k points are searched unsorted; ties go to the lower index).
  std::size_t find(const Point3& q, const Point3& n, std::size_t k, double min_dot) const
  {
    Search::Distance dist(pmap_);
    Search search(*tree_, P(q[0], q[1], q[2]), unsigned(std::max<std::size_t>(1, std::min(k, pts_.size()))), 0, true,
                  dist, false);
    std::size_t best = il::no_index;
    double best_d = 0;
    for(const auto& it : search) {
      const Point3& m = normals_[it.first];
      if(m[0] * n[0] + m[1] * n[1] + m[2] * n[2] < min_dot)
        continue;
      if(best == il::no_index || it.second < best_d || (it.second == best_d && it.first < best)) {
        best = it.first;
        best_d = it.second;
      }
    }
    return best;
  }

private:
  std::vector<Point3> normals_;
  std::vector<P> pts_;
  std::vector<std::size_t> idx_;
  Pmap pmap_;
  std::unique_ptr<Tree> tree_;
};

// Non-rigid ICP: the vertices x of gs (already in the target's frame) are moved towards the
// surface of gt. Every iteration pairs each source vertex with its nearest target vertex of a
// compatible normal and each target vertex with its nearest such source vertex (both ways, so a
// target part that no source vertex is near still pulls the nearest source part onto it), then
// solves for a displacement field d minimising
//   sum_i w_i |x_i + d_i - c_i|^2 + alpha sum_{ij edges} |d_i - d_j|^2,
// alpha decreasing geometrically from stiffness_start to stiffness_end (first nearly a
// translation, last a local fit).
inline std::vector<Point3> deform_onto(const il::Face_graph& gs, std::vector<Point3> x, const il::Face_graph& gt,
                                       const Deformation_parameters& p)
{
  const std::size_t n = x.size();
  if(p.iterations == 0 || n == 0 || gt.num_vertices() == 0)
    return x;
  // Edges of the source (each once).
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  for(std::size_t f = 0; f < gs.num_faces(); ++f)
    for(int i = 0; i < 3; ++i) {
      const std::size_t a = gs.vertices[f][std::size_t(i)], b = gs.vertices[f][std::size_t((i + 1) % 3)];
      const std::size_t g = gs.neighbor[f][std::size_t(i)];
      if(g == il::no_index || f < g)
        edges.emplace_back(a, b);
    }
  const std::vector<Point3> tn = vertex_normals(gt, gt.points);
  const Normal_compatible_search target_search(gt.points, tn);
  // Each direction of the correspondence carries the same total weight.
  const double back_weight = double(n) / double(gt.num_vertices());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  for(std::size_t it = 0; it < p.iterations; ++it) {
    const double t = p.iterations > 1 ? double(it) / double(p.iterations - 1) : 1.0;
    const double alpha = p.stiffness_start * std::pow(p.stiffness_end / p.stiffness_start, t);
    const std::vector<Point3> sn = vertex_normals(gs, x);
    std::vector<double> w(n, 0);
    std::vector<Point3> rhs(n, Point3{{0, 0, 0}});
    for(std::size_t i = 0; i < n; ++i) {
      const std::size_t c = target_search.find(x[i], sn[i], p.neighbours, p.min_normal_dot);
      if(c == il::no_index)
        continue;
      w[i] += 1;
      for(int a = 0; a < 3; ++a)
        rhs[i][std::size_t(a)] += gt.points[c][std::size_t(a)] - x[i][std::size_t(a)];
    }
    const Normal_compatible_search source_search(x, sn);
    for(std::size_t v = 0; v < gt.num_vertices(); ++v) {
      const std::size_t i = source_search.find(gt.points[v], tn[v], p.neighbours, p.min_normal_dot);
      if(i == il::no_index)
        continue;
      w[i] += back_weight;
      for(int a = 0; a < 3; ++a)
        rhs[i][std::size_t(a)] += back_weight * (gt.points[v][std::size_t(a)] - x[i][std::size_t(a)]);
    }
    std::vector<Eigen::Triplet<double>> trip;
    trip.reserve(n + 4 * edges.size());
    for(std::size_t i = 0; i < n; ++i)
      trip.emplace_back(int(i), int(i), w[i] + 1e-8 * alpha);
    for(const auto& e : edges) {
      const int a = int(e.first), b = int(e.second);
      trip.emplace_back(a, a, alpha);
      trip.emplace_back(b, b, alpha);
      trip.emplace_back(a, b, -alpha);
      trip.emplace_back(b, a, -alpha);
    }
    const int dim = static_cast<int>(n);
    Eigen::SparseMatrix<double> A(dim, dim);
    A.setFromTriplets(trip.begin(), trip.end());
    // The matrix keeps its pattern (the diagonal and the source's edges) over the iterations:
    // its symbolic analysis (ordering, elimination tree) is done once, only the numeric
    // factorisation every iteration (the weights and alpha change).
    if(it == 0)
      solver.analyzePattern(A);
    solver.factorize(A);
    if(solver.info() != Eigen::Success)
      break;
    Eigen::MatrixXd b(dim, 3);
    for(std::size_t i = 0; i < n; ++i)
      for(int a = 0; a < 3; ++a)
        b(int(i), a) = rhs[i][std::size_t(a)];
    const Eigen::MatrixXd d = solver.solve(b);
    if(solver.info() != Eigen::Success)
      break;
    for(std::size_t i = 0; i < n; ++i)
      for(int a = 0; a < 3; ++a)
        x[i][std::size_t(a)] += d(int(i), a);
  }
  return x;
}

} // namespace pair_polycube
} // namespace internal
} // namespace Polycube_cross_param
} // namespace CGAL

#endif // CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_PAIR_POLYCUBE_PAIRING_DEFORMATION_H
