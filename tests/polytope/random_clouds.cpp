#include "random_clouds.hpp"

#include <cmath>

#include <algorithm>
#include <array>

#include "tests/support/random_vector.hpp"

namespace topomap::polytope::testing {

namespace {

using Rng = std::mt19937_64;
using ::topomap::testing::random_vector;

Eigen::Vector3d uniform_in(const Box& box, Rng& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return box.min + random_vector(u, rng).cwiseProduct(box.max - box.min);
}

Eigen::Vector3d unit_vector(Rng& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  const Eigen::Vector3d v = random_vector(g, rng);
  return v.norm() > 1e-12 ? Eigen::Vector3d(v.normalized()) : Eigen::Vector3d::UnitX();
}

void add_shape(int shape, int n, const Box& box, Rng& rng, std::vector<Eigen::Vector3d>& pts) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d centre = 0.5 * (box.min + box.max);
  const double size = (box.max - box.min).minCoeff();
  switch (shape) {
    case 0:  // uniform
      for (int i = 0; i < n; ++i) pts.push_back(uniform_in(box, rng));
      break;
    case 1: {  // spherical shell
      const double r = size * (0.1 + 0.4 * (u(rng) + 1.0) / 2.0);
      for (int i = 0; i < n; ++i) pts.push_back(centre + r * unit_vector(rng));
      break;
    }
    case 2: {  // a few planes (coplanar points)
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d normal = unit_vector(rng), origin = uniform_in(box, rng);
        const Eigen::Vector3d a = normal.unitOrthogonal(), b = normal.cross(a);
        for (int i = 0; i < n / 3; ++i) {
          const double along_b = u(rng), along_a = u(rng);  // one draw per statement: a fixed order
          pts.push_back(origin + size * (along_a * a + along_b * b));
        }
      }
      break;
    }
    case 3: {  // collinear
      const Eigen::Vector3d dir = unit_vector(rng), origin = uniform_in(box, rng);
      for (int i = 0; i < n; ++i) pts.push_back(origin + size * u(rng) * dir);
      break;
    }
    case 4: {  // duplicates
      const int distinct = std::max(1, n / 8);
      for (int i = 0; i < distinct; ++i) {
        const Eigen::Vector3d p = uniform_in(box, rng);
        for (int k = 0; k < 8; ++k) pts.push_back(p);
      }
      break;
    }
    case 5:  // integer grid: many exact zeros and coplanar, cospherical quadruples
      for (int i = 0; i < n; ++i) {
        Eigen::Vector3d p = uniform_in(box, rng);
        pts.push_back(p.array().round().matrix());
      }
      break;
    case 6: {  // a random half-space only: the other side is empty and not axis-aligned
      const Eigen::Vector3d normal = unit_vector(rng);
      for (int i = 0; pts.size() < static_cast<std::size_t>(n) && i < 20 * n; ++i) {
        const Eigen::Vector3d p = uniform_in(box, rng);
        if (normal.dot(p - centre) < -0.05 * size) pts.push_back(p);
      }
      break;
    }
    default: {  // clusters
      for (int k = 0; k < 4; ++k) {
        const Eigen::Vector3d c = uniform_in(box, rng);
        for (int i = 0; i < n / 4; ++i) pts.push_back(c + 0.05 * size * random_vector(u, rng));
      }
    }
  }
}

}  // namespace

RandomCase random_case(unsigned seed) {
  Rng rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RandomCase c;
  // Every draw in its own full expression (or as one of random_vector's), so that the data do not depend on
  // the compiler's order of evaluating arguments.
  const Eigen::Vector3d half =
      Eigen::Vector3d(0.5, 0.5, 0.5) + Eigen::Vector3d(10.0, 10.0, 5.0).cwiseProduct(random_vector(u, rng));
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  if (!(u(rng) < 0.3))
    centre = Eigen::Vector3d(200.0, 200.0, 20.0)
                 .cwiseProduct(random_vector(u, rng) - Eigen::Vector3d::Constant(0.5));
  c.options.box.min = centre - half;
  c.options.box.max = centre + half;
  const int shape = static_cast<int>(seed % 9);
  static const std::array<const char*, 9> names{"uniform", "shell",     "planes",   "line", "duplicates",
                                                "grid",    "halfspace", "clusters", "empty"};
  c.shape = names[shape];
  int n = 0;
  if (shape != 8) {
    const double size_class = u(rng), fraction = u(rng);
    n = 1 + static_cast<int>(fraction * (size_class < 0.9 ? 200 : 3000));
  }
  if (shape != 8) add_shape(shape, n, c.options.box, rng, c.points);
  // Some points outside the box, which must be ignored.
  for (int i = 0; i < n / 10; ++i) {
    const Eigen::Vector3d r = 2.0 * random_vector(u, rng) - Eigen::Vector3d::Ones();
    c.points.push_back(centre + 3.0 * half.cwiseProduct(r));
  }
  c.options.margin = u(rng) < 0.5 ? 0.0 : 0.1 * u(rng) * half.minCoeff();
  c.options.radius_factor = 1.0 + u(rng);
  c.options.box_face_samples = static_cast<int>(u(rng) * 4);
  const double clearance = std::max(0.05, c.options.margin) * 1.01;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    Box inner = c.options.box;
    inner.min.array() += 1.01 * c.options.margin + 1e-3;
    inner.max.array() -= 1.01 * c.options.margin + 1e-3;
    c.query = uniform_in(inner, rng);
    bool clear = true;
    for (const auto& p : c.points) clear = clear && (p - c.query).norm() > clearance;
    if (clear) {
      c.query_clear = true;
      break;
    }
  }
  return c;
}

std::vector<Eigen::Vector3d> pillar_room() {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 20000; ++i) {
    const double a = u(rng), b = u(rng);
    switch (i % 5) {
      case 0:
        points.emplace_back(-6 + 12 * a, -6 + 12 * b, -1.0);
        break;  // floor
      case 1:
        points.emplace_back(-6 + 12 * a, -6 + 12 * b, 1.0);
        break;  // ceiling
      case 2:
        points.emplace_back(a < 0.5 ? -6.0 : 6.0, -6 + 12 * b, -1 + 2 * u(rng));
        break;
      case 3:
        points.emplace_back(-6 + 12 * b, a < 0.5 ? -6.0 : 6.0, -1 + 2 * u(rng));
        break;
      default:  // the pillar
        points.emplace_back(2.0 + 0.2 * std::cos(6.283185307 * a), 0.5 + 0.2 * std::sin(6.283185307 * a),
                            -1 + 2 * b);
    }
  }
  return points;
}

}  // namespace topomap::polytope::testing
