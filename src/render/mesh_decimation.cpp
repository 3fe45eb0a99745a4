#include "render/mesh_decimation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

namespace amr {
namespace {

// The finest grid tried: 2^12 cubes along the longest side, finer than any mesh's vertex spacing
// a budget would leave (a 1 m part in 0.25 mm cubes).
constexpr int kMaxCells = 4096;

using Cell = std::array<int, 3>;
using Face = std::array<int, 3>;  // indices of clusters

struct Clustering {
  std::vector<Eigen::Vector3d> centre;  // by cluster: the mean of its vertices
  std::vector<Face> faces;              // the surviving triangles, winding kept
};

Clustering cluster(const TriangleMesh& m, const Eigen::Vector3d& lo, double cell) {
  std::map<Cell, int> ids;
  std::vector<Eigen::Vector3d> sum;
  std::vector<int> count;
  std::vector<int> id(m.positions.size());
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const Eigen::Vector3d p = m.positions[i].cast<double>();
    Cell c;
    for (int k = 0; k < 3; ++k) c[k] = static_cast<int>(std::floor((p[k] - lo[k]) / cell));
    const auto [it, added] = ids.emplace(c, static_cast<int>(sum.size()));
    if (added) {
      sum.emplace_back(Eigen::Vector3d::Zero());
      count.push_back(0);
    }
    id[i] = it->second;
    sum[static_cast<std::size_t>(it->second)] += p;
    ++count[static_cast<std::size_t>(it->second)];
  }
  Clustering out;
  for (std::size_t c = 0; c < sum.size(); ++c) out.centre.push_back(sum[c] / count[c]);
  std::set<Face> seen;  // a face by its corners rotated to put the smallest first
  for (std::size_t i = 0; i + 2 < id.size(); i += 3) {
    Face f{id[i], id[i + 1], id[i + 2]};
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) continue;
    Face key = f;
    std::rotate(key.begin(), std::min_element(key.begin(), key.end()), key.end());
    if (seen.insert(key).second) out.faces.push_back(f);
  }
  return out;
}

}  // namespace

TriangleMesh decimatedMesh(const TriangleMesh& mesh, std::size_t budget) {
  if (budget == 0) throw std::invalid_argument("decimatedMesh: a budget of 0 triangles");
  if (mesh.positions.size() / 3 <= budget) return mesh;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL), hi = -lo;
  for (const Eigen::Vector3f& p : mesh.positions) {
    lo = lo.cwiseMin(p.cast<double>());
    hi = hi.cwiseMax(p.cast<double>());
  }
  const double side = (hi - lo).maxCoeff();
  const auto at = [&](int cells) { return cluster(mesh, lo, side / cells); };
  // One cube holds every vertex (no triangle survives); bisect the cubes a side between that and
  // the finest grid for the most that stay within the budget.
  int fits = 1, over = kMaxCells;
  if (at(over).faces.size() <= budget) {
    fits = over;
  } else {
    while (over - fits > 1) {
      const int mid = fits + (over - fits) / 2;
      (at(mid).faces.size() <= budget ? fits : over) = mid;
    }
  }
  const Clustering c = at(fits);
  TriangleMesh out;
  for (const Face& f : c.faces) {
    const Eigen::Vector3d &a = c.centre[static_cast<std::size_t>(f[0])],
                          &b = c.centre[static_cast<std::size_t>(f[1])],
                          &d = c.centre[static_cast<std::size_t>(f[2])];
    const Eigen::Vector3d n = (b - a).cross(d - a);
    if (n.norm() == 0) continue;  // three cubes' centres in a line
    const Eigen::Vector3f nf = n.normalized().cast<float>();
    for (const Eigen::Vector3d* p : {&a, &b, &d}) {
      out.positions.push_back(p->cast<float>());
      out.normals.push_back(nf);
    }
  }
  return out;
}

}  // namespace amr
